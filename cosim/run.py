"""One run: assemble a chain of blocks from a spec and step it on the scheduler.

Per tick, in order: pilot (reads the previous tick's aircraft state: the one feedback loop is
broken by that one-tick delay) → aircraft → pilot station → MCA → delay line → platform →
recorder. Without an MCA the chain stops at the pilot station. Before the first tick the MCA is
put in steady state for the trimmed aircraft and the platform moves from park to the pose that
matches it, so the flight starts without a transient. After the last tick the vestibular model
runs over the recorded ac_* and sim_* signals (the vest_* columns).
"""

from __future__ import annotations

import dataclasses
import hashlib
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from importlib import metadata
from typing import Literal

import numpy as np

import cosim
from cosim import config, resources
from cosim.aircraft import Aircraft, AircraftConfig, EnvelopeWatch, load_config, model_files
from cosim.config import ConfigError, num
from cosim.cueing import build_mca, capabilities, load_preset, preset_path
from cosim.delay import DelayLine, transport_pipeline
from cosim.frames import FT_TO_M
from cosim.pilot_station import cue_at_eye
from cosim.pilots import HandsOff, Pilot
from cosim.pilots.plan import Plan, ScriptedPilot, check_for_aircraft, load_plan
from cosim.platforms import build_platform, load_platform
from cosim.platforms.block import Box, box_fits_cached
from cosim.platforms.config import PlatformSpec
from cosim.recorder import Recorder
from cosim.scheduler import Clock, FastClock, FrameStats, Scheduler, Task
from cosim.signals import AircraftState, Controls, Cue, MotionCommand

EARTH_RADIUS_M = 6378137.0


MIN_RECORDED_ROWS = 2  # a correlation, a rate and a segment need two samples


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
    mca: str | None = None  # a preset of the platform (platforms/<platform>/<mca>.yaml)
    platform: str | None = None
    on_collision: Literal["halt", "continue"] | None = None  # None: the platform's own setting
    extra_latency_ms: float = num(0.0, 0.0, 10000.0)  # added to the host → motion link
    servo: bool = True  # False: ideal joints (the delay test's servo share)

    def __post_init__(self) -> None:
        if (self.mca is None) != (self.platform is None):
            raise ValueError(
                "mca, platform: a run with motion cueing needs both an MCA and a platform"
            )
        if self.plan is None and self.duration_s is None:
            raise ValueError("duration_s: a flight without a plan needs a duration")
        shortest = MIN_RECORDED_ROWS / min(self.record_hz, self.base_hz)
        if self.duration_s is not None and self.duration_s < shortest:
            raise ValueError(
                f"duration_s: {self.duration_s:g} s records fewer than {MIN_RECORDED_ROWS} rows "
                f"at {min(self.record_hz, self.base_hz):g} Hz; allowed at least {shortest:g} s"
            )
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
    cmd: MotionCommand | None = None
    plat: object | None = None  # PlatformFrame


_AXES = ("x_m", "y_m", "z_m", "roll_rad", "pitch_rad", "yaw_rad")
LIM_COLUMNS = tuple(f"lim_{a}" for a in _AXES) + ("lim_rail_m",)
POSE_COLUMNS = tuple(f"pose_{a}" for a in _AXES)


def log_columns(platform=None) -> list[tuple[str, object]]:
    """The log.csv columns recorded each frame, with their getters (vest_* come after the run);
    with a platform, its columns too (the rail, its joints: `joint_axes`)."""
    motion = platform is not None
    cols: list[tuple[str, object]] = [("t", lambda f: f.t_s), ("segment", lambda f: f.segment)]
    # vectors a whole at a time (one getter, its values as Python floats)
    cols += [(("ac_fx", "ac_fy", "ac_fz"), lambda f: f.cue.f_P_B_mps2.tolist())]
    cols += [(("ac_p", "ac_q", "ac_r"), lambda f: f.cue.omega_B_rps.tolist())]
    if motion:
        cols += [(("sim_fx", "sim_fy", "sim_fz"), lambda f: f.plat.f_B_mps2.tolist())]
        cols += [(("sim_p", "sim_q", "sim_r"), lambda f: f.plat.omega_B_rps.tolist())]
    cols += [
        ("alt_m", lambda f: f.state.alt_m),
        ("heading_deg", lambda f: f.state.heading_deg),
        ("pitch_deg", lambda f: math.degrees(f.state.pitch_rad)),  # numpy's doubles, faster
        ("roll_deg", lambda f: math.degrees(f.state.roll_rad)),
        ("nz_g", lambda f: f.state.nz_g),
    ]
    if motion:
        cols += [
            *[(name, lambda f, g=g: g(f.plat)) for name, g in platform.extra_columns],
            ("collision", lambda f: int(f.plat.collision)),
            ("clearance_m", lambda f: f.plat.clearance_m),
        ]
    cols += [
        ("vt_mps", lambda f: f.state.vt_mps),
        ("alpha_deg", lambda f: math.degrees(f.state.alpha_rad)),
        ("north_m", lambda f: f.north_m),
        ("east_m", lambda f: f.east_m),
        ("ctl_elevator", lambda f: f.controls.elevator),
        ("ctl_aileron", lambda f: f.controls.aileron),
        ("ctl_rudder", lambda f: f.controls.rudder),
        ("ctl_throttle", lambda f: f.controls.throttle),
    ]
    if motion:
        cols += [(("cmd_x_m", "cmd_y_m", "cmd_z_m"), lambda f: list(f.cmd.pos_I_m))]
        cols += [
            (("cmd_roll_rad", "cmd_pitch_rad", "cmd_yaw_rad"), lambda f: list(f.cmd.euler_rad))
        ]
        cols += [
            ("cmd_rail_m", lambda f: f.cmd.rail_m),
            ("saturated", lambda f: int(f.plat.saturated)),
            ("halted", lambda f: int(f.plat.halted)),
        ]
        cols += [(tuple(a.column for a in platform.joint_axes), lambda f: f.plat.q.tolist())]
        # the command after the envelope, and the eye's pose the joints give (forward kinematics)
        cols += [
            (
                LIM_COLUMNS,
                lambda f: [*f.plat.lim.pos_I_m, *f.plat.lim.euler_rad, f.plat.lim.rail_m],
            ),
            (POSE_COLUMNS, lambda f: list(f.plat.pose)),
        ]
    return cols


VEST_COLUMNS = [f"vest_{s}_{a}" for s in ("ac", "sim") for a in ("fx", "fy", "fz", "p", "q", "r")]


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
    platform: dict | None = None  # safety summary of the platform, when there is one
    log: dict[str, np.ndarray] | None = None  # log.csv's columns, once write_outputs wrote it


# statuses of a run that flew to its end; only "ok" is a valid result (the real platform could
# make the motion), the others' metrics are shown marked invalid
COMPLETED = ("ok", "collided", "halted", "incomplete")


def run_status(result: RunResult) -> tuple[str, str | None]:
    """`failed` (an error ended the run, or the aircraft left its envelope), `halted` (the
    platform's protection stopped it), `collided` (a collision was recorded and the run went
    on), `incomplete` (its plan had not ended at the run's cap), else `ok`; with the reason."""
    if result.error:
        return "failed", result.error
    p = result.platform
    if p is None:
        return _plan_status(result)
    where = f"least clearance {p['min_clearance_m']:.3f} m ({p['min_clearance_to']})"
    hits = f"{p['collisions']} collision(s), {p['collision_frames']} frames in contact"
    park = p.get("park_to_neutral") or {}
    park_note = ""
    if park.get("collisions"):
        park_note = (
            f"the move from park to the first pose touches {park['min_clearance_to']} "
            f"({park['collisions']} of {park['poses_checked']} poses checked, least clearance "
            f"{park['min_clearance_m']:.3f} m)"
        )
    also = f"; {park_note}" if park_note else ""
    # the flight's seconds whose motion the real platform did not make (in contact or halted)
    lost = f"; {p['seconds_lost_s']:.1f} s of the flight lost" if p.get("seconds_lost_s") else ""
    also = lost + also
    if p["halted"]:
        if not p["collision_frames"]:
            return "halted", (
                f"the platform's protection halted it before contact "
                f"(margin {p['protection_margin_m']:.2f} m): {where}{also}"
            )
        return "halted", f"the platform halted on a collision: {hits}, {where}{also}"
    if p["collision_frames"]:
        return "collided", f"{hits}, {where}: the real platform could not make this motion{also}"
    if park_note:
        return "collided", f"{park_note}: the real platform could not make this motion"
    return _plan_status(result)


def _plan_status(result: RunResult) -> tuple[str, str | None]:
    # a plan flown without a duration cap must end; one still flying at the cap did not
    if result.spec.plan is not None and result.spec.duration_s is None:
        if not result.plan_completed:
            return "incomplete", (
                f"plan '{result.spec.plan}' had not ended after {result.duration_s:g} s "
                "(the run's cap): its metrics describe a different flight"
            )
    return "ok", None


class Run:
    """The assembled chain for one spec; `execute()` steps it to the end."""

    def __init__(
        self,
        spec: RunSpec,
        pilot: Pilot | None = None,
        *,
        plan: Plan | None = None,
        mca_params: object | None = None,
        platform_spec: PlatformSpec | None = None,
    ) -> None:
        """The chain for `spec`. Its plan, MCA preset and platform are loaded by the names the
        spec gives, unless given here as objects built in memory (spec.plan is then only the
        plan's label)."""
        self.spec = spec
        self.ac_cfg = load_config(spec.aircraft)
        self.plan = None
        if spec.plan is not None:
            if plan is None:
                self.plan, plan_src = load_plan(spec.plan)
            else:
                self.plan, plan_src = plan, f"plan '{spec.plan}' (in memory)"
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
        # a scripted flight ends as failed when it leaves its envelope; a person at the
        # keyboard has the session's reset key instead
        self.envelope = None
        if self.plan is not None:
            terrain_m = self.aircraft.get_property("position/terrain-elevation-asl-ft") * FT_TO_M
            self.envelope = EnvelopeWatch(
                self.ac_cfg, terrain_m, 1.0 / spec.base_hz, f"aircraft/{self.ac_cfg.name}.yaml"
            )
        self.frame = Frame(state=self.aircraft.state, cue=cue_at_eye(self.aircraft.state))
        self.frame.controls = self.aircraft.trim_controls
        self.sampled_controls = self.aircraft.trim_controls  # as the aircraft got them last
        self._cue_source: Callable[[], Cue] | None = None
        self._lat0, self._lon0 = self.aircraft.state.lat_deg, self.aircraft.state.lon_deg
        self._cos_lat0 = math.cos(math.radians(self._lat0))
        self.mca = self.platform = self.mca_params = None
        self.cue_sink: list[Cue] | None = None  # collects each frame's cue (a known future)
        self.park_info: dict | None = None
        self.pipeline: list[dict] = []
        self.ctl_delay = self.cue_delay = self.delay = None
        tasks = [
            Task("pilot", spec.pilot_hz, self._step_pilot),
            Task("aircraft", spec.base_hz, self._step_aircraft),
        ]
        if spec.mca is not None:
            self._build_motion(mca_params, platform_spec)
            tasks.append(Task("motion", spec.base_hz, self._step_motion))
        tasks.append(Task("recorder", spec.record_hz, self._record))
        self.recorder = Recorder(log_columns(self.platform))
        self.scheduler = Scheduler(tasks, base_hz=spec.base_hz)

    # ---- hooks: how jobs change a chain (never by reaching into it) ----------------------------
    STAGES = ("pilot", "aircraft", "motion", "recorder")

    def replace_pilot(self, pilot: Pilot) -> None:
        """Fly with another pilot (the keyboard) from the next tick on."""
        self.pilot = pilot

    def restart(self) -> None:
        """Back to the initial condition mid-run (a session's reset key): the aircraft
        re-trimmed, the MCA in steady state again; the platform is not moved here, it goes to
        the MCA's new command within its limits. The pilot is the caller's to reset."""
        s = self.aircraft.reset()
        self.frame.state, self.frame.cue = s, cue_at_eye(s)
        self.cue0 = self.frame.cue
        if self.mca is not None:
            self.mca.reset(self.frame.cue)

    def replace_cue(self, source: Callable[[], Cue]) -> None:
        """Give the MCA `source()` each frame in place of the aircraft's cue at the eye (the
        delay test's handshake: the control step carried straight to the MCA)."""
        self._cue_source = source

    def add_task(self, task: Task, first: bool = False) -> None:
        """Run one more task on the scheduler, before the chain's stages or after them."""
        self.scheduler.insert(task, 0 if first else None)

    def stage(self, name: str) -> Callable[[int], None]:
        """The step a stage runs each tick (one of STAGES present in this chain)."""
        return self.scheduler.task(name).step

    def wrap_stage(
        self, name: str, wrap: Callable[[Callable[[int], None]], Callable[[int], None]]
    ) -> None:
        """Replace a stage's step by `wrap(step)`: a timer, a probe, work after it."""
        self.scheduler.replace_step(name, wrap(self.stage(name)))

    def wrap_block(self, name: str, wrap: Callable[[Callable], Callable]) -> None:
        """Inside the motion stage: call `wrap(step)` in place of the MCA's ("mca") or the
        platform's ("platform") step (a timer, a probe)."""
        self._block_steps[name] = wrap(self._block_steps[name])

    def _build_motion(self, mca_params, platform_spec: PlatformSpec | None) -> None:

        spec = self.spec
        dt = 1.0 / spec.base_hz
        self.platform_spec = platform_spec or load_platform(spec.platform)
        if not spec.servo:
            pipe = dataclasses.replace(self.platform_spec.pipeline, servo_bandwidth_hz=0.0)
            self.platform_spec = dataclasses.replace(self.platform_spec, pipeline=pipe)
        self.mca_params = mca_params or load_preset(spec.platform, spec.mca)
        self.mca = build_mca(self.mca_params, dt)
        self.platform = build_platform(self.platform_spec, dt, on_collision=spec.on_collision)
        self._check_planning_box()
        tp = transport_pipeline(self.platform_spec.pipeline, dt, spec.extra_latency_ms)
        self.pipeline = list(tp.budget)
        self.ctl_delay = DelayLine(tp.controls_frames)
        self.cue_delay = DelayLine(tp.cue_frames)
        self.delay = DelayLine(tp.command_frames)
        self.ctl_delay.reset(self.aircraft.trim_controls)
        self.cue_delay.reset(self.frame.cue)
        self.cue0 = self.frame.cue
        if "needs_future" in capabilities(self.mca_params):
            # what the MCA will be given: the reset's cue, the delay line's fill, each frame's
            lead = [self.cue0] * (1 + tp.cue_frames)
            if self.plan is None:
                raise ValueError("future: known needs a scripted flight (a plan)")
            self.mca.set_future(lead + cues_ahead(self.spec, self.plan, tp.controls_frames))
        cmd0 = self.mca.reset(self.frame.cue)
        self.delay.reset(cmd0)
        self.park_info = self.platform.park_to(cmd0)
        self.frame.cmd = cmd0
        self._block_steps = {"mca": self.mca.step, "platform": self.platform.step}

    def _check_planning_box(self) -> None:
        """An MCA that plans inside a box of its own (the MPC) must have it inside the
        platform's motion envelope: the envelope is what the platform can do, and a plan
        outside it is changed by the envelope on every frame it reaches there."""
        box_of = getattr(self.mca_params, "planning_box", None)
        if box_of is None:
            return
        rail_m, xyz_m, rpy_deg = box_of()
        box = Box(rail_m, tuple(xyz_m), tuple(rpy_deg))
        if not box_fits_cached(self.platform, box):
            self.platform.close()
            raise ConfigError(
                f"{preset_path(self.spec.platform, self.spec.mca)}: its box (rail {rail_m} m, "
                f"x y z {list(xyz_m)} m, roll pitch yaw {list(rpy_deg)} deg) is not inside "
                f"platform {self.platform_spec.name}'s motion envelope; allowed a box every "
                f"corner of which the platform reaches {self.platform.envelope_m:g} m clear "
                "(scripts/neutral_search.py prints the share of a box that fits)"
            )

    def _step_pilot(self, k: int) -> None:
        self.frame.controls = self.pilot.step(self.frame.state)
        self.frame.segment = self.pilot.segment

    def _step_aircraft(self, k: int) -> None:
        c = self.frame.controls
        if self.ctl_delay is not None:
            c = self.ctl_delay.step(c)
        self.sampled_controls = c
        s = self.aircraft.step(c)
        if self.envelope is not None:
            self.envelope.check(s)
        f = self.frame
        f.state, f.cue, f.t_s = s, cue_at_eye(s), (k + 1) * self.scheduler.dt_s
        if self.cue_sink is not None:
            self.cue_sink.append(f.cue)
        # math, not numpy, on scalars: the same doubles (the same libm), a tenth of the cost
        f.north_m = math.radians(s.lat_deg - self._lat0) * EARTH_RADIUS_M
        f.east_m = math.radians(s.lon_deg - self._lon0) * EARTH_RADIUS_M * self._cos_lat0

    def _step_motion(self, k: int) -> None:
        f = self.frame
        cue = f.cue if self._cue_source is None else self._cue_source()
        f.cmd = self._block_steps["mca"](self.cue_delay.step(cue))
        f.plat = self._block_steps["platform"](self.delay.step(f.cmd))

    def _record(self, k: int) -> None:
        self.recorder.record(self.frame)

    def execute(self, clock: Clock | None = None, progress=None) -> RunResult:
        """Step to the end of the plan (or the duration). An exception inside a block ends the
        run: the frames recorded so far are kept and the error is in the result."""
        duration = self.spec.duration_s or MAX_PLAN_DURATION_S
        n = int(round(duration * self.spec.base_hz))
        error = None
        stats = FrameStats(1.0 / self.spec.base_hz)
        chunk = int(10 * self.spec.base_hz)  # report progress every 10 s of flight
        try:
            done = 0
            while done < n:
                part = self.scheduler.run(
                    min(chunk, n - done), clock or FastClock(), stop=lambda: self.pilot.done
                )
                stats.compute_s += part.compute_s
                stats.lateness_s += part.lateness_s
                done += part.frames
                if progress is not None:
                    progress(self.scheduler.time_s())
                if self.pilot.done or part.frames < min(chunk, n - done + part.frames):
                    break
        except Exception as e:  # noqa: BLE001 - any block failure ends this run, not the campaign
            error = f"{type(e).__name__}: {e}"
        return self.execute_result(stats, error)

    def execute_result(self, stats: FrameStats, error: str | None = None) -> RunResult:
        """The result of the run as it stands (what `execute` returns at its end)."""
        result = RunResult(
            spec=self.spec,
            aircraft=self.ac_cfg,
            recorder=self.recorder,
            stats=stats,
            frames=self.scheduler.tick,
            duration_s=self.scheduler.time_s(),
            plan_completed=self.plan is not None and self.pilot.done,
            error=error,
        )
        if self.platform is not None:
            result.platform = self._platform_summary()
        return result

    def _platform_summary(self) -> dict:
        info = dict(self.park_info or {})
        info.pop("trajectory", None)
        return {
            **self.platform.safety_summary(),
            "mca_saturation_frames": int(getattr(self.mca, "saturated", 0)),
            "park_to_neutral": info,
            "pipeline": self.pipeline,
        }


def _file_digest(path, root) -> str:
    """A file's content hash, named by its path under `root` (its name when elsewhere)."""
    path, root = path.resolve(), root.resolve()
    name = path.relative_to(root) if path.is_relative_to(root) else path.name
    return f"{name}:{hashlib.sha256(path.read_bytes()).hexdigest()}"


def run_hash(spec: RunSpec) -> str:
    """Hash of everything that decides a run's result: the spec, every file it reads (the
    aircraft's YAML and JSBSim model files, the plan, platform.yaml, its URDF and the preset)
    and the versions of cosim, JSBSim and PyBullet."""
    ac = load_config(spec.aircraft)
    parts: list = [config.to_plain(spec), config.to_plain(ac)]
    parts += [_file_digest(p, p.parent.parent) for p in model_files(ac)]
    if spec.plan is not None:
        parts.append(resources.find("plans", spec.plan).read_text())
    if spec.platform is not None:
        pspec = load_platform(spec.platform)
        parts += [config.to_plain(pspec), preset_path(spec.platform, spec.mca).read_text()]
        if getattr(pspec, "urdf", None):  # a platform kind built from its YAML has none
            parts.append(_file_digest(pspec.folder / pspec.urdf, pspec.folder))
    parts += [cosim.__version__, metadata.version("jsbsim"), metadata.version("pybullet")]
    return config.config_hash(*parts)


def cues_ahead(spec: RunSpec, plan: Plan, controls_frames: int) -> list[Cue]:
    """A scripted flight's cues frame by frame, known before it flies (what an MPC with
    `future: known` is given): the same aircraft, plan and seed flown without motion, its
    controls delayed as in the full chain. The aircraft and its pilot never depend on the
    platform, so these are the cues the full chain will have."""

    pre = Run(dataclasses.replace(spec, mca=None, platform=None), plan=plan)
    pre.ctl_delay = DelayLine(controls_frames)
    pre.ctl_delay.reset(pre.aircraft.trim_controls)
    pre.cue_sink = []
    result = pre.execute()
    if result.error:
        raise RuntimeError(f"the flight ahead of the run failed: {result.error}")
    return pre.cue_sink
