"""World files and fault lists: overrides merge by id, bad data names the key."""
from __future__ import annotations

import pytest

from engine.errors import IdroError
from sim import SimRobot
from sim import faults as faults_mod
from sim import world as world_mod


def test_default_world_has_the_fig7_setting():
    w = world_mod.load("default")
    can = next(o for o in w.objects if o.id == "coke_can")
    assert (can.kind, can.state, can.shape) == ("coke", "can", "cylinder")
    assert w.room_at(*can.position[:2]) == "kitchen"
    assert can.position[2] == pytest.approx(0.9 + 0.06, abs=0.01)  # standing on the counter
    assert {p.id: p.room for p in w.people} == {"father": "bedroom", "son": "bedroom"}
    assert all(d.open for d in w.doors)


def test_shipped_variants_change_what_they_say():
    party = world_mod.load("party")
    assert {p.id for p in party.people} == {"father", "son", "grandmother", "guest"}
    assert any(o.kind == "coke" and o.state == "glass" for o in party.objects)
    closed = world_mod.load("closed_door")
    assert not next(d for d in closed.doors if d.id == "bedroom").open
    assert next(d for d in closed.doors if d.id == "kitchen").open


def test_overrides_move_remove_and_place_people():
    w = world_mod.load({"base": "default",
                        "objects": [{"id": "coke_can", "room": "living_room",
                                     "position": [2.0, 2.0, 0.06]},
                                    {"id": "cup", "remove": True}],
                        "people": {"son": {"room": "living_room", "position": [1.0, 1.5]},
                                   "father": None}})
    can = next(o for o in w.objects if o.id == "coke_can")
    assert w.room_at(*can.position[:2]) == "living_room" and can.position[2] == 0.06
    assert "cup" not in {o.id for o in w.objects}
    assert {p.id for p in w.people} == {"son"}


@pytest.mark.parametrize("world, needle", [
    ({"base": "nowhere"}, "unknown world 'nowhere'"),
    ({"base": "default", "robots": {}}, "'robots'"),
    ({"base": "default", "objects": [{"id": "x", "kind": "y", "shape": "cone", "size": [1]}]},
     "objects[x].shape"),
    ({"base": "default", "objects": [{"id": "x", "kind": "y", "shape": "box", "size": [0.1],
                                      "position": [1, 1]}]}, "objects[x].size"),
    ({"base": "default", "objects": [{"id": "x", "kind": "y", "shape": "sphere", "size": [0.1],
                                      "on": "piano"}]}, "unknown furniture 'piano'"),
    ({"base": "default", "people": {"son": {"room": "attic", "position": [1, 1]}}},
     "people.son.room"),
])
def test_bad_world_data_names_the_key(world, needle):
    with pytest.raises(IdroError) as err:
        world_mod.load(world)
    assert needle in str(err.value)


def test_unknown_fault_kind_lists_the_known_ones():
    with pytest.raises(IdroError) as err:
        faults_mod.parse([{"kind": "earthquake"}])
    assert "earthquake" in str(err.value) and "slip" in str(err.value)


@pytest.mark.sim
def test_fault_on_an_unknown_object_is_refused_at_load():
    with pytest.raises(IdroError, match="no object 'pizza'"):
        SimRobot(faults=[{"kind": "missing_object", "object": "pizza"}])


def _in_swing(door, world, x: float, y: float, margin: float = 0.05) -> bool:
    """(x, y) lies where the door's panel sweeps, opening either way (up to the hinge's 1.75 rad)."""
    import math

    from sim.house import door_geometry

    g = door_geometry(door, world)
    dx, dy = x - g["hx"], y - g["hy"]
    r = math.hypot(dx, dy)
    if r > g["length"] + margin:
        return False
    angle = math.atan2(dy, dx) - g["yaw"]  # 0 along the closed panel, +-: into either room
    angle = math.remainder(angle, 2 * math.pi)
    return abs(angle) <= 1.75 + margin / max(r, 0.1)


@pytest.mark.parametrize("name", ["default", "closed_door", "party", "flat", "dining"])
def test_nothing_in_a_shipped_house_stands_where_a_door_swings(name):
    """A door that hits furniture or an object cannot open fully: whoever closed it from the far
    side could not open it again (the chair in front of the bedroom door trapped the robot)."""
    world = world_mod.load(name)
    for door in world.doors:
        for f in world.furniture:
            x0, y0, x1, y1 = f.rect
            pts = [(x0, y0), (x1, y0), (x0, y1), (x1, y1), ((x0 + x1) / 2, (y0 + y1) / 2)]
            assert not any(_in_swing(door, world, *p) for p in pts), (door.id, f.id)
        for o in [*world.objects, *world.places]:
            if isinstance(o, world_mod.Place):  # places: full sizes
                half = max(o.size[:2]) / 2
            else:  # objects: cylinder radius, box half extents
                half = o.size[0] if o.shape != "box" else max(o.size[:2])
            x, y = o.position[:2]
            pts = [(x, y), (x + half, y), (x - half, y), (x, y + half), (x, y - half)]
            assert not any(_in_swing(door, world, *p) for p in pts), (door.id, o.id)
