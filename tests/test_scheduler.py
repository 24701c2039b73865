import time

import pytest

from cosim.scheduler import FastClock, RealTimeClock, Scheduler, SchedulerError, Task, ticks_every


def test_rates_that_divide_the_base_rate_run_every_n_ticks():
    calls = {"a": [], "b": [], "c": []}
    tasks = [
        Task(n, r, lambda k, n=n: calls[n].append(k))
        for n, r in (("a", 240), ("b", 120), ("c", 60))
    ]
    Scheduler(tasks, base_hz=240).run(12)
    assert calls["a"] == list(range(12))
    assert calls["b"] == list(range(0, 12, 2))
    assert calls["c"] == list(range(0, 12, 4))


@pytest.mark.parametrize("base,rate", [(120, 240), (120, 50), (100, 30), (120, 0)])
def test_rates_that_do_not_fit_are_rejected_with_the_task_named(base, rate):
    with pytest.raises(SchedulerError, match="platform"):
        Scheduler([Task("platform", rate, lambda k: None)], base_hz=base)


def test_ticks_every_is_exact_for_common_rates():
    assert ticks_every(1000, 125) == 8
    assert ticks_every(120, 120) == 1
    assert ticks_every(120, 40) == 3


def test_tasks_run_in_the_given_order_within_a_tick():
    order = []
    tasks = [
        Task(n, 120, lambda k, n=n: order.append((k, n))) for n in ("pilot", "aircraft", "rec")
    ]
    Scheduler(tasks).run(2)
    assert order == [
        (0, "pilot"),
        (0, "aircraft"),
        (0, "rec"),
        (1, "pilot"),
        (1, "aircraft"),
        (1, "rec"),
    ]


def test_stop_ends_the_run_after_the_tick_that_set_it():
    seen = []
    s = Scheduler([Task("x", 120, seen.append)])
    s.run(100, stop=lambda: len(seen) >= 5)
    assert seen == [0, 1, 2, 3, 4] and s.tick == 5
    assert s.time_s() == pytest.approx(5 / 120)


def test_real_time_clock_never_runs_ahead_of_the_wall_clock():
    s = Scheduler([Task("x", 120, lambda k: None)])
    t0 = time.perf_counter()
    stats = s.run(36, RealTimeClock())
    elapsed = time.perf_counter() - t0
    # the 36th tick may start no earlier than 35 dt after the first
    assert elapsed >= 35 / 120
    summ = stats.summary()
    # (overruns depend on the machine's load: their counting is tested on a fake clock)
    assert summ["frames"] == 36
    assert {"jitter_ms_p50", "jitter_ms_p99", "jitter_ms_max"} <= summ.keys()


def test_overruns_are_counted():
    s = Scheduler([Task("slow", 120, lambda k: time.sleep(0.02) if k == 2 else None)])
    stats = s.run(5, FastClock())
    assert stats.overruns == 1


def test_real_time_speed_must_be_positive():
    with pytest.raises(SchedulerError):
        RealTimeClock(speed=0)
