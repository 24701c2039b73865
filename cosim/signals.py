"""Typed records passed between blocks, SI units, frames in names.

Vectors are numpy arrays of three floats in the frame their name says (B = aircraft body axes,
x forward, y right, z down).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from cosim.frames import G0_MPS2


@dataclass(frozen=True, slots=True)
class Controls:
    """Pilot controls in JSBSim's normalized command units.

    elevator, aileron, rudder in [-1, 1] (f16: elevator is a g command, negative = pull);
    throttle in [0, 1] (f16: 0.5 = military power, above that afterburner).
    yaw_trim: the yaw trim input, where the model has one (the f16's cancels its yaw damper).
    """

    elevator: float = 0.0
    aileron: float = 0.0
    rudder: float = 0.0
    throttle: float = 0.5
    yaw_trim: float = 0.0


@dataclass(frozen=True, slots=True, eq=False)
class AircraftState:
    """The aircraft after one JSBSim step, in SI units.

    f_cg_B_mps2: specific force at the CG (aerodynamic + propulsive + ground forces over mass).
    omega_B_rps / omega_dot_B_rps2: inertial angular rate (p, q, r) and its derivative.
    r_eye_B_m: eye point relative to the CG (moves as fuel burns).
    """

    t_s: float
    lat_deg: float
    lon_deg: float
    alt_m: float
    vt_mps: float
    roll_rad: float
    pitch_rad: float
    yaw_rad: float
    alpha_rad: float
    beta_rad: float
    mach: float
    g_mps2: float
    f_cg_B_mps2: np.ndarray = field(repr=False)
    omega_B_rps: np.ndarray = field(repr=False)
    omega_dot_B_rps2: np.ndarray = field(repr=False)
    r_eye_B_m: np.ndarray = field(repr=False)
    v_N_mps: np.ndarray = field(repr=False)
    throttle_pos: float = 0.0
    yaw_damper: float = 0.0  # the FCS's yaw-damper term, where the aircraft YAML names one

    @property
    def nz_g(self) -> float:
        """Load factor at the CG in standard g, about +1 in level flight (a g meter's sign)."""
        return float(-self.f_cg_B_mps2[2] / G0_MPS2)

    @property
    def heading_deg(self) -> float:
        return math.degrees(self.yaw_rad) % 360.0  # math on scalars: numpy's doubles


@dataclass(frozen=True, slots=True, eq=False)
class Cue:
    """Motion at the pilot's eye point P: what the MCA is asked to reproduce.

    g_B_mps2 is gravity in the same body axes, so f + g is the eye point's acceleration.
    """

    f_P_B_mps2: np.ndarray
    omega_B_rps: np.ndarray
    omega_dot_B_rps2: np.ndarray
    g_B_mps2: np.ndarray


@dataclass(frozen=True, slots=True, eq=False)
class MotionCommand:
    """What an MCA asks of the platform, in the simulator's inertial frame at neutral (x forward,
    y right, z down): the eye point's displacement from neutral (the rail's share included),
    the cockpit's attitude (roll, pitch, yaw; 3-2-1), and the share of the x travel the MCA
    gives a redundant long axis (a rail), which a platform without one ignores."""

    pos_I_m: np.ndarray
    euler_rad: np.ndarray
    rail_m: float = 0.0
