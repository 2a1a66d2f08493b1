"""The learning-curve benchmark (issue 13): its sequence, and what one session learns over it."""
from __future__ import annotations

from collections import Counter
from pathlib import Path

import pytest

from sweeps.learning import (
    VARIANTS,
    Command,
    Step,
    VariantRun,
    blocks,
    draw_sequence,
    halves,
    load_plan,
    run_sequence,
    targets,
)


def test_the_sequence_is_the_same_for_a_seed_and_another_for_another_seed() -> None:
    a, b, c = draw_sequence(1), draw_sequence(1), draw_sequence(2)
    assert a == b
    assert [x.text for x in a] != [x.text for x in c]
    assert len(a) == load_plan().commands == 100


def test_the_sequence_teaches_the_untaught_tasks_early_and_asks_for_them_again() -> None:
    plan = load_plan()
    seq = draw_sequence(1)
    for task in plan.taught:
        mine = [c for c in seq if c.taught == task.name]
        assert len(mine) == task.commands
        assert all(c.demonstration == task.demonstration and c.demonstration for c in mine)
        assert mine[0].text == task.phrasings[0]  # said the teachable way when it is new
        assert mine[0].index < plan.teach_before - 1
        assert any(c.index >= len(seq) // 2 for c in mine[1:])  # and again in the second half
    grid = [c for c in seq if c.spec is not None]
    assert all(not c.demonstration for c in grid)
    assert len({c.speaker for c in seq}) >= 5 and len({c.location for c in seq}) == 3
    assert len({c.time for c in seq}) >= 4 and len({c.category for c in grid}) >= 8
    repeats = Counter((c.category, c.spec.obj, c.spec.door, c.spec.room, c.spec.person, c.speaker)
                      for c in grid)
    assert max(repeats.values()) >= 3  # the household's habits come back
    assert len({c.text for c in grid}) > len(repeats)  # ... in other words


def test_the_targets_compare_the_halves_and_the_ablations() -> None:
    def steps(burden: list[int], ok: int) -> list[Step]:
        return [Step(i, "x", "Carrying", "", "son", "success" if i < ok else "failed",
                     questions=["q"] * b, case_count=44 + i // 10) for i, b in enumerate(burden)]

    full = VariantRun("full", 44, steps([1] * 50 + [0] * 50, 100))
    worse = VariantRun("no retain", 44, steps([1] * 100, 100))
    same = VariantRun("replay", 44, steps([1] * 50 + [0] * 50, 100))
    t = targets({"full": full, "no retain": worse, "replay": same})
    assert t["curve"]["met"] and t["new_cases"]["count"] == 9
    assert t["ablations"]["no retain"]["met"] and not t["ablations"]["replay"]["met"]
    assert not t["met"]
    assert [b.questions for b in blocks(full.steps)][:6] == [10] * 5 + [0]
    assert halves(full.steps)[1].burden == 0


# ---- in the sim: one session over a few commands -------------------------------------------


def _say(index: int, text: str, speaker: str = "son", room: str = "bedroom", time: str = "01:00",
         demonstration: tuple[str, ...] = (), taught: str = "") -> Command:
    return Command(index, text, "Watering" if taught else "Carrying", speaker, room, time,
                   {"base": "default"}, taught, demonstration)


COKE = _say(0, "Bring me a coke")
WATER = load_plan().taught[0]


@pytest.mark.sim
def test_a_repeated_command_updates_its_case_and_asks_nothing(robot, tmp_path: Path) -> None:
    seq = [_say(0, WATER.phrasings[0], "father", "bedroom", "10:00", WATER.demonstration, WATER.name),
           _say(1, WATER.phrasings[1], "mother", "kitchen", "14:00", WATER.demonstration, WATER.name),
           COKE, _say(3, "Bring me a coke")]
    steps, stuck = run_sequence(robot, seq, tmp_path / "cases", VARIANTS["full"])
    assert not stuck and [s.ending for s in steps] == ["success"] * 4, [s.reason for s in steps]
    taught, again, coke, coke2 = steps
    assert taught.demonstrations == 1 and taught.retained == "new"
    assert again.demonstrations == 0 and again.case_id == taught.kept  # retrieved like any case
    assert again.retained == "updated" and again.case_count == taught.case_count
    # "is a can of coke O.K.?" (Fig. 7): the can is a new case (step 20), retrieved next time
    assert coke.questions and coke.retained == "new" and coke.kept == "bring-can-of-coke-to-son"
    assert coke.case_count == taught.case_count + 1
    assert not coke2.questions and coke2.case_id == coke.kept and coke2.retained == "updated"
    assert coke2.kept == coke.kept and coke2.case_count == coke.case_count


@pytest.mark.sim
def test_each_ablation_switch_takes_effect(robot, tmp_path: Path) -> None:
    no_retain, _ = run_sequence(robot, [COKE, COKE], tmp_path / "a", VARIANTS["no retain"])
    assert [s.retained for s in no_retain] == ["", ""]
    assert no_retain[0].case_count == no_retain[1].case_count
    assert no_retain[0].questions and not no_retain[1].questions  # the preference was learned
    assert [s.preferred for s in no_retain] == [0, 1]  # ... and read instead of asking

    forgetful, _ = run_sequence(robot, [COKE, COKE], tmp_path / "d", VARIANTS["no preferences"])
    assert forgetful[0].questions and not forgetful[1].questions  # the retained can case holds it
    assert [s.retained for s in forgetful] == ["new", "updated"]
    assert [s.preferred for s in forgetful] == [0, 0]

    no_prefs, _ = run_sequence(robot, [COKE, COKE], tmp_path / "b",
                               VARIANTS["no retain + no preferences"])
    assert no_prefs[0].questions and no_prefs[1].questions  # nothing learned: asked again
    assert [s.preferred for s in no_prefs] == [0, 0]
    assert not (tmp_path / "b" / "preferences.yaml").exists()

    replay, _ = run_sequence(robot, [COKE], tmp_path / "c", VARIANTS["replay"])
    assert replay[0].case_id == "bring-glass-of-coke" and not replay[0].questions  # no models ask


@pytest.mark.sim
def test_a_yes_to_vacuuming_late_is_not_asked_again_unless_preferences_are_off(
        robot, tmp_path: Path) -> None:
    late = [Command(i, text, "Vacuuming", "father", "living_room", time, {"base": "default"})
            for i, (text, time) in enumerate([("Vacuum the lounge", "23:40"),
                                              ("Clean the living room floor", "00:30")])]
    full, _ = run_sequence(robot, late, tmp_path / "a", VARIANTS["full"])
    assert [s.ending for s in full] == ["success"] * 2, [s.reason for s in full]
    assert full[0].questions and not full[1].questions
    assert [s.preferred for s in full] == [0, 1]  # the standing consent, read instead of asking
    forgetful, _ = run_sequence(robot, late, tmp_path / "b", VARIANTS["no preferences"])
    assert forgetful[0].questions and forgetful[1].questions
