"""The washout's translational channel in its two forms, on the F-16's 60° coordinated turn and
on whole fighter flights, on the ideal platform (the commands themselves).

    .venv/bin/python scripts/washout_forms.py [--out DIR]

Prints, per preset and form: the sway held once the roll-in has washed out, the peak false
lateral force at roll-in (simulator − aircraft), and, per flight, the largest and rms commanded
travel per axis with the whole-flight otolith RMSEs.
"""

from __future__ import annotations

import argparse
import dataclasses
from pathlib import Path

import numpy as np

from cosim.cueing import load_preset
from cosim.ideal import ideal_platform
from cosim.jobs.fly import fly
from cosim.metrics import flight_metrics
from cosim.recorder import read_csv
from cosim.run import RunSpec

FORMS = (("body", 0.0), ("inertial", 0.0), ("inertial", 0.5))


def variant(preset: str, frame: str, wb: float):
    p = load_preset("sivor", preset)
    tr = dataclasses.replace(p.translational, frame=frame, wb_rps=(wb, wb, wb))
    return dataclasses.replace(p, translational=tr)


def flight(out: Path, profile: str, duration_s: float | None) -> dict:
    d = out / f"{profile}-{duration_s or 'whole'}"
    if not (d / "log.csv").exists():
        fly(RunSpec("f16", plan="fighter", profile=profile, duration_s=duration_s), d)
    return read_csv(d / "log.csv")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path("runs/washout-forms"))
    args = ap.parse_args()
    turn = flight(args.out, "smooth", 50.0)
    t, roll = turn["t"], turn["roll_deg"]
    t_in = t[np.argmax(np.asarray(turn["segment"]) == "turn180")]
    t_banked = t[np.argmax(roll > 59.0)]
    steady, roll_in = t > t_banked + 10.0, (t >= t_in) & (t < t_banked + 2.0)
    print(f"60° turn: roll-in {t_in:.1f}–{t_banked:.1f} s, steady from {t_banked + 10:.1f} s")
    print("preset    form      wb   held sway [m]  peak false f_y at roll-in [m/s²]")
    for preset in ("baseline", "tuned"):
        for frame, wb in FORMS:
            o, _ = ideal_platform(turn, variant(preset, frame, wb))
            sway = np.abs(o["cmd_y_m"][steady]).max()
            false = np.abs(o["sim_fy"] - o["ac_fy"])[roll_in].max()
            print(f"{preset:9s} {frame:9s} {wb:3.1f}  {sway:13.3f}  {false:.2f}")
    for profile in ("smooth", "aggressive"):
        cols = flight(args.out, profile, None)
        print(f"\n{profile}: max / rms commanded travel x y z [m], whole-flight otolith RMSE")
        for preset in ("baseline", "tuned"):
            for frame, wb in FORMS:
                o, _ = ideal_platform(cols, variant(preset, frame, wb))
                m = {r["channel"]: r for r in flight_metrics(o) if r["segment"] == "whole"}
                mx = [np.abs(o[f"cmd_{a}_m"]).max() for a in "xyz"]
                rms = [np.sqrt(np.mean(o[f"cmd_{a}_m"] ** 2)) for a in "xyz"]
                oto = [m[f"otolith_{a}"]["rmse"] for a in "xyz"]
                print(
                    f"{preset:9s} {frame:9s} {wb:3.1f}  "
                    + " ".join(f"{a:5.2f}/{b:5.2f}" for a, b in zip(mx, rms))
                    + "   "
                    + " ".join(f"{v:5.2f}" for v in oto)
                )


if __name__ == "__main__":
    main()
