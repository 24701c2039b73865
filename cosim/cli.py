"""The `cosim` command. Parses, calls a job, prints where the results are.

Every user mistake ends in one line on stderr ('cosim: error: ...') and exit status 2.
"""

from __future__ import annotations

import argparse
import sys

from cosim.aircraft import AircraftError
from cosim.config import ConfigError
from cosim.scheduler import SchedulerError

EXIT_USAGE = 2
EXIT_FAILED = 1


class UsageError(Exception):
    pass


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line, not argparse's usage block
        raise UsageError(f"{self.prog}: {message} (see '{self.prog} --help')")


def _fly(args: argparse.Namespace) -> int:
    from cosim import config
    from cosim.jobs.fly import fly
    from cosim.run import RunSpec

    spec = config.build(
        RunSpec,
        {
            "aircraft": args.aircraft,
            "duration_s": args.duration if args.duration or args.plan else 30.0,
            "base_hz": args.rate,
            "pilot_hz": args.rate,
            "record_hz": args.rate,
            "seed": args.seed,
            "plan": args.plan,
            "profile": args.profile if args.plan else None,
        },
        "command line",
    )
    out = fly(spec, args.out)
    files = sorted(p.name for p in out.iterdir() if p.suffix in (".csv", ".json", ".png"))
    print(f"wrote {', '.join(files)} in {out}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    from cosim import __version__

    p = _Parser(
        prog="cosim",
        description="JSBSim-in-the-loop co-simulation for flight-simulator motion cueing: fly an "
        "aircraft with a scripted pilot, cue the motion, drive the motion platform, compare what "
        "the pilot feels.",
    )
    p.add_argument("--version", action="version", version=f"cosim {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)

    f = sub.add_parser(
        "fly",
        help="fly one run and write log.csv and summary.json",
        description="Fly one aircraft through the scheduler (as fast as possible) and write "
        "OUT/log.csv (one row per frame, SI units) and OUT/summary.json.",
    )
    f.add_argument("--aircraft", default="f16", help="aircraft name in aircraft/ (default f16)")
    f.add_argument(
        "--plan",
        default=None,
        help="flight plan in scripts/plans/ (fighter, transport, ...); without one the aircraft "
        "flies trimmed level flight hands-off",
    )
    f.add_argument("--profile", default="smooth", help="pilot profile of the plan (default smooth)")
    f.add_argument(
        "--duration",
        type=float,
        default=None,
        help="seconds of flight (default: until the plan ends; 30 s without a plan)",
    )
    f.add_argument("--rate", type=float, default=120.0, help="base rate in Hz (default 120)")
    f.add_argument("--seed", type=int, default=0, help="pilot variability seed (default 0)")
    f.add_argument("--out", required=True, help="output folder")
    f.set_defaults(func=_fly)
    return p


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
        if not getattr(args, "func", None):
            parser.print_help()
            return EXIT_USAGE
        return args.func(args)
    except (UsageError, ConfigError, SchedulerError) as e:
        print(f"cosim: error: {e}", file=sys.stderr)
        return EXIT_USAGE
    except AircraftError as e:
        print(f"cosim: run failed: {e}", file=sys.stderr)
        return EXIT_FAILED
    except KeyboardInterrupt:
        print("cosim: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    raise SystemExit(main())
