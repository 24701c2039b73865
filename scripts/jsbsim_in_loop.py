"""JSBSim's own step (`fdm.run()`) timed inside cosim's loop, without the motion chain and with
it, against JSBSim alone on the same pilot inputs; all in one process, `--reps` times.

    .venv/bin/python scripts/jsbsim_in_loop.py [--duration S] [--reps N] [--sweep-kb K ...]

The first `--duration` seconds of the aggressive fighter flight: once with no MCA and no
platform (the pilot, the aircraft adapter and the recorder), once with the tuned washout on the
SIVOR arm. What differs between the two is only what runs between two JSBSim steps.

With `--sweep-kb`, the loop without the motion chain flies again once per size given, with a
task between two JSBSim steps that only reads a buffer of that many KiB (one sum over it): no
arithmetic of the chain's, only its memory traffic. Where the machine has no hardware
counters (a VM), this is the way to see whether the step slows because its data was evicted
from the caches.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from cosim.jobs.bench import _jsbsim_alone
from cosim.run import Run, RunSpec
from cosim.scheduler import Task

WARMUP_FRAMES = 10  # the first steps pay for first-touch memory


class _TimedFDM:
    """The FGFDMExec, its run() timed; everything else passed through."""

    def __init__(self, fdm) -> None:
        self._fdm, self.s = fdm, []

    def run(self) -> bool:
        t = time.perf_counter()
        ok = self._fdm.run()
        self.s.append(time.perf_counter() - t)
        return ok

    def __getattr__(self, name):
        return getattr(self._fdm, name)


def _in_loop(mca: str | None, platform: str | None, duration_s: float, sweep_kb: int = 0):
    spec = RunSpec(
        "f16",
        plan="fighter",
        profile="aggressive",
        mca=mca,
        platform=platform,
        duration_s=duration_s,
    )
    run = Run(spec)
    timed = _TimedFDM(run.aircraft.fdm)
    run.aircraft.fdm = timed
    if sweep_kb:
        buf = np.ones(sweep_kb * 128)  # 8-byte floats
        run.add_task(Task("sweep", spec.base_hz, lambda k: buf.sum()))
    res = run.execute()
    if run.platform is not None:
        run.platform.close()
    return 1e6 * np.array(timed.s[WARMUP_FRAMES:]), res


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=60.0)
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--sweep-kb", type=int, nargs="*", default=[])
    a = ap.parse_args()
    print("fdm.run() in µs a frame: alone | in the loop, no motion chain | with the arm + washout")
    for _ in range(a.reps):
        bare, _ = _in_loop(None, None, a.duration)
        full, res = _in_loop("tuned", "sivor", a.duration)
        alone = 1e6 * _jsbsim_alone(res.recorder.columns(), "f16")
        print(
            f"{alone:6.1f} | median {np.median(bare):5.1f} mean {bare.mean():5.1f} | "
            f"median {np.median(full):5.1f} mean {full.mean():5.1f}"
        )
        for kb in a.sweep_kb:
            swept, _ = _in_loop(None, None, a.duration, kb)
            print(f"  no motion chain, {kb} KiB read between steps: median {np.median(swept):5.1f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
