"""SIVOR classical washout (the SIVOR study, section 2.4, Figure 6), a block: parameters, state
and step.

Per frame, from the cue at the eye point (specific force f_B, angular rate ω_B, the aircraft's
gravity g_B, all in the aircraft's body axes: x forward, y right, z down):

1. Scaling and limiting of each input (gain, then a hard limit), per axis.
2. Translational channel, x/y/z of the platform's inertial frame I (NED-aligned, z down), in one
   of two forms (`translational.frame`):
   - `inertial` (the classical form, Reid & Nahon; the default): the specific force rotated
     into I by the *simulator cockpit's* commanded attitude of this frame (steps 3-4, which do not
     depend on translation), gravity added there: a_I = R_IS·f_B + (0, 0, g). A cockpit tilted
     to make a sustained f_x feels it through gravity, so the translational channel sees only
     a·(cos θ − 1); a coordinated turn (f_y ≈ 0) gives no sway, and the roll the rotational
     channel makes is partly compensated by the sway its own false lateral force asks for.
   - `body` (the form the SIVOR study's text suggests): a = f_B + g_B, the aircraft's
     acceleration in its own body axes, used as if it were the cockpit's: in a steady 60° turn
     a_y = g·sin 60°.
   Then eq. (3), s²/(s² + 2ζωn s + ωn²), optionally times s/(s + ωb) (`wb_rps` > 0: Reid &
   Nahon's third-order washout), integrated twice to a cockpit displacement. A sustained
   acceleration a leaves the cockpit at a/ωn² with zero velocity (second order, as the SIVOR study
   prints it) or returns it to neutral (third order).
3. Rotational channel, roll/pitch/yaw: ω through eq. (4), s/(s + ωn), integrated once to an angle:
   1/(s + ωn). A sustained rate Ω leaves the cockpit at Ω/ωn (small angles: the integrated body
   rate is taken as the Euler angle).
4. Tilt coordination: the longitudinal and lateral specific force through eq. (5),
   ωn²/(s² + 2ζωn s + ωn²), turned into a pitch and roll tilt through gravity:
   θ = asin(LPx/g), φ = −asin(LPy/g), so that the tilted cockpit feels f = g·sinθ forward. The
   ratio is clipped to the sine of `max_tilt_deg` (aggressive fighter flight has |f_x| > g for
   tens of seconds) and the tilt rate to `rate_limit_dps` (0 = off, as the SIVOR study prints
   it; 3 °/s keeps it below the canals' threshold, Groen & Bles).
5. Rail channel: how we read the SIVOR study's "second order low-pass filter that can also be
   represented by Equation 5" (its Figure 6 is not in the text): the longitudinal displacement
   of step 2 is split by eq. (5) with the rail's ζ and ωn; the low-frequency part goes to the
   rail, within ±`travel_m`, and the arm carries the rest. The rail's share is reported in
   `rail_m`; the total displacement `pos_I_m[0]` is unchanged, so the rail moves *how* the travel
   is made, not *what* is cued.

The cockpit attitude is the rotational angle plus the tilt (yaw has no tilt). Every filter is a
python-control transfer function discretized once (`cosim.lti`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Literal

import numpy as np

from cosim.config import num
from cosim.cueing.washout_kernel import SATURATED, washout_step
from cosim.frames import G0_MPS2, R_nb_rows
from cosim.lti import AxisFilters, DiscreteSS, hp1, hp2, integrated, lp2
from cosim.signals import Cue, MotionCommand

if TYPE_CHECKING:
    import control as ct

Vec3 = tuple[float, float, float]


@dataclass(frozen=True)
class Scaling:
    """Gain and hard limit on each input, per axis (x, y, z / roll, pitch, yaw)."""

    f_gain: Vec3 = (1.0, 1.0, 1.0)
    f_limit_mps2: Vec3 = (100.0, 100.0, 100.0)
    omega_gain: Vec3 = (1.0, 1.0, 1.0)
    omega_limit_dps: Vec3 = (1000.0, 1000.0, 1000.0)


@dataclass(frozen=True)
class Translational:
    zeta: Vec3 = (1.0, 1.0, 1.0)
    wn_rps: Vec3 = (2.5, 4.0, 4.0)
    wb_rps: Vec3 = (0.0, 0.0, 0.0)  # third-order break; 0 = none (the SIVOR study's eq. 3 alone)
    frame: Literal["inertial", "body"] = "inertial"


@dataclass(frozen=True)
class Rotational:
    wn_rps: Vec3 = (1.0, 1.0, 1.0)


@dataclass(frozen=True)
class Tilt:
    zeta: tuple[float, float] = (1.0, 1.0)  # x (pitch tilt), y (roll tilt)
    wn_rps: tuple[float, float] = (5.0, 8.0)
    rate_limit_dps: float = num(0.0, 0.0, 90.0)  # 0 = no limit
    max_tilt_deg: float = num(30.0, 1.0, 89.0)


@dataclass(frozen=True)
class Rail:
    zeta: float = num(0.7, 0.05, 5.0)
    wn_rps: float = num(0.6283, 0.001, 100.0, open_lo=True)
    travel_m: float = num(2.0, 0.0, 20.0)


@dataclass(frozen=True)
class WashoutParams:
    """A classical-washout preset (platforms/<platform>/<name>.yaml)."""

    name: str
    kind: str = "washout"
    description: str = ""
    scaling: Scaling = field(default_factory=Scaling)
    translational: Translational = field(default_factory=Translational)
    rotational: Rotational = field(default_factory=Rotational)
    tilt: Tilt = field(default_factory=Tilt)
    rail: Rail = field(default_factory=Rail)

    def __post_init__(self) -> None:
        for name, vals in (
            ("translational.zeta", self.translational.zeta),
            ("translational.wn_rps", self.translational.wn_rps),
            ("rotational.wn_rps", self.rotational.wn_rps),
            ("tilt.zeta", self.tilt.zeta),
            ("tilt.wn_rps", self.tilt.wn_rps),
        ):
            if any(not (v > 0) for v in vals):
                raise ValueError(f"{name}: every value must be > 0, got {list(vals)}")
        if any(not (v >= 0) for v in self.translational.wb_rps):
            wb = list(self.translational.wb_rps)
            raise ValueError(f"translational.wb_rps: every value must be >= 0, got {wb}")

    def capabilities(self) -> frozenset[str]:
        return frozenset({"channel_tfs"})

    # the paper's transfer functions, as printed: what the MCA runs and the Bode plot shows
    def channel_tfs(self) -> dict[str, list[ct.TransferFunction]]:
        tr, ro, ti, ra = self.translational, self.rotational, self.tilt, self.rail
        return {
            "translational": [
                hp2(z, w) * hp1(b) if b > 0 else hp2(z, w)
                for z, w, b in zip(tr.zeta, tr.wn_rps, tr.wb_rps)
            ],
            "rotational": [hp1(w) for w in ro.wn_rps],
            "tilt": [lp2(z, w) for z, w in zip(ti.zeta, ti.wn_rps)],
            "rail": [lp2(ra.zeta, ra.wn_rps)],
        }


class ClassicalWashout:
    """The washout block. `reset(cue)` starts it in steady state for that cue."""

    def __init__(self, p: WashoutParams, dt_s: float) -> None:
        self.p = p
        self.dt_s = dt_s
        tfs = p.channel_tfs()
        self.pos = AxisFilters([integrated(g, 2) for g in tfs["translational"]], dt_s)
        self.ang = AxisFilters([integrated(g, 1) for g in tfs["rotational"]], dt_s)
        self.tilt_lp = AxisFilters(tfs["tilt"], dt_s)
        self.rail_lp = DiscreteSS(tfs["rail"][0], dt_s)
        sc = p.scaling
        # per-axis constants as floats: a frame's arithmetic on 3-vectors is a few dozen float
        # operations, faster in the interpreter than as numpy calls
        self.f_gain, self.f_lim = tuple(map(float, sc.f_gain)), tuple(map(float, sc.f_limit_mps2))
        self.w_gain = tuple(map(float, sc.omega_gain))
        self.w_lim = tuple(math.radians(v) for v in sc.omega_limit_dps)
        self.sin_max = math.sin(math.radians(p.tilt.max_tilt_deg))
        self.tilt_step = math.radians(p.tilt.rate_limit_dps) * dt_s
        self.tilt = (0.0, 0.0)  # (pitch tilt θ, roll tilt φ), explicit state for the rate limit
        self.inertial = p.translational.frame == "inertial"
        self.saturated = 0  # frames where an input limit or the tilt bound clipped
        # the compiled step's constants (washout_kernel.washout_step) and its output
        self._scale = np.array([self.f_gain, self.f_lim, self.w_gain, self.w_lim])
        self._consts = np.array(
            [self.sin_max, self.tilt_step, float(self.inertial), float(p.rail.travel_m)]
        )
        self._out = np.empty(7)

    def _inputs(self, cue: Cue) -> tuple[list[float], list[float]]:
        f = _scaled(cue.f_P_B_mps2.tolist(), self.f_gain, self.f_lim)
        w = _scaled(cue.omega_B_rps.tolist(), self.w_gain, self.w_lim)
        return f, w

    def _acceleration(self, cue: Cue, euler: list[float]) -> list[float]:
        """The translational channel's input, scaled and limited (see the module's step 2)."""
        f = cue.f_P_B_mps2.tolist()
        if self.inertial:
            a = [r[0] * f[0] + r[1] * f[1] + r[2] * f[2] for r in R_nb_rows(*euler)]
            a[2] += G0_MPS2
        else:
            a = [v + g for v, g in zip(f, cue.g_B_mps2.tolist())]
        return _scaled(a, self.f_gain, self.f_lim)

    def _tilt_target(self, lp_xy: list[float]) -> tuple[float, float]:
        rx, ry, m = lp_xy[0] / G0_MPS2, lp_xy[1] / G0_MPS2, self.sin_max
        if abs(rx) > m or abs(ry) > m:
            self.saturated += 1
        return math.asin(min(max(rx, -m), m)), -math.asin(min(max(ry, -m), m))

    def _euler(self, ang: list[float]) -> list[float]:
        return [ang[0] + self.tilt[1], ang[1] + self.tilt[0], ang[2]]

    def reset(self, cue: Cue) -> MotionCommand:
        f, w = self._inputs(cue)
        self.ang.reset(w)
        self.tilt_lp.reset((f[0], f[1]))
        self.tilt = self._tilt_target(f[:2])
        a = self._acceleration(cue, self._euler(self.ang.output(w).tolist()))
        self.pos.reset(a)
        x0 = self.pos.f[0]
        self.rail_lp.reset(float(x0.C @ x0.x) + x0.D * a[0])
        self.saturated = 0
        return self.step(cue)

    def step(self, cue: Cue) -> MotionCommand:
        """The next command (compiled: `washout_kernel.washout_step`, `step_python`'s
        arithmetic)."""
        tilt, out = np.array(self.tilt), self._out
        saturated = washout_step(
            np.ascontiguousarray(cue.f_P_B_mps2, float),
            np.ascontiguousarray(cue.omega_B_rps, float),
            np.ascontiguousarray(cue.g_B_mps2, float),
            self._scale,
            self._consts,
            *self.ang.bank(),
            *self.tilt_lp.bank(),
            *self.pos.bank(),
            *self.rail_lp.bank(),
            tilt,
            out,
        )
        self.saturated += int(saturated == SATURATED)
        self.tilt = (float(tilt[0]), float(tilt[1]))
        return MotionCommand(out[:3].copy(), out[3:6].copy(), float(out[6]))

    def step_python(self, cue: Cue) -> MotionCommand:
        """`step` in the interpreter: the washout's frame as written (the module's steps 1-5),
        which the compiled step follows operation for operation."""
        f, w = self._inputs(cue)
        ang = self.ang.step(w).tolist()
        target = self._tilt_target(self.tilt_lp.step(f[:2]).tolist())
        if self.tilt_step > 0:
            step, (t0, t1) = self.tilt_step, self.tilt
            target = (
                t0 + min(max(target[0] - t0, -step), step),
                t1 + min(max(target[1] - t1, -step), step),
            )
        self.tilt = target
        euler = self._euler(ang)
        pos = self.pos.step(self._acceleration(cue, euler))
        travel = self.p.rail.travel_m
        rail = min(max(self.rail_lp.step(float(pos[0])), -travel), travel)
        return MotionCommand(pos_I_m=pos, euler_rad=np.array(euler), rail_m=rail)


def _scaled(v: list[float], gain: Vec3, limit: Vec3) -> list[float]:
    """Each axis times its gain, then held within ±its limit."""
    return [min(max(g * x, -lim), lim) for x, g, lim in zip(v, gain, limit)]


PARAMS, MCA = WashoutParams, ClassicalWashout  # this MCA kind (cosim.cueing.KINDS)
