"""`cosim bench` runs and reports every figure it promises (no timing is asserted: speed lives in
the benchmark's output, machines here are noisy)."""

import json
import math
import os

import pytest

from cosim.jobs.bench import TARGETS, _jit_warmup, _Stage, format_bench, judge_targets
from tests.conftest import ROOT


def test_bench_writes_the_promised_keys(tmp_path, cosim_main):
    out = tmp_path / "bench.json"
    pair = ROOT / "tests" / "data" / "campaigns" / "bench-pair.yaml"
    small = ROOT / "tests" / "data" / "tunes" / "bench-small.yaml"
    args = ("--duration", "2", "--campaign-s", "2", "--campaign", str(pair), "--tune", str(small))
    args += ("--json", str(out), "--no-jit")  # the compilation's own test is slow
    code, text, err = cosim_main("bench", *args)
    assert code == 0, err
    b = json.loads(out.read_text())
    for key in (
        "jsbsim_us_per_frame",
        "full_us_per_frame",
        "ratio_full_to_jsbsim",
        "realtime_factor_full",
        "peak_rss_mb",
        "stages",
        "campaign_runs_per_min",
        "tune_s",
    ):
        assert key in b, key
    assert b["frames"] == 240  # the 2 s asked for, at 120 Hz
    # the full loop holds a JSBSim step and more; each stage is its own time, the planner's
    # PyBullet queries in the PyBullet stages and not again in the planner's: what the named
    # stages leave of the frame is positive (counted twice, it would not be)
    assert b["full_us_per_frame"] > b["jsbsim_us_per_frame"] > 0
    st = b["stages"]
    assert {"MCA", "collision query (PyBullet)", "workspace limiter + IK"} <= set(st)
    assert all(v > 0 for v in st.values()), st  # "loop, the rest" among them
    # the stages are the timed flight's, and add up to its frame
    assert sum(st.values()) == pytest.approx(b["timed_us_per_frame"], rel=1e-12)
    cores = os.cpu_count() or 1
    want_keys = {"1", str(cores)}  # one worker, and every core
    assert set(b["campaign_runs_per_min"]) == want_keys
    assert all(math.isfinite(v) and v > 0 for v in b["campaign_runs_per_min"].values())
    assert "ratio full / JSBSim" in text
    m = b["mpc"]  # 2 s at 120 Hz, a solve every m["solve_every_frames"] frames
    assert m["solves"] == -(-240 // m["solve_every_frames"])
    assert 0 < m["solve_ms_median"] <= m["solve_ms_p99"] <= m["solve_ms_max"]
    assert "QP solve" in text
    assert b["jit"] is None and "compiled kernels: not timed (--no-jit)" in text
    timed = {"numba_import_s": 0.4, "kernel_compile_s": 9.0, "kernel_load_s": 0.5}  # as shown
    assert (
        "compiled kernels, per process: numba import 0.40 s, kernels compiled 9.00 s (empty "
        "cache) or read from the cache 0.50 s" in format_bench({**b, "jit": timed})
    )
    # the short tune: the start and scipy's smallest first population (5 for 2 parameters),
    # each on the pair's one flight, capped like the campaign's runs, on every core
    t = b["tune"]
    assert (t["candidates"], t["runs"], t["run_s"], t["workers"]) == (6, 6, 2.0, cores)
    assert b["tune_s"] == t["wall_s"] > 0
    assert "short tune (" in text and "6 candidates, 6 2 s runs" in text
    # every target beside its figure: the loop's judged on any flight, the memory and the capped
    # pair's speed-up not on these capped runs
    targets = {t["target"]: t for t in b["targets"]}
    assert list(targets) == [t.what for t in TARGETS]
    loop = targets["full loop against JSBSim alone"]
    assert loop["measured"] == b["ratio_full_to_jsbsim"] and loop["met"] in (True, False)
    assert targets["peak memory per worker"]["met"] is None
    assert targets["default campaign on 2 cores against 1"]["met"] is None
    assert b["flight_s"] == 2.0
    assert "targets:" in text
    assert "peak memory per worker <= 450 MB: not judged: needs the whole bench flight" in text
    # with --tune none no tune is timed, and the text says so
    assert "short tune: not timed (--tune none)" in format_bench(
        {**b, "tune": None, "tune_s": None}
    )


@pytest.mark.slow
def test_bench_times_the_kernels_compiled_apart_from_read_from_the_cache():
    """The kernels' warm-up, apart from the steady state, each in a fresh process: compiling
    them into an empty cache takes longer than reading them back from it."""
    j = _jit_warmup()
    assert 0 < j["kernel_load_s"] < j["kernel_compile_s"] / 2 and j["numba_import_s"] > 0


def test_a_stage_counts_only_its_own_time():
    """Stages timed on a made-up clock: a timed call inside another stage's is that stage's
    time only, a nested call of the same stage is not counted twice, and a call that raises
    still counts."""
    now = [0.0]

    def spend(s: float) -> None:
        now[0] += s

    active: list[float] = []
    outer, inner = _Stage(active, lambda: now[0]), _Stage(active, lambda: now[0])

    def query() -> None:
        spend(2.0)

    timed_query = inner.wrap(query)

    def contact() -> None:  # calls the same stage's other callable, as contact() does touching()
        spend(1.0)
        timed_query()

    timed_contact = inner.wrap(contact)

    def plan() -> None:
        spend(5.0)
        timed_contact()
        spend(0.5)
        raise RuntimeError("a failing step")

    with pytest.raises(RuntimeError):
        outer.wrap(plan)()
    assert (outer.s, inner.s) == (5.5, 3.0)
    assert (outer.n, inner.n) == (1, 2) and active == []
    assert outer.s + inner.s == now[0]


def _figures(**over) -> dict:
    """A bench's figures, made up: each target just met."""
    b = {
        "ratio_full_to_jsbsim": 8.0,
        "realtime_factor_full": 100.0,
        "mpc": {"realtime_factor_full": 60.0, "solve_ms_p99": 2.0},
        "campaign_speedup": 1.8,
        "campaign": "fighter-washout",
        "campaign_run_s": None,
        "machine": {"cores": 2},
        "peak_rss_mb": 450.0,
        "flight_s": None,
        "tune": {"wall_s": 60.0},
    }
    return {**b, **over}


def test_targets_are_met_at_their_limits_and_judged_only_where_the_run_measures_them():
    met = {t["target"]: t["met"] for t in judge_targets(_figures())}
    tune = "the shipped tune to its end on 2 cores"
    assert met.pop(tune) is None  # the bench never flies a whole tune
    assert set(met.values()) == {True}, met
    worse = _figures(
        ratio_full_to_jsbsim=8.01,
        realtime_factor_full=99.9,
        mpc={"realtime_factor_full": 59.9, "solve_ms_p99": 2.01},
        campaign_speedup=1.79,
        peak_rss_mb=450.1,
    )
    missed = {t["target"]: t["met"] for t in judge_targets(worse)}
    assert missed.pop(tune) is None and set(missed.values()) == {False}, missed
    speedup = "default campaign on 2 cores against 1"
    for over in ({"campaign_run_s": 60.0}, {"machine": {"cores": 4}}, {"campaign": "x.yaml"}):
        t = {t["target"]: t for t in judge_targets(_figures(**over))}[speedup]
        assert t["met"] is None and t["measured"] is None and "2 cores" in t["not_judged"]
    memory = {t["target"]: t for t in judge_targets(_figures(flight_s=20.0))}
    assert memory["peak memory per worker"]["not_judged"] == (
        "needs the whole bench flight (here capped at 20 s)"
    )
    untimed = {t["target"]: t for t in judge_targets(_figures(tune=None))}[tune]
    assert untimed["not_judged"] == "no tune timed (--tune none)"
    no_mpc = {t["target"]: t for t in judge_targets(_figures(mpc=None))}
    for name in ("the MPC run, real time", "MPC solve p99"):
        assert no_mpc[name]["met"] is None and "mpc" in no_mpc[name]["not_judged"]


def test_a_campaign_whose_runs_fail_gives_no_throughput(monkeypatch):
    """A failed run ends at once: counted, it would make a broken campaign the fastest. The
    bench refuses to time a campaign with a failed run, naming it and its error."""
    from cosim.cueing import washout
    from cosim.jobs import bench

    def broken(self, cue):
        raise RuntimeError("a broken MCA")

    monkeypatch.setattr(washout.ClassicalWashout, "step", broken)
    pair = str(ROOT / "tests" / "data" / "campaigns" / "bench-pair.yaml")
    with pytest.raises(bench.BenchError, match=r"bench-pair.*: 2 of 2 runs failed .*a broken MCA"):
        bench._throughput(1, 0.5, pair)


def test_a_tune_whose_runs_fail_is_not_timed(monkeypatch):
    from cosim.cueing import washout
    from cosim.jobs import bench

    def broken(self, cue):
        raise RuntimeError("a broken MCA")

    monkeypatch.setattr(washout.ClassicalWashout, "step", broken)
    with pytest.raises(bench.BenchError, match=r"tune fighter-baseline: (\d+) of \1 runs failed"):
        bench._short_tune("fighter-baseline", 0.5, 1)
