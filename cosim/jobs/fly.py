"""`cosim fly`: one run, written to a folder."""

from __future__ import annotations

from pathlib import Path

from cosim.outputs import write_outputs
from cosim.run import Run, RunSpec


def fly(spec: RunSpec, out_dir: str | Path) -> Path:
    """Fly `spec` as fast as possible and write log.csv, summary.json and figures to `out_dir`."""
    run = Run(spec)
    try:
        return write_outputs(run.execute(), out_dir, run)
    finally:  # a run that failed before its outputs were written still lets PyBullet go
        if run.platform is not None:
            run.platform.close()
