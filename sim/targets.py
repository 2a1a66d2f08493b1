"""Resolve an ActionRequest's target into something with a place in the house."""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from engine.robot import ActionRequest
from sim.core import ActionFailed, Sim
from sim.door_pull import pull_spots
from sim.planning import TIGHT_CELL, TIGHT_INFLATE
from sim.world import Furniture

GRASP_STANDOFF = 0.58  # base centre to the object's centre when grasping
# Farthest base-to-object distance the planner may stand at: the arm reaches ~0.87 m ahead at
# table and counter heights (sim.arm.solve), kept 0.1 m short for the navigation's error.
GRASP_REACH = 0.76
PERSON_STANDOFF = 0.6  # base centre to the person's hand
PLACE_STANDOFF = 0.62  # base centre to the spot where a held object is put down
PLACE_INSET = 0.12  # a put-down spot on furniture lies this far inside the top's edge
PUT_DOWN_HEIGHTS = (0.3, 1.0)  # furniture tops the arm puts things down on, from beside them
# Where the base stands to push an object toward a person ("far-side:PERSON"): on the line from
# them through the object, this far beyond its centre (0.78 m: a low push needs no back-off
# first, sim/act_household.py plan_push), nearer or farther when that spot is taken, and a few
# degrees off the line at most (the push goes where the robot faces).
FAR_SIDE_STANDOFFS = (0.78, 0.72, 0.85, 0.66, 0.92)
FAR_SIDE_SLANTS = (0.0, 4.0, -4.0, 8.0, -8.0)  # deg
FAR_SIDE = "far-side:"


@dataclass(frozen=True)
class Target:
    kind: str  # room | person | object | place | door
    id: str
    point: tuple[float, float, float]  # where the robot acts: object centre, hand, place, handle
    standoff: float
    room: str
    approach: tuple[float, float] | None = None  # a fixed spot to stand (doors)
    reach: float = 0.0  # when > standoff: the robot may stand up to this far (arm's reach)
    rect: tuple[float, float, float, float] | None = None  # furniture: act at its near edge
    spots: tuple[tuple[tuple[float, float], ...], ...] = ()  # rings of spots to stand at (doors)


def person_id(sim: Sim, req: ActionRequest, name: str) -> str | None:
    people = {p.id for p in sim.world.people}
    if name == "user":
        if not req.user:
            raise ActionFailed("no user given for target 'user'")
        if req.user not in people:
            raise ActionFailed(f"user {req.user} is not in the house", "not-found")
        return req.user
    return name if name in people else None


def choose_object(sim: Sim, kind: str, state: str = "", *, seen_only: bool = False) -> str | None:
    """The object meant by a kind: the one last perceived, else the preferred state, nearest."""
    if kind in sim.objects:
        return kind
    seen = sim.belief.perceived.get(kind)
    taken = sim.people.owned.keys() | sim.people.handed.keys()  # a person's: never fetched
    if seen and seen not in taken and (not state or sim.objects[seen].state == state):
        return seen
    cands = [o for o in sim.objects.values() if o.kind == kind and o.id not in taken]
    if seen_only:
        cands = [o for o in cands if o.id in sim.belief.perceived.values()]
    if not cands:
        return None
    if state and any(o.state == state for o in cands):
        cands = [o for o in cands if o.state == state]
    x, y, _ = sim.base_pose()
    seen_at = sim.belief.seen_at
    return min(cands, key=lambda o: (math.hypot(seen_at[o.id][0] - x, seen_at[o.id][1] - y),
                                     o.id)).id


def resolve(sim: Sim, req: ActionRequest, *, name: str | None = None,
            object_in_room: bool = False) -> Target:
    """`name` (default: target, else obj). With `object_in_room`, a room holding `obj` means it."""
    name = (name if name is not None else (req.target or req.obj)).strip()
    world = sim.world
    if not name:
        raise ActionFailed(f"{req.action}: no target given")
    if name.startswith(FAR_SIDE):
        return far_side_target(sim, req, name[len(FAR_SIDE):])
    pid = person_id(sim, req, name)
    if pid is not None:
        hand = sim.site_pos(f"hand_{pid}")
        return Target("person", pid, tuple(float(v) for v in hand), PERSON_STANDOFF,
                      sim.person_room(pid))
    if name.startswith("door:") or name in {f"door_{d.id}" for d in world.doors}:
        ident = name.split(":", 1)[1] if ":" in name else name[5:]
        door = next((d for d in world.doors if d.id == ident), None)
        if door is None:
            raise ActionFailed(f"no door {ident!r} in this house")
        handle = sim.site_pos(f"handle_{door.id}")
        return Target("door", door.id, tuple(float(v) for v in handle), 0.6, door.rooms[0],
                      door_approach(sim, door.id), spots=door_spots(sim, door.id))
    place = next((p for p in world.places if name in (p.id, p.kind)), None)
    if place is not None:
        return Target("place", place.id, (place.position[0], place.position[1], place.size[2]),
                      PLACE_STANDOFF, place.room)
    furniture = next((f for f in world.furniture if f.id == name), None)
    if furniture is not None:
        return furniture_target(furniture)
    rooms = {r.name: r for r in world.rooms}
    if name in rooms:
        if object_in_room and req.obj:
            obj = choose_object(sim, req.obj, req.state)
            if obj is not None and sim.belief.room.get(obj) == name:
                return object_target(sim, obj)
        top = put_down_surface(sim, name) if sim.arm.holding else None
        if top is not None:  # carrying something into a room: to where it is put down there
            return furniture_target(top)
        cx, cy = rooms[name].centre
        return Target("room", name, (cx, cy, 0.0), 0.0, name)
    obj = choose_object(sim, name, req.state)
    if obj is not None:
        return object_target(sim, obj)
    top = stand_in_for(sim, name) if sim.arm.holding else None
    if top is not None:  # "the shelf" in a house with none: where this house puts things
        return furniture_target(top)
    raise ActionFailed(f"unknown target {name!r}")


def stand_in_for(sim: Sim, name: str) -> Furniture | None:
    """The furniture that serves as `name` (a kind of furniture this house has no piece called
    so) for putting the held object down: one whose id has `name` in it (a bookshelf for "the
    shelf"), else the nearest top at a height the arm puts things down on, other than the one
    the object was taken from. None when the house has no such top."""
    word = name.replace(" ", "_")
    named = [f for f in sim.world.furniture if word in f.id.split("_") or f.id.endswith(word)]
    lo, hi = PUT_DOWN_HEIGHTS
    named = [f for f in named if lo <= f.height <= hi]
    held = sim.arm.holding
    hx, hy = sim.objects[held].position[:2] if held else (math.inf, math.inf)
    tops = named or [f for f in sim.world.furniture if lo <= f.height <= hi and not (
        f.rect[0] <= hx <= f.rect[2] and f.rect[1] <= hy <= f.rect[3])]
    tops = servable(sim, tops)
    if not tops:
        return None
    x, y, _ = sim.base_pose()
    return min(tops, key=lambda f: (math.hypot(x - min(max(x, f.rect[0]), f.rect[2]),
                                               y - min(max(y, f.rect[1]), f.rect[3])), f.id))


def servable(sim: Sim, tops: list[Furniture]) -> list[Furniture]:
    """The tops with a free spot to stand at to put something down (on the tight grid): a
    toilet between a shower and a washbasin has none. All of them when none has."""
    grid = sim.grid(inflate=TIGHT_INFLATE, cell=TIGHT_CELL)
    served = [f for f in tops if any(grid.free(*g) for g in stand_spots(f.rect, PLACE_STANDOFF))]
    return served or tops


def furniture_target(furniture: Furniture) -> Target:
    x0, y0, x1, y1 = furniture.rect
    return Target("place", furniture.id, ((x0 + x1) / 2, (y0 + y1) / 2, furniture.height),
                  PLACE_STANDOFF, furniture.room, rect=furniture.rect)


def put_down_surface(sim: Sim, room: str) -> Furniture | None:
    """Where a held object goes "in" a room: the furniture top it came from when that is in
    the room, else the nearest top at a height the arm puts things down on; None when none."""
    lo, hi = PUT_DOWN_HEIGHTS
    tops = [f for f in sim.world.furniture if f.room == room and lo <= f.height <= hi]
    if not tops:
        return None
    held = sim.arm.holding
    if held:
        hx, hy = sim.objects[held].position[:2]
        home = next((f for f in tops if f.rect[0] <= hx <= f.rect[2] and f.rect[1] <= hy <= f.rect[3]),
                    None)
        if home is not None:
            return home
    x, y, _ = sim.base_pose()
    return min(servable(sim, tops), key=lambda f: (math.hypot(x - min(max(x, f.rect[0]), f.rect[2]),
                                               y - min(max(y, f.rect[1]), f.rect[3])), f.id))


def top_spot(rect: tuple[float, float, float, float], x: float, y: float) -> tuple[float, float]:
    """The put-down spot on a furniture top nearest (x, y): PLACE_INSET inside its edges."""
    x0, y0, x1, y1 = rect

    def clamp(v: float, lo: float, hi: float) -> float:
        lo, hi = lo + PLACE_INSET, hi - PLACE_INSET
        return (lo + hi) / 2 if lo > hi else min(max(v, lo), hi)

    return (clamp(x, x0, x1), clamp(y, y0, y1))


def stand_spots(rect: tuple[float, float, float, float], standoff: float,
                step: float = 0.1) -> list[tuple[float, float]]:
    """Where to stand to put something down on a furniture top: `standoff` out from a spot
    along each side, facing it (a long counter is served from its long side)."""
    x0, y0, x1, y1 = rect
    lo_x, hi_x = top_spot(rect, x0, y0)[0], top_spot(rect, x1, y1)[0]
    lo_y, hi_y = top_spot(rect, x0, y0)[1], top_spot(rect, x1, y1)[1]
    xs = np.arange(lo_x, hi_x + 1e-9, step) if hi_x > lo_x else np.array([lo_x])
    ys = np.arange(lo_y, hi_y + 1e-9, step) if hi_y > lo_y else np.array([lo_y])
    out = [(float(x), lo_y - standoff) for x in xs] + [(float(x), hi_y + standoff) for x in xs]
    out += [(lo_x - standoff, float(y)) for y in ys] + [(hi_x + standoff, float(y)) for y in ys]
    return out


def object_target(sim: Sim, obj: str) -> Target:
    p = sim.belief.seen_at[obj]
    return Target("object", obj, (float(p[0]), float(p[1]), float(p[2])), GRASP_STANDOFF,
                  sim.belief.room.get(obj, ""), reach=GRASP_REACH)


def far_side_target(sim: Sim, req: ActionRequest, person: str) -> Target:
    """Where to stand to push the sub-task's object (`obj`) toward `person` ("user": the speaker):
    rings of spots beyond the object on the line from them through it (FAR_SIDE_STANDOFFS,
    FAR_SIDE_SLANTS), facing the object. ActionFailed, before anything moves, when the person is
    not in the house or no spot there is free (a wall, furniture or someone right behind it)."""
    obj = located_object(sim, replace(req, target=""))
    pid = person_id(sim, req, person)
    kind = sim.objects[obj].kind.replace("_", " ")
    if pid is None:
        raise ActionFailed(f"no {person} in the house to push the {kind} toward", "not-found")
    px, py = sim.person_xy(pid)
    ox, oy, oz = (float(v) for v in sim.belief.seen_at[obj])
    away = math.atan2(oy - py, ox - px)
    rings = tuple(tuple((ox + r * math.cos(away + math.radians(a)), oy + r * math.sin(away + math.radians(a)))
                        for a in FAR_SIDE_SLANTS) for r in FAR_SIDE_STANDOFFS)
    grid = sim.grid(inflate=TIGHT_INFLATE, cell=TIGHT_CELL)
    if not any(grid.free(*g) for ring in rings for g in ring):
        who = "you" if person == "user" else f"the {pid}"
        raise ActionFailed(f"there is no free space on the far side of the {kind} from {who} to push it "
                           f"from", "no-path", far_side="blocked")
    return Target("place", obj, (ox, oy, oz), FAR_SIDE_STANDOFFS[0], sim.belief.room.get(obj, ""),
                  spots=rings)


def located_object(sim: Sim, req: ActionRequest) -> str:
    """The object a manipulation is about: the one located for this task, else `obj`."""
    kind = req.obj or req.target
    located = sim.belief.located
    if located and (not kind or kind in (located, sim.objects[located].kind)):
        return located
    obj = choose_object(sim, kind, req.state) if kind else None
    if obj is None:
        raise ActionFailed(f"no object located{f' for {kind}' if kind else ''}", "not-found")
    return obj


def door_side(sim: Sim, door_id: str) -> float:
    """+1 when the robot stands on the panel's +y side (the door's current frame), else -1."""
    body = sim.data.body(f"door_{door_id}")
    x, y, _ = sim.base_pose()
    local = body.xmat.reshape(3, 3).T @ (np.array([x, y, 0.0]) - body.xpos)
    return 1.0 if local[1] > 0 else -1.0


HANDLE_ALONG = 0.85  # the handle's place along the panel, a share of its length (sim/house.py _door);
HINGE_GAP = 0.03  # the panel starts this far from the hinge, so its free end is at length + gap
EDGE_IN = 0.04  # m in from an open panel's free end where the hand pushes it from beyond that end
EDGE_OFF = 0.08  # m off its face: the arm's plane runs alongside the panel, clear of it


def free_end(sim: Sim, door: str) -> float:
    """How far from the hinge the panel's free end lies."""
    hinge = sim.data.body(f"door_{door}").xpos[:2]
    return float(np.linalg.norm(sim.site_pos(f"handle_{door}")[:2] - hinge)) / HANDLE_ALONG + HINGE_GAP


def handle_point(sim: Sim, door: str) -> tuple[float, float, float]:
    """Where the hand pushes the panel: the handle's face on the robot's side; from beyond an
    open panel's free end (it stands open against a corner the robot cannot get into), the
    face that swings away from the robot, just in from that end: reaching round the edge, as
    a person would."""
    body = sim.data.body(f"door_{door}")
    rot = body.xmat.reshape(3, 3)
    handle = sim.site_pos(f"handle_{door}")
    x, y, _ = sim.base_pose()
    along = float(rot[:2, 0] @ (np.array([x, y]) - body.xpos[:2]))
    angle = sim.q(f"door_{door}")
    end = free_end(sim, door)
    if abs(angle) > 0.5 and along > end:
        p = body.xpos + rot[:, 0] * (end - EDGE_IN) + rot[:, 1] * math.copysign(EDGE_OFF, angle)
        return (float(p[0]), float(p[1]), float(handle[2]))
    normal = rot[:, 1] * door_side(sim, door)
    p = handle + normal * 0.06
    return (float(p[0]), float(p[1]), float(p[2]))


def door_approach(sim: Sim, door_id: str) -> tuple[float, float]:
    """Where to stand to swing the door: in front of the handle, on the side the panel leaves.

    A closed door is pushed open away from the robot's side; an open one is pushed shut, so the
    robot stands on the face that moves away from it.
    """
    body = sim.data.body(f"door_{door_id}")
    normal = body.xmat.reshape(3, 3)[:, 1]
    handle = sim.site_pos(f"handle_{door_id}")
    angle = sim.q(f"door_{door_id}")
    if abs(angle) > 0.5:
        side = -math.copysign(1.0, 0.0 - angle)
    else:
        side = door_side(sim, door_id)
    spot = handle + side * normal * 0.6
    return (float(spot[0]), float(spot[1]))


def in_base_frame(sim: Sim, point: np.ndarray | tuple[float, ...]) -> tuple[float, float, float]:
    """(forward, lateral, height) of a world point relative to the robot base."""
    x, y, yaw = sim.base_pose()
    dx, dy = point[0] - x, point[1] - y
    return (math.cos(yaw) * dx + math.sin(yaw) * dy, -math.sin(yaw) * dx + math.cos(yaw) * dy,
            float(point[2]))


DOOR_RINGS = ((0.6, 30), (0.5, 30), (0.7, 30), (0.6, 70), (0.5, 70), (0.7, 70),  # m off, deg slant
              (0.6, 110), (0.7, 110), (0.5, 110))  # the last: also beyond an open panel's free end
# (slants past 70 deg), for a panel open against a corner, or a wall, the robot cannot get into
SWEEP_CLEARANCE = 0.36  # m from the swinging panel to the base centre: its radius and a margin


def door_spots(sim: Sim, door_id: str) -> tuple[tuple[tuple[float, float], ...], ...]:
    """Rings of spots to swing the door from, tried in order: in front of the handle's face
    that moves away from the robot, straight then at a slant, nearer and farther (DOOR_RINGS);
    a spot counts only when the panel's swing from there (open -> shut, or shut -> open away
    from that side) passes clear of the base. The first is the classic spot (door_approach), when clear."""
    body = sim.data.body(f"door_{door_id}")
    rot = body.xmat.reshape(3, 3)
    normal = rot[:2, 1]
    handle = sim.site_pos(f"handle_{door_id}")[:2]
    angle = sim.q(f"door_{door_id}")
    # the face that moves away from the robot: an open door is shut from the side it leaves
    # (the panel pushes the arm otherwise); a shut one opens away from either side
    sides = (math.copysign(1.0, angle),) if abs(angle) > 0.5 else (1.0, -1.0)
    rooms = next(d.rooms for d in sim.world.doors if d.id == door_id)

    def ours(spot: tuple[float, float]) -> bool:  # in a room the door joins: never through a wall
        return sim.world.room_at(*spot) in rooms

    rings: list[tuple[tuple[float, float], ...]] = []
    for dist, slant in DOOR_RINGS:
        ring = []
        for side in sides:
            for deg in range(-slant, slant + 1, 10):
                a = math.radians(deg)
                n = side * normal
                d = (n[0] * math.cos(a) - n[1] * math.sin(a), n[0] * math.sin(a) + n[1] * math.cos(a))
                spot = (float(handle[0] + d[0] * dist), float(handle[1] + d[1] * dist))
                if ours(spot) and _clear_of_swing(sim, door_id, spot) \
                        and _round_the_end_clear(sim, door_id, spot):
                    ring.append(spot)
        rings.append(tuple(ring))
    # last: an open panel no spot lets the arm push shut is pulled shut (sim/door_pull.py)
    rings.extend(tuple(s for s in ring if ours(s)) for ring in pull_spots(sim, door_id))
    first = door_approach(sim, door_id)
    clear = ours(first) and _clear_of_swing(sim, door_id, first)
    return ((first,),) + tuple(rings) if clear else tuple(rings)


ARM_CLEARANCE = 0.065  # m from the panel's mid-plane the arm's line keeps passing its free end:
# half the panel (0.02), the forearm's and wrist's radius (0.03) and a margin


def _round_the_end_clear(sim: Sim, door_id: str, spot: tuple[float, float]) -> bool:
    """For a spot beyond an open panel's free end: whether the arm's line from there to where
    it pushes (handle_point) passes that end on the pushed face's side, clear of the panel.
    True for any other spot."""
    angle = sim.q(f"door_{door_id}")
    if abs(angle) <= 0.5:
        return True
    body = sim.data.body(f"door_{door_id}")
    rot = body.xmat.reshape(3, 3)
    rel = np.array(spot) - body.xpos[:2]
    along = float(rot[:2, 0] @ rel)
    side = math.copysign(1.0, angle) * float(rot[:2, 1] @ rel)  # + on the pushed face's side
    end = free_end(sim, door_id)
    if along <= end:
        return True
    at_end = EDGE_OFF + (side - EDGE_OFF) * EDGE_IN / (along - (end - EDGE_IN))
    return at_end >= ARM_CLEARANCE


def _clear_of_swing(sim: Sim, door_id: str, spot: tuple[float, float]) -> bool:
    """Whether the panel, swung as SwingDoor would from `spot` (an open door shut; a shut one
    open, away from that side), stays SWEEP_CLEARANCE from it."""
    body = sim.data.body(f"door_{door_id}")
    rot = body.xmat.reshape(3, 3)
    hinge = body.xpos[:2]
    angle = sim.q(f"door_{door_id}")
    heading = math.atan2(rot[1, 0], rot[0, 0])  # the panel's direction now
    closed = heading - angle
    length = float(np.linalg.norm(sim.site_pos(f"handle_{door_id}")[:2] - hinge)) + 0.06
    if abs(angle) > 0.5:
        goal = 0.0
    else:
        local_y = -math.sin(closed) * (spot[0] - hinge[0]) + math.cos(closed) * (spot[1] - hinge[1])
        goal = -math.copysign(math.pi / 2, local_y)
    for k in range(11):
        phi = closed + angle + (goal - angle) * k / 10
        for s in np.linspace(0.0, length, 8):
            if math.hypot(hinge[0] + s * math.cos(phi) - spot[0],
                          hinge[1] + s * math.sin(phi) - spot[1]) < SWEEP_CLEARANCE:
                return False
    return True
