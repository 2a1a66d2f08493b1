"""The generality grid (sweeps/generality.py): the drawn sample covers the grid, and a
small seeded slice of it, run on the real stack, ends in success or an explained refusal."""
from __future__ import annotations

import os
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

import pytest

from sweeps import generality, pool

REPO = Path(__file__).resolve().parent.parent
GRID = generality.load_grid()
SLICE_CATEGORIES = ("Carrying", "Throwing", "OpeningDoor", "Guiding", "Pulling", "Searching")


@pytest.fixture(scope="module")
def default_draw() -> list[generality.RunSpec]:
    return generality.draw_runs(1, 400)


def test_the_default_draw_covers_the_grid(default_draw):
    assert len(default_draw) >= 400
    assert {s.category for s in default_draw} == set(GRID.categories)
    assert {s.speaker for s in default_draw} == set(GRID.speakers)
    assert len(GRID.rooms) == 3 and {s.location for s in default_draw} == set(GRID.rooms)
    assert len(GRID.times) == 4 and {s.time for s in default_draw} == set(GRID.times)
    phrasings: dict[str, set[str]] = defaultdict(set)
    for s in default_draw:
        phrasings[s.category].add(s.template)
    for cat, templates in phrasings.items():
        assert len(templates) >= 4, (cat, templates)
        assert templates == set(GRID.categories[cat]["templates"]), cat


def test_the_draw_is_deterministic_by_seed(default_draw):
    assert generality.draw_runs(1, 400) == default_draw
    assert generality.draw_runs(2, 40) != generality.draw_runs(1, 40)


def test_the_grid_travels_in_the_package_and_loads_no_simulator():
    assert generality.GRID_FILE.parent == REPO / "sweeps"
    code = ("import sys, sweeps.generality, sweeps.pool, sweeps.faults\n"
            "print(sorted({m.split('.')[0] for m in sys.modules} & {'mujoco', 'textual', 'sim'}))")
    done = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True,
                          env={**os.environ, "PYTHONPATH": str(REPO)}, timeout=120, check=True)
    assert done.stdout.strip() == "[]"


def test_a_docs_section_is_replaced_and_its_notes_kept(tmp_path):
    docs = tmp_path / "benchmarks.md"
    tail = f"\n\n{pool.NOTES}\nmine\n\n## Later\n\nkept\n"
    docs.write_text("# Benchmarks\n\n## Generality\n\nold" + tail)
    pool.replace_section(docs, "## Generality", ["## Generality", "", "new"])
    assert docs.read_text() == "# Benchmarks\n\n## Generality\n\nnew" + tail


@pytest.mark.sim
def test_a_seeded_slice_ends_in_success_or_an_explained_refusal(robot, tmp_path):
    specs = generality.draw_runs(3, len(SLICE_CATEGORIES), categories=SLICE_CATEGORIES)
    assert {s.category for s in specs} == set(SLICE_CATEGORIES)
    records = [generality.run_one(robot, s, tmp_path / f"run-{s.index}", 90.0, GRID) for s in specs]
    for r in records:
        assert r.error == "", r.error
        assert r.ending in generality.GOOD, (r.spec.text, r.ending, r.reason)
        if r.ending == "refused":
            assert r.reason
    assert generality.summary(records)["exceptions"] == 0
