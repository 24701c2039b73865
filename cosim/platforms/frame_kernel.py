"""The platform block's per-frame arithmetic compiled (numba): the workspace limiter's soft clip
(`soft_clip`, the one the interpreter and the arm's envelope kernel both call), and the checks of
a frame once the joints have moved: the invariants (every joint within its position, speed and
acceleration limits), the tracking checks (the pose against the limited command, this frame's
and the servo's lag ago) and the pose's Euler angles. In the interpreter the checks were some
hundred float operations on 3- and 7-vectors a frame, a third of the platform block's own time.

The arithmetic is the interpreter's, operation for operation and in its order (the limits'
tolerances, the speeds as differences over dt, `frames.R_nb_rows`, the trace summed row by row,
`math.remainder` as CPython computes it), so the counts and the log are the same to the bit.
tests/test_frame_kernel.py checks them against numpy's, SciPy's and CPython's formulations.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

WORKSPACE_FILL = 0.9  # the workspace limiter uses this share of each axis's margin
SOFT_KNEE = 0.8  # ... linear up to this share of it, then easing in
TRACK_M, TRACK_RAD = 0.02, math.radians(2.0)  # a pose off its command by more is counted
_COS_TRACK = math.cos(TRACK_RAD)
TWO_PI = 2.0 * math.pi
# frame_checks' answer, bit by bit
LIMIT_BROKEN, OFF_LAGGED, OFF_NOW = 1, 2, 4
_A = "float64[::1]"
_M = "float64[:, ::1]"


@njit("float64(float64, float64, float64)", cache=True)
def soft_clip(x: float, hi: float, lo: float) -> float:
    """x unchanged within ±SOFT_KNEE of the bound, then approaching the bound exponentially
    with a continuous slope (hi for positive x, lo (a magnitude) for negative)."""
    bound = (hi if x >= 0 else lo) * WORKSPACE_FILL
    a = abs(x)
    knee = SOFT_KNEE * bound
    if a <= knee or bound <= 0:
        return x if bound > 0 else 0.0
    soft = bound - (bound - knee) * math.exp(-(a - knee) / (bound - knee))
    return math.copysign(soft, x)


@njit(cache=True, inline="always")
def _remainder_2pi(x: float) -> float:
    """math.remainder(x, 2π), by CPython's algorithm (numba has no math.remainder)."""
    if abs(x) <= math.pi:  # the nearest multiple is 0 (at ±π, the even one)
        return x
    ax = abs(x)
    m = np.fmod(ax, TWO_PI)
    c = TWO_PI - m
    if m < c:
        r = m
    elif m > c:
        r = -c
    else:
        r = m - 2.0 * np.fmod(0.5 * (ax - m), TWO_PI)
    return math.copysign(1.0, x) * r


@njit(cache=True, inline="always")
def euler_321(R: np.ndarray, out: np.ndarray, i: int) -> None:
    """Roll, pitch, yaw (3-2-1) of a body-to-inertial rotation into out[i:i + 3]."""
    s = -R[2, 0]
    s = s if s < 1.0 else 1.0
    s = s if s > -1.0 else -1.0
    out[i] = math.atan2(R[2, 1], R[2, 2])
    out[i + 1] = math.asin(s)
    out[i + 2] = math.atan2(R[1, 0], R[0, 0])


@njit(cache=True, inline="always")
def off_track(pos: np.ndarray, euler: np.ndarray, p: np.ndarray, R: np.ndarray) -> bool:
    """The pose (p, R) differs from the command (pos, euler) by more than TRACK_M on an axis
    or TRACK_RAD in attitude (the angle of the rotation between them: ½(tr(Rcᵀ·R) − 1))."""
    for i in range(3):
        if abs(p[i] - pos[i]) > TRACK_M:
            return True
    cf, sf = math.cos(euler[0]), math.sin(euler[0])
    ct, st = math.cos(euler[1]), math.sin(euler[1])
    cp, sp = math.cos(euler[2]), math.sin(euler[2])
    trace = ct * cp * R[0, 0]
    trace += (sf * st * cp - cf * sp) * R[0, 1]
    trace += (cf * st * cp + sf * sp) * R[0, 2]
    trace += ct * sp * R[1, 0]
    trace += (sf * st * sp + cf * cp) * R[1, 1]
    trace += (cf * st * sp - sf * cp) * R[1, 2]
    trace += -st * R[2, 0]
    trace += sf * ct * R[2, 1]
    trace += cf * ct * R[2, 2]
    return 0.5 * (trace - 1.0) < _COS_TRACK


@njit(cache=True, inline="always")
def limits_broken(q: np.ndarray, tol: np.ndarray, dt: float, hist: np.ndarray, known: int) -> bool:
    """Any joint outside its position limits (NaN is), or, from the last frame's joints
    (hist[0], when known ≥ 1), faster than its speed limit, or, from the last frame's speeds
    (hist[1], when known ≥ 2), changing speed faster than its acceleration limit. tol: the
    limits with their rounding tolerance (lower, upper, speed, acceleration). hist becomes
    this frame's joints and speeds."""
    bad = False
    for i in range(len(q)):
        if not (tol[0, i] <= q[i] <= tol[1, i]):
            bad = True
        if known >= 1:
            v = (q[i] - hist[0, i]) / dt
            if abs(v) > tol[2, i]:
                bad = True
            if known >= 2 and abs(v - hist[1, i]) / dt > tol[3, i]:
                bad = True
            hist[1, i] = v
        hist[0, i] = q[i]
    return bad


@njit(
    f"int64({_A}, {_M}, float64, {_M}, int64, {_A}, {_M}, {_A}, {_A}, {_M}, int64, int64, "
    f"float64, {_A})",
    cache=True,
)
def frame_checks(q, tol, dt, hist, known, p, R, pos, euler, lims, head, lag_k, lag_f, pose):
    """One frame's checks: `limits_broken`; the limited command (pos, euler) written into the
    ring of the last ones (lims, its newest row at head); the pose off this frame's command
    and off the one of the servo's lag ago (lag_k + lag_f frames, linear between two; the
    angles' difference wrapped to ±π), each by `off_track`; the pose (p, its Euler angles) into
    `pose`. The flags LIMIT_BROKEN, OFF_LAGGED and OFF_NOW that hold."""
    flags = LIMIT_BROKEN if limits_broken(q, tol, dt, hist, known) else 0
    n = lims.shape[0]
    for i in range(3):
        lims[head, i] = pos[i]
        lims[head, 3 + i] = euler[i]
    a = lims[(head - lag_k) % n]
    b = lims[(head - 1 - lag_k) % n]
    lag_pos, lag_euler = np.empty(3), np.empty(3)
    for i in range(3):
        lag_pos[i] = a[i] + lag_f * (b[i] - a[i])
        lag_euler[i] = a[3 + i] + lag_f * _remainder_2pi(b[3 + i] - a[3 + i])
    if off_track(lag_pos, lag_euler, p, R):
        flags |= OFF_LAGGED
    if off_track(pos, euler, p, R):
        flags |= OFF_NOW
    for i in range(3):
        pose[i] = p[i]
    euler_321(R, pose, 3)
    return flags
