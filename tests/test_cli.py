"""The `cosim` command: help, one-line errors, and the first run's outputs."""

import json

import numpy as np
import pytest

from cosim.recorder import read_csv

FIRST_COLUMNS = (
    "t,segment,ac_fx,ac_fy,ac_fz,ac_p,ac_q,ac_r,alt_m,heading_deg,pitch_deg,roll_deg,nz_g"
)


def test_help_lists_the_commands(cosim_cli):
    code, out, _ = cosim_cli("--help")
    assert code == 0 and "fly" in out
    code, out, _ = cosim_cli("fly", "--help")
    assert code == 0 and "--aircraft" in out and "--duration" in out and "--out" in out


@pytest.mark.parametrize(
    "args,needle",
    [
        (["fly", "--out", "o", "--bogus"], "unrecognized arguments: --bogus"),
        (["fly", "--out", "o", "--duration", "abc"], "invalid float value"),
        (["fly", "--out", "o", "--duration", "-5"], "duration_s: -5 is out of range"),
        (["fly", "--out", "o", "--aircraft", "concorde"], "no such aircraft 'concorde'"),
        (["fly", "--out", "o", "--rate", "0"], "base_hz: 0 is out of range"),
        (["nonsense"], "invalid choice"),
    ],
)
def test_bad_input_gives_one_line_and_exit_2(cosim_cli, tmp_path, args, needle):
    code, out, err = cosim_cli(*args)
    assert code == 2
    assert needle in err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert not (tmp_path / "o").exists()


def test_fly_writes_a_physical_log_and_summary(cosim_cli, tmp_path):
    code, out, err = cosim_cli("fly", "--aircraft", "f16", "--duration", "30", "--out", "run")
    assert code == 0, err
    log = read_csv(tmp_path / "run" / "log.csv")
    header = (tmp_path / "run" / "log.csv").read_text().splitlines()[0]
    assert header.startswith(FIRST_COLUMNS)
    assert len(log["t"]) == 30 * 120
    assert log["t"][-1] == pytest.approx(30.0)
    assert set(log["segment"]) == {"level"}
    # trimmed level flight at the eye point: about -1 g down, nothing sideways, no rotation
    assert np.all(np.abs(log["ac_fz"] + 9.77) < 0.05)
    assert np.all(np.abs(log["ac_fy"]) < 0.01)
    assert np.abs(np.c_[log["ac_p"], log["ac_q"], log["ac_r"]]).max() < 1e-3
    assert np.ptp(log["alt_m"]) < 5.0 and np.all(np.abs(log["nz_g"] - 1) < 0.01)
    summ = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert summ["aircraft"] == "f16" and summ["frames"] == 3600 and summ["seed"] == 0
    assert summ["versions"]["jsbsim"] and len(summ["config_hash"]) == 16
    assert summ["realtime"]["frames"] == 3600


def test_two_runs_of_the_same_setup_give_identical_bytes(tmp_path):
    from cosim.jobs.fly import fly
    from cosim.run import RunSpec

    spec = RunSpec(aircraft="f16", duration_s=5.0)
    a = fly(spec, tmp_path / "a") / "log.csv"
    b = fly(spec, tmp_path / "b") / "log.csv"
    assert a.read_bytes() == b.read_bytes()


def test_python_m_cosim_version(cosim_cli):
    code, out, _ = cosim_cli("--version")
    assert code == 0 and out.startswith("cosim ")


@pytest.mark.parametrize(
    "argv, option",
    [
        (["bode", "--discrete", "--rate", "0", "--out", "b"], "--rate"),
        (["bode", "--discrete", "--rate", "nan", "--out", "b"], "--rate"),
        (["bode", "--discrete", "--rate", "-120", "--out", "b"], "--rate"),
        (["delay-test", "--extra-latency-ms", "nan", "--out", "d"], "--extra-latency-ms"),
        (["delay-test", "--extra-latency-ms", "inf", "--out", "d"], "--extra-latency-ms"),
        (["delay-test", "--extra-latency-ms", "1e7", "--out", "d"], "--extra-latency-ms"),
        (["bench", "--duration", "-1"], "--duration"),
        (["bench", "--duration", "nan"], "--duration"),
        (["bench", "--campaign-s", "-1"], "--campaign-s"),
        (["session", "--duration", "nan"], "--duration"),
        (["fly", "--seed", "-5", "--duration", "1", "--out", "f"], "seed"),
    ],
)
def test_an_option_out_of_its_range_is_one_line_naming_it(cosim_cli, tmp_path, argv, option):
    code, out, err = cosim_cli(*argv)
    assert code == 2, err
    assert err.count("\n") == 1 and option in err and "internal error" not in err, err
    assert not any(tmp_path.iterdir())  # nothing flown, nothing written
