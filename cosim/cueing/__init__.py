"""Motion cueing algorithms (MCAs) and their presets (platforms/<platform>/<name>.yaml).

An MCA is a block: `reset(cue) -> MotionCommand` puts it in steady state for the first cue (so
the platform's neutral pose matches the aircraft's initial state), `step(cue) -> MotionCommand`
advances one frame.
"""

from __future__ import annotations

from pathlib import Path
from typing import Protocol

from cosim import config
from cosim.config import ConfigError
from cosim.signals import Cue, MotionCommand

PLATFORMS_DIR = Path(__file__).resolve().parent.parent.parent / "platforms"


class MCA(Protocol):
    saturated: int

    def reset(self, cue: Cue) -> MotionCommand: ...

    def step(self, cue: Cue) -> MotionCommand: ...


def preset_path(platform: str, name: str) -> Path:
    folder = PLATFORMS_DIR / platform
    if not folder.is_dir():
        known = ", ".join(sorted(p.name for p in PLATFORMS_DIR.iterdir() if p.is_dir()))
        raise ConfigError(f"{folder}: no such platform '{platform}', known: {known}")
    path = Path(name) if name.endswith((".yaml", ".yml")) else folder / f"{name}.yaml"
    if not path.exists():
        known = ", ".join(sorted(list_presets(platform)))
        raise ConfigError(f"{path}: no MCA preset '{name}' for {platform}, known: {known}")
    return path


def list_presets(platform: str) -> list[str]:
    out = []
    for p in sorted((PLATFORMS_DIR / platform).glob("*.yaml")):
        data = config.load_yaml(p)
        if isinstance(data, dict) and "kind" in data:
            out.append(p.stem)
    return out


def load_preset(platform: str, name: str):
    """The preset's parameters: a WashoutParams or ThresholdParams (by its `kind`)."""
    from cosim.cueing.mpc import MPCParams
    from cosim.cueing.threshold import ThresholdParams
    from cosim.cueing.washout import WashoutParams

    path = preset_path(platform, name)
    data = config.load_yaml(path)
    kinds = {"washout": WashoutParams, "threshold": ThresholdParams, "mpc": MPCParams}
    kind = data.get("kind") if isinstance(data, dict) else None
    if not isinstance(kind, str) or kind not in kinds:
        raise ConfigError(
            f"{path}: kind: {kind!r} is not allowed, expected one of washout, threshold, mpc"
        )
    return config.build(kinds[kind], data, str(path))


def build_mca(params, dt_s: float) -> MCA:
    from cosim.cueing.mpc import MPCCueing, MPCParams
    from cosim.cueing.threshold import ThresholdCueing, ThresholdParams
    from cosim.cueing.washout import ClassicalWashout

    if isinstance(params, MPCParams):
        return MPCCueing(params, dt_s)
    if isinstance(params, ThresholdParams):
        return ThresholdCueing(params, dt_s)
    return ClassicalWashout(params, dt_s)
