"""Specific force and angular motion at the pilot's eye point P.

f_P = F/m + ω̇ × r + ω × (ω × r), r = eye point − CG in body axes, all from the *current* frame.
JSBSim's own `accelerations/a-pilot-*` uses the forces of the previous step (its Auxiliary model
runs before the forces are recomputed), so it lags this value by one step.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from cosim.signals import AircraftState, Cue


def cue_at_eye(s: AircraftState) -> Cue:
    """The cue an accelerometer and a gyro at the eye point would read, body axes (compiled:
    `_eye_cue`, the arithmetic of `cue_at_eye_python`)."""
    out = np.empty((4, 3))
    _eye_cue(
        np.ascontiguousarray(s.f_cg_B_mps2, float),
        np.ascontiguousarray(s.omega_B_rps, float),
        np.ascontiguousarray(s.omega_dot_B_rps2, float),
        np.ascontiguousarray(s.r_eye_B_m, float),
        s.roll_rad,
        s.pitch_rad,
        s.g_mps2,
        out,
    )
    return Cue(out[0], out[1], out[2], out[3])


def cue_at_eye_python(s: AircraftState) -> Cue:
    """`cue_at_eye` in the interpreter, as the module's formula reads."""
    w, wd, r = s.omega_B_rps, s.omega_dot_B_rps2, s.r_eye_B_m
    f = s.f_cg_B_mps2 + _cross(wd, r) + _cross(w, _cross(w, r))
    return Cue(f, w.copy(), wd.copy(), gravity_B(s.roll_rad, s.pitch_rad, s.g_mps2))


@njit(
    "void(float64[::1], float64[::1], float64[::1], float64[::1], float64, float64, float64, "
    "float64[:, ::1])",
    cache=True,
)
def _eye_cue(f_cg, w, wd, r, roll, pitch, g, out):
    """Into out's rows: f_P = F/m + ω̇ × r + ω × (ω × r), ω, ω̇, gravity in body axes."""
    wr0, wr1, wr2 = w[1] * r[2] - w[2] * r[1], w[2] * r[0] - w[0] * r[2], w[0] * r[1] - w[1] * r[0]
    out[0, 0] = f_cg[0] + (wd[1] * r[2] - wd[2] * r[1]) + (w[1] * wr2 - w[2] * wr1)
    out[0, 1] = f_cg[1] + (wd[2] * r[0] - wd[0] * r[2]) + (w[2] * wr0 - w[0] * wr2)
    out[0, 2] = f_cg[2] + (wd[0] * r[1] - wd[1] * r[0]) + (w[0] * wr1 - w[1] * wr0)
    for i in range(3):
        out[1, i] = w[i]
        out[2, i] = wd[i]
    cth, sth = math.cos(pitch), math.sin(pitch)
    sph, cph = math.sin(roll), math.cos(roll)
    out[3, 0] = g * -sth
    out[3, 1] = g * (cth * sph)
    out[3, 2] = g * (cth * cph)


def gravity_B(roll_rad: float, pitch_rad: float, g_mps2: float) -> np.ndarray:
    """Gravity (0, 0, g) in NED expressed in body axes."""
    cth = math.cos(pitch_rad)  # math on scalars: numpy's doubles here, at a tenth of the cost
    sth, sph, cph = math.sin(pitch_rad), math.sin(roll_rad), math.cos(roll_rad)
    return np.array([g_mps2 * -sth, g_mps2 * (cth * sph), g_mps2 * (cth * cph)])


def _cross(a, b) -> np.ndarray:
    """a × b for 3-vectors (np.cross costs ~10 µs a call; this ~1 µs)."""
    a0, a1, a2 = float(a[0]), float(a[1]), float(a[2])
    b0, b1, b2 = float(b[0]), float(b[1]), float(b[2])
    return np.array([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0])
