"""`cosim replay` and `cosim bode`: an MCA on a recorded F-16 flight, checked independently."""

import csv
import math

import numpy as np
import pytest
from scipy import signal as sps

from cosim.jobs.fly import fly
from cosim.metrics import CHANNELS, flight_metrics
from cosim.recorder import read_csv
from cosim.run import RunSpec


@pytest.fixture(scope="module")
def replayed(tmp_path_factory):
    from cosim.jobs.replay import replay

    d = tmp_path_factory.mktemp("rp")
    fly(RunSpec("f16", plan="fighter", profile="aggressive"), d / "flight")
    replay(d / "flight" / "log.csv", "sivor", "tuned", d / "replay")
    return read_csv(d / "replay" / "log.csv")


def test_replay_writes_every_design_column(replayed):
    need = (
        "t segment ac_fx ac_fy ac_fz ac_p ac_q ac_r sim_fx sim_fy sim_fz sim_p sim_q sim_r".split()
    )
    need += [f"vest_{s}_{a}" for s in ("ac", "sim") for a in ("fx", "fy", "fz", "p", "q", "r")]
    need += "alt_m heading_deg pitch_deg roll_deg nz_g rail_m".split()
    assert set(need) <= set(replayed)
    for n in need[2:]:
        assert np.all(np.isfinite(replayed[n])), n


def test_replay_of_a_platform_run_keeps_no_column_of_the_real_platform(tmp_path):
    """A log flown with one MCA on the arm, replayed with another on the ideal platform: the
    aircraft's columns as recorded, every motion column the replayed MCA's own (no joints,
    clearance or pose of the run that recorded the log), the rail where the MCA puts it."""
    from cosim.jobs.replay import replay

    spec = RunSpec(
        "f16", plan="checkout", profile="smooth", mca="baseline", platform="sivor", duration_s=4.0
    )
    fly(spec, tmp_path / "flight")
    src = read_csv(tmp_path / "flight" / "log.csv")
    assert {"q_a1_rad", "lim_x_m", "pose_x_m", "clearance_m"} <= set(src)
    replay(tmp_path / "flight" / "log.csv", "sivor", "tuned", tmp_path / "replay")
    out = read_csv(tmp_path / "replay" / "log.csv")
    real = ("q_", "lim_", "pose_")
    assert not [c for c in out if c.startswith(real)]
    assert not {"collision", "clearance_m", "saturated", "halted"} & set(out)
    for c in ("t", "ac_fx", "ac_q", "alt_m", "nz_g", "ctl_elevator", "north_m"):
        assert np.array_equal(out[c], src[c]), c
    assert np.array_equal(out["rail_m"], out["cmd_rail_m"])
    assert not np.array_equal(out["cmd_x_m"], src["cmd_x_m"])  # tuned, not the baseline's


def test_vestibular_columns_match_an_independent_lsim_of_the_seed_formulas(replayed):
    t = replayed["t"] - replayed["t"][0]
    oto = ([4.0, 0.4], [0.08, 5.016, 1.0])
    scc = ([458.4, 0.0, 0.0], [458.4, 85.73, 1.0])
    for side in ("ac", "sim"):
        for col, tf in (
            (f"{side}_fz", oto),
            (f"{side}_fx", oto),
            (f"{side}_q", scc),
            (f"{side}_p", scc),
        ):
            u = replayed[col]
            # start in steady state: subtract the initial level, filter, add the DC gain's part back
            dc = tf[0][-1] / tf[1][-1]
            _, y, _ = sps.lsim(tf, u - u[0], t)
            want = y + dc * u[0]
            got = replayed[f"vest_{col}"]
            scale = max(np.abs(want).max(), 1e-9)
            assert np.abs(got - want).max() < 1e-3 * scale + 1e-6, col


def test_metrics_recomputed_with_plain_numpy(replayed):
    rows = {(r["segment"], r["channel"]): r for r in flight_metrics(replayed)}
    # the SIVOR study's definitions, written out: otoliths in m/s² masked at 0.08, canals in
    # °/s at 3
    channels = {
        **{f"otolith_{a}": (f"vest_ac_f{a}", f"vest_sim_f{a}", 0.08, 1.0) for a in "xyz"},
        **{
            f"scc_{x}": (f"vest_ac_{r}", f"vest_sim_{r}", 3.0, 180.0 / math.pi)
            for x, r in zip("xyz", "pqr")
        },
    }
    assert set(channels) == set(CHANNELS)
    for ch, (ac, sim, thr, k) in channels.items():
        a, f = replayed[ac] * k, replayed[sim] * k
        e = a - f
        e[np.abs(e) <= thr] = 0.0
        assert rows[("whole", ch)]["rmse"] == pytest.approx(math.sqrt(np.mean(e * e)), rel=1e-12)
        assert rows[("whole", ch)]["rxy"] == pytest.approx(
            np.dot(a, f) / math.sqrt(np.dot(a, a) * np.dot(f, f)), rel=1e-12
        )
        sel = replayed["segment"] == "loop"
        e2 = a[sel] - f[sel]
        e2[np.abs(e2) <= thr] = 0.0
        assert rows[("loop", ch)]["rmse"] == pytest.approx(math.sqrt(np.mean(e2 * e2)), rel=1e-12)


def test_washout_cues_the_fighter_forward_force_in_phase(replayed):
    # the SIVOR study and an earlier scratch study: whole-flight Rxy on otolith x is high and
    # positive; a negative value would be a sign error in tilt or in the frame change. (0.69 for
    # the tuned preset in the classical form, 0.85 in the body form: the classical form's surge,
    # which the rotational channel's pitch in a pull asks for, is not in phase with f_x.)
    rows = {(r["segment"], r["channel"]): r for r in flight_metrics(replayed)}
    assert rows[("whole", "otolith_x")]["rxy"] > 0.6
    assert set(r[0] for r in rows) == {"whole", "turn180", "turn360", "loop", "immelmann"}


def test_replay_rejects_a_log_without_the_cue_columns(tmp_path, cosim_main):
    bad = tmp_path / "bad.csv"
    bad.write_text("t,alt_m\n0,1\n0.1,2\n0.2,3\n")
    code, _, err = cosim_main("replay", str(bad), "--mca", "tuned", "--out", "o")
    assert code == 2 and "missing columns ac_fx" in err and "bad.csv" in err
    assert len(err.strip().splitlines()) == 1 and not (tmp_path / "o").exists()


def test_bode_csv_matches_the_seed_formula(tmp_path):
    from cosim.jobs.bode import bode

    out = bode("sivor", ["baseline", "tuned"], tmp_path)
    with open(out / "bode.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert {r["channel"] for r in rows} == {"translational", "rotational", "tilt", "rail"}
    assert {r["mca"] for r in rows} == {"baseline", "tuned"}
    sel = [
        r
        for r in rows
        if r["mca"] == "tuned" and r["channel"] == "translational" and r["axis"] == "x"
    ]
    w = np.array([float(r["omega_rps"]) for r in sel])
    mag = np.array([float(r["mag_db"]) for r in sel])
    # the printed filter, written out: s² / (s² + 2·0.782·s + 0.782²) at s = jω
    s = 1j * w
    h = s**2 / (s**2 + 2 * 1.0 * 0.782 * s + 0.782**2)
    np.testing.assert_allclose(mag, 20 * np.log10(np.abs(h)), atol=1e-9)
    phase = np.array([float(r["phase_deg"]) for r in sel])
    np.testing.assert_allclose(phase, np.degrees(np.angle(h)), atol=1e-6)
    assert (out / "bode.png").stat().st_size > 20_000


# ---- the translational channel's two forms, in a steady coordinated turn -------------------


@pytest.fixture(scope="module")
def turn60(tmp_path_factory):
    """The F-16 into the smooth plan's first turn: 60° bank (2 g level), 38 s steady."""
    d = tmp_path_factory.mktemp("turn")
    fly(RunSpec("f16", plan="fighter", profile="smooth", duration_s=50.0), d)
    return read_csv(d / "log.csv")


@pytest.mark.parametrize("preset", ["baseline", "tuned"])
def test_classical_form_gives_no_sustained_sway_in_a_coordinated_turn(turn60, preset):
    """In a steady coordinated turn f_y ≈ 0. The body form's input a_y = f_y + g·sin φ holds the
    cockpit at g·sin φ/ωn² (0.53 m on the baseline's ωn = 4 rad/s); the classical form's sway
    comes back to neutral once the roll-in has washed out, and its false lateral force at
    roll-in (simulator − aircraft) is no larger."""
    import dataclasses

    from cosim.cueing import load_preset
    from cosim.ideal import ideal_platform

    t, roll = turn60["t"], turn60["roll_deg"]
    t_in = t[np.argmax(np.asarray(turn60["segment"]) == "turn180")]
    t_banked = t[np.argmax(roll > 59.0)]
    steady = t > t_banked + 10.0
    assert abs(np.mean(roll[steady]) - 60.0) < 2.5 and np.ptp(turn60["ac_fy"][steady]) < 1.0
    roll_in = (t >= t_in) & (t < t_banked + 2.0)
    p = load_preset("sivor", preset)
    runs = {}
    for frame in ("body", "inertial"):
        tr = dataclasses.replace(p.translational, frame=frame)
        runs[frame], _ = ideal_platform(turn60, dataclasses.replace(p, translational=tr))
    wn_y = p.translational.wn_rps[1]
    phi = np.radians(roll[steady])
    body_sway = runs["body"]["cmd_y_m"][steady]
    want = (turn60["ac_fy"][steady] + 9.80665 * np.sin(phi)) / wn_y**2
    assert np.abs(body_sway - want).max() < 0.1 * np.abs(want).mean()
    assert np.abs(runs["inertial"]["cmd_y_m"][steady]).max() < 0.05
    false = {k: np.abs(r["sim_fy"] - r["ac_fy"])[roll_in].max() for k, r in runs.items()}
    assert false["inertial"] < false["body"]
