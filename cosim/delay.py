"""Delay lines (a value comes out exactly n frames after it went in, n ≥ 0), and the one
description of the transport pipeline's delay stages at a run's rate: the loop builds its delay
lines from it, the summary reports it as the latency budget, the OMCT and the delay test use
the same frames."""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass
from typing import Generic, TypeVar

T = TypeVar("T")


class DelayLine(Generic[T]):
    """Fixed delay of `frames` frames; before it fills it repeats the first value it was given."""

    def __init__(self, frames: int) -> None:
        if frames < 0:
            raise ValueError(f"a delay line needs frames >= 0, got {frames}")
        self.frames = frames
        self.buf: deque[T] = deque()

    def reset(self, value: T) -> None:
        self.buf = deque([value] * self.frames)

    def step(self, value: T) -> T:
        if self.frames == 0:
            return value
        if not self.buf:
            self.reset(value)
        self.buf.append(value)
        return self.buf.popleft()


def frames_for(delay_ms: float, dt_s: float) -> tuple[int, bool]:
    """Whole frames for a delay, rounded up; True when that rounding changed it."""
    exact = delay_ms / (dt_s * 1e3)
    n = math.ceil(exact - 1e-9)
    return n, abs(n - exact) > 1e-6


@dataclass(frozen=True)
class TransportPipeline:
    """Whole frames of delay at each point of the chain, and the budget that lists them."""

    controls_frames: int  # the pilot's controls → the aircraft
    cue_frames: int  # the pilot station's cue → the MCA
    command_frames: int  # the MCA's command → the platform
    budget: tuple[dict, ...]  # one row per stage, as summary.json reports it


def transport_pipeline(pipe, dt_s: float, extra_link_ms: float = 0.0) -> TransportPipeline:
    """The stages of a platform's `pipeline` parameters (input_sampling_ms, host_frame_ms,
    link_ms, motion_computer_ms, servo_bandwidth_hz, servo_damping) at frame time dt_s, the
    link lengthened by extra_link_ms."""
    stages = [
        ("input_sampling", pipe.input_sampling_ms, "controls → aircraft"),
        ("host_frame", pipe.host_frame_ms, "pilot station → MCA"),
        ("host_to_motion_link", pipe.link_ms + extra_link_ms, "MCA → platform"),
        ("motion_computer", pipe.motion_computer_ms, "MCA → platform"),
    ]
    n, budget = {}, []
    for name, ms, where in stages:
        frames, rounded = frames_for(ms, dt_s)
        n[name] = frames
        budget.append(
            {
                "stage": name,
                "where": where,
                "configured_ms": ms,
                "frames": frames,
                "effective_ms": frames * dt_s * 1e3,
                "rounded_up": rounded,
            }
        )
    budget.append(  # inherent: the joints move during a frame, seen at its end
        {
            "stage": "platform_frame",
            "where": "joints move over one frame",
            "configured_ms": dt_s * 1e3,
            "frames": 1,
            "effective_ms": dt_s * 1e3,
            "rounded_up": False,
        }
    )
    budget.append(
        {
            "stage": "servo",
            "where": "joints",
            "configured_ms": None,
            "frames": None,
            "effective_ms": None,
            "bandwidth_hz": pipe.servo_bandwidth_hz,
            "damping": pipe.servo_damping,
        }
    )
    return TransportPipeline(
        n["input_sampling"],
        n["host_frame"],
        n["host_to_motion_link"] + n["motion_computer"],
        tuple(budget),
    )
