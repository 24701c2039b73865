"""`cosim campaign`: flights × MCAs through the full chain, metrics, report, figures.

A spec (YAML, `CampaignSpec`) lists flights (aircraft, plan, profile, seed) and MCAs of one
platform. Each (flight, MCA) is one run of the full chain, in its own folder
`OUT/runs/<flight>__<mca>/` with log.csv, summary.json, figures and a `result.json` that records
the run's config hash, status, error and metrics. Runs go to a process pool (`--workers N`) or a
Ray cluster (`--executor ray`); a run that fails is recorded with its error and the others go on;
rerunning the same spec skips every run whose result.json holds a finished result (ok, collided,
halted) for the same hash. This module is the executor; the spec and one run's job are in
`cosim.campaign`, the report in `cosim.report`.
Results are assembled in spec order, so metrics.csv is byte-identical whatever the executor and
the number of workers.
"""

from __future__ import annotations

import contextlib
import csv
import importlib.metadata
import io
import os
import signal
import sys
import threading
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass, field
from multiprocessing.managers import SyncManager
from pathlib import Path

import yaml

from cosim import config, resources
from cosim.campaign.job import PartialLog, cached_result, execute_job, failed_result, release_memory
from cosim.campaign.spec import (
    CampaignSpec,
    FlightSpec,
    RunJob,
    check_spec,
    load_spec,
    plan_jobs,
    submission_order,
)
from cosim.config import ConfigError
from cosim.published import SIDE_BY_SIDE_FIELDS, side_by_side_rows
from cosim.recorder import write_atomic
from cosim.report import campaign_report, draw_bode, flight_section
from cosim.run import COMPLETED

__all__ = [
    "CampaignResult",
    "CampaignSpec",
    "FlightSpec",
    "PartialLog",
    "RunJob",
    "load_spec",
    "plan_jobs",
    "run_campaign",
]

METRICS_COLUMNS = ["flight", "mca", "segment", "channel", "unit", "rmse", "rxy"]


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
        """Runs that flew to their end but are not valid results (collided, halted, incomplete)."""
        return [r for r in self.results if r.get("status") in COMPLETED[1:]]


def _has_results(out: Path) -> bool:
    """Whether `out` holds a run's result already: a resume, which may need no pool at all (its
    forkserver is then started only if it does)."""
    return next(out.glob("runs/*/result.json"), None) is not None


def _check_same_campaign(out: Path, name: str) -> None:
    """Refuse an output folder that holds another campaign's results (its campaign.yaml)."""
    held = out / "campaign.yaml"
    if not held.exists():
        return
    try:
        other = config.load_yaml(held).get("name")
    except (OSError, ValueError, AttributeError, yaml.YAMLError):
        other = None
    if other != name:
        was = f"campaign '{other}'" if other else "an unreadable campaign.yaml"
        raise ConfigError(
            f"--out {out}: holds {was}, not '{name}'; give another --out, or --force to "
            "write this campaign's results there"
        )


def run_campaign(
    spec: CampaignSpec | str | Path,
    out_dir: str | Path,
    workers: int | None = None,
    executor: str = "process",
    address: str | None = None,
    show_progress: bool = True,
    force: bool = False,
) -> CampaignResult:
    """Fly a campaign (a spec built in memory, or one by name or path), resuming what an
    earlier call into the same `out_dir` finished. An `out_dir` that holds another campaign
    is refused unless `force`."""
    check_executor(executor, address)
    out = Path(out_dir)
    if isinstance(spec, CampaignSpec):
        where, spec_text = f"campaign '{spec.name}'", None
    else:
        spec_path = resources.find("campaigns", spec)
        spec = config.load(CampaignSpec, spec_path)  # which says what is wrong with the file
        where, spec_text = str(spec_path), spec_path.read_text()
    pool = executor == "process" and (workers or os.cpu_count() or 1) > 1
    if pool and len(spec.flights) * len(spec.mcas) > 1 and not _has_results(out):
        _start_forkserver()  # its imports run while the spec is checked
    spec = check_spec(spec, where)
    if spec_text is None:
        spec_text = yaml.safe_dump(config.to_plain(spec), sort_keys=False)
    if not force:
        _check_same_campaign(out, spec.name)
    out.mkdir(parents=True, exist_ok=True)
    # said at once, so a folder whose campaign is stopped midway is still recognized
    write_atomic(out / "campaign.yaml", spec_text)
    jobs = plan_jobs(spec, out)
    workers = workers or os.cpu_count() or 1
    done: dict[str, dict] = {}
    todo = []
    for j in jobs:
        cached = cached_result(j)
        if cached is not None:
            done[j.name] = cached
        else:
            todo.append(j)
    todo = submission_order(spec, todo)
    report = _EarlyReport(spec, out, jobs, done)
    bar = _progress_bar(len(jobs), len(done), show_progress)

    def ended(name: str, result: dict) -> None:
        columns = result.pop("columns", None)  # for its flight's section only
        done[name] = result
        bar.update(1)
        bar.ended(name, result.get("status", "failed"))
        report.ended(name, result, columns)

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
    report.start()  # if no worker was ever idle (the last runs ended together): with the columns
    results = [done[j.name] for j in jobs]
    write_campaign_outputs(spec, out, results, spec_text, report.sections, report.bode_done)
    return CampaignResult(out, results, skipped=len(jobs) - len(todo))


# the runs' section columns the campaign's process keeps at most (about ten whole runs' of the
# default campaign): a tune's flight has 19 runs; past it, a section reads its runs' logs
SECTION_COLUMNS_MAX_B = 64 * 2**20


def _size_b(columns: dict[str, dict]) -> int:
    """The bytes of runs' columns (by run name, then column name)."""
    return sum(a.nbytes for c in columns.values() for a in c.values())


class _EarlyReport:
    """The report's slow parts, made while runs still fly: the Bode figure, and each flight's
    section (its runs' columns, as their workers handed them over or read from their logs,
    and its figures) once all its runs have ended. Made only from `start()` on: a pool calls
    it once a worker has no run left to take, so the drawing takes an idle core rather than
    one a run needs (on 2 workers it took 2.7 s of the workers' cores)."""

    def __init__(self, spec: CampaignSpec, out: Path, jobs: list[RunJob], done: dict) -> None:
        self.spec, self.out = spec, out
        self.flights = {
            f.label: [j.name for j in jobs if j.flight == f.label] for f in spec.flights
        }
        self.results = dict(done)
        self.sections: dict[str, dict] = {}
        self.columns: dict[str, dict] = {}  # the runs' section columns, until their section
        self.bode_done = self.started = False

    def start(self) -> None:

        if self.started:
            return
        self.started = True
        if self.spec.figures:
            try:
                draw_bode(self.spec, self.out)
                self.bode_done = True
            except Exception:  # noqa: BLE001 - drawn again with the report, which says why
                pass
        self._sections()

    def ended(self, name: str, result: dict, columns: dict | None = None) -> None:

        self.results[name] = result
        if columns is not None:
            self.columns[name] = columns
            if _size_b(self.columns) > SECTION_COLUMNS_MAX_B:  # past the cap: read from its log
                del self.columns[name]
        if self.started:
            self._sections()

    def _sections(self) -> None:

        for fl, names in self.flights.items():
            if fl not in self.sections and all(n in self.results for n in names):
                runs = [self.results[n] for n in names]
                handed = {n: self.columns.pop(n) for n in names if n in self.columns}
                try:
                    self.sections[fl] = flight_section(self.spec, self.out, fl, runs, handed)
                except Exception:  # noqa: BLE001 - made again with the report, which says why
                    self.sections[fl] = None
                release_memory()


def _progress_bar(total: int, initial: int, show: bool, stream=None):
    """A bar on a terminal; elsewhere (a CI log, `make campaign > log`) a line per finished run,
    since a bar redrawn into a file is a line per refresh."""
    stream = stream or sys.stderr
    if show and not stream.isatty():
        return RunLines(total, initial, stream)
    from tqdm import tqdm

    class RunBar(tqdm):
        def ended(self, name: str, status: str) -> None:  # the bar's count says it
            pass

    return RunBar(total=total, initial=initial, unit="run", disable=not show, dynamic_ncols=True)


class RunLines:
    """The progress bar's interface (tqdm's update, set_postfix_str and close, and ended(name,
    status) when a run ends), as one line per finished run."""

    def __init__(self, total: int, initial: int, stream) -> None:
        self.total, self.n, self.stream = total, initial, stream
        if initial:
            print(f"{initial}/{total} runs already done", file=stream, flush=True)

    def update(self, k: int = 1) -> None:
        self.n += k

    def ended(self, name: str, status: str) -> None:
        print(f"[{self.n}/{self.total}] {name}: {status}", file=self.stream, flush=True)

    def set_postfix_str(self, text: str) -> None:  # a bar's live detail: not for a log
        pass

    def close(self) -> None:
        pass


def die_with_parent(campaign_pid: int, environ: dict[str, str] | None = None) -> None:
    """In a worker: the campaign's environment as it is now (the search path of `--path` is in
    COSIM_PATH; a forkserver's children would otherwise have the one it started with), and an
    end (SIGTERM) as soon as the campaign process ends, killed included, so no worker outlives
    it and writes into its folders; a worker whose campaign is already gone exits. A thread
    waits for the end (Linux: on a pidfd of the campaign; elsewhere it polls). The kernel's
    parent-death signal cannot do it: a worker's parent is the forkserver, which lives as long
    as any of its children does."""
    if environ is not None:
        os.environ.clear()
        os.environ.update(environ)
    if not _alive(campaign_pid):
        raise SystemExit(1)
    threading.Thread(target=_end_with, args=(campaign_pid,), daemon=True).start()


def start_worker(campaign_pid: int, environ: dict[str, str] | None = None) -> None:
    """A pool worker's start: `die_with_parent`, then what it has imported set aside from the
    garbage collector (gc.freeze), so the collection after each run walks the run's objects
    only (0.07 -> 0.02 s)."""
    import gc

    die_with_parent(campaign_pid, environ)
    gc.freeze()


def _end_with(pid: int) -> None:
    import select
    import time

    try:
        fd = os.pidfd_open(pid)
    except (AttributeError, OSError):  # not Linux, or already gone: poll
        while _alive(pid):
            time.sleep(0.2)
    else:
        poll = select.poll()
        poll.register(fd, select.POLLIN)
        poll.poll()
    os.kill(os.getpid(), signal.SIGTERM)


def _alive(pid: int) -> bool:
    """The process runs (a zombie, ended but not yet reaped, does not)."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except FileNotFoundError:
        if Path("/proc/self/stat").exists():
            return False
    except OSError:  # a /proc that hides other processes: ask the kernel below
        pass
    else:
        return stat.rsplit(")", 1)[1].split()[0] != "Z"
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        pass
    return True


# what the forkserver imports once, so each worker forked from it starts with the chain loaded:
# the platform kinds (PyBullet, numba and the arm's compiled IK, which the job modules import only
# when a platform is built) and python-control (with the scipy.signal and matplotlib it imports,
# which cosim imports only when the first filter is built)
WORKER_PRELOAD = [
    "cosim.jobs.campaign",
    "cosim.platforms.platform",
    "cosim.platforms.hexapod",
    "cosim.platforms.compiled",  # every kernel, the washout's and the aircraft's among them
    "control",
]


def _start_forkserver() -> None:
    """The workers' forkserver started, with SIGINT ignored in it (see `_pool_start_shielded`);
    its imports (`WORKER_PRELOAD`, about 1 s) run in it from now on, so a campaign starts it
    before checking its spec. Nothing if it runs already."""
    import multiprocessing as mp
    from multiprocessing import forkserver

    mp.get_context("forkserver").set_forkserver_preload(WORKER_PRELOAD)
    on_main = threading.current_thread() is threading.main_thread()
    previous = signal.getsignal(signal.SIGINT) if on_main else None
    if previous is None:
        forkserver.ensure_running()
        return
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        forkserver.ensure_running()
    finally:
        signal.signal(signal.SIGINT, previous)


@contextlib.contextmanager
def _pool_start_shielded():
    """The pool's progress manager started (and its forkserver, if `run_campaign` has not
    started it yet) as one step that a Ctrl-C does not cut in two. A terminal's Ctrl-C reaches
    every process of its group: the forkserver is started with SIGINT ignored (it survives
    exec and the server's forks, so the workers ignore it too: the campaign's process answers
    it and stops them itself), and a Ctrl-C while the manager waits for the rest of the
    server's imports is answered once it is up, not midway (the manager would then start
    after the campaign had gone). Yields the list a Ctrl-C meanwhile is recorded in. A Ctrl-C
    in the milliseconds of the server's own start is dropped. Off the main thread, or under a
    SIGINT handler set outside Python (neither can be put back), nothing is shielded; nor is
    a forkserver this process started before."""
    _start_forkserver()
    on_main = threading.current_thread() is threading.main_thread()
    previous = signal.getsignal(signal.SIGINT) if on_main else None
    if previous is None:
        yield []
        return
    pressed: list[bool] = []
    signal.signal(signal.SIGINT, lambda *_: pressed.append(True))
    try:
        yield pressed
    finally:
        signal.signal(signal.SIGINT, previous)


def _run_pool(todo: list[RunJob], workers: int, onsets: bool, bar, ended, started) -> None:
    """Runs on a process pool forked from a forkserver (a clean process that has imported the
    chain once, `WORKER_PRELOAD`; in one Python process, every campaign's workers come from
    the same one). A worker that dies (killed, out of memory) fails the runs that were on the
    pool with the error; Ctrl-C cancels what has not started, stops the workers and
    propagates, keeping every run already finished."""
    import multiprocessing as mp
    from concurrent.futures.process import BrokenProcessPool

    ctx = mp.get_context("forkserver")
    manager = SyncManager(ctx=ctx)
    env = dict(os.environ)
    with _pool_start_shielded() as pressed:
        manager.start(die_with_parent, (os.getpid(), env))  # the progress server ends with us
    with manager:
        if pressed:
            raise KeyboardInterrupt
        queue = manager.Queue()
        pool = ProcessPoolExecutor(
            max_workers=workers,
            mp_context=ctx,
            initializer=start_worker,
            initargs=(os.getpid(), env),
        )
        try:
            futures = {pool.submit(_worker, j, queue, onsets): j for j in todo}
            latest: dict[str, float] = {}
            pending = set(futures)
            while pending:
                if len(pending) < workers:  # a worker has nothing left to take
                    started()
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
                        r = failed_result(j, f"worker died: {type(e).__name__}: {e}")
                    latest.pop(j.name, None)
                    ended(j.name, r)
                if latest:
                    bar.set_postfix_str(
                        ", ".join(f"{n} t={t:.0f}s" for n, t in sorted(latest.items()))
                    )
        except KeyboardInterrupt:
            # the workers, taken before shutdown (which forgets them), are stopped now: a run
            # in flight is lost, its finished neighbours are kept
            procs = list((getattr(pool, "_processes", None) or {}).values())
            pool_thread = getattr(pool, "_executor_manager_thread", None)
            pool.shutdown(wait=False, cancel_futures=True)
            for proc in procs:
                proc.terminate()
            # the pool's own thread is awaited as shutdown(wait=True) would: left running, it
            # closes its wake-up pipe while the interpreter's exit writes to it (an OSError
            # printed at exit in Python 3.11)
            if pool_thread is not None:
                pool_thread.join(timeout=30)
            raise
        finally:
            pool.shutdown(wait=True, cancel_futures=True)


def _installed_version(dist: str) -> str:
    try:
        return importlib.metadata.version(dist)
    except importlib.metadata.PackageNotFoundError:
        raise ConfigError(
            f"--executor {dist}: {dist} is not installed (pip install 'cosim[{dist}]')"
        ) from None


def check_executor(executor: str, address: str | None) -> None:
    """Before anything is written: a Ray executor that would start a local instance (no
    address, or "local") may, with its token authentication."""
    if executor == "ray" and address in (None, "local"):
        check_local_ray_auth(_installed_version("ray"), os.environ.get("RAY_AUTH_MODE"))


RAY_TOKEN_AUTH_VERSION = (2, 59)  # the first Ray whose local instances require a token by default


def check_local_ray_auth(version: str, auth_mode: str | None) -> None:
    """Refuse to start a local Ray instance anyone on the network could use.

    Ray's servers listen on every interface, and ray.init turns 127.0.0.1 into the node's own
    address, so the instance cannot be bound to localhost; its token authentication is what keeps
    it private (on by default for local instances from Ray 2.59)."""
    try:
        major_minor = tuple(int(x) for x in version.split(".")[:2])
    except ValueError:
        major_minor = (0, 0)
    if major_minor < RAY_TOKEN_AUTH_VERSION:
        raise ConfigError(
            f"--executor ray: Ray {version} starts a local instance without authentication, "
            "listening on every interface; install Ray >= 2.59 (pip install 'cosim[ray]')"
        )
    if (auth_mode or "token").strip().lower() != "token":
        raise ConfigError(
            f"--executor ray: RAY_AUTH_MODE={auth_mode} would start a local Ray instance without "
            "authentication, listening on every interface; unset it or set it to 'token' "
            "(or give --address of a cluster you secure yourself)"
        )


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
                    res = failed_result(j, f"ray task failed: {e}")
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


def rows_csv(rows: list[dict], fields: tuple[str, ...]) -> str:
    """CSV of dict rows; floats as repr (they round-trip), None as empty."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(fields)
    for r in rows:
        w.writerow(
            [
                "" if r[k] is None else repr(r[k]) if isinstance(r[k], float) else r[k]
                for k in fields
            ]
        )
    return buf.getvalue()


def write_campaign_outputs(
    spec: CampaignSpec,
    out: Path,
    results: list[dict],
    spec_text: str,
    sections: dict | None = None,
    bode_done: bool = False,
) -> None:
    """metrics.csv, side_by_side.csv (beside the published table, for a campaign that flies
    its plan), the spec as flown (campaign.yaml) and report.md."""

    write_atomic(out / "metrics.csv", metrics_csv(results))
    side = side_by_side_rows(spec, results)
    if side:
        write_atomic(out / "side_by_side.csv", rows_csv(side, SIDE_BY_SIDE_FIELDS))
    write_atomic(out / "campaign.yaml", spec_text)
    campaign_report(spec, out, results, sections, bode_done)
