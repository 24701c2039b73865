"""The wheel, installed into a fresh venv (not editable), finds its data by name from a folder
outside the checkout: `cosim fly`, `cosim campaign` on a short built-in campaign, `cosim bode`.

The fresh venv borrows the test venv's third-party packages through a .pth line (which adds the
folder to sys.path without running that folder's own .pth files, so the editable install's
finder stays out); cosim itself comes only from the wheel. JSBSim looks for its own data among
the site folders, so PYTHONUSERBASE names the test venv (the fresh venv has user site packages
off: nothing there is imported from it but what the .pth line adds).
"""

from __future__ import annotations

import json
import os
import shutil
import site
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import pytest

from tests.conftest import ROOT

pytestmark = [
    pytest.mark.install,
    pytest.mark.skipif(sys.platform != "linux", reason="venv layout of Linux"),
]


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> Path:
    tmp = tmp_path_factory.mktemp("install")
    dist = tmp / "dist"
    src = tmp / "src"  # a copy: building writes build/ and egg-info beside the sources
    skip = shutil.ignore_patterns(".*", "runs", "build", "dist", "*.egg-info", "__pycache__")
    shutil.copytree(ROOT, src, ignore=skip)
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(dist), str(src)],
        check=True,
        capture_output=True,
        timeout=600,
    )
    (wheel,) = dist.glob("cosim-*.whl")
    venv = tmp / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True)
    purelib = Path(sysconfig.get_path("purelib", vars={"base": str(venv), "platbase": str(venv)}))
    deps = [p for p in site.getsitepackages() if Path(p).is_dir()]
    (purelib / "_test_deps.pth").write_text("\n".join(deps) + "\n")
    subprocess.run(
        [sys.executable, "-m", "pip", "install", "--no-deps", "-q", "--target", str(purelib)]
        + [str(wheel)],
        check=True,
        capture_output=True,
        timeout=600,
    )
    return venv


def _cosim(venv: Path, cwd: Path, *args: str, **extra_env: str) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "COSIM_PATH")}
    env["PYTHONUSERBASE"] = sys.prefix
    env.update(extra_env)
    return subprocess.run(
        [str(venv / "bin" / "python"), "-m", "cosim", *args],
        cwd=cwd,
        env=env,
        capture_output=True,
        text=True,
        stdin=subprocess.DEVNULL,
        timeout=600,
    )


def test_installed_package_finds_its_data_outside_the_checkout(installed, tmp_path):
    venv = installed
    where = _cosim(venv, tmp_path, "list")
    assert where.returncode == 0, where.stderr
    assert str(ROOT) not in where.stdout  # the shipped data, from site-packages
    assert "fighter-washout" in where.stdout and "f16" in where.stdout

    fly = _cosim(venv, tmp_path, "fly", "--duration", "5", "--mca", "baseline", "--out", "o")
    assert fly.returncode == 0, fly.stderr
    summary = json.loads((tmp_path / "o" / "summary.json").read_text())
    assert summary["aircraft"] == "f16" and summary["platform"] == "sivor"
    assert summary["duration_s"] == pytest.approx(5.0)

    camp = _cosim(venv, tmp_path, "campaign", "checkout", "--out", "c", "--quiet")
    assert camp.returncode == 0, camp.stderr
    rows = (tmp_path / "c" / "metrics.csv").read_text().splitlines()
    assert rows[0] == "flight,mca,segment,channel,unit,rmse,rxy" and len(rows) > 6
    assert (tmp_path / "c" / "report.md").is_file()

    bode = _cosim(venv, tmp_path, "bode", "--out", "b")
    assert bode.returncode == 0, bode.stderr
    assert list((tmp_path / "b").glob("*.png"))

    probe = subprocess.run(
        [str(venv / "bin" / "python"), "-c", "import cosim; print(cosim.__file__)"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        env={k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
        | {"PYTHONUSERBASE": sys.prefix},
    )
    assert str(venv) in probe.stdout, probe.stdout  # not the checkout's copy


def test_user_search_path_comes_first(installed, tmp_path):
    """A plan of one's own, by name, through --path and through COSIM_PATH."""
    mine = tmp_path / "mine" / "plans"
    mine.mkdir(parents=True)
    src = (ROOT / "data" / "plans" / "checkout.yaml").read_text()
    (mine / "my-check.yaml").write_text(src.replace("name: checkout", "name: my-check"))
    args = ["fly", "--plan", "my-check", "--duration", "2", "--out"]
    r = _cosim(installed, tmp_path, "--path", str(tmp_path / "mine"), *args, "o1")
    assert r.returncode == 0, r.stderr
    assert json.loads((tmp_path / "o1" / "summary.json").read_text())["flight"]["plan"] == (
        "my-check"
    )
    r = _cosim(installed, tmp_path, *args, "o2", COSIM_PATH=str(tmp_path / "mine"))
    assert r.returncode == 0, r.stderr
    missing = _cosim(installed, tmp_path, *args, "o3")
    assert missing.returncode == 2 and "no such plan 'my-check'" in missing.stderr


def test_wheel_contents(installed):
    (wheel,) = (installed.parent / "dist").glob("cosim-*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    # every package of the source (pyproject.toml lists them one by one)
    for init in (ROOT / "cosim").rglob("__init__.py"):
        rel = init.relative_to(ROOT).as_posix()
        assert rel in names, f"{rel}: the package is missing from pyproject.toml's packages"
    for rel in (
        "cosim/data/aircraft/f16.yaml",
        "cosim/data/aircraft/models/f16/f16.xml",
        "cosim/data/platforms/sivor/sivor.urdf",
        "cosim/data/plans/fighter.yaml",
        "cosim/data/campaigns/checkout.yaml",
        "cosim/data/tunes/fighter-baseline.yaml",
    ):
        assert rel in names, rel
