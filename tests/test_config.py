"""Each kind of configuration mistake gives a ConfigError naming the file, the key and the rule."""

import math
from dataclasses import dataclass, field
from typing import Literal

import pytest
import yaml

from cosim import config
from cosim.aircraft import AircraftConfig, load_config
from cosim.config import ConfigError, num


@dataclass(frozen=True)
class Inner:
    gain: float = num(1.0, 0.0, 10.0)
    mode: Literal["a", "b"] = "a"


@dataclass(frozen=True)
class Outer:
    name: str
    count: int = num(1, 1, 5)
    inner: Inner = field(default_factory=Inner)
    values: tuple[float, ...] = ()
    flag: bool = False


def build(data):
    return config.build(Outer, data, "spec.yaml")


def test_valid_data_builds_frozen_dataclasses():
    o = build({"name": "x", "count": 2, "inner": {"gain": 2.5, "mode": "b"}, "values": [1, 2.5]})
    assert o == Outer("x", 2, Inner(2.5, "b"), (1.0, 2.5))
    with pytest.raises(AttributeError):
        o.count = 3


@pytest.mark.parametrize(
    "data,pattern",
    [
        (
            {"name": "x", "colour": 1},
            r"^spec\.yaml: colour: unknown key, allowed keys: count, flag, inner, name, values$",
        ),
        ({"name": "x", "inner": {"gian": 1}}, r"^spec\.yaml: inner\.gian: unknown key"),
        ({}, r"^spec\.yaml: name: missing key"),
        ({"name": 3}, r"^spec\.yaml: name: expected a string"),
        ({"name": "x", "count": 2.5}, r"^spec\.yaml: count: expected an integer"),
        ({"name": "x", "count": True}, r"^spec\.yaml: count: expected an integer"),
        ({"name": "x", "count": 9}, r"^spec\.yaml: count: 9 is out of range, allowed \[1, 5\]$"),
        (
            {"name": "x", "inner": {"gain": -1}},
            r"^spec\.yaml: inner\.gain: -1 is out of range, allowed \[0, 10\]",
        ),
        (
            {"name": "x", "inner": {"gain": math.nan}},
            r"^spec\.yaml: inner\.gain: must be a finite number",
        ),
        ({"name": "x", "inner": {"gain": "fast"}}, r"^spec\.yaml: inner\.gain: expected a number"),
        (
            {"name": "x", "inner": {"mode": "c"}},
            r"^spec\.yaml: inner\.mode: 'c' is not allowed, expected one of 'a', 'b'",
        ),
        ({"name": "x", "values": [1, "two"]}, r"^spec\.yaml: values\[1\]: expected a number"),
        ({"name": "x", "flag": "yes"}, r"^spec\.yaml: flag: expected true or false"),
        ({"name": "x", "inner": 5}, r"^spec\.yaml: inner: expected a mapping"),
        ([1, 2], r"^spec\.yaml: <top level>: expected a mapping"),
    ],
)
def test_each_mistake_names_file_key_and_rule(data, pattern):
    with pytest.raises(ConfigError, match=pattern) as e:
        build(data)
    assert "\n" not in str(e.value)


def test_yaml_syntax_error_names_the_file_and_line(tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text("name: f16\nmodel: [unclosed\n")
    with pytest.raises(ConfigError, match=r"bad\.yaml: YAML syntax error at line \d+"):
        config.load(AircraftConfig, p)


def test_missing_file_is_a_config_error(tmp_path):
    with pytest.raises(ConfigError, match="cannot read"):
        config.load(AircraftConfig, tmp_path / "none.yaml")


def test_unknown_aircraft_lists_the_known_ones():
    with pytest.raises(ConfigError, match="known: .*f16"):
        load_config("concorde")


def test_every_aircraft_yaml_loads():
    for name in ("f16", "global5000", "b737"):
        cfg = load_config(name)
        assert cfg.name == name and "level" in cfg.maneuvers


def test_config_hash_changes_with_any_parameter():
    a = build({"name": "x"})
    b = build({"name": "x", "inner": {"gain": 1.0000001}})
    assert config.config_hash(a) == config.config_hash(build({"name": "x"}))
    assert config.config_hash(a) != config.config_hash(b)


def test_a_key_given_twice_is_refused_with_its_line(tmp_path):
    """YAML keeps the last of two equal keys silently: a typo'd copy would win unseen."""
    from cosim.config import load_yaml

    p = tmp_path / "dup.yaml"
    p.write_text("name: a\nkind: washout\nnested:\n  x: 1\n  x: 2\n")
    with pytest.raises(
        ConfigError, match=r"dup.yaml: YAML syntax error at line 5: key 'x' given twice"
    ):
        load_yaml(p)
    p.write_text("name: a\nother: {name: b}\n")  # the same key in two mappings is fine
    assert load_yaml(p) == {"name": "a", "other": {"name": "b"}}


# ---- hostile YAML: one line, quickly, never an internal error -------------------------------

BOMB = "a: &a [x, x, x, x, x, x, x, x, x]\n" + "".join(
    f"{n}: &{n} [{', '.join([f'*{p}'] * 9)}]\n" for p, n in zip("abcdefgh", "bcdefghi")
)


@pytest.mark.parametrize(
    "content, needle",
    [
        (BOMB.encode(), "aliases (*name) are not accepted"),
        (b"name: x\nflights: [" + b"[" * 100_000 + b"]" * 100_000 + b"]\n", "nested too deeply"),
        ("name: caf\xe9\n".encode("latin-1"), "not UTF-8 text (byte 9)"),
        (b"a: 1\n" * 250_000, "more than a cosim YAML file may hold (1000000 bytes)"),
        (b"a: [1, 2\n" + b"x" * 5000, "YAML syntax error"),
    ],
    ids=["alias-bomb", "deep-nesting", "latin-1", "oversized", "unclosed"],
)
def test_hostile_yaml_is_one_short_line(tmp_path, cosim_main, content, needle):
    import time

    p = tmp_path / "spec.yaml"
    p.write_bytes(content)
    t0 = time.perf_counter()
    code, out, err = cosim_main("campaign", str(p), "--out", "o", "--quiet")
    assert time.perf_counter() - t0 < 30.0
    assert code == 2, err
    assert err.count("\n") == 1 and len(err) < 600 and "spec.yaml" in err, err[:600]
    assert needle in err and "internal error" not in err
    assert not (tmp_path / "o").exists()


def test_numbers_in_exponent_form_are_numbers(tmp_path):
    """YAML 1.1 reads 5e0 and 1e12 as strings; a user means numbers, and a number out of range
    is said as such."""
    from cosim.config import load_yaml

    p = tmp_path / "n.yaml"
    p.write_text("a: 5e0\nb: 1e12\nc: -2E-3\nd: .5e1\ne: 1.5e3\nf: e5\ng: 1e\nh: 12\ni: ._e1\n")
    got = load_yaml(p)
    assert got.pop("i") == "._e1"  # no digit: text, as YAML reads it
    assert got == {
        "a": 5.0,
        "b": 1e12,
        "c": -0.002,
        "d": 5.0,
        "e": 1500.0,
        "f": "e5",
        "g": "1e",
        "h": 12,
    }
    assert all(type(got[k]) is float for k in "abcde")
    # what cosim writes reads back as written: a text that looks like a number is quoted
    p.write_text(yaml.safe_dump({"name": "1e5", "x": 1e5}))
    assert load_yaml(p) == {"name": "1e5", "x": 1e5}
    p.write_text("name: x\ninner: {gain: 1e12}\n")
    with pytest.raises(
        ConfigError, match=r"inner\.gain: 1e\+12 is out of range, allowed \[0, 10\]"
    ):
        config.load(Outer, p)


def test_a_yaml_file_is_read_anew_each_time_and_given_as_a_copy(tmp_path):
    """Parsed trees are remembered by their text: a file rewritten at once (within the
    filesystem's timestamp granularity, same size) gives its new contents, and changing what
    one load returned changes nothing another returns."""
    from cosim.config import load_yaml

    p = tmp_path / "a.yaml"
    p.write_text("x: [1, 2]\n")
    first = load_yaml(p)
    first["x"].append(3)
    assert load_yaml(p) == {"x": [1, 2]}
    p.write_text("x: [7, 2]\n")
    assert load_yaml(p) == {"x": [7, 2]}
