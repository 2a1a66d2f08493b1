"""A sub-task's or a command's target (RTDL STARGET), read once from its wire string.

The wire form stays a string, in the case files and across the Robot interface: "user" (the
speaker), "door:kitchen" (a door, by its id; a room's door is named for the room), "door"
(some door, the house to say which), "far-side:user" (where to stand to push the sub-task's
object toward that person: rules/needs.clp), else a name: a room, a person, an object kind, a
place.
The string alone tells a door and the speaker; which kind a name is, only a world tells
(`within`).
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from functools import lru_cache
from typing import TYPE_CHECKING, Literal

if TYPE_CHECKING:
    from engine.robot import WorldFacts

SPEAKER = "user"  # STARGET for the person who gave the command
DOOR = "door"
_DOOR_PREFIX = "door:"
_FAR_SIDE_PREFIX = "far-side:"

Kind = Literal["", "door", "user", "far_side", "name", "room", "person", "object", "place"]


@dataclass(frozen=True)
class Target:
    kind: Kind  # "": no target; "name" until a world tells which kind of name it is
    name: str  # a door's id ("" for some door), "user", the person of a far side, or the name itself

    @staticmethod
    def parse(wire: str) -> Target:
        return _parse(wire or "")

    @staticmethod
    def door(door_id: str) -> Target:
        """The door `door_id` ("kitchen" -> door:kitchen); "" is some door."""
        return Target("door", door_id)

    @property
    def is_door(self) -> bool:
        return self.kind == "door"

    @property
    def is_far_side(self) -> bool:
        return self.kind == "far_side"

    @property
    def is_speaker(self) -> bool:
        return self.kind == "user"

    @property
    def room(self) -> str:
        """The room the target names: a room's own name, or the room a door is named for
        (its id: "door:kitchen" -> kitchen); "" for anything else."""
        return self.name if self.kind in ("door", "room") else ""

    def within(self, world: WorldFacts) -> Target:
        """A name told apart by the world: a room, a person, an object kind or a place."""
        if self.kind != "name":
            return self
        n = self.name
        if n in world.rooms:
            return replace(self, kind="room")
        if n in world.people:
            return replace(self, kind="person")
        if any(o.kind == n for o in world.objects):
            return replace(self, kind="object")
        if n in world.places or n in world.furniture:
            return replace(self, kind="place")
        return self

    def __str__(self) -> str:
        if self.kind == "door":
            return f"{_DOOR_PREFIX}{self.name}" if self.name else DOOR
        if self.kind == "far_side":
            return f"{_FAR_SIDE_PREFIX}{self.name}"
        return self.name


@lru_cache(maxsize=4096)
def _parse(wire: str) -> Target:
    if not wire:
        return Target("", "")
    if wire == DOOR:
        return Target("door", "")
    if wire.startswith(_DOOR_PREFIX):
        return Target("door", wire[len(_DOOR_PREFIX):])
    if wire.startswith(_FAR_SIDE_PREFIX):
        return Target("far_side", wire[len(_FAR_SIDE_PREFIX):])
    if wire == SPEAKER:
        return Target("user", SPEAKER)
    return Target("name", wire)
