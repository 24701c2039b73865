"""The platform's data (platforms/<name>/platform.yaml) as frozen dataclasses."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

from cosim import config
from cosim.config import num

Vec3 = tuple[float, float, float]


@dataclass(frozen=True)
class ArmGeometry:
    a2_height_m: float = num(1.1, 0.1, 5.0)
    a1_a2_offset_m: float = num(0.6, 0.0, 3.0)
    a2_a3_m: float = num(1.4, 0.1, 5.0)
    a3_offset_m: float = num(0.065, -1.0, 1.0)
    a3_wrist_m: float = num(1.2, 0.1, 5.0)
    wrist_flange_m: float = num(0.372, 0.0, 2.0)


@dataclass(frozen=True)
class RailSpec:
    travel_m: float = num(3.5, 0.0, 20.0)
    height_m: float = num(0.4, 0.0, 3.0)
    speed_mps: float = num(2.5, 0.01, 20.0)
    accel_mps2: float = num(6.8, 0.01, 50.0)


@dataclass(frozen=True)
class JointSpec:
    name: str
    lower_deg: float = num(-180.0, -360.0, 360.0)
    upper_deg: float = num(180.0, -360.0, 360.0)
    speed_dps: float = num(60.0, 0.1, 1000.0)
    accel_dps2: float = num(100.0, 0.1, 10000.0)

    def __post_init__(self) -> None:
        if not self.lower_deg < self.upper_deg:
            raise ValueError(f"joint {self.name}: lower_deg must be below upper_deg")


@dataclass(frozen=True)
class CockpitSpec:
    size_m: Vec3 = (1.6, 1.1, 1.3)
    back_to_flange_m: float = num(0.0, -1.0, 1.0)
    eye_m: Vec3 = (0.85, 0.0, 0.3)
    seat_m: Vec3 = (0.85, 0.0, -0.25)


@dataclass(frozen=True)
class Neutral:
    eye_m: Vec3 = (3.0, 0.0, 2.0)
    clearance_m: float = num(0.3, 0.0, 5.0)  # documented least clearance at neutral


@dataclass(frozen=True)
class Park:
    rail_m: float = 0.0
    joints_deg: tuple[float, float, float, float, float, float] = (0, -90, 110, 0, -20, 0)


@dataclass(frozen=True)
class Safety:
    on_collision: Literal["halt", "continue"] = "halt"
    clearance_query_m: float = num(1.0, 0.01, 10.0)
    park_to_neutral_s: float = num(8.0, 0.5, 120.0)
    # protection: halt (brake at the acceleration limits) once braking from now would end
    # closer than this to an obstacle (0: no protection, the halt comes at contact)
    protection_margin_m: float = num(0.10, 0.0, 1.0)
    # the motion envelope: a target pose must clear every obstacle by this much ...
    envelope_clearance_m: float = num(0.20, 0.0, 1.0)
    # ... and keep the wrist (A5) this far from its singularity at 0
    wrist_margin_deg: float = num(15.0, 0.0, 60.0)
    # false: the clearance is queried where a bound from the poses last measured could come
    # within 1 mm of the protection margin or of the run's least clearance (log.csv's
    # clearance_m is that lower bound between queries); true: queried on every frame
    clearance_every_frame: bool = False


@dataclass(frozen=True)
class Pipeline:
    """Every stage between the pilot's control and the motion the pilot feels (transport delay).

    Each delay becomes a delay line of whole frames at the run's rate, rounded up (the run's
    summary says when it rounded). The servo is the joints' response to their commands: a
    second-order low-pass at `servo_bandwidth_hz` (0 = ideal joints)."""

    input_sampling_ms: float = num(8.333, 0.0, 1000.0)  # stick read once a frame
    host_frame_ms: float = num(8.333, 0.0, 1000.0)  # host computes, outputs next frame
    link_ms: float = num(5.0, 0.0, 1000.0)  # host → motion computer
    motion_computer_ms: float = num(4.0, 0.0, 1000.0)  # its frame and processing
    # the SIVOR study: the arm's resonance near 6 Hz
    servo_bandwidth_hz: float = num(6.0, 0.0, 100.0)
    # ≥ 1: the impulse response stays positive, so the joints never overshoot their (limited)
    # commands and every position, speed and acceleration limit still holds for them
    servo_damping: float = num(1.0, 1.0, 3.0)


class _InFolder:
    """A platform.yaml's spec: where its file was found (`source_dir`, set after loading)."""

    source_dir: str

    @property
    def folder(self) -> Path:
        return Path(self.source_dir)


@dataclass(frozen=True)
class PlatformSpec(_InFolder):
    name: str
    kind: str = "arm_rail"
    description: str = ""
    urdf: str = "platform.urdf"
    arm: ArmGeometry = field(default_factory=ArmGeometry)
    rail: RailSpec = field(default_factory=RailSpec)
    joints: tuple[JointSpec, ...] = ()
    cockpit: CockpitSpec = field(default_factory=CockpitSpec)
    neutral: Neutral = field(default_factory=Neutral)
    park: Park = field(default_factory=Park)
    safety: Safety = field(default_factory=Safety)
    pipeline: Pipeline = field(default_factory=Pipeline)
    source_dir: str = config.internal("")  # platform.yaml's folder

    def __post_init__(self) -> None:
        if len(self.joints) != 6:
            raise ValueError(f"joints: a six-axis arm needs 6 joints, got {len(self.joints)}")
        for i, (j, v) in enumerate(zip(self.joints, self.park.joints_deg)):
            if not j.lower_deg <= v <= j.upper_deg:
                raise ValueError(
                    f"park: joints_deg[{i}]: {v:g} is beyond {j.name}'s limits, allowed "
                    f"[{j.lower_deg:g}, {j.upper_deg:g}]"
                )
        if abs(self.park.rail_m) > self.rail.travel_m:
            raise ValueError(
                f"park: rail_m: {self.park.rail_m:g} is beyond the rail's travel, allowed "
                f"[{-self.rail.travel_m:g}, {self.rail.travel_m:g}]"
            )


# ---- kind `hexapod`: a six-actuator Stewart platform -------------------------------------------
@dataclass(frozen=True)
class JointCircle:
    """Six joints in three pairs on a circle: pair k centred at `phase_deg` + 120°·k, its two
    joints `half_angle_deg` either side, at height `height_m` (floor → base joints, or the
    upper platform's origin → its joints)."""

    radius_m: float = num(1.8, 0.1, 10.0)
    half_angle_deg: float = num(10.0, 0.0, 59.0)
    phase_deg: float = num(0.0, -180.0, 180.0)
    height_m: float = num(0.0, -2.0, 3.0)


@dataclass(frozen=True)
class ActuatorSpec:
    """The six identical legs, joint centre to joint centre."""

    min_length_m: float = num(2.2, 0.3, 10.0)  # fully retracted
    stroke_m: float = num(1.524, 0.05, 5.0)
    speed_mps: float = num(0.8, 0.01, 10.0)
    accel_mps2: float = num(6.0, 0.01, 100.0)
    # the motion envelope keeps every leg this far from both ends of its stroke
    stroke_margin_m: float = num(0.05, 0.0, 0.5)
    # a leg's angle from its direction at neutral, at its base and at its upper joint
    base_joint_max_deg: float = num(40.0, 1.0, 90.0)
    upper_joint_max_deg: float = num(40.0, 1.0, 90.0)
    cylinder_radius_m: float = num(0.11, 0.01, 0.5)  # the body, on the base joint's side
    rod_radius_m: float = num(0.06, 0.01, 0.5)  # the piston rod, on the upper joint's side
    # the joints' hardware at each end, not modelled as a collision shape (it touches its
    # neighbours' by construction)
    joint_allowance_m: float = num(0.2, 0.0, 1.0)

    def __post_init__(self) -> None:
        if self.stroke_m + 2 * self.joint_allowance_m + 0.1 >= self.min_length_m:
            raise ValueError(
                f"min_length_m: {self.min_length_m:g} must exceed stroke_m + 2 "
                f"joint_allowance_m + 0.1 m = "
                f"{self.stroke_m + 2 * self.joint_allowance_m + 0.1:g} (cylinder and rod, each "
                "shorter than the retracted leg, must overlap at full stroke)"
            )
        if 2 * self.stroke_margin_m >= self.stroke_m:
            raise ValueError(
                f"stroke_margin_m: {self.stroke_margin_m:g} must be less than half of stroke_m"
            )


@dataclass(frozen=True)
class HexCockpit:
    """The cockpit on the upper platform, upper-platform axes (x forward, y left, z up, origin
    at the centre of the upper joints' circle)."""

    size_m: Vec3 = (3.6, 3.0, 2.6)  # box: length, width, height
    centre_m: Vec3 = (0.3, 0.0, 1.6)  # the box's centre
    eye_m: Vec3 = (1.2, 0.5, 1.5)  # the pilot's eye (the captain's seat, left)


@dataclass(frozen=True)
class HexPark:
    leg_length_m: float = num(2.25, 0.3, 10.0)  # every leg, platform down for boarding


@dataclass(frozen=True)
class HexapodSpec(_InFolder):
    name: str
    kind: str = "hexapod"
    description: str = ""
    base: JointCircle = field(default_factory=JointCircle)
    upper: JointCircle = field(default_factory=JointCircle)
    actuator: ActuatorSpec = field(default_factory=ActuatorSpec)
    cockpit: HexCockpit = field(default_factory=HexCockpit)
    park: HexPark = field(default_factory=HexPark)
    safety: Safety = field(default_factory=Safety)
    pipeline: Pipeline = field(default_factory=Pipeline)
    sources: tuple[str, ...] = ()  # where the numbers come from
    source_dir: str = config.internal("")

    def __post_init__(self) -> None:
        if self.upper.phase_deg != self.base.phase_deg:
            raise ValueError(
                f"upper: phase_deg: {self.upper.phase_deg:g} must equal base: phase_deg "
                f"{self.base.phase_deg:g} (the upper pairs sit 60 deg from the base pairs)"
            )
        a = self.actuator
        lo, hi = a.min_length_m, a.min_length_m + a.stroke_m
        if not lo <= self.park.leg_length_m <= hi:
            raise ValueError(
                f"park: leg_length_m: {self.park.leg_length_m:g} is beyond the legs' stroke, "
                f"allowed [{lo:g}, {hi:g}]"
            )
