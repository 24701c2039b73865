"""Cost of one platform frame (limiter + IK + kinematic update + collision query) against one
JSBSim F-16 step, measured in the same process. Reports µs per frame and their ratio.

    .venv/bin/python scripts/bench_platform.py [--frames N]
"""

from __future__ import annotations

import argparse
import math
import platform as _pf
import time

import numpy as np

from cosim.aircraft import Aircraft, load_config
from cosim.platforms import load_platform
from cosim.platforms.platform import Platform
from cosim.signals import MotionCommand


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=3000)
    n = ap.parse_args().frames
    dt = 1 / 120
    ac = Aircraft(load_config("f16"), dt)
    t0 = time.perf_counter()
    for _ in range(n):
        ac.fdm.run()
    jsb = (time.perf_counter() - t0) / n
    p = Platform(load_platform("sivor"), dt)
    p.reset(p.q_neutral)
    cmds = [
        MotionCommand(
            np.array(
                [
                    0.3 * math.sin(0.5 * k * dt),
                    0.2 * math.sin(0.3 * k * dt),
                    0.1 * math.sin(0.7 * k * dt),
                ]
            ),
            np.array(
                [
                    0.1 * math.sin(0.4 * k * dt),
                    0.15 * math.sin(0.2 * k * dt),
                    0.1 * math.sin(0.25 * k * dt),
                ]
            ),
            0.5 * math.sin(0.1 * k * dt),
        )
        for k in range(n)
    ]
    stages = {"ik": 0.0, "limiter": 0.0, "kinematic update": 0.0, "collision query": 0.0}
    t_all = time.perf_counter()
    for c in cmds:
        a = time.perf_counter()
        q_t, _ = p.reachable(c, p.q_last_target)
        p.q_last_target = q_t
        b = time.perf_counter()
        q = p.limiter.step(q_t)
        d = time.perf_counter()
        p.bullet.set_joints(q)
        e = time.perf_counter()
        p.bullet.contact()
        f = time.perf_counter()
        stages["ik"] += b - a
        stages["limiter"] += d - b
        stages["kinematic update"] += e - d
        stages["collision query"] += f - e
    total = (time.perf_counter() - t_all) / n
    t1 = time.perf_counter()
    for c in cmds:
        p.step(c)
    step = (time.perf_counter() - t1) / n
    print(f"machine: {_pf.processor() or _pf.machine()}, python {_pf.python_version()}")
    print(f"JSBSim f16 run(): {jsb * 1e6:8.1f} us/frame")
    for k, v in stages.items():
        print(f"  {k:18s} {v / n * 1e6:8.1f} us/frame")
    print(f"platform stages:  {total * 1e6:8.1f} us/frame ({total / jsb:.2f} x JSBSim)")
    print(
        f"Platform.step():  {step * 1e6:8.1f} us/frame ({step / jsb:.2f} x JSBSim, "
        f"{dt / step:.0f} x real time at 120 Hz)"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
