"""Shared fixtures: every test that writes cases gets its own copy of the seed library."""
from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest

os.environ.setdefault("MUJOCO_GL", "osmesa")
REPO = Path(__file__).resolve().parent.parent


@pytest.fixture
def case_dir(tmp_path: Path) -> Path:
    """A writable copy of the shipped case library (tests never write into cases/)."""
    dst = tmp_path / "cases"
    shutil.copytree(REPO / "cases", dst)
    return dst


@pytest.fixture(autouse=True)
def _isolated_user_state(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Point the user's case base and learned state at a temporary directory."""
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "xdg"))
    monkeypatch.delenv("IDRO_CASES", raising=False)


@pytest.fixture(scope="module")
def robot():
    """One simulated robot per test module (sim tests reset its world per test)."""
    from sim import SimRobot

    with SimRobot() as r:
        yield r
