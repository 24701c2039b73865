"""What each maneuver of a recorded flight did, measured from the log's columns."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

ONSET_WINDOW_S = 0.1  # g-onset is the slope of nz after a 0.1 s moving average


def segment_runs(segment: np.ndarray) -> list[tuple[str, int, int]]:
    """Contiguous runs of one segment name: (name, first row, last row + 1)."""
    runs, start = [], 0
    for i in range(1, len(segment) + 1):
        if i == len(segment) or segment[i] != segment[start]:
            runs.append((str(segment[start]), start, i))
            start = i
    return runs


def g_onset_gps(t: np.ndarray, nz: np.ndarray) -> np.ndarray:
    """Rate of change of load factor, g/s, smoothed over ONSET_WINDOW_S."""
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 1.0
    n = max(1, int(round(ONSET_WINDOW_S / dt)))
    if len(nz) < 2:  # a record cut after its first frame (a session quit at once): no rate
        return np.zeros(len(nz))
    padded = np.pad(np.asarray(nz, float), (n // 2, n - 1 - n // 2), mode="edge")
    smooth = np.convolve(padded, np.ones(n) / n, mode="valid")
    return np.gradient(smooth, dt)


def segment_stats(c: Mapping[str, np.ndarray]) -> list[dict]:
    """Per run of a segment: duration, heading change (unwrapped), altitude change, pitch angle
    swept (integrated q), peak and least load factor, peak g-onset, peak alpha, exit roll."""
    t = np.asarray(c["t"], float)
    hdg = np.unwrap(np.radians(np.asarray(c["heading_deg"], float)))
    onset = g_onset_gps(t, np.asarray(c["nz_g"], float))
    dt = np.diff(t, prepend=t[0] - (t[1] - t[0] if len(t) > 1 else 0.0))
    out = []
    for name, a, b in segment_runs(np.asarray(c["segment"])):
        sl = slice(a, b)
        out.append(
            {
                "segment": name,
                "t_start_s": float(t[a]),
                "duration_s": float(t[b - 1] - t[a] + dt[a]),
                "heading_change_deg": float(np.degrees(hdg[b - 1] - hdg[a])),
                "entry_heading_deg": float(c["heading_deg"][a]),
                "exit_heading_deg": float(c["heading_deg"][b - 1]),
                "altitude_change_m": float(c["alt_m"][b - 1] - c["alt_m"][a]),
                "pitch_swept_deg": float(np.degrees(np.sum(np.asarray(c["ac_q"][sl]) * dt[sl]))),
                "nz_max_g": float(np.max(c["nz_g"][sl])),
                "nz_min_g": float(np.min(c["nz_g"][sl])),
                "g_onset_max_gps": float(np.max(onset[sl])),
                "alpha_max_deg": float(np.max(c["alpha_deg"][sl])),
                "exit_roll_deg": float(c["roll_deg"][b - 1]),
            }
        )
    return out
