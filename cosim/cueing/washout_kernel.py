"""The classical washout's frame compiled (numba): its four filter banks stepped by the LTI
kernel's own loop (`lti_kernel.step_loop`), and between them the inputs' scaling, the tilt's
target and rate limit, the translational channel's input and the rail's share. In the
interpreter the glue between the filters was some eighty float operations and four kernel calls
a frame, the largest part of the MCA stage.

Each step is `ClassicalWashout`'s Python (`_inputs`, `_tilt_target`, `_acceleration`,
`frames.R_nb_rows`), operation for operation, with Python's min and max (the first argument
unless the second is strictly beyond it), so the command is the same to the bit;
tests/test_cueing.py holds the two together.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from cosim.frames import G0_MPS2
from cosim.lti_kernel import step_loop

_step = njit(cache=True, inline="always")(step_loop)

SATURATED = 1  # washout_step's answer when an input limit or the tilt bound clipped
_A, _M = "float64[::1]", "float64[:, ::1]"
_BANK = f"{_M}, {_M}, {_M}, {_A}, {_A}, {_A}"  # A, B, C, D, x, work


@njit(cache=True, inline="always")
def _clip(x: float, lo: float, hi: float) -> float:
    """min(max(x, lo), hi) as Python computes it (NaN stays NaN)."""
    x = lo if lo > x else x
    return hi if hi < x else x


@njit(cache=True, inline="always")
def _scaled(v: np.ndarray, gain: np.ndarray, limit: np.ndarray, out: np.ndarray) -> None:
    for i in range(3):
        out[i] = _clip(gain[i] * v[i], -limit[i], limit[i])


@njit(
    f"int64({_A}, {_A}, {_A}, {_M}, {_A}, {_BANK}, {_BANK}, {_BANK}, {_BANK}, {_A}, {_A})",
    cache=True,
)
def washout_step(
    f, w, g, scale, consts, aA, aB, aC, aD, ax, aw, tA, tB, tC, tD, tx, tw, pA, pB, pC, pD, px,
    pw, rA, rB, rC, rD, rx, rw, tilt, out
):  # fmt: skip
    """One frame of `ClassicalWashout.step` for the cue (f at the eye, ω, g, body axes).
    scale: its rows f_gain, f_lim, w_gain, w_lim; consts: sin(max tilt), the tilt's step a
    frame (0: no limit), 1 for the inertial form, the rail's travel. The banks: rotational
    (a*), tilt low-pass (t*), translational (p*), rail (r*), each stepped in place; tilt, the
    (pitch, roll) tilt, likewise. out: the displacement, the attitude, the rail's share."""
    sin_max, tilt_step, inertial, travel = consts[0], consts[1], consts[2], consts[3]
    fs, ws = np.empty(3), np.empty(3)
    _scaled(f, scale[0], scale[1], fs)
    _scaled(w, scale[2], scale[3], ws)
    ang = np.empty(3)
    _step(aA, aB, aC, aD, ax, ws, ang, aw)
    lp = np.empty(2)
    _step(tA, tB, tC, tD, tx, fs[:2], lp, tw)
    rx_, ry_ = lp[0] / G0_MPS2, lp[1] / G0_MPS2
    saturated = 0
    if abs(rx_) > sin_max or abs(ry_) > sin_max:
        saturated = SATURATED
    target0 = math.asin(_clip(rx_, -sin_max, sin_max))
    target1 = -math.asin(_clip(ry_, -sin_max, sin_max))
    if tilt_step > 0:
        target0 = tilt[0] + _clip(target0 - tilt[0], -tilt_step, tilt_step)
        target1 = tilt[1] + _clip(target1 - tilt[1], -tilt_step, tilt_step)
    tilt[0], tilt[1] = target0, target1
    roll, pitch, yaw = ang[0] + target1, ang[1] + target0, ang[2]
    a = np.empty(3)
    if inertial:
        cf, sf = math.cos(roll), math.sin(roll)
        ct, st = math.cos(pitch), math.sin(pitch)
        cp, sp = math.cos(yaw), math.sin(yaw)
        a[0] = ct * cp * f[0] + (sf * st * cp - cf * sp) * f[1] + (cf * st * cp + sf * sp) * f[2]
        a[1] = ct * sp * f[0] + (sf * st * sp + cf * cp) * f[1] + (cf * st * sp - sf * cp) * f[2]
        a[2] = -st * f[0] + sf * ct * f[1] + cf * ct * f[2]
        a[2] += G0_MPS2
    else:
        for i in range(3):
            a[i] = f[i] + g[i]
    a_s, pos = np.empty(3), np.empty(3)
    _scaled(a, scale[0], scale[1], a_s)
    _step(pA, pB, pC, pD, px, a_s, pos, pw)
    u, y = np.empty(1), np.empty(1)
    u[0] = pos[0]
    _step(rA, rB, rC, rD, rx, u, y, rw)
    for i in range(3):
        out[i] = pos[i]
    out[3], out[4], out[5] = roll, pitch, yaw
    out[6] = _clip(y[0], -travel, travel)
    return saturated
