"""Perception and base-motion actions: find, identify, plan, navigate, vacuum."""
from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import mujoco
import numpy as np

from engine.robot import ActionRequest
from sim.core import ActionFailed, Sim
from sim.planning import astar, line_free, path_length
from sim.targets import (
    Target,
    choose_object,
    in_base_frame,
    person_id,
    resolve,
    stand_spots,
    top_spot,
)

FAR_RANGE = 6.0
NEAR_RANGE = 1.0
USER_RANGE = 1.5
HALF_FOV = math.radians(30)
# mj_ray geom groups: 0 world/objects, 1 robot (excluded), 2 floors and decorations
RAY_GROUPS = np.array([1, 0, 1, 0, 0, 0], dtype=np.uint8)

Handler = Callable[[Sim, ActionRequest], dict[str, Any]]


def number(value: str, default: float) -> float:
    try:
        return float(value) if value.strip() else default
    except ValueError:
        raise ActionFailed(f"expected a number, got {value!r}") from None


# ---- perception -------------------------------------------------------------------------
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


def object_percepts(sim: Sim, obj: str, **extra: Any) -> dict[str, Any]:
    o = sim.objects[obj]
    return {"found": True, "object": obj, "kind": o.kind, "state": o.state, "shape": o.shape,
            "room": sim.belief.get(obj, ""), **extra}


def find_from_kb(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    name = req.obj or req.target
    pid = person_id(sim, req, req.target) if req.target else None
    if pid is not None or name == "user":
        pid = pid or person_id(sim, req, "user")
        return {"found": True, "person": pid, "room": sim.person_room(pid)}
    door_name = req.target if req.target.startswith("door:") else name
    if door_name.startswith("door:"):
        door = next((d for d in sim.world.doors if d.id == door_name[5:]), None)
        if door is None:
            raise ActionFailed(f"no door {door_name[5:]} in the world model", found=False)
        return {"found": True, "door": door.id, "room": door.rooms[0], "rooms": list(door.rooms),
                "open": abs(sim.q(f"door_{door.id}")) > 0.5}
    if any(name in (p.id, p.kind) for p in sim.world.places):
        place = next(p for p in sim.world.places if name in (p.id, p.kind))
        return {"found": True, "place": place.id, "room": place.room}
    obj = choose_object(sim, name, req.state)
    if obj is None:
        raise ActionFailed(f"no {name} in the world model", found=False)
    sim.located = obj
    return object_percepts(sim, obj)


def find_from_vision(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    near = req.value.strip().lower() in ("near-field", "near", "nearfield")
    kind = req.obj or req.target
    if person_id(sim, req, kind) is not None:
        return identify_user(sim, req)
    cands = [o.id for o in sim.objects.values() if kind in (o.id, o.kind)]
    if not cands:
        raise ActionFailed(f"{kind} not visible", found=False)
    first = choose_object(sim, kind, req.state)
    cands.sort(key=lambda c: (c != first, c))
    found = look_for(sim, cands, near)
    if found is None and not near:
        found = look_from_vantage(sim, cands)
    if found is None:
        raise ActionFailed(f"{kind} not visible", found=False)
    return found


def look_for(sim: Sim, cands: list[str], near: bool) -> dict[str, Any] | None:
    """Turn toward each candidate's believed place and look; the first one seen is located."""
    x, y, _ = sim.base_pose()
    for obj in cands:
        believed = sim.seen_at[obj]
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
            sim.perceived[sim.objects[obj].kind] = obj
            sim.seen_at[obj] = true
            sim.belief[obj] = sim.world.room_at(true[0], true[1])
            sim.located = obj
            return object_percepts(sim, obj, distance=round(dist, 3))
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
    rooms = {r.name for r in sim.world.rooms}
    believed_rooms = list(dict.fromkeys(sim.belief.get(o, "") for o in cands))
    for room in (r for r in believed_rooms if r in rooms):
        believed = next(sim.seen_at[o] for o in cands if sim.belief.get(o) == room)
        for vx, vy in vantage_points(sim, room):
            spot = Target("room", room, (vx, vy, 0.0), 0.0, room)
            try:
                path, _ = plan_to(sim, spot)
                ensure_stowed(sim)
                end = path[-1]
                sim.drive(path, final_yaw=math.atan2(believed[1] - end[1], believed[0] - end[0]))
            except ActionFailed:
                continue
            found = look_for(sim, cands, near=False)
            if found is not None:
                x, y, _ = sim.base_pose()
                return {**found, "looked_from": [round(x, 2), round(y, 2)], "vantage": room}
    return None


def identify_user(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    """Recognise the person in view: close by (1.5 m), or across the room when finding them.

    A person the robot has identified walks behind it on its next drives (guiding) until it
    hands them something or identifies someone else.
    """
    names = [n for n in (req.target, req.value) if n]
    pid = next((p for n in names if (p := person_id(sim, req, n))), None) or person_id(
        sim, req, "user")
    assert pid is not None
    body = sim.body_pos(f"person_{pid}")
    x, y, _ = sim.base_pose()
    dist = math.hypot(body[0] - x, body[1] - y)
    if dist > (FAR_RANGE if req.subtask == "Find_object" else USER_RANGE):
        raise ActionFailed(f"{pid} not in view ({dist:.1f} m away)", found=False)
    sim.face(body[0], body[1])
    head = body + np.array([0, 0, 1.2])
    seen, _ = line_of_sight(sim, head, sim.model.body(f"person_{pid}").id)
    if not seen:
        raise ActionFailed(f"{pid} not in view", found=False)
    sim.follow(pid)
    return {"found": True, "person": pid, "distance": round(dist, 3), "room": sim.person_room(pid)}


# ---- planning and driving ---------------------------------------------------------------
def plan_to(sim: Sim, target: Target) -> tuple[list[tuple[float, float]], float]:
    """A path from the robot to an approach point for the target, and the final heading."""
    skip = (target.id,) if target.kind == "object" else ()
    grid = sim.grid(skip)
    x, y, _ = sim.base_pose()
    start = (x, y)
    prefix: list[tuple[float, float]] = []
    if not grid.free(x, y):
        free = grid.nearest_free(x, y, 0.5)
        if free is None:
            raise ActionFailed(f"no path to {target.id}: the robot is boxed in")
        prefix, start = [(x, y)], free
    tx, ty = target.point[0], target.point[1]
    if target.approach is not None:
        ax, ay = target.approach
        goal = (ax, ay) if grid.free(ax, ay) else grid.nearest_free(ax, ay, 0.3)
        rings = [[goal] if goal else []]
    elif target.rect is not None:  # furniture: stand off a spot near its edge, any side
        rings = [sorted((g for g in stand_spots(target.rect, target.standoff) if grid.free(*g)),
                        key=lambda g: math.hypot(g[0] - start[0], g[1] - start[1]))]
    elif target.standoff <= 0:
        goal = (tx, ty) if grid.free(tx, ty) else grid.nearest_free(tx, ty, 1.5)
        rings = [[goal] if goal else []]
    else:  # the nearest ring with a reachable free spot on any side
        rings = [sorted((g for g in ((tx + r * math.cos(a), ty + r * math.sin(a))
                                      for a in np.linspace(0, 2 * math.pi, 32, endpoint=False))
                         if grid.free(*g)),
                        key=lambda g: math.hypot(g[0] - start[0], g[1] - start[1]))
                 for r in standoffs(target)]
    best = None
    for goals in rings:
        best = astar(grid, start, goals[:12]) if goals else None
        if best is not None:
            break
    if best is None:
        raise ActionFailed(f"no path to {target.id}")
    end = best[-1]
    if target.rect is not None:
        tx, ty = top_spot(target.rect, *end)
    yaw = math.atan2(ty - end[1], tx - end[0]) if target.standoff > 0 else math.atan2(
        end[1] - start[1], end[0] - start[0])
    return prefix + best, yaw


STANDOFF_STEP = 0.06


def standoffs(target: Target) -> list[float]:
    """Rings to stand on, nearest first: an object deep on a table (its inflated footprint
    covers the grasp ring) is approached from farther out, but never beyond the arm's reach."""
    out = [target.standoff]
    while out[-1] + STANDOFF_STEP <= target.reach + 1e-9:
        out.append(out[-1] + STANDOFF_STEP)
    return out


def invoke_path_planner(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    target = resolve(sim, req, object_in_room=True)
    if target.kind == "object":
        sim.located = target.id
    path, yaw = plan_to(sim, target)
    sim.path, sim.path_goal, sim.path_target = path, (*path[-1], yaw), target.id
    return {"target": target.id, "kind": target.kind, "length": round(path_length(path), 2),
            "waypoints": len(path), "goal": [round(path[-1][0], 2), round(path[-1][1], 2)]}


def ensure_stowed(sim: Sim) -> None:
    if not sim.arm_stowed():
        from sim.act_manip import stow  # the arm's own module knows how to fold safely

        stow(sim)


def navigation(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    if not sim.path or sim.path_goal is None:
        raise ActionFailed("no path planned")
    path, goal = sim.path, sim.path_goal
    ensure_stowed(sim)
    fault = _place_blocking_obstacle(sim, path)
    try:
        travelled = sim.drive(path, final_yaw=goal[2])
    except ActionFailed:
        if fault is not None:
            fault.used += 1
            if fault.left <= 0:
                sim.data.mocap_pos[sim.model.body("fault_obstacle").mocapid[0]] = (-50, -50, 0.4)
                mujoco.mj_forward(sim.model, sim.data)  # the next grid must see it gone
        sim.path = None
        raise
    sim.path = None
    x, y, _ = sim.base_pose()
    return {"arrived": True, "target": sim.path_target, "travelled": round(travelled, 2),
            "room": sim.robot_room(), "error": round(math.hypot(goal[0] - x, goal[1] - y), 3)}


def _place_blocking_obstacle(sim: Sim, path: list[tuple[float, float]]):
    """A live blocked_path fault drops its box on this path (removed once its uses are spent)."""
    live = [f for f in sim.faults.of("blocked_path") if f.left > 0]
    if not live:
        return None
    fault = live[0]
    if fault.at is not None:
        spot = fault.at
    else:
        spot = _point_along(sim, path, fault.room)
        if spot is None:
            return None
    mocap = sim.model.body("fault_obstacle").mocapid[0]
    sim.data.mocap_pos[mocap] = (spot[0], spot[1], 0.4)
    mujoco.mj_forward(sim.model, sim.data)
    return fault


def _point_along(sim: Sim, path: list[tuple[float, float]], room: str) -> tuple[float, float] | None:
    total = path_length(path)
    if total < 1.4:
        return None
    samples = []
    walked = 0.0
    for a, b in zip(path, path[1:], strict=False):
        seg = math.hypot(b[0] - a[0], b[1] - a[1])
        for k in range(int(seg / 0.1) + 1):
            s = walked + k * 0.1
            t = (k * 0.1) / seg if seg else 0
            samples.append((s, (a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t)))
        walked += seg
    ok = [(s, p) for s, p in samples if 0.9 <= s <= total - 0.7]
    if room:
        in_room = [(s, p) for s, p in ok if sim.world.room_at(*p) == room]
        ok = in_room or ok
    if not ok:
        return None
    return ok[len(ok) // 2][1] if not room else ok[0][1]


def go_toward(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    invoke_path_planner(sim, req)
    return navigation(sim, req)


def turn_toward(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    target = resolve(sim, req, object_in_room=True)
    sim.face(target.point[0], target.point[1])
    return {"yaw": round(math.degrees(sim.base_pose()[2]), 1)}


def go_straight(sign: float) -> Handler:
    def run(sim: Sim, req: ActionRequest) -> dict[str, Any]:
        dist = number(req.value, 0.5) * sign
        ensure_stowed(sim)
        x, y, yaw = sim.base_pose()
        goal = (x + dist * math.cos(yaw), y + dist * math.sin(yaw))
        sim.drive([(sim.ctrl_of("base_x"), sim.ctrl_of("base_y")), goal], face_travel=False,
                  speed=0.4)
        nx, ny, _ = sim.base_pose()
        return {"moved": round(math.hypot(nx - x, ny - y), 3)}
    return run


def turn_by(sign: float) -> Handler:
    def run(sim: Sim, req: ActionRequest) -> dict[str, Any]:
        sim.turn_to(sim.ctrl_of("base_yaw") + sign * math.radians(number(req.value, 90.0)))
        return {"yaw": round(math.degrees(sim.base_pose()[2]), 1)}
    return run


def stop(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    x, y, yaw = sim.base_pose()
    sim.ctrl("base_x", x)
    sim.ctrl("base_y", y)
    sim.ctrl("base_yaw", yaw)
    sim.settle(0.2)
    return {"stopped": True}


def wait(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    seconds = number(req.value, 1.0)
    sim.settle(max(seconds, 0.0))
    return {"waited": seconds}


def detect_obstacle(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    x, y, yaw = sim.base_pose()
    start = np.array([x + 0.27 * math.cos(yaw), y + 0.27 * math.sin(yaw), 0.25])
    geomid = np.array([-1], dtype=np.int32)
    dist = mujoco.mj_ray(sim.model, sim.data, start, np.array([math.cos(yaw), math.sin(yaw), 0.0]),
                         RAY_GROUPS, 1, -1, geomid)
    near = 0 <= dist <= 1.0
    return {"obstacle": bool(near), "distance": round(float(dist), 3) if dist >= 0 else None}


# ---- vacuuming --------------------------------------------------------------------------
ROW_SPACING = 0.4


def vacuum(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    room_name = (req.value or req.target or sim.robot_room()).strip()
    room = next((r for r in sim.world.rooms if r.name == room_name), None)
    if room is None:
        raise ActionFailed(f"no room {room_name!r} to vacuum")
    ensure_stowed(sim)
    grid = sim.grid()
    free = _room_cells(grid, room.rect)
    if not free:
        raise ActionFailed(f"no free floor in {room_name}")
    sim.cover_grid, sim.covered = grid, set()
    sim.vacuum_cells = free
    try:
        for a, b in _rows(grid, room.rect):
            x, y, _ = sim.base_pose()
            if math.hypot(a[0] - x, a[1] - y) > 0.05:
                hop = [(x, y), a] if line_free(grid, (x, y), a) else astar(grid, (x, y), a)
                if hop is None:
                    continue
                try:
                    sim.drive(hop, speed=0.8)
                except ActionFailed:
                    continue
            try:
                sim.drive([a, b], speed=0.8)
            except ActionFailed:
                continue
    finally:
        sim.cover_grid = None
    return {"room": room_name, "coverage": round(coverage(sim), 3)}


def coverage(sim: Sim) -> float:
    cells = getattr(sim, "vacuum_cells", None)
    if not cells:
        return 0.0
    return len(cells & sim.covered) / len(cells)


def check_coverage(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    need = number(req.value, 0.8)
    got = coverage(sim)
    if got < need:
        raise ActionFailed(f"coverage {got:.0%} below {need:.0%}", coverage=round(got, 3))
    return {"coverage": round(got, 3)}


def _room_cells(grid, rect) -> set[tuple[int, int]]:
    x0, y0, x1, y1 = rect
    i0, j0 = grid.cell_of(x0, y0)
    i1, j1 = grid.cell_of(x1, y1)
    sub = ~grid.blocked[i0:i1 + 1, j0:j1 + 1]
    return {(i0 + int(i), j0 + int(j)) for i, j in zip(*np.nonzero(sub), strict=False)}


def _rows(grid, rect):
    """Lawn-mower sweep: free stretches of rows ROW_SPACING apart, alternating direction."""
    x0, y0, x1, y1 = rect
    out = []
    flip = False
    y = y0 + 0.3
    while y < y1 - 0.2:
        runs, run = [], None
        for x in np.arange(x0 + 0.05, x1, grid.cell):
            if grid.free(x, y):
                run = (run[0], x) if run else (x, x)
            elif run:
                runs.append(run)
                run = None
        if run:
            runs.append(run)
        segs = [((a, y), (b, y)) for a, b in runs if b - a > 0.1]
        if flip:
            segs = [(b, a) for a, b in reversed(segs)]
        out.extend(segs)
        flip = not flip
        y += ROW_SPACING
    return out


HANDLERS: dict[str, Handler] = {
    "FindLocationFromKB": find_from_kb,
    "FindLocationFromVision": find_from_vision,
    "IdentifyUser": identify_user,
    "InvokePathPlanner": invoke_path_planner,
    "Navigation": navigation,
    "GoToward": go_toward,
    "GoBetween": go_toward,
    "TurnToward": turn_toward,
    "GoForward": go_straight(1.0),
    "GoBackward": go_straight(-1.0),
    "GoLeft": turn_by(1.0),
    "GoRight": turn_by(-1.0),
    "Stop": stop,
    "Wait": wait,
    "DetectObstacle": detect_obstacle,
    "Vacuum": vacuum,
    "CheckCoverage": check_coverage,
}
