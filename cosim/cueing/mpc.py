"""Model-predictive cueing on every degree of freedom, a block.

Four independent channels, each a linear MPC solved every `solve_every_s` over `horizon_s`:

  surge/pitch  rail and arm travel along x, pitch angle θ:  f_x = a_rail + a_x + g·θ,  canal on q
  sway/roll    arm travel along y, roll angle φ:             f_y = a_y − g·φ,           canal on p
  heave        arm travel along z:                           f_z + g = a_z
  yaw          yaw angle ψ:                                  canal on r

Each degree of freedom is a double integrator driven by its acceleration (the QP's inputs, held
between solves), so the command is smooth to its second derivative. The model's outputs are what
the pilot perceives through the vestibular model of `cosim.perception` (otoliths on the felt
specific force, canals on the angular rate; small angles) and each degree of freedom's position
and velocity. The QP minimizes the perceived error against the aircraft's perceived motion, plus
a pull back to neutral and input effort, within a box of position, velocity and acceleration per
degree of freedom: the box around neutral every corner of which the arm reaches without collision
(tested). The aircraft's future is held constant by default (its input held from now on); with
`future: known` the MCA is given the whole flight's cues beforehand (`set_future`): a scripted
campaign knows them, since the flight does not depend on the platform.

The QPs are built once (condensed, OSQP, warm started); each solve changes only their vectors.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Literal

import numpy as np
import scipy.sparse as sps
from scipy.linalg import expm

from cosim.config import num
from cosim.frames import G0_MPS2
from cosim.perception import otolith_tf, scc_tf
from cosim.signals import Cue, MotionCommand

if TYPE_CHECKING:
    import control as ct


@dataclass(frozen=True)
class TransDof:
    """A translational degree of freedom: its box and its pull back to neutral."""

    p_m: float = num(0.3, 0.0, 20.0)
    v_mps: float = num(0.8, 0.01, 20.0)
    a_mps2: float = num(4.0, 0.01, 50.0)
    w_p: float = num(0.05, 0.0, 1e6)  # per m²
    w_v: float = num(0.05, 0.0, 1e6)  # per (m/s)²
    w_a: float = num(1e-3, 1e-9, 1e6)  # per (m/s²)²


@dataclass(frozen=True)
class RotDof:
    """A rotational degree of freedom: its box (degrees) and its pull back (per rad²)."""

    p_deg: float = num(20.0, 0.0, 90.0)
    v_dps: float = num(30.0, 0.1, 180.0)
    a_dps2: float = num(100.0, 0.1, 2000.0)
    w_p: float = num(0.05, 0.0, 1e6)
    w_v: float = num(0.0, 0.0, 1e6)
    w_a: float = num(1e-3, 1e-9, 1e6)


@dataclass(frozen=True)
class MPCParams:
    name: str
    kind: str = "mpc"
    description: str = ""
    horizon_s: float = num(2.0, 0.1, 20.0)
    solve_every_s: float = num(0.1, 0.01, 1.0)
    future: Literal["hold", "known"] = "hold"
    w_otolith: float = num(1.0, 0.0, 1e6)  # per (m/s²)² of perceived specific force error
    w_canal: float = num(2.0, 0.0, 1e6)  # per (rad/s)² of perceived rate error
    # perceived errors k steps ahead weigh exp(−t_k / error_decay_s) (0: all the same): a held
    # future is a guess, and trusting its far end makes the MPC wind up the wrong way first
    error_decay_s: float = num(0.0, 0.0, 100.0)
    rail: TransDof = field(default_factory=lambda: TransDof(p_m=3.3, v_mps=2.0, a_mps2=5.0))
    x: TransDof = field(default_factory=TransDof)
    y: TransDof = field(default_factory=lambda: TransDof(p_m=0.6))
    z: TransDof = field(default_factory=lambda: TransDof(p_m=0.4))
    roll: RotDof = field(default_factory=RotDof)
    pitch: RotDof = field(default_factory=RotDof)
    yaw: RotDof = field(default_factory=lambda: RotDof(p_deg=10.0, v_dps=20.0, a_dps2=60.0))

    def capabilities(self) -> frozenset[str]:
        # a QP, no transfer function: its frequency response is `cosim omct`'s
        return frozenset({"heavy", "needs_future"} if self.future == "known" else {"heavy"})

    def planning_box(self) -> tuple[float, tuple[float, ...], tuple[float, ...]]:
        """The box it plans in, as the platform checks it (`cosim.platforms.block.Box`): the
        rail's and x, y, z half-widths (m), roll, pitch, yaw (deg)."""
        return (
            self.rail.p_m,
            (self.x.p_m, self.y.p_m, self.z.p_m),
            (self.roll.p_deg, self.pitch.p_deg, self.yaw.p_deg),
        )


def _ss(tf: ct.TransferFunction) -> tuple[np.ndarray, ...]:
    import control

    s = control.tf2ss(tf)
    return np.asarray(s.A), np.asarray(s.B), np.asarray(s.C), np.asarray(s.D)


def _zoh(A: np.ndarray, B: np.ndarray, T: float) -> tuple[np.ndarray, np.ndarray]:
    n, m = B.shape
    M = np.zeros((n + m, n + m))
    M[:n, :n], M[:n, n:] = A, B
    E = expm(M * T)
    return E[:n, :n], E[:n, n:]


OSQP_SETTINGS = dict(
    verbose=False,
    warm_starting=True,
    polishing=False,
    eps_abs=1e-3,  # in the scaled units: 0.1 % of a bound
    eps_rel=1e-3,
    max_iter=2000,
)


class _Box:
    """Position, velocity and acceleration bounds of one degree of freedom, SI."""

    def __init__(self, d: TransDof | RotDof) -> None:
        if isinstance(d, RotDof):
            k = math.pi / 180.0
            self.p, self.v, self.a = d.p_deg * k, d.v_dps * k, d.a_dps2 * k
        else:
            self.p, self.v, self.a = d.p_m, d.v_mps, d.a_mps2
        self.w_p, self.w_v, self.w_a = d.w_p, d.w_v, d.w_a


class Channel:
    """One channel: degrees of freedom (double integrators), an otolith on
    f = Σ a + gain·θ and/or a canal on ω; a condensed QP over the horizon, built once."""

    def __init__(
        self,
        name: str,
        trans: list[_Box],
        rot: _Box | None,
        g_gain: float,
        w_oto: float,
        w_can: float,
        decay_s: float,
        dt_s: float,
        Ts: float,
        N: int,
    ) -> None:
        import osqp

        self.name, self.N = name, N
        self._interrupted = int(osqp.SolverStatus.OSQP_SIGINT)
        dofs = trans + ([rot] if rot is not None else [])
        nd = len(dofs)
        Ao, Bo, Co, _ = _ss(otolith_tf())
        Ac, Bc, Cc, Dc = _ss(scc_tf())
        no = Ao.shape[0] if trans else 0
        nc = Ac.shape[0] if rot is not None else 0
        n = 2 * nd + no + nc
        A = np.zeros((n, n))
        B = np.zeros((n, nd))
        for i in range(nd):  # (p, v) of each dof, driven by its acceleration
            A[2 * i, 2 * i + 1] = 1.0
            B[2 * i + 1, i] = 1.0
        io, ic = 2 * nd, 2 * nd + no
        outs: list[np.ndarray] = []  # perceived outputs first, then (p, v) of each dof
        self.has_can = rot is not None
        if trans:
            A[io:ic, io:ic] = Ao
            for i in range(len(trans)):
                B[io:ic, i] += Bo[:, 0]
            if rot is not None:  # the gravity the tilt brings into f
                A[io:ic, 2 * (nd - 1)] += Bo[:, 0] * g_gain
            c = np.zeros(n)
            c[io:ic] = Co[0]
            outs.append(c)
        if rot is not None:
            A[ic:, ic:] = Ac
            A[ic:, 2 * (nd - 1) + 1] = Bc[:, 0]
            c = np.zeros(n)
            c[ic:] = Cc[0]
            c[2 * (nd - 1) + 1] = Dc[0, 0]
            outs.append(c)
        npv = len(outs)
        for i in range(nd):
            for j in (0, 1):
                c = np.zeros(n)
                c[2 * i + j] = 1.0
                outs.append(c)
        C = np.array(outs)
        ny = C.shape[0]
        self.n, self.nd, self.ny, self.npv = n, nd, ny, npv
        self.Ac = A  # continuous: the steady state of `settle`
        self.Ad_frame, self.Bd_frame = _zoh(A, B, dt_s)
        Ad, Bd = _zoh(A, B, Ts)
        # condensed prediction Y = Φ x0 + Γ U, outputs at steps 1..N
        Phi = np.zeros((ny * N, n))
        Gam = np.zeros((ny * N, nd * N))
        P = [np.eye(n)]
        for _ in range(N):
            P.append(P[-1] @ Ad)
        CB = [C @ P[k] @ Bd for k in range(N)]
        for k in range(N):
            Phi[ny * k : ny * (k + 1)] = C @ P[k + 1]
            for j in range(k + 1):
                Gam[ny * k : ny * (k + 1), nd * j : nd * (j + 1)] = CB[k - j]
        self.Phi, self.Gam = Phi, Gam
        w_perc = ([w_oto] if trans else []) + ([w_can] if rot is not None else [])
        w_y = w_perc + [w for d in dofs for w in (d.w_p, d.w_v)]
        W = np.tile(w_y, (N, 1))
        if decay_s > 0:
            W[:, :npv] *= np.exp(-Ts * np.arange(1, N + 1) / decay_s)[:, None]
        self.W = W.ravel()
        R = np.tile([d.w_a for d in dofs], N)
        H = Gam.T @ (self.W[:, None] * Gam) + np.diag(R)
        H = 0.5 * (H + H.T)
        # constrained rows: every dof's p and v at every step; then the inputs
        self.rows = np.array([ny * k + npv + r for k in range(N) for r in range(2 * nd)])
        bs = np.tile([b for d in dofs for b in (d.p, d.v)], N)
        # the QP in scaled units (each input and constraint row by its bound), which OSQP
        # converges on several times faster: U = S·Ũ, |Ũ| ≤ 1, rows of p and v over their bound
        self.S = np.tile([d.a for d in dofs], N)
        self.rs = 1.0 / bs
        self.bs = np.ones_like(bs)
        # at rest at the horizon's end: the shifted plan stays feasible, so every solve is
        self.bs[-2 * nd + 1 :: 2] = 0.0
        self.bi = np.ones(nd * N)
        Hs = self.S[:, None] * H * self.S[None, :]
        M = np.vstack([self.rs[:, None] * Gam[self.rows] * self.S[None, :], np.eye(nd * N)])
        self.prob = osqp.OSQP()
        self.prob.setup(
            sps.csc_matrix(np.triu(Hs)),
            np.zeros(nd * N),
            sps.csc_matrix(M),
            np.r_[-self.bs, -self.bi],
            np.r_[self.bs, self.bi],
            **OSQP_SETTINGS,
        )
        self.x = np.zeros(n)
        self.u = np.zeros(nd)
        self.failures = 0
        self.plan, self.plan_i = np.zeros((N, nd)), 0

    def settle(self, rot_p: float) -> None:
        """At rest at angle `rot_p` of the rotational dof, its vestibular states settled."""
        x = np.zeros(self.n)
        if self.has_can:  # the rotational dof is the last one
            x[2 * (self.nd - 1)] = rot_p
        # steady state of the filters for the constant inputs the dofs give: 0 = A x + B·0
        k = slice(2 * self.nd, self.n)
        Af = self.Ac[k, k]
        if self.n > 2 * self.nd:
            x[k] = np.linalg.solve(Af, -self.Ac[k, : 2 * self.nd] @ x[: 2 * self.nd])
        self.x = x
        self.u = np.zeros(self.nd)
        self.plan, self.plan_i = np.zeros((self.N, self.nd)), 0

    def solve(self, ref: np.ndarray) -> np.ndarray:
        """ref: (N, npv) perceived reference over the horizon, steps 1..N."""
        N, ny, npv = self.N, self.ny, self.npv
        yref = np.zeros((N, ny))
        yref[:, :npv] = ref
        e0 = self.Phi @ self.x - yref.ravel()
        q = self.S * (self.Gam.T @ (self.W * e0))
        c0 = self.rs * (self.Phi[self.rows] @ self.x)
        self.prob.update(q=q, l=np.r_[-self.bs - c0, -self.bi], u=np.r_[self.bs - c0, self.bi])
        res = self.prob.solve(raise_error=False)
        if res.info.status_val == self._interrupted:
            # OSQP catches a Ctrl-C that lands in a solve: it is the user's, not a bad solve
            raise KeyboardInterrupt
        ok = res.info.status_val in (1, 2) and res.x is not None and np.all(np.isfinite(res.x))
        if ok:
            self.plan, self.plan_i = (self.S * res.x).reshape(N, self.nd), 0
        else:  # follow the last solution's plan on: feasible, and at rest at its end
            self.failures += 1
            self.plan_i += 1
        i = self.plan_i
        self.u = self.plan[i] if i < N else np.zeros(self.nd)
        return self.u

    def advance_frame(self) -> None:
        """The held inputs over one frame: exact for a piecewise-constant acceleration."""
        self.x = self.Ad_frame @ self.x + self.Bd_frame @ self.u

    def p(self, i: int) -> float:
        return float(self.x[2 * i])


class _Perceived:
    """The aircraft's perceived motion on one channel's outputs, and its prediction with the
    input held over the horizon; same realization as the channels' models."""

    def __init__(self, tfs: list[ct.TransferFunction], dt_s: float, Ts: float, N: int) -> None:
        self.f = []
        for tf in tfs:
            A, B, C, D = _ss(tf)
            Ad, Bd = _zoh(A, B, dt_s)
            AT, BT = _zoh(A, B, Ts)
            n = A.shape[0]
            # y_k = C AT^k x + C (Σ_{j<k} AT^j) BT u + D u, k = 1..N
            Pk, S = np.eye(n), np.zeros((n, 1))
            Phi, Gam = np.zeros((N, n)), np.zeros(N)
            for k in range(N):
                S = S + Pk @ BT
                Pk = Pk @ AT
                Phi[k], Gam[k] = C[0] @ Pk, float(C[0] @ S[:, 0]) + float(D[0, 0])
            self.f.append(
                {"A": Ad, "B": Bd[:, 0], "C": C[0], "D": float(D[0, 0]), "Phi": Phi, "Gam": Gam}
            )
        self.x = [np.zeros(f["A"].shape[0]) for f in self.f]
        self.u = np.zeros(len(self.f))

    def reset(self, u0: np.ndarray) -> None:
        for i, f in enumerate(self.f):
            n = f["A"].shape[0]
            self.x[i] = np.linalg.solve(np.eye(n) - f["A"], f["B"] * u0[i])
        self.u = np.asarray(u0, float).copy()

    def step(self, u: np.ndarray) -> np.ndarray:
        """Perceived now (outputs for this frame's input), then advance."""
        y = np.empty(len(self.f))
        for i, f in enumerate(self.f):
            y[i] = f["C"] @ self.x[i] + f["D"] * u[i]
            self.x[i] = f["A"] @ self.x[i] + f["B"] * u[i]
        self.u = np.asarray(u, float)
        return y

    def held(self) -> np.ndarray:
        """(N, k) prediction with the last input held."""
        return np.stack(
            [f["Phi"] @ x + f["Gam"] * u for f, x, u in zip(self.f, self.x, self.u)], axis=1
        )


def channel_inputs(cue: Cue) -> list[np.ndarray]:
    """Each channel's aircraft inputs (the felt force and/or the rate the channel cues)."""
    f, w = cue.f_P_B_mps2, cue.omega_B_rps
    return [
        np.array([f[0], w[1]]),
        np.array([f[1], w[0]]),
        np.array([f[2] + G0_MPS2]),
        np.array([w[2]]),
    ]


def _channel_tfs() -> list[list[ct.TransferFunction]]:
    oto, can = otolith_tf(), scc_tf()
    return [[oto, can], [oto, can], [oto], [can]]


class MPCCueing:
    """MCA: the four channels' MPCs; their positions are the command."""

    def __init__(self, p: MPCParams, dt_s: float) -> None:
        self.p = p
        self.dt_s = dt_s
        self.every = max(1, int(round(p.solve_every_s / dt_s)))
        Ts = self.every * dt_s
        N = max(2, int(round(p.horizon_s / Ts)))
        self.N, self.Ts = N, Ts
        g, wo, wc = G0_MPS2, p.w_otolith, p.w_canal
        B = _Box
        args = (p.error_decay_s, dt_s, Ts, N)
        self.ch = [
            Channel("surge_pitch", [B(p.rail), B(p.x)], B(p.pitch), g, wo, wc, *args),
            Channel("sway_roll", [B(p.y)], B(p.roll), -g, wo, wc, *args),
            Channel("heave", [B(p.z)], None, 0.0, wo, wc, *args),
            Channel("yaw", [], B(p.yaw), 0.0, wo, wc, *args),
        ]
        self.per = [_Perceived(t, dt_s, Ts, N) for t in _channel_tfs()]
        self.future: list[np.ndarray] | None = None  # per channel (frames, k) perceived
        self.future_inputs: list[np.ndarray] = []  # per channel, the inputs it came from
        self.k = 0
        self.saturated = 0
        self.solve_s: list[float] = []  # wall time of each solve (all channels), for the bench

    def set_future(self, cues: list[Cue]) -> None:
        """The cues the MCA will be given (future: known): the reset's, then each step's."""
        ins = [channel_inputs(c) for c in cues]
        self.future, self.future_inputs = [], []
        for i, tfs in enumerate(_channel_tfs()):
            per = _Perceived(tfs, self.dt_s, self.Ts, 1)
            u = np.array([x[i] for x in ins])
            per.reset(u[0])
            self.future.append(np.array([per.step(uk) for uk in u[1:]]))
            self.future_inputs.append(u)

    def reset(self, cue: Cue) -> MotionCommand:
        ins = channel_inputs(cue)
        for per, u in zip(self.per, ins):
            per.reset(u)
        th = math.asin(max(-0.5, min(0.5, cue.f_P_B_mps2[0] / G0_MPS2)))
        ph = -math.asin(max(-0.5, min(0.5, cue.f_P_B_mps2[1] / G0_MPS2)))
        lim_th, lim_ph = math.radians(self.p.pitch.p_deg), math.radians(self.p.roll.p_deg)
        self.ch[0].settle(max(-lim_th, min(lim_th, th)))
        self.ch[1].settle(max(-lim_ph, min(lim_ph, ph)))
        self.ch[2].settle(0.0)
        self.ch[3].settle(0.0)
        self.k = 0
        self.solve_s = []
        return self._command()

    def _reference(self, i: int) -> np.ndarray:
        if self.future is not None and self.p.future == "known":
            fut = self.future[i]
            idx = np.minimum(self.k + self.every * np.arange(1, self.N + 1), len(fut) - 1)
            return fut[idx]
        return self.per[i].held()

    def step(self, cue: Cue) -> MotionCommand:
        ins = channel_inputs(cue)
        for per, u in zip(self.per, ins):
            per.step(u)
        if self.k % self.every == 0:
            t0 = time.perf_counter()
            for i, ch in enumerate(self.ch):
                ch.solve(self._reference(i))
            self.solve_s.append(time.perf_counter() - t0)
        self.k += 1
        for ch in self.ch:
            ch.advance_frame()
        return self._command()

    def _command(self) -> MotionCommand:
        sp, sr, hv, yw = self.ch
        rail = sp.p(0)
        pos = np.array([rail + sp.p(1), sr.p(0), hv.p(0)])
        euler = np.array([sr.p(1), sp.p(2), yw.p(0)])
        self.saturated = sum(c.failures for c in self.ch)
        return MotionCommand(pos_I_m=pos, euler_rad=euler, rail_m=rail)


PARAMS, MCA = MPCParams, MPCCueing  # this MCA kind (cosim.cueing.KINDS)
