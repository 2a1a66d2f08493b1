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
    return [package] + [
        f"{package}.{m.name}" for m in pkgutil.walk_packages([str(path)]) if not m.name.startswith("_")
    ]


def loaded_after_importing(package: str) -> set[str]:
    """Top-level packages in sys.modules after importing every module of `package` in a fresh
    interpreter (one for all: importing them together proves the same rule, faster). A sibling
    module another helper has not written yet is skipped, not a failure."""
    code = (
        "import importlib, json, sys\n"
        f"for m in {modules(package)!r}:\n"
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
    assert {"engine.rtdl.io", "engine.rtdl.validate", "engine.casebase.store", "engine.rtdl.taxonomy"} <= set(found)


@pytest.mark.skipif(not (REPO / "sim").is_dir(), reason="sim/ not present")
def test_sim_modules_do_not_import_the_ui() -> None:
    loaded = loaded_after_importing("sim")
    assert "mujoco" in loaded  # the import really happened
    assert loaded.isdisjoint(SIM_FORBIDDEN), sorted(loaded & set(SIM_FORBIDDEN))
