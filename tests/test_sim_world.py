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


def test_the_chair_where_it_trapped_the_robot_is_found_in_the_bedroom_doors_swing():
    """A door that hits furniture or an object cannot open fully: whoever closed it from the far
    side could not open it again (the chair at [3.6, 3.4] trapped the robot). Every shipped house
    is checked for this by `idro worlds validate` (tests/test_worlds_cli.py)."""
    from sim.worldcheck import layout

    moved = world_mod.load({"base": "default", "objects": [{"id": "chair", "position": [3.6, 3.4]}]})
    assert [p.path for p in layout(moved) if "door swings" in p.message] == [("objects", "chair", "position")]
    assert not layout(world_mod.load("default"))


def test_a_world_file_anywhere_loads_by_path_and_bases_on_a_path(tmp_path):
    (tmp_path / "home.yaml").write_text("base: default\ndescription: mine\n", encoding="utf-8")
    (tmp_path / "away.yaml").write_text("base: ./home.yaml\npeople: {father: null}\n", encoding="utf-8")
    w = world_mod.load(str(tmp_path / "away.yaml"))
    assert (w.name, w.description, {p.id for p in w.people}) == ("away", "", {"son"})
    assert world_mod.load(str(tmp_path / "home.yaml")).description == "mine"  # a file's own, not inherited


@pytest.mark.parametrize("world, needle", [
    ({"base": "default", "people": {"p1": 1}}, "people.p1: expected a mapping"),
    ({"base": "default", "people": [1, 2]}, "people: expected a mapping"),
    ({"base": "default", "robot": {"position": [float("nan"), 1.0]}}, "robot.position: nan is not a finite"),
    ({"base": "default", "robot": {"yaw": float("inf")}}, "robot.yaw: inf is not a finite"),
    ({"base": "default", "people": {"son": {"room": "bedroom", "position": [1e300, -1e300]}}},
     "people.son.position: 1e+300 is out of range"),
    ({"base": "default", "objects": [{"id": "cup", "size": [0, 0]}]}, "objects[cup].size: 0 is out of range"),
    ({"base": "default", "objects": [{"id": "cup", "size": [-1, -1]}]}, "objects[cup].size: -1 is out"),
    ({"base": "default", "furniture": [{"id": "bed", "height": True}]},
     "furniture[bed].height: expected a number"),
    ({"base": "default", "doors": "open"}, "doors: expected a list"),
    ({"base": "default", "synonyms": {"telly": "tv"}}, "synonyms.telly: 'tv' is not a room"),
])
def test_wrong_values_are_one_idro_error_never_a_crash(world, needle):
    with pytest.raises(IdroError) as err:
        world_mod.load(world)
    assert needle in str(err.value)


def test_a_house_too_big_or_too_long_is_refused_at_once():
    """A typo that puts one room 100 m away, or a list of thousands, is refused, not mapped."""
    far = {"base": "default", "rooms": {"attic": {"rect": [100.0, 0.0, 103.0, 3.0]}}}
    with pytest.raises(IdroError, match="rooms: the rooms span 103 m by 8 m"):
        world_mod.load(far)
    many = {"base": "default", "blocked": [[1.0, 1.0, 1.1, 1.1]] * 1001}
    with pytest.raises(IdroError, match="blocked: 1001 entries"):
        world_mod.load(many)
