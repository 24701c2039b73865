"""One run: assemble a chain of blocks from a spec and step it on the scheduler.

Per tick, in order: pilot (reads the previous tick's aircraft state: the one feedback loop is
broken by that one-tick delay) → aircraft → pilot station → recorder. Later stages (MCA, delay
line, platform) slot in after the pilot station.
"""

from __future__ import annotations

import json
import platform as _platform
import sys
from dataclasses import dataclass, field
from pathlib import Path

import jsbsim
import numpy as np

import cosim
from cosim import config
from cosim.aircraft import Aircraft, AircraftConfig, load_config
from cosim.config import num
from cosim.pilot_station import cue_at_eye
from cosim.pilots import HandsOff, Pilot
from cosim.pilots.plan import ScriptedPilot, check_for_aircraft, load_plan
from cosim.pilots.stats import segment_stats
from cosim.recorder import Recorder, write_atomic
from cosim.scheduler import Clock, FastClock, FrameStats, Scheduler, Task
from cosim.signals import AircraftState, Controls, Cue

EARTH_RADIUS_M = 6378137.0


@dataclass(frozen=True)
class RunSpec:
    """What to fly: the aircraft, the flight, the rates and the seed."""

    aircraft: str = "f16"
    duration_s: float | None = num(None, 0.0, 36000.0, open_lo=True)  # None: until the plan ends
    base_hz: float = num(120.0, 10.0, 2000.0)
    pilot_hz: float = num(120.0, 1.0, 2000.0)
    record_hz: float = num(120.0, 1.0, 2000.0)
    seed: int = num(0, 0, 2**31 - 1)
    plan: str | None = None
    profile: str | None = None

    def __post_init__(self) -> None:
        if self.plan is None and self.duration_s is None:
            raise ValueError("duration_s: a flight without a plan needs a duration")
        if self.plan is not None and self.profile is None:
            raise ValueError("profile: a plan is flown with a profile (e.g. smooth, aggressive)")


MAX_PLAN_DURATION_S = 3600.0  # a plan that has not ended by then is stopped


@dataclass
class Frame:
    """The latest signals of the chain: what the recorder reads. Mutable, one per run."""

    t_s: float = 0.0
    segment: str = "level"
    controls: Controls = field(default_factory=Controls)
    state: AircraftState | None = None
    cue: Cue | None = None
    north_m: float = 0.0
    east_m: float = 0.0


def log_columns() -> list[tuple[str, object]]:
    """The log.csv columns that exist so far (DESIGN.md order), with their getters."""

    def vec(attr: str, i: int):
        return lambda f: getattr(f.cue, attr)[i]

    cols: list[tuple[str, object]] = [("t", lambda f: f.t_s), ("segment", lambda f: f.segment)]
    cols += [(f"ac_f{a}", vec("f_P_B_mps2", i)) for i, a in enumerate("xyz")]
    cols += [(f"ac_{a}", vec("omega_B_rps", i)) for i, a in enumerate("pqr")]
    cols += [
        ("alt_m", lambda f: f.state.alt_m),
        ("heading_deg", lambda f: f.state.heading_deg),
        ("pitch_deg", lambda f: float(np.degrees(f.state.pitch_rad))),
        ("roll_deg", lambda f: float(np.degrees(f.state.roll_rad))),
        ("nz_g", lambda f: f.state.nz_g),
        ("vt_mps", lambda f: f.state.vt_mps),
        ("alpha_deg", lambda f: float(np.degrees(f.state.alpha_rad))),
        ("north_m", lambda f: f.north_m),
        ("east_m", lambda f: f.east_m),
        ("ctl_elevator", lambda f: f.controls.elevator),
        ("ctl_aileron", lambda f: f.controls.aileron),
        ("ctl_rudder", lambda f: f.controls.rudder),
        ("ctl_throttle", lambda f: f.controls.throttle),
    ]
    return cols


@dataclass
class RunResult:
    spec: RunSpec
    aircraft: AircraftConfig
    recorder: Recorder
    stats: FrameStats
    frames: int
    duration_s: float
    plan_completed: bool = False
    error: str | None = None


class Run:
    """The assembled chain for one spec; `execute()` steps it to the end."""

    def __init__(self, spec: RunSpec, pilot: Pilot | None = None) -> None:
        self.spec = spec
        self.ac_cfg = load_config(spec.aircraft)
        self.plan = None
        if spec.plan is not None:
            self.plan, plan_src = load_plan(spec.plan)
            check_for_aircraft(
                self.plan, plan_src, self.ac_cfg, f"aircraft/{self.ac_cfg.name}.yaml"
            )
        self.aircraft = Aircraft(self.ac_cfg, dt_s=1.0 / spec.base_hz)
        if pilot is None and self.plan is not None:
            pilot = ScriptedPilot(
                self.plan,
                spec.profile,
                self.ac_cfg,
                self.aircraft.trim_controls,
                speed_mps=self.ac_cfg.initial.vt_mps,
                dt_s=1.0 / spec.pilot_hz,
                seed=spec.seed,
                plan_source=plan_src,
            )
        self.pilot: Pilot = pilot or HandsOff(self.aircraft.trim_controls)
        self.frame = Frame(state=self.aircraft.state, cue=cue_at_eye(self.aircraft.state))
        self.frame.controls = self.aircraft.trim_controls
        self._lat0, self._lon0 = self.aircraft.state.lat_deg, self.aircraft.state.lon_deg
        self.recorder = Recorder(log_columns())
        self.scheduler = Scheduler(
            [
                Task("pilot", spec.pilot_hz, self._step_pilot),
                Task("aircraft", spec.base_hz, self._step_aircraft),
                Task("recorder", spec.record_hz, self._record),
            ],
            base_hz=spec.base_hz,
        )

    def _step_pilot(self, k: int) -> None:
        self.frame.controls = self.pilot.step(self.frame.state)
        self.frame.segment = self.pilot.segment

    def _step_aircraft(self, k: int) -> None:
        s = self.aircraft.step(self.frame.controls)
        f = self.frame
        f.state, f.cue, f.t_s = s, cue_at_eye(s), (k + 1) * self.scheduler.dt_s
        lat0 = np.radians(self._lat0)
        f.north_m = np.radians(s.lat_deg - self._lat0) * EARTH_RADIUS_M
        f.east_m = np.radians(s.lon_deg - self._lon0) * EARTH_RADIUS_M * np.cos(lat0)

    def _record(self, k: int) -> None:
        self.recorder.record(self.frame)

    def execute(self, clock: Clock | None = None) -> RunResult:
        duration = self.spec.duration_s or MAX_PLAN_DURATION_S
        n = int(round(duration * self.spec.base_hz))
        stats = self.scheduler.run(n, clock or FastClock(), stop=lambda: self.pilot.done)
        return RunResult(
            spec=self.spec,
            aircraft=self.ac_cfg,
            recorder=self.recorder,
            stats=stats,
            frames=self.scheduler.tick,
            duration_s=self.scheduler.time_s(),
            plan_completed=self.plan is not None and self.pilot.done,
        )


def versions() -> dict[str, str]:
    import control
    import scipy

    return {
        "cosim": cosim.__version__,
        "jsbsim": jsbsim.__version__,
        "numpy": np.__version__,
        "scipy": scipy.__version__,
        "control": control.__version__,
        "python": sys.version.split()[0],
        "platform": _platform.platform(),
    }


def summary(result: RunResult) -> dict:
    spec = result.spec
    return {
        "aircraft": result.aircraft.name,
        "jsbsim_model": result.aircraft.model,
        "flight": {"plan": spec.plan or "hands-off", "profile": spec.profile},
        "plan_completed": result.plan_completed,
        "mca": None,
        "platform": None,
        "seed": spec.seed,
        "duration_s": result.duration_s,
        "frames": result.frames,
        "recorded_rows": len(result.recorder.rows),
        "collisions": None,
        "min_clearance_m": None,
        "workspace_saturation": None,
        "error": result.error,
        "versions": versions(),
        "config_hash": config.config_hash(spec, result.aircraft),
        "spec": config.to_plain(spec),
        "maneuvers": segment_stats(result.recorder.columns()) if result.recorder.rows else [],
        "realtime": result.stats.summary(),
    }


def _title(result: RunResult) -> str:
    spec = result.spec
    return f"{result.aircraft.name}: {spec.plan} plan, {spec.profile}, seed {spec.seed}"


def write_outputs(result: RunResult, out_dir: str | Path) -> Path:
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    result.recorder.write_csv(out / "log.csv")
    if result.spec.plan is not None:
        from cosim.report import plot_flight_path

        plot_flight_path(result.recorder, out / "flight_path.png", title=_title(result))
    write_atomic(out / "summary.json", json.dumps(summary(result), indent=2) + "\n")
    return out
