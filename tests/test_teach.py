"""Teaching by text demonstration: plain-words steps become sub-tasks, actions and a valid case."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from datetime import datetime
from pathlib import Path

import pytest

from engine.retain.teach import (
    TEACH_THRESHOLD,
    MappedStep,
    StepMapper,
    Unmapped,
    build_case,
    category_for,
    render_tree,
)
from engine.rtdl.io import parse_case, write_case
from engine.rtdl.model import Case
from engine.rtdl.taxonomy import Taxonomy
from engine.rtdl.validate import validate_case
from engine.understand.query import Context, Query

REPO = Path(__file__).resolve().parent.parent
WATERING = ["find the watering can", "grasp it", "go to the plant", "pour water", "put the can back"]


@pytest.fixture(scope="module")
def mapper() -> StepMapper:
    return StepMapper(Taxonomy.load(), None, locations={"watering_can": "kitchen"})


def _map_all(mapper: StepMapper, steps: list[str]) -> list[MappedStep]:
    mapped: list[MappedStep] = []
    for text in steps:
        step = mapper.map_step(text, mapped)
        assert isinstance(step, MappedStep), step
        mapped.append(step)
    return mapped


def _names(step: MappedStep) -> list[str]:
    return [name for name, _ in step.actions]


def _watering_case(mapper: StepMapper) -> Case:
    query = Query("water the plant", "", context=Context("father", "living_room", "10:00", "calm"))
    return build_case("water the plant", query, _map_all(mapper, WATERING), "water-the-plant")


def test_the_papers_fig4_pair_is_close_enough_to_adapt_rather_than_teach() -> None:
    from engine.retrieve.similarity import Retriever
    from engine.rtdl.model import ContextFeature

    cup = Case("fig4-cup", "Carrying", "cup", "glass", context=tuple(
        ContextFeature(n, t, v) for n, t, v in (
            ("Location", "string", "bedroom"), ("Identity", "string", "father"),
            ("Time", "time", "01:00"), ("Target", "string", "kitchen"), ("Noise", "string", "calm"))))
    query = {"Location": "bedroom", "Identity": "father", "Time": "00:00", "TaskCategory": "Carrying",
             "Target": "kitchen", "Object": "coke", "State": "can", "Noise": "calm"}
    nothing_alike = {"Location": "kitchen", "Identity": "guest", "Time": "13:00",
                     "TaskCategory": "Vacuuming", "Target": "bedroom", "Object": "book",
                     "State": "box", "Noise": "noisy"}
    retriever = Retriever.from_cases([cup])
    assert retriever.retrieve(query, k=1)[0].distance < TEACH_THRESHOLD
    assert retriever.retrieve(nothing_alike, k=1)[0].distance > TEACH_THRESHOLD


def test_find_step_maps_to_find_object_with_far_field_vision(mapper: StepMapper) -> None:
    step = mapper.map_step("find the watering can", [])
    assert isinstance(step, MappedStep)
    assert (step.subtask, step.obj, step.target) == ("Find_object", "watering_can", "kitchen")
    assert step.actions == (("FindLocationFromKB", ""), ("FindLocationFromVision", "far-field"))
    assert step.score == 100


def test_grasp_it_takes_the_previous_object_and_moves_there_first(mapper: StepMapper) -> None:
    found = mapper.map_step("find the watering can", [])
    assert isinstance(found, MappedStep)
    step = mapper.map_step("grasp it", [found])
    assert isinstance(step, MappedStep)
    assert step.subtask == "Grasp_object" and step.obj == "watering_can"
    assert _names(step) == ["CalculateGraspType", "InvokeArmMotionPlanner", "MoveArm",
                            "PreshapeGripper", "Grasp", "StowArm"]
    assert [(lead.subtask, lead.target) for lead in step.lead] == [("Move_to_location", "watering_can")]


def test_pour_water_pours_the_held_can_where_the_robot_is(mapper: StepMapper) -> None:
    *_, pour, back = _map_all(mapper, WATERING)
    assert (pour.subtask, pour.target, pour.obj) == ("Pour_liquid", "plant", "watering_can")
    assert _names(pour) == ["InvokeArmMotionPlanner", "Pour", "CheckQuantityWater"]
    # "back" is where it was taken from: the room it was found in, where the robot puts a held
    # object on the top it came from (not the can placed at itself)
    assert (back.subtask, back.obj, back.target) == ("Place_object", "watering_can", "kitchen")
    assert [(lead.subtask, lead.target) for lead in back.lead] == [("Move_to_location", "kitchen")]


def test_put_it_back_with_no_known_origin_names_the_object_the_robot_resolves() -> None:
    """Without the world (no rooms known), the object's own kind: the robot resolves it to
    where it last saw the object."""
    *_, back = _map_all(StepMapper(Taxonomy.load(), None), WATERING)
    assert (back.subtask, back.target) == ("Place_object", "watering_can")


@pytest.mark.parametrize("text, previous, command", [
    ("Bring me a coke", [], True),                      # gives away what it does not hold
    ("Bring me a coke", WATERING[:2], True),
    ("where did I leave my book", WATERING[:2], True),  # a task, and no step
    ("take me to the kitchen", WATERING[:2], True),
    ("find the watering can", [], False),
    ("bring it to me", WATERING[:2], False),            # the held can: a step
    ("put the can back", WATERING[:4], False),
    ("vacuum the bedroom", [], False),                  # a step of a cleaning task too
    ("go to the plant", WATERING[:2], False),
])
def test_a_step_that_reads_like_a_new_command(mapper: StepMapper, text: str, previous: list[str],
                                               command: bool) -> None:
    from engine.retain.teach import reads_like_a_command
    from engine.understand.lexicon import Lexicon
    from engine.understand.query import Context

    context = Context(user="father", location="bedroom", time="12:00", noise="calm")
    assert reads_like_a_command(text, previous, mapper, Lexicon.load(), context) is command


def test_bring_it_to_me_goes_to_the_user_and_hands_over(mapper: StepMapper) -> None:
    steps = _map_all(mapper, ["find the book", "grasp it", "bring it to me"])
    bring = steps[-1]
    assert (bring.subtask, bring.obj, bring.target) == ("Handover_object", "book", "user")
    assert [(lead.subtask, lead.target) for lead in bring.lead] == [("Move_to_location", "user")]


def test_no_lead_move_when_the_robot_is_already_there(mapper: StepMapper) -> None:
    steps = _map_all(mapper, ["find the book", "grasp it", "go to the user", "give it to me"])
    assert steps[-1].subtask == "Handover_object" and steps[-1].lead == ()


def test_throw_it_away_goes_to_the_wastebasket(mapper: StepMapper) -> None:
    steps = _map_all(mapper, ["grasp the cup", "throw it away"])
    assert (steps[-1].subtask, steps[-1].target, steps[-1].obj) == ("Throw_object", "wastebasket", "cup")


def test_named_place_after_the_object_is_the_target(mapper: StepMapper) -> None:
    steps = _map_all(mapper, ["grasp the book", "put it on the bookshelf"])
    assert (steps[-1].subtask, steps[-1].target) == ("Place_object", "shelf")


def test_a_typo_in_the_verb_still_maps_with_a_lower_score(mapper: StepMapper) -> None:
    step = mapper.map_step("grap the cup", [])
    assert isinstance(step, MappedStep) and step.subtask == "Grasp_object"
    assert 75 <= step.score < 100
    assert step.alternatives and step.alternatives[0][0] != "Grasp_object"


def test_room_door_and_synonym_targets_are_canonical(mapper: StepMapper) -> None:
    door = mapper.map_step("open the bedroom door", [])
    room = mapper.map_step("go to the living room", [])
    assert isinstance(door, MappedStep) and door.target == "door:bedroom"
    assert isinstance(room, MappedStep) and room.target == "living_room"


def test_a_step_that_maps_to_nothing_suggests_three_phrases(mapper: StepMapper) -> None:
    step = mapper.map_step("juggle the oranges", [])
    assert isinstance(step, Unmapped)
    assert step.text == "juggle the oranges" and len(step.suggestions) == 3
    assert isinstance(mapper.map_step("   ", []), Unmapped)


def test_taught_case_has_ids_recovery_context_and_provenance(mapper: StepMapper) -> None:
    case = _watering_case(mapper)
    assert [st.id for st in case.subtasks] == list(range(1, len(case.subtasks) + 1))
    assert [st.name for st in case.subtasks] == [
        "Find_object", "Move_to_location", "Grasp_object", "Move_to_location", "Pour_liquid",
        "Move_to_location", "Place_object"]
    grasp = case.subtasks[2]
    preshape = next(a for a in grasp.actions if a.name == "PreshapeGripper")
    planner = next(a for a in grasp.actions if a.name == "InvokeArmMotionPlanner")
    assert preshape.on_failure is not None and preshape.on_failure.target == f"3.{planner.id}"
    navigation = case.subtasks[1].actions[1]
    assert navigation.name == "Navigation" and navigation.on_failure.target == "2.1"
    assert case.task_category == "Watering" and case.obj == "watering_can"
    assert case.feature("Target") == "plant" and case.feature("Identity") == "father"
    assert case.feature("Time") == "10:00" and case.feature("Location") == "living_room"
    assert case.provenance.source == "taught" and case.description == "water the plant"
    datetime.fromisoformat(case.provenance.created or "")


def test_taught_case_is_valid_rtdl_and_round_trips(mapper: StepMapper) -> None:
    case = _watering_case(mapper)
    assert validate_case(case, {}, Taxonomy.load()) == []
    again = parse_case(write_case(case))
    assert again.subtasks == case.subtasks and again.task_category == "Watering"


def test_query_category_wins_and_unknown_verbs_get_a_gerund() -> None:
    assert category_for("water the plant") == "Watering"
    assert category_for("feed the cat") == "Feeding"
    assert category_for("mop the floor") == "Mopping"
    assert category_for("wipe the table") == "Wiping"
    mapper = StepMapper()
    steps = _map_all(mapper, ["find the coke", "grasp it", "bring it to me"])
    case = build_case("fetch a coke", Query("fetch a coke", "Carrying", obj="coke"), steps, "t1")
    assert case.task_category == "Carrying" and case.obj == "coke"


def test_render_tree_shows_every_subtask_and_action(mapper: StepMapper) -> None:
    case = _watering_case(mapper)
    lines = render_tree(case)
    assert lines[0].startswith("water-the-plant: Watering")
    assert sum(1 for line in lines if line.lstrip()[:2].rstrip(".").isdigit() and ". " in line) == 7
    assert any("Pour" in line for line in lines)
    assert any("on failure: back to 3.2" in line for line in lines)


def _run(scenario: Path, cases: Path) -> tuple[int, list[dict], str]:
    env = {**os.environ, "MUJOCO_GL": "osmesa"}
    proc = subprocess.run([sys.executable, "-m", "idro_tui.cli", "run", str(scenario), "--json",
                           "--cases", str(cases)], cwd=REPO, env=env, capture_output=True,
                          text=True, timeout=300)
    return proc.returncode, [json.loads(line) for line in proc.stdout.splitlines()], proc.stderr


@pytest.mark.sim
def test_teach_scenario_learns_the_task_and_the_next_request_reuses_it(tmp_path: Path) -> None:
    cases = tmp_path / "cases"
    code, events, err = _run(REPO / "scenarios" / "teach_water_plant.yaml", cases)
    assert code == 0, (err, events[-3:])
    taught = next(e for e in events if e["event"] == "taught")
    assert taught["steps"] == WATERING
    assert any(e["event"] == "retained" and e["novel"] for e in events)
    assert (cases / f"{taught['case_id']}.xml").is_file()
    assert not (REPO / "cases" / f"{taught['case_id']}.xml").exists()
    pours = [e for e in events if e["event"] == "action" and e["action"] == "Pour"]
    assert pours and pours[-1]["status"] == "completed"

    again = tmp_path / "again.yaml"
    again.write_text("user: father\ncontext: {location: bedroom, time: '11:00'}\n"
                     "turns: [say: water the plant]\n", encoding="utf-8")
    code, events, err = _run(again, cases)
    assert code == 0, (err, events[-3:])
    assert not any(e["event"] == "question" and e["id"] == "teach" for e in events)
    assert events[-1] == {"event": "done", "outcome": "success", "reason": ""}
