"""Tables and figures. Figures are PNG files written with matplotlib's Agg backend."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from cosim.pilots.stats import segment_runs  # noqa: E402
from cosim.recorder import Recorder  # noqa: E402

# seed 2's Figure 3 colours: 180° turn pink, 360° turn blue, loop green, Immelmann orange
SEGMENT_COLOURS = {
    "level": "0.6",
    "turn180": "#e377c2",
    "turn360": "#1f77b4",
    "loop": "#2ca02c",
    "immelmann": "#ff7f0e",
}
_OTHER = ["#9467bd", "#8c564b", "#17becf", "#bcbd22", "#d62728", "#7f7f7f"]


def _cols(log: Recorder | Mapping[str, np.ndarray]) -> Mapping[str, np.ndarray]:
    return log.columns() if isinstance(log, Recorder) else log


def colour_of(name: str, seen: dict[str, str]) -> str:
    if name in SEGMENT_COLOURS:
        return SEGMENT_COLOURS[name]
    if name not in seen:
        seen[name] = _OTHER[len(seen) % len(_OTHER)]
    return seen[name]


def plot_flight_path(
    log: Recorder | Mapping[str, np.ndarray], path: str | Path, title: str = ""
) -> Path:
    """3-D track (east, north, altitude) coloured by maneuver, like seed 2's Figure 3."""
    c = _cols(log)
    e, n, h = (np.asarray(c[k], float) / 1000.0 for k in ("east_m", "north_m", "alt_m"))
    fig = plt.figure(figsize=(8, 6.5))
    ax = fig.add_subplot(projection="3d")
    seen: dict[str, str] = {}
    labelled = set()
    for name, a, b in segment_runs(np.asarray(c["segment"])):
        b = min(b + 1, len(e))  # join each run to the next
        label = None if name in labelled else name
        labelled.add(name)
        ax.plot(
            e[a:b],
            n[a:b],
            h[a:b],
            color=colour_of(name, seen),
            lw=2 if name != "level" else 1.2,
            label=label,
        )
    ax.scatter([e[0]], [n[0]], [h[0]], color="k", s=20, label="start")
    ax.set_xlabel("east [km]")
    ax.set_ylabel("north [km]")
    ax.set_zlabel("altitude [km]")
    # equal horizontal scale, so turns look round
    span = max(np.ptp(e), np.ptp(n), 1e-3) / 2
    ax.set_xlim(e.mean() - span, e.mean() + span)
    ax.set_ylim(n.mean() - span, n.mean() + span)
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title(title or "flight path")
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_bode(rows: list[tuple], path: str | Path, title: str = "") -> Path:
    """Magnitude and phase of each channel and axis, one column per channel (seed 2, Fig. 9)."""
    channels = ["translational", "rotational", "tilt", "rail"]
    short = {"translational": "T", "rotational": "R", "tilt": "Tilt", "rail": "Rail"}
    mcas = list(dict.fromkeys(r[0] for r in rows))
    styles = ["-", "--", ":", "-."]
    fig, axes = plt.subplots(2, 4, figsize=(15, 6.5), sharex=True)
    for j, ch in enumerate(channels):
        for k, mca in enumerate(mcas):
            sel = [r for r in rows if r[0] == mca and r[1] == ch]
            for i, axis in enumerate(dict.fromkeys(r[2] for r in sel)):
                pts = np.array([(r[3], r[4], r[5]) for r in sel if r[2] == axis])
                label = f"{mca} {short[ch]}{axis}"
                colour = f"C{i}"
                axes[0, j].semilogx(pts[:, 0], pts[:, 1], styles[k % 4], color=colour, label=label)
                axes[1, j].semilogx(pts[:, 0], pts[:, 2], styles[k % 4], color=colour, label=label)
        axes[0, j].set_title(ch)
        axes[0, j].grid(True, which="both", alpha=0.3)
        axes[1, j].grid(True, which="both", alpha=0.3)
        axes[1, j].set_xlabel("ω [rad/s]")
        axes[0, j].legend(fontsize=7)
        axes[0, j].set_ylim(-60, 10)
    axes[0, 0].set_ylabel("magnitude [dB]")
    axes[1, 0].set_ylabel("phase [deg]")
    fig.suptitle(title or "MCA channels")
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path
