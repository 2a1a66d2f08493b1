"""Classes the held-out maisonette found (issue 24, set C), each in two small houses made here
(one the other's mirror image, so no direction or name is special): a person at a desk asked to
step aside, a door closed from inside the room it leads into, a room searched from as many
vantage points as its surfaces need, and a door the house names by its own id."""
from __future__ import annotations

import copy
import math

import pytest

from engine.robot import ActionRequest

WIDTH = 6.0  # the test houses' east-west extent: the mirror is x -> WIDTH - x


def req(action: str, value: str = "", subtask: str = "", target: str = "", obj: str = "",
        user: str = "father") -> ActionRequest:
    return ActionRequest(action, value, subtask, target, obj, "", user)


def mirrored(world: dict) -> dict:
    """The same house with west and east swapped (rects, points and yaws)."""
    w = copy.deepcopy(world)

    def rect(r: list[float]) -> list[float]:
        return [WIDTH - r[2], r[1], WIDTH - r[0], r[3]]

    def point(p: list[float]) -> list[float]:
        return [WIDTH - p[0], *p[1:]]

    for room in w["rooms"].values():
        room["rect"] = rect(room["rect"])
    for key in ("furniture", "places", "objects", "doors"):
        for item in w.get(key, []):
            if "rect" in item:
                item["rect"] = rect(item["rect"])
            for k in ("position", "at"):
                if k in item:
                    item[k] = point(item[k])
    for p in [*w.get("people", {}).values(), w["robot"]]:
        p["position"] = point(p["position"])
        p["yaw"] = 180 - p.get("yaw", 0)
    return w


def both(world: dict) -> list[dict]:
    return [world, mirrored(world)]


# A study (west) off a hallway (east): a desk against the west wall with a stapler on it, a paper
# bin beside the desk, a sofa bed and a bookshelf, and the father at the desk facing it, his hand
# over the desk's edge: the only way to the stapler is where he stands.
STUDY = {
    "rooms": {"study": {"rect": [0.0, 0.0, 3.6, 2.7]}, "hallway": {"rect": [3.6, 0.0, 6.0, 2.7]}},
    "doors": [{"id": "study", "between": ["hallway", "study"], "at": [3.6, 1.7], "width": 0.9}],
    "furniture": [
        {"id": "desk", "room": "study", "rect": [0.05, 0.7, 0.75, 2.1], "height": 0.75},
        {"id": "sofa_bed", "room": "study", "rect": [0.8, 0.05, 2.6, 0.9], "height": 0.45},
        {"id": "bookshelf", "room": "study", "rect": [0.5, 2.3, 2.2, 2.65], "height": 1.8}],
    "places": [{"id": "paper_bin", "kind": "wastebasket", "room": "study", "position": [0.95, 2.1],
                "size": [0.3, 0.3, 0.3]}],
    "objects": [{"id": "stapler", "kind": "stapler", "state": "box", "shape": "box", "on": "desk",
                 "position": [0.4, 1.9], "size": [0.07, 0.02, 0.025]}],
    "people": {"father": {"room": "study", "position": [1.4, 1.45], "yaw": 180}},
    "robot": {"position": [5.0, 1.3], "yaw": 180},
}


@pytest.mark.parametrize("world", both(STUDY), ids=["study", "study_mirrored"])
def test_a_person_at_the_desk_steps_aside_and_the_stapler_is_reached_past_where_he_stood(robot, world):
    # the spots by the desk are checked for what the stowed pads meet above the bed-high band:
    # that check must see the house as the plan does, without him, and after he moved
    robot.load_world(world)
    planned = robot.execute(req("InvokePathPlanner", target="stapler", obj="stapler",
                                subtask="Move_to_location"))
    assert planned.ok, planned.reason
    assert robot.inspect(lambda sim: sim.people.made_way) == ["father"]
    moved = robot.execute(req("Navigation", target="stapler", obj="stapler", subtask="Move_to_location"))
    assert moved.ok, moved.reason
    x, y, _ = robot.inspect(lambda sim: sim.base_pose())
    stapler = robot.inspect(lambda sim: sim.obj_pos("stapler")[:2].copy())
    assert math.hypot(stapler[0] - x, stapler[1] - y) < 0.85  # within the arm's reach


# A hall (south) and a 1.4 m passage off it (north), the passage door hinged 0.25 m from the
# passage's west wall: open, its panel stands along that wall, with no room for the base behind it.
CORRIDOR = {
    "rooms": {"hall": {"rect": [0.0, 0.0, 6.0, 1.5]}, "passage": {"rect": [0.0, 1.5, 1.4, 6.0]}},
    "doors": [{"id": "passage", "between": ["hall", "passage"], "at": [0.7, 1.5], "width": 0.9}],
    "robot": {"position": [3.0, 0.75], "yaw": 180},
}
CORNERED = [(w, "study", "study") for w in both(STUDY)] + [(w, "passage", "passage") for w in both(CORRIDOR)]


@pytest.mark.parametrize("world,door,room", CORNERED,
                         ids=["study", "study_mirrored", "passage", "passage_mirrored"])
def test_a_door_open_against_a_corner_it_cannot_get_into_is_shut_from_beyond_its_free_end(
        robot, world, door, room):
    # the door stands open into `room`, its panel over a corner the robot cannot get into (the
    # sofa bed leaves 0.37 m by the panel's end; the passage's wall 0.25 m behind it): the face
    # that swings away is reached round the panel's free end
    robot.load_world(world)
    assert abs(robot.inspect(lambda sim: sim.q(f"door_{door}"))) > 1.4
    for action, value in (("InvokePathPlanner", ""), ("Navigation", ""), ("SwingDoor", "close")):
        out = robot.execute(req(action, value, "Close_door", target=f"door:{door}"))
        assert out.ok, (action, out.reason)
    assert abs(robot.inspect(lambda sim: sim.q(f"door_{door}"))) < math.radians(10)
    assert robot.inspect(lambda sim: sim.robot_room()) == room


# A kitchen (west) and a living room (east) off a hallway (north): the living room's own door
# (id living_room, open) and a serving door straight from the kitchen (id serving_door, shut).
SERVING = {
    "rooms": {"kitchen": {"rect": [0.0, 0.0, 3.0, 3.0]}, "living_room": {"rect": [3.0, 0.0, 6.0, 3.0]},
              "hallway": {"rect": [0.0, 3.0, 6.0, 4.5]}},
    "doors": [{"id": "kitchen", "between": ["hallway", "kitchen"], "at": [1.5, 3.0], "width": 0.9},
              {"id": "living_room", "between": ["hallway", "living_room"], "at": [4.5, 3.0], "width": 0.9},
              {"id": "serving_door", "between": ["kitchen", "living_room"], "at": [3.0, 1.0], "width": 0.9,
               "open": False}],
    "furniture": [{"id": "counter", "room": "kitchen", "rect": [0.05, 0.05, 0.65, 2.0], "height": 0.9}],
    "people": {"mother": {"room": "kitchen", "position": [1.2, 2.2], "yaw": 0}},
    "robot": {"position": [3.0, 3.75], "yaw": 0},
}


@pytest.mark.parametrize("world", both(SERVING), ids=["serving", "serving_mirrored"])
def test_a_door_the_house_names_by_its_own_id_is_the_door_opened(world, tmp_path):
    # "open the serving door door": the serving door, shut, not the living room's door, open
    import yaml

    from sweeps import houses

    path = tmp_path / "serving.yaml"
    path.write_text(yaml.safe_dump(world), encoding="utf-8")
    house = houses.load_house(path)
    cmd = next(c for c in houses.commands(house) if c.id == "OpeningDoor-serving_door-mother-1000")
    rows = houses.campaign([houses.HouseJob(cmd, house, 1, 300.0)], workers=0)
    assert rows[0].verdict == "success", rows[0].record.why


def with_laptop(world: dict) -> dict:
    """The study with a laptop on the desk straight behind the father as seen from the door."""
    w = copy.deepcopy(world)
    w["objects"] = [{"id": "laptop", "kind": "laptop", "state": "box", "shape": "box", "on": "desk",
                     "position": [0.4, 1.45], "size": [0.11, 0.16, 0.01], "mass": 1.5}]
    return w


@pytest.mark.parametrize("world", both(with_laptop(STUDY)), ids=["study", "study_mirrored"])
def test_a_desk_partly_hidden_by_a_person_is_looked_at_again_from_where_the_rest_shows(robot, world):
    # most of the desk is in view from the door, the part behind the father is not: the search
    # goes on to a spot that shows that part, and finds the laptop there
    robot.load_world(world)
    found = robot.execute(req("FindLocationFromVision", "far-field", "Find_object", "study", obj="laptop"))
    assert found.ok, found.reason
    assert found.percepts["object"] == "laptop" and "desk" in found.percepts["surfaces_seen"]


# A bathroom (north) over a kitchen (south), its door shut: a mug on the washbasin in the
# bathroom's south-west corner, 0.35 m from the wall the kitchen shares.
BATHROOM = {
    "rooms": {"kitchen": {"rect": [0.0, 0.0, 4.0, 2.0]}, "bathroom": {"rect": [0.0, 2.0, 4.0, 4.0]}},
    "doors": [{"id": "bathroom", "between": ["kitchen", "bathroom"], "at": [3.0, 2.0], "width": 0.9,
               "open": False}],
    "furniture": [{"id": "washbasin", "room": "bathroom", "rect": [0.05, 2.05, 0.55, 2.65], "height": 0.85}],
    "objects": [{"id": "mug", "kind": "toothbrush_mug", "state": "cup", "shape": "cylinder",
                 "on": "washbasin", "position": [0.3, 2.35], "size": [0.035, 0.05]}],
    "robot": {"position": [1.5, 1.0], "yaw": 90},
}


@pytest.mark.parametrize("world", both(BATHROOM), ids=["bathroom", "bathroom_mirrored"])
def test_a_thing_in_the_next_room_is_never_approached_through_the_wall(robot, world):
    robot.load_world(world)
    planned = robot.execute(req("InvokePathPlanner", target="mug", obj="toothbrush_mug",
                                subtask="Move_to_location"))
    end = robot.inspect(lambda sim: sim.route.waypoints[-1] if planned.ok else None)
    assert not planned.ok or robot.inspect(lambda sim: sim.world.room_at(*end)) == "bathroom"
