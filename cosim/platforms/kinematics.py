"""Forward and closed-form inverse kinematics of the rail + spherical-wrist arm, URDF frame
(x forward, y left, z up), angles in rad.

Joint vector q = (rail, a1, a2, a3, a4, a5, a6). KUKA / ROS-Industrial convention: A1 turns about
−z, A2, A3, A5 about y, A4, A6 about −x; all zero is the arm stretched forward, so controller
angles equal these angles. The chain (`Chain`), joint by joint:
  carriage = (rail, 0, rail height); A1 at the carriage; A2 at (a1_a2_offset, 0, a2_height);
  A3 at (a2_a3, 0, 0) from A2; A4 at (A4_X, 0, −a3_offset) from A3; the wrist centre (A5) at
  (a3_wrist − A4_X, 0, 0) from A4; A6 at (A6_X, 0, 0) from A5; the flange at
  (wrist_flange − A6_X, 0, 0) from A6; the cockpit frame at (back_to_flange, 0, 0) from the
  flange, same orientation; the eye at `cockpit.eye_m` in the cockpit frame.

IK for an eye pose with the rail given: wrist centre from the pose; A1 from its azimuth (two
solutions, facing and reaching over); A2, A3 from the planar two-link triangle (elbow up and
down); A4, A5, A6 from R_36 = Rx(−q4)·Ry(q5)·Rx(−q6) (two solutions): up to 8, each with A4 and
A6 wrapped by 2π to the copy nearest the previous frame inside ±350°.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cosim.platforms.config import PlatformSpec
from cosim.platforms.ik_kernel import SGN_EPS, ik_command, ik_nearest

A4_X = 0.5  # where along the forearm the A4 joint sits (kinematically irrelevant)
A6_X = 0.2  # where between wrist centre and flange the A6 joint sits (irrelevant too)
# the cockpit box's back face stands this far ahead of its back_to_flange plane (clear of link6)
COCKPIT_BOX_GAP_M = 0.01


def cockpit_box_centre_m(size_m) -> tuple[float, float, float]:
    """The cockpit's collision box centre in the cockpit link's frame: where make_urdf puts it
    and the clearance bound's levers assume it."""
    return (COCKPIT_BOX_GAP_M + size_m[0] / 2, 0.0, 0.0)


TWO_PI = 2.0 * math.pi


def rot_x(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_y(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_z(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


@dataclass(frozen=True)
class Pose:
    """Position (m) and rotation (cockpit axes → URDF world) of a frame."""

    p: np.ndarray
    R: np.ndarray


class Chain:
    """The platform's kinematics, built from its spec."""

    def __init__(self, spec: PlatformSpec) -> None:
        a, c = spec.arm, spec.cockpit
        self.spec = spec
        self.rail_z = spec.rail.height_m
        self.off = a.a1_a2_offset_m
        self.h2 = a.a2_height_m
        self.L2 = a.a2_a3_m
        self.wrist_in_3 = np.array([a.a3_wrist_m, 0.0, -a.a3_offset_m])
        self.L3 = float(np.linalg.norm(self.wrist_in_3[[0, 2]]))
        self.e_delta = math.atan2(-a.a3_offset_m, a.a3_wrist_m)  # elevation of A3→wrist in link 3
        self.wf = a.wrist_flange_m
        self.flange_to_cockpit = np.array([c.back_to_flange_m, 0.0, 0.0])
        self.eye_in_cockpit = np.array(c.eye_m, float)
        self.flange_to_eye = self.flange_to_cockpit + self.eye_in_cockpit
        j = spec.joints
        self.lower = np.array([-spec.rail.travel_m] + [math.radians(x.lower_deg) for x in j])
        self.upper = np.array([spec.rail.travel_m] + [math.radians(x.upper_deg) for x in j])
        self.vmax = np.array([spec.rail.speed_mps] + [math.radians(x.speed_dps) for x in j])
        self.amax = np.array([spec.rail.accel_mps2] + [math.radians(x.accel_dps2) for x in j])
        self._lower, self._upper = self.lower.tolist(), self.upper.tolist()
        self._flange_to_wrist_eye = (self.flange_to_eye + np.array([self.wf, 0.0, 0.0])).tolist()
        # the chain as `ik_kernel` reads it (see its docstring for the order)
        self.kernel_geometry = np.array(
            [
                self.rail_z,
                self.off,
                self.h2,
                self.L2,
                self.L3,
                self.e_delta,
                self.wrist_in_3[0],
                self.wrist_in_3[2],
                *self._flange_to_wrist_eye,
            ]
        )

    # ---- forward --------------------------------------------------------------------------
    def frames(self, q: np.ndarray) -> dict[str, Pose]:
        """World pose of every joint frame, the flange, the cockpit and the eye."""
        out = {}
        p = np.array([q[0], 0.0, self.rail_z])
        R = np.eye(3)
        out["carriage"] = Pose(p, R)
        R1 = R @ rot_z(-q[1])
        out["a1"] = Pose(p, R1)
        p2 = p + R1 @ np.array([self.off, 0.0, self.h2])
        R2 = R1 @ rot_y(q[2])
        out["a2"] = Pose(p2, R2)
        p3 = p2 + R2 @ np.array([self.L2, 0.0, 0.0])
        R3 = R2 @ rot_y(q[3])
        out["a3"] = Pose(p3, R3)
        p4 = p3 + R3 @ np.array([A4_X, 0.0, self.wrist_in_3[2]])
        R4 = R3 @ rot_x(-q[4])
        out["a4"] = Pose(p4, R4)
        p5 = p4 + R4 @ np.array([self.wrist_in_3[0] - A4_X, 0.0, 0.0])
        R5 = R4 @ rot_y(q[5])
        out["a5"] = Pose(p5, R5)
        p6 = p5 + R5 @ np.array([A6_X, 0.0, 0.0])
        R6 = R5 @ rot_x(-q[6])
        out["a6"] = Pose(p6, R6)
        pf = p6 + R6 @ np.array([self.wf - A6_X, 0.0, 0.0])
        out["flange"] = Pose(pf, R6)
        out["cockpit"] = Pose(pf + R6 @ self.flange_to_cockpit, R6)
        out["eye"] = Pose(pf + R6 @ self.flange_to_eye, R6)
        return out

    def eye(self, q: np.ndarray) -> Pose:
        """Forward kinematics of the eye point, fast path."""
        s1, c1 = math.sin(-q[1]), math.cos(-q[1])
        R1 = np.array([[c1, -s1, 0.0], [s1, c1, 0.0], [0.0, 0.0, 1.0]])
        R3 = R1 @ rot_y(q[2] + q[3])
        pw = (
            np.array([q[0], 0.0, self.rail_z])
            + R1
            @ np.array(
                [self.off + self.L2 * math.cos(q[2]), 0.0, self.h2 - self.L2 * math.sin(q[2])]
            )
            + R3 @ self.wrist_in_3
        )
        R6 = R3 @ rot_x(-q[4]) @ rot_y(q[5]) @ rot_x(-q[6])
        return Pose(pw + R6 @ (np.array([self.wf, 0.0, 0.0]) + self.flange_to_eye), R6)

    def levers_m(self) -> np.ndarray:
        """Per joint, a bound on how far any point of the cockpit or of the links after the
        joint moves per unit of that joint's motion (m/m for the rail, m/rad for A1–A6), in any
        configuration: the distance from the joint to the farthest such point, through the
        chain's lengths. Σ levers·|Δq| bounds a clearance's change between two poses."""
        c = self.spec.cockpit
        lx, wy, hz = c.size_m
        back = c.back_to_flange_m
        far_x = back + COCKPIT_BOX_GAP_M + lx  # the box's front face, ahead of the flange
        cockpit = math.sqrt(far_x**2 + (wy / 2) ** 2 + (hz / 2) ** 2)
        r5 = self.wf + cockpit  # A4 and A5 (the wrist centre), and A6 within it
        r3 = float(np.linalg.norm(self.wrist_in_3)) + r5
        r2 = self.L2 + r3
        r1 = self.off + r2
        return np.array([1.0, r1, r2, r3, r5, r5, cockpit])

    # ---- inverse --------------------------------------------------------------------------
    def ik_all(
        self,
        eye: Pose,
        rail_m: float,
        stretch: bool = False,
    ) -> list[list[float]]:
        """Every exact solution (before joint limits), each a 7-list with the given rail.

        With `stretch`, a wrist centre out of the arm's reach (or inside its inner limit) gets
        the arm stretched (or folded) toward it: the solutions of the nearest reachable wrist
        centre on the same bearing, which move continuously with the target.
        Plain floats, not numpy: on 3-vectors the interpreter is faster than array calls."""
        R = eye.R.tolist() if isinstance(eye.R, np.ndarray) else eye.R
        p = eye.p.tolist() if isinstance(eye.p, np.ndarray) else eye.p
        fe = self._flange_to_wrist_eye  # eye − wrist centre, in cockpit axes
        wx = p[0] - (R[0][0] * fe[0] + R[0][1] * fe[1] + R[0][2] * fe[2]) - rail_m
        wy = p[1] - (R[1][0] * fe[0] + R[1][1] * fe[1] + R[1][2] * fe[2])
        wz = p[2] - (R[2][0] * fe[0] + R[2][1] * fe[1] + R[2][2] * fe[2]) - self.rail_z
        sols = []
        r_xy = math.hypot(wx, wy)
        az = math.atan2(wy, wx)
        L2, L3 = self.L2, self.L3
        for q1, r in ((-az, r_xy), (-az + math.pi, -r_xy)):
            q1 = (q1 + math.pi) % TWO_PI - math.pi
            dx, dz = r - self.off, wz - self.h2
            c = (dx * dx + dz * dz - L2 * L2 - L3 * L3) / (2.0 * L2 * L3)
            if (c > 1.0 + 1e-12 or c < -1.0 - 1e-12) and not stretch:
                continue
            c = min(1.0, max(-1.0, c))
            base = math.atan2(dz, dx)
            c1, s1 = math.cos(q1), math.sin(q1)
            for phi in (math.acos(c), -math.acos(c)):
                e2 = base - math.atan2(L3 * math.sin(phi), L2 + L3 * math.cos(phi))
                q2 = -e2
                q3 = self.e_delta - phi
                # M = R03ᵀ·R with R03 = Rz(−q1)·Ry(q2 + q3)
                cb, sb = math.cos(q2 + q3), math.sin(q2 + q3)
                # rows of R03ᵀ: Ry(b)ᵀ·Rz(−q1)ᵀ = Ry(−b)·Rz(q1)
                t0 = (cb * c1, -cb * s1, -sb)
                t1 = (s1, c1, 0.0)
                t2 = (sb * c1, -sb * s1, cb)
                M = [
                    [t[0] * R[0][j] + t[1] * R[1][j] + t[2] * R[2][j] for j in (0, 1, 2)]
                    for t in (t0, t1, t2)
                ]
                for wrist in _wrist(M):
                    sols.append([rail_m, q1, q2, q3, *wrist])
        return sols

    def branch(self, q) -> tuple[int, int, int]:
        """(shoulder, elbow, wrist) configuration of joints q, each ±1 (0 near its singularity):
        wrist centre in front of or behind A1, the elbow's side, the sign of A5."""
        b = q[2] + q[3]
        a, c = self.wrist_in_3[0], self.wrist_in_3[2]
        r = self.off + self.L2 * math.cos(q[2]) + a * math.cos(b) + c * math.sin(b)
        phi = self.e_delta - q[3]
        return _sgn(r), _sgn(math.sin(phi)), _sgn(q[5])

    def ik(
        self,
        eye: Pose,
        rail_m: float,
        q_prev: np.ndarray,
        keep_branch: bool = False,
        wrist_min_rad: float = 0.0,
        max_step_rad: float = math.inf,
        limits: tuple[np.ndarray, np.ndarray] | None = None,
    ) -> np.ndarray | None:
        """The solution within limits nearest the previous joints (A4, A6 wrapped), or None.
        Compiled (`ik_kernel.ik_nearest`): of `ik_all`'s solutions, A1, A4 and A6 wrapped to the
        2π copy nearest the previous joints, the one nearest them (weights 1, A4 and A6 ½).

        With `keep_branch`, only solutions in the previous joints' configuration count (see
        `branch`; either side of a singularity is allowed): frame to frame the arm stays on its
        branch instead of flipping to one far away in joint space when its own hits a limit.
        With `wrist_min_rad`, a solution with |A5| below it does not count: near A5 = 0, A4 and
        A6 line up and a small turn of the cockpit needs a large, fast turn of both. With
        `max_step_rad`, a solution with a joint (A1–A6) further than it from the previous
        joints does not count: the arm never jumps to another copy of its configuration (the
        wrist flipped through A4 ± 180°) but stops at the edge of the one it is in. `limits`
        (lower, upper), if given, replace the joints' own (a platform's narrower ranges)."""
        out = np.empty(7)
        found = ik_nearest(
            np.ascontiguousarray(eye.p, dtype=float),
            np.ascontiguousarray(eye.R, dtype=float),
            float(rail_m),
            *self._choice(q_prev, keep_branch, wrist_min_rad, max_step_rad, limits, out),
        )
        return out if found else None

    def ik_command(
        self,
        neutral_eye: np.ndarray,
        pos_I_m: np.ndarray,
        euler_rad: np.ndarray,
        rail_m: float,
        q_prev: np.ndarray,
        keep_branch: bool = False,
        wrist_min_rad: float = 0.0,
        max_step_rad: float = math.inf,
        limits: tuple[np.ndarray, np.ndarray] | None = None,
    ) -> np.ndarray | None:
        """`ik` of an MCA's command (the eye's displacement from neutral_eye and the cockpit's
        attitude, simulator frame; `sim_command_to_urdf`), the pose made in the kernel too."""
        out = np.empty(7)
        found = ik_command(
            np.ascontiguousarray(neutral_eye, dtype=float),
            np.ascontiguousarray(pos_I_m, dtype=float),
            np.ascontiguousarray(euler_rad, dtype=float),
            float(rail_m),
            *self._choice(q_prev, keep_branch, wrist_min_rad, max_step_rad, limits, out),
        )
        return out if found else None

    def _choice(
        self,
        q_prev,
        keep_branch: bool,
        wrist_min_rad: float,
        max_step_rad: float,
        limits: tuple[np.ndarray, np.ndarray] | None,
        out: np.ndarray,
    ) -> tuple:
        """The kernels' arguments after the pose: what the solution is chosen by, and where it
        is written."""
        prev = np.ascontiguousarray(q_prev, dtype=float)
        lower, upper = (self.lower, self.upper) if limits is None else limits
        geometry = (lower, upper, self.kernel_geometry)
        return (prev, *geometry, keep_branch, float(wrist_min_rad), float(max_step_rad), out)

    def ik_clamped(self, eye: Pose, rail_m: float, q_prev: np.ndarray) -> np.ndarray:
        """A reachable stand-in for an unreachable pose: the arm stretched toward it and each
        joint clamped to its range, on the branch nearest the previous joints. It moves as
        smoothly as the target does, so what the pilot feels stays smooth while saturated."""
        lo, hi = self._lower, self._upper
        prev = q_prev.tolist() if isinstance(q_prev, np.ndarray) else list(q_prev)
        w = (1.0, 1.0, 1.0, 1.0, 0.5, 1.0, 0.5)
        best, best_d = None, math.inf
        for q in self.ik_all(eye, rail_m, stretch=True):
            for i in (1, 4, 6):
                q[i] = prev[i] + ((q[i] - prev[i] + math.pi) % TWO_PI - math.pi)
            q = [min(max(q[i], lo[i]), hi[i]) for i in range(7)]
            d = sum(w[i] * (q[i] - prev[i]) ** 2 for i in range(7))
            if d < best_d:
                best, best_d = q, d
        return np.array(best) if best is not None else np.array(prev)


def _sgn(x: float, eps: float = SGN_EPS) -> int:
    return 0 if abs(x) < eps else (1 if x > 0 else -1)


def _wrist(M) -> list[tuple[float, float, float]]:
    """(q4, q5, q6) with M = Rx(−q4)·Ry(q5)·Rx(−q6): two solutions, one at the singularity."""
    cb = min(1.0, max(-1.0, M[0][0]))
    sb = math.sqrt(max(0.0, 1.0 - cb * cb))
    if sb < 1e-9:  # q5 = 0: only q4 + q6 is defined; put it all on A6
        total = math.atan2(M[2][1], M[1][1])
        return [(0.0, 0.0, -total)]
    out = []
    for s in (1.0, -1.0):
        b = math.atan2(s * sb, cb)
        c = math.atan2(s * M[0][1], s * M[0][2])
        a = math.atan2(s * M[1][0], -s * M[2][0])
        out.append((-a, b, -c))
    return out


# simulator frame (x forward, y right, z down) ↔ URDF frame (x forward, y left, z up)
S = np.diag([1.0, -1.0, -1.0])


def sim_command_to_urdf(neutral_eye, pos_I_m, euler_rad) -> Pose:
    """Fast path of `sim_to_urdf_pose` with the attitude as 3-2-1 Euler angles, plain floats
    (the rotation S·R·S flips the signs of the off-diagonal y/z couplings)."""
    r, t, y = float(euler_rad[0]), float(euler_rad[1]), float(euler_rad[2])
    cf, sf, ct, st, cp, sp = (
        math.cos(r),
        math.sin(r),
        math.cos(t),
        math.sin(t),
        math.cos(y),
        math.sin(y),
    )
    R = [
        [ct * cp, -(sf * st * cp - cf * sp), -(cf * st * cp + sf * sp)],
        [-(ct * sp), sf * st * sp + cf * cp, cf * st * sp - sf * cp],
        [st, sf * ct, cf * ct],
    ]
    p = [
        neutral_eye[0] + float(pos_I_m[0]),
        neutral_eye[1] - float(pos_I_m[1]),
        neutral_eye[2] - float(pos_I_m[2]),
    ]
    return Pose(p, R)


def sim_to_urdf_pose(neutral_eye: np.ndarray, pos_I_m: np.ndarray, R_sim: np.ndarray) -> Pose:
    """An MCA's eye displacement and cockpit attitude (simulator frame) as a URDF pose."""
    return Pose(neutral_eye + S @ pos_I_m, S @ R_sim @ S)


def urdf_to_sim_pose(neutral_eye: np.ndarray, pose: Pose) -> tuple[np.ndarray, np.ndarray]:
    return S @ (pose.p - neutral_eye), S @ pose.R @ S
