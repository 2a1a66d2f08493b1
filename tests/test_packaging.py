"""`pip install .` gives a working idro: the shipped cases, rules and scenarios travel inside."""
from __future__ import annotations

import os
import subprocess
import sys
import zipfile
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent


def test_the_wheel_carries_cases_rules_and_scenarios_and_runs_from_them(tmp_path: Path) -> None:
    out = tmp_path / "wheel"
    subprocess.run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "-w", str(out), str(REPO)],
                   check=True, capture_output=True, timeout=300)
    wheel = next(out.glob("idro-*.whl"))
    names = set(zipfile.ZipFile(wheel).namelist())
    shipped = {f"idro_data/cases/{p.name}" for p in (REPO / "cases").glob("*.xml")}
    assert shipped <= names
    for needed in ("idro_data/rules/task.clp", "idro_data/rules/taxonomy.yaml",
                   "idro_data/cases/features.yaml", "idro_data/scenarios/fig7_bring_coke.yaml",
                   "engine/rtdl/schema/rtdl.xsd", "sim/worlds/default.yaml", "idro_tui/app.tcss",
                   "engine/export/export.yaml", "engine/export/bring_domain.pddl",
                   "engine/export/btcpp_common.xsd",
                   "sweeps/fault_tasks.yaml", "sweeps/planning/household.yaml",
                   "sweeps/planning/bring_skeleton.yaml"):
        assert needed in names, needed
    target = tmp_path / "site"
    subprocess.run([sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--target", str(target),
                    str(wheel)], check=True, capture_output=True, timeout=300)
    env = dict(os.environ, PYTHONPATH=str(target))
    probe = subprocess.run(
        [sys.executable, "-c", "import engine.paths as p; print(p.shipped_cases_dir())"],
        cwd=tmp_path, env=env, capture_output=True, text=True, check=True)
    assert Path(probe.stdout.strip()) == target / "idro_data" / "cases"
    listed = subprocess.run([sys.executable, "-m", "idro_tui.cli", "cases", "validate"],
                            cwd=tmp_path, env=dict(env, IDRO_CASES=str(tmp_path / "mine")),
                            capture_output=True, text=True, timeout=120)
    assert listed.returncode == 0, listed.stdout + listed.stderr
