"""Doorways: `idro worlds validate` and the path planner agree, from one fact (sim/planning.py
DOORWAY_MIN, the tight grid's clearance TIGHT_INFLATE and the open panel, sim/house.py): a
doorway the validator accepts the base really drives through, a narrower one the validator
rejects at its line, and an open panel in front of another doorway (the held-out narrow cottage,
set D: its passage door, open into a 1.2 m passage, stands in front of the 0.75 m bedroom
doorway) is swung into its other room by the robot on its way, so the validator accepts it."""
from __future__ import annotations

import pytest
import yaml

from engine.robot import ActionRequest
from sim.planning import DOORWAY_MIN
from sim.worldcheck import validate


def req(action: str, target: str) -> ActionRequest:
    return ActionRequest(action, "", "Move_to_location", target, "", "", "father")


def two_rooms(width: float) -> dict:
    """A hall (west) and a den (east), one door between them of `width`, open into the den."""
    return {"rooms": {"hall": {"rect": [0.0, 0.0, 3.0, 4.0]}, "den": {"rect": [3.0, 0.0, 6.0, 4.0]}},
            "doors": [{"id": "den", "between": ["hall", "den"], "at": [3.0, 1.7], "width": width}],
            "furniture": [{"id": "sofa", "room": "den", "rect": [5.0, 3.0, 5.95, 3.95], "height": 0.45}],
            "robot": {"position": [1.0, 1.0], "yaw": 0}}


def write(tmp_path, world: dict) -> tuple[str, str]:
    path = tmp_path / "house.yaml"
    text = yaml.safe_dump(world, default_flow_style=None, sort_keys=False)
    path.write_text(text, encoding="utf-8")
    return str(path), text


def drive_to(robot, world: dict, room: str):
    robot.load_world(world)
    planned = robot.execute(req("InvokePathPlanner", room))
    if not planned.ok:
        return planned
    return robot.execute(req("Navigation", room))


@pytest.mark.parametrize("width", [0.75, DOORWAY_MIN], ids=["0.75m", "the_minimum"])
def test_a_doorway_the_validator_accepts_the_base_drives_through(robot, tmp_path, width):
    world = two_rooms(width)
    report = validate(write(tmp_path, world)[0])
    assert report.ok, report.lines
    moved = drive_to(robot, world, "den")
    assert moved.ok, moved.reason
    assert robot.inspect(lambda sim: sim.robot_room()) == "den"


def test_a_doorway_narrower_than_the_minimum_is_rejected_at_its_line(tmp_path):
    narrow = round(DOORWAY_MIN - 0.01, 2)
    path, text = write(tmp_path, two_rooms(narrow))
    report = validate(path)
    line = next(n for n, t in enumerate(text.splitlines(), 1) if f"width: {narrow}" in t)
    assert report.lines == (f"{path}:{line}: doors[den].width: the den doorway, {narrow:g} m wide, is too "
                            f"narrow for the robot: its 0.5 m base needs a doorway of at least "
                            f"{DOORWAY_MIN:g} m (its clearance each side and the open panel); widen it "
                            f"to {DOORWAY_MIN:g} m or more",), report.lines


def cottage(between: list[str]) -> dict:
    """The narrow cottage's back passage, small: a parlour (south), a 1.2 m passage over its east
    part, a bedroom west of the passage through a 0.75 m doorway at the passage's west end, the
    passage door 0.1 m east of the bedroom wall; `between` orders whose room its panel swings into."""
    return {"rooms": {"parlour": {"rect": [0.0, 0.0, 4.0, 3.4]}, "passage": {"rect": [3.0, 3.4, 5.4, 4.6]},
                      "bedroom": {"rect": [0.0, 3.4, 3.0, 7.0]}},
            "doors": [{"id": "passage", "between": between, "at": [3.5, 3.4], "width": 0.8},
                      {"id": "bedroom", "between": ["passage", "bedroom"], "at": [3.0, 4.0], "width": 0.75}],
            "robot": {"position": [2.6, 1.8], "yaw": 90}}


def test_an_open_panel_in_front_of_a_doorway_is_swung_into_its_other_room_on_the_way(robot, tmp_path):
    # open into the passage, across the bedroom doorway: valid (the robot moves the panel), and the
    # planner draws it shut from the passage (nothing fits behind it, nor beyond its free end, to
    # push it), pushes it open into the parlour and goes on through the 0.75 m bedroom doorway; the
    # door stays open, as found
    import math

    world = cottage(["parlour", "passage"])
    report = validate(write(tmp_path, world)[0])
    assert report.ok, report.lines
    robot.load_world(world)
    planned = robot.execute(req("InvokePathPlanner", "bedroom"))
    assert planned.ok, planned.reason
    assert planned.percepts["swung_aside"] == ["passage"]
    moved = robot.execute(req("Navigation", "bedroom"))
    assert moved.ok, moved.reason
    assert robot.inspect(lambda sim: sim.robot_room()) == "bedroom"
    angle = robot.inspect(lambda sim: sim.q("door_passage"))
    assert abs(angle) > math.radians(60)  # open, into the parlour now
    assert robot.inspect(lambda sim: sim.world.room_at(*sim.site_pos("handle_passage")[:2])) == "parlour"


def test_a_door_open_by_a_wall_is_shut_from_a_room_it_joins_not_through_the_wall(robot):
    # the bedroom door stands open into the bedroom, 0.22 m from the parlour's wall: the spot
    # 0.6 m in front of its handle's face lies in the parlour, beyond that wall; it is shut from
    # beyond its free end, in the bedroom
    import math

    robot.load_world(cottage(["passage", "parlour"]))
    for action, value in (("InvokePathPlanner", ""), ("Navigation", ""), ("SwingDoor", "close")):
        out = robot.execute(ActionRequest(action, value, "Close_door", "door:bedroom", "", "", "father"))
        assert out.ok, (action, out.reason)
        if action == "Navigation":
            assert robot.inspect(lambda sim: sim.robot_room()) == "bedroom"
    assert abs(robot.inspect(lambda sim: sim.q("door_bedroom"))) < math.radians(10)
