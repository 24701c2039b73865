"""Campaigns: short versions of both shipped specs, executors, resume, failures."""

import csv
import importlib.util
import io
import json
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from cosim.config import ConfigError
from cosim.jobs.campaign import load_spec, run_campaign
from cosim.metrics import flight_metrics
from cosim.recorder import read_csv
from tests.conftest import ROOT, shared_once

CAMPAIGNS = ROOT / "data" / "campaigns"
GOLDEN = ROOT / "tests" / "data" / "golden"


def _cpu() -> tuple[str, str]:
    """The CPU model and vector extensions: BLAS picks its kernels by them, and with them the
    last bits of a result."""
    model, flags = "unknown", ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name") and model == "unknown":
                model = line.split(":", 1)[1].strip()
            if line.startswith("flags") and not flags:
                ext = (
                    f for f in line.split(":", 1)[1].split() if f.startswith(("avx", "fma", "sse4"))
                )
                flags = " ".join(sorted(ext))
    except OSError:
        pass
    return model, flags


# The MPC solves its QP to OSQP's tolerance: a last-bit difference in its inputs (another CPU's
# BLAS kernels) changes its iterates, and over minutes of flight the trajectory drifts. Whole
# default campaign, AMD EPYC against an Intel Xeon copy: 1.9 % (aggressive), 0.38 % (smooth);
# every washout run within 3e-11.
MPC_ACROSS_CPUS_REL = 0.05


def assert_golden(metrics: Path, name: str) -> None:
    """metrics.csv against the stored copy: byte for byte on the numeric stack and CPU model it
    was made with (versions.json; a refactor must not change a result); elsewhere,
    where the last bits of floating point may differ, every number to 1e-9 relative (the MPC's
    to MPC_ACROSS_CPUS_REL)."""
    from importlib.metadata import version

    gold = (GOLDEN / name).read_text()
    new = metrics.read_text()
    stack = json.loads((GOLDEN / "versions.json").read_text())
    hw = ("python", "machine", "cpu", "cpu_flags")
    same = _cpu() == (stack["cpu"], stack["cpu_flags"]) and all(
        version(p) == v for p, v in stack.items() if p not in hw
    )
    if same:
        assert new == gold, f"{metrics} differs from {GOLDEN / name}"
        return
    g_rows, n_rows = gold.splitlines(), new.splitlines()
    assert len(g_rows) == len(n_rows) and g_rows[0] == n_rows[0]
    for a, b in zip(g_rows[1:], n_rows[1:]):
        fa, fb = a.split(","), b.split(",")
        assert fa[:5] == fb[:5]
        rel = MPC_ACROSS_CPUS_REL if fa[1].startswith("mpc") else 1e-9
        for x, y in zip(fa[5:], fb[5:]):
            assert float(y) == pytest.approx(float(x), rel=rel, abs=1e-12, nan_ok=True), (a, b)


def short_spec(
    tmp_path: Path, name: str, duration_s: float, figures: bool = False, mcas=None
) -> Path:
    """The shipped spec, capped in duration (and to some of its MCAs): the CI-sized version of
    the same campaign."""
    data = yaml.safe_load((CAMPAIGNS / f"{name}.yaml").read_text())
    data["duration_s"] = duration_s
    data["figures"] = figures
    if mcas is not None:
        data["mcas"] = mcas
    p = tmp_path / f"{name}-short.yaml"
    p.write_text(yaml.safe_dump(data))
    return p


def _fly_fighter_short(d: Path):
    spec = short_spec(d, "fighter-washout", 15.0, figures=True)
    return spec, run_campaign(spec, d / "out", workers=2, show_progress=False)


@pytest.fixture(scope="session")
def fighter_short(tmp_path_factory):
    """The default campaign capped at 15 s, flown once for every test (and xdist worker) that
    reads it; a test that writes makes its own copy."""
    return shared_once(tmp_path_factory, "fighter-short", _fly_fighter_short)


def test_short_fighter_campaign_writes_metrics_report_and_figures(fighter_short):
    _, res = fighter_short
    out = res.out
    assert not res.failed
    for r in res.results:  # every MCA (the MPC and the tilt-limited washouts included)
        assert r["platform"]["limit_violations"] == 0, r["run"]
    lines = (out / "metrics.csv").read_text().splitlines()
    assert lines[0] == "flight,mca,segment,channel,unit,rmse,rxy"
    rows = [ln.split(",") for ln in lines[1:]]
    assert {r[0] for r in rows} == {"f16-fighter-smooth", "f16-fighter-aggressive"}
    assert {r[1] for r in rows} == {
        "baseline",
        "tuned",
        "baseline-tiltlimit",
        "tuned-tiltlimit",
        "mpc",
    }
    assert {r[3] for r in rows} == {
        "otolith_x",
        "otolith_y",
        "otolith_z",
        "scc_x",
        "scc_y",
        "scc_z",
    }
    assert {r[2] for r in rows} == {"whole", "turn180"}  # 15 s: level, then into the first turn
    report = (out / "report.md").read_text()
    assert (
        "| Pilot vestibular output | Metric | whole baseline | whole tuned | "
        "whole baseline-tiltlimit | whole tuned-tiltlimit | whole mpc | turn180 baseline" in report
    )
    assert "## Collision review" in report and "f16-fighter-aggressive__tuned" in report
    # each run beside the same MCA on an ideal platform, whole flight, every channel
    assert "## Ideal platform beside the real one" in report
    for r in res.results:
        whole = {m["channel"] for m in r["ideal_metrics"] if m["segment"] == "whole"}
        assert whole == {m["channel"] for m in r["metrics"] if m["segment"] == "whole"}
    for fig in (
        "perceived_f16-fighter-smooth.png",
        "error_f16-fighter-aggressive.png",
        "bode/bode.png",
        "spectrogram_f16-fighter-smooth.png",
        "workspace_f16-fighter-smooth__tuned.png",
    ):
        assert (out / fig).read_bytes()[:4] == b"\x89PNG", fig
    for r in res.results:  # each run's own figures, with `figures: true`
        for fig in ("flight_path.png", "workspace.png", "least_clearance.png"):
            assert (out / "runs" / r["run"] / fig).read_bytes()[:4] == b"\x89PNG", fig


def test_the_report_names_the_runs_the_envelope_holds(fighter_short, monkeypatch):
    """The collision review gives each run's saturated frames with their share of the flight;
    a run held on SATURATED_SHARE of its frames or more is named in its own section. In the
    15 s flights no run reaches half; at 30 %, the four aggressive washouts (591-594 of 1 800
    frames) are named, and neither the MPC (17) nor any smooth run (434 at most)."""
    from cosim import report

    _, res = fighter_short
    text = (res.out / "report.md").read_text()
    for r in res.results:
        n, total = r["platform"]["workspace_saturation_frames"], r["summary"]["frames"]
        assert f"| {n} ({round(100 * n / total)} %) |" in text, r["run"]
    assert (
        "## Runs held by the envelope" not in text and report.saturation_section(res.results) == []
    )
    monkeypatch.setattr(report, "SATURATED_SHARE", 0.3)
    named = {
        ln.split("`")[1] for ln in report.saturation_section(res.results) if ln.startswith("- ")
    }
    aggressive = "f16-fighter-aggressive__"
    assert named == {
        aggressive + m for m in ("baseline", "tuned", "baseline-tiltlimit", "tuned-tiltlimit")
    }


def test_short_campaign_sets_the_published_table_beside_each_reading(fighter_short):
    """side_by_side.csv: every whole-flight cell of the paper's Figure 13 for MCA1 and MCA2,
    beside the same cell of metrics.csv for each reading flown (printed, 3 °/s), with the floor
    and the ideal platform; the report shows the section and the signal-definition appendix."""
    from cosim.published import SIDE_BY_SIDE_FIELDS, load_reference

    _, res = fighter_short
    ref = load_reference()
    rows = list(csv.DictReader((res.out / "side_by_side.csv").open()))
    assert tuple(rows[0]) == SIDE_BY_SIDE_FIELDS
    ours = {
        (r["flight"], r["mca"], r["segment"], r["channel"]): r
        for r in csv.DictReader((res.out / "metrics.csv").open())
    }
    whole = [r for r in rows if r["segment"] == "whole"]
    # 2 flights × 6 channels × 2 metrics × 2 published MCAs × 2 readings
    assert len(whole) == 2 * 6 * 2 * 2 * 2
    # three cells as the paper prints them, and its MCAs as each reading flies them
    pinned = {
        ("smooth", "otolith_x", "rmse", "MCA1"): 3.576,
        ("smooth", "otolith_x", "rmse", "MCA2"): 3.179,
        ("aggressive", "scc_x", "rmse", "MCA2"): 10.398,
    }
    readings = {
        "printed": {"MCA1": "baseline", "MCA2": "tuned"},
        "tilt 3 deg/s": {"MCA1": "baseline-tiltlimit", "MCA2": "tuned-tiltlimit"},
    }
    seen = set()
    for r in whole:
        profile = r["flight"].rsplit("-", 1)[1]
        pub = ref.value(profile, r["channel"], r["metric"], "whole", r["published_mca"])
        assert float(r["published"]) == pub
        key = (profile, r["channel"], r["metric"], r["published_mca"])
        if key in pinned:
            assert float(r["published"]) == pinned[key]
            seen.add(key)
        assert r["mca"] == readings[r["reading"]][r["published_mca"]]
        mine = ours[(r["flight"], r["mca"], "whole", r["channel"])][r["metric"]]
        assert float(r["cosim"]) == float(mine)
        assert r["floor"] != "" and r["ideal"] != ""
        assert float(r["delta"]) == pytest.approx(float(mine) - pub, rel=1e-12, abs=1e-15)
        if r["metric"] == "rmse":
            assert float(r["ratio"]) == pytest.approx(float(mine) / pub, rel=1e-12)
        else:
            assert r["ratio"] == ""
    assert seen == set(pinned)
    # flown 15 s of each plan: every row and the report say it is not the paper's flight
    assert all(r["note"].startswith("cut at 15 s, before the plan's end") for r in rows)
    report = (res.out / "report.md").read_text()
    assert "**The flights were cut at 15 s (the campaign's `duration_s`)" in report
    assert "## Beside the published results" in report
    assert "## Appendix: signal definitions" in report


def test_short_default_campaign_reproduces_its_stored_metrics(fighter_short):
    _, res = fighter_short
    assert_golden(res.out / "metrics.csv", "fighter-washout-15s.metrics.csv")


def test_report_made_while_runs_fly_equals_the_one_made_at_the_end(fighter_short, tmp_path):
    """The campaign makes each flight's section (from the columns its runs' workers hand over,
    its figures drawn) and the Bode figure while the last runs fly: the report and figures are
    those made at the end from the logs."""
    from cosim.campaign.spec import load_spec, plan_jobs, submission_order
    from cosim.report import campaign_report

    spec_path, res = fighter_short
    out = tmp_path / "out"  # a copy: the shared campaign is read by other tests meanwhile
    shutil.copytree(res.out, out)
    figs = ["perceived_f16-fighter-smooth.png", "error_f16-fighter-aggressive.png"]
    early = [(out / "report.md").read_text()] + [(out / f).read_bytes() for f in figs]
    spec = load_spec(spec_path)
    campaign_report(spec, out, res.results)  # no section made before: all of it now
    late = [(out / "report.md").read_text()] + [(out / f).read_bytes() for f in figs]
    assert early == late
    # the MPC runs, the longest, first; then each flight's others together, in the spec's order
    order = [j.name for j in submission_order(spec, plan_jobs(spec, out))]
    flights, mcas = ["f16-fighter-smooth", "f16-fighter-aggressive"], spec.mcas[:-1]
    assert spec.mcas[-1] == "mpc"
    assert order == [f"{f}__mpc" for f in flights] + [f"{f}__{m}" for f in flights for m in mcas]


def test_a_resume_with_nothing_left_to_fly_starts_no_forkserver(
    fighter_short, tmp_path, monkeypatch
):
    """A campaign starts its pool's forkserver before checking its spec, so its imports run
    meanwhile; not for a folder that already holds results, which may need no pool at all."""
    from cosim.jobs import campaign

    started: list[bool] = []
    monkeypatch.setattr(campaign, "_start_forkserver", lambda: started.append(True))
    spec_path, res = fighter_short
    out = tmp_path / "out"  # a copy: the shared campaign is read by other tests meanwhile
    shutil.copytree(res.out, out)
    again = run_campaign(spec_path, out, workers=2, show_progress=False)
    assert again.skipped == len(again.results) == len(res.results)
    assert started == []


def test_sections_past_the_columns_budget_read_their_logs(tmp_path, monkeypatch):
    """The campaign's process keeps the runs' section columns up to SECTION_COLUMNS_MAX_B; past
    it a section reads the rest from the logs. With room for about one run's, sections made
    from a mix of both give the report and figures of the one made from the logs alone."""
    from cosim.jobs import campaign
    from cosim.report import campaign_report

    handed: list[tuple[int, int]] = []
    section = campaign.flight_section

    def spy(spec, out, fl, runs, columns=None):
        handed.append((len(columns or {}), len(runs)))
        return section(spec, out, fl, runs, columns)

    monkeypatch.setattr(campaign, "flight_section", spy)
    monkeypatch.setattr(campaign, "SECTION_COLUMNS_MAX_B", 400_000)  # a 15 s run's: 0.3 MB
    path = short_spec(tmp_path, "fighter-washout", 15.0, figures=True, mcas=["baseline", "tuned"])
    res = run_campaign(path, tmp_path / "out", workers=1, show_progress=False)
    assert handed == [(1, 2), (1, 2)]  # each flight: one run's columns kept, one run's log read
    figs = ["perceived_f16-fighter-smooth.png", "error_f16-fighter-aggressive.png"]
    early = [(res.out / "report.md").read_text()] + [(res.out / f).read_bytes() for f in figs]
    campaign_report(load_spec(path), res.out, res.results)
    late = [(res.out / "report.md").read_text()] + [(res.out / f).read_bytes() for f in figs]
    assert early == late


def test_metrics_csv_holds_each_logs_metrics_exactly(fighter_short):
    _, res = fighter_short
    lines = (res.out / "metrics.csv").read_text().splitlines()[1:]
    for r in res.results:
        cols = read_csv(res.out / "runs" / r["run"] / "log.csv")
        want = flight_metrics(cols)
        got = [ln.split(",") for ln in lines if ln.startswith(f"{r['flight']},{r['mca']},")]
        assert len(got) == len(want)
        for g, w in zip(got, want):
            assert (g[2], g[3]) == (w["segment"], w["channel"])
            assert float(g[5]) == w["rmse"] and float(g[6]) == w["rxy"]


def test_log_has_every_design_column(fighter_short):
    _, res = fighter_short
    header = (
        (res.out / "runs" / res.results[0]["run"] / "log.csv")
        .read_text()
        .splitlines()[0]
        .split(",")
    )
    design = (
        "t, segment, ac_fx, ac_fy, ac_fz, ac_p, ac_q, ac_r, "
        "sim_fx, sim_fy, sim_fz, sim_p, sim_q, sim_r, "
        "vest_ac_fx, vest_ac_fy, vest_ac_fz, vest_ac_p, vest_ac_q, vest_ac_r, "
        "vest_sim_fx, vest_sim_fy, vest_sim_fz, vest_sim_p, vest_sim_q, vest_sim_r, "
        "alt_m, heading_deg, pitch_deg, roll_deg, nz_g, rail_m, collision, clearance_m"
    ).split(", ")
    assert header[: len(design)] == design


def test_summary_has_the_safety_and_provenance_fields(fighter_short):
    _, res = fighter_short
    s = json.loads((res.out / "runs" / res.results[0]["run"] / "summary.json").read_text())
    for key in (
        "aircraft",
        "flight",
        "mca",
        "platform",
        "seed",
        "duration_s",
        "frames",
        "collisions",
        "min_clearance_m",
        "workspace_saturation",
        "versions",
        "config_hash",
    ):
        assert key in s, key
    assert (
        s["mca"] == "baseline" and s["platform"] == "sivor" and s["flight"]["profile"] == "smooth"
    )
    assert s["platform_detail"]["park_to_neutral"]["peak_speed_ratio"] <= 1.0


@pytest.mark.slow
def test_same_metrics_with_one_worker_and_resume_skips_every_run(fighter_short, tmp_path):
    spec, res = fighter_short
    one = run_campaign(spec, tmp_path / "one", workers=1, show_progress=False)
    assert (one.out / "metrics.csv").read_bytes() == (res.out / "metrics.csv").read_bytes()
    again = run_campaign(spec, tmp_path / "one", workers=1, show_progress=False)
    assert again.skipped == 10  # 2 flights × 5 MCAs
    assert (again.out / "metrics.csv").read_bytes() == (res.out / "metrics.csv").read_bytes()


def _rows_of(metrics_csv: Path, mcas: set[str], flights: set[str] | None = None) -> list[str]:
    lines = metrics_csv.read_text().splitlines()
    rows = [ln for ln in lines[1:] if ln.split(",")[1] in mcas]
    return [lines[0]] + [ln for ln in rows if flights is None or ln.split(",")[0] in flights]


def test_one_worker_flies_a_subset_to_the_same_rows_and_resume_skips_it(fighter_short, tmp_path):
    """The short version of the test above: two of the campaign's MCAs (a washout and the MPC)
    on its aggressive flight, on one worker, in a campaign of their own, give metrics.csv rows
    byte-identical to the whole campaign's on two workers; flown again, every run is skipped."""
    _, res = fighter_short
    mcas, flights = ["tuned-tiltlimit", "mpc"], {"f16-fighter-aggressive"}
    data = yaml.safe_load((CAMPAIGNS / "fighter-washout.yaml").read_text())
    data.update(duration_s=15.0, figures=False, mcas=mcas)
    data["flights"] = [f for f in data["flights"] if f["profile"] == "aggressive"]
    spec = tmp_path / "subset.yaml"
    spec.write_text(yaml.safe_dump(data))
    want = _rows_of(res.out / "metrics.csv", set(mcas), flights)
    one = run_campaign(spec, tmp_path / "one", workers=1, show_progress=False)
    assert _rows_of(one.out / "metrics.csv", set(mcas)) == want and len(want) > 1
    again = run_campaign(spec, tmp_path / "one", workers=1, show_progress=False)
    assert again.skipped == 2  # 1 flight × 2 MCAs
    assert _rows_of(again.out / "metrics.csv", set(mcas)) == want


@pytest.mark.ray
def test_ray_executor_gives_the_same_metrics(fighter_short, tmp_path):
    pytest.importorskip("ray")
    spec, res = fighter_short
    out = run_campaign(spec, tmp_path / "ray", executor="ray", show_progress=False)
    assert not out.failed
    assert (out.out / "metrics.csv").read_bytes() == (res.out / "metrics.csv").read_bytes()


def test_a_local_ray_instance_starts_only_with_token_authentication(
    cosim_cli, monkeypatch, tmp_path
):
    from cosim.jobs.campaign import check_local_ray_auth

    check_local_ray_auth("2.61.0", None)  # Ray's default for a local instance is a token
    check_local_ray_auth("2.59.0", "token")
    for version, mode in (("2.58.1", None), ("2.9.3", "token"), ("2.61.0", "disabled")):
        with pytest.raises(ConfigError, match="--executor ray: .*every interface"):
            check_local_ray_auth(version, mode)
    # from the command line: refused before anything is flown or written; without Ray
    # installed (it is an optional extra) the line says how to install it
    monkeypatch.setenv("RAY_AUTH_MODE", "disabled")
    from cosim.jobs.campaign import check_executor

    have_ray = importlib.util.find_spec("ray") is not None
    why = "RAY_AUTH_MODE=disabled" if have_ray else r"ray is not installed \(pip install"
    with pytest.raises(ConfigError, match=why):
        check_executor("ray", "local")  # ray.init("local") starts an instance too
    check_executor("ray", "ray://cluster:10001")  # a cluster of the user's: theirs to secure
    check_executor("process", None)
    code, out, err = cosim_cli("campaign", "checkout", "--executor", "ray", "--out", "o")
    assert code == 2 and err.count("\n") == 1, err
    assert re.search(why, err) and "Traceback" not in err
    assert not (tmp_path / "o").exists()


def test_a_failing_run_is_recorded_and_the_others_complete(tmp_path, monkeypatch):
    from cosim.cueing import washout

    spec = short_spec(tmp_path, "fighter-washout", 4.0, mcas=["baseline", "tuned"])
    real = washout.ClassicalWashout.step
    calls = {"n": 0}

    def flaky(self, cue):
        if self.p.name == "tuned":
            calls["n"] += 1
            if calls["n"] > 300:
                raise RuntimeError("MCA blew up")
        return real(self, cue)

    monkeypatch.setattr(washout.ClassicalWashout, "step", flaky)
    res = run_campaign(spec, tmp_path / "out", workers=1, show_progress=False)
    failed = {r["run"] for r in res.failed}
    assert failed == {"f16-fighter-smooth__tuned", "f16-fighter-aggressive__tuned"}
    assert all("MCA blew up" in r["error"] for r in res.failed)
    # the failed run's partial log is kept; the good runs are complete
    part = read_csv(res.out / "runs" / "f16-fighter-smooth__tuned" / "log.csv")
    assert 250 < len(part["t"]) < 4 * 120
    good = read_csv(res.out / "runs" / "f16-fighter-smooth__baseline" / "log.csv")
    assert len(good["t"]) == 4 * 120
    assert "## Failed runs" in (res.out / "report.md").read_text()
    # fixed, the rerun resumes: only the failed runs fly again
    monkeypatch.setattr(washout.ClassicalWashout, "step", real)
    again = run_campaign(spec, tmp_path / "out", workers=1, show_progress=False)
    assert not again.failed and again.skipped == 2


@pytest.mark.parametrize("flights", [1, pytest.param(2, marks=pytest.mark.slow)])
def test_short_transport_threshold_campaign_reports_onsets(tmp_path, flights):
    """Kabanyachyi & Hrytsan's experiment on the arm, 40 s: the business jet (the quick tier),
    and the transport too."""
    data = yaml.safe_load((CAMPAIGNS / "transport-threshold.yaml").read_text())
    data.update(duration_s=40.0, figures=False, flights=data["flights"][:flights])
    spec = tmp_path / "transport-threshold-short.yaml"
    spec.write_text(yaml.safe_dump(data))
    res = run_campaign(spec, tmp_path / "out", workers=2, show_progress=False)
    assert not res.failed
    report = (res.out / "report.md").read_text()
    assert "## Perception onsets per degree of freedom (Kabanyachyi & Hrytsan)" in report
    for r in res.results:
        assert set(r["onsets"]) == {"longitudinal", "vertical", "lateral", "roll", "yaw"}
    # the turn's roll-in is perceived in the aircraft in the first 40 s
    assert any(r["onsets"]["roll"]["aircraft_onsets"] > 0 for r in res.results)


def test_short_transport_ffs_campaign_on_the_hexapod(tmp_path):
    """Kabanyachyi & Hrytsan's experiment on the full flight simulator's hexapod, CI-sized: both
    MCAs valid (no collision, no limit broken), leg lengths in the log, the onset table with its
    150 ms column."""
    data = yaml.safe_load((CAMPAIGNS / "transport-ffs.yaml").read_text())
    data.update(duration_s=20.0, figures=False, flights=data["flights"][:1])
    spec = tmp_path / "transport-ffs-short.yaml"
    spec.write_text(yaml.safe_dump(data))
    res = run_campaign(spec, tmp_path / "out", workers=2, show_progress=False)
    assert not res.failed and len(res.results) == 2
    for r in res.results:
        assert r["status"] == "ok", r
        assert set(r["onsets"]) == {"longitudinal", "vertical", "lateral", "roll", "yaw"}
        run = res.out / "runs" / r["run"]
        detail = json.loads((run / "summary.json").read_text())["platform_detail"]
        assert detail["collisions"] == 0 and detail["limit_violations"] == 0
        log = read_csv(run / "log.csv")
        legs = np.array([log[f"q_leg{i}_m"] for i in range(1, 7)])
        assert legs.min() >= 2.2 - 1e-9 and legs.max() <= 2.2 + 1.524 + 1e-9
    report = (res.out / "report.md").read_text()
    assert "| median delay [ms] | max delay [ms] | within 150 ms |" in report


@pytest.mark.parametrize(
    "edit,needle",
    [
        ({"mcas": ["baseline", "wild"]}, r"mcas\[1\]: .*no MCA preset 'wild'"),
        (
            {"flights": [{"aircraft": "global5000", "plan": "fighter", "profile": "smooth"}]},
            r"flights\[0\]: .*'loop' is not allowed",
        ),
        (
            {
                "flights": [
                    {"aircraft": "f16", "plan": "fighter", "profile": "smooth", "name": "../evil"}
                ]
            },
            "cannot name a run folder",
        ),
        *(
            (
                {"flights": [{"aircraft": "f16", "plan": "fighter", "profile": "s", "name": n}]},
                "cannot name a run folder: allowed up to 100 letters",
            )
            for n in ("x" * 300, "a\x00b", "two\nlines", "a|b", ".hidden", "sp ace")
        ),
        ({"name": "two\nlines"}, "name: 'two\\\\nlines' is not a campaign name"),
        ({"name": "a|b"}, "is not a campaign name"),
        ({"duration_s": 1e-9}, r"duration_s: 1e-09 s records fewer than 2 rows at 120 Hz"),
        ({"mcas": []}, "mcas: a campaign needs at least one MCA"),
        ({"colour": "red"}, "colour: unknown key"),
        # runs/<flight>__<mca>: flight a__b with MCA c and flight a with MCA b__c would collide
        (
            {
                "flights": [
                    {"aircraft": "f16", "plan": "fighter", "profile": "smooth", "name": "a__b"}
                ]
            },
            "'a__b': '__' separates the flight from the MCA",
        ),
    ],
)
def test_bad_specs_are_one_line_errors_naming_file_and_key(tmp_path, edit, needle):
    data = yaml.safe_load((CAMPAIGNS / "fighter-washout.yaml").read_text())
    data.update(edit)
    p = tmp_path / "bad.yaml"
    p.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError, match=needle) as e:
        load_spec(p)
    assert "bad.yaml" in str(e.value) and "\n" not in str(e.value)


def test_progress_into_a_log_is_a_line_per_finished_run(tmp_path, cosim_main):
    spec = short_spec(tmp_path, "checkout", 2.0)
    code, out, err = cosim_main("campaign", str(spec), "--out", "o", "--workers", "1")
    assert code == 0, err
    assert "\r" not in err and "run/s" not in err  # no bar redrawn into the log
    assert "[1/1] f16-checkout-smooth__baseline: ok" in err.splitlines()
    code, out, err = cosim_main("campaign", str(spec), "--out", "o", "--workers", "1")
    assert code == 0 and err.splitlines()[0] == "1/1 runs already done", err


def test_campaign_cli_prints_where_the_report_is(tmp_path, cosim_main):
    spec = short_spec(tmp_path, "fighter-washout", 3.0, mcas=["baseline"])
    code, out, err = cosim_main("campaign", str(spec), "--out", "o", "--workers", "1", "--quiet")
    assert code == 0, err
    assert "report" in out and str(Path("o") / "report.md") in out
    assert out.startswith("2 runs (0 already done, 0 failed, 0 invalid): ")
    assert "2 runs (2 flights × 1 MCA) on platform" in (tmp_path / "o" / "report.md").read_text()
    shutil.rmtree(tmp_path / "o")


@pytest.mark.slow
def test_full_fighter_campaign_holds_the_whole_figure_13_table_and_the_mpc_wins(tmp_path):
    """The default campaign, whole: every row of the table, and the MPC's bar: its
    whole-flight masked RMSE below both washouts' on at least four of the six vestibular
    channels, on each flight, with no collision and no joint beyond its limits."""
    res = run_campaign(CAMPAIGNS / "fighter-washout.yaml", tmp_path / "out", show_progress=False)
    assert_golden(res.out / "metrics.csv", "fighter-washout.metrics.csv")
    rows = list(csv.DictReader((res.out / "metrics.csv").open()))
    # 2 flights × 5 MCAs × (whole + 4 maneuvers) × 6 channels
    assert len(rows) == 2 * 5 * 5 * 6
    assert np.all(np.isfinite([float(r["rmse"]) for r in rows]))
    whole = {
        (r["flight"], r["mca"], r["channel"]): float(r["rmse"])
        for r in rows
        if r["segment"] == "whole"
    }
    for flight in ("f16-fighter-smooth", "f16-fighter-aggressive"):
        chans = {c for f, _, c in whole if f == flight}
        wins = [
            c
            for c in chans
            if whole[(flight, "mpc", c)]
            < min(whole[(flight, "baseline", c)], whole[(flight, "tuned", c)])
        ]
        assert len(wins) >= 4, (flight, sorted(chans - set(wins)))
        summ = json.loads((res.out / "runs" / f"{flight}__mpc" / "summary.json").read_text())
        detail = summ["platform_detail"]
        assert summ["collisions"] == 0 and detail["collision_frames"] == 0, detail
        assert detail["limit_violations"] == 0, detail
    # every run inside the motion envelope: no collision, no joint past a limit, the pose on
    # the limited command on every frame (the servo's lag aside), the wrist 10° off its
    # singularity, and no joint sweeping 180° or more in 5 s (a wrist chasing another copy of
    # itself sweeps 360°; A4 and A6 turning against each other near A5 = 0 reached 247°)
    status = {r["run"]: r["status"] for r in res.results}
    assert set(status.values()) == {"ok"}, status
    # the tuned washout asks for more travel than the envelope has: the report says so
    held = (res.out / "report.md").read_text().split("## Runs held by the envelope")[1]
    held = held.split("\n## ")[0]
    for flight in ("f16-fighter-smooth", "f16-fighter-aggressive"):
        assert f"`{flight}__tuned`" in held and f"`{flight}__mpc`" not in held, held
    for r in res.results:
        detail = r["platform"]
        assert detail["collision_frames"] == 0 and detail["limit_violations"] == 0, r["run"]
        assert detail["seconds_lost_s"] == 0.0, r["run"]
        assert detail["tracking_frames"] == 0, r["run"]
        assert detail["min_clearance_m"] >= 0.2 - 1e-3, r["run"]
        log = read_csv(res.out / "runs" / r["run"] / "log.csv")
        q = np.stack([log[c] for c in log if c.startswith("q_a")], axis=1)
        w = 5 * 120
        sweep = max(np.abs(q[k + w] - q[k]).max() for k in range(0, len(q) - w, 60))
        assert np.degrees(sweep) < 180.0, (r["run"], np.degrees(sweep))
        assert np.degrees(np.abs(log["q_a5_rad"]).min()) >= 10.0 - 1e-6, r["run"]
        # the pilot's yaw rate felt in phase with the aircraft's on every run; on the
        # aggressive flight the real platform costs the washouts at most 2.2 (baseline) and
        # 3.0 °/s (tuned) of canal-z RMSE over the same MCA on the ideal platform
        real = {(m["segment"], m["channel"]): m for m in r["metrics"]}
        ideal = {(m["segment"], m["channel"]): m for m in r["ideal_metrics"]}
        assert real[("whole", "scc_z")]["rxy"] > 0.0, r["run"]
        bound = {"baseline": 2.2, "tuned": 3.0}.get(r["mca"])
        if r["flight"] == "f16-fighter-aggressive" and bound is not None:
            excess = real[("whole", "scc_z")]["rmse"] - ideal[("whole", "scc_z")]["rmse"]
            assert excess <= bound, (r["run"], excess)


def test_the_shipped_mpc_campaign_flies_and_reports_every_mca(tmp_path):
    data = yaml.safe_load((CAMPAIGNS / "fighter-mpc.yaml").read_text())
    data.update({"duration_s": 4.0, "flights": data["flights"][:1], "figures": False})
    p = tmp_path / "mpc.yaml"
    p.write_text(yaml.safe_dump(data))
    res = run_campaign(p, tmp_path / "out", workers=1, show_progress=False)
    assert not res.failed
    report = (res.out / "report.md").read_text()
    assert "whole baseline | whole tuned | whole mpc | whole mpc-known" in report


def test_read_csv_fast_path_gives_the_plain_readers_arrays(fighter_short, tmp_path):
    """read_csv parses numbers with numpy's C reader; it must give exactly what the csv module
    and float() give, and fall back to them when a numeric-looking column holds text."""
    from cosim.recorder import _read_csv_plain

    _, res = fighter_short
    logs = sorted(res.out.glob("runs/*/log.csv"))
    assert logs
    for p in logs:
        a, b = _read_csv_plain(p), read_csv(p)
        assert list(a) == list(b)
        for k in a:
            assert a[k].dtype == b[k].dtype and np.array_equal(a[k], b[k]), (p, k)
    lines = logs[0].read_text().splitlines()
    head = lines[0].split(",")
    i = head.index("alt_m")
    row = lines[5].split(",")
    row[i] = "n/a"
    lines[5] = ",".join(row)
    odd = tmp_path / "odd.csv"
    odd.write_text("\n".join(lines) + "\n")
    c = read_csv(odd)
    assert c["alt_m"].dtype.kind == "U" and c["alt_m"][4] == "n/a"
    assert c["t"].dtype == float
    # only some columns: those, in the file's order, the same arrays, on both paths
    some = ["vest_sim_q", "t", "segment", "alt_m"]
    for path, full in ((logs[0], read_csv(logs[0])), (odd, c)):
        part = read_csv(path, some)
        assert list(part) == [n for n in full if n in some]
        assert all(np.array_equal(part[n], full[n]) for n in part)


def test_recorder_blocks_give_the_same_columns_rows_and_text():
    """The recorder keeps rows as numpy blocks past BLOCK rows: columns, rows and CSV text are
    what plain tuples would give, across block boundaries and with the mixed types a log has."""
    from types import SimpleNamespace

    from cosim.recorder import Recorder, csv_chunks

    cols = [
        ("t", lambda f: f.k / 120),
        ("seg", lambda f: "level" if f.k < 5000 else "immelmann"),
        ("x", lambda f: np.float64(np.sin(f.k))),
        ("hit", lambda f: int(f.k % 7 == 0)),
    ]
    a, b = Recorder(cols), Recorder(cols)
    a.BLOCK = 1000
    b.BLOCK = 10**9
    for k in range(4321):
        f = SimpleNamespace(k=k)
        a.record(f)
        b.record(f)
    assert len(a) == len(b) == 4321
    ca, cb = a.columns(), b.columns()
    for n in ca:
        assert ca[n].dtype == cb[n].dtype and np.array_equal(ca[n], cb[n]), n
    assert "".join(csv_chunks(ca)) == "".join(csv_chunks(cb))
    tail_a, tail_b = a.columns_from(2999), b.columns_from(2999)
    for n in tail_a:
        assert np.array_equal(tail_a[n], tail_b[n]) and np.array_equal(tail_a[n], cb[n][2999:])


_TEXT = st.text(alphabet=st.sampled_from(list('ab ,"\r\n\t\u00e9')), max_size=4)


@settings(max_examples=200, deadline=None)
@given(
    n_rows=st.integers(0, 9),
    kinds=st.lists(st.sampled_from("fibU"), min_size=1, max_size=4),
    data=st.data(),
)
def test_csv_text_is_the_csv_modules_to_the_byte(n_rows, kinds, data):
    """csv_chunks joins rows itself where the csv writer would quote nothing: the text is what
    the csv module writes of the same values (floats as repr, integers and booleans as integers,
    text as it is), header, quotes, empty values and pieces included."""
    from cosim.recorder import csv_chunks

    values = {
        "f": st.floats(allow_nan=True, allow_infinity=True),
        "i": st.integers(-(2**40), 2**40),
        "b": st.booleans(),
        "U": _TEXT,
    }
    cols = {}
    for j, k in enumerate(kinds):
        column = data.draw(st.lists(values[k], min_size=n_rows, max_size=n_rows))
        cols[f"c{j}"] = np.array(column, dtype={"f": float, "i": int, "b": bool, "U": str}[k])
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(list(cols))
    as_text = {"f": repr, "i": str, "b": lambda v: str(int(v)), "U": str}
    w.writerows(
        [as_text[k](c[r].item()) for k, c in zip(kinds, cols.values())] for r in range(n_rows)
    )
    assert "".join(csv_chunks(cols, rows=data.draw(st.integers(1, 4)))) == buf.getvalue()


def test_partial_log_flushed_in_pieces_is_the_recorded_log(tmp_path):
    """What a killed run leaves: the pieces flushed as it flew, across block boundaries, read
    back as log.partial.csv with the recorded columns and one header; a piece cut short by the
    kill is left out; a completed run leaves no partial log."""
    from types import SimpleNamespace

    from cosim.campaign.job import PartialLog
    from cosim.recorder import Recorder, read_csv

    rec = Recorder([("t", lambda f: f.k / 120), ("x", lambda f: float(np.cos(f.k)))])
    rec.BLOCK = 700
    partial = PartialLog(tmp_path, rec)
    for k in range(2500):
        rec.record(SimpleNamespace(k=k))
        if k in (0, 699, 1234, 2400):
            partial.flush()
    partial.flush()
    with open(tmp_path / "log.partial.bin", "ab") as fh:
        fh.write(b"\x80\x05\x95")  # the start of a piece the kill cut short
    PartialLog(tmp_path).to_csv()
    text = (tmp_path / "log.partial.csv").read_text()
    assert text.count("t,x") == 1 and text.startswith("t,x\n")
    back, cols = read_csv(tmp_path / "log.partial.csv"), rec.columns()
    assert all(np.array_equal(back[n], cols[n]) for n in cols)
    assert not (tmp_path / "log.partial.bin").exists()
    partial.flush()
    partial.remove()
    assert not list(tmp_path.iterdir())


def test_resume_flies_again_a_run_whose_log_was_truncated(tmp_path):
    """A finished run whose log.csv lost its tail (a copy cut short, a disk that filled) is not
    'already done': the resume flies it again, and the report is made from whole logs."""
    spec = short_spec(tmp_path, "fighter-washout", 2.0, mcas=["baseline", "tuned"])
    first = run_campaign(spec, tmp_path / "out", workers=1, show_progress=False)
    assert not first.failed
    # `figures: false`: no figure drawn, the collision review's picture still taken
    runs = tmp_path / "out" / "runs"
    assert not list(runs.glob("*/flight_path.png")) and not list(runs.glob("*/workspace.png"))
    assert len(list(runs.glob("*/least_clearance.png"))) == len(first.results)
    log = tmp_path / "out" / "runs" / "f16-fighter-smooth__tuned" / "log.csv"
    whole = log.read_bytes()
    log.write_bytes(whole[: len(whole) // 2])
    again = run_campaign(spec, tmp_path / "out", workers=1, show_progress=False)
    assert again.skipped == len(first.results) - 1
    assert log.read_bytes() == whole
    assert (again.out / "metrics.csv").read_bytes() == (first.out / "metrics.csv").read_bytes()


def test_a_resume_that_asks_for_figures_flies_again_the_runs_flown_without(tmp_path):
    """Flown with `figures: false`, a run has neither figures nor the ideal-platform
    comparison; resumed with `figures: true` it is flown again to have them (the report would
    otherwise lack them), and resumed without, a run that has them is kept."""
    bare = short_spec(tmp_path, "checkout", 1.0)
    out = tmp_path / "o"
    assert not run_campaign(bare, out, workers=1, show_progress=False).failed
    run = next((out / "runs").iterdir())
    assert not (run / "flight_path.png").exists()
    drawn = short_spec(tmp_path, "checkout", 1.0, figures=True)
    again = run_campaign(drawn, out, workers=1, show_progress=False)
    assert again.skipped == 0 and (run / "flight_path.png").exists()
    assert "ideal_metrics" in json.loads((run / "result.json").read_text())
    assert run_campaign(drawn, out, workers=1, show_progress=False).skipped == 1
    assert run_campaign(bare, out, workers=1, show_progress=False).skipped == 1


def test_another_campaign_into_the_same_out_is_refused_unless_forced(tmp_path, cosim_main):
    """Refused from the command line (one line, exit 2, nothing written), flown there with
    --force; the first campaign is flown in this process."""
    spec = short_spec(tmp_path, "checkout", 1.0)
    assert not run_campaign(spec, tmp_path / "o", workers=1, show_progress=False).failed
    before = (tmp_path / "o" / "metrics.csv").read_bytes()
    other = short_spec(tmp_path, "fighter-washout", 1.0, mcas=["baseline"])
    code, out, err = cosim_main("campaign", str(other), "--out", "o", "--quiet", "--workers", "1")
    assert code == 2 and err.count("\n") == 1, err
    assert "holds campaign 'checkout', not 'fighter-washout'" in err and "--force" in err
    assert (tmp_path / "o" / "metrics.csv").read_bytes() == before
    code, out, err = cosim_main(
        "campaign", str(other), "--out", "o", "--quiet", "--workers", "1", "--force"
    )
    assert code == 0, err
    assert "fighter-washout" in (tmp_path / "o" / "campaign.yaml").read_text()
