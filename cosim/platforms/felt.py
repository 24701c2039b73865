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

    A frame is a few dozen float operations on 3-vectors: done on floats, not numpy calls."""

    def __init__(self, dt_s: float) -> None:
        self.dt_s = dt_s
        self.p = [[0.0] * 3, [0.0] * 3]
        self.R_prev = np.eye(3).tolist()

    def reset(self, pos_I_m: np.ndarray, R: np.ndarray) -> None:
        """Start at rest in this pose."""
        p = np.asarray(pos_I_m, float).tolist()
        self.p = [p, list(p)]
        self.R_prev = np.asarray(R, float).tolist()

    def step(self, pos_I_m: np.ndarray, R: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        dt = self.dt_s
        p, r = np.asarray(pos_I_m, float).tolist(), np.asarray(R, float).tolist()
        p2, p1 = self.p
        a = [(x - 2.0 * y + z) / (dt * dt) for x, y, z in zip(p, p1, p2)]
        a[2] -= G0_MPS2  # a − g, g = (0, 0, g)
        f = [r[0][j] * a[0] + r[1][j] * a[1] + r[2][j] * a[2] for j in range(3)]  # Rᵀ(a − g)
        q = self.R_prev
        dR = [
            [q[0][i] * r[0][j] + q[1][i] * r[1][j] + q[2][i] * r[2][j] for j in range(3)]
            for i in range(3)
        ]  # R_prevᵀ·R
        w = [x / dt for x in _rotation_log(dR)]
        self.p, self.R_prev = [p1, p], r
        return np.array(f), np.array(w)


def cockpit_R(euler_rad: np.ndarray) -> np.ndarray:
    return R_nb(float(euler_rad[0]), float(euler_rad[1]), float(euler_rad[2]))
