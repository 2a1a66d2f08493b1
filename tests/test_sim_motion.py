"""Navigation, doors, throwing, vacuuming and snapshots on the simulated house."""
from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from simsteps import run

from engine.robot import ActionRequest

pytestmark = pytest.mark.sim
REPO = Path(__file__).resolve().parent.parent


def req(action: str, value: str = "", target: str = "", obj: str = "") -> ActionRequest:
    return ActionRequest(action, value, "", target, obj, "", "father")



def test_navigation_plans_and_arrives_in_the_bedroom(robot):
    robot.load_world("default")
    plan = robot.execute(req("InvokePathPlanner", target="bedroom"))
    assert plan.ok and plan.percepts["length"] > 2
    arrived = robot.execute(req("Navigation", target="bedroom"))
    assert arrived.ok and arrived.percepts["error"] < 0.05
    assert robot.status().room == "bedroom"
    assert robot.world_facts().robot_room == "bedroom"


def test_navigation_without_a_plan_fails(robot):
    robot.load_world("default")
    out = robot.execute(req("Navigation"))
    assert not out.ok and out.reason == "no path planned"


def test_blocked_path_fault_blocks_then_replanning_succeeds(robot):
    robot.load_world("default", faults=[{"kind": "blocked_path", "room": "living_room",
                                         "times": 1}])
    robot.execute(req("InvokePathPlanner", target="bedroom"))
    blocked = robot.execute(req("Navigation", target="bedroom"))
    assert not blocked.ok and blocked.reason == "blocked"
    assert robot.status().room == "living_room"
    run(robot, [req("InvokePathPlanner", target="bedroom"), req("Navigation", target="bedroom")])
    assert robot.status().room == "bedroom"


def test_closed_bedroom_door_leaves_no_path_until_it_is_opened(robot):
    robot.load_world("closed_door")
    assert not [d for d in robot.world_facts().doors if d.id == "bedroom"][0].open
    none = robot.execute(req("InvokePathPlanner", target="bedroom"))
    assert not none.ok and none.reason == "no path to bedroom"
    run(robot, [req("InvokePathPlanner", target="door:bedroom"), req("Navigation"),
                req("SwingDoor", "open", target="door:bedroom")])
    angle = robot.sim.q("door_bedroom")
    assert abs(angle) > math.radians(60)
    assert [d for d in robot.world_facts().doors if d.id == "bedroom"][0].open
    run(robot, [req("InvokePathPlanner", target="bedroom"), req("Navigation")])
    assert robot.status().room == "bedroom"


def test_stuck_door_does_not_swing(robot):
    robot.load_world("closed_door", faults=[{"kind": "stuck_door", "door": "bedroom"}])
    run(robot, [req("InvokePathPlanner", target="door:bedroom"), req("Navigation")])
    out = robot.execute(req("SwingDoor", "open", target="door:bedroom"))
    assert not out.ok and out.reason == "door stuck"
    assert abs(robot.sim.q("door_bedroom")) < math.radians(5)


def test_thrown_can_lands_in_the_wastebasket(robot):
    robot.load_world({"base": "default", "robot": {"position": [3.4, 1.2], "yaw": 0},
                      "objects": [{"id": "coke_can", "on": "coffee_table",
                                   "position": [2.6, 2.35]}]})
    grab = [req("InvokePathPlanner", target="coke", obj="coke"), req("Navigation"),
            req("PreshapeGripper", "cylinder", obj="coke"), req("GraspCylinder", obj="coke")]
    run(robot, grab)
    out = run(robot, [req("InvokePathPlanner", target="wastebasket"), req("Navigation"),
                      req("ThrowObject", target="wastebasket", obj="coke")])
    assert out.percepts["in"] == "wastebasket"
    pos = robot.sim.obj_pos("coke_can")
    assert abs(pos[0] - 4.3) < 0.2 and abs(pos[1] - 0.6) < 0.2 and pos[2] < 0.35


def test_vacuum_covers_the_bedroom(robot):
    robot.load_world({"base": "default", "robot": {"position": [3.75, 5.4], "yaw": 90}})
    out = run(robot, [req("Vacuum", "bedroom"), req("CheckCoverage", "0.8")])
    assert out.percepts["coverage"] >= 0.8
    assert not robot.status().moving  # the last sweep ends at rest, not coasting
    strict = robot.execute(req("CheckCoverage", "0.999"))
    assert not strict.ok and "below" in strict.reason


@pytest.mark.parametrize("people", [
    {"father": [2.9, 6.5], "son": [4.4, 6.0], "daughter": [2.6, 7.5], "mother": [3.8, 7.2]}], ids=["bedroom"])
def test_vacuum_reaches_the_floor_round_the_people_in_the_room(robot, people):
    """Rows blocked by people standing in the room leave floor behind them; the touch-up after
    the rows visits it (found by the held-out corpus: 88% in a bedroom with four people)."""
    room = "bedroom" if "mother" in people else "living_room"
    start = [3.75, 5.4] if room == "bedroom" else [4.4, 2.35]
    robot.load_world({"base": "default", "robot": {"position": start, "yaw": 90},
                      "people": {p: {"room": room, "position": xy, "yaw": 0} for p, xy in people.items()}})
    out = run(robot, [req("Vacuum", room), req("CheckCoverage", "0.9")])
    assert out.percepts["coverage"] >= 0.9


@pytest.mark.parametrize("steps", [
    [req("InvokePathPlanner", target="bedroom"), req("Navigation")],
    [req("GoForward", "0.5")],
    [req("GoBackward", "0.3")],
], ids=["navigation", "go-forward", "go-backward"])
def test_driving_actions_end_with_the_base_at_rest(robot, steps):
    robot.load_world("default")
    run(robot, steps)
    assert robot.sim.base_speed() < 0.01 and not robot.status().moving


def test_unknown_action_is_not_supported(robot):
    robot.load_world("default")
    out = robot.execute(req("Teleport"))
    assert not out.ok and out.reason == "not supported by this robot: Teleport"


def test_snapshot_png_is_written_and_not_blank(robot, tmp_path):
    robot.load_world("default")
    frame = robot.snapshot(str(tmp_path / "house.png"))
    assert frame.shape == (240, 320, 3) and frame.dtype == np.uint8
    assert (tmp_path / "house.png").stat().st_size > 2000
    assert frame.std() > 20  # rooms, walls and furniture, not one flat colour


def test_cancel_interrupts_a_running_navigation(robot):
    robot.load_world("default")
    robot.execute(req("InvokePathPlanner", target="bedroom"))

    def cancel_a_second_in(sim) -> None:  # simulated time: a wall-clock timer lost the race
        serve, t0 = sim.on_tick, sim.data.time  # once things at rest slept (4.8 m in < 0.15 s)

        def tick() -> None:
            if serve is not None:
                serve()
            if sim.data.time > t0 + 1.0:
                robot.cancel()

        sim.on_tick = tick

    robot.inspect(cancel_a_second_in)
    out = robot.execute(req("Navigation"))
    assert not out.ok and out.reason == "cancelled"


def test_safe_stop_puts_down_what_is_held(robot):
    robot.load_world("default")
    run(robot, [req("InvokePathPlanner", target="coke", obj="coke"), req("Navigation"),
                req("PreshapeGripper", "cylinder", obj="coke"), req("GraspCylinder", obj="coke")])
    out = robot.safe_stop()
    assert out.ok
    status = robot.status()
    assert status.holding is None and status.arm_stowed


def test_process_that_snapshots_and_exits_prints_nothing_on_stderr(tmp_path):
    code = ("from sim import SimRobot\n"
            "r = SimRobot()\n"
            f"r.snapshot({str(tmp_path / 'x.png')!r})\n")
    done = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0
    assert done.stderr == ""
    assert (tmp_path / "x.png").exists()


def test_snapshots_arrive_while_the_robot_drives(robot):
    import threading
    import time

    robot.load_world("default")
    robot.execute(req("InvokePathPlanner", target="bedroom"))
    done = []
    driver = threading.Thread(target=lambda: done.append(robot.execute(req("Navigation"))))
    driver.start()
    while robot.sim.sim_time < 1.0 and driver.is_alive():
        time.sleep(0.002)
    frame = robot.snapshot()
    taken_at = robot.sim.sim_time
    driver.join()
    assert done[0].ok and frame.shape == (240, 320, 3)
    assert taken_at < done[0].sim_time - 1.0  # served mid-drive, not after it


def test_identified_guest_follows_the_robot_to_the_kitchen(robot):
    robot.load_world("party")
    guest = ActionRequest("IdentifyUser", "guest", "Find_object", "guest", "", "", "guest")
    assert robot.execute(guest).ok
    run(robot, [req("InvokePathPlanner", target="kitchen"), req("Navigation")])
    assert robot.world_facts().people["guest"] == "kitchen"
    assert robot.world_facts().people["grandmother"] == "living_room"  # not identified: stays
    close = ActionRequest("IdentifyUser", "guest", "Find_object", "guest", "", "", "guest")
    assert robot.execute(close).percepts["distance"] < 1.5


def test_kb_knows_doors_and_their_state(robot):
    robot.load_world("closed_door")
    out = robot.execute(req("FindLocationFromKB", target="door:bedroom"))
    assert out.ok and out.percepts["open"] is False and out.percepts["door"] == "bedroom"
