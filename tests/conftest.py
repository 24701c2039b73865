import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture
def cosim_cli(tmp_path):
    """Run the `cosim` command in a subprocess; returns (exit code, stdout, stderr)."""
    import subprocess

    def run(*args: str, cwd: Path | None = None):
        p = subprocess.run(
            [sys.executable, "-m", "cosim", *args],
            capture_output=True,
            stdin=subprocess.DEVNULL,
            text=True,
            cwd=cwd or tmp_path,
            env={**os.environ, "PYTHONPATH": str(ROOT)},
            timeout=600,
        )
        return p.returncode, p.stdout, p.stderr

    return run


@pytest.fixture
def cosim_main(tmp_path, capfd):
    """The `cosim` command's main() in this process, in tmp_path (or cwd); returns (exit code,
    stdout, stderr) as cosim_cli does, without starting a Python and importing the chain again
    (3 s of a short job). For what the command answers; how its process starts, stops and
    exits is cosim_cli's."""
    import signal

    from cosim import cli

    def run(*args: str, cwd: Path | None = None):
        here, term = os.getcwd(), signal.getsignal(signal.SIGTERM)
        path = os.environ.get("COSIM_PATH")  # --path adds to it
        capfd.readouterr()  # at the descriptors: what C code and pool workers write too
        os.chdir(cwd or tmp_path)
        try:
            code = cli.main(list(args))
        except SystemExit as e:  # argparse's answer to a usage mistake; as the interpreter maps it
            code = 0 if e.code is None else e.code if isinstance(e.code, int) else 1
        finally:
            os.chdir(here)
            signal.signal(signal.SIGTERM, term)
            if path is None:
                os.environ.pop("COSIM_PATH", None)
            else:
                os.environ["COSIM_PATH"] = path
        out, err = capfd.readouterr()
        return code, out, err

    return run


def same_but_clearance(a, b) -> bool:
    """Two PlatformFrames equal to the bit in every field but the clearance."""
    return (
        a.f_B_mps2.tolist() == b.f_B_mps2.tolist()
        and a.omega_B_rps.tolist() == b.omega_B_rps.tolist()
        and a.q.tolist() == b.q.tolist()
        and (a.collision, a.saturated, a.halted) == (b.collision, b.saturated, b.halted)
        and [*a.lim.pos_I_m, *a.lim.euler_rad, a.lim.rail_m]
        == [*b.lim.pos_I_m, *b.lim.euler_rad, b.lim.rail_m]
        and a.pose == b.pose
    )


def shared_once(tmp_path_factory, name: str, make):
    """make(folder) computed once per test session, whatever the number of xdist workers:
    the first worker to ask computes it under a lock, in the session's temporary folder that
    every worker's own one sits in; the others wait for it and read its pickled value."""
    import fcntl
    import pickle
    import shutil

    base = tmp_path_factory.getbasetemp()
    if os.environ.get("PYTEST_XDIST_WORKER"):
        base = base.parent  # pytest-N/, beside popen-gw0/, popen-gw1/, ...
    folder = base / f"shared-{name}"
    with open(base / f"shared-{name}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        done = base / f"shared-{name}.pickle"
        if done.exists():
            return pickle.loads(done.read_bytes())
        shutil.rmtree(folder, ignore_errors=True)
        folder.mkdir()
        value = make(folder)
        done.write_bytes(pickle.dumps(value))
        return value


# fixtures flown once (by shared_once, or once per module): their tests run on one xdist worker
# (make test uses --dist loadgroup), so no other worker flies them again or waits on a lock
SHARED_FIXTURES = (
    "fighter_short",  # test_campaign
    "small",  # test_tune
    "reference",  # test_reliability
    "replayed",  # test_replay
    "fighter",  # test_pilot
    "checkout",  # test_pilot
    "default",  # test_delay
    "ffs_delay",  # test_delay
    "pty_session",  # test_session
)


# the longest tests and fixture groups (make test --durations), handed to the xdist workers
# first: started last, one of them would keep one worker busy after the other has run dry
LONGEST_FIRST = (
    "fighter_short",
    "small",
    "test_bench_writes_the_promised_keys",
    "reference",
    "test_short_transport_threshold_campaign_reports_onsets",
    "fighter",
    "test_the_shipped_mpc_campaign_flies_and_reports_every_mca",
    "default",
    "ffs_delay",
    "test_short_transport_ffs_campaign_on_the_hexapod",
    "test_a_failing_run_is_recorded_and_the_others_complete",
    "test_workers_die_with_a_killed_campaign_and_write_nothing_after",
    "pty_session",
    "replayed",
)


def _rank(item) -> int:
    names = (*getattr(item, "fixturenames", ()), getattr(item, "originalname", item.name))
    return next((k for k, n in enumerate(LONGEST_FIRST) if n in names), len(LONGEST_FIRST))


def pytest_collection_modifyitems(config, items):
    for item in items:
        for name in SHARED_FIXTURES:
            if name in getattr(item, "fixturenames", ()):
                group = f"{item.module.__name__}:{name}"  # a name means one file's fixture
                item.add_marker(pytest.mark.xdist_group(group))
                break
    items.sort(key=_rank)  # stable: the same order on every worker
