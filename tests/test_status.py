"""A run that collides or halts is never reported ok: summary.json, the campaign's result and
report, and the CLI say so. The platform is the real SIVOR arm in PyBullet with its neutral
eye point lowered from 2.6 m to 0.9 m, so the cockpit is in the floor from the first frame
(a user's platform, found through the search path)."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
import yaml

from cosim.jobs.campaign import run_campaign
from tests.conftest import ROOT


@pytest.fixture
def low_platform(tmp_path):
    data = tmp_path / "mine"
    folder = data / "platforms" / "low"
    shutil.copytree(ROOT / "platforms" / "sivor", folder)
    text = (folder / "platform.yaml").read_text()
    assert "name: sivor\n" in text and "eye_m: [2.9, 1.3, 2.6]" in text
    text = text.replace("name: sivor\n", "name: low\n")
    (folder / "platform.yaml").write_text(text.replace("[2.9, 1.3, 2.6]", "[2.9, 1.3, 0.9]"))
    return data


def test_a_halted_run_says_so(low_platform, cosim_main):
    args = ["--path", str(low_platform), "fly", "--duration", "2", "--mca", "baseline"]
    code, out, err = cosim_main(*args, "--platform", "low", "--out", "o")
    assert code == 3, err  # finished, but invalid
    assert "status: halted: the platform halted on a collision" in out
    summary = json.loads((low_platform.parent / "o" / "summary.json").read_text())
    assert summary["status"] == "halted" and summary["platform_detail"]["halted"]
    assert summary["min_clearance_m"] < 0
    # in the floor from the first frame and halted there: the whole 2 s flight is lost
    assert summary["platform_detail"]["seconds_lost_s"] == pytest.approx(2.0, abs=1 / 120)
    assert "2.0 s of the flight lost" in summary["status_reason"]


def test_a_colliding_campaign_run_is_invalid_not_ok(
    low_platform, tmp_path, monkeypatch, cosim_main
):
    monkeypatch.setenv("COSIM_PATH", str(low_platform))
    spec = {
        "name": "low",
        "flights": [{"aircraft": "f16", "plan": "checkout", "profile": "smooth"}],
        "mcas": ["baseline"],
        "platform": "low",
        "on_collision": "continue",
        "duration_s": 3.0,
        "figures": False,
    }
    path = tmp_path / "low.yaml"
    path.write_text(yaml.safe_dump(spec))
    res = run_campaign(path, tmp_path / "out", workers=1, show_progress=False)
    (r,) = res.results
    assert r["status"] == "collided" and "could not make this motion" in r["status_reason"]
    # the move from park down to the low neutral is not buried in platform_detail
    assert "the move from park to the first pose touches" in r["status_reason"]
    assert res.invalid == [r] and res.failed == []
    report = (tmp_path / "out" / "report.md").read_text()
    assert "0 ok, 1 invalid" in report and "## Invalid runs" in report
    assert "whole baseline *invalid: collided*" in report
    summary = json.loads((tmp_path / "out" / "runs" / r["run"] / "summary.json").read_text())
    assert summary["status"] == "collided"
    # a finished, invalid run is a result: a rerun keeps it instead of flying it again
    again = run_campaign(path, tmp_path / "out", workers=1, show_progress=False)
    assert again.skipped == 1 and again.results[0]["status"] == "collided"
    # and the command's exit status says the campaign holds an invalid run (3; 1 is failed)
    code, out, err = cosim_main("campaign", str(path), "--out", str(tmp_path / "out"), "--quiet")
    assert code == 3, err
    assert f"invalid: {r['run']}: collided" in out


# ---- the aircraft's envelope: a flight into the ground or past its limits is not a result ----


def _plan_folder(tmp_path, name: str, maneuvers: list[dict]):
    data = tmp_path / "mine"
    (data / "plans").mkdir(parents=True, exist_ok=True)
    plan = {"name": name, "profiles": {"smooth": {}}, "maneuvers": maneuvers}
    (data / "plans" / f"{name}.yaml").write_text(yaml.safe_dump(plan))
    return data


def test_a_flight_into_the_ground_fails_where_it_hits(tmp_path, cosim_main):
    """The F-16 from 3048 m, told to descend 4000 m at 100 m/s: the run ends as failed when it
    reaches the terrain (about 2 + 3048/100 s in), not at the plan's cap, and says so; the
    frames flown are kept."""
    data = _plan_folder(
        tmp_path,
        "dive",
        [
            {"type": "level", "duration_s": 2},
            {"type": "descent", "altitude_change_m": 4000, "vs_mps": 100},
        ],
    )
    args = ["--path", str(data), "fly", "--aircraft", "f16", "--plan", "dive"]
    code, out, err = cosim_main(*args, "--profile", "smooth", "--out", "o")
    assert code == 1, (out, err)
    summary = json.loads((tmp_path / "o" / "summary.json").read_text())
    assert summary["status"] == "failed"
    assert "reached the ground" in summary["status_reason"]
    assert 30.0 < summary["duration_s"] < 45.0
    rows = (tmp_path / "o" / "log.csv").read_text().splitlines()
    assert len(rows) - 1 == summary["frames"]
    last_alt = float(rows[-1].split(",")[rows[0].split(",").index("alt_m")])
    assert last_alt < 50.0


def test_a_pull_past_the_load_limit_fails_naming_the_limit(tmp_path, cosim_main):
    """Full aft stick held (an open-loop elevator step) on a user's F-16 whose YAML allows
    4 g: its flight control system pulls about 6.9 g, past nz_max_g plus the 0.5 g margin for
    more than 0.5 s. The same stick on the shipped F-16 (7 g) stays inside."""
    data = _plan_folder(
        tmp_path,
        "yank",
        [
            {"type": "level", "duration_s": 1},
            {"type": "step", "axis": "elevator", "amplitude": -1.0, "hold_s": 6.0},
        ],
    )
    shutil.copytree(ROOT / "aircraft", data / "aircraft")
    text = (data / "aircraft" / "f16.yaml").read_text()
    assert "name: f16\n" in text and "nz_max_g: 7.0" in text
    text = text.replace("name: f16\n", "name: f16lim\n").replace("nz_max_g: 7.0", "nz_max_g: 4.0")
    (data / "aircraft" / "f16lim.yaml").write_text(text)
    base = ["--path", str(data), "fly", "--plan", "yank", "--profile", "smooth"]
    code, out, err = cosim_main(*base, "--aircraft", "f16lim", "--out", "o")
    assert code == 1, (out, err)
    summary = json.loads((tmp_path / "o" / "summary.json").read_text())
    reason = summary["status_reason"]
    assert "left its envelope (aircraft/f16lim.yaml)" in reason, reason
    assert "limits.nz_max_g 4" in reason and summary["duration_s"] < 7.0
    code, out, err = cosim_main(*base, "--aircraft", "f16", "--out", "o2")
    assert code == 0, (out, err)


def test_a_plan_that_does_not_end_before_the_cap_is_incomplete_not_ok():
    from cosim.aircraft import load_config
    from cosim.recorder import Recorder
    from cosim.run import RunResult, RunSpec, run_status
    from cosim.scheduler import FrameStats

    def result(spec, completed):
        return RunResult(
            spec, load_config("f16"), Recorder([]), FrameStats(0.01), 10, 3600.0, completed
        )

    status, reason = run_status(result(RunSpec("f16", plan="fighter", profile="smooth"), False))
    assert status == "incomplete" and "had not ended after 3600 s" in reason
    # flown to the end but not a result: a campaign counts it invalid (its exit code is 3), not
    # failed and not ok
    from cosim.jobs.campaign import CampaignResult

    res = CampaignResult(Path("."), results=[{"run": "r", "status": status}])
    assert res.invalid == res.results and res.failed == []
    assert run_status(result(RunSpec("f16", plan="fighter", profile="smooth"), True))[0] == "ok"
    # a duration the user chose cuts the plan on purpose
    capped = RunSpec("f16", plan="fighter", profile="smooth", duration_s=25.0)
    assert run_status(result(capped, False))[0] == "ok"


def test_a_collision_on_the_move_from_park_alone_makes_the_run_invalid():
    from cosim.aircraft import load_config
    from cosim.recorder import Recorder
    from cosim.run import RunResult, RunSpec, run_status
    from cosim.scheduler import FrameStats

    spec = RunSpec("f16", duration_s=5.0, mca="baseline", platform="sivor")
    res = RunResult(spec, load_config("f16"), Recorder([]), FrameStats(0.01), 10, 5.0, False)
    clean = {"collisions": 0, "poses_checked": 61, "min_clearance_m": 0.4, "min_clearance_to": "x"}
    res.platform = {
        "halted": False,
        "collisions": 0,
        "collision_frames": 0,
        "min_clearance_m": 0.45,
        "min_clearance_to": "link4",
        "protection_margin_m": 0.1,
        "park_to_neutral": clean,
    }
    assert run_status(res) == ("ok", None)
    res.platform["park_to_neutral"] = {**clean, "collisions": 3, "min_clearance_m": -0.02}
    res.platform["park_to_neutral"]["min_clearance_to"] = "rail"
    status, reason = run_status(res)
    assert status == "collided"
    assert reason.startswith("the move from park to the first pose touches rail (3 of 61 poses")
