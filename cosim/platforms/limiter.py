"""Joint-space limiter: no joint ever exceeds its position, speed or acceleration limit.

Each frame every joint moves toward its target with a speed chosen, in this order, to (1) move
with the target (its speed estimated from the last two targets) and close the gap no faster than
it could brake to a stop relative to it, and stop short of both position limits when braking at
the acceleration limit from the next frame on (the exact discrete braking envelope), (2) stay
within the speed limit, and (3) change by at most the acceleration limit times dt. Step (3) comes
last, so the acceleration bound holds always; the envelope of step (1) is kept from rest, so it
is always reachable under (3). A feasible target trajectory is followed exactly.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit


def _stop_speed(d: float, adt: float, adt2: float) -> float:
    """The largest speed from which a joint stops within distance d ≥ 0 (adt = a·dt,
    adt2 = a·dt·dt; positions updated q += v·dt after each speed change of at most a·dt)."""
    return adt * (math.sqrt(0.25 + 2.0 * max(d, 0.0) / adt2) - 0.5)


_stop_speed_compiled = njit(cache=True, inline="always")(_stop_speed)
_A = "float64[::1]"


@njit(f"void({_A}, {_A}, {_A}, {_A}, float64[:, ::1], float64, {_A}, {_A}, {_A})", cache=True)
def _step_joints(
    target: np.ndarray,
    q: np.ndarray,
    v: np.ndarray,
    last: np.ndarray,
    L: np.ndarray,
    dt: float,
    q_out: np.ndarray,
    v_out: np.ndarray,
    target_out: np.ndarray,
) -> None:
    """`JointLimiter.step` for every joint (L: the limiter's `joints`, one row each), compiled:
    in the interpreter its per-joint arithmetic was most of the limiter's time. The clamps are
    min/max in the order the hand-written ones evaluated them (ties keep the same operand)."""
    for i in range(len(q)):
        lo, hi, vmax, adt, adt2 = L[i, 0], L[i, 1], L[i, 2], L[i, 3], L[i, 4]
        # a NaN never reaches the joints: hold the joint's target
        t = target[i] if math.isfinite(target[i]) else last[i]
        t = min(max(t, lo), hi)
        err = t - q[i]
        v_tgt = min(max((t - last[i]) / dt, -vmax), vmax)
        # (1) follow the target, closing the gap no faster than braking allows; stay inside
        reach = _stop_speed_compiled(abs(err), adt, adt2)
        v_des = v_tgt + min(max(err / dt - v_tgt, -reach), reach)
        if v_des < 0.0:
            v_des = max(v_des, -_stop_speed_compiled(q[i] - lo, adt, adt2))
        elif v_des > 0.0:
            v_des = min(v_des, _stop_speed_compiled(hi - q[i], adt, adt2))
        # (2) speed, (3) acceleration
        v_des = min(max(v_des, -vmax), vmax)
        vn = min(max(v_des, v[i] - adt), v[i] + adt)
        v_out[i] = vn
        q_out[i] = min(max(q[i] + vn * dt, lo), hi)
        target_out[i] = t


class JointLimiter:
    """Block: target joints → commanded joints, with explicit state (q, v)."""

    def __init__(self, lower, upper, vmax, amax, dt_s: float) -> None:
        self.lower, self.upper = np.asarray(lower, float), np.asarray(upper, float)
        self.vmax, self.amax = np.asarray(vmax, float), np.asarray(amax, float)
        self.dt = dt_s
        # per joint, as plain floats: lower, upper, vmax, a·dt, a·dt·dt (the envelope plans
        # its steps on the same)
        self.joints = [
            (lo, hi, vm, a * dt_s, (a * dt_s) * dt_s)
            for lo, hi, vm, a in zip(
                *(x.tolist() for x in (self.lower, self.upper, self.vmax, self.amax))
            )
        ]
        self._limits = np.array(self.joints, float).reshape(len(self.joints), 5)
        self.q = np.clip(np.zeros_like(self.lower), self.lower, self.upper)
        self.v = np.zeros_like(self.lower)
        self.last_target = self.q.copy()

    def reset(self, q: np.ndarray) -> None:
        self.q = np.clip(np.asarray(q, float), self.lower, self.upper)
        self.v = np.zeros_like(self.q)
        self.last_target = self.q.copy()

    def step(self, q_target: np.ndarray) -> np.ndarray:
        n = len(self.joints)
        q_target = np.ascontiguousarray(q_target, float)
        if q_target.shape != (n,):  # the kernel does not check its bounds
            raise ValueError(f"{n} joints given {q_target.shape} targets")
        q, v, target = np.empty(n), np.empty(n), np.empty(n)
        _step_joints(
            q_target,
            self.q,
            self.v,
            self.last_target,
            self._limits,
            self.dt,
            q,
            v,
            target,
        )
        self.q, self.v, self.last_target = q, v, target
        return self.q

    def brake(self) -> np.ndarray:
        """Come to rest as fast as the acceleration limit allows (a halt)."""
        dt, a = self.dt, self.amax
        v_new = np.sign(self.v) * np.maximum(np.abs(self.v) - a * dt, 0.0)
        self.v = v_new
        self.q = np.clip(self.q + v_new * dt, self.lower, self.upper)
        return self.q
