"""Where cosim's data files are: the user's search path first, then the data shipped with cosim.

Kinds of data, each a folder: `aircraft` (one YAML per aircraft, JSBSim model copies in
`models/`), `platforms` (one folder per platform: platform.yaml, URDF, MCA presets), `plans`
(flight plans), `campaigns` and `tunes` (job specs), `references` (published results that reports
set beside cosim's).

The search path is `--path DIR` (the CLI puts it in front of COSIM_PATH, so worker processes
see it too) and then the folders of the COSIM_PATH environment variable (separated by
`os.pathsep`); each folder may hold any of the kinds' subfolders (`DIR/aircraft/my.yaml`,
`DIR/plans/my-plan.yaml`). A name is looked up along the path, then among the shipped data, and
the first match wins; a value ending in `.yaml` (or holding a path separator) is a file path.

The shipped data is `cosim/data/<kind>/` inside an installed wheel (found with
importlib.resources; the build maps the repository's folders there). In a source checkout
(editable install) the same files are the repository's `aircraft/`, `platforms/` and
`data/<kind>/`.
"""

from __future__ import annotations

import importlib.resources
import os
from pathlib import Path

from cosim.config import ConfigError

KINDS = ("aircraft", "platforms", "plans", "campaigns", "tunes", "references")
ENV_VAR = "COSIM_PATH"
_CHECKOUT = Path(__file__).resolve().parent.parent  # the repository, in a source checkout
_TOP_LEVEL = {"aircraft", "platforms"}  # kinds that sit at the repository's top level


def add_search_path(folders: list[str | Path]) -> None:
    """Put folders in front of the search path (and of COSIM_PATH, for child processes)."""
    for d in folders:
        if not Path(d).is_dir():
            raise ConfigError(f"--path {d}: no such folder")
    old = [p for p in os.environ.get(ENV_VAR, "").split(os.pathsep) if p]
    new = [str(Path(d).resolve()) for d in folders]
    os.environ[ENV_VAR] = os.pathsep.join(new + [p for p in old if p not in new])


def shipped(kind: str) -> Path:
    """The folder of the data of this kind that ships with cosim."""
    if kind not in KINDS:
        raise ValueError(f"unknown data kind {kind!r}, expected one of {', '.join(KINDS)}")
    installed = Path(str(importlib.resources.files("cosim"))) / "data" / kind
    if installed.is_dir():
        return installed
    return _CHECKOUT / kind if kind in _TOP_LEVEL else _CHECKOUT / "data" / kind


def folders(kind: str) -> list[Path]:
    """Where data of this kind is looked for, in order (existing folders only)."""
    user = [Path(p) / kind for p in os.environ.get(ENV_VAR, "").split(os.pathsep) if p]
    return [d for d in [*user, shipped(kind)] if d.is_dir()]


def is_path(value: str | Path) -> bool:
    """A value that names a file rather than a data entry."""
    s = str(value)
    return s.endswith((".yaml", ".yml")) or os.sep in s or "/" in s


def find(kind: str, name: str | Path, what: str | None = None) -> Path:
    """The YAML file `name` of this kind (e.g. find("plans", "fighter")), or the file `name`
    names. A missing one is a ConfigError naming what is known."""
    what = what or kind.rstrip("s")
    found = find_yaml(folders(kind), name, what)
    if found is None:
        raise ConfigError(
            f"no such {what} '{name}' in {_where(kind)}, known: {', '.join(known(kind)) or 'none'}"
        )
    return found


def find_yaml(places: list[Path], name: str | Path, what: str) -> Path | None:
    """The file `name` names, or `<name>.yaml` in the first of the folders that has it (None
    if none has)."""
    if is_path(name):
        path = Path(name)
        if not path.is_file():
            raise ConfigError(f"{path}: no such {what} file")
        return path
    for d in places:
        path = d / f"{name}.yaml"
        if path.is_file():
            return path
    return None


def find_folder(kind: str, name: str, marker: str, what: str | None = None) -> Path:
    """The folder `name` of this kind that holds `marker` (a platform's platform.yaml)."""
    what = what or kind.rstrip("s")
    for d in folders(kind):
        if (d / name / marker).is_file():
            return d / name
    known_ = sorted({p.parent.name for d in folders(kind) for p in d.glob(f"*/{marker}")})
    raise ConfigError(
        f"no such {what} '{name}' in {_where(kind)}, known: {', '.join(known_) or 'none'}"
    )


def platform_folder(name_or_path: str | Path) -> Path:
    """`sivor` → platforms/sivor/ along the search path; a folder or its platform.yaml as
    given."""
    if is_path(name_or_path):
        p = Path(name_or_path)
        folder = p.parent if p.name == "platform.yaml" else p
        if not (folder / "platform.yaml").is_file():
            raise ConfigError(f"{folder}: not a platform folder (no platform.yaml in it)")
        return folder
    return find_folder("platforms", str(name_or_path), "platform.yaml")


def known(kind: str) -> list[str]:
    """The names of this kind's YAML files along the search path."""
    return sorted({p.stem for d in folders(kind) for p in d.glob("*.yaml")})


def _where(kind: str) -> str:
    return ", ".join(str(d) for d in folders(kind)) or f"(no {kind} folder)"
