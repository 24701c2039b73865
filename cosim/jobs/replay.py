"""`cosim replay`: run an MCA on a recorded flight, as the SIVOR study filters recorded flights.

Reads the aircraft's cues from a log (ac_f*, ac_p/q/r, pitch_deg, roll_deg), steps the MCA on
them, and computes what an ideal platform (no limits, no delay: the commanded pose itself) would
make the pilot feel, then the vestibular outputs of both. Writes the log with sim_* and vest_*
columns, the MCA's commands (cmd_*), and summary.json.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from cosim import config
from cosim.config import ConfigError
from cosim.cueing import load_preset
from cosim.ideal import ideal_platform
from cosim.outputs import versions
from cosim.perception import onset_delays
from cosim.recorder import csv_chunks, read_csv, write_atomic

MIN_STEP_S, MAX_STEP_S = 1 / 2000, 1 / 10  # the rates a run may have (RunSpec.base_hz)
STEP_TOLERANCE = 0.01  # of the median step: what the recorded times' rounding could make

NEEDED = ["t", "ac_fx", "ac_fy", "ac_fz", "ac_p", "ac_q", "ac_r", "pitch_deg", "roll_deg"]


def read_log(path: str | Path) -> dict[str, np.ndarray]:
    path = Path(path)
    try:
        cols = read_csv(path)
    except (OSError, IndexError, ValueError) as e:
        raise ConfigError(f"{path}: cannot read as a cosim log: {e}") from None
    missing = [c for c in NEEDED if c not in cols]
    if missing:
        raise ConfigError(
            f"{path}: missing columns {', '.join(missing)} (a cosim log.csv has them)"
        )
    for c in NEEDED:
        if cols[c].dtype.kind != "f" or not np.all(np.isfinite(cols[c])):
            raise ConfigError(f"{path}: column {c}: must hold finite numbers")
    t = cols["t"]
    if len(t) < 3 or np.any(np.diff(t) <= 0):
        raise ConfigError(f"{path}: column t: needs at least 3 rows, strictly increasing")
    steps = np.diff(t)
    dt = float(np.median(steps))
    if not MIN_STEP_S <= dt <= MAX_STEP_S:
        raise ConfigError(
            f"{path}: column t: a step of {dt:g} s; allowed {MIN_STEP_S:g} to {MAX_STEP_S:g} s "
            f"({1 / MAX_STEP_S:g} to {1 / MIN_STEP_S:g} Hz)"
        )
    k = int(np.argmax(np.abs(steps - dt)))
    if abs(steps[k] - dt) > STEP_TOLERANCE * dt:
        raise ConfigError(
            f"{path}: column t: uneven steps (the MCA runs at one rate): row {k + 2} comes "
            f"{steps[k]:g} s after the one before, the median step is {dt:g} s (allowed "
            f"±{STEP_TOLERANCE:.0%})"
        )
    return cols


def replay(log_path: str | Path, platform: str, mca: str, out_dir: str | Path) -> Path:
    cols = read_log(log_path)
    params = load_preset(platform, mca)
    out_cols, m = ideal_platform(cols, params)
    dt = float(np.median(np.diff(cols["t"])))
    n = len(cols["t"])
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    write_atomic(out / "log.csv", _csv(out_cols))
    summary = {
        "source_log": str(log_path),
        "mca": params.name,
        "platform": platform,
        "platform_model": "ideal (the commanded pose, no limits, no delay)",
        "frames": n,
        "duration_s": float(cols["t"][-1] - cols["t"][0] + dt),
        "mca_saturated_frames": int(getattr(m, "saturated", 0)),
        "perception_onsets": onset_delays(out_cols, dt),
        "cue_events": [e.__dict__ for e in getattr(m, "events", [])][:1000],
        "versions": versions(),
        "config_hash": config.config_hash(params),
    }
    write_atomic(out / "summary.json", json.dumps(summary, indent=2) + "\n")
    return out


def _csv(cols: dict[str, np.ndarray]) -> str:

    return "".join(csv_chunks(cols))
