"""Tables and figures. Figures are PNG files written with matplotlib's Agg backend.

matplotlib (0.5 s to import) is imported by `pyplot()` when the first figure is drawn: a command
that stops at a mistake in its input answers without it.
"""

from __future__ import annotations

import csv
import io
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from cosim.config import ConfigError
from cosim.cueing import capabilities, load_preset, mca_label
from cosim.lti import DiscreteSS, continuous_response
from cosim.metrics import CHANNELS, high_frequency_share, masked_error
from cosim.perception import ONSET_CRITERION_S
from cosim.pilots.stats import segment_runs
from cosim.platforms import collision_checks, joint_axes, load_platform
from cosim.published import side_by_side_section, study_section
from cosim.recorder import Recorder, atomic_path, read_csv, write_atomic
from cosim.run import COMPLETED

# the SIVOR study's Figure 3 colours: 180° turn pink, 360° turn blue, loop green, Immelmann orange
SEGMENT_COLOURS = {
    "level": "0.6",
    "turn180": "#e377c2",
    "turn360": "#1f77b4",
    "loop": "#2ca02c",
    "immelmann": "#ff7f0e",
}
_OTHER = ["#9467bd", "#8c564b", "#17becf", "#bcbd22", "#d62728", "#7f7f7f"]


def pyplot():
    """matplotlib.pyplot on the Agg backend (no display is needed or used)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


# the margins of the figures drawn for every run and campaign: what matplotlib's tight layout
# gives them, with room for a tick label a character longer
FLIGHT_PATH_MARGINS = {"left": 0.02, "right": 0.98, "bottom": 0.03, "top": 0.94}
WORKSPACE_MARGINS = {"left": 0.08, "right": 0.985, "bottom": 0.055, "top": 0.955, "hspace": 0.16}
BODE_MARGINS = {
    "left": 0.055,
    "right": 0.99,
    "bottom": 0.095,
    "top": 0.89,
    "wspace": 0.22,
    "hspace": 0.1,
}
GRID_MARGINS = {  # a 3 × 2 grid of time series or spectrograms
    "left": 0.062,
    "right": 0.985,
    "bottom": 0.075,
    "top": 0.925,
    "wspace": 0.145,
    "hspace": 0.135,
}


def save_figure(fig, path: str | Path, dpi: int = 100, margins: dict | None = None) -> Path:
    """Lay out, write as PNG (atomically: never a half-written image) and close a figure.

    `margins` (fig.subplots_adjust's) place the axes at once; without them matplotlib's tight
    layout measures every label first, a third of the figure's time. The figures every run or
    campaign draws give margins that fit their labels."""
    plt = pyplot()
    if margins is None:
        fig.tight_layout()
    else:
        fig.subplots_adjust(**margins)
    path = Path(path)
    try:
        with atomic_path(path) as tmp:
            fig.savefig(tmp, dpi=dpi, format="png")
    finally:
        plt.close(fig)
    return path


def _count(n: int, noun: str) -> str:
    return f"{n} {noun}{'s' * (n != 1)}"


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
    """3-D track (east, north, altitude) coloured by maneuver, like the SIVOR study's Figure 3."""
    plt = pyplot()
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
    return save_figure(fig, path, dpi=110, margins=FLIGHT_PATH_MARGINS)


def plot_bode(rows: list[tuple], path: str | Path, title: str = "") -> Path:
    """Magnitude and phase of each channel and axis, one column per channel (the SIVOR study, Fig.
    9)."""
    plt = pyplot()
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
    return save_figure(fig, path, dpi=100, margins=BODE_MARGINS)


# ---- campaign report ----------------------------------------------------------------------

CHANNEL_LABELS = {
    "otolith_x": "Otolith - Ax",
    "otolith_y": "Otolith - Ay",
    "otolith_z": "Otolith - Az",
    "scc_x": "Semicircular - Ox",
    "scc_y": "Semicircular - Oy",
    "scc_z": "Semicircular - Oz",
}


def _row(cells: list[str]) -> str:
    return "| " + " | ".join(cells) + " |"


def _fmt3(x) -> str:
    return "—" if x is None or (isinstance(x, float) and not np.isfinite(x)) else f"{x:.3f}"


def rmse_rxy_table(flight: str, mcas: list[str], results: list[dict]) -> str:
    """The SIVOR study's Figure 13 for one flight: RMSE and Rxy per channel, whole flight and each
    maneuver, MCA columns side by side; RMSE below the perception threshold in bold."""

    by = {
        (r["mca"], m["segment"], m["channel"]): m
        for r in results
        if r["flight"] == flight
        for m in r.get("metrics") or []
    }
    segments = []
    for r in results:
        if r["flight"] == flight:
            for m in r.get("metrics") or []:
                if m["segment"] not in segments:
                    segments.append(m["segment"])
    bad = {
        r["mca"]: r["status"]
        for r in results
        if r["flight"] == flight and r.get("status") in COMPLETED[1:]
    }
    head = (
        "| Pilot vestibular output | Metric | "
        + " | ".join(
            f"{s} {m}" + (f" *invalid: {bad[m]}*" if m in bad else "")
            for s in segments
            for m in mcas
        )
        + " |"
    )
    sep = "|---|---|" + "---|" * (len(segments) * len(mcas))
    lines = [head, sep]
    for ch, label in CHANNEL_LABELS.items():
        unit, thr = CHANNELS[ch][2], CHANNELS[ch][3]
        for metric in ("rmse", "rxy"):
            cells = []
            for s in segments:
                for m in mcas:
                    v = by.get((m, s, ch), {}).get(metric)
                    txt = _fmt3(v)
                    if metric == "rmse" and v is not None and np.isfinite(v) and v <= thr:
                        txt = f"**{txt}**"
                    cells.append(txt)
            name = f"{label} [{unit}]" if metric == "rmse" else ""
            lines.append(
                f"| {name} | {'RMS' if metric == 'rmse' else 'Rxy'} | " + " | ".join(cells) + " |"
            )
    return "\n".join(lines)


def ideal_vs_real_table(flight: str, mcas: list[str], results: list[dict]) -> str:
    """Per channel, whole flight: ideal / real RMSE (+ the platform's cost), Rxy, per MCA."""
    runs = {r["mca"]: r for r in results if r["flight"] == flight}

    def whole(metrics) -> dict:
        return {m["channel"]: m for m in metrics or [] if m["segment"] == "whole"}

    head = ["Pilot vestibular output", *mcas]
    lines = [_row(head), _row(["---"] * len(head))]
    for ch, label in CHANNEL_LABELS.items():
        cells = [f"{label} [{CHANNELS[ch][2]}]"]
        for m in mcas:
            r = runs.get(m) or {}
            ideal = whole(r.get("ideal_metrics")).get(ch)
            real = whole(r.get("metrics")).get(ch)
            if ideal is None or real is None:
                cells.append("—")
                continue
            cost = real["rmse"] - ideal["rmse"]
            cells.append(
                f"{_fmt3(ideal['rmse'])} / {_fmt3(real['rmse'])} ({cost:+.3f}) "
                f"[{_fmt3(ideal['rxy'])} / {_fmt3(real['rxy'])}]"
            )
        lines.append(_row(cells))
    return "\n".join(lines)


def campaign_report(
    spec, out: Path, results: list[dict], sections: dict | None = None, bode_done: bool = False
) -> Path:
    """report.md. `sections`: each flight's `flight_section`, if already made (as its runs
    ended, while others still flew); `bode_done`: the Bode figure is already drawn."""
    out = Path(out)

    flights = [f.label for f in spec.flights]
    mcas = [mca_label(m) for m in spec.mcas]
    lines = [f"# Campaign `{spec.name}`", ""]
    if spec.description:
        lines += [spec.description, ""]
    ok = [r for r in results if r.get("status") == "ok"]
    invalid = [r for r in results if r.get("status") in COMPLETED[1:]]
    failed = [r for r in results if r.get("status") not in COMPLETED]
    lines += [
        f"{_count(len(results), 'run')} ({_count(len(flights), 'flight')} × "
        f"{_count(len(mcas), 'MCA')}) on platform "
        f"`{spec.platform}`, {len(ok)} ok, {len(invalid)} invalid (collided, halted or "
        f"incomplete: their metrics are marked *invalid*), {len(failed)} failed. "
        "Metrics follow the SIVOR study: the error vest_ac − vest_sim is zero within the "
        "perception threshold (0.08 m/s², 3 °/s); RMSE of "
        "that error and zero-lag normalized cross-correlation Rxy of the vestibular outputs. "
        "**Bold**: RMSE below the perception threshold. Numbers: `metrics.csv`.",
        "",
        "MCA columns: " + ", ".join(f"`{m}`" for m in mcas) + ".",
        "",
    ]
    for fl in flights:
        lines += [f"## Flight `{fl}`", "", rmse_rxy_table(fl, mcas, results), ""]
    if any(r.get("ideal_metrics") for r in results):
        lines += [
            "## Ideal platform beside the real one",
            "",
            "Whole-flight RMSE per channel: the same MCA on the same aircraft cues, on an ideal "
            "platform (its commanded pose itself: no envelope, no joint limits, no delay) / on "
            "this platform, and what the platform cost (real − ideal). Rxy in brackets.",
            "",
        ]
        for fl in flights:
            lines += [f"### Flight `{fl}`", "", ideal_vs_real_table(fl, mcas, results), ""]
    lines += side_by_side_section(spec, results, CHANNEL_LABELS)
    lines += [
        "## Collision review",
        "",
        "Every run, checked in PyBullet frame by frame: "
        f"{collision_checks(load_platform(spec.platform))}.",
        "",
    ]
    head = ["run", "status", "collisions (events / frames)", "least clearance [m]", "nearest"]
    head += ["workspace saturation [frames (share)]", "envelope projected [frames]"]
    head += ["off track [frames] (servo lag aside / in)", "MCA saturation [frames]", "snapshot"]
    lines += [_row(head), _row(["---"] * len(head))]
    for r in results:
        p = r.get("platform") or {}
        snap = Path(r.get("run", "")) / "least_clearance.png"
        snap_link = f"[png](runs/{snap})" if (out / "runs" / snap).exists() else "—"
        cells = [r["run"], str(r.get("status"))]
        cells.append(f"{p.get('collisions', '—')} / {p.get('collision_frames', '—')}")
        cells += [_fmt3(p.get("min_clearance_m")), str(p.get("min_clearance_to", "—"))]
        cells += [
            _frames_share(p.get("workspace_saturation_frames"), _frames(r)),
            str(p.get("envelope_projected_frames", "—")),
            f"{p.get('tracking_frames', '—')} / {p.get('untimed_tracking_frames', '—')}",
            str(p.get("mca_saturation_frames", "—")),
        ]
        lines.append(_row(cells + [snap_link]))
    lines.append("")
    lines += saturation_section(results)
    if invalid:
        lines += [
            "## Invalid runs",
            "",
            "These runs flew to their end, but the real platform could not have made their "
            "motion: their metrics are not results.",
            "",
        ]
        for r in invalid:
            lines.append(f"- `{r['run']}`: {r['status']}: {r.get('status_reason')}")
        lines.append("")
    if failed:
        lines += ["## Failed runs", ""]
        for r in failed:
            lines.append(f"- `{r['run']}`: {r.get('error')}")
        lines.append("")
    if spec.onsets:
        crit_ms = f"{ONSET_CRITERION_S * 1e3:.0f}"
        lines += [
            "## Perception onsets per degree of freedom (Kabanyachyi & Hrytsan)",
            "",
            "Aircraft onsets: |Ω| of the Young/Meiry model rising through the physical "
            "threshold on the aircraft's cues; matched: the simulator's felt motion reaches it "
            "with the same sign within 2 s; delay = simulator − aircraft; within "
            f"{crit_ms} ms: the aircraft's onsets the simulator matched no later than the "
            f"{crit_ms} ms the paper cites for a full flight simulator's delay (a missed onset "
            "is not within). A negative delay: the simulator's onset came first (the forecast "
            "of Table 1 acts before the aircraft's own onset); missed: the simulator's "
            "perception did not reach the threshold with that sign within 2 s.",
            "",
            _row(["run", "degree of freedom", "aircraft onsets", "matched", "missed"])[:-2]
            + f" | median delay [ms] | max delay [ms] | within {crit_ms} ms |",
            _row(["---"] * 8),
        ]
        for r in results:
            for dof, o in (r.get("onsets") or {}).items():
                med = "—" if o["delay_ms_median"] is None else f"{o['delay_ms_median']:.0f}"
                mx = "—" if o["delay_ms_max"] is None else f"{o['delay_ms_max']:.0f}"
                cells = [r["run"], dof, str(o["aircraft_onsets"]), str(o["matched"])]
                within = f"{o['within_criterion']}/{o['aircraft_onsets']}"
                lines.append(_row(cells + [str(o["missed"]), med, mx, within]))
        lines.append("")
    sections = dict(sections or {})
    for fl in flights:
        if sections.get(fl) is None:
            sections[fl] = flight_section(spec, out, fl, results)
    lines += [
        "## Spectral check (the SIVOR study, section 2.2)",
        "",
        "Share of each MCA input's power (mean removed) above 6 Hz (the SIVOR study's check: its "
        "arm's suggested resonance; the same 6 Hz on every platform):",
        "",
        "| flight | ac_fx | ac_fy | ac_fz | ac_p | ac_q | ac_r |",
        "|---|---|---|---|---|---|---|",
    ]
    for fl in flights:
        shares = sections[fl]["shares"]
        if shares is not None:
            lines.append(f"| {fl} | " + " | ".join(f"{100 * s:.3f} %" for s in shares) + " |")
    lines.append("")
    lines += study_section(spec, results, CHANNEL_LABELS)
    if spec.figures:
        figs = [f for fl in flights for f in sections[fl]["figures"]]
        figs += _campaign_figures(spec, out, results, bode_done)
        lines += ["## Figures", ""] + [f"- [{title}]({name})" for title, name in figs] + [""]
    path = out / "report.md"

    write_atomic(path, "\n".join(lines) + "\n")
    return path


# a run whose workspace limiter changed the command on at least this share of its frames is
# named in the report: its motion is the envelope's more than its MCA's
SATURATED_SHARE = 0.5


def _frames(r: dict) -> int | None:
    return (r.get("summary") or {}).get("frames")


def _frames_share(n: int | None, total: int | None) -> str:
    if n is None:
        return "—"
    return f"{n} ({100.0 * n / total:.0f} %)" if total else str(n)


def saturation_section(results: list[dict]) -> list[str]:
    """The report's warning about runs the workspace limiter holds on most of their frames
    (none: no section): MCA-against-MCA differences on them measure how each one's command
    overruns the envelope, not how its filters cue."""
    held = []
    for r in results:
        n, total = (r.get("platform") or {}).get("workspace_saturation_frames"), _frames(r)
        if n is not None and total and n >= SATURATED_SHARE * total:
            held.append((r["run"], n, total))
    if not held:
        return []
    lines = [
        "## Runs held by the envelope",
        "",
        f"The workspace limiter changed the command on {100 * SATURATED_SHARE:.0f} % or more of "
        "these runs' frames. Their motion is mostly the envelope's, not their MCA's: compare "
        "them with other MCAs with care. An MCA that asks for less travel on the same flight "
        "(its gains or washout frequencies), or one planned within the envelope (the MPC), is "
        "cued by its filters rather than by the limiter.",
        "",
    ]
    lines += [f"- `{run}`: {_frames_share(n, total)} of {total} frames" for run, n, total in held]
    return lines + [""]


def plot_workspace(c: dict, joints, path: str | Path, run: str) -> Path:
    """Each joint of a run (the platform's `joint_axes`) against its limits, collision frames
    ticked."""
    plt = pyplot()
    fig, axes = plt.subplots(len(joints), 1, figsize=(11, 1.57 * len(joints)), sharex=True)
    for ax, j in zip(axes, joints):
        k = j.scale
        ax.plot(c["t"], c[j.column] * k, lw=0.8)
        ax.axhline(j.lower * k, color="r", lw=0.8)
        ax.axhline(j.upper * k, color="r", lw=0.8)
        ax.set_ylabel(j.label, fontsize=8)
        ax.grid(alpha=0.3)
        if j.band_only:  # e.g. ±350°: show the used band, not the huge range
            lo, hi = np.min(c[j.column] * k), np.max(c[j.column] * k)
            ax.set_ylim(min(lo, -30) - 10, max(hi, 30) + 10)
    col = np.flatnonzero(np.asarray(c["collision"]) > 0)
    for a in axes:
        if len(col):
            a.plot(c["t"][col], np.full(len(col), a.get_ylim()[0]), "|", color="r", ms=6)
    axes[-1].set_xlabel("t [s]")
    fig.suptitle(f"Workspace use, {run} (red: limits; ticks: collision frames)")
    return save_figure(fig, path, dpi=80, margins=WORKSPACE_MARGINS)


def _shade_segments(ax, t, seg, names: bool = False):
    """Each maneuver's span shaded in its colour (the flight path's); with `names`, its name
    written at the top of the span (on the figure's top row, so the shading needs no legend)."""
    seen: dict[str, str] = {}
    for name, a, b in segment_runs(np.asarray(seg)):
        if name != "level":
            ax.axvspan(t[a], t[b - 1], color=colour_of(name, seen), alpha=0.12, lw=0)
            if names:
                ax.text(
                    0.5 * (t[a] + t[b - 1]),
                    1.01,
                    name,
                    transform=ax.get_xaxis_transform(),
                    ha="center",
                    va="bottom",
                    fontsize=7,
                )


def _ok_logs(out: Path, results: list[dict], flight: str | None = None) -> dict[str, Path]:
    """The log of every run (of the flight) that flew to its end, by run name."""
    logs = {}
    for r in results:
        p = out / "runs" / r["run"] / "log.csv"
        if (
            r.get("status") in COMPLETED
            and (flight is None or r["flight"] == flight)
            and p.exists()
        ):
            logs[r["run"]] = p
    return logs


# what a flight's section reads of each run's log
SECTION_COLUMNS = ("t", "segment", "ac_fx", "ac_fy", "ac_fz", "ac_p", "ac_q", "ac_r") + tuple(
    n for ac, sim, *_ in CHANNELS.values() for n in (ac, sim)
)


def flight_section(
    spec,
    out: Path,
    fl: str,
    results: list[dict],
    columns: Mapping[str, Mapping[str, np.ndarray]] | None = None,
) -> dict:
    """What the report needs from a flight's logs: the spectral shares of its MCA inputs and
    its figures, once the flight's runs have all ended (a campaign makes it while other runs
    fly, see `_EarlyReport`).
    `columns`: a run's `SECTION_COLUMNS` by run name, as its worker handed them over (the
    values log.csv holds), read from its log where not given."""
    import functools

    out = Path(out)
    logs = _ok_logs(out, results, fl)
    if not logs:
        return {"shares": None, "figures": []}
    columns = columns or {}
    # each log read once, and only the columns the section draws, unless its run handed them
    read_log = functools.lru_cache(maxsize=None)(
        lambda run: columns[run] if run in columns else read_csv(logs[run], SECTION_COLUMNS)
    )
    run = next(iter(logs))
    c = read_log(run)
    dt = float(np.median(np.diff(c["t"])))
    keys = ("ac_fx", "ac_fy", "ac_fz", "ac_p", "ac_q", "ac_r")
    shares = [high_frequency_share(c[k], dt, 6.0) for k in keys]
    status = {r["run"]: r.get("status") for r in results}
    figures = _flight_figures(spec, out, fl, run, c, logs, read_log, status) if spec.figures else []
    return {"shares": shares, "figures": figures}


def _flight_figures(
    spec, out: Path, fl, run, c, logs, read_log, status: dict
) -> list[tuple[str, str]]:
    plt = pyplot()
    import shutil

    mcas = [mca_label(m) for m in spec.mcas]
    figs = []
    t = c["t"]
    src = out / "runs" / run / "flight_path.png"
    if src.exists():
        shutil.copyfile(src, out / f"flight_path_{fl}.png")
        figs.append((f"Flight path, {fl} (Fig. 3)", f"flight_path_{fl}.png"))
    # perceived motion (Figs 7, 8)
    fig, axes = plt.subplots(3, 2, figsize=(13, 8), sharex=True)
    for k, (ch, (ac, _sim, unit, _thr, scale)) in enumerate(CHANNELS.items()):
        ax = axes[k % 3, k // 3]
        _shade_segments(ax, t, c["segment"], names=k % 3 == 0)
        ax.plot(t, c[ac] * scale, lw=0.8, color="k")
        ax.set_ylabel(f"{CHANNEL_LABELS[ch]} [{unit}]", fontsize=8)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("t [s]")
    axes[-1, 1].set_xlabel("t [s]")
    fig.suptitle(f"Perceived motion in the aircraft, {fl} (vestibular model, Figs 7/8)")
    name = f"perceived_{fl}.png"
    save_figure(fig, out / name, dpi=90, margins=GRID_MARGINS)
    figs.append((f"Perceived motion, {fl}", name))
    # perception error per MCA (Figs 10, 11)
    fig, axes = plt.subplots(3, 2, figsize=(13, 8), sharex=True)
    for m_i, mca in enumerate(mcas):
        rname = f"{fl}__{mca}"
        if rname not in logs:
            continue
        cm = read_log(rname)
        for k, (ch, (ac, sim, unit, thr, scale)) in enumerate(CHANNELS.items()):
            ax = axes[k % 3, k // 3]
            if m_i == 0:
                _shade_segments(ax, cm["t"], cm["segment"], names=k % 3 == 0)
            e = masked_error(cm[ac] * scale, cm[sim] * scale, thr)
            label = mca if status.get(rname) == "ok" else f"{mca} (invalid: {status.get(rname)})"
            ax.plot(cm["t"], e, lw=0.7, label=label, color=f"C{m_i}")
            ax.set_ylabel(f"{CHANNEL_LABELS[ch]} [{unit}]", fontsize=8)
            ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=8)
    fig.suptitle(f"Perception error (masked by the thresholds), {fl} (Figs 10/11)")
    name = f"error_{fl}.png"
    save_figure(fig, out / name, dpi=90, margins=GRID_MARGINS)
    figs.append((f"Perception error, {fl}", name))
    # spectrograms of the MCA inputs (Figs 4, 5)
    from scipy import signal as sps

    dt = float(np.median(np.diff(t)))
    fig, axes = plt.subplots(3, 2, figsize=(13, 8), sharex=True)
    for k, key in enumerate(("ac_fx", "ac_fy", "ac_fz", "ac_p", "ac_q", "ac_r")):
        ax = axes[k % 3, k // 3]
        seg = min(512, len(t))  # short (CI-sized) flights: one window of the whole flight
        f, tt, S = sps.spectrogram(
            c[key] - np.mean(c[key]), fs=1 / dt, nperseg=seg, noverlap=seg * 3 // 4
        )
        ax.pcolormesh(tt + t[0], f, 10 * np.log10(S + 1e-12), shading="auto", cmap="jet")
        ax.set_ylim(0, 15)
        ax.axhline(6.0, color="w", ls="--", lw=0.8)
        for name_, a, _b in segment_runs(np.asarray(c["segment"])):
            if name_ != "level":
                ax.axvline(t[a], color="w", ls=":", lw=0.8)
        ax.set_ylabel(f"{key} f [Hz]", fontsize=8)
    fig.suptitle(f"Spectrograms of the MCA inputs, {fl} (dB; dashed: 6 Hz; Figs 4/5)")
    name = f"spectrogram_{fl}.png"
    save_figure(fig, out / name, dpi=90, margins=GRID_MARGINS)
    figs.append((f"Spectrograms, {fl}", name))
    return figs


def draw_bode(spec, out: Path) -> None:
    """The campaign's Bode figure (Fig. 9), from its presets alone."""
    write_bode(spec.platform, list(spec.mcas), Path(out) / "bode")


def _campaign_figures(spec, out: Path, results, bode_done: bool) -> list[tuple[str, str]]:
    """The figures of the whole campaign: Bode, then each run's workspace use."""
    import shutil

    figs = []
    if not bode_done:
        draw_bode(spec, out)
    figs.append(("Bode plots of the MCA channels (Fig. 9)", "bode/bode.png"))
    # workspace use per run: drawn by the run's worker (in parallel) unless it was not

    logs = _ok_logs(out, results)
    ch = None
    for r in results:
        if r["run"] not in logs:
            continue
        name = f"workspace_{r['run']}.png"
        src = out / "runs" / r["run"] / "workspace.png"
        if src.exists():
            shutil.copyfile(src, out / name)
        else:
            ch = ch or joint_axes(load_platform(spec.platform))
            plot_workspace(read_csv(logs[r["run"]]), ch, out / name, r["run"])
        figs.append((f"Workspace use, {r['run']}", name))
    return figs


BODE_AXES = {
    "translational": "xyz",
    "rotational": ("roll", "pitch", "yaw"),
    "tilt": "xy",
    "rail": "x",
}


def bode_rows(platform: str, mcas: list[str], omega_rps: np.ndarray, dt_s: float | None = None):
    rows = []
    for name in mcas:
        p = load_preset(platform, name)
        if "channel_tfs" not in capabilities(p):
            continue  # e.g. an MPC: a QP, its frequency response is `cosim omct`'s
        for channel, tfs in p.channel_tfs().items():
            for axis, tf in zip(BODE_AXES[channel], tfs):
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


def write_bode(
    platform: str, mcas: list[str], out_dir: str | Path, dt_s: float | None = None
) -> Path:
    """Fig. 9: bode.csv and bode.png of the presets' filters (those that have any)."""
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
    curves: dict[str, list] = {}
    for r in rows:
        curves.setdefault(r[0], []).append(r[1:])
    # an MCA whose filters are another's (a tilt-rate-limited variant) is named, not redrawn
    same = {m: next(o for o in curves if curves[o] == c) for m, c in curves.items()}
    shown = [m for m in curves if same[m] == m]
    skipped = [m for m in mcas if m not in curves]
    title = f"{platform}: {', '.join(shown)}"
    twins = [f"{m} = {o}" for m, o in same.items() if m != o]
    if twins:
        title += f" ({', '.join(twins)}: the same filters)"
    if skipped:  # say so: the figure's legend would otherwise just lack them
        title += f" ({', '.join(skipped)}: an MPC, no transfer function; see cosim omct)"
    plot_bode([r for r in rows if r[0] in shown], out / "bode.png", title=title)
    return out
