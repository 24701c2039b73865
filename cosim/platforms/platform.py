"""Platform kind `arm_rail`: a six-axis arm on a linear rail, its cockpit on the flange.

The shared block (cosim.platforms.block) on the arm's kinematics. Per frame: the commanded eye
pose (simulator frame) becomes a URDF pose; the closed-form IK finds the joints nearest the last
frame's, the rail taking the MCA's rail share; the envelope, the joint limiter, the collision
check and the protection are the block's; the felt motion comes from the actual joints through
the arm's forward kinematics.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from cosim.config import ConfigError
from cosim.platforms import JointAxis
from cosim.platforms.block import (
    PROJECTION_STEPS,
    PlatformBlock,
    PlatformFrame,
    margins_cached,
)
from cosim.platforms.bullet import CLEARANCE_TO, BulletPlatform
from cosim.platforms.config import PlatformSpec
from cosim.platforms.follow_kernel import (
    BRAKED,
    NOT_FINITE,
    REACHED,
    UNKNOWN,
    clearance_bound,
    follow,
)
from cosim.platforms.ik_kernel import CHANGED, FOUND, PROJECTED, envelope_aim, eye_sim, farthest
from cosim.platforms.kinematics import Chain, Pose, cockpit_box_centre_m, sim_command_to_urdf
from cosim.platforms.limiter import JointLimiter
from cosim.signals import MotionCommand


def _rail_of(frame: PlatformFrame) -> float:
    return frame.q[0]


# a target's joints are at most this far from the joints' own position: it never runs far
# ahead of them (the joints then move together along a short segment, not each its own way
# across the workspace), and another copy of the configuration (~180° away) is never chosen
MAX_TARGET_STEP_RAD = math.radians(3.0)
A3_SELF_MARGIN_RAD = math.radians(8.0)
# the elbow stays this far on the neutral's side of its stretched pose (A3 at `Chain.e_delta`):
# across it the arm is in its other configuration, from which, A2 at its limit, there may be no
# way back to the command's pose; 5° costs 2.5 mm of reach
ELBOW_MARGIN_RAD = math.radians(5.0)
URDF_TOL = 1e-4  # m or rad: a URDF writes six significant digits
# joint positions, as fractions of each joint's range, where the URDF's eye must be the chain's
FK_CHECKS = (
    np.array([0.30, 0.60, 0.45, 0.70, 0.55, 0.35, 0.65]),
    np.array([0.80, 0.25, 0.75, 0.30, 0.40, 0.70, 0.20]),
)


class Platform(PlatformBlock):
    """The arm on its rail: the shared block (PlatformBlock) on the arm's kinematics."""

    def __init__(
        self,
        spec: PlatformSpec,
        dt_s: float,
        gui: bool = False,
        on_collision: str | None = None,
        limit_workspace: bool = True,
    ) -> None:
        self.chain = Chain(spec)
        ch = self.chain
        self.bullet = BulletPlatform(spec, gui=gui)
        limits = (ch.lower, ch.upper, ch.vmax, ch.amax)
        self._init_block(spec, dt_s, limits, on_collision, limit_workspace)
        self.rail_travel_m = spec.rail.travel_m
        self.wrist_min = math.radians(spec.safety.wrist_margin_deg)
        self.levers = self.chain.levers_m().tolist()
        # per obstacle, the levers of the joints between it and the cockpit: the joints on its
        # own way from the rail move it with the cockpit, its distance to the cockpit unchanged
        moved = self.bullet.moved_by
        self.obstacle_levers = np.array(
            [[0.0 if i in moved[o] else r for i, r in enumerate(self.levers)] for o in CLEARANCE_TO]
        )
        self._any_step = np.full(7, math.inf)
        self._inside_step = np.array(self._target_step)
        self.neutral_eye = np.array(spec.neutral.eye_m, float)
        self._neutral = list(spec.neutral.eye_m)
        park = spec.park
        self.q_park = np.array([park.rail_m, *np.radians(park.joints_deg)])
        q_neutral = self.solve(MotionCommand(np.zeros(3), np.zeros(3), 0.0), self.q_park)
        if q_neutral is None:
            self.close()
            raise ConfigError(
                f"{spec.folder / 'platform.yaml'}: neutral: eye_m {list(spec.neutral.eye_m)} is "
                "not reachable by the arm with its cockpit upright, within the joint limits and "
                f"the wrist (A5) {spec.safety.wrist_margin_deg:g}° or more off its singularity "
                "(safety: wrist_margin_deg)"
            )
        self.q_neutral = q_neutral
        self._check_model()
        self.a3_range = self._a3_range()
        if not self.a3_range[0] <= q_neutral[3] <= self.a3_range[1]:
            self.close()
            lo, hi = np.degrees(self.a3_range)
            raise ConfigError(
                f"{spec.folder / 'platform.yaml'}: neutral: eye_m {list(spec.neutral.eye_m)} "
                f"puts A3 at {math.degrees(q_neutral[3]):.1f}°, outside its range "
                f"[{lo:.1f}°, {hi:.1f}°] (at least {math.degrees(ELBOW_MARGIN_RAD):g}° short of "
                "the stretched elbow, free of self contact); allowed an eye point with the "
                "elbow bent"
            )
        # the limiter keeps A3 inside that range as it keeps every joint inside its limits
        # (its braking envelope: no overshoot past it, whatever the targets do), and the IK
        # chooses only solutions inside it
        lower, upper = ch.lower.copy(), ch.upper.copy()
        lower[3], upper[3] = self.a3_range
        self.ik_limits = (lower, upper)
        self.limiter = JointLimiter(lower, upper, ch.vmax, ch.amax, dt_s)
        self.box = margins_cached(spec, self)
        # `_aim`'s soft clip: the box's + and − margins (x, y, z in m; roll, pitch, yaw in rad)
        m = self.box
        self._box_rad = tuple(
            np.array(
                [m[f"{s}{a}"] for a in "xyz"]
                + [math.radians(m[f"{s}{a}"]) for a in ("roll", "pitch", "yaw")]
            )
            for s in "+-"
        )
        self._init_neutral(q_neutral)
        # `_follow`'s fixed inputs and outputs, as its kernel takes them
        self._follow_fixed = (
            np.array(self._plan_limits, dtype=float),
            np.array([*self.a3_range, self.wrist_min], dtype=float),
            self.obstacle_levers,
        )
        self._follow_out = (np.empty(7), np.empty(7), np.empty(7), np.zeros(2, dtype=np.int64))

    def eye_pose(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        # urdf_to_sim_pose(self.neutral_eye, self.chain.eye(q)), compiled
        q = np.ascontiguousarray(q, float)
        if q.shape != (7,):  # the kernel does not check its bounds
            raise ValueError(f"the arm's eye pose asked for {q.shape} joints, not 7")
        p, R = np.empty(3), np.empty((3, 3))
        eye_sim(q, self.chain.kernel_geometry, self.neutral_eye, p, R)
        return p, R

    def rail_of(self, q: np.ndarray) -> float:
        return float(q[0])

    def _admissible(self, q: np.ndarray) -> bool:
        # the aim's IK keeps both; a step toward it, or where braking from it stops, must too
        return self.a3_range[0] <= q[3] <= self.a3_range[1] and abs(q[5]) >= self.wrist_min

    # ---- the MotionPlatform protocol's reporting side ---------------------------------------
    @property
    def joint_axes(self) -> tuple[JointAxis, ...]:
        return joint_axes(self.spec)

    @property
    def extra_columns(self) -> tuple[tuple[str, Callable[[PlatformFrame], float]], ...]:
        return (("rail_m", _rail_of),)

    # ---- the protocol's hooks for jobs ------------------------------------------------------
    def open_gui(self) -> int:
        """Show the arm and cockpit in a PyBullet GUI window (its client replaces the DIRECT
        one); returns the GUI's client id, whose keyboard events a session reads."""
        import pybullet as pb

        q = self.limiter.q.copy()
        self.bullet.close()
        self.bullet = BulletPlatform(self.spec, gui=True)
        self.bullet.set_joints(q)
        pb.resetDebugVisualizerCamera(8.0, 50, -20, [1.5, 0, 1.6], physicsClientId=self.bullet.cid)
        return self.bullet.cid

    # ---- kinematics of a command ------------------------------------------------------------
    def target_pose(
        self, cmd: MotionCommand, pos_scale: float = 1.0, ang_scale: float = 1.0
    ) -> tuple[Pose, float]:
        pos = cmd.pos_I_m if pos_scale == 1.0 else [pos_scale * v for v in cmd.pos_I_m]
        ang = cmd.euler_rad if ang_scale == 1.0 else [ang_scale * v for v in cmd.euler_rad]
        pose = sim_command_to_urdf(self._neutral, pos, ang)
        travel = self.spec.rail.travel_m
        rail = min(max(cmd.rail_m * pos_scale, -travel), travel)
        return pose, rail

    def solve(
        self, cmd: MotionCommand, q_prev: np.ndarray, pos_scale: float = 1.0, ang_scale: float = 1.0
    ) -> np.ndarray | None:
        pose, rail = self.target_pose(cmd, pos_scale, ang_scale)
        return self.chain.ik(
            pose,
            rail,
            q_prev,
            keep_branch=True,
            wrist_min_rad=self.wrist_min,
            limits=getattr(self, "ik_limits", None),  # None while the neutral is found
        )

    def _check_model(self) -> None:
        """The URDF is the machine platform.yaml describes (joint limits, the chain to the eye,
        the cockpit's box), and the park pose touches nothing: a stale URDF, or a park the arm
        is stuck in, is refused before anything flies. (A run's move from park is checked as it
        is made, and a collision there makes the run invalid.)"""
        urdf, yaml_path = self.spec.folder / self.spec.urdf, self.spec.folder / "platform.yaml"
        problem = self._urdf_mismatch()
        if problem:
            self.close()
            raise ConfigError(
                f"{urdf}: does not match {yaml_path}: {problem}; write the URDF again from "
                f"platform.yaml (python scripts/make_urdf.py {self.spec.name})"
            )
        self.bullet.set_joints(self.q_park)
        c = self.bullet.contact()
        if c.colliding or self.bullet.self_colliding():
            self.close()
            hit = c.nearest if c.clearance_m < 0 else "itself, link against link"
            raise ConfigError(
                f"{yaml_path}: park: at the park pose the platform touches {hit}; allowed a "
                "pose clear of everything"
            )
        self.bullet.set_joints(self.q_neutral)

    def _urdf_mismatch(self) -> str | None:
        ch, b = self.chain, self.bullet
        names = ["rail", *(j.name for j in self.spec.joints)]
        for n, (lo, hi), lo_s, hi_s in zip(names, b.joint_limits(), ch.lower, ch.upper):
            if abs(lo - lo_s) > URDF_TOL or abs(hi - hi_s) > URDF_TOL:
                yaml_lim = f"[{lo_s:.6g}, {hi_s:.6g}]"
                return f"joint {n}: limits [{lo:.6g}, {hi:.6g}], platform.yaml {yaml_lim}"
        if b.moved_by["cockpit"] != frozenset(range(len(names))):
            return "the cockpit link is not carried by every moving joint (the rail, A1–A6)"
        # the clearance bound's levers assume this box, where make_urdf puts it
        size_m = self.spec.cockpit.size_m
        want = (tuple(size_m), cockpit_box_centre_m(size_m))
        box = b.collision_box("cockpit")
        if box is None:
            return "the cockpit's collision shape is not one unrotated box"
        if max(abs(x - y) for x, y in zip(box[0], want[0])) > 1e-3:
            return f"cockpit box {box[0]} m, platform.yaml size_m {list(size_m)}"
        if max(abs(x - y) for x, y in zip(box[1], want[1])) > 1e-3:
            centre = [round(x, 4) for x in box[1]]
            return (
                f"cockpit box centred at {centre} m in the cockpit link's frame, allowed "
                f"{list(want[1])}"
            )
        span = ch.upper - ch.lower
        for q in [self.q_park, self.q_neutral, *(ch.lower + f * span for f in FK_CHECKS)]:
            b.set_joints(q)
            p, R = b.link_pose("eye")
            want = ch.frames(q)["eye"]
            dp = float(np.linalg.norm(p - want.p))
            dR = float(np.abs(R - want.R).max())
            if dp > 1e-3 or dR > 1e-3:
                return (
                    f"the eye at joints {np.round(q, 3).tolist()} is {dp:.3f} m from where the "
                    "arm geometry puts it"
                )
        return None

    def _a3_range(self) -> tuple[float, float]:
        """A3's range: on the neutral's side of the stretched elbow (ELBOW_MARGIN_RAD from it),
        and without the arm touching itself (the upper arm against the forearm when the elbow
        folds; it depends on A3 alone), followed from neutral in steps of 0.5°, less
        A3_SELF_MARGIN_RAD: the clearance bound covers the cockpit, not link against link."""
        out = []
        lo, hi = self.chain.lower[3], self.chain.upper[3]
        stretched = self.chain.e_delta
        if self.q_neutral[3] > stretched:
            lo = max(lo, stretched + ELBOW_MARGIN_RAD)
        else:
            hi = min(hi, stretched - ELBOW_MARGIN_RAD)
        for sign, end in ((-1.0, lo), (1.0, hi)):
            q = self.q_neutral.copy()
            edge = end
            while (q[3] - end) * sign < 0:
                q[3] = q[3] + sign * math.radians(0.5)
                self.bullet.set_joints(q)
                if self.bullet.self_colliding():
                    edge = q[3] - sign * A3_SELF_MARGIN_RAD
                    break
            out.append(edge)
        self.bullet.set_joints(self.q_neutral)
        return out[0], out[1]

    def _ik_near(self, cmd: MotionCommand, q_prev: np.ndarray) -> np.ndarray | None:
        """The command's joints on q_prev's configuration, near it (MAX_TARGET_STEP_RAD), the
        wrist off its singularity by the margin; None if there are none."""
        return self._ik_on_branch(cmd, q_prev, MAX_TARGET_STEP_RAD)

    def _ik_far(self, cmd: MotionCommand, q_prev: np.ndarray) -> np.ndarray | None:
        """As `_ik_near`, however far from q_prev (no step window)."""
        return self._ik_on_branch(cmd, q_prev, math.inf)

    def _ik_on_branch(
        self, cmd: MotionCommand, q_prev: np.ndarray, max_step_rad: float
    ) -> np.ndarray | None:
        travel = self.spec.rail.travel_m
        return self.chain.ik_command(
            self.neutral_eye,
            cmd.pos_I_m,
            cmd.euler_rad,
            min(max(cmd.rail_m, -travel), travel),
            q_prev,
            keep_branch=True,
            wrist_min_rad=self.wrist_min,
            max_step_rad=max_step_rad,
            limits=self.ik_limits,
        )

    def _follow(self, aim: list[float]) -> tuple[list[float], list[float], bool]:
        """`PlatformBlock._follow` compiled (`follow_kernel.follow`): the same step to the bit.
        PyBullet is queried here, for each candidate the lever bound cannot show clear, and the
        kernel called again with the answer. Its limits, A3's range, the wrist margin and the
        obstacles' levers are the platform's as built; without levers, or on a non-finite input, the
        interpreter's planner answers."""
        if self.obstacle_levers is None:
            return super()._follow(aim)
        L, adm, levers = self._follow_fixed
        out_q, out_v, out_stop, need = self._follow_out
        known = np.full(PROJECTION_STEPS + 2, UNKNOWN, dtype=np.int64)
        args = (
            np.ascontiguousarray(self.q_last_target, dtype=float),
            np.array(self._tv, dtype=float),
            np.array(aim, dtype=float),
            np.array(self._aim_prev, dtype=float),
            L,
            self.dt_s,
            adm,
            levers,
            self._anchor_q,
            self._anchor_clear,
            self.envelope_m,
            PROJECTION_STEPS,
            known,
            out_q,
            out_v,
            out_stop,
            need,
        )
        while (k := follow(*args)) >= 0:
            known[k] = self._candidate_clear(out_q, out_stop, need)
        if k == NOT_FINITE:
            return super()._follow(aim)
        if k == BRAKED:
            self.braking_frames += 1
        return out_q.tolist(), out_v.tolist(), k == REACHED

    def _clearance_bound(self, q: list[float]) -> float:
        """`PlatformBlock._clearance_bound` compiled: the same bound to the bit."""
        levers = self._follow_fixed[2]
        return clearance_bound(np.array(q, dtype=float), levers, self._anchor_q, self._anchor_clear)

    def _candidate_clear(self, step: np.ndarray, stop: np.ndarray, need: np.ndarray) -> int:
        """1 if a planned step and its braking stop, each queried where `need` says, are
        `envelope_clearance_m` clear; else 0 (the stop is not queried once the step fails)."""
        for pose, ask in ((step, need[0]), (stop, need[1])):
            if ask and not self._queried_clear(pose):
                return 0
        return 1

    def _aim(
        self, cmd: MotionCommand, q_prev: np.ndarray
    ) -> tuple[MotionCommand, bool, MotionCommand, np.ndarray | None, bool]:
        """`PlatformBlock._aim` compiled with the arm's IK (`ik_kernel.envelope_aim`): the same
        commands tried in the same order, the same result to the bit."""
        last = self._last_ok
        lim, aim, q = np.empty(7), np.empty(7), np.empty(7)
        flags = envelope_aim(
            _as_array(cmd),
            np.zeros(7) if last is None else _as_array(last),
            last is not None,
            *self._box_rad,
            self.rail_travel_m,
            self.neutral_eye,
            np.ascontiguousarray(q_prev, dtype=float),
            *self.ik_limits,
            self.chain.kernel_geometry,
            self.wrist_min,
            MAX_TARGET_STEP_RAD,
            self._any_step,
            PROJECTION_STEPS,
            lim,
            aim,
            q,
        )
        limited = MotionCommand(lim[:3], lim[3:6], float(lim[6]))
        projected = bool(flags & PROJECTED)
        if not projected:
            aim_cmd = limited
        elif flags & FOUND:
            aim_cmd = MotionCommand(aim[:3], aim[3:6], float(aim[6]))
        else:
            aim_cmd = last
        return limited, bool(flags & CHANGED), aim_cmd, q if flags & FOUND else None, projected

    def _farthest(
        self,
        a: MotionCommand,
        b: MotionCommand,
        q_prev: np.ndarray,
        joints: Callable[[MotionCommand, np.ndarray], np.ndarray | None] | None = None,
    ) -> tuple[MotionCommand, np.ndarray | None]:
        """`PlatformBlock._farthest` compiled with the arm's IK (`ik_kernel.farthest`): the same
        commands tried in the same order, the same result, for the IK (`_ik_near`) and for the
        unclipped path's `_inside`."""
        prev = np.ascontiguousarray(q_prev, dtype=float)
        if joints is None or joints == self._ik_near:
            ref, step = prev, self._any_step
        elif joints == self._inside:  # within a frame's step of the last target
            ref = np.ascontiguousarray(self.q_last_target, dtype=float)
            step = self._inside_step
        else:
            return super()._farthest(a, b, q_prev, joints)
        cmd, q = np.empty(7), np.empty(7)
        found = farthest(
            self.neutral_eye,
            _as_array(a),
            _as_array(b),
            self.spec.rail.travel_m,
            prev,
            *self.ik_limits,
            self.chain.kernel_geometry,
            self.wrist_min,
            MAX_TARGET_STEP_RAD,
            ref,
            step,
            PROJECTION_STEPS,
            cmd,
            q,
        )
        if not found:
            return a, None
        return MotionCommand(cmd[:3].copy(), cmd[3:6].copy(), float(cmd[6])), q


def _as_array(c: MotionCommand) -> np.ndarray:
    """A command as the kernels take it: displacement, attitude, rail."""
    return np.array([*c.pos_I_m, *c.euler_rad, c.rail_m], dtype=float)


def joint_axes(spec: PlatformSpec) -> tuple[JointAxis, ...]:
    """The rail and A1–A6 as log columns (m, rad) and as shown (m, deg)."""
    rail = spec.rail
    out = [JointAxis("q_rail_m_joint", "rail [m]", 1.0, -rail.travel_m, rail.travel_m)]
    for i, j in enumerate(spec.joints, start=1):
        out.append(
            JointAxis(
                f"q_a{i}_rad",
                f"A{i} [deg]",
                180 / math.pi,
                math.radians(j.lower_deg),
                math.radians(j.upper_deg),
                band_only=(j.upper_deg - j.lower_deg) > 360.0,
            )
        )
    return tuple(out)


CHECKED = "the cockpit against the arm links, the rail and the floor, and the arm against itself"
SPEC, PLATFORM = PlatformSpec, Platform  # this platform kind (cosim.platforms.KINDS)
