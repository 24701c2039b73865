"""The import contract: modules sit on floors, and an import goes down or sideways, never up;
there is no import circle (deferred imports inside functions count too); no job reaches into a
private member of another module's object.

Floors, lowest first: the core (records, frames, config, data lookup, LTI
helpers, scheduler, recorder), the blocks (aircraft, pilot station,
pilots, cueing, perception, platforms, delay lines), the loop (the chain builder), the outputs
(metrics, summary and log, figures, the campaign's spec, per-run job and report), the jobs, the CLI.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

from tests.conftest import ROOT

PKG = ROOT / "cosim"

FLOORS = [
    (
        "core",
        r"cosim(\.(config|resources|signals|frames|lti|lti_kernel|scheduler|recorder))?",
    ),
    (
        "blocks",
        r"cosim\.(aircraft|pilot_station|perception|delay|pilots|cueing|platforms)(\..+)?",
    ),
    ("loop", r"cosim\.run"),
    ("outputs", r"cosim\.(metrics|ideal|published|outputs|report|campaign)(\..+)?"),
    ("jobs", r"cosim\.jobs(\..+)?"),
    ("cli", r"cosim\.(cli|__main__)"),
]


def _module_name(path: Path) -> str:
    rel = path.relative_to(ROOT).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _modules() -> dict[str, Path]:
    return {_module_name(p): p for p in PKG.rglob("*.py")}


def _imports(name: str, path: Path, known: set[str]) -> set[str]:
    """Every cosim module this one imports, anywhere in it (top level or deferred)."""
    tree = ast.parse(path.read_text())
    is_pkg = path.name == "__init__.py"
    out = set()
    for node in ast.walk(tree):
        targets = []
        if isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                pkg = name.split(".") if is_pkg else name.split(".")[:-1]
                pkg = pkg[: len(pkg) - (node.level - 1)]
                base = ".".join(pkg + ([base] if base else []))
            targets = [base] + [f"{base}.{a.name}" for a in node.names]
        for t in targets:
            # the deepest cosim module the import names (from cosim import config → cosim.config)
            while t and t not in known:
                t = t.rpartition(".")[0]
            if t.startswith("cosim") and t != name:
                out.add(t)
    return out


def _floor(name: str) -> int:
    for i, (_, pattern) in enumerate(FLOORS):
        if re.fullmatch(pattern, name):
            return i
    raise AssertionError(f"{name}: on no floor of the import contract (tests/test_architecture)")


def _graph() -> dict[str, set[str]]:
    mods = _modules()
    known = set(mods)
    return {n: _imports(n, p, known) for n, p in mods.items()}


def test_every_module_is_on_a_floor():
    for name in _modules():
        _floor(name)


def _upward(graph: dict[str, set[str]]) -> list[str]:
    return sorted(
        f"{a} ({FLOORS[_floor(a)][0]}) imports {b} ({FLOORS[_floor(b)][0]})"
        for a, deps in graph.items()
        for b in deps
        if b != "cosim" and _floor(b) > _floor(a)
    )


def test_imports_go_down_or_sideways():
    up = _upward(_graph())
    assert not up, "upward imports:\n" + "\n".join(up)


def _circles(graph: dict[str, set[str]]) -> list[str]:
    # the package's __init__ imports nothing of its own, so every module may import it
    graph = {a: {b for b in deps if b != "cosim"} for a, deps in graph.items()}
    state: dict[str, int] = {}
    cycles = []

    def visit(n: str, stack: list[str]) -> None:
        state[n] = 1
        for m in sorted(graph.get(n, ())):
            if state.get(m) == 1:
                cycles.append(" -> ".join(stack[stack.index(m) :] + [m]))
            elif m not in state:
                visit(m, stack + [m])
        state[n] = 2

    for n in sorted(graph):
        if n not in state:
            visit(n, [n])
    return cycles


def test_no_import_circle():
    cycles = _circles(_graph())
    assert not cycles, "import circles:\n" + "\n".join(cycles)


def test_the_package_init_imports_nothing_of_its_own():
    assert not _imports("cosim", PKG / "__init__.py", set(_modules()))


def test_no_job_touches_another_objects_private_members():
    """`obj._name` in a job or the CLI, where obj is not self/cls: a job uses the public API
    and the chain's hooks, never a block's or the loop's privates."""
    bad = []
    for path in [*(PKG / "jobs").glob("*.py"), PKG / "cli.py"]:
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if (
                isinstance(node, ast.Attribute)
                and node.attr.startswith("_")
                and not node.attr.startswith("__")
                and not (isinstance(node.value, ast.Name) and node.value.id in ("self", "cls"))
            ):
                bad.append(f"{path.relative_to(ROOT)}:{node.lineno}: .{node.attr}")
    assert not bad, "private members used by jobs:\n" + "\n".join(bad)


def test_the_contract_sees_a_circle_and_an_upward_import(tmp_path):
    """The checks above can fail: on a made-up package with a circle and an upward import."""
    known = {"cosim.run", "cosim.config", "cosim.jobs.fly"}
    up = tmp_path / "config.py"
    up.write_text("from cosim.run import Run\n")
    back = tmp_path / "run.py"
    back.write_text("def f():\n    from cosim import config\n")
    graph = {
        "cosim.config": _imports("cosim.config", up, known),
        "cosim.run": _imports("cosim.run", back, known),
    }
    assert graph == {"cosim.config": {"cosim.run"}, "cosim.run": {"cosim.config"}}
    assert _circles(graph) == ["cosim.config -> cosim.run -> cosim.config"]
    assert [u.split(" (")[0] for u in _upward(graph)] == ["cosim.config"]
    assert "imports cosim.run" in _upward(graph)[0]


def _foreign_writes(tree: ast.AST) -> list[tuple[int, str]]:
    """Writes into the chain: an attribute of the run (`run.pilot = ...`) or of an object
    reached through another (`run.mca.step = ...`), and setattr calls. A job's own records
    (its key state, its frame statistics) are its to write."""
    out = []
    for node in ast.walk(tree):
        targets = []
        if isinstance(node, (ast.Assign, ast.AugAssign, ast.AnnAssign)):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
        for t in targets:
            for el in t.elts if isinstance(t, ast.Tuple) else [t]:
                if isinstance(el, ast.Attribute) and (
                    isinstance(el.value, ast.Attribute)
                    or (isinstance(el.value, ast.Name) and el.value.id == "run")
                ):
                    out.append((node.lineno, ast.unparse(el)))
        if isinstance(node, ast.Call) and ast.unparse(node.func) == "setattr":
            out.append((node.lineno, ast.unparse(node)))
    return sorted(out)


def test_no_job_patches_another_object():
    """A job changes the chain through its hooks (replace_pilot, add_task, wrap_stage,
    wrap_block, the platform's wrap_part), never by writing another object's attributes."""
    bad = [
        f"{path.relative_to(ROOT)}:{line}: {what}"
        for path in (PKG / "jobs").glob("*.py")
        for line, what in _foreign_writes(ast.parse(path.read_text()))
    ]
    assert not bad, "jobs writing other objects' attributes:\n" + "\n".join(bad)
    probe = "run.mca.step = t\nsetattr(p, 'x', 1)\nself.a = 1\nrun.pilot = k\nstats.n += 1\n"
    assert _foreign_writes(ast.parse(probe)) == [
        (1, "run.mca.step"),
        (2, "setattr(p, 'x', 1)"),
        (4, "run.pilot"),
    ]


def test_deferred_imports_only_in_the_cli():
    """Imports of cosim sit at the top of each module, where the contract sees the graph; the
    CLI alone defers its jobs' imports (a usage error or `cosim list` loads no simulator)."""
    deferred = []
    for name, path in _modules().items():
        if name == "cosim.cli":
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                for sub in ast.walk(node):
                    if isinstance(sub, ast.ImportFrom) and (sub.module or "").startswith("cosim"):
                        deferred.append(f"{path.relative_to(ROOT)}:{sub.lineno}")
    assert not deferred, "deferred cosim imports:\n" + "\n".join(deferred)
