"""The JSBSim adapter and the pilot-station cue, against physics and JSBSim's own output."""

import dataclasses
import json
import os
import subprocess
import sys

import numpy as np
import pytest

from cosim.aircraft import Aircraft, AircraftError, load_config
from cosim.frames import FT_TO_M, G0_MPS2
from cosim.pilot_station import cue_at_eye
from cosim.signals import Controls

AIRCRAFT = ["f16", "global5000", "b737"]


@pytest.mark.parametrize("name", AIRCRAFT)
def test_each_aircraft_trims_and_holds_level_flight_hands_off(name):
    ac = Aircraft(load_config(name))
    ic = ac.cfg.initial
    s = ac.state
    assert s.alt_m == pytest.approx(ic.alt_m, abs=0.01)
    assert s.vt_mps == pytest.approx(ic.vt_mps, abs=0.01)
    for _ in range(10 * 120):
        s = ac.step()
    # trimmed means steady: 10 s later still at the same height and speed, wings level
    assert s.alt_m == pytest.approx(ic.alt_m, abs=5.0)
    assert s.vt_mps == pytest.approx(ic.vt_mps, abs=1.0)
    assert abs(np.degrees(s.roll_rad)) < 0.5


@pytest.mark.parametrize("name", AIRCRAFT)
def test_level_trim_specific_force_is_gravity_along_the_pitched_body(name):
    ac = Aircraft(load_config(name))
    s = ac.step()
    f = cue_at_eye(s).f_P_B_mps2
    th, g = s.pitch_rad, s.g_mps2
    expected = g * np.array([np.sin(th), 0.0, -np.cos(th)])
    # 0.5 % of g: Earth rotation and path curvature account for ~0.4 % at the equator
    assert np.abs(f - expected).max() < 0.005 * g
    assert s.nz_g == pytest.approx(1.0, abs=0.012)


def test_steady_coordinated_60_deg_turn_pulls_2g_without_side_force():
    cfg = load_config("f16")
    ac = Aircraft(cfg)
    ac.reset(dataclasses.replace(cfg.initial, bank_deg=60.0))
    s = ac.step()
    f = cue_at_eye(s).f_P_B_mps2
    assert np.degrees(s.roll_rad) == pytest.approx(60.0, abs=0.5)
    assert abs(f[2]) == pytest.approx(2 * G0_MPS2, rel=0.03)
    assert abs(f[1]) < 0.3


def test_transport_trims_in_a_30_deg_turn():
    cfg = load_config("b737")
    ac = Aircraft(cfg)
    s = ac.reset(dataclasses.replace(cfg.initial, bank_deg=30.0))
    f = cue_at_eye(s).f_P_B_mps2
    assert abs(f[2]) == pytest.approx(G0_MPS2 / np.cos(np.radians(30)), rel=0.03)


def test_cue_matches_jsbsim_a_pilot_of_the_next_step_over_a_maneuvering_flight():
    ac = Aircraft(load_config("f16"))
    trim = ac.trim_controls
    errs, peak_q = [], 0.0
    for k in range(20 * 120):
        t = k / 120
        c = Controls(
            elevator=-0.25 * np.sin(2 * np.pi * 0.2 * t) - 0.1,  # pulls and pushes, about 1-3 g
            aileron=0.2 * np.sin(2 * np.pi * 0.1 * t),
            rudder=0.0,
            throttle=trim.throttle,
        )
        mine = cue_at_eye(ac.state).f_P_B_mps2
        s = ac.step(c)
        jsb = (
            np.array([ac.get_property(f"accelerations/a-pilot-{a}-ft_sec2") for a in "xyz"])
            * FT_TO_M
        )
        errs.append(np.abs(mine - jsb).max())
        peak_q = max(peak_q, abs(s.omega_B_rps[1]))
    assert peak_q > 0.1, "the flight must actually manoeuvre"
    # residual: JSBSim combines this step's rates with last step's forces in its ω×(ω×r) term
    assert max(errs) < 1e-3 * G0_MPS2


def test_eye_point_is_read_from_the_model():
    s = Aircraft(load_config("f16")).state
    # the f16 eye point is about 12.0 ft forward and 2.8 ft above the CG
    assert s.r_eye_B_m[0] == pytest.approx(12.0 * FT_TO_M, abs=0.1)
    assert s.r_eye_B_m[2] == pytest.approx(-2.8 * FT_TO_M, abs=0.1)


def test_failed_trim_names_the_aircraft_and_condition():
    cfg = load_config("f16")
    bad = dataclasses.replace(
        cfg, initial=dataclasses.replace(cfg.initial, alt_m=18000.0, vt_mps=40.0)
    )
    with pytest.raises(AircraftError, match=r"f16: trim failed at 18000 m, 40 m/s"):
        Aircraft(bad)


def test_nan_controls_become_an_error_not_a_silent_nan():
    ac = Aircraft(load_config("f16"))
    with pytest.raises(AircraftError, match="f16: .*(not finite|returned False)"):
        for _ in range(120):
            ac.step(Controls(elevator=float("nan"), throttle=0.5))


def test_models_write_no_files_in_the_working_directory(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    for name in AIRCRAFT:
        ac = Aircraft(load_config(name))
        for _ in range(30):
            ac.step()
    assert os.listdir(tmp_path) == []


OWN_PORTS = """
import glob, os, re
def own_ports():
    inodes = set()
    for fd in glob.glob("/proc/self/fd/*"):
        try:
            m = re.fullmatch(r"socket:\\[(\\d+)\\]", os.readlink(fd))
        except OSError:
            continue
        if m:
            inodes.add(m.group(1))
    ports = set()
    for table in ("tcp", "tcp6", "udp", "udp6"):
        try:
            rows = open(f"/proc/net/{table}").read().splitlines()[1:]
        except OSError:
            continue
        ports |= {int(r.split()[1].rsplit(":", 1)[1], 16) for r in rows if r.split()[9] in inodes}
    return ports
"""
STOCK_737_PORTS = {5137, 5139}  # the <input> and <output> sockets of JSBSim's own 737


def test_two_aircraft_with_sockets_removed_load_side_by_side():
    ns: dict = {}
    exec(OWN_PORTS, ns)
    a, b = Aircraft(load_config("b737")), Aircraft(load_config("b737"))
    a.step(), b.step()
    assert a.state.alt_m == b.state.alt_m
    assert not ns["own_ports"]() & STOCK_737_PORTS
    # the check sees them: JSBSim's stock 737, in a process of its own, opens both
    stock = OWN_PORTS + (
        "import jsbsim\n"
        "fdm = jsbsim.FGFDMExec(jsbsim.get_default_root_dir())\n"
        "fdm.set_debug_level(0)\n"
        "fdm.load_model('737')\n"
        "fdm.run_ic()\n"
        "print(sorted(own_ports()))\n"
    )
    out = subprocess.run([sys.executable, "-c", stock], capture_output=True, text=True, timeout=120)
    assert STOCK_737_PORTS <= set(json.loads(out.stdout.strip().splitlines()[-1])), out.stderr


def test_reset_after_a_flight_trims_like_a_fresh_load():
    fresh = Aircraft(load_config("b737")).state
    ac = Aircraft(load_config("b737"))
    for _ in range(120 * 60):  # a minute of pulling and rolling at high power burns fuel
        ac.step(Controls(elevator=-0.05, aileron=0.02, rudder=0.0, throttle=0.9))
    again = ac.reset()
    assert again.alt_m == fresh.alt_m and again.vt_mps == pytest.approx(fresh.vt_mps, abs=1e-9)
    assert again.pitch_rad == pytest.approx(fresh.pitch_rad, abs=1e-9)
    np.testing.assert_allclose(again.f_cg_B_mps2, fresh.f_cg_B_mps2, atol=1e-9)


@pytest.mark.parametrize("name, least_dps", [("f16", 0.3), ("b737", 4.0), ("global5000", 3.0)])
def test_a_negative_rudder_command_yaws_the_nose_right(name, least_dps):
    """JSBSim's sign, which the keyboard's yaw keys follow: rudder −0.3 from trim, 1.25 s."""
    ac = Aircraft(load_config(name))
    t = ac.trim_controls
    for _ in range(120):
        ac.step(t)
    r = []
    for _ in range(150):
        ac.step(Controls(t.elevator, t.aileron, -0.3, t.throttle))
        r.append(ac.state.omega_B_rps[2])
    assert np.degrees(max(r)) > least_dps and np.degrees(min(r)) > -0.01


def test_the_compiled_state_and_eye_cue_are_the_interpreters_to_the_bit():
    """The f16 rolled and pulled for 4 s (rates, accelerations and the eye's lever arm all
    non-zero): each frame's state vectors against the properties JSBSim gives, converted as
    written (`frames.structural_to_body_m`, forces over mass), and the eye cue against its
    interpreter's form to the bit and against numpy's cross products to 1e-12 of the signal."""
    from cosim.frames import LBF_TO_N, SLUG_TO_KG, structural_to_body_m
    from cosim.pilot_station import cue_at_eye_python

    ac = Aircraft(load_config("f16"))
    get = ac.get_property
    for k in range(480):
        s = ac.step(Controls(elevator=-0.3, aileron=0.2 if k < 240 else -0.2, throttle=0.8))
        k_f = LBF_TO_N / (get("inertia/mass-slugs") * SLUG_TO_KG)
        f_cg = [get(f"forces/fb{a}-total-lbs") * k_f for a in "xyz"]
        eye = [get(f"metrics/eyepoint-{a}-in") - get(f"inertia/cg-{a}-in") for a in "xyz"]
        r_eye = structural_to_body_m(np.array(eye))
        assert repr(s.f_cg_B_mps2.tolist()) == repr(f_cg)
        assert repr(s.r_eye_B_m.tolist()) == repr(r_eye.tolist())
        fast, slow = cue_at_eye(s), cue_at_eye_python(s)
        for a, b in zip(dataclasses.astuple(fast), dataclasses.astuple(slow)):
            assert repr(np.asarray(a).tolist()) == repr(np.asarray(b).tolist())
        w, wd, r = s.omega_B_rps, s.omega_dot_B_rps2, s.r_eye_B_m
        f = s.f_cg_B_mps2 + np.cross(wd, r) + np.cross(w, np.cross(w, r))
        np.testing.assert_allclose(fast.f_P_B_mps2, f, rtol=0, atol=1e-12 * np.abs(f).max())
    assert np.abs(s.omega_dot_B_rps2).max() > 0.01 and np.abs(s.omega_B_rps).max() > 0.05
