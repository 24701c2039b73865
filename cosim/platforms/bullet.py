"""PyBullet adapter: the platform's URDF in a physics client, driven kinematically each frame,
with collision and clearance queries. The only place that knows PyBullet (z-up world).

Two bodies touch where their signed distance is below 0 (PyBullet's closest points, a negative
distance a penetration; below 2 mm its contact points, where the closest points see a box's
corners rounded by its collision margin: up to 1.46 mm long, two corners facing). Clearance
is the least signed distance between the cockpit and every arm link not attached to it (links
1–4), the carriage, the rail bed and the floor, capped at `query_m`. Every other pair of bodies
that could touch is in `pairs`: the links against each other (not a link and its parent, which
meet at their joint) and against the floor (not the rail bed, which stands on it). A pose is
placed in PyBullet when a query needs it.
"""

from __future__ import annotations

import math
import os
import sys
from dataclasses import dataclass

import numpy as np
from numba import njit

from cosim.config import ConfigError
from cosim.platforms import stewart_kernel
from cosim.platforms.config import PlatformSpec
from cosim.recorder import atomic_path


def _import_pybullet_quietly():
    """PyBullet prints its build time on stderr as it loads: not a line for the user, whose
    errors are one line each."""
    sys.stderr.flush()
    saved, devnull = os.dup(2), os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 2)
        import pybullet
    finally:
        os.dup2(saved, 2)
        os.close(saved)
        os.close(devnull)
    return pybullet


pb = _import_pybullet_quietly()

MOVING = ["rail_joint", "a1", "a2", "a3", "a4", "a5", "a6"]
CLEARANCE_LINKS = ["rail", "carriage", "link1", "link2", "link3", "link4"]
CLEARANCE_TO = (*CLEARANCE_LINKS, "floor")  # what the cockpit's clearance is measured to
# PyBullet's closest-point distance between two boxes reads long where a corner is nearest: its
# collision margin (1 mm) rounds the corners, 0.73 mm at a corner against a face, 1.46 mm at two
# corners facing. Its contact points have the box's true corners: a distance measured below this
# is checked against them, and a bound shows two bodies apart only from this far (m).
CONTACT_SLACK_M = 2e-3


def _write_picture(cid: int, path, target, distance_m, yaw_deg, pitch_deg, far_m, size) -> None:
    """A headless (TinyRenderer) picture of the client's scene from a camera looking at
    `target`, written as a PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    view = pb.computeViewMatrixFromYawPitchRoll(
        target, distance_m, yaw_deg, pitch_deg, 0, 2, physicsClientId=cid
    )
    proj = pb.computeProjectionMatrixFOV(50, size[0] / size[1], 0.1, far_m, physicsClientId=cid)
    # no segmentation mask: the same pixels, a fifth less time (0.09 s instead of 0.11 at 800x600)
    w, h, rgb, _, _ = pb.getCameraImage(
        size[0],
        size[1],
        view,
        proj,
        renderer=pb.ER_TINY_RENDERER,
        flags=pb.ER_NO_SEGMENTATION_MASK,
        physicsClientId=cid,
    )
    img = np.reshape(np.asarray(rgb, dtype=np.uint8), (h, w, 4))[:, :, :3]
    with atomic_path(path) as tmp:
        plt.imsave(str(tmp), img, format="png")


class PlatformError(RuntimeError):
    pass


@dataclass
class Contact:
    colliding: bool
    clearance_m: float
    nearest: str  # what the cockpit is closest to
    # the clearance to each obstacle (the kind's order, at most the query's reach), where known
    each_m: tuple[float, ...] = ()


class BulletPlatform:
    """The URDF in PyBullet (DIRECT by default, GUI on request)."""

    def __init__(self, spec: PlatformSpec, gui: bool = False) -> None:
        self.spec = spec
        self.query_m = spec.safety.clearance_query_m
        self.gui = gui  # in a window: every pose placed as it is set, queried or not
        self.cid = pb.connect(pb.GUI if gui else pb.DIRECT)
        if self.cid < 0:
            raise PlatformError("PyBullet could not connect (GUI needs a display)")
        c = self.cid
        if gui:  # the session's keys are ours: the window's own shortcuts and side panels off
            pb.configureDebugVisualizer(pb.COV_ENABLE_KEYBOARD_SHORTCUTS, 0, physicsClientId=c)
            pb.configureDebugVisualizer(pb.COV_ENABLE_GUI, 0, physicsClientId=c)
        path = spec.folder / spec.urdf
        flags = pb.URDF_USE_SELF_COLLISION | pb.URDF_USE_SELF_COLLISION_EXCLUDE_PARENT
        if not path.is_file():
            self.close()
            raise ConfigError(f"{path}: no such URDF (platform.yaml's `urdf`)")
        try:
            self.robot = pb.loadURDF(str(path), useFixedBase=True, flags=flags, physicsClientId=c)
        except pb.error as e:
            self.close()
            raise ConfigError(f"{path}: PyBullet cannot load it: {e}") from None
        floor_shape = pb.createCollisionShape(
            pb.GEOM_BOX, halfExtents=[15, 8, 0.05], physicsClientId=c
        )
        floor_vis = pb.createVisualShape(
            pb.GEOM_BOX,
            halfExtents=[15, 8, 0.05],
            rgbaColor=[0.85, 0.85, 0.8, 1],
            physicsClientId=c,
        )
        self.floor = pb.createMultiBody(0, floor_shape, floor_vis, [0, 0, -0.05], physicsClientId=c)
        self.link = {"rail": -1}
        joints = {}
        for i in range(pb.getNumJoints(self.robot, physicsClientId=c)):
            info = pb.getJointInfo(self.robot, i, physicsClientId=c)
            joints[info[1].decode()] = i
            self.link[info[12].decode()] = i
        missing = [n for n in MOVING if n not in joints] + [
            n for n in ("cockpit", "eye", *CLEARANCE_LINKS) if n not in self.link
        ]
        if missing:
            self.close()
            raise ConfigError(f"{path}: has no joint or link {', '.join(missing)}")
        self.joint_ids = [joints[n] for n in MOVING]
        # per link, the moving joints on its way from the rail (indices into MOVING)
        self.moved_by = {"rail": frozenset(), "floor": frozenset()}
        for name, i in self.link.items():
            on_way, j = set(), i
            while j >= 0:
                info = pb.getJointInfo(self.robot, j, physicsClientId=c)
                if info[1].decode() in MOVING:
                    on_way.add(MOVING.index(info[1].decode()))
                j = info[16]
            self.moved_by[name] = frozenset(on_way)
        self.cockpit = self.link["cockpit"]
        # the carriage always rests on the rail bed
        pb.setCollisionFilterPair(
            self.robot, self.robot, -1, self.link["carriage"], 0, physicsClientId=c
        )
        self.clearance_index = {self.link[n]: i for i, n in enumerate(CLEARANCE_LINKS)}
        # each of CLEARANCE_TO as PyBullet's body and link
        self._obstacles = [(self.robot, self.link[n]) for n in CLEARANCE_LINKS] + [(self.floor, -1)]
        self._q = np.zeros(len(MOVING))  # the joints last set; loadURDF places them at 0
        self._stale = False  # set, not yet placed
        self._contacts: dict | None = None  # the placed pose's contact points by pair, once read
        try:
            self.pairs, self.pair_names, self.pair_levers = self._pairs()
        except ConfigError:
            self.close()
            raise
        self.every_pair = spec.safety.clearance_every_frame  # no bound: each pair measured
        n = len(self.pairs)
        self._pair_q = np.zeros((n, len(MOVING)))  # per pair, the joints of its last measurement
        self._pair_d = np.full(n, -math.inf)  # and its distance there (none yet)
        self._to_measure = np.empty(n, dtype=np.int64)
        self.pair_queries = 0  # pairs measured in PyBullet

    def _pairs(self) -> tuple[list[tuple[int, int, int, int]], list[str], np.ndarray]:
        """Every pair of bodies, besides the cockpit and what its clearance is measured to,
        that could touch: (body, link, body, link) each, its name, and the levers of its
        distance (a row per pair, a column per moving joint): how much the distance can change
        per unit of each joint's motion (m/m, m/rad) in any configuration.

        A joint between the two bodies turns one about its axis relative to the other, so
        either body's farthest point from the axis bounds the change: the lever is the nearer
        of the two, each the distances between link frames along the chain from the joint to
        the body (fixed lengths: a joint's origin is fixed in its parent's frame) plus the
        body's reach about its own frame (the corners of its bounding box). The rail moves by
        its own length (lever 1). The joints on neither body's way from their common link move
        both together (lever 0); so do those of a link pair with no moving joint between them,
        which is measured once."""
        c, r = self.cid, self.robot
        n_links = pb.getNumJoints(r, physicsClientId=c)
        info = {i: pb.getJointInfo(r, i, physicsClientId=c) for i in range(n_links)}
        parent = {i: info[i][16] for i in info}
        origin = {-1: np.array(pb.getBasePositionAndOrientation(r, physicsClientId=c)[0])}
        for i in info:
            st = pb.getLinkState(r, i, computeForwardKinematics=True, physicsClientId=c)
            origin[i] = np.array(st[4])
        name = {i: n for n, i in self.link.items()}
        shaped = [i for i in [-1, *info] if pb.getCollisionShapeData(r, i, physicsClientId=c)]

        def reach(i: int) -> float:
            lo, hi = pb.getAABB(r, i, physicsClientId=c)
            corners = np.array(
                [[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])]
            )
            return float(np.linalg.norm(corners - origin[i], axis=1).max())

        def way(i: int) -> list[int]:  # the links from the rail bed to i
            out = [i]
            while out[-1] != -1:
                out.append(parent[out[-1]])
            return out[::-1]

        def length(a: int, b: int) -> float:
            """The distance between two links' frames, through the chain (infinite across a
            prismatic joint, whose length changes)."""
            wa, wb = way(a), way(b)
            common = [x for x in wa if x in wb][-1]
            steps = wa[wa.index(common) + 1 :] + wb[wb.index(common) + 1 :]
            if any(info[x][2] == pb.JOINT_PRISMATIC for x in steps):
                return math.inf
            return sum(float(np.linalg.norm(origin[x] - origin[parent[x]])) for x in steps)

        def levers(a: int | None, b: int) -> np.ndarray:  # a None: the floor
            row = np.zeros(len(MOVING))
            wa, wb = ([] if a is None else way(a)), way(b)
            for side, other, on_other in ((b, a, wa), (a, b, wb)):
                if side is None:
                    continue
                for k in way(side):
                    if k == -1 or k in on_other:  # the rail bed, or a joint moving both
                        continue
                    joint = info[k][1].decode()
                    if joint not in MOVING:
                        continue
                    if info[k][2] == pb.JOINT_PRISMATIC:
                        lever = 1.0
                    else:
                        far = length(k, side) + reach(side)
                        near = math.inf if other is None else length(other, k) + reach(other)
                        lever = min(far, near)
                    row[MOVING.index(joint)] = lever
            if not np.all(np.isfinite(row)):
                raise ConfigError(
                    f"{self.spec.folder / self.spec.urdf}: no bound on how fast "
                    f"{name.get(a, 'the floor')} and {name[b]} can close in (a prismatic joint "
                    "past the first); allowed: the rail, then revolute joints"
                )
            return row

        cockpit = self.link["cockpit"]
        seen_by_clearance = {self.link[n] for n in CLEARANCE_LINKS}
        pairs, names, rows = [], [], []
        for k, a in enumerate(shaped):
            for b in shaped[k + 1 :]:
                if parent.get(b) == a or parent.get(a) == b:
                    continue  # a link and its parent meet at their joint (not tested)
                if cockpit in (a, b) and (b if a == cockpit else a) in seen_by_clearance:
                    continue
                pairs.append((r, a, r, b))
                names.append(f"{name[a]}–{name[b]}")
                rows.append(levers(a, b))
        for b in shaped:
            if b != cockpit and self.moved_by[name[b]]:  # not the rail bed, on the floor
                pairs.append((self.floor, -1, r, b))
                names.append(f"floor–{name[b]}")
                rows.append(levers(None, b))
        return pairs, names, np.array(rows)

    def joint_limits(self) -> list[tuple[float, float]]:
        """The moving joints' lower and upper limits as the URDF gives them (m, rad)."""
        info = [pb.getJointInfo(self.robot, i, physicsClientId=self.cid) for i in self.joint_ids]
        return [(float(j[8]), float(j[9])) for j in info]

    def collision_box(self, name: str) -> tuple[tuple[float, ...], tuple[float, ...]] | None:
        """A link's collision box: its full size and its centre in the link's frame (None if
        its shape is not one box, unrotated)."""
        shapes = pb.getCollisionShapeData(self.robot, self.link[name], physicsClientId=self.cid)
        if len(shapes) != 1 or shapes[0][2] != pb.GEOM_BOX:
            return None
        # the centre is given from the link's centre of mass, which the URDFs put at its origin
        size, centre, orn = shapes[0][3], shapes[0][5], shapes[0][6]
        if max(abs(a - b) for a, b in zip(orn, (0.0, 0.0, 0.0, 1.0))) > 1e-9:
            return None
        return tuple(float(x) for x in size), tuple(float(x) for x in centre)

    def close(self) -> None:
        if pb.isConnected(self.cid):
            pb.disconnect(self.cid)

    def set_joints(self, q: np.ndarray) -> None:
        # placed when a query needs it: most frames' poses are bounded clear, never queried
        self._q = np.array(q, dtype=float)
        self._stale = True
        if self.gui:
            self._place()

    def _place(self) -> None:
        """The joints last set, in PyBullet."""
        if self._stale:
            pb.resetJointStatesMultiDof(
                self.robot,
                self.joint_ids,
                [[v] for v in self._q.tolist()],
                physicsClientId=self.cid,
            )
            self._stale = False
            self._contacts = None

    def self_colliding(self) -> bool:
        """Whether two links of the arm (the cockpit left out) have contact points in PyBullet's
        collision detection, in the pose last set. Its contacts begin a few cm before the
        bodies touch (its contact threshold): a test that errs on the safe side, for checking
        a pose before any run (the park pose, A3's range)."""
        self._place()
        pb.performCollisionDetection(physicsClientId=self.cid)
        return any(
            self.cockpit not in (p[3], p[4])
            for p in pb.getContactPoints(self.robot, self.robot, physicsClientId=self.cid)
        )

    def contact(self) -> Contact:
        """Collision and clearance of the pose last set: a clearance below CONTACT_SLACK_M
        checked against PyBullet's contact points (`_contact_distance`)."""
        colliding = self.touching()
        each = self.clearances()
        if min(each) < CONTACT_SLACK_M:
            cockpit = (self.robot, self.cockpit)
            each = [
                min(d, self._contact_distance(cockpit, o)) if d < CONTACT_SLACK_M else d
                for d, o in zip(each, self._obstacles)
            ]
        best, nearest = _nearest(each, self.query_m)
        return Contact(colliding or best < 0.0, float(best), nearest, tuple(each))

    def _contact_distance(self, a: tuple[int, int], b: tuple[int, int]) -> float:
        """The least distance of PyBullet's contact points between bodies a and b (each a body
        and its link) in the pose placed, inf if they have none. For boxes: a corner's true
        depth (to 0.3 µm against the floor), an edge against an edge up to 0.18 mm deeper
        (its box routine widens their projections by 1e-5 relative), and a point kept from an
        earlier query can stay until its bodies part by 2 cm: errors toward a collision."""
        if self._contacts is None:
            pb.performCollisionDetection(physicsClientId=self.cid)
            self._contacts = {}
            for p in pb.getContactPoints(self.robot, physicsClientId=self.cid):
                key = frozenset(((p[1], p[3]), (p[2], p[4])))
                self._contacts[key] = min(self._contacts.get(key, math.inf), p[8])
        return self._contacts.get(frozenset((a, b)), math.inf)

    def touching(self) -> bool:
        """Whether two bodies of `pairs` touch (a signed distance below 0) in the pose last set:
        each pair measured unless the bound from its own last measurement (`pair_levers`)
        shows it at least CONTACT_SLACK_M apart, a distance below that checked against
        PyBullet's contact points (`_contact_distance`). The cockpit against what its
        clearance is measured to is `clearances`'."""
        n = len(self.pairs)
        if not self.every_pair:
            n = pairs_to_measure(
                self._q,
                self.pair_levers,
                self._pair_q,
                self._pair_d,
                CONTACT_SLACK_M,
                self._to_measure,
            )
            if n == 0:
                return False
        else:
            self._to_measure[:] = np.arange(n)
        self._place()
        c, hit = self.cid, False
        for k in self._to_measure[:n].tolist():
            body_a, link_a, body_b, link_b = self.pairs[k]
            d = self.query_m
            for p in pb.getClosestPoints(body_a, body_b, d, link_a, link_b, physicsClientId=c):
                d = min(d, p[8])
            if d < CONTACT_SLACK_M:
                d = min(d, self._contact_distance((body_a, link_a), (body_b, link_b)))
            self._pair_q[k] = self._q
            self._pair_d[k] = d
            hit = hit or d < 0.0
        self.pair_queries += n
        return hit

    def closest(self) -> tuple[float, str]:
        """The cockpit's clearance to the links that count and to the floor (at most
        `clearance_query_m`), and what it is closest to, in the pose last set."""
        return _nearest(self.clearances(), self.query_m)

    def clearances(self) -> list[float]:
        """The cockpit's clearance to each of CLEARANCE_TO (at most `clearance_query_m`), in
        the pose last set."""
        self._place()
        c = self.cid
        each = [self.query_m] * len(CLEARANCE_TO)
        # one query against the whole robot, then keep the links that count
        for p in pb.getClosestPoints(
            self.robot, self.robot, self.query_m, self.cockpit, physicsClientId=c
        ):
            i = self.clearance_index.get(p[4])
            if i is not None and p[8] < each[i]:
                each[i] = p[8]
        floor = len(CLEARANCE_TO) - 1
        for p in pb.getClosestPoints(
            self.robot, self.floor, self.query_m, self.cockpit, -1, physicsClientId=c
        ):
            if p[8] < each[floor]:
                each[floor] = p[8]
        return each

    def link_pose(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        self._place()
        st = pb.getLinkState(
            self.robot, self.link[name], computeForwardKinematics=True, physicsClientId=self.cid
        )
        R = np.array(pb.getMatrixFromQuaternion(st[5])).reshape(3, 3)
        return np.array(st[4]), R

    def snapshot(self, q: np.ndarray, path, colliding: bool, size=(800, 600)) -> None:
        """A headless (TinyRenderer) picture of the platform at q, the cockpit red if it
        collides (the SIVOR study's Figure 12)."""
        c = self.cid
        self.set_joints(q)
        self._place()
        colour = [0.9, 0.1, 0.1, 1] if colliding else [0.2, 0.3, 0.7, 1]
        pb.changeVisualShape(self.robot, self.cockpit, rgbaColor=colour, physicsClientId=c)
        _write_picture(c, path, [float(q[0]) + 1.5, 0.0, 1.6], 8.0, 50, -20, 50, size)
        pb.changeVisualShape(
            self.robot, self.cockpit, rgbaColor=[0.2, 0.3, 0.7, 1], physicsClientId=c
        )


@njit(
    "int64(float64[::1], float64[:, ::1], float64[:, ::1], float64[::1], float64, int64[::1])",
    cache=True,
)
def pairs_to_measure(q, levers, anchors_q, anchors_d, slack_m, out) -> int:
    """The pairs whose distance at joints q the bound from their own last measurement (a row
    of levers, of anchors_q and of anchors_d each) cannot show at least slack_m, into out;
    how many. Compiled: it runs on every frame."""
    n = 0
    for k in range(levers.shape[0]):
        move = 0.0
        for i in range(len(q)):
            move += levers[k, i] * abs(q[i] - anchors_q[k, i])
        if anchors_d[k] - move < slack_m:
            out[n] = k
            n += 1
    return n


def _nearest(each: list[float], query_m: float) -> tuple[float, str]:
    """The least of the clearances to CLEARANCE_TO and what it is to ("" if nothing is within
    the query's reach)."""
    best = min(each)
    return best, (CLEARANCE_TO[each.index(best)] if best < query_m else "")


def _quat_z_to(d: list[float]) -> list[float]:
    """The quaternion (x, y, z, w) turning +z onto the unit vector d: about z × d, by the
    half-angle formula (w = 1 + cos, normalized)."""
    x, y, z = d
    w = 1.0 + z
    if w < 1e-12:
        return [1.0, 0.0, 0.0, 0.0]
    norm = math.sqrt(y * y + x * x + w * w)
    return [-y / norm, x / norm, 0.0, w / norm]


def _quat_of(R: np.ndarray) -> list[float]:
    """The quaternion (x, y, z, w) of a rotation matrix (Shepperd's method)."""
    m = R
    t = m[0, 0] + m[1, 1] + m[2, 2]
    if t > 0:
        s = 2.0 * np.sqrt(t + 1.0)
        q = [(m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s, s / 4]
    else:
        i = int(np.argmax([m[0, 0], m[1, 1], m[2, 2]]))
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * np.sqrt(1.0 + m[i, i] - m[j, j] - m[k, k])
        q = [0.0, 0.0, 0.0, (m[k, j] - m[j, k]) / s]
        q[i] = s / 4
        q[j] = (m[j, i] + m[i, j]) / s
        q[k] = (m[k, i] + m[i, k]) / s
    return [float(x) for x in q]


LEG_END_M = 0.05  # the cylinder's end and the rod's piston, short of the opposite joint
FAR_MARGIN_M = 0.1  # beyond Bullet's collision margins (0.04 m on a cylinder)
FIRST_LEG_PAIR = 7  # `HexapodBullet.pairs`: the cab against the floor and each leg, then leg pairs


class HexapodBullet:
    """A Stewart platform in PyBullet, built from its spec (no URDF: a closed chain has none).

    Bodies, placed each frame from the pose and the legs: the floor; the upper platform with
    the cockpit (one body, its origin the upper platform's); each leg one body, its base frame
    at the base joint with z along the leg, the cylinder on it and the piston rod on a
    prismatic link whose position is the leg's length. Both leave `joint_allowance_m` free at
    their ends (the joints' hardware). Clearance is the least signed distance between the
    cockpit and each leg and the floor, and between every two legs, capped at `query_m`."""

    def __init__(self, spec, geometry, gui: bool = False) -> None:
        self.spec, self.geo = spec, geometry
        self.query_m = spec.safety.clearance_query_m
        self.cid = pb.connect(pb.GUI if gui else pb.DIRECT)
        if self.cid < 0:
            raise PlatformError("PyBullet could not connect (GUI needs a display)")
        c = self.cid
        if gui:
            pb.configureDebugVisualizer(pb.COV_ENABLE_KEYBOARD_SHORTCUTS, 0, physicsClientId=c)
            pb.configureDebugVisualizer(pb.COV_ENABLE_GUI, 0, physicsClientId=c)
        half = [8, 8, 0.05]
        shape = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half, physicsClientId=c)
        vis = pb.createVisualShape(
            pb.GEOM_BOX, halfExtents=half, rgbaColor=[0.85, 0.85, 0.8, 1], physicsClientId=c
        )
        self.floor = pb.createMultiBody(0, shape, vis, [0, 0, -0.05], physicsClientId=c)
        ck = spec.cockpit
        box = [0.5 * x for x in ck.size_m]
        shape = pb.createCollisionShape(
            pb.GEOM_BOX,
            halfExtents=box,
            collisionFramePosition=list(ck.centre_m),
            physicsClientId=c,
        )
        self._colour = [0.2, 0.3, 0.7, 1]
        # seen, not collided: the cab, and the upper frame in the joints' plane
        upper = spec.upper
        vis = pb.createVisualShapeArray(
            shapeTypes=[pb.GEOM_BOX, pb.GEOM_CYLINDER],
            halfExtents=[box, [0, 0, 0]],
            radii=[0, upper.radius_m + 0.1],
            lengths=[0, 0.08],
            visualFramePositions=[list(ck.centre_m), [0, 0, upper.height_m]],
            rgbaColors=[self._colour, [0.35, 0.35, 0.4, 1]],
            physicsClientId=c,
        )
        self.cockpit = pb.createMultiBody(0, shape, vis, [0, 0, 0], physicsClientId=c)
        # the base joints' pedestals (seen only)
        base = spec.base
        ped = pb.createVisualShape(
            pb.GEOM_BOX,
            halfExtents=[0.18, 0.18, 0.5 * base.height_m],
            rgbaColor=[0.35, 0.35, 0.4, 1],
            physicsClientId=c,
        )
        for b in self.geo.base:
            pb.createMultiBody(
                0, -1, ped, [float(b[0]), float(b[1]), 0.5 * base.height_m], physicsClientId=c
            )
        act = spec.actuator
        gap = act.joint_allowance_m
        self.cyl_len, self.rod_len = self.shape_lengths(spec)
        cyl = pb.createCollisionShape(
            pb.GEOM_CYLINDER,
            radius=act.cylinder_radius_m,
            height=self.cyl_len,
            collisionFramePosition=[0, 0, gap + 0.5 * self.cyl_len],
            physicsClientId=c,
        )
        cyl_vis = pb.createVisualShape(
            pb.GEOM_CYLINDER,
            radius=act.cylinder_radius_m,
            length=self.cyl_len + gap,
            visualFramePosition=[0, 0, 0.5 * (gap + self.cyl_len)],
            rgbaColor=[0.5, 0.5, 0.5, 1],
            physicsClientId=c,
        )
        # the rod's frame sits at the leg's upper joint (the prismatic position is the length)
        rod_centre = [0, 0, -gap - 0.5 * self.rod_len]
        rod = pb.createCollisionShape(
            pb.GEOM_CYLINDER,
            radius=act.rod_radius_m,
            height=self.rod_len,
            collisionFramePosition=rod_centre,
            physicsClientId=c,
        )
        rod_vis = pb.createVisualShape(
            pb.GEOM_CYLINDER,
            radius=act.rod_radius_m,
            length=self.rod_len + gap,
            visualFramePosition=[0, 0, -0.5 * (gap + self.rod_len)],
            rgbaColor=[0.8, 0.8, 0.85, 1],
            physicsClientId=c,
        )
        self.legs = []
        for i in range(6):
            self.legs.append(
                pb.createMultiBody(
                    0,
                    cyl,
                    cyl_vis,
                    self.geo.base[i].tolist(),
                    linkMasses=[0.0],
                    linkCollisionShapeIndices=[rod],
                    linkVisualShapeIndices=[rod_vis],
                    linkPositions=[[0, 0, 0]],
                    linkOrientations=[[0, 0, 0, 1]],
                    linkInertialFramePositions=[[0, 0, 0]],
                    linkInertialFrameOrientations=[[0, 0, 0, 1]],
                    linkParentIndices=[0],
                    linkJointTypes=[pb.JOINT_PRISMATIC],
                    linkJointAxis=[[0, 0, 1]],
                    physicsClientId=c,
                )
            )
        self._base = self.geo.base.tolist()
        self.placed_legs: tuple[float, ...] | None = None  # the legs of the pose last placed
        self.placed_pose: tuple[np.ndarray, np.ndarray] | None = None  # and its (p, R)
        # what is queried: (body A, body B, its name when nearest)
        self.pairs = [(self.cockpit, self.floor, "floor")]
        self.pairs += [(self.cockpit, leg, f"leg {i + 1}") for i, leg in enumerate(self.legs)]
        self.pairs += [
            (self.legs[i], self.legs[j], f"leg {i + 1}-leg {j + 1}")
            for i in range(6)
            for j in range(i + 1, 6)
        ]
        # every shape of a leg lies within its widest radius of its axis (base joint to upper
        # joint): two legs whose axes are farther apart than the query distance and both radii
        # (and a margin for Bullet's own collision margins) have no point within query_m
        widest = max(act.cylinder_radius_m, act.rod_radius_m)
        self._far_m = self.query_m + 2.0 * widest + FAR_MARGIN_M
        self._far_leg_pairs = stewart_kernel.far_leg_pairs
        self._tops: np.ndarray | None = None  # the upper joints of the pose last placed

    @staticmethod
    def shape_lengths(spec) -> tuple[float, float]:
        """The cylinder's and the rod's lengths: as long as the retracted leg allows (the spec
        checks that they still overlap at full stroke)."""
        a = spec.actuator
        length = a.min_length_m - 2 * a.joint_allowance_m - LEG_END_M
        return length, length

    def close(self) -> None:
        if pb.isConnected(self.cid):
            pb.disconnect(self.cid)

    def place(self, p: np.ndarray, R: np.ndarray, legs: np.ndarray) -> None:
        """The upper platform at (p, R), each leg from its base joint toward its upper joint
        at its length: the pose's own, |p + R·u_i − b_i| (the forward kinematics' pose of the
        legs), which `contact` relies on to skip legs far apart."""
        c = self.cid
        pb.resetBasePositionAndOrientation(
            self.cockpit, [float(x) for x in p], _quat_of(R), physicsClientId=c
        )
        self._tops = p + self.geo.upper @ R.T
        tops = (self._tops - self.geo.base).tolist()
        for body, base, d, length in zip(self.legs, self._base, tops, legs.tolist()):
            n = math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])
            quat = _quat_z_to([d[0] / n, d[1] / n, d[2] / n])
            pb.resetBasePositionAndOrientation(body, base, quat, physicsClientId=c)
            pb.resetJointState(body, 0, length, physicsClientId=c)
        self.placed_legs = tuple(legs.tolist())
        self.placed_pose = (p, R)

    def upper_joint_of_leg(self, i: int) -> np.ndarray:
        """Where leg i's rod ends in PyBullet: its link frame (the upper joint it is set to)."""
        st = pb.getLinkState(
            self.legs[i], 0, computeForwardKinematics=True, physicsClientId=self.cid
        )
        return np.array(st[4])

    def upper_joints_of_platform(self) -> np.ndarray:
        """The upper joints where PyBullet's upper platform body puts them."""
        pos, quat = pb.getBasePositionAndOrientation(self.cockpit, physicsClientId=self.cid)
        R = np.array(pb.getMatrixFromQuaternion(quat)).reshape(3, 3)
        return np.array(pos) + self.geo.upper @ R.T

    def contact(self) -> Contact:
        """Collision and clearance of the pose last placed. Two legs whose axes are far apart
        are not asked about (`far_leg_pairs`): none of their points is within `query_m`, so
        PyBullet would report none."""
        c = self.cid
        best, nearest = self.query_m, ""
        far = [False] * len(self.pairs)
        if self._tops is not None:
            far = self._far_leg_pairs(self.geo.base, self._tops, self._far_m).tolist()
        for k, (a, b, name) in enumerate(self.pairs):
            if k >= FIRST_LEG_PAIR and far[k - FIRST_LEG_PAIR]:
                continue
            for pt in pb.getClosestPoints(a, b, self.query_m, physicsClientId=c):
                if pt[8] < best:
                    best, nearest = pt[8], name
        return Contact(best < 0.0, float(best), nearest, (float(best),))

    def snapshot(self, path, colliding: bool, size=(800, 600)) -> None:
        """A headless picture of the pose last placed, the cockpit red if it collides."""
        c = self.cid
        colour = [0.9, 0.1, 0.1, 1] if colliding else self._colour
        pb.changeVisualShape(self.cockpit, -1, rgbaColor=colour, physicsClientId=c)
        _write_picture(c, path, [0, 0, 2.5], 13.0, 40, -15, 60, size)
        pb.changeVisualShape(self.cockpit, -1, rgbaColor=self._colour, physicsClientId=c)
