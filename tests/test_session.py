"""The keyboard session in a pseudo-terminal: timed key presses, recording, terminal restored."""

import json
import os
import pty
import re
import select
import signal
import subprocess
import sys
import termios
import threading
import time

import numpy as np
import pytest

from cosim.pilots.keyboard import KeyboardPilot, KeyState
from cosim.recorder import read_csv
from cosim.signals import Controls
from tests.conftest import ROOT


def test_keyboard_pilot_builds_up_and_recentres_rate_limited():
    keys = KeyState()
    p = KeyboardPilot(Controls(elevator=0.0, throttle=0.4), 1 / 120, keys)
    keys.held = {"down"}
    el = [p.step(None).elevator for _ in range(120)]
    assert el[0] == pytest.approx(-1.5 / 120) and el[-1] == pytest.approx(-1.0)  # 1.5 /s, capped
    keys.held = set()
    el = [p.step(None).elevator for _ in range(60)]
    assert el[-1] == pytest.approx(0.0)  # re-centred at 3 /s
    keys.held = {"w"}
    thr = [p.step(None).throttle for _ in range(120)]
    assert thr[-1] == pytest.approx(0.4 + 0.25, abs=1e-9)  # throttle stays where it is put
    keys.held = set()
    assert p.step(None).throttle == pytest.approx(0.65, abs=1e-9)


def test_terminal_keys_expire_after_the_hold_time():
    keys = KeyState()
    keys.press("left", 1.0)
    keys.expire(1.2)
    assert keys.held == {"left"}
    keys.expire(1.31)
    assert keys.held == set()


def _read_all(fd, until):
    out = b""
    while time.time() < until:
        r, _, _ = select.select([fd], [], [], 0.1)
        if r:
            try:
                out += os.read(fd, 65536)
            except OSError:
                break
    return out


def test_signals_held_are_noted_then_their_handlers_put_back():
    """While the platform parks and the record is written, a second Ctrl-C or SIGTERM is noted
    for afterwards, not raised into the writing."""
    from cosim.scheduler import replay, signals_held

    before = signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)
    with signals_held() as held:
        os.kill(os.getpid(), signal.SIGINT)
        os.kill(os.getpid(), signal.SIGTERM)
        time.sleep(0.05)
    assert held == [signal.SIGINT, signal.SIGTERM]
    assert (signal.getsignal(signal.SIGINT), signal.getsignal(signal.SIGTERM)) == before
    with pytest.raises(KeyboardInterrupt):  # answered now by the handler put back
        replay([signal.SIGINT, signal.SIGINT])


class _PtySession:
    """`cosim session` on a pseudo-terminal, started and running (its key help printed)."""

    def __init__(self, args: list[str], preexec_fn=None) -> None:
        self.master, self.slave = pty.openpty()
        self.before = termios.tcgetattr(self.slave)
        env = {**os.environ, "PYTHONPATH": str(ROOT)}
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "cosim", "session", *args],
            stdin=self.slave,
            stdout=self.slave,
            stderr=self.slave,
            env=env,
            close_fds=True,
            preexec_fn=preexec_fn,
        )
        self.out, deadline = b"", time.time() + 120
        while b"keys:" not in self.out and time.time() < deadline:
            self.out += _read_all(self.master, time.time() + 0.2)

    def ended(self) -> list:
        """Waits for its exit (parking and writing the record take seconds on a loaded
        machine): the terminal's settings after it."""
        deadline = time.time() + 120
        while self.proc.poll() is None and time.time() < deadline:
            self.out += _read_all(self.master, time.time() + 0.5)
        self.out += _read_all(self.master, time.time() + 0.5)
        self.proc.wait(timeout=60)
        after = termios.tcgetattr(self.slave)
        os.close(self.master)
        os.close(self.slave)
        return after


def _default_sigint() -> None:
    signal.signal(signal.SIGINT, signal.SIG_DFL)  # a test session in the background ignores it


@pytest.mark.parametrize(
    ("sig", "code", "ended"),
    [(signal.SIGTERM, 143, "terminated (SIGTERM)"), (signal.SIGINT, 130, "interrupted (Ctrl-C)")],
)
def test_a_signalled_session_parks_writes_its_record_and_says_why(tmp_path, sig, code, ended):
    """SIGTERM or Ctrl-C mid-session: the terminal restored, the platform parked, the record
    written, and the exit status says which signal ended it."""
    rec = tmp_path / "rec"
    session = _PtySession(["--duration", "60", "--record", str(rec)], _default_sigint)
    session.out += _read_all(session.master, time.time() + 1.0)  # a second of flight
    session.proc.send_signal(sig)
    after = session.ended()
    proc, out, before = session.proc, session.out, session.before
    assert proc.returncode == code, out.decode(errors="replace")[-2000:]
    assert before == after
    s = json.loads((rec / "summary.json").read_text())
    assert s["session"]["ended"] == ended and s["session"]["park"]["parked"]
    assert len(read_csv(rec / "log.csv")["t"]) > 60  # at least half a second of frames


@pytest.fixture(scope="module")
def pty_session(tmp_path_factory):
    rec = tmp_path_factory.mktemp("session")
    session = _PtySession(["--duration", "30", "--record", str(rec), "--mca", "tuned"])
    master = session.master
    t0 = time.time()

    def hold(seq, seconds):
        end = time.time() + seconds
        while time.time() < end:
            os.write(master, seq)
            time.sleep(0.05)

    time.sleep(1.0)
    hold(b"\x1b[B", 1.0)  # pull
    time.sleep(1.5)
    hold(b"\x1b[C", 0.6)  # roll right
    time.sleep(0.5)
    hold(b"\x1b[D", 0.6)  # roll back left
    time.sleep(1.0)
    hold(b"x", 1.0)  # yaw right
    time.sleep(1.0)
    os.write(master, b"q")
    wall = time.time() - t0
    after = session.ended()
    return rec, session.proc.returncode, session.before, after, session.out, wall


def test_quitting_restores_the_terminal_and_parks_the_platform(pty_session):
    rec, code, before, after, out, _ = pty_session
    assert code == 0, out.decode(errors="replace")[-2000:]
    assert before == after
    s = json.loads((rec / "summary.json").read_text())
    assert s["session"]["ended"] == "quit"
    park = s["session"]["park"]
    assert (
        park["parked"]
        and park["peak_speed_ratio"] <= 1 + 1e-9
        and park["peak_accel_ratio"] <= 1 + 1e-9
    )
    assert b"session ended: quit; platform parked: True" in out


def test_the_aircraft_responds_in_the_right_sense_on_each_axis(pty_session):
    rec = pty_session[0]
    c = read_csv(rec / "log.csv")
    keys = np.genfromtxt(rec / "keys.csv", delimiter=",", names=True, dtype=None, encoding=None)
    t = c["t"]

    def window(key):
        ts = keys["t_s"][keys["key"] == key]
        return (t >= ts.min()) & (t <= ts.max() + 0.3)

    assert c["ac_q"][window("down")].max() > np.radians(2.0)  # pull: nose up
    assert c["ac_p"][window("right")].max() > np.radians(10.0)  # roll right
    assert c["ac_p"][window("left")].min() < -np.radians(10.0)  # roll left
    assert c["ctl_rudder"][window("x")].min() < -0.3  # JSBSim: a negative rudder yaws right
    yaw = c["ac_r"][window("x")]
    # yaw right: the rate rises (the F-16's yaw damper holds full rudder to under 1 °/s)
    assert np.degrees(yaw.max() - yaw[0]) > 0.3
    for col in ("sim_fx", "sim_q", "vest_sim_fz", "rail_m", "clearance_m"):
        assert np.all(np.isfinite(c[col])), col


def test_the_session_kept_to_wall_clock_time(pty_session):
    rec, _, _, _, _, wall = pty_session
    rt = json.loads((rec / "summary.json").read_text())["realtime"]
    # paced to the wall clock: sim time and wall time agree (loaded machines: 10 %); how many
    # frames overran depends on the machine's load, so it is reported, not bounded here
    assert rt["realtime_ratio"] == pytest.approx(1.0, rel=0.1)
    assert rt["sim_s"] == pytest.approx(wall, rel=0.25)
    # a key reaches the platform's command after the configured pipeline: input sampling, host
    # frame, link (5 ms) and motion computer (4 ms), each rounded up to one 120 Hz frame
    assert rt["key_to_command_frames_of_pipeline"] == 4
    assert "key_to_command_ms_median" in rt  # measured (its value depends on the machine's load)


def test_session_without_a_terminal_is_a_one_line_error(cosim_cli):
    code, _, err = cosim_cli("session", "--duration", "1")
    assert code == 2 and "needs a terminal" in err and len(err.strip().splitlines()) == 1


def _have(prog):
    import shutil

    return shutil.which(prog) is not None


@pytest.mark.skipif(
    not (_have("Xvfb") and _have("xdotool")) and not os.environ.get("CI"),
    reason="needs Xvfb and xdotool (.ci/run installs them)",
)
def test_gui_session_opens_responds_to_a_key_and_shows_the_arm(tmp_path):
    # a display number of Xvfb's choosing: two suites on one machine must not share a screen
    xvfb = subprocess.Popen(
        ["Xvfb", "-displayfd", "1", "-screen", "0", "1024x768x24"],
        stdout=subprocess.PIPE,
        stderr=subprocess.DEVNULL,
        text=True,
    )
    try:
        display = ":" + xvfb.stdout.readline().strip()
        assert display != ":", "Xvfb did not start"
        env = {**os.environ, "DISPLAY": display, "PYTHONPATH": str(ROOT)}
        rec = tmp_path / "rec"
        proc = subprocess.Popen(
            [
                sys.executable,
                "-m",
                "cosim",
                "session",
                "--gui",
                "--duration",
                "20",
                "--record",
                str(rec),
            ],
            env=env,
            stdin=subprocess.DEVNULL,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
        )
        # the session's status line says its simulated time: keys are held by that clock, since
        # a loaded machine can run the GUI session many times slower than real time
        chunks: list[bytes] = []
        fd = proc.stdout.fileno()  # read as it comes: the status line ends in \r, not \n
        reader = threading.Thread(
            target=lambda: chunks.extend(iter(lambda: os.read(fd, 4096), b""))
        )
        reader.start()

        def sim_t() -> float:
            times = re.findall(rb"t +([0-9.]+)s alt", b"".join(chunks))
            return float(times[-1]) if times else -1.0

        wid = b""
        deadline = time.time() + 60
        while not wid and time.time() < deadline:
            time.sleep(0.5)
            wid = subprocess.run(
                ["xdotool", "search", "--name", "Bullet"], env=env, capture_output=True
            ).stdout.split()
        assert wid, "the PyBullet window did not open"
        time.sleep(2.0)
        w = wid[0].decode()
        subprocess.run(["xdotool", "windowactivate", "--sync", w], env=env, capture_output=True)
        # held for a second of simulated time (full deflection takes 0.67 s), re-pressed now and
        # then: the window can show before the session polls its keys
        deadline = time.time() + 120
        while sim_t() < 0 and time.time() < deadline:
            time.sleep(0.2)
        t_down = sim_t()
        while sim_t() < t_down + 1.0 and time.time() < deadline:
            subprocess.run(["xdotool", "windowactivate", "--sync", w], env=env, capture_output=True)
            subprocess.run(["xdotool", "keydown", "Down"], env=env)
            time.sleep(1.0)
        subprocess.run(["xdotool", "keyup", "Down"], env=env)
        time.sleep(0.2)
        from PIL import ImageGrab

        shot = ImageGrab.grab(xdisplay=display)
        shot.save(tmp_path / "gui.png")
        subprocess.run(["xdotool", "windowactivate", "--sync", w], env=env, capture_output=True)
        for _ in range(10):  # a held q, re-sent: one quick tap can fall between two frames' polls
            subprocess.run(["xdotool", "keydown", "q"], env=env)
            time.sleep(0.3)
            subprocess.run(["xdotool", "keyup", "q"], env=env)
            if proc.poll() is not None:
                break
            time.sleep(0.5)
        proc.wait(timeout=120)
        reader.join(timeout=10)
        out = b"".join(chunks)
        assert proc.returncode == 0, out.decode(errors="replace")[-2000:]
        keys = (rec / "keys.csv").read_text()
        assert ",down" in keys  # (q may be lost on a loaded machine; the duration ends it then)
        c = read_csv(rec / "log.csv")
        assert c["ctl_elevator"].min() < -0.3 and c["ac_q"].max() > np.radians(2.0)
        # the picture has the cockpit (blue) and the rail (near black) in it, not a blank window;
        # the arm's one orange part, its wrist, can be hidden behind the pitched cockpit
        img = np.asarray(shot.convert("RGB")).astype(int)
        r, g, b = img[:, :, 0], img[:, :, 1], img[:, :, 2]
        blue = (b > 70) & (b - np.maximum(r, g) > 40)
        rail = img.max(axis=2) < 70
        assert blue.sum() > 2000 and rail.sum() > 2000, (blue.sum(), rail.sum())
    finally:
        xvfb.terminate()
