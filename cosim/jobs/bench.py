"""`cosim bench`: what the co-simulation costs on top of JSBSim, measured in one process.

On one flight (by default the fighter plan, aggressive, MCA tuned, platform sivor; any
aircraft, plan, profile, MCA and platform by BenchFlight): the full chain as a run flies it;
then JSBSim alone, replaying the same pilot inputs; their ratio; the same flight again with a
timer around every stage (each stage's own time); the same flight with the MPC when the
platform has an `mpc` preset (its QP solve times, median and p99, and the loop's speed); peak
memory; what the compiled kernels cost a fresh process (numba's import, the kernels compiled,
and read from numba's cache), apart from the steady state; and campaign throughput (runs per
minute) on 1 worker and on all cores, on the default campaign or the one named (or its short
version); and a short tune (the shipped tune's start and first population, its flights capped
like the campaign's) on all cores. Figures are ratios measured in the same run: machines are
noisy.
"""

from __future__ import annotations

import dataclasses
import gc
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import yaml

from cosim import config, resources
from cosim.aircraft import Aircraft, load_config
from cosim.campaign.spec import load_spec
from cosim.cueing import list_presets
from cosim.jobs.campaign import run_campaign
from cosim.jobs.tune import load_tune, tune
from cosim.recorder import write_atomic
from cosim.run import Run, RunSpec
from cosim.signals import Controls


class BenchError(RuntimeError):
    """A measurement the bench cannot make: a run of a timed campaign or tune failed (a
    failed run ends at once, so counting it would report a throughput nothing achieved)."""


def _check_flown(what: str, failed: list[dict], total: int) -> None:
    if failed:
        first = failed[0]
        raise BenchError(
            f"{what}: {len(failed)} of {total} runs failed (first: {first.get('run')}: "
            f"{first.get('error') or first.get('status')}); nothing is timed from failed runs"
        )


class _Stage:
    """A stage's own wall time: what the callables it wraps take, less what the timed callables
    they call take (another stage's, or the same one's), so that no µs is counted twice and the
    stages add up to the frame."""

    def __init__(self, active: list[float], clock: Callable[[], float] = time.perf_counter) -> None:
        self.s, self.n = 0.0, 0
        self.active = active  # per timed call in progress, its timed callees' time so far
        self.clock = clock

    def wrap(self, fn: Callable) -> Callable:
        def timed(*a, **k):
            t = self.clock()
            self.active.append(0.0)
            try:
                return fn(*a, **k)
            finally:
                took = self.clock() - t
                self.s += took - self.active.pop()
                self.n += 1
                if self.active:
                    self.active[-1] += took

        return timed


@dataclasses.dataclass(frozen=True)
class BenchFlight:
    """What the bench flies and which campaign it times."""

    aircraft: str = "f16"
    plan: str = "fighter"
    profile: str = "aggressive"
    mca: str = "tuned"
    platform: str = "sivor"
    campaign: str = "fighter-washout"
    tune: str = "fighter-baseline"  # NO_TUNE: none timed

    def label(self) -> str:
        return (
            f"{self.aircraft} {self.plan} {self.profile}, MCA {self.mca}, platform {self.platform}"
        )


def _bench_run(duration_s: float | None, flight: BenchFlight, mca: str | None = None) -> Run:
    return Run(
        RunSpec(
            flight.aircraft,
            plan=flight.plan,
            profile=flight.profile,
            mca=mca or flight.mca,
            platform=flight.platform,
            duration_s=duration_s,
        )
    )


def _flown(run: Run):
    """The run flown: its result and its wall time (s)."""
    t0 = time.perf_counter()
    res = run.execute()
    wall = time.perf_counter() - t0
    run.platform.close()
    return res, wall


def _instrumented_run(duration_s: float | None, flight: BenchFlight, mca: str | None = None):
    """The flight with a timer on every stage: the run, its result, its wall time and the
    stages' timers."""
    run = _bench_run(duration_s, flight, mca)
    p = run.platform
    active: list[float] = []
    timers: dict[str, _Stage] = {}

    def stage(label: str) -> _Stage:
        return timers.setdefault(label, _Stage(active))

    for label, name in (
        ("pilot", "pilot"),
        ("aircraft (JSBSim + state + cue)", "aircraft"),
        ("recorder", "recorder"),
    ):
        run.wrap_stage(name, stage(label).wrap)
    # inside the motion stage: the MCA's step and the platform's parts, on this run's instances
    run.wrap_block("mca", lambda step: stage("MCA").wrap(step))
    for part in p.parts:
        p.wrap_part(part, lambda fn, label=part: stage(label).wrap(fn))
    run.wrap_block("platform", lambda step: stage(PLATFORM_REST).wrap(step))
    res, wall = _flown(run)
    return run, res, wall, timers


def _jsbsim_alone(cols, aircraft: str) -> float:

    ac = Aircraft(load_config(aircraft))
    ctl = [
        Controls(e, a, r, t)
        for e, a, r, t in zip(
            cols["ctl_elevator"], cols["ctl_aileron"], cols["ctl_rudder"], cols["ctl_throttle"]
        )
    ]
    fdm = ac.fdm
    t0 = time.perf_counter()
    for c in ctl:
        ac.set_controls(c)
        fdm.run()
    return (time.perf_counter() - t0) / len(ctl)


def _throughput(workers: int, duration_s: float | None, campaign: str) -> float:
    """Runs per minute of a campaign as shipped (figures and report included), on a fresh
    output folder; with duration_s, its short version: flights capped, no figures."""

    spec = load_spec(campaign)
    if duration_s is not None:
        spec = dataclasses.replace(spec, duration_s=duration_s, figures=False)
    with tempfile.TemporaryDirectory() as d:
        t0 = time.perf_counter()
        res = run_campaign(spec, Path(d) / "out", workers=workers, show_progress=False)
        wall = time.perf_counter() - t0
    _check_flown(f"campaign {campaign} on {workers} worker(s)", res.failed, len(res.results))
    return 60.0 * len(res.results) / wall


NO_TUNE = "none"


@dataclasses.dataclass(frozen=True)
class Target:
    """A performance target the bench judges its own figures against."""

    what: str
    limit: float
    unit: str
    at_most: bool  # met when the figure is at most the limit (else at least)


# the project's performance targets (docs/performance.md, "Targets not met, and why")
TARGETS = (
    Target("full loop against JSBSim alone", 8.0, "x", True),
    Target("full loop, real time at 120 Hz on one core", 100.0, "x", False),
    Target("the MPC run, real time", 60.0, "x", False),
    Target("MPC solve p99", 2.0, "ms", True),
    Target("default campaign on 2 cores against 1", 1.8, "x", False),
    Target("peak memory per worker", 450.0, "MB", True),
    Target("the shipped tune to its end on 2 cores", 8.0, "min", True),
)
DEFAULT_CAMPAIGN = BenchFlight.campaign


def judge_targets(b: dict) -> list[dict]:
    """Each target beside the figure of this bench that measures it: met (True or False), or
    None with why this run cannot judge it (no MPC preset, a campaign other than the default or
    capped, not 2 cores, the bench flight capped for the memory, the tune only started or not
    timed)."""
    m = b["mpc"]
    whole_default = b["campaign"] == DEFAULT_CAMPAIGN and b["campaign_run_s"] is None
    cores = b["machine"]["cores"]
    runs = "whole flights" if b["campaign_run_s"] is None else f"{b['campaign_run_s']:g} s runs"
    speedup_why = None
    if not (whole_default and cores == 2):
        speedup_why = (
            f"needs the whole default campaign on 2 cores (here {b['campaign']}, {runs}, "
            f"{cores} core(s))"
        )
    # a flight's peak memory grows with its length: a capped one says nothing of a worker's
    memory_why = None
    if b["flight_s"] is not None:
        memory_why = f"needs the whole bench flight (here capped at {b['flight_s']:g} s)"
    tune_why = "the bench times only its start and first population (time `cosim tune`)"
    if b["tune"] is None:
        tune_why = "no tune timed (--tune none)"
    no_mpc = "the platform has no `mpc` preset"
    figures = (
        (b["ratio_full_to_jsbsim"], None),
        (b["realtime_factor_full"], None),
        (None, no_mpc) if m is None else (m["realtime_factor_full"], None),
        (None, no_mpc) if m is None else (m["solve_ms_p99"], None),
        (b["campaign_speedup"], speedup_why),
        # a worker flies one run at a time: the peak of one run of the full chain (the process's
        # peak after the MPC run too holds what the bench itself keeps, the first run's arenas)
        (b["peak_rss_mb"], memory_why),
        (None, tune_why),
    )
    out = []
    for t, (value, why) in zip(TARGETS, figures, strict=True):
        met = None
        if why is None:
            met = value <= t.limit if t.at_most else value >= t.limit
        out.append(
            {
                "target": t.what,
                "limit": t.limit,
                "unit": t.unit,
                "at_most": t.at_most,
                "measured": None if why is not None else value,
                "met": met,
                "not_judged": why,
            }
        )
    return out


# the stages' own time not in a named part: the platform block's step (servo, invariants,
# tracking, its frame), and the loop's (scheduler, delay lines, the frame's fields)
PLATFORM_REST = "platform, the rest of its step"
LOOP_REST = "loop, the rest (scheduler, delays)"


def _short_tune(name: str, duration_s: float | None, workers: int) -> dict:
    """The tune as shipped but stopped after its first population (optimizer.maxiter 0: the
    start, then scipy's max(5, popsize × parameters) candidates, each on every flight of the
    campaign), its flights capped at duration_s if given; its wall time on `workers` workers.
    What a generation costs, which the whole tune repeats maxiter more times."""
    t = load_tune(name)
    data = config.load_yaml(t.source)
    if resources.is_path(data["campaign"]):  # relative to the shipped file, which stays put
        data["campaign"] = str((t.source.parent / data["campaign"]).resolve())
    data["optimizer"] = {**(data.get("optimizer") or {}), "maxiter": 0}
    if duration_s is not None:
        data["duration_s"] = min(duration_s, data.get("duration_s") or duration_s)
    # the length flown: the tune's cap, else its campaign's, else whole flights (None)
    run_s = data.get("duration_s") or t.campaign.get("duration_s")
    with tempfile.TemporaryDirectory() as d:
        spec = Path(d) / f"{t.spec.name}.yaml"
        spec.write_text(yaml.safe_dump(data, sort_keys=False))
        t0 = time.perf_counter()
        res = tune(spec, Path(d) / "out", workers=workers, show_progress=False)
        wall = time.perf_counter() - t0
    flights = len(t.campaign["flights"])
    _check_flown(f"tune {name}", res["failed_runs"], res["evaluations"] * flights)
    return {
        "name": name,
        "candidates": res["evaluations"],
        "runs": res["evaluations"] * flights,
        "run_s": run_s,
        "workers": workers,
        "wall_s": wall,
    }


_WARMUP = (
    "import time; t0 = time.perf_counter(); import numba; t1 = time.perf_counter(); "
    "import cosim.platforms.compiled as c; c.warm(); "
    "print(t1 - t0, time.perf_counter() - t1)"
)


def _jit_warmup() -> dict:
    """What the compiled kernels cost a fresh process, apart from the steady state: importing
    numba, and the kernels compiled (an empty cache, a machine's first process) and then read
    from numba's cache (every later one), each in a process of its own."""
    root = str(Path(__file__).resolve().parents[2])
    path = os.pathsep.join(p for p in (root, os.environ.get("PYTHONPATH")) if p)
    with tempfile.TemporaryDirectory() as d:
        env = {**os.environ, "NUMBA_CACHE_DIR": d, "PYTHONPATH": path}

        def fresh() -> list[float]:
            p = subprocess.run(
                [sys.executable, "-c", _WARMUP], env=env, capture_output=True, text=True, check=True
            )
            return [float(x) for x in p.stdout.split()]

        numba_s, compile_s = fresh()
        _, load_s = fresh()
    return {"numba_import_s": numba_s, "kernel_compile_s": compile_s, "kernel_load_s": load_s}


def bench(
    json_path: str | Path | None = None,
    duration_s: float | None = None,
    campaign_s: float | None = None,
    flight: BenchFlight = BenchFlight(),
    jit: bool = True,
) -> dict:
    if flight.tune != NO_TUNE:
        load_tune(flight.tune)  # a mistake in it is answered before anything is timed
    # the loop as a run flies it, then JSBSim alone on its inputs
    run = _bench_run(duration_s, flight)
    res, wall = _flown(run)
    frames = res.frames
    dt = 1.0 / run.spec.base_hz
    cols = res.recorder.columns()
    jsb = _jsbsim_alone(cols, flight.aircraft)
    full = wall / frames
    rss_one_run = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    del run, res, cols  # the next run's memory is not added to this one's
    gc.collect()
    # the same flight with a timer on every stage, whose own cost (a few µs a frame) is in
    # this flight's frame and not in the loop's
    run, res, timed_wall, timers = _instrumented_run(duration_s, flight)
    if res.frames != frames:
        raise BenchError(f"the timed flight flew {res.frames} frames, the loop's {frames}")
    timed = timed_wall / frames
    stages = {k: 1e6 * t.s / frames for k, t in timers.items()}
    stages[LOOP_REST] = 1e6 * timed - sum(stages.values())
    del run, res, timers
    gc.collect()
    # the same flight with the MPC: its solve time (a solve frame's cost) and real-time factor
    mpc = None
    if "mpc" in list_presets(flight.platform):
        mrun = _bench_run(duration_s, flight, mca="mpc")
        mres, mwall = _flown(mrun)
        solve_ms = 1e3 * np.array(mrun.mca.solve_s)
        mpc = {
            "solves": len(solve_ms),
            "solve_every_frames": mrun.mca.every,
            "solve_ms_median": float(np.median(solve_ms)),
            "solve_ms_p99": float(np.percentile(solve_ms, 99)),
            "solve_ms_max": float(solve_ms.max()),
            "full_us_per_frame": 1e6 * mwall / mres.frames,
            "realtime_factor_full": dt * mres.frames / mwall,
        }
        del mrun, mres  # not carried into the campaigns' runs (nor frozen by their collection)
        gc.collect()
    cores = os.cpu_count() or 1
    thr = {1: _throughput(1, campaign_s, flight.campaign)}
    if cores > 1:
        thr[cores] = _throughput(cores, campaign_s, flight.campaign)
    short_tune = None if flight.tune == NO_TUNE else _short_tune(flight.tune, campaign_s, cores)
    out = {
        "flight": flight.label(),
        "frames": frames,
        "flight_s": duration_s,  # the bench flight's cap (None: flown whole)
        "jsbsim_us_per_frame": 1e6 * jsb,
        "full_us_per_frame": 1e6 * full,
        "ratio_full_to_jsbsim": full / jsb,
        "timed_us_per_frame": 1e6 * timed,  # the flight with the stages' timers
        "realtime_factor_full": dt / full,
        "realtime_factor_jsbsim": dt / jsb,
        "peak_rss_mb": rss_one_run,  # one run of the full chain, in this process
        "peak_rss_mb_with_mpc_run": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
        "stages": stages,
        "mpc": mpc,
        "jit": _jit_warmup() if jit else None,
        "campaign_runs_per_min": {str(k): v for k, v in thr.items()},
        "campaign_speedup": thr.get(cores, thr[1]) / thr[1],
        "campaign": flight.campaign,
        "campaign_run_s": campaign_s,
        "tune_s": None if short_tune is None else short_tune["wall_s"],
        "tune": short_tune,
        "machine": {"cores": cores, "platform": os.uname().machine},
    }
    out["targets"] = judge_targets(out)
    if json_path is not None:
        write_atomic(Path(json_path), json.dumps(out, indent=2) + "\n")
    return out


def format_bench(b: dict) -> str:
    lines = [
        f"flight: {b['flight']}, {b['frames']} frames at 120 Hz",
        f"JSBSim alone (same inputs): {b['jsbsim_us_per_frame']:8.1f} us/frame  "
        f"{b['realtime_factor_jsbsim']:7.0f} x real time",
        f"full co-simulation:         {b['full_us_per_frame']:8.1f} us/frame  "
        f"{b['realtime_factor_full']:7.1f} x real time",
        f"ratio full / JSBSim:        {b['ratio_full_to_jsbsim']:8.1f}",
        f"peak memory:                {b['peak_rss_mb']:8.0f} MB",
        "stages (us/frame, each its own time, in the same flight timed stage by stage;",
        f"  they add up to its {b['timed_us_per_frame']:.1f} us/frame, the timers' own cost "
        "included):",
    ]
    lines += [f"  {k:34s} {v:8.1f}" for k, v in b["stages"].items()]
    m = b["mpc"]
    if m is None:
        lines.append("MPC: the platform has no `mpc` preset")
    else:
        lines += [
            f"MPC (same flight): QP solve (all channels, every {m['solve_every_frames']} frames) "
            f"median {m['solve_ms_median']:.2f} ms, p99 {m['solve_ms_p99']:.2f} ms, "
            f"max {m['solve_ms_max']:.2f} ms over {m['solves']} solves",
            f"  full co-simulation with it: {m['full_us_per_frame']:8.1f} us/frame  "
            f"{m['realtime_factor_full']:7.1f} x real time",
        ]
    j = b["jit"]
    if j is None:
        lines.append("compiled kernels: not timed (--no-jit)")
    else:
        lines.append(
            f"compiled kernels, per process: numba import {j['numba_import_s']:.2f} s, "
            f"kernels compiled {j['kernel_compile_s']:.2f} s (empty cache) or read from the "
            f"cache {j['kernel_load_s']:.2f} s"
        )
    length = "whole flights" if b["campaign_run_s"] is None else f"{b['campaign_run_s']:g} s runs"
    lines += [f"campaign throughput ({b['campaign']}, {length}):"]
    lines += [f"  {k} worker(s): {v:6.1f} runs/min" for k, v in b["campaign_runs_per_min"].items()]
    lines.append(f"  speed-up on all cores: {b['campaign_speedup']:.2f}")
    t = b["tune"]
    if t is None:
        lines.append("short tune: not timed (--tune none)")
    else:
        length = "whole flights" if t["run_s"] is None else f"{t['run_s']:g} s runs"
        lines.append(
            f"short tune ({t['name']}, start and first population: {t['candidates']} "
            f"candidates, {t['runs']} {length}, {t['workers']} worker(s)): {b['tune_s']:.1f} s"
        )
    lines.append("targets:")
    for t in b["targets"]:
        bound = f"{'<=' if t['at_most'] else '>='} {t['limit']:g} {t['unit']}"
        if t["met"] is None:
            verdict = f"not judged: {t['not_judged']}"
        else:
            verdict = f"{t['measured']:.2f} {t['unit']}, {'met' if t['met'] else 'NOT met'}"
        lines.append(f"  {t['target']} {bound}: {verdict}")
    return "\n".join(lines)
