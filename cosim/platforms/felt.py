"""What the pilot feels from the cockpit's actual motion: specific force and angular rate in
cockpit axes (x forward, y right, z down), the `sim_*` columns of the log.

Given the eye point's position p and the cockpit attitude R (cockpit → simulator inertial frame,
z down) frame by frame: a = d²p/dt² by the second backward difference, f = Rᵀ(a − g) with
g = (0, 0, g); ω from the relative rotation of the last frame, ω = log(R_{k−1}ᵀ R_k) / dt. At
rest upright the cockpit feels f = (0, 0, −g), as the aircraft in level flight.
Both are centred half to one frame back: at 120 Hz that is 4–8 ms, well below any threshold of
the delay budget, and it is the same for every MCA.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from cosim.frames import G0_MPS2, R_nb


def rotation_log(R: np.ndarray) -> np.ndarray:
    """The rotation vector of a rotation matrix (axis times angle)."""
    return np.array(_rotation_log(R.tolist()))


def _rotation_log(r: list[list[float]]) -> list[float]:
    """`rotation_log` on the matrix's rows as floats."""
    c = (r[0][0] + r[1][1] + r[2][2] - 1.0) / 2.0
    c = min(1.0, max(-1.0, c))
    angle = math.acos(c)
    v = [r[2][1] - r[1][2], r[0][2] - r[2][0], r[1][0] - r[0][1]]
    k = 0.5 if angle < 1e-9 else angle / (2.0 * math.sin(angle))
    return [k * x for x in v]


class FeltMotion:
    """Block: cockpit pose per frame → felt specific force and angular rate, cockpit axes.

    A frame is a few dozen float operations on 3-vectors: compiled (`felt_step`)."""

    def __init__(self, dt_s: float) -> None:
        self.dt_s = dt_s
        self.p = np.zeros((2, 3))  # the eye's last two positions, the older first
        self.R_prev = np.eye(3)

    def reset(self, pos_I_m: np.ndarray, R: np.ndarray) -> None:
        """Start at rest in this pose."""
        self.p = np.array([pos_I_m, pos_I_m], float)
        self.R_prev = np.array(R, float)

    def step(self, pos_I_m: np.ndarray, R: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        p, R = np.ascontiguousarray(pos_I_m, float), np.ascontiguousarray(R, float)
        if p.shape != (3,) or R.shape != (3, 3):  # the kernel does not check its bounds
            raise ValueError(f"felt motion stepped with a {p.shape} position, {R.shape} attitude")
        f, w = np.empty(3), np.empty(3)
        felt_step(p, R, self.p, self.R_prev, self.dt_s, f, w)
        return f, w


_A = "float64[::1]"
_M = "float64[:, ::1]"


@njit(f"void({_A}, {_M}, {_M}, {_M}, float64, {_A}, {_A})", cache=True)
def felt_step(p, R, p_last, R_prev, dt, f, w):
    """One frame of FeltMotion: f = Rᵀ(a − g), a the second backward difference of p over
    p_last (the two positions before, the older first); ω = log(R_prevᵀ·R) / dt
    (`_rotation_log`'s arithmetic). p_last and R_prev then move on a frame."""
    a = np.empty(3)
    for i in range(3):
        a[i] = (p[i] - 2.0 * p_last[1, i] + p_last[0, i]) / (dt * dt)
    a[2] -= G0_MPS2  # a − g, g = (0, 0, g)
    for j in range(3):
        f[j] = R[0, j] * a[0] + R[1, j] * a[1] + R[2, j] * a[2]
    d = np.empty((3, 3))  # R_prevᵀ·R
    for i in range(3):
        for j in range(3):
            d[i, j] = R_prev[0, i] * R[0, j] + R_prev[1, i] * R[1, j] + R_prev[2, i] * R[2, j]
    c = (d[0, 0] + d[1, 1] + d[2, 2] - 1.0) / 2.0
    c = c if c > -1.0 else -1.0
    c = c if c < 1.0 else 1.0
    angle = math.acos(c)
    k = 0.5 if angle < 1e-9 else angle / (2.0 * math.sin(angle))
    w[0] = k * (d[2, 1] - d[1, 2]) / dt
    w[1] = k * (d[0, 2] - d[2, 0]) / dt
    w[2] = k * (d[1, 0] - d[0, 1]) / dt
    for i in range(3):
        p_last[0, i] = p_last[1, i]
        p_last[1, i] = p[i]
        for j in range(3):
            R_prev[i, j] = R[i, j]


def cockpit_R(euler_rad: np.ndarray) -> np.ndarray:
    return R_nb(float(euler_rad[0]), float(euler_rad[1]), float(euler_rad[2]))
