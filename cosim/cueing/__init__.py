"""Motion cueing algorithms (MCAs) and their presets (platforms/<platform>/<name>.yaml).

An MCA is a block: `reset(cue) -> MotionCommand` puts it in steady state for the first cue (so
the platform's neutral pose matches the aircraft's initial state), `step(cue) -> MotionCommand`
advances one frame.
"""

from __future__ import annotations

from pathlib import Path
from typing import Protocol

from cosim import config, resources
from cosim.config import ConfigError
from cosim.signals import Cue, MotionCommand


class MCA(Protocol):
    saturated: int

    def reset(self, cue: Cue) -> MotionCommand: ...

    def step(self, cue: Cue) -> MotionCommand: ...


def _preset_folders(platform: str) -> list[Path]:
    """The platform's folder and, along the search path, every `platforms/<name>/` folder of
    the same name (where a user keeps presets of their own for a shipped platform)."""
    home = resources.platform_folder(platform)
    if resources.is_path(platform):
        return [home]
    name = home.name
    return [d / name for d in resources.folders("platforms") if (d / name).is_dir()]


def preset_path(platform: str, name: str) -> Path:
    if resources.is_path(name):
        path = Path(name)
        if not path.is_file():
            raise ConfigError(f"{path}: no such MCA preset file")
        return path
    for folder in _preset_folders(platform):
        path = folder / f"{name}.yaml"
        if path.is_file() and name != "platform":
            return path
    known = ", ".join(list_presets(platform))
    raise ConfigError(f"no MCA preset '{name}' for platform {platform}, known: {known}")


def list_presets(platform: str) -> list[str]:
    out = set()
    for folder in _preset_folders(platform):
        for p in folder.glob("*.yaml"):
            data = config.load_yaml(p)
            if p.stem != "platform" and isinstance(data, dict) and "kind" in data:
                out.add(p.stem)
    return sorted(out)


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
