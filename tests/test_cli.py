"""The `cosim` command: help, one-line errors, and the first run's outputs."""

import errno
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from cosim.recorder import read_csv
from tests.conftest import ROOT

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
        (
            ["fly", "--out", "o", "--bogus"],
            "cosim fly: unrecognized arguments: --bogus (see 'cosim fly --help')",
        ),
        (["fly", "--out", "o", "--path", "p"], "--path is cosim's option: give it before"),
        (["fly", "--out", "o", "--duration", "abc"], "invalid float value"),
        (["fly", "--out", "o", "--duration", "-5"], "--duration: -5 is out of range"),
        (["fly", "--out", "o", "--duration", "0"], "--duration: 0 is out of range"),
        (["fly", "--out", "o", "--duration", "0.001"], "--duration: 0.001 s records fewer"),
        (["fly", "--out", "o", "--aircraft", "concorde"], "no such aircraft 'concorde'"),
        (["fly", "--out", "o", "--rate", "0"], "--rate: 0 is out of range"),
        (["nonsense"], "invalid choice"),
        (
            ["fly", "--out", "o", "--platform", "ffs", "--mca", "tuned"],
            "--mca tuned: not a preset of platform ffs (allowed: baseline, threshold",
        ),
        (["bench", "--platform", "ffs"], "--mca tuned: not a preset of platform ffs"),
        (["bench", "--tune", "nonesuch"], "no such tune 'nonesuch'"),
    ],
)
def test_bad_input_gives_one_line_and_exit_2(cosim_main, tmp_path, args, needle):
    code, out, err = cosim_main(*args)
    assert code == 2
    assert needle in err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert not (tmp_path / "o").exists()


def test_cosims_own_options_are_the_ones_its_usage_line_shows():
    """TOP_OPTIONS, which an option given after the command is checked against, is what the
    top-level parser takes."""
    import re

    from cosim.cli import TOP_OPTIONS, build_parser

    usage = build_parser().format_usage()
    assert set(re.findall(r"\[(--[a-z-]+)", usage)) == set(TOP_OPTIONS)


def test_a_mistake_in_the_input_is_answered_before_the_filter_and_plot_libraries_load(tmp_path):
    """python-control, scipy.signal and matplotlib (2 s of imports) load when a filter or figure
    is first made: a usage error is answered without them."""
    probe = (
        "import sys\n"
        "from cosim.cli import main\n"
        "code = main(sys.argv[1:])\n"
        "heavy = ('control', 'scipy.signal', 'matplotlib')\n"
        "print(code, [m for m in heavy if m in sys.modules])\n"
    )
    for argv in (
        ["fly", "--out", "o", "--rate", "0"],
        ["fly", "--out", "o", "--aircraft", "concorde"],
        ["replay", str(tmp_path / "none.csv"), "--mca", "tuned", "--out", "r"],
        ["campaign", str(tmp_path / "none.yaml"), "--out", "c"],
    ):
        p = subprocess.run(
            [sys.executable, "-c", probe, *argv],
            capture_output=True,
            text=True,
            cwd=tmp_path,
            env={**os.environ, "PYTHONPATH": str(ROOT)},
            timeout=120,
        )
        assert p.stdout.strip() == "2 []", (argv, p.stdout, p.stderr)


def test_fly_writes_a_physical_log_and_summary(cosim_main, tmp_path):
    code, out, err = cosim_main("fly", "--aircraft", "f16", "--duration", "30", "--out", "run")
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
    "argv, files, both",
    [
        (["list"], [], False),
        (["delay-test", "--axis", "pitch", "--out", "d"], ["d/delay.json"], False),
        (["campaign", "checkout", "--out", "c", "--workers", "1"], ["c/report.md"], True),
    ],
)
def test_a_reader_that_went_away_is_no_error(tmp_path, argv, files, both):
    """`cosim list | head -1`, `cosim campaign ... 2>&1 | head -1`: the reader of stdout (and
    stderr) is gone before the first line; the job still writes its files and exits with its
    own status, not an internal error."""
    r, w = os.pipe()
    os.close(r)  # every write to w now fails with EPIPE
    try:
        p = subprocess.run(
            [sys.executable, "-m", "cosim", *argv],
            stdout=w,
            stderr=w if both else subprocess.PIPE,
            text=True,
            cwd=tmp_path,
            # buffered, as a pipe is by default: the last lines leave at the final flush
            env={**os.environ, "PYTHONPATH": str(ROOT), "PYTHONUNBUFFERED": ""},
            timeout=300,
        )
    finally:
        os.close(w)
    assert p.returncode == 0 and not p.stderr, p.stderr
    assert all((tmp_path / f).is_file() for f in files)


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
def test_an_option_out_of_its_range_is_one_line_naming_it(cosim_main, tmp_path, argv, option):
    code, out, err = cosim_main(*argv)
    assert code == 2, err
    assert err.count("\n") == 1 and option in err and "internal error" not in err, err
    assert not any(tmp_path.iterdir())  # nothing flown, nothing written


@pytest.mark.parametrize(
    "command",
    [
        ["fly", "--aircraft", "f16", "--duration", "1", "--out"],
        ["campaign", "checkout", "--out"],
        ["delay-test", "--axis", "roll", "--out"],
        ["bode", "--out"],
        ["session", "--duration", "1", "--record"],
    ],
)
@pytest.mark.parametrize(
    "place, needle",
    [
        ("a_file", "exists and is not a folder"),
        ("a_file/run", "a_file is a file, not a folder"),
        ("/proc/cosim-nowhere/run", "cannot write in /proc"),
    ],
)
def test_an_output_folder_that_cannot_be_written_is_refused_before_anything_runs(
    cosim_main, tmp_path, command, place, needle
):
    (tmp_path / "a_file").write_text("mine\n")
    code, out, err = cosim_main(*command, place)
    assert code == 2, err
    assert err.count("\n") == 1 and needle in err and f"--{command[-1][2:]} {place}" in err, err
    assert (tmp_path / "a_file").read_text() == "mine\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a_file"]  # nothing flown or written


def test_a_read_only_output_folder_is_refused(cosim_cli, tmp_path):
    if os.geteuid() == 0:
        pytest.skip("root writes into a read-only folder (the /proc case covers root)")
    ro = tmp_path / "ro"
    ro.mkdir(mode=0o555)
    code, out, err = cosim_cli("fly", "--duration", "1", "--out", "ro/run")
    assert code == 2 and "cannot write in ro" in err, err


def _tmpfs(path: Path, size: str) -> bool:
    path.mkdir()
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(path)])
    return r.returncode == 0


@pytest.fixture
def full_disk(tmp_path):
    """A 256 KiB file system: a 5 s log on the arm (about 850 kB) fills it."""
    disk = tmp_path / "disk"
    if not _tmpfs(disk, "256k"):
        pytest.skip("cannot mount a tmpfs here (needs root); the write's clean-up is unit-tested")
    yield disk
    subprocess.run(["umount", str(disk)], check=True)


def _pybullet_clients() -> list[int]:
    from cosim.platforms.bullet import pb

    return [c for c in range(64) if pb.isConnected(c)]


def test_a_full_disk_is_one_line_naming_the_file_and_leaves_no_debris(cosim_main, full_disk):
    (full_disk / "earlier.txt").write_text("kept\n")
    clients = _pybullet_clients()
    argv = ("fly", "--duration", "5", "--mca", "baseline", "--out", "run")
    code, out, err = cosim_main(*argv, cwd=full_disk)
    assert _pybullet_clients() == clients  # the failed run let its PyBullet client go
    assert code == 2, err
    assert err == "cosim: error: run/log.csv: No space left on device\n"
    assert sorted(p.name for p in full_disk.rglob("*")) == ["earlier.txt", "run"]
    assert (full_disk / "earlier.txt").read_text() == "kept\n"


def test_a_write_that_fails_keeps_the_old_file_and_leaves_no_temporary(tmp_path):
    from cosim.recorder import write_atomic, write_atomic_chunks

    target = tmp_path / "log.csv"
    write_atomic(target, "old\n")

    def chunks():
        yield "new, half"
        raise OSError(errno.ENOSPC, "No space left on device")

    with pytest.raises(OSError) as e:
        write_atomic_chunks(target, chunks())
    assert e.value.errno == errno.ENOSPC and e.value.filename == str(target)
    assert target.read_text() == "old\n" and [p.name for p in tmp_path.iterdir()] == ["log.csv"]


@pytest.mark.parametrize(
    "display, needle",
    [
        (None, "no display (DISPLAY is not set)"),
        (":987", "no X server answers on DISPLAY=:987"),
        ("nonsense", "DISPLAY=nonsense is not an X display name"),
    ],
)
def test_a_gui_session_without_a_display_says_so(tmp_path, display, needle):
    """In a process of its own: PyBullet ends the whole process when no display answers."""
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    if display is not None:
        env["DISPLAY"] = display
    p = subprocess.run(
        [sys.executable, "-m", "cosim", "session", "--gui", "--duration", "1"],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        env=env,
        timeout=120,
    )
    assert p.returncode == 2, p.stderr
    assert p.stderr.count("\n") == 1 and needle in p.stderr and "xvfb-run" in p.stderr


def test_a_bench_json_into_a_folder_is_refused_before_the_bench_runs(cosim_cli, tmp_path):
    (tmp_path / "d").mkdir()
    code, out, err = cosim_cli("bench", "--duration", "1", "--json", "d")
    assert code == 2 and err == "cosim: error: --json d: is a folder, allowed a file name\n", err


def test_a_write_that_fails_names_the_file_not_its_temporary(tmp_path):
    from cosim.recorder import write_atomic

    (tmp_path / "taken").mkdir()  # os.replace cannot put a file over a folder
    with pytest.raises(OSError) as e:
        write_atomic(tmp_path / "taken", "x")
    assert e.value.filename == str(tmp_path / "taken")
    assert [p.name for p in tmp_path.iterdir()] == ["taken"]


@pytest.mark.skipif(shutil.which("Xvfb") is None, reason="needs Xvfb (.ci/run installs it)")
def test_a_local_x_server_on_its_abstract_socket_alone_is_found():
    from cosim.cli import display_problem

    # no socket file, as in some containers: only Linux's abstract socket of the same name
    xvfb = subprocess.Popen(
        ["Xvfb", "-displayfd", "1", "-nolisten", "unix", "-screen", "0", "64x64x24"],
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
        text=True,
    )
    try:
        n = xvfb.stdout.readline().strip()
        assert n and not Path(f"/tmp/.X11-unix/X{n}").exists()
        assert display_problem(f":{n}") is None
    finally:
        xvfb.terminate()
        xvfb.wait(timeout=10)
