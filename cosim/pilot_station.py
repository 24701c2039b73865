"""Specific force and angular motion at the pilot's eye point P.

f_P = F/m + ω̇ × r + ω × (ω × r), r = eye point − CG in body axes, all from the *current* frame.
JSBSim's own `accelerations/a-pilot-*` uses the forces of the previous step (its Auxiliary model
runs before the forces are recomputed), so it lags this value by one step.
"""

from __future__ import annotations

import math

import numpy as np

from cosim.signals import AircraftState, Cue


def cue_at_eye(s: AircraftState) -> Cue:
    """The cue an accelerometer and a gyro at the eye point would read, body axes."""
    w, wd, r = s.omega_B_rps, s.omega_dot_B_rps2, s.r_eye_B_m
    f = s.f_cg_B_mps2 + _cross(wd, r) + _cross(w, _cross(w, r))
    return Cue(f, w.copy(), wd.copy(), gravity_B(s.roll_rad, s.pitch_rad, s.g_mps2))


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
