"""The SIVOR study's metrics (section 2.5) over the vestibular outputs of a run, and the spectral
check.

The error e = vest_ac − vest_sim is zero where |e| is at most the perception threshold
(0.08 m/s² for the otoliths, 3 °/s for the canals) and e elsewhere;
RMSE = sqrt(mean(e²)); Rxy = Σ a·f / sqrt(Σa² · Σf²), MATLAB's xcorr(a, f, 'coeff') at lag 0.
Canal channels are reported in °/s. Per flight: the whole flight and each maneuver (every row
whose `segment` has that name; level flight is part of `whole` only).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from cosim.perception import OTOLITH_THRESHOLD_MPS2, SCC_THRESHOLD_DPS

# channel → (ac column, sim column, unit, threshold, scale to the unit)
CHANNELS = {
    "otolith_x": ("vest_ac_fx", "vest_sim_fx", "m/s^2", OTOLITH_THRESHOLD_MPS2, 1.0),
    "otolith_y": ("vest_ac_fy", "vest_sim_fy", "m/s^2", OTOLITH_THRESHOLD_MPS2, 1.0),
    "otolith_z": ("vest_ac_fz", "vest_sim_fz", "m/s^2", OTOLITH_THRESHOLD_MPS2, 1.0),
    "scc_x": ("vest_ac_p", "vest_sim_p", "deg/s", SCC_THRESHOLD_DPS, 180.0 / np.pi),
    "scc_y": ("vest_ac_q", "vest_sim_q", "deg/s", SCC_THRESHOLD_DPS, 180.0 / np.pi),
    "scc_z": ("vest_ac_r", "vest_sim_r", "deg/s", SCC_THRESHOLD_DPS, 180.0 / np.pi),
}


def masked_error(a: np.ndarray, f: np.ndarray, threshold: float) -> np.ndarray:
    e = np.asarray(a, float) - np.asarray(f, float)
    return np.where(np.abs(e) <= threshold, 0.0, e)


def rmse(e: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.square(e)))) if len(e) else float("nan")


def rxy(a: np.ndarray, f: np.ndarray) -> float:
    den = np.sqrt(np.sum(np.square(a)) * np.sum(np.square(f)))
    return float(np.sum(a * f) / den) if den > 0 else float("nan")


def channel_metrics(
    cols: Mapping[str, np.ndarray], sel: np.ndarray | slice = slice(None)
) -> list[dict]:
    out = []
    for ch, (ac, sim, unit, thr, k) in CHANNELS.items():
        a = np.asarray(cols[ac], float)[sel] * k
        f = np.asarray(cols[sim], float)[sel] * k
        out.append(
            {"channel": ch, "unit": unit, "rmse": rmse(masked_error(a, f, thr)), "rxy": rxy(a, f)}
        )
    return out


def flight_metrics(cols: Mapping[str, np.ndarray]) -> list[dict]:
    """Rows `segment, channel, unit, rmse, rxy`: `whole`, then each maneuver in flight order."""
    rows = [{"segment": "whole", **m} for m in channel_metrics(cols)]
    seg = np.asarray(cols["segment"])
    for name in dict.fromkeys(seg.tolist()):
        if name == "level":
            continue
        rows += [{"segment": name, **m} for m in channel_metrics(cols, seg == name)]
    return rows


def high_frequency_share(x: np.ndarray, dt_s: float, f_hz: float) -> float:
    """Share of a signal's power (mean removed) above f_hz: the SIVOR study's check that the
    maneuvers stay inside the arm's bandwidth (6 Hz)."""
    x = np.asarray(x, float) - np.mean(x)
    p = np.abs(np.fft.rfft(x)) ** 2
    freq = np.fft.rfftfreq(len(x), dt_s)
    total = p.sum()
    return float(p[freq > f_hz].sum() / total) if total > 0 else 0.0
