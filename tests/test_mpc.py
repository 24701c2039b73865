"""Model-predictive cueing: constraints hold, the perceived force is tracked, presets load."""

import numpy as np
import pytest

from cosim.cueing import build_mca, load_preset
from cosim.frames import G0_MPS2
from cosim.signals import Cue

DT = 1 / 120
G = np.array([0.0, 0.0, G0_MPS2])


def cue(f=(0.0, 0.0, -G0_MPS2), w=(0.0, 0.0, 0.0)):
    return Cue(np.array(f, float), np.array(w, float), np.zeros(3), G.copy())


@pytest.fixture(scope="module")
def params():
    return load_preset("sivor", "mpc")


def test_mpc_preset_loads_with_its_limits(params):
    assert params.kind == "mpc" and params.x.p_m == 0.75 and params.y.tilt_rate_dps == 6.0
    assert params.washout.name == "baseline"


def test_sustained_surge_is_tilted_into_and_the_cockpit_pulled_back(params):
    m = build_mca(params, DT)
    m.reset(cue())
    a = 1.0
    out = [m.step(cue(f=(a, 0.0, -G0_MPS2))) for _ in range(int(40 / DT))]
    pitch = np.array([o.euler_rad[1] for o in out])
    x = np.array([o.pos_I_m[0] for o in out])
    # the otoliths cannot tell tilt from acceleration: steady state is the tilt that gives a
    assert G0_MPS2 * pitch[-1] == pytest.approx(a, rel=0.05)
    assert abs(x[-1]) < 0.2 and abs(x).max() <= params.x.p_m + 1e-6
    assert np.degrees(np.abs(np.diff(pitch))).max() / DT <= params.x.tilt_rate_dps * (1 + 1e-3)


def test_constraints_hold_on_an_aggressive_random_cue_stream(params):
    m = build_mca(params, DT)
    rng = np.random.default_rng(4)
    m.reset(cue())
    f = np.array([0.0, 0.0, -G0_MPS2])
    outs = []
    for k in range(int(60 / DT)):
        if k % 240 == 0:  # a new sustained level every 2 s, up to ±8 m/s²
            f = np.array([rng.uniform(-8, 8), rng.uniform(-8, 8), -G0_MPS2])
        outs.append(m.step(cue(f=f, w=rng.normal(size=3) * 0.05)))
    pos = np.array([o.pos_I_m for o in outs])
    assert np.abs(pos[:, 0]).max() <= params.x.p_m * 1.01
    assert np.abs(pos[:, 1]).max() <= params.y.p_m * 1.01
    vel = np.diff(pos, axis=0) / DT
    assert np.abs(vel[:, 0]).max() <= params.x.v_mps * 1.05
    assert np.all(np.isfinite(pos))
    assert m.cx.failures == 0 and m.cy.failures == 0
