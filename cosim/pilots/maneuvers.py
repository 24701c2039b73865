"""Maneuvers: small state machines that turn the aircraft state into a `Demand` and end
themselves when their goal is reached.

Every maneuver has a `name` (the log's `segment`), `start(state, controls)`, `step(state)` and
`done`. Angles that Euler attitude cannot give through the vertical (the loop angle) are
integrated from the body pitch rate; heading change in a turn is the unwrapped heading.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from cosim.pilots.laws import Demand
from cosim.signals import AircraftState, Controls


@dataclass(frozen=True)
class Style:
    """How this maneuver is flown: the profile after variability, within the aircraft's limits."""

    g_onset_gps: float
    roll_rate_rps: float
    bank_rad: float
    pull_g: float
    throttle: float | None  # in pulls (loop, Immelmann): None holds speed, a number sets it
    speed_mps: float
    level_bank_max_rad: float
    vs_max_mps: float
    alt_kp: float  # m/s of climb per m of altitude error
    vs_kp: float  # g per m/s of vertical-speed error
    heading_kp: float


def _vertical_nz(s: AircraftState, vs_cmd: float, st: Style) -> float:
    """Load factor that holds a vertical speed at the current bank (cosθ/cosφ plus feedback)."""
    vs = -s.v_N_mps[2]
    cphi = max(math.cos(s.roll_rad), 0.2)
    return math.cos(s.pitch_rad) / cphi + st.vs_kp * (vs_cmd - vs)


def _hold_alt_vs(s: AircraftState, alt_ref: float, st: Style) -> float:
    return max(-st.vs_max_mps, min(st.vs_max_mps, st.alt_kp * (alt_ref - s.alt_m)))


def _wrap_deg(a: float) -> float:
    return (a + 180.0) % 360.0 - 180.0


class Maneuver:
    name = "maneuver"

    def __init__(self, name: str, style: Style) -> None:
        self.name = name
        self.style = style
        self.done = False
        self.t_s = 0.0
        self.dt_s = 1.0 / 120.0

    def start(self, s: AircraftState, controls: Controls, dt_s: float) -> None:
        self.t_s = 0.0
        self.dt_s = dt_s
        self.entry = s
        self.alt_ref = s.alt_m
        self.heading_ref = s.heading_deg

    def demand(self, s: AircraftState) -> Demand:
        raise NotImplementedError

    def step(self, s: AircraftState) -> Demand:
        d = self.demand(s)
        self.t_s += self.dt_s
        return d

    def recover(self, s: AircraftState) -> Demand:
        """Back to level flight: wings level, load factor near 1 g, vertical speed near zero."""
        st = self.style
        vs = -s.v_N_mps[2]
        if abs(s.nz_g - 1.0) < 0.15 and abs(vs) < 3.0 and abs(s.roll_rad) < math.radians(5):
            self.done = True
        return Demand(nz_g=_vertical_nz(s, 0.0, st), bank_rad=0.0, speed_mps=st.speed_mps)

    def _speed(self, d: Demand) -> Demand:
        st = self.style
        if st.throttle is None:
            return replace(d, speed_mps=st.speed_mps)
        return replace(d, throttle=st.throttle)


class Level(Maneuver):
    """Hold the entry altitude and heading and the plan's speed for `duration_s`."""

    def __init__(self, name: str, style: Style, duration_s: float) -> None:
        super().__init__(name, style)
        self.duration_s = duration_s

    def demand(self, s: AircraftState) -> Demand:
        st = self.style
        if self.t_s >= self.duration_s:
            self.done = True
        err = math.radians(_wrap_deg(self.heading_ref - s.heading_deg))
        bank = max(-st.level_bank_max_rad, min(st.level_bank_max_rad, st.heading_kp * err))
        nz = _vertical_nz(s, _hold_alt_vs(s, self.alt_ref, st), st)
        return Demand(nz_g=nz, bank_rad=bank, speed_mps=st.speed_mps)


class Turn(Maneuver):
    """A level turn through `heading_change_deg` (sign = direction) at the style's bank."""

    def __init__(self, name: str, style: Style, heading_change_deg: float) -> None:
        super().__init__(name, style)
        self.change = heading_change_deg
        self.turned = 0.0
        self.phase = "turn"

    def start(self, s: AircraftState, controls: Controls, dt_s: float) -> None:
        super().start(s, controls, dt_s)
        self.last_heading = s.heading_deg
        self.turned = 0.0
        self.phase = "turn"

    def demand(self, s: AircraftState) -> Demand:
        st = self.style
        self.turned += _wrap_deg(s.heading_deg - self.last_heading)
        self.last_heading = s.heading_deg
        sign = 1.0 if self.change >= 0 else -1.0
        left = abs(self.change) - sign * self.turned
        if self.phase == "turn":
            # roll out early by the heading gained while the bank comes off at the roll rate
            psi_dot = abs(math.degrees(s.g_mps2 * math.tan(s.roll_rad) / max(s.vt_mps, 1.0)))
            lead = 0.5 * psi_dot * abs(s.roll_rad) / st.roll_rate_rps
            if left <= lead:
                self.phase = "roll_out"
        bank = sign * st.bank_rad if self.phase == "turn" else 0.0
        if self.phase == "roll_out" and abs(math.degrees(s.roll_rad)) < 3.0:
            self.done = True
        nz = _vertical_nz(s, _hold_alt_vs(s, self.alt_ref, st), st)
        return Demand(nz_g=nz, bank_rad=bank, speed_mps=st.speed_mps)


class Loop(Maneuver):
    """Pull through `angle_deg` of pitch (360: a loop) with wings held in the loop plane, then
    recover to level flight (load factor back near 1 g, vertical speed near zero)."""

    unload_to_g = 1.0

    def __init__(self, name: str, style: Style, angle_deg: float = 360.0) -> None:
        super().__init__(name, style)
        self.angle_deg = angle_deg
        self.loop_deg = 0.0
        self.phase = "pull"

    def start(self, s: AircraftState, controls: Controls, dt_s: float) -> None:
        super().start(s, controls, dt_s)
        self.loop_deg = 0.0
        self.phase = "pull"

    def pulled(self, s: AircraftState) -> bool:
        """Integrate the loop angle; true once it is reached, less what the unload adds."""
        q = s.omega_B_rps[1]
        self.loop_deg += math.degrees(q) * self.dt_s
        # a linear unload from nz to the exit load factor turns the path by about half q·T more
        unload_s = max(s.nz_g - self.unload_to_g, 0.0) / self.style.g_onset_gps
        lead = 0.5 * math.degrees(abs(q)) * unload_s
        return self.loop_deg >= self.angle_deg - lead

    def demand(self, s: AircraftState) -> Demand:
        if self.phase == "pull" and self.pulled(s):
            self.phase = "recover"
        if self.phase == "recover":
            return self.recover(s)
        return self._speed(Demand(nz_g=self.style.pull_g, bank_rad=None, p_rps=0.0))


class Immelmann(Loop):
    """A half loop, a half roll to wings level on the reversed heading, then recovery."""

    unload_to_g = -1.0  # the roll starts inverted, holding the path at -1 g

    def __init__(self, name: str, style: Style) -> None:
        super().__init__(name, style, angle_deg=180.0)

    def demand(self, s: AircraftState) -> Demand:
        if self.phase == "pull":
            if not self.pulled(s):
                return self._speed(Demand(nz_g=self.style.pull_g, bank_rad=None, p_rps=0.0))
            self.phase = "roll"
        if self.phase == "roll":
            if abs(math.degrees(s.roll_rad)) < 5.0:
                self.phase = "recover"
            else:
                # hold the flight path while rolling: −1 g inverted, +1 g upright
                return self._speed(Demand(nz_g=math.cos(s.roll_rad), bank_rad=0.0))
        return self.recover(s)


class Roll(Maneuver):
    """A roll through `angle_deg` (sign = direction) at the style's roll rate, then recovery."""

    def __init__(self, name: str, style: Style, angle_deg: float) -> None:
        super().__init__(name, style)
        self.angle_deg = angle_deg
        self.rolled = 0.0
        self.phase = "roll"

    def start(self, s: AircraftState, controls: Controls, dt_s: float) -> None:
        super().start(s, controls, dt_s)
        self.rolled = 0.0
        self.phase = "roll"

    def demand(self, s: AircraftState) -> Demand:
        st = self.style
        p = s.omega_B_rps[0]
        self.rolled += math.degrees(p) * self.dt_s
        sign = 1.0 if self.angle_deg >= 0 else -1.0
        # stop commanding rate early by the angle the roll rate takes to decay
        lead = 0.5 * math.degrees(abs(p)) * abs(p) / max(st.roll_rate_rps, 1e-3)
        if self.phase == "roll" and abs(self.angle_deg) - sign * self.rolled <= lead:
            self.phase = "recover"
        if self.phase == "recover":
            return self.recover(s)
        # cos φ keeps some lift upward through the roll (−1 g inverted) so the path stays flatter
        return Demand(
            nz_g=math.cos(s.roll_rad),
            bank_rad=None,
            p_rps=sign * st.roll_rate_rps,
            speed_mps=st.speed_mps,
        )


class PitchDoublet(Maneuver):
    """+g then −g about 1 g for `half_period_s` each, then `after_s` of level flight."""

    def __init__(self, name: str, style: Style, dg: float, half_period_s: float, after_s: float):
        super().__init__(name, style)
        self.dg, self.half, self.after = dg, half_period_s, after_s

    def demand(self, s: AircraftState) -> Demand:
        t = self.t_s
        if t < self.half:
            nz = 1.0 + self.dg
        elif t < 2 * self.half:
            nz = 1.0 - self.dg
        else:
            nz = _vertical_nz(s, 0.0, self.style)
        if t >= 2 * self.half + self.after:
            self.done = True
        return Demand(nz_g=nz, bank_rad=0.0, speed_mps=self.style.speed_mps)


class Climb(Maneuver):
    """Change altitude by `altitude_change_m` at up to `vs_mps`, then level off (climb/descent)."""

    def __init__(self, name: str, style: Style, altitude_change_m: float, vs_mps: float) -> None:
        super().__init__(name, style)
        self.change, self.vs = altitude_change_m, vs_mps

    def demand(self, s: AircraftState) -> Demand:
        st = self.style
        target = self.entry.alt_m + self.change
        vs_cmd = max(-self.vs, min(self.vs, st.alt_kp * (target - s.alt_m)))
        vs = -s.v_N_mps[2]
        if abs(target - s.alt_m) < 5.0 and abs(vs) < 1.0:
            self.done = True
        err = math.radians(_wrap_deg(self.heading_ref - s.heading_deg))
        bank = max(-st.level_bank_max_rad, min(st.level_bank_max_rad, st.heading_kp * err))
        return Demand(nz_g=_vertical_nz(s, vs_cmd, st), bank_rad=bank, speed_mps=st.speed_mps)


AXES = ("elevator", "aileron", "rudder", "throttle")


class Step(Maneuver):
    """A step of `amplitude` on one control axis after `delay_s`, held for `hold_s`, then
    released, with the other controls frozen at their entry values (open loop): the clear
    leading edge the transport-delay test needs. `edge_t_s` is the step's time in the maneuver."""

    def __init__(
        self, name: str, style: Style, axis: str, amplitude: float, delay_s: float, hold_s: float
    ) -> None:
        super().__init__(name, style)
        if axis not in AXES:
            raise ValueError(f"step axis must be one of {', '.join(AXES)}, got {axis!r}")
        self.axis, self.amplitude, self.delay_s, self.hold_s = axis, amplitude, delay_s, hold_s
        self.edge_t_s = delay_s

    def start(self, s: AircraftState, controls: Controls, dt_s: float) -> None:
        super().start(s, controls, dt_s)
        self.held = controls
        self.stepped = replace(
            controls, **{self.axis: getattr(controls, self.axis) + self.amplitude}
        )

    def demand(self, s: AircraftState) -> Demand:
        t = self.t_s
        if t >= self.delay_s + self.hold_s:
            self.done = True
        on = self.delay_s <= t < self.delay_s + self.hold_s
        return Demand(raw=self.stepped if on else self.held)
