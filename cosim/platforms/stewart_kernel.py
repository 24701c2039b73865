"""The hexapod's kinematics compiled (numba): the envelope's step planner asks for the pose of a
leg set (Newton's method) and its leg-joint angles a dozen times a frame, and each is a few dozen
small numpy calls in the interpreter. The formulas are those of `cosim.platforms.stewart` (its
docstring); the kinematics' sums are in index order, so they differ from numpy's (BLAS)
products in the last bits only. Also the planner's clearance bound between two poses and, for
the collision query, which legs are too far apart to ask PyBullet about.

`upper` (6, 3) is the upper joints in upper-platform axes, `base` (6, 3) the base joints in the
world, `dir_neutral` (6, 3) each leg's unit direction at neutral; p (3) and R (3, 3) the upper
platform's origin and axes in the world."""

from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True, inline="always")
def _leg_vectors(p: np.ndarray, R: np.ndarray, upper: np.ndarray, base: np.ndarray):
    """R·u_i (6, 3) and the legs p + R·u_i − b_i (6, 3)."""
    ru = np.empty((6, 3))
    leg = np.empty((6, 3))
    for i in range(6):
        for j in range(3):
            ru[i, j] = R[j, 0] * upper[i, 0] + R[j, 1] * upper[i, 1] + R[j, 2] * upper[i, 2]
            leg[i, j] = p[j] + ru[i, j] - base[i, j]
    return ru, leg


@njit(cache=True, inline="always")
def _norm3(v: np.ndarray, i: int) -> float:
    return math.sqrt(v[i, 0] * v[i, 0] + v[i, 1] * v[i, 1] + v[i, 2] * v[i, 2])


@njit(cache=True, inline="always")
def _lengths(leg: np.ndarray, out: np.ndarray) -> None:
    """Each leg's length |leg_i|, written into out."""
    for i in range(6):
        out[i] = _norm3(leg, i)


@njit(cache=True, inline="always")
def _jacobian(ru: np.ndarray, leg: np.ndarray, lengths: np.ndarray, J: np.ndarray) -> None:
    """J's row i = (n_i, (R·u_i) × n_i), n_i the unit leg, written into J."""
    for i in range(6):
        n0, n1, n2 = leg[i, 0] / lengths[i], leg[i, 1] / lengths[i], leg[i, 2] / lengths[i]
        J[i, 0], J[i, 1], J[i, 2] = n0, n1, n2
        J[i, 3] = ru[i, 1] * n2 - ru[i, 2] * n1
        J[i, 4] = ru[i, 2] * n0 - ru[i, 0] * n2
        J[i, 5] = ru[i, 0] * n1 - ru[i, 1] * n0


@njit(cache=True, inline="always")
def _turn(w0: float, w1: float, w2: float, R: np.ndarray) -> None:
    """R ← exp(w)·R, exp of the rotation vector w by Rodrigues' formula."""
    th = math.sqrt(w0 * w0 + w1 * w1 + w2 * w2)
    if th < 1e-300:
        return
    K = np.zeros((3, 3))
    K[0, 1] = -w2 / th
    K[0, 2] = w1 / th
    K[1, 2] = -w0 / th
    K[1, 0] = w2 / th
    K[2, 0] = -w1 / th
    K[2, 1] = w0 / th
    s, c = math.sin(th), 1.0 - math.cos(th)
    E = np.empty((3, 3))
    for i in range(3):
        for j in range(3):
            kk = K[i, 0] * K[0, j] + K[i, 1] * K[1, j] + K[i, 2] * K[2, j]
            E[i, j] = (1.0 if i == j else 0.0) + s * K[i, j] + c * kk
    out = np.empty((3, 3))
    for i in range(3):
        for j in range(3):
            out[i, j] = E[i, 0] * R[0, j] + E[i, 1] * R[1, j] + E[i, 2] * R[2, j]
    for i in range(3):
        for j in range(3):
            R[i, j] = out[i, j]


@njit(cache=True)
def _solve(A: np.ndarray, b: np.ndarray, x: np.ndarray) -> bool:
    """x with A·x = b by Gaussian elimination with partial pivoting (LAPACK's gesv does the
    same; numba's own solve takes seconds more to compile); False if a pivot is zero or NaN (a
    non-finite entry elsewhere gives a non-finite x, which the caller's next residual refuses).
    A and b are overwritten."""
    n = len(b)
    for c in range(n):
        piv, big = c, abs(A[c, c])
        for i in range(c + 1, n):
            if abs(A[i, c]) > big:
                piv, big = i, abs(A[i, c])
        if not big > 1e-300:  # also NaN
            return False
        if piv != c:
            for j in range(n):
                t = A[c, j]
                A[c, j] = A[piv, j]
                A[piv, j] = t
            t = b[c]
            b[c] = b[piv]
            b[piv] = t
        for i in range(c + 1, n):
            f = A[i, c] / A[c, c]
            for j in range(c, n):
                A[i, j] -= f * A[c, j]
            b[i] -= f * b[c]
    for i in range(n - 1, -1, -1):
        s = b[i]
        for j in range(i + 1, n):
            s -= A[i, j] * x[j]
        x[i] = s / A[i, i]
    return True


_A, _M = "float64[::1]", "float64[:, ::1]"


@njit(f"float64[::1]({_A}, {_M}, {_M}, {_M})", cache=True)
def legs(p: np.ndarray, R: np.ndarray, upper: np.ndarray, base: np.ndarray) -> np.ndarray:
    """The six leg lengths |p + R·u_i − b_i| of the pose."""
    _, leg = _leg_vectors(p, R, upper, base)
    out = np.empty(6)
    _lengths(leg, out)
    return out


@njit(f"float64[:, ::1]({_A}, {_M}, {_M}, {_M})", cache=True)
def jacobian(p: np.ndarray, R: np.ndarray, upper: np.ndarray, base: np.ndarray) -> np.ndarray:
    """l̇ = J·(v, ω) at the pose: the Jacobian the forward kinematics' Newton steps solve."""
    ru, leg = _leg_vectors(p, R, upper, base)
    lengths = np.empty(6)
    _lengths(leg, lengths)
    J = np.empty((6, 6))
    _jacobian(ru, leg, lengths, J)
    return J


@njit(f"int64({_A}, {_A}, {_M}, {_M}, {_M}, float64, int64, {_A}, {_M})", cache=True)
def pose(
    target: np.ndarray,
    p0: np.ndarray,
    R0: np.ndarray,
    upper: np.ndarray,
    base: np.ndarray,
    tol_m: float,
    max_iter: int,
    out_p: np.ndarray,
    out_R: np.ndarray,
) -> int:
    """Forward kinematics by Newton's method from (p0, R0): the pose whose legs are `target`
    within tol_m, written into out_p and out_R; the iterations it took, or -1 if it did not
    converge in max_iter (or met a singular Jacobian)."""
    p, R = np.empty(3), np.empty((3, 3))
    for i in range(3):
        p[i] = p0[i]
        for j in range(3):
            R[i, j] = R0[i, j]
    J = np.empty((6, 6))
    r, step, lengths = np.empty(6), np.empty(6), np.empty(6)
    for k in range(max_iter + 1):
        ru, leg = _leg_vectors(p, R, upper, base)
        _lengths(leg, lengths)
        worst = 0.0
        for i in range(6):
            r[i] = lengths[i] - target[i]
            a = abs(r[i])
            if a != a:  # NaN (legs or a start no pose has): Newton cannot recover from it
                return -1
            worst = max(worst, a)
        if worst <= tol_m:
            for i in range(3):
                out_p[i] = p[i]
                for j in range(3):
                    out_R[i, j] = R[i, j]
            return k
        if k == max_iter:
            break
        _jacobian(ru, leg, lengths, J)
        for i in range(6):
            r[i] = -r[i]
        if not _solve(J, r, step):  # singular (or not finite): no pose near here
            return -1
        for j in range(3):
            p[j] += step[j]
        _turn(step[3], step[4], step[5], R)
    return -1


@njit(f"UniTuple(float64[::1], 2)({_A}, {_M}, {_M}, {_M}, {_M})", cache=True)
def joint_angles(
    p: np.ndarray, R: np.ndarray, upper: np.ndarray, base: np.ndarray, dir_neutral: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Each leg's angle (rad) from its neutral direction at its base joint (world) and at its
    upper joint (upper-platform axes)."""
    _, leg = _leg_vectors(p, R, upper, base)
    at_base, at_upper = np.empty(6), np.empty(6)
    for i in range(6):
        m = _norm3(leg, i)
        n0, n1, n2 = leg[i, 0] / m, leg[i, 1] / m, leg[i, 2] / m
        d0, d1, d2 = dir_neutral[i, 0], dir_neutral[i, 1], dir_neutral[i, 2]
        c = n0 * d0 + n1 * d1 + n2 * d2
        at_base[i] = math.acos(min(1.0, max(-1.0, c)))
        # the leg in upper-platform axes: Rᵀ·n
        u0 = R[0, 0] * n0 + R[1, 0] * n1 + R[2, 0] * n2
        u1 = R[0, 1] * n0 + R[1, 1] * n1 + R[2, 1] * n2
        u2 = R[0, 2] * n0 + R[1, 2] * n1 + R[2, 2] * n2
        c = u0 * d0 + u1 * d1 + u2 * d2
        at_upper[i] = math.acos(min(1.0, max(-1.0, c)))
    return at_base, at_upper


@njit(f"float64({_A}, {_M}, {_A}, {_M}, float64)", cache=True)
def pose_move(p_a: np.ndarray, R_a: np.ndarray, p_b: np.ndarray, R_b: np.ndarray, reach_m: float):
    """|p_b − p_a| + reach_m·θ, θ the angle of the rotation R_aᵀ·R_b (from its sine and cosine,
    accurate at every angle): the most a point within reach_m of the origin moves between the
    two poses."""
    d = 0.0
    for j in range(3):
        d += (p_b[j] - p_a[j]) ** 2
    M = np.empty((3, 3))
    for i in range(3):
        for j in range(3):
            M[i, j] = R_a[0, i] * R_b[0, j] + R_a[1, i] * R_b[1, j] + R_a[2, i] * R_b[2, j]
    v0, v1, v2 = M[2, 1] - M[1, 2], M[0, 2] - M[2, 0], M[1, 0] - M[0, 1]
    sin_th = 0.5 * math.sqrt(v0 * v0 + v1 * v1 + v2 * v2)
    cos_th = 0.5 * (M[0, 0] + M[1, 1] + M[2, 2] - 1.0)
    return math.sqrt(d) + reach_m * math.atan2(sin_th, cos_th)


@njit(cache=True, inline="always")
def _clamp01(x: float) -> float:
    return min(1.0, max(0.0, x))


@njit(cache=True)
def segment_distance(p1: np.ndarray, q1: np.ndarray, p2: np.ndarray, q2: np.ndarray) -> float:
    """The least distance between the segments p1–q1 and p2–q2 (the closest points' parameters
    clamped to both segments in turn: Ericson, Real-Time Collision Detection, 5.1.9)."""
    d1, d2, r = q1 - p1, q2 - p2, p1 - p2
    a, e, f = d1 @ d1, d2 @ d2, d2 @ r
    eps = 1e-18
    if a <= eps and e <= eps:
        s = t = 0.0
    elif a <= eps:
        s, t = 0.0, _clamp01(f / e)
    else:
        c = d1 @ r
        if e <= eps:
            s, t = _clamp01(-c / a), 0.0
        else:
            b = d1 @ d2
            denom = a * e - b * b
            s = _clamp01((b * f - c * e) / denom) if denom > 0.0 else 0.0
            t = (b * s + f) / e
            if t < 0.0:
                s, t = _clamp01(-c / a), 0.0
            elif t > 1.0:
                s, t = _clamp01((b - c) / a), 1.0
    g = (p1 + s * d1) - (p2 + t * d2)
    return math.sqrt(g @ g)


@njit(f"boolean[::1]({_M}, {_M}, float64)", cache=True)
def far_leg_pairs(base: np.ndarray, tops: np.ndarray, beyond_m: float) -> np.ndarray:
    """For each pair of legs (i < j, in that order), whether their axes, base joint to upper
    joint, are at least beyond_m apart."""
    far = np.empty(15, dtype=np.bool_)
    k = 0
    for i in range(6):
        for j in range(i + 1, 6):
            far[k] = segment_distance(base[i], tops[i], base[j], tops[j]) >= beyond_m
            k += 1
    return far
