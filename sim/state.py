"""The sim's task state in named parts, each created with the Sim and gone with its world.

Handlers read and change these parts; none adds attributes of its own to the Sim (a new world,
`SimRobot.load_world`, builds a new Sim, so every part starts afresh).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from sim.planning import Grid
from sim.world import World

Point2 = tuple[float, float]


@dataclass(slots=True)
class Belief:
    """What the robot believes about objects; perception updates it, the world model seeds it."""

    room: dict[str, str]  # object -> room, "held", or "with PERSON"
    seen_at: dict[str, np.ndarray]  # object -> where it was last seen (or the world file says)
    perceived: dict[str, str] = field(default_factory=dict)  # kind -> object id last seen
    located: str | None = None  # the object the current manipulation is about

    @classmethod
    def of(cls, world: World) -> Belief:
        return cls({o.id: world.room_at(o.position[0], o.position[1]) for o in world.objects},
                   {o.id: np.array(o.position, dtype=float) for o in world.objects})


@dataclass(slots=True)
class Route:
    """The path InvokePathPlanner planned and Navigation follows (once)."""

    waypoints: list[Point2] | None = None
    goal: tuple[float, float, float] | None = None  # x, y, final yaw
    target: str = ""
    swung: list[str] = field(default_factory=list)  # open doors swung to their other side on the way

    def clear(self) -> None:
        self.waypoints = None


@dataclass(frozen=True, slots=True)
class ArmPlan:
    """InvokeArmMotionPlanner's result: face `yaw`, then the pre-pose 0.1 m short, then `goal`."""

    kind: str  # grasp | hand | place | throw | door | push | pull
    yaw: float
    pre: dict[str, float]
    goal: dict[str, float]
    point: tuple[float, float, float] = (0.0, 0.0, 0.0)  # the grasp point at `goal` (world)
    base: tuple[float, float] = (0.0, 0.0)  # where the base stood: the plan holds only there
    grip: str = "side"  # side: the gripper level, closing across; top: pointing down, from above


@dataclass(slots=True)
class Arm:
    """The gripper's load and the arm's current plan."""

    holding: str | None = None
    grip: str = "side"  # how the held object was taken (ArmPlan.grip): a top grasp carries it hanging
    plan: ArmPlan | None = None
    last_released: str | None = None
    taken_from: tuple[float, float, float] | None = None  # where the held object stood when taken
    set_down: Point2 | None = None  # where a pull has brought it: Release puts it down there


@dataclass(slots=True)
class Vacuum:
    """The floor cells of the room being vacuumed and those the nozzle has passed over."""

    grid: Grid | None = None  # set while sweeping: every tick marks the cells under the nozzle
    cells: set[tuple[int, int]] = field(default_factory=set)
    covered: set[tuple[int, int]] = field(default_factory=set)

    def coverage(self) -> float:
        return len(self.cells & self.covered) / len(self.cells) if self.cells else 0.0


@dataclass(slots=True)
class Pour:
    """Liquid levels of the containers, and the pour in progress (every tick moves water)."""

    water: dict[str, float]  # container -> level (1.0 full)
    active: tuple[str, str] | None = None  # (container, target) while tilted
    flow: float = 0.0

    @classmethod
    def of(cls, world: World) -> Pour:
        return cls({o.id: o.water for o in world.objects if o.water is not None})


@dataclass(slots=True)
class People:
    """Objects handed to people, and the person walking behind the robot (guiding)."""

    handed: dict[str, str] = field(default_factory=dict)  # object -> person whose hand holds it
    owned: dict[str, str] = field(default_factory=dict)  # object -> person it was given to (theirs)
    follower: str | None = None
    trail: list[Point2] = field(default_factory=list)
    led_from: Point2 | None = None  # where the follower stood when they began to follow
    made_way: list[str] = field(default_factory=list)  # who stepped aside for the last plan
    gap: float | None = None  # how far the follower keeps behind (None: Sim.FOLLOW_GAP)
