"""The shared parts of a motion platform block, whatever its kind: the motion envelope (a soft
clip of each axis at its margin, then the whole pose checked, a combination outside projected
onto its boundary by bisection from the last command inside), the joint limiter (position,
speed, acceleration of every joint), the servo, the protection (a halt once braking from now
would end closer than the margin to an obstacle), the invariants checked every frame, the felt
motion from the joints' forward kinematics, parking, and the safety summary.

A kind subclasses PlatformBlock and gives its kinematics: `_ik_near` (the joints of a command
near the last ones, or None), `eye_pose` (the eye's pose in the simulator frame from joints),
`_admissible` (a kind's own test of a target, e.g. a joint range free of self contact),
`rail_of` and `rail_travel_m`, `obstacle_levers` (per obstacle its `Contact.each_m` measures,
a bound on how far any cockpit point moves relative to it per unit of each joint; None to query
PyBullet every time), and `bullet` (set_joints, contact, snapshot).
"""

from __future__ import annotations

import hashlib
import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from cosim.config import config_hash
from cosim.lti import AxisFilters, lp2
from cosim.platforms.bullet import CONTACT_SLACK_M, Contact
from cosim.platforms.felt import FeltMotion
from cosim.platforms.frame_kernel import (
    LIMIT_BROKEN,
    OFF_LAGGED,
    OFF_NOW,
    frame_checks,
)
from cosim.platforms.frame_kernel import soft_clip as _soft_clip
from cosim.platforms.limiter import JointLimiter, _stop_speed
from cosim.signals import MotionCommand

FIRST_TARGET_RAMP = 200  # steps of the first command's ramp from neutral (0.5 % each)
FIRST_TARGET_STEPS = 2000  # at most this many steps to the first command: 16 s at 120 Hz
# the clearance is measured wherever its bound could come this close to the protection margin
# or to the run's least clearance so far (PyBullet's distances near contact are good to ~1e-6 m)
CLEARANCE_SLACK_M = 1e-3
PROJECTION_STEPS = 8  # bisection steps onto the envelope's boundary: 1/256 of a frame's step
# the last clearances PyBullet measured in flight (the joints, a plan's poses, the protection's
# stop), each with its pose, kept as anchors of the lever bound
CLEARANCE_ANCHORS = 8
# an anchor's clearance is kept this much lower: PyBullet's distance to an obstacle, measured
# again after a motion that cannot change it (a joint that moves both together), differs by
# rounding (up to 2e-15 m seen)
DISTANCE_ROUNDING_M = 1e-6
# the envelope's projection held this long without moving, its command elsewhere, the target
# goes the joints' way to the command's own joints (`_ik_far`) where there are any
HELD_S = 0.5


def _finite(cmd: MotionCommand) -> bool:
    return math.isfinite(cmd.rail_m) and all(map(math.isfinite, (*cmd.pos_I_m, *cmd.euler_rad)))


def _blend(a: MotionCommand, b: MotionCommand, s: float) -> MotionCommand:
    """The command a fraction s of the way from a to b (axis by axis)."""
    return MotionCommand(
        np.asarray(a.pos_I_m) + s * (np.asarray(b.pos_I_m) - np.asarray(a.pos_I_m)),
        np.asarray(a.euler_rad) + s * (np.asarray(b.euler_rad) - np.asarray(a.euler_rad)),
        a.rail_m + s * (b.rail_m - a.rail_m),
    )


def _same_command(a: MotionCommand, b: MotionCommand | None) -> bool:
    """a and b the same command to 1e-9 (m, rad) on every axis."""
    if b is None:
        return False
    pairs = zip((*a.pos_I_m, *a.euler_rad, a.rail_m), (*b.pos_I_m, *b.euler_rad, b.rail_m))
    return all(abs(x - y) <= 1e-9 for x, y in pairs)


def _euler_321(R: np.ndarray) -> tuple[float, float, float]:
    """Roll, pitch, yaw (3-2-1) of a body-to-inertial rotation (frames.R_nb's inverse)."""
    r = R.tolist()
    return (
        math.atan2(r[2][1], r[2][2]),
        math.asin(max(-1.0, min(1.0, -r[2][0]))),
        math.atan2(r[1][0], r[0][0]),
    )


def _as_command(p_sim: np.ndarray, R_sim: np.ndarray, rail_m: float) -> MotionCommand:
    return MotionCommand(np.asarray(p_sim, float).copy(), np.array(_euler_321(R_sim)), rail_m)


def _brake_frames(v: list[float], lims: list[tuple]) -> int:
    """The fewest frames in which every joint, slowing down together, comes to rest within
    its acceleration limit (lims: the joint limiter's per-joint tuples, a·dt fourth)."""
    return math.ceil(max(abs(x) / lim[3] for x, lim in zip(v, lims)) - 1e-9)


def _braked(v: list[float], lims: list[tuple]) -> list[float]:
    """Speeds one frame into a braking in which every joint slows down together, linearly to
    rest in n frames (`_brake_frames`; from then on each frame takes v/n off: where it stops
    does not move)."""
    n = _brake_frames(v, lims)
    return [x * (1.0 - 1.0 / n) for x in v] if n >= 1 else [0.0] * len(v)


def _stop_point(q: list[float], v: list[float], lims: list[tuple], dt: float) -> list[float]:
    """Where joints at q with speeds v come to rest braking as `_braked` does: in n frames,
    v·dt·(n − 1)/2 further."""
    n = _brake_frames(v, lims)
    return [x + vi * dt * max(n - 1, 0) / 2.0 for x, vi in zip(q, v)]


@dataclass(frozen=True, slots=True, eq=False)
class PlatformFrame:
    """One frame of the platform: what the pilot feels and how safe it was."""

    f_B_mps2: np.ndarray
    omega_B_rps: np.ndarray
    q: np.ndarray  # the joints as they are (after the servo)
    collision: bool
    clearance_m: float
    saturated: bool
    halted: bool
    lim: MotionCommand  # the command after the envelope: what the joints were sent toward
    pose: tuple[float, ...]  # the eye's pose from the joints (x, y, z m; roll, pitch, yaw rad)


class PlatformBlock:
    """Block: parameters (spec), state (limiter, servo, felt motion, halt), step(cmd). A
    subclass sets its kinematics up, then calls `_init_block`, then `_init_neutral`."""

    obstacle_levers: np.ndarray | None = None
    rail_travel_m: float = 0.0

    def _init_block(
        self,
        spec,
        dt_s: float,
        limits: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray],
        on_collision: str | None,
        limit_workspace: bool,
    ) -> None:
        """The shared state: the joints' limits (lower, upper, speed, acceleration), the
        limiter and servo on them, the felt motion, the safety settings and counters."""
        self.spec = spec
        self.dt_s = dt_s
        self.lower, self.upper, self.vmax, self.amax = (np.asarray(x, float) for x in limits)
        n = len(self.lower)
        self.limiter = JointLimiter(self.lower, self.upper, self.vmax, self.amax, dt_s)
        pipe = spec.pipeline
        self.servo = None
        if pipe.servo_bandwidth_hz > 0:
            wn = 2 * math.pi * pipe.servo_bandwidth_hz
            self.servo = AxisFilters([lp2(pipe.servo_damping, wn)] * n, dt_s)
        self.felt = FeltMotion(dt_s)
        self.on_collision = on_collision or spec.safety.on_collision
        # False: commands go to the IK unclipped and unchecked (tests that drive into things)
        self.limit_workspace = limit_workspace
        saf = spec.safety
        self.protection_m = saf.protection_margin_m
        self.envelope_m = saf.envelope_clearance_m
        self.clearance_every_frame = saf.clearance_every_frame
        self.clearance_queries = 0  # frames whose clearance PyBullet measured
        self.halted = False
        self.saturations = 0
        self.collisions = 0  # frames in collision
        self.collision_events = 0  # collisions that began (rising edges)
        self.limit_violations = 0  # frames where a joint broke a limit (must stay 0)
        # the joints and speeds of the frame before (hist), known for none, one or two frames
        self._hist, self._hist_known = np.zeros((2, n)), 0
        self._was_colliding = False
        self.nan_commands = 0
        # frames where the pose is off the limited command of the servo's lag ago (> 2 cm/2°),
        # and off the same frame's command (the servo's lag left in)
        self.tracking_frames = 0
        self.untimed_tracking_frames = 0
        self.projected_frames = 0  # frames the envelope projected (a combination out of it)
        self.target_queries = 0  # PyBullet queries of a target or stop pose the bound left open
        self.margin_frames = 0  # frames closer to an obstacle than the protection margin
        self.protection_halts = 0  # halts made by the protection before any contact
        self.lost_frames = 0  # frames the real platform could not make: in contact or halted
        self._last_ok: MotionCommand | None = None  # the last command inside the envelope
        self.min_clearance = (math.inf, None, False, "")  # (clearance, q, colliding, nearest)
        self._lim = None
        self._target_step = (self.vmax * dt_s * (1.0 + 1e-9)).tolist()
        self.braking_frames = 0  # frames the envelope braked the target: no step was inside
        # frames the target went the joints' way to the command's own joints, the projection
        # having held still for HELD_S (the way along the command's own path blocked, e.g. by
        # the wrist margin around its singularity)
        self.joint_space_frames = 0
        self._held_limit = max(1, round(HELD_S / dt_s))
        self._clear_held()
        # the servo's lag at low frequency (2ζ/ωn of its second-order response: a delay the
        # delay test measures, not a motion of another shape), in frames
        self.servo_lag_s = 0.0
        if self.servo is not None:
            self.servo_lag_s = 2.0 * pipe.servo_damping / (2 * math.pi * pipe.servo_bandwidth_hz)
        lag = self.servo_lag_s / dt_s
        self._lag_k, self._lag_f = int(lag), lag - int(lag)
        # the limited commands (x, y, z, roll, pitch, yaw) of the servo's lag and one frame more,
        # a ring whose newest row is at _lims_head
        self._lims = np.zeros((self._lag_k + 2, 6))
        self._lims_head = 0
        self._pose = np.empty(6)

    def _init_neutral(self, q_neutral: np.ndarray) -> None:
        """At neutral, with the invariants' bounds (rounding tolerance included) on the
        limiter's limits as they are now."""
        self.q_neutral = q_neutral
        # the lever bound's anchors: joints and clearance of the poses last measured
        self._anchor_q = np.zeros((CLEARANCE_ANCHORS, len(q_neutral)))
        self._forget_anchors()
        self.q_last_target = q_neutral.copy()
        self._plan_limits = self.limiter.joints
        self._tv = [0.0] * len(q_neutral)
        self._aim_prev = q_neutral.tolist()
        p_sim, R_sim = self.eye_pose(q_neutral)  # the servo's lag looks back at rest here
        self._lims[:] = (*p_sim.tolist(), *_euler_321(R_sim))
        lim = self.limiter
        self._tolerated = np.array(
            [
                [x - 1e-9 for x in self.lower.tolist()],
                [x + 1e-9 for x in self.upper.tolist()],
                [x * (1 + 1e-6) + 1e-9 for x in lim.vmax.tolist()],
                [x * (1 + 1e-6) + 1e-6 for x in lim.amax.tolist()],
            ]
        )

    def close(self) -> None:
        self.bullet.close()

    # ---- a kind's kinematics ----------------------------------------------------------------
    def _ik_near(self, cmd: MotionCommand, q_prev: np.ndarray) -> np.ndarray | None:
        raise NotImplementedError

    def eye_pose(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The eye's position and the cockpit's attitude, simulator frame, from joints q."""
        raise NotImplementedError

    def _clear_held(self) -> None:
        """No hold counted, not going the joints' way (a reset, a halt)."""
        self._held_frames, self._going_far, self._far_blocked = 0, False, False

    def _ik_far(self, cmd: MotionCommand, q_prev: np.ndarray) -> np.ndarray | None:
        """The command's joints on q_prev's configuration however far from it, or None (a kind
        whose IK has no configurations to keep gives None: `_ik_near` already has them)."""
        return None

    def _admissible(self, q: np.ndarray) -> bool:
        return True

    def rail_of(self, q: np.ndarray) -> float:
        return 0.0

    # ---- the MotionPlatform protocol's reporting side ---------------------------------------
    def safety_summary(self) -> dict:
        """What the platform did for safety over the run (summary.json's platform_detail)."""
        least, q_least, colliding, nearest = self.min_clearance
        return {
            "collisions": self.collision_events,
            "collision_frames": self.collisions,
            "min_clearance_m": None if q_least is None else float(least),
            "min_clearance_q": None if q_least is None else [float(v) for v in q_least],
            "min_clearance_colliding": bool(colliding),
            "min_clearance_to": nearest,
            "workspace_saturation_frames": self.saturations,
            "nan_commands": self.nan_commands,
            "limit_violations": self.limit_violations,
            "envelope_projected_frames": self.projected_frames,
            "tracking_frames": self.tracking_frames,
            "envelope_braking_frames": self.braking_frames,
            "joint_space_frames": self.joint_space_frames,
            "tracking_lag_s": self.servo_lag_s,
            "untimed_tracking_frames": self.untimed_tracking_frames,
            "margin_frames": self.margin_frames,
            "protection_margin_m": self.protection_m,
            "protection_halts": self.protection_halts,
            "bound_queries": self.target_queries,
            "clearance_queries": self.clearance_queries,
            "halted": self.halted,
            "seconds_lost_s": self.lost_frames * self.dt_s,
            "on_collision": self.on_collision,
        }

    def snapshot_least_clearance(self, path) -> bool:
        """A picture of the pose of least clearance (the SIVOR study's Figure 12); False if none."""
        _, q, colliding, _ = self.min_clearance
        if q is None:
            return False
        self.bullet.snapshot(q, path, colliding)
        return True

    # ---- the protocol's hooks for jobs ------------------------------------------------------
    @property
    def parts(self) -> tuple[str, ...]:
        return tuple(self._part_owners())

    def wrap_part(self, name: str, wrap: Callable[[Callable], Callable]) -> None:
        """Replace one part of step() by `wrap(part)` (the bench's timers), at each of its
        callables."""
        for owner, attr in self._part_owners()[name]:
            setattr(owner, attr, wrap(getattr(owner, attr)))

    def _part_owners(self) -> dict[str, tuple[tuple[object, str], ...]]:
        return {
            "workspace limiter + IK": ((self, "reachable"),),
            "joint limiter": ((self.limiter, "step"),),
            # the pose placed in PyBullet, where a query needs it
            "kinematic update (PyBullet)": ((self.bullet, "_place"),),
            # whether two bodies touch (every frame) and the clearance (where it is measured)
            "collision query (PyBullet)": ((self.bullet, "touching"), (self.bullet, "contact")),
            "felt motion": ((self.felt, "step"),),
        }

    def come_home(self, q_now: np.ndarray | None = None, max_s: float = 20.0) -> dict:
        """From wherever the run left it (its last joints, q_now): to rest at neutral, then
        along a quintic to park, within the joint limits; what it took (parked, duration, peak
        speed and acceleration as ratios of the limits)."""
        lim = self.limiter
        zero = MotionCommand(np.zeros(3), np.zeros(3), 0.0)
        qs = [lim.q.copy() if q_now is None else np.asarray(q_now, float).copy()]
        self.halted = False
        at_neutral = False
        for _ in range(int(max_s / self.dt_s)):
            fr = self.step(zero)
            qs.append(fr.q)
            if np.abs(lim.v).max() < 1e-6 and np.abs(fr.q - self.q_neutral).max() < 1e-6:
                at_neutral = True
                break
        to_park = self.park_from(lim.q.copy())
        hits, checked, least, nearest = self._check_path(to_park)
        qs = np.array(qs + list(to_park))
        v = np.diff(qs, axis=0) / self.dt_s
        a = np.diff(v, axis=0) / self.dt_s
        self.bullet.set_joints(qs[-1])
        return {
            # at park, by a way that touched nothing
            "parked": bool(np.abs(qs[-1] - self.q_park).max() < 1e-9) and hits == 0,
            "reached_neutral": at_neutral,  # within max_s; else it went to park from where it was
            "duration_s": len(qs) * self.dt_s,
            "peak_speed_ratio": float(np.max(np.abs(v) / self.vmax)) if len(v) else 0.0,
            "peak_accel_ratio": float(np.max(np.abs(a) / self.amax)) if len(a) else 0.0,
            "park_collisions": hits,
            "park_poses_checked": checked,
            "park_min_clearance_m": float(least),
            "park_min_clearance_to": nearest,
        }

    def _check_path(self, traj: np.ndarray) -> tuple[int, int, float, str]:
        """About 60 poses of a joint path through PyBullet: poses in contact, poses checked,
        the least clearance and what it was to."""
        n = len(traj) - 1
        hits = checked = 0
        least, nearest = math.inf, ""
        for q in traj[:: max(1, n // 60)]:
            self.bullet.set_joints(q)
            c = self.bullet.contact()
            hits += int(c.colliding)
            checked += 1
            if c.clearance_m < least:
                least, nearest = c.clearance_m, c.nearest
        return hits, checked, least, nearest

    # ---- the motion envelope and protection ------------------------------------------------
    def limit_command(self, cmd: MotionCommand) -> tuple[MotionCommand, bool]:
        """The workspace limiter: each axis of the command (displacement, attitude, rail)
        through a soft clip at the platform's margin from neutral on that axis (`margins`,
        scaled by WORKSPACE_FILL; `frame_kernel.soft_clip`): linear up to SOFT_KNEE of it, then
        easing into it with a continuous slope, so a saturated command still moves smoothly and
        the cockpit keeps the attitude it can have. True when an axis was changed by more than
        1 mm or 0.06°."""
        m = self.box
        travel = self.rail_travel_m
        rail = _soft_clip(cmd.rail_m, travel, travel)
        # the margins are the platform's, the rail at rest: x is limited as the share of it
        # the rail does not carry (all of it on a platform without a rail)
        arm = [cmd.pos_I_m[0] - (cmd.rail_m if travel > 0 else 0.0), cmd.pos_I_m[1], cmd.pos_I_m[2]]
        pos = [_soft_clip(v, m[f"+{a}"], m[f"-{a}"]) for v, a in zip(arm, "xyz")]
        pos[0] += rail
        axes = ("roll", "pitch", "yaw")
        ang = [
            _soft_clip(v, math.radians(m[f"+{a}"]), math.radians(m[f"-{a}"]))
            for v, a in zip(cmd.euler_rad, axes)
        ]
        changed = (
            max(abs(a - b) for a, b in zip(pos, cmd.pos_I_m)) > 1e-3
            or max(abs(a - b) for a, b in zip(ang, cmd.euler_rad)) > 1e-3
            # without a rail its share is the platform's own x, not a change
            or (travel > 0 and abs(rail - cmd.rail_m) > 1e-3)
        )
        return MotionCommand(np.array(pos), np.array(ang), rail), changed

    def reachable(
        self, cmd: MotionCommand, q_prev: np.ndarray
    ) -> tuple[np.ndarray, MotionCommand, bool]:
        """The motion envelope: the next target joints for the command, the command they
        realize (the limited command) and whether it differs from the command (saturated).

        Each axis of the command goes through the soft clip at its margin (`limit_command`).
        The arm's IK then gives its joints on the joints' branch, near them (no copy of the
        wrist), the wrist off its singularity (the aim); where there are none, the aim is the
        farthest pose on the way there from the last limited command that has them
        (bisection). The target then steps toward the aim as the joints can (`_follow`): within
        every joint's speed and acceleration, braking before its limits and before the aim, and
        clear of every obstacle by `envelope_clearance_m` at the step and where braking from it
        would stop. So the joints take every target exactly, the pose stays on the limited
        command, and the envelope's boundary is approached no faster than it can be stopped at.
        Unclipped (`limit_workspace` False, tests that drive into things), see `_reachable_raw`."""
        if not self.limit_workspace:
            return self._reachable_raw(cmd, q_prev)
        limited, changed, aim, q_aim, projected = self._aim(cmd, q_prev)
        aim_q = self._aim_prev if q_aim is None else q_aim.tolist()
        if not projected:
            self._far_blocked = False  # the command's own path is open again
        going_far = False
        held = self._held_frames >= self._held_limit
        if projected and not self._far_blocked and (self._going_far or held):
            if self._going_far and held:  # the joints' way is blocked too: stay on the path
                self._far_blocked = True
            else:
                q_far = self._ik_far(limited, q_prev)
                if q_far is not None:
                    going_far = True
                    self.joint_space_frames += 1
                    aim, q_aim, aim_q = limited, q_far, q_far.tolist()
        if going_far != self._going_far:
            self._held_frames = 0
            self._aim_prev = aim_q  # a new aim, not a moving one: its speed is 0
        self._going_far = going_far
        reached = self._step_target(aim_q)
        projected = projected or not reached
        self.projected_frames += int(projected)
        q = self.q_last_target
        if reached and q_aim is not None:
            lim = aim
        else:  # the target is short of the aim: the command it realizes is its own pose
            lim = self._pose_command(q)
        # held: short of the command and not moving, whether the projection or a step stopped
        still = projected and _same_command(lim, self._last_ok)
        self._held_frames = self._held_frames + 1 if still else 0
        self._last_ok = lim
        return q.copy(), lim, changed or projected

    def _aim(
        self, cmd: MotionCommand, q_prev: np.ndarray
    ) -> tuple[MotionCommand, bool, MotionCommand, np.ndarray | None, bool]:
        """Where the envelope aims for the command: the command soft-clipped (`limit_command`:
        the limited command, and whether it was changed), then its joints near q_prev
        (`_ik_near`); where there are none and a last command inside is known, the farthest
        command toward it that has them (`_farthest`), then on along the boundary toward its
        attitude, then toward it whole, so a saturated axis does not hold the others still.
        The limited command, changed, the aim, its joints (None if none) and whether it was
        projected."""
        limited, changed = self.limit_command(cmd)
        aim, q_aim = limited, self._ik_near(limited, q_prev)
        projected = False
        if q_aim is None and self._last_ok is not None:
            projected = True
            aim, q_aim = self._farthest(self._last_ok, limited, q_prev)
            for slide in (
                MotionCommand(aim.pos_I_m, limited.euler_rad, aim.rail_m),
                limited,
            ):
                if q_aim is None:
                    break
                c, qc = self._farthest(aim, slide, q_prev)
                if qc is not None:
                    aim, q_aim = c, qc
        return limited, changed, aim, q_aim, projected

    def _farthest(
        self,
        a: MotionCommand,
        b: MotionCommand,
        q_prev: np.ndarray,
        joints: Callable[[MotionCommand, np.ndarray], np.ndarray | None] | None = None,
    ) -> tuple[MotionCommand, np.ndarray | None]:
        """The farthest command on the way from a to b (bisection) that has joints near q_prev
        (`joints`, the IK by default), and those joints; (a, None) if none."""
        joints = joints or self._ik_near
        best, q_best = a, None
        lo, hi = 0.0, 1.0
        # near the wrist's singularity a tiny turn of the cockpit is a large one of A4 and A6:
        # bisect further while nothing is found, up to 2 × PROJECTION_STEPS
        for k in range(2 * PROJECTION_STEPS):
            if k >= PROJECTION_STEPS and q_best is not None:
                break
            mid = 0.5 * (lo + hi)
            c = _blend(a, b, mid)
            qm = joints(c, q_prev)
            if qm is None:
                hi = mid
            else:
                lo, best, q_best = mid, c, qm
        return best, q_best

    def _pose_command(self, q: np.ndarray) -> MotionCommand:
        p_sim, R_sim = self.eye_pose(q)
        return _as_command(p_sim, R_sim, self.rail_of(q))

    def _step_target(self, aim: list[float]) -> bool:
        """Move the target (q_last_target, its speeds `_tv`) one step toward the aim's joints
        (`_follow`); True if it is on the aim."""
        q_new, v_new, reached = self._follow(aim)
        for q, clear in self._planned:
            self._keep_anchor(q, clear)
        self._planned.clear()
        self.q_last_target = np.array(q_new)
        self._tv = v_new
        self._aim_prev = aim
        return reached

    def _follow(self, aim: list[float]) -> tuple[list[float], list[float], bool]:
        """The target's next step toward the aim's joints: the largest share λ of the way from
        braking (every joint's speed scaled down together, the fastest by its acceleration
        limit) to reaching the aim this frame (the step scaled down together within the speed
        limits), such that every joint's speed changes within its acceleration limit and closes
        on the aim (as it moves) no faster than it could stop on it, and the step and where
        braking from it would stop are within the joint limits, admissible and
        `envelope_clearance_m` clear. Braking keeps where it stops: a target whose braking
        stop was inside stays inside by braking. The joints, their speeds and whether the aim
        was reached."""
        dt = self.dt_s
        T, v = self.q_last_target.tolist(), self._tv
        lims = self._plan_limits
        v_aim = [
            max(-vm, min(vm, (a - b) / dt))
            for a, b, (_, _, vm, _, _) in zip(aim, self._aim_prev, lims)
        ]
        v_reach = [(a - t) / dt for a, t in zip(aim, T)]
        scale = min(
            [1.0] + [vm / abs(x) for x, (_, _, vm, _, _) in zip(v_reach, lims) if abs(x) > vm]
        )
        v_reach = [x * scale for x in v_reach]
        v_brake = _braked(v, lims)

        def step(lam: float) -> tuple[list[float], list[float]] | None:
            vn = [b + lam * (r - b) for b, r in zip(v_brake, v_reach)]
            for x, x0, (_, _, _, adt, _) in zip(vn, v, lims):
                if abs(x - x0) > adt * (1.0 + 1e-9):
                    return None
            # closing on the aim no faster than braking could stop on it (the joint limiter's
            # own rule, so the joints follow the target exactly)
            for t, a, x, xa, (_, _, _, adt, adt2) in zip(T, aim, vn, v_aim, lims):
                d = a - t
                if (x - xa) * math.copysign(1.0, d) > _stop_speed(abs(d), adt, adt2) + 1e-9:
                    return None
            qn = [t + x * dt for t, x in zip(T, vn)]
            stop = _stop_point(qn, vn, lims, dt)
            for qi, si, (lo, hi, _, _, _) in zip(qn, stop, lims):
                if not (lo <= qi <= hi and lo <= si <= hi):
                    return None
            if not (self._admissible(np.array(qn)) and self._admissible(np.array(stop))):
                return None
            if self.envelope_m > 0.0:
                for pose in (qn, stop):
                    clear = self._clear_by_bound(pose, self.envelope_m)
                    if not (clear or self._queried_clear(pose)):
                        return None
            return qn, vn

        got = step(1.0)
        if got is not None:
            return got[0], got[1], scale == 1.0
        lo, hi, best = 0.0, 1.0, None
        for _ in range(PROJECTION_STEPS):
            mid = 0.5 * (lo + hi)
            got = step(mid)
            if got is None:
                hi = mid
            else:
                lo, best = mid, got
        if best is None:
            best = step(0.0)
        if best is None:  # not even braking passes (the aim or a limit is too close): brake
            self.braking_frames += 1
            best = ([t + x * dt for t, x in zip(T, v_brake)], v_brake)
        return best[0], best[1], False

    def _reachable_raw(
        self, cmd: MotionCommand, q_prev: np.ndarray
    ) -> tuple[np.ndarray, MotionCommand, bool]:
        """Unclipped and unchecked but for the joint limits and continuity: the command's
        joints, or the farthest on the way to them from the last command reached, each joint
        within its speed limit of the last target (the joint limiter does the rest)."""
        q = self._inside(cmd, q_prev)
        if q is not None or self._last_ok is None:
            if q is None:  # nothing reached yet to project from: hold the last target
                return self.q_last_target.copy(), cmd, True
            self._last_ok = cmd
            return q, cmd, False
        self.projected_frames += 1
        best_cmd, best = self._farthest(self._last_ok, cmd, q_prev, self._inside)
        self._last_ok = best_cmd
        # nothing on the way is reachable (the joints lag far behind the last target): hold
        # that target (not the joints' position, which the limiter would take for a moving one)
        return (self.q_last_target.copy() if best is None else best), best_cmd, True

    def _inside(self, cmd: MotionCommand, q_prev: np.ndarray) -> np.ndarray | None:
        """The command's joints if no joint is further than a frame at its speed limit from
        the last target, else None."""
        q = self._ik_near(cmd, q_prev)
        if q is None:
            return None
        step = self._target_step
        if any(abs(a - b) > m for a, b, m in zip(q.tolist(), self.q_last_target.tolist(), step)):
            return None
        return q

    def _clearance_bound(self, q: list[float]) -> float:
        """The least clearance q can have: over the obstacles, the least of each one's bound;
        an obstacle's, over the anchors (the last CLEARANCE_ANCHORS poses PyBullet measured in
        flight, a plan's once it is made), the best of an anchor's clearance to it less the
        most any cockpit point can have moved relative to it between the anchor's joints and q
        (the joints between it and the cockpit; the others move both together). -inf where no
        bound is known."""
        if self.obstacle_levers is None:
            return -math.inf
        least = math.inf
        anchors = self._anchor_q.tolist()
        for levers, clears in zip(self.obstacle_levers.tolist(), self._anchor_clear.T.tolist()):
            best = -math.inf
            for a, clear in zip(anchors, clears):
                move = 0.0  # added in order, as the compiled planner does (sum() compensates)
                for r, x, y in zip(levers, q, a):
                    move += r * abs(x - y)
                best = max(best, clear - move)
            least = min(least, best)
        return least

    def _keep_anchor(self, q, clearance_m) -> None:
        """A pose PyBullet measured, with its clearance to each obstacle (or one clearance, a
        bound of each): an anchor of the bound, in place of the oldest."""
        i = self._anchor_next % CLEARANCE_ANCHORS
        self._anchor_q[i] = q
        self._anchor_clear[i] = np.asarray(clearance_m, float) - DISTANCE_ROUNDING_M
        self._anchor_next += 1

    def _forget_anchors(self) -> None:
        """No anchor: a run's query counts do not depend on the run before it."""
        obstacles = 1 if self.obstacle_levers is None else len(self.obstacle_levers)
        self._anchor_clear = np.full((CLEARANCE_ANCHORS, obstacles), -math.inf)
        self._anchor_next = 0
        # the plan's queries, to keep: joints and clearances (`Contact.each_m`)
        self._planned: list[tuple[np.ndarray, tuple[float, ...]]] = []

    def _clear_by_bound(self, q: list[float], margin: float) -> bool:
        """True if the cockpit at q is certainly at least `margin` from every obstacle its
        clearance is measured against. Link-against-link contacts are not in that clearance:
        `touching` decides them every frame (`_contact`), and A3's range keeps the arm off
        itself."""
        return self._clearance_bound(q) >= margin

    def _contact(self, q: np.ndarray) -> Contact:
        """Collision and clearance of the joints just set. Whether two bodies touch is decided
        every frame (`bullet.touching`, exact: each pair measured where its own bound cannot
        show it clear); the clearance is queried only where the bound from the poses last measured
        (`_clearance_bound`) could come within CLEARANCE_SLACK_M of the protection margin or
        of the run's least clearance so far, so the protection, the margin count and the
        least clearance are what a query every frame would give. Between queries
        clearance_m is that bound, a lower bound of the clearance."""
        if not self.clearance_every_frame:
            floor = max(self.protection_m, self.min_clearance[0]) + CLEARANCE_SLACK_M
            bound = self._clearance_bound(q.tolist())
            # PyBullet's clearance of a box reads up to 1.46 mm long: near 0 it is measured
            if bound >= max(floor, CONTACT_SLACK_M) and not self.bullet.touching():
                return Contact(False, bound, "")
        self.clearance_queries += 1
        c = self.bullet.contact()
        self._measured(q, c)
        return c

    def _measured(self, q: np.ndarray, c: Contact) -> None:
        """The joints' clearance is known: an anchor of the bound."""
        self._keep_anchor(q, c.each_m)

    def _queried_clear(self, q) -> bool:
        """PyBullet's answer for a planned pose: `envelope_clearance_m` clear of everything (a
        query counted in `target_queries`)."""
        self.target_queries += 1
        self.bullet.set_joints(np.array(q))
        c = self.bullet.contact()
        # an anchor once the step is planned, so that every candidate of one plan (and each
        # replay of the compiled planner) is bounded from the same anchors
        self._planned.append((np.array(q, dtype=float), c.each_m))
        return not (c.colliding or c.clearance_m < self.envelope_m)

    def _must_stop(self, q: np.ndarray, clearance_m: float) -> bool:
        """Protection: True once braking from now (each joint decelerating at its limit from
        the limiter's speed; the servo settles on the limiter's stop without overshoot) would
        end closer than the protection margin to an obstacle."""
        if clearance_m < self.protection_m:
            return True
        lim, dt = self.limiter, self.dt_s
        amax = self.amax.tolist()
        stop = [
            x + v * abs(v) / (2.0 * a) + abs(v) * dt * (1 if v >= 0 else -1)
            for x, v, a in zip(lim.q.tolist(), lim.v.tolist(), amax)
        ]
        if self._clear_by_bound(stop, self.protection_m):
            return False
        self.target_queries += 1
        self.bullet.set_joints(np.array(stop))
        c = self.bullet.contact()
        self._keep_anchor(stop, c.each_m)
        self.bullet.set_joints(q)
        return c.colliding or c.clearance_m < self.protection_m

    # ---- run ------------------------------------------------------------------------------------
    def _first_target(self, cmd0: MotionCommand) -> tuple[np.ndarray, bool]:
        """The joints of the first command's pose inside the envelope, followed from neutral
        the way a run moves (the command ramped from neutral over FIRST_TARGET_RAMP steps,
        each within a frame's step, projected where the envelope ends, then held until the
        target settles), so that a run starts at rest on its first command instead of catching
        up with it (a false motion cue in its first frames); and whether it settled. The
        counters are left as they were; the caller resets the platform at the target."""
        counters = (
            self.projected_frames,
            self.target_queries,
            self.braking_frames,
            self.joint_space_frames,
        )
        self.reset(self.q_neutral)
        q = self.q_neutral.copy()
        finite = _finite(cmd0)
        settled = not finite  # a NaN first command: neutral, where a NaN leaves the joints
        if finite:
            zero = MotionCommand(np.zeros(3), np.zeros(3), 0.0)
            for k in range(1, FIRST_TARGET_STEPS + 1):
                s = min(1.0, k / FIRST_TARGET_RAMP)
                q_new = self.reachable(_blend(zero, cmd0, s) if s < 1.0 else cmd0, q)[0]
                self.q_last_target = q_new
                moved = float(np.abs(q_new - q).max())
                q = q_new
                if s >= 1.0 and moved < 1e-9:
                    settled = True
                    break
        (
            self.projected_frames,
            self.target_queries,
            self.braking_frames,
            self.joint_space_frames,
        ) = counters
        return q, settled

    def park_to(self, cmd0: MotionCommand) -> dict:
        """Move from park to the first command's pose on a quintic in joint space, slow enough
        for every limit; returns its duration, peak speed ratio and collisions on the way."""
        q1, settled = self._first_target(cmd0)
        q0 = self.q_park
        traj = self.quintic(q0, q1)
        v = np.diff(traj, axis=0) / self.dt_s
        a = np.diff(v, axis=0) / self.dt_s
        n = len(traj) - 1
        hits, checked, least, nearest = self._check_path(traj)
        self.reset(q1)
        return {
            "duration_s": n * self.dt_s,
            "peak_speed_ratio": float(np.max(np.abs(v) / self.vmax)),
            "peak_accel_ratio": float(np.max(np.abs(a) / self.amax)) if len(a) else 0.0,
            "collisions": hits,
            "poses_checked": checked,
            "min_clearance_m": float(least),
            "min_clearance_to": nearest,
            "first_command_settled": settled,  # the start pose found on the envelope's path
            "trajectory": traj,
        }

    def quintic(self, q0: np.ndarray, q1: np.ndarray) -> np.ndarray:
        """Joint trajectory from rest at q0 to rest at q1, slow enough for every limit (and at
        least the configured park time): 10s³ − 15s⁴ + 6s⁵ peaks at 1.875 Δ/T in speed and
        5.77 Δ/T² in acceleration."""
        d = np.abs(q1 - q0)
        T = max(
            self.spec.safety.park_to_neutral_s,
            float(np.max(1.875 * d / self.vmax)) * 1.05,
            float(np.max(np.sqrt(5.7735 * d / self.amax))) * 1.05,
        )
        n = max(2, int(math.ceil(T / self.dt_s)))
        s = np.linspace(0.0, 1.0, n + 1)
        blend = 10 * s**3 - 15 * s**4 + 6 * s**5
        return q0[None, :] + blend[:, None] * (q1 - q0)[None, :]

    def start_at(self, cmd: MotionCommand) -> None:
        """At rest at the command's pose (the nearest reachable one from neutral), no parking
        trajectory: for tests of the cueing system that start in steady state."""
        self.reset(self._first_target(cmd)[0])

    def park_from(self, q: np.ndarray) -> np.ndarray:
        """From rest at q to the park pose; the limiter ends there at rest."""
        traj = self.quintic(np.asarray(q, float), self.q_park)
        self.limiter.reset(self.q_park)
        if self.servo is not None:
            self.servo.reset(self.q_park)
        return traj

    def reset(self, q: np.ndarray) -> None:
        self._hist[0], self._hist[1], self._hist_known = q, 0.0, 2
        self.limiter.reset(q)
        if self.servo is not None:
            self.servo.reset(q)
        p_sim, R_sim = self.eye_pose(q)
        self.felt.reset(p_sim, R_sim)
        self._last_ok = _as_command(p_sim, R_sim, self.rail_of(q))  # the pose it rests in
        # at rest there for as long as the servo's lag looks back
        rest = (*p_sim.tolist(), *self._last_ok.euler_rad.tolist())
        self._lims[:] = rest
        self.q_last_target = q.copy()
        self._tv = [0.0] * len(q)
        self._aim_prev = np.asarray(q, float).tolist()
        self._clear_held()
        self.halted = False
        self.bullet.set_joints(q)
        self._forget_anchors()
        self._measured(q, self.bullet.contact())
        self._lim = None

    def step(self, cmd: MotionCommand) -> PlatformFrame:
        lim = self.limiter
        q_prev, v_prev = lim.q.copy(), lim.v.copy()
        saturated = False
        finite = _finite(cmd)
        if self.halted:
            q = lim.brake()
            # the planned target is where the joints are, for when the halt is lifted
            # (come_home): the limiter's own estimate of the target's speed starts there too
            lim.last_target = lim.q.copy()
            self.q_last_target, self._tv = lim.q.copy(), lim.v.tolist()
            self._aim_prev = lim.q.tolist()
            self._clear_held()
        else:
            if finite:
                # the IK's reference is where the joints are, so a target never runs ahead of
                # them: between the two, the joints move along a short segment
                target, self._lim, saturated = self.reachable(cmd, lim.q)
                self.q_last_target = target
            else:  # a NaN command never reaches the joints: the target goes on to the last aim
                self.nan_commands += 1
                if self.limit_workspace:
                    self._step_target(self._aim_prev)
                    self._lim = self._pose_command(self.q_last_target)
                target = self.q_last_target
            q = lim.step(target)
        servo_state = None if self.servo is None else self.servo.x.copy()
        q = self._servo(q)
        self.saturations += int(saturated)
        self.bullet.set_joints(q)
        contact = self._contact(q)
        if contact.colliding and not self._was_colliding:
            self.collision_events += 1
        self._was_colliding = contact.colliding
        self.margin_frames += int(contact.clearance_m < self.protection_m)
        if contact.colliding:
            self.collisions += 1
            if self.on_collision == "halt" and not self.halted:
                # the same frame: undo this frame's move and brake from where it was
                self.halted = True
                lim.q, lim.v = q_prev, v_prev
                if servo_state is not None:
                    self.servo.x = servo_state
                q = self._servo(lim.brake())
                self.bullet.set_joints(q)
        elif self.on_collision == "halt" and not self.halted and self.protection_m > 0.0:
            if self._must_stop(q, contact.clearance_m):
                self.halted = True
                self.protection_halts += 1
        self.lost_frames += int(contact.colliding or self.halted)
        if contact.clearance_m < self.min_clearance[0]:
            self.min_clearance = (contact.clearance_m, q.copy(), contact.colliding, contact.nearest)
        p_sim, R_sim = self.eye_pose(q)
        f, w = self.felt.step(p_sim, R_sim)
        if self._lim is None:
            self._lim = _as_command(p_sim, R_sim, self.rail_of(q))
        self._check_frame(q, p_sim, R_sim, self._lim)
        return PlatformFrame(
            f,
            w,
            q.copy(),
            contact.colliding,
            contact.clearance_m,
            saturated,
            self.halted,
            self._lim,
            tuple(self._pose.tolist()),
        )

    def _check_frame(
        self, q: np.ndarray, p_sim: np.ndarray, R_sim: np.ndarray, lim: MotionCommand
    ) -> None:
        """Every frame (`frame_kernel.frame_checks`), each counted, never silent: the joints
        as they are within position, speed and acceleration limits (a small tolerance for
        rounding); the pose against the limited command, this frame's and the servo's lag ago;
        the pose's Euler angles into `_pose`."""
        self._lims_head = (self._lims_head + 1) % len(self._lims)
        flags = frame_checks(
            np.ascontiguousarray(q, float),
            self._tolerated,
            self.dt_s,
            self._hist,
            self._hist_known,
            np.ascontiguousarray(p_sim, float),
            np.ascontiguousarray(R_sim, float),
            np.ascontiguousarray(lim.pos_I_m, float),
            np.ascontiguousarray(lim.euler_rad, float),
            self._lims,
            self._lims_head,
            self._lag_k,
            self._lag_f,
            self._pose,
        )
        self._hist_known = min(self._hist_known + 1, 2)
        self.limit_violations += int(bool(flags & LIMIT_BROKEN))
        self.tracking_frames += int(bool(flags & OFF_LAGGED))
        self.untimed_tracking_frames += int(bool(flags & OFF_NOW))

    def _servo(self, q_cmd: np.ndarray) -> np.ndarray:
        """The joints' response to their commands (critically damped: within every limit)."""
        if self.servo is None:
            return q_cmd
        return np.minimum(np.maximum(self.servo.step(q_cmd), self.lower), self.upper)

    def margins(self, check_collisions: bool = True) -> dict[str, float]:
        """From neutral, with the rail at 0, how far the eye can move (m) or the cockpit tilt (deg)
        in each direction inside the envelope, followed continuously from neutral (steps of
        1 cm or 0.5°, each pose's joints from the last's, the first step out ends the axis):
        within joint limits, on the neutral's branch, the wrist off its singularity, every
        obstacle cleared by `envelope_clearance_m`."""
        out = {}
        probes = {
            "x": (0, 0.01, 3.0),
            "y": (1, 0.01, 3.0),
            "z": (2, 0.01, 3.0),
            "roll": (3, 0.5, 180.0),
            "pitch": (4, 0.5, 180.0),
            "yaw": (5, 0.5, 180.0),
        }
        for name, (i, step, top) in probes.items():
            unit = 1.0 if i < 3 else math.radians(1)
            for sign, label in ((1, "+"), (-1, "-")):
                q_prev, reached = self.q_neutral, 0.0
                for k in range(1, int(round(top / step)) + 1):
                    v = np.zeros(6)
                    v[i] = sign * k * step * unit
                    q = self._ik_near(MotionCommand(v[:3], v[3:], 0.0), q_prev)
                    if q is not None and check_collisions:
                        self.bullet.set_joints(q)
                        c = self.bullet.contact()
                        q = None if c.colliding or c.clearance_m < self.envelope_m else q
                    if q is None:
                        break
                    q_prev, reached = q, k * step
                out[f"{label}{name}"] = round(reached, 3)
        self.bullet.set_joints(self.q_neutral)
        out["clearance_m"] = round(self.bullet.contact().clearance_m, 3)
        return out


_MARGINS: dict[str, dict[str, float]] = {}


def geometry_key(spec) -> str:
    """What a platform's geometry depends on: its spec and, for a kind built from a URDF, the
    URDF's bytes (the YAML only names the file, which a user's copy may change)."""
    urdf = getattr(spec, "urdf", None)
    digest = hashlib.sha256((spec.folder / urdf).read_bytes()).hexdigest() if urdf else ""
    return config_hash(spec, digest)


def margins_cached(spec, platform: PlatformBlock) -> dict[str, float]:
    """Margins of a platform, computed once per process (they depend on its geometry only)."""
    key = geometry_key(spec)
    if key not in _MARGINS:
        _MARGINS[key] = platform.margins()
    return _MARGINS[key]


@dataclass(frozen=True)
class Box:
    """Half-widths of a box of commands around neutral: rail, x, y, z (m); roll, pitch, yaw
    (deg)."""

    rail_m: float
    xyz_m: tuple[float, float, float]
    rpy_deg: tuple[float, float, float]


CORNER_STEPS = 100  # a box's pose is followed from neutral in this many equal steps


def _box_poses(platform: PlatformBlock, box: Box, share: float, points: int):
    """The box's grid of `points` values per axis (its corners at 2), its platform axes scaled
    by share, the rail over its own range (held at 0 without one): per pose, its joints
    followed from neutral along the straight way in CORNER_STEPS steps, each step's joints from
    the last's as the envelope finds them (`_ik_near`, `_admissible`), or None where a step
    finds none."""
    rpy = np.radians(box.rpy_deg) * share
    xyz = np.array(box.xyz_m) * share
    values = np.linspace(-1.0, 1.0, points)
    rails = values * box.rail_m if platform.rail_travel_m > 0 else [0.0]
    for rail, *s in itertools.product(rails, *[values] * 6):
        pos = np.array([rail + s[0] * xyz[0], s[1] * xyz[1], s[2] * xyz[2]])
        euler = np.array(s[3:]) * rpy
        q = platform.q_neutral
        for k in range(1, CORNER_STEPS + 1):
            f = k / CORNER_STEPS
            q = platform._ik_near(MotionCommand(f * pos, f * euler, f * rail), q)
            if q is None or not platform._admissible(q):
                q = None
                break
        yield q


def box_fits(platform: PlatformBlock, box: Box, share: float = 1.0) -> bool:
    """Every corner of the box (its platform axes scaled by share, the rail at its own ends) is
    reached and clears every obstacle by the envelope's clearance. Each corner is followed
    from neutral along the straight way in CORNER_STEPS steps, each step's joints from the
    last's as the envelope finds them (`_ik_near`, `_admissible`: on the arm its
    configuration, the wrist margin, A3's range, at most 3° a joint)."""
    try:
        for q in _box_poses(platform, box, share, 2):
            if q is None:
                return False
            platform.bullet.set_joints(q)
            if platform.bullet.contact().clearance_m < platform.envelope_m:
                return False
        return True
    finally:
        platform.bullet.set_joints(platform.q_neutral)


def box_least_clearance_m(platform: PlatformBlock, box: Box, points: int = 3) -> float | None:
    """The least clearance (m, at most 0 where anything touches) over the box's grid of
    `points` values per axis (`points`⁷ poses with the rail, the corners among them), each
    reached as `box_fits` reaches a corner; None if one is not reached. A sample, not a bound:
    between its poses the envelope checks every target at run time."""
    least = math.inf
    try:
        for q in _box_poses(platform, box, 1.0, points):
            if q is None:
                return None
            platform.bullet.set_joints(q)
            c = platform.bullet.contact()
            least = min(least, min(c.clearance_m, 0.0) if c.colliding else c.clearance_m)
        return least
    finally:
        platform.bullet.set_joints(platform.q_neutral)


_FITS: dict[tuple, bool] = {}


def box_fits_cached(platform: PlatformBlock, box: Box) -> bool:
    """`box_fits` of a platform and box, computed once per process."""
    key = (geometry_key(platform.spec), box)
    if key not in _FITS:
        _FITS[key] = box_fits(platform, box)
    return _FITS[key]
