"""The keyboard pilot: key states → stick, rudder and throttle, a block.

One key map for every front end (terminal, PyBullet GUI). A held key moves its control toward
full deflection at BUILD_PER_S; released, the stick and rudder re-centre at CENTRE_PER_S; the
throttle stays where it was put. Terminals report key presses (with auto-repeat), not releases:
a front end that cannot see releases calls the key held for HOLD_S after its last press.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

from cosim.signals import AircraftState, Controls

# key name → (control, direction); arrows as a pilot's stick: up pushes, down pulls
KEYMAP: dict[str, tuple[str, float]] = {
    "up": ("elevator", +1.0),  # push: nose down (the f16's elevator command: negative pulls)
    "down": ("elevator", -1.0),  # pull: nose up
    "left": ("aileron", -1.0),
    "right": ("aileron", +1.0),
    # JSBSim's rudder command yaws the nose left when positive (FlightGear negates its pedals)
    "z": ("rudder", +1.0),  # yaw left
    "x": ("rudder", -1.0),  # yaw right
    "w": ("throttle", +1.0),
    "s": ("throttle", -1.0),
}
COMMANDS = {"p": "pause", "r": "reset", "q": "quit", "esc": "quit"}
HELP = "keys: arrows pitch/roll (down = pull), z/x rudder, w/s throttle, p pause, r reset, q quit"
HOLD_S = 0.3  # terminal: a key counts as held this long after its last (auto-repeated) press
BUILD_PER_S = 1.5  # deflection per second while a key is held
CENTRE_PER_S = 3.0  # back to centre when released
THROTTLE_PER_S = 0.25
LIMITS = {
    "elevator": (-1.0, 1.0),
    "aileron": (-1.0, 1.0),
    "rudder": (-1.0, 1.0),
    "throttle": (0.0, 1.0),
}


@dataclass
class KeyState:
    """Which keys are held now (front ends update it; the pilot only reads it)."""

    held: set[str] = field(default_factory=set)
    last_press: dict[str, float] = field(default_factory=dict)

    def press(self, key: str, t_s: float) -> None:
        self.last_press[key] = t_s

    def expire(self, t_s: float) -> None:
        """Terminal front end: keys not repeated for HOLD_S count as released."""
        self.held = {k for k, t in self.last_press.items() if t_s - t < HOLD_S}


class KeyboardPilot:
    """Pilot block: steps the controls from the key state, rate limited; segment `keyboard`."""

    def __init__(self, trim: Controls, dt_s: float, keys: KeyState) -> None:
        self.trim = trim
        self.dt_s = dt_s
        self.keys = keys
        self.controls = trim
        self.segment = "keyboard"
        self.done = False
        # stick deflection on top of the trim (explicit state)
        self.defl = {"elevator": 0.0, "aileron": 0.0, "rudder": 0.0}

    def reset(self, trim: Controls) -> None:
        self.trim = trim
        self.controls = trim
        self.defl = dict.fromkeys(self.defl, 0.0)

    def step(self, state: AircraftState) -> Controls:
        dt = self.dt_s
        target = dict.fromkeys(self.defl, 0.0)
        throttle = self.controls.throttle
        for key in self.keys.held:
            if key not in KEYMAP:
                continue
            ctl, sign = KEYMAP[key]
            if ctl == "throttle":
                throttle += sign * THROTTLE_PER_S * dt
            else:
                target[ctl] += sign
        for ctl, d in self.defl.items():
            goal = max(-1.0, min(1.0, target[ctl]))
            rate = BUILD_PER_S if goal != 0.0 else CENTRE_PER_S
            step = rate * dt
            self.defl[ctl] = d + max(-step, min(step, goal - d))
        c = self.trim
        vals = {ctl: getattr(c, ctl) + self.defl[ctl] for ctl in self.defl}
        vals["throttle"] = throttle
        for ctl, (lo, hi) in LIMITS.items():
            vals[ctl] = max(lo, min(hi, vals[ctl]))
        self.controls = replace(c, **vals)
        return self.controls
