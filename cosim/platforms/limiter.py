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


def braking_speed(d: np.ndarray, a: np.ndarray, dt: float) -> np.ndarray:
    """The largest speed from which a joint can stop within distance d ≥ 0 (positions updated
    q += v·dt after each speed change of at most a·dt)."""
    adt = a * dt
    return adt * (np.sqrt(0.25 + 2.0 * np.maximum(d, 0.0) / (adt * dt)) - 0.5)


def _brake1(d: float, a: float, dt: float) -> float:
    adt = a * dt
    return adt * (math.sqrt(0.25 + 2.0 * max(d, 0.0) / (adt * dt)) - 0.5)


class JointLimiter:
    """Block: target joints → commanded joints, with explicit state (q, v)."""

    def __init__(self, lower, upper, vmax, amax, dt_s: float) -> None:
        self.lower, self.upper = np.asarray(lower, float), np.asarray(upper, float)
        self.vmax, self.amax = np.asarray(vmax, float), np.asarray(amax, float)
        self.dt = dt_s
        self._lo, self._hi = self.lower.tolist(), self.upper.tolist()
        self._vmax, self._amax = self.vmax.tolist(), self.amax.tolist()
        self.q = np.clip(np.zeros_like(self.lower), self.lower, self.upper)
        self.v = np.zeros_like(self.lower)
        self.last_target = self.q.copy()

    def reset(self, q: np.ndarray) -> None:
        self.q = np.clip(np.asarray(q, float), self.lower, self.upper)
        self.v = np.zeros_like(self.q)
        self.last_target = self.q.copy()

    def step(self, q_target: np.ndarray) -> np.ndarray:
        # plain floats per joint: on 7 joints the interpreter beats a dozen numpy calls
        dt = self.dt
        q, v, last = self.q.tolist(), self.v.tolist(), self.last_target.tolist()
        lo, hi, vmax, amax = self._lo, self._hi, self._vmax, self._amax
        q_new, v_out, tgt_out = [], [], []
        for i, t in enumerate(q_target.tolist() if isinstance(q_target, np.ndarray) else q_target):
            qi, vi, a = q[i], v[i], amax[i]
            if not math.isfinite(t):  # a NaN never reaches the joints: hold the joint's target
                t = last[i]
            t = min(max(t, lo[i]), hi[i])
            err = t - qi
            v_tgt = min(max((t - last[i]) / dt, -vmax[i]), vmax[i])
            # (1) follow the target, closing the gap no faster than braking allows; stay inside
            reach = _brake1(abs(err), a, dt)
            v_des = v_tgt + min(max(err / dt - v_tgt, -reach), reach)
            v_des = min(max(v_des, -_brake1(qi - lo[i], a, dt)), _brake1(hi[i] - qi, a, dt))
            # (2) speed, (3) acceleration
            v_des = min(max(v_des, -vmax[i]), vmax[i])
            vn = min(max(v_des, vi - a * dt), vi + a * dt)
            v_out.append(vn)
            q_new.append(min(max(qi + vn * dt, lo[i]), hi[i]))
            tgt_out.append(t)
        self.v = np.array(v_out)
        self.q = np.array(q_new)
        self.last_target = np.array(tgt_out)
        return self.q

    def brake(self) -> np.ndarray:
        """Come to rest as fast as the acceleration limit allows (a halt)."""
        dt, a = self.dt, self.amax
        v_new = np.sign(self.v) * np.maximum(np.abs(self.v) - a * dt, 0.0)
        self.v = v_new
        self.q = np.clip(self.q + v_new * dt, self.lower, self.upper)
        return self.q
