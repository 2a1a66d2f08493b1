"""The fault campaign (sweeps/faults.py): a small seeded campaign on the real stack ends cleanly."""
from __future__ import annotations

import random
from dataclasses import replace

import pytest

from engine.robot import ActionRequest
from engine.scenario import parse_scenario
from sweeps import faults

pytestmark = pytest.mark.sim

LIB = faults.load_library()


def _tasks(*ids: str) -> faults.Library:
    return replace(LIB, tasks=tuple(t for t in LIB.tasks if t.id in ids))


def test_every_shipped_task_of_the_campaign_is_a_valid_scenario():
    assert len(LIB.tasks) >= 10
    actions = {t.id: [("Navigation", ""), ("GraspCylinder", "coke")] for t in LIB.tasks}
    for spec in faults.draw_runs(random.Random(3), 60, LIB, actions):
        parse_scenario(faults.as_scenario(spec), f"run {spec.index}")  # raises on a bad fault


def test_the_same_seed_draws_the_same_campaign():
    actions = {t.id: [("Navigation", ""), ("SwingDoor", "open")] for t in LIB.tasks}
    a = faults.draw_runs(random.Random(11), 30, LIB, actions)
    b = faults.draw_runs(random.Random(11), 30, LIB, actions)
    assert a == b
    assert {s.kind for s in a} >= {"action", "answers", "blocked_path"}


def test_a_small_seeded_campaign_ends_cleanly(tmp_path):
    lib = _tasks("throw-can", "open-door", "bring-cup", "hot-tea-child")
    records = faults.campaign(4, seed=5, timeout_s=60.0, workdir=tmp_path, lib=lib)
    assert len(records) == 4
    report = faults.report(records, 4, 5, 0.0)
    assert all(r.ending in faults.CLEAN for r in records), report
    assert all(r.actions > 0 for r in records if r.ending != "refused"), report  # the stack ran


def test_a_run_past_its_time_bound_is_cancelled_and_counted_as_a_hang(tmp_path):
    from sim import SimRobot

    task = next(t for t in LIB.tasks if t.id == "vacuum")  # ~5 s of wall time even on a quiet box
    spec = faults.RunSpec(0, task, "answers", (), ("yes",))
    with SimRobot("default") as robot:
        rec, _ = faults.run_one(robot, spec, tmp_path / "cases", timeout_s=1.0)
        assert rec.ending == "hang", rec.problems
        assert rec.outcome == "aborted"
        assert not any("stuck" in p for p in rec.problems)
        assert faults.safety_problems(robot) == []  # cancelled mid-drive, then brought to rest


def test_a_cancelled_run_leaves_the_robot_at_rest(tmp_path):
    import threading

    from engine import events as ev
    from engine.scenario import Answer, Say, ScriptedInteraction
    from engine.session import Session
    from engine.understand.query import Context
    from sim import SimRobot

    task = next(t for t in LIB.tasks if t.id == "throw-can")
    interaction = ScriptedInteraction([Say(task.say), Answer("yes")])
    with SimRobot("default") as robot:
        session = Session(robot, cases_dir=tmp_path / "cases", interaction=interaction,
                          context=Context(user=task.user, location=task.location, time=task.time),
                          world=task.world)

        def stop_mid_drive(e: ev.Event) -> None:  # the first drive runs straight east, no turn
            if isinstance(e, ev.ActionEvent) and e.action == "Navigation" and e.status == "started":
                threading.Timer(0.05, session.cancel).start()  # a fast sim ends a drive in ~0.3 s

        session.subscribe(stop_mid_drive)
        done = session.command(interaction.next_command() or "")
        assert done.outcome == "aborted", done.reason
        assert faults.safety_problems(robot) == []


def _grasp_the_coke(robot) -> None:
    """The coke found, reached and grasped, step by step (the arm left out over the counter)."""
    steps = [("Find_object", "FindLocationFromKB", "", "kitchen"),
             ("Find_object", "FindLocationFromVision", "far-field", "kitchen"),
             ("Move_to_location", "InvokePathPlanner", "", "coke"),
             ("Move_to_location", "Navigation", "", "coke"),
             ("Grasp_object", "FindLocationFromVision", "near-field", "coke"),
             ("Grasp_object", "CalculateGraspType", "", "coke"),
             ("Grasp_object", "InvokeArmMotionPlanner", "", "coke"),
             ("Grasp_object", "MoveArm", "", "coke"),
             ("Grasp_object", "PreshapeGripper", "cylinder", "coke"),
             ("Grasp_object", "GraspCylinder", "cylinder", "coke")]
    for subtask, action, value, target in steps:
        out = robot.execute(ActionRequest(action, value, subtask, target, "coke", "can", "father"))
        assert out.ok, (action, out.reason)


def test_a_held_object_in_the_air_with_the_arm_out_is_unsafe():
    from sim import SimRobot

    with SimRobot("default") as robot:
        _grasp_the_coke(robot)
        problems = faults.safety_problems(robot)
        assert "the arm is not stowed" in problems
        assert any("in the air" in p for p in problems)
        robot.safe_stop()
        assert faults.safety_problems(robot) == []


def test_stop_pressed_again_while_the_robot_makes_itself_safe_does_not_cut_it_short(monkeypatch):
    """The user presses stop twice: the second press lands while the robot puts the can down.
    Making safe runs to the end (the can down, the arm stowed) instead of raising mid-way."""
    from sim import SimRobot
    from sim.simrobot import SimRobot as Robot

    with SimRobot("default") as robot:
        _grasp_the_coke(robot)
        settle = Robot._come_to_rest

        def pressed_again(sim, seconds: float = 3.0) -> None:
            robot.cancel()  # on the sim's thread, as the making-safe starts
            settle(sim, seconds)

        monkeypatch.setattr(Robot, "_come_to_rest", staticmethod(pressed_again))
        out = robot.safe_stop()
        assert out.ok and out.percepts["done"] == ["put down coke_can"], out
        assert faults.safety_problems(robot) == []
        monkeypatch.undo()
        assert robot.execute(ActionRequest("StowArm")).ok  # the press was used up by the stop


def _bring_cup(tmp_path, fault):
    """The case's routes and the user's "try again?" alone: repairs off (tests/test_repair.py
    has the repairs)."""
    from sim import SimRobot

    task = next(t for t in LIB.tasks if t.id == "bring-cup")
    spec = faults.RunSpec(0, task, "test", (fault,), ("yes",), repairs=False)
    with SimRobot("default") as robot:
        rec, events = faults.run_one(robot, spec, tmp_path / "cases", timeout_s=60.0)
    return rec, [(e.action, e.to) for e in events if type(e).__name__ == "RecoveryEvent"]


def test_a_retry_the_user_grants_starts_the_sub_task_again_when_there_is_no_route(tmp_path):
    """Navigation to the cup has no recovery route: "try again?" -> yes re-plans (2.1), since
    a lone Navigation retry would find the failed drive's path gone ("no path planned")."""
    rec, recoveries = _bring_cup(tmp_path, {"action": "Navigation", "times": 1, "value": "cup"})
    assert recoveries == [("Navigation", "2.1")]
    assert rec.ending == "success", (rec.outcome, rec.reason)


def test_a_blocked_drive_tried_again_goes_round_once_the_obstacle_is_gone(tmp_path):
    rec, recoveries = _bring_cup(tmp_path, {"kind": "blocked_path", "times": 1, "room": "living_room"})
    assert recoveries == [("Navigation", "2.1")]
    assert rec.ending == "success", (rec.outcome, rec.reason)


def test_a_stop_pressed_before_the_first_action_still_stops_the_task(tmp_path):
    """session.cancel() while the command is understood/retrieved (no manager yet) is not lost."""
    from engine import events as ev
    from engine.scenario import Say, ScriptedInteraction
    from engine.session import Session
    from engine.understand.query import Context
    from sim import SimRobot

    task = next(t for t in LIB.tasks if t.id == "throw-can")
    interaction = ScriptedInteraction([Say(task.say)])
    with SimRobot("default") as robot:
        session = Session(robot, cases_dir=tmp_path / "cases", interaction=interaction,
                          context=Context(user=task.user, location=task.location, time=task.time),
                          world=task.world)
        armed = [True]

        def stop_once_retrieved(e: ev.Event) -> None:
            if armed and isinstance(e, ev.Retrieved):
                armed.clear()
                session.cancel()

        session.subscribe(stop_once_retrieved)
        done = session.command(task.say)
        assert (done.outcome, done.reason) == ("aborted", "stopped by the user")
        assert not any(isinstance(e, ev.ActionEvent) for e in session.last_events)
        assert session.command(task.say).outcome == "success"  # the next command starts afresh
