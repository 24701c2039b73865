"""Model-predictive cueing: its box is reachable, its constraints hold, it cues what it should,
and its known future is the flight's."""

import math

import numpy as np
import pytest

from cosim.config import ConfigError
from cosim.cueing import build_mca, load_preset
from cosim.cueing.mpc import channel_inputs
from cosim.frames import G0_MPS2
from cosim.platforms.frame_kernel import SOFT_KNEE, WORKSPACE_FILL
from cosim.run import Run, RunSpec
from cosim.signals import Cue
from tests.conftest import ROOT

DT = 1 / 120
G = np.array([0.0, 0.0, G0_MPS2])


def cue(f=(0.0, 0.0, -G0_MPS2), w=(0.0, 0.0, 0.0)):
    return Cue(np.array(f, float), np.array(w, float), np.zeros(3), G.copy())


@pytest.fixture(scope="module")
def sivor():
    from cosim.platforms import load_platform
    from cosim.platforms.platform import Platform

    p = Platform(load_platform("sivor"), DT, on_collision="continue")
    yield p
    p.close()


@pytest.fixture(scope="module")
def params():
    return load_preset("sivor", "mpc")


def test_presets_load_and_a_bad_future_is_named(params, tmp_path):
    assert params.kind == "mpc" and params.future == "hold" and params.x.p_m == 0.2
    assert load_preset("sivor", "mpc-known").future == "known"
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\nkind: mpc\nfuture: psychic\n")
    with pytest.raises(ConfigError, match=r"bad.yaml: future: 'psychic' is not allowed"):
        load_preset("sivor", str(bad))


def _box(preset: str):
    from cosim.platforms.block import Box

    p = load_preset("sivor", preset)
    return Box(p.rail.p_m, (p.x.p_m, p.y.p_m, p.z.p_m), (p.roll.p_deg, p.pitch.p_deg, p.yaw.p_deg))


@pytest.mark.parametrize("preset", ["mpc", "mpc-known"])
def test_every_corner_of_the_box_is_reachable_and_clear(preset, sivor):
    """The box the MPC keeps the cockpit in lies inside the platform's motion envelope: each of
    its 128 corners (rail at either end, the arm's six axes at either bound) reached from neutral
    the way the envelope gets there (its configuration, the wrist off its singularity, A3's
    range) and the envelope's 0.20 m clear of everything; a box 10 % larger on every arm axis
    does not fit (it is not needlessly small)."""
    from cosim.platforms.block import box_fits

    p = load_preset("sivor", preset)
    box = _box(preset)
    assert sivor.envelope_m == pytest.approx(0.20)
    assert box_fits(sivor, box)
    assert not box_fits(sivor, box, 1.1)
    # and inside the workspace limiter's linear range: it never changes an MPC command
    lin = SOFT_KNEE * WORKSPACE_FILL
    m = sivor.box
    assert p.rail.p_m <= lin * sivor.spec.rail.travel_m
    for d, a in ((p.x, "x"), (p.y, "y"), (p.z, "z")):
        assert d.p_m <= lin * min(m[f"+{a}"], m[f"-{a}"])
    for d, a in ((p.roll, "roll"), (p.pitch, "pitch"), (p.yaw, "yaw")):
        assert d.p_deg <= lin * min(m[f"+{a}"], m[f"-{a}"])


@pytest.mark.parametrize("points", [3, pytest.param(5, marks=pytest.mark.slow)])
def test_the_box_is_reachable_and_clear_inside_too_on_a_grid(points, sivor):
    """Not only its corners: every pose of a grid of 3 (5 in the slow tier) values per axis,
    3⁷ = 2 187 (5⁷ = 78 125) of them, each reached from neutral the way the envelope gets
    there, is the envelope's 0.20 m clear. Measured least clearances: corners 0.227 m, 3⁷
    0.223 m, 5⁷ 0.214 m (x at −0.2 m, z, pitch and yaw at their + bounds, y at +0.225 m and
    roll at −11° inside: not a corner)."""
    from cosim.platforms.block import box_least_clearance_m

    box = _box("mpc")
    assert _box("mpc-known") == box
    corners = box_least_clearance_m(sivor, box, 2)
    least = box_least_clearance_m(sivor, box, points)
    assert least is not None and least >= sivor.envelope_m
    assert least <= corners  # the corners are among its poses


def test_an_mpc_whose_box_is_outside_the_envelope_is_refused_naming_its_file(tmp_path, cosim_main):
    """The envelope is the one source of truth: a run refuses an MPC preset whose box the
    platform cannot hold (here the shipped box with 40° of pitch), in one line naming the
    preset's file, exit 2, before anything flies."""
    text = (ROOT / "platforms" / "sivor" / "mpc.yaml").read_text()
    assert "pitch: {p_deg: 15.0," in text
    big = tmp_path / "big.yaml"
    big.write_text(text.replace("pitch: {p_deg: 15.0,", "pitch: {p_deg: 40.0,"))
    code, out, err = cosim_main("fly", "--duration", "1", "--mca", str(big), "--out", "o")
    assert code == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"cosim: error: {big}: its box ("), lines
    assert "is not inside platform sivor's motion envelope" in lines[0]
    assert not (tmp_path / "o" / "log.csv").exists()


def test_sustained_surge_is_tilted_into_and_the_cockpit_pulled_back(params):
    m = build_mca(params, DT)
    m.reset(cue())
    a = 1.5
    out = [m.step(cue(f=(a, 0.0, -G0_MPS2))) for _ in range(int(40 / DT))]
    pitch = np.array([o.euler_rad[1] for o in out])
    x = np.array([o.pos_I_m[0] for o in out])
    # the otoliths cannot tell tilt from acceleration: steady state is the tilt that gives a
    assert G0_MPS2 * pitch[-1] == pytest.approx(a, rel=0.05)
    assert abs(x[-1]) < 0.1
    rate = np.degrees(np.abs(np.diff(pitch))) / DT
    assert rate.max() <= params.pitch.v_dps * 1.01


def test_a_roll_onset_is_cued_in_the_right_sense_and_washed_out(params):
    m = build_mca(params, DT)
    m.reset(cue())
    w = math.radians(30.0)  # a 30 °/s roll for 1 s, then none
    out = [m.step(cue(w=(w if k < 120 else 0.0, 0.0, 0.0))) for k in range(int(20 / DT))]
    roll = np.array([o.euler_rad[0] for o in out])
    assert np.diff(roll[:30]).min() >= 0.0 and roll[60] > math.radians(3.0)
    assert abs(roll[-1]) < math.radians(1.0)


def test_constraints_hold_on_an_aggressive_random_cue_stream(params):
    m = build_mca(params, DT)
    rng = np.random.default_rng(4)
    m.reset(cue())
    f = np.array([0.0, 0.0, -G0_MPS2])
    w = np.zeros(3)
    outs = []
    for k in range(int(60 / DT)):
        if k % 120 == 0:  # a new sustained level every second: up to ±10 m/s², ±90 °/s
            f = np.array([rng.uniform(-10, 10), rng.uniform(-10, 10), -G0_MPS2 * rng.uniform(0, 5)])
            w = np.radians(rng.uniform(-90, 90, size=3))
        outs.append(m.step(cue(f=f, w=w)))
    pos = np.array([o.pos_I_m for o in outs])
    rail = np.array([o.rail_m for o in outs])
    ang = np.degrees(np.array([o.euler_rad for o in outs]))
    p = params
    tol = 1.02  # OSQP's tolerance
    arm = np.c_[pos[:, 0] - rail, pos[:, 1:]]
    for i, d in enumerate((p.x, p.y, p.z)):
        assert np.abs(arm[:, i]).max() <= d.p_m * tol
        assert np.abs(np.diff(arm[:, i])).max() / DT <= d.v_mps * tol
    assert np.abs(rail).max() <= p.rail.p_m * tol
    assert np.abs(np.diff(rail)).max() / DT <= p.rail.v_mps * tol
    for i, d in enumerate((p.roll, p.pitch, p.yaw)):
        assert np.abs(ang[:, i]).max() <= d.p_deg * tol
        assert np.abs(np.diff(ang[:, i])).max() / DT <= d.v_dps * tol
        acc = np.abs(np.diff(ang[:, i], 2)).max() / DT**2
        assert acc <= d.a_dps2 * tol
    assert m.saturated == 0  # every QP solved
    assert len(m.solve_s) == len(outs) // m.every + (len(outs) % m.every > 0)


def test_a_known_future_step_is_anticipated_a_held_one_is_not(params):
    """A surge step at 5 s: told beforehand the MPC moves before it; holding the present it
    cannot."""
    import dataclasses

    n, k_step = int(8 / DT), int(5 / DT)
    cues = [cue(f=(4.0 if k >= k_step else 0.0, 0.0, -G0_MPS2)) for k in range(n)]
    moved = {}
    for future in ("hold", "known"):
        m = build_mca(dataclasses.replace(params, future=future), DT)
        m.set_future([cues[0]] + cues)
        m.reset(cues[0])
        out = [m.step(c) for c in cues]
        x = np.array([o.pos_I_m[0] for o in out])
        moved[future] = abs(x[k_step - 12])  # 0.1 s before the step
    assert moved["hold"] < 1e-9 and moved["known"] > 1e-3


def test_the_known_future_is_exactly_the_cues_the_mca_is_given():
    spec = RunSpec(
        aircraft="f16",
        plan="fighter",
        profile="aggressive",
        duration_s=4.0,
        mca="mpc-known",
        platform="sivor",
    )
    run = Run(spec)
    given = []

    def spy(step):
        def given_then_step(c):
            given.append(channel_inputs(c))
            return step(c)

        return given_then_step

    run.wrap_block("mca", spy)
    res = run.execute()
    assert res.error is None and len(given) == 480
    for i, fut in enumerate(run.mca.future_inputs):
        assert np.array_equal(fut[1 : 1 + len(given)], np.array([g[i] for g in given]))


def test_a_ctrl_c_caught_by_osqp_stops_the_run_a_failed_solve_does_not(params):
    """OSQP catches a SIGINT that lands inside a solve and returns "interrupted": that is the
    user's Ctrl-C and must reach Python; a solve that fails otherwise (here: out of iterations)
    is counted, and the last plan is followed on."""
    from types import SimpleNamespace

    import osqp

    mca = build_mca(params, 1 / 120)
    ch = mca.ch[0]
    ref = mca._reference(0)

    class Stub:  # the solver's answer only; the MPC's handling of it is under test
        def __init__(self, status):
            self.status = status

        def update(self, **_):
            pass

        def solve(self, raise_error=False):
            return SimpleNamespace(info=SimpleNamespace(status_val=int(self.status)), x=None)

    real = ch.prob
    try:
        ch.prob = Stub(osqp.SolverStatus.OSQP_MAX_ITER_REACHED)
        before = ch.failures
        u = ch.solve(ref)
        assert ch.failures == before + 1 and np.all(np.isfinite(u))
        ch.prob = Stub(osqp.SolverStatus.OSQP_SIGINT)
        with pytest.raises(KeyboardInterrupt):
            ch.solve(ref)
    finally:
        ch.prob = real
