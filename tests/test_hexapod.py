"""The hexapod (platform kind `hexapod`, platforms/ffs): its kinematics against each other and
against PyBullet's model, its collisions, and the limits it keeps under any command."""

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from cosim.platforms import build_platform, load_platform
from cosim.platforms.bullet import Contact, HexapodBullet
from cosim.platforms.felt import rotation_log
from cosim.platforms.kinematics import rot_x, rot_y, rot_z
from cosim.platforms.stewart import Stewart
from cosim.signals import MotionCommand
from tests.conftest import same_but_clearance

DT = 1 / 120


@pytest.fixture(scope="module")
def ffs():
    p = build_platform(load_platform("ffs"), DT, on_collision="continue")
    yield p
    p.close()


def _random_command(rng, box: dict, fill: float) -> MotionCommand:
    pos = [rng.uniform(-box[f"-{a}"], box[f"+{a}"]) * fill for a in "xyz"]
    ang = [
        math.radians(rng.uniform(-box[f"-{a}"], box[f"+{a}"]) * fill)
        for a in ("roll", "pitch", "yaw")
    ]
    return MotionCommand(np.array(pos), np.array(ang), 0.0)


def _rotation_angle(Ra: np.ndarray, Rb: np.ndarray) -> float:
    return float(np.linalg.norm(rotation_log(Ra.T @ Rb)))  # (acos of the trace is too coarse)


def test_ik_then_fk_reproduces_1000_poses_inside_the_envelope(ffs):
    rng = np.random.default_rng(1)
    geo: Stewart = ffs.geo
    done = worst_m = worst_rad = 0.0
    while done < 1000:
        q = ffs._ik_near(_random_command(rng, ffs.box, 0.8), ffs.q_neutral)
        if q is None:  # outside the envelope (a combination of axes): not one of the 1000
            continue
        p_ik, R_ik = ffs.pose_of(q)  # the pose the IK solved the legs from
        p, R, _ = geo.pose(q, geo.neutral_p, geo.neutral_R)  # Newton from neutral
        worst_m = max(worst_m, float(np.abs(p - p_ik).max()))
        worst_rad = max(worst_rad, _rotation_angle(R, R_ik))
        done += 1
    assert worst_m < 1e-9 and worst_rad < 1e-9


def test_leg_speeds_are_the_jacobian_times_the_platform_velocity():
    geo = Stewart(load_platform("ffs"))
    p0, R0 = geo.neutral_p + np.array([0.2, -0.1, 0.15]), rot_z(0.1) @ rot_y(-0.05) @ rot_x(0.08)
    v, w = np.array([0.3, -0.2, 0.1]), np.array([0.05, 0.1, -0.2])
    h = 1e-6
    skew = np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])
    R1 = (np.eye(3) + h * skew) @ R0  # first order in h
    numeric = (geo.legs(p0 + h * v, R1) - geo.legs(p0, R0)) / h
    assert np.allclose(geo.jacobian(p0, R0) @ np.hstack([v, w]), numeric, atol=1e-5)


def test_fk_matches_pybullets_model_of_the_legs_and_the_upper_platform(ffs):
    """Each leg placed in PyBullet from its base joint at its length ends where PyBullet's
    upper platform, at the forward kinematics' pose, has that leg's joint."""
    rng = np.random.default_rng(2)
    model: HexapodBullet = ffs.bullet.model
    checked = 0
    while checked < 20:
        q = ffs._ik_near(_random_command(rng, ffs.box, 0.9), ffs.q_neutral)
        if q is None:
            continue
        p, R, _ = ffs.geo.pose(q, ffs.geo.neutral_p, ffs.geo.neutral_R)
        model.place(p, R, q)
        platform_joints = model.upper_joints_of_platform()
        for i in range(6):
            assert np.abs(model.upper_joint_of_leg(i) - platform_joints[i]).max() < 1e-6
        checked += 1


def _segments(model: HexapodBullet, p, R) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """Each leg's collision shapes as axis segments (cylinder, rod), with their radii."""
    geo, act = model.geo, model.spec.actuator
    gap = act.joint_allowance_m
    out = []
    for b, t in zip(geo.base, p + geo.upper @ R.T):
        n = (t - b) / np.linalg.norm(t - b)
        cyl = (b + gap * n, b + (gap + model.cyl_len) * n, act.cylinder_radius_m)
        rod = (t - (gap + model.rod_len) * n, t - gap * n, act.rod_radius_m)
        out.append((cyl, rod))
    return out


def _segment_distance(a0, a1, b0, b1, samples: int = 400) -> float:
    s = np.linspace(0.0, 1.0, samples)[:, None]
    pa, pb = a0 + s * (a1 - a0), b0 + s * (b1 - b0)
    return float(np.min(np.linalg.norm(pa[:, None, :] - pb[None, :, :], axis=2)))


def test_two_legs_touching_are_detected_as_that_pair(ffs):
    """Far outside the envelope (1.3 m of sway, 0.68 m down, rolled 44° and yawed 32°) the
    two legs of a base pair cross: PyBullet reports a collision, and the pair it names is the
    pair whose shapes overlap by geometry."""
    model: HexapodBullet = ffs.bullet.model
    geo = ffs.geo
    p = geo.neutral_p + np.array([0.229, 1.302, -0.682])
    R = rot_z(math.radians(32.0)) @ rot_y(math.radians(-4.1)) @ rot_x(math.radians(43.7))
    model.place(p, R, geo.legs(p, R))
    c = model.contact()
    assert c.colliding
    assert c.nearest.count("leg") == 2, c.nearest
    segs = _segments(model, p, R)
    gaps = {}
    for i in range(6):
        for j in range(i + 1, 6):
            gaps[f"leg {i + 1}-leg {j + 1}"] = min(
                _segment_distance(a[0], a[1], b[0], b[1]) - a[2] - b[2]
                for a in segs[i]
                for b in segs[j]
            )
    closest = min(gaps, key=gaps.get)
    assert c.nearest == closest == "leg 1-leg 2"
    # the overlap by geometry (to the sampling's resolution) is PyBullet's penetration
    assert gaps[closest] == pytest.approx(c.clearance_m, abs=0.01)
    assert sorted(gaps.values())[1] > 0.0  # no other pair touches


def test_neutral_is_mid_stroke_upright_and_clear(ffs):
    a = ffs.spec.actuator
    assert np.allclose(ffs.q_neutral, a.min_length_m + 0.5 * a.stroke_m, atol=1e-12)
    p_sim, R_sim = ffs.eye_pose(ffs.q_neutral)
    assert np.abs(p_sim).max() < 1e-9 and np.abs(R_sim - np.eye(3)).max() < 1e-9
    ffs.bullet.set_joints(ffs.q_neutral)
    assert ffs.bullet.contact().clearance_m > ffs.spec.safety.envelope_clearance_m
    # the class figures of platform.yaml: surge and sway beyond 1 m, heave beyond 0.7 m
    box = ffs.box
    assert min(box["+x"], box["-x"], box["+y"], box["-y"]) > 1.0
    assert min(box["+z"], box["-z"]) > 0.7


commands = st.lists(
    st.tuples(
        *[st.floats(-3.0, 3.0) | st.just(float("nan")) for _ in range(3)],
        *[st.floats(-1.2, 1.2) | st.just(float("nan")) for _ in range(3)],
    ),
    min_size=5,
    max_size=25,
)


@settings(
    max_examples=15, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(commands)
def test_legs_stay_inside_their_limits_under_any_commands(ffs, seq):
    """Random command sequences, far outside the envelope and NaN included, each held for
    0.1 s: every leg inside its stroke, speed and acceleration limits every frame, no
    collision; and every target the envelope plans inside it: each leg 5 cm from both ends of
    its stroke (`stroke_margin_m`) and each leg joint within its angle (40°)."""
    ffs.start_at(MotionCommand(np.zeros(3), np.zeros(3), 0.0))
    before = ffs.limit_violations, ffs.collisions
    lo, hi = ffs.lower - 1e-9, ffs.upper + 1e-9
    act = ffs.spec.actuator
    lo_env, hi_env = ffs.lower + act.stroke_margin_m - 1e-9, ffs.upper - act.stroke_margin_m + 1e-9
    angle_max = math.radians(min(act.base_joint_max_deg, act.upper_joint_max_deg)) + 1e-9
    for values in seq:
        cmd = MotionCommand(np.array(values[:3]), np.array(values[3:]), 0.0)
        for _ in range(12):
            fr = ffs.step(cmd)
            assert np.all(fr.q >= lo) and np.all(fr.q <= hi)
            assert not fr.collision and fr.clearance_m >= 0.0
            target = ffs.q_last_target
            assert np.all(target >= lo_env) and np.all(target <= hi_env)
            p, R = ffs.pose_of(target)
            assert max(a.max() for a in ffs.geo.joint_angles(p, R)) <= angle_max
    assert (ffs.limit_violations, ffs.collisions) == before


@pytest.mark.parametrize("cab_z,margin", [(1.1, 0.10), (1.0, 0.05)])
def test_protection_halts_before_the_cab_meets_a_leg(cab_z, margin):
    """The cab lowered onto the legs' upper ends (its floor 0.2 or 0.3 m below the shipped
    one, 0.15 or 0.054 m from a leg at neutral) and rolled 25° at full leg speed, unclipped:
    recorded only, it comes within the protection margin (at 1.0 m, into a leg); with `halt`,
    braking from the legs' speeds stops it at the margin, never in contact."""
    spec = load_platform("ffs")
    low = dataclasses.replace(
        spec,
        cockpit=dataclasses.replace(spec.cockpit, centre_m=(0.3, 0.0, cab_z)),
        safety=dataclasses.replace(spec.safety, protection_margin_m=margin),
    )
    roll = MotionCommand(np.zeros(3), np.radians([25.0, 0.0, 0.0]), 0.0)
    least = {}
    for reaction in ("continue", "halt"):
        p = build_platform(low, DT, on_collision=reaction, limit_workspace=False)
        p.bullet.set_joints(p.q_neutral)
        assert p.bullet.contact().clearance_m > margin  # it starts outside the margin
        p.start_at(MotionCommand(np.zeros(3), np.zeros(3), 0.0))
        clear = [p.step(roll).clearance_m for _ in range(360)]
        least[reaction] = (min(clear), p.halted, p.collision_events, p.limit_violations)
        p.close()
    free, halted = least["continue"], least["halt"]
    assert free[0] < margin and not free[1]
    assert (free[2] > 0) == (cab_z == 1.0)  # the lower cab meets a leg when nothing stops it
    assert halted[1] and halted[2] == 0 and halted[3] == 0
    assert halted[0] >= margin - 0.002


def test_the_clearance_bound_holds_between_poses(ffs):
    """The bound the hexapod skips PyBullet queries by: between two poses inside the envelope
    (a frame apart and far apart), the true clearance never falls below the first pose's less
    bound_factor·(|Δp| + reach·|Δθ|)."""
    rng = np.random.default_rng(5)
    model: HexapodBullet = ffs.bullet.model
    checked = tight = 0
    while checked < 200:
        c1 = _random_command(rng, ffs.box, 0.8)
        scale = 0.02 if checked % 2 else 0.5
        c2 = MotionCommand(
            c1.pos_I_m + scale * rng.uniform(-1, 1, 3),
            c1.euler_rad + scale * 0.3 * rng.uniform(-1, 1, 3),
            0.0,
        )
        q1, q2 = ffs._ik_near(c1, ffs.q_neutral), ffs._ik_near(c2, ffs.q_neutral)
        if q1 is None or q2 is None:
            continue
        (p1, R1), (p2, R2) = ffs.pose_of(q1), ffs.pose_of(q2)
        model.place(p1, R1, q1)
        clear1 = model.contact().clearance_m
        model.place(p2, R2, q2)
        clear2 = model.contact().clearance_m
        if clear1 >= model.query_m or clear2 >= model.query_m:
            continue  # capped: not a distance
        move = float(np.linalg.norm(p2 - p1)) + ffs.reach_m * _rotation_angle(R1, R2)
        assert clear2 >= clear1 - ffs.bound_factor * move - 1e-9
        tight = max(tight, abs(clear2 - clear1) / max(move, 1e-12))
        checked += 1
    assert 0.0 < tight <= ffs.bound_factor  # the distances do move, never more than bound


def test_a_nan_first_command_leaves_the_platform_at_neutral_and_working(ffs):
    nan = MotionCommand(np.array([np.nan, 0.0, 0.0]), np.zeros(3), 0.0)
    assert ffs._ik_near(nan, ffs.q_neutral) is None
    ffs.start_at(nan)
    assert np.allclose(ffs.limiter.q, ffs.q_neutral)
    fr = ffs.step(MotionCommand(np.array([0.05, 0.0, 0.0]), np.zeros(3), 0.0))
    assert np.isfinite(fr.f_B_mps2).all() and np.isfinite(fr.pose).all()


def test_a_far_first_command_starts_the_run_on_the_envelopes_path(ffs):
    """A first command far outside the envelope: the run starts at rest where the envelope's
    path toward it ends, not at neutral (the projection from neutral alone stalls)."""
    far = MotionCommand(np.array([3.0, 2.0, 1.0]), np.radians([40.0, 30.0, 60.0]), 0.0)
    ffs.start_at(far)
    p_sim, _ = ffs.eye_pose(ffs.limiter.q)
    assert float(np.linalg.norm(p_sim)) > 0.3
    assert np.all(ffs.limiter.v == 0.0)


def test_a_rail_share_on_the_hexapod_is_its_own_x_not_a_saturation(ffs):
    """A preset written for a platform with a rail (its command says how much of x the rail
    takes) on the hexapod: all of x is the platform's, and only a real change is counted."""
    cmd = MotionCommand(np.array([0.10, 0.0, 0.0]), np.zeros(3), 0.08)
    limited, changed = ffs.limit_command(cmd)
    assert limited.pos_I_m[0] == pytest.approx(0.10, abs=1e-12) and limited.rail_m == 0.0
    assert not changed
    far = MotionCommand(np.array([3.0, 0.0, 0.0]), np.zeros(3), 2.5)
    assert ffs.limit_command(far)[1]  # beyond its margin: clipped, counted


def test_an_actuator_that_cannot_cover_its_stroke_is_named(tmp_path):
    from cosim.config import ConfigError

    text = (load_platform("ffs").folder / "platform.yaml").read_text()
    folder = tmp_path / "ffs2"
    folder.mkdir()
    bad = text.replace("name: ffs\n", "name: ffs2\n").replace("stroke_m: 1.524", "stroke_m: 2.5")
    (folder / "platform.yaml").write_text(bad)
    with pytest.raises(ConfigError, match=r"ffs2/platform.yaml: actuator: min_length_m: 2.2 must"):
        load_platform(folder)


def test_every_planned_target_keeps_the_stroke_margin_and_the_joint_angles(ffs):
    """Seeded random commands (±2 m, ±0.8 rad, each held 20–120 frames, about 1 200 frames):
    the envelope plans its targets step by step, not only at the command, and every step
    keeps each leg 5 cm from both ends of its stroke and each leg joint within 40°."""
    act = ffs.spec.actuator
    lo, hi = ffs.lower + act.stroke_margin_m - 1e-9, ffs.upper - act.stroke_margin_m + 1e-9
    angle_max = math.radians(min(act.base_joint_max_deg, act.upper_joint_max_deg)) + 1e-9
    rng = np.random.default_rng(1)
    frames = 0
    for _ in range(3):
        ffs.reset(ffs.q_neutral)
        for _ in range(6):
            cmd = MotionCommand(rng.uniform(-2, 2, 3), rng.uniform(-0.8, 0.8, 3), 0.0)
            for _ in range(int(rng.integers(20, 120))):
                ffs.step(cmd)
                frames += 1
                target = ffs.q_last_target
                assert np.all(target >= lo) and np.all(target <= hi), frames
                p, R = ffs.pose_of(target)
                assert max(a.max() for a in ffs.geo.joint_angles(p, R)) <= angle_max, frames
    assert frames > 900


def test_the_compiled_kinematics_compute_the_formulas():
    """Legs |p + R·u_i − b_i| and leg-joint angles as numpy computes them from the formulas, on
    random poses; the forward kinematics refuses legs no pose has (too short to meet, NaN)."""
    geo = Stewart(load_platform("ffs"))
    rng = np.random.default_rng(5)
    for _ in range(200):
        p = geo.neutral_p + rng.uniform(-0.4, 0.4, 3)
        R = rot_z(rng.uniform(-0.4, 0.4)) @ rot_y(rng.uniform(-0.3, 0.3)) @ rot_x(0.3)
        d = p + geo.upper @ R.T - geo.base
        assert np.allclose(geo.legs(p, R), np.linalg.norm(d, axis=1), rtol=0, atol=1e-12)
        n = d / np.linalg.norm(d, axis=1)[:, None]
        cos_base = np.einsum("ij,ij->i", n, geo.dir_neutral)
        cos_upper = np.einsum("ij,ij->i", n @ R, geo.dir_neutral)
        base, upper = geo.joint_angles(p, R)
        assert np.allclose(np.cos(base), cos_base, rtol=0, atol=1e-12)
        assert np.allclose(np.cos(upper), cos_upper, rtol=0, atol=1e-12)
    for legs in (np.full(6, 0.1 * geo.l_min), np.full(6, np.nan)):
        with pytest.raises(ValueError, match="did not converge"):
            geo.pose(legs, geo.neutral_p, geo.neutral_R)


def test_legs_far_apart_are_skipped_without_changing_any_answer(ffs):
    """contact() skips two legs whose axes are far apart; on random poses, inside the envelope
    and far outside it (legs crossing, the cab on them), it answers exactly what querying every
    pair answers, and the segment distance it skips by is the sampled one."""
    import pybullet as pb

    from cosim.platforms.stewart_kernel import segment_distance

    model: HexapodBullet = ffs.bullet.model
    geo = ffs.geo
    rng = np.random.default_rng(7)
    skipped = collided = 0
    for k in range(150):
        wide = 0.3 if k < 75 else 1.5  # the second half mostly outside the envelope
        p = geo.neutral_p + rng.uniform(-wide, wide, 3)
        R = rot_z(rng.uniform(-wide, wide)) @ rot_y(rng.uniform(-wide, wide) / 2) @ rot_x(0.2)
        model.place(p, R, geo.legs(p, R))
        best, nearest = model.query_m, ""
        for a, b, name in model.pairs:
            for pt in pb.getClosestPoints(a, b, model.query_m, physicsClientId=model.cid):
                if pt[8] < best:
                    best, nearest = pt[8], name
        assert model.contact() == Contact(best < 0.0, float(best), nearest, (float(best),))
        collided += int(best < 0.0)
        skipped += int(model._far_leg_pairs(geo.base, model._tops, model._far_m).sum())
        tops = p + geo.upper @ R.T
        i, j = rng.choice(6, 2, replace=False)
        sampled = _segment_distance(geo.base[i], tops[i], geo.base[j], tops[j])
        exact = segment_distance(geo.base[i], tops[i], geo.base[j], tops[j])
        assert exact <= sampled + 1e-12 and sampled - exact < 0.01
    assert skipped > 150 * 5  # most poses skip the far pairs (9 of 15 at neutral)
    assert collided >= 5  # and some of the wide poses collide (8 with this seed)


def test_the_pose_bound_and_the_segment_distance_against_their_definitions():
    """pose_move is |Δp| + reach·θ with θ the angle of R_aᵀR_b (rotation_log's, on random pairs,
    small and large, near a half turn too); segment_distance on segments whose distance is known:
    parallel, crossing, skew, and one a point."""
    from cosim.platforms.stewart_kernel import pose_move, segment_distance

    rng = np.random.default_rng(3)
    for k in range(200):
        p_a, p_b = rng.normal(size=3), rng.normal(size=3)
        R_a = rot_z(rng.uniform(-3, 3)) @ rot_y(rng.uniform(-1.5, 1.5)) @ rot_x(rng.uniform(-3, 3))
        turn = [1e-7, 0.3, 3.1][k % 3]
        axis = rng.normal(size=3)
        w = turn * axis / np.linalg.norm(axis)
        R_b = _expm(w) @ R_a
        want = float(np.linalg.norm(p_b - p_a)) + 2.5 * turn
        assert pose_move(p_a, R_a, p_b, R_b, 2.5) == pytest.approx(want, rel=1e-9, abs=1e-12)
        assert float(np.linalg.norm(rotation_log(R_a.T @ R_b))) == pytest.approx(turn, rel=1e-6)
    x, y, z = np.eye(3)
    o = np.zeros(3)
    cases = [
        (o, x, y, y + x, 1.0),  # parallel, side by side
        (o, x, 2 * x, 3 * x, 1.0),  # on one line, a gap of 1
        (-x, x, -y, y, 0.0),  # crossing
        (-x, x, z - y, z + y, 1.0),  # skew, 1 apart
        (o, x, 0.5 * x + 2 * y, 0.5 * x + 2 * y, 2.0),  # the second a point
        (o, o, z, z, 1.0),  # both points
    ]
    for p1, q1, p2, q2, d in cases:
        assert segment_distance(p1, q1, p2, q2) == pytest.approx(d, abs=1e-12)
        assert segment_distance(p2, q2, p1, q1) == pytest.approx(d, abs=1e-12)


def _expm(w: np.ndarray) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    return Rotation.from_rotvec(w).as_matrix()


@pytest.mark.parametrize("on_collision", ["continue", "halt"])
def test_the_clearance_is_queried_only_where_its_bound_could_matter(on_collision):
    """Random commands inside and outside the envelope, a 25° roll and a slow surge and
    pitch, through the envelope (and the protection), with and without the clearance bound:
    every frame the same to the bit but the clearance, the same least clearance and margin
    count; between queries the logged clearance is a lower bound of PyBullet's; fewer than
    80 % of the frames query. (The arm's test drives into contact.)"""
    spec = load_platform("ffs")
    every = dataclasses.replace(
        spec, safety=dataclasses.replace(spec.safety, clearance_every_frame=True)
    )
    roll = MotionCommand(np.zeros(3), np.radians([25.0, 0.0, 0.0]), 0.0)
    got = []
    for s in (spec, every):
        p = build_platform(s, DT, on_collision=on_collision)
        p.start_at(MotionCommand(np.zeros(3), np.zeros(3), 0.0))
        rng = np.random.default_rng(3)
        seq = [_random_command(rng, p.box, 1.3) for _ in range(5)] + [roll]
        frames = [p.step(c) for c in seq for _ in range(120)]  # each held for 1 s
        for k in range(1200):  # then a slow surge and pitch, as a flight asks for
            w = 2 * math.pi * k * DT
            c = MotionCommand(
                np.array([0.3 * math.sin(0.1 * w), 0.0, 0.0]),
                np.radians([0.0, 5.0 * math.sin(0.2 * w), 0.0]),
                0.0,
            )
            frames.append(p.step(c))
        got.append((frames, p.min_clearance[0], p.margin_frames, p.clearance_queries))
        p.close()
    (bounded, least_b, margin_b, queries), (exact, least_e, margin_e, _) = got
    assert all(same_but_clearance(a, b) for a, b in zip(bounded, exact))
    lower = np.array([f.clearance_m for f in bounded])
    true = np.array([f.clearance_m for f in exact])
    assert np.all(lower <= true)
    assert least_b == least_e == lower.min() and margin_b == margin_e
    assert queries < 0.8 * len(true)
