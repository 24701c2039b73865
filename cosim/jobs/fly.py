"""`cosim fly`: one run, written to a folder."""

from __future__ import annotations

from pathlib import Path

from cosim.outputs import write_outputs
from cosim.run import Run, RunSpec


def fly(spec: RunSpec, out_dir: str | Path) -> Path:
    """Fly `spec` as fast as possible and write log.csv, summary.json and figures to `out_dir`."""
    run = Run(spec)
    result = run.execute()
    return write_outputs(result, out_dir, run)
