"""The `cosim` command. Parses, calls a job, prints where the results are.

Every user mistake ends in one line on stderr ('cosim: error: ...') and exit status 2.

Each command imports its job when it runs (the one place imports are deferred): `cosim list` or
a usage error then costs no JSBSim, PyBullet or matplotlib start-up.
"""

from __future__ import annotations

import argparse
import errno
import json
import math
import os
import signal
import socket
import sys
import tempfile
import threading
from pathlib import Path

from cosim import resources
from cosim.aircraft import AircraftError
from cosim.config import ConfigError
from cosim.scheduler import SchedulerError, Terminated

EXIT_USAGE = 2
EXIT_FAILED = 1
EXIT_INVALID = 3  # finished, but a run collided, halted or did not complete its plan


class UsageError(Exception):
    pass


def number(lo: float, hi: float, *, open_lo: bool = False):
    """An argparse type: a finite number in [lo, hi] ((lo, hi] when open_lo); anything else is
    the option's one-line error."""
    brk = "(" if open_lo else "["

    def parse(text: str) -> float:
        try:
            x = float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
        if not math.isfinite(x) or x < lo or x > hi or (open_lo and x == lo):
            raise argparse.ArgumentTypeError(
                f"{text} is out of range, allowed {brk}{lo:g}, {hi:g}]"
            )
        return x

    return parse


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line, not argparse's usage block
        raise UsageError(f"{self.prog}: {message} (see '{self.prog} --help')")


OUTPUT_OPTIONS = ("out", "record")  # every option naming a folder a command writes into
# what a full, read-only or wrongly named place gives: the user's or the machine's, not a bug
_OS_MISTAKES = {
    errno.ENOSPC,
    errno.EDQUOT,
    errno.EROFS,
    errno.EACCES,
    errno.EPERM,
    errno.ENOTDIR,
    errno.EISDIR,
    errno.EEXIST,
    errno.ENAMETOOLONG,
}


def check_output_folder(path: str, option: str) -> None:
    """Before anything runs: `path` is a folder, or can be made one, and can be written in."""
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise UsageError(f"{option} {path}: exists and is not a folder")
    here = p
    while not here.exists():
        here = here.parent
    if not here.is_dir():
        raise UsageError(f"{option} {path}: {here} is a file, not a folder")
    try:
        with tempfile.NamedTemporaryFile(dir=here, prefix=".cosim-probe-"):
            pass
    except OSError as e:
        raise UsageError(f"{option} {path}: cannot write in {here} ({e.strerror})") from None


def display_problem(display: str | None) -> str | None:
    """Why an X display cannot be reached (None when its server answers a connection)."""
    if not display:
        return "no display (DISPLAY is not set)"
    host, _, rest = display.rpartition(":")
    number = rest.split(".")[0]
    if not number.isdigit():
        return f"DISPLAY={display} is not an X display name"
    if host not in ("", "unix"):
        try:
            socket.create_connection((host, 6000 + int(number)), timeout=2.0).close()
        except OSError as e:
            return f"no X server answers on DISPLAY={display} ({e.strerror or e})"
        return None
    # a local server listens on its socket file, and on Linux on an abstract socket of the same
    # name (some containers have only the latter)
    err: OSError | None = None
    for address in (f"/tmp/.X11-unix/X{number}", f"\0/tmp/.X11-unix/X{number}"):
        try:
            with socket.socket(socket.AF_UNIX) as s:
                s.settimeout(2.0)
                s.connect(address)
            return None
        except OSError as e:
            err = err or e
    return f"no X server answers on DISPLAY={display} ({err.strerror or err})"


def _check_presets(args: argparse.Namespace) -> None:
    """--mca names (not paths) must be presets of --platform: said as a mistake in --mca."""
    mca, platform = getattr(args, "mca", None), getattr(args, "platform", None)
    if not mca or not platform:
        return
    from cosim.cueing import list_presets
    from cosim.platforms import load_platform

    load_platform(platform)  # an unknown platform is its own error
    known = list_presets(platform)
    for name in mca.split(","):
        if name and not name.endswith((".yaml", ".yml")) and "/" not in name and name not in known:
            allowed = ", ".join(known) or "none shipped with it"
            raise UsageError(
                f"--mca {name}: not a preset of platform {platform} (allowed: {allowed}; "
                "or a preset's path)"
            )


# the run's keys `cosim fly` sets, by the option that sets them
_FLY_OPTIONS = {
    "aircraft": "--aircraft",
    "duration_s": "--duration",
    "base_hz": "--rate",
    "pilot_hz": "--rate",
    "record_hz": "--rate",
    "seed": "--seed",
    "plan": "--plan",
    "profile": "--profile",
    "mca": "--mca",
    "platform": "--platform",
}


def _named_as_options(e: ConfigError, source: str, options: dict[str, str]) -> Exception:
    """A mistake in a key the command line set, said of the option that set it."""
    rest = str(e).removeprefix(f"{source}: ")
    key, _, tail = rest.removeprefix("<top level>: ").partition(": ")
    if rest == str(e) or key not in options:
        return e
    return UsageError(f"{options[key]}: {tail}")


def _fly(args: argparse.Namespace) -> int:
    from cosim import config
    from cosim.jobs.fly import fly
    from cosim.run import RunSpec

    no_end = args.duration is None and not args.plan  # hands-off level flight never ends
    try:
        spec = config.build(
            RunSpec,
            {
                "aircraft": args.aircraft,
                "duration_s": 30.0 if no_end else args.duration,
                "base_hz": args.rate,
                "pilot_hz": args.rate,
                "record_hz": args.rate,
                "seed": args.seed,
                "plan": args.plan,
                "profile": args.profile if args.plan else None,
                "mca": args.mca,
                "platform": args.platform if args.mca else None,
            },
            "command line",
        )
    except ConfigError as e:
        raise _named_as_options(e, "command line", _FLY_OPTIONS) from None
    out = fly(spec, args.out)
    files = sorted(p.name for p in out.iterdir() if p.suffix in (".csv", ".json", ".png"))
    print(f"wrote {', '.join(files)} in {out}")
    s = json.loads((out / "summary.json").read_text())
    if s["status"] != "ok":
        print(f"status: {s['status']}: {s['status_reason']}")
    return {"ok": 0, "failed": EXIT_FAILED}.get(s["status"], EXIT_INVALID)


def _bode(args: argparse.Namespace) -> int:
    from cosim.jobs.bode import bode

    mcas = [m for m in args.mca.split(",") if m]
    dt = 1.0 / args.rate if args.discrete else None
    out = bode(args.platform, mcas, args.out, dt_s=dt)
    print(f"wrote bode.csv, bode.png in {out}")
    return 0


def _replay(args: argparse.Namespace) -> int:
    from cosim.jobs.replay import replay

    out = replay(args.log, args.platform, args.mca, args.out)
    print(f"wrote log.csv, summary.json in {out}")
    return 0


def _executor(args: argparse.Namespace, command: str) -> dict:
    """The campaign executor's options, as `cosim campaign` and `cosim tune` take them."""
    if args.workers is not None and args.workers < 1:
        raise UsageError(f"cosim {command}: --workers must be >= 1, got {args.workers}")
    return {
        "workers": args.workers,
        "executor": args.executor,
        "address": args.address,
        "show_progress": not args.quiet,
    }


def _add_executor_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--workers", type=int, default=None, help="parallel runs (default: the cores)")
    p.add_argument(
        "--executor",
        choices=["process", "ray"],
        default="process",
        help="local process pool (default) or a Ray cluster",
    )
    p.add_argument(
        "--address", default=None, help="Ray cluster address (default: a local instance)"
    )
    p.add_argument("--quiet", action="store_true", help="no progress bar")


def _campaign(args: argparse.Namespace) -> int:
    from cosim.jobs.campaign import run_campaign

    res = run_campaign(args.spec, args.out, force=args.force, **_executor(args, "campaign"))
    n_fail, n = len(res.failed), len(res.results)
    print(
        f"{n} run{'s' * (n != 1)} ({res.skipped} already done, {n_fail} failed, "
        f"{len(res.invalid)} invalid): "
        f"report {res.out / 'report.md'}, metrics {res.out / 'metrics.csv'}"
    )
    for r in res.invalid:  # their metrics are in metrics.csv and the report, marked invalid
        print(f"invalid: {r['run']}: {r['status']}: {r.get('status_reason')}")
    return EXIT_FAILED if n_fail else EXIT_INVALID if res.invalid else 0


def _tune(args: argparse.Namespace) -> int:
    from cosim.jobs.tune import tune

    r = tune(args.spec, args.out, **_executor(args, "tune"))
    b, s0 = r["best"], r["start"]
    # a frame counts against a candidate if it collides or breaks a limit, and also if the
    # platform's envelope had to change the command (saturation)
    why = (
        ""
        if b["feasible"]
        else f" (infeasible: {b['bad_frames']} frames colliding, saturated or over a limit; "
        "no candidate had none)"
    )
    print(
        f"{r['evaluations']} candidates; start objective {s0['objective']:.4f}"
        f"{'' if s0['feasible'] else ' (infeasible)'}, best {b['objective']:.4f}{why}"
        f" ({b['candidate']}): {r['out'] / 'best.yaml'}, table {r['out'] / 'tune.csv'}"
    )
    return 0 if r["feasible"] else 1


def _delay_test(args: argparse.Namespace) -> int:
    from cosim.jobs.delay_test import AXES, delay_test

    axes = list(AXES) if args.axis == "all" else [args.axis]
    doc, ok = delay_test(
        args.aircraft,
        args.platform,
        axes,
        args.standard,
        args.out,
        extra_latency_ms=args.extra_latency_ms,
        mca=args.mca,
        forecast_check=not args.no_forecast,
    )
    for a in axes:
        r = doc[a]
        b = r["transport_delay_bound_ms"]
        span = "not detected" if b is None else f"{b[0]:.1f} to {b[1]:.1f} ms"
        lat = "not detected" if r["latency_ms"] is None else f"{r['latency_ms']:.1f} ms"
        same = r["latency_same_sense_ms"]
        if same is not None and same > r["latency_ms"]:  # its first motion was the other way
            lat += f" ({same:.1f} ms in the aircraft's sense, after "
            lat += f"{r['against_aircraft_dps']:.2f} deg/s the other way)"
        verdict = "pass" if r["pass"] else "FAIL"
        print(
            f"{a}: transport delay {span} (over the control's phase in its frame), latency "
            f"{lat}, limit {r['limit_ms']:g} ms: {verdict}"
        )
    if not ok:
        failed = [a for a in axes if not doc[a]["pass"]]
        limit = f"{doc['limit_ms']:g} ms limit of {doc['standard_name']}"
        print(f"FAIL: {', '.join(failed)} above the {limit}")
    print(f"wrote delay.json, report.md, delay.png in {args.out}")
    return 0 if ok else 1


def _session(args: argparse.Namespace) -> int:
    if not args.gui and not sys.stdin.isatty():
        raise UsageError("cosim session: the terminal front end needs a terminal (or use --gui)")
    if args.gui:
        problem = display_problem(os.environ.get("DISPLAY"))
        if problem:  # PyBullet would end the process with no word of why
            raise UsageError(
                f"cosim session --gui: {problem}; run it under xvfb-run, or without --gui"
            )
    from cosim.jobs.session import session

    session(
        aircraft=args.aircraft,
        platform=args.platform,
        mca=args.mca,
        gui=args.gui,
        record=args.record,
        duration_s=args.duration or 3600.0,
    )
    return 0


def _bench(args: argparse.Namespace) -> int:
    from cosim.jobs.bench import BenchError, BenchFlight, bench, format_bench

    flight = BenchFlight(
        args.aircraft, args.plan, args.profile, args.mca, args.platform, args.campaign, args.tune
    )
    try:
        b = bench(
            json_path=args.json,
            duration_s=args.duration,
            campaign_s=args.campaign_s,
            flight=flight,
            jit=not args.no_jit,
        )
    except BenchError as e:
        print(f"cosim: bench failed: {e}", file=sys.stderr)
        return EXIT_FAILED
    print(format_bench(b))
    if args.json:
        print(f"wrote {args.json}")
    return 0


def _omct(args: argparse.Namespace) -> int:
    from cosim.jobs.omct import omct

    out = omct(args.platform, args.mca, args.out)
    print(f"wrote omct.csv, omct.json, omct.png in {out}")
    return 0


def _list(args) -> int:
    from cosim.cueing import list_presets

    for kind in resources.KINDS:
        where = ", ".join(str(d) for d in resources.folders(kind))
        if kind == "platforms":
            names = sorted(
                {p.parent.name for d in resources.folders(kind) for p in d.glob("*/platform.yaml")}
            )
        else:
            names = resources.known(kind)
        print(f"{kind} ({where}):")
        for n in names:
            extra = f"  MCA presets: {', '.join(list_presets(n))}" if kind == "platforms" else ""
            print(f"  {n}{extra}")
    return 0


TOP_OPTIONS = ("--path", "--version")  # cosim's own options, given before the command


def build_parser() -> argparse.ArgumentParser:
    from cosim import __version__

    p = _Parser(
        prog="cosim",
        description="JSBSim-in-the-loop co-simulation for flight-simulator motion cueing: fly an "
        "aircraft with a scripted pilot, cue the motion, drive the motion platform, compare what "
        "the pilot feels.",
    )
    p.add_argument("--version", action="version", version=f"cosim {__version__}")
    p.add_argument(
        "--path",
        action="append",
        default=[],
        metavar="DIR",
        help="a folder of your own data (DIR/aircraft, DIR/platforms, DIR/plans, "
        "DIR/campaigns, DIR/tunes), searched before COSIM_PATH and the shipped data; repeatable",
    )
    sub = p.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)

    ls = sub.add_parser(
        "list",
        help="list the aircraft, platforms, MCA presets, plans, campaigns and tunes by name",
        description="Every name a command accepts, with the folders searched (--path, "
        "COSIM_PATH, then the data shipped with cosim).",
    )
    ls.set_defaults(func=_list)

    f = sub.add_parser(
        "fly",
        help="fly one run and write log.csv and summary.json",
        description="Fly one aircraft through the scheduler (as fast as possible) and write "
        "OUT/log.csv (one row per frame, SI units) and OUT/summary.json.",
    )
    f.add_argument("--aircraft", default="f16", help="aircraft, by name or YAML path (default f16)")
    f.add_argument(
        "--plan",
        default=None,
        help="flight plan, by name (fighter, transport, ...; see cosim list) or path; without one "
        "the aircraft "
        "flies trimmed level flight hands-off",
    )
    f.add_argument("--profile", default="smooth", help="pilot profile of the plan (default smooth)")
    f.add_argument(
        "--duration",
        type=float,
        default=None,
        help="seconds of flight (default: until the plan ends; 30 s without a plan)",
    )
    f.add_argument(
        "--mca",
        default=None,
        help="motion cueing preset of the platform (baseline, tuned, threshold, ...); without it "
        "no motion is computed",
    )
    f.add_argument("--platform", default="sivor", help="motion platform (default sivor)")
    f.add_argument("--rate", type=float, default=120.0, help="base rate in Hz (default 120)")
    f.add_argument("--seed", type=int, default=0, help="pilot variability seed (default 0)")
    f.add_argument("--out", required=True, help="output folder")
    f.set_defaults(func=_fly)

    b = sub.add_parser(
        "bode",
        help="frequency responses of MCA channels (bode.csv, bode.png)",
        description="Write OUT/bode.csv (mca, channel, axis, omega_rps, mag_db, phase_deg) and "
        "OUT/bode.png for each MCA's translational, rotational, tilt and rail filters, from the "
        "filter objects the MCA runs.",
    )
    b.add_argument(
        "--platform", default="sivor", help="platform folder in platforms/ (default sivor)"
    )
    b.add_argument(
        "--mca", default="baseline,tuned", help="comma-separated presets (default baseline,tuned)"
    )
    b.add_argument(
        "--discrete", action="store_true", help="the discretized filters, not the continuous ones"
    )
    b.add_argument(
        "--rate",
        type=number(0.0, 100000.0, open_lo=True),
        default=120.0,
        help="frame rate for --discrete (default 120)",
    )
    b.add_argument("--out", required=True, help="output folder")
    b.set_defaults(func=_bode)

    r = sub.add_parser(
        "replay",
        help="run an MCA on a recorded flight's log.csv",
        description="Step an MCA on the aircraft cues of a recorded log.csv and write OUT/log.csv "
        "with what an ideal platform (the commanded pose) makes the pilot feel (sim_*), the "
        "vestibular outputs (vest_*) and the commands (cmd_*, rail_m), plus OUT/summary.json.",
    )
    r.add_argument("log", help="a log.csv written by cosim fly (or another cosim run)")
    r.add_argument("--platform", default="sivor", help="platform folder (default sivor)")
    r.add_argument("--mca", default="tuned", help="MCA preset of the platform (default tuned)")
    r.add_argument("--out", required=True, help="output folder")
    r.set_defaults(func=_replay)

    c = sub.add_parser(
        "campaign",
        help="run a campaign spec: flights x MCAs, metrics.csv, report.md, figures",
        description="Run every (flight, MCA) of a campaign spec through the full chain and write "
        "OUT/metrics.csv, OUT/report.md, figures, and one folder per run under OUT/runs/. "
        "Rerunning resumes: runs already done with the same configuration are skipped.",
    )
    c.add_argument(
        "spec", help="campaign, by name (e.g. fighter-washout; see cosim list) or YAML path"
    )
    c.add_argument("--out", required=True, help="output folder")
    c.add_argument(
        "--force",
        action="store_true",
        help="write into an --out that holds another campaign (its report and metrics are "
        "replaced; its runs are kept)",
    )
    _add_executor_args(c)
    c.set_defaults(func=_campaign)

    tu = sub.add_parser(
        "tune",
        help="search MCA preset parameters minimizing a campaign's masked RMSE (no collision, "
        "no limit hit)",
        description="Differential evolution over the parameters a tune spec names, each "
        "population one campaign through the campaign executor: OUT/tune.csv (every candidate), "
        "OUT/best.yaml (the best collision- and limit-free preset). Exit 1 if none was.",
    )
    tu.add_argument("spec", help="tune spec, by name (e.g. fighter-baseline) or YAML path")
    tu.add_argument("--out", required=True, help="output folder")
    _add_executor_args(tu)
    tu.set_defaults(func=_tune)

    d = sub.add_parser(
        "delay-test",
        help="transport delay and latency per axis against a qualification standard",
        description="Measure the transport delay (control step to the platform's first motion, "
        "aircraft bypassed) and the latency (aircraft response onset to platform onset) per "
        "axis, with a per-stage budget. Exit status 0 when every axis passes, 1 otherwise.",
    )
    d.add_argument(
        "--aircraft", default="f16", help="aircraft for the latency, by name or path (default f16)"
    )
    d.add_argument("--platform", default="sivor", help="motion platform (default sivor)")
    d.add_argument("--mca", default="baseline", help="MCA preset (default baseline)")
    d.add_argument(
        "--axis",
        choices=["pitch", "roll", "yaw", "all"],
        default="all",
        help="the axis measured (default all three)",
    )
    d.add_argument(
        "--standard",
        choices=["faa-cd", "faa-ab", "icao-motion", "kabanyachyi-hrytsan"],
        default="faa-cd",
        help="faa-cd 150 ms, faa-ab 300 ms, icao-motion 100 ms, kabanyachyi-hrytsan 150 ms "
        "(default faa-cd)",
    )
    d.add_argument(
        "--extra-latency-ms",
        type=number(0.0, 10000.0),
        default=0.0,
        help="added to the host-to-motion link",
    )
    d.add_argument(
        "--no-forecast",
        action="store_true",
        help="skip Kabanyachyi & Hrytsan's forecast comparison",
    )
    d.add_argument("--out", required=True, help="output folder")
    d.set_defaults(func=_delay_test)

    k = sub.add_parser(
        "session",
        help="fly from the keyboard in real time while the platform moves",
        description="Pilot-in-the-loop session paced to wall-clock time. Keys: arrows pitch and "
        "roll (down pulls), z/x rudder, w/s throttle, p pause, r reset, q quit. In a terminal "
        "(works over SSH) or, with --gui, in the PyBullet window showing the arm and cockpit.",
    )
    k.add_argument("--aircraft", default="f16", help="aircraft, by name or path (default f16)")
    k.add_argument("--platform", default="sivor", help="motion platform (default sivor)")
    k.add_argument("--mca", default="tuned", help="MCA preset of the platform (default tuned)")
    k.add_argument("--gui", action="store_true", help="the PyBullet GUI window (needs a display)")
    k.add_argument("--record", default=None, help="write log.csv, summary.json, keys.csv here")
    k.add_argument(
        "--duration",
        type=number(0.0, 36000.0, open_lo=True),
        default=None,
        help="seconds (default: until q)",
    )
    k.set_defaults(func=_session)

    be = sub.add_parser(
        "bench",
        help="cost of the loop against JSBSim alone, per stage, memory, campaign throughput",
        description="Benchmark in one process: the full co-simulation with a timer on every "
        "stage, JSBSim alone on the same inputs, their ratio, peak memory, and campaign runs per "
        "minute on 1 worker and on all cores.",
    )
    be.add_argument("--json", default=None, help="also write the figures to this JSON file")
    be.add_argument(
        "--duration",
        type=number(0.0, 36000.0, open_lo=True),
        default=None,
        help="cap the bench flight (s)",
    )
    be.add_argument(
        "--campaign-s",
        type=number(0.0, 36000.0, open_lo=True),
        default=None,
        help="cap the throughput campaign's flights (s), without figures; default: the whole "
        "campaign as shipped",
    )
    be.add_argument("--aircraft", default="f16", help="the bench flight's aircraft (default f16)")
    be.add_argument("--plan", default="fighter", help="its plan (default fighter)")
    be.add_argument("--profile", default="aggressive", help="its profile (default aggressive)")
    be.add_argument("--mca", default="tuned", help="its MCA preset (default tuned)")
    be.add_argument("--platform", default="sivor", help="its platform (default sivor)")
    be.add_argument(
        "--campaign",
        default="fighter-washout",
        help="the campaign whose throughput is timed (default fighter-washout, the default one)",
    )
    be.add_argument(
        "--tune",
        default="fighter-baseline",
        help="the tune whose start and first population are timed, its flights capped by "
        "--campaign-s (default fighter-baseline, the shipped one; none: no tune timed)",
    )
    be.add_argument(
        "--no-jit",
        action="store_true",
        help="do not time the platforms' kernels' compilation (two fresh processes, one of them "
        "compiling them into an empty cache: 10-20 s)",
    )
    be.set_defaults(func=_bench)

    o = sub.add_parser(
        "omct",
        help="Objective Motion Cueing Test: gain and phase of the whole cueing system",
        description="Sinusoids at the twelve OMCT frequencies (0.1-15.85 rad/s) through the MCA, "
        "pipeline, limiters, IK, servo and platform; gain and phase of the first harmonic at the "
        "eye for pitch, roll, yaw, surge, sway, heave and four cross-couplings: OUT/omct.csv "
        "(test, omega_rps, gain, phase_deg), OUT/omct.json (the run's settings and limit "
        "violations) and OUT/omct.png.",
    )
    o.add_argument("--platform", default="sivor", help="motion platform (default sivor)")
    o.add_argument(
        "--mca", default="baseline", help="MCA preset of the platform (default baseline)"
    )
    o.add_argument("--out", required=True, help="output folder")
    o.set_defaults(func=_omct)
    return p


def _terminate(signum, frame) -> None:
    raise Terminated()


class _ClosedPipeTolerant:
    """stdout or stderr that, once its reader has gone (`cosim list | head -1`), drops what is
    printed: the job goes on to write its files and exits with its own status."""

    def __init__(self, stream) -> None:
        self._stream = stream
        self._gone = False

    def write(self, text: str) -> int:
        if not self._gone:
            try:
                return self._stream.write(text)
            except BrokenPipeError:
                self._drop()
        return len(text)

    def flush(self) -> None:
        if not self._gone:
            try:
                self._stream.flush()
            except BrokenPipeError:
                self._drop()

    def _drop(self) -> None:
        self._gone = True
        try:  # the interpreter's flush at exit must not meet the closed pipe either
            devnull = os.open(os.devnull, os.O_WRONLY)
        except OSError:
            return
        try:
            os.dup2(devnull, self._stream.fileno())
        except (OSError, ValueError):  # a stream without a descriptor (a test's capture)
            pass
        finally:
            os.close(devnull)

    def __getattr__(self, name: str):
        return getattr(self._stream, name)


def main(argv: list[str] | None = None) -> int:
    stdout, stderr = sys.stdout, sys.stderr
    sys.stdout, sys.stderr = _ClosedPipeTolerant(stdout), _ClosedPipeTolerant(stderr)
    try:
        return _main(argv)
    finally:
        # what a pipe's buffer still holds, flushed here where a gone reader is caught
        sys.stdout.flush()
        sys.stderr.flush()
        sys.stdout, sys.stderr = stdout, stderr


def _main(argv: list[str] | None) -> int:
    parser = build_parser()
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGTERM, _terminate)
    try:
        args, extra = parser.parse_known_args(argv)
        if extra:  # named with its command, whose help lists what it takes
            prog = f"{parser.prog} {args.command}" if args.command else parser.prog
            top = [a.split("=")[0] for a in extra]
            top = [a for a in top if a in TOP_OPTIONS]
            if top and args.command:  # an option of cosim's own, given after the command
                raise UsageError(
                    f"{prog}: {top[0]} is cosim's option: give it before the command "
                    f"(cosim {top[0]} ... {args.command} ...; see 'cosim --help')"
                )
            raise UsageError(
                f"{prog}: unrecognized arguments: {' '.join(extra)} (see '{prog} --help')"
            )
        if args.path:
            resources.add_search_path(args.path)
        if not getattr(args, "func", None):
            parser.print_help()
            return EXIT_USAGE
        for name in OUTPUT_OPTIONS:
            if getattr(args, name, None):
                check_output_folder(getattr(args, name), f"--{name}")
        if getattr(args, "json", None):  # a file: its folder must take it
            if Path(args.json).is_dir():
                raise UsageError(f"--json {args.json}: is a folder, allowed a file name")
            check_output_folder(str(Path(args.json).parent), "--json")
        _check_presets(args)
        return args.func(args)
    except (UsageError, ConfigError, SchedulerError) as e:
        print(f"cosim: error: {e}", file=sys.stderr)
        return EXIT_USAGE
    except AircraftError as e:
        print(f"cosim: run failed: {e}", file=sys.stderr)
        return EXIT_FAILED
    except OSError as e:
        if e.errno not in _OS_MISTAKES or not e.filename:
            return _internal_error(e)
        print(f"cosim: error: {e.filename}: {e.strerror}", file=sys.stderr)
        return EXIT_USAGE
    except Terminated:
        print("cosim: terminated", file=sys.stderr)
        return 128 + signal.SIGTERM
    except KeyboardInterrupt:
        print("cosim: interrupted", file=sys.stderr)
        return 130
    except Exception as e:  # noqa: BLE001 - a bug: one line, the traceback on request
        return _internal_error(e)


def _internal_error(e: Exception) -> int:
    if os.environ.get("COSIM_DEBUG"):
        raise e
    print(
        f"cosim: internal error: {type(e).__name__}: {e} (COSIM_DEBUG=1 shows the traceback)",
        file=sys.stderr,
    )
    return EXIT_FAILED


if __name__ == "__main__":
    raise SystemExit(main())
