"""Fixed-step multi-rate scheduler on integer ticks.

Time is `k * dt` with `dt = 1 / base_hz`. A task at rate r runs every n = base_hz / r ticks,
so n must be a whole number: a rate that does not divide the base rate is rejected when the
scheduler is built. Tasks run in the order given, every tick, so two runs of the same setup do
exactly the same arithmetic in the same order. The clock decides only *when* a tick starts
(as fast as possible, or paced to wall-clock time); it never changes what a tick computes.
"""

from __future__ import annotations

import contextlib
import signal
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field

import numpy as np


class Terminated(KeyboardInterrupt):
    """SIGTERM, taken as a Ctrl-C (the CLI installs the handler): every loop stops the way it
    stops on one (finished runs kept, workers stopped, a session's record written), and the
    exit status says which (143)."""


@contextlib.contextmanager
def signals_held() -> Iterator[list[int]]:
    """SIGINT and SIGTERM noted rather than raised inside the block (a Ctrl-C raised into a
    record being written, or into a garbage collection's finalizers, would cut it short);
    yields the list of those received, for the caller to `replay` afterwards. Off the main
    thread, or under a handler set outside Python (which cannot be put back), nothing is
    held."""
    held: list[int] = []
    sigs = (signal.SIGINT, signal.SIGTERM)
    on_main = threading.current_thread() is threading.main_thread()
    previous = {sig: signal.getsignal(sig) for sig in sigs} if on_main else {}
    if not on_main or None in previous.values():
        yield held
        return
    for sig in sigs:
        signal.signal(sig, lambda n, _: held.append(n))
    try:
        yield held
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)


def replay(held: list[int]) -> None:
    """The signals `signals_held` noted, raised again, each once, in the order they came: the
    handlers now in place answer them (the CLI's raise Terminated and KeyboardInterrupt)."""
    for sig in dict.fromkeys(held):
        signal.raise_signal(sig)


class SchedulerError(ValueError):
    """A rate that does not fit the base rate, or another setup mistake."""


@dataclass(frozen=True)
class Task:
    """One block's slot: `step(k)` is called on every tick k that is a multiple of its period."""

    name: str
    rate_hz: float
    step: Callable[[int], None]


@dataclass
class FrameStats:
    """Wall-clock statistics of the ticks of one run.

    lateness: how far after its scheduled wall time a tick started; compute: how long it took.
    An overrun is a tick whose compute time exceeds dt (it makes the next one late).
    """

    dt_s: float
    compute_s: list[float] = field(default_factory=list)
    lateness_s: list[float] = field(default_factory=list)

    @property
    def frames(self) -> int:
        return len(self.compute_s)

    @property
    def overruns(self) -> int:
        return int(np.count_nonzero(np.asarray(self.compute_s) > self.dt_s))

    def summary(self) -> dict:
        c = np.asarray(self.compute_s) * 1e6
        lat = np.asarray(self.lateness_s) * 1e3
        if c.size == 0:
            return {"frames": 0, "overruns": 0}
        return {
            "frames": self.frames,
            "overruns": self.overruns,
            "compute_us_mean": float(c.mean()),
            "compute_us_p99": float(np.percentile(c, 99)),
            "compute_us_max": float(c.max()),
            "jitter_ms_p50": float(np.percentile(lat, 50)),
            "jitter_ms_p95": float(np.percentile(lat, 95)),
            "jitter_ms_p99": float(np.percentile(lat, 99)),
            "jitter_ms_max": float(lat.max()),
        }


class Clock:
    """When ticks start. `wait_until(t_s)` blocks until t_s after `start()`, or not at all."""

    realtime = False
    tick0: int | None = None

    def start(self, tick: int = 0) -> None:
        """Start the time base at `tick`; a clock already started keeps its time base, so one
        clock can pace several consecutive `Scheduler.run` calls without drifting."""
        if self.tick0 is None:
            self.rebase(tick)

    def rebase(self, tick: int) -> None:
        """Restart the time base at `tick` (after a pause: do not rush to catch up)."""
        self.tick0 = tick
        self._t0 = time.perf_counter()

    def now(self) -> float:
        return time.perf_counter() - self._t0

    def wait_until(self, t_s: float) -> None:
        pass

    def lateness(self, t_start_s: float, scheduled_s: float) -> float:
        """How late a tick started against its wall-clock slot (0 for a clock that never waits)."""
        return 0.0


class FastClock(Clock):
    """Runs ticks back to back, as fast as the machine allows."""


class RealTimeClock(Clock):
    """Paces ticks to wall-clock time (scaled by `speed`); sleeps, then spins the last 0.5 ms."""

    realtime = True

    def __init__(self, speed: float = 1.0) -> None:
        if not speed > 0:
            raise SchedulerError(f"real-time speed must be > 0, got {speed}")
        self.speed = speed

    def wait_until(self, t_s: float) -> None:
        target = t_s / self.speed
        while True:
            left = target - self.now()
            if left <= 0:
                return
            if left > 5e-4:
                time.sleep(left - 5e-4)

    def lateness(self, t_start_s: float, scheduled_s: float) -> float:
        return max(0.0, t_start_s - scheduled_s / self.speed)


def ticks_every(base_hz: float, rate_hz: float, name: str = "task") -> int:
    """How many base ticks between runs of a task at `rate_hz`; rejects rates that don't fit."""
    if not (base_hz > 0 and rate_hz > 0):
        raise SchedulerError(f"{name}: rates must be > 0 (base {base_hz} Hz, task {rate_hz} Hz)")
    n = base_hz / rate_hz
    n_int = round(n)
    if n_int < 1 or abs(n - n_int) > 1e-9 * max(1.0, n):
        raise SchedulerError(
            f"{name}: rate {rate_hz:g} Hz does not divide the base rate {base_hz:g} Hz; "
            f"use a base rate that is a whole multiple of every task rate"
        )
    return n_int


class Scheduler:
    """Steps tasks on integer ticks at `base_hz`."""

    def __init__(self, tasks: Sequence[Task], base_hz: float = 120.0) -> None:
        self.base_hz = float(base_hz)
        self.dt_s = 1.0 / self.base_hz
        self.tasks = list(tasks)
        self.every = [ticks_every(self.base_hz, t.rate_hz, t.name) for t in self.tasks]
        self.tick = 0

    def time_s(self, k: int | None = None) -> float:
        return (self.tick if k is None else k) * self.dt_s

    def task(self, name: str) -> Task:
        for t in self.tasks:
            if t.name == name:
                return t
        raise KeyError(f"no task '{name}', the tasks: {', '.join(t.name for t in self.tasks)}")

    def insert(self, task: Task, index: int | None = None) -> None:
        """Add a task (at the end, or at `index` in each tick's order); its rate is checked."""
        every = ticks_every(self.base_hz, task.rate_hz, task.name)
        i = len(self.tasks) if index is None else index
        self.tasks.insert(i, task)
        self.every.insert(i, every)

    def replace_step(self, name: str, step: Callable[[int], None]) -> None:
        """The task `name` runs `step` from now on, at its rate and place."""
        t = self.task(name)
        self.tasks[self.tasks.index(t)] = Task(t.name, t.rate_hz, step)

    def run(
        self,
        n_ticks: int,
        clock: Clock | None = None,
        stop: Callable[[], bool] | None = None,
    ) -> FrameStats:
        """Run up to `n_ticks` ticks (fewer if `stop()` turns true after a tick)."""
        clock = clock or FastClock()
        stats = FrameStats(self.dt_s)
        clock.start(self.tick)
        pairs = list(zip(self.every, (t.step for t in self.tasks)))
        for _ in range(n_ticks):
            k = self.tick
            scheduled = (k - clock.tick0) * self.dt_s
            clock.wait_until(scheduled)
            t_start = clock.now()
            for every, step in pairs:
                if k % every == 0:
                    step(k)
            t_end = clock.now()
            stats.compute_s.append(t_end - t_start)
            stats.lateness_s.append(clock.lateness(t_start, scheduled))
            self.tick = k + 1
            if stop is not None and stop():
                break
        return stats
