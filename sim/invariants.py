"""The world stays true: after every action each object is in exactly one place, each person
in exactly one room.

Read from the physics (body positions, welds), never from the robot's belief. The places:
the gripper, a person's hand, inside a wastebasket, on a furniture top, on the floor of a
room. An object in none of them (in mid-air, sunk into furniture, outside every room) or in
two breaks the invariant. `SimRobot` checks after every action when `IDRO_CHECK_WORLD=1`
(the test suite sets it; `idro --check-world` in the app) and records what it found.
"""
from __future__ import annotations

import os
from typing import Any

ENV = "IDRO_CHECK_WORLD"
LIFT = 0.06  # m an object may be above its support (settling, a tilted can) and still stand on it
SINK = 0.02  # m below its support's top an object's bottom may be (contact softness)


FOUND: list[str] = []  # every break any SimRobot of this process found (the test suite reads it)


def enabled() -> bool:
    return os.environ.get(ENV, "") not in ("", "0")


def _extent(o: Any) -> float:
    """The largest half-size of an object: how high its centre may be, however it lies."""
    return max(o.size) if o.shape != "cylinder" else max(o.size[0], o.size[1])


def places_of(sim: Any, oid: str) -> list[str]:
    """Every place the object is in, from the physics: [] or two entries break the invariant."""
    o = sim.objects[oid]
    if sim.arm.holding == oid:
        return ["the gripper"]
    if oid in sim.people.handed:
        return [f"{sim.people.handed[oid]}'s hand"]
    if oid in sim.missing:  # a missing_object fault took it out of the house
        return ["out of the house"]
    x, y, z = (float(v) for v in sim.obj_pos(oid))
    ext = _extent(o)
    found = []
    for p in sim.world.places:
        (cx, cy), (sx, sy, h) = p.position, p.size
        if p.kind == "wastebasket" and abs(x - cx) < sx / 2 and abs(y - cy) < sy / 2 and z < h:
            found.append(f"the {p.id}")
    if found:
        return found
    for f in sim.world.furniture:
        x0, y0, x1, y1 = f.rect
        if x0 <= x <= x1 and y0 <= y <= y1 and f.height - SINK <= z < f.height + ext + LIFT:
            found.append(f"the {f.id}")  # (a centre below the top is inside the furniture: no place)
    room = sim.world.room_at(x, y)
    if not found and room != "outside" and z < ext + LIFT:
        found.append(f"the {room} floor")
    return found


def problems(sim: Any) -> list[str]:
    """What breaks the invariant now, in words ([] when the world is true)."""
    out = []
    for oid in sim.objects:
        places = places_of(sim, oid)
        if len(places) != 1:
            x, y, z = (round(float(v), 2) for v in sim.obj_pos(oid))
            out.append(f"{oid} is in {' and '.join(places)}" if places else
                       f"{oid} is in no place (at {x}, {y}, {z}: in mid-air, inside furniture or outside)")
    for p in sim.world.people:
        if sim.person_room(p.id) == "outside":
            out.append(f"{p.id} is in no room")
    return out
