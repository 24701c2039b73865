"""What a run leaves behind: log.csv (recorded columns plus the vestibular ones, DESIGN_ORDER's
columns first), summary.json, and the run's own figures (its flight path, the platform's
least-clearance snapshot). Called by the jobs after the loop: the loop itself writes nothing.
"""

from __future__ import annotations

import json
import platform as _platform
import sys
from pathlib import Path

import jsbsim
import numpy as np
import scipy

import cosim
from cosim import config
from cosim.perception import vestibular_columns
from cosim.pilots.stats import segment_stats
from cosim.recorder import csv_chunks, write_atomic, write_atomic_chunks
from cosim.report import plot_flight_path
from cosim.run import VEST_COLUMNS, Run, RunResult, run_hash, run_status


def versions() -> dict[str, str]:
    import control  # imported by the filters already (cosim.lti)

    return {
        "cosim": cosim.__version__,
        "jsbsim": jsbsim.__version__,
        "numpy": np.__version__,
        "scipy": scipy.__version__,
        "control": control.__version__,
        "python": sys.version.split()[0],
        "platform": _platform.platform(),
    }


def summary(result: RunResult) -> dict:
    spec = result.spec
    status, reason = run_status(result)
    return {
        "status": status,
        "status_reason": reason,
        "aircraft": result.aircraft.name,
        "jsbsim_model": result.aircraft.model,
        "flight": {"plan": spec.plan or "hands-off", "profile": spec.profile},
        "plan_completed": result.plan_completed,
        "mca": spec.mca,
        "platform": spec.platform,
        "seed": spec.seed,
        "duration_s": result.duration_s,
        "frames": result.frames,
        "recorded_rows": len(result.recorder),
        "collisions": None if result.platform is None else result.platform["collisions"],
        "min_clearance_m": None if result.platform is None else result.platform["min_clearance_m"],
        "workspace_saturation": None
        if result.platform is None
        else {
            "platform_frames": result.platform["workspace_saturation_frames"],
            "mca_frames": result.platform["mca_saturation_frames"],
        },
        "platform_detail": result.platform,
        "error": result.error,
        "versions": versions(),
        "config_hash": run_hash(spec),
        "spec": config.to_plain(spec),
        "maneuvers": segment_stats(result.recorder.columns()) if len(result.recorder) else [],
        "realtime": result.stats.summary(),
    }


def _title(result: RunResult) -> str:
    spec = result.spec
    return f"{result.aircraft.name}: {spec.plan} plan, {spec.profile}, seed {spec.seed}"


def log_table(result: RunResult) -> dict[str, np.ndarray]:
    """log.csv's columns: the recorded ones plus vest_*, DESIGN_ORDER's first."""
    cols = result.recorder.columns()
    if "sim_fx" in cols and len(cols["t"]) > 1:
        cols.update(vestibular_columns(cols, 1.0 / result.spec.record_hz))
    first = [n for n in DESIGN_ORDER if n in cols]
    return {n: cols[n] for n in first + [n for n in cols if n not in first]}


DESIGN_ORDER = (
    ["t", "segment", "ac_fx", "ac_fy", "ac_fz", "ac_p", "ac_q", "ac_r"]
    + ["sim_fx", "sim_fy", "sim_fz", "sim_p", "sim_q", "sim_r"]
    + VEST_COLUMNS
    + [
        "alt_m",
        "heading_deg",
        "pitch_deg",
        "roll_deg",
        "nz_g",
        "rail_m",
        "collision",
        "clearance_m",
    ]
)


def write_outputs(
    result: RunResult, out_dir: str | Path, run: Run | None = None, figures: bool = True
) -> Path:
    """log.csv, summary.json, the least-clearance picture and (with `figures`, on a plan) the
    flight path figure; a campaign with `figures: false` draws no figure."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    result.log = log_table(result)
    write_atomic_chunks(out / "log.csv", csv_chunks(result.log))
    if figures and result.spec.plan is not None and len(result.recorder):
        plot_flight_path(result.recorder, out / "flight_path.png", title=_title(result))
    if run is not None and run.platform is not None:
        run.platform.snapshot_least_clearance(out / "least_clearance.png")
    write_atomic(out / "summary.json", json.dumps(summary(result), indent=2) + "\n")
    return out
