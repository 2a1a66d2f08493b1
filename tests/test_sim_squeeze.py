"""Geometry classes the held-out houses found (issue 24), each in a small house made here: a gap
between furniture the 0.5 m base fits through but the comfortable planner margin closes, a pull
that ends at its support's near edge (it was set back down where it stood, and claimed done),
and a box exactly as wide as the gripper allows."""
from __future__ import annotations

import math

from engine.robot import ActionRequest
from sim.planning import INFLATE


def req(action: str, value: str = "", subtask: str = "", target: str = "", obj: str = "",
        user: str = "father") -> ActionRequest:
    return ActionRequest(action, value, subtask, target, obj, "", user)


# One room, 6 x 4 m, cut in two by a bed from the south wall and a cabinet from the north one
# that leave a 0.6 m gap (y 1.7 to 2.3), as between a bed and a dresser: the robot starts west
# of it, the table with the things is east.
ROOM = {"room": {"rect": [0.0, 0.0, 6.0, 4.0]}}
CABINETS = [{"id": "bed", "room": "room", "rect": [2.0, 0.0, 2.5, 1.7], "height": 0.5},
            {"id": "cabinet", "room": "room", "rect": [2.0, 2.3, 2.5, 4.0], "height": 1.0}]
TABLE = {"id": "table", "room": "room", "rect": [4.0, 1.6, 4.6, 2.4], "height": 0.75}
NIGHTSTAND = {"id": "nightstand", "room": "room", "rect": [4.0, 1.7, 4.45, 2.15], "height": 0.55}


def house(furniture: list[dict], objects: list[dict]) -> dict:
    return {"rooms": ROOM, "furniture": furniture, "objects": objects,
            "robot": {"position": [1.0, 2.0], "yaw": 0}}


def run(robot, steps: list[ActionRequest]) -> dict:
    out = None
    for step in steps:
        out = robot.execute(step)
        assert out.ok, (step.action, out.reason)
    return out.percepts


def test_a_gap_the_base_fits_through_but_the_margin_closes_is_driven_through(robot):
    cup = {"id": "cup", "kind": "cup", "state": "cup", "shape": "cylinder", "on": "table",
           "position": [4.2, 2.0], "size": [0.04, 0.05]}
    robot.load_world(house([*CABINETS, TABLE], [cup]))
    assert robot.inspect(lambda sim: not sim.grid(("cup",), inflate=INFLATE).free(2.25, 2.0))
    run(robot, [req("InvokePathPlanner", target="cup", obj="cup", subtask="Move_to_location"),
                req("Navigation", target="cup", obj="cup", subtask="Move_to_location")])
    x, y, _ = robot.inspect(lambda sim: sim.base_pose())
    assert x > 2.5 and math.hypot(4.2 - x, 2.0 - y) < 0.8  # through the gap, within reach
    grasp = run(robot, [req("InvokeArmMotionPlanner", obj="cup", subtask="Grasp_object"),
                        req("PreshapeGripper", obj="cup", subtask="Grasp_object"),
                        req("GraspCylinder", obj="cup", subtask="Grasp_object")])
    assert grasp["object"] == "cup"


def test_a_pull_ends_at_the_near_edge_of_its_top_and_the_thing_stays_there(robot):
    # a bottle 0.14 m in from the nightstand's west edge: asked 0.2 m, it can come ~0.07 m
    bottle = {"id": "bottle", "kind": "water", "state": "bottle", "shape": "cylinder",
              "on": "nightstand", "position": [4.14, 1.93], "size": [0.035, 0.11], "mass": 0.5}
    robot.load_world({**house([NIGHTSTAND], [bottle]), "robot": {"position": [3.3, 1.93], "yaw": 0}})
    start = robot.inspect(lambda sim: sim.obj_pos("bottle").copy())
    steps = [req("InvokePathPlanner", target="bottle", obj="water", subtask="Move_to_location"),
             req("Navigation", target="bottle", obj="water", subtask="Move_to_location")]
    steps += [req(a, obj="water", subtask="Grasp_object") for a in
              ("InvokeArmMotionPlanner", "PreshapeGripper", "GraspCylinder", "StowArm")]
    run(robot, steps)
    pulled = run(robot, [req("PullWithArm", "0.2", "Pull_object", obj="water")])
    assert 0.05 < pulled["moved"] < 0.12 and pulled.get("to_edge")  # not the 0.2 m asked
    run(robot, [req("Release", subtask="Pull_object", obj="water")])
    end = robot.inspect(lambda sim: sim.obj_pos("bottle").copy())
    assert abs(end[2] - start[2]) < 0.01  # still standing on the nightstand
    assert math.dist(end[:2], start[:2]) > 0.05  # where the pull brought it, not back out


def test_a_box_as_wide_as_the_gripper_allows_is_taken_whatever_the_wrist_roll(robot):
    bear = {"id": "teddy", "kind": "teddy_bear", "state": "toy", "shape": "box", "on": "table",
            "position": [4.2, 2.0], "size": [0.08, 0.06, 0.1], "mass": 0.2}
    robot.load_world({**house([TABLE], [bear]), "robot": {"position": [3.3, 1.6], "yaw": 0}})
    steps = [req("InvokePathPlanner", target="teddy", obj="teddy_bear", subtask="Move_to_location"),
             req("Navigation", target="teddy", obj="teddy_bear", subtask="Move_to_location")]
    steps += [req(a, obj="teddy_bear", subtask="Grasp_object") for a in
              ("InvokeArmMotionPlanner", "MoveArm", "PreshapeGripper", "GraspBox")]
    assert run(robot, steps)["object"] == "teddy"


def test_a_flat_thing_fits_the_gripper_only_from_where_a_top_grasp_reaches(robot):
    # the remote lies flat (2.5 cm high): level pads would hit the table, so a spot fits only
    # within the top grasp's reach, whichever way the remote turns (the planner and the arm agree)
    from sim.reach import TOP_REACH, box_graspable_from

    remote = {"id": "remote", "kind": "remote", "state": "box", "shape": "box", "on": "table",
              "position": [4.3, 2.0], "size": [0.02, 0.07, 0.0125]}
    robot.load_world(house([TABLE], [remote]))
    at = (4.3, 2.0)
    far = (at[0], at[1] + TOP_REACH + 0.05)  # narrow side across the gripper, beyond the top reach
    near = (at[0], at[1] + TOP_REACH - 0.05)
    assert not robot.inspect(lambda sim: box_graspable_from(sim, "remote", at, far))
    assert robot.inspect(lambda sim: box_graspable_from(sim, "remote", at, near))


def test_a_flat_thing_is_pushed_with_the_pads_clear_of_its_table(robot):
    # keys 2 cm high: pads held at the keys' centre (1 cm up) went 1.2 cm into the table and
    # stopped the push ("moved only 0.00 m"); the pads' lower edge now stays above the top
    keys = {"id": "keys", "kind": "keys", "state": "bunch", "shape": "box", "on": "table",
            "position": [4.3, 2.0], "size": [0.03, 0.04, 0.01], "mass": 0.1}
    robot.load_world({**house([TABLE], [keys]), "robot": {"position": [3.3, 2.0], "yaw": 0}})
    start = robot.inspect(lambda sim: sim.obj_pos("keys").copy())
    plan = run(robot, [req("InvokePathPlanner", target="keys", obj="keys", subtask="Move_to_location"),
                       req("Navigation", target="keys", obj="keys", subtask="Move_to_location"),
                       req("InvokeArmMotionPlanner", obj="keys", subtask="Push_object")])
    assert plan["height"] - 0.022 > TABLE["height"]  # a pad's half height: its lower edge above
    run(robot, [req("MoveArm", obj="keys", subtask="Push_object"),
                req("PushWithArm", "0.1", "Push_object", obj="keys")])
    end = robot.inspect(lambda sim: sim.obj_pos("keys").copy())
    assert math.dist(end[:2], start[:2]) > 0.05 and abs(end[2] - start[2]) < 0.01
