"""`cosim omct`: the Objective Motion Cueing Test (ICAO 9625 ed. 3/4) of the whole cueing system.

A sinusoid at each of the twelve OMCT frequencies (0.1 to 15.85 rad/s, each about 1.585 × the
last) drives the cue at the pilot's eye on one axis, through the MCA, the pipeline's delay lines,
the workspace and joint limiters, the IK, the servo and the platform; after SETTLE_PERIODS, the
first harmonic of the simulator's felt motion at the eye over FIT_PERIODS gives gain and phase
against the input. Ten tests: pitch, roll, yaw (rate in, rate out), surge, sway, heave
(specific force in and out), and the cross-couplings pitch→surge and roll→sway (rate in,
specific force out: m/s² per rad/s) and surge→pitch and sway→roll (specific force in, rate out:
rad/s per m/s²). Amplitudes are small (AMPLITUDE) so the system stays inside its workspace and
the test measures its linear response.
"""

from __future__ import annotations

import csv
import io
import math
from pathlib import Path

import numpy as np

from cosim.cueing import build_mca, load_preset
from cosim.delay import DelayLine, transport_pipeline
from cosim.frames import G0_MPS2
from cosim.platforms import build_platform, load_platform
from cosim.recorder import write_atomic
from cosim.report import pyplot, save_figure
from cosim.signals import Cue

OMEGAS_RPS = tuple(round(0.1 * 1.5849**k, 4) for k in range(12))  # 0.1 … 15.85 rad/s
SETTLE_PERIODS = 2.0
FIT_PERIODS = 2.0
MIN_SETTLE_S = 3.0
AMPLITUDE = {"rate_rps": math.radians(2.0), "f_mps2": 0.3}
# input axis → (kind, index, [(test name, output kind, output index), ...])
INPUTS = {
    "pitch": ("rate", 1, [("pitch", "rate", 1), ("pitch->surge", "f", 0)]),
    "roll": ("rate", 0, [("roll", "rate", 0), ("roll->sway", "f", 1)]),
    "yaw": ("rate", 2, [("yaw", "rate", 2)]),
    "surge": ("f", 0, [("surge", "f", 0), ("surge->pitch", "rate", 1)]),
    "sway": ("f", 1, [("sway", "f", 1), ("sway->roll", "rate", 0)]),
    "heave": ("f", 2, [("heave", "f", 2)]),
}
_VIOLATIONS: list[int] = []  # the platform's per-frame limit check, over every run
TESTS = [
    "pitch",
    "roll",
    "yaw",
    "surge",
    "sway",
    "heave",
    "pitch->surge",
    "roll->sway",
    "surge->pitch",
    "sway->roll",
]


def first_harmonic(t: np.ndarray, y: np.ndarray, omega: float) -> tuple[float, float]:
    """Amplitude and phase (rad, against sin ωt) of y's component at ω, by least squares."""
    M = np.stack([np.sin(omega * t), np.cos(omega * t), np.ones_like(t)], axis=1)
    (a, b, _), *_ = np.linalg.lstsq(M, y, rcond=None)
    return float(math.hypot(a, b)), float(math.atan2(b, a))


def _system(platform: str, mca: str, dt: float):

    spec = load_platform(platform)
    p = build_platform(spec, dt, on_collision="continue")
    m = build_mca(load_preset(platform, mca), dt)
    tp = transport_pipeline(spec.pipeline, dt)
    return p, m, DelayLine(tp.cue_frames), DelayLine(tp.command_frames)


def measure(
    platform: str, mca: str, axis: str, omega: float, dt: float = 1 / 120
) -> list[tuple[str, float, float]]:

    kind, idx, outputs = INPUTS[axis]
    p, m, cue_delay, cmd_delay = _system(platform, mca, dt)
    g = np.array([0.0, 0.0, G0_MPS2])
    f0 = -g

    def cue(u: float) -> Cue:
        f, w = f0.copy(), np.zeros(3)
        if kind == "rate":
            w[idx] = u
        else:
            f[idx] += u
        return Cue(f, w, np.zeros(3), g)

    amp = AMPLITUDE["rate_rps"] if kind == "rate" else AMPLITUDE["f_mps2"]
    period = 2 * math.pi / omega
    settle = max(SETTLE_PERIODS * period, MIN_SETTLE_S)
    n = int(math.ceil((settle + FIT_PERIODS * period) / dt))
    c0 = cue(0.0)
    cmd0 = m.reset(c0)
    cue_delay.reset(c0)
    cmd_delay.reset(cmd0)
    p.start_at(cmd0)
    t = np.arange(1, n + 1) * dt
    out = np.zeros((n, 6))
    for k in range(n):
        u = amp * math.sin(omega * (k + 1) * dt)
        fr = p.step(cmd_delay.step(m.step(cue_delay.step(cue(u)))))
        out[k] = np.r_[fr.f_B_mps2, fr.omega_B_rps]
    p.close()
    _VIOLATIONS.append(p.safety_summary()["limit_violations"])
    sel = t >= settle
    res = []
    for name, okind, oidx in outputs:
        col = out[sel, oidx if okind == "f" else 3 + oidx]
        a, ph = first_harmonic(t[sel], col, omega)
        res.append((name, a / amp, math.degrees(ph)))
    return res


def omct(platform: str, mca: str, out_dir: str | Path, omegas=OMEGAS_RPS) -> Path:
    _VIOLATIONS.clear()
    rows = []
    for axis in INPUTS:
        for w in omegas:
            for name, gain, phase in measure(platform, mca, axis, w):
                rows.append((name, w, gain, phase))
    rows.sort(key=lambda r: (TESTS.index(r[0]), r[1]))
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    buf = io.StringIO()
    wr = csv.writer(buf, lineterminator="\n")
    wr.writerow(["test", "omega_rps", "gain", "phase_deg"])
    wr.writerows([(r[0], repr(r[1]), repr(r[2]), repr(r[3])) for r in rows])
    write_atomic(out / "omct.csv", buf.getvalue())
    _plot(rows, out / "omct.png", f"OMCT: {mca} on {platform}")
    import json

    meta = {"platform": platform, "mca": mca, "platform_limit_violations": int(sum(_VIOLATIONS))}
    write_atomic(out / "omct.json", json.dumps(meta, indent=2) + "\n")
    return out


def _plot(rows, path: Path, title: str) -> None:
    plt = pyplot()
    fig, axes = plt.subplots(2, 2, figsize=(13, 8), sharex=True)
    groups = [TESTS[:6], TESTS[6:]]
    for col, names in enumerate(groups):
        for i, name in enumerate(names):
            pts = np.array([(r[1], r[2], r[3]) for r in rows if r[0] == name])
            if not len(pts):
                continue
            axes[0, col].loglog(pts[:, 0], pts[:, 1], "o-", color=f"C{i}", label=name, ms=3)
            phase = np.degrees(np.unwrap(np.radians(pts[:, 2])))  # continuous across ±180°
            axes[1, col].semilogx(pts[:, 0], phase, "o-", color=f"C{i}", label=name, ms=3)
        axes[0, col].set_title("direct tests" if col == 0 else "cross-coupling tests")
        axes[0, col].grid(True, which="both", alpha=0.3)
        axes[1, col].grid(True, which="both", alpha=0.3)
        axes[1, col].set_xlabel("ω [rad/s]")
        axes[0, col].legend(fontsize=8)
    axes[0, 0].set_ylabel("gain")
    axes[1, 0].set_ylabel("phase [deg]")
    fig.suptitle(title)
    save_figure(fig, path, dpi=90)
