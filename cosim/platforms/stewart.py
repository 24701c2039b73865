"""Kinematics of a Stewart platform (six legs between a fixed base and the upper platform),
world frame x forward, y left, z up (the floor at z = 0), lengths in m.

Leg i runs from base joint b_i to upper joint u_i (upper-platform axes). Base pairs are centred
at the base circle's phase + 120°·k, upper pairs 60° from them, and leg i joins the base joint of
pair ⌊i/2⌋ to the nearer upper joint of the neighbouring upper pair, so the legs cross in the
usual zig-zag. For a platform pose (p, R), upper-platform origin and axes in the world:

  inverse, closed form:  l_i = |p + R·u_i − b_i|
  forward, by Newton:    r_i(p, R) = |p + R·u_i − b_i| − l_i = 0, each step solving
                         J·(δp, δθ) = −r with J's row i = (n_i, (R·u_i) × n_i), n_i the unit
                         leg, then p += δp, R = exp(δθ)·R; until max |r_i| ≤ FK_TOL_M.
  speeds:                l̇ = J·(v, ω), the same J (v the origin's, ω the angular velocity).

The inverse kinematics, the Jacobian, the forward kinematics and the leg-joint angles are
compiled (cosim.platforms.stewart_kernel).
"""

from __future__ import annotations

import math

import numpy as np

from cosim.platforms import stewart_kernel as kernel
from cosim.platforms.config import HexapodSpec, JointCircle

FK_TOL_M = 1e-12  # forward kinematics: every leg reproduced to this
FK_MAX_ITER = 30


def _circle(c: JointCircle, phase_offset_deg: float) -> list[np.ndarray]:
    out = []
    for k in range(3):
        mid = math.radians(c.phase_deg + phase_offset_deg + 120.0 * k)
        for s in (-1.0, 1.0):
            a = mid + s * math.radians(c.half_angle_deg)
            out.append(np.array([c.radius_m * math.cos(a), c.radius_m * math.sin(a), c.height_m]))
    return out


class Stewart:
    """The geometry of a hexapod spec: joints, leg limits, the neutral pose at mid-stroke."""

    def __init__(self, spec: HexapodSpec) -> None:
        a = spec.actuator
        self.base = np.array(_circle(spec.base, 0.0))  # (6, 3), world
        upper = _circle(spec.upper, 60.0)
        # leg i: base joint i to the upper joint nearest it of the neighbouring pairs
        order = [5, 0, 1, 2, 3, 4]
        self.upper = np.array([upper[j] for j in order])  # (6, 3), upper-platform axes
        self.l_min = a.min_length_m
        self.l_max = a.min_length_m + a.stroke_m
        mid = self.l_min + 0.5 * a.stroke_m
        # neutral: upright, centred over the base, every leg at mid-stroke
        d = self.upper[0] - self.base[0]
        horiz = math.hypot(d[0], d[1])
        if mid <= horiz:
            raise ValueError("the legs at mid-stroke cannot reach the upper joints")
        self.neutral_p = np.array([0.0, 0.0, math.sqrt(mid**2 - horiz**2) - d[2]])
        self.neutral_R = np.eye(3)
        self.l_neutral = self.legs(self.neutral_p, self.neutral_R)
        n0 = self.upper + self.neutral_p - self.base
        self.dir_neutral = n0 / np.linalg.norm(n0, axis=1)[:, None]  # each leg's mount axis

    def legs(self, p: np.ndarray, R: np.ndarray) -> np.ndarray:
        """Inverse kinematics: the six leg lengths of the pose."""
        return kernel.legs(_f64(p), _f64(R), self.upper, self.base)

    def jacobian(self, p: np.ndarray, R: np.ndarray) -> np.ndarray:
        """l̇ = J·(v, ω): row i is (n_i, (R·u_i) × n_i)."""
        return kernel.jacobian(_f64(p), _f64(R), self.upper, self.base)

    def pose(
        self, legs: np.ndarray, p0: np.ndarray, R0: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, int]:
        """Forward kinematics by Newton's method from (p0, R0): the pose, and the iterations
        it took. Raises ValueError if it does not converge (legs no pose can have)."""
        p, R = np.empty(3), np.empty((3, 3))
        k = kernel.pose(
            _f64(legs), _f64(p0), _f64(R0), self.upper, self.base, FK_TOL_M, FK_MAX_ITER, p, R
        )
        if k < 0:
            raise ValueError(f"forward kinematics did not converge for legs {np.round(legs, 4)}")
        return p, R, k

    def joint_angles(self, p: np.ndarray, R: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Each leg's angle (rad) from its neutral direction at its base joint (world) and at
        its upper joint (upper-platform axes)."""
        return kernel.joint_angles(_f64(p), _f64(R), self.upper, self.base, self.dir_neutral)


def _f64(x) -> np.ndarray:
    """x as the kernels take it: C-contiguous float64."""
    return np.ascontiguousarray(x, dtype=float)
