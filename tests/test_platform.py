"""The KR 1000 titan-class arm on its rail: URDF, kinematics, limits, collisions, felt motion."""

import dataclasses
import importlib.util
import json
import math
import re
import shutil

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from cosim.config import ConfigError
from cosim.frames import G0_MPS2
from cosim.platforms import load_platform
from cosim.platforms.felt import cockpit_R
from cosim.platforms.ik_kernel import eye_sim
from cosim.platforms.kinematics import Chain, urdf_to_sim_pose
from cosim.platforms.limiter import JointLimiter, _step_joints
from cosim.platforms.platform import Platform
from cosim.signals import MotionCommand
from tests.conftest import ROOT, same_but_clearance

DT = 1 / 120
SPEC_SERVO = load_platform("sivor")
# the kinematic tests drive ideal joints; the servo has its own test
SPEC = dataclasses.replace(
    SPEC_SERVO, pipeline=dataclasses.replace(SPEC_SERVO.pipeline, servo_bandwidth_hz=0.0)
)
CHAIN = Chain(SPEC)


@pytest.fixture(scope="module")
def platform():
    p = Platform(SPEC, DT, on_collision="continue")
    yield p
    p.close()


def cmd(pos=(0.0, 0.0, 0.0), euler=(0.0, 0.0, 0.0), rail=0.0):
    return MotionCommand(np.array(pos, float), np.array(euler, float), float(rail))


def test_committed_urdf_matches_the_platform_yaml():
    assert (SPEC.folder / SPEC.urdf).read_text() == _make_urdf().urdf(SPEC)


def _make_urdf():
    spec = importlib.util.spec_from_file_location("make_urdf", ROOT / "scripts" / "make_urdf.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _edited_sivor(tmp_path, old: str, new: str, rewrite_urdf: bool = False):
    """A copy of the shipped SIVOR folder with one edit of its platform.yaml."""
    folder = tmp_path / "sivor"
    shutil.copytree(SPEC.folder, folder)
    text = (folder / "platform.yaml").read_text()
    assert old in text
    (folder / "platform.yaml").write_text(text.replace(old, new))
    if rewrite_urdf:
        (folder / "sivor.urdf").write_text(_make_urdf().urdf(load_platform(folder)))
    return folder


@pytest.mark.parametrize(
    "old, new, needle",
    [
        ("a2_a3_m: 1.400", "a2_a3_m: 1.500", "the eye at joints"),
        ("wrist_flange_m: 0.372", "wrist_flange_m: 0.300", "the eye at joints"),
        ("eye_m: [0.85, 0.0, 0.30]", "eye_m: [0.85, 0.0, 0.40]", "the eye at joints"),
        ("size_m: [1.6, 1.1, 1.3]", "size_m: [1.8, 1.1, 1.3]", "cockpit box (1.6, 1.1, 1.3) m"),
        ("upper_deg: 17.5", "upper_deg: 30.0", "joint a2: limits [-2.26893, 0.305433]"),
        ("travel_m: 3.5 ", "travel_m: 3.0 ", "joint rail: limits [-3.5, 3.5]"),
    ],
)
def test_a_urdf_that_no_longer_matches_platform_yaml_is_refused(tmp_path, old, new, needle):
    folder = _edited_sivor(tmp_path, old, new)
    spec = load_platform(folder)
    with pytest.raises(ConfigError, match="sivor.urdf: does not match .*platform.yaml: ") as e:
        Platform(spec, DT).close()
    assert needle in str(e.value) and "make_urdf.py sivor" in str(e.value), e.value
    # written again from the edited platform.yaml, the same machine is accepted
    (folder / "sivor.urdf").write_text(_make_urdf().urdf(spec))
    Platform(load_platform(folder), DT).close()


def test_a_cockpit_box_moved_in_the_urdf_is_refused(tmp_path):
    """The clearance bound's levers hold for the box where make_urdf puts it: one moved by hand
    (here 0.4 m up) would leave them short, so it is refused."""
    folder = tmp_path / "sivor"
    shutil.copytree(SPEC.folder, folder)
    urdf = (folder / "sivor.urdf").read_text()
    old = '<collision><origin xyz="0.81 0 0"'
    assert urdf.count(old) == 1
    (folder / "sivor.urdf").write_text(urdf.replace(old, '<collision><origin xyz="0.81 0 0.4"'))
    with pytest.raises(ConfigError, match=r"cockpit box centred at \[0\.81, 0\.0, 0\.4\] m"):
        Platform(load_platform(folder), DT).close()


@pytest.mark.parametrize(
    "park, needle",
    [
        (
            "joints_deg: [0.0, -140.0, 110.0, 0.0, -20.0, 0.0]",
            "park: joints_deg[1]: -140 is beyond a2's",
        ),
        ("joints_deg: [0.0, -90.0, 110.0, 0.0, -20.0, 400.0]", "park: joints_deg[5]: 400"),
        ("rail_m: 4.0\n  joints_deg: [0.0, -90.0, 110.0, 0.0, -20.0, 0.0]", "park: rail_m: 4"),
    ],
)
def test_a_park_pose_beyond_the_limits_is_refused_naming_the_key(tmp_path, park, needle):
    folder = _edited_sivor(
        tmp_path,
        "rail_m: 0.0\n  joints_deg: [0.0, -90.0, 110.0, 0.0, -20.0, 0.0]",
        "rail_m: 0.0\n  " + park if not park.startswith("rail_m") else park,
    )
    with pytest.raises(ConfigError, match=re.escape(needle)) as e:
        load_platform(folder)
    assert str(folder / "platform.yaml") in str(e.value)


def test_a_park_pose_that_touches_the_rail_is_refused_before_anything_flies(tmp_path, cosim_cli):
    folder = _edited_sivor(
        tmp_path,
        "joints_deg: [0.0, -90.0, 110.0, 0.0, -20.0, 0.0]",
        "joints_deg: [0.0, -60.0, 110.0, 0.0, -20.0, 0.0]",
    )
    with pytest.raises(ConfigError, match="park: at the park pose the platform touches rail"):
        Platform(load_platform(folder), DT).close()
    argv = ["fly", "--platform", str(folder), "--mca", "baseline", "--duration", "1"]
    code, out, err = cosim_cli(*argv, "--out", "o")  # a new process: PyBullet's banner too
    assert code == 2 and err.count("\n") == 1 and "park:" in err, err  # (no PyBullet banner)
    assert not (tmp_path / "o" / "log.csv").exists()


def test_what_a_platform_remembers_per_process_follows_its_urdf_not_only_its_yaml(tmp_path):
    """The margins and the MPC box check are remembered by geometry: a copy whose URDF differs
    (the same platform.yaml) gets its own; a byte-identical copy shares the shipped one's."""
    from cosim.platforms.block import geometry_key

    same, edited = tmp_path / "same" / "sivor", tmp_path / "edited" / "sivor"
    for d in (same, edited):
        shutil.copytree(ROOT / "platforms" / "sivor", d)
    urdf = edited / SPEC.urdf
    urdf.write_text(urdf.read_text() + "<!-- a user's edit -->\n")
    keys = [geometry_key(load_platform(d)) for d in ("sivor", same, edited)]
    assert keys[0] == keys[1] != keys[2]
    assert geometry_key(load_platform("ffs"))  # a kind built from its YAML alone: no URDF read


def test_arm_dimensions_are_the_data_sheet():
    a = SPEC.arm
    assert (
        a.a2_height_m,
        a.a1_a2_offset_m,
        a.a2_a3_m,
        a.a3_offset_m,
        a.a3_wrist_m,
        a.wrist_flange_m,
    ) == (
        1.1,
        0.6,
        1.4,
        0.065,
        1.2,
        0.372,
    )
    # reach: A1 axis to flange, stretched forward
    q = np.zeros(7)
    fl = CHAIN.frames(q)["flange"].p
    assert math.hypot(
        fl[0], fl[2] - SPEC.rail.height_m - a.a2_height_m + a.a3_offset_m
    ) == pytest.approx(3.572, abs=1e-9)
    speeds = [j.speed_dps for j in SPEC.joints]
    assert speeds == [58.0, 50.0, 50.0, 60.0, 60.0, 84.0]


def test_fk_of_ik_reproduces_1000_random_reachable_poses():
    rng = np.random.default_rng(42)
    worst = 0.0
    for _ in range(1000):
        q = CHAIN.lower + (CHAIN.upper - CHAIN.lower) * rng.random(7)
        pose = CHAIN.eye(q)
        sol = CHAIN.ik(pose, q[0], q)
        assert sol is not None
        back = CHAIN.eye(sol)
        worst = max(worst, np.abs(back.p - pose.p).max(), np.abs(back.R - pose.R).max())
        # nearest-to-previous: starting from q itself gives q back (angles mod 2π)
        assert np.allclose((sol - q + math.pi) % (2 * math.pi) - math.pi, 0.0, atol=1e-7)
    assert worst < 1e-9


def test_the_compiled_eye_pose_is_the_chains_forward_kinematics():
    """eye_sim (the frame's eye pose, compiled) against Chain.eye and urdf_to_sim_pose in
    numpy, on 2 000 random joints over the whole range and past it (angles to ±2π): the same
    pose to 1e-12 m and 1e-14 (the two sum their products in other orders)."""
    rng = np.random.default_rng(11)
    neutral = np.array([3.1, -0.2, 2.3])
    p, R = np.empty(3), np.empty((3, 3))
    for i in range(2000):
        span = (CHAIN.upper - CHAIN.lower) * (1.0 if i % 2 else 2.0)
        q = CHAIN.lower + span * (rng.random(7) - (0.0 if i % 2 else 0.25))
        eye_sim(q, CHAIN.kernel_geometry, neutral, p, R)
        p_ref, R_ref = urdf_to_sim_pose(neutral, CHAIN.eye(q))
        assert np.abs(p - p_ref).max() < 1e-12 and np.abs(R - R_ref).max() < 1e-14, q


def test_ik_returns_up_to_eight_exact_solutions():
    rng = np.random.default_rng(3)
    counts = []
    for _ in range(300):
        q = CHAIN.lower + (CHAIN.upper - CHAIN.lower) * rng.random(7)
        pose = CHAIN.eye(q)
        sols = CHAIN.ik_all(pose, q[0])
        counts.append(len(sols))
        for s in sols:
            e = CHAIN.eye(s)
            assert np.abs(e.p - pose.p).max() < 1e-9 and np.abs(e.R - pose.R).max() < 1e-9
    # 8 where the wrist can be reached facing and reaching over the base, 4 where only facing
    assert set(counts) <= {4, 8} and 8 in counts and 4 in counts


def _same_branch(a: tuple[int, int, int], b: tuple[int, int, int]) -> bool:
    """The same configuration, a side within its dead band (0) matching either."""
    return all(x == y or x == 0 or y == 0 for x, y in zip(a, b))


def _nearest_of_all(pose, rail, prev, keep_branch, wrist_min, max_step):
    """`Chain.ik`'s documented choice, made here from every solution of `ik_all`."""
    lo, hi, w = CHAIN.lower, CHAIN.upper, (1.0, 1.0, 1.0, 1.0, 0.5, 1.0, 0.5)
    best, best_d = None, math.inf
    for q in CHAIN.ik_all(pose, rail):
        for i in (1, 4, 6):
            q[i] = prev[i] + ((q[i] - prev[i] + math.pi) % (2 * math.pi) - math.pi)
            q[i] -= 2 * math.pi if q[i] > hi[i] else 0.0
            q[i] += 2 * math.pi if q[i] < lo[i] else 0.0
        if any(q[i] < lo[i] - 1e-12 or q[i] > hi[i] + 1e-12 for i in range(7)):
            continue
        if abs(q[5]) < wrist_min or any(abs(q[i] - prev[i]) > max_step for i in range(1, 7)):
            continue
        if keep_branch and not _same_branch(CHAIN.branch(q), CHAIN.branch(prev)):
            continue
        d = sum(w[i] * (q[i] - prev[i]) ** 2 for i in range(7))
        if d < best_d:
            best, best_d = q, d
    return best


def test_the_compiled_ik_chooses_the_nearest_of_every_solution():
    """The compiled IK (which does not build the solutions certainly on another branch) gives
    the solution `ik_all` and the documented choice give, to 1e-9 rad, and none exactly when
    there is none; poses near the singularities too, where a side is within the dead band,
    and previous joints near and far."""
    rng = np.random.default_rng(11)
    found = 0
    for k in range(3000):
        q = CHAIN.lower + (CHAIN.upper - CHAIN.lower) * rng.random(7)
        if k % 3 == 1:  # wrist near its singularity: A5 within the dead band or at its edge
            q[5] = rng.choice([-1, 1]) * rng.uniform(0.0, 0.06)
        if k % 3 == 2:  # elbow near stretched: A3 near e_delta, sin(phi) near the dead band
            q[3] = CHAIN.e_delta + rng.choice([-1, 1]) * rng.uniform(0.0, 0.06)
        near = q + rng.normal(0.0, 0.05, 7)
        prev = near if k % 2 else CHAIN.lower + (CHAIN.upper - CHAIN.lower) * rng.random(7)
        pose = CHAIN.eye(q)
        args = (bool(k % 5), (0.0, 0.05)[k % 2], 0.05 if k % 3 == 0 else math.inf)
        got = CHAIN.ik(pose, q[0], prev, *args)
        want = _nearest_of_all(pose, q[0], prev, *args)
        assert (got is None) == (want is None), k
        if want is not None:
            found += 1
            assert np.abs(got - np.array(want)).max() < 1e-9, k
    assert found > 1000


def test_the_compiled_bisection_is_the_blocks_to_the_bit(platform):
    """The arm's compiled bisection onto the envelope's boundary (`Platform._farthest`) gives
    the command and joints the platform block's interpreted one gives, exactly: from reachable
    commands toward commands far outside, for the IK and for the unclipped path's `_inside`
    (within a frame's step of the last target), found and not found."""
    from cosim.platforms.block import PlatformBlock

    rng = np.random.default_rng(5)
    found = {"ik": 0, "inside": 0}
    q0 = platform.q_neutral.copy()
    for k in range(400):
        a = cmd(rng.normal(0, 0.3, 3), rng.normal(0, 0.15, 3), rng.normal(0, 0.5))
        b = cmd(rng.normal(0, 2.0, 3), rng.normal(0, 1.0, 3), rng.normal(0, 3.0))
        q_prev = platform.solve(a, q0)
        if q_prev is None:
            continue
        platform.q_last_target = q_prev + rng.normal(0, 0.01, 7)
        for kind, joints in (("ik", None), ("inside", platform._inside)):
            got_c, got_q = platform._farthest(a, b, q_prev, joints)
            want_c, want_q = PlatformBlock._farthest(platform, a, b, q_prev, joints)
            assert (got_q is None) == (want_q is None), (k, kind)
            if want_q is not None:
                found[kind] += 1
                assert got_q.tolist() == want_q.tolist(), (k, kind)
                assert list(got_c.pos_I_m) == list(want_c.pos_I_m), (k, kind)
                assert list(got_c.euler_rad) == list(want_c.euler_rad), (k, kind)
                assert got_c.rail_m == want_c.rail_m, (k, kind)
            else:
                assert got_c is a
    platform.reset(q0)
    assert found["ik"] > 100 and found["inside"] > 10, found


def test_fk_matches_pybullet_link_states(platform):
    rng = np.random.default_rng(7)
    for _ in range(200):
        q = CHAIN.lower + (CHAIN.upper - CHAIN.lower) * rng.random(7)
        platform.bullet.set_joints(q)
        frames = CHAIN.frames(q)
        for link, key in (("eye", "eye"), ("link5", "a5"), ("link3", "a3"), ("cockpit", "cockpit")):
            p, R = platform.bullet.link_pose(link)
            assert np.abs(p - frames[key].p).max() < 1e-6, link
            assert np.abs(R - frames[key].R).max() < 1e-6, link


def _hold(platform, c, seconds):
    platform.reset(platform.q_neutral)
    out = [platform.step(c) for _ in range(int(seconds / DT))]
    return out


@pytest.mark.parametrize("theta_deg", [-15.0, 10.0, 20.0])  # inside the soft clip's linear range
def test_tilted_cockpit_held_still_feels_g_sin_theta(platform, theta_deg):
    th = math.radians(theta_deg)
    out = _hold(platform, cmd(euler=(0.0, th, 0.0)), 6.0)
    np.testing.assert_allclose(
        out[-1].f_B_mps2, [G0_MPS2 * math.sin(th), 0.0, -G0_MPS2 * math.cos(th)], atol=1e-6
    )
    np.testing.assert_allclose(out[-1].omega_B_rps, 0.0, atol=1e-9)


def test_rail_acceleration_at_neutral_is_felt_as_f_x(platform):
    platform.reset(platform.q_neutral)
    a = 1.0
    felt, q = [], []
    for k in range(1, 180):
        x = 0.5 * a * (k * DT) ** 2
        fr = platform.step(cmd(pos=(x, 0.0, 0.0), rail=x))
        felt.append(fr.f_B_mps2)
        q.append(fr.q)
    felt, q = np.array(felt), np.array(q)
    # after the first frames (the limiter's own jerk onset), the rail carries it exactly
    np.testing.assert_allclose(felt[30:, 0], a, atol=1e-6)
    np.testing.assert_allclose(felt[30:, 2], -G0_MPS2, atol=1e-6)
    assert np.ptp(q[:, 1:], axis=0).max() < 1e-9  # the arm did not move: the rail took it


def test_cockpit_driven_into_the_arm_is_a_collision_with_negative_clearance(platform):
    # A5 folds the cockpit's back into the forearm (the rest of the arm at neutral)
    q = platform.q_neutral.copy()
    q[5] = math.radians(-112.0)
    platform.bullet.set_joints(q)
    c = platform.bullet.contact()
    assert c.colliding and c.clearance_m < 0.0 and c.nearest in ("link3", "link4")
    q[5] = math.radians(-80.0)
    platform.bullet.set_joints(q)
    c = platform.bullet.contact()
    assert not c.colliding and c.clearance_m > 0.1


@pytest.fixture(scope="module")
def raw_platform():
    """Without the workspace limiter, so a command can drive the cockpit into things."""
    p = Platform(SPEC, DT, on_collision="continue", limit_workspace=False)
    yield p
    p.close()


def test_cockpit_driven_into_the_floor_is_a_collision(raw_platform):
    platform = raw_platform
    out = _hold(platform, cmd(pos=(0.0, 0.0, 1.4)), 6.0)  # z is down in the simulator frame
    assert any(f.collision for f in out)
    assert min(f.clearance_m for f in out) < 0.0


def test_neutral_pose_is_clear_by_its_documented_margin(platform):
    platform.bullet.set_joints(platform.q_neutral)
    c = platform.bullet.contact()
    assert not c.colliding and c.clearance_m >= SPEC.neutral.clearance_m
    eye = CHAIN.eye(platform.q_neutral)
    np.testing.assert_allclose(eye.p, SPEC.neutral.eye_m, atol=1e-12)
    np.testing.assert_allclose(eye.R, np.eye(3), atol=1e-12)  # upright


def _without_protection(spec):
    return dataclasses.replace(spec, safety=dataclasses.replace(spec.safety, protection_margin_m=0))


def test_halt_on_collision_brakes_within_limits_and_stays():
    """Without the protection margin the halt comes at contact: that frame's move undone."""
    p = Platform(_without_protection(SPEC), DT, on_collision="halt", limit_workspace=False)
    try:
        out = _hold(p, cmd(pos=(0.0, 0.0, 3.0)), 8.0)  # down into the rail bed
        first = next(i for i, f in enumerate(out) if f.collision)
        assert out[first].halted
        q = np.array([f.q for f in out])
        v = np.diff(q, axis=0) / DT
        assert np.all(np.abs(np.diff(v, axis=0)) / DT <= CHAIN.amax * (1 + 1e-9))
        assert np.allclose(q[-1], q[-2])  # at rest
    finally:
        p.close()


def test_unreachable_pose_gives_the_nearest_feasible_one_and_counts_saturation(platform):
    tilt = math.radians(10.0)
    out = _hold(platform, cmd(pos=(0.0, 0.0, -5.0), euler=(0.0, tilt, 0.0)), 6.0)  # 5 m up
    assert all(f.saturated for f in out)
    eye = CHAIN.eye(out[-1].q)
    up = eye.p[2] - SPEC.neutral.eye_m[2]
    # it went up to the workspace limiter's bound on that axis, keeping the commanded attitude
    assert up == pytest.approx(0.9 * platform.box["-z"], rel=0.02)
    np.testing.assert_allclose(
        out[-1].f_B_mps2, [G0_MPS2 * math.sin(tilt), 0.0, -G0_MPS2 * math.cos(tilt)], atol=1e-6
    )
    assert not any(f.collision for f in out)


def test_workspace_limiter_is_smooth_across_its_bound(platform):
    # a ramp through the x bound: the limited command keeps a continuous slope
    xs = np.linspace(0.0, 3.0, 3001)
    lim = np.array([platform.limit_command(cmd(pos=(x, 0.0, 0.0)))[0].pos_I_m[0] for x in xs])
    slope = np.diff(lim) / np.diff(xs)
    assert np.all(np.abs(np.diff(slope)) < 0.01)
    assert lim.max() <= 0.9 * platform.box["+x"] + 1e-12
    np.testing.assert_allclose(lim[xs < 0.5], xs[xs < 0.5])  # untouched well inside


def test_park_to_neutral_is_smooth_and_within_limits(platform):
    info = platform.park_to(cmd(euler=(0.0, math.radians(2.0), 0.0)))
    assert info["peak_speed_ratio"] <= 1.0 and info["peak_accel_ratio"] <= 1.0
    assert info["collisions"] == 0
    traj = info["trajectory"]
    np.testing.assert_allclose(traj[0], platform.q_park)
    v = np.diff(traj, axis=0) / DT
    assert np.abs(v[0]).max() < 1e-3 and np.abs(v[-1]).max() < 1e-3  # starts and ends at rest


def test_nan_command_never_reaches_the_joints(platform):
    platform.reset(platform.q_neutral)
    platform.step(cmd(pos=(0.1, 0.0, 0.0)))
    fr = platform.step(cmd(pos=(float("nan"), 0.0, 0.0)))
    assert np.all(np.isfinite(fr.q)) and platform.nan_commands >= 1


def _check_limits(qs, lower, upper, vmax, amax):
    q = np.array(qs)
    assert np.all(q >= lower - 1e-12) and np.all(q <= upper + 1e-12)
    v = np.diff(q, axis=0) / DT
    assert np.all(np.abs(v) <= vmax * (1 + 1e-9) + 1e-12)
    a = np.diff(v, axis=0) / DT
    assert np.all(np.abs(a) <= amax * (1 + 1e-6) + 1e-9)


def _joint_targets(max_frames: int):
    """Sequences of 7 joint targets, within ±10 and NaN."""
    joint = st.one_of(st.floats(-10, 10), st.just(float("nan")))
    return st.lists(st.lists(joint, min_size=7, max_size=7), min_size=2, max_size=max_frames)


@settings(max_examples=200, deadline=None)
@given(_joint_targets(60))
def test_limiter_never_exceeds_position_speed_or_acceleration(targets):
    ch = CHAIN
    lim = JointLimiter(ch.lower, ch.upper, ch.vmax, ch.amax, DT)
    lim.reset((ch.lower + ch.upper) / 2)
    qs = [lim.q.copy()]
    for t in targets:
        for _ in range(5):
            qs.append(lim.step(np.array(t)).copy())
    _check_limits(qs, ch.lower, ch.upper, ch.vmax, ch.amax)


@settings(max_examples=100, deadline=None)
@given(_joint_targets(30))
def test_the_compiled_limiter_is_its_source_run_by_the_interpreter(targets):
    """The limiter's step (numba) against the same function run by the interpreter, to the bit:
    no reassociation, no fused operation, the same clamps on ties and NaN targets."""
    ch = CHAIN
    lim = JointLimiter(ch.lower, ch.upper, ch.vmax, ch.amax, DT)
    lim.reset((ch.lower + ch.upper) / 2)
    q, v, last = lim.q.copy(), lim.v.copy(), lim.last_target.copy()
    for t in targets:
        for _ in range(5):
            got = lim.step(np.array(t))
            out = [np.empty(7) for _ in range(3)]
            _step_joints.py_func(np.array(t), q, v, last, lim._limits, DT, *out)
            q, v, last = out
            assert np.array_equal(got, q) and np.array_equal(lim.v, v)
            assert np.array_equal(lim.last_target, last)
    with pytest.raises(ValueError, match="7 joints given"):
        lim.step(np.zeros(6))  # the kernel would read past the targets


@settings(
    max_examples=25, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(
    st.lists(
        st.tuples(
            st.lists(st.floats(-3, 3), min_size=3, max_size=3),
            st.lists(st.floats(-1.5, 1.5), min_size=3, max_size=3),
            st.floats(-5, 5),
        ),
        min_size=1,
        max_size=8,
    )
)
def test_random_commands_never_drive_a_joint_past_its_limits(platform, seq):
    platform.reset(platform.q_neutral)
    qs = [platform.q_neutral]
    for pos, eul, rail in seq:
        c = cmd(pos, eul, rail)
        for _ in range(6):
            qs.append(platform.step(c).q)
    _check_limits(qs, CHAIN.lower, CHAIN.upper, CHAIN.vmax, CHAIN.amax)


def test_servo_lags_the_commanded_joints_and_stays_within_limits():
    p = Platform(SPEC_SERVO, DT, on_collision="continue")
    try:
        p.reset(p.q_neutral)
        out = [p.step(cmd(euler=(0.0, math.radians(10.0), 0.0))) for _ in range(int(3 / DT))]
        q = np.array([f.q for f in out])
        cmd_q = p.limiter.q
        # it lags early on, and arrives: a 6 Hz critically damped servo settles in well under 1 s
        ideal = Platform(SPEC, DT, on_collision="continue")
        ideal.reset(ideal.q_neutral)
        q_ideal = np.array(
            [ideal.step(cmd(euler=(0.0, math.radians(10.0), 0.0))).q for _ in range(int(3 / DT))]
        )
        ideal.close()
        assert np.abs(q[20] - q_ideal[20]).max() > 1e-3
        np.testing.assert_allclose(q[-1], cmd_q, atol=1e-6)
        _check_limits(q, CHAIN.lower, CHAIN.upper, CHAIN.vmax, CHAIN.amax)
    finally:
        p.close()


def test_the_arm_implements_every_member_of_the_platform_protocol():
    """Jobs use only the MotionPlatform protocol: the arm must have all of it (a member a job
    calls and the arm lacks would fail only at that job's run)."""
    from cosim.platforms import MotionPlatform

    p = Platform(SPEC, DT, on_collision="continue")
    try:
        members = [n for n in vars(MotionPlatform) if not n.startswith("_")]
        members += list(MotionPlatform.__annotations__)
        assert {"step", "come_home", "wrap_part", "open_gui", "extra_columns"} <= set(members)
        for name in members:
            assert hasattr(p, name), name
        # every part named can be wrapped, and each is called when the platform steps
        calls = {name: 0 for name in p.parts}

        def counting(name):
            def wrap(fn):
                def counted(*a, **k):
                    calls[name] += 1
                    return fn(*a, **k)

                return counted

            return wrap

        for name in p.parts:
            p.wrap_part(name, counting(name))
        p.park_to(cmd())
        calls = dict.fromkeys(calls, 0)
        fr = p.step(cmd(pos=(0.05, 0.0, 0.0)))
        # each once; PyBullet's twice more at least (where the target is and where braking
        # from here would end are queried when the clearance bound cannot clear them)
        assert set(calls) == set(p.parts) and all(n >= 1 for n in calls.values())
        assert calls["workspace limiter + IK"] == 1 and calls["felt motion"] == 1
        assert [n for n, _ in p.extra_columns] == ["rail_m"]
        assert dict(p.extra_columns)["rail_m"](fr) == fr.q[0]
        # home: to rest at neutral, then parked, within the limits
        home = p.come_home(fr.q)
        assert home["parked"] and home["reached_neutral"]
        # the way to park checked pose by pose, as the way from park is
        assert home["park_collisions"] == 0 and home["park_poses_checked"] >= 60
        assert home["park_min_clearance_m"] > 0.0
        assert home["peak_speed_ratio"] <= 1 + 1e-6 and home["peak_accel_ratio"] <= 1 + 1e-6
    finally:
        p.close()


@pytest.mark.parametrize(
    "toward",
    [
        cmd(pos=(0.0, 0.0, 3.0)),  # down into the rail bed
        cmd(pos=(0.0, 0.0, 2.0), euler=(0.0, math.radians(30.0), 0.0)),
        cmd(pos=(0.0, 2.0, 2.0)),  # sideways and down
        cmd(pos=(0.0, 0.0, 1.4), euler=(0.0, math.radians(-60.0), 0.0)),
    ],
)
def test_protection_stops_the_cockpit_before_contact(toward):
    """Unclipped commands into an obstacle, the joints at the speeds that gives: the
    protection halts once braking would end inside its margin, and the cockpit comes to rest
    without touching (the same commands collide without it: the halt test above)."""
    p = Platform(SPEC, DT, on_collision="halt", limit_workspace=False)
    exact = Platform(_every_frame(SPEC), DT, on_collision="halt", limit_workspace=False)
    try:
        out = _hold(p, toward, 8.0)
        # the clearance measured every frame: the same halt on the same frame, the same motion
        assert all(same_but_clearance(a, b) for a, b in zip(out, _hold(exact, toward, 8.0)))
        assert p.protection_halts == 1 and out[-1].halted
        assert not any(f.collision for f in out)
        assert min(f.clearance_m for f in out) >= 0.0
        q = np.array([f.q for f in out])
        assert np.allclose(q[-1], q[-2])  # at rest
        assert p.limit_violations == 0
        # it was moving fast when it had to stop: the case protection is for
        v = np.abs(np.diff(q, axis=0)) / DT
        assert (v / CHAIN.vmax).max() > 0.3
    finally:
        p.close()
        exact.close()
    free = Platform(_without_protection(SPEC), DT, on_collision="continue", limit_workspace=False)
    try:
        assert any(f.collision for f in _hold(free, toward, 8.0))
    finally:
        free.close()


def test_the_pose_follows_the_limited_command_on_the_way_and_at_the_end(platform):
    platform.reset(platform.q_neutral)
    assert platform.step(cmd()).pose == pytest.approx((0.0,) * 6, abs=1e-9)
    before = platform.tracking_frames
    target = cmd(pos=(0.2, 0.0, 0.0), euler=(0.0, math.radians(5.0), 0.0))
    out = [platform.step(target) for _ in range(int(4.0 / DT))]
    assert platform.tracking_frames == before  # the joints are on every target the way there
    last = out[-1]
    lim = [*last.lim.pos_I_m, *last.lim.euler_rad]
    assert last.pose == pytest.approx(lim, abs=1e-6)
    assert last.lim.pos_I_m[0] == pytest.approx(0.2, abs=1e-9)


def test_no_joint_chases_another_copy_of_the_wrist_near_its_singularity(platform):
    """A pitch sweep that takes the wrist (A5) toward 0, with some yaw and roll: the target
    stays on the joints' own configuration (never a copy ~180° away), so no joint sweeps
    more than 180° in any 5 s and the cockpit stays within 30° of the limited command."""
    platform.reset(platform.q_neutral)
    n = int(20.0 / DT)
    out = []
    for k in range(n):
        s = math.sin(math.pi * k / n)
        c = cmd(euler=(math.radians(10.0) * s, math.radians(-45.0) * s, math.radians(20.0) * s))
        out.append(platform.step(c))
    q = np.array([f.q for f in out])
    w = int(5.0 / DT)
    sweep = max(np.abs(q[k + w, 1:] - q[k, 1:]).max() for k in range(0, n - w, 30))
    assert math.degrees(sweep) < 180.0
    for f in out:
        Rc = cockpit_R(f.lim.euler_rad)
        Rp = cockpit_R(np.array(f.pose[3:]))
        angle = math.degrees(math.acos(max(-1.0, min(1.0, (np.trace(Rc.T @ Rp) - 1) / 2))))
        assert angle < 30.0


_NUM = st.one_of(st.floats(-4, 4), st.just(float("nan")))


# sequences of commands, each held for a number of frames
_HELD_COMMANDS = st.lists(
    st.tuples(
        st.lists(_NUM, min_size=3, max_size=3),  # m, far outside the envelope too
        st.lists(st.one_of(st.floats(-2, 2), st.just(float("nan"))), min_size=3, max_size=3),
        _NUM,
        st.integers(10, 120),  # frames the command is held
    ),
    min_size=1,
    max_size=6,
)


@pytest.fixture(scope="module")
def protected():
    """The shipped SIVOR (servo included), halting by its protection margin."""
    p = Platform(SPEC_SERVO, DT, on_collision="halt")
    yield p
    p.close()


@settings(
    max_examples=25, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(_HELD_COMMANDS)
def test_random_commands_never_touch_and_never_break_a_limit(protected, seq):
    """Commands inside and far outside the envelope, NaN included: no frame in contact, the
    cockpit never closer to an obstacle than zero, no joint past a limit (the invariants
    counted every frame), whether or not the protection had to halt."""
    p = protected
    p.reset(p.q_neutral)
    violations, out = p.limit_violations, []
    for pos, eul, rail, frames in seq:
        c = cmd(pos, eul, rail)
        out += [p.step(c) for _ in range(frames)]
    assert not any(f.collision for f in out)
    assert min(f.clearance_m for f in out) >= 0.0
    assert p.limit_violations == violations


@settings(
    max_examples=25, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(_HELD_COMMANDS)
def test_the_joints_take_every_target_the_envelope_gives_exactly(platform, seq):
    """Commands inside and far outside the envelope, NaN included, switched without warning:
    every target is a step the joints can take (speed, acceleration, braking before their
    limits), so the joints are on it every frame and the pose is the limited command (ideal
    joints: no servo); no target is closer than the envelope's clearance to an obstacle, and
    none is off track."""
    p = platform
    p.reset(p.q_neutral)
    off = p.tracking_frames
    elbow = p.chain.branch(p.q_neutral)[1]
    for pos, eul, rail, frames in seq:
        c = cmd(pos, eul, rail)
        for _ in range(frames):
            f = p.step(c)
            assert f.q == pytest.approx(p.q_last_target, abs=1e-9)
            assert p.chain.branch(f.q)[1] == elbow  # never across the stretched elbow
            assert abs(f.q[5]) >= p.wrist_min - 1e-9  # the wrist off its singularity
            lim = [*f.lim.pos_I_m, *f.lim.euler_rad]
            assert f.pose[:3] == pytest.approx(lim[:3], abs=1e-6)
            assert f.clearance_m >= p.envelope_m - 1e-6
    assert p.tracking_frames == off
    assert p.limit_violations == 0


# commands far outside the envelope (m, rad, rail m, frames held) that once took the elbow
# through its stretched pose, after which no pose on the way back to neutral had joints
_ACROSS_THE_ELBOW = [
    ((-1.7, -1.07, 0.25), (-0.4, -0.6, 1.9), -2.64, 171),
    ((-2.77, -2.45, -1.74), (1.97, 0.91, 1.47), -3.6, 158),
    ((1.09, -0.36, -0.5), (0.83, -0.77, 0.05), -1.91, 180),
]


def test_the_elbow_stays_on_the_neutrals_side_and_the_platform_comes_back(platform):
    """A3's range ends 5° short of the stretched elbow on the neutral's side, so commands that
    pull the arm out and around never take the elbow across (the arm's other configuration,
    from which A2 at its limit left no way back): the joints stay on the neutral's elbow side
    and, commanded to neutral, are there (2 cm, 2°) within 10 s."""
    p = platform
    lo, hi = p.a3_range
    assert lo == pytest.approx(p.chain.e_delta + math.radians(5.0), abs=1e-12)
    assert p.q_neutral[3] > lo
    p.reset(p.q_neutral)
    elbow = p.chain.branch(p.q_neutral)[1]
    a3 = []
    for pos, eul, rail, frames in _ACROSS_THE_ELBOW:
        for _ in range(frames):
            f = p.step(cmd(pos, eul, rail))
            assert p.chain.branch(f.q)[1] == elbow
            a3.append(f.q[3])
    assert min(a3) < lo + math.radians(1.0)  # the commands do press the elbow to its end
    for _ in range(int(10.0 / DT)):
        f = p.step(cmd())
    assert max(abs(x) for x in f.pose[:3]) < 0.02
    assert max(abs(x) for x in f.pose[3:]) < math.radians(2.0)


# commands far outside the envelope after which the way back to neutral along the command's
# own path crosses the wrist's margin around its singularity (A4 half a turn from neutral's)
_AROUND_THE_WRIST = [
    ((-1.36, 2.63, -2.85), (-1.26, -1.03, 0.93), 0.21, 234),
    ((-1.66, 1.54, -2.3), (-1.01, 1.23, -0.2), 3.01, 127),
    ((0.61, 1.74, -1.88), (-0.74, -0.49, -0.02), -0.22, 215),
    ((-1.96, 2.11, 2.33), (-1.7, -1.96, -0.83), -0.79, 202),
    ((2.82, -2.57, 1.69), (-0.1, -1.48, -0.54), -0.95, 30),
    ((-1.23, -0.48, 2.77), (-0.16, 1.8, -1.88), -3.47, 81),
]


def test_a_held_projection_goes_the_joints_way_to_the_command(platform):
    """Where the envelope's projection holds still for 0.5 s with its command elsewhere (the way
    along the command's path blocked by the wrist's margin), the target goes the joints' way to
    the command's own joints, counted (`joint_space_frames`), every frame still a step the
    joints take exactly, clear by the envelope's clearance, the wrist off its singularity: the
    platform comes back to neutral, where without it it stays 0.7 m away."""
    p = platform
    held_limit = p._held_limit

    def home_error(limit):
        p._held_limit = limit
        p.reset(p.q_neutral)
        for pos, eul, rail, frames in _AROUND_THE_WRIST + [((0, 0, 0), (0, 0, 0), 0.0, 1200)]:
            for _ in range(frames):
                f = p.step(cmd(pos, eul, rail))
                assert f.q == pytest.approx(p.q_last_target, abs=1e-9)
                assert f.clearance_m >= p.envelope_m - 1e-6
                assert abs(f.q[5]) >= p.wrist_min - 1e-9
        return max(max(abs(x) for x in f.pose[:3]), max(abs(x) for x in f.pose[3:]))

    try:
        before = p.joint_space_frames
        assert home_error(held_limit) < 1e-3
        assert p.joint_space_frames - before > 100
        before = p.joint_space_frames
        assert home_error(10**9) > 0.5  # never going the joints' way: held away from neutral
        assert p.joint_space_frames == before
    finally:
        p._held_limit = held_limit


def test_the_neutral_keeps_the_wrist_off_its_singularity_with_the_searchs_score():
    """The shipped neutral, scored as the search scores it (cosim/platforms/neutral.py): the
    wrist 10° or more off its singularity there and at every pose of the envelope, 73 % of the
    required box fits (its score, to the bisection's 1/64) and every margin is at least 0.95 of
    its reference travel (1 m, 30°)."""
    from cosim.platforms.neutral import REQUIRED_BOX, evaluate, margins_score

    assert SPEC.safety.wrist_margin_deg == 10.0
    c = evaluate(SPEC, tuple(SPEC.neutral.eye_m), REQUIRED_BOX)
    assert c.why == ""
    assert abs(c.q_neutral_deg[4]) > 40.0  # A5, far from 0
    assert c.box_share == pytest.approx(47 / 64)
    assert c.score == c.box_share
    assert margins_score(c.margins) >= 0.95


@pytest.mark.slow
def test_the_neutral_is_the_best_of_its_grid_neighbours():
    """The search's result holds: each neutral 0.1 m away along x, y or z scores no better."""
    from cosim.platforms.neutral import REQUIRED_BOX, evaluate

    box = REQUIRED_BOX
    here = evaluate(SPEC, tuple(SPEC.neutral.eye_m), box).score
    for axis in range(3):
        for d in (-0.1, 0.1):
            eye = list(SPEC.neutral.eye_m)
            eye[axis] = round(eye[axis] + d, 3)
            assert evaluate(SPEC, tuple(eye), box).score <= here, eye


def test_the_searchs_grid_covers_its_region_on_the_arms_one_side():
    """The coarse grid: x 2.5–3.7 m, y 0–2.0 m (y ≥ 0 only: the arm is symmetric about its
    rail), z 1.7–2.9 m, 0.2 m apart (7 × 11 × 7 points); the refinement 0.1 m apart within 0.4 m
    of a point (9 × 9 × 9, fewer where y would be negative)."""
    from cosim.platforms.neutral import CENTRE_M, HALF_M, grid

    pts = grid(CENTRE_M, HALF_M, 0.2)
    xs, ys, zs = (sorted({p[i] for p in pts}) for i in range(3))
    assert (xs[0], xs[-1], len(xs)) == (2.5, 3.7, 7)
    assert (ys[0], ys[-1], len(ys)) == (0.0, 2.0, 11)
    assert (zs[0], zs[-1], len(zs)) == (1.7, 2.9, 7)
    assert len(pts) == 7 * 11 * 7
    fine = grid((2.9, 0.2, 2.6), (0.4, 0.4, 0.4), 0.1)
    assert len(fine) == 9 * 7 * 9 and min(p[1] for p in fine) == 0.0


def test_a_neutral_with_the_elbow_near_stretched_is_one_line_naming_platform_yaml(tmp_path):
    folder = _edited_sivor(tmp_path, "eye_m: [2.9, 1.3, 2.6]", "eye_m: [4.2, 0.0, 2.85]")
    with pytest.raises(
        ConfigError, match=r"platform.yaml: neutral: eye_m \[4.2, 0.0, 2.85\] puts A3"
    ):
        Platform(load_platform(folder), DT).close()


def test_an_unreachable_neutral_is_one_line_naming_platform_yaml(tmp_path):
    folder = _edited_sivor(tmp_path, "eye_m: [2.9, 1.3, 2.6]", "eye_m: [30.0, 1.3, 2.6]")
    with pytest.raises(ConfigError, match=r"platform.yaml: neutral: eye_m \[30.0, 1.3, 2.6\] is"):
        Platform(load_platform(folder), DT).close()


def test_a_campaign_on_a_stale_urdf_is_refused_before_it_flies(tmp_path):
    import yaml

    from cosim.campaign.spec import load_spec

    folder = _edited_sivor(tmp_path, "a2_a3_m: 1.400", "a2_a3_m: 1.500")
    data = yaml.safe_load((ROOT / "data" / "campaigns" / "checkout.yaml").read_text())
    data["platform"] = str(folder)
    p = tmp_path / "c.yaml"
    p.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError, match=r"c.yaml: platform: .*sivor.urdf: does not match"):
        load_spec(p)


def test_the_servos_lag_is_not_counted_off_track():
    """A smooth sway well inside the envelope (0.3 m (1 − cos 2t), at most 0.6 m/s): the 6 Hz
    servo's pose trails the limited command by 2ζ/ωn = 53 ms, about 3 cm at that speed, so it
    is off the same frame's command for part of the run (`untimed_tracking_frames`) but never
    off the command of 53 ms before (`tracking_frames`): the lag is a delay (the delay test
    measures it), not a motion of another shape."""
    p = Platform(SPEC_SERVO, DT, on_collision="continue")
    try:
        assert p.servo_lag_s == pytest.approx(2.0 / (2 * math.pi * 6.0), rel=1e-12)
        p.start_at(cmd())
        for k in range(1, int(6.0 / DT)):
            p.step(cmd(pos=(0.0, 0.3 * (1 - math.cos(2.0 * k * DT)), 0.0)))
        s = p.safety_summary()
        assert s["envelope_projected_frames"] == 0
        assert s["workspace_saturation_frames"] == 0
        assert s["tracking_frames"] == 0
        assert s["untimed_tracking_frames"] > 60  # 3 cm at 0.6 m/s, above the 2 cm bound
        assert s["tracking_lag_s"] == pytest.approx(0.0531, abs=1e-4)
    finally:
        p.close()


def test_after_a_halt_the_joints_take_every_target_on_the_way_home(platform):
    """Moving (sway, yaw and rail at once), then a halt of a few frames (what the protection
    sets), then lifted as `come_home` lifts it: from the first frame after, the joints are on
    every target the envelope plans, as before the halt."""
    p = platform
    p.reset(p.q_neutral)
    moving = cmd(pos=(0.0, 0.5, 0.0), euler=(0.0, 0.0, 0.3), rail=0.5)
    for _ in range(60):
        p.step(moving)
    p.halted = True
    for _ in range(3):
        p.step(moving)
    p.halted = False
    for _ in range(300):
        f = p.step(cmd())
        assert f.q == pytest.approx(p.q_last_target, abs=1e-9)


@pytest.mark.parametrize("size", ["[1.6, 1.1, 1.3]", "[1.6, 0.3, 0.3]"])
def test_the_levers_bound_how_far_any_corner_of_the_cockpit_moves(tmp_path, size):
    """The clearance bound's premise, in the URDF PyBullet loads: per joint, no corner of the
    cockpit's collision box (its farthest points from any axis) moves farther than its lever
    times the joint's step, over random poses in the joints' limits. A narrow cockpit, whose
    corners lie nearly on the line from the wrist, leaves no slack to hide a lever too short."""
    folder = _edited_sivor(tmp_path, "size_m: [1.6, 1.1, 1.3]", f"size_m: {size}", True)
    p = Platform(load_platform(folder), DT)
    try:
        b = p.bullet
        box_size, centre = b.collision_box("cockpit")
        signs = np.array([(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)])
        corners = np.array(centre) + 0.5 * np.array(box_size) * signs

        def world_corners(q):
            b.set_joints(q)
            pos, R = b.link_pose("cockpit")
            return pos + corners @ R.T

        rng = np.random.default_rng(7)
        lo, hi = p.chain.lower, p.chain.upper
        # a chord is shorter than its arc: a finite step bounds exactly; 0.01 keeps PyBullet's
        # single-precision link poses (1e-7 m) a 1e-5 part of the displacement
        step, worst = 0.01, np.zeros(7)
        for _ in range(150):
            q = lo + (hi - lo) * (0.001 + 0.998 * rng.random(7))
            c0 = world_corners(q)
            for i in range(7):
                qi = q.copy()
                qi[i] += step
                moved = np.linalg.norm(world_corners(qi) - c0, axis=1).max() / step
                worst[i] = max(worst[i], moved)
        assert np.all(worst <= np.array(p.levers) * (1 + 1e-4)), (worst, p.levers)
    finally:
        p.close()


def test_each_obstacles_levers_bound_how_its_distance_to_the_cockpit_changes(platform):
    """The per-obstacle bound's premise, in PyBullet: from 300 random poses, a step of one
    joint changes the cockpit's distance to each obstacle (`BulletPlatform.clearances`) by at
    most that obstacle's lever of the joint times the step; where the lever is 0 (a joint on
    the obstacle's own way from the rail, moving it with the cockpit) by nothing but rounding.
    Every obstacle's distance and every joint is seen, with a lever and without."""
    from cosim.platforms.bullet import CLEARANCE_TO

    p, b = platform, platform.bullet
    levers = p.obstacle_levers
    assert levers.shape == (len(CLEARANCE_TO), 7)
    # the rail and the floor stand still; a link rides on the joints before it
    assert np.all(levers[0] == p.levers) and np.all(levers[-1] == p.levers)
    for k in range(1, len(CLEARANCE_TO) - 1):
        assert np.all(levers[k, :k] == 0.0) and np.all(levers[k, k:] == p.levers[k:])
    rng = np.random.default_rng(3)
    lo, hi = p.chain.lower, p.chain.upper
    step, query = 0.01, p.bullet.query_m
    seen = np.zeros(levers.shape, dtype=int)
    try:
        for _ in range(300):
            q = lo + (hi - lo) * (0.001 + 0.998 * rng.random(7))
            b.set_joints(q)
            d0 = np.array(b.clearances())
            for i in range(7):
                qi = q.copy()
                qi[i] += step
                b.set_joints(qi)
                d1 = np.array(b.clearances())
                # both measured within the query's reach and apart (a contact's depth is not
                # a distance)
                for k in np.flatnonzero((d0 < query) & (d1 < query) & (d0 > 0) & (d1 > 0)):
                    assert abs(d1[k] - d0[k]) <= levers[k, i] * step * (1 + 1e-4) + 1e-9, (k, i)
                    seen[k, i] += 1
    finally:
        b.set_joints(p.limiter.q)
    assert np.all(seen > 0), seen


def test_the_bound_keeps_the_last_measured_poses_and_a_plans_queries_once_it_is_made(platform):
    """The lever bound's anchors: the last CLEARANCE_ANCHORS poses, the oldest given up first;
    a pose the planner asked PyBullet about bounds nothing until the plan is made, then bounds
    itself by its own measured clearance."""
    from cosim.platforms.block import CLEARANCE_ANCHORS, DISTANCE_ROUNDING_M

    p = platform
    p.reset(p.q_neutral)
    q0, step = p.q_neutral.copy(), 0.01  # along A1, whose lever is levers[1]
    p._forget_anchors()
    # the first anchor would bound q0 best; it and the next are given up for the newer ones
    for i in range(CLEARANCE_ANCHORS + 2):
        q = q0.copy()
        q[1] += i * step
        p._keep_anchor(q, 1.0 if i == 0 else 0.1)
    rounding = DISTANCE_ROUNDING_M
    assert p._clearance_bound(q0.tolist()) == pytest.approx(
        0.1 - rounding - p.levers[1] * 2 * step, abs=1e-12
    )
    p.reset(p.q_neutral)
    pose = q0.copy()
    pose[2] += 0.05
    before = p._clearance_bound(pose.tolist())
    p._queried_clear(pose)
    p.bullet.set_joints(pose)
    measured = p.bullet.contact().clearance_m
    assert p._clearance_bound(pose.tolist()) == before < measured  # not an anchor yet
    p._step_target(p.q_last_target.tolist())  # a plan made (at rest, on its aim)
    assert p._clearance_bound(pose.tolist()) == pytest.approx(measured - rounding, abs=1e-12)
    p.reset(p.q_neutral)


def test_the_compiled_step_planner_plans_the_interpreters_step_to_the_bit(platform):
    """`Platform._follow` (its kernel, PyBullet queried between calls) against the block's
    `_follow` in the interpreter, from random targets, speeds, aims and the bound's anchors
    (clearances measured at the target and near it) near and far from the obstacles: the same
    joints, speeds and reached flag to the last bit, the same queries counted, the same braking
    frames; each of the planner's ends is among them. The lever bound compiled is the
    interpreter's to the bit."""
    from cosim.platforms.block import PlatformBlock

    p = platform
    counted = (p.target_queries, p.braking_frames)
    rng = np.random.default_rng(11)
    lower, upper = p.limiter.lower, p.limiter.upper
    ends = {"reached": 0, "short": 0, "braked": 0, "queried": 0}
    for _ in range(400):
        target = np.clip(p.q_neutral + rng.uniform(-0.4, 0.4, 7), lower, upper)
        # moving at u, within (or beyond) a frame's speed change of it, toward an aim a
        # frame away at u or farther
        u = rng.uniform(-0.5, 0.5, 7) * p.limiter.vmax
        adt = p.limiter.amax * DT
        speed = (u + rng.uniform(-1.0, 1.0, 7) * adt * rng.choice([0.5, 3.0])).tolist()
        aim = (target + u * DT * rng.choice([1.0, 5.0, 100.0])).tolist()
        aim_prev = (np.array(aim) - u * DT).tolist()
        clear = float(rng.uniform(0.1, 1.0))
        anchors = [(target + rng.uniform(-0.05, 0.05, 7), rng.uniform(0.1, 1.0)) for _ in "ab"]
        got = []
        for follow in (Platform._follow, PlatformBlock._follow):
            p.q_last_target, p._tv, p._aim_prev = target.copy(), list(speed), list(aim_prev)
            p._forget_anchors()  # the last query at the target, two more near it
            p._keep_anchor(target, clear)
            for near, c in anchors:
                p._keep_anchor(near, c)
            p.target_queries = p.braking_frames = 0
            got.append((follow(p, list(aim)), p.target_queries, p.braking_frames))
        assert repr(got[0]) == repr(got[1])  # to the bit, -0.0 told from 0.0
        assert repr(p._clearance_bound(aim)) == repr(PlatformBlock._clearance_bound(p, aim))
        (_, _, reached), queries, braked = got[0]
        ends["reached"] += reached
        ends["braked"] += braked
        ends["short"] += not reached and not braked
        ends["queried"] += queries > 0
    assert min(ends.values()) >= 5, ends
    p.target_queries, p.braking_frames = counted
    p.reset(p.q_neutral)


def _every_frame(spec):
    return dataclasses.replace(
        spec, safety=dataclasses.replace(spec.safety, clearance_every_frame=True)
    )


def _bounded_beside_exact(bounded, exact, seq) -> tuple[np.ndarray, np.ndarray]:
    """Both platforms through the same commands from neutral; every frame the same but the
    clearance, which is returned (bounded, exact)."""
    got = []
    for p in (bounded, exact):
        p.reset(p.q_neutral)
        frames = [p.step(cmd(pos, eul, rail)) for pos, eul, rail, n in seq for _ in range(n)]
        got.append(frames)
    for a, b in zip(*got):
        assert same_but_clearance(a, b)
    return tuple(np.array([f.clearance_m for f in fr]) for fr in got)


# into the floor, the rail bed and back, the cockpit tilted: frames far from and at contact
_INTO_THINGS = [
    ((0.0, 0.0, 1.4), (0.0, 0.0, 0.0), 0.0, 360),
    ((0.0, 0.0, 0.0), (0.2, -0.3, 0.4), 1.0, 240),
    ((0.0, 2.0, 2.0), (0.0, 0.0, 0.0), -1.0, 360),
    ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), 0.0, 240),
]


def test_clearance_is_queried_only_where_its_bound_could_matter():
    """Unclipped commands into the floor and the rail bed, with and without the clearance
    bound: the same joints, collisions and halts on every frame, the same least clearance
    and margin count; between queries the logged clearance is a lower bound of PyBullet's
    and never below the run's least; fewer than 80 % of the frames query."""
    bounded = Platform(SPEC, DT, on_collision="continue", limit_workspace=False)
    exact = Platform(_every_frame(SPEC), DT, on_collision="continue", limit_workspace=False)
    try:
        lower, true = _bounded_beside_exact(bounded, exact, _INTO_THINGS)
        assert true.min() < 0.0  # it did collide
        assert np.all(lower <= true)
        assert lower.min() == true.min()
        assert bounded.min_clearance[0] == exact.min_clearance[0] == true.min()
        assert bounded.margin_frames == exact.margin_frames > 0
        assert exact.clearance_queries == len(true)
        assert bounded.clearance_queries == np.count_nonzero(lower == true)
        assert bounded.clearance_queries < 0.8 * len(true)
    finally:
        bounded.close()
        exact.close()


@pytest.fixture(scope="module")
def protected_pair():
    """The shipped SIVOR halting by its protection, bounded and queried every frame."""
    pair = (Platform(SPEC_SERVO, DT, on_collision="halt"),) + (
        Platform(_every_frame(SPEC_SERVO), DT, on_collision="halt"),
    )
    yield pair
    for p in pair:
        p.close()


@settings(
    max_examples=10, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(_HELD_COMMANDS)
def test_random_commands_halt_and_collide_alike_with_the_clearance_bounded(protected_pair, seq):
    """Random commands inside and far outside the envelope, NaN included, through the
    envelope and the protection: the bound changes nothing but the logged clearance between
    queries, which stays at or below PyBullet's."""
    bounded, exact = protected_pair
    lower, true = _bounded_beside_exact(bounded, exact, seq)
    assert np.all(lower <= true)
    assert bounded.protection_halts == exact.protection_halts
    assert bounded.margin_frames == exact.margin_frames
    assert bounded.min_clearance[0] == exact.min_clearance[0]


@pytest.mark.parametrize("duration_s", [15.0, pytest.param(None, marks=pytest.mark.slow)])
def test_a_flight_logs_the_same_with_the_clearance_measured_every_frame(tmp_path, duration_s):
    """The default campaign's aggressive flight with the tuned washout (15 s; whole in the slow
    tier), the clearance bounded and measured every frame: every column of the log the same
    but `clearance_m`, which is at or below the measured one and has the same least; the same
    summary but for the query counts."""
    from cosim.jobs.fly import fly
    from cosim.recorder import read_csv
    from cosim.run import RunSpec

    every = _edited_sivor(tmp_path, "clearance_every_frame: false", "clearance_every_frame: true")
    logs, details = [], []
    for platform in ("sivor", str(every)):
        spec = RunSpec(
            "f16",
            plan="fighter",
            profile="aggressive",
            mca="tuned",
            platform=platform,
            duration_s=duration_s,
        )
        out = fly(spec, tmp_path / f"run{len(logs)}")
        logs.append(read_csv(out / "log.csv"))
        details.append(json.loads((out / "summary.json").read_text())["platform_detail"])
    (bounded, exact), n = logs, len(logs[0]["t"])
    assert [k for k in exact if not np.array_equal(bounded[k], exact[k])] == ["clearance_m"]
    assert np.all(bounded["clearance_m"] <= exact["clearance_m"])
    assert bounded["clearance_m"].min() == exact["clearance_m"].min()
    counts = ("clearance_queries", "bound_queries")
    assert {k: v for k, v in details[0].items() if k not in counts} == {
        k: v for k, v in details[1].items() if k not in counts
    }
    assert details[1]["clearance_queries"] == n > details[0]["clearance_queries"]


def test_where_the_arm_touches_itself_in_the_envelope_the_cockpit_is_near_something(platform):
    """The clearance bound covers the cockpit, not link against link: the planner takes a pose
    the bound shows `envelope_clearance_m` clear without asking PyBullet whether two links
    touch. That is safe only if, wherever two links touch at a pose the envelope can plan, the
    cockpit is nearer than that to something, so that no bound (never above the clearance)
    shows the pose clear. Checked on the IK poses (the neutral's branch, every joint limit, A3's
    range, the wrist margin) of 3 000 random commands within the workspace box: some touch
    (the wrist against the forearm or the rail), none with the cockpit that clear."""
    m, p = platform.box, platform
    rng = np.random.default_rng(2)
    axes = ("x", "y", "z", "roll", "pitch", "yaw")
    touching = 0
    try:
        for _ in range(3000):
            u = 2.0 * rng.random(6) - 1.0
            ends = [m[("+" if x > 0 else "-") + a] for x, a in zip(u, axes)]
            disp = [x * e for x, e in zip(u[:3], ends[:3])]
            rail = (2.0 * rng.random() - 1.0) * p.rail_travel_m
            euler = [math.radians(x * e) for x, e in zip(u[3:], ends[3:])]
            q = p._ik_far(cmd((disp[0] + rail, disp[1], disp[2]), euler, rail), p.q_neutral)
            if q is None:
                continue
            p.bullet.set_joints(q)
            if p.bullet.self_colliding():
                touching += 1
                clearance, nearest = p.bullet.closest()
                assert clearance < p.envelope_m, (q.tolist(), clearance, nearest)
    finally:
        p.bullet.set_joints(p.limiter.q)
    assert touching > 0  # the property is tested where it matters


def test_a_contact_the_cockpits_clearance_does_not_see_is_found_between_measurements():
    """Joints at which link2 and link4 touch (7 mm deep) while the cockpit is 0.3 m clear of
    everything, reached from joints where they are 19 mm apart, both measured: a bound from
    the cockpit's clearance that would skip its next measurement, and one from each pair's
    measurement at the clear joints. The frame's contact read finds the contact all the same:
    it measures that pair and the cockpit's clearance."""
    p = Platform(SPEC, DT, on_collision="continue", limit_workspace=False)
    try:
        q = np.array([-0.078, 2.559, -1.798, 2.396, 3.676, -0.017, 3.831])
        clear = q + np.array([0, 0, 0, -0.05, 0, 0, 0])
        pair = p.bullet.pair_names.index("link2–link4")
        p.bullet.set_joints(clear)
        assert not p.bullet.touching() and 0.015 < p.bullet._pair_d[pair] < 0.02
        p.bullet.set_joints(q)
        assert p.bullet.closest()[0] > 0.3
        p._keep_anchor(q, 0.5)
        p.min_clearance = (0.3, q, False, "")
        assert p._clearance_bound(q.tolist()) > max(p.protection_m, 0.3) + 0.01
        before, pairs_before = p.clearance_queries, p.bullet.pair_queries
        c = p._contact(q)
        assert c.colliding and p.clearance_queries == before + 1
        assert p.bullet._pair_d[pair] < -0.005 and p.bullet.pair_queries > pairs_before
    finally:
        p.close()


def test_the_compiled_aim_is_the_interpreters_to_the_bit(platform):
    """`Platform._aim` (its kernel, `ik_kernel.envelope_aim`) against the block's `_aim` in the
    interpreter (the soft clip, the IK, the projection and both slides along the boundary),
    along 800 frames of commands walking (and now and then jumping) up to 1.6 times the box's
    margins and the rail's travel, the platform stepping on each: the same limited command,
    aim and joints to the last bit, the same flags; inside, projected and projected without
    joints all seen."""
    from cosim.platforms.block import PlatformBlock

    def flat(c):
        return (list(map(float, c.pos_I_m)), list(map(float, c.euler_rad)), float(c.rail_m))

    p, m = platform, platform.box
    p.reset(p.q_neutral)
    rng = np.random.default_rng(4)
    seen = {"inside": 0, "projected": 0, "no joints": 0, "changed": 0}
    u = np.zeros(7)
    try:
        for k in range(800):
            # a random walk across the box and past it, and now and then a jump
            step = rng.uniform(-1.0, 1.0, 7) if k % 200 == 150 else rng.normal(0.0, 0.004, 7)
            u = np.clip(u + step + 0.002 * np.sign(u), -1.6, 1.6)  # drifting outward
            ends = [m[("+" if x > 0 else "-") + a] for x, a in zip(u, ("x", "y", "z"))]
            rpy = ("roll", "pitch", "yaw")
            turns = [m[("+" if x > 0 else "-") + a] for x, a in zip(u[3:], rpy)]
            c = cmd(
                [x * e for x, e in zip(u[:3], ends)],
                [math.radians(x * e) for x, e in zip(u[3:6], turns)],
                u[6] * p.rail_travel_m,
            )
            q_prev = p.limiter.q.copy()
            got = [f(p, c, q_prev) for f in (Platform._aim, PlatformBlock._aim)]
            (lim, changed, aim, q, projected), want = got[0], got[1]
            assert repr((flat(lim), changed, flat(aim), projected)) == repr(
                (flat(want[0]), bool(want[1]), flat(want[2]), want[4])
            )
            assert (q is None) == (want[3] is None)
            assert q is None or repr(q.tolist()) == repr(want[3].tolist())
            seen["changed"] += changed
            seen["inside"] += not projected
            seen["projected"] += projected and q is not None
            seen["no joints"] += projected and q is None
            p.step(c)
    finally:
        p.reset(p.q_neutral)
    assert min(seen.values()) >= 5, seen
