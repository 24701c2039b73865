"""`cosim delay-test`: transport delay and latency per axis against a qualification standard.

With the simulation running normally through the whole chain (controls → input sampling →
aircraft → host frame → MCA → link → motion computer → joint limiter → servo → felt motion):

* transport delay: a step on the axis's control; the aircraft's own response is bypassed, as
  the standards allow (a handshake: the sampled control's deflection becomes a body-rate cue,
  `Run.replace_cue`); measured from the control's leading edge to the first motion of the
  gyro at the pilot's eye on the platform (`sim_q`, `sim_p`, `sim_r`).
* latency: the same step with the aircraft in the loop; from the aircraft's response onset at
  the pilot station (`ac_*`) to the simulator's motion onset (`sim_*`). A platform may first
  move against the aircraft (a tilt answering the eye's specific force): the latency to its
  motion in the aircraft's sense is reported beside it, with how far it went the other way
  first. Neither is judged; the standards' limits apply to the transport delay.

Onset: the first frame at which the signal's departure from its pre-step value reaches
ONSET_FRACTION of its largest departure in the next WINDOW_S, and at least ONSET_FLOOR_DPS.
The run is deterministic; what it cannot resolve is where in its frame the pilot moved the
control. The input sampling reads it once a frame, so a physical edge anywhere in the frame before
the tick that applies it gives the same run. The transport delay is therefore reported as the
bound [measured, measured + one frame] over that phase, and its upper end is what is judged
against the limit. Exit status: 0 when every axis passes the standard's limit, 1 when one fails.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from pathlib import Path

import numpy as np

from cosim.perception import onset_delays
from cosim.pilots.plan import Plan, build_plan
from cosim.recorder import write_atomic
from cosim.report import pyplot, save_figure
from cosim.run import Run, RunSpec
from cosim.signals import Cue

STANDARDS = {
    "faa-cd": (150.0, "FAA Part 60 airplane Level C/D (transport delay after controller movement)"),
    "faa-ab": (300.0, "FAA Part 60 airplane Level A/B"),
    "icao-motion": (100.0, "ICAO 9625 / EASA highest fidelity, motion"),
    "kabanyachyi-hrytsan": (150.0, "Kabanyachyi & Hrytsan: full flight simulator requirement"),
}
AXES = {  # control, step, log columns (aircraft, simulator)
    "pitch": ("elevator", -0.1, "ac_q", "sim_q"),
    "roll": ("aileron", 0.1, "ac_p", "sim_p"),
    "yaw": ("rudder", 0.1, "ac_r", "sim_r"),
}
ONSET_FRACTION = 0.05
ONSET_FLOOR_DPS = 0.05
WINDOW_S = 1.0
STEP_AT_S = 1.0
_VIOLATIONS: list[int] = []  # the platform's per-frame limit check, over every run of a test


def _plan(axis: str) -> Plan:
    """One control step on the axis after STEP_AT_S, no variability."""
    ctl, amp, _, _ = AXES[axis]
    step = {"type": "step", "name": f"step_{axis}", "axis": ctl, "amplitude": amp}
    data = {
        "name": "delay",
        "profiles": {"test": {"variability": {"gain_rel": 0.0, "timing_s": 0.0}}},
        "maneuvers": [{**step, "delay_s": STEP_AT_S, "hold_s": 3.0}],
    }
    return build_plan(data, f"the delay test's {axis} plan")


def onset(t: np.ndarray, x: np.ndarray, after_s: float, sense: float | None = None) -> float | None:
    """Time of the first frame after `after_s` whose departure from the pre-step value reaches
    the onset threshold (see the module doc); None if there is none. With `sense` (+1 or −1),
    only departures of that sign count, their peak included."""
    i0 = int(np.searchsorted(t, after_s))
    if i0 == 0 or i0 >= len(t):
        return None
    base = x[i0 - 1]
    win = (t >= after_s) & (t <= after_s + WINDOW_S)
    dev = np.abs(x - base) if sense is None else sense * (x - base)
    peak = max(dev[win].max(), 0.0) if win.any() else 0.0
    thr = max(ONSET_FRACTION * peak, math.radians(ONSET_FLOOR_DPS))
    idx = np.flatnonzero(win & (dev >= thr))
    return float(t[idx[0]]) if len(idx) else None


def _fly(aircraft, platform, mca, axis, plan, extra_ms, bypass, servo=True):

    spec = RunSpec(
        aircraft=aircraft,
        plan=plan.name,
        profile="test",
        mca=mca,
        platform=platform,
        extra_latency_ms=extra_ms,
        servo=servo,
        on_collision="continue",
    )
    run = Run(spec, plan=plan)
    if bypass:
        run.replace_cue(_handshake(run, axis))
    res = run.execute()
    run.platform.close()
    _VIOLATIONS.append(run.platform.safety_summary()["limit_violations"])
    return res.recorder.columns(), run.pipeline, 1.0 / spec.base_hz


HANDSHAKE_RPS = 0.2  # rate cue per unit of control deflection in bypass mode


def _handshake(run: Run, axis: str) -> Callable[[], Cue]:
    """The trimmed cue plus a body rate proportional to the sampled control's deflection on the
    test axis (the aircraft's own response bypassed, as the standards allow): the control's
    leading edge carried straight to the MCA."""
    i, ctl = {"pitch": (1, "elevator"), "roll": (0, "aileron"), "yaw": (2, "rudder")}[axis]
    sign = -1.0 if axis == "pitch" else 1.0  # elevator is negative to pull (nose up)
    trim = getattr(run.aircraft.trim_controls, ctl)

    def cue() -> Cue:
        c0 = run.cue0
        w = c0.omega_B_rps.copy()
        w[i] += sign * HANDSHAKE_RPS * (getattr(run.sampled_controls, ctl) - trim)
        return Cue(c0.f_P_B_mps2, w, c0.omega_dot_B_rps2, c0.g_B_mps2)

    return cue


def _edge(cols, axis) -> float:
    """Log time of the first frame whose control differs from the trim (the sampling instant)."""
    ctl = cols[f"ctl_{AXES[axis][0]}"]
    i = int(np.flatnonzero(np.abs(ctl - ctl[0]) > 1e-12)[0])
    return float(cols["t"][i])


def measure_axis(aircraft, platform, mca, axis, extra_ms, forecast_check):
    plan = _plan(axis)
    _, _, ac_col, sim_col = AXES[axis]
    by, pipeline, dt = _fly(aircraft, platform, mca, axis, plan, extra_ms, bypass=True)
    # the tick that applies the control spans [t_edge − dt, t_edge]: the physical edge came
    # before its start by a phase φ·dt, φ in [0, 1), that the input sampling cannot see
    t_tick = _edge(by, axis) - dt
    t_sim = onset(by["t"], by[sim_col], t_tick)
    bound = None if t_sim is None else [1e3 * (t_sim - t_tick), 1e3 * (t_sim - t_tick + dt)]
    # the servo's share: the same run with ideal joints
    ideal, _, _ = _fly(aircraft, platform, mca, axis, plan, extra_ms, bypass=True, servo=False)
    t_ideal = onset(ideal["t"], ideal[sim_col], t_tick)
    servo_ms = None if (t_sim is None or t_ideal is None) else 1e3 * (t_sim - t_ideal)
    # latency: the aircraft in the loop
    nor, _, _ = _fly(aircraft, platform, mca, axis, plan, extra_ms, bypass=False)
    t_ac = onset(nor["t"], nor[ac_col], t_tick)
    t_sim_n = onset(nor["t"], nor[sim_col], t_tick)
    latency = None if (t_ac is None or t_sim_n is None) else 1e3 * (t_sim_n - t_ac)
    # a platform may first move against the aircraft (a tilt answering the eye's specific
    # force): the onset in the aircraft's sense, and how far it went the other way first
    sense = None if t_ac is None else _sense(nor["t"], nor[ac_col], t_tick, t_ac)
    t_same = None if sense is None else onset(nor["t"], nor[sim_col], t_tick, sense)
    same = None if (t_ac is None or t_same is None) else 1e3 * (t_same - t_ac)
    against = None if sense is None else _against_dps(nor["t"], nor[sim_col], t_tick, sense, t_same)
    out = {
        "transport_delay_ms": None if bound is None else bound[1],
        "transport_delay_bound_ms": bound,
        "input_frame_ms": 1e3 * dt,
        "latency_ms": latency,
        "latency_same_sense_ms": same,
        "against_aircraft_dps": against,
        "servo_share_ms": servo_ms,
        "aircraft_response_ms": None if t_ac is None else 1e3 * (t_ac - t_tick),
        "pipeline": pipeline,
        "configured_total_ms": float(sum(s["effective_ms"] or 0.0 for s in pipeline)),
        "expected_ms": float(sum(s["effective_ms"] or 0.0 for s in pipeline)) + (servo_ms or 0.0),
    }
    if forecast_check:
        out["perception_onsets"] = _forecast(aircraft, platform, axis, plan, extra_ms)
    return out, (by, nor, t_tick, t_sim, t_ac, t_sim_n)


def _sense(t: np.ndarray, x: np.ndarray, after_s: float, at_s: float) -> float | None:
    """The sign of the signal's departure from its pre-step value (the frame before `after_s`)
    at its onset `at_s`; None if it has none there."""
    i0, i = int(np.searchsorted(t, after_s)), int(np.searchsorted(t, at_s))
    if i0 == 0 or i >= len(t):
        return None
    d = x[i] - x[i0 - 1]
    return float(np.sign(d)) if np.isfinite(d) and d != 0.0 else None


def _against_dps(
    t: np.ndarray, x: np.ndarray, after_s: float, sense: float, until_s: float | None
) -> float:
    """How far (deg/s) the signal departs against `sense` after `after_s` and before its onset
    in that sense `until_s` (within WINDOW_S, the whole window where it has none)."""
    i0 = int(np.searchsorted(t, after_s))
    end = after_s + WINDOW_S if until_s is None else min(until_s, after_s + WINDOW_S)
    win = (t >= after_s) & (t < end)
    return float(np.degrees(max(0.0, (-sense * (x[win] - x[i0 - 1])).max(initial=0.0))))


def _forecast(aircraft, platform, axis, plan, extra_ms) -> dict:
    """Kabanyachyi & Hrytsan's forecast: perception-onset difference per degree of freedom,
    simulator minus aircraft, with the threshold MCA's forecast on and off."""

    res = {}
    for label, mca in (
        ("with_forecast", "threshold"),
        ("without_forecast", "threshold-noforecast"),
    ):
        cols, _, dt = _fly(aircraft, platform, mca, axis, plan, extra_ms, bypass=False)
        rep = onset_delays(cols, dt)
        res[label] = {dof: r["delay_ms_median"] for dof, r in rep.items() if r["matched"]}
    return res


def delay_test(
    aircraft: str,
    platform: str,
    axes: list[str],
    standard: str,
    out_dir: str | Path,
    extra_latency_ms: float = 0.0,
    mca: str = "baseline",
    forecast_check: bool = True,
) -> tuple[dict, bool]:
    limit, std_name = STANDARDS[standard]
    _VIOLATIONS.clear()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    results, traces = {}, {}
    for axis in axes:
        r, tr = measure_axis(
            aircraft,
            platform,
            mca,
            axis,
            extra_latency_ms,
            forecast_check,
        )
        r["limit_ms"] = limit
        worst = r["transport_delay_ms"]
        r["pass"] = bool(worst is not None and worst <= limit)
        results[axis] = r
        traces[axis] = tr
    all_pass = bool(all(r["pass"] for r in results.values()))
    doc = {
        "standard": standard,
        "standard_name": std_name,
        "limit_ms": limit,
        "aircraft": aircraft,
        "platform": platform,
        "mca": mca,
        "extra_latency_ms": extra_latency_ms,
        "onset_method": f"first frame whose departure from the pre-step value reaches "
        f"{ONSET_FRACTION:.0%} of its peak over the next {WINDOW_S:g} s (at least "
        f"{ONSET_FLOOR_DPS} deg/s)",
        "pass": all_pass,
        "platform_limit_violations": int(sum(_VIOLATIONS)),
        **results,
    }
    write_atomic(out / "delay.json", json.dumps(doc, indent=2) + "\n")
    write_atomic(out / "report.md", _report(doc, axes))
    _plot(traces, out / "delay.png", doc)
    return doc, all_pass


def _fmt(x, nd=1):
    return "—" if x is None else f"{x:.{nd}f}"


def _row(cells) -> str:
    return "| " + " | ".join(str(c) for c in cells) + " |"


def _report(doc: dict, axes: list[str]) -> str:
    verdict = "PASS" if doc["pass"] else "FAIL"
    head = ["axis", "transport delay [ms] (over the input phase)", "judged [ms]", "latency [ms]"]
    head += ["latency in the aircraft's sense [ms]", "first motion against it [deg/s]"]
    head += ["aircraft response [ms]", "servo share [ms]", "result"]
    lines = [
        f"# Transport-delay test: {doc['aircraft']} on {doc['platform']} ({doc['mca']})",
        "",
        f"Standard: {doc['standard_name']}, limit {doc['limit_ms']:g} ms. Extra latency: "
        f"{doc['extra_latency_ms']:g} ms. Overall: **{verdict}**.",
        "",
        f"Onset: {doc['onset_method']}.",
        "",
        _row(head),
        _row(["---"] * len(head)),
    ]
    for a in axes:
        r = doc[a]
        b = r["transport_delay_bound_ms"]
        span = "—" if b is None else f"{b[0]:.1f} to {b[1]:.1f}"
        cells = [a, span, _fmt(r["transport_delay_ms"])]
        cells += [_fmt(r["latency_ms"]), _fmt(r["latency_same_sense_ms"])]
        cells += [_fmt(r["against_aircraft_dps"], 2)]
        cells += [_fmt(r["aircraft_response_ms"]), _fmt(r["servo_share_ms"])]
        lines.append(_row(cells + ["pass" if r["pass"] else "FAIL"]))
    a0 = doc[axes[0]]
    budget = ["stage", "where", "configured [ms]", "frames", "effective [ms]"]
    lines += ["", "## Budget (per stage)", "", _row(budget), _row(["---"] * 5)]
    for s in a0["pipeline"]:
        if s["stage"] == "servo":
            servo = f"{s['bandwidth_hz']:g} Hz, ζ {s['damping']:g}"
            lines.append(
                _row(["servo", "joints", servo, "—", f"measured {_fmt(a0['servo_share_ms'])}"])
            )
        else:
            note = " (rounded up to whole frames)" if s["rounded_up"] else ""
            cfg = f"{s['configured_ms']:g}{note}"
            lines.append(
                _row([s["stage"], s["where"], cfg, s["frames"], f"{s['effective_ms']:.1f}"])
            )
    frame = f"{a0['input_frame_ms']:.1f}"
    lines.append(_row(["control phase in its frame", "input", "0 to 1 frame", "—", frame]))
    expected = a0["configured_total_ms"] + (a0["servo_share_ms"] or 0.0)
    b0 = a0["transport_delay_bound_ms"]
    total = "—" if b0 is None else f"measured {b0[0]:.1f} to {b0[1]:.1f}"
    lines.append(_row(["**total**", "", f"stages + servo {expected:.1f} + phase", "", total]))
    if "perception_onsets" in a0:
        lines += [
            "",
            "## Kabanyachyi & Hrytsan's forecast: perception onset, simulator − aircraft [ms]",
            "",
            _row(["axis", "degree of freedom", "with forecast", "without forecast"]),
            _row(["---"] * 4),
        ]
        for a in axes:
            po = doc[a].get("perception_onsets", {})
            dofs = sorted(set(po.get("with_forecast", {})) | set(po.get("without_forecast", {})))
            for d in dofs:
                w, wo = po["with_forecast"].get(d), po["without_forecast"].get(d)
                lines.append(_row([a, d, _fmt(w, 0), _fmt(wo, 0)]))
    failed = [a for a in axes if not doc[a]["pass"]]
    if failed:
        lines += [
            "",
            f"**Failed**: {', '.join(failed)} above the {doc['limit_ms']:g} ms limit of "
            f"{doc['standard_name']}.",
        ]
    return "\n".join(lines) + "\n"


def _plot(traces, path: Path, doc: dict) -> None:
    plt = pyplot()
    fig, axes = plt.subplots(len(traces), 1, figsize=(10, 3.2 * len(traces)), squeeze=False)
    for ax, (axis, (by, nor, t_tick, t_sim, t_ac, t_sim_n)) in zip(axes[:, 0], traces.items()):
        ctl, _, ac_col, sim_col = AXES[axis]
        sel = (nor["t"] > t_tick - 0.2) & (nor["t"] < t_tick + 1.0)
        k = 180 / math.pi
        ax.step(
            nor["t"][sel],
            (nor[f"ctl_{ctl}"][sel] - nor[f"ctl_{ctl}"][0]) * 100,
            where="post",
            color="k",
            label=f"control {ctl} ×100",
        )
        ax.plot(
            nor["t"][sel],
            (nor[ac_col][sel] - nor[ac_col][0]) * k,
            color="C0",
            label=f"aircraft {ac_col} [deg/s]",
        )
        ax.plot(
            nor["t"][sel],
            (nor[sim_col][sel] - nor[sim_col][0]) * k,
            color="C1",
            label=f"platform {sim_col} [deg/s]",
        )
        ax.plot(
            by["t"][sel],
            (by[sim_col][sel] - by[sim_col][0]) * k,
            color="C2",
            ls="--",
            label="platform, aircraft bypassed",
        )
        for t, c, _lab in (
            (t_tick, "k", "control edge"),
            (t_ac, "C0", "aircraft onset"),
            (t_sim_n, "C1", "platform onset"),
            (t_sim, "C2", "platform onset (bypass)"),
        ):
            if t is not None:
                ax.axvline(t, color=c, ls=":", lw=1)
        r = doc[axis]
        ax.set_title(
            f"{axis}: transport delay {_fmt(r['transport_delay_ms'])} ms, latency "
            f"{_fmt(r['latency_ms'])} ms (limit {doc['limit_ms']:g} ms)"
        )
        ax.legend(fontsize=7, loc="upper left")
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("t [s]")
    save_figure(fig, path, dpi=90)
