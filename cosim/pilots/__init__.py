"""Pilots: blocks that turn the (previous frame's) aircraft state into controls."""

from __future__ import annotations

from typing import Protocol

from cosim.signals import AircraftState, Controls


class Pilot(Protocol):
    """A pilot block. `segment` names what it is flying now (the log's `segment` column)."""

    segment: str
    done: bool

    def step(self, state: AircraftState) -> Controls: ...


class HandsOff:
    """Holds the trim controls: trimmed level flight, segment `level`, never done."""

    def __init__(self, trim: Controls) -> None:
        self.trim = trim
        self.segment = "level"
        self.done = False

    def step(self, state: AircraftState) -> Controls:
        return self.trim
