"""What the robot senses: head-camera rays, the view cone, and the perception actions."""
from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace
from typing import Any

import mujoco
import numpy as np

from engine.robot import ActionRequest
from sim import survey
from sim.act_move import ensure_stowed
from sim.approach import plan_to
from sim.core import ActionFailed, Sim
from sim.planning import astar, line_free, path_length
from sim.registry import handler
from sim.targets import Target, choose_object, in_base_frame, person_id
from sim.too_high import out_of_view

FAR_RANGE = 6.0
NEAR_RANGE = 1.0
USER_RANGE = 1.5
HALF_FOV = math.radians(30)
EARSHOT = 12.0  # m of walking path a voice carries through the house
# mj_ray geom groups: 0 world/objects, 1 robot (excluded), 2 floors and decorations
RAY_GROUPS = survey.RAY_GROUPS


# ---- the sensor model -------------------------------------------------------------------
def line_of_sight(sim: Sim, point: np.ndarray, body: int) -> tuple[bool, float]:
    """Does a ray from the head camera reach `body` first? Returns (seen, distance)."""
    cam = sim.data.cam("head_cam").xpos.copy()
    vec = np.asarray(point, dtype=float) - cam
    dist = float(np.linalg.norm(vec))
    if dist < 1e-6:
        return True, 0.0
    geomid = np.array([-1], dtype=np.int32)
    mujoco.mj_ray(sim.model, sim.data, cam, vec / dist, RAY_GROUPS, 1, -1, geomid)
    hit = int(geomid[0])
    return (hit >= 0 and sim.model.geom_bodyid[hit] == body), dist


def in_view(sim: Sim, point: np.ndarray) -> bool:
    fwd, lat, _ = in_base_frame(sim, point)
    return fwd > 0 and abs(math.atan2(lat, fwd)) <= HALF_FOV


def surface_below(sim: Sim, x: float, y: float, ignore: int = -1) -> float:
    """Height of the first surface under (x, y), sensed by a ray straight down (floor: 0)."""
    geomid = np.array([-1], dtype=np.int32)
    dist = mujoco.mj_ray(sim.model, sim.data, np.array([x, y, 2.5]), np.array([0.0, 0.0, -1.0]),
                         RAY_GROUPS, 1, ignore, geomid)
    return 0.0 if dist < 0 else 2.5 - dist


def object_percepts(sim: Sim, obj: str, **extra: Any) -> dict[str, Any]:
    o = sim.objects[obj]
    return {"found": True, "object": obj, "kind": o.kind, "state": o.state, "shape": o.shape,
            "room": sim.belief.room.get(obj, ""), **extra}


# ---- finding things ---------------------------------------------------------------------
@handler("FindLocationFromKB")
def find_from_kb(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    name = req.obj or req.target
    pid = person_id(sim, req, req.target) if req.target else None
    if pid is None and name and name != req.target:
        pid = person_id(sim, req, name)  # a person searched for ("where's dad?")
    if pid is not None or name == "user":
        pid = pid or person_id(sim, req, "user")
        return {"found": True, "person": pid, "room": sim.person_room(pid)}
    door_name = req.target if req.target.startswith("door:") else name
    if door_name.startswith("door:"):
        door = next((d for d in sim.world.doors if d.id == door_name[5:]), None)
        if door is None:
            raise ActionFailed(f"no door {door_name[5:]} in the world model", "not-found", found=False)
        return {"found": True, "door": door.id, "room": door.rooms[0], "rooms": list(door.rooms),
                "open": abs(sim.q(f"door_{door.id}")) > 0.5}
    if any(name in (p.id, p.kind) for p in sim.world.places):
        place = next(p for p in sim.world.places if name in (p.id, p.kind))
        return {"found": True, "place": place.id, "room": place.room}
    obj = choose_object(sim, name, req.state)
    if obj is None:
        raise ActionFailed(f"no {name} in the world model", "not-found", found=False)
    sim.belief.located = obj
    return object_percepts(sim, obj)


@handler("FindLocationFromVision")
def find_from_vision(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    near = req.value.strip().lower() in ("near-field", "near", "nearfield")
    kind = req.obj or req.target
    pid = person_id(sim, req, kind)
    if pid is not None:  # looking for a person: see them, not lead them
        return _look_for_person(sim, replace(req, target=pid, subtask="Find_object"), near)
    cands = [o.id for o in sim.objects.values() if kind in (o.id, o.kind)]
    if not cands:
        raise ActionFailed(f"{kind} not visible", "not-found", found=False)
    first = choose_object(sim, kind, req.state)
    cands.sort(key=lambda c: (c != first, c))
    rooms = {r.name for r in sim.world.rooms}
    room = req.target if req.target in rooms else None  # Find_object in a named room
    found = look_for(sim, cands, near)
    if found is None and not near:
        believed = [c for c in cands if room is None or sim.belief.room.get(c) == room]
        found = look_from_vantage(sim, believed)
    looked, surveyed = False, {}
    if found is None and not near and room is not None:
        found, looked, surveyed = search_room(sim, room, cands)  # not where believed: look all round
        if found is None and not looked:
            raise ActionFailed(f"{kind} not visible, and no way to where the {room.replace('_', ' ')} "
                               "can be looked into", "no-path", found=False)
    if found is None:
        high = next((why for c in cands if (why := out_of_view(sim, c))), None)
        if high is not None:  # where it stands is no surface the camera can look at
            raise ActionFailed(high, "unsupported", found=False)
        where = f" in the {room.replace('_', ' ')}" if looked else ""
        unseen = surveyed.get("surfaces_unseen") or []
        if unseen:
            where += f" (could not see the {', the '.join(u.replace('_', ' ') for u in unseen)})"
        raise ActionFailed(f"{kind} not visible{where}", "not-found", found=False,
                           **({"searched": room, **surveyed} if looked else {}))
    return found


def _located(sim: Sim, obj: str, true: np.ndarray, dist: float) -> dict[str, Any]:
    """Vision saw `obj` at `true`: the world model now has it there."""
    belief = sim.belief
    belief.perceived[sim.objects[obj].kind] = obj
    belief.seen_at[obj] = true
    belief.room[obj] = sim.world.room_at(true[0], true[1])
    belief.located = obj
    return object_percepts(sim, obj, distance=round(dist, 3))


def look_for(sim: Sim, cands: list[str], near: bool) -> dict[str, Any] | None:
    """Turn toward each candidate's believed place and look; the first one seen is located."""
    belief = sim.belief
    x, y, _ = sim.base_pose()
    for obj in cands:
        believed = belief.seen_at[obj]
        if math.hypot(believed[0] - x, believed[1] - y) > (NEAR_RANGE + 0.4 if near else FAR_RANGE):
            continue
        sim.face(believed[0], believed[1])  # honest: the base turns to look
        true = sim.obj_pos(obj)
        if obj in sim.missing or not in_view(sim, true):
            continue
        horizontal = math.hypot(true[0] - x, true[1] - y)
        if horizontal > (NEAR_RANGE if near else FAR_RANGE):
            continue
        seen, dist = line_of_sight(sim, true, sim.obj_ids[obj])
        if seen:
            return _located(sim, obj, true, dist)
    return None


VANTAGE_INSET = 0.7  # m inside a room from its doorway


def vantage_points(sim: Sim, room_name: str) -> list[tuple[float, float]]:
    """Where to look into a room from: just inside each of its doorways, then its centre."""
    room = next(r for r in sim.world.rooms if r.name == room_name)
    cx, cy = room.centre
    x0, _, x1, _ = room.rect
    points = []
    for door in sim.world.doors:
        if room_name not in door.rooms:
            continue
        ax, ay = door.at
        if min(abs(ax - x0), abs(ax - x1)) < 1e-6:  # on an east or west wall
            points.append((ax + math.copysign(VANTAGE_INSET, cx - ax), ay))
        else:
            points.append((ax, ay + math.copysign(VANTAGE_INSET, cy - ay)))
    x, y, _ = sim.base_pose()
    points.sort(key=lambda p: math.hypot(p[0] - x, p[1] - y))
    return points + [(cx, cy)]


def look_from_vantage(sim: Sim, cands: list[str]) -> dict[str, Any] | None:
    """Active perception: not seen from here, drive (A*, as Navigation does) to where the
    world model's room for each candidate can be looked into, face its believed place, look."""
    belief = sim.belief
    rooms = {r.name for r in sim.world.rooms}
    for room in (r for r in dict.fromkeys(belief.room.get(o, "") for o in cands) if r in rooms):
        believed = next(belief.seen_at[o] for o in cands if belief.room.get(o) == room)
        found = _from_vantage(sim, room, (believed[0], believed[1]),
                              lambda: look_for(sim, cands, near=False))
        if found is not None:
            return found
    return None


SCAN_STEP = 2 * HALF_FOV  # rad between the headings of a scan: the view cones just meet


def search_room(sim: Sim, room: str, cands: list[str]) -> tuple[dict[str, Any] | None, bool, dict[str, Any]]:
    """Active perception for an object not where the world model has it: look from the spot
    (in the room, or just inside a doorway) that brings the most of the room's surfaces not
    seen yet into view (sim/survey.py), turning all the way round in view-cone steps and looking
    for every candidate at each heading (only what is in view, in range and in line of sight
    counts); then from the next such spot, until every surface has been in view or no reachable
    spot shows one more. Returns the find (or None), whether any spot was reached, and which
    surfaces were seen and which not (percepts)."""
    surfs = survey.surfaces(sim, room)
    seen: survey.Seen = {}
    tried: set[tuple[float, float]] = set()
    looked = False
    doorways = vantage_points(sim, room)[:-1]

    def surveyed() -> dict[str, Any]:
        done = survey.surfaces_seen(surfs, seen)
        return {"surfaces_seen": sorted(done),
                "surfaces_unseen": sorted(s.id for s in surfs if s.id not in done)}

    for _ in range(MAX_VANTAGES):
        spot = survey.next_vantage(sim, room, surfs, seen, tried, FAR_RANGE, doorways)
        if spot is None:
            break
        tried.add(spot)
        centre = next(r.centre for r in sim.world.rooms if r.name == room)
        try:
            path, _ = plan_to(sim, Target("room", room, (spot[0], spot[1], 0.0), 0.0, room))
            ensure_stowed(sim)
            end = path[-1]
            sim.drive(path, final_yaw=math.atan2(centre[1] - end[1], centre[0] - end[0]))
        except ActionFailed:
            continue
        looked = True
        x, y, _ = sim.base_pose()
        survey.look_from(sim, survey.eye_at(sim, x, y), surfs, FAR_RANGE, seen)
        found = _scan(sim, cands)
        if found is not None:
            return {**found, "looked_from": [round(x, 2), round(y, 2)], "vantage": room,
                    **surveyed()}, True, surveyed()
        if len(survey.surfaces_seen(surfs, seen, survey.COVERED)) == len(surfs):
            break
    return None, looked, surveyed()


MAX_VANTAGES = 8  # spots a room search looks from at most


def _scan(sim: Sim, cands: list[str]) -> dict[str, Any] | None:
    """Turn all the way round in view-cone steps, looking for the candidates at each heading."""
    _, _, yaw0 = sim.base_pose()
    for k in range(round(2 * math.pi / SCAN_STEP)):
        if k:
            sim.turn_to(yaw0 + k * SCAN_STEP)
        found = _seen_now(sim, cands)
        if found is not None:
            return found
    return None


def _seen_now(sim: Sim, cands: list[str]) -> dict[str, Any] | None:
    """The first candidate the head camera sees from the current pose, located; else None."""
    x, y, _ = sim.base_pose()
    for obj in cands:
        if obj in sim.missing or obj == sim.arm.holding:
            continue
        true = sim.obj_pos(obj)
        if not in_view(sim, true) or math.hypot(true[0] - x, true[1] - y) > FAR_RANGE:
            continue
        seen, dist = line_of_sight(sim, true, sim.obj_ids[obj])
        if seen:
            return _located(sim, obj, true, dist)
    return None


def _from_vantage(sim: Sim, room: str, toward: tuple[float, float],
                  look: Callable[[], dict[str, Any] | None]) -> dict[str, Any] | None:
    """Drive to each point `room` can be looked into from, face `toward`, `look`; the first find,
    with where it was seen from, else None."""
    for vx, vy in vantage_points(sim, room):
        try:
            path, _ = plan_to(sim, Target("room", room, (vx, vy, 0.0), 0.0, room))
            ensure_stowed(sim)
            end = path[-1]
            sim.drive(path, final_yaw=math.atan2(toward[1] - end[1], toward[0] - end[0]))
        except ActionFailed:
            continue
        found = look()
        if found is not None:
            x, y, _ = sim.base_pose()
            return {**found, "looked_from": [round(x, 2), round(y, 2)], "vantage": room}
    return None


def _look_for_person(sim: Sim, req: ActionRequest, near: bool) -> dict[str, Any]:
    """A person not in view from here is looked for from where their room can be seen
    (active perception, as for objects); only the world model's room guides the search."""
    try:
        return identify_user(sim, req, follow=False)
    except ActionFailed:
        if near:
            raise

    def look() -> dict[str, Any] | None:
        try:
            return identify_user(sim, req, follow=False)
        except ActionFailed:
            return None

    room = sim.person_room(req.target)
    found = _from_vantage(sim, room, sim.person_xy(req.target), look)
    if found is None:
        where = room.replace("_", " ")
        raise ActionFailed(f"{req.target} not in view (looked from the {where} too)", "not-found",
                           found=False)
    return found


# ---- people -----------------------------------------------------------------------------
@handler("IdentifyUser")
def identify_user(sim: Sim, req: ActionRequest, *, follow: bool = True) -> dict[str, Any]:
    """Recognise the person in view: close by (1.5 m), or across the room when finding them.

    A person the robot has identified walks behind it on its next drives (guiding) until it
    hands them something, identifies someone else, or identifies them again once they have
    walked behind it somewhere (they have arrived: guiding's last check), so that they stay
    where they were brought and do not trail the robot through the next task.
    """
    names = [n for n in (req.target, req.value) if n]
    pid = next((p for n in names if (p := person_id(sim, req, n))), None) or person_id(
        sim, req, "user")
    assert pid is not None
    body = sim.body_pos(f"person_{pid}")
    x, y, _ = sim.base_pose()
    dist = math.hypot(body[0] - x, body[1] - y)
    if dist > (FAR_RANGE if req.subtask == "Find_object" else USER_RANGE):
        raise ActionFailed(f"{pid} not in view ({dist:.1f} m away)", "not-found", found=False)
    sim.face(body[0], body[1])
    head = body + np.array([0, 0, 1.2])
    seen, _ = line_of_sight(sim, head, sim.model.body(f"person_{pid}").id)
    if not seen and not (sim.people.follower == pid and dist <= USER_RANGE):
        # the one walking behind the robot is sensed by the ultrasonic ring close by, a door
        # frame or the robot's own mast between the camera and their head notwithstanding
        raise ActionFailed(f"{pid} not in view ({dist:.1f} m away, something in between)",
                           "not-found", found=False)
    arrived = False
    if follow:
        led = sim.people.led_from  # they walked behind the robot: not the robot coming to them
        px, py = sim.person_xy(pid)
        arrived = sim.people.follower == pid and led is not None and math.hypot(
            px - led[0], py - led[1]) > ARRIVED
        sim.follow(None if arrived else pid)
    out = {"found": True, "person": pid, "distance": round(dist, 3), "room": sim.person_room(pid)}
    if arrived:
        out["arrived"] = True
    return out


ARRIVED = 1.0  # m the follower has walked behind the robot: identified again, they are there


@handler("LocalizeSoundSource")
def localize_sound_source(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    """Turn toward where the speaker's voice comes from: straight at them when nothing stands
    between, else along the first leg of the walking path (a voice comes round through the
    doorway); out of earshot beyond EARSHOT m of path or with no way through (a closed door)."""
    names = [n for n in (req.target, req.value) if n]
    pid = next((p for n in names if (p := person_id(sim, req, n))), None) or person_id(
        sim, req, "user")
    assert pid is not None
    px, py = sim.person_xy(pid)
    x, y, _ = sim.base_pose()
    grid = sim.grid()
    speaker = grid.nearest_free(px, py, 0.8) or (px, py)  # the person's own body blocks cells
    if line_free(grid, (x, y), speaker):
        path = [(x, y), (px, py)]
    else:
        start = (x, y) if grid.free(x, y) else (grid.nearest_free(x, y, 0.5) or (x, y))
        found = astar(grid, start, speaker)
        if found is None:
            raise ActionFailed(f"no voice heard from {pid}", heard=False)
        path = [(x, y), *found[1:]] if len(found) > 1 else [(x, y), (px, py)]
    if path_length(path) > EARSHOT:
        raise ActionFailed(f"{pid} is out of earshot", heard=False)
    ahead = next((p for p in path[1:] if math.hypot(p[0] - x, p[1] - y) > 0.05), (px, py))
    direct = len(path) == 2
    sim.face(*ahead)
    return {"heard": True, "person": pid, "direct": direct,
            "bearing_deg": round(math.degrees(sim.base_pose()[2]), 1),
            "room": sim.person_room(pid)}


# ---- obstacles --------------------------------------------------------------------------
@handler("DetectObstacle")
def detect_obstacle(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    x, y, yaw = sim.base_pose()
    start = np.array([x + 0.27 * math.cos(yaw), y + 0.27 * math.sin(yaw), 0.25])
    geomid = np.array([-1], dtype=np.int32)
    dist = mujoco.mj_ray(sim.model, sim.data, start, np.array([math.cos(yaw), math.sin(yaw), 0.0]),
                         RAY_GROUPS, 1, -1, geomid)
    near = 0 <= dist <= 1.0
    return {"obstacle": bool(near), "distance": round(float(dist), 3) if dist >= 0 else None}
