"""The motion platform block: MCA command → limited joint motion → felt motion, collisions.

Per frame: the commanded eye pose (simulator frame) becomes a URDF pose; the closed-form IK
finds the joints nearest the last frame's, the rail taking the MCA's rail share; an unreachable
pose is pulled back toward neutral (bisection on the command's scale) to the nearest reachable
one and counted as workspace saturation; the joint limiter keeps every joint inside its
position, speed and acceleration limits; PyBullet checks the resulting pose for collisions and
the cockpit's clearance; on a collision the platform halts (brakes to rest at its acceleration
limits and stays) or records and continues, by config; the felt motion comes from the actual
joints through forward kinematics.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from cosim.config import config_hash
from cosim.lti import AxisFilters, lp2
from cosim.platforms import JointAxis
from cosim.platforms.bullet import BulletPlatform
from cosim.platforms.config import PlatformSpec
from cosim.platforms.felt import FeltMotion
from cosim.platforms.kinematics import Chain, Pose, sim_command_to_urdf, urdf_to_sim_pose
from cosim.platforms.limiter import JointLimiter
from cosim.signals import MotionCommand


def _rail_of(frame: PlatformFrame) -> float:
    return frame.q[0]


JOINT_NAMES = ("rail", "a1", "a2", "a3", "a4", "a5", "a6")
WORKSPACE_FILL = 0.9  # the workspace limiter uses this share of each axis's margin
SOFT_KNEE = 0.8  # ... linear up to this share of it, then easing in


def _soft_clip(x: float, hi: float, lo: float) -> float:
    """x unchanged within ±SOFT_KNEE of the bound, then approaching the bound exponentially
    with a continuous slope (hi for positive x, lo (a magnitude) for negative)."""
    bound = (hi if x >= 0 else lo) * WORKSPACE_FILL
    a = abs(x)
    knee = SOFT_KNEE * bound
    if a <= knee or bound <= 0:
        return x if bound > 0 else 0.0
    soft = bound - (bound - knee) * math.exp(-(a - knee) / (bound - knee))
    return math.copysign(soft, x)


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


class Platform:
    """Block: parameters (spec), state (limiter, felt motion, halt), step(cmd)."""

    def __init__(
        self,
        spec: PlatformSpec,
        dt_s: float,
        gui: bool = False,
        on_collision: str | None = None,
        limit_workspace: bool = True,
    ) -> None:
        self.spec = spec
        self.dt_s = dt_s
        self.chain = Chain(spec)
        ch = self.chain
        self.limiter = JointLimiter(ch.lower, ch.upper, ch.vmax, ch.amax, dt_s)
        pipe = spec.pipeline
        self.servo = None
        if pipe.servo_bandwidth_hz > 0:
            wn = 2 * math.pi * pipe.servo_bandwidth_hz
            self.servo = AxisFilters([lp2(pipe.servo_damping, wn)] * 7, dt_s)
        self.felt = FeltMotion(dt_s)
        self.bullet = BulletPlatform(spec, gui=gui)
        self.on_collision = on_collision or spec.safety.on_collision
        self.limit_workspace = limit_workspace  # False: commands go to the IK unclipped
        self.neutral_eye = np.array(spec.neutral.eye_m, float)
        self._neutral = list(spec.neutral.eye_m)
        park = spec.park
        self.q_park = np.array([park.rail_m, *np.radians(park.joints_deg)])
        self.q_neutral = self.solve(MotionCommand(np.zeros(3), np.zeros(3), 0.0), self.q_park)
        if self.q_neutral is None:
            raise ValueError(f"{spec.name}: the neutral pose {spec.neutral.eye_m} is not reachable")
        self.box = _margins_cached(spec, self)
        self.halted = False
        self.saturations = 0
        self.collisions = 0  # frames in collision
        self.collision_events = 0  # collisions that began (rising edges)
        self.limit_violations = 0  # frames where a joint broke a limit (must stay 0)
        self.attitude_kept = 0  # saturated frames that kept the attitude, translation held
        self._last_reach: tuple[np.ndarray, float] | None = None
        self._q_hist = None
        self._was_colliding = False
        self.nan_commands = 0
        self.min_clearance = (math.inf, None, False, "")  # (clearance, q, colliding, nearest)
        self.q_last_target = self.q_neutral.copy()
        ch, lim = self.chain, self.limiter
        self._tolerated = (  # the invariants' bounds, rounding tolerance included
            [x - 1e-9 for x in ch._lower],
            [x + 1e-9 for x in ch._upper],
            [x * (1 + 1e-6) + 1e-9 for x in lim.vmax.tolist()],
            [x * (1 + 1e-6) + 1e-6 for x in lim.amax.tolist()],
        )

    def close(self) -> None:
        self.bullet.close()

    # ---- the MotionPlatform protocol's reporting side ---------------------------------------
    @property
    def joint_axes(self) -> tuple[JointAxis, ...]:
        return joint_axes(self.spec)

    @property
    def extra_columns(self) -> tuple[tuple[str, Callable[[PlatformFrame], float]], ...]:
        return (("rail_m", _rail_of),)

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
            "translation_held_frames": self.attitude_kept,
            "halted": self.halted,
            "on_collision": self.on_collision,
        }

    def snapshot_least_clearance(self, path) -> bool:
        """A picture of the pose of least clearance (seed 2's Figure 12); False if none."""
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
        """Replace one part of step() by `wrap(part)` (the bench's timers)."""
        owner, attr = self._part_owners()[name]
        setattr(owner, attr, wrap(getattr(owner, attr)))

    def _part_owners(self) -> dict[str, tuple[object, str]]:
        return {
            "workspace limiter + IK": (self, "reachable"),
            "joint limiter": (self.limiter, "step"),
            "kinematic update (PyBullet)": (self.bullet, "set_joints"),
            "collision query (PyBullet)": (self.bullet, "contact"),
            "felt motion": (self.felt, "step"),
        }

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

    def come_home(self, q_now: np.ndarray | None = None, max_s: float = 20.0) -> dict:
        """From wherever the run left it (its last joints, q_now): to rest at neutral, then
        along a quintic to park, within the joint limits; what it took (parked, duration, peak
        speed and acceleration as ratios of the limits)."""
        lim, ch = self.limiter, self.chain
        zero = MotionCommand(np.zeros(3), np.zeros(3), 0.0)
        qs = [lim.q.copy() if q_now is None else np.asarray(q_now, float).copy()]
        self.halted = False
        for _ in range(int(max_s / self.dt_s)):
            fr = self.step(zero)
            qs.append(fr.q)
            if np.abs(lim.v).max() < 1e-6 and np.abs(fr.q - self.q_neutral).max() < 1e-6:
                break
        qs += list(self.park_from(lim.q.copy()))
        qs = np.array(qs)
        v = np.diff(qs, axis=0) / self.dt_s
        a = np.diff(v, axis=0) / self.dt_s
        self.bullet.set_joints(qs[-1])
        return {
            "parked": bool(np.abs(qs[-1] - self.q_park).max() < 1e-9),
            "duration_s": len(qs) * self.dt_s,
            "peak_speed_ratio": float(np.max(np.abs(v) / ch.vmax)) if len(v) else 0.0,
            "peak_accel_ratio": float(np.max(np.abs(a) / ch.amax)) if len(a) else 0.0,
        }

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
        return self.chain.ik(pose, rail, q_prev)

    def limit_command(self, cmd: MotionCommand) -> tuple[MotionCommand, bool]:
        """The workspace limiter: each axis of the command (displacement, attitude, rail)
        through a soft clip at the platform's margin from neutral on that axis (`margins`,
        scaled by WORKSPACE_FILL): linear up to SOFT_KNEE of it, then easing into it with a
        continuous slope, so a saturated command still moves smoothly and the cockpit keeps
        the attitude it can have. True when an axis was changed by more than 1 mm or 0.06°."""
        m = self.box
        travel = self.spec.rail.travel_m
        rail = _soft_clip(cmd.rail_m, travel, travel)
        # the margins are the arm's, the rail at rest: x is limited as the arm's share of it
        arm = [cmd.pos_I_m[0] - cmd.rail_m, cmd.pos_I_m[1], cmd.pos_I_m[2]]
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
            or abs(rail - cmd.rail_m) > 1e-3
        )
        return MotionCommand(np.array(pos), np.array(ang), rail), changed

    def reachable(self, cmd: MotionCommand, q_prev: np.ndarray) -> tuple[np.ndarray, bool]:
        """Joints for the (workspace-limited) command. When that combination of axes is out of
        reach, the attitude is kept and the translation held where it last was reachable (the
        attitude carries the sustained cues, and a held position adds no jitter); only if even
        that fails is the last reachable target held (the limiter brings the platform to rest
        there smoothly). The flag says whether the command was saturated."""
        limited, changed = self.limit_command(cmd) if self.limit_workspace else (cmd, False)
        pose, rail = self.target_pose(limited)
        q = self.chain.ik(pose, rail, q_prev, keep_branch=True)
        if q is not None:
            self._last_reach = (np.asarray(limited.pos_I_m, float).copy(), rail)
            return q, changed
        if self._last_reach is not None:
            pos, rail0 = self._last_reach
            held = MotionCommand(pos, limited.euler_rad, rail0)
            pose, rail = self.target_pose(held)
            q = self.chain.ik(pose, rail, q_prev, keep_branch=True)
            if q is not None:
                self.attitude_kept += 1
                return q, True
        return np.array(q_prev, float).copy(), True

    # ---- run ------------------------------------------------------------------------------------
    def park_to(self, cmd0: MotionCommand) -> dict:
        """Move from park to the first command's pose on a quintic in joint space, slow enough
        for every limit; returns its duration, peak speed ratio and collisions on the way."""
        q1, _ = self.reachable(cmd0, self.q_neutral)
        q0 = self.q_park
        traj = self.quintic(q0, q1)
        ch = self.chain
        v = np.diff(traj, axis=0) / self.dt_s
        a = np.diff(v, axis=0) / self.dt_s
        n = len(traj) - 1
        hits = 0
        least = math.inf
        for q in traj[:: max(1, n // 60)]:
            self.bullet.set_joints(q)
            c = self.bullet.contact()
            hits += int(c.colliding)
            least = min(least, c.clearance_m)
        self.reset(q1)
        return {
            "duration_s": n * self.dt_s,
            "peak_speed_ratio": float(np.max(np.abs(v) / ch.vmax)),
            "peak_accel_ratio": float(np.max(np.abs(a) / ch.amax)) if len(a) else 0.0,
            "collisions": hits,
            "min_clearance_m": float(least),
            "trajectory": traj,
        }

    def quintic(self, q0: np.ndarray, q1: np.ndarray) -> np.ndarray:
        """Joint trajectory from rest at q0 to rest at q1, slow enough for every limit (and at
        least the configured park time): 10s³ − 15s⁴ + 6s⁵ peaks at 1.875 Δ/T in speed and
        5.77 Δ/T² in acceleration."""
        d = np.abs(q1 - q0)
        ch = self.chain
        T = max(
            self.spec.safety.park_to_neutral_s,
            float(np.max(1.875 * d / ch.vmax)) * 1.05,
            float(np.max(np.sqrt(5.7735 * d / ch.amax))) * 1.05,
        )
        n = max(2, int(math.ceil(T / self.dt_s)))
        s = np.linspace(0.0, 1.0, n + 1)
        blend = 10 * s**3 - 15 * s**4 + 6 * s**5
        return q0[None, :] + blend[:, None] * (q1 - q0)[None, :]

    def start_at(self, cmd: MotionCommand) -> None:
        """At rest at the command's pose (the nearest reachable one from neutral), no parking
        trajectory: for tests of the cueing system that start in steady state."""
        self.reset(self.reachable(cmd, self.q_neutral)[0])

    def park_from(self, q: np.ndarray) -> np.ndarray:
        """From rest at q to the park pose; the limiter ends there at rest."""
        traj = self.quintic(np.asarray(q, float), self.q_park)
        self.limiter.reset(self.q_park)
        if self.servo is not None:
            self.servo.reset(self.q_park)
        return traj

    def reset(self, q: np.ndarray) -> None:
        self._last_reach = None
        self._q_hist = (np.asarray(q, float).tolist(), [0.0] * 7)
        self.limiter.reset(q)
        if self.servo is not None:
            self.servo.reset(q)
        eye = self.chain.eye(q)
        p_sim, R_sim = urdf_to_sim_pose(self.neutral_eye, eye)
        self.felt.reset(p_sim, R_sim)
        self.q_last_target = q.copy()
        self.halted = False

    def step(self, cmd: MotionCommand) -> PlatformFrame:
        lim = self.limiter
        q_prev, v_prev = lim.q.copy(), lim.v.copy()
        saturated = False
        finite = math.isfinite(cmd.rail_m) and all(
            map(math.isfinite, (*cmd.pos_I_m, *cmd.euler_rad))
        )
        if self.halted:
            q = lim.brake()
        else:
            if finite:
                target, saturated = self.reachable(cmd, self.q_last_target)
                self.q_last_target = target
            else:  # a NaN command never reaches the joints
                self.nan_commands += 1
                target = self.q_last_target
            q = lim.step(target)
        servo_state = None if self.servo is None else self.servo.x.copy()
        q = self._servo(q)
        self.saturations += int(saturated)
        self.bullet.set_joints(q)
        contact = self.bullet.contact()
        if contact.colliding and not self._was_colliding:
            self.collision_events += 1
        self._was_colliding = contact.colliding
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
        if contact.clearance_m < self.min_clearance[0]:
            self.min_clearance = (contact.clearance_m, q.copy(), contact.colliding, contact.nearest)
        self._check_invariants(q)
        eye = self.chain.eye(q)
        p_sim, R_sim = urdf_to_sim_pose(self.neutral_eye, eye)
        f, w = self.felt.step(p_sim, R_sim)
        return PlatformFrame(
            f, w, q.copy(), contact.colliding, contact.clearance_m, saturated, self.halted
        )

    def _check_invariants(self, q: np.ndarray) -> None:
        """Every frame: the joints as they are within position, speed and acceleration limits
        (a small tolerance for rounding). A violation is counted, never silent."""
        dt = self.dt_s
        ql = q.tolist()
        lo, hi, vmax, amax = self._tolerated
        prev = self._q_hist
        bad = False
        if prev is None:
            for i, x in enumerate(ql):
                if not (lo[i] <= x <= hi[i]):  # NaN fails this too
                    bad = True
            v = None
        else:
            q0, v0 = prev
            v = [(x - x0) / dt for x, x0 in zip(ql, q0)]
            for i, x in enumerate(ql):
                if not (lo[i] <= x <= hi[i]) or abs(v[i]) > vmax[i]:
                    bad = True
                elif v0 is not None and abs(v[i] - v0[i]) / dt > amax[i]:
                    bad = True
        self._q_hist = (ql, v)
        self.limit_violations += int(bad)

    def _servo(self, q_cmd: np.ndarray) -> np.ndarray:
        """The joints' response to their commands (critically damped: within every limit)."""
        if self.servo is None:
            return q_cmd
        return np.minimum(np.maximum(self.servo.step(q_cmd), self.chain.lower), self.chain.upper)

    def margins(self, check_collisions: bool = True) -> dict[str, float]:
        """From neutral, with the rail at 0, how far the eye can move (m) or the cockpit tilt (deg)
        in each direction, reachable within joint limits and without collision."""
        out = {}
        probes = {
            "x": (0, 1.0),
            "y": (1, 1.0),
            "z": (2, 1.0),
            "roll": (3, math.radians(1)),
            "pitch": (4, math.radians(1)),
            "yaw": (5, math.radians(1)),
        }
        for name, (i, unit) in probes.items():
            for sign, label in ((1, "+"), (-1, "-")):
                lo, hi = 0.0, 3.0 if i < 3 else 180.0
                for _ in range(20):
                    mid = 0.5 * (lo + hi)
                    v = np.zeros(6)
                    v[i] = sign * mid * unit
                    cmd = MotionCommand(v[:3], v[3:], 0.0)
                    q = self.solve(cmd, self.q_neutral)
                    ok = q is not None
                    if ok and check_collisions:
                        self.bullet.set_joints(q)
                        ok = not self.bullet.contact().colliding
                    lo, hi = (mid, hi) if ok else (lo, mid)
                out[f"{label}{name}"] = round(lo, 3)
        self.bullet.set_joints(self.q_neutral)
        out["clearance_m"] = round(self.bullet.contact().clearance_m, 3)
        return out


_MARGINS: dict[str, dict[str, float]] = {}


def _margins_cached(spec: PlatformSpec, platform: Platform) -> dict[str, float]:
    """Margins of a platform spec, computed once per process (they depend on the spec only)."""
    key = config_hash(spec)
    if key not in _MARGINS:
        _MARGINS[key] = platform.margins()
    return _MARGINS[key]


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


SPEC, PLATFORM = PlatformSpec, Platform  # this platform kind (cosim.platforms.KINDS)
