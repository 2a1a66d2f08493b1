"""Room-graph routing: which rooms the robot passes, through which doors.

Rooms are nodes and doors are edges (engine/robot.py DoorFact). A route is the shortest
sequence of rooms by door count (BFS). Ties break deterministically: neighbours are
visited in room-name order, so among equally short routes the one whose rooms come first
by name, compared from the start, wins. Closed doors are passable by default (the robot
opens them; the planner inserts Open_door for `doors_on(route)` that are closed).
"""
from __future__ import annotations

from collections import deque
from collections.abc import Iterable
from dataclasses import dataclass

from engine.errors import IdroError
from engine.reuse.things import things
from engine.robot import DoorFact, WorldFacts
from engine.rtdl.model import SubTask
from engine.target import Target


class RoomGraph:
    """A world's rooms and doors as cached adjacency; BFS trees are cached per start room."""

    def __init__(self, world: WorldFacts, *, through_closed: bool = True) -> None:
        self.world = world
        self.through_closed = through_closed
        adjacency: dict[str, set[str]] = {room: set() for room in world.rooms}
        self._doors: dict[frozenset[str], DoorFact] = {}
        for door in world.doors:
            a, b = door.rooms
            for room in (a, b):
                if room not in adjacency:
                    raise IdroError(
                        f"door {door.id!r} joins unknown room {room!r}; add it to the world's rooms",
                        where="world",
                    )
            key = frozenset((a, b))
            # With two doors between the same rooms keep an open one: routing needs one way through.
            if key not in self._doors or (door.open and not self._doors[key].open):
                self._doors[key] = door
            if a != b and (door.open or through_closed):
                adjacency[a].add(b)
                adjacency[b].add(a)
        self._adjacency = {room: tuple(sorted(n)) for room, n in adjacency.items()}
        self._rooms = tuple(self._adjacency)
        self._trees: dict[str, dict[str, str | None]] = {}
        self.legs: dict[tuple, tuple[Leg, ...]] = {}  # plan_legs' answers on this world

    @property
    def rooms(self) -> tuple[str, ...]:
        return self._rooms

    def has(self, room: str) -> bool:
        return room in self._adjacency

    def neighbours(self, room: str) -> tuple[str, ...]:
        self._check(room)
        return self._adjacency[room]

    def door(self, a: str, b: str) -> DoorFact | None:
        """The door between two rooms, if any."""
        return self._doors.get(frozenset((a, b)))

    def distances(self, start: str) -> dict[str, int]:
        """Door counts from `start` to every room it reaches."""
        tree = self._tree(start)
        out: dict[str, int] = {}
        for room in tree:  # BFS order: a room's parent is always already measured
            parent = tree[room]
            out[room] = 0 if parent is None else out[parent] + 1
        return out

    def route(self, start: str, goal: str) -> tuple[str, ...]:
        """Rooms from `start` to `goal`, both included; IdroError when unreachable."""
        self._check(goal)
        tree = self._tree(start)
        if goal not in tree:
            raise IdroError(
                f"no way from {start!r} to {goal!r} through the world's doors; "
                "add a door joining them (or open one)",
                where="world",
            )
        rooms = [goal]
        parent = tree[goal]
        while parent is not None:
            rooms.append(parent)
            parent = tree[parent]
        return tuple(reversed(rooms))

    def doors_on(self, rooms: tuple[str, ...]) -> tuple[DoorFact, ...]:
        """The doors a route passes, in order."""
        out = []
        for a, b in zip(rooms, rooms[1:], strict=False):
            door = self.door(a, b)
            if door is None:
                raise IdroError(f"no door between {a!r} and {b!r}", where="route")
            out.append(door)
        return tuple(out)

    def _check(self, room: str) -> None:
        if room not in self._adjacency:
            known = ", ".join(sorted(self._adjacency)[:12])
            raise IdroError(f"unknown room {room!r}; known rooms: {known}", where="world")

    def _tree(self, start: str) -> dict[str, str | None]:
        tree = self._trees.get(start)
        if tree is None:
            self._check(start)
            tree = {start: None}
            frontier = deque((start,))
            while frontier:
                room = frontier.popleft()
                for nxt in self._adjacency[room]:
                    if nxt not in tree:
                        tree[nxt] = room
                        frontier.append(nxt)
            self._trees[start] = tree
        return tree


# WorldFacts holds a dict, so it is unhashable: remember the last graph by identity instead.
_last: RoomGraph | None = None


def room_graph(world: WorldFacts) -> RoomGraph:
    """The cached RoomGraph for `world` (rebuilt when a different WorldFacts object comes)."""
    global _last
    graph = _last
    if graph is None or graph.world is not world:
        graph = RoomGraph(world)
        _last = graph
    return graph


def route(world: WorldFacts, start: str, goal: str) -> tuple[str, ...]:
    """Rooms from `start` to `goal` inclusive via doors (BFS, name-ordered tie-breaks)."""
    return room_graph(world).route(start, goal)


@dataclass(frozen=True)
class Leg:
    """One Move_to_location (or far-field search of a room) of a plan: the rooms it goes
    between and the doors it crosses, in order."""

    subtask: int
    start: str
    goal: str
    doors: tuple[str, ...]


def plan_legs(subtasks: Iterable[SubTask], world: WorldFacts, *, obj: str, state: str, speaker: str,
              speaker_room: str) -> list[Leg]:
    """The route of every Move_to_location and far-field room search, computed once here and
    given to CLIPS as facts (the task model decides what a closed door on a leg means). A
    target resolves to a room: a room, "user" (the speaker), a person, the plan's object (in
    its state when the world has it so), another object kind, an object's far side from a
    person (its room). Unresolvable or unreachable legs are left out. Remembered on the
    world's RoomGraph: the models' start and the plan's route ask for the same legs."""
    graph = room_graph(world)
    subtasks = tuple(subtasks)
    key = (tuple((st.id, st.name, st.target, st.obj, _searches_room(st, world)) for st in subtasks),
           obj, state, speaker, speaker_room, tuple(world.people.items()))  # people: a dict
    legs = graph.legs.get(key)
    if legs is None:
        if len(graph.legs) >= _LEGS_KEPT:
            graph.legs.clear()
        legs = graph.legs[key] = tuple(_legs(subtasks, world, graph, key[0], obj=obj, state=state,
                                             speaker=speaker, speaker_room=speaker_room))
    return list(legs)


_LEGS_KEPT = 64  # plans' legs remembered per world (the world is never changed once made)


def _legs(subtasks: tuple[SubTask, ...], world: WorldFacts, graph: RoomGraph, shapes: tuple, *,
          obj: str, state: str, speaker: str, speaker_room: str) -> Iterable[Leg]:
    here = world.robot_room
    for st, (_, _, _, _, searches) in zip(subtasks, shapes, strict=True):
        if st.name != "Move_to_location" and not searches:
            continue
        target = Target.parse(st.target)
        if target.is_far_side:  # where a push toward a person starts is in the object's room
            target = Target.parse(st.obj or obj)
        goal = _room_of(target, world, obj=obj, state=state, speaker=speaker, speaker_room=speaker_room)
        if target.is_door:  # a door is reached from the side nearer the robot
            door = next((d for d in world.doors if d.id == target.name), None)
            sides = [r for r in (door.rooms if door else ()) if graph.has(r) and graph.has(here)]
            if sides:
                goal = min(sides, key=lambda r: (len(graph.route(here, r)), r))
        if not goal or not graph.has(goal) or not graph.has(here):
            continue
        try:
            rooms = graph.route(here, goal)
            doors = tuple(d.id for d in graph.doors_on(rooms))
        except IdroError:
            continue
        yield Leg(st.id, here, goal, doors)
        here = goal


def _searches_room(st: SubTask, world: WorldFacts) -> bool:
    """A Find_object that looks for its object in a named room with far-field vision: vision
    goes where the room can be seen into, so the search is a leg too (a closed door on the
    way is opened before it, not found shut after it)."""
    return (st.name == "Find_object" and st.target in world.rooms
            and any(a.name == "FindLocationFromVision" and a.value not in ("near-field", "near")
                    for a in st.actions))


def _room_of(target: Target, world: WorldFacts, *, obj: str, state: str, speaker: str,
             speaker_room: str) -> str:
    name = target.name
    if target.is_door:
        return ""  # a door is no room: plan_legs reaches it from the side nearer the robot
    if name in world.rooms:
        return name
    if target.is_speaker:
        return world.people.get(speaker, "") or speaker_room
    if name in world.people:
        return world.people[name]
    free = [o for o in things(world).of((name,)) if not o.held]
    if name == obj and state:
        free = [o for o in free if o.state == state] or free
    return free[0].room if free else ""
