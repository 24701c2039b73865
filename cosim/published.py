"""Published results beside cosim's: Figure 13 of "Experimental Evaluation of Classical Washout
Filter Configurations for Fighter Jet Motion Cueing" (the SIVOR study), and the computations
that explain where the two differ.

The paper's table is data (`data/references/sivor-figure13.yaml`, transcribed once and checked
against the paper's text by a test). A campaign that flies the paper's plan sets, for each
flight, segment and channel, the paper's value beside each *reading* of its MCA1 / MCA2 (the
presets as printed, and with a 3 °/s tilt-rate limit), with two references every platform and
MCA is measured against:

- the **do-nothing floor**: the error of a motionless, upright cockpit (specific force
  (0, 0, −g), no rotation): what the aircraft's motion is worth, and how much of an error no
  platform avoids without moving;
- the **ideal platform**: the same MCA's own commands, felt without envelope, joints or delay.

`signal_study` recomputes the otolith metrics of a run under other signal definitions
(specific force in g, without the common 1 g term, kinematic acceleration instead of specific
force) so that a gap to the paper is explained by a computation rather than a sentence.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from cosim.config import load_yaml
from cosim.frames import G0_MPS2
from cosim.metrics import CHANNELS, masked_error, rmse, rxy
from cosim.perception import Vestibular, vestibular_columns
from cosim.resources import find

REFERENCE = "sivor-figure13"


@dataclass(frozen=True)
class Reference:
    """A published table: values[(profile, channel, metric)] lists one value per
    (segment, MCA) column, in `columns` × `mcas` order; `readings` maps a reading's name to
    {published MCA name: cosim preset}."""

    source: str
    plan: str
    segments: tuple[str, ...]
    mcas: tuple[str, ...]
    readings: Mapping[str, Mapping[str, str]]
    values: Mapping[tuple[str, str, str], tuple[float, ...]]

    def value(self, profile: str, channel: str, metric: str, segment: str, mca: str) -> float:
        row = self.values[(profile, channel, metric)]
        i = self.segments.index(segment) * len(self.mcas) + self.mcas.index(mca)
        return row[i]


def load_reference(name: str = REFERENCE) -> Reference:
    path = find("references", name)
    d = load_yaml(path)
    values = {
        (profile, ch, metric): tuple(float(v) for v in row)
        for profile, chans in d["flights"].items()
        for ch, metrics in chans.items()
        for metric, row in metrics.items()
    }
    return Reference(
        source=d["source"],
        plan=d["plan"],
        segments=tuple(d["columns"]),
        mcas=tuple(d["mcas"]),
        readings={k: dict(v) for k, v in d["readings"].items()},
        values=values,
    )


def motionless_platform(cols: Mapping[str, np.ndarray]) -> dict[str, np.ndarray]:
    """The log's columns with the simulator side replaced by a motionless upright cockpit."""
    n = len(cols["t"])
    out = dict(cols)
    for name in ("sim_fx", "sim_fy", "sim_p", "sim_q", "sim_r"):
        out[name] = np.zeros(n)
    out["sim_fz"] = np.full(n, -G0_MPS2)
    out.update(vestibular_columns(out, float(np.median(np.diff(cols["t"])))))
    return out


# ---- signal definitions --------------------------------------------------------------------


def _gravity_B(roll_rad: np.ndarray, pitch_rad: np.ndarray) -> np.ndarray:
    """Gravity (0, 0, g) of NED in body axes, per frame."""
    sf, cf = np.sin(roll_rad), np.cos(roll_rad)
    st, ct = np.sin(pitch_rad), np.cos(pitch_rad)
    return G0_MPS2 * np.stack([-st, sf * ct, cf * ct], axis=1)


def _otolith(f: np.ndarray, dt_s: float) -> np.ndarray:
    return Vestibular(dt_s).otolith(f)


# name → (description, aircraft side, simulator side, unit scale, threshold in that unit)
READINGS = {
    "cosim": "specific force, m/s² (what cosim reports)",
    "g": "specific force in g (threshold 0.08 m/s² in g)",
    "g, threshold 0.08 g": "specific force in g, threshold 0.08 read as g",
    "no 1 g term": "specific force + (0, 0, g) on both sides: the common resting 1 g removed",
    "acceleration": "kinematic acceleration f + g_B on both sides (gravity in each one's axes)",
    "sim acceleration": "aircraft specific force against the cockpit's kinematic acceleration",
}


def signal_study(cols: Mapping[str, np.ndarray]) -> dict[str, dict[str, dict]]:
    """Whole-flight otolith RMSE (masked) and Rxy of a run under each of `READINGS`:
    {reading: {otolith_x|y|z: {"rmse", "rxy"}}}, RMSE in the reading's unit."""
    dt = float(np.median(np.diff(cols["t"])))
    f_ac = np.stack([cols[f"ac_f{a}"] for a in "xyz"], axis=1).astype(float)
    f_sim = np.stack([cols[f"sim_f{a}"] for a in "xyz"], axis=1).astype(float)
    g_ac = _gravity_B(np.radians(cols["roll_deg"]), np.radians(cols["pitch_deg"]))
    att = "pose" if "pose_roll_rad" in cols else "cmd"
    g_sim = _gravity_B(np.asarray(cols[f"{att}_roll_rad"]), np.asarray(cols[f"{att}_pitch_rad"]))
    rest = np.array([0.0, 0.0, G0_MPS2])
    thr = CHANNELS["otolith_x"][3]
    sides = {
        "cosim": (f_ac, f_sim, 1.0, thr),
        "g": (f_ac, f_sim, 1.0 / G0_MPS2, thr / G0_MPS2),
        "g, threshold 0.08 g": (f_ac, f_sim, 1.0 / G0_MPS2, thr),
        "no 1 g term": (f_ac + rest, f_sim + rest, 1.0, thr),
        "acceleration": (f_ac + g_ac, f_sim + g_sim, 1.0, thr),
        "sim acceleration": (f_ac, f_sim + g_sim, 1.0, thr),
    }
    out: dict[str, dict[str, dict]] = {}
    for name, (a, s, k, th) in sides.items():
        va, vs = _otolith(a * k, dt), _otolith(s * k, dt)
        out[name] = {
            f"otolith_{ax}": {
                "rmse": rmse(masked_error(va[:, i], vs[:, i], th)),
                "rxy": rxy(va[:, i], vs[:, i]),
            }
            for i, ax in enumerate("xyz")
        }
    return out


# ---- side by side ----------------------------------------------------------------------------

SIDE_BY_SIDE_FIELDS = (
    "flight",
    "segment",
    "channel",
    "unit",
    "metric",
    "published_mca",
    "published",
    "reading",
    "mca",
    "cosim",
    "ratio",
    "delta",
    "floor",
    "ideal",
    "status",
    "note",
)


def _by(results: list[dict], key: str) -> dict[tuple, dict]:
    return {
        (r["flight"], r["mca"], m["segment"], m["channel"]): m
        for r in results
        for m in r.get(key) or []
    }


def side_by_side_rows(spec, results: list[dict], ref: Reference | None = None) -> list[dict]:
    """One row per flight, segment, channel, metric, published MCA and reading that the
    campaign flew: the published value, cosim's, their ratio, the floor and the ideal value.
    Empty when the campaign does not fly the paper's plan with its MCAs."""
    ref = ref or load_reference()
    ours, ideal, floor = (_by(results, k) for k in ("metrics", "ideal_metrics", "floor_metrics"))
    flown = {r["mca"] for r in results}
    run = {(r["flight"], r["mca"]): r for r in results}
    rows = []
    for fl in spec.flights:
        if fl.plan != ref.plan or (fl.profile, "otolith_x", "rmse") not in ref.values:
            continue
        for seg in ref.segments:
            for ch in CHANNELS:
                for metric in ("rmse", "rxy"):
                    for pm in ref.mcas:
                        pub = ref.value(fl.profile, ch, metric, seg, pm)
                        for reading, presets in ref.readings.items():
                            mca = presets[pm]
                            if mca not in flown:
                                continue
                            result = run[(fl.label, mca)]
                            k = (fl.label, mca, seg, ch)
                            v = ours.get(k, {}).get(metric)
                            row = {
                                "flight": fl.label,
                                "segment": seg,
                                "channel": ch,
                                "unit": CHANNELS[ch][2] if metric == "rmse" else "",
                                "metric": metric,
                                "published_mca": pm,
                                "published": pub,
                                "reading": reading,
                                "mca": mca,
                                "cosim": v,
                                # a ratio of correlations near zero means nothing: Δ
                                "ratio": v / pub if metric == "rmse" and v is not None else None,
                                "delta": v - pub if v is not None else None,
                                "floor": floor.get(k, {}).get(metric),
                                "ideal": ideal.get(k, {}).get(metric),
                                "status": result.get("status"),
                            }
                            study = result.get("signal_study") or {}
                            row["note"] = note(row, study if seg == "whole" else {}, _cut_s(result))
                            rows.append(row)
    return rows


def _cut_s(result: dict) -> float | None:
    """Where a run that is a result was cut short of its plan's end (a campaign's
    `duration_s`), or None."""
    s = result.get("summary") or {}
    if result.get("status") == "ok" and s.get("plan_completed") is False:
        return s.get("duration_s")
    return None


def note(row: dict, study: Mapping[str, dict], cut_s: float | None = None) -> str:
    """A row's short explanation, from its numbers: for an RMSE, how much of it any platform
    that does not move makes (the floor), what the MCA adds on an ideal platform and what the
    real platform adds; for the otolith z channel what the signal definition changes. A flight
    cut short of its plan (`cut_s`) is said to be another flight than the paper's."""
    parts = []
    v, fl, ide = row["cosim"], row["floor"], row["ideal"]
    ch, metric = row["channel"], row["metric"]
    if row["status"] not in (None, "ok"):
        parts.append(f"run {row['status']}: not a result")
    if cut_s is not None:
        parts.append(f"cut at {cut_s:g} s, before the plan's end: not the paper's flight")
    if metric == "rmse" and None not in (v, fl, ide):
        parts.append(f"floor {fl:.2f}, MCA {ide - fl:+.2f}, platform {v - ide:+.2f}")
    if metric == "rmse" and fl is not None and row["published"] < fl:
        parts.append("published below this flight's floor: the paper's flight moved less here")
    if ch == "otolith_z" and metric == "rmse" and study.get("g"):
        g = study["g"][ch]["rmse"]
        parts.append(f"in g {g:.2f}: the sustained load factor no platform holds")
    if ch == "otolith_z" and metric == "rxy" and study.get("no 1 g term"):
        parts.append(f"without the common 1 g: {study['no 1 g term'][ch]['rxy']:.2f}")
    return "; ".join(parts)


# ---- the report's section ----------------------------------------------------------------------


def _f(x, fmt: str = ".3f") -> str:
    return "—" if x is None or not np.isfinite(x) else format(x, fmt)


def _row(cells: list[str]) -> str:
    return "| " + " | ".join(cells) + " |"


def side_by_side_section(spec, results: list[dict], labels: Mapping[str, str]) -> list[str]:
    """The report's lines: per flight, every whole-flight cell of the published table beside
    each reading, the floor and the ideal platform. `labels`: channel → row label."""
    ref = load_reference()
    rows = side_by_side_rows(spec, results, ref)
    if not rows:
        return []
    status = {(r["flight"], r["mca"]): r.get("status") for r in results}
    readings = [k for k in ref.readings if any(r["reading"] == k for r in rows)]
    lines = [
        "## Beside the published results",
        "",
        f"Figure 13 of *{ref.source.split(', Figure')[0]}*: whole-flight values as printed "
        f"({', '.join(f'{m} = `{ref.readings[readings[0]][m]}`' for m in ref.mcas)}), "
        "beside cosim's for each reading of the same MCA "
        f"({', '.join(f'*{k}*' for k in readings)}), and their ratio (cosim / published). "
        "**Floor**: the error of a motionless upright cockpit on the same aircraft "
        "cues, what no platform avoids without moving. **Ideal**: the printed MCA's own "
        "commands on a platform without envelope, joints or delay. Every segment: "
        "`side_by_side.csv`; what the signal definitions change: the appendix below.",
        "",
    ]
    shown = {(r["flight"], r["mca"]) for r in rows}  # the paper's plan's runs only
    cut_of = (_cut_s(r) for r in results if (r["flight"], r["mca"]) in shown)
    cut = sorted({c for c in cut_of if c is not None})
    if cut:
        lines += [
            f"**The flights were cut at {', '.join(f'{c:g}' for c in cut)} s (the campaign's "
            "`duration_s`), before their plan ended: cosim's values are of a shorter flight "
            "than the paper's, and the ratios compare different flights.**",
            "",
        ]
    by = {
        (r["flight"], r["channel"], r["metric"], r["published_mca"], r["reading"]): r
        for r in rows
        if r["segment"] == "whole"
    }
    for fl in dict.fromkeys(r["flight"] for r in rows):
        head = ["Pilot vestibular output", "Metric", "MCA", "published"]
        for k in readings:
            head += [k, "ratio (Δ for Rxy)"]
        head += ["floor", "ideal", "note"]
        lines += [f"### Flight `{fl}`", "", _row(head), _row(["---"] * len(head))]
        for ch, label in labels.items():
            for metric in ("rmse", "rxy"):
                for pm in ref.mcas:
                    first = by.get((fl, ch, metric, pm, readings[0]))
                    if first is None:
                        continue
                    name = f"{label} [{CHANNELS[ch][2]}]" if metric == "rmse" else ""
                    cells = [
                        name if pm == ref.mcas[0] else "",
                        "RMS" if metric == "rmse" else "Rxy",
                        pm,
                        _f(first["published"]),
                    ]
                    for k in readings:
                        r = by.get((fl, ch, metric, pm, k))
                        if r is None:
                            cells += ["—", "—"]
                            continue
                        bad = status.get((fl, r["mca"])) not in (None, "ok")
                        if metric == "rmse":
                            rel = _f(r["ratio"], ".2f")
                        elif r["cosim"] is None:
                            rel = "—"
                        else:
                            rel = f"{r['delta']:+.2f}"
                        cells += [_f(r["cosim"]) + (" *invalid*" if bad else ""), rel]
                    cells += [_f(first["floor"]), _f(first["ideal"]), first["note"]]
                    lines.append(_row(cells))
        lines.append("")
    return lines


def study_section(spec, results: list[dict], labels: Mapping[str, str]) -> list[str]:
    """The appendix: each printed run's whole-flight otolith metrics under every reading of
    `READINGS`, under the published values."""
    ref = load_reference()
    printed = ref.readings[next(iter(ref.readings))]
    runs = {(r["flight"], r["mca"]): r for r in results if r.get("signal_study")}
    flights = [f for f in spec.flights if f.plan == ref.plan]
    if not any((f.label, printed[m]) in runs for f in flights for m in ref.mcas):
        return []
    chans = ("otolith_x", "otolith_y", "otolith_z")
    lines = [
        "## Appendix: signal definitions",
        "",
        "The otolith metrics of the printed MCAs recomputed under other definitions of the "
        "signal (the paper does not state its own): RMSE / Rxy, whole flight.",
        "",
    ]
    lines += [f"- *{k}*: {v}" for k, v in READINGS.items()] + [""]
    for fl in flights:
        head = ["MCA", "reading"] + [labels[c] for c in chans]
        lines += [f"### Flight `{fl.label}`", "", _row(head), _row(["---"] * len(head))]
        for pm in ref.mcas:
            r = runs.get((fl.label, printed[pm]))
            if r is None:
                continue
            pub = [
                f"{_f(ref.value(fl.profile, c, 'rmse', 'whole', pm))} / "
                f"{_f(ref.value(fl.profile, c, 'rxy', 'whole', pm))}"
                for c in chans
            ]
            lines.append(_row([pm, "**published**"] + pub))
            for k in READINGS:
                m = r["signal_study"][k]
                cells = [f"{_f(m[c]['rmse'])} / {_f(m[c]['rxy'])}" for c in chans]
                lines.append(_row([f"`{printed[pm]}`", k] + cells))
        lines.append("")
    return lines
