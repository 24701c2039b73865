"""`cosim tune`: candidates are flown as campaigns, scored as documented, the best reproduces."""

import csv
import json

import numpy as np
import pytest
import yaml

from cosim.config import ConfigError
from cosim.jobs.campaign import run_campaign
from cosim.jobs.tune import INFEASIBLE, load_tune, objective, tune
from tests.conftest import shared_once

# the aggressive flight's first 12 s: level, then the turn's roll-in, where the baseline
# saturates the workspace (from 10.06 s)
TUNE_S = 12.0


def _specs(tmp_path, duration=TUNE_S, params=None):
    camp = {
        "name": "one",
        "flights": [{"aircraft": "f16", "plan": "fighter", "profile": "aggressive", "seed": 0}],
        "mcas": ["baseline"],
        "platform": "sivor",
        "on_collision": "continue",
        "figures": False,
    }
    (tmp_path / "camp.yaml").write_text(yaml.safe_dump(camp))
    t = {
        "name": "small",
        "campaign": "camp.yaml",
        "preset": "baseline",
        "duration_s": duration,
        "parameters": params
        or [
            {"key": "translational.wn_rps.0", "lower": 1.0, "upper": 6.0},
            {"key": "tilt.wn_rps.0", "lower": 1.0, "upper": 8.0},
        ],
        "optimizer": {"popsize": 2, "maxiter": 1, "seed": 0},
    }
    p = tmp_path / "tune.yaml"
    p.write_text(yaml.safe_dump(t))
    return p


def test_a_bad_parameter_key_or_bound_is_named(tmp_path):
    p = _specs(tmp_path, params=[{"key": "tilt.wn_rps.7", "lower": 1.0, "upper": 2.0}])
    with pytest.raises(
        ConfigError, match=r"tune.yaml: parameters\[0\].key: 'tilt.wn_rps.7'.*allowed: "
    ):
        load_tune(p)
    p = _specs(tmp_path, params=[{"key": "tilt.wn_rps.0", "lower": 3.0, "upper": 2.0}])
    with pytest.raises(ConfigError, match=r"parameters\[0\]: lower 3.0 must be below upper 2.0"):
        load_tune(p)
    twice = [
        {"key": "tilt.wn_rps.0", "lower": 1.0, "upper": 2.0},
        {"key": "tilt.wn_rps.0", "lower": 3.0, "upper": 4.0},
    ]
    p = _specs(tmp_path, params=twice)
    with pytest.raises(ConfigError, match=r"parameters\[1\].key: 'tilt.wn_rps.0' is already"):
        load_tune(p)
    p = _specs(tmp_path)
    p.write_text(p.read_text().replace("name: small", "name: my fighter tune"))
    with pytest.raises(ConfigError, match=r"tune.yaml: name: 'my fighter tune' cannot name its"):
        load_tune(p)
    p = _specs(tmp_path, params=twice)
    with pytest.raises(ConfigError, match=r"parameters\[1\].key: 'tilt.wn_rps.0' is already"):
        load_tune(p)


THRESHOLD = {  # the SIVOR study's perception thresholds: 0.08 m/s², 3 °/s
    **{f"otolith_{a}": 0.08 for a in "xyz"},
    **{f"scc_{a}": 3.0 for a in "xyz"},
}


def _whole_rmse(result: dict) -> dict[str, float]:
    return {m["channel"]: m["rmse"] for m in result["metrics"] if m["segment"] == "whole"}


def _result(out, generation: int, candidate: str) -> dict:
    """A candidate's run on the (one) flight, as its generation's campaign recorded it."""
    run = f"f16-fighter-aggressive__{candidate}"
    return json.loads(
        (out / "evals" / f"g{generation:03d}" / "runs" / run / "result.json").read_text()
    )


def _tune_small(d):
    return d, tune(_specs(d), d / "out", workers=2, show_progress=False)


@pytest.fixture(scope="session")
def small(tmp_path_factory):
    return shared_once(tmp_path_factory, "tune-small", _tune_small)


def test_every_candidate_is_scored_from_its_campaign(small):
    d, r = small
    rows = list(csv.DictReader((r["out"] / "tune.csv").open()))
    # the start, then (maxiter + 1) populations of popsize × parameters, which scipy makes at
    # least 5 (2 × 2 here)
    assert len(rows) == r["evaluations"] == 1 + 2 * 5
    start = _whole_rmse(_result(r["out"], 0, "small-g000-c000"))
    for row in rows:
        res = _result(r["out"], int(row["generation"]), row["candidate"])
        assert res["status"] in ("ok", "collided", "halted")
        # the documented score, by hand: the mean over the six channels of the whole-flight
        # RMSE over the start's (at least the channel's perception threshold), plus
        # 10 + 10 × (bad frames / frames) for a candidate that collides, saturates or breaks a
        # joint limit
        mine = _whole_rmse(res)
        want = np.mean([mine[c] / max(start[c], THRESHOLD[c]) for c in THRESHOLD])
        p, n = res["platform"], res["summary"]["frames"]
        bad = min(n, max(p["collision_frames"], p["workspace_saturation_frames"]))
        bad = min(n, bad + p["limit_violations"] + p["park_to_neutral"]["collisions"])
        if bad:
            want += 10.0 + 10.0 * bad / n
        assert float(row["objective"]) == pytest.approx(want, rel=1e-12)
        assert (row["feasible"] == "True") == (bad == 0)
    assert float(rows[0]["objective"]) > INFEASIBLE  # the start itself hits the limits


def test_best_preset_flies_to_its_recorded_objective(small, tmp_path):
    d, r = small
    best = r["best"]
    camp = yaml.safe_load((d / "camp.yaml").read_text())
    camp.update({"mcas": [str(r["out"] / "best.yaml")], "duration_s": TUNE_S})
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(camp))
    res = run_campaign(tmp_path / "c.yaml", tmp_path / "o", workers=1, show_progress=False)
    start = _result(r["out"], 0, "small-g000-c000")
    again = objective(res.results, objective([start], None)["rmse"])
    assert again["score"] == best["objective"]


@pytest.mark.ray
def test_ray_executor_gives_the_same_search(tmp_path):
    pytest.importorskip("ray")
    spec = _specs(tmp_path, duration=3.0)
    data = yaml.safe_load(spec.read_text())
    data["optimizer"]["maxiter"] = 0  # the start and one population
    spec.write_text(yaml.safe_dump(data))
    a = tune(spec, tmp_path / "pool", workers=2, show_progress=False)
    b = tune(spec, tmp_path / "ray", executor="ray", show_progress=False)
    assert a["evaluations"] == b["evaluations"] == 1 + 3 * 2
    ta = (a["out"] / "tune.csv").read_text()
    assert ta == (b["out"] / "tune.csv").read_text()
