"""The arm's closed-form IK, nearest solution, compiled (numba): the motion envelope solves it
about a dozen times a frame (bisections onto its boundary), which made it the loop's largest
stage in the interpreter. The solutions, their order and the choice are those of
`Chain.ik_all` and `Chain.ik` (kinematics.py), operation for operation, so the result is the
same to the last bit; tests/test_platform.py checks it against `ik_all`.

Geometry `g` (see `Chain.kernel_geometry`): rail height, A1→A2 offset, A2 height, A2→A3 length,
A3→wrist length, the elevation of A3→wrist in link 3, the wrist centre's coordinates in link 3
(x, z), and the eye less the wrist centre in cockpit axes (x, y, z)."""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from cosim.platforms.frame_kernel import soft_clip

SGN_EPS = 0.05  # `Chain.branch`'s dead band: a side within it is either side
# a side certainly decided for `_sgn` even where `_branch` computes it through other roundings
# (errors ~1e-15, far below this margin): solutions on the other side are not built
DECIDED = SGN_EPS + 1e-6
TWO_PI = 2.0 * math.pi
_W = (1.0, 1.0, 1.0, 1.0, 0.5, 1.0, 0.5)  # joint weights of the distance to the previous joints


@njit(cache=True, inline="always")
def _sgn(x: float) -> int:
    if abs(x) < SGN_EPS:
        return 0
    return 1 if x > 0 else -1


@njit(cache=True, inline="always")
def _branch(q: np.ndarray, g: np.ndarray) -> tuple[int, int, int]:
    b = q[2] + q[3]
    r = g[1] + g[3] * math.cos(q[2]) + g[6] * math.cos(b) + g[7] * math.sin(b)
    phi = g[5] - q[3]
    return _sgn(r), _sgn(math.sin(phi)), _sgn(q[5])


@njit(cache=True, inline="always")
def _same(a: int, b: int) -> bool:
    return a == b or a == 0 or b == 0


@njit(cache=True, inline="always")
def _consider(
    q: np.ndarray,
    prev: np.ndarray,
    lo: np.ndarray,
    hi: np.ndarray,
    g: np.ndarray,
    keep: bool,
    pb: tuple[int, int, int],
    wrist_min: float,
    max_step: float,
) -> float:
    """q wrapped in place to the copies of A1, A4, A6 nearest prev; its weighted distance from
    prev, or inf if it is out of the limits, the wrist margin, the step or the branch."""
    for i in (1, 4, 6):
        q[i] = prev[i] + ((q[i] - prev[i] + math.pi) % TWO_PI - math.pi)
        if q[i] > hi[i]:
            q[i] -= TWO_PI
        if q[i] < lo[i]:
            q[i] += TWO_PI
    for i in range(7):
        if q[i] < lo[i] - 1e-12 or q[i] > hi[i] + 1e-12:
            return math.inf
    if abs(q[5]) < wrist_min:
        return math.inf
    if max_step < math.inf:
        for i in range(1, 7):
            if abs(q[i] - prev[i]) > max_step:
                return math.inf
    if keep:
        b = _branch(q, g)
        if not (_same(b[0], pb[0]) and _same(b[1], pb[1]) and _same(b[2], pb[2])):
            return math.inf
    d = 0.0
    for i in range(7):
        d += _W[i] * (q[i] - prev[i]) ** 2
    return d


# compiled (or read from numba's cache) when this module is imported, not at the first call: a
# campaign's forkserver imports it once and every worker forked from it starts compiled
_A, _M = "float64[::1]", "float64[:, ::1]"
_LIMITS_AND_CHOICE = f"{_A}, {_A}, {_A}, {_A}, boolean, float64, float64, {_A}"  # prev .. out
_IK_NEAREST = f"boolean({_A}, {_M}, float64, {_LIMITS_AND_CHOICE})"
_IK_COMMAND = f"boolean({_A}, {_A}, {_A}, float64, {_LIMITS_AND_CHOICE})"


@njit(_IK_NEAREST, cache=True)
def ik_nearest(
    p: np.ndarray,
    R: np.ndarray,
    rail_m: float,
    prev: np.ndarray,
    lo: np.ndarray,
    hi: np.ndarray,
    g: np.ndarray,
    keep: bool,
    wrist_min: float,
    max_step: float,
    out: np.ndarray,
) -> bool:
    """The solution nearest prev (see `Chain.ik`) written into out; False if there is none."""
    fe0, fe1, fe2 = g[8], g[9], g[10]
    wx = p[0] - (R[0, 0] * fe0 + R[0, 1] * fe1 + R[0, 2] * fe2) - rail_m
    wy = p[1] - (R[1, 0] * fe0 + R[1, 1] * fe1 + R[1, 2] * fe2)
    wz = p[2] - (R[2, 0] * fe0 + R[2, 1] * fe1 + R[2, 2] * fe2) - g[0]
    r_xy = math.hypot(wx, wy)
    az = math.atan2(wy, wx)
    L2, L3 = g[3], g[4]
    pb = _branch(prev, g) if keep else (0, 0, 0)
    sh, el, wr = pb
    best_d = math.inf
    q = np.empty(7)
    M = np.empty((3, 3))
    for side in range(2):
        q1 = -az if side == 0 else -az + math.pi
        r = r_xy if side == 0 else -r_xy
        if sh != 0 and abs(r) >= DECIDED and (r > 0) != (sh > 0):
            continue
        q1 = (q1 + math.pi) % TWO_PI - math.pi
        dx, dz = r - g[1], wz - g[2]
        c = (dx * dx + dz * dz - L2 * L2 - L3 * L3) / (2.0 * L2 * L3)
        if c > 1.0 + 1e-12 or c < -1.0 - 1e-12:
            continue
        c = min(1.0, max(-1.0, c))
        base = math.atan2(dz, dx)
        c1, s1 = math.cos(q1), math.sin(q1)
        elbow_decided = el != 0 and math.sqrt(max(0.0, 1.0 - c * c)) >= DECIDED
        for up in range(2):
            phi = math.acos(c) if up == 0 else -math.acos(c)
            if elbow_decided and (phi > 0) != (el > 0):
                continue
            e2 = base - math.atan2(L3 * math.sin(phi), L2 + L3 * math.cos(phi))
            q2 = -e2
            q3 = g[5] - phi
            cb, sb = math.cos(q2 + q3), math.sin(q2 + q3)
            for j in range(3):  # M = R03ᵀ·R, rows of R03ᵀ as in Chain.ik_all
                M[0, j] = cb * c1 * R[0, j] + -cb * s1 * R[1, j] + -sb * R[2, j]
                M[1, j] = s1 * R[0, j] + c1 * R[1, j] + 0.0 * R[2, j]
                M[2, j] = sb * c1 * R[0, j] + -sb * s1 * R[1, j] + cb * R[2, j]
            cw = min(1.0, max(-1.0, M[0, 0]))
            sw = math.sqrt(max(0.0, 1.0 - cw * cw))
            n_wrist = 1 if sw < 1e-9 else 2
            for k in range(n_wrist):
                if n_wrist == 1:  # q5 = 0: only q4 + q6 is defined; all of it on A6
                    q4, q5, q6 = 0.0, 0.0, -math.atan2(M[2, 1], M[1, 1])
                else:
                    s = 1.0 if k == 0 else -1.0
                    q5 = math.atan2(s * sw, cw)
                    q6 = -math.atan2(s * M[0, 1], s * M[0, 2])
                    q4 = -math.atan2(s * M[1, 0], -s * M[2, 0])
                if wr != 0 and abs(q5) >= DECIDED and (q5 > 0) != (wr > 0):
                    continue
                q[0], q[1], q[2], q[3], q[4], q[5], q[6] = rail_m, q1, q2, q3, q4, q5, q6
                d = _consider(q, prev, lo, hi, g, keep, pb, wrist_min, max_step)
                if d < best_d:
                    best_d = d
                    out[:] = q
    return best_d < math.inf


@njit(_IK_COMMAND, cache=True)
def ik_command(
    neutral: np.ndarray,
    pos_I_m: np.ndarray,
    euler_rad: np.ndarray,
    rail_m: float,
    prev: np.ndarray,
    lo: np.ndarray,
    hi: np.ndarray,
    g: np.ndarray,
    keep: bool,
    wrist_min: float,
    max_step: float,
    out: np.ndarray,
) -> bool:
    """`ik_nearest` for an MCA's command: the eye's displacement from neutral and the cockpit's
    attitude (3-2-1), simulator frame, made a URDF pose as `kinematics.sim_command_to_urdf`
    makes it."""
    cf, sf = math.cos(euler_rad[0]), math.sin(euler_rad[0])
    ct, st = math.cos(euler_rad[1]), math.sin(euler_rad[1])
    cp, sp = math.cos(euler_rad[2]), math.sin(euler_rad[2])
    R = np.empty((3, 3))
    R[0, 0], R[0, 1], R[0, 2] = ct * cp, -(sf * st * cp - cf * sp), -(cf * st * cp + sf * sp)
    R[1, 0], R[1, 1], R[1, 2] = -(ct * sp), sf * st * sp + cf * cp, cf * st * sp - sf * cp
    R[2, 0], R[2, 1], R[2, 2] = st, sf * ct, cf * ct
    p = np.empty(3)
    p[0] = neutral[0] + pos_I_m[0]
    p[1] = neutral[1] - pos_I_m[1]
    p[2] = neutral[2] - pos_I_m[2]
    return ik_nearest(p, R, rail_m, prev, lo, hi, g, keep, wrist_min, max_step, out)


_FARTHEST = (
    f"boolean({_A}, {_A}, {_A}, float64, {_A}, {_A}, {_A}, {_A}, float64, float64, {_A}, {_A}, "
    f"int64, {_A}, {_A})"
)


@njit(_FARTHEST, cache=True)
def farthest(
    neutral: np.ndarray,
    a: np.ndarray,
    b: np.ndarray,
    travel_m: float,
    prev: np.ndarray,
    lo: np.ndarray,
    hi: np.ndarray,
    g: np.ndarray,
    wrist_min: float,
    max_step: float,
    ref: np.ndarray,
    step: np.ndarray,
    steps: int,
    out_cmd: np.ndarray,
    out_q: np.ndarray,
) -> bool:
    """`PlatformBlock._farthest` with the arm's IK on the branch (`Platform._ik_near`): the
    farthest command on the way from a to b (each 7 values: displacement, attitude, rail) that
    has joints near prev and within `step` of `ref` per joint (inf: any), by bisection, `steps`
    halvings, up to twice as many while none is found. The command and its joints are written
    into out_cmd and out_q; False if there is none."""
    s_lo, s_hi = 0.0, 1.0
    found = False
    c = np.empty(7)
    pos, euler, q = np.empty(3), np.empty(3), np.empty(7)
    for k in range(2 * steps):
        if k >= steps and found:
            break
        mid = 0.5 * (s_lo + s_hi)
        for i in range(7):
            c[i] = a[i] + mid * (b[i] - a[i])
        for i in range(3):
            pos[i], euler[i] = c[i], c[3 + i]
        rail = min(max(c[6], -travel_m), travel_m)
        ok = ik_command(neutral, pos, euler, rail, prev, lo, hi, g, True, wrist_min, max_step, q)
        if ok:
            for i in range(7):
                if abs(q[i] - ref[i]) > step[i]:
                    ok = False
        if ok:
            s_lo = mid
            found = True
            out_cmd[:] = c
            out_q[:] = q
        else:
            s_hi = mid
    return found


CHANGED, PROJECTED, FOUND = 1, 2, 4  # envelope_aim's answer, bit by bit
_AIM = (
    f"int64({_A}, {_A}, boolean, {_A}, {_A}, float64, {_A}, {_A}, {_A}, "
    f"{_A}, {_A}, float64, float64, {_A}, int64, {_A}, {_A}, {_A})"
)


@njit(_AIM, cache=True)
def envelope_aim(
    cmd: np.ndarray,
    last: np.ndarray,
    has_last: bool,
    box_hi: np.ndarray,
    box_lo: np.ndarray,
    travel_m: float,
    neutral: np.ndarray,
    prev: np.ndarray,
    lo: np.ndarray,
    hi: np.ndarray,
    g: np.ndarray,
    wrist_min: float,
    max_step: float,
    any_step: np.ndarray,
    steps: int,
    lim: np.ndarray,
    out_cmd: np.ndarray,
    out_q: np.ndarray,
) -> int:
    """`PlatformBlock._aim` with the arm's IK (commands as 7 values: displacement, attitude,
    rail): the command soft-clipped at the box's margins (`limit_command`; box_hi and box_lo
    its + and − margins, x, y, z in m, roll, pitch, yaw in rad) into lim; its joints on the
    branch near prev (`Platform._ik_near`); where there are none and a last command inside
    (last, has_last) is known, the farthest command toward it that has them, then on along
    the boundary toward its attitude, then toward it whole (`_farthest`). The aim into
    out_cmd, its joints into out_q; the flags CHANGED (an axis clipped by more than 1 mm or
    1e-3 rad), PROJECTED and FOUND (the aim has joints) that hold."""
    rail = soft_clip(cmd[6], travel_m, travel_m)
    # the margins are the platform's, the rail at rest: x is limited as the share of it the
    # rail does not carry
    lim[0] = soft_clip(cmd[0] - (cmd[6] if travel_m > 0 else 0.0), box_hi[0], box_lo[0])
    for i in range(1, 6):
        lim[i] = soft_clip(cmd[i], box_hi[i], box_lo[i])
    lim[0] += rail
    lim[6] = rail
    changed = travel_m > 0 and abs(rail - cmd[6]) > 1e-3
    for i in range(6):
        if abs(lim[i] - cmd[i]) > 1e-3:
            changed = True
    flags = CHANGED if changed else 0
    rail_ik = min(max(rail, -travel_m), travel_m)
    if ik_command(
        neutral, lim[:3], lim[3:6], rail_ik, prev, lo, hi, g, True, wrist_min, max_step, out_q
    ):
        out_cmd[:] = lim
        return flags | FOUND
    if not has_last:
        out_cmd[:] = lim
        return flags
    flags |= PROJECTED
    c, q = np.empty(7), np.empty(7)
    if not farthest(
        neutral, last, lim, travel_m, prev, lo, hi, g, wrist_min, max_step, prev, any_step,
        steps, c, q,
    ):  # fmt: skip
        out_cmd[:] = last
        return flags
    out_cmd[:], out_q[:] = c, q
    slide = c.copy()  # on along the boundary: the attitude, then the whole command
    slide[3:6] = lim[3:6]
    for toward in (slide, lim):
        if farthest(
            neutral, out_cmd.copy(), toward, travel_m, prev, lo, hi, g, wrist_min, max_step,
            prev, any_step, steps, c, q,
        ):  # fmt: skip
            out_cmd[:], out_q[:] = c, q
    return flags | FOUND


@njit(cache=True, inline="always")
def _rotate(R: np.ndarray, axis: int, a: float) -> None:
    """R ← R·R_axis(a) in place (axis 0: x, 1: y), the elementary rotations of
    kinematics.rot_x and rot_y."""
    c, s = math.cos(a), math.sin(a)
    for i in range(3):
        if axis == 0:
            r1, r2 = R[i, 1], R[i, 2]
            R[i, 1], R[i, 2] = r1 * c + r2 * s, -r1 * s + r2 * c
        else:
            r0, r2 = R[i, 0], R[i, 2]
            R[i, 0], R[i, 2] = r0 * c - r2 * s, r0 * s + r2 * c


@njit(f"void({_A}, {_A}, {_A}, {_A}, {_M})", cache=True)
def eye_sim(
    q: np.ndarray, g: np.ndarray, neutral: np.ndarray, p: np.ndarray, R: np.ndarray
) -> None:
    """`Chain.eye` for joints q, in the simulator frame as `kinematics.urdf_to_sim_pose` gives
    it (the eye's displacement from `neutral`, the cockpit's attitude), into p and R. The frame's
    eye pose is asked for once or twice a frame; in numpy it is two dozen small array calls."""
    c1, s1 = math.cos(-q[1]), math.sin(-q[1])
    cb, sb = math.cos(q[2] + q[3]), math.sin(q[2] + q[3])
    # R3 = Rz(−q1)·Ry(q2 + q3), then the wrist: R6 = R3·Rx(−q4)·Ry(q5)·Rx(−q6)
    R[0, 0], R[0, 1], R[0, 2] = c1 * cb, -s1, c1 * sb
    R[1, 0], R[1, 1], R[1, 2] = s1 * cb, c1, s1 * sb
    R[2, 0], R[2, 1], R[2, 2] = -sb, 0.0, cb
    u0 = g[1] + g[3] * math.cos(q[2])  # A1→A3 in link 1: offset + L2·cos q2, h2 − L2·sin q2
    u2 = g[2] - g[3] * math.sin(q[2])
    wx, wz = g[6], g[7]
    px = q[0] + c1 * u0 + (R[0, 0] * wx + R[0, 2] * wz)
    py = s1 * u0 + (R[1, 0] * wx + R[1, 2] * wz)
    pz = g[0] + u2 + (R[2, 0] * wx + R[2, 2] * wz)
    _rotate(R, 0, -q[4])
    _rotate(R, 1, q[5])
    _rotate(R, 0, -q[6])
    e = g[8:11]
    px += R[0, 0] * e[0] + R[0, 1] * e[1] + R[0, 2] * e[2]
    py += R[1, 0] * e[0] + R[1, 1] * e[1] + R[1, 2] * e[2]
    pz += R[2, 0] * e[0] + R[2, 1] * e[1] + R[2, 2] * e[2]
    # S = diag(1, −1, −1): p_sim = S·(p − neutral), R_sim = S·R·S
    p[0], p[1], p[2] = px - neutral[0], -(py - neutral[1]), -(pz - neutral[2])
    R[0, 1], R[0, 2], R[1, 0], R[2, 0] = -R[0, 1], -R[0, 2], -R[1, 0], -R[2, 0]
