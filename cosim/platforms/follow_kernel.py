"""The motion envelope's step planner (`PlatformBlock._follow`) compiled for the arm (numba):
it tries up to ten shares λ of the way to the aim each frame, and in the interpreter its
per-joint checks were the largest part of the envelope's stage.

The shares, their order, every check and its arithmetic are `_follow`'s, operation for operation
(`_braked`, `_stop_point`, `_stop_speed`, the arm's `_admissible`, `_clear_by_bound`), so the
planned step is the same to the last bit; tests/test_platform.py checks it against `_follow`.
PyBullet cannot be called from here: where the lever bound cannot show a candidate clear, the
kernel returns that candidate's index and the caller queries PyBullet, records the answer in
`known` and calls again, which replays the same shares with that answer until none is missing.

Limits `L`, one row per joint: lower, upper, speed limit, a·dt, a·dt·dt (the joint limiter's).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from cosim.platforms import limiter

REACHED, SHORT, BRAKED = -1, -2, -3  # the kernel's answers once no query is missing
NOT_FINITE = -4  # an input is NaN or infinite: the interpreter's planner answers (it raises)
_FAIL, _PASS, _ASK = 0, 1, 2
UNKNOWN = -1  # a candidate whose query has not been made (`known`; 0 failed, 1 passed)


_stop_speed = limiter._stop_speed_compiled  # the limiter's own, compiled there


@njit(cache=True, inline="always")
def _brake_frames(v: np.ndarray, L: np.ndarray) -> int:
    m = abs(v[0]) / L[0, 3]
    for i in range(1, len(v)):
        x = abs(v[i]) / L[i, 3]
        if x > m:
            m = x
    return math.ceil(m - 1e-9)


@njit(cache=True, inline="always")
def _admissible(q: np.ndarray, a3_lo: float, a3_hi: float, wrist_min: float) -> bool:
    return a3_lo <= q[3] <= a3_hi and abs(q[5]) >= wrist_min


@njit("float64(float64[::1], float64[:, ::1], float64[:, ::1], float64[:, ::1])", cache=True)
def clearance_bound(q, levers, anchors_q, anchors_clear) -> float:
    """`PlatformBlock._clearance_bound`: over the obstacles (a row of levers each, a column of
    anchors_clear), the least of the best over the anchors of an anchor's clearance to it less
    the lever bound on the move from its joints to q."""
    least = math.inf
    for k in range(levers.shape[0]):
        best = -math.inf
        for j in range(anchors_q.shape[0]):
            move = 0.0
            for i in range(len(q)):
                move += levers[k, i] * abs(q[i] - anchors_q[j, i])
            b = anchors_clear[j, k] - move
            if b > best:
                best = b
        if best < least:
            least = best
    return least


@njit(cache=True)
def _candidate(lam, T, v, aim, v_aim, v_brake, v_reach, L, dt, adm, bound, qn, vn, stop, need):
    """`_follow`'s step(λ) up to PyBullet: _FAIL, _PASS, or _ASK with `need` saying which of
    the step (qn) and its braking stop the bound cannot show clear."""
    n = len(T)
    for i in range(n):
        vn[i] = v_brake[i] + lam * (v_reach[i] - v_brake[i])
    for i in range(n):
        if abs(vn[i] - v[i]) > L[i, 3] * (1.0 + 1e-9):
            return _FAIL
    for i in range(n):
        d = aim[i] - T[i]
        closing = (vn[i] - v_aim[i]) * math.copysign(1.0, d)
        if closing > _stop_speed(abs(d), L[i, 3], L[i, 4]) + 1e-9:
            return _FAIL
    for i in range(n):
        qn[i] = T[i] + vn[i] * dt
    nb = _brake_frames(vn, L)
    for i in range(n):
        stop[i] = qn[i] + vn[i] * dt * max(nb - 1, 0) / 2.0
    for i in range(n):
        lo, hi = L[i, 0], L[i, 1]
        if not (lo <= qn[i] <= hi and lo <= stop[i] <= hi):
            return _FAIL
    a3_lo, a3_hi, wrist_min = adm[0], adm[1], adm[2]
    if not (
        _admissible(qn, a3_lo, a3_hi, wrist_min) and _admissible(stop, a3_lo, a3_hi, wrist_min)
    ):
        return _FAIL
    levers, anchors_q, anchors_clear, margin = bound
    if margin > 0.0:
        need[0] = 0 if clearance_bound(qn, levers, anchors_q, anchors_clear) >= margin else 1
        need[1] = 0 if clearance_bound(stop, levers, anchors_q, anchors_clear) >= margin else 1
        if need[0] or need[1]:
            return _ASK
    return _PASS


_A = "float64[::1]"
_FOLLOW = (
    f"int64({_A}, {_A}, {_A}, {_A}, float64[:, ::1], float64, {_A}, float64[:, ::1], "
    f"float64[:, ::1], float64[:, ::1], float64, int64, int64[::1], {_A}, {_A}, {_A}, "
    "int64[::1])"
)


@njit(_FOLLOW, cache=True)
def follow(
    T: np.ndarray,
    v: np.ndarray,
    aim: np.ndarray,
    aim_prev: np.ndarray,
    L: np.ndarray,
    dt: float,
    adm: np.ndarray,
    levers: np.ndarray,
    anchors_q: np.ndarray,
    anchors_clear: np.ndarray,
    margin: float,
    steps: int,
    known: np.ndarray,
    out_q: np.ndarray,
    out_v: np.ndarray,
    out_stop: np.ndarray,
    need: np.ndarray,
) -> int:
    """The target's next step from T (speeds v) toward the aim, as `PlatformBlock._follow`
    plans it (adm: A3's range and the wrist margin, the arm's `_admissible`; levers and the
    anchors: `_clear_by_bound`'s; margin: the envelope's clearance; steps: its bisection's).
    REACHED, SHORT or BRAKED with the joints and speeds in out_q and out_v; or the index (≥ 0)
    of a candidate whose query is missing from `known`, its step in out_q, its braking stop in
    out_stop, which of them to query in `need`."""
    n = len(T)
    for i in range(n):
        if not (
            math.isfinite(T[i])
            and math.isfinite(v[i])
            and math.isfinite(aim[i])
            and math.isfinite(aim_prev[i])
        ):
            return NOT_FINITE
    v_aim, v_reach, v_brake = np.empty(n), np.empty(n), np.zeros(n)
    for i in range(n):
        vm = L[i, 2]
        v_aim[i] = max(-vm, min(vm, (aim[i] - aim_prev[i]) / dt))
        v_reach[i] = (aim[i] - T[i]) / dt
    scale = 1.0
    for i in range(n):
        if abs(v_reach[i]) > L[i, 2]:
            s = L[i, 2] / abs(v_reach[i])
            if s < scale:
                scale = s
    for i in range(n):
        v_reach[i] = v_reach[i] * scale
    nb = _brake_frames(v, L)
    if nb >= 1:
        for i in range(n):
            v_brake[i] = v[i] * (1.0 - 1.0 / nb)
    bound = (levers, anchors_q, anchors_clear, margin)
    qn, vn, stop = np.empty(n), np.empty(n), np.empty(n)
    # candidate 0 is λ = 1, 1..steps the bisection's shares, steps + 1 is λ = 0
    found = False
    s_lo, s_hi = 0.0, 1.0
    for k in range(steps + 2):
        if k == 0:
            lam = 1.0
        elif k <= steps:
            lam = 0.5 * (s_lo + s_hi)
        else:
            if found:
                break
            lam = 0.0
        c = _candidate(
            lam, T, v, aim, v_aim, v_brake, v_reach, L, dt, adm, bound, qn, vn, stop, need
        )
        if c == _ASK:
            if known[k] == UNKNOWN:
                out_q[:] = qn
                out_stop[:] = stop
                return k
            c = _PASS if known[k] == 1 else _FAIL
        if k == 0:
            if c == _PASS:
                out_q[:] = qn
                out_v[:] = vn
                return REACHED if scale == 1.0 else SHORT
        elif k <= steps:
            if c == _FAIL:
                s_hi = lam
            else:
                s_lo = lam
                found = True
                out_q[:] = qn
                out_v[:] = vn
        elif c == _PASS:
            found = True
            out_q[:] = qn
            out_v[:] = vn
    if found:
        return SHORT
    for i in range(n):  # not even braking passes: brake
        out_q[i] = T[i] + v_brake[i] * dt
        out_v[i] = v_brake[i]
    return BRAKED
