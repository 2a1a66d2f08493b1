"""The one problem family every planner gets: bring the coke from room A to the user in room B.

A house of R rooms is a seeded random spanning tree (each room joins an earlier one) plus
about R/10 extra doors; O objects are scattered over it, exactly one of them the coke. A and
B are the two ends of a longest shortest path (a diameter pair, found by BFS), so every plan
has to cross the house. The robot starts with the user in B (the user spoke to it there).
"""
from __future__ import annotations

import random
from collections import deque
from dataclasses import dataclass
from pathlib import Path

import yaml

from engine.robot import DoorFact, ObjectFact, WorldFacts

HOUSEHOLD = Path(__file__).with_name("household.yaml")
USER = "father"
COMMAND = "Bring me a coke"


@dataclass(frozen=True)
class Problem:
    rooms: tuple[str, ...]
    doors: tuple[tuple[str, str], ...]
    objects: tuple[ObjectFact, ...]
    target: str  # the coke's object id
    object_room: str  # A
    user_room: str  # B
    robot_room: str
    seed: int

    @property
    def size(self) -> tuple[int, int]:
        return len(self.rooms), len(self.objects)

    def world(self) -> WorldFacts:
        """IDRO's world model of the house."""
        doors = tuple(DoorFact(f"door_{a}_{b}", (a, b), True) for a, b in self.doors)
        return WorldFacts(rooms=self.rooms, objects=self.objects, doors=doors,
                          people={USER: self.user_room}, robot_room=self.robot_room)

    def adjacency(self) -> dict[str, tuple[str, ...]]:
        adj: dict[str, set[str]] = {r: set() for r in self.rooms}
        for a, b in self.doors:
            adj[a].add(b)
            adj[b].add(a)
        return {r: tuple(sorted(n)) for r, n in adj.items()}


def _far(adj: dict[str, tuple[str, ...]], start: str) -> tuple[str, int]:
    dist = {start: 0}
    queue = deque((start,))
    far = start
    while queue:
        room = queue.popleft()
        for nxt in adj[room]:
            if nxt not in dist:
                dist[nxt] = dist[room] + 1
                queue.append(nxt)
                if dist[nxt] > dist[far]:
                    far = nxt
    return far, dist[far]


def diameter_pair(adj: dict[str, tuple[str, ...]]) -> tuple[str, str, int]:
    """The pair of rooms farthest apart by BFS (all sources; exact, rooms are few)."""
    best = ("", "", -1)
    for room in sorted(adj):
        far, d = _far(adj, room)
        if d > best[2]:
            best = (room, far, d)
    return best


def make_house(rooms: int, objects: int, seed: int = 0) -> Problem:
    """A seeded house of `rooms` rooms holding `objects` objects (one coke, the rest distractors)."""
    if rooms < 2 or objects < 1:
        raise ValueError("a house needs at least 2 rooms and 1 object")
    rng = random.Random(seed * 1_000_003 + rooms * 1009 + objects)
    names = tuple(f"room_{i:03d}" for i in range(rooms))
    edges: set[tuple[str, str]] = set()
    for i in range(1, rooms):
        j = rng.randrange(i)
        edges.add((names[j], names[i]))
    for _ in range(max(1, rooms // 10)):
        a, b = rng.sample(range(rooms), 2)
        edge = (names[min(a, b)], names[max(a, b)])
        edges.add(edge)
    doors = tuple(sorted(edges))
    probe = Problem(names, doors, (), "", "", "", "", seed)
    a, b, _ = diameter_pair(probe.adjacency())

    data = yaml.safe_load(HOUSEHOLD.read_text())
    t = data["target"]
    target = f"{t['kind']}_{t['state']}"
    objs = [ObjectFact(id=target, kind=t["kind"], state=t["state"],
                       shape=t["shape"], room=a, mass=0.35)]
    kinds = data["distractors"]
    for i in range(objects - 1):
        k = kinds[rng.randrange(len(kinds))]
        objs.append(ObjectFact(id=f"{k['kind']}_{i:04d}", kind=k["kind"], state=k["state"],
                               shape=k["shape"], room=names[rng.randrange(rooms)], mass=0.3))
    rng.shuffle(objs)
    return Problem(names, doors, tuple(objs), target, a, b, b, seed)
