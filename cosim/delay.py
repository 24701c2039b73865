"""Delay lines: a value comes out exactly n frames after it went in (n ≥ 0), a block."""

from __future__ import annotations

import math
from collections import deque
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
