"""Platform kind `hexapod`: a six-actuator Stewart platform with the cockpit on its upper
platform, like the motion system of an airline full flight simulator.

The shared block (cosim.platforms.block) on the hexapod's kinematics (cosim.platforms.stewart):
its joints are the six leg lengths. A command's eye pose gives the upper platform's pose and
the legs in closed form; a pose is inside the envelope when every leg is `stroke_margin_m` from
both ends of its stroke, every leg joint within its angle, and PyBullet's clearance at least
`envelope_clearance_m`; the joint limiter keeps every leg within its stroke, speed and
acceleration; the felt motion comes from the legs through the forward kinematics (Newton's
method, warm-started from the last pose). Neutral is every leg at mid-stroke, upright.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from cosim.config import ConfigError
from cosim.platforms import JointAxis, stewart_kernel
from cosim.platforms.block import PlatformBlock, PlatformFrame, margins_cached
from cosim.platforms.bullet import Contact, HexapodBullet
from cosim.platforms.config import HexapodSpec
from cosim.platforms.kinematics import Pose, sim_command_to_urdf, urdf_to_sim_pose
from cosim.platforms.stewart import Stewart
from cosim.signals import MotionCommand

POSE_CACHE = 8  # the last poses solved, by their legs (a target is placed after it is solved)


def _no_rail(frame: PlatformFrame) -> float:
    return 0.0


class LegSpace:
    """The PyBullet model driven by leg lengths, as the block drives a platform by its joints:
    set_joints(legs) places it at the pose those legs give (the pose the IK solved them from,
    else the forward kinematics from the last pose)."""

    def __init__(self, platform: Hexapod, bullet: HexapodBullet, shown: bool = False) -> None:
        self.platform, self.model = platform, bullet
        self.cid = bullet.cid
        self._q: np.ndarray | None = None  # the legs last set
        self.shown = shown  # in a GUI window: placed every frame, queried or not

    def set_joints(self, q: np.ndarray) -> None:
        # placed when a query needs it: the block sets a pose back after a query of another
        # one, and that pose is often not queried again
        self._q = np.asarray(q, float).copy()

    def _place(self) -> bool:
        """Place the model at the legs last set; False if they give no pose."""
        if tuple(self._q.tolist()) == self.model.placed_legs:
            return True
        try:
            p, R = self.platform.pose_of(self._q)
        except ValueError:
            return False
        self.model.place(p, R, self._q)
        return True

    def touching(self) -> bool:
        """Always False: the hexapod's bodies touch where a pair's closest points are below
        0, which `contact` measures. (In a window the model is placed here, so the window
        shows every frame's pose.)"""
        if self.shown:
            self._place()
        return False

    def contact(self) -> Contact:
        if not self._place():  # legs no pose can have: treated as a collision
            return Contact(True, -1.0, "no pose", (-1.0,))
        return self.model.contact()

    def snapshot(self, q: np.ndarray, path, colliding: bool) -> None:
        self.set_joints(q)
        self._place()
        self.model.snapshot(path, colliding)

    def close(self) -> None:
        self.model.close()


class Hexapod(PlatformBlock):
    """The hexapod: the shared block on leg lengths."""

    def __init__(
        self,
        spec: HexapodSpec,
        dt_s: float,
        gui: bool = False,
        on_collision: str | None = None,
        limit_workspace: bool = True,
    ) -> None:
        try:
            self.geo = Stewart(spec)
        except ValueError as e:
            raise ConfigError(f"{spec.folder / 'platform.yaml'}: {e}") from None
        g, a = self.geo, spec.actuator
        ones = np.ones(6)
        limits = (g.l_min * ones, g.l_max * ones, a.speed_mps * ones, a.accel_mps2 * ones)
        self._init_block(spec, dt_s, limits, on_collision, limit_workspace)
        self._poses: dict[tuple[float, ...], tuple[np.ndarray, np.ndarray]] = {}
        self._fk = (g.neutral_p.copy(), g.neutral_R.copy())  # the last pose found
        self._anchor = None  # the last clearance query: legs, pose (p, R), clearance
        self.eye_in_platform = np.array(spec.cockpit.eye_m, float)
        self.neutral_eye = g.neutral_p + self.eye_in_platform
        self._neutral = self.neutral_eye.tolist()
        self.leg_lo = g.l_min + a.stroke_margin_m
        self.leg_hi = g.l_max - a.stroke_margin_m
        self.joint_max = (math.radians(a.base_joint_max_deg), math.radians(a.upper_joint_max_deg))
        # the farthest point of the upper platform and cab from its origin (a bound on how far
        # any of them moves: |Δp| + r·|Δθ|)
        ck = spec.cockpit
        corners = [
            np.array(ck.centre_m) + 0.5 * np.array(ck.size_m) * np.array([sx, sy, sz])
            for sx in (-1, 1)
            for sy in (-1, 1)
            for sz in (-1, 1)
        ]
        self.reach_m = max(float(np.linalg.norm(x)) for x in [*corners, *g.upper])
        # a leg's point at distance s from the joint it turns about (the base joint for the
        # cylinder, the upper joint for the rod, which also moves by D) and r from its axis
        # moves by at most (s + r)·|Δn|, with |Δn| ≤ 2·D / (0.9·l_min) (the legs never shorter
        # than 0.9·l_min, even at a braking stop): per unit of D, at most
        geo_b = HexapodBullet.shape_lengths(spec)
        turn = 2.0 / (0.9 * g.l_min)
        k_rod = 1.0 + turn * (a.joint_allowance_m + geo_b[1] + a.rod_radius_m)
        k_cyl = turn * (a.joint_allowance_m + geo_b[0] + a.cylinder_radius_m)
        # a distance between two bodies changes by at most the sum of their moves
        self.bound_factor = 2.0 * max(1.0, k_rod, k_cyl)
        self.q_park = spec.park.leg_length_m * ones
        self.q_neutral = g.l_neutral.copy()
        self.bullet = LegSpace(self, HexapodBullet(spec, g, gui=gui), shown=gui)
        self._check_model()
        self.box = margins_cached(spec, self)
        self._init_neutral(self.q_neutral)

    # ---- kinematics -------------------------------------------------------------------------
    def pose_of(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The upper platform's pose (world) the legs q give."""
        key = tuple(np.asarray(q, float).tolist())
        hit = self._poses.get(key)
        if hit is not None:
            return hit
        p, R, _ = self.geo.pose(q, *self._fk)
        self._remember(key, p, R)
        return p, R

    def _remember(self, key: tuple[float, ...], p: np.ndarray, R: np.ndarray) -> None:
        if len(self._poses) >= POSE_CACHE:
            self._poses.pop(next(iter(self._poses)))
        self._poses[key] = (p, R)
        self._fk = (p, R)

    def eye_pose(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        p, R = self.pose_of(q)
        return urdf_to_sim_pose(self.neutral_eye, Pose(p + R @ self.eye_in_platform, R))

    def _ik_near(self, cmd: MotionCommand, q_prev: np.ndarray) -> np.ndarray | None:
        """The legs of the command's pose if every leg is inside its stroke (less the margin)
        and every leg joint inside its angle; else None. (The hexapod's IK has one solution:
        q_prev plays no part.)"""
        eye = sim_command_to_urdf(self._neutral, cmd.pos_I_m, cmd.euler_rad)
        R = np.array(eye.R, float)
        p = np.array(eye.p, float) - R @ self.eye_in_platform
        legs = self.geo.legs(p, R)
        if not np.isfinite(legs).all():  # a NaN fails no comparison: refused outright
            return None
        if legs.min() < self.leg_lo or legs.max() > self.leg_hi:
            return None
        base, upper = self.geo.joint_angles(p, R)
        if base.max() > self.joint_max[0] or upper.max() > self.joint_max[1]:
            return None
        self._remember(tuple(legs.tolist()), p, R)
        return legs

    def _admissible(self, q: np.ndarray) -> bool:
        """Legs (a planned step or where braking from it would stop) inside the envelope: every
        leg 5 cm inside its stroke and every leg joint within its angle."""
        if q.min() < self.leg_lo or q.max() > self.leg_hi:
            return False
        try:
            p, R = self.pose_of(q)
        except ValueError:
            return False
        base, upper = self.geo.joint_angles(p, R)
        return base.max() <= self.joint_max[0] and upper.max() <= self.joint_max[1]

    def _clearance_bound(self, q) -> float:
        """The least clearance the legs q can have: the last query's clearance less the most
        a distance between two bodies can have changed between the two poses (-inf for legs
        no pose has). A point of the cab or upper platform moves at most D = |Δp| +
        reach·|Δθ|, the upper joints among them; a leg's point at most k·D (`bound_factor` =
        2k: both bodies of a pair can move)."""
        if self._anchor is None:  # not measured yet, or legs no pose has
            return -math.inf
        _, p_a, R_a, clear = self._anchor
        try:
            p_b, R_b = self.pose_of(np.asarray(q, float))
        except ValueError:
            return -math.inf
        move = stewart_kernel.pose_move(p_a, R_a, p_b, R_b, self.reach_m)
        return clear - self.bound_factor * move

    def _measured(self, q: np.ndarray, c: Contact) -> None:
        """Also keep the measured pose, as placed for the measurement: solved again later,
        once out of the pose cache, it would move the forward kinematics' starting point and
        with it the last bits of every pose after it."""
        super()._measured(q, c)
        legs = np.asarray(q, float).tolist()
        model = self.bullet.model
        placed = model.placed_legs == tuple(legs)  # not for legs no pose has
        self._anchor = (legs, *model.placed_pose, c.clearance_m) if placed else None

    def _check_model(self) -> None:
        """The park pose and neutral touch nothing: a geometry whose cockpit meets its legs
        at rest is refused before anything flies."""
        yaml_path = self.spec.folder / "platform.yaml"
        for name, q in (("park", self.q_park), ("neutral", self.geo.l_neutral)):
            self.bullet.set_joints(q)
            c = self.bullet.contact()
            if c.colliding:
                self.close()
                raise ConfigError(
                    f"{yaml_path}: at the {name} pose the platform touches ({c.nearest}); "
                    "allowed a geometry clear of everything at park and neutral"
                )
        self.bullet.set_joints(self.geo.l_neutral)

    # ---- the MotionPlatform protocol --------------------------------------------------------
    @property
    def joint_axes(self) -> tuple[JointAxis, ...]:
        return joint_axes(self.spec)

    @property
    def extra_columns(self) -> tuple[tuple[str, Callable[[PlatformFrame], float]], ...]:
        return (("rail_m", _no_rail),)

    def _part_owners(self) -> dict[str, tuple[tuple[object, str], ...]]:
        # the model is placed when it is queried: its placement and its query timed apart
        return {
            **super()._part_owners(),
            "kinematic update (PyBullet)": ((self.bullet.model, "place"),),
            "collision query (PyBullet)": ((self.bullet.model, "contact"),),
        }

    def open_gui(self) -> int:
        """Show the hexapod in a PyBullet GUI window; returns the GUI's client id."""
        import pybullet as pb

        q = self.limiter.q.copy()
        self.bullet.close()
        self.bullet = LegSpace(self, HexapodBullet(self.spec, self.geo, gui=True), shown=True)
        self.bullet.set_joints(q)
        self.bullet.contact()  # placed now, not at the next query
        pb.resetDebugVisualizerCamera(13.0, 40, -15, [0, 0, 2.5], physicsClientId=self.bullet.cid)
        return self.bullet.cid


def joint_axes(spec: HexapodSpec) -> tuple[JointAxis, ...]:
    """The six legs as log columns and as shown (m)."""
    a = spec.actuator
    lo, hi = a.min_length_m, a.min_length_m + a.stroke_m
    return tuple(JointAxis(f"q_leg{i}_m", f"leg {i} [m]", 1.0, lo, hi) for i in range(1, 7))


CHECKED = "the cab against every leg and the floor, and every leg against every other"
SPEC, PLATFORM = HexapodSpec, Hexapod  # this platform kind (cosim.platforms.KINDS)
