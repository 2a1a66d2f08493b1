"""Household tasks beyond fetching: pour, push, put down, polite and careful hand-overs."""
from __future__ import annotations

import numpy as np
import pytest
from simsteps import run

from engine.robot import ActionRequest

pytestmark = pytest.mark.sim


def req(action: str, value: str = "", target: str = "", obj: str = "") -> ActionRequest:
    return ActionRequest(action, value, "", target, obj, "", "father")


def grab(kind: str) -> list[ActionRequest]:
    return [req("InvokePathPlanner", target=kind, obj=kind), req("Navigation"),
            req("InvokeArmMotionPlanner", obj=kind), req("MoveArm", obj=kind),
            req("PreshapeGripper", "cylinder", obj=kind), req("GraspCylinder", obj=kind),
            req("StowArm")]



def test_pouring_over_the_plant_lowers_the_water_level(robot):
    robot.load_world({"base": "default", "robot": {"position": [1.8, 2.0], "yaw": 180},
                      "objects": [{"id": "watering_can", "on": "coffee_table",
                                   "position": [2.4, 2.6]}]})
    run(robot, grab("watering_can"))
    before = run(robot, [req("CheckQuantityWater", obj="watering_can")]).percepts["level"]
    run(robot, [req("InvokePathPlanner", target="plant"), req("Navigation")])
    poured = run(robot, [req("Pour", "plant", target="plant")])
    after = run(robot, [req("CheckQuantityWater", obj="watering_can")]).percepts["level"]
    assert poured.percepts["poured"] > 0 and after < before


def test_pouring_from_afar_is_out_of_reach_and_keeps_the_water(robot):
    robot.load_world({"base": "default", "robot": {"position": [1.8, 2.0], "yaw": 180},
                      "objects": [{"id": "watering_can", "on": "coffee_table",
                                   "position": [2.4, 2.6]}]})
    run(robot, grab("watering_can"))
    out = robot.execute(req("Pour", "plant", target="plant"))  # still at the coffee table
    assert not out.ok and out.reason == "out of reach"
    assert robot.execute(req("CheckQuantityWater", obj="watering_can")).percepts["level"] == 1.0


def test_pushing_the_chair_moves_it(robot):
    robot.load_world("default")
    run(robot, [req("InvokePathPlanner", target="chair", obj="chair"), req("Navigation")])
    start = robot.sim.obj_pos("chair")
    out = run(robot, [req("PushWithArm", "0.4", obj="chair")])
    assert out.percepts["moved"] >= 0.2
    assert np.linalg.norm((robot.sim.obj_pos("chair") - start)[:2]) >= 0.2


def test_can_put_down_on_the_table_stands_upright(robot):
    robot.load_world("default")
    run(robot, grab("coke"))
    out = run(robot, [req("InvokePathPlanner", target="kitchen_table"), req("Navigation"),
                      req("Release", target="kitchen_table"), req("CheckStability")])
    assert out.percepts["stable"]
    assert robot.sim.obj_pos("coke_can")[2] == pytest.approx(0.75 + 0.06, abs=0.02)


@pytest.mark.parametrize("manner", ["politely", "carefully"])
def test_slower_hand_overs_still_reach_the_hand(robot, manner):
    robot.load_world({"base": "default", "robot": {"position": [3.75, 5.0], "yaw": 90},
                      "objects": [{"id": "coke_can", "on": "bed", "position": [2.0, 6.6]}]})
    run(robot, grab("coke"))
    out = run(robot, [req("InvokePathPlanner", target="user"), req("Navigation"),
                      req("HandOver", manner, target="user")])
    assert out.percepts["at_hand"] < 0.1 and out.sim_time > 3


def test_pushing_the_book_across_the_coffee_table_moves_it_and_it_stays_up(robot):
    # the robot stands 0.7 m from the book: the table edge in front leaves the base 0.15 m
    robot.load_world("default")
    run(robot, [req("InvokePathPlanner", target="book", obj="book"), req("Navigation")])
    start = robot.sim.obj_pos("book")
    out = run(robot, [req("PushWithArm", "0.2", obj="book"), req("CheckStability", obj="book")])
    moved = float(np.linalg.norm((robot.sim.obj_pos("book") - start)[:2]))
    assert out.ok and 0.15 <= moved <= 0.3 and robot.status().arm_stowed


def test_book_put_away_stands_on_the_long_shelf(robot):
    # the shelf is 0.4 x 1.2 m: the robot must stand off its near edge, not 1.05 m from its centre
    robot.load_world("default")
    run(robot, grab("book") + [
        req("InvokePathPlanner", target="shelf"), req("Navigation"),
        req("InvokeArmMotionPlanner", "shelf", target="shelf", obj="book"),
        req("MoveArm", "shelf", target="shelf", obj="book"),
        req("Release", "shelf", target="shelf"), req("CheckStability")])
    x, y, z = robot.sim.obj_pos("book")
    assert 0.1 < x < 0.5 and 3.0 < y < 4.2 and abs(z - (0.8 + 0.1)) < 0.03


def test_after_a_slip_the_regrasped_cup_is_upright_and_put_down_standing(robot):
    # the gripper lets go of what slid down: backing the arm out had dragged the cup over
    robot.load_world("default", faults=[{"kind": "slip", "times": 1}])
    steps = grab("cup")
    run(robot, steps[:5])
    assert robot.execute(steps[5]).reason == "slipped"
    run(robot, steps[2:] + [req("PullWithArm", "0.15")])
    assert robot.sim.data.body("cup").xmat.reshape(3, 3)[2, 2] > 0.95  # upright in the hand
    run(robot, [req("Release"), req("CheckStability")])


def test_a_book_taken_from_above_and_pulled_back_is_put_down_standing(robot):
    # taken from above, it hangs from the gripper: pulled back 0.2 m, the robot steps closer
    # to set it down with the gripper pointing down, not laid over by a level arm
    robot.load_world("default")
    planned = run(robot, grab("book")[:3])
    assert planned.percepts["grip"] == "top"
    run(robot, grab("book")[3:] + [req("PullWithArm", "0.2")])
    out = run(robot, [req("Release"), req("CheckStability")])
    assert out.ok and out.percepts["tilt"] < 10, out
