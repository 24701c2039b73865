"""Model-predictive cueing for the longitudinal and lateral channels, a block.

Per channel (x with pitch tilt, y with roll tilt), every `solve_every_s` the controller solves a
QP over a horizon of `horizon_s`: states z = (p, v, θ) of the cockpit (displacement, velocity,
tilt) and the states of the vestibular model of `cosim.perception` on what the cockpit makes the
pilot feel (otoliths on f = a + g·θ, canals on θ̇); inputs (a, θ̇). It minimizes the perceived
error against the aircraft's perceived motion, plus a pull back to neutral and input effort,
within the platform's limits: displacement, velocity and acceleration of the travel, tilt and
tilt rate. The aircraft's future is unknown: its perceived motion is held at the current value
over the horizon. The QP is built once (python-control discretization, OSQP, warm started); each
solve changes only its vectors. Between solves the first input is held and integrated at the
frame rate. Heave and the rotational channel are the classical washout of the `washout` preset;
the longitudinal travel is split between rail and arm as in the washout.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import scipy.sparse as sps

from cosim.config import num
from cosim.cueing.filters import DiscreteSS
from cosim.cueing.washout import ClassicalWashout, WashoutParams
from cosim.frames import G0_MPS2
from cosim.perception import otolith_tf, scc_tf
from cosim.signals import Cue, MotionCommand


@dataclass(frozen=True)
class ChannelLimits:
    p_m: float = num(1.0, 0.01, 20.0)
    v_mps: float = num(1.5, 0.01, 20.0)
    a_mps2: float = num(4.0, 0.01, 50.0)
    tilt_deg: float = num(25.0, 0.0, 60.0)
    tilt_rate_dps: float = num(6.0, 0.1, 90.0)


@dataclass(frozen=True)
class Weights:
    otolith: float = num(1.0, 0.0, 1e6)
    canal: float = num(0.05, 0.0, 1e6)  # per (rad/s)² of perceived rate error
    p: float = num(0.02, 0.0, 1e6)
    v: float = num(0.02, 0.0, 1e6)
    tilt: float = num(0.0, 0.0, 1e6)
    a: float = num(1e-4, 1e-9, 1e6)
    tilt_rate: float = num(0.05, 1e-9, 1e6)


@dataclass(frozen=True)
class MPCParams:
    name: str
    kind: str = "mpc"
    description: str = ""
    horizon_s: float = num(2.0, 0.1, 20.0)
    solve_every_s: float = num(0.1, 0.01, 1.0)
    x: ChannelLimits = field(default_factory=ChannelLimits)
    y: ChannelLimits = field(default_factory=ChannelLimits)
    weights: Weights = field(default_factory=Weights)
    washout: WashoutParams = field(default_factory=lambda: WashoutParams(name="washout"))


def _ss(tf, dt):
    f = DiscreteSS(tf, dt)
    return f.A, f.B, f.C, f.D


class _Channel:
    """One channel's condensed QP: U (N×2) ↦ outputs over the horizon, built once."""

    def __init__(self, lim: ChannelLimits, w: Weights, Ts: float, N: int, sign: float) -> None:
        import osqp

        self.sign, self.Ts, self.N = sign, Ts, N
        g = G0_MPS2
        Ao, Bo, Co, Do = _ss(otolith_tf(), Ts)
        Ac, Bc, Cc, Dc = _ss(scc_tf(), Ts)
        no, nc = Ao.shape[0], Ac.shape[0]
        n = 3 + no + nc
        A = np.zeros((n, n))
        B = np.zeros((n, 2))
        A[0, 0] = A[1, 1] = A[2, 2] = 1.0
        A[0, 1] = Ts
        B[0, 0], B[1, 0], B[2, 1] = 0.5 * Ts * Ts, Ts, Ts
        # felt specific force f = a + g θ (small angles) drives the otoliths; θ̇ the canals
        A[3 : 3 + no, 3 : 3 + no] = Ao
        A[3 : 3 + no, 2] = Bo * g
        B[3 : 3 + no, 0] = Bo
        A[3 + no :, 3 + no :] = Ac
        B[3 + no :, 1] = Bc
        # outputs: perceived f, perceived rate, p, v, θ
        C = np.zeros((5, n))
        D = np.zeros((5, 2))
        C[0, 3 : 3 + no], C[0, 2], D[0, 0] = Co, Do * g, Do
        C[1, 3 + no :], D[1, 1] = Cc, Dc
        C[2, 0] = C[3, 1] = C[4, 2] = 1.0
        self.A, self.B, self.C, self.D, self.n = A, B, C, D, n
        # condensed prediction: Y = Φ x0 + Γ U (outputs at steps 1..N)
        Phi = np.zeros((5 * N, n))
        Gam = np.zeros((5 * N, 2 * N))
        powers = [np.eye(n)]
        for _ in range(N):
            powers.append(powers[-1] @ A)
        for k in range(N):
            Phi[5 * k : 5 * k + 5] = C @ powers[k + 1]
            for j in range(k + 1):
                Gam[5 * k : 5 * k + 5, 2 * j : 2 * j + 2] = C @ powers[k - j] @ B
            if k + 1 < N:  # the feed-through: the output at step k+1 sees that step's input
                Gam[5 * k : 5 * k + 5, 2 * (k + 1) : 2 * (k + 1) + 2] += D
        self.Phi, self.Gam = Phi, Gam
        Wd = np.tile([w.otolith, w.canal, w.p, w.v, w.tilt], N)
        self.W = Wd
        R = np.tile([w.a, w.tilt_rate], N)
        H = Gam.T @ (Wd[:, None] * Gam) + np.diag(R)
        H = 0.5 * (H + H.T)
        # constraints: p, v, θ over the horizon (rows of Γ) and the inputs themselves
        rows = np.concatenate([np.arange(5 * k + 2, 5 * k + 5) for k in range(N)])
        self.rows = rows
        M = np.vstack([Gam[rows], np.eye(2 * N)])
        bound_state = np.tile([lim.p_m, lim.v_mps, math.radians(lim.tilt_deg)], N)
        bound_in = np.tile([lim.a_mps2, math.radians(lim.tilt_rate_dps)], N)
        self.bs, self.bi = bound_state, bound_in
        self.prob = osqp.OSQP()
        self.prob.setup(
            sps.csc_matrix(np.triu(H)),
            np.zeros(2 * N),
            sps.csc_matrix(M),
            np.r_[-bound_state, -bound_in],
            np.r_[bound_state, bound_in],
            verbose=False,
            warm_starting=True,
            polishing=False,
            eps_abs=1e-5,
            eps_rel=1e-5,
            max_iter=4000,
        )
        self.x = np.zeros(n)
        self.u = np.zeros(2)
        self.failures = 0

    def steady(self, f_ac: float, rate_ac: float) -> None:
        """Start at rest, tilted to give the current specific force, filters in steady state."""
        g = G0_MPS2
        th = math.asin(max(-0.99, min(0.99, f_ac / g)))
        x = np.zeros(self.n)
        x[2] = th
        # filters' steady state for constant inputs: x = (I − A)⁻¹ B u
        no = 3
        Ao = self.A[3:, 3:]
        Bf = self.A[3:, 2] * th + self.B[3:, 1] * 0.0
        x[3:] = np.linalg.solve(np.eye(self.n - no) - Ao, Bf)
        self.x = x
        self.u = np.zeros(2)

    def solve(self, ref_f: float, ref_w: float) -> np.ndarray:
        N = self.N
        yref = np.tile([ref_f, ref_w, 0.0, 0.0, 0.0], N)
        e0 = self.Phi @ self.x - yref
        q = self.Gam.T @ (self.W * e0)
        c0 = self.Phi[self.rows] @ self.x
        self.prob.update(q=q, l=np.r_[-self.bs - c0, -self.bi], u=np.r_[self.bs - c0, self.bi])
        res = self.prob.solve(raise_error=False)
        if res.info.status_val not in (1, 2) or res.x is None or not np.all(np.isfinite(res.x)):
            self.failures += 1
            self.u = np.zeros(2)  # no solution: coast
        else:
            self.u = res.x[:2]
        return self.u

    def advance(self, Ts: float) -> None:
        """Integrate the held input over one MPC step (the model's own discretization)."""
        self.x = self.A @ self.x + self.B @ self.u


class MPCCueing:
    """MCA: MPC on x/pitch-tilt and y/roll-tilt; the washout's heave and rotational channels."""

    def __init__(self, p: MPCParams, dt_s: float) -> None:
        self.p = p
        self.dt_s = dt_s
        self.every = max(1, int(round(p.solve_every_s / dt_s)))
        Ts = self.every * dt_s
        N = max(2, int(round(p.horizon_s / Ts)))
        self.cx = _Channel(p.x, p.weights, Ts, N, +1.0)
        self.cy = _Channel(p.y, p.weights, Ts, N, -1.0)
        self.wash = ClassicalWashout(p.washout, dt_s)
        self.rail_lp = DiscreteSS(p.washout.channel_tfs()["rail"][0], dt_s)
        self.oto = [DiscreteSS(otolith_tf(), dt_s) for _ in range(2)]
        self.can = [DiscreteSS(scc_tf(), dt_s) for _ in range(2)]
        self.k = 0
        self.saturated = 0
        # the frame-rate integrators of what the MPC commands (explicit state)
        self.pos = np.zeros(2)
        self.vel = np.zeros(2)
        self.tilt = np.zeros(2)

    def reset(self, cue: Cue) -> MotionCommand:
        cmd = self.wash.reset(cue)
        f, w = cue.f_P_B_mps2, cue.omega_B_rps
        self.cx.steady(f[0], w[1])
        self.cy.steady(f[1], -w[0])
        for o, v in zip(self.oto, (f[0], f[1])):
            o.reset(v)
        for c, v in zip(self.can, (w[1], -w[0])):
            c.reset(v)
        self.rail_lp.reset(0.0)
        self.pos[:] = 0.0
        self.vel[:] = 0.0
        self.tilt[:] = (self.cx.x[2], self.cy.x[2])
        self.k = 0
        return self._command(cmd)

    def step(self, cue: Cue) -> MotionCommand:
        f, w = cue.f_P_B_mps2, cue.omega_B_rps
        # the aircraft's perceived motion on each channel (lateral in the tilt's sign)
        rf = (self.oto[0].step(f[0]), self.oto[1].step(f[1]))
        rw = (self.can[0].step(w[1]), self.can[1].step(-w[0]))
        if self.k % self.every == 0:
            for i, ch in enumerate((self.cx, self.cy)):
                if self.k:
                    ch.advance(ch.Ts)
                # re-anchor the model on the integrated state (they agree; rounding aside)
                ch.x[0], ch.x[1], ch.x[2] = self.pos[i], self.vel[i], self.tilt[i]
                ch.solve(rf[i], rw[i])
        self.k += 1
        dt = self.dt_s
        for i, ch in enumerate((self.cx, self.cy)):
            a, th_dot = ch.u
            self.pos[i] += self.vel[i] * dt + 0.5 * a * dt * dt
            self.vel[i] += a * dt
            self.tilt[i] += th_dot * dt
        cmd = self.wash.step(cue)
        return self._command(cmd)

    def _command(self, wash: MotionCommand) -> MotionCommand:
        pos = np.array([self.pos[0], self.pos[1], wash.pos_I_m[2]])
        # washout's rotational share (its tilt removed) plus the MPC's tilt
        rot = wash.euler_rad - np.array([self.wash.tilt[1], self.wash.tilt[0], 0.0])
        euler = rot + np.array([-self.tilt[1], self.tilt[0], 0.0])
        travel = self.p.washout.rail.travel_m
        rail = min(max(self.rail_lp.step(pos[0]), -travel), travel)
        self.saturated = self.wash.saturated + self.cx.failures + self.cy.failures
        return MotionCommand(pos_I_m=pos, euler_rad=euler, rail_m=rail)
