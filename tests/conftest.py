import os
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture
def cosim_cli(tmp_path):
    """Run the `cosim` command in a subprocess; returns (exit code, stdout, stderr)."""
    import subprocess

    def run(*args: str, cwd: Path | None = None):
        p = subprocess.run(
            [sys.executable, "-m", "cosim", *args],
            capture_output=True,
            stdin=subprocess.DEVNULL,
            text=True,
            cwd=cwd or tmp_path,
            env={**os.environ, "PYTHONPATH": str(ROOT)},
            timeout=600,
        )
        return p.returncode, p.stdout, p.stderr

    return run
