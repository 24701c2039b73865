"""The platform argument of the scripts here: its spec, or one line on stderr saying why not."""

from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from cosim.config import ConfigError  # noqa: E402
from cosim.platforms import load_platform  # noqa: E402


def load_or_say(name: str, prog: str, kind: str | None = None):
    """The platform `name` (a shipped name or a folder), of `kind` if given; None after one
    line on stderr, `prog: error: ...`, naming the file and key or the kind allowed."""
    try:
        spec = load_platform(name)
    except ConfigError as e:
        print(f"{prog}: error: {e}", file=sys.stderr)
        return None
    if kind is not None and spec.kind != kind:
        print(f"{prog}: error: {name}: kind {spec.kind}, allowed {kind}", file=sys.stderr)
        return None
    return spec
