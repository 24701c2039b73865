"""`cosim replay`: run an MCA on a recorded flight, as seed 2 filters recorded flights.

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
from cosim.cueing import build_mca, load_preset
from cosim.frames import G0_MPS2
from cosim.outputs import versions
from cosim.perception import onset_delays, vestibular_columns
from cosim.pilot_station import gravity_B
from cosim.platforms.felt import FeltMotion, cockpit_R
from cosim.recorder import csv_chunks, read_csv, write_atomic
from cosim.signals import Cue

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
    return cols


def cues_from_log(cols: dict[str, np.ndarray]) -> tuple[list[Cue], float]:
    t = cols["t"]
    dt = float(np.median(np.diff(t)))
    f = np.stack([cols[f"ac_f{a}"] for a in "xyz"], axis=1)
    w = np.stack([cols[f"ac_{a}"] for a in "pqr"], axis=1)
    wd = np.gradient(w, dt, axis=0)
    roll, pitch = np.radians(cols["roll_deg"]), np.radians(cols["pitch_deg"])
    cues = [Cue(f[i], w[i], wd[i], gravity_B(roll[i], pitch[i], G0_MPS2)) for i in range(len(t))]
    return cues, dt


def replay(log_path: str | Path, platform: str, mca: str, out_dir: str | Path) -> Path:
    cols = read_log(log_path)
    params = load_preset(platform, mca)
    cues, dt = cues_from_log(cols)
    m = build_mca(params, dt)
    felt = FeltMotion(dt)
    cmd = m.reset(cues[0])
    felt.reset(cmd.pos_I_m, cockpit_R(cmd.euler_rad))
    n = len(cues)
    sim = np.zeros((n, 6))
    cmds = np.zeros((n, 7))
    for i, c in enumerate(cues):
        cmd = m.step(c)
        f, w = felt.step(cmd.pos_I_m, cockpit_R(cmd.euler_rad))
        sim[i] = np.r_[f, w]
        cmds[i] = np.r_[cmd.pos_I_m, cmd.euler_rad, cmd.rail_m]
    out_cols = dict(cols)
    for j, name in enumerate(("sim_fx", "sim_fy", "sim_fz", "sim_p", "sim_q", "sim_r")):
        out_cols[name] = sim[:, j]
    for j, name in enumerate(
        ("cmd_x_m", "cmd_y_m", "cmd_z_m", "cmd_roll_rad", "cmd_pitch_rad", "cmd_yaw_rad", "rail_m")
    ):
        out_cols[name] = cmds[:, j]
    vest = vestibular_columns(out_cols, dt)
    for side in ("ac", "sim"):
        for a in ("fx", "fy", "fz", "p", "q", "r"):
            out_cols[f"vest_{side}_{a}"] = vest[f"vest_{side}_{a}"]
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
