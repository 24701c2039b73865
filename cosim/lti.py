"""Linear filters designed in continuous time, discretized once, stepped as state space.

A filter is written as its paper prints it (a python-control `TransferFunction`), discretized
once at the run's dt with a named method, and stepped frame by frame with the stored matrices.
Bode plots and offline filtering use the same objects, so what is plotted is what runs.

python-control and scipy.signal (together 1.5 s to import) are imported when the first filter is
built: a command that stops at a mistake in its input answers without them.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from cosim import lti_kernel
from cosim.lti_kernel import simulate

if TYPE_CHECKING:
    import control as ct

# first-order (triangle) hold: the input is taken as linear between frames. Of the methods
# scipy offers it is the one whose gain stays within 1 % of every printed filter below a tenth of
# Nyquist at 120 Hz (tustin is 1.6 % off on the rail low-pass roll-off, zoh 15 % on eq. 3).
DISCRETIZATION = "foh"


def tf(num: Sequence[float], den: Sequence[float]) -> ct.TransferFunction:
    """The python-control transfer function num(s) / den(s), coefficients highest power first."""
    import control

    return control.tf(num, den)


def s_tf() -> ct.TransferFunction:
    return tf([1.0, 0.0], [1.0])


def hp2(zeta: float, wn: float) -> ct.TransferFunction:
    """The SIVOR study's eq. (3): second-order high-pass s² / (s² + 2ζωn s + ωn²)."""
    return tf([1.0, 0.0, 0.0], [1.0, 2.0 * zeta * wn, wn * wn])


def hp1(wn: float) -> ct.TransferFunction:
    """The SIVOR study's eq. (4): first-order high-pass s / (s + ωn)."""
    return tf([1.0, 0.0], [1.0, wn])


def lp2(zeta: float, wn: float) -> ct.TransferFunction:
    """The SIVOR study's eq. (5): second-order low-pass ωn² / (s² + 2ζωn s + ωn²)."""
    return tf([wn * wn], [1.0, 2.0 * zeta * wn, wn * wn])


def integrated(g: ct.TransferFunction, times: int) -> ct.TransferFunction:
    """g followed by `times` integrators, with the cancelling s factors removed exactly."""
    num = np.atleast_1d(np.squeeze(g.num[0][0])).astype(float)
    den = np.atleast_1d(np.squeeze(g.den[0][0])).astype(float)
    for _ in range(times):
        if abs(num[-1]) > 0.0:
            den = np.polymul(den, [1.0, 0.0])
        else:
            num = num[:-1]
    return tf(num, den)


class DiscreteSS:
    """A SISO filter: the continuous `tf`, discretized at `dt_s`, stepped with (A, B, C, D).

    The state is explicit (`x`); `reset(u0)` puts it at the steady state of a constant input, so a
    run that starts in a trimmed condition starts without a transient.
    """

    def __init__(self, tf: ct.TransferFunction, dt_s: float, method: str = DISCRETIZATION) -> None:
        from scipy import signal as sps

        self.tf = tf
        self.dt_s = dt_s
        self.method = method
        num = np.atleast_1d(np.squeeze(tf.num[0][0])).astype(float)
        den = np.atleast_1d(np.squeeze(tf.den[0][0])).astype(float)
        if len(num) > len(den):
            raise ValueError(f"improper transfer function {tf}")
        A, B, C, D = sps.tf2ss(num, den)
        Ad, Bd, Cd, Dd, _ = sps.cont2discrete((A, B, C, D), dt_s, method=method)
        # C-contiguous float64, as the offline kernel (`simulate`) takes them
        self.A = np.ascontiguousarray(Ad, float)
        self.B = np.ascontiguousarray(np.asarray(Bd)[:, 0], float)
        self.C, self.D = np.ascontiguousarray(np.asarray(Cd)[0], float), float(np.asarray(Dd)[0, 0])
        self.n = self.A.shape[0]
        self.x = np.zeros(self.n)
        # the one-input form of the stepping kernel's arguments, and its buffers
        self._B2, self._C2 = self.B.reshape(self.n, 1), self.C.reshape(1, self.n)
        self._D1, self._u, self._y = np.array([self.D]), np.zeros(1), np.zeros(1)
        self._work = np.zeros(self.n)
        self._step = lti_kernel.step_kernel()

    def reset(self, u0: float = 0.0) -> None:
        if self.n == 0:
            return
        self.x = np.linalg.solve(np.eye(self.n) - self.A, self.B * u0)

    def bank(self) -> tuple[np.ndarray, ...]:
        """The stepping kernel's arguments (`lti_kernel.step_loop`): A, B, C, D in its
        one-input form, the state (advanced in place) and its work buffer."""
        return self.A, self._B2, self._C2, self._D1, self.x, self._work

    def step(self, u: float) -> float:
        """Output for this frame's input, then advance the state (in place)."""
        if not self.n:
            return self.D * u
        self._u[0] = u
        self._step(self.A, self._B2, self._C2, self._D1, self.x, self._u, self._y, self._work)
        return float(self._y[0])

    def run(self, u: np.ndarray, u0: float | None = None) -> np.ndarray:
        """Filter a whole signal offline (same matrices; starts from `reset(u0)` if given)."""
        x0 = np.zeros(self.n)
        if u0 is not None and self.n:
            x0 = np.linalg.solve(np.eye(self.n) - self.A, self.B * u0)
        u = np.asarray(u, float)
        if self.n == 0:
            return self.D * u
        # the kernel takes C-contiguous, writable float64 arrays (a read-only one is copied)
        u, x0 = (np.require(a, float, ("C", "W")) for a in (u, x0))
        return simulate(self.A, self.B, self.C, self.D, u, x0)

    def freqresp(self, omega_rps: np.ndarray) -> np.ndarray:
        """Complex response of the discrete filter at the given frequencies."""
        from scipy import signal as sps

        z = np.exp(1j * np.asarray(omega_rps) * self.dt_s)
        num, den = sps.ss2tf(self.A, self.B[:, None], self.C[None, :], np.array([[self.D]]))
        return np.polyval(num[0], z) / np.polyval(den, z)


class AxisFilters:
    """SISO filters, one per axis, stepped together on a vector: their discrete state spaces
    stacked block-diagonally, so a frame is one matrix product instead of one per axis."""

    def __init__(self, tfs: Sequence[ct.TransferFunction], dt_s: float) -> None:
        self.f = [DiscreteSS(tf, dt_s) for tf in tfs]
        m = len(self.f)
        n = sum(f.n for f in self.f)
        self.A, self.B = np.zeros((n, n)), np.zeros((n, m))
        self.C, self.D = np.zeros((m, n)), np.array([f.D for f in self.f])
        i = 0
        for j, f in enumerate(self.f):
            self.A[i : i + f.n, i : i + f.n] = f.A
            self.B[i : i + f.n, j] = f.B
            self.C[j, i : i + f.n] = f.C
            i += f.n
        self.x = np.zeros(n)
        self._work = np.zeros(n)
        self._step = lti_kernel.step_kernel()

    def reset(self, u0: Sequence[float] | None = None) -> None:
        u = np.zeros(len(self.f)) if u0 is None else np.asarray(u0, float)
        for f, v in zip(self.f, u):
            f.reset(float(v))
        self.x = np.concatenate([f.x for f in self.f]) if self.f else np.zeros(0)

    def output(self, u: Sequence[float]) -> np.ndarray:
        """What `step(u)` would return, without stepping the state."""
        return self.C @ self.x + self.D * np.asarray(u, float)

    def bank(self) -> tuple[np.ndarray, ...]:
        """The stepping kernel's arguments (`lti_kernel.step_loop`): A, B, C, D, the state
        (advanced in place) and its work buffer."""
        return self.A, self.B, self.C, self.D, self.x, self._work

    def step(self, u: Sequence[float]) -> np.ndarray:
        """Outputs for this frame's inputs, then advance the state (in place)."""
        u = np.array(u, float)  # a fresh C-contiguous float64 copy, as the kernel takes
        if u.shape != (len(self.f),):  # the kernel does not check its bounds
            raise ValueError(f"{len(self.f)} filters stepped with {u.shape} inputs")
        y = np.empty(len(self.f))
        self._step(self.A, self.B, self.C, self.D, self.x, u, y, self._work)
        return y

    def run(self, u: np.ndarray, u0: Sequence[float] | None = None) -> np.ndarray:
        u = np.asarray(u, float)
        cols = [f.run(u[:, i], None if u0 is None else u0[i]) for i, f in enumerate(self.f)]
        return np.stack(cols, axis=1)


def continuous_response(tf: ct.TransferFunction, omega_rps: np.ndarray) -> np.ndarray:
    num = np.atleast_1d(np.squeeze(tf.num[0][0])).astype(float)
    den = np.atleast_1d(np.squeeze(tf.den[0][0])).astype(float)
    s = 1j * np.asarray(omega_rps)
    return np.polyval(num, s) / np.polyval(den, s)
