"""Felt motion from the cockpit's pose against the analytic specific force and rate."""

import math

import numpy as np
import pytest

from cosim.frames import G0_MPS2, R_nb
from cosim.platforms.felt import FeltMotion, cockpit_R, rotation_log

DT = 1 / 120


@pytest.mark.parametrize("theta_deg", [-20.0, 5.0, 30.0])
def test_tilted_cockpit_held_still_feels_gravity_along_its_axes(theta_deg):
    th = math.radians(theta_deg)
    R = cockpit_R(np.array([0.0, th, 0.0]))
    felt = FeltMotion(DT)
    felt.reset(np.zeros(3), R)
    for _ in range(5):
        f, w = felt.step(np.zeros(3), R)
    np.testing.assert_allclose(
        f, [G0_MPS2 * math.sin(th), 0.0, -G0_MPS2 * math.cos(th)], atol=1e-12
    )
    np.testing.assert_allclose(w, 0.0, atol=1e-12)


def test_rolled_cockpit_feels_minus_g_sin_phi_sideways():
    phi = math.radians(-10.0)
    R = cockpit_R(np.array([phi, 0.0, 0.0]))
    felt = FeltMotion(DT)
    felt.reset(np.zeros(3), R)
    f, _ = felt.step(np.zeros(3), R)
    assert f[1] == pytest.approx(-G0_MPS2 * math.sin(phi), abs=1e-12)


def test_rail_acceleration_at_neutral_is_felt_as_forward_specific_force():
    a = 1.7
    felt = FeltMotion(DT)
    felt.reset(np.zeros(3), np.eye(3))
    for k in range(1, 60):
        x = 0.5 * a * (k * DT) ** 2
        f, _ = felt.step(np.array([x, 0.0, 0.0]), np.eye(3))
    np.testing.assert_allclose(f, [a, 0.0, -G0_MPS2], atol=1e-9)


def test_constant_body_rate_is_read_back():
    w_true = np.array([0.2, -0.1, 0.3])
    felt = FeltMotion(DT)
    R = R_nb(0.1, 0.2, 0.3)
    felt.reset(np.zeros(3), R)
    # rotate by exp([w]dt) in body axes each frame
    th = np.linalg.norm(w_true) * DT
    k = w_true / np.linalg.norm(w_true)
    K = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    dR = np.eye(3) + math.sin(th) * K + (1 - math.cos(th)) * K @ K
    for _ in range(10):
        R = R @ dR
        _, w = felt.step(np.zeros(3), R)
    np.testing.assert_allclose(w, w_true, atol=1e-12)
    np.testing.assert_allclose(rotation_log(dR), w_true * DT, atol=1e-15)
