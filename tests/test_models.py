"""The committed model copies in aircraft/models equal what scripts/patch_models.py writes."""

import importlib.util
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def _script():
    spec = importlib.util.spec_from_file_location(
        "patch_models", ROOT / "scripts" / "patch_models.py"
    )
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.mark.parametrize("model", ["f16", "737"])
def test_committed_copy_matches_the_patch_script(model):
    files = _script().patched(model)
    folder = ROOT / "aircraft" / "models" / model
    committed = {str(p.relative_to(folder)) for p in folder.rglob("*.xml")}
    assert committed == set(files)
    for rel, text in files.items():
        assert (folder / rel).read_text() == text, rel
    assert "cosim:" in files[f"{model}.xml"]
