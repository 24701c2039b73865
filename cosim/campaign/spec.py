"""A campaign's spec (YAML → `CampaignSpec`: flights × MCAs of one platform), checked before
anything flies, and the runs it plans (`RunJob`: one (flight, MCA), its folder and config hash)."""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from cosim import config, resources
from cosim.aircraft import load_config
from cosim.config import ConfigError, num
from cosim.cueing import capabilities, load_preset, mca_label
from cosim.pilots.plan import check_for_aircraft, load_plan
from cosim.platforms import build_platform, load_platform
from cosim.run import MIN_RECORDED_ROWS, RunSpec, run_hash

MAX_NAME = 100  # a run folder is <flight>__<mca>: two names stay under 255 bytes
RUN_NAME = re.compile(rf"[A-Za-z0-9][A-Za-z0-9._+-]{{0,{MAX_NAME - 1}}}")


@dataclass(frozen=True)
class FlightSpec:
    aircraft: str
    plan: str
    profile: str
    seed: int = num(0, 0, 2**31 - 1)
    name: str | None = None  # default: <aircraft>-<plan>-<profile>[-s<seed>]

    @property
    def label(self) -> str:
        if self.name:
            return self.name
        base = f"{self.aircraft}-{self.plan}-{self.profile}"
        return base if self.seed == 0 else f"{base}-s{self.seed}"


@dataclass(frozen=True)
class CampaignSpec:
    name: str
    description: str = ""
    flights: tuple[FlightSpec, ...] = ()
    mcas: tuple[str, ...] = ()
    platform: str = "sivor"
    base_hz: float = num(120.0, 10.0, 2000.0)
    on_collision: Literal["halt", "continue"] | None = "continue"
    duration_s: float | None = num(None, 0.0, 36000.0, open_lo=True)  # cap, for short versions
    figures: bool = True
    # Kabanyachyi & Hrytsan's perception onset delays per degree of freedom, in the report
    onsets: bool = False

    def __post_init__(self) -> None:
        if not self.flights:
            raise ValueError("flights: a campaign needs at least one flight")
        if not self.mcas:
            raise ValueError("mcas: a campaign needs at least one MCA")
        labels = [f.label for f in self.flights]
        if len(set(labels)) != len(labels):
            raise ValueError(f"flights: two flights share a name ({labels}); give them `name`s")
        mca_labels = [mca_label(m) for m in self.mcas]
        if len(set(mca_labels)) != len(mca_labels):
            raise ValueError(f"mcas: two MCAs share a name ({mca_labels})")
        if self.duration_s is not None and self.duration_s * self.base_hz < MIN_RECORDED_ROWS:
            raise ValueError(
                f"duration_s: {self.duration_s:g} s records fewer than {MIN_RECORDED_ROWS} rows at "
                f"{self.base_hz:g} Hz; allowed at least {MIN_RECORDED_ROWS / self.base_hz:g} s"
            )
        # a campaign's name titles its report: printable (no control or line separator), no
        # table separator
        name_ok = self.name.strip() and self.name.isprintable() and "|" not in self.name
        if not name_ok or len(self.name) > MAX_NAME:
            raise ValueError(
                f"name: {self.name[:60]!r} is not a campaign name: up to {MAX_NAME} printable "
                "characters without '|'"
            )
        for lab in labels + mca_labels:
            if not RUN_NAME.fullmatch(lab) or ".." in lab:
                raise ValueError(
                    f"flights/mcas: {lab[:60]!r} cannot name a run folder: allowed up to "
                    f"{MAX_NAME} letters, digits and . _ - +, starting with a letter or digit"
                )
            if "__" in lab:  # runs/<flight>__<mca>: a__b × c and a × b__c would share a folder
                raise ValueError(
                    f"flights/mcas: '{lab}': '__' separates the flight from the MCA in run "
                    "names and cannot be part of either"
                )


def load_spec(path: str | Path) -> CampaignSpec:
    """A campaign by name (campaigns/<name>.yaml along the search path) or path."""
    path = resources.find("campaigns", path)
    return check_spec(config.load(CampaignSpec, path), str(path))


def check_spec(spec: CampaignSpec, path: str) -> CampaignSpec:
    """Every aircraft, plan, profile and preset the spec names, checked now (so a typo fails
    before hours of flying); errors name `path`, the file or what built the spec in memory."""

    for i, f in enumerate(spec.flights):
        try:
            ac = load_config(f.aircraft)
            plan, src = load_plan(f.plan)
            check_for_aircraft(plan, src, ac, f"aircraft/{ac.name}.yaml")
            if f.profile not in plan.profiles:
                raise ConfigError(
                    f"no profile '{f.profile}' in {src}, known: {', '.join(plan.profiles)}"
                )
        except ConfigError as e:
            raise ConfigError(f"{path}: flights[{i}]: {e}") from None
    try:  # the platform's own checks (its URDF against platform.yaml, its park move)
        build_platform(load_platform(spec.platform), 1.0 / spec.base_hz).close()
    except ConfigError as e:
        raise ConfigError(f"{path}: platform: {e}") from None
    for i, m in enumerate(spec.mcas):
        try:
            load_preset(spec.platform, m)
        except ConfigError as e:
            raise ConfigError(f"{path}: mcas[{i}]: {e}") from None
    return spec


@dataclass(frozen=True)
class RunJob:
    flight: str
    mca: str
    run_spec: dict
    out_dir: str
    hash: str
    figures: bool = False  # the run's own figures (workspace use, flight path), by its worker

    @property
    def name(self) -> str:
        return f"{self.flight}__{self.mca}"


def plan_jobs(spec: CampaignSpec, out: Path) -> list[RunJob]:

    jobs = []
    for f in spec.flights:
        for m in spec.mcas:
            rs = RunSpec(
                aircraft=f.aircraft,
                plan=f.plan,
                profile=f.profile,
                seed=f.seed,
                mca=m,
                platform=spec.platform,
                base_hz=spec.base_hz,
                pilot_hz=spec.base_hz,
                record_hz=spec.base_hz,
                on_collision=spec.on_collision,
                duration_s=spec.duration_s,
            )
            label = mca_label(m)
            d = out / "runs" / f"{f.label}__{label}"
            jobs.append(
                RunJob(f.label, label, config.to_plain(rs), str(d), run_hash(rs), spec.figures)
            )
    return jobs


def heavy_labels(spec: CampaignSpec) -> set[str]:

    heavy = set()
    for m in spec.mcas:
        try:
            if "heavy" in capabilities(load_preset(spec.platform, m)):
                heavy.add(mca_label(m))
        except (ConfigError, OSError):  # its runs fail and say why; the order does not matter
            pass
    return heavy


def submission_order(spec: CampaignSpec, jobs: list[RunJob]) -> list[RunJob]:
    """The order a campaign's runs are handed to its workers: the heavy ones first, every
    flight's (an MPC solves a QP every few frames: last, one would fly alone while the other
    workers wait), then each flight's others together, so that its report section can be made
    while the next flight's runs fly (on a pool, once a worker has no run left to take)."""
    heavy = heavy_labels(spec)
    flight_order = {f.label: i for i, f in enumerate(spec.flights)}
    return sorted(jobs, key=lambda j: (j.mca not in heavy, flight_order[j.flight]))
