"""Human motion perception: the vestibular model of the SIVOR study and the Young/Meiry models of
Kabanyachyi & Hrytsan.

The SIVOR study, eq. (1) and (2), per axis (Telban & Cardullo's form, as the paper prints it):
  otolith            f̂/f = (4s + 0.4) / (0.08s² + 5.016s + 1)      on specific force, m/s²
  semicircular canal ω̂/ω = 458.4s² / (458.4s² + 85.73s + 1)        on angular rate
Perception thresholds (the SIVOR study, section 2.5): 0.08 m/s² and 3 °/s.

Kabanyachyi & Hrytsan, eq. (1)–(4): Ω̈ = a0·u − a1·Ω̇ − a2·Ω, i.e. Ω/u = a0 / (s² + a1·s + a2),
with u the linear acceleration's derivative (jerk, m/s³) for the linear degrees of freedom (Meiry)
and the angular acceleration (°/s²) for roll and yaw (Young). Ω carries the input's units, so its
rate compares with Table 2's differential thresholds in m/s⁴ and °/s³, as the paper prints them.
Kabanyachyi & Hrytsan number their axes x longitudinal, y vertical, z lateral; here the degrees of
freedom are named, and mapped to cosim's body axes (x forward, y right, z down) by `DOF_AXES`.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from cosim.lti import AxisFilters, DiscreteSS, s_tf, tf

if TYPE_CHECKING:
    import control as ct

OTOLITH_THRESHOLD_MPS2 = 0.08
SCC_THRESHOLD_DPS = 3.0


def otolith_tf() -> ct.TransferFunction:
    return tf([4.0, 0.4], [0.08, 5.016, 1.0])


def scc_tf() -> ct.TransferFunction:
    return tf([458.4, 0.0, 0.0], [458.4, 85.73, 1.0])


class Vestibular:
    """Otoliths on specific force and canals on angular rate, three axes each.

    Frame by frame (`step`) inside an MCA, or on whole recorded signals (`otolith`, `scc`),
    both with the same discrete matrices. Rates in and out are rad/s.
    """

    def __init__(self, dt_s: float) -> None:
        self.dt_s = dt_s
        self.oto = AxisFilters([otolith_tf()] * 3, dt_s)
        self.can = AxisFilters([scc_tf()] * 3, dt_s)

    def reset(self, f0: np.ndarray, w0: np.ndarray | None = None) -> None:
        self.oto.reset(f0)
        self.can.reset(w0 if w0 is not None else (0.0, 0.0, 0.0))

    def step(self, f_mps2: np.ndarray, omega_rps: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return self.oto.step(f_mps2), self.can.step(omega_rps)

    def otolith(self, f_mps2: np.ndarray) -> np.ndarray:
        """Perceived specific force of a whole (N, 3) signal, starting in steady state."""
        f = np.asarray(f_mps2, float)
        return self.oto.run(f, u0=f[0])

    def scc(self, omega_rps: np.ndarray) -> np.ndarray:
        """Perceived angular rate of a whole (N, 3) signal, starting in steady state."""
        w = np.asarray(omega_rps, float)
        return self.can.run(w, u0=w[0])


@dataclass(frozen=True)
class DofModel:
    """One degree of freedom of Kabanyachyi & Hrytsan's model: Ω/u = a0 / (s² + a1 s + a2), its
    thresholds and forecast."""

    name: str
    a0: float
    a1: float
    a2: float
    threshold: float  # physical threshold Ω_t, in Ω's units
    diff_threshold: float  # differential threshold on dΩ/dt (Table 2)
    forecast_s: float  # Table 1
    unit: str

    def tf(self) -> ct.TransferFunction:
        return tf([self.a0], [1.0, self.a1, self.a2])


# Kabanyachyi & Hrytsan, eq. (3), (4), Table 1 and Table 2
YOUNG_MEIRY_DOFS: dict[str, DofModel] = {
    "longitudinal": DofModel("longitudinal", 1.0, 1.64, 0.21, 0.23, 0.15, 0.10, "m/s^3"),
    "vertical": DofModel("vertical", 1.0, 1.64, 0.25, 0.626, 2.5, 0.15, "m/s^3"),
    "lateral": DofModel("lateral", 1.0, 1.64, 0.20, 0.16, 1.5, 0.20, "m/s^3"),
    "roll": DofModel("roll", 9.8, 10.06, 0.55, 2.65, 2.5, 0.30, "deg/s^2"),
    "yaw": DofModel("yaw", 9.8, 10.11, 1.10, 1.70, 0.5, 0.30, "deg/s^2"),
}

# (signal, body axis index, sign): longitudinal = +x, vertical = up = −z, lateral = +y
DOF_AXES = {
    "longitudinal": ("f", 0, 1.0),
    "vertical": ("f", 2, -1.0),
    "lateral": ("f", 1, 1.0),
    "roll": ("omega", 0, 1.0),
    "yaw": ("omega", 2, 1.0),
}


class YoungMeiry:
    """Kabanyachyi & Hrytsan's perception function of one degree of freedom, stepped frame by frame.

    State space of Ω̈ = a0·u − a1·Ω̇ − a2·Ω; `step(u)` returns (Ω, Ω̇, Ω̈) at this frame.
    """

    def __init__(self, dof: DofModel, dt_s: float) -> None:
        self.dof = dof
        self.dt_s = dt_s
        self.pos = DiscreteSS(dof.tf(), dt_s)
        self.rate = DiscreteSS(dof.tf() * s_tf(), dt_s)

    def reset(self, u0: float = 0.0) -> None:
        self.pos.reset(u0)
        self.rate.reset(u0)

    def step(self, u: float) -> tuple[float, float, float]:
        d = self.dof
        om, om_dot = self.pos.step(u), self.rate.step(u)
        om_ddot = d.a0 * u - d.a1 * om_dot - d.a2 * om
        return om, om_dot, om_ddot


def dof_input(dof: str, f_mps2: np.ndarray, omega_rps: np.ndarray, dt_s: float) -> np.ndarray:
    """The Kabanyachyi & Hrytsan input of a degree of freedom from whole signals: jerk (m/s³) for
    linear, angular acceleration (°/s²) for angular, by differences (first sample: zero)."""
    kind, axis, sign = DOF_AXES[dof]
    x = np.asarray(f_mps2)[:, axis] if kind == "f" else np.degrees(np.asarray(omega_rps)[:, axis])
    d = np.diff(sign * x, prepend=sign * x[0]) / dt_s
    return d


def perception_function(dof: str, u: np.ndarray, dt_s: float) -> np.ndarray:
    """Ω of one degree of freedom over a whole input signal (starting at rest)."""
    return DiscreteSS(YOUNG_MEIRY_DOFS[dof].tf(), dt_s).run(np.asarray(u, float))


def onset_times(omega: np.ndarray, t: np.ndarray, threshold: float) -> list[tuple[float, int]]:
    """Times where |Ω| rises through the physical threshold, with the sign of Ω there."""
    above = np.abs(omega) >= threshold
    idx = np.flatnonzero(above[1:] & ~above[:-1]) + 1
    if above[0]:
        idx = np.r_[0, idx]
    return [(float(t[i]), int(np.sign(omega[i]))) for i in idx]


def vestibular_columns(cols: dict, dt_s: float) -> dict[str, np.ndarray]:
    """The log's vest_* columns from its ac_* and sim_* columns (whole signals, steady start)."""
    v = Vestibular(dt_s)
    out: dict[str, np.ndarray] = {}
    for side in ("ac", "sim"):
        if f"{side}_fx" not in cols:
            continue
        f = np.stack([cols[f"{side}_f{a}"] for a in "xyz"], axis=1).astype(float)
        w = np.stack([cols[f"{side}_{a}"] for a in "pqr"], axis=1).astype(float)
        fo, wo = v.otolith(f), v.scc(w)
        for i, a in enumerate("xyz"):
            out[f"vest_{side}_f{a}"] = fo[:, i]
        for i, a in enumerate("pqr"):
            out[f"vest_{side}_{a}"] = wo[:, i]
    return out


# Kabanyachyi & Hrytsan: a full flight simulator's transport delay should not exceed 150 ms
# (the FFS requirements they cite); a perception onset later than this on the simulator than
# in the aircraft is a delay the pilot can notice
ONSET_CRITERION_S = 0.150


def onset_delays(cols: dict, dt_s: float, window_s: float = 2.0) -> dict[str, dict]:
    """Per degree of freedom of Kabanyachyi & Hrytsan's model: when the pilot would perceive each
    motion cue in the aircraft (|Ω| rising through Ω_t on the ac_* signals) and in the simulator
    (the same on sim_*), matched in order by sign within `window_s`; the delay is simulator −
    aircraft; `within_criterion` counts the aircraft's onsets the simulator matched within
    ONSET_CRITERION_S."""
    t = np.asarray(cols["t"], float)
    out: dict[str, dict] = {}
    for name, dof in YOUNG_MEIRY_DOFS.items():
        sides = {}
        for side in ("ac", "sim"):
            f = np.stack([cols[f"{side}_f{a}"] for a in "xyz"], axis=1)
            w = np.stack([cols[f"{side}_{a}"] for a in "pqr"], axis=1)
            om = perception_function(name, dof_input(name, f, w, dt_s), dt_s)
            sides[side] = onset_times(om, t, dof.threshold)
        delays, missed, j = [], 0, 0
        sim = sides["sim"]
        for t_ac, sign in sides["ac"]:
            while j < len(sim) and sim[j][0] < t_ac - window_s:
                j += 1
            k = j
            while k < len(sim) and sim[k][0] <= t_ac + window_s and sim[k][1] != sign:
                k += 1
            if k < len(sim) and sim[k][0] <= t_ac + window_s:
                delays.append(sim[k][0] - t_ac)
                j = k + 1
            else:
                missed += 1
        d = np.array(delays)
        out[name] = {
            "aircraft_onsets": len(sides["ac"]),
            "simulator_onsets": len(sim),
            "matched": len(delays),
            "missed": missed,
            "aircraft_onset_s": [round(x[0], 4) for x in sides["ac"]],
            "delay_ms_median": float(np.median(d) * 1e3) if len(d) else None,
            "delay_ms_max": float(np.max(d) * 1e3) if len(d) else None,
            "within_criterion": int(np.sum(d <= ONSET_CRITERION_S + 1e-9)),
        }
    return out
