"""`cosim session`: a person flies from the keyboard in real time while the platform moves.

The chain is the campaign's (pilot → aircraft → MCA → pipeline → platform), the pilot is the
keyboard pilot (`cosim.pilots.keyboard`), and the scheduler runs on its real-time clock. Two front
ends read the same key map: the terminal (raw keys, works over SSH, restored on every exit path,
Ctrl-C included) and the PyBullet GUI window (its keyboard events, its own shortcuts off), which
also shows the arm and cockpit moving. Quit, reset and the end of the duration bring the
platform to neutral and then park it, within its limits. `--record DIR` writes the same log.csv
and summary.json as a scripted run, plus keys.csv.
"""

from __future__ import annotations

import atexit
import json
import os
import select
import signal
import sys
import time
from pathlib import Path

import numpy as np

from cosim.outputs import summary, write_outputs
from cosim.pilots.keyboard import COMMANDS, HELP, KEYMAP, KeyboardPilot, KeyState
from cosim.recorder import write_atomic
from cosim.run import Run, RunSpec
from cosim.scheduler import FrameStats, RealTimeClock, Task, Terminated, replay, signals_held

ESCAPES = {b"\x1b[A": "up", b"\x1b[B": "down", b"\x1b[C": "right", b"\x1b[D": "left"}
ESCAPES.update({b"\x1bOA": "up", b"\x1bOB": "down", b"\x1bOC": "right", b"\x1bOD": "left"})


class TerminalKeys:
    """Raw (cbreak) keys from a terminal; the terminal's settings come back on every exit."""

    releases = False  # a terminal reports presses (auto-repeated), never releases

    def __init__(self, fd: int | None = None) -> None:
        import termios
        import tty

        self.fd = sys.stdin.fileno() if fd is None else fd
        self.saved = termios.tcgetattr(self.fd)
        tty.setcbreak(self.fd)  # no line buffering, no echo; Ctrl-C still raises SIGINT
        self.closed = False
        atexit.register(self.close)
        self._old_term = signal.signal(signal.SIGTERM, self._on_term)

    def _on_term(self, signum, frame):
        self.close()
        raise Terminated()  # the session then parks the platform and writes its record

    def close(self) -> None:
        if self.closed:
            return
        import termios

        termios.tcsetattr(self.fd, termios.TCSADRAIN, self.saved)
        self.closed = True
        signal.signal(signal.SIGTERM, self._old_term or signal.SIG_DFL)

    def poll(self) -> list[str]:
        """Key names read since the last poll (never blocks)."""
        data = b""
        while select.select([self.fd], [], [], 0)[0]:
            chunk = os.read(self.fd, 1024)
            if not chunk:
                break
            data += chunk
        keys, i = [], 0
        while i < len(data):
            for seq, name in ESCAPES.items():
                if data.startswith(seq, i):
                    keys.append(name)
                    i += len(seq)
                    break
            else:
                ch = data[i : i + 1]
                keys.append("esc" if ch == b"\x1b" else ch.decode("latin-1").lower())
                i += 1
        return keys


class GuiKeys:
    """Keys of the PyBullet GUI window (which reports presses and releases)."""

    releases = True

    def __init__(self, cid: int) -> None:
        import pybullet as pb

        self.pb, self.cid = pb, cid
        self.codes = {
            pb.B3G_UP_ARROW: "up",
            pb.B3G_DOWN_ARROW: "down",
            pb.B3G_LEFT_ARROW: "left",
            pb.B3G_RIGHT_ARROW: "right",
        }
        self.held: set[str] = set()

    def poll(self) -> list[str]:
        pb = self.pb
        pressed = []
        for code, state in pb.getKeyboardEvents(physicsClientId=self.cid).items():
            name = self.codes.get(code) or (chr(code).lower() if 0 < code < 256 else None)
            if code == 27:
                name = "esc"
            if name is None:
                continue
            if state & pb.KEY_WAS_TRIGGERED:
                pressed.append(name)
            if state & pb.KEY_IS_DOWN:
                self.held.add(name)
            if state & pb.KEY_WAS_RELEASED:
                self.held.discard(name)
        return pressed

    def close(self) -> None:
        pass


def _status(run, stats_overruns: int, paused: bool) -> str:
    s = run.frame.state
    plat = run.frame.plat
    extra = ""
    if plat is not None:
        extra = "".join(f"{n} {g(plat):+5.2f}  " for n, g in run.platform.extra_columns)
    clr = plat.clearance_m if plat is not None else float("nan")
    coll = run.platform.safety_summary()["collisions"] if run.platform is not None else 0
    tag = " PAUSED" if paused else ""
    return (
        f"t {run.scheduler.time_s():6.1f}s alt {s.alt_m:7.0f} m  V {s.vt_mps:5.1f} m/s  "
        f"hdg {s.heading_deg:5.1f}  nz {s.nz_g:4.2f} g  bank {np.degrees(s.roll_rad):6.1f}  "
        f"{extra}clear {clr:5.2f} m  coll {coll}  overruns {stats_overruns}{tag}"
    )


def session(
    aircraft: str = "f16",
    platform: str = "sivor",
    mca: str = "tuned",
    gui: bool = False,
    record: str | Path | None = None,
    duration_s: float = 3600.0,
    rate_hz: float = 120.0,
    out=sys.stdout,
) -> dict:

    spec = RunSpec(
        aircraft=aircraft,
        duration_s=duration_s,
        mca=mca,
        platform=platform,
        base_hz=rate_hz,
        pilot_hz=rate_hz,
        record_hz=rate_hz,
    )
    run = Run(spec)
    front = GuiKeys(run.platform.open_gui()) if gui else TerminalKeys()
    keys_state = KeyState()
    pilot = KeyboardPilot(run.aircraft.trim_controls, 1.0 / rate_hz, keys_state)
    run.replace_pilot(pilot)
    dt = 1.0 / rate_hz
    pipe_frames = sum(s["frames"] or 0 for s in run.pipeline if s["stage"] != "platform_frame")
    key_log: list[tuple[float, float, str]] = []
    pending: dict[int, list[float]] = {}
    latencies: list[float] = []
    flags = {"quit": False, "pause": False, "reason": "duration"}

    def poll_keys(k: int) -> None:
        now = time.perf_counter()
        t_sim = k * dt
        for key in front.poll():
            key_log.append((t_sim, now, key))
            cmd = COMMANDS.get(key)
            if cmd == "quit":
                flags["quit"], flags["reason"] = True, "quit"
            elif cmd == "pause":
                flags["pause"] = True
            elif cmd == "reset":
                run.restart()
                pilot.reset(run.aircraft.trim_controls)
            elif key in KEYMAP:
                keys_state.press(key, t_sim)
                pending.setdefault(k + pipe_frames, []).append(now)
        if front.releases:
            keys_state.held = {k_ for k_ in front.held if k_ in KEYMAP}
        else:
            keys_state.expire(t_sim)

    def measured(step_motion):
        def motion(k: int) -> None:
            step_motion(k)
            for t_read in pending.pop(k, ()):
                latencies.append(time.perf_counter() - t_read)

        return motion

    run.wrap_stage("motion", measured)
    run.add_task(Task("keys", rate_hz, poll_keys), first=True)
    sched = run.scheduler
    print(HELP, file=out, flush=True)
    stats = FrameStats(dt)
    n_total = int(round(duration_s * rate_hz))
    last_status = 0.0
    t_wall0 = time.perf_counter()
    clock = RealTimeClock()
    try:
        while sched.tick < n_total and not flags["quit"]:
            chunk = min(int(rate_hz / 5), n_total - sched.tick)  # status 5 times a second
            part = sched.run(chunk, clock, stop=lambda: flags["quit"] or flags["pause"])
            stats.compute_s += part.compute_s
            stats.lateness_s += part.lateness_s
            now = time.perf_counter()
            if now - last_status > 0.2:
                print(
                    "\r" + _status(run, stats.overruns, flags["pause"]),
                    end="",
                    file=out,
                    flush=True,
                )
                last_status = now
            while flags["pause"] and not flags["quit"]:
                time.sleep(0.05)
                for key in front.poll():
                    key_log.append((sched.time_s(), time.perf_counter(), key))
                    if COMMANDS.get(key) == "pause":
                        flags["pause"] = False
                        clock.rebase(sched.tick)
                    elif COMMANDS.get(key) == "quit":
                        flags["quit"], flags["reason"] = True, "quit"
    except Terminated:
        flags["reason"] = "terminated (SIGTERM)"
    except KeyboardInterrupt:
        flags["reason"] = "interrupted (Ctrl-C)"
    finally:
        front.close()
        wall = time.perf_counter() - t_wall0
        with signals_held() as held:
            plat = run.frame.plat
            park = run.platform.come_home(None if plat is None else plat.q)
            print("", file=out, flush=True)
    with signals_held() as held_too:
        info = _finish(
            run, stats, flags, wall, latencies, pipe_frames, park, key_log, t_wall0, record
        )
        print(
            f"session ended: {flags['reason']}; platform parked: {park['parked']}",
            file=out,
            flush=True,
        )
    # recorded and parked: now the exit status says SIGTERM (143) or Ctrl-C (130)
    if flags["reason"].startswith("terminated"):
        raise Terminated()
    if flags["reason"].startswith("interrupted"):
        raise KeyboardInterrupt
    replay(held + held_too)  # a signal that came while parking or recording
    return info


def _finish(run, stats, flags, wall, latencies, pipe_frames, park, key_log, t_wall0, record):
    """The session's result and its record, if asked for (log.csv, summary.json with the
    session's own keys, keys.csv); the platform let go."""
    sched = run.scheduler
    result = run.execute_result(stats)
    rt = stats.summary()
    rt["wall_s"] = wall
    rt["sim_s"] = sched.time_s()
    rt["realtime_ratio"] = sched.time_s() / wall if wall > 0 else None
    if latencies:
        lat = np.array(latencies) * 1e3
        rt["key_to_command_ms_median"] = float(np.median(lat))
        rt["key_to_command_ms_p99"] = float(np.percentile(lat, 99))
        rt["key_to_command_frames_of_pipeline"] = pipe_frames
    info = {"ended": flags["reason"], "realtime": rt, "park": park, "keys": len(key_log)}
    try:
        if record is not None:
            d = write_outputs(result, record, run)
            s = json.loads((d / "summary.json").read_text())
            s.update({"session": info, "realtime": rt})
            write_atomic(d / "summary.json", json.dumps(s, indent=2) + "\n")
            lines = ["t_s,wall_s,key"] + [f"{t!r},{w - t_wall0!r},{k}" for t, w, k in key_log]
            write_atomic(d / "keys.csv", "\n".join(lines) + "\n")
        else:
            summary(result)
    finally:
        run.platform.close()
    return info
