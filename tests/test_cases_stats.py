"""`idro cases stats` (issue 13): cases per category and provenance, growth, the nearest-neighbour
distance by the retrieval's own distance, uses per case; on the shipped cases and on a case base
that retained, updated and was taught."""

from __future__ import annotations

import json
import shutil
from dataclasses import replace
from pathlib import Path

import pytest

from engine.casebase.stats import case_stats
from engine.casebase.store import CaseBase
from engine.retain.novelty import performed_case, record_use
from engine.retrieve.features import FeatureModel
from engine.retrieve.similarity import Retriever
from engine.rtdl.model import Provenance, Use
from engine.understand.lexicon import Lexicon
from engine.understand.query import Context, Query
from idro_tui.cli import main

REPO = Path(__file__).resolve().parent.parent


def _stats(cb: CaseBase):  # noqa: ANN202 - the engine's Stats
    lexicon = Lexicon.load()
    model = FeatureModel.load(cb.directory, lexicon=lexicon)
    retriever = Retriever.from_cases(cb.cases.values(), model, lexicon)
    return case_stats(cb.cases, retriever, model), retriever, model


@pytest.fixture
def grown(tmp_path: Path) -> CaseBase:
    """A copy of the shipped cases that retained a can of coke for the son, recorded two uses of
    bring-cup-to-son and was taught to water the plant."""
    directory = tmp_path / "cases"
    shutil.copytree(REPO / "cases", directory)
    cb = CaseBase(directory)
    glass = cb.get("bring-glass-of-coke")
    query = Query("Bring me a coke", "Carrying", obj="coke", state="can", container="can", target="kitchen",
                  context=Context("son", "bedroom", "19:30"))
    cb.add(performed_case(glass, glass.subtasks, query, [], "bring-coke-can-to-son"), retained=True)
    cup = cb.get("bring-cup-to-son")
    for when in ("2025-01-02T08:00:00+00:00", "2025-01-03T14:00:00+00:00"):
        cup = record_use(cup, Use(when, "son", "bedroom", when[11:16], "success", "Bring me the cup"))
    cb.update(cup)
    find = cb.get("find-coke")
    cb.add(replace(find, id="water-the-plant", task_category="Watering", description="water the plant",
                   provenance=Provenance(source="taught", created="2025-01-03T10:00:00+00:00")))
    return CaseBase(directory)  # read back from disk


def test_shipped_cases_are_all_hand_written_unused_and_without_growth() -> None:
    cb = CaseBase(REPO / "cases")
    stats, _, _ = _stats(cb)
    assert len(stats.cases) == len(cb)
    assert stats.by_origin() == {"hand-written": len(cb), "retained": 0, "taught": 0, "updated": 0}
    per_category = stats.by_category()
    assert sum(row["cases"] for row in per_category.values()) == len(cb)
    assert per_category["Carrying"]["cases"] == sum(c.task_category == "Carrying" for c in cb)
    assert stats.growth == () and stats.dated == 0
    assert stats.uses_histogram()["0"] == len(cb) and not stats.most_used()


def test_each_case_is_measured_against_its_nearest_case_of_the_same_task() -> None:
    cb = CaseBase(REPO / "cases")
    stats, retriever, model = _stats(cb)
    assert not stats.alone()  # every shipped task has at least two cases
    for c in stats.cases:
        near = cb.get(c.nearest)
        assert near.task_category == c.category and near.id != c.id
        # the retrieval's own distance for a command with the case's features
        explained = retriever.explain(c.nearest, model.case_values(cb.get(c.id)))
        assert c.distance == pytest.approx(explained.distance)
    summary = stats.distance_summary()
    assert 0 < summary["min"] <= summary["median"] <= summary["max"] <= 1
    assert sum(n for _, _, n in stats.histogram()) == len(cb)


def test_a_retained_an_updated_and_a_taught_case_are_counted_and_dated(grown: CaseBase) -> None:
    stats, _, _ = _stats(grown)
    shipped = len(list((REPO / "cases").glob("*.xml")))
    assert stats.by_origin() == {"hand-written": shipped, "retained": 1, "taught": 1, "updated": 1}
    assert stats.by_category()["Watering"] == {"cases": 1, "taught": 1, "updated": 0, "uses": 0}
    carrying = stats.by_category()["Carrying"]
    assert carrying["retained"] == 1 and carrying["updated"] == 1 and carrying["uses"] == 2
    # growth: the two days of uses and the taught case; the retained case is dated today
    days = {d.date: d for d in stats.growth}
    assert days["2025-01-02"].uses == 1 and days["2025-01-02"].total == shipped
    assert days["2025-01-03"].taught == 1 and days["2025-01-03"].uses == 1
    assert sum(d.retained for d in stats.growth) == 1 and stats.growth[-1].total == shipped + 2
    assert stats.dated == 2
    by_id = {c.id: c for c in stats.cases}
    assert by_id["bring-cup-to-son"].uses == 2 and by_id["bring-cup-to-son"].updated
    assert [c.id for c in stats.most_used()] == ["bring-cup-to-son"]
    # the near-copy is the closest pair; a taught task alone in its category has no neighbour
    assert {stats.closest(1)[0].id, stats.closest(1)[0].nearest} == {"bring-coke-can-to-son",
                                                                     "bring-glass-of-coke"}
    assert stats.alone() == ["water-the-plant"] and by_id["water-the-plant"].distance is None


def test_cli_stats_prints_the_tables_and_json(grown: CaseBase, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["cases", "stats", "--cases", str(grown.directory)]) == 0
    out = capsys.readouterr().out
    for text in ("task category", "retained", "taught", "Watering", "nearest-neighbour distance",
                 "the closest pairs", "bring-coke-can-to-son", "2025-01-03", "the most used cases",
                 "alone in their task category: water-the-plant"):
        assert text in out, text
    assert main(["cases", "stats", "--json", "--cases", str(grown.directory)]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["by_provenance"]["retained"] == 1 and data["uses"]["total"] == 2
    assert data["nearest_distance"]["alone"] == ["water-the-plant"]
    assert {c["id"] for c in data["per_case"]} == set(grown.cases)


def test_cli_stats_on_a_missing_directory_is_one_line(tmp_path: Path,
                                                     capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["cases", "stats", "--cases", str(tmp_path / "nowhere")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "does not exist" in err and "nowhere" in err


def test_growth_is_per_hour_when_everything_happened_on_one_day(tmp_path: Path) -> None:
    directory = tmp_path / "cases"
    shutil.copytree(REPO / "cases", directory)
    cb = CaseBase(directory)
    cup = cb.get("bring-cup-to-son")
    cb.add(replace(cup, id="bring-cup-to-mother",
                   provenance=Provenance(source="derived", derived_from=cup.id,
                                         created="2025-02-01T09:15:00+00:00")), retained=True)
    cb.update(record_use(cup, Use("2025-02-01T11:40:00+00:00", "son", "bedroom", "11:40")))
    stats, _, _ = _stats(CaseBase(directory))
    assert [(d.date, d.retained, d.uses) for d in stats.growth] == [("2025-02-01 09:00", 1, 0),
                                                                     ("2025-02-01 11:00", 0, 1)]
