"""`cosim tune`: search an MCA preset's parameters that minimize a campaign's masked RMSE,
subject to no collision and no limit hit.

A tune spec names a campaign (its flights, platform and rates), the preset to start from, the
parameters to search (dotted keys into the preset's YAML, with bounds) and the optimizer (scipy's
differential evolution, which evaluates a whole population at once). Each population is one
campaign of candidate presets through the campaign executor (a process pool or Ray), so a search
runs wherever campaigns run. The objective of a candidate: the mean over flights and the six
vestibular channels of its whole-flight masked RMSE relative to the start preset's (at least the
channel's perception threshold); a candidate
whose runs collide, hit the workspace limits, break a joint limit or fail is infeasible and
scores INFEASIBLE plus its share of bad frames. Outputs in DIR: `tune.csv` (every evaluation),
`best.yaml` (the best feasible preset, or the best one if none is), `evals/` (each population's
campaign, resumable), `candidates/`.
"""

from __future__ import annotations

import copy
import csv
import io
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import numpy as np
import yaml

from cosim import config, resources
from cosim.campaign.spec import MAX_NAME, RUN_NAME
from cosim.config import ConfigError, num
from cosim.cueing import load_preset, preset_path
from cosim.jobs.campaign import check_executor, load_spec, run_campaign
from cosim.metrics import CHANNELS
from cosim.recorder import write_atomic
from cosim.run import COMPLETED

INFEASIBLE = 10.0  # added to the objective of a candidate that collides, saturates or fails


@dataclass(frozen=True)
class Parameter:
    key: str  # dotted path into the preset, list items by index: translational.wn_rps.0
    lower: float
    upper: float


@dataclass(frozen=True)
class Optimizer:
    method: Literal["differential_evolution"] = "differential_evolution"
    popsize: int = num(5, 1, 200)  # population = popsize × number of parameters (scipy)
    maxiter: int = num(3, 0, 1000)  # generations after the first population
    seed: int = num(0, 0, 2**31 - 1)


@dataclass(frozen=True)
class TuneSpec:
    name: str
    campaign: str  # a campaign spec, relative to the tune spec
    preset: str  # the campaign platform's preset to start from
    parameters: tuple[Parameter, ...] = ()
    duration_s: float | None = num(None, 0.0, 36000.0, open_lo=True)  # cap per flight
    optimizer: Optimizer = field(default_factory=Optimizer)


def _leaves(data, prefix: str = "") -> dict[str, float]:
    """Every numeric leaf of a preset, by dotted key."""
    out: dict[str, float] = {}
    items = data.items() if isinstance(data, dict) else enumerate(data)
    for k, v in items:
        key = f"{prefix}{k}"
        if isinstance(v, (dict, list)):
            out.update(_leaves(v, key + "."))
        elif isinstance(v, (int, float)) and not isinstance(v, bool):
            out[key] = float(v)
    return out


def _set(data, key: str, value: float) -> None:
    parts = key.split(".")
    node = data
    for p in parts[:-1]:
        node = node[int(p)] if isinstance(node, list) else node[p]
    last = parts[-1]
    if isinstance(node, list):
        node[int(last)] = value
    else:
        node[last] = value


@dataclass
class Tune:
    spec: TuneSpec
    source: Path
    campaign: dict  # the campaign spec's data
    preset: dict  # the start preset's data
    preset_path: Path

    def candidate(self, x: np.ndarray, name: str) -> dict:
        d = copy.deepcopy(self.preset)
        for p, v in zip(self.spec.parameters, x):
            _set(d, p.key, float(v))
        d["name"] = name
        return d


def load_tune(path: str | Path) -> Tune:

    path = resources.find("tunes", path)
    spec = config.load(TuneSpec, path)
    # its candidates are MCAs named <name>-gGGG-cCCC: run-folder names
    if not RUN_NAME.fullmatch(spec.name) or len(spec.name) > MAX_NAME - len("-g000-c000"):
        raise ConfigError(
            f"{path}: name: {spec.name[:60]!r} cannot name its candidates: allowed up to "
            f"{MAX_NAME - 10} letters, digits and . _ - + (starting with a letter or digit)"
        )
    if resources.is_path(spec.campaign):  # relative to the tune file
        camp_path = (path.parent / spec.campaign).resolve()
        if not camp_path.exists():
            raise ConfigError(f"{path}: campaign: no such file {camp_path}")
    else:
        try:
            camp_path = resources.find("campaigns", spec.campaign)
        except ConfigError as e:
            raise ConfigError(f"{path}: campaign: {e}") from None
    camp = load_spec(camp_path)
    ppath = preset_path(camp.platform, spec.preset)
    preset = config.load_yaml(ppath)
    params_cls = type(load_preset(camp.platform, spec.preset))  # a valid start, and its kind
    if not spec.parameters:
        raise ConfigError(f"{path}: parameters: a search needs at least one parameter")
    leaves = _leaves(preset)
    seen: dict[str, int] = {}
    for i, p in enumerate(spec.parameters):
        if p.key in seen:  # one dimension searched twice: the last value would silently win
            raise ConfigError(
                f"{path}: parameters[{i}].key: '{p.key}' is already parameters[{seen[p.key]}]; "
                "allowed once"
            )
        seen[p.key] = i
        if p.key not in leaves:
            raise ConfigError(
                f"{path}: parameters[{i}].key: '{p.key}' is not a number in {ppath}, "
                f"allowed: {', '.join(leaves)}"
            )
        if not (p.lower < p.upper):
            raise ConfigError(
                f"{path}: parameters[{i}]: lower {p.lower} must be below upper {p.upper}"
            )
    t = Tune(spec, path, config.load_yaml(camp_path), preset, ppath)
    # both bounds must make a valid preset (the preset's own ranges), before any flying
    for i, p in enumerate(spec.parameters):
        for bound in (p.lower, p.upper):
            d = copy.deepcopy(preset)
            _set(d, p.key, bound)
            try:
                config.build(params_cls, d, str(ppath))
            except (ConfigError, ValueError) as e:
                raise ConfigError(f"{path}: parameters[{i}]: bound {bound}: {e}") from None
    return t


def objective(results: list[dict], base: dict[tuple[str, str], float] | None) -> dict:
    """A candidate's score from its runs' results (one per flight)."""
    rmse: dict[tuple[str, str], float] = {}
    bad = frames = 0
    failed = False
    for r in results:
        if r.get("status") not in COMPLETED:  # a collision is scored below, not a failure
            failed = True
            continue
        for m in r["metrics"]:
            if m["segment"] == "whole":
                rmse[(r["flight"], m["channel"])] = m["rmse"]
        p = r["platform"]
        n = r["summary"]["frames"]
        frames += n
        hit = max(p["collision_frames"], p["workspace_saturation_frames"])
        # a collision on the move from park makes the run invalid: each pose that touched counts
        park_hits = (p.get("park_to_neutral") or {}).get("collisions", 0)
        bad += min(n, hit + p["limit_violations"] + park_hits)

    ref = base or {k: 1.0 for k in rmse}
    # relative to the start's RMSE, which is taken as at least the perception threshold
    rel = [v / max(ref[k], CHANNELS[k[1]][3]) for k, v in rmse.items() if k in ref]
    score = float(np.mean(rel)) if rel and not failed else math.inf
    feasible = not failed and bad == 0
    if not feasible and math.isfinite(score):
        score += INFEASIBLE + INFEASIBLE * bad / max(frames, 1)
    elif failed:
        score = 100.0 * INFEASIBLE
    return {"score": score, "feasible": feasible, "bad_frames": bad, "rmse": rmse}


def tune(
    path: str | Path,
    out_dir: str | Path,
    workers: int | None = None,
    executor: str = "process",
    address: str | None = None,
    show_progress: bool = True,
) -> dict:
    from scipy.optimize import differential_evolution

    t = load_tune(path)
    check_executor(executor, address)
    out = Path(out_dir)
    (out / "candidates").mkdir(parents=True, exist_ok=True)
    rows: list[dict] = []
    state: dict = {"base": None, "gen": 0, "failed_runs": []}

    def evaluate(X: np.ndarray) -> np.ndarray:
        """One population (columns of X) as one campaign."""
        gen = state["gen"]
        names, paths = [], []
        for j in range(X.shape[1]):
            name = f"{t.spec.name}-g{gen:03d}-c{j:03d}"
            p = out / "candidates" / f"{name}.yaml"
            write_atomic(p, yaml.safe_dump(t.candidate(X[:, j], name), sort_keys=False))
            names.append(name)
            paths.append(str(p.resolve()))
        camp = dict(t.campaign, mcas=paths, figures=False, name=f"{t.spec.name}-g{gen:03d}")
        if t.spec.duration_s is not None:
            camp["duration_s"] = t.spec.duration_s
        spec_path = out / "evals" / f"g{gen:03d}.yaml"
        write_atomic(spec_path, yaml.safe_dump(camp, sort_keys=False))
        res = run_campaign(
            spec_path,
            out / "evals" / f"g{gen:03d}",
            workers=workers,
            executor=executor,
            address=address,
            show_progress=show_progress,
        )
        state["failed_runs"] += res.failed
        by_mca: dict[str, list[dict]] = {}
        for r in res.results:
            by_mca.setdefault(r["mca"], []).append(r)
        scores = np.empty(X.shape[1])
        for j, name in enumerate(names):
            ev = objective(by_mca.get(name, []), state["base"])
            if state["base"] is None:  # the start preset: what every candidate is relative to
                state["base"] = ev["rmse"]
                ev = objective(by_mca.get(name, []), state["base"])
            scores[j] = ev["score"]
            rows.append(
                {
                    "eval": len(rows),
                    "generation": gen,
                    "candidate": name,
                    **{p.key: float(v) for p, v in zip(t.spec.parameters, X[:, j])},
                    "objective": ev["score"],
                    "feasible": ev["feasible"],
                    "bad_frames": ev["bad_frames"],
                }
            )
        state["gen"] += 1
        _write_table(out, t, rows)
        return scores

    x0 = np.array([_leaves(t.preset)[p.key] for p in t.spec.parameters])
    lo = np.array([p.lower for p in t.spec.parameters])
    hi = np.array([p.upper for p in t.spec.parameters])
    x0c = np.clip(x0, lo, hi)
    evaluate(x0c[:, None])  # generation 0: the start, the reference of the objective
    o = t.spec.optimizer
    res = differential_evolution(
        evaluate,  # vectorized: X is (parameters, population)
        list(zip(lo, hi)),
        popsize=o.popsize,
        maxiter=o.maxiter,
        seed=o.seed,
        x0=x0c,
        vectorized=True,
        updating="deferred",
        polish=False,
    )
    feasible = [r for r in rows if r["feasible"]]
    best = min(feasible or rows, key=lambda r: r["objective"])
    x_best = np.array([best[p.key] for p in t.spec.parameters])
    preset = t.candidate(x_best, t.spec.name)
    preset["description"] = (
        f"tuned by cosim tune from {t.spec.preset} on {t.spec.campaign}: objective "
        f"{best['objective']:.6g} ({'feasible' if best['feasible'] else 'NOT feasible'})"
    )
    write_atomic(out / "best.yaml", yaml.safe_dump(preset, sort_keys=False))
    return {
        "evaluations": len(rows),
        "best": best,
        "start": rows[0],
        "feasible": bool(feasible),
        "failed_runs": state["failed_runs"],  # runs that did not fly to their end
        "optimizer_message": str(res.message),
        "out": out,
    }


def _write_table(out: Path, t: Tune, rows: list[dict]) -> None:
    buf = io.StringIO()
    cols = ["eval", "generation", "candidate", *(p.key for p in t.spec.parameters)]
    cols += ["objective", "feasible", "bad_frames"]
    w = csv.DictWriter(buf, fieldnames=cols, lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: repr(v) if isinstance(v, float) else v for k, v in r.items()})
    write_atomic(out / "tune.csv", buf.getvalue())
