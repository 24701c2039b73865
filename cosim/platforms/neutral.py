"""The arm's neutral pose, chosen by a search: the eye's neutral position (cockpit upright, rail
at 0) on a grid, each candidate scored by its motion envelope with the wrist kept off its
singularity (`safety.wrist_margin_deg`), the best one kept.

A candidate's score is the smallest of thirteen shares:
- its twelve margins (`Platform.margins`, each signed axis) over a reference travel, 1 m for x,
  y, z and 30° for roll, pitch, yaw (not capped: a margin beyond its reference counts more);
- the share of a required box of commands that fits, at most 1 (the MPC's in practice: it plans
  inside its box, so the envelope must hold all of it): the largest s ≤ 1 such that every corner
  of the box, its platform axes scaled by s and the rail at either end, is reached from neutral
  the way the envelope gets there and is `envelope_clearance_m` clear (`box_fits`; clearance is
  checked at the corners).
A neutral less than `neutral.clearance_m` clear of everything does not count.
`scripts/neutral_search.py` runs it; docs/design.md gives its result.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
from dataclasses import dataclass

from cosim.config import ConfigError
from cosim.platforms.block import Box, box_fits
from cosim.platforms.config import PlatformSpec
from cosim.platforms.platform import Platform

REF_M, REF_DEG = 1.0, 30.0  # the travel a margin is measured against, per axis
# where the search looks (m, URDF frame: x along the rail, y to its left, z up) and the box it
# asks to fit: the MPC's box as it was before it was fitted to the envelope
CENTRE_M, HALF_M, STEPS_M = (3.1, 1.0, 2.3), (0.6, 1.0, 0.6), (0.2, 0.1)
AXES = ("x", "y", "z", "roll", "pitch", "yaw")


@dataclass(frozen=True)
class Candidate:
    eye_m: tuple[float, float, float]
    score: float  # the smallest margin over its reference; -inf where the candidate fails
    margins: dict[str, float]
    q_neutral_deg: tuple[float, ...]  # A1..A6
    box_share: float  # the largest share of the required box that fits (nan: not asked)
    why: str = ""  # why it does not count, if it does not


def margins_score(margins: dict[str, float]) -> float:
    """The smallest of the twelve signed margins, each over its reference travel."""
    return min(margins[s + a] / (REF_M if a in "xyz" else REF_DEG) for a in AXES for s in "+-")


BOX_BISECTIONS = 6  # the box's share that fits, to 1/64
REQUIRED_BOX = Box(2.5, (0.3, 0.6, 0.3), (30.0, 20.0, 10.0))


def box_share(platform: Platform, box: Box) -> float:
    """The largest share of the box that fits (`box_fits`), by bisection to 1/64."""
    if box_fits(platform, box):
        return 1.0
    lo, hi = 0.0, 1.0
    for _ in range(BOX_BISECTIONS):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if box_fits(platform, box, mid) else (lo, mid)
    return lo


def evaluate(
    spec: PlatformSpec, eye_m: tuple[float, float, float], box: Box | None = None
) -> Candidate:
    """One candidate: the platform built with its neutral eye at eye_m; the box's share only
    if a box is given (score then includes it)."""
    s = dataclasses.replace(spec, neutral=dataclasses.replace(spec.neutral, eye_m=tuple(eye_m)))
    try:
        p = Platform(s, 1.0 / 120.0, on_collision="continue")
    except ConfigError as e:
        return Candidate(tuple(eye_m), -math.inf, {}, (), math.nan, str(e))
    try:
        m = dict(p.box)
        q_deg = tuple(round(math.degrees(v), 2) for v in p.q_neutral[1:])
        share = box_share(p, box) if box is not None else math.nan
    finally:
        p.close()
    if m["clearance_m"] < spec.neutral.clearance_m:
        why = f"neutral {m['clearance_m']:.2f} m clear, under {spec.neutral.clearance_m} m"
        return Candidate(tuple(eye_m), -math.inf, m, q_deg, share, why)
    value = margins_score(m) if box is None else min(margins_score(m), share)
    return Candidate(tuple(eye_m), value, m, q_deg, share)


def grid(centre: tuple[float, ...], half: tuple[float, ...], step_m: float) -> list[tuple]:
    """Points on a grid of step_m around centre, within half on each axis, y ≥ 0 (the arm is
    symmetric about its rail: a neutral at −y is the mirror image of one at +y)."""
    axes = []
    for c, h in zip(centre, half):
        n = int(math.floor(h / step_m + 1e-9))
        axes.append([round(c + k * step_m, 3) for k in range(-n, n + 1)])
    return [e for e in itertools.product(*axes) if e[1] >= 0.0]


def search(
    spec: PlatformSpec,
    box: Box = REQUIRED_BOX,
    centre: tuple[float, float, float] = CENTRE_M,
    half: tuple[float, float, float] = HALF_M,
    steps_m: tuple[float, ...] = STEPS_M,
) -> list[Candidate]:
    """The candidates with the box's share, best first. The margins of a grid of the first
    step over the region, then of each next step around the best by margins so far (within
    two of the previous steps); then the box's share, best margins first, while a candidate's
    margins could still beat the best score (the score is at most the margins')."""
    seen: dict[tuple, Candidate] = {}
    points = grid(centre, half, steps_m[0])
    for k, step in enumerate(steps_m):
        if k:
            best = max(seen.values(), key=lambda c: c.score).eye_m
            points = grid(best, (2 * steps_m[k - 1],) * 3, step)
        for e in points:
            if e not in seen:
                seen[e] = evaluate(spec, e)
    out: list[Candidate] = []
    for c in sorted(seen.values(), key=lambda c: c.score, reverse=True):
        if c.why or (out and c.score <= out[0].score):
            break
        out.append(evaluate(spec, c.eye_m, box))
        out.sort(key=lambda c: c.score, reverse=True)
    return out
