"""A target (STARGET) is read once into a Target value, and written back as the same string."""
from __future__ import annotations

import pytest

from engine.robot import ObjectFact, WorldFacts
from engine.target import SPEAKER, Target

WIRE = {
    "door:kitchen": ("door", "kitchen", "kitchen"),
    "door:pantry_door": ("door", "pantry_door", "pantry_door"),
    "door": ("door", "", ""),
    "user": ("user", SPEAKER, ""),
    "kitchen": ("name", "kitchen", ""),
    "coke": ("name", "coke", ""),
    "": ("", "", ""),
}


@pytest.mark.parametrize("wire", sorted(WIRE))
def test_a_target_says_its_kind_name_and_room_and_gives_back_its_wire_string(wire: str) -> None:
    target = Target.parse(wire)
    assert (target.kind, target.name, target.room) == WIRE[wire]
    assert str(target) == wire


def test_a_rooms_door_is_named_for_the_room() -> None:
    assert str(Target.door("bedroom")) == "door:bedroom"
    assert Target.door("bedroom") == Target.parse("door:bedroom")
    assert str(Target.door("")) == "door"  # some door: the house says which


def test_the_world_tells_which_kind_of_name_a_target_is() -> None:
    world = WorldFacts(rooms=("kitchen", "bedroom"), doors=(), robot_room="kitchen",
                       objects=(ObjectFact("coke_can", "coke", "can", "cylinder", "kitchen"),),
                       people={"father": "bedroom"}, places={"shelf": "kitchen"})
    kinds = {w: Target.parse(w).within(world).kind
             for w in ("kitchen", "father", "coke", "shelf", "moon", "user", "door:kitchen")}
    assert kinds == {"kitchen": "room", "father": "person", "coke": "object", "shelf": "place",
                     "moon": "name", "user": "user", "door:kitchen": "door"}
    assert Target.parse("kitchen").within(world).room == "kitchen"


def test_the_far_side_of_a_thing_from_a_person_is_read_and_given_back() -> None:
    t = Target.parse("far-side:grandmother")
    assert (t.kind, t.name, t.is_far_side, t.is_door, t.room) == ("far_side", "grandmother", True, False, "")
    assert str(t) == "far-side:grandmother" and str(Target.parse("far-side:user")) == "far-side:user"
