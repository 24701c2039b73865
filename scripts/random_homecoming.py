"""Drive a platform with random command sequences far outside its motion envelope, then command
neutral for 10 s, and count the sequences after which it is not back at neutral (1 mm, 1 mrad):
the envelope holding the cockpit where its way back is blocked, or a halt.

    .venv/bin/python scripts/random_homecoming.py sivor --seed 7 --sequences 80
    .venv/bin/python scripts/random_homecoming.py sivor --seed 7 --sequences 80 --no-joints-way

Each sequence: six commands (x, y, z uniform in ±3 m, roll, pitch, yaw in ±2 rad, the rail in
±3.5 m), each held 30–240 frames at 120 Hz. `--no-joints-way` never lets a held target go the
joints' way (block.py, HELD_S); `--ideal-joints` drops the servo.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from platform_arg import load_or_say  # noqa: E402

from cosim.platforms import build_platform  # noqa: E402
from cosim.signals import MotionCommand  # noqa: E402

DT = 1.0 / 120.0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("platform", help="platform name or folder")
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--sequences", type=int, default=80)
    ap.add_argument("--no-joints-way", action="store_true")
    ap.add_argument("--ideal-joints", action="store_true")
    args = ap.parse_args()
    spec = load_or_say(args.platform, "random_homecoming")
    if spec is None:
        return 2
    if args.ideal_joints:
        spec = dataclasses.replace(
            spec, pipeline=dataclasses.replace(spec.pipeline, servo_bandwidth_hz=0.0)
        )
    p = build_platform(spec, DT)
    if args.no_joints_way:
        p._held_limit = 10**9
    rng = np.random.default_rng(args.seed)
    zero = MotionCommand(np.zeros(3), np.zeros(3), 0.0)
    away = halted = 0
    for k in range(args.sequences):
        seq = [
            (
                MotionCommand(
                    rng.uniform(-3, 3, 3), rng.uniform(-2, 2, 3), float(rng.uniform(-3.5, 3.5))
                ),
                int(rng.integers(30, 241)),
            )
            for _ in range(6)
        ]
        p.reset(p.q_neutral)
        for c, n in [*seq, (zero, int(10.0 / DT))]:
            for _ in range(n):
                f = p.step(c)
        err = max(max(abs(x) for x in f.pose[:3]), max(abs(x) for x in f.pose[3:]))
        if err > 1e-3:
            away += 1
            halted += int(p.halted)
            print(f"sequence {k}: {err:.3f} from neutral, halted {p.halted}", flush=True)
    print(
        f"{away} of {args.sequences} not back at neutral ({halted} halted); "
        f"limit violations {p.limit_violations}, frames in contact {p.collisions}, "
        f"joint-space frames {p.joint_space_frames}"
    )
    p.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
