"""How many of an arm run's frames would need PyBullet's exact clearance query if the lever
bound skipped it where it can: replayed over the run's log.csv.

    .venv/bin/python scripts/collision_bound_replay.py LOG [--platform sivor]

The log's joints and its exact per-frame clearance stand in for the queries. From the last
queried frame, the clearance is at least its clearance less Σ lever·|Δq| (the platform's
`levers`); a frame is queried where that bound falls below the protection margin or below the
run's least clearance so far plus 1 mm, so the run's least clearance and every frame closer
than the margin stay exact. Prints the frames, the frames queried and both least clearances.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np
from platform_arg import load_or_say

from cosim.platforms.platform import Platform, joint_axes
from cosim.recorder import read_csv

EXACT_M = 0.001  # the least clearance is kept to this


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("log", help="an arm run's log.csv")
    ap.add_argument("--platform", default="sivor", help="the platform it flew on")
    args = ap.parse_args()
    spec = load_or_say(args.platform, "collision_bound_replay", "arm_rail")
    if spec is None:
        return 2
    platform = Platform(spec, 1.0 / 120.0, on_collision="continue")
    levers, margin_m = np.array(platform.levers), platform.protection_m
    platform.close()
    names = [a.column for a in joint_axes(spec)]
    cols = read_csv(args.log, [*names, "clearance_m"])
    q = np.column_stack([cols[n] for n in names])
    clearance_m = cols["clearance_m"]
    queried, least_m = 0, np.inf
    q_last, c_last = None, 0.0
    for k in range(len(clearance_m)):
        if q_last is not None:
            bound_m = c_last - float(levers @ np.abs(q[k] - q_last))
            if bound_m >= max(margin_m, least_m + EXACT_M):
                continue
        queried += 1
        q_last, c_last = q[k], float(clearance_m[k])
        least_m = min(least_m, c_last)
    n = len(clearance_m)
    print(
        f"frames {n}, queried {queried} ({100.0 * queried / n:.1f} %), least clearance "
        f"{least_m:.4f} m as queried, {float(clearance_m.min()):.4f} m every frame"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
