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
SWEEPS = ["idro_tui.sweeps", "idro_tui.sweeps.faults", "idro_tui.sweeps.generality", "idro_tui.sweeps.pool",
          "idro_tui.sweeps.planning.houses",
          "idro_tui.sweeps.planning.validate", "idro_tui.sweeps.planning.idro_side",
          "idro_tui.sweeps.planning.study"]
SWEEPS_FORBIDDEN = ("textual", "rich", "mujoco", "gtpyhop", "unified_planning", "cbrkit", "matplotlib")


def test_sweeps_load_neither_the_ui_nor_the_optional_planners() -> None:
    loaded = loaded_after_importing("idro_tui", SWEEPS)
    assert "idro_tui" in loaded and "engine" in loaded  # the import really happened
    assert loaded.isdisjoint(SWEEPS_FORBIDDEN), sorted(loaded & set(SWEEPS_FORBIDDEN))
