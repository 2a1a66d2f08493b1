"""Every task in any house (issue 24): the houses benchmark's grid and judging (fast units), the
robot's geometry in houses other than the default (doors from the side they leave, rooms
searched surface by surface, objects deep on a table), and a seeded slice of bench/houses.py."""
from __future__ import annotations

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

# One run per task category whose geometry a house decides, spread over the two shipped houses
# other than the default (whose sim tests are in the other files): together they cover bring,
# throw, put away, find, door, vacuum, guide and push. Chosen runs, not a sample, so the slice
# stays cheap (~16 s of CPU for the eight): the smallest room to vacuum, the door that opens
# against a wall, the cup in the middle of a table, the book on a shelf against a wall.
SLICE = {
    "flat": ["ClosingDoor-bathroom-father-1000", "Vacuuming-bathroom-mother-1000",
             "Guiding-grandmother-kitchen-father-1000", "Throwing-cup-grandmother-1930"],
    "dining": ["Carrying-cup-grandmother-1000", "PuttingAway-cup-grandmother-1000",
               "Searching-book-father-1000", "Pushing-book-father-1930"],
}


@pytest.mark.parametrize("name", sorted(SLICE))
def test_a_slice_of_the_houses_benchmark_is_verified_by_the_sim_in_another_house(name, tmp_path):
    house = houses.load_house(name)
    cmds = {c.id: c for c in houses.commands(house)}
    jobs = [houses.HouseJob(cmds[i], house, 1, 300.0) for i in SLICE[name]]
    rows = houses.campaign(jobs, workers=0, out=tmp_path / "houses.jsonl")
    verdicts = {r.record.cmd.id: (r.verdict, r.record.why) for r in rows}
    assert all(v in ("success", "asked_right") for v, _ in verdicts.values()), verdicts
    assert all(r.sim_s > 0 for r in rows)
    assert len((tmp_path / "houses.jsonl").read_text().splitlines()) == len(jobs)
    report = houses.report(rows, 1.0, 1)
    assert all(f"{name}/{houses.category_of(j.cmd)}" in report for j in jobs)
    assert np.isfinite(houses.tally(rows)["speed"])
