"""Every compiled kernel in one place: importing this module compiles those with explicit
signatures (or reads them from numba's cache) and `warm` builds the rest. `make setup` fills
numba's cache with it once per machine; `cosim bench` times a fresh process doing it."""

from __future__ import annotations

from cosim import aircraft, lti_kernel, pilot_station
from cosim.cueing import washout_kernel
from cosim.platforms import bullet, felt, follow_kernel, frame_kernel, ik_kernel, stewart_kernel

MODULES = (
    aircraft,
    pilot_station,
    lti_kernel,
    washout_kernel,
    bullet,
    felt,
    follow_kernel,
    frame_kernel,
    ik_kernel,
    stewart_kernel,
)


def warm() -> None:
    """The kernels compiled on first use (the LTI filters'), compiled now."""
    lti_kernel.kernel()
    lti_kernel.step_kernel()
