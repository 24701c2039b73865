"""`cosim bode`: frequency responses of each MCA channel (the SIVOR study, Figure 9), from the very
filter objects the MCA runs."""

from __future__ import annotations

from pathlib import Path

from cosim.report import write_bode


def bode(platform: str, mcas: list[str], out_dir: str | Path, dt_s: float | None = None) -> Path:
    """bode.csv and bode.png of the presets' filters in OUT (report.write_bode)."""
    return write_bode(platform, mcas, out_dir, dt_s)
