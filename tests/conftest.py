"""Shared fixtures: every test that writes cases gets its own copy of the seed library."""
from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest

os.environ.setdefault("MUJOCO_GL", "osmesa")
# Every sim test checks the world invariant after every action (sim/invariants.py): each
# object in exactly one place, each person in one room. `_world_stays_true` fails a test that
# broke it. Subprocesses (idro run, sweep workers) inherit the check.
os.environ.setdefault("IDRO_CHECK_WORLD", "1")
REPO = Path(__file__).resolve().parent.parent


@pytest.fixture(autouse=True)
def _world_stays_true(request: pytest.FixtureRequest):
    import sys

    invariants = sys.modules.get("sim.invariants")
    before = len(invariants.FOUND) if invariants else 0
    yield
    invariants = sys.modules.get("sim.invariants")
    found = invariants.FOUND[before:] if invariants else []
    if found and "breaks_the_world" not in request.keywords:
        del invariants.FOUND[before:]
        pytest.fail("the world invariant broke: " + " | ".join(found[:5]), pytrace=False)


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


@pytest.fixture
def parses(monkeypatch: pytest.MonkeyPatch) -> list[str]:
    """The names of the case files the case base parses from now on (engine.casebase.store
    check_file, wrapped: the real parse still runs)."""
    import engine.casebase.store as store

    seen: list[str] = []
    real = store.check_file

    def counting(path: Path, *args: object, **kwargs: object):  # type: ignore[no-untyped-def]
        seen.append(Path(path).name)
        return real(path, *args, **kwargs)  # type: ignore[arg-type]

    monkeypatch.setattr(store, "check_file", counting)
    return seen

