"""The seam between the Robot Task Manager and a body: `sim/` implements `Robot`."""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, Protocol


@dataclass(frozen=True)
class ActionRequest:
    """One atomic action to execute, with its adapted value and its sub-task's parameters."""

    action: str  # taxonomy name, e.g. "FindLocationFromVision"
    value: str = ""  # the adapted value, e.g. "far-field", "cylinder", "normally"
    subtask: str = ""  # sub-task type, e.g. "Find_object"
    # STARGET: a room, "user", a person, an object, a place ("wastebasket"), a door ("door:ID"),
    # or "far-side:PERSON": the far side of `obj` from that person (where a push toward them starts)
    target: str = ""
    obj: str = ""  # SHOBJECT: the object's kind ("coke") as the case names it
    state: str = ""  # the object's state/container the plan expects ("can", "glass")
    user: str = ""  # the current user's id (for "user" targets)


# What sensing reports with an outcome, by name: whether it found something, the object, its
# kind, state, shape and room, a person's distance, a door's rooms, the user's answer ... The
# one type every seam that carries percepts names (the manager, the cognitive models).
PerceptValue = str | int | float | bool | None | Sequence[str]
Percepts = Mapping[str, PerceptValue]

# What kind of failure an Outcome reports: the task model's repairs (rules/repair.clp) reason
# about these, never about the free-text reason. A body that cannot tell leaves it "".
FAILURE_KINDS = {
    "not-found": "sensing or the world model did not find the object, person or place",
    "blocked": "something stopped the base on its planned path",
    "no-path": "the path planner found no way to the goal",
    "slipped": "the grasp closed on the object but it slid out while lifting",
    "missed": "the gripper did not close on the object (not aligned, out of reach, no contact)",
    "lost": "the object the plan holds is no longer in the gripper",
    "stuck": "a door would not move",
    "transient": "a one-off fault of the action itself; trying again may work",
    "unsupported": "this body cannot do the action at all",
}


@dataclass(frozen=True)
class Outcome:
    """COMPLETION (ok=True) or FAILURE with a reason; percepts are what sensing found."""

    ok: bool
    reason: str = ""
    percepts: Percepts = field(default_factory=dict)
    sim_time: float = 0.0  # simulated seconds the action took
    failure: str = ""  # a FAILURE_KINDS key, or "" when the body cannot say


@dataclass(frozen=True)
class ObjectFact:
    id: str  # body name, e.g. "coke_can"
    kind: str  # canonical kind, e.g. "coke"
    state: str  # container/state, e.g. "can", "glass"
    shape: str  # cylinder | box | sphere
    room: str
    mass: float = 0.0
    hot: bool = False
    held: bool = False  # in the robot's gripper
    owner: str = ""  # the person it was handed to: theirs since, in their hand or set down
    with_person: bool = False  # in its owner's hand now
    container: str = ""  # the place it is inside ("wastebasket" when thrown away)
    width: float = 0.0  # m across where a grasp closes on it
    fits_gripper: bool = True  # the body's gripper opens wide enough to take it


@dataclass(frozen=True)
class DoorFact:
    id: str
    rooms: tuple[str, str]
    open: bool


@dataclass(frozen=True)
class WorldFacts:
    """What the robot's world model knows (FindLocationFromKB's source, and CLIPS facts)."""

    rooms: tuple[str, ...]
    objects: tuple[ObjectFact, ...]
    doors: tuple[DoorFact, ...]
    people: Mapping[str, str]  # user id -> room
    robot_room: str
    # the house's own names (docs/houses.md), words the robot understands: each piece of
    # furniture and each place (by id and by kind) -> its room; the world file's synonyms
    furniture: Mapping[str, str] = field(default_factory=dict)
    places: Mapping[str, str] = field(default_factory=dict)
    synonyms: Mapping[str, str] = field(default_factory=dict)  # word -> the name it stands for

    @cached_property
    def kinds(self) -> frozenset[str]:
        """The kinds of the objects the world holds (worked out once per WorldFacts)."""
        return frozenset(o.kind for o in self.objects)


@dataclass(frozen=True)
class RobotStatus:
    holding: str | None  # object id held, if any
    arm_stowed: bool
    moving: bool
    room: str
    pose: tuple[float, float, float]  # x, y, yaw
    sim_time: float


class Robot(Protocol):
    def load_world(self, world: str | Mapping[str, Any], faults: Sequence[Mapping[str, Any]] = ()) -> None:
        """Reset to a world (a name like "default" or a mapping) with faults to inject."""

    def execute(self, request: ActionRequest) -> Outcome:
        """Run one atomic action to COMPLETION or FAILURE; blocks; thread-safe."""

    def world_facts(self) -> WorldFacts: ...

    def place_person(self, person: str, room: str) -> bool:
        """Put a household member (a rules/users.yaml id) in `room` at a free standing spot the
        robot can reach for a hand-over, facing into the room; left where they are when already
        in that room. `room` "" sends them away (out of the house, out of WorldFacts.people).
        False, with nothing changed, for an unknown person or room."""

    def status(self) -> RobotStatus: ...

    def snapshot(self, path: str | None = None, camera: str = "overview") -> Any:
        """Render now (HxWx3 uint8 array); also write a PNG when `path` is given. `camera` is
        "overview" (the whole house from above) or "robot" (what the robot's head camera sees)."""

    def safe_stop(self) -> Outcome:
        """Stop, put down what is held, stow the arm."""

    def cancel(self) -> None:
        """Interrupt the running action (it then fails with reason 'cancelled'); any thread."""

    def close(self) -> None: ...
