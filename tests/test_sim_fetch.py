"""The Fig. 2 fetch on the simulated robot: physics decides every outcome."""
from __future__ import annotations

import numpy as np
import pytest
from simsteps import run

from engine.robot import ActionRequest
from sim import SimRobot

pytestmark = pytest.mark.sim


def req(action: str, value: str = "", subtask: str = "", target: str = "", obj: str = "coke",
        state: str = "can") -> ActionRequest:
    return ActionRequest(action, value, subtask, target, obj, state, "father")


FIND_COKE = [
    req("FindLocationFromKB", subtask="Find_object", target="kitchen", state="glass"),
    req("FindLocationFromVision", "far-field", "Find_object", "kitchen", state="glass"),
]
GO_TO_COKE = [
    req("InvokePathPlanner", subtask="Move_to_location", target="coke"),
    req("Navigation", subtask="Move_to_location", target="coke"),
]
GRASP_COKE = [
    req("FindLocationFromVision", "near-field", "Grasp_object", "coke"),
    req("CalculateGraspType", subtask="Grasp_object", target="coke"),
    req("InvokeArmMotionPlanner", subtask="Grasp_object", target="coke"),
    req("MoveArm", subtask="Grasp_object", target="coke"),
    req("PreshapeGripper", "cylinder", "Grasp_object", "coke"),
    req("GraspCylinder", "cylinder", "Grasp_object", "coke"),
    req("StowArm", subtask="Grasp_object"),
]
TO_USER = [
    req("FindLocationFromKB", subtask="Find_object", target="user", obj=""),
    req("InvokePathPlanner", subtask="Move_to_location", target="user"),
    req("Navigation", subtask="Move_to_location", target="user"),
]
HAND_OVER = [
    req("IdentifyUser", subtask="Handover_object", target="user"),
    req("HandOver", "normally", "Handover_object", "user"),
]
FIG2 = FIND_COKE + GO_TO_COKE + GRASP_COKE + TO_USER + HAND_OVER



def can_to_hand(robot: SimRobot) -> float:
    sim = robot.sim
    return float(np.linalg.norm(sim.obj_pos("coke_can") - sim.site_pos("hand_father")))


def test_fig2_sequence_ends_with_the_can_at_the_fathers_hand(robot):
    robot.load_world("default")
    first = robot.execute(FIG2[0])
    assert first.percepts["state"] == "can" and first.percepts["room"] == "kitchen"
    last = run(robot, FIG2[1:])
    assert last.percepts["at_hand"] < 0.1
    assert can_to_hand(robot) < 0.1
    status = robot.status()
    assert status.holding is None and status.room == "bedroom" and status.sim_time > 10


def test_grasp_lifts_the_can_with_the_gripper(robot):
    robot.load_world("default")
    run(robot, GO_TO_COKE + GRASP_COKE[:-1])
    sim = robot.sim
    assert robot.status().holding == "coke_can"
    assert sim.obj_pos("coke_can")[2] > 0.962 + 0.03  # rose off the counter with the lift
    run(robot, GRASP_COKE[-1:])  # folding the arm carries it along
    assert np.linalg.norm(sim.obj_pos("coke_can") - sim.grasp_point()) < 0.05
    assert np.linalg.norm(sim.obj_pos("coke_can")[:2] - (8.6, 2.35)) > 0.2
    assert robot.execute(req("CheckGripForce")).ok


def test_slip_fault_drops_the_can_and_a_retry_holds(robot):
    robot.load_world("default", faults=[{"kind": "slip", "times": 1}])
    run(robot, GO_TO_COKE + GRASP_COKE[:5])
    slipped = robot.execute(GRASP_COKE[5])
    assert not slipped.ok and slipped.reason == "slipped"
    assert robot.status().holding is None
    assert robot.sim.obj_pos("coke_can")[2] < 1.0  # stayed on the counter
    run(robot, [GRASP_COKE[2], GRASP_COKE[3], GRASP_COKE[4], GRASP_COKE[5]])
    assert robot.status().holding == "coke_can"


def test_grasp_without_preshape_alignment_misses(robot):
    robot.load_world("default")
    run(robot, GO_TO_COKE + GRASP_COKE[:4])
    robot.sim.teleport("coke_can", (8.6, 2.6, 0.962))  # nudged out of the fingers' way
    missed = robot.execute(GRASP_COKE[5])
    assert not missed.ok and missed.reason.startswith("missed")


def test_far_field_sees_the_can_through_the_doorway_and_not_through_a_wall(robot):
    robot.load_world("default")
    seen = robot.execute(FIND_COKE[1])
    assert seen.ok and seen.percepts["object"] == "coke_can" and seen.percepts["distance"] > 3
    assert "looked_from" not in seen.percepts  # seen from where it stands: no drive
    robot.load_world({"base": "default", "robot": {"position": [4.4, 3.8], "yaw": 0}})
    hidden = robot.execute(FIND_COKE[1])  # the wall hides it: the robot goes to look
    assert hidden.ok and hidden.percepts["vantage"] == "kitchen"
    assert robot.status().room == "kitchen"


WATER = req("FindLocationFromVision", "far-field", "Find_object", "kitchen", obj="water",
            state="bottle")


def test_far_field_hidden_object_is_seen_from_a_vantage_in_its_kb_room(robot):
    # the open kitchen door's panel hides the bottle from the start: drive in, look again
    robot.load_world("default")
    seen = robot.execute(WATER)
    assert seen.ok and seen.percepts["object"] == "water_bottle"
    assert seen.percepts["vantage"] == "kitchen" and robot.status().room == "kitchen"
    assert np.allclose(robot.status().pose[:2], seen.percepts["looked_from"], atol=0.01)


def test_far_field_missing_object_fails_after_looking_from_its_room(robot):
    robot.load_world("default", faults=[{"kind": "missing_object", "object": "water_bottle"}])
    gone = robot.execute(WATER)
    assert not gone.ok and gone.reason == "water not visible in the kitchen"
    assert gone.failure == "not-found" and gone.percepts["searched"] == "kitchen"
    assert robot.status().room == "kitchen"  # it went and looked all round


def test_far_field_moved_object_is_seen_where_it_is_now(robot):
    robot.load_world("default", faults=[{"kind": "moved_object", "object": "water_bottle",
                                         "to": [7.6, 1.0, 0.1]}])
    seen = robot.execute(WATER)
    assert seen.ok and seen.percepts["vantage"] == "kitchen"
    assert np.allclose(robot.sim.seen_at["water_bottle"][:2], (7.6, 1.0), atol=0.02)


def test_near_field_needs_the_object_within_reach(robot):
    robot.load_world("default")
    far = robot.execute(GRASP_COKE[0])
    assert not far.ok and far.reason == "coke not visible"
    run(robot, GO_TO_COKE)
    assert robot.execute(GRASP_COKE[0]).ok


def test_party_world_far_field_prefers_the_glass_asked_for(robot):
    robot.load_world("party")
    seen = robot.execute(req("FindLocationFromVision", "far-field", target="kitchen", state="glass"))
    assert seen.ok and seen.percepts["state"] == "glass"


def test_missing_object_is_in_the_kb_but_not_seen(robot):
    robot.load_world("default", faults=[{"kind": "missing_object", "object": "coke_can"}])
    assert robot.execute(FIND_COKE[0]).ok
    gone = robot.execute(FIND_COKE[1])
    assert not gone.ok and gone.reason == "coke not visible in the kitchen"


def test_moved_object_is_not_found_near_field_after_navigation(robot):
    robot.load_world("default", faults=[{"kind": "moved_object", "object": "coke_can",
                                         "to": "living_room", "after": "Navigation"}])
    run(robot, GO_TO_COKE)
    moved = robot.execute(GRASP_COKE[0])
    assert not moved.ok and moved.reason == "coke not visible"
    assert robot.world_facts().objects[0].room == "kitchen"  # the belief lags the world


def test_absent_kind_fails_in_the_kb(robot):
    robot.load_world("default")
    out = robot.execute(req("FindLocationFromKB", obj="pizza", target="kitchen"))
    assert not out.ok and out.reason == "no pizza in the world model"


def test_injected_action_fault_fails_the_first_attempts_only(robot):
    robot.load_world("default", faults=[{"action": "FindLocationFromVision", "value": "far-field",
                                         "times": 2}])
    reasons = [robot.execute(FIND_COKE[1]).reason for _ in range(3)]
    assert reasons == ["injected fault (1/2)", "injected fault (2/2)", ""]


def test_arm_planner_reports_out_of_reach_from_afar(robot):
    robot.load_world("default")
    out = robot.execute(GRASP_COKE[2])
    assert not out.ok and out.reason == "out of reach"


def test_a_handed_can_is_not_fetched_again(robot):
    robot.load_world("default")
    run(robot, FIG2)
    again = robot.execute(FIND_COKE[0])
    assert not again.ok and again.reason == "no coke in the world model"


def test_world_facts_say_the_can_is_the_persons_once_handed_over(robot):
    """The body reports the can in the father's hand, his since; the engine's world model
    leaves it out of what a plan may act on (engine/world.py)."""
    from engine.world import WorldModel

    robot.load_world("default")
    assert "coke_can" in {o.id for o in robot.world_facts().objects}
    run(robot, FIG2)
    can = next(o for o in robot.world_facts().objects if o.id == "coke_can")
    assert (can.owner, can.with_person, can.room, can.held) == ("father", True, "bedroom", False)
    assert "coke_can" not in {o.id for o in WorldModel().observe_facts(robot.world_facts()).objects}


def test_book_deep_on_the_coffee_table_is_reached_from_a_farther_ring_and_grasped(robot):
    # the table's inflated footprint covers the whole 0.58 m grasp ring around the book
    robot.load_world("default")
    book = [req(a.action, a.value, a.subtask, "book" if a.target == "coke" else a.target,
                obj="book", state="box") for a in GO_TO_COKE + GRASP_COKE]
    out = run(robot, book)
    assert out.ok and robot.status().holding == "book"
    x, y, _ = robot.sim.base_pose()
    assert 0.58 < float(np.hypot(2.6 - x, 2.5 - y)) <= 0.8
