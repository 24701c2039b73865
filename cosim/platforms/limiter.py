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


def _stop_speed(d: float, adt: float, adt2: float) -> float:
    """The largest speed from which a joint stops within distance d ≥ 0 (adt = a·dt,
    adt2 = a·dt·dt; positions updated q += v·dt after each speed change of at most a·dt)."""
    return adt * (math.sqrt(0.25 + 2.0 * max(d, 0.0) / adt2) - 0.5)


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
        self.q = np.clip(np.zeros_like(self.lower), self.lower, self.upper)
        self.v = np.zeros_like(self.lower)
        self.last_target = self.q.copy()

    def reset(self, q: np.ndarray) -> None:
        self.q = np.clip(np.asarray(q, float), self.lower, self.upper)
        self.v = np.zeros_like(self.q)
        self.last_target = self.q.copy()

    def step(self, q_target: np.ndarray) -> np.ndarray:
        # plain floats per joint: on 7 joints the interpreter beats a dozen numpy calls. The
        # clamps are written out as min/max evaluate them (the same operand on ties); a braking
        # bound that cannot act (v_des on the other side of zero) is not computed.
        dt = self.dt
        q_new, v_out, tgt_out = [], [], []
        targets = q_target.tolist() if isinstance(q_target, np.ndarray) else q_target
        for t, qi, vi, last, (lo, hi, vmax, adt, adt2) in zip(
            targets, self.q.tolist(), self.v.tolist(), self.last_target.tolist(), self.joints
        ):
            if not math.isfinite(t):  # a NaN never reaches the joints: hold the joint's target
                t = last
            t = lo if lo > t else t
            t = hi if hi < t else t
            err = t - qi
            v_tgt = (t - last) / dt
            v_tgt = -vmax if -vmax > v_tgt else v_tgt
            v_tgt = vmax if vmax < v_tgt else v_tgt
            # (1) follow the target, closing the gap no faster than braking allows; stay inside
            reach = _stop_speed(abs(err), adt, adt2)
            gap = err / dt - v_tgt
            gap = -reach if -reach > gap else gap
            v_des = v_tgt + (reach if reach < gap else gap)
            if v_des < 0.0:
                stop = -_stop_speed(qi - lo, adt, adt2)
                v_des = stop if stop > v_des else v_des
            elif v_des > 0.0:
                stop = _stop_speed(hi - qi, adt, adt2)
                v_des = stop if stop < v_des else v_des
            # (2) speed, (3) acceleration
            v_des = -vmax if -vmax > v_des else v_des
            v_des = vmax if vmax < v_des else v_des
            vn = vi - adt if vi - adt > v_des else v_des
            vn = vi + adt if vi + adt < vn else vn
            v_out.append(vn)
            qn = qi + vn * dt
            qn = lo if lo > qn else qn
            q_new.append(hi if hi < qn else qn)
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
