"""The published table beside cosim's: its transcription, the floor, and the signal study."""

from pathlib import Path

import numpy as np
import pytest

from cosim.campaign.spec import CampaignSpec, FlightSpec
from cosim.frames import G0_MPS2
from cosim.metrics import CHANNELS, flight_metrics
from cosim.published import (
    READINGS,
    load_reference,
    motionless_platform,
    side_by_side_rows,
    side_by_side_section,
    signal_study,
)

ROOT = Path(__file__).resolve().parent.parent
PAPER_TITLE = "Experimental Evaluation of Classical Washout Filter Configurations"
ROW_LABELS = {
    "Otolith - Ax": "otolith_x",
    "Otolith - Ay": "otolith_y",
    "Otolith - Az": "otolith_z",
    "Semicircular - Ox": "scc_x",
    "Semicircular - Oy": "scc_y",
    "Semicircular - Oz": "scc_z",
}


def _paper_text() -> str | None:
    """The paper's text, where the project sits beside its sources (../shared/seeds)."""
    for p in sorted((ROOT.parent / "shared" / "seeds").glob("*.txt")):
        text = p.read_text(errors="replace")
        if PAPER_TITLE in text:
            return text
    return None


def _printed_table(text: str) -> dict[tuple[str, str, str], list[float]]:
    """Figure 13 as the paper's text prints it: tab-separated rows, decimal commas."""
    out, profile, channel = {}, None, None
    for line in text.splitlines():
        if line.startswith("Condition:"):
            profile = line.split()[1].lower()
        elif line.startswith("Figure 13"):
            profile = None
        elif profile:
            cells = line.split("\t")
            if cells[0] in ROW_LABELS:
                channel = ROW_LABELS[cells[0]]
                out[(profile, channel, "rmse")] = cells[2:]
            elif len(cells) > 2 and cells[1] == "Rxy":
                out[(profile, channel, "rxy")] = cells[2:]
    return {k: [float(c.replace(",", ".")) for c in v] for k, v in out.items()}


def test_the_stored_table_is_the_papers_figure_13_cell_by_cell():
    text = _paper_text()
    if text is None:
        pytest.skip("the paper's text is not beside the project (../shared/seeds)")
    printed = _printed_table(text)
    ref = load_reference()
    assert len(printed) == 2 * 6 * 2 and set(printed) == set(ref.values)
    for k, row in printed.items():
        assert len(row) == 10 and tuple(row) == ref.values[k], k


def test_the_stored_table_is_complete_and_addressed_by_segment_and_mca():
    ref = load_reference()
    assert ref.segments == ("whole", "turn180", "turn360", "loop", "immelmann")
    assert ref.mcas == ("MCA1", "MCA2")
    assert len(ref.values) == 24 and all(len(v) == 10 for v in ref.values.values())
    # three cells read off the printed table by hand
    assert ref.value("aggressive", "scc_x", "rmse", "whole", "MCA2") == 10.398
    assert ref.value("smooth", "otolith_z", "rxy", "immelmann", "MCA2") == 0.330
    assert ref.value("smooth", "scc_x", "rmse", "immelmann", "MCA1") == 17.110
    assert ref.readings["printed"] == {"MCA1": "baseline", "MCA2": "tuned"}


def _log(n=1200, dt=1 / 120, seed=0):
    rng = np.random.default_rng(seed)
    t = np.arange(n) * dt
    cols = {"t": t, "segment": np.array(["level"] * (n // 2) + ["loop"] * (n - n // 2))}
    for side in ("ac", "sim"):
        for a in "xyz":
            base = -G0_MPS2 if a == "z" else 0.0
            cols[f"{side}_f{a}"] = base + np.cumsum(rng.normal(0, 0.05, n))
        for a in "pqr":
            cols[f"{side}_{a}"] = np.cumsum(rng.normal(0, 0.002, n))
    for name in ("roll_deg", "pitch_deg"):
        cols[name] = np.cumsum(rng.normal(0, 0.05, n))
    for name in ("pose_roll_rad", "pose_pitch_rad"):
        cols[name] = np.cumsum(rng.normal(0, 0.001, n))
    return cols


def test_motionless_floor_feels_one_g_and_no_rotation():
    from cosim.perception import vestibular_columns

    cols = _log()
    floor = motionless_platform(cols)
    assert np.all(floor["sim_fz"] == -G0_MPS2) and not np.any(floor["sim_p"])
    # the otolith's DC gain 0.4 on the resting 1 g, canals at rest
    np.testing.assert_allclose(floor["vest_sim_fz"], -0.4 * G0_MPS2, rtol=1e-9)
    assert not np.any(floor["vest_sim_q"])
    # the aircraft side is untouched
    want = vestibular_columns(cols, 1 / 120)["vest_ac_fx"]
    np.testing.assert_allclose(floor["vest_ac_fx"], want, rtol=1e-9, atol=1e-12)


def test_signal_study_readings_follow_from_their_definitions():
    from cosim.perception import vestibular_columns

    cols = _log()
    cols.update(vestibular_columns(cols, 1 / 120))
    study = signal_study(cols)
    assert set(study) == set(READINGS)
    ours = {m["channel"]: m for m in flight_metrics(cols) if m["segment"] == "whole"}
    for c in ("otolith_x", "otolith_y", "otolith_z"):
        assert study["cosim"][c]["rmse"] == pytest.approx(ours[c]["rmse"], rel=1e-12)
        # the otolith is linear: in g with the threshold in g, the RMSE is cosim's over g0
        assert study["g"][c]["rmse"] == pytest.approx(ours[c]["rmse"] / G0_MPS2, rel=1e-9)
        # a term common to both sides cancels in the error, not in the correlation
        assert study["no 1 g term"][c]["rmse"] == pytest.approx(ours[c]["rmse"], rel=1e-9)
    assert study["no 1 g term"]["otolith_z"]["rxy"] < study["cosim"]["otolith_z"]["rxy"] - 0.1


def test_side_by_side_rows_pair_each_published_cell_with_each_reading_flown():
    ref = load_reference()
    spec = CampaignSpec(
        name="x",
        flights=(FlightSpec("f16", "fighter", "smooth"), FlightSpec("f16", "checkout", "smooth")),
        mcas=("baseline", "tuned-tiltlimit"),
    )
    metrics = [
        {"segment": s, "channel": c, "unit": CHANNELS[c][2], "rmse": 2.0, "rxy": 0.5}
        for s in ref.segments
        for c in CHANNELS
    ]
    results = [
        {"flight": "f16-fighter-smooth", "mca": m, "status": "ok", "metrics": metrics}
        for m in spec.mcas
    ]
    rows = side_by_side_rows(spec, results, ref)
    # the checkout flight is not the paper's plan; baseline is MCA1 printed, tuned-tiltlimit
    # MCA2 with the tilt limit: 5 segments × 6 channels × 2 metrics, one reading each
    assert len(rows) == 2 * 5 * 6 * 2
    assert {(r["published_mca"], r["reading"], r["mca"]) for r in rows} == {
        ("MCA1", "printed", "baseline"),
        ("MCA2", "tilt 3 deg/s", "tuned-tiltlimit"),
    }
    r = next(
        r
        for r in rows
        if (r["segment"], r["channel"], r["metric"], r["published_mca"])
        == ("whole", "scc_x", "rmse", "MCA2")
    )
    assert r["published"] == 6.662 and r["ratio"] == pytest.approx(2.0 / 6.662)
    assert r["delta"] == pytest.approx(2.0 - 6.662)
    rx = next(
        r
        for r in rows
        if (r["segment"], r["channel"], r["metric"], r["published_mca"])
        == ("whole", "otolith_y", "rxy", "MCA1")
    )
    # a ratio to a published correlation of 0.039 would read as "12.8 times": only Δ is given
    assert rx["ratio"] is None and rx["delta"] == pytest.approx(0.5 - 0.039)
    assert r["floor"] is None and r["ideal"] is None  # not computed for these results
    # a flight cut short of its plan's end is said to be another flight in every row
    assert not any("cut at" in r["note"] for r in rows)
    flown = [{**r, "summary": {"plan_completed": True, "duration_s": 160.0}} for r in results]
    assert not any("cut at" in r["note"] for r in side_by_side_rows(spec, flown, ref))
    cut = [{**r, "summary": {"plan_completed": False, "duration_s": 6.0}} for r in results]
    notes = [r["note"] for r in side_by_side_rows(spec, cut, ref)]
    assert notes and all(n.startswith("cut at 6 s, before the plan's end") for n in notes)
    # the report's line above the table: only for the runs the table shows
    labels = {c: c for c in CHANNELS}
    other = {"flight": "f16-checkout-smooth", "mca": "baseline", "status": "ok"}
    other |= {"metrics": metrics, "summary": {"plan_completed": False, "duration_s": 6.0}}
    banner = "**The flights were cut at 6 s"
    assert not any(banner in ln for ln in side_by_side_section(spec, [*flown, other], labels))
    assert any(banner in ln for ln in side_by_side_section(spec, cut, labels))
