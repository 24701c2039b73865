"""YAML → frozen dataclasses with strict validation.

Every mistake (unknown key, missing key, wrong type, out-of-range or non-finite number) raises a
`ConfigError` whose one-line message names the file, the key path and what is allowed.
Ranges live in the dataclass field metadata: `field(metadata=limits(lo, hi))`.
"""

from __future__ import annotations

import copy
import dataclasses
import functools
import hashlib
import json
import math
import re
import types
import typing
from collections.abc import Iterable
from pathlib import Path
from typing import Any, Literal, TypeVar

import yaml

T = TypeVar("T")


class ConfigError(ValueError):
    """A configuration mistake; the message is one line: 'FILE: KEY.PATH: what is wrong'."""


def limits(lo: float | None = None, hi: float | None = None, *, open_lo: bool = False) -> dict:
    """Field metadata for a numeric range: lo <= x <= hi (lo < x when open_lo)."""
    return {"lo": lo, "hi": hi, "open_lo": open_lo}


def num(default: float, lo: float | None = None, hi: float | None = None, **kw: Any) -> Any:
    """A numeric dataclass field with a default and a range."""
    return dataclasses.field(default=default, metadata=limits(lo, hi, **kw))


def internal(default: Any) -> Any:
    """A field set after loading (where its file was found), not read from YAML, not part of
    what the file says (left out of to_plain and so of hashes)."""
    return dataclasses.field(default=default, compare=False, metadata={"internal": True})


def kind_of(data: Any, path: str | Path, kinds: Iterable[str], default: str | None = None) -> str:
    """The `kind:` of a YAML mapping that selects its dataclass, one of `kinds`."""
    kind = data.get("kind", default) if isinstance(data, dict) else None
    if not isinstance(kind, str) or kind not in kinds:
        raise ConfigError(
            f"{path}: kind: {kind!r} is not allowed, expected one of {', '.join(kinds)}"
        )
    return kind


class _UniqueKeyLoader(yaml.SafeLoader):
    """safe_load that refuses a key given twice in one mapping (YAML keeps the last silently)."""

    def construct_mapping(self, node, deep=False):
        seen = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            if key in seen:
                raise yaml.constructor.ConstructorError(
                    None, None, f"key '{key}' given twice", key_node.start_mark
                )
            seen.add(key)
        return super().construct_mapping(node, deep=deep)

    def compose_node(self, parent, index):
        # an alias repeats a node wherever it is named: a few hundred bytes of nested aliases
        # expand to gigabytes ("billion laughs"); cosim's files need none
        if self.check_event(yaml.events.AliasEvent):
            mark = self.peek_event().start_mark
            raise yaml.composer.ComposerError(
                None, None, "aliases (*name) are not accepted in cosim's files", mark
            )
        return super().compose_node(parent, index)


# YAML 1.1 reads 5e0, 1e12 or 1.5e3 (no dot, or an unsigned exponent) as strings; YAML 1.2 and
# every user read them as numbers. safe_dump learns it too, so it quotes a string '1e5' it
# writes (a tune's best.yaml) and the file reads back as written.
_EXPONENT_FLOAT = re.compile(r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9][0-9_]*)[eE][-+]?[0-9]+$")
for _cls in (_UniqueKeyLoader, yaml.SafeDumper):
    _cls.add_implicit_resolver("tag:yaml.org,2002:float", _EXPONENT_FLOAT, list("-+.0123456789"))

MAX_YAML_BYTES = 1_000_000  # the shipped files are under 10 kB; a spec is never megabytes
_PROBLEM_CHARS = 200  # an error line stays a line


def load_yaml(path: str | Path) -> Any:
    """Read a YAML file with `safe_load`, a key given twice and aliases refused, at most
    MAX_YAML_BYTES of UTF-8; errors become one ConfigError line naming the file (and the
    line)."""
    path = Path(path)
    try:
        size = path.stat().st_size
        if size > MAX_YAML_BYTES:
            raise ConfigError(
                f"{path}: {size} bytes, more than a cosim YAML file may hold "
                f"({MAX_YAML_BYTES} bytes)"
            )
        text = path.read_bytes().decode("utf-8")
    except OSError as e:
        raise ConfigError(f"{path}: cannot read: {e.strerror}") from None
    except UnicodeDecodeError as e:
        raise ConfigError(f"{path}: not UTF-8 text (byte {e.start})") from None
    try:
        return copy.deepcopy(_parse(text))  # a copy: the caller may change what it is given
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        problem = str(getattr(e, "problem", None) or "invalid YAML")[:_PROBLEM_CHARS]
        raise ConfigError(f"{path}: YAML syntax error{where}: {problem}") from None
    except RecursionError:
        raise ConfigError(f"{path}: YAML nested too deeply") from None


@functools.lru_cache(maxsize=128)
def _parse(text: str) -> Any:
    """A YAML text parsed, remembered by its text: a run reads the same few files (platform,
    presets, aircraft, plan) a dozen times, and the pure-Python parser takes 10-20 ms each."""
    return yaml.load(text, Loader=_UniqueKeyLoader)  # noqa: S506 - a SafeLoader


def load(cls: type[T], path: str | Path, overrides: dict | None = None) -> T:
    """Load the YAML file at `path` into the dataclass `cls`."""
    data = load_yaml(path)
    if overrides:
        data = {**(data or {}), **overrides}
    return build(cls, data, str(path))


def build(cls: type[T], data: Any, source: str, key: str = "") -> T:
    """Build dataclass `cls` from plain data; `source` names the file in errors."""
    return _convert(cls, data, source, key, None)


def _where(source: str, key: str) -> str:
    return f"{source}: {key or '<top level>'}"


def _type_name(tp: Any) -> str:
    if tp is float:
        return "a number"
    if tp is int:
        return "an integer"
    if tp is bool:
        return "true or false"
    if tp is str:
        return "a string"
    if dataclasses.is_dataclass(tp):
        return "a mapping"
    return str(tp)


def _check_range(x: float, meta: dict | None, source: str, key: str) -> None:
    if not math.isfinite(x):
        raise ConfigError(f"{_where(source, key)}: must be a finite number, got {x}")
    if not meta:
        return
    lo, hi, open_lo = meta.get("lo"), meta.get("hi"), meta.get("open_lo", False)
    bad_lo = lo is not None and (x <= lo if open_lo else x < lo)
    bad_hi = hi is not None and x > hi
    if bad_lo or bad_hi:
        lo_s = "-inf" if lo is None else f"{lo:g}"
        hi_s = "inf" if hi is None else f"{hi:g}"
        brk = "(" if open_lo else "["
        raise ConfigError(
            f"{_where(source, key)}: {x:g} is out of range, allowed {brk}{lo_s}, {hi_s}]"
        )


def _convert(tp: Any, value: Any, source: str, key: str, meta: dict | None) -> Any:
    origin = typing.get_origin(tp)
    args = typing.get_args(tp)
    if origin in (typing.Union, types.UnionType):
        if value is None and type(None) in args:
            return None
        inner = [a for a in args if a is not type(None)]
        if len(inner) == 1:
            return _convert(inner[0], value, source, key, meta)
        raise TypeError(f"unsupported union {tp}")
    if value is None:
        raise ConfigError(f"{_where(source, key)}: missing value, expected {_type_name(tp)}")
    if dataclasses.is_dataclass(tp):
        return _convert_dataclass(tp, value, source, key)
    if origin is Literal:
        if value not in args:
            allowed = ", ".join(repr(a) for a in args)
            raise ConfigError(
                f"{_where(source, key)}: {value!r} is not allowed, expected one of {allowed}"
            )
        return value
    if tp is bool:
        if not isinstance(value, bool):
            raise ConfigError(f"{_where(source, key)}: expected true or false, got {value!r}")
        return value
    if tp is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{_where(source, key)}: expected an integer, got {value!r}")
        _check_range(value, meta, source, key)
        return value
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(f"{_where(source, key)}: expected a number, got {value!r}")
        _check_range(float(value), meta, source, key)
        return float(value)
    if tp is str:
        if not isinstance(value, str):
            raise ConfigError(f"{_where(source, key)}: expected a string, got {value!r}")
        return value
    if origin in (tuple, list):
        if not isinstance(value, (list, tuple)):
            raise ConfigError(f"{_where(source, key)}: expected a list, got {value!r}")
        if origin is tuple and not (len(args) == 2 and args[1] is Ellipsis):
            if len(value) != len(args):
                raise ConfigError(
                    f"{_where(source, key)}: expected a list of {len(args)} items, got {len(value)}"
                )
            items = [
                _convert(a, v, source, f"{key}[{i}]", meta)
                for i, (a, v) in enumerate(zip(args, value))
            ]
        else:
            item_tp = args[0]
            items = [_convert(item_tp, v, source, f"{key}[{i}]", meta) for i, v in enumerate(value)]
        return tuple(items)
    if origin is dict:
        if not isinstance(value, dict):
            raise ConfigError(f"{_where(source, key)}: expected a mapping, got {value!r}")
        out = {}
        for k, v in value.items():
            if not isinstance(k, str):
                raise ConfigError(f"{_where(source, key)}: keys must be strings, got {k!r}")
            out[k] = _convert(args[1], v, source, f"{key}.{k}" if key else k, meta)
        return types.MappingProxyType(out)
    raise TypeError(f"unsupported config type {tp!r} at {key}")


def _convert_dataclass(cls: Any, value: Any, source: str, key: str) -> Any:
    if not isinstance(value, dict):
        raise ConfigError(f"{_where(source, key)}: expected a mapping, got {value!r}")
    fields = {
        f.name: f for f in dataclasses.fields(cls) if f.init and not f.metadata.get("internal")
    }
    unknown = [k for k in value if k not in fields]
    if unknown:
        allowed = ", ".join(sorted(fields))
        path = f"{key}.{unknown[0]}" if key else str(unknown[0])
        raise ConfigError(f"{source}: {path}: unknown key, allowed keys: {allowed}")
    hints = _type_hints(cls)
    kwargs = {}
    for name, f in fields.items():
        sub = f"{key}.{name}" if key else name
        if name not in value:
            no_default = (
                f.default is dataclasses.MISSING and f.default_factory is dataclasses.MISSING
            )
            if no_default:
                raise ConfigError(
                    f"{source}: {sub}: missing key, expected {_type_name(hints[name])}"
                )
            continue
        kwargs[name] = _convert(hints[name], value[name], source, sub, dict(f.metadata) or None)
    try:
        return cls(**kwargs)
    except ConfigError:
        raise
    except (ValueError, TypeError) as e:
        raise ConfigError(f"{_where(source, key)}: {e}") from None


def to_plain(obj: Any) -> Any:
    """A dataclass tree as plain JSON-able data (for summaries and hashes)."""
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        fields = [f for f in dataclasses.fields(obj) if not f.metadata.get("internal")]
        return {f.name: to_plain(getattr(obj, f.name)) for f in fields}
    if isinstance(obj, (tuple, list)):
        return [to_plain(v) for v in obj]
    if isinstance(obj, (dict, types.MappingProxyType)):
        return {k: to_plain(v) for k, v in obj.items()}
    return obj


@functools.cache
def _type_hints(cls: type) -> dict[str, Any]:
    """A dataclass's resolved field types: resolving them evaluates every annotation's text
    again (0.25 ms a class; a run builds some 90 dataclasses from YAML)."""
    return typing.get_type_hints(cls)


def config_hash(*objs: Any) -> str:
    """A stable hash of configuration objects: same parameters, same hash."""
    text = json.dumps([to_plain(o) for o in objs], sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:16]
