"""Inner control laws of the scripted pilot: demands (load factor, roll, speed) → controls.

A maneuver says *what* it wants (a `Demand`); `FlightControl` says how the stick, rudder and
throttle get it, with explicit state (integrators, the g-onset limiter) and per-aircraft gains from
the aircraft YAML. The same structure flies a g/rate-command fighter (feed-forward terms equal to
the FCS's own gains) and a conventional transport (feedback terms).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from cosim.config import num
from cosim.signals import AircraftState, Controls


@dataclass(frozen=True)
class PilotGains:
    """Per-aircraft gains of the scripted pilot (aircraft YAML, key `pilot`).

    Pitch: elevator = -(q_ff·q_cmd + nz_kp·e + nz_ki·∫e) + q_kd·(q − q_cmd), e = nz_cmd − nz,
    q_cmd = g/V·(nz_cmd − cosθ·cosφ) (the pitch rate that load factor gives).
    Roll: p_cmd = bank_kp·(φ_cmd − φ), limited to the profile's roll rate;
    aileron = p_ff·p_cmd + p_kp·(p_cmd − p).
    Yaw: rudder = −D + beta_kp·β + beta_ki·∫β, yaw trim = +D, with D the FCS's yaw-damper term
    when `cancel_yaw_damper`: the f16's damper (rudder + 100·r, no washout, gain scheduled on
    ground speed) would fight a steady turn; the pair cancels it inside its error summer while
    the rudder surface sees only the sideslip loop.
    Speed: throttle = trim + speed_kp·(V_cmd − V) + speed_ki·∫(V_cmd − V).
    """

    q_ff: float = num(0.0, 0.0, 50.0)
    nz_kp: float = num(0.05, 0.0, 5.0)
    nz_ki: float = num(0.1, 0.0, 5.0)
    q_kd: float = num(0.0, 0.0, 50.0)
    p_ff: float = num(0.3, 0.0, 10.0)
    p_kp: float = num(0.0, 0.0, 10.0)
    bank_kp: float = num(2.0, 0.1, 20.0)
    cancel_yaw_damper: bool = False
    beta_kp: float = num(0.0, -50.0, 50.0)
    beta_ki: float = num(0.0, -50.0, 50.0)
    speed_kp: float = num(0.05, 0.0, 1.0)
    speed_ki: float = num(0.01, 0.0, 1.0)
    elevator_min: float = num(-1.0, -1.0, 0.0)
    elevator_max: float = num(1.0, 0.0, 1.0)
    alt_kp: float = num(0.2, 0.0, 2.0)  # m/s of climb per m of altitude error
    vs_kp: float = num(0.03, 0.0, 1.0)  # g per m/s of vertical-speed error
    heading_kp: float = num(1.0, 0.0, 10.0)  # rad of bank per rad of heading error
    # the pilot reacts to a lagged load factor (first order): no pilot closes a loop at 60 Hz, and
    # without it the nz loop limit-cycles at the frame rate through the FCS
    nz_lag_s: float = num(0.1, 0.0, 2.0)


@dataclass(frozen=True, slots=True)
class Demand:
    """What a maneuver asks for this frame.

    nz_g: load factor (CG, g meter sign). Exactly one roll mode: bank_rad (a bank angle to hold)
    or p_rps (a roll rate). Exactly one speed mode: speed_mps (held with the throttle) or
    throttle (set directly). raw: the controls themselves, bypassing every law (a control step).
    """

    nz_g: float = 1.0
    bank_rad: float | None = 0.0
    p_rps: float | None = None
    speed_mps: float | None = None
    throttle: float | None = None
    raw: Controls | None = None


class FlightControl:
    """Demand → Controls, with the profile's g-onset and roll-rate limits and the envelope."""

    def __init__(
        self,
        gains: PilotGains,
        trim: Controls,
        dt_s: float,
        g_onset_gps: float,
        roll_rate_rps: float,
        roll_accel_rps2: float,
        throttle_max: float,
        nz_max_g: float,
        nz_min_g: float,
        alpha_max_rad: float,
    ) -> None:
        self.k = gains
        self.trim = trim
        self.dt = dt_s
        self.g_onset = g_onset_gps
        self.roll_rate = roll_rate_rps
        self.roll_accel = roll_accel_rps2
        self.throttle_max = throttle_max
        self.nz_max, self.nz_min = nz_max_g, nz_min_g
        self.alpha_max = alpha_max_rad
        # explicit state
        self.nz_cmd = 1.0
        self.nz_felt = 1.0  # the pilot's lagged sense of load factor
        self.p_cmd = 0.0
        self.nz_int = 0.0
        self.beta_int = 0.0
        self.speed_int = 0.0

    def reset_to(self, state: AircraftState) -> None:
        self.nz_cmd = self.nz_felt = state.nz_g

    def step(self, d: Demand, s: AircraftState) -> Controls:
        if d.raw is not None:
            self.nz_cmd, self.p_cmd, self.nz_felt = s.nz_g, s.omega_B_rps[0], s.nz_g
            return d.raw
        k, dt = self.k, self.dt
        # load factor: envelope, then the g-onset limit (what pilots fly), then alpha protection
        target = min(max(d.nz_g, self.nz_min), self.nz_max)
        step = self.g_onset * dt
        self.nz_cmd += min(max(target - self.nz_cmd, -step), step)
        nz_cmd = self.nz_cmd
        if s.alpha_rad > self.alpha_max:
            nz_cmd = min(nz_cmd, s.nz_g - 4.0 * (s.alpha_rad - self.alpha_max))
        g = s.g_mps2
        q_cmd = g / max(s.vt_mps, 1.0) * (nz_cmd - math.cos(s.pitch_rad) * math.cos(s.roll_rad))
        if k.nz_lag_s > 0:
            self.nz_felt += (s.nz_g - self.nz_felt) * min(1.0, dt / k.nz_lag_s)
        else:
            self.nz_felt = s.nz_g
        e = nz_cmd - self.nz_felt
        q = s.omega_B_rps[1]
        elev_unsat = -(k.q_ff * q_cmd + k.nz_kp * e + k.nz_ki * self.nz_int) + k.q_kd * (q - q_cmd)
        elevator = min(max(elev_unsat + self.trim.elevator, k.elevator_min), k.elevator_max)
        if elevator == elev_unsat + self.trim.elevator:  # integrate only when not saturated
            self.nz_int += e * dt

        if d.p_rps is not None:
            p_cmd = d.p_rps
        else:
            err = _wrap_pi((d.bank_rad or 0.0) - s.roll_rad)
            p_cmd = k.bank_kp * err
        p_cmd = min(max(p_cmd, -self.roll_rate), self.roll_rate)
        # a pilot's roll rate builds up: limit its change (the roll-acceleration onset)
        dp = self.roll_accel * dt
        self.p_cmd += min(max(p_cmd - self.p_cmd, -dp), dp)
        p_cmd = self.p_cmd
        p = s.omega_B_rps[0]
        aileron = float(min(max(k.p_ff * p_cmd + k.p_kp * (p_cmd - p) + self.trim.aileron, -1), 1))

        self.beta_int += s.beta_rad * dt
        rudder_loop = float(min(max(k.beta_kp * s.beta_rad + k.beta_ki * self.beta_int, -1), 1))
        damper = s.yaw_damper if k.cancel_yaw_damper else 0.0
        rudder = rudder_loop - damper + self.trim.rudder
        yaw_trim = damper + self.trim.yaw_trim

        if d.throttle is not None:
            throttle = d.throttle
            self.speed_int = 0.0
        else:
            v_err = (d.speed_mps if d.speed_mps is not None else s.vt_mps) - s.vt_mps
            throttle = self.trim.throttle + k.speed_kp * v_err + k.speed_ki * self.speed_int
            if 0.0 < throttle < self.throttle_max:
                self.speed_int += v_err * dt
        throttle = float(min(max(throttle, 0.0), self.throttle_max))
        return Controls(elevator, aileron, rudder, throttle, yaw_trim)


def _wrap_pi(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi
