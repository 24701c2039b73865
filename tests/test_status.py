"""A run that collides or halts is never reported ok: summary.json, the campaign's result and
report, and the CLI say so. The platform is the real SIVOR arm in PyBullet with its neutral
eye point lowered from 2.25 m to 0.9 m, so the cockpit is in the floor from the first frame
(a user's platform, found through the search path)."""

from __future__ import annotations

import json
import shutil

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
    assert "name: sivor\n" in text and "eye_m: [3.6, 0.0, 2.25]" in text
    text = text.replace("name: sivor\n", "name: low\n")
    (folder / "platform.yaml").write_text(text.replace("[3.6, 0.0, 2.25]", "[3.6, 0.0, 0.9]"))
    return data


def test_a_halted_run_says_so(low_platform, cosim_cli):
    args = ["--path", str(low_platform), "fly", "--duration", "2", "--mca", "baseline"]
    code, out, err = cosim_cli(*args, "--platform", "low", "--out", "o")
    assert code == 3, err  # finished, but invalid
    assert "status: halted: the platform halted on a collision" in out
    summary = json.loads((low_platform.parent / "o" / "summary.json").read_text())
    assert summary["status"] == "halted" and summary["platform_detail"]["halted"]
    assert summary["min_clearance_m"] < 0


def test_a_colliding_campaign_run_is_invalid_not_ok(low_platform, tmp_path, monkeypatch, cosim_cli):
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
    code, out, err = cosim_cli("campaign", str(path), "--out", str(tmp_path / "out"), "--quiet")
    assert code == 3, err
    assert f"invalid: {r['run']}: collided" in out
