"""A pull of what the gripper cannot hold (too heavy, too wide) but the robot can push: the
needs model adapts the plan (rules/needs.clp push-from-the-far-side-what-the-gripper-cannot-hold):
the robot stands on the object's far side from the person and pushes it toward them, stopping
short of them. What it can neither hold nor push, or whose far side it cannot get to, is refused
with the reason."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from engine import events as ev
from engine.decisions import Adaptation, Refuse
from engine.reuse.models import CognitiveModels
from engine.reuse.plan import Plan
from engine.reuse.users import UserStore
from engine.robot import ObjectFact, WorldFacts
from engine.rtdl.model import AtomicAction as A
from engine.rtdl.model import Case, Recovery
from engine.rtdl.model import ContextFeature as F
from engine.rtdl.model import SubTask as S
from engine.rtdl.taxonomy import Taxonomy
from engine.scenario import Answer, ScriptedInteraction
from engine.session import Session
from engine.understand.query import Context, Query

REPO = Path(__file__).resolve().parent.parent
RULE = "push-from-the-far-side-what-the-gripper-cannot-hold"


# ---- the needs model (real CLIPS) -------------------------------------------------------------

def pull_case(kind: str, distance: str = "0.15") -> Case:
    """A pull case already bound to `kind` (engine/reuse/roles.py binds before the rules run)."""
    return Case(
        f"pull-{kind}-closer", "Pulling", kind, "box", "",
        (F("Location", "string", "living_room"), F("Identity", "string", "father"),
         F("Time", "time", "16:00"), F("Target", "string", "living_room")),
        (S(1, "Find_object", "living_room", kind,
           (A(1, "FindLocationFromKB", kind), A(2, "FindLocationFromVision", "far-field"))),
         S(2, "Move_to_location", kind, "",
           (A(1, "InvokePathPlanner", kind), A(2, "Navigation", kind),
            A(3, "FindLocationFromVision", "near-field", Recovery("2.1", 2)))),
         S(3, "Grasp_object", "", kind,
           (A(1, "CalculateGraspType", "box"), A(2, "InvokeArmMotionPlanner", kind),
            A(3, "MoveArm", kind), A(4, "PreshapeGripper", "box"), A(5, "GraspBox", kind),
            A(6, "StowArm"))),
         S(4, "Pull_object", "", kind,
           (A(1, "PullWithArm", distance), A(2, "Release"), A(3, "CheckStability"), A(4, "StowArm")))),
    )


def world(*objects: ObjectFact) -> WorldFacts:
    return WorldFacts(rooms=("living_room", "kitchen"), objects=objects, doors=(),
                      people={"son": "living_room", "grandmother": "living_room"},
                      robot_room="living_room")


def query(kind: str, user: str = "son", person: str = "") -> Query:
    return Query(f"pull the {kind} over", "Pulling", kind, person=person,
                 context=Context(user=user, location="living_room", time="16:00"))


@pytest.fixture
def models(tmp_path: Path) -> CognitiveModels:
    return CognitiveModels(users=UserStore(REPO / "rules" / "users.yaml", tmp_path / "prefs.yaml"))


def adapted(models: CognitiveModels, kind: str, thing: ObjectFact, **q: str) -> list:
    return models.start(query(kind, **q), pull_case(kind), world(thing))


def test_a_crate_too_heavy_to_hold_is_pushed_to_the_speaker_from_its_far_side(models) -> None:
    # any kind: the rule reads the thing's mass and the body's limits, not the word
    decisions = adapted(models, "crate", ObjectFact("crate", "crate", "box", "box", "living_room", 5.0))
    mine = [d for d in decisions if d.rule == RULE]
    assert all(isinstance(d, Adaptation) and d.model == "needs" for d in mine)
    assert not [d for d in decisions if isinstance(d, Refuse)]
    assert mine[0].change == ("The crate is too heavy for my gripper: I will push it toward you "
                              "from its far side")
    assert "5.0 kg" in mine[0].why and "1.5 kg" in mine[0].why
    plan = Plan.from_case(pull_case("crate"))
    for d in mine:
        plan.apply(d, Taxonomy.load())
    assert [(st.name, st.target) for st in plan.subtasks] == [
        ("Find_object", "living_room"), ("Move_to_location", "far-side:user"), ("Pull_object", "user")]
    assert [(a.name, a.value) for a in plan.subtasks[2].actions] == [
        ("PushWithArm", "0.15"), ("CheckStability", ""), ("StowArm", "")]


def test_a_light_box_too_wide_for_the_gripper_is_pushed_to_the_person_named(models) -> None:
    wide = ObjectFact("box1", "parcel", "box", "box", "living_room", 1.0, width=0.3, fits_gripper=False)
    mine = [d for d in adapted(models, "parcel", wide, person="grandmother") if d.rule == RULE]
    assert mine[0].change == ("The parcel is too wide for my gripper: I will push it toward the "
                              "grandmother from its far side")
    assert {d.args.get("target") for d in mine if d.kind == "set-target"} == {"far-side:grandmother",
                                                                             "grandmother"}


def test_what_is_too_heavy_to_push_as_well_is_still_refused(models) -> None:
    decisions = adapted(models, "crate", ObjectFact("crate", "crate", "box", "box", "living_room", 20.0))
    assert not [d for d in decisions if d.rule == RULE]
    refusal = next(d for d in decisions if isinstance(d, Refuse))
    assert refusal.rule == "refuse-over-payload"
    assert "20.0 kg" in refusal.reason and "push at most 8 kg" in refusal.reason


@pytest.mark.parametrize(("kind", "mass"), [("cup", 0.2), ("book", 0.4), ("water", 0.5)])
def test_what_the_gripper_holds_is_pulled_as_the_case_says(models, kind, mass) -> None:
    thing = ObjectFact(kind, kind, "box", "box", "living_room", mass)
    assert not [d for d in adapted(models, kind, thing) if d.rule == RULE or isinstance(d, Refuse)]


# ---- the real thing: a Session over the MuJoCo house ------------------------------------------


def run(robot, case_dir: Path, text: str, user: str, room: str, house) -> tuple[ev.Done, list]:
    events: list = []
    session = Session(robot, cases_dir=case_dir, interaction=ScriptedInteraction((Answer("yes"),)),
                      world=house, context=Context(user=user, location=room, time="16:00", noise="calm"))
    session.subscribe(events.append)
    return session.command(text), events


def positions(robot) -> dict[str, np.ndarray]:
    return {o: robot.sim.obj_pos(o).copy() for o in robot.sim.objects}


def floor_dist(a, b) -> float:
    return math.hypot(a[0] - b[0], a[1] - b[1])


@pytest.mark.sim
@pytest.mark.parametrize(("house", "user", "room"), [("default", "father", "living_room"),
                                                     ("flat", "son", "study")])
def test_pull_the_chair_over_brings_it_nearer_the_speaker(robot, case_dir, house, user, room) -> None:
    robot.load_world(house)
    before = positions(robot)
    done, events = run(robot, case_dir, "pull the chair over to me", user, room, house)
    assert done.outcome == "success", done.reason
    me = robot.sim.person_xy(user)  # where the session stood the speaker
    chair = robot.sim.obj_pos("chair")
    assert floor_dist(before["chair"], me) - floor_dist(chair, me) >= 0.05  # measurably nearer
    assert floor_dist(chair, me) >= 0.2 + 0.17  # not into them: the chair's half and their body
    assert float(robot.sim.data.body("chair").xmat.reshape(3, 3)[2, 2]) > 0.95  # upright
    assert robot.status().holding is None
    others = {o: floor_dist(p, robot.sim.obj_pos(o)) for o, p in before.items() if o != "chair"}
    assert max(others.values()) < 0.02, others  # nothing else disturbed
    rules = [e for e in events if isinstance(e, ev.Adapted) and e.rule == RULE]
    assert rules and rules[0].change.startswith("The chair is too heavy for my gripper")
    ran = [e.action for e in events if isinstance(e, ev.ActionEvent) and e.status == "completed"]
    assert "PushWithArm" in ran and "PullWithArm" not in ran and "GraspBox" not in ran


@pytest.mark.sim
def test_the_chair_pulled_over_to_the_person_named_goes_to_them(robot, case_dir) -> None:
    house = {"base": "default", "people": {"grandmother": {"room": "living_room",
                                                           "position": [1.3, 1.6], "yaw": 90}}}
    robot.load_world(house)
    start = robot.sim.obj_pos("chair").copy()
    done, events = run(robot, case_dir, "pull the chair over to grandma", "father", "living_room", house)
    assert done.outcome == "success", done.reason
    gran = robot.sim.person_xy("grandmother")
    assert floor_dist(start, gran) - floor_dist(robot.sim.obj_pos("chair"), gran) >= 0.1
    said = [e.change for e in events if isinstance(e, ev.Adapted) and e.rule == RULE]
    assert said[0] == ("The chair is too heavy for my gripper: I will push it toward the grandmother "
                       "from its far side")


@pytest.mark.sim
def test_the_push_stops_short_of_a_speaker_standing_close(robot, case_dir) -> None:
    house = {"base": "default", "people": {"father": {"room": "living_room", "position": [3.6, 2.3],
                                                      "yaw": 90}}}
    robot.load_world(house)
    done, events = run(robot, case_dir, "pull the chair over to me", "father", "living_room", house)
    assert done.outcome == "success", done.reason
    push = next(e for e in events if isinstance(e, ev.ActionEvent) and e.action == "PushWithArm"
                and e.status == "completed")
    assert push.percepts["stopped_short_of"] == "father"
    # its near face no nearer than the clearance (0.4 m from their centre), give or take a slide
    assert floor_dist(robot.sim.obj_pos("chair"), robot.sim.person_xy("father")) >= 0.2 + 0.4 - 0.03


@pytest.mark.sim
def test_the_push_stops_before_furniture_in_its_way(robot, case_dir) -> None:
    # the coffee table (x 2.2-3.0) stands between the chair and the father: the chair slides
    # toward him only until its face is about to meet the table's edge
    house = {"base": "default", "objects": [{"id": "chair", "position": [3.4, 2.5]}],
             "people": {"father": {"room": "living_room", "position": [1.5, 2.5], "yaw": 0}}}
    robot.load_world(house)
    before = positions(robot)
    done, events = run(robot, case_dir, "pull the chair over to me", "father", "living_room", house)
    assert done.outcome == "success", done.reason
    push = next(e for e in events if isinstance(e, ev.ActionEvent) and e.action == "PushWithArm"
                and e.status == "completed")
    assert push.percepts["stopped_short_of"] == "something in the way"
    chair = robot.sim.obj_pos("chair")
    assert floor_dist(before["chair"], chair) >= 0.05 and chair[0] - 0.2 > 3.0 + 0.02
    assert all(floor_dist(p, robot.sim.obj_pos(o)) < 0.01 for o, p in before.items() if o != "chair")


@pytest.mark.sim
@pytest.mark.parametrize("text", ["pull the chair over to me", "push the chair away"])
def test_a_chair_too_heavy_to_push_is_refused_before_the_robot_moves(robot, case_dir, text) -> None:
    house = {"base": "default", "objects": [{"id": "chair", "mass": 20.0}]}
    robot.load_world(house)
    before, pose = positions(robot), robot.status().pose
    done, _ = run(robot, case_dir, text, "father", "living_room", house)
    assert done.outcome == "refused" and "20.0 kg" in done.reason and "push at most 8 kg" in done.reason
    assert np.allclose(robot.sim.obj_pos("chair"), before["chair"], atol=1e-3)
    assert floor_dist(robot.status().pose, pose) < 0.01


@pytest.mark.sim
def test_a_chair_whose_far_side_is_a_wall_is_refused_with_the_reason(robot, case_dir) -> None:
    # the dining house's chair stands against the south wall: the grandmother, north of it, cannot
    # have it pushed toward her
    robot.load_world("dining")
    before = positions(robot)
    done, events = run(robot, case_dir, "pull the chair over to me", "grandmother", "dining_room", "dining")
    assert done.outcome == "refused"
    assert done.reason == ("I cannot bring the chair to you: my gripper cannot hold it, and I cannot "
                           "get to its far side to push it toward you from there.")
    assert all(floor_dist(p, robot.sim.obj_pos(o)) < 0.01 for o, p in before.items())
    assert not [e for e in events if isinstance(e, ev.Question)]  # no "try again?"


@pytest.mark.sim
@pytest.mark.parametrize(("text", "user", "room", "obj"), [
    ("Pull the cup towards me", "father", "kitchen", "cup"),
    ("Pull the book closer", "grandmother", "living_room", "book"),
    ("Pull the water bottle towards me", "grandmother", "kitchen", "water_bottle"),
])
def test_light_things_are_still_pulled_in_the_gripper(robot, case_dir, text, user, room, obj) -> None:
    robot.load_world("default")
    start = robot.sim.obj_pos(obj).copy()
    done, events = run(robot, case_dir, text, user, room, "default")
    assert done.outcome == "success", done.reason
    ran = [e.action for e in events if isinstance(e, ev.ActionEvent) and e.status == "completed"]
    assert "PullWithArm" in ran and "PushWithArm" not in ran
    assert not [e for e in events if isinstance(e, ev.Adapted) and e.rule == RULE]
    assert floor_dist(robot.sim.obj_pos(obj), start) >= 0.05


def test_a_push_of_what_is_over_the_push_limit_is_refused(models) -> None:
    # a pushing plan (here the pull once adapted, as retained) of a 20 kg crate
    case = pull_case("crate")
    adapted_case = Case(case.id, case.task_category, "crate", "box", "", case.context, (
        case.subtasks[0], case.subtasks[1],
        S(3, "Pull_object", "user", "crate", (A(1, "PushWithArm", "0.15"), A(2, "StowArm")))))
    heavy = ObjectFact("crate", "crate", "box", "box", "living_room", 20.0)
    refusal = next(d for d in models.start(query("crate"), adapted_case, world(heavy))
                   if isinstance(d, Refuse))
    assert refusal.rule == "refuse-over-push-limit"
    assert refusal.reason == "I cannot push the crate: it weighs 20.0 kg and I can push at most 8 kg."
    light = ObjectFact("crate", "crate", "box", "box", "living_room", 5.0)
    assert not [d for d in models.start(query("crate"), adapted_case, world(light)) if isinstance(d, Refuse)]


def pushed_pull_case(kind: str) -> Case:
    """The Pulling case as retained after the far-side push: no grasp, a push toward the speaker."""
    case = pull_case(kind)
    move = S(2, "Move_to_location", "far-side:user", "", case.subtasks[1].actions)
    pull = S(3, "Pull_object", "user", kind, (A(1, "PushWithArm", "0.2"), A(2, "CheckStability"),
                                             A(3, "StowArm")))
    return Case(case.id, case.task_category, kind, "box", "", case.context, (case.subtasks[0], move, pull))


def test_a_retained_far_side_push_of_what_the_gripper_holds_is_a_pull_again(models) -> None:
    cup = ObjectFact("cup", "cup", "cup", "cylinder", "living_room", 0.2)
    mine = [d for d in models.start(query("cup"), pushed_pull_case("cup"), world(cup))
            if d.rule == "pull-in-the-gripper-what-it-can-hold"]
    assert mine[0].change == "The cup fits my gripper: I will take hold of it and pull it"
    plan = Plan.from_case(pushed_pull_case("cup"))
    for d in mine:
        plan.apply(d, Taxonomy.load())
    assert [(st.name, st.target) for st in plan.subtasks] == [
        ("Find_object", "living_room"), ("Move_to_location", "cup"), ("Grasp_object", ""),
        ("Pull_object", "")]
    assert [a.name for a in plan.subtasks[3].actions] == ["PullWithArm", "Release", "CheckStability",
                                                          "StowArm"]
    chair = ObjectFact("chair", "chair", "box", "box", "living_room", 3.0, width=0.4, fits_gripper=False)
    assert not [d for d in models.start(query("chair"), pushed_pull_case("chair"), world(chair))
                if d.rule == "pull-in-the-gripper-what-it-can-hold"]


@pytest.mark.sim
def test_the_chair_case_learned_then_reused_for_the_cup_pulls_the_cup_in_the_gripper(robot, case_dir) -> None:
    robot.load_world("default")
    done, _ = run(robot, case_dir, "pull the chair over to me", "father", "living_room", "default")
    assert done.outcome == "success", done.reason
    for f in ("pull-cup-closer.xml", "pull-book-closer.xml", "pull-water-bottle-forward.xml"):
        (case_dir / f).unlink()  # only the learned chair case is left to pull with
    robot.load_world("default")
    start = robot.sim.obj_pos("cup").copy()
    done, events = run(robot, case_dir, "pull the cup towards me", "father", "kitchen", "default")
    assert done.outcome == "success", done.reason
    assert [e.case_id for e in events if isinstance(e, ev.Retrieved)] == ["pull-box-of-chair-closer"]
    ran = [e.action for e in events if isinstance(e, ev.ActionEvent) and e.status == "completed"]
    assert "PullWithArm" in ran and "PushWithArm" not in ran
    assert floor_dist(robot.sim.obj_pos("cup"), start) >= 0.05
