"""The platform block's compiled frame checks (cosim/platforms/frame_kernel.py) against numpy's,
SciPy's and CPython's own formulations."""

import math

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from cosim.frames import R_nb
from cosim.platforms.frame_kernel import (
    LIMIT_BROKEN,
    OFF_LAGGED,
    OFF_NOW,
    TRACK_M,
    TRACK_RAD,
    _remainder_2pi,
    euler_321,
    frame_checks,
    off_track,
)

RNG = np.random.default_rng(7)


def test_the_wrapped_difference_is_cpythons_remainder_to_the_bit():
    xs = np.concatenate(
        [
            RNG.uniform(-4.0, 4.0, 20_000),
            RNG.uniform(-1e4, 1e4, 20_000),
            [math.pi, -math.pi, 3 * math.pi, -3 * math.pi, 5 * math.pi, 2 * math.pi, 0.0, -0.0],
            np.nextafter(math.pi, [0.0, 4.0]),
        ]
    )
    for x in xs:  # compiled: numba's fmod, not CPython's
        assert _remainder_2pi(float(x)) == math.remainder(float(x), math.tau), x


def test_the_euler_angles_are_scipys():
    for _ in range(2000):
        roll, yaw = RNG.uniform(-math.pi, math.pi, 2)
        pitch = RNG.uniform(-1.5, 1.5)
        R = R_nb(roll, pitch, yaw)
        out = np.empty(5)
        euler_321(R, out, 2)
        ref = Rotation.from_matrix(R).as_euler("ZYX")[::-1]  # yaw, pitch, roll → roll first
        np.testing.assert_allclose(out[2:], ref, atol=1e-12)


def _rotation_angle(euler, R) -> float:
    return float(Rotation.from_matrix(R_nb(*euler).T @ R).magnitude())


def test_off_track_is_a_2_cm_axis_or_a_2_degree_turn():
    """Poses off a command by a random rotation and displacement: off exactly when an axis is
    more than 2 cm off or the rotation between them more than 2° (SciPy's angle), away from
    the thresholds by more than rounding."""
    counted = {True: 0, False: 0}
    for _ in range(4000):
        euler = RNG.uniform(-0.8, 0.8, 3)
        pos = RNG.uniform(-1.0, 1.0, 3)
        turn = Rotation.from_rotvec(RNG.normal(size=3) * RNG.uniform(0.0, 0.06)).as_matrix()
        R = R_nb(*euler) @ turn
        p = pos + RNG.uniform(-0.03, 0.03, 3)
        axis = np.abs(p - pos).max()
        angle = _rotation_angle(euler, R)
        if abs(axis - TRACK_M) < 1e-9 or abs(angle - TRACK_RAD) < 1e-7:
            continue
        expected = bool(axis > TRACK_M or angle > TRACK_RAD)
        assert off_track(pos, euler, p, R) == expected
        counted[expected] += 1
    assert min(counted.values()) > 500  # both answers exercised


def _checks(q, tol, hist, known, p, R, pos, euler, lims, head, k, f):
    pose = np.empty(6)
    flags = frame_checks(q, tol, 1 / 120, hist, known, p, R, pos, euler, lims, head, k, f, pose)
    return flags, pose


@pytest.mark.parametrize("yaw0", [0.0, math.pi - 0.03])
def test_the_lagged_command_is_k_plus_f_frames_back_linear_between_two(yaw0):
    """Commands ramping 5 cm a frame in x and 0.1° a frame in yaw (from 0, and across ±π, the
    commands' yaw wrapped): the pose on the command of k + f frames ago is on track with the
    lag, off the same frame's; 1.9 cm past it is on track too, 2.1 cm is off."""
    k, f, n = 6, 0.37, 8
    lims = np.zeros((n, 6))
    tol = np.array([[-10.0] * 7, [10.0] * 7, [1e9] * 7, [1e9] * 7])
    hist, q = np.zeros((2, 7)), np.zeros(7)
    for frame in range(40):
        head = frame % n
        pos = np.array([0.05 * frame, 0.0, 0.0])
        euler = np.array([0.0, 0.0, math.remainder(yaw0 + math.radians(0.1 * frame), math.tau)])
        back = frame - k - f
        p_lag = np.array([0.05 * back, 0.0, 0.0])
        R_lag = R_nb(0.0, 0.0, yaw0 + math.radians(0.1 * back))
        if frame < k + 2:  # the ring not yet full of this ramp
            _checks(q, tol, hist, 2, p_lag, R_lag, pos, euler, lims, head, k, f)
            continue
        for extra, off in ((0.0, False), (0.019, False), (0.021, True)):
            saved = lims.copy()
            flags, pose = _checks(
                q, tol, hist, 2, p_lag + [extra, 0, 0], R_lag, pos, euler, lims, head, k, f
            )
            assert bool(flags & OFF_LAGGED) == off, (frame, extra)
            assert flags & OFF_NOW  # 6.37 frames of 5 cm behind this frame's command
            yaw = math.remainder(yaw0 + math.radians(0.1 * back), math.tau)
            assert pose[5] == pytest.approx(yaw, abs=1e-12)
            lims[:] = saved
        lims[head] = (*pos, *euler)


def test_the_limits_are_position_speed_and_acceleration_with_their_tolerance():
    dt = 1 / 120
    lo, hi, vmax, amax = -1.0, 1.0, 2.0, 30.0
    tol = np.array([[lo] * 2, [hi] * 2, [vmax] * 2, [amax] * 2])

    def broken(frames, known=0):
        hist = np.zeros((2, 2))
        out = []
        for q in frames:
            pose = np.empty(6)
            flags = frame_checks(
                np.array(q, float),
                tol,
                dt,
                hist,
                known,
                np.zeros(3),
                np.eye(3),
                np.zeros(3),
                np.zeros(3),
                np.zeros((3, 6)),
                0,
                0,
                0.0,
                pose,
            )
            out.append(bool(flags & LIMIT_BROKEN))
            known = min(known + 1, 2)
        return out

    assert broken([[0.0, 1.0001]]) == [True]  # past the upper limit, no speed known
    assert broken([[-1.0001, 0.0]]) == [True]
    assert broken([[0.0, float("nan")]]) == [True]  # NaN fails every comparison
    step = vmax * dt
    assert broken([[0.0, 0.0], [0.999 * step, 0.0]]) == [False, False]
    assert broken([[0.0, 0.0], [1.001 * step, 0.0]]) == [False, True]  # too fast
    a_step = amax * dt * dt  # from rest, the most a frame's speed may grow
    assert broken([[0.0, 0.0], [0.0, 0.0], [0.0, 0.999 * a_step]]) == [False] * 3
    assert broken([[0.0, 0.0], [0.0, 0.0], [0.0, 1.001 * a_step]]) == [False, False, True]
    # no speed known before the second frame: a first jump is not a speed
    assert broken([[0.5, 0.0]]) == [False]


def test_the_soft_clip_is_linear_to_its_knee_then_eases_into_its_bound():
    """Below SOFT_KNEE of the bound (WORKSPACE_FILL of the margin) x is unchanged; beyond, it
    rises with a continuous slope (1 at the knee, numerically), ever slower, up to the bound;
    each side has its own margin; a margin of 0 holds the axis at 0."""
    from cosim.platforms.frame_kernel import SOFT_KNEE, WORKSPACE_FILL, soft_clip

    hi, lo = 0.5, 0.3
    for margin, sign in ((hi, 1.0), (lo, -1.0)):
        bound = WORKSPACE_FILL * margin
        knee = SOFT_KNEE * bound
        xs = sign * np.linspace(0.0, 10 * margin, 4001)
        ys = np.array([soft_clip(float(x), hi, lo) for x in xs])
        inside = np.abs(xs) <= knee
        assert np.array_equal(ys[inside], xs[inside])
        # (far out the exponential's remainder is below the bound's last bit)
        assert np.all(np.abs(ys) <= bound) and np.abs(ys[-1]) > 0.999 * bound
        slope = np.diff(sign * ys) / np.diff(sign * xs)
        assert np.all(slope >= 0) and np.all(np.diff(slope[~inside[1:]]) <= 1e-9)
        h = 1e-7
        right = (soft_clip(sign * (knee + h), hi, lo) - soft_clip(sign * knee, hi, lo)) / h
        assert sign * right == pytest.approx(1.0, abs=1e-5)
    assert soft_clip(0.2, 0.0, 0.3) == 0.0 and soft_clip(-0.2, 0.5, 0.0) == 0.0
