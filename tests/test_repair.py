"""When recovery runs out, the task model repairs the plan (rules/repair.clp).

The first tests ask the rules directly (CognitiveModels, no sim); the rest run the real stack
(Session over SimRobot, through the fault campaign's run_one) with one fault each.
"""
from __future__ import annotations

from pathlib import Path

import pytest

from engine import events as ev
from engine.decisions import Adaptation, Ask, GiveUp
from engine.reuse.models import CognitiveModels
from engine.reuse.users import UserStore
from engine.robot import ObjectFact, RobotStatus
from engine.rtdl.io import parse_case
from engine.rtdl.model import AtomicAction
from sweeps import faults
from tests.test_adapt import coke_query, default_world, fig2_case

REPO = Path(__file__).resolve().parent.parent
LIB = faults.load_library()
ALIKE = {frozenset(("coke", "water")): 0.5, frozenset(("coke", "juice")): 0.4}
WATER = ObjectFact("water_bottle", "water", "bottle", "cylinder", "kitchen", 0.5)
COKE = ObjectFact("coke_can", "coke", "can", "cylinder", "kitchen", 0.35)


# ---- the rules alone -------------------------------------------------------------------------


@pytest.fixture
def models(tmp_path: Path) -> CognitiveModels:
    users = UserStore(REPO / "rules" / "users.yaml", tmp_path / "preferences.yaml")
    return CognitiveModels(users=users, similar=ALIKE)


def _status(room: str, holding: str | None = None) -> RobotStatus:
    return RobotStatus(holding, True, False, room, (0.0, 0.0, 0.0), 0.0)


def _not_found(models: CognitiveModels, room: str, *, world, repairs: int = 0, robot_room: str = "kitchen"):
    case = fig2_case()
    find = case.subtasks[0]
    find = type(find)(find.id, find.name, room, find.obj, find.actions)
    return models.exhausted(find, AtomicAction(2, "FindLocationFromVision", "far-field"),
                            f"coke not visible in the {room}", failure="not-found", obj="coke",
                            repairs=repairs, plan=case.subtasks, status=_status(robot_room), world=world)


def test_an_object_not_where_believed_is_searched_for_in_the_nearest_room_not_searched(models):
    world = default_world(COKE, WATER)
    models.start(coke_query(), fig2_case(), world)
    first = _not_found(models, "kitchen", world=world)
    assert [(d.kind, d.args.get("target")) for d in first if isinstance(d, Adaptation)] == [
        ("set-target", "living_room"), ("resume", None)]  # one door from the kitchen
    second = _not_found(models, "living_room", world=world, repairs=1, robot_room="living_room")
    assert [d.args.get("target") for d in second if d.kind == "set-target"] == ["bedroom"]
    assert not any(isinstance(d, Ask) for d in first + second)  # nothing to ask while searching


def test_every_room_searched_offers_the_most_similar_kind_the_house_has(models):
    world = default_world(COKE, WATER)
    models.start(coke_query(), fig2_case(), world)
    for i, room in enumerate(("kitchen", "living_room", "bedroom")):
        out = _not_found(models, room, world=world, repairs=i)
    asks = [d for d in out if isinstance(d, Ask)]
    assert [a.topic for a in asks] == ["substitute"]  # juice is closer, but the house has none
    assert "found no coke" in asks[0].text and "bottle of water in the kitchen" in asks[0].text
    yes = models.answered(asks[0], "yes please")
    assert [(d.kind, dict(d.args)) for d in yes if isinstance(d, Adaptation)] == [
        ("set-object", {"obj": "water", "state": "bottle"}),
        ("set-target", {"subtask": "1", "target": "kitchen"}),
        ("resume", {"subtask": "1", "from": "start"})]


def test_a_declined_substitute_ends_the_task_saying_why(models):
    world = default_world(COKE, WATER)
    models.start(coke_query(), fig2_case(), world)
    for i, room in enumerate(("kitchen", "living_room", "bedroom")):
        out = _not_found(models, room, world=world, repairs=i)
    ask = next(d for d in out if isinstance(d, Ask))
    no = models.answered(ask, "no thanks")
    stop = [d for d in no if isinstance(d, GiveUp)]
    assert len(stop) == 1 and "you did not want the water" in stop[0].reason
    assert "the kitchen, the living room and the bedroom" in stop[0].reason


def test_nothing_alike_in_the_house_stops_with_where_it_looked(models):
    world = default_world(COKE)
    models.start(coke_query(), fig2_case(), world)
    for i, room in enumerate(("kitchen", "living_room", "bedroom")):
        out = _not_found(models, room, world=world, repairs=i)
    assert [type(d) for d in out] == [GiveUp]
    assert "nothing like it" in out[0].reason


def test_repairs_stop_at_the_bound_and_the_robot_asks_instead(models):
    world = default_world(COKE, WATER)
    models.start(coke_query(), fig2_case(), world)
    out = _not_found(models, "kitchen", world=world, repairs=8)  # ?*max-repairs-per-run*
    assert not any(isinstance(d, Adaptation) and d.kind == "resume" for d in out)
    assert [d.topic for d in out if isinstance(d, Ask)] == ["retry"]


def test_a_failed_grasp_of_an_object_already_held_goes_on_after_the_grasp(models):
    world = default_world(ObjectFact("coke_can", "coke", "can", "cylinder", "kitchen", 0.35, held=True))
    case = fig2_case()
    models.start(coke_query(), case, world)
    out = models.exhausted(case.subtasks[2], case.subtasks[2].actions[4], "already holding coke_can",
                           obj="coke", plan=case.subtasks, status=_status("kitchen", "coke_can"),
                           world=world)
    assert [(d.rule, dict(d.args)) for d in out] == [
        ("continue-when-object-already-held", {"subtask": "3", "from": "next"})]


def test_a_stuck_door_to_the_object_offers_one_alike_from_a_room_reached_without_it(models):
    from engine.rtdl.model import SubTask

    here = ObjectFact("water_bottle", "water", "bottle", "cylinder", "living_room", 0.5)
    world = default_world(COKE, here)
    case = fig2_case()
    models.start(coke_query(), case, world)
    door = SubTask(7, "Open_door", "door:kitchen_door", "", (AtomicAction(1, "SwingDoor", "open"),))
    plan = (case.subtasks[0], door, *case.subtasks[1:])
    out = models.exhausted(door, door.actions[0], "door stuck", failure="stuck", obj="coke", plan=plan,
                           status=_status("living_room"), world=world)
    ask = next(d for d in out if isinstance(d, Ask))
    assert ask.text == ("The kitchen door is stuck. Shall I bring a bottle of water from the living room "
                        "instead?")
    yes = models.answered(ask, "yes")
    assert [(d.kind, dict(d.args)) for d in yes if isinstance(d, Adaptation)] == [
        ("remove-subtask", {"subtask": "7"}),
        ("set-object", {"obj": "water", "state": "bottle"}),
        ("set-target", {"subtask": "1", "target": "living_room"}),
        ("resume", {"subtask": "1", "from": "start"})]


def test_a_move_to_the_room_the_robot_is_in_already_goes_on(models):
    from engine.rtdl.model import SubTask

    world = default_world(COKE)
    case = fig2_case()
    models.start(coke_query(), case, world)
    move = SubTask(2, "Move_to_location", "kitchen", "", (AtomicAction(1, "InvokePathPlanner", "kitchen"),))
    out = models.exhausted(move, move.actions[0], "no path to kitchen", failure="no-path", obj="coke",
                           plan=case.subtasks, status=_status("kitchen"), world=world)
    assert [(d.rule, dict(d.args)) for d in out] == [
        ("continue-when-already-in-target-room", {"subtask": "2", "from": "next"})]


def test_repairs_off_loads_no_repair_rules(tmp_path):
    users = UserStore(REPO / "rules" / "users.yaml", tmp_path / "preferences.yaml")
    models = CognitiveModels(users=users, similar=ALIKE, repairs=False)
    world = default_world(COKE, WATER)
    models.start(coke_query(), fig2_case(), world)
    out = _not_found(models, "kitchen", world=world)
    assert [d.topic for d in out if isinstance(d, Ask)] == ["retry"]
    assert "look again" in out[0].text  # the interaction model still says what it could do


# ---- the real stack --------------------------------------------------------------------------


def _run(robot, tmp_path, task_id: str, fault: dict, answers=(), repairs: bool = True):
    task = next(t for t in LIB.tasks if t.id == task_id)
    spec = faults.RunSpec(0, task, "test", (fault,), tuple(answers), repairs=repairs)
    rec, events = faults.run_one(robot, spec, tmp_path / "cases", timeout_s=240.0)
    assert rec.ending in faults.CLEAN, rec.problems
    return rec, events, [e for e in events if isinstance(e, ev.Replanned)]


def _actions(events, name: str, status: str = "started") -> list[ev.ActionEvent]:
    return [e for e in events if isinstance(e, ev.ActionEvent) and e.action == name and e.status == status]


@pytest.mark.sim
def test_a_moved_object_is_found_in_another_room_and_the_case_kept_says_where(robot, tmp_path):
    rec, events, replans = _run(robot, tmp_path, "bring-coke",
                                {"kind": "moved_object", "object": "coke_can", "to": "bedroom"}, ("yes",))
    assert rec.outcome == "success", rec.reason
    assert [r.rule for r in replans] == ["search-nearest-unsearched-room"] * 2
    assert replans[0].rebound == ("1 Find_object target kitchen -> living_room",)
    assert replans[0].resume == "1.2"  # the search again, not the world-model lookup before it
    assert len(_actions(events, "FindLocationFromKB")) == 2  # the coke's once, the user's once
    kept = next(e for e in events if isinstance(e, ev.Retained))
    case = parse_case(Path(kept.path))
    assert case.subtasks[0].name == "Find_object" and case.subtasks[0].target == "bedroom"


@pytest.mark.sim
def test_a_slipped_grasp_is_grasped_again_from_a_replanned_approach(robot, tmp_path):
    rec, events, replans = _run(robot, tmp_path, "bring-cup", {"kind": "slip", "times": 2})
    assert rec.outcome == "success", rec.reason
    assert [r.rule for r in replans] == ["regrasp-after-slip"] * 2
    assert len(_actions(events, "GraspCylinder")) == 3
    assert not any(isinstance(e, ev.Question) for e in events)


@pytest.mark.sim
def test_a_one_off_fault_is_tried_again_without_asking_and_not_without_repairs(robot, tmp_path):
    fault = {"action": "Navigation", "times": 3, "value": "cup"}
    rec, events, replans = _run(robot, tmp_path, "bring-cup", fault)
    assert rec.outcome == "success", rec.reason
    assert [r.rule for r in replans] == ["retry-after-transient-fault"] * 3
    assert all(r.resume == "2.2" for r in replans)  # the drive again: its planned path still stands
    off, events_off, replans_off = _run(robot, tmp_path / "off", "bring-cup", fault, repairs=False)
    assert replans_off == [] and off.outcome == "aborted"  # asked "try again?", no one answered


@pytest.mark.sim
def test_a_blocked_path_is_planned_around(robot, tmp_path):
    # a box dropped in the open living room, between the robot and the coffee table
    rec, events, replans = _run(robot, tmp_path, "bring-book",
                                {"kind": "blocked_path", "times": 3, "at": [3.7, 2.4]})
    assert rec.outcome == "success", rec.reason
    assert {r.rule for r in replans} <= {"replan-around-blocked-path"}
    blocked = [e for e in events if isinstance(e, ev.ActionEvent) and e.reason == "blocked"]
    assert 1 <= len(blocked) <= 2  # run into once (twice at most), then around it
    assert not any(isinstance(e, ev.Question) for e in events)


@pytest.mark.sim
def test_a_missing_object_is_replaced_by_a_similar_one_on_a_yes(robot, tmp_path):
    rec, events, replans = _run(robot, tmp_path, "bring-coke",
                                {"kind": "missing_object", "object": "coke_can"}, ("yes", "yes"))
    assert rec.outcome == "success", rec.reason
    asked = [e for e in events if isinstance(e, ev.Question)]
    assert [q.rule for q in asked] == ["offer-similar-object-when-none-found"]
    assert replans[-1].rule == "use-similar-object-when-accepted"
    assert "1 Find_object object coke -> water" in replans[-1].rebound
    handed = _actions(events, "HandOver", "completed")
    assert len(handed) == 1 and robot.sim.people.handed.get("water_bottle") == "son"


@pytest.mark.sim
def test_a_missing_object_with_nothing_alike_stops_safely_and_says_where_it_looked(robot, tmp_path):
    rec, events, replans = _run(robot, tmp_path, "bring-cup",
                                {"kind": "missing_object", "object": "cup"}, ("yes",))
    assert rec.outcome == "failed"
    assert "found no cup" in rec.reason and "nothing like it" in rec.reason, rec.reason
    assert not any(isinstance(e, ev.Question) for e in events)
    assert len(replans) == 2  # searched the two other rooms, then stopped


@pytest.mark.sim
def test_no_way_round_a_blocked_doorway_offers_to_wait_and_stops_on_no(robot, tmp_path):
    rec, events, replans = _run(robot, tmp_path, "bring-cup",
                                {"kind": "blocked_path", "times": 3, "at": [5.0, 2.35]}, ("no",))
    assert rec.outcome == "failed", rec.reason
    asked = [e for e in events if isinstance(e, ev.Question)]
    assert len(asked) == 1 and "once it is clear" in asked[0].text, asked
    assert "no path" in rec.reason


@pytest.mark.sim
def test_a_stuck_door_on_the_way_offers_a_drink_from_a_room_reached_without_it(robot, tmp_path):
    """The issue's own example: the kitchen door is stuck; the bottle of water on the coffee
    table is offered instead of the coke behind it, and brought on a yes."""
    from engine.scenario import Answer, ScriptedInteraction
    from engine.session import Session
    from engine.understand.query import Context

    world = {"base": "default",
             "doors": [{"id": "kitchen", "between": ["living_room", "kitchen"], "at": [5.0, 2.35],
                        "width": 1.1, "open": False}],
             "objects": [{"id": "water_bottle", "kind": "water", "state": "bottle", "shape": "cylinder",
                          "on": "coffee_table", "position": [2.4, 2.35], "size": [0.035, 0.1], "mass": 0.5,
                          "color": [0.3, 0.6, 1.0]}],
             "people": {"son": {"room": "bedroom", "position": [2.9, 6.5], "yaw": -90}}}
    session = Session(robot, cases_dir=tmp_path / "cases",
                      interaction=ScriptedInteraction([Answer("yes"), Answer("yes")]),
                      context=Context(user="son", location="bedroom", time="13:00"), world=world,
                      faults=[{"kind": "stuck_door", "door": "kitchen"}])
    done = session.command("Bring me a coke")
    events = session.last_events
    asked = [e for e in events if isinstance(e, ev.Question)]
    assert asked and asked[0].rule == "offer-object-elsewhere-when-door-stuck", [q.text for q in asked]
    assert "kitchen door is stuck" in asked[0].text
    assert "bottle of water from the living room" in asked[0].text
    assert done.outcome == "success", done.reason
    replan = next(e for e in events if isinstance(e, ev.Replanned))
    assert replan.rule == "use-object-elsewhere-when-accepted"
    assert any("Open_door" in r for r in replan.removed)
    assert robot.sim.people.handed.get("water_bottle") == "son"


def test_a_person_not_found_is_no_object_to_search_the_rooms_for():
    from engine.execute.manager import _handled
    from engine.reuse.plan import Plan

    plan = Plan.from_case(fig2_case())
    query = coke_query()
    by_id = {st.id: st for st in plan.subtasks}
    assert _handled(by_id[1], plan, query) == "coke"  # Find_object of the coke
    assert _handled(by_id[2], plan, query) == "coke"  # Move_to_location to the coke
    assert _handled(by_id[4], plan, query) == ""  # Find_object of the user
    assert _handled(by_id[5], plan, query) == ""  # Move_to_location to the user
    assert _handled(by_id[6], plan, query) == "coke"  # Handover_object of the coke


@pytest.mark.sim
@pytest.mark.parametrize("task_id, to", [
    ("bring-book", [8.7, 1.8, 1.05]),  # the kitchen counter, against the wall: only its wide face shows
    ("put-away-book", "kitchen"),  # on the kitchen floor: too low for a level gripper
])
def test_a_moved_book_the_level_gripper_cannot_take_is_taken_from_above(robot, tmp_path, task_id, to):
    rec, events, replans = _run(robot, tmp_path, task_id,
                                {"kind": "moved_object", "object": "book", "to": to}, ("yes",))
    assert rec.outcome == "success", rec.reason
    plans = [e.percepts for e in _actions(events, "InvokeArmMotionPlanner", "completed")
             if e.percepts.get("plan") == "grasp"]
    assert plans and plans[-1]["grip"] == "top", plans  # pointing down, the wrist rolled
    assert not _actions(events, "PreshapeGripper", "failed")
    assert robot.status().arm_stowed and robot.status().holding is None


@pytest.mark.sim
def test_a_book_the_arm_cannot_reach_over_is_taken_level_and_folded_in_clear_of_the_table(robot, tmp_path):
    # on the kitchen table: where the robot can stand within a top grasp's reach it takes the
    # book from above (sim/approach.py tries the spots the gripper can use first); stood
    # beyond it, a level grasp takes it across its thickness, and the base backs off the table
    # before folding in
    rec, events, _ = _run(robot, tmp_path, "bring-book",
                          {"kind": "moved_object", "object": "book", "to": [6.9, 3.6, 0.9]}, ("yes",))
    assert rec.outcome == "success", rec.reason
    plans = [e.percepts for e in _actions(events, "InvokeArmMotionPlanner", "completed")
             if e.percepts.get("plan") == "grasp"]
    assert plans[-1]["grip"] in ("top", "side"), plans
    stows = [e.percepts for e in _actions(events, "StowArm", "completed") if e.percepts.get("holding")]
    assert stows and (plans[-1]["grip"] == "top" or stows[0].get("backed_off")), stows
