"""Reliability: bad input, faults mid-run, platform safety under adversarial commands."""

import json
import math
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from cosim import config
from cosim.aircraft import load_config
from cosim.config import ConfigError
from cosim.cueing import load_preset
from cosim.jobs import campaign
from cosim.jobs.campaign import load_spec, plan_jobs, run_campaign
from cosim.pilots.plan import load_plan
from cosim.platforms.config import PlatformSpec
from cosim.signals import MotionCommand
from tests.conftest import ROOT, shared_once

FILES = {
    "aircraft": (ROOT / "aircraft" / "f16.yaml", lambda p: load_config(p)),
    "platform": (
        ROOT / "platforms" / "sivor" / "platform.yaml",
        lambda p: config.load(PlatformSpec, p),
    ),
    "preset": (ROOT / "platforms" / "sivor" / "tuned.yaml", lambda p: load_preset("sivor", str(p))),
    "plan": (ROOT / "data" / "plans" / "fighter.yaml", lambda p: load_plan(str(p))),
    "campaign": (ROOT / "data" / "campaigns" / "fighter-washout.yaml", lambda p: load_spec(p)),
}
BAD_VALUES = st.sampled_from(
    ["text", -1e12, 1e12, float("nan"), float("inf"), -5, True, [], {"a": 1}, None, "5 m"]
)


def _paths(d, prefix=()):
    """Every key path in a YAML tree."""
    if isinstance(d, dict):
        for k, v in d.items():
            yield (*prefix, k)
            yield from _paths(v, (*prefix, k))
    elif isinstance(d, list):
        for i, v in enumerate(d):
            yield from _paths(v, (*prefix, i))


def _get(d, path):
    for k in path:
        d = d[k]
    return d


def _set(d, path, value, op):
    for k in path[:-1]:
        d = d[k]
    if op == "drop" and isinstance(d, dict):
        d.pop(path[-1], None)
    elif op == "unknown" and isinstance(d, dict):
        d[f"{path[-1]}_typo"] = 1
    else:
        d[path[-1]] = value


@pytest.mark.parametrize("kind", list(FILES))
@settings(
    max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(data=st.data())
def test_mutated_files_load_or_fail_with_one_line_naming_file_and_key(kind, data, tmp_path):
    src, loader = FILES[kind]
    tree = yaml.safe_load(src.read_text())
    paths = list(_paths(tree))
    path = data.draw(st.sampled_from(paths))
    op = data.draw(st.sampled_from(["value", "drop", "unknown"]))
    value = data.draw(BAD_VALUES)
    old = _get(tree, path)
    _set(tree, path, value, op)
    p = tmp_path / src.name
    p.write_text(yaml.safe_dump(tree))
    # a number made NaN or infinite is never a valid setting: it must be refused, not loaded
    must_fail = (
        op == "value"
        and isinstance(old, (int, float))
        and not isinstance(old, bool)
        and isinstance(value, float)
        and not math.isfinite(value)
    )
    try:
        loader(p)
        assert not must_fail, f"{kind}: {'.'.join(map(str, path))} = {value} was accepted"
    except ConfigError as e:
        msg = str(e)
        assert "\n" not in msg
        assert str(p) in msg or src.name in msg or "aircraft/" in msg or "scripts/" in msg, msg
    # anything else (TypeError, KeyError, ...) fails the test: it would be a traceback


@pytest.mark.parametrize("kind", list(FILES))
def test_truncated_files_are_one_line_errors(kind, tmp_path):
    src, loader = FILES[kind]
    text = src.read_text()
    p = tmp_path / src.name
    p.write_text(text[: len(text) // 2] + "\n  - [unclosed")
    with pytest.raises(ConfigError) as e:
        loader(p)
    assert str(p) in str(e.value) and "\n" not in str(e.value)


def _log(times: list[float]) -> str:
    """A replay log of level flight at these times."""
    head = "t,ac_fx,ac_fy,ac_fz,ac_p,ac_q,ac_r,pitch_deg,roll_deg\n"
    return head + "".join(f"{t!r},0,0,-9.8,0,0,0,0,0\n" for t in times)


def test_blank_lines_in_a_log_are_no_rows(tmp_path):
    from cosim.recorder import read_csv

    text = _log([0, 0.01, 0.02])
    quoted = text.replace("t,", '"t",', 1)  # read by the csv module's path
    for content, name in ((text, "plain.csv"), (quoted, "quoted.csv")):
        (tmp_path / name).write_text(content.replace("\n0.01,", "\n\n0.01,", 1) + "\n")
        got = read_csv(tmp_path / name)
        assert got["t"].tolist() == [0, 0.01, 0.02] and got["ac_fz"].tolist() == [-9.8] * 3


@pytest.mark.parametrize(
    "content,needle",
    [
        ("t,alt_m\n0,1\n0.1,2\n0.2,3\n", "missing columns"),
        ("", "cannot read"),
        (
            "t,ac_fx,ac_fy,ac_fz,ac_p,ac_q,ac_r,pitch_deg,roll_deg\n0,0,0,-9.8,0,0,0,0,0\n0.1,nan,0,-9.8,0,0,0,0,0\n0.2,0,0,-9.8,0,0,0,0,0\n",
            "ac_fx: must hold finite numbers",
        ),
        (
            "t,ac_fx,ac_fy,ac_fz,ac_p,ac_q,ac_r,pitch_deg,roll_deg\n0,0,0,-9.8,0,0,0,0,0\n0,0,0,-9.8,0,0,0,0,0\n0,0,0,-9.8,0,0,0,0,0\n",
            "strictly increasing",
        ),
        (_log([0, 0.01, 0.02, 0.5, 0.51]), "uneven steps (the MCA runs at one rate): row 4"),
        (_log([0, 0.0083, 0.0166, 0.025, 0.0333, 0.05]), "row 6 comes 0.0167 s after"),
        (_log([0, 1, 2, 3]), "column t: a step of 1 s; allowed 0.0005 to 0.1 s"),
        (_log([0, 1e-5, 2e-5, 3e-5]), "a step of 1e-05 s"),
        # cut mid-row, the last row in the needed columns and beyond them
        (_log([0, 0.01, 0.02, 0.03])[:-9], "line 5: 5 fields, the header has 9"),
        (_log([0, 0.01, 0.02, 0.03])[:-3], "line 5: 8 fields, the header has 9"),
        # cut in the last field: the count holds, the line break is gone
        (_log([0, 0.01, 0.02, 0.03])[:-2], "line 5: the last row ends without a line break"),
        (_log([0, 0.01, 0.02, 0.03]).replace("0.01,0", '0.01,"0",0'), "line 3: 10 fields"),
    ],
)
def test_bad_logs_for_replay_exit_2_in_one_line_and_write_nothing(
    tmp_path, cosim_main, content, needle
):
    log = tmp_path / "log.csv"
    log.write_text(content)
    out = tmp_path / "out"
    out.mkdir()
    (out / "log.csv").write_text("precious")
    code, _, err = cosim_main("replay", str(log), "--mca", "tuned", "--out", str(out))
    assert code == 2 and needle in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1
    assert (out / "log.csv").read_text() == "precious"


def test_bad_campaign_spec_writes_nothing_over_existing_results(tmp_path, cosim_main):
    spec = yaml.safe_load((ROOT / "data" / "campaigns" / "fighter-washout.yaml").read_text())
    spec["mcas"] = ["baseline", 3.5]
    p = tmp_path / "bad.yaml"
    p.write_text(yaml.safe_dump(spec))
    out = tmp_path / "out"
    out.mkdir()
    (out / "metrics.csv").write_text("precious")
    code, _, err = cosim_main("campaign", str(p), "--out", str(out), "--quiet")
    assert code == 2 and "bad.yaml: mcas[1]: expected a string" in err
    assert (out / "metrics.csv").read_text() == "precious"


# ---- faults mid-run ------------------------------------------------------------------------


# the default campaign's two flights with two of its washouts, 12 s each: long enough to stop
# with some runs finished and some flying
_MCAS = ["baseline", "tuned"]
RUNS = 2 * len(_MCAS)


def _short_spec(tmp_path: Path, duration=12.0, extra=None) -> Path:
    data = yaml.safe_load((ROOT / "data" / "campaigns" / "fighter-washout.yaml").read_text())
    data.update({"duration_s": duration, "figures": False, "mcas": _MCAS, **(extra or {})})
    p = tmp_path / "spec.yaml"
    p.write_text(yaml.safe_dump(data))
    return p


def _fly_reference(d: Path) -> bytes:
    res = run_campaign(_short_spec(d), d / "out", workers=1, show_progress=False)
    assert not res.failed
    return (d / "out" / "metrics.csv").read_bytes()


@pytest.fixture(scope="session")
def reference(tmp_path_factory):
    """The uninterrupted short campaign: what every interrupted one must end up equal to."""
    return shared_once(tmp_path_factory, "reliability-reference", _fly_reference)


def _children(pid: int) -> list[int]:
    kids = []
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                stat = (d / "stat").read_text()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
                kids.append(int(d.name))
    return kids


def _cmdline(pid: int) -> bytes:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        return b""


def _cpu_ticks(pid: int) -> int:
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except OSError:
        return -1
    return int(fields[11]) + int(fields[12])  # utime + stime


def _default_sigint() -> None:
    signal.signal(signal.SIGINT, signal.SIG_DFL)


# the console script, as a terminal runs it: under `python -m`, CPython exits by SIGINT (not
# with cosim's 130) once a KeyboardInterrupt has ended any code it ran from a string, such as a
# dataclass's generated methods defined during an import
COSIM = str(Path(sys.executable).with_name("cosim"))  # the .venv's, as `make test` runs


def _start(spec, out, workers=2):
    """The campaign as a terminal starts it: with Ctrl-C's SIGINT at its default (a test
    session started in the background, `make test &`, ignores SIGINT, and its children would
    inherit that)."""
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.Popen(
        [
            COSIM,
            "campaign",
            str(spec),
            "--out",
            str(out),
            "--workers",
            str(workers),
            "--quiet",
        ],
        env=env,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        preexec_fn=_default_sigint,
    )


def _wait_for_partial_logs(out: Path, timeout=120):
    deadline = time.time() + timeout
    while time.time() < deadline:
        if list(out.glob("runs/*/log.partial.bin")):
            return True
        time.sleep(0.1)
    return False


def test_killed_workers_fail_their_runs_keep_partial_logs_and_rerun_resumes(tmp_path, reference):
    spec = _short_spec(tmp_path)
    out = tmp_path / "out"
    proc = _start(spec, out)
    # at once: the two workers started their first runs together, so both are flying one, and
    # the run whose partial log is there has frames to keep (a 12 s run is over in about 0.6 s)
    assert _wait_for_partial_logs(out), "no run started"
    # the busiest of the forkserver's children is a worker flying a run (the others: an idle
    # worker or the progress manager): SIGKILL it
    server = [p for p in _children(proc.pid) if b"forkserver" in _cmdline(p)]
    assert len(server) == 1, "the pool's workers come from one forkserver"
    busy = max(_children(server[0]), key=_cpu_ticks)
    os.kill(busy, signal.SIGKILL)
    _, err = proc.communicate(timeout=300)
    assert proc.returncode == 1, err.decode()
    assert b"Traceback" not in err
    results = [json.loads(p.read_text()) for p in out.glob("runs/*/result.json")]
    died = [r for r in results if r["status"] == "failed"]
    assert died and all("worker died" in r["error"] for r in died)
    assert list(out.glob("runs/*/log.partial.csv"))  # the frames flown before the kill
    res = run_campaign(spec, out, workers=2, show_progress=False)
    assert not res.failed and res.skipped == RUNS - len(died)
    assert (out / "metrics.csv").read_bytes() == reference


def _assert_kept(out: Path) -> list[dict]:
    """A stopped campaign kept some runs, each finished and ok, and not all of them."""
    done = [json.loads(p.read_text()) for p in out.glob("runs/*/result.json")]
    assert 1 <= len(done) < RUNS and all(r["status"] == "ok" for r in done)
    return done


def _assert_kept_and_resumed(spec, out: Path, reference: bytes) -> None:
    """A stopped campaign kept only finished, ok runs; resuming (on two workers) flies the rest
    to the uninterrupted metrics (flown on one)."""
    done = _assert_kept(out)
    res = run_campaign(spec, out, workers=2, show_progress=False)
    assert not res.failed and res.skipped == len(done)
    assert (out / "metrics.csv").read_bytes() == reference


@pytest.mark.parametrize("workers", [pytest.param(1, marks=pytest.mark.slow), 2])
def test_ctrl_c_keeps_finished_runs_and_rerun_gives_the_same_metrics(tmp_path, reference, workers):
    """On 1 worker and on 2 (what `make campaign` uses, the quick tier's): exit 130, no
    traceback."""
    spec = _short_spec(tmp_path)
    out = tmp_path / "out"
    proc = _start(spec, out, workers=workers)
    deadline = time.time() + 180
    while time.time() < deadline and not list(out.glob("runs/*/result.json")):
        time.sleep(0.1)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=300)
    assert proc.returncode == 130 and b"interrupted" in err and b"Traceback" not in err
    _assert_kept_and_resumed(spec, out, reference)


def test_a_trim_failure_is_recorded_and_the_other_runs_complete(tmp_path):
    bad = yaml.safe_load((ROOT / "aircraft" / "f16.yaml").read_text())
    bad["initial"].update({"alt_m": 18000.0, "vt_mps": 40.0})
    ac = tmp_path / "f16-stalled.yaml"
    ac.write_text(yaml.safe_dump(bad))
    flights = [
        {"aircraft": "f16", "plan": "fighter", "profile": "smooth"},
        {"aircraft": str(ac), "plan": "fighter", "profile": "smooth", "name": "stalled"},
    ]
    spec = _short_spec(tmp_path, duration=4.0, extra={"flights": flights, "mcas": ["baseline"]})
    res = run_campaign(spec, tmp_path / "out", workers=1, show_progress=False)
    assert [r["status"] for r in res.results] == ["ok", "failed"]
    assert "trim failed at 18000 m, 40 m/s" in res.results[1]["error"]
    assert "stalled__baseline" in (tmp_path / "out" / "report.md").read_text()


class _GivesUp:
    def __init__(self, fdm):
        self._fdm = fdm

    def run(self):
        return False

    def __getattr__(self, name):
        return getattr(self._fdm, name)


def test_a_jsbsim_run_returning_false_mid_flight_keeps_the_frames_flown(tmp_path, monkeypatch):
    from cosim import aircraft

    real = aircraft.Aircraft.step
    count = {"n": 0}

    def diverging(self, c=None):
        count["n"] += 1
        if count["n"] == 240:
            self.fdm = _GivesUp(self.fdm)  # JSBSim's run() returns False from here on
        return real(self, c)

    monkeypatch.setattr(aircraft.Aircraft, "step", diverging)
    spec = _short_spec(
        tmp_path,
        duration=4.0,
        extra={
            "mcas": ["baseline"],
            "flights": [{"aircraft": "f16", "plan": "fighter", "profile": "smooth"}],
        },
    )
    res = run_campaign(spec, tmp_path / "out", workers=1, show_progress=False)
    r = res.results[0]
    assert r["status"] == "failed" and "run() returned False" in r["error"]
    log = (tmp_path / "out" / "runs" / r["run"] / "log.csv").read_text().splitlines()
    assert 200 < len(log) < 4 * 120


# ---- platform safety under adversarial commands ----------------------------------------------


@pytest.fixture(scope="module")
def platform():
    from cosim.platforms import load_platform
    from cosim.platforms.platform import Platform

    p = Platform(load_platform("sivor"), 1 / 120, on_collision="halt")
    yield p
    p.close()


ADVERSARIAL = st.one_of(
    st.floats(-5, 5),
    st.just(float("nan")),
    st.just(float("inf")),
    st.just(-float("inf")),
    st.just(1e9),
    st.just(-1e9),
)


@settings(
    max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(
    st.lists(
        st.tuples(st.lists(ADVERSARIAL, min_size=7, max_size=7), st.integers(1, 30)),
        min_size=1,
        max_size=6,
    )
)
def test_adversarial_commands_keep_every_joint_within_limits_and_never_nan(platform, seq):
    platform.reset(platform.q_neutral)
    platform.halted = False
    before = platform.limit_violations
    qs = [platform.q_neutral.copy()]
    for vals, frames in seq:
        cmd = MotionCommand(np.array(vals[:3]), np.array(vals[3:6]), vals[6])
        for _ in range(frames):
            fr = platform.step(cmd)
            assert np.all(np.isfinite(fr.q)) and np.all(np.isfinite(fr.f_B_mps2))
            qs.append(fr.q)
    assert platform.limit_violations == before
    q = np.array(qs)
    ch = platform.chain
    v = np.diff(q, axis=0) * 120
    assert np.all(q >= ch.lower - 1e-9) and np.all(q <= ch.upper + 1e-9)
    assert np.all(np.abs(v) <= ch.vmax * (1 + 1e-6))
    assert np.all(np.abs(np.diff(v, axis=0)) * 120 <= ch.amax * (1 + 1e-6) + 1e-6)


def test_campaign_runs_report_zero_limit_violations(tmp_path):
    spec = _short_spec(tmp_path, duration=6.0)
    res = run_campaign(spec, tmp_path / "out", workers=2, show_progress=False)
    for r in res.results:
        assert r["platform"]["limit_violations"] == 0
        assert math.isfinite(r["platform"]["min_clearance_m"])


def test_limit_invariant_counts_each_kind_of_violation(platform):
    """The per-frame invariant that must stay 0 does fire: a joint past its range, a step too
    fast, a speed change too sharp, and NaN, each counted once; motion within limits is not."""
    ch, dt = platform.chain, platform.dt_s
    q0 = platform.q_neutral.copy()

    def count(*frames):
        platform._hist_known = 0
        before = platform.limit_violations
        for q in frames:
            q = np.asarray(q, float)
            p, R = platform.eye_pose(q)
            platform._check_frame(q, p, R, MotionCommand(p, np.zeros(3), 0.0))
        return platform.limit_violations - before

    small = np.full(7, 0.2 * dt) * ch.vmax  # a fifth of every speed limit, reached gently
    assert count(q0, q0 + 0.5 * small * 0.1, q0 + 1.5 * small * 0.1) == 0
    past = q0.copy()
    past[3] = ch.upper[3] + 1e-6
    assert count(past) == 1
    fast = q0.copy()
    fast[1] += 1.01 * ch.vmax[1] * dt
    assert count(q0, fast) == 1
    sharp = q0.copy()
    sharp[0] += 0.5 * ch.vmax[0] * dt  # from rest to half the rail's speed in one frame
    assert 0.5 * ch.vmax[0] / dt > ch.amax[0]
    assert count(q0, q0, sharp) == 1
    assert count(np.full(7, np.nan)) == 1


# ---- resume: the run hash covers every file a result depends on ----------------------------


def test_run_hash_changes_with_the_jsbsim_model_and_the_urdf(tmp_path, monkeypatch):
    """A user's copies of the F-16 (YAML and model XML) and of the SIVOR platform (its URDF):
    editing the model XML or the URDF, not the YAML files, changes the run's hash, so a resume
    flies the run again instead of calling it done."""
    import shutil

    from cosim.run import RunSpec, run_hash

    root = Path(__file__).resolve().parent.parent
    mine = tmp_path / "mine"
    shutil.copytree(root / "aircraft", mine / "aircraft")
    shutil.copytree(root / "platforms" / "sivor", mine / "platforms" / "sivor")
    monkeypatch.setenv("COSIM_PATH", str(mine))
    spec = RunSpec("f16", plan="fighter", profile="smooth", mca="baseline", platform="sivor")
    h0 = run_hash(spec)
    assert run_hash(spec) == h0
    xml = mine / "aircraft" / "models" / "f16" / "f16.xml"
    xml.write_text(xml.read_text().replace("</fdm_config>", "<!-- edited -->\n</fdm_config>"))
    h1 = run_hash(spec)
    assert h1 != h0
    urdf = mine / "platforms" / "sivor" / "sivor.urdf"
    urdf.write_text(urdf.read_text() + "\n<!-- edited -->\n")
    assert run_hash(spec) not in (h0, h1)


def _group(pgid: int) -> list[int]:
    """Every live process of a process group (zombies excluded)."""
    pids = []
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                fields = (d / "stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[2]) == pgid and fields[0] != "Z":
                pids.append(int(d.name))
    return pids


def _start_alone(spec, out, workers=2):
    """The campaign as its own process group, so everything it starts can be found (and
    signalled, as a terminal does), SIGINT at its default as `_start` has it."""
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    cmd = [COSIM, "campaign", str(spec), "--out", str(out)]
    return subprocess.Popen(
        [*cmd, "--workers", str(workers), "--quiet"],
        env=env,
        stdin=subprocess.DEVNULL,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        start_new_session=True,
        preexec_fn=_default_sigint,
    )


def _gone(pgid: int, timeout: float = 20.0) -> list[int]:
    deadline = time.time() + timeout
    while time.time() < deadline and _group(pgid):
        time.sleep(0.2)
    return _group(pgid)


def test_sigterm_stops_a_campaign_like_ctrl_c_and_leaves_no_process(tmp_path):
    """What it keeps is what a Ctrl-C keeps (the same KeyboardInterrupt path stops both): the
    resume to the uninterrupted metrics is the Ctrl-C test's."""
    spec = _short_spec(tmp_path)
    out = tmp_path / "out"
    proc = _start_alone(spec, out)
    deadline = time.time() + 180
    while time.time() < deadline and not list(out.glob("runs/*/result.json")):
        time.sleep(0.1)
    assert len(_group(proc.pid)) >= 3  # the campaign, its workers and the progress manager
    os.kill(proc.pid, signal.SIGTERM)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 143 and b"terminated" in err and b"Traceback" not in err, err
    assert _gone(proc.pid) == []
    _assert_kept(out)


def _pool_threads() -> list[threading.Thread]:
    return [t for t in threading.enumerate() if type(t).__name__ == "_ExecutorManagerThread"]


class _ProbedManager(campaign.SyncManager):
    """The progress manager, looking at the pool's threads as its block is left (a class at
    module level: the forkserver unpickles it)."""

    seen: list[list[threading.Thread]] = []

    def __exit__(self, *exc):
        self.seen.append(_pool_threads())
        return super().__exit__(*exc)


def test_a_stopped_pool_leaves_no_thread_of_its_own_running(tmp_path, monkeypatch):
    """At a Ctrl-C, the pool's manager thread has ended as the pool's block is left (looked at
    as the progress manager is closed): one left running closes its wake-up pipe while the
    interpreter's exit writes to it, and Python 3.11 prints an OSError after "cosim:
    terminated"."""
    seen = _ProbedManager.seen = []
    monkeypatch.setattr(campaign, "SyncManager", _ProbedManager)
    spec = load_spec(_short_spec(tmp_path))
    todo = plan_jobs(spec, tmp_path / "out")

    running: list[list[threading.Thread]] = []

    def stop() -> None:
        running.append(_pool_threads())  # the probe finds the pool's thread while it runs
        raise KeyboardInterrupt

    workers = len(todo) + 1  # one with no run to take from the start: `stop` is called at once
    with pytest.raises(KeyboardInterrupt):
        campaign._run_pool(todo, workers, False, None, lambda name, result: None, stop)
    assert len(running) == 1 and len(running[0]) == 1
    assert seen == [[]]


def _forkserver_started(pid: int, timeout: float = 60.0) -> bool:
    deadline = time.time() + timeout
    while time.time() < deadline:
        if any(b"forkserver" in _cmdline(p) for p in _children(pid)):
            return True
        time.sleep(0.02)
    return False


def _results(out: Path, n: int, timeout: float = 120.0) -> bool:
    deadline = time.time() + timeout
    while time.time() < deadline:
        if len(list(out.glob("runs/*/result.json"))) >= n:
            return True
        time.sleep(0.05)
    return False


@pytest.mark.parametrize(
    "moment", ["forkserver importing", pytest.param("a worker idle", marks=pytest.mark.slow)]
)
def test_ctrl_c_at_a_terminal_stops_every_process_with_one_line(tmp_path, moment):
    """A terminal's Ctrl-C is SIGINT to its whole foreground process group: the campaign, its
    forkserver (importing the chain at first, while the campaign checks its spec), its workers
    and the progress manager. Four runs on three workers: once two have ended, one worker flies
    the fourth and one waits for a run that never comes. The campaign answers it (exit 130,
    "cosim: interrupted"); no other process prints a traceback, none is left."""
    spec = _short_spec(tmp_path)
    out = tmp_path / "out"
    proc = _start_alone(spec, out, workers=3)
    if moment == "forkserver importing":
        assert _forkserver_started(proc.pid), "no forkserver"
        time.sleep(0.5)  # past Python's start-up, into the imports
    else:
        assert _results(out, 2), "two runs did not end"
    os.killpg(proc.pid, signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130 and err.decode().strip() == "cosim: interrupted", err.decode()
    assert _gone(proc.pid) == []


def test_workers_die_with_a_killed_campaign_and_write_nothing_after(tmp_path):
    """SIGKILL to the campaign's process (no handler can run): its workers and its manager are
    told by the kernel and end; no run folder changes afterwards."""
    spec = _short_spec(tmp_path)
    out = tmp_path / "out"
    proc = _start_alone(spec, out)
    assert _wait_for_partial_logs(out), "no run started"
    time.sleep(0.5)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(timeout=60)  # not communicate(): an orphan would hold the pipes open
    left = _gone(proc.pid)
    for pid in left:  # a failed test must not leave them flying
        os.kill(pid, signal.SIGKILL)
    assert left == []
    snapshot = {p: p.stat().st_mtime_ns for p in out.rglob("*") if p.is_file()}
    time.sleep(3.0)
    assert {p: p.stat().st_mtime_ns for p in out.rglob("*") if p.is_file()} == snapshot


def test_pool_workers_see_the_campaigns_environment_as_it_is_now(monkeypatch):
    """The forkserver lives on between campaigns in one process, with the environment it
    started with; each campaign's workers get the campaign's own (`--path` is in COSIM_PATH)."""
    import multiprocessing as mp
    from concurrent.futures import ProcessPoolExecutor

    from cosim.jobs.campaign import WORKER_PRELOAD, die_with_parent

    ctx = mp.get_context("forkserver")
    ctx.set_forkserver_preload(WORKER_PRELOAD)
    for value in ("first", "second"):
        monkeypatch.setenv("COSIM_PATH", value)
        env = (os.getpid(), dict(os.environ))
        with ProcessPoolExecutor(1, mp_context=ctx, initializer=die_with_parent, initargs=env) as p:
            assert p.submit(os.getenv, "COSIM_PATH").result() == value
