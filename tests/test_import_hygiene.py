"""engine/ never loads a UI or the simulator; sim/ never loads the UI (harlequin's rule)."""

from __future__ import annotations

import json
import os
import pkgutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
ENGINE_FORBIDDEN = ("textual", "rich", "mujoco", "OpenGL", "sim", "idro_tui")
SIM_FORBIDDEN = ("textual", "rich", "idro_tui")


def modules(package: str) -> list[str]:
    path = REPO / package
    found = pkgutil.walk_packages([str(path)], prefix=f"{package}.", onerror=lambda name: None)
    return [package] + [m.name for m in found if not m.name.rsplit(".", 1)[-1].startswith("_")]


def loaded_after_importing(package: str, names: list[str] | None = None) -> set[str]:
    """Top-level packages in sys.modules after importing every module of `package` (or just
    `names`) in a fresh interpreter (one for all: importing them together proves the same rule,
    faster). A sibling module another helper has not written yet is skipped, not a failure."""
    code = (
        "import importlib, json, sys\n"
        f"for m in {names or modules(package)!r}:\n"
        "    try:\n"
        "        importlib.import_module(m)\n"
        "    except ModuleNotFoundError as exc:\n"
        f"        if not (exc.name or '').startswith({package + '.'!r}):\n"
        "            raise\n"
        "print(json.dumps(sorted({m.split('.')[0] for m in sys.modules})))\n"
    )
    env = {**os.environ, "PYTHONPATH": str(REPO), "MUJOCO_GL": "osmesa"}
    done = subprocess.run(
        [sys.executable, "-c", code], cwd=REPO, env=env, capture_output=True, text=True, timeout=120
    )
    assert done.returncode == 0, done.stderr
    return set(json.loads(done.stdout.strip().splitlines()[-1]))


def test_every_engine_module_imports_neither_ui_nor_simulator() -> None:
    loaded = loaded_after_importing("engine")
    assert loaded.isdisjoint(ENGINE_FORBIDDEN), sorted(loaded & set(ENGINE_FORBIDDEN))


def test_engine_module_list_is_not_empty() -> None:
    found = modules("engine")
    assert {"engine.rtdl.io", "engine.rtdl.validate", "engine.casebase.store", "engine.rtdl.taxonomy",
            "engine.cycle", "engine.retrieve.similarity", "engine.reuse.models", "engine.reuse.roles",
            "engine.execute.manager", "engine.retain.teach", "engine.understand.command"} <= set(found)


# The CBR cycle's phases, in order: a phase may import an earlier one, never a later one.
PHASES = ("rtdl", "casebase", "understand", "retrieve", "reuse", "execute", "retain")


def test_no_phase_imports_a_later_phase() -> None:
    import ast

    wrong = []
    for i, phase in enumerate(PHASES):
        for path in sorted((REPO / "engine" / phase).glob("*.py")):
            for node in ast.walk(ast.parse(path.read_text())):
                names = [node.module or ""] if isinstance(node, ast.ImportFrom) else \
                    [a.name for a in node.names] if isinstance(node, ast.Import) else []
                for name in names:
                    parts = name.split(".")
                    if parts[0] == "engine" and len(parts) > 1 and parts[1] in PHASES[i + 1:]:
                        wrong.append(f"{path.relative_to(REPO)} imports {name}")
    assert wrong == []


@pytest.mark.skipif(not (REPO / "sim").is_dir(), reason="sim/ not present")
def test_sim_modules_do_not_import_the_ui() -> None:
    loaded = loaded_after_importing("sim")
    assert "mujoco" in loaded  # the import really happened
    assert loaded.isdisjoint(SIM_FORBIDDEN), sorted(loaded & set(SIM_FORBIDDEN))


# The planning study's optional planners load inside the calls that use them (htn_domain and
# pddl_domain exist to wrap one each), so a plain install can import the sweeps.
SWEEPS = ["sweeps", "sweeps.faults", "sweeps.generality", "sweeps.pool",
          "sweeps.planning.houses",
          "sweeps.planning.validate", "sweeps.planning.idro_side",
          "sweeps.planning.study"]
SWEEPS_FORBIDDEN = ("textual", "rich", "mujoco", "gtpyhop", "unified_planning", "cbrkit", "matplotlib")


def test_sweeps_load_neither_the_ui_nor_the_optional_planners() -> None:
    loaded = loaded_after_importing("sweeps", SWEEPS)
    assert "sweeps" in loaded and "engine" in loaded  # the import really happened
    forbidden = set(SWEEPS_FORBIDDEN) | {"idro_tui"}  # the harness is not the app's
    assert loaded.isdisjoint(forbidden), sorted(loaded & forbidden)


def _module_level_imports(path: Path, package: str) -> set[str]:
    """The project modules a file imports at module level (not inside functions)."""
    import ast

    tree = ast.parse(path.read_text())
    mod = ".".join(path.relative_to(REPO).with_suffix("").parts)
    if mod.endswith(".__init__"):
        mod = mod[: -len(".__init__")]
    base = mod.split(".") if path.name == "__init__.py" else mod.split(".")[:-1]
    found: set[str] = set()
    for node in tree.body:
        if isinstance(node, ast.If):  # TYPE_CHECKING blocks do not run
            continue
        if isinstance(node, ast.ImportFrom):
            if node.level:
                stem = base[: len(base) - node.level + 1]
                name = ".".join(stem + ([node.module] if node.module else []))
            else:
                name = node.module or ""
            found.add(name)
            found.update(f"{name}.{a.name}" for a in node.names)
        elif isinstance(node, ast.Import):
            found.update(a.name for a in node.names)
    return {n for n in found if n.split(".")[0] in PROJECT}


PROJECT = ("engine", "sim", "sweeps", "idro_tui")


def test_no_import_circle() -> None:
    """No module imports, at module level, one that imports it back (directly or around)."""
    graph: dict[str, set[str]] = {}
    for package in PROJECT:
        for path in (REPO / package).rglob("*.py"):
            mod = ".".join(path.relative_to(REPO).with_suffix("").parts).removesuffix(".__init__")
            graph[mod] = _module_level_imports(path, package)
    for mod, deps in graph.items():
        # a package's own modules importing it (its __init__) is how packages work, not a circle
        graph[mod] = {d for d in deps if d in graph and d != mod and not mod.startswith(d + ".")}
    circles = []
    state: dict[str, int] = {}

    def visit(node: str, stack: list[str]) -> None:
        state[node] = 1
        for dep in sorted(graph[node]):
            if state.get(dep) == 1:
                circles.append(" -> ".join(stack[stack.index(dep):] + [dep]) if dep in stack else dep)
            elif dep not in state:
                visit(dep, stack + [dep])
        state[node] = 2

    for mod in sorted(graph):
        if mod not in state:
            visit(mod, [mod])
    assert circles == []
