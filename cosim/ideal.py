"""The ideal platform: what a motion cueing algorithm's own commands would make the pilot feel
on a platform with no limits and no delay (the commanded pose itself), from a recorded flight's
aircraft cues. `cosim replay` writes it out; each campaign run is set beside it, so the report
can say what the real platform cost.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from cosim.cueing import build_mca, capabilities
from cosim.frames import G0_MPS2
from cosim.perception import vestibular_columns
from cosim.pilot_station import gravity_B
from cosim.platforms.felt import FeltMotion, cockpit_R
from cosim.recorder import column_names
from cosim.run import log_columns
from cosim.signals import Cue

SIM = ("sim_fx", "sim_fy", "sim_fz", "sim_p", "sim_q", "sim_r")
CMD = (
    "cmd_x_m",
    "cmd_y_m",
    "cmd_z_m",
    "cmd_roll_rad",
    "cmd_pitch_rad",
    "cmd_yaw_rad",
    "cmd_rail_m",
)
# what a run records without a platform: the aircraft's and the pilot's columns. A log's
# platform columns (joints, clearance, the real platform's command and pose) are another MCA's
# on another platform, so they are not carried into the ideal platform's log.
AIRCRAFT_COLUMNS = tuple(column_names(log_columns(None)))


def cues_from_log(cols: Mapping[str, np.ndarray]) -> tuple[list[Cue], float]:
    """The aircraft's cues of a log (ac_f*, ac_p/q/r, pitch_deg, roll_deg) and its time step."""
    t = cols["t"]
    dt = float(np.median(np.diff(t)))
    f = np.stack([cols[f"ac_f{a}"] for a in "xyz"], axis=1)
    w = np.stack([cols[f"ac_{a}"] for a in "pqr"], axis=1)
    wd = np.gradient(w, dt, axis=0)
    roll, pitch = np.radians(cols["roll_deg"]), np.radians(cols["pitch_deg"])
    cues = [Cue(f[i], w[i], wd[i], gravity_B(roll[i], pitch[i], G0_MPS2)) for i in range(len(t))]
    return cues, dt


def ideal_platform(cols: Mapping[str, np.ndarray], params) -> tuple[dict[str, np.ndarray], object]:
    """The log's aircraft columns (AIRCRAFT_COLUMNS) with sim_*, cmd_*, rail_m and vest_* of the
    MCA `params` on the ideal platform, and the MCA block (its saturation count, its cue
    events). On the ideal platform the rail is where the MCA puts it: rail_m = cmd_rail_m."""
    cues, dt = cues_from_log(cols)
    m = build_mca(params, dt)
    if "needs_future" in capabilities(params):
        m.set_future([cues[0]] + cues)  # the reset's cue, then each frame's: no delay here
    felt = FeltMotion(dt)
    cmd = m.reset(cues[0])
    felt.reset(cmd.pos_I_m, cockpit_R(cmd.euler_rad))
    n = len(cues)
    sim = np.zeros((n, 6))
    cmds = np.zeros((n, 7))
    for i, c in enumerate(cues):
        cmd = m.step(c)
        f, w = felt.step(cmd.pos_I_m, cockpit_R(cmd.euler_rad))
        sim[i, :3], sim[i, 3:] = f, w
        cmds[i, :3], cmds[i, 3:6], cmds[i, 6] = cmd.pos_I_m, cmd.euler_rad, cmd.rail_m
    out = {k: cols[k] for k in AIRCRAFT_COLUMNS if k in cols}
    for j, name in enumerate(SIM):
        out[name] = sim[:, j]
    for j, name in enumerate(CMD):
        out[name] = cmds[:, j]
    out["rail_m"] = cmds[:, 6]
    out.update(vestibular_columns(out, dt))
    return out, m
