"""Discrete state-space filters compiled (numba) at their first use: a whole signal offline
(`simulate`) and one frame of filters stepped together (`step_kernel`).

Every run's vestibular outputs, its ideal-platform and motionless-cockpit comparisons and its
perception onsets filter the whole log offline, a few dozen filters per run, which in the
interpreter cost about 4 µs a sample (a fifth of a full-length campaign run). In the loop, the
washout's channels and the platform's servo step a few small filters every frame, each three
numpy products of a few µs; compiled, one call is a fraction of that. numba (0.5-1 s to import
and read the kernels from its cache) is imported when the first filter is built, not with
cosim.lti: a command that stops at a mistake in its input answers without it.

The arithmetic is scipy.signal.dlsim's, x[k+1] = A·x[k] + B·u[k] and y[k] = C·x[k] + D·u[k], each
product summed in index order, the same in both kernels, so a filter stepped frame by frame
gives its offline output to the bit. numpy's dot (a BLAS call, fused multiply-adds on most
machines) rounds its sums otherwise: it agrees with these to about 1e-12 of the signal."""

from __future__ import annotations

import functools
from collections.abc import Callable

import numpy as np

_SIGNATURE = (
    "float64[::1](float64[:, ::1], float64[::1], float64[::1], float64, float64[::1], float64[::1])"
)
_STEP_SIGNATURE = (
    "void(float64[:, ::1], float64[:, ::1], float64[:, ::1], float64[::1], float64[::1],"
    " float64[::1], float64[::1], float64[::1])"
)


def simulate(
    A: np.ndarray, B: np.ndarray, C: np.ndarray, D: float, u: np.ndarray, x0: np.ndarray
) -> np.ndarray:
    """y of the filter (A, B, C, D) for the input u, from the state x0 (C-contiguous float64
    arrays)."""
    return kernel()(A, B, C, D, u, x0)


@functools.cache
def kernel() -> Callable:
    """`simulate_loop` compiled: by numba at a machine's first call, read from numba's cache at
    each later process's first (`make setup` makes the machine's first)."""
    from numba import njit

    return njit(_SIGNATURE, cache=True)(simulate_loop)


@functools.cache
def step_kernel() -> Callable:
    """`step_loop` compiled, cached as `kernel` is: one frame of m filters stacked in one state
    space (B n×m, C m×n, D m), y = C·x + D·u, then x advanced in place (`work`, n long, holds
    the new state while the old is read)."""
    from numba import njit

    return njit(_STEP_SIGNATURE, cache=True)(step_loop)


def step_loop(
    A: np.ndarray,
    B: np.ndarray,
    C: np.ndarray,
    D: np.ndarray,
    x: np.ndarray,
    u: np.ndarray,
    y: np.ndarray,
    work: np.ndarray,
) -> None:
    """`step_kernel`'s loop, as numba compiles it: `simulate_loop`'s sums, for m inputs."""
    n, m = len(x), len(u)
    for r in range(m):
        s = 0.0
        for j in range(n):
            s += C[r, j] * x[j]
        y[r] = s + D[r] * u[r]
    for r in range(n):
        s = 0.0
        for j in range(n):
            s += A[r, j] * x[j]
        for j in range(m):
            s += B[r, j] * u[j]
        work[r] = s
    x[:] = work


def simulate_loop(
    A: np.ndarray, B: np.ndarray, C: np.ndarray, D: float, u: np.ndarray, x0: np.ndarray
) -> np.ndarray:
    """`simulate`'s loop, as numba compiles it."""
    n, m = len(u), len(x0)
    y = np.empty(n)
    x = x0.copy()
    nxt = np.empty(m)
    for k in range(n):
        s = 0.0
        for j in range(m):
            s += C[j] * x[j]
        y[k] = s + D * u[k]
        for r in range(m):
            s = 0.0
            for j in range(m):
                s += A[r, j] * x[j]
            nxt[r] = s + B[r] * u[k]
        x[:] = nxt
    return y
