"""One run of a campaign, as a worker flies it: the chain, its folder (log.csv, summary.json,
figures, result.json with the config hash, status, error and metrics), a partial log that
survives a killed worker, and the memory handed back afterwards. Never raises: a failure is a
result with its error."""

from __future__ import annotations

import json
import time
import traceback
from collections.abc import Callable
from pathlib import Path

from cosim import config
from cosim.campaign.spec import RunJob
from cosim.ideal import ideal_platform
from cosim.metrics import flight_metrics
from cosim.outputs import write_outputs
from cosim.perception import onset_delays
from cosim.published import motionless_platform, signal_study
from cosim.recorder import csv_chunks, write_atomic, write_atomic_chunks
from cosim.report import SECTION_COLUMNS, plot_workspace
from cosim.run import COMPLETED, Run, RunSpec
from cosim.scheduler import replay, signals_held


def execute_job(
    job: RunJob, progress: Callable[[str, float], None] | None = None, onsets: bool = False
) -> dict:
    """Fly one run and write its folder; never raises: a failure is a result with an error.
    A run that did not fail hands over its log's `SECTION_COLUMNS` under "columns" (not in its
    result.json), so its flight's report section need not read them back from log.csv."""
    result = _fly(job, progress, onsets)
    release_memory()  # the run's objects are gone now: the next run starts from a trimmed heap
    return result


def _fly(job: RunJob, progress, onsets: bool) -> dict:

    t0 = time.perf_counter()
    out = Path(job.out_dir)
    result = {"run": job.name, "flight": job.flight, "mca": job.mca, "hash": job.hash}
    result["figures"] = job.figures  # a resume that asks for figures flies a run without them
    partial = run = columns = None
    try:
        spec = config.build(RunSpec, job.run_spec, job.name)
        run = Run(spec)
        partial = PartialLog(out, run.recorder)

        def on_progress(t: float) -> None:
            partial.flush()  # a killed worker still leaves the frames flown so far
            if progress:
                progress(job.name, t)

        res = run.execute(progress=on_progress)
        write_outputs(res, out, run, figures=job.figures)
        partial.remove()
        cols = res.log  # what log.csv holds (numbers round-trip exactly), not parsed back
        result["log_rows"] = len(cols["t"])  # a resume checks log.csv is whole
        result["metrics"] = flight_metrics(cols) if len(cols["t"]) > 2 else []
        columns = {k: cols[k] for k in SECTION_COLUMNS if k in cols}
        if job.figures and run.mca_params is not None and len(cols["t"]) > 2:
            # the same MCA on an ideal platform: what this platform cost (the report's table)
            result["ideal_metrics"] = flight_metrics(ideal_platform(cols, run.mca_params)[0])
            # and a motionless cockpit: the error no platform avoids without moving
            result["floor_metrics"] = flight_metrics(motionless_platform(cols))
            result["signal_study"] = signal_study(cols)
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
            axes = run.platform.joint_axes
            plot_workspace(cols, axes, out / "workspace.png", job.name)
        if onsets:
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
    finally:  # a run that failed before its outputs were written still lets PyBullet go
        if run is not None and run.platform is not None:
            run.platform.close()
    result["wall_s"] = round(time.perf_counter() - t0, 3)
    out.mkdir(parents=True, exist_ok=True)
    write_atomic(out / "result.json", json.dumps(result, indent=1) + "\n")
    if columns is not None and result["status"] != "failed":
        result["columns"] = columns
    return result


def release_memory() -> None:
    """Give the memory a finished run (or report section) freed back to the system: without it
    a process that flies runs one after the other peaks higher at each (glibc keeps freed heap
    pages; a 1-worker campaign peaked at 320-330 MB, with it at 290).

    A Ctrl-C (or SIGTERM) during the collection would be raised inside some object's
    finalizer, where Python prints and drops it: it is held until the collection is over, then
    handled as it would have been."""
    import ctypes
    import gc

    with signals_held() as held:
        gc.collect()
        # once per process, after its first run (a pool worker froze at its start): what
        # outlived it is then the imported libraries, 150 000 objects that every full collection
        # walked again (0.1 s, a tenth of a short run). Only once: an object frozen while still
        # in use would never be collected if it later became cyclic garbage
        if gc.get_freeze_count() == 0:
            gc.freeze()
        try:
            ctypes.CDLL("libc.so.6").malloc_trim(0)
        except (OSError, AttributeError):  # not glibc: nothing to trim
            pass
    replay(held)


class PartialLog:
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


def cached_result(job: RunJob) -> dict | None:
    """The finished result of this job in its folder, if it has one for the same hash, with the
    figures and comparisons the job asks for (`figures`), and its log.csv is whole (a header and
    one row per frame): what a resume may skip."""
    folder = Path(job.out_dir)
    try:
        r = json.loads((folder / "result.json").read_text())
    except (OSError, ValueError):
        return None
    if r.get("hash") != job.hash or r.get("status") not in COMPLETED:
        return None
    if job.figures and not r.get("figures", "ideal_metrics" in r):  # flown with figures: false
        return None
    frames = r.get("log_rows")
    try:
        with open(folder / "log.csv", "rb") as f:
            rows = sum(chunk.count(b"\n") for chunk in iter(lambda: f.read(1 << 20), b""))
    except OSError:
        return None
    return r if frames is not None and rows == frames + 1 else None


def failed_result(j: RunJob, error: str) -> dict:
    """A run that never returned (its worker died): recorded in its folder like any failure."""
    r = {"run": j.name, "flight": j.flight, "mca": j.mca, "hash": j.hash, "status": "failed"}
    r["error"] = error
    d = Path(j.out_dir)
    d.mkdir(parents=True, exist_ok=True)
    PartialLog(d).to_csv()  # the frames it flew, as its worker last flushed them
    write_atomic(d / "result.json", json.dumps(r, indent=1) + "\n")
    return r
