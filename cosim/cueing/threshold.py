"""Cueing along separate degrees of freedom with physical and differential thresholds, after
Kabanyachyi & Hrytsan.

Per degree of freedom (longitudinal, vertical, lateral, roll, yaw) the aircraft's perception
function Ω (Young/Meiry, `cosim.perception`) is forecast Δτ ahead (Table 1):
    Ω̄ = Ω + Δτ·Ω̇ + ½Δτ²·Ω̈,   dΩ̄/dt = Ω̇ + Δτ·Ω̈.
A cue starts (`CueLogic`), following Kabanyachyi & Hrytsan's rules and their Fig. 4 cases:
  * physical threshold: |Ω̄| rises through Ω_t. Simulated when no cue is being simulated, or when
    the cue being simulated has the opposite sign (t2, t4 of curves 4, 5); not simulated when it
    has the same sign (t3 of curve 1, t9 of curve 7: no resource for two same-sign cues in a row);
    simulated whatever its sign once the previous cue is complete (t5, t6 of curves 2, 3).
  * differential threshold: while |Ω̄| > Ω_t, |dΩ̄/dt| rises through Table 2's Ω̇_t (the previous
    frame below it, this one at or above): perceived as another cue, whatever its sign (t3, t5).
    Below the physical threshold a differential crossing is not perceived (t4 of curve 1); above
    it with a derivative that never reaches Ω̇_t there is no new cue (curve 2).
A cue's direction is the sign of Ω̄. It is simulated while the aircraft's |Ω̄| stays above the
threshold (intensity and duration follow the aircraft's: the degree of freedom's signal passes to
the washout, times `intensity_gain`), then `return_s` more while the platform washes back; the
cue is complete after both.

`ThresholdGate` applies this to a cue stream: each degree of freedom's input to the washout
follows the aircraft while its cue is simulated and holds still otherwise, relaxing to the
aircraft's value with `realign_s` so the levels do not drift apart. `ThresholdCueing` is the gate
in front of a classical washout: an MCA of its own.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from cosim.config import num
from cosim.cueing.washout import ClassicalWashout, WashoutParams
from cosim.perception import DOF_AXES, YOUNG_MEIRY_DOFS, DofModel, YoungMeiry
from cosim.signals import Cue, MotionCommand


@dataclass(frozen=True)
class CueEvent:
    t_s: float
    dof: str
    kind: str  # "physical" or "differential"
    sign: int
    simulated: bool
    reason: str


class CueLogic:
    """The start/complete rules of one degree of freedom on its forecast perception function."""

    def __init__(self, dof: DofModel, return_s: float) -> None:
        self.dof = dof
        self.return_s = return_s
        self.phase = "idle"  # idle | active (follows the aircraft) | returning (washing back)
        self.sign = 0
        self.t_return_end = 0.0
        self.prev_above = False
        self.prev_rate_above = False

    @property
    def simulating(self) -> bool:
        return self.phase != "idle"

    def update(self, t_s: float, om_bar: float, om_bar_dot: float) -> CueEvent | None:
        d = self.dof
        above = abs(om_bar) >= d.threshold
        rate_above = abs(om_bar_dot) >= d.diff_threshold
        sign = 1 if om_bar >= 0 else -1
        event = None
        if self.phase == "returning" and t_s >= self.t_return_end:
            self.phase = "idle"
        if above and not self.prev_above:
            if not self.simulating:
                event = self._start(t_s, "physical", sign, "no cue being simulated")
            elif sign != self.sign:
                event = self._start(t_s, "physical", sign, "opposite sign to the cue in progress")
            else:
                event = CueEvent(
                    t_s, d.name, "physical", sign, False, "same sign as the cue in progress"
                )
        elif above and self.prev_above and rate_above and not self.prev_rate_above:
            event = self._start(t_s, "differential", sign, "differential threshold")
        if self.phase == "active" and not above:
            self.phase = "returning"
            self.t_return_end = t_s + self.return_s
        self.prev_above, self.prev_rate_above = above, rate_above
        return event

    def _start(self, t_s: float, kind: str, sign: int, reason: str) -> CueEvent:
        self.phase, self.sign = "active", sign
        return CueEvent(t_s, self.dof.name, kind, sign, True, reason)


@dataclass(frozen=True)
class GateParams:
    intensity_gain: float = num(1.0, 0.0, 5.0)
    return_s: float = num(2.0, 0.0, 60.0)  # platform resource: washing back after a cue
    realign_s: float = num(5.0, 0.1, 600.0)
    forecast: bool = True  # False: Ω itself, not Ω̄ (to show what the forecast buys)


@dataclass(frozen=True)
class ThresholdParams:
    """Preset of the threshold cueing MCA: the gate, then the washout it feeds."""

    name: str
    kind: str = "threshold"
    description: str = ""
    gate: GateParams = field(default_factory=GateParams)
    washout: WashoutParams = field(default_factory=lambda: WashoutParams(name="washout"))

    def capabilities(self) -> frozenset[str]:
        return frozenset({"channel_tfs"})

    def channel_tfs(self) -> dict:
        """The filters it runs behind its gates: its washout's."""
        return self.washout.channel_tfs()


class ThresholdGate:
    """Kabanyachyi & Hrytsan's cue detection on a cue stream; holds the degrees of freedom not
    being cued."""

    def __init__(self, p: GateParams, dt_s: float) -> None:
        self.p = p
        self.dt_s = dt_s
        self.models = {n: YoungMeiry(m, dt_s) for n, m in YOUNG_MEIRY_DOFS.items()}
        self.logic = {n: CueLogic(m, p.return_s) for n, m in YOUNG_MEIRY_DOFS.items()}
        self.events: list[CueEvent] = []
        self.t_s = 0.0
        self.prev: dict[str, float] = {}
        self.held: dict[str, float] = {}

    @staticmethod
    def _value(cue: Cue, dof: str) -> float:
        kind, axis, sign = DOF_AXES[dof]
        v = cue.f_P_B_mps2[axis] if kind == "f" else math.degrees(cue.omega_B_rps[axis])
        return sign * float(v)

    def reset(self, cue: Cue) -> None:
        self.t_s = 0.0
        self.events = []
        for n in self.models:
            v = self._value(cue, n)
            self.prev[n] = self.held[n] = v
            self.models[n].reset(0.0)

    def step(self, cue: Cue) -> Cue:
        f = cue.f_P_B_mps2.copy()
        w = cue.omega_B_rps.copy()
        k_realign = self.dt_s / self.p.realign_s
        for n, model in self.models.items():
            v = self._value(cue, n)
            dv = v - self.prev[n]
            self.prev[n] = v
            om, om_d, om_dd = model.step(dv / self.dt_s)  # jerk, or angular acceleration
            tau = model.dof.forecast_s if self.p.forecast else 0.0
            om_bar = om + tau * om_d + 0.5 * tau * tau * om_dd
            om_bar_dot = om_d + tau * om_dd
            logic = self.logic[n]
            ev = logic.update(self.t_s, om_bar, om_bar_dot)
            if ev is not None:
                self.events.append(ev)
            if logic.phase == "active":  # follow the aircraft's changes
                out = self.held[n] + self.p.intensity_gain * dv
            else:  # hold, drifting back to the aircraft's level below perception
                out = self.held[n] + k_realign * (v - self.held[n])
            self.held[n] = out
            kind, axis, sign = DOF_AXES[n]
            if kind == "f":
                f[axis] = sign * out
            else:
                w[axis] = math.radians(sign * out)
        self.t_s += self.dt_s
        return replace(cue, f_P_B_mps2=f, omega_B_rps=w)


class ThresholdCueing:
    """MCA: Kabanyachyi & Hrytsan's gate in front of a classical washout."""

    def __init__(self, p: ThresholdParams, dt_s: float) -> None:
        self.p = p
        self.gate = ThresholdGate(p.gate, dt_s)
        self.washout = ClassicalWashout(p.washout, dt_s)

    @property
    def events(self) -> list[CueEvent]:
        return self.gate.events

    @property
    def saturated(self) -> int:
        return self.washout.saturated

    def reset(self, cue: Cue) -> MotionCommand:
        self.gate.reset(cue)
        return self.washout.reset(cue)

    def step(self, cue: Cue) -> MotionCommand:
        return self.washout.step(self.gate.step(cue))


def onset_report(events: list[CueEvent]) -> dict[str, np.ndarray]:
    """Simulated cue start times per degree of freedom."""
    out: dict[str, list[float]] = {n: [] for n in YOUNG_MEIRY_DOFS}
    for e in events:
        if e.simulated:
            out[e.dof].append(e.t_s)
    return {k: np.array(v) for k, v in out.items()}


PARAMS, MCA = ThresholdParams, ThresholdCueing  # this MCA kind (cosim.cueing.KINDS)
