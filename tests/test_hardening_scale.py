"""Issue 27 item 9: `idro cases stats` looks a case's neighbours up among its own task's cases
only (an index per category), which must give the very statistics one index over all gave."""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from engine.casebase.stats import case_stats
from engine.casebase.store import CaseBase, needs_seeding
from engine.retrieve.features import FeatureModel
from engine.retrieve.similarity import Retriever
from engine.rtdl.model import ContextFeature


def test_stats_per_category_equal_stats_over_one_index(case_dir: Path) -> None:
    cb = CaseBase(case_dir)
    for i, case in enumerate(list(cb)[:12]):  # near-copies of a few cases, in several categories
        context = tuple(ContextFeature(f.name, f.type, f"01:0{i % 10}" if f.name == "Time" else f.value)
                        for f in case.context)
        cb.add(replace(case, id=f"{case.id}-again", context=context))
    model = FeatureModel.load(case_dir)
    whole = case_stats(cb.cases, Retriever.from_cases(cb.cases.values(), model), model, 0.1)
    split = case_stats(cb.cases, lambda cases: Retriever.from_cases(cases, model), model, 0.1)
    assert split == whole and whole.near_copies


def test_a_case_base_needs_seeding_until_it_holds_a_case_file(tmp_path: Path) -> None:
    assert needs_seeding(tmp_path / "missing")
    assert needs_seeding(tmp_path)
    (tmp_path / ".hidden.xml").write_text("")
    (tmp_path / "notes.txt").write_text("")
    assert needs_seeding(tmp_path)
    (tmp_path / "a.xml").write_text("<CASE/>")
    assert not needs_seeding(tmp_path)
