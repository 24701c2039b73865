"""Transport-delay and latency verification through the whole chain."""

import json

import numpy as np
import pytest

from cosim.delay import DelayLine, frames_for
from cosim.jobs.delay_test import ONSET_FLOOR_DPS, delay_test, onset

DT = 1000.0 / 120.0  # ms


def test_delay_line_delays_by_exactly_n_frames():
    d = DelayLine(3)
    d.reset(0)
    assert [d.step(v) for v in range(1, 8)] == [0, 0, 0, 1, 2, 3, 4]
    assert DelayLine(0).step(5) == 5
    with pytest.raises(ValueError):
        DelayLine(-1)


def test_delays_round_up_to_whole_frames_and_say_so():
    assert frames_for(5.0, 1 / 120) == (1, True)
    assert frames_for(1000 / 120, 1 / 120) == (1, False)
    assert frames_for(40.0, 1 / 120) == (5, True)
    assert frames_for(0.0, 1 / 120) == (0, False)


def test_onset_is_the_first_frame_past_five_percent_of_the_peak():
    t = np.arange(0, 3, 0.01)
    x = np.where(t >= 1.0, 1 - np.exp(-(t - 1.0) / 0.1), 0.0)
    assert onset(t, x, 0.9) == pytest.approx(1.01, abs=1e-9)  # 1 − e^{−0.1} > 5 % at the first step


def test_an_onset_in_a_sense_skips_a_first_motion_the_other_way():
    """A dip of 0.4 before a rise to 1: the first motion is the dip; in the rise's sense the
    onset is where the rise passes 5 % of its own peak."""
    t = np.arange(0, 3, 0.01)
    x = np.where((t >= 1.0) & (t < 1.2), -0.4, 0.0) + np.where(t >= 1.2, 1.0, 0.0)
    assert onset(t, x, 0.9) == pytest.approx(1.0, abs=1e-9)
    assert onset(t, x, 0.9, sense=1.0) == pytest.approx(1.2, abs=1e-9)
    assert onset(t, x, 0.9, sense=-1.0) == pytest.approx(1.0, abs=1e-9)


def test_what_went_the_other_way_counts_only_before_the_onset_in_the_sense():
    """A rise to 1 deg/s and then a fall to −0.5 (a washout's return) did not first go the
    other way; a dip to −0.4 before the rise did."""
    from cosim.jobs.delay_test import _against_dps

    t = np.arange(0, 3, 0.01)
    rad = np.radians
    back = rad(np.where(t >= 1.0, 1.0, 0.0) - np.where(t >= 1.5, 1.5, 0.0))
    assert _against_dps(t, back, 0.9, 1.0, onset(t, back, 0.9, 1.0)) == 0.0
    dip = rad(np.where((t >= 1.0) & (t < 1.2), -0.4, 0.0) + np.where(t >= 1.2, 1.0, 0.0))
    assert _against_dps(t, dip, 0.9, 1.0, onset(t, dip, 0.9, 1.0)) == pytest.approx(0.4)


@pytest.fixture(scope="module")
def default(tmp_path_factory):
    out = tmp_path_factory.mktemp("dt")
    doc, ok = delay_test("f16", "sivor", ["pitch", "roll", "yaw"], "faa-cd", out)
    return doc, ok, out


@pytest.fixture(scope="module")
def ffs_delay(tmp_path_factory):
    """The same test on the full flight simulator's hexapod, with the transport."""
    out = tmp_path_factory.mktemp("dt-ffs")
    doc, ok = delay_test(
        "b737", "ffs", ["pitch", "roll", "yaw"], "faa-cd", out, forecast_check=False
    )
    return doc, ok, out


@pytest.mark.parametrize("axis", ["pitch", "roll", "yaw"])
def test_measured_delay_is_the_sum_of_the_stages_within_one_frame_and_passes(default, axis):
    _check_stages(*default[:2], axis)


@pytest.mark.parametrize("axis", ["pitch", "roll", "yaw"])
def test_the_same_on_the_hexapod(ffs_delay, axis):
    _check_stages(*ffs_delay[:2], axis)


def _check_stages(doc: dict, ok: bool, axis: str) -> None:
    r = doc[axis]
    stages = [s for s in r["pipeline"] if s["stage"] != "servo"]
    configured = sum(s["effective_ms"] for s in stages)
    assert r["servo_share_ms"] > 0  # the servo's share shows in the budget
    lo, hi = r["transport_delay_bound_ms"]
    # the edge seen at its tick: the stages and the servo, plus at most the frame in which the
    # onset detector sees the motion cross its threshold
    assert configured + r["servo_share_ms"] - 1e-9 <= lo <= configured + r["servo_share_ms"] + DT
    # the input sampling cannot see the edge's phase in its frame: exactly one frame more, judged
    assert hi - lo == pytest.approx(DT, abs=1e-9) and r["transport_delay_ms"] == hi
    assert r["pass"] and r["limit_ms"] == 150.0
    assert doc["platform_limit_violations"] == 0
    assert r["latency_ms"] is not None and r["latency_ms"] > 0
    # in these runs the onset in the aircraft's sense comes no earlier, and exactly as early
    # where the platform does not first move the other way
    assert r["latency_same_sense_ms"] >= r["latency_ms"] - 1e-9
    if r["against_aircraft_dps"] < ONSET_FLOOR_DPS:
        assert r["latency_same_sense_ms"] == r["latency_ms"]
    assert ok


def test_the_arm_first_rolls_against_the_aircraft_and_its_latency_says_so(default):
    """On the arm, with the baseline washout, a roll step first rolls the cockpit the other way
    (the tilt that answers the eye's lateral force): the latency in the aircraft's sense is
    the later one, and what went the wrong way is reported."""
    r = default[0]["roll"]
    assert r["against_aircraft_dps"] > 1.0
    assert r["latency_same_sense_ms"] > r["latency_ms"] + 100.0


def test_outputs_are_written(default):
    doc, _, out = default
    data = json.loads((out / "delay.json").read_text())
    for axis in ("pitch", "roll", "yaw"):
        assert {
            "transport_delay_ms",
            "transport_delay_bound_ms",
            "latency_ms",
            "latency_same_sense_ms",
            "against_aircraft_dps",
            "limit_ms",
            "pass",
        } <= set(data[axis])
    report = (out / "report.md").read_text()
    assert "## Budget (per stage)" in report and "servo" in report and "with forecast" in report
    assert (out / "delay.png").read_bytes()[:4] == b"\x89PNG"


def test_extra_latency_raises_the_delay_by_itself_within_one_frame(default, tmp_path):
    doc0 = default[0]
    doc, ok = delay_test(
        "f16",
        "sivor",
        ["pitch"],
        "faa-cd",
        tmp_path,
        extra_latency_ms=40.0,
        forecast_check=False,
    )
    rise = doc["pitch"]["transport_delay_ms"] - doc0["pitch"]["transport_delay_ms"]
    # 40 ms on the 120 Hz link is five whole frames (41.7 ms), and the run is deterministic
    assert rise == pytest.approx(5 * DT, abs=1e-6)


def test_enough_latency_fails_with_exit_1_naming_the_limit_and_axis(cosim_main):
    code, out, err = cosim_main(
        "delay-test",
        "--axis",
        "roll",
        "--standard",
        "icao-motion",
        "--extra-latency-ms",
        "100",
        "--no-forecast",
        "--out",
        "o",
    )
    assert code == 1, err
    assert "FAIL: roll above the 100 ms limit of ICAO 9625" in out
