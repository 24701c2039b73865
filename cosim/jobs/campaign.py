"""`cosim campaign`: flights × MCAs through the full chain, metrics, report, figures.

A spec (YAML, `CampaignSpec`) lists flights (aircraft, plan, profile, seed) and MCAs of one
platform. Each (flight, MCA) is one run of the full chain, in its own folder
`OUT/runs/<flight>__<mca>/` with log.csv, summary.json, figures and a `result.json` that records
the run's config hash, status, error and metrics. Runs go to a process pool (`--workers N`) or a
Ray cluster (`--executor ray`); a run that fails is recorded with its error and the others go on;
rerunning the same spec skips every run whose result.json holds an ok result for the same hash.
Results are assembled in spec order, so metrics.csv is byte-identical whatever the executor and
the number of workers.
"""

from __future__ import annotations

import csv
import io
import json
import os
import shutil
import time
import traceback
from collections.abc import Callable
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

from cosim import config, resources
from cosim.config import ConfigError, num
from cosim.cueing import mca_label
from cosim.recorder import write_atomic
from cosim.run import COMPLETED

METRICS_COLUMNS = ["flight", "mca", "segment", "channel", "unit", "rmse", "rxy"]


@dataclass(frozen=True)
class FlightSpec:
    aircraft: str
    plan: str
    profile: str
    seed: int = num(0, 0, 2**31 - 1)
    name: str | None = None  # default: <aircraft>-<plan>-<profile>[-s<seed>]

    @property
    def label(self) -> str:
        if self.name:
            return self.name
        base = f"{self.aircraft}-{self.plan}-{self.profile}"
        return base if self.seed == 0 else f"{base}-s{self.seed}"


@dataclass(frozen=True)
class CampaignSpec:
    name: str
    description: str = ""
    flights: tuple[FlightSpec, ...] = ()
    mcas: tuple[str, ...] = ()
    platform: str = "sivor"
    base_hz: float = num(120.0, 10.0, 2000.0)
    on_collision: Literal["halt", "continue"] | None = "continue"
    duration_s: float | None = num(None, 0.0, 36000.0, open_lo=True)  # cap, for short versions
    figures: bool = True
    onsets: bool = False  # seed-1 perception onset delays per degree of freedom in the report

    def __post_init__(self) -> None:
        if not self.flights:
            raise ValueError("flights: a campaign needs at least one flight")
        if not self.mcas:
            raise ValueError("mcas: a campaign needs at least one MCA")
        labels = [f.label for f in self.flights]
        if len(set(labels)) != len(labels):
            raise ValueError(f"flights: two flights share a name ({labels}); give them `name`s")
        mca_labels = [mca_label(m) for m in self.mcas]
        if len(set(mca_labels)) != len(mca_labels):
            raise ValueError(f"mcas: two MCAs share a name ({mca_labels})")
        for lab in labels + mca_labels:
            if not lab or any(c in lab for c in "/\\") or lab.startswith(".") or ".." in lab:
                raise ValueError(
                    f"flights/mcas: '{lab}' cannot be used as a folder name inside the output"
                )


def load_spec(path: str | Path) -> CampaignSpec:
    """A campaign by name (campaigns/<name>.yaml along the search path) or path."""
    path = resources.find("campaigns", path)
    spec = config.load(CampaignSpec, path)
    # validate every name now, so a typo fails before hours of flying
    from cosim.aircraft import load_config
    from cosim.cueing import load_preset
    from cosim.pilots.plan import check_for_aircraft, load_plan

    for i, f in enumerate(spec.flights):
        try:
            ac = load_config(f.aircraft)
            plan, src = load_plan(f.plan)
            check_for_aircraft(plan, src, ac, f"aircraft/{ac.name}.yaml")
            if f.profile not in plan.profiles:
                raise ConfigError(
                    f"no profile '{f.profile}' in {src}, known: {', '.join(plan.profiles)}"
                )
        except ConfigError as e:
            raise ConfigError(f"{path}: flights[{i}]: {e}") from None
    for i, m in enumerate(spec.mcas):
        try:
            load_preset(spec.platform, m)
        except ConfigError as e:
            raise ConfigError(f"{path}: mcas[{i}]: {e}") from None
    return spec


@dataclass(frozen=True)
class RunJob:
    flight: str
    mca: str
    run_spec: dict
    out_dir: str
    hash: str
    figures: bool = False  # the run's own figure of its workspace use (drawn by its worker)

    @property
    def name(self) -> str:
        return f"{self.flight}__{self.mca}"


def plan_jobs(spec: CampaignSpec, out: Path) -> list[RunJob]:
    from cosim.run import RunSpec, run_hash

    jobs = []
    for f in spec.flights:
        for m in spec.mcas:
            rs = RunSpec(
                aircraft=f.aircraft,
                plan=f.plan,
                profile=f.profile,
                seed=f.seed,
                mca=m,
                platform=spec.platform,
                base_hz=spec.base_hz,
                pilot_hz=spec.base_hz,
                record_hz=spec.base_hz,
                on_collision=spec.on_collision,
                duration_s=spec.duration_s,
            )
            label = mca_label(m)
            d = out / "runs" / f"{f.label}__{label}"
            jobs.append(
                RunJob(f.label, label, config.to_plain(rs), str(d), run_hash(rs), spec.figures)
            )
    return jobs


def execute_job(
    job: RunJob, progress: Callable[[str, float], None] | None = None, onsets: bool = False
) -> dict:
    """Fly one run and write its folder; never raises: a failure is a result with an error."""
    result = _fly(job, progress, onsets)
    release_memory()  # the run's objects are gone now: the next run starts from a trimmed heap
    return result


def _fly(job: RunJob, progress, onsets: bool) -> dict:
    from cosim.metrics import flight_metrics
    from cosim.outputs import write_outputs
    from cosim.run import Run, RunSpec

    t0 = time.perf_counter()
    out = Path(job.out_dir)
    result = {"run": job.name, "flight": job.flight, "mca": job.mca, "hash": job.hash}
    partial = None
    try:
        spec = config.build(RunSpec, job.run_spec, job.name)
        run = Run(spec)
        partial = _PartialLog(out, run.recorder)

        def on_progress(t: float) -> None:
            partial.flush()  # a killed worker still leaves the frames flown so far
            if progress:
                progress(job.name, t)

        res = run.execute(progress=on_progress)
        write_outputs(res, out, run)
        partial.remove()
        cols = res.log  # what log.csv holds (numbers round-trip exactly), not parsed back
        result["metrics"] = flight_metrics(cols) if len(cols["t"]) > 2 else []
        summary = json.loads((out / "summary.json").read_text())
        result["summary"] = {
            k: summary.get(k)
            for k in (
                "frames",
                "duration_s",
                "collisions",
                "min_clearance_m",
                "workspace_saturation",
                "plan_completed",
            )
        }
        result["platform"] = summary.get("platform_detail")
        if job.figures and run.platform is not None and len(cols["t"]) > 1:
            from cosim.report import plot_workspace

            axes = run.platform.joint_axes
            plot_workspace(cols, axes, out / "workspace.png", job.name)
        if onsets:
            from cosim.perception import onset_delays

            result["onsets"] = onset_delays(cols, 1.0 / spec.record_hz)
        result["status"] = summary["status"]
        result["error"] = res.error
        result["status_reason"] = summary["status_reason"]
    except Exception as e:  # noqa: BLE001 - a failed run is recorded, the campaign goes on
        result["status"] = "failed"
        result["error"] = f"{type(e).__name__}: {e}"
        result["traceback"] = traceback.format_exc(limit=5)
        if partial is not None:
            partial.to_csv()
    result["wall_s"] = round(time.perf_counter() - t0, 3)
    out.mkdir(parents=True, exist_ok=True)
    write_atomic(out / "result.json", json.dumps(result, indent=1) + "\n")
    return result


def release_memory() -> None:
    """Give the memory a finished run (or report section) freed back to the system: without it
    a process that flies runs one after the other peaks higher at each (glibc keeps freed heap
    pages; a 1-worker campaign peaked at 320-330 MB, with it at 290).

    A Ctrl-C during the collection would be raised inside some object's finalizer, where Python
    prints and drops it: it is held until the collection is over, then handled as it would
    have been."""
    import ctypes
    import gc
    import signal
    import threading

    held: list[int] = []
    main = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGINT, lambda *_: held.append(1)) if main else None
    try:
        gc.collect()
        try:
            ctypes.CDLL("libc.so.6").malloc_trim(0)
        except (OSError, AttributeError):  # not glibc: nothing to trim
            pass
    finally:
        if main:
            signal.signal(signal.SIGINT, previous)
    if held:
        if callable(previous):
            previous(signal.SIGINT, None)
        elif previous == signal.SIG_DFL:
            signal.raise_signal(signal.SIGINT)


class _PartialLog:
    """What survives a run that dies: its recorded rows (no vest_* yet), appended as it flies
    to `log.partial.bin` as pickled column pieces (cheap: formatting them as CSV text as well
    would cost a run a tenth of its time). A run that fails, or whose worker is killed, gets
    them as `log.partial.csv` (`to_csv`); a run that completes removes them."""

    def __init__(self, out_dir: Path, recorder=None) -> None:
        self.bin, self.csv = out_dir / "log.partial.bin", out_dir / "log.partial.csv"
        self.rec, self.done = recorder, 0

    def flush(self) -> None:
        import pickle

        cols = self.rec.columns_from(self.done)
        self.bin.parent.mkdir(parents=True, exist_ok=True)
        with open(self.bin, "ab" if self.done else "wb") as fh:
            pickle.dump(cols, fh, protocol=pickle.HIGHEST_PROTOCOL)
        self.done += len(next(iter(cols.values()))) if cols else 0

    def to_csv(self) -> None:
        """The pieces flushed so far (up to the last whole one) as log.partial.csv."""
        import pickle

        import numpy as np

        from cosim.recorder import csv_chunks, write_atomic_chunks

        pieces = []
        try:
            with open(self.bin, "rb") as fh:
                while True:
                    pieces.append(pickle.load(fh))
        except FileNotFoundError:
            return
        except (EOFError, pickle.UnpicklingError, ValueError):  # the end, or a cut last piece
            pass
        if pieces:
            cols = {n: np.concatenate([p[n] for p in pieces]) for n in pieces[0]}
            write_atomic_chunks(self.csv, csv_chunks(cols))
        self.bin.unlink(missing_ok=True)

    def remove(self) -> None:
        self.bin.unlink(missing_ok=True)
        self.csv.unlink(missing_ok=True)  # a previous, killed attempt's


def _cached(job: RunJob) -> dict | None:
    p = Path(job.out_dir) / "result.json"
    try:
        r = json.loads(p.read_text())
    except (OSError, ValueError):
        return None
    return r if r.get("hash") == job.hash and r.get("status") in COMPLETED else None


def _worker(job: RunJob, queue, onsets: bool) -> dict:
    def progress(name: str, t: float) -> None:
        if queue is not None:
            queue.put((name, t))

    return execute_job(job, progress, onsets)


@dataclass
class CampaignResult:
    out: Path
    results: list[dict] = field(default_factory=list)
    skipped: int = 0

    @property
    def failed(self) -> list[dict]:
        """Runs that did not fly to their end (an error, a dead worker)."""
        return [r for r in self.results if r.get("status") not in COMPLETED]

    @property
    def invalid(self) -> list[dict]:
        """Runs that flew to their end but are not valid results (collided, halted)."""
        return [r for r in self.results if r.get("status") in COMPLETED[1:]]


def run_campaign(
    spec_path: str | Path,
    out_dir: str | Path,
    workers: int | None = None,
    executor: str = "process",
    address: str | None = None,
    show_progress: bool = True,
) -> CampaignResult:
    spec_path = resources.find("campaigns", spec_path)
    spec = load_spec(spec_path)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    jobs = plan_jobs(spec, out)
    workers = workers or os.cpu_count() or 1
    done: dict[str, dict] = {}
    todo = []
    for j in jobs:
        cached = _cached(j)
        if cached is not None:
            done[j.name] = cached
        else:
            todo.append(j)
    # the heaviest runs first (an MPC solves a QP every few frames), each flight's runs together
    # so its report section can be made while the next flight's runs fly
    heavy = _heavy_labels(spec)
    flight_order = {f.label: i for i, f in enumerate(spec.flights)}
    todo.sort(key=lambda j: (flight_order[j.flight], j.mca not in heavy))
    report = _EarlyReport(spec, out, jobs, done)
    bar = _progress_bar(len(jobs), len(done), show_progress)

    def ended(name: str, result: dict) -> None:
        done[name] = result
        bar.update(1)
        report.ended(name, result)

    try:
        if executor == "ray":
            _run_ray(todo, address, spec.onsets, ended, report.start)
        elif workers <= 1 or len(todo) <= 1:
            report.start()
            for j in todo:
                r = execute_job(j, lambda n, t: bar.set_postfix_str(f"{n} t={t:.0f}s"), spec.onsets)
                ended(j.name, r)
        else:
            _run_pool(todo, workers, spec.onsets, bar, ended, report.start)
    finally:
        bar.close()
    results = [done[j.name] for j in jobs]
    write_campaign_outputs(
        spec, out, results, Path(spec_path), report.sections, bode_done=report.bode_done
    )
    return CampaignResult(out, results, skipped=len(jobs) - len(todo))


def _heavy_labels(spec: CampaignSpec) -> set[str]:
    from cosim.cueing import capabilities, load_preset

    heavy = set()
    for m in spec.mcas:
        try:
            if "heavy" in capabilities(load_preset(spec.platform, m)):
                heavy.add(mca_label(m))
        except (ConfigError, OSError):  # its runs fail and say why; the order does not matter
            pass
    return heavy


class _EarlyReport:
    """The report's slow parts, made while runs still fly: the Bode figure once the runs have
    started (the pool's workers are still importing), and each flight's section (its logs
    read, its figures drawn) as soon as all its runs have ended."""

    def __init__(self, spec: CampaignSpec, out: Path, jobs: list[RunJob], done: dict) -> None:
        self.spec, self.out = spec, out
        self.flights = {
            f.label: [j.name for j in jobs if j.flight == f.label] for f in spec.flights
        }
        self.results = dict(done)
        self.sections: dict[str, dict] = {}
        self.bode_done = False

    def start(self) -> None:
        from cosim.report import draw_bode

        if self.spec.figures:
            try:
                draw_bode(self.spec, self.out)
                self.bode_done = True
            except Exception:  # noqa: BLE001 - drawn again with the report, which says why
                pass

    def ended(self, name: str, result: dict) -> None:
        from cosim.report import flight_section

        self.results[name] = result
        for fl, names in self.flights.items():
            if fl not in self.sections and all(n in self.results for n in names):
                runs = [self.results[n] for n in names]
                try:
                    self.sections[fl] = flight_section(self.spec, self.out, fl, runs)
                except Exception:  # noqa: BLE001 - made again with the report, which says why
                    self.sections[fl] = None
                release_memory()


def _progress_bar(total: int, initial: int, show: bool):
    from tqdm import tqdm

    return tqdm(total=total, initial=initial, unit="run", disable=not show, dynamic_ncols=True)


def _run_pool(todo: list[RunJob], workers: int, onsets: bool, bar, ended, started) -> None:
    """Runs on a spawn process pool. A worker that dies (killed, out of memory) fails the runs
    that were on the pool with the error; Ctrl-C cancels what has not started, stops the
    workers and propagates, keeping every run already finished."""
    import multiprocessing as mp
    from concurrent.futures.process import BrokenProcessPool

    ctx = mp.get_context("spawn")
    with ctx.Manager() as manager:
        queue = manager.Queue()
        pool = ProcessPoolExecutor(max_workers=workers, mp_context=ctx)
        try:
            futures = {pool.submit(_worker, j, queue, onsets): j for j in todo}
            started()
            latest: dict[str, float] = {}
            pending = set(futures)
            while pending:
                finished, pending = wait(pending, timeout=0.5, return_when=FIRST_COMPLETED)
                try:  # progress is cosmetic: a dead manager must not end the campaign
                    while not queue.empty():
                        name, t = queue.get_nowait()
                        latest[name] = t
                except Exception:  # noqa: BLE001
                    pass
                for fut in finished:
                    j = futures[fut]
                    try:
                        r = fut.result()
                    except (BrokenProcessPool, Exception) as e:  # noqa: BLE001
                        r = _failed(j, f"worker died: {type(e).__name__}: {e}")
                    latest.pop(j.name, None)
                    ended(j.name, r)
                if latest:
                    bar.set_postfix_str(
                        ", ".join(f"{n} t={t:.0f}s" for n, t in sorted(latest.items()))
                    )
        except KeyboardInterrupt:
            pool.shutdown(wait=False, cancel_futures=True)
            for proc in list(getattr(pool, "_processes", {}).values()):
                proc.terminate()
            raise
        finally:
            pool.shutdown(wait=True, cancel_futures=True)


def _failed(j: RunJob, error: str) -> dict:
    """A run that never returned (its worker died): recorded in its folder like any failure."""
    r = {"run": j.name, "flight": j.flight, "mca": j.mca, "hash": j.hash, "status": "failed"}
    r["error"] = error
    d = Path(j.out_dir)
    d.mkdir(parents=True, exist_ok=True)
    _PartialLog(d).to_csv()  # the frames it flew, as its worker last flushed them
    write_atomic(d / "result.json", json.dumps(r, indent=1) + "\n")
    return r


def _run_ray(todo: list[RunJob], address: str | None, onsets: bool, ended, started) -> None:
    try:
        import ray
    except ImportError:
        raise ConfigError(
            "--executor ray: Ray is not installed (pip install 'cosim[ray]')"
        ) from None
    started_here = not ray.is_initialized()
    if started_here:
        ray.init(address=address, include_dashboard=False, log_to_driver=False)
    try:
        remote = ray.remote(execute_job)
        refs = {remote.remote(j, None, onsets): j for j in todo}
        started()
        pending = list(refs)
        while pending:
            ready, pending = ray.wait(pending, num_returns=1)
            for r in ready:
                j = refs[r]
                try:
                    res = ray.get(r)
                except Exception as e:  # noqa: BLE001
                    res = _failed(j, f"ray task failed: {e}")
                ended(j.name, res)
    finally:
        if started_here:
            ray.shutdown()


def metrics_csv(results: list[dict]) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(METRICS_COLUMNS)
    for r in results:
        for m in r.get("metrics") or []:
            w.writerow(
                [
                    r["flight"],
                    r["mca"],
                    m["segment"],
                    m["channel"],
                    m["unit"],
                    repr(float(m["rmse"])),
                    repr(float(m["rxy"])),
                ]
            )
    return buf.getvalue()


def write_campaign_outputs(
    spec: CampaignSpec,
    out: Path,
    results: list[dict],
    spec_path: Path,
    sections: dict | None = None,
    bode_done: bool = False,
) -> None:
    from cosim.report import campaign_report

    write_atomic(out / "metrics.csv", metrics_csv(results))
    shutil.copyfile(spec_path, out / "campaign.yaml") if spec_path.resolve() != (
        out / "campaign.yaml"
    ).resolve() else None
    campaign_report(spec, out, results, sections, bode_done)
