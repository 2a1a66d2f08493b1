"""Every task in any house (issue 24): the houses benchmark's grid and judging (fast units), the
robot's geometry in houses other than the default (doors from the side they leave, rooms
searched surface by surface, objects deep on a table), and a seeded slice of bench/houses.py."""
from __future__ import annotations

import math
from collections import Counter
from pathlib import Path

import numpy as np
import pytest

from engine.errors import IdroError
from engine.robot import ActionRequest
from sweeps import houses

WORLDS = Path(__file__).resolve().parent.parent / "sim" / "worlds"
SHIPPED = ("default", "flat", "dining")


def req(action: str, value: str = "", subtask: str = "", target: str = "", obj: str = "",
        user: str = "father") -> ActionRequest:
    return ActionRequest(action, value, subtask, target, obj, "", user)


# ---- the grid (no sim) ---------------------------------------------------------------------------


@pytest.mark.parametrize("name", SHIPPED)
def test_every_category_has_runs_in_every_shipped_house(name):
    house = houses.load_house(WORLDS / f"{name}.yaml")
    cats = Counter(houses.category_of(c) for c in houses.commands(house))
    assert set(cats) == set(houses.load_grid()["categories"])
    assert all(n >= 2 for n in cats.values())  # at least two speakers or two times each


def test_the_grid_crosses_the_house_things_speakers_and_times():
    house = houses.load_house(WORLDS / "flat.yaml")
    cmds = houses.commands(house)
    doors = {c.expect["door"] for c in cmds if houses.category_of(c) == "ClosingDoor"}
    assert doors == {d.id for d in house.spec.doors}
    rooms = {c.expect["room"] for c in cmds if houses.category_of(c) == "Vacuuming"}
    assert rooms == {r.name for r in house.spec.rooms}
    carried = {c.expect["object"] for c in cmds if houses.category_of(c) == "Carrying"}
    assert "remote" in carried and "chair" not in carried  # 3 kg: only pushed and pulled
    assert {c.time for c in cmds} == set(houses.load_grid()["times"])
    assert len({c.speaker for c in cmds}) == houses.load_grid()["speakers"]
    assert len({c.id for c in cmds}) == len(cmds)
    guide = next(c for c in cmds if c.id.startswith("Guiding-") and c.expect["person"] == c.speaker)
    assert guide.text.startswith("Take me to the ")


def test_a_sample_is_seeded_and_spreads_over_the_categories():
    cmds = houses.commands(houses.load_house("flat"))
    a, b = houses.sample(cmds, 7, 22), houses.sample(cmds, 7, 22)
    assert [c.id for c in a] == [c.id for c in b]
    assert [c.id for c in houses.sample(cmds, 8, 22)] != [c.id for c in a]
    assert set(Counter(houses.category_of(c) for c in a).values()) == {2}
    assert houses.sample(cmds, 7, 0) == cmds


def test_a_run_closes_only_its_door_and_keeps_the_house_as_its_file_has_it():
    house = houses.load_house(WORLDS / "flat.yaml")
    cmd = next(c for c in houses.commands(house) if houses.category_of(c) == "OpeningDoor")
    scenario = houses.scenario_for(house, cmd)
    doors = {d["id"]: d["open"] for d in scenario["world"]["doors"]}
    assert doors[cmd.expect["door"]] is False
    assert sum(not v for v in doors.values()) == 1
    assert house.world["doors"][0]["open"] is True  # the house itself is not changed
    based = houses.load_house("party")  # a shipped name: `base:` plus the door's override
    cmd = next(c for c in houses.commands(based) if houses.category_of(c) == "OpeningDoor")
    assert houses.scenario_for(based, cmd)["world"] == {"base": "party", "doors": [
        {"id": cmd.expect["door"], "open": False}]}


def test_the_oracle_knows_the_house_words_for_its_own_things():
    words = houses.house_words(houses.load_house("flat").spec)
    assert words["objects"]["remote"] == ["remote"]
    assert "coca-cola" in words["objects"]["coke"]  # the household's own, where it has them
    assert words["rooms"]["hallway"] == ["hallway"]
    assert set(words["doors"]) == {"living_room", "bedroom", "kitchen", "pantry", "bathroom", "study"}


def test_a_bad_world_file_is_one_clear_error(tmp_path):
    with pytest.raises(IdroError, match="no world file"):
        houses.load_house(tmp_path / "nowhere.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("rooms: {hall: {rect: [0, 0, 1]}}\n", encoding="utf-8")
    with pytest.raises(IdroError, match=r"bad.yaml: .*rooms.hall.rect"):
        houses.load_house(bad)


def _row(house: str, verdict: str, sim_s: float = 30.0, wall_s: float = 1.0) -> houses.Row:
    from sweeps.heldout import Command, Record

    return houses.Row(house, "Carrying", Record(Command("x", "father", "kitchen", "10:00", "t",
                                                        {"effect": "handed"}), verdict),
                      sim_s, wall_s)


def test_the_target_is_per_house_and_counts_explained_refusals_but_not_tracebacks():
    good = [_row("a", "success")] * 9 + [_row("a", "refused")]
    assert houses.met(good)
    assert not houses.met(good + [_row("b", "success")] * 8 + [_row("b", "failed")] * 2)
    assert not houses.met(good[:-1] + [_row("a", "exception")])
    assert not houses.met([_row("a", "success", sim_s=10.0, wall_s=1.0)])  # below 20x real time
    table = houses.table(good, lambda r: r.house, "house")
    assert "|  100.0 |" in table and table.count("\n") == 3


# ---- the robot in other houses (sim) -------------------------------------------------------------


def test_the_bathroom_door_that_swings_in_is_shut_from_the_side_it_leaves(robot):
    # flat: the bathroom door opens into the bathroom, its back face 0.7 m from a wall; the
    # classic spot behind it is in that wall, and a spot in front is swept by the panel
    from sim.targets import door_spots

    robot.load_world("flat")
    rings = robot.inspect(lambda sim: door_spots(sim, "bathroom"))
    assert rings and all(rings)
    steps = [req("InvokePathPlanner", target="door:bathroom", subtask="Move_to_location"),
             req("Navigation", target="door:bathroom", subtask="Move_to_location"),
             req("InvokeArmMotionPlanner", target="door:bathroom", subtask="Open_door"),
             req("SwingDoor", "close", target="door:bathroom", subtask="Open_door")]
    for step in steps:
        out = robot.execute(step)
        assert out.ok, (step.action, out.reason)
    assert robot.inspect(lambda sim: abs(sim.q("door_bathroom"))) < math.radians(10)


def test_a_room_search_looks_until_every_surface_was_in_view_and_says_which(robot):
    robot.load_world("flat")
    robot.inspect(lambda sim: sim.teleport("remote", (3.3, 0.2, 0.0125)))  # the floor, in a corner
    found = robot.execute(req("FindLocationFromVision", "far-field", "Find_object", "living_room",
                              obj="remote"))
    assert found.ok and found.percepts["object"] == "remote"
    assert found.percepts["surfaces_seen"] and "floor" in found.percepts["surfaces_seen"]
    robot.load_world("flat", faults=[{"kind": "missing_object", "object": "remote"}])
    gone = robot.execute(req("FindLocationFromVision", "far-field", "Find_object", "living_room",
                             obj="remote"))
    assert not gone.ok and gone.failure == "not-found"
    assert set(gone.percepts["surfaces_seen"]) == {"coffee_table", "floor", "sofa", "tv_stand"}
    assert gone.percepts["surfaces_unseen"] == []
    assert gone.reason == "remote not visible in the living room"


def test_the_cup_in_the_middle_of_the_dining_table_is_reached_by_moving_in_close(robot):
    robot.load_world("dining")
    steps = [req("InvokePathPlanner", target="cup", obj="cup", subtask="Move_to_location"),
             req("Navigation", target="cup", obj="cup", subtask="Move_to_location"),
             req("InvokeArmMotionPlanner", obj="cup", subtask="Grasp_object"),
             req("PreshapeGripper", obj="cup", subtask="Grasp_object"),
             req("GraspCylinder", obj="cup", subtask="Grasp_object"),
             req("StowArm", subtask="Grasp_object")]
    for step in steps:
        out = robot.execute(step)
        assert out.ok, (step.action, out.reason)
    assert robot.status().holding == "cup"
    x, y = robot.status().pose[:2]
    assert robot.inspect(lambda sim: sim.grid().free(x, y))  # backed out of the margin to fold in


def test_the_flat_remote_is_taken_from_above_with_the_pads_clear_of_the_table(robot):
    robot.load_world("flat")
    steps = [req("InvokePathPlanner", target="remote", obj="remote", subtask="Move_to_location"),
             req("Navigation", target="remote", obj="remote", subtask="Move_to_location"),
             req("InvokeArmMotionPlanner", obj="remote", subtask="Grasp_object")]
    for step in steps:
        out = robot.execute(step)
        assert out.ok, (step.action, out.reason)
    assert out.percepts["grip"] == "top"
    for step in (req("PreshapeGripper", obj="remote", subtask="Grasp_object"),
                 req("GraspBox", obj="remote", subtask="Grasp_object")):
        out = robot.execute(step)
        assert out.ok, (step.action, out.reason)
    assert robot.inspect(lambda sim: float(sim.obj_pos("remote")[2])) > 0.45 + 0.03


# ---- a seeded slice of the benchmark -------------------------------------------------------------


def test_a_seeded_slice_of_the_houses_benchmark_is_judged_by_the_sim(tmp_path):
    house = houses.load_house("flat")
    cmds = [c for c in houses.commands(house)
            if c.id in ("ClosingDoor-bathroom-father-1000", "Carrying-cup-grandmother-1930")]
    jobs = [houses.HouseJob(c, house, 1, 120.0) for c in cmds]
    rows = houses.campaign(jobs, workers=0, out=tmp_path / "houses.jsonl")
    assert {r.record.cmd.id: r.verdict for r in rows} == {
        "ClosingDoor-bathroom-father-1000": "success", "Carrying-cup-grandmother-1930": "success"}
    assert all(r.sim_s > 0 for r in rows)
    assert len((tmp_path / "houses.jsonl").read_text().splitlines()) == 2
    report = houses.report(rows, 1.0, 1)
    assert "flat/ClosingDoor" in report and "flat/Carrying" in report
    assert np.isfinite(houses.tally(rows)["speed"])
