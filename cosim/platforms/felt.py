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

G_I = np.array([0.0, 0.0, G0_MPS2])


def rotation_log(R: np.ndarray) -> np.ndarray:
    """The rotation vector of a rotation matrix (axis times angle)."""
    c = (np.trace(R) - 1.0) / 2.0
    c = min(1.0, max(-1.0, c))
    angle = math.acos(c)
    v = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    if angle < 1e-9:
        return 0.5 * v
    return v * (angle / (2.0 * math.sin(angle)))


class FeltMotion:
    """Block: cockpit pose per frame → felt specific force and angular rate, cockpit axes."""

    def __init__(self, dt_s: float) -> None:
        self.dt_s = dt_s
        self.p = [np.zeros(3), np.zeros(3)]
        self.R_prev = np.eye(3)

    def reset(self, pos_I_m: np.ndarray, R: np.ndarray) -> None:
        """Start at rest in this pose."""
        self.p = [np.array(pos_I_m, float), np.array(pos_I_m, float)]
        self.R_prev = np.array(R, float)

    def step(self, pos_I_m: np.ndarray, R: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        dt = self.dt_s
        p2, p1 = self.p
        a = (pos_I_m - 2.0 * p1 + p2) / (dt * dt)
        f = R.T @ (a - G_I)
        w = rotation_log(self.R_prev.T @ R) / dt
        self.p = [p1, np.array(pos_I_m, float)]
        self.R_prev = np.array(R, float)
        return f, w


def cockpit_R(euler_rad: np.ndarray) -> np.ndarray:
    return R_nb(float(euler_rad[0]), float(euler_rad[1]), float(euler_rad[2]))
