"""The scripted pilot flies the SIVOR study's plan on the JSBSim F-16, measured from log.csv."""

import json

import numpy as np
import pytest

from cosim.aircraft import load_config
from cosim.config import ConfigError
from cosim.jobs.fly import fly
from cosim.pilots.plan import load_plan
from cosim.pilots.stats import segment_runs, segment_stats
from cosim.recorder import read_csv
from cosim.run import Run, RunSpec

FIGHTER_MANEUVERS = ["turn180", "turn360", "loop", "immelmann"]


def _wrap(a):
    return (a + 180.0) % 360.0 - 180.0


@pytest.fixture(scope="module")
def fighter(tmp_path_factory):
    """Both profiles of the fighter plan, flown once; log columns, stats and summary each."""
    out = {}
    for profile in ("smooth", "aggressive"):
        d = fly(
            RunSpec("f16", plan="fighter", profile=profile, seed=1),
            tmp_path_factory.mktemp(profile),
        )
        cols = read_csv(d / "log.csv")
        out[profile] = (cols, segment_stats(cols), json.loads((d / "summary.json").read_text()), d)
    return out


def _by_name(stats):
    return {s["segment"]: s for s in stats if s["segment"] != "level"}


@pytest.mark.parametrize("profile", ["smooth", "aggressive"])
def test_plan_flies_every_maneuver_in_order_with_level_between(fighter, profile):
    cols, stats, summary, _ = fighter[profile]
    names = [s["segment"] for s in stats]
    assert names == [
        "level",
        "turn180",
        "level",
        "turn360",
        "level",
        "loop",
        "level",
        "immelmann",
        "level",
    ]
    assert summary["plan_completed"] is True
    assert summary["flight"] == {"plan": "fighter", "profile": profile}


@pytest.mark.parametrize("profile", ["smooth", "aggressive"])
def test_turns_change_heading_by_their_angle_holding_altitude(fighter, profile):
    cols, stats, _, _ = fighter[profile]
    m = _by_name(stats)
    assert m["turn180"]["heading_change_deg"] == pytest.approx(180, abs=10)
    assert m["turn360"]["heading_change_deg"] == pytest.approx(360, abs=10)
    for name, a, b in segment_runs(cols["segment"]):
        if name.startswith("turn"):
            assert np.abs(cols["alt_m"][a:b] - cols["alt_m"][a]).max() < 100, name


@pytest.mark.parametrize("profile", ["smooth", "aggressive"])
def test_loop_pitches_through_360_and_exits_on_entry_heading_wings_level(fighter, profile):
    loop = _by_name(fighter[profile][1])["loop"]
    assert loop["pitch_swept_deg"] == pytest.approx(360, abs=15)
    assert abs(_wrap(loop["exit_heading_deg"] - loop["entry_heading_deg"])) < 10
    assert abs(loop["exit_roll_deg"]) < 10


@pytest.mark.parametrize("profile", ["smooth", "aggressive"])
def test_immelmann_reverses_heading_wings_level_after_climbing(fighter, profile):
    im = _by_name(fighter[profile][1])["immelmann"]
    turned = abs(_wrap(im["exit_heading_deg"] - im["entry_heading_deg"]))
    assert turned == pytest.approx(180, abs=15)
    assert abs(im["exit_roll_deg"]) < 10
    assert im["altitude_change_m"] > 1000


@pytest.mark.parametrize("profile", ["smooth", "aggressive"])
def test_level_segments_hold_wings_and_altitude_once_settled(fighter, profile):
    cols = fighter[profile][0]
    settle = 3.0
    for name, a, b in segment_runs(cols["segment"]):
        if name != "level":
            continue
        t = cols["t"][a:b]
        sel = t >= t[0] + settle
        assert np.abs(cols["roll_deg"][a:b][sel]).max() < 5, t[0]
        assert np.abs(cols["alt_m"][a:b][sel] - cols["alt_m"][a]).max() < 50, t[0]


def test_aggressive_beats_smooth_in_peak_g_and_g_onset_on_every_maneuver(fighter):
    smooth, aggr = _by_name(fighter["smooth"][1]), _by_name(fighter["aggressive"][1])
    for name in FIGHTER_MANEUVERS:
        assert aggr[name]["nz_max_g"] > smooth[name]["nz_max_g"] + 0.3, name
        assert aggr[name]["g_onset_max_gps"] > smooth[name]["g_onset_max_gps"], name


def test_smooth_never_lights_the_afterburner_and_aggressive_does(fighter):
    ab = load_config("f16").afterburner_above
    assert fighter["smooth"][0]["ctl_throttle"].max() <= ab
    assert fighter["aggressive"][0]["ctl_throttle"].max() > ab


@pytest.mark.parametrize("profile", ["smooth", "aggressive"])
def test_no_nan_no_stall_no_departure(fighter, profile):
    cols = fighter[profile][0]
    limits = load_config("f16").limits
    for name, v in cols.items():
        if v.dtype.kind == "f":
            assert np.all(np.isfinite(v)), name
    assert cols["alpha_deg"].max() < limits.alpha_max_deg
    assert cols["alpha_deg"].min() > -10.0
    assert cols["nz_g"].max() < limits.nz_max_g + 0.5
    assert cols["vt_mps"].min() > 100.0  # never slow enough to stall


def test_flight_path_figure_is_written(fighter):
    png = fighter["smooth"][3] / "flight_path.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 20_000


@pytest.fixture
def short_plan(tmp_path):
    p = tmp_path / "short.yaml"
    p.write_text(
        "name: short\nprofiles:\n  smooth: {variability: {gain_rel: 0.05, timing_s: 0.5}}\n"
        "maneuvers:\n  - {type: level, duration_s: 2}\n  - {type: turn, heading_change_deg: 30}\n"
        "  - {type: level, duration_s: 2}\n"
    )
    return str(p)


def test_same_seed_same_flight_other_seed_other_flight(short_plan, tmp_path):
    logs = [
        (
            fly(RunSpec("f16", plan=short_plan, profile="smooth", seed=s), tmp_path / f"{i}")
            / "log.csv"
        ).read_bytes()
        for i, s in enumerate((7, 7, 8))
    ]
    assert logs[0] == logs[1]
    assert logs[0] != logs[2]


def test_seeded_variability_changes_inputs_a_little(short_plan):
    peaks = []
    for seed in range(4):
        cols = (
            Run(RunSpec("f16", plan=short_plan, profile="smooth", seed=seed))
            .execute()
            .recorder.columns()
        )
        peaks.append(np.max(np.abs(cols["roll_deg"])))
    # 5 % gain scatter on a 60 deg bank: different, but within a few degrees
    assert len(set(np.round(peaks, 6))) == 4
    assert np.ptp(peaks) < 15


def test_business_jet_asked_to_loop_is_a_clear_error():
    with pytest.raises(
        ConfigError,
        match=r"fighter\.yaml: maneuvers\[5\]\.type: 'loop' is not allowed for global5000",
    ):
        Run(RunSpec("global5000", plan="fighter", profile="smooth"))


def test_unknown_profile_and_plan_are_clear_errors():
    with pytest.raises(ConfigError, match="no profile 'wild', known: smooth, aggressive"):
        Run(RunSpec("f16", plan="fighter", profile="wild"))
    with pytest.raises(ConfigError, match="no such plan 'airshow'"):
        load_plan("airshow")


@pytest.mark.parametrize(
    "entry,needle",
    [
        ("{type: turn}", r"maneuvers\[0\]\.heading_change_deg: missing key, a turn needs it"),
        (
            "{type: level, duration_s: 5, bank_deg: 30}",
            r"maneuvers\[0\]\.bank_deg: not used by a level",
        ),
        ("{type: barrel_roll}", r"maneuvers\[0\]\.type: 'barrel_roll' is not allowed"),
        (
            "{type: step, axis: flaps, amplitude: 0.1}",
            r"maneuvers\[0\]\.axis: 'flaps' is not allowed",
        ),
    ],
)
def test_plan_mistakes_name_the_maneuver_and_key(tmp_path, entry, needle):
    p = tmp_path / "bad.yaml"
    p.write_text(f"name: bad\nprofiles: {{smooth: {{}}}}\nmaneuvers:\n  - {entry}\n")
    with pytest.raises(ConfigError, match=needle):
        load_plan(str(p))


@pytest.fixture(scope="module")
def checkout(tmp_path_factory):
    d = fly(RunSpec("f16", plan="checkout", profile="smooth"), tmp_path_factory.mktemp("checkout"))
    return read_csv(d / "log.csv")


def test_roll_maneuver_rolls_through_its_angle_and_ends_wings_level(checkout):
    c = checkout
    sel = c["segment"] == "roll"
    assert np.degrees(np.sum(c["ac_p"][sel]) / 120) == pytest.approx(360, abs=15)
    assert abs(c["roll_deg"][sel][-1]) < 5


def test_pitch_doublet_reaches_plus_and_minus_its_increment(checkout):
    nz = checkout["nz_g"][checkout["segment"] == "pitch_doublet"]
    assert nz.max() == pytest.approx(2.0, abs=0.2)
    assert nz.min() == pytest.approx(0.0, abs=0.2)


def test_step_is_an_exact_edge_on_one_axis_at_its_delay(checkout):
    c = checkout
    sel = c["segment"] == "step_elevator"
    t, e = c["t"][sel], c["ctl_elevator"][sel]
    edge = np.flatnonzero(np.abs(e - e[0]) > 1e-12)[0]
    assert t[edge] - t[0] == pytest.approx(1.0, abs=1.5 / 120)
    assert e[edge] - e[0] == pytest.approx(-0.1, abs=1e-12)
    # the other controls are frozen while the step is held
    for other in ("ctl_aileron", "ctl_rudder", "ctl_throttle"):
        assert np.ptp(c[other][sel]) == 0.0


@pytest.mark.parametrize(
    "aircraft, profile",
    [
        ("global5000", "smooth"),  # the quick tier flies each jet once
        pytest.param("b737", "smooth", marks=pytest.mark.slow),
        ("b737", "aggressive"),
        pytest.param("global5000", "aggressive", marks=pytest.mark.slow),
    ],
)
def test_transport_plan_flies_on_the_business_jet_and_the_transport(tmp_path, aircraft, profile):
    d = fly(RunSpec(aircraft, plan="transport", profile=profile), tmp_path)
    cols = read_csv(d / "log.csv")
    summary = json.loads((d / "summary.json").read_text())
    assert summary["plan_completed"] is True
    m = _by_name(summary["maneuvers"])
    assert m["turn90"]["heading_change_deg"] == pytest.approx(90, abs=5)
    assert m["turn180"]["heading_change_deg"] == pytest.approx(-180, abs=5)
    assert m["climb"]["altitude_change_m"] == pytest.approx(300, abs=15)
    assert m["descent"]["altitude_change_m"] == pytest.approx(-300, abs=15)
    limits = load_config(aircraft).limits
    assert np.abs(cols["roll_deg"]).max() < limits.bank_max_deg + 2
    assert cols["nz_g"].max() < limits.nz_max_g
    assert cols["alpha_deg"].max() < limits.alpha_max_deg
    for name, a, b in segment_runs(cols["segment"]):
        if name == "level":
            assert np.abs(cols["alt_m"][a:b] - cols["alt_m"][a]).max() < 50


@pytest.mark.parametrize("profile", ["smooth", "aggressive"])
def test_pilot_inputs_are_smooth_no_limit_cycle_at_the_frame_rate(fighter, profile):
    cols = fighter[profile][0]
    for ch in ("ac_fz", "ac_fx"):
        x = cols[ch] - np.mean(cols[ch])
        spec = np.abs(np.fft.rfft(x)) ** 2
        freq = np.fft.rfftfreq(len(x), 1 / 120)
        # the SIVOR study finds nothing above 6 Hz in the pilot's flights; a 60 Hz limit cycle would
        assert spec[freq > 6].sum() / spec.sum() < 0.01, ch
        assert np.median(np.abs(np.diff(cols[ch]))) < 0.05, ch


def test_a_record_cut_after_its_first_frame_still_has_its_statistics():
    """A session quit in its first frame leaves one row (a loaded machine showed it)."""
    one = {
        "t": np.array([0.0]),
        "segment": np.array(["level"]),
        "heading_deg": np.array([90.0]),
        "alt_m": np.array([3048.0]),
        "ac_q": np.array([0.0]),
        "nz_g": np.array([1.0]),
        "alpha_deg": np.array([2.0]),
        "roll_deg": np.array([0.0]),
    }
    (s,) = segment_stats(one)
    assert s["segment"] == "level" and s["nz_max_g"] == 1.0 and s["g_onset_max_gps"] == 0.0
