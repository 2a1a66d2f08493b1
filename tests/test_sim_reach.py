"""Physical reach: every movable object of the default house is pushed low (it slides, it does
not tip), pulled, or put away from wherever the robot comes, or the robot refuses before it
acts and says the physical reason (weight, size, reach, a table's edge)."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from engine.robot import ActionRequest
from engine.scenario import Answer, ScriptedInteraction
from engine.session import Session
from engine.understand.query import Context

pytestmark = pytest.mark.sim


def command(robot, case_dir: Path, text: str, user: str, room: str):
    interaction = ScriptedInteraction((Answer("yes"),))  # "is a can of X O.K.?" and the like
    session = Session(robot, cases_dir=case_dir, interaction=interaction, world="default",
                      context=Context(user=user, location=room, time="16:00", noise="calm"))
    return session.command(text)


def upright(robot, obj: str) -> bool:
    return float(robot.sim.data.body(obj).xmat.reshape(3, 3)[2, 2]) > 0.95


@pytest.mark.parametrize(("text", "user", "room", "obj", "least"), [
    ("Push the chair", "father", "living_room", "chair", 0.1),  # on the floor: pushed low
    ("push the watering can", "son", "bedroom", "watering_can", 0.1),  # tall: slides, stays up
    ("Pull the water bottle towards me", "grandmother", "kitchen", "water_bottle", 0.05),
])
def test_push_and_pull_move_the_object_and_leave_it_standing(robot, case_dir, text, user, room,
                                                             obj, least):
    robot.load_world("default")
    start = robot.sim.obj_pos(obj)
    done = command(robot, case_dir, text, user, room)
    assert done.outcome == "success", done.reason
    moved = float(np.linalg.norm((robot.sim.obj_pos(obj) - start)[:2]))
    assert moved >= least and upright(robot, obj) and robot.status().holding is None


@pytest.mark.parametrize(("text", "room"), [("Put the cup away in the kitchen", "bedroom"),
                                            ("tidy up the cup in the kitchen", "kitchen")])
def test_the_cup_put_away_stands_on_a_kitchen_top(robot, case_dir, text, room):
    # a room as the place: the cup goes onto a top there, never across a table's edge
    robot.load_world("default")
    done = command(robot, case_dir, text, "father", room)
    assert done.outcome == "success", done.reason
    x, y, z = (float(v) for v in robot.sim.obj_pos("cup"))
    tops = [f for f in robot.sim.world.furniture if f.room == "kitchen"
            and f.rect[0] <= x <= f.rect[2] and f.rect[1] <= y <= f.rect[3]]
    assert tops and z == pytest.approx(tops[0].height + 0.05, abs=0.02) and upright(robot, "cup")


@pytest.mark.parametrize(("text", "obj", "room"), [("Put the cup away", "cup", "bedroom")])
def test_a_thing_put_away_with_no_place_named_stands_on_the_shelf(robot, case_dir, text, obj, room):
    # the house's storage: before, the cup was set down again on the table it stood on
    robot.load_world("default")
    done = command(robot, case_dir, text, "father", room)
    assert done.outcome == "success", done.reason
    x, y, z = (float(v) for v in robot.sim.obj_pos(obj))
    shelf = next(f for f in robot.sim.world.furniture if f.id == "shelf")
    x0, y0, x1, y1 = shelf.rect
    assert x0 - 0.02 <= x <= x1 + 0.02 and y0 - 0.02 <= y <= y1 + 0.02
    assert z > shelf.height and upright(robot, obj)


# A pull of the 3 kg chair, too heavy and too wide for the gripper, is a push from its far side
# now, and what the robot can neither hold nor push is refused: tests/test_pull_heavy.py.


def test_what_the_body_cannot_do_fails_before_anything_moves(robot):
    robot.load_world("default")

    def step(action: str, value: str = "", obj: str = "", subtask: str = "", target: str = ""):
        return robot.execute(ActionRequest(action, value, subtask, target or obj, obj, "",
                                           "father"))

    assert step("InvokePathPlanner", obj="book", subtask="Move_to_location").ok
    assert step("Navigation", obj="book", subtask="Move_to_location").ok
    book = robot.sim.obj_pos("book")
    off_the_edge = step("PushWithArm", "0.9", obj="book", subtask="Push_object")
    assert not off_the_edge.ok and "off the coffee_table" in off_the_edge.reason
    assert step("InvokePathPlanner", obj="chair", subtask="Move_to_location").ok
    assert step("Navigation", obj="chair", subtask="Move_to_location").ok
    chair = robot.sim.obj_pos("chair")
    too_wide = step("InvokeArmMotionPlanner", "chair", obj="chair", subtask="Grasp_object")
    assert not too_wide.ok and "too wide for the gripper" in too_wide.reason
    assert np.allclose(robot.sim.obj_pos("book"), book, atol=1e-3)
    assert np.allclose(robot.sim.obj_pos("chair"), chair, atol=1e-3)
    with pytest.raises(AttributeError):  # handlers keep state in the declared parts only
        robot.sim.scratch = 1
