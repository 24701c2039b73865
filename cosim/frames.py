"""Rotations, frame changes and unit conversions.

This is the only module that knows feet, pounds and degrees: everything else is SI and radians.
Frames: aircraft body axes x forward, y right, z down; the local NED frame x north, y east, z down;
JSBSim's structural frame x aft, y right, z up (inches).
"""

from __future__ import annotations

import math

import numpy as np

FT_TO_M = 0.3048
IN_TO_M = 0.0254
SLUG_TO_KG = 14.593902937
LBF_TO_N = 4.4482216152605
KT_TO_MPS = 1852.0 / 3600.0
G0_MPS2 = 9.80665  # standard gravity, used only where a "g" unit is asked for
DEG = np.pi / 180.0


def structural_to_body_m(xyz_in: np.ndarray) -> np.ndarray:
    """A vector in JSBSim structural axes (in, x aft, z up) to body axes (m, x fwd, z down)."""
    x, y, z = xyz_in
    return np.array([-x, y, -z]) * IN_TO_M


def R_nb_rows(roll_rad: float, pitch_rad: float, yaw_rad: float) -> list[list[float]]:
    """`R_nb` as rows of floats, for arithmetic on 3-vectors in the interpreter."""
    cf, sf = math.cos(roll_rad), math.sin(roll_rad)
    ct, st = math.cos(pitch_rad), math.sin(pitch_rad)
    cp, sp = math.cos(yaw_rad), math.sin(yaw_rad)
    return [
        [ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp],
        [ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp],
        [-st, sf * ct, cf * ct],
    ]


def R_nb(roll_rad: float, pitch_rad: float, yaw_rad: float) -> np.ndarray:
    """Rotation matrix from body to NED (v_N = R_nb @ v_B), 3-2-1 Euler angles."""
    return np.array(R_nb_rows(roll_rad, pitch_rad, yaw_rad))
