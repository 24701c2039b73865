"""The arm's bodies against each other and the floor (`BulletPlatform.pairs`): which pairs,
their levers, and `touching` between measurements against measuring every pair every time,
all in PyBullet on the shipped SIVOR."""

import dataclasses
import itertools
import shutil

import numpy as np
import pytest

from cosim.config import ConfigError
from cosim.platforms import load_platform
from cosim.platforms.bullet import CLEARANCE_TO, BulletPlatform, pb
from cosim.platforms.platform import Platform

DT = 1 / 120
SPEC = load_platform("sivor")
SPEC_LIMITS = (  # the rail's and A1–A6's, as MOVING orders them
    np.array([-SPEC.rail.travel_m, *np.radians([j.lower_deg for j in SPEC.joints])]),
    np.array([SPEC.rail.travel_m, *np.radians([j.upper_deg for j in SPEC.joints])]),
)
ROUNDING_M = 1e-6  # PyBullet's rounding of one distance at two poses the same to both bodies
LINKS = ["rail", "carriage", "link1", "link2", "link3", "link4", "link5", "link6", "cockpit"]


@pytest.fixture(scope="module")
def bullet():
    b = BulletPlatform(SPEC)
    yield b
    b.close()


def _distance(b: BulletPlatform, k: int) -> float:
    """Pair k's signed distance, unclipped (a reach past any pose's)."""
    body_a, link_a, body_b, link_b = b.pairs[k]
    b._place()
    points = pb.getClosestPoints(body_a, body_b, 30.0, link_a, link_b, physicsClientId=b.cid)
    return min(p[8] for p in points)


def _random_pose(rng, lo, hi) -> np.ndarray:
    return lo + (hi - lo) * (0.001 + 0.998 * rng.random(7))


def test_the_pairs_are_every_two_bodies_but_a_link_and_its_parent(bullet):
    """Every two of the arm's bodies with collision shapes but a link and its parent (which
    meet at their joint, and PyBullet does not test) and the cockpit against what its
    clearance is measured to; every body a joint moves against the floor, the cockpit aside."""
    names = set(bullet.pair_names)
    parent = dict(zip(LINKS[1:-1], LINKS[:-2]))  # the cockpit's is the flange, shapeless
    want = {
        f"{a}–{b}"
        for i, a in enumerate(LINKS)
        for b in LINKS[i + 1 :]
        if parent.get(b) != a and not (b == "cockpit" and a in CLEARANCE_TO)
    }
    want |= {f"floor–{b}" for b in LINKS[1:-1]}
    assert names == want
    assert len(bullet.pairs) == len(names) == 30
    assert "link6–cockpit" in names and "link5–cockpit" in names  # the flange between


def test_each_pairs_levers_are_the_joints_between_its_bodies(bullet):
    """A pair's lever of a joint is positive where the joint moves one body and not the other,
    else 0; the rail's is 1 (m/m); each a few metres at most (the arm's size)."""
    moved = bullet.moved_by
    for name, row in zip(bullet.pair_names, bullet.pair_levers):
        a, b = name.split("–")
        between = moved[a] ^ moved[b]
        assert [i for i in range(7) if row[i] > 0] == sorted(between), name
        if 0 in between:
            assert row[0] == 1.0
        assert row.max() < 5.0


def test_each_pairs_levers_bound_how_its_distance_changes(bullet):
    """The bound's premise, in PyBullet: from 300 random poses, a step of one joint changes
    each pair's distance by at most the pair's lever of that joint times the step, where the
    lever is 0 (a joint moving both bodies) by at most PyBullet's rounding (its GJK on the
    cylinders' hulls: under 0.1 µm, far inside CONTACT_SLACK_M); a pair with no joint between
    its bodies (link6 and the cockpit) keeps its distance. Every lever is seen at work
    between bodies apart."""
    b, rng = bullet, np.random.default_rng(7)
    lo, hi = SPEC_LIMITS
    step = 0.01
    rigid = b.pair_names.index("link6–cockpit")
    n = len(b.pairs)
    seen = np.zeros((n, 7), dtype=int)
    b.set_joints(lo + 0.5 * (hi - lo))
    d_rigid = _distance(b, rigid)
    for _ in range(300):
        q = _random_pose(rng, lo, hi)
        b.set_joints(q)
        d0 = np.array([_distance(b, k) for k in range(n)])
        assert d0[rigid] == pytest.approx(d_rigid, abs=ROUNDING_M)
        for i in range(7):
            qi = q.copy()
            qi[i] += step
            b.set_joints(qi)
            d1 = np.array([_distance(b, k) for k in range(n)])
            # both apart: a contact's depth is not a distance
            for k in np.flatnonzero((d0 > 0) & (d1 > 0)):
                lever = b.pair_levers[k, i]
                assert abs(d1[k] - d0[k]) <= lever * step * (1 + 1e-4) + ROUNDING_M, (k, i)
                seen[k, i] += int(lever > 0)
    assert np.all((seen > 0) == (b.pair_levers > 0)), seen


def test_touching_between_measurements_is_touching_measured_every_time():
    """Random joint motion within the speed limits, from random poses, into and out of
    contacts: `touching`, each pair measured only where its bound cannot show it clear,
    gives every frame the answer of measuring every pair every time, while measuring a
    small share of them."""
    every = BulletPlatform(
        dataclasses.replace(
            SPEC, safety=dataclasses.replace(SPEC.safety, clearance_every_frame=True)
        )
    )
    bounded = BulletPlatform(SPEC)
    rng = np.random.default_rng(11)
    lo, hi = SPEC_LIMITS
    vmax = np.array([SPEC.rail.speed_mps, *np.radians([j.speed_dps for j in SPEC.joints])])
    frames = touching = 0
    try:
        for _ in range(12):
            q, v = _random_pose(rng, lo, hi), np.zeros(7)
            for _ in range(400):
                v = np.clip(v + vmax * 0.2 * rng.standard_normal(7), -vmax, vmax)
                q = q + v * DT
                out = (q < lo) | (q > hi)
                v[out] = -v[out]
                q = np.clip(q, lo, hi)
                for b in (every, bounded):
                    b.set_joints(q)
                exact = every.touching()
                assert bounded.touching() == exact
                frames += 1
                touching += int(exact)
    finally:
        every.close()
        bounded.close()
    assert 0.05 * frames < touching < 0.95 * frames  # both answers seen, often
    assert every.pair_queries == frames * len(every.pairs)
    assert bounded.pair_queries < 0.25 * every.pair_queries


def test_a_pose_is_placed_in_pybullet_only_when_a_query_needs_it(bullet):
    """Setting joints places nothing; a query places them once, then they stay placed."""
    b = bullet
    q = SPEC_LIMITS[0] + 0.4 * (SPEC_LIMITS[1] - SPEC_LIMITS[0])
    b.set_joints(q)
    assert b._stale
    b.closest()
    assert not b._stale
    placed = [s[0] for s in pb.getJointStates(b.robot, b.joint_ids, physicsClientId=b.cid)]
    assert placed == q.tolist()


def test_a_prismatic_joint_past_the_rail_is_refused(tmp_path):
    """With A3 a prismatic joint the distance between frames along the arm is not fixed:
    no lever bounds it, and the URDF is refused in one line that says what is allowed."""
    folder = tmp_path / "sivor"
    shutil.copytree(SPEC.folder, folder)
    urdf = folder / SPEC.urdf
    text = urdf.read_text()
    assert '<joint name="a3" type="revolute">' in text
    urdf.write_text(
        text.replace('<joint name="a3" type="revolute">', '<joint name="a3" type="prismatic">')
    )
    clients = [c for c in range(64) if pb.isConnected(c)]
    with pytest.raises(ConfigError, match="allowed: the rail, then revolute joints"):
        Platform(load_platform(folder), DT)
    assert [c for c in range(64) if pb.isConnected(c)] == clients  # its client let go


@pytest.mark.parametrize("margin_0", [False, True])
def test_the_cockpit_touching_the_floor_is_found_at_its_first_micrometre(margin_0):
    """A2 stepped 10 µrad a frame, the cockpit's lowest corner crossing the floor's top: the
    frame's contact read calls the first frame whose corner is below the floor colliding, with
    the corner's depth as its clearance to 0.2 µm. Above the floor PyBullet's closest points
    read the box's corner rounded by its collision margin (1 mm): up to 0.75 mm long, never
    short. The same with the protection margin 0 after an earlier collision, where only
    CONTACT_SLACK_M keeps the frame from trusting a bound near zero."""
    spec = SPEC
    if margin_0:
        spec = dataclasses.replace(
            SPEC, safety=dataclasses.replace(SPEC.safety, protection_margin_m=0.0)
        )
    p = Platform(spec, DT, on_collision="continue", limit_workspace=False)
    b = p.bullet
    size, centre = b.collision_box("cockpit")
    corners = [
        np.array(centre) + np.array(s) * np.array(size) / 2
        for s in itertools.product((-1, 1), repeat=3)
    ]
    q0 = np.array(
        [1.74164669, -0.39230642, -0.82561514, 1.3364709, 4.0688852, -0.2545555, 1.3341171]
    )
    try:
        p._forget_anchors()
        if margin_0:  # an earlier collision: the least clearance so far below 0
            p.min_clearance = (-1e-3, q0, True, "floor")
        first_below = first_colliding = None
        below = above = skipped = 0
        for i in range(400):
            q = q0.copy()
            q[2] += i * 1e-5
            b.set_joints(q)
            pos, R = b.link_pose("cockpit")
            lowest = min(float((pos + R @ c)[2]) for c in corners)  # the floor's top is z = 0
            queries = p.clearance_queries
            got = p._contact(q)
            skipped += int(p.clearance_queries == queries)
            if lowest < 0 and first_below is None:
                first_below = i
            if got.colliding and first_colliding is None:
                first_colliding = i
            if lowest < 0:
                below += 1
                assert got.clearance_m == pytest.approx(lowest, abs=2e-7), i
            elif lowest < 2e-3:
                above += 1
                assert lowest <= got.clearance_m <= lowest + 0.75e-3, i
    finally:
        p.close()
    assert first_below is not None and first_colliding == first_below
    assert below > 50 and above > 50
    assert skipped > 0 if margin_0 else skipped == 0  # the bound trusted far from the floor
