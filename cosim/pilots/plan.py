"""Flight plans and pilot profiles as data (data/plans/*.yaml), and the scripted pilot.

A plan is a list of maneuvers plus the profiles it can be flown with (`smooth`, `aggressive`).
A profile says how hard the pilot flies: g levels, g-onset rate, roll rate, bank, throttle. A seeded
variability scatters each maneuver's gains and timing a little, reproducibly: the same seed flies
the same flight, another seed "the same maneuver with small changes in control inputs".
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import numpy as np

from cosim import config, resources
from cosim.config import ConfigError, num
from cosim.pilots import maneuvers as mv
from cosim.pilots.laws import Demand, FlightControl, PilotGains
from cosim.signals import AircraftState, Controls

ManeuverType = Literal[
    "level", "turn", "loop", "immelmann", "roll", "pitch_doublet", "step", "climb", "descent"
]


@dataclass(frozen=True)
class Variability:
    """One-sigma scatter per maneuver, drawn from the run's seed (clipped at 3 sigma)."""

    gain_rel: float = num(0.03, 0.0, 0.3)  # g, bank, roll rate and g-onset, relative
    timing_s: float = num(0.3, 0.0, 5.0)  # level durations and step delays


@dataclass(frozen=True)
class Profile:
    """How hard the pilot flies."""

    g_onset_gps: float = num(2.0, 0.1, 20.0)
    roll_rate_dps: float = num(60.0, 1.0, 360.0)
    roll_accel_dps2: float = num(120.0, 1.0, 5000.0)  # how fast the roll rate builds up
    turn_bank_deg: float = num(60.0, 5.0, 85.0)
    loop_g: float = num(4.0, 1.5, 9.0)
    immelmann_g: float = num(4.0, 1.5, 9.0)
    doublet_g: float = num(0.5, 0.05, 3.0)
    throttle_max: float = num(0.5, 0.05, 1.0)  # speed holds never go above it
    pull_throttle: float | None = num(None, 0.0, 1.0)  # loop, Immelmann; None: hold speed
    level_bank_max_deg: float = num(20.0, 1.0, 45.0)
    climb_vs_mps: float = num(10.0, 0.5, 100.0)
    variability: Variability = field(default_factory=Variability)


@dataclass(frozen=True)
class ManeuverSpec:
    """One entry of a plan. Which keys a type takes is checked by `check_plan`."""

    type: ManeuverType
    name: str | None = None  # the log's segment name; default the type
    duration_s: float | None = num(None, 0.0, 3600.0)
    heading_change_deg: float | None = num(None, -1080.0, 1080.0)
    bank_deg: float | None = num(None, 1.0, 85.0)
    g: float | None = num(None, 1.0, 9.0)
    angle_deg: float | None = num(None, -1080.0, 1080.0)
    altitude_change_m: float | None = num(None, 0.0, 10000.0, open_lo=True)
    vs_mps: float | None = num(None, 0.5, 100.0)
    axis: Literal["elevator", "aileron", "rudder", "throttle"] | None = None
    amplitude: float | None = num(None, -2.0, 2.0)
    delay_s: float | None = num(None, 0.0, 600.0)
    hold_s: float | None = num(None, 0.0, 600.0)
    half_period_s: float | None = num(None, 0.1, 60.0)
    after_s: float | None = num(None, 0.0, 600.0)


# keys each maneuver type requires and accepts (besides type and name)
KEYS: dict[str, tuple[set[str], set[str]]] = {
    "level": ({"duration_s"}, set()),
    "turn": ({"heading_change_deg"}, {"bank_deg"}),
    "loop": (set(), {"g"}),
    "immelmann": (set(), {"g"}),
    "roll": ({"angle_deg"}, set()),
    "pitch_doublet": (set(), {"g", "half_period_s", "after_s"}),
    "step": ({"axis", "amplitude"}, {"delay_s", "hold_s"}),
    "climb": ({"altitude_change_m"}, {"vs_mps"}),
    "descent": ({"altitude_change_m"}, {"vs_mps"}),
}


@dataclass(frozen=True)
class Plan:
    name: str
    description: str = ""
    speed_mps: float | None = num(None, 20.0, 700.0)  # None: the aircraft's initial speed
    profiles: dict[str, Profile] = field(default_factory=dict)
    maneuvers: tuple[ManeuverSpec, ...] = ()


def check_plan(plan: Plan, source: str) -> None:
    """Each maneuver has the keys its type needs and no others."""
    if not plan.maneuvers:
        raise ConfigError(f"{source}: maneuvers: the plan has no maneuvers")
    if not plan.profiles:
        raise ConfigError(f"{source}: profiles: the plan defines no profile")
    for i, m in enumerate(plan.maneuvers):
        required, optional = KEYS[m.type]
        given = {k for k in ManeuverSpec.__dataclass_fields__ if getattr(m, k) is not None}
        given -= {"type", "name"}
        for k in sorted(required - given):
            raise ConfigError(f"{source}: maneuvers[{i}].{k}: missing key, a {m.type} needs it")
        for k in sorted(given - required - optional):
            allowed = ", ".join(sorted(required | optional)) or "none"
            raise ConfigError(
                f"{source}: maneuvers[{i}].{k}: not used by a {m.type} (its keys: {allowed})"
            )


def build_plan(data: dict, source: str) -> Plan:
    """A plan from in-memory data (what a plan YAML holds), checked like a loaded one."""
    plan = config.build(Plan, data, source)
    check_plan(plan, source)
    return plan


def load_plan(name_or_path: str | Path) -> tuple[Plan, str]:
    """`fighter` → plans/fighter.yaml along the search path (cosim.resources); a path as given.
    Returns the plan and its file name."""
    path = resources.find("plans", name_or_path)
    plan = config.load(Plan, path)
    check_plan(plan, str(path))
    return plan, str(path)


def check_for_aircraft(plan: Plan, source: str, aircraft: object, aircraft_source: str) -> None:
    """Every maneuver of the plan is one the aircraft may fly (its YAML's `maneuvers`)."""
    allowed = aircraft.maneuvers
    for i, m in enumerate(plan.maneuvers):
        if m.type not in allowed:
            raise ConfigError(
                f"{source}: maneuvers[{i}].type: '{m.type}' is not allowed for {aircraft.name} "
                f"({aircraft_source} allows: {', '.join(allowed)})"
            )


class ScriptedPilot:
    """Flies a plan's maneuvers in order; `segment` is the current one's name."""

    def __init__(
        self,
        plan: Plan,
        profile: str,
        aircraft: object,
        trim: Controls,
        speed_mps: float,
        dt_s: float,
        seed: int,
        plan_source: str = "plan",
    ) -> None:
        if profile not in plan.profiles:
            known = ", ".join(plan.profiles)
            raise ConfigError(f"{plan_source}: profiles: no profile '{profile}', known: {known}")
        prof = plan.profiles[profile]
        lim = aircraft.limits
        gains: PilotGains = aircraft.pilot
        self.dt_s = dt_s
        rng = np.random.default_rng(seed)
        speed = plan.speed_mps or speed_mps
        self.maneuvers = [
            _make(spec, prof, lim, gains, speed, rng, i) for i, spec in enumerate(plan.maneuvers)
        ]
        self.fc = FlightControl(
            gains,
            trim,
            dt_s,
            g_onset_gps=prof.g_onset_gps,
            roll_rate_rps=math.radians(prof.roll_rate_dps),
            roll_accel_rps2=math.radians(prof.roll_accel_dps2),
            throttle_max=prof.throttle_max,
            nz_max_g=lim.nz_max_g,
            nz_min_g=lim.nz_min_g,
            alpha_max_rad=math.radians(lim.alpha_max_deg),
        )
        self.index = 0
        self.started = False
        self.controls = trim
        self.segment = self.maneuvers[0].name
        self.done = False

    @property
    def current(self) -> mv.Maneuver:
        return self.maneuvers[min(self.index, len(self.maneuvers) - 1)]

    def step(self, s: AircraftState) -> Controls:
        if self.done:
            return self.controls
        m = self.current
        if not self.started:
            m.start(s, self.controls, self.dt_s)
            self.fc.g_onset = m.style.g_onset_gps
            self.fc.roll_rate = m.style.roll_rate_rps
            self.started = True
        d: Demand = m.step(s)
        self.segment = m.name
        self.controls = self.fc.step(d, s)
        if m.done:
            self.index += 1
            self.started = False
            self.done = self.index >= len(self.maneuvers)
        return self.controls


def _make(spec: ManeuverSpec, prof: Profile, lim, gains: PilotGains, speed, rng, i):
    var = prof.variability

    def scatter(x: float) -> float:
        return x * (1.0 + var.gain_rel * float(np.clip(rng.standard_normal(), -3, 3)))

    def jitter(x: float) -> float:
        return max(0.0, x + var.timing_s * float(np.clip(rng.standard_normal(), -3, 3)))

    # draw all four every time, in a fixed order, so one maneuver's draws never shift another's
    onset, roll, bank_f, g_f = (scatter(1.0) for _ in range(4))
    t_f = jitter(0.0)
    pull = spec.g or (prof.immelmann_g if spec.type == "immelmann" else prof.loop_g)
    bank = min(spec.bank_deg or prof.turn_bank_deg, lim.bank_max_deg)
    style = mv.Style(
        g_onset_gps=prof.g_onset_gps * onset,
        roll_rate_rps=math.radians(prof.roll_rate_dps) * roll,
        bank_rad=math.radians(min(bank * bank_f, lim.bank_max_deg)),
        pull_g=min(pull * g_f, lim.nz_max_g),
        throttle=None if prof.pull_throttle is None else min(prof.pull_throttle, prof.throttle_max),
        speed_mps=speed,
        level_bank_max_rad=math.radians(prof.level_bank_max_deg),
        vs_max_mps=prof.climb_vs_mps,
        alt_kp=gains.alt_kp,
        vs_kp=gains.vs_kp,
        heading_kp=gains.heading_kp,
    )
    name = spec.name or spec.type
    t = spec.type
    if t == "level":
        return mv.Level(name, style, spec.duration_s + t_f)
    if t == "turn":
        return mv.Turn(name, style, spec.heading_change_deg)
    if t == "loop":
        return mv.Loop(name, style)
    if t == "immelmann":
        return mv.Immelmann(name, style)
    if t == "roll":
        return mv.Roll(name, style, spec.angle_deg)
    if t == "pitch_doublet":
        dg = (spec.g or 1.0 + prof.doublet_g) - 1.0
        return mv.PitchDoublet(name, style, dg * g_f, spec.half_period_s or 1.0, spec.after_s or 3)
    if t == "step":
        delay = (spec.delay_s if spec.delay_s is not None else 1.0) + t_f
        hold = spec.hold_s if spec.hold_s is not None else 2.0
        return mv.Step(name, style, spec.axis, spec.amplitude, delay, hold)
    if t in ("climb", "descent"):
        sign = 1.0 if t == "climb" else -1.0
        vs = spec.vs_mps or prof.climb_vs_mps
        return mv.Climb(name, style, sign * spec.altitude_change_m, vs)
    raise AssertionError(f"maneuver type {t} at {i}")
