"""Perception models and MCAs against the papers' formulas and analytic responses."""

import dataclasses
import math

import numpy as np
import pytest

from cosim.config import ConfigError, build
from cosim.cueing import build_mca, list_presets, load_preset
from cosim.cueing.threshold import CueLogic
from cosim.cueing.washout import ClassicalWashout, WashoutParams
from cosim.frames import G0_MPS2
from cosim.lti import AxisFilters, DiscreteSS, continuous_response, hp1, hp2, lp2
from cosim.perception import YOUNG_MEIRY_DOFS, Vestibular, otolith_tf, scc_tf
from cosim.signals import Cue

DT = 1.0 / 120.0
OMEGAS = np.array([0.03, 0.1, 0.5, 1.0, 3.0, 10.0, 30.0])
G = np.array([0.0, 0.0, G0_MPS2])


def cue(f=(0.0, 0.0, -G0_MPS2), w=(0.0, 0.0, 0.0)):
    return Cue(np.array(f, float), np.array(w, float), np.zeros(3), G.copy())


# ---- transfer functions as the papers print them -------------------------------------------


SEED_FORMULAS = {
    "otolith": (otolith_tf(), lambda s: (4 * s + 0.4) / (0.08 * s**2 + 5.016 * s + 1)),
    "scc": (scc_tf(), lambda s: 458.4 * s**2 / (458.4 * s**2 + 85.73 * s + 1)),
    "hp2": (hp2(1.0, 2.5), lambda s: s**2 / (s**2 + 2 * 1.0 * 2.5 * s + 2.5**2)),
    "hp1": (hp1(1.42), lambda s: s / (s + 1.42)),
    "lp2": (lp2(0.7, 0.6283), lambda s: 0.6283**2 / (s**2 + 2 * 0.7 * 0.6283 * s + 0.6283**2)),
}


@pytest.mark.parametrize("name", SEED_FORMULAS)
def test_continuous_response_equals_the_printed_formula(name):
    tf, formula = SEED_FORMULAS[name]
    got = continuous_response(tf, OMEGAS)
    want = formula(1j * OMEGAS)
    np.testing.assert_allclose(got, want, rtol=1e-9)


@pytest.mark.parametrize("name", SEED_FORMULAS)
def test_discretized_gain_within_1_percent_below_a_tenth_of_nyquist(name):
    tf, formula = SEED_FORMULAS[name]
    f = DiscreteSS(tf, DT)
    w = np.linspace(0.05, 0.1 * math.pi / DT, 40)
    np.testing.assert_allclose(np.abs(f.freqresp(w)), np.abs(formula(1j * w)), rtol=0.01)


@pytest.mark.parametrize(
    "name,initial,final",
    [
        ("otolith", 0.0, 0.4),
        ("scc", 1.0, 0.0),
        ("hp2", 1.0, 0.0),
        ("hp1", 1.0, 0.0),
        ("lp2", 0.0, 1.0),
    ],
)
def test_step_responses_start_and_end_where_the_formula_says(name, initial, final):
    from scipy import signal as sps

    tf = SEED_FORMULAS[name][0]
    # initial value theorem: y(0+) = G(s → ∞); final value: G(0)
    assert abs(continuous_response(tf, np.array([1e9]))[0]) == pytest.approx(initial, abs=1e-6)
    assert continuous_response(tf, np.array([0.0]))[0].real == pytest.approx(final, abs=1e-12)
    n = int(600 / DT)
    y = DiscreteSS(tf, DT).run(np.ones(n))
    assert y[-1] == pytest.approx(final, abs=2e-3)
    # the discrete filter is the continuous one under a first-order hold: lsim interpolates
    # its input linearly too, from 0 one frame before the step
    num, den = tf.num[0][0], tf.den[0][0]
    _, yc, _ = sps.lsim((num, den), np.r_[0.0, np.ones(n)], np.arange(n + 1) * DT)
    np.testing.assert_allclose(y, yc[1:], atol=1e-6)


def test_offline_and_frame_by_frame_filtering_agree():
    rng = np.random.default_rng(0)
    u = rng.standard_normal((2000, 3))
    v_off = Vestibular(DT)
    offline = v_off.otolith(u), v_off.scc(u)
    v_rt = Vestibular(DT)
    v_rt.reset(u[0], u[0])
    online = np.array([np.concatenate(v_rt.step(ui, ui)) for ui in u])
    np.testing.assert_allclose(online[:, :3], offline[0], atol=1e-12)
    np.testing.assert_allclose(online[:, 3:], offline[1], atol=1e-12)


def test_vestibular_starts_in_steady_state_for_a_trimmed_signal():
    f = np.tile([0.5, 0.0, -9.8], (500, 1))
    out = Vestibular(DT).otolith(f)
    np.testing.assert_allclose(out, 0.4 * f, atol=1e-9)


def test_young_meiry_models_are_the_printed_coefficients():
    d = YOUNG_MEIRY_DOFS
    assert (d["longitudinal"].a1, d["longitudinal"].a2, d["longitudinal"].threshold) == (
        1.64,
        0.21,
        0.23,
    )
    assert (d["vertical"].a2, d["vertical"].threshold, d["vertical"].diff_threshold) == (
        0.25,
        0.626,
        2.5,
    )
    assert (d["lateral"].a2, d["lateral"].threshold, d["lateral"].diff_threshold) == (
        0.20,
        0.16,
        1.5,
    )
    assert (d["roll"].a0, d["roll"].a1, d["roll"].a2, d["roll"].threshold) == (
        9.8,
        10.06,
        0.55,
        2.65,
    )
    assert (d["yaw"].a0, d["yaw"].a1, d["yaw"].a2, d["yaw"].threshold) == (9.8, 10.11, 1.10, 1.70)
    assert [d[n].forecast_s for n in ("longitudinal", "vertical", "lateral", "roll", "yaw")] == [
        0.1,
        0.15,
        0.2,
        0.3,
        0.3,
    ]
    assert [d[n].diff_threshold for n in ("longitudinal", "roll", "yaw")] == [0.15, 2.5, 0.5]


# ---- presets ---------------------------------------------------------------------------------


def test_presets_are_seed_2_numbers_key_by_key():
    b, t = load_preset("sivor", "baseline"), load_preset("sivor", "tuned")
    assert b.translational.zeta == (1.0, 1.0, 1.0) and b.translational.wn_rps == (2.5, 4.0, 4.0)
    assert b.rotational.wn_rps == (1.0, 1.0, 1.0)
    assert b.tilt.zeta == (1.0, 1.0) and b.tilt.wn_rps == (5.0, 8.0)
    assert (b.rail.zeta, b.rail.wn_rps, b.rail.travel_m) == (0.7, 0.6283, 2.0)
    assert t.translational.wn_rps == (0.782, 1.723, 1.723)
    assert t.rotational.wn_rps == (1.42, 0.75, 0.8)
    assert t.tilt.wn_rps == (1.564, 3.446)
    assert (t.rail.wn_rps, t.rail.travel_m) == (0.11, 3.5)
    assert b.tilt.rate_limit_dps == 0.0 and t.tilt.rate_limit_dps == 0.0


def test_every_preset_loads_runs_and_is_deterministic():
    names = list_presets("sivor")
    assert {"baseline", "tuned", "threshold", "tuned-tiltlimit"} <= set(names)
    rng = np.random.default_rng(1)
    cues = [
        cue(f=(rng.normal(), rng.normal(), -9.8 + rng.normal()), w=rng.normal(size=3) * 0.1)
        for _ in range(600)
    ]
    for n in names:
        runs = []
        for _ in range(2):
            m = build_mca(load_preset("sivor", n), DT)
            m.reset(cues[0])
            out = np.array([np.r_[c.pos_I_m, c.euler_rad, c.rail_m] for c in map(m.step, cues)])
            runs.append(out)
        assert np.all(np.isfinite(runs[0])), n
        assert runs[0].tobytes() == runs[1].tobytes(), n


# ---- washout analytic responses -------------------------------------------------------------


def _settle(mca, c, seconds=120.0):
    out = [mca.step(c) for _ in range(int(seconds / DT))]
    return out


@pytest.mark.parametrize("preset", ["baseline", "tuned"])
def test_sustained_longitudinal_specific_force_gives_tilt_with_g_sin_theta_equal_a(preset):
    m = ClassicalWashout(load_preset("sivor", preset), DT)
    m.reset(cue())
    a = 1.5
    out = _settle(m, cue(f=(a, 0.0, -G0_MPS2)))
    assert G0_MPS2 * math.sin(out[-1].euler_rad[1]) == pytest.approx(a, rel=1e-6)
    # lateral: the cockpit rolls left wing down to make +f_y
    m.reset(cue())
    out = _settle(m, cue(f=(0.0, a, -G0_MPS2)))
    assert -G0_MPS2 * math.sin(out[-1].euler_rad[0]) == pytest.approx(a, rel=1e-6)


def test_tilt_never_faster_than_its_rate_limit_and_still_reaches_g_sin_theta():
    p = load_preset("sivor", "tuned-tiltlimit")
    m = ClassicalWashout(p, DT)
    m.reset(cue())
    a = 3.0
    out = _settle(m, cue(f=(a, 0.0, -G0_MPS2)), seconds=200)
    pitch = np.array([o.euler_rad[1] for o in out])
    rate_dps = np.degrees(np.abs(np.diff(pitch))) / DT
    assert rate_dps.max() <= p.tilt.rate_limit_dps * (1 + 1e-9)
    assert rate_dps.max() > 0.99 * p.tilt.rate_limit_dps  # the limit is actually reached
    assert G0_MPS2 * math.sin(pitch[-1]) == pytest.approx(a, rel=1e-6)


def test_tilt_is_bounded_when_the_longitudinal_force_exceeds_g():
    p = load_preset("sivor", "baseline")
    m = ClassicalWashout(p, DT)
    m.reset(cue())
    out = _settle(m, cue(f=(12.0, 0.0, -G0_MPS2)), seconds=20)
    assert math.degrees(max(o.euler_rad[1] for o in out)) == pytest.approx(p.tilt.max_tilt_deg)
    assert m.saturated > 0


def _settled_after_a_step(p, axis: int, a: float) -> np.ndarray:
    """The commanded position on `axis` for 120 s after a step of `a` in specific force there."""
    m = ClassicalWashout(p, DT)
    m.reset(cue())
    f = np.array([0.0, 0.0, -G0_MPS2])
    f[axis] += a
    return np.array([o.pos_I_m[axis] for o in _settle(m, cue(f=f))])


def _with(p, **translational):
    return dataclasses.replace(
        p, translational=dataclasses.replace(p.translational, **translational)
    )


@pytest.mark.parametrize("preset", ["baseline", "tuned"])
@pytest.mark.parametrize("axis", [0, 1, 2])
def test_body_form_acceleration_step_washes_out_to_rest_at_a_over_wn_squared(preset, axis):
    p = _with(load_preset("sivor", preset), frame="body")
    a = 0.5
    pos = _settled_after_a_step(p, axis, a)
    wn = p.translational.wn_rps[axis]
    assert pos[-1] == pytest.approx(a / wn**2, rel=1e-4)
    assert abs(pos[-1] - pos[-2]) / DT < 1e-6  # velocity washed out


@pytest.mark.parametrize("preset", ["baseline", "tuned"])
@pytest.mark.parametrize("axis", [0, 1, 2])
def test_inertial_form_leaves_to_translation_only_what_the_tilt_does_not_make(preset, axis):
    """Classical form: a_I = R_IS·f + g. A sustained f_x (f_y) tilts the cockpit to
    sin θ = a/g, so the channel sees a·cos θ − g·sin θ = a·(cos θ − 1) and rests at that over
    ωn²; heave (no tilt) rests at a/ωn² as in the body form."""
    p = load_preset("sivor", preset)
    assert p.translational.frame == "inertial"  # the default, and the shipped presets'
    a = 0.5
    pos = _settled_after_a_step(p, axis, a)
    wn = p.translational.wn_rps[axis]
    tilt = math.asin(a / G0_MPS2)
    want = a / wn**2 if axis == 2 else a * (math.cos(tilt) - 1.0) / wn**2
    assert pos[-1] == pytest.approx(want, rel=1e-3)
    assert abs(pos[-1] - pos[-2]) / DT < 1e-6


@pytest.mark.parametrize("frame", ["inertial", "body"])
def test_third_order_break_returns_a_sustained_heave_to_neutral(frame):
    p = _with(load_preset("sivor", "baseline"), frame=frame, wb_rps=(0.5, 0.5, 0.5))
    m = ClassicalWashout(p, DT)
    m.reset(cue())
    out = _settle(m, cue(f=(0.0, 0.0, -G0_MPS2 - 2.0)), seconds=60)
    z = np.array([o.pos_I_m[2] for o in out])
    assert abs(z).max() > 0.02  # it moved: the onset is cued
    assert abs(z[-1]) < 1e-6  # and it came back, where eq. (3) alone rests at a/ωn²


def test_translational_frame_and_break_are_checked():
    with pytest.raises(ConfigError, match="translational.frame"):
        build(WashoutParams, {"name": "x", "translational": {"frame": "ned"}}, "x.yaml")
    with pytest.raises(ConfigError, match="wb_rps"):
        build(WashoutParams, {"name": "x", "translational": {"wb_rps": [0, -1, 0]}}, "x.yaml")


@pytest.mark.parametrize("preset", ["baseline", "tuned"])
@pytest.mark.parametrize("axis", [0, 1, 2])
def test_rate_step_washes_out_and_the_angle_settles_at_rate_over_wn(preset, axis):
    p = load_preset("sivor", preset)
    m = ClassicalWashout(p, DT)
    m.reset(cue())
    rate = math.radians(5.0)
    w = np.zeros(3)
    w[axis] = rate
    out = _settle(m, cue(w=w), seconds=60)
    ang = np.array([o.euler_rad[axis] for o in out])
    wn = p.rotational.wn_rps[axis]
    assert ang[-1] == pytest.approx(rate / wn, rel=1e-4)
    assert abs(ang[-1] - ang[-2]) / DT < 1e-6


def test_rail_takes_the_low_frequency_travel_within_its_limit():
    # the body form holds a sustained travel: the rail's share of it is what is checked
    p = _with(load_preset("sivor", "tuned"), frame="body")
    m = ClassicalWashout(p, DT)
    m.reset(cue())
    out = _settle(m, cue(f=(0.5, 0.0, -G0_MPS2)), seconds=300)
    assert out[-1].rail_m == pytest.approx(out[-1].pos_I_m[0], rel=1e-3)  # DC gain 1
    m.reset(cue())
    out = _settle(m, cue(f=(5.0, 0.0, -G0_MPS2)), seconds=300)
    assert max(abs(o.rail_m) for o in out) == pytest.approx(p.rail.travel_m)


def test_reset_starts_in_steady_state_for_the_initial_cue():
    m = ClassicalWashout(load_preset("sivor", "baseline"), DT)
    c0 = cue(f=(0.4, 0.0, -9.79))
    first = m.reset(c0)
    later = _settle(m, c0, seconds=5)[-1]
    np.testing.assert_allclose(later.pos_I_m, first.pos_I_m, atol=1e-12)
    np.testing.assert_allclose(later.euler_rad, first.euler_rad, atol=1e-12)


# ---- Kabanyachyi & Hrytsan: cueing along separate degrees of freedom (Fig. 4 cases) ---------

LAT = YOUNG_MEIRY_DOFS["lateral"]  # Ω_t = 0.16, Ω̇_t = 1.5


def _run_logic(om, om_dot, dt=0.01, return_s=1.0):
    logic = CueLogic(LAT, return_s)
    events = []
    for i, (a, b) in enumerate(zip(om, om_dot)):
        e = logic.update(i * dt, a, b)
        if e:
            events.append(e)
    return events


def _pulses(spec, n=1000, dt=0.01):
    """Piecewise-constant Ω̄ from (t0, t1, value) triples; Ω̄̇ small."""
    t = np.arange(n) * dt
    om = np.zeros(n)
    for t0, t1, v in spec:
        om[(t >= t0) & (t < t1)] = v
    return om, np.zeros(n)


def test_threshold_rules_opposite_sign_while_a_cue_is_simulated_is_simulated():
    om, od = _pulses([(1.0, 2.0, 0.3), (2.2, 3.0, -0.3)])  # curves 4, 5: t2, t4
    ev = _run_logic(om, od)
    assert [(e.sign, e.simulated) for e in ev] == [(1, True), (-1, True)]
    assert "opposite" in ev[1].reason


def test_threshold_rules_same_sign_while_a_cue_is_simulated_is_not():
    om, od = _pulses([(1.0, 2.0, 0.3), (2.5, 3.0, 0.3)])  # curve 1: t3 (within return_s)
    ev = _run_logic(om, od)
    assert [(e.sign, e.simulated) for e in ev] == [(1, True), (1, False)]


def test_threshold_rules_after_the_cue_completes_any_sign_is_simulated():
    om, od = _pulses([(1.0, 2.0, 0.3), (4.0, 5.0, 0.3), (7.0, 8.0, -0.3)])  # curves 2, 3: t5, t6
    ev = _run_logic(om, od)
    assert [(e.sign, e.simulated) for e in ev] == [(1, True), (1, True), (-1, True)]


def test_threshold_rules_differential_threshold_above_the_physical_one_starts_a_cue():
    n = 600
    om = np.full(n, 0.3)
    od = np.zeros(n)
    od[300:] = 2.0  # |dΩ̄/dt| rises through 1.5 while |Ω̄| > Ω_t (curves 2, 3: t3, t5)
    ev = _run_logic(om, od)
    assert [(e.kind, e.simulated) for e in ev] == [("physical", True), ("differential", True)]
    assert ev[1].t_s == pytest.approx(3.0)


def test_threshold_rules_differential_crossing_below_the_physical_threshold_is_not_perceived():
    n = 600
    om = np.full(n, 0.1)  # below Ω_t = 0.16 (curve 1, t4)
    od = np.zeros(n)
    od[300:] = 2.0
    assert _run_logic(om, od) == []


def test_threshold_rules_above_threshold_without_reaching_the_differential_one_gives_no_new_cue():
    n = 600
    om = np.full(n, 0.3)
    od = np.full(n, 1.4)  # curve 2: never reaches 1.5
    ev = _run_logic(om, od)
    assert [(e.kind, e.simulated) for e in ev] == [("physical", True)]


def test_threshold_gate_cues_a_lateral_onset_and_holds_below_threshold():
    from cosim.cueing.threshold import GateParams, ThresholdGate

    g = ThresholdGate(GateParams(), DT)
    g.reset(cue())
    tiny = [g.step(cue(f=(0.0, 0.01 * math.sin(0.5 * k * DT), -G0_MPS2))) for k in range(600)]
    assert g.events == []  # imperceptible: nothing cued
    big = [g.step(cue(f=(0.0, 1.0, -G0_MPS2))) for _ in range(240)]
    assert [(e.dof, e.sign, e.simulated) for e in g.events][:1] == [("lateral", 1, True)]
    assert big[-1].f_P_B_mps2[1] == pytest.approx(1.0, abs=0.05)
    # held, realigned through a 5 s lag: its gain at 0.5 rad/s is 1/√(1 + 2.5²) = 0.37, so the
    # cue stays well under the input's 0.01 m/s² peak (a gate passing the input would reach it)
    assert max(abs(c.f_P_B_mps2[1]) for c in tiny) < 0.006


def test_onset_delays_measure_a_known_simulator_lag_per_degree_of_freedom():
    from cosim.perception import onset_delays

    t = np.arange(0, 30, DT)
    lag = 0.1
    ramp = lambda t0: np.clip((t - t0) / 0.5, 0, 1)  # noqa: E731

    def sig(shift):
        return {
            "fx": 0.0 * t,
            "fy": 1.0 * (ramp(5 + shift) - ramp(15 + shift)),  # lateral onset, then its reverse
            "fz": -G0_MPS2 + 0.0 * t,
            "p": np.radians(8.0) * (ramp(20 + shift) - ramp(21 + shift)),
            "q": 0.0 * t,
            "r": 0.0 * t,
        }

    cols = {"t": t}
    for side, shift in (("ac", 0.0), ("sim", lag)):
        for k, v in sig(shift).items():
            cols[f"{side}_{k}"] = v
    rep = onset_delays(cols, DT)
    assert rep["lateral"]["aircraft_onsets"] >= 2 and rep["lateral"]["missed"] == 0
    assert rep["lateral"]["delay_ms_median"] == pytest.approx(100.0, abs=1000 * DT)
    assert rep["roll"]["matched"] >= 1 and rep["roll"]["delay_ms_max"] == pytest.approx(
        100.0, abs=1000 * DT
    )
    assert rep["longitudinal"]["aircraft_onsets"] == 0


def test_offline_filtering_is_scipy_dlsim_and_the_frame_by_frame_filter():
    """DiscreteSS.run (compiled) replaces scipy's dlsim for speed: the same outputs to 1e-12 of
    the signal (the sums' roundings differ), on the vestibular filters and on washout filters
    of orders 1 to 3; stepping the filter frame by frame, alone or stacked with others, gives
    them to the bit."""
    from scipy import signal as sps

    from cosim.lti import hp1, hp2, integrated, lp2
    from cosim.lti_kernel import simulate_loop

    rng = np.random.default_rng(7)
    tfs = (otolith_tf(), scc_tf(), hp1(0.5), lp2(1.0, 3.0), integrated(hp2(0.9, 1.5) * hp1(0.5), 2))
    assert {DiscreteSS(tf, 1 / 120).n for tf in tfs} == {1, 2, 3}
    for tf in tfs:
        f = DiscreteSS(tf, 1 / 120)
        u = np.cumsum(rng.normal(size=5000)) * 0.1
        x0 = np.linalg.solve(np.eye(f.n) - f.A, f.B * u[0])
        sys = (f.A, f.B[:, None], f.C[None, :], np.array([[f.D]]), f.dt_s)
        _, ref, _ = sps.dlsim(sys, u, x0=x0)
        got = f.run(u, u0=u[0])
        read_only = u.copy()
        read_only.setflags(write=False)  # e.g. a log read with np.load(mmap_mode="r")
        assert np.array_equal(f.run(read_only, u0=u[0]), got)
        scale = np.abs(ref).max()
        assert np.abs(got - ref[:, 0]).max() <= 1e-12 * scale, tf
        f.reset(u[0])
        stepped = np.array([f.step(x) for x in u])
        assert np.array_equal(got, stepped), tf
        # stacked between two other filters, fed other inputs
        stack = AxisFilters([hp1(2.0), tf, lp2(0.7, 5.0)], 1 / 120)
        stack.reset([1.0, u[0], -2.0])
        rows = np.array([stack.step([np.sin(k), x, 3.0]) for k, x in enumerate(u)])
        assert np.array_equal(got, rows[:, 1]), tf
        with pytest.raises(ValueError, match="3 filters stepped with"):
            stack.step([1.0, 2.0])  # the kernel would read past the inputs
        # compiled without reassociation: the interpreter's loop, to the bit
        assert np.array_equal(got, simulate_loop(f.A, f.B, f.C, f.D, u, x0)), tf


def _washout_variants():
    base = load_preset("sivor", "baseline")
    body = dataclasses.replace(
        base,
        name="baseline-body-form",
        translational=dataclasses.replace(base.translational, frame="body"),
    )
    tight = dataclasses.replace(
        base,
        name="baseline-clipped",
        scaling=dataclasses.replace(base.scaling, f_limit_mps2=(6.0, 4.0, 30.0)),
        tilt=dataclasses.replace(base.tilt, rate_limit_dps=3.0, max_tilt_deg=10.0),
    )
    named = [load_preset("sivor", n) for n in ("baseline", "tuned", "tuned-tiltlimit")]
    return [*named, body, tight]


@pytest.mark.parametrize("params", _washout_variants(), ids=lambda p: p.name)
def test_the_compiled_washout_step_is_the_interpreters_to_the_bit(params):
    """`ClassicalWashout.step` (compiled) against `step_python` on 3 000 frames of a random,
    sometimes violent cue (specific forces up to ±4 g, rates up to ±200 °/s, the aircraft's
    gravity turning): the same command to the last bit, the same tilt and saturation count, in
    the inertial and the body form, with and without the tilt's rate limit, the input limits
    clipping."""
    rng = np.random.default_rng(5)
    fast, slow = ClassicalWashout(params, DT), ClassicalWashout(params, DT)
    first = cue()
    for m in (fast, slow):
        m.reset(first)
    f, w, att = np.array([0.0, 0.0, -G0_MPS2]), np.zeros(3), np.zeros(2)
    for k in range(3000):
        burst = 4.0 if k % 500 > 420 else 0.5
        f = np.clip(f + rng.normal(0.0, burst, 3), -4 * G0_MPS2, 4 * G0_MPS2)
        w = np.clip(w + rng.normal(0.0, 0.05 * burst, 3), -3.5, 3.5)
        att += rng.normal(0.0, 0.01, 2)
        g_B = G0_MPS2 * np.array(
            [-math.sin(att[1]), math.sin(att[0]) * math.cos(att[1]), math.cos(att[0])]
        )
        c = Cue(f.copy(), w.copy(), np.zeros(3), g_B)
        a, b = fast.step(c), slow.step_python(c)
        got = (a.pos_I_m.tolist(), a.euler_rad.tolist(), a.rail_m)
        want = (list(map(float, b.pos_I_m)), list(map(float, b.euler_rad)), float(b.rail_m))
        assert repr(got) == repr(want), k
        assert fast.tilt == slow.tilt
    assert fast.saturated == slow.saturated
    if params.scaling.f_limit_mps2[0] < 10.0:
        assert fast.saturated > 0  # the bounds were reached
