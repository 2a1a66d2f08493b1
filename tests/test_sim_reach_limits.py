"""What the body cannot do is refused with its reason, before it moves (rules/needs.clp
refuse-what-the-body-cannot-do over the sim's "unsupported" failures: sim/too_high.py), and what
it can do the hard way it does: a door open toward the only spot there is to stand, drawn shut
(sim/door_pull.py)."""
from __future__ import annotations

import math
from pathlib import Path

from engine.decisions import Refuse
from engine.reuse.models import CognitiveModels
from engine.reuse.users import UserStore
from engine.robot import ActionRequest
from engine.rtdl.model import AtomicAction
from tests.test_adapt import coke_query, default_world, fig2_case
from tests.test_repair import COKE, _status

REPO = Path(__file__).resolve().parent.parent
DEV_E = REPO / "bench" / "houses" / "dev_e"


def test_a_failure_the_body_cannot_overcome_is_refused_with_its_reason(tmp_path):
    models = CognitiveModels(users=UserStore(REPO / "rules" / "users.yaml", tmp_path / "p.yaml"))
    world = default_world(COKE)
    case = fig2_case()
    models.start(coke_query(), case, world)
    why = "the coke is on top of the shelf, 1.90 m up: my arm reaches 1.82 m at most that far in"
    out = models.exhausted(case.subtasks[1], AtomicAction(1, "InvokePathPlanner", "coke"), why,
                           failure="unsupported", obj="coke", plan=case.subtasks,
                           status=_status("kitchen"), world=world)
    refusals = [d for d in out if isinstance(d, Refuse)]
    assert [d.rule for d in refusals] == ["refuse-what-the-body-cannot-do"]
    assert why in refusals[0].reason


def req(action: str, target: str, value: str = "", subtask: str = "Move_to_location") -> ActionRequest:
    return ActionRequest(action, value, subtask, target, "", "", "father")


def test_a_thing_above_the_arms_reach_is_refused_before_the_robot_moves(robot):
    # dev house E1: a trophy on the 1.9 m bookshelf; the vase on the 1.5 m shelf is within reach
    robot.load_world(str(DEV_E / "hallway_five.yaml"))
    before = robot.inspect(lambda sim: sim.base_pose())
    out = robot.execute(req("InvokePathPlanner", "trophy"))
    assert not out.ok and out.failure == "unsupported"
    assert "the trophy is on top of the bookshelf, 1.90 m up" in out.reason
    assert robot.inspect(lambda sim: sim.base_pose()) == before
    assert robot.execute(req("InvokePathPlanner", "vase")).ok


def test_a_door_open_toward_the_only_spot_to_stand_is_drawn_shut(robot):
    # the held-out narrow cottage (set D): its passage door stands open into a 1.2 m passage, in
    # front of the bedroom doorway; nothing fits behind the panel or beyond its end to push it,
    # so it is drawn shut from the passage, then pushed the rest of the way
    robot.load_world(str(REPO / "bench" / "houses" / "set_d" / "narrow_cottage.yaml"))
    for action in ("InvokePathPlanner", "Navigation", "InvokeArmMotionPlanner", "SwingDoor"):
        value = "close" if action == "SwingDoor" else ""
        out = robot.execute(req(action, "door:passage", value, "Close_door"))
        assert out.ok, (action, out.reason)
    assert out.percepts.get("drawn_to_deg") is not None
    assert abs(robot.inspect(lambda sim: sim.q("door_passage"))) < math.radians(10)


def test_the_arm_reaches_less_high_the_farther_in_a_thing_stands():
    from sim import arm
    from sim.too_high import highest_reach

    heights = [highest_reach(f / 100) for f in range(30, 90, 5)]
    assert heights == sorted(heights, reverse=True) and heights[0] > 1.8 > heights[-1]
    for f, h in zip(range(30, 90, 5), heights, strict=True):
        assert arm.solve(f / 100, h) is not None or arm.solve(f / 100, h, -1.5707963) is not None
    assert highest_reach(1.1) == 0.0  # beyond the arm's length: no height at all
