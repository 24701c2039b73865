"""`cosim bode`: frequency responses of each MCA channel (seed 2, Figure 9), from the very filter
objects the MCA runs."""

from __future__ import annotations

import csv
import io
from pathlib import Path

import numpy as np

from cosim.config import ConfigError
from cosim.cueing import load_preset
from cosim.cueing.filters import DiscreteSS, continuous_response
from cosim.cueing.mpc import MPCParams
from cosim.cueing.threshold import ThresholdParams
from cosim.recorder import write_atomic

AXES = {"translational": "xyz", "rotational": ("roll", "pitch", "yaw"), "tilt": "xy", "rail": "x"}


def bode_rows(platform: str, mcas: list[str], omega_rps: np.ndarray, dt_s: float | None = None):
    rows = []
    for name in mcas:
        p = load_preset(platform, name)
        if isinstance(p, MPCParams):
            continue  # a QP, no transfer function: its frequency response is `cosim omct`'s
        if isinstance(p, ThresholdParams):
            p = p.washout  # the filters it runs behind its gates
        for channel, tfs in p.channel_tfs().items():
            for axis, tf in zip(AXES[channel], tfs):
                h = (
                    DiscreteSS(tf, dt_s).freqresp(omega_rps)
                    if dt_s
                    else continuous_response(tf, omega_rps)
                )
                for w, v in zip(omega_rps, h):
                    mag_db = float(20 * np.log10(abs(v)))
                    rows.append(
                        (name, channel, axis, float(w), mag_db, float(np.degrees(np.angle(v))))
                    )
    return rows


def bode(platform: str, mcas: list[str], out_dir: str | Path, dt_s: float | None = None) -> Path:
    omega = np.logspace(-2, 2, 161)
    rows = bode_rows(platform, mcas, omega, dt_s)
    if not rows:
        raise ConfigError(
            f"--mca {','.join(mcas)}: no transfer functions to plot (an MPC is a QP: "
            "measure its frequency response with cosim omct)"
        )
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["mca", "channel", "axis", "omega_rps", "mag_db", "phase_deg"])
    w.writerows([(r[0], r[1], r[2], repr(r[3]), repr(r[4]), repr(r[5])) for r in rows])
    write_atomic(out / "bode.csv", buf.getvalue())
    from cosim.report import plot_bode

    shown = list(dict.fromkeys(r[0] for r in rows))
    skipped = [m for m in mcas if m not in shown]
    title = f"{platform}: {', '.join(shown)}"
    if skipped:  # say so: the figure's legend would otherwise just lack them
        title += f" ({', '.join(skipped)}: an MPC, no transfer function; see cosim omct)"
    plot_bode(rows, out / "bode.png", title=title)
    return out
