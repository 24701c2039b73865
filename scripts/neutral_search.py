"""Search the arm's neutral eye position for the largest motion envelope with the wrist off its
singularity (cosim/platforms/neutral.py), and print the best candidates, the platform.yaml's own
neutral and their margins.

    .venv/bin/python scripts/neutral_search.py sivor
    .venv/bin/python scripts/neutral_search.py sivor --box-m 0.3 0.6 0.3 --box-deg 30 20 10

The required box defaults to the one the MPC asked for before it was fitted to this envelope
(platforms/sivor/mpc.yaml); with the grid below the search takes about 2.5 min on 2 cores.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from platform_arg import load_or_say  # noqa: E402

from cosim.platforms.neutral import AXES, REQUIRED_BOX, Box, Candidate, evaluate, search  # noqa: E402


def _row(c: Candidate) -> str:
    if c.why:
        return f"{c.eye_m}  does not count: {c.why}"
    m = c.margins
    cells = " ".join(f"{a} +{m['+' + a]:g}/-{m['-' + a]:g}" for a in AXES)
    return (
        f"{c.eye_m}  score {c.score:.3f}  A1..A6 {list(c.q_neutral_deg)}  {cells}  "
        f"neutral {m['clearance_m']:.3f} m clear, box share {c.box_share:.3f}"
    )


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("platform", help="platform name or folder")
    req = REQUIRED_BOX
    ap.add_argument("--rail-m", type=float, default=req.rail_m, help="the box's rail half-width")
    ap.add_argument("--box-m", type=float, nargs=3, default=req.xyz_m, help="x y z")
    ap.add_argument("--box-deg", type=float, nargs=3, default=req.rpy_deg, help="roll pitch yaw")
    ap.add_argument("--top", type=int, default=5, help="how many of the best to print")
    args = ap.parse_args()
    spec = load_or_say(args.platform, "neutral_search", "arm_rail")
    if spec is None:
        return 2
    box = Box(args.rail_m, tuple(args.box_m), tuple(args.box_deg))
    print(f"wrist margin {spec.safety.wrist_margin_deg}°, box {box}")
    found = search(spec, box)
    print(f"{len(found)} candidates scored with the box, the best first:")
    for c in found[: args.top]:
        print("  " + _row(c))
    print("platform.yaml's neutral:")
    print("  " + _row(evaluate(spec, tuple(spec.neutral.eye_m), box)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
