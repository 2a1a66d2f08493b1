"""Base-motion actions: plan a path, navigate, drive along an edge, turn, wait, vacuum."""
from __future__ import annotations

import math
from typing import Any

import mujoco
import numpy as np

from engine.robot import ActionRequest
from sim.approach import plan_to
from sim.core import ActionFailed, Sim
from sim.planning import astar, line_free, path_length, reachable
from sim.reach import stow
from sim.registry import handler, number
from sim.targets import Target, resolve
from sim.too_high import out_of_reach


# ---- planning and driving ---------------------------------------------------------------
@handler("InvokePathPlanner")
def invoke_path_planner(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    target = resolve(sim, req, object_in_room=True)
    if target.kind == "object":
        sim.belief.located = target.id
        if (why := out_of_reach(sim, target.id)) is not None:  # refused before the robot moves
            raise ActionFailed(why, "unsupported")
    sim.people.made_way, sim.route.swung = [], []
    path, yaw = plan_to(sim, target)
    sim.route.waypoints, sim.route.goal, sim.route.target = path, (*path[-1], yaw), target.id
    out = {"target": target.id, "kind": target.kind, "length": round(path_length(path), 2),
           "waypoints": len(path), "goal": [round(path[-1][0], 2), round(path[-1][1], 2)]}
    if sim.people.made_way:  # "excuse me": who stepped aside to let the robot by
        out["made_way"] = list(sim.people.made_way)
    if sim.route.swung:  # open doors whose panels stood in the way, now open into their other room
        out["swung_aside"] = list(sim.route.swung)
    return out


def ensure_stowed(sim: Sim) -> None:
    if not sim.arm_stowed():
        stow(sim)


@handler("Navigation")
def navigation(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    if not sim.route.waypoints or sim.route.goal is None:
        raise ActionFailed("no path planned", "no-path")
    path, goal = sim.route.waypoints, sim.route.goal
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
        sim.route.clear()
        raise
    sim.route.clear()
    x, y, _ = sim.base_pose()
    out = {"arrived": True, "target": sim.route.target, "travelled": round(travelled, 2),
           "room": sim.robot_room(), "error": round(math.hypot(goal[0] - x, goal[1] - y), 3)}
    if _bring_in_follower(sim, sim.route.target):
        out["follower_in"] = sim.route.target
    return out


CLOSE_GAP = 0.55  # m behind the robot a person being led walks up to once it has stopped
CLOSE_UP_S = 3.0  # s they take at most


def _bring_in_follower(sim: Sim, room: str) -> bool:
    """Led into a small room, the person walking FOLLOW_GAP behind would stop in the doorway:
    once the robot stands in the room, they walk up close behind it, into the room too."""
    pid = sim.people.follower
    rooms = {r.name for r in sim.world.rooms}
    if pid is None or room not in rooms or sim.robot_room() != room or sim.person_room(pid) == room:
        return False
    sim.people.gap = CLOSE_GAP
    try:
        for _ in range(int(CLOSE_UP_S / 0.1)):
            sim.settle(0.1)
            if sim.person_room(pid) == room:
                return True
    finally:
        sim.people.gap = None
    return False


def _place_blocking_obstacle(sim: Sim, path: list[tuple[float, float]]):
    """A live blocked_path fault drops its box on the first path it can block and leaves it
    there, as a real obstacle stays where it was put (a re-planned path may go around it); it
    is removed once the robot has run into it `times` times (someone cleared it away)."""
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
        fault.at = spot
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


@handler("GoToward", "GoBetween")
def go_toward(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    invoke_path_planner(sim, req)
    return navigation(sim, req)


@handler("TurnToward")
def turn_toward(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    target = resolve(sim, req, object_in_room=True)
    sim.face(target.point[0], target.point[1])
    return {"yaw": round(math.degrees(sim.base_pose()[2]), 1)}


# ---- following an edge ------------------------------------------------------------------
ALONG_CLEARANCE = 0.42  # m from the edge to the base centre: the inflated footprint and a margin
ALONG_MIN = 0.3  # m: a free stretch shorter than this is no edge to follow
LONG_SIDE = 0.6  # a side whose free stretch is this share of the longest one is worth following


@handler("GoAlong")
def go_along(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    """Drive along the side of a piece of furniture, or a room's wall (VALUE: a furniture id,
    a room, or `wall` for the robot's room), ALONG_CLEARANCE off it: of the sides with a long
    free stretch (LONG_SIDE of the longest), the nearest; to its near end (A*, as Navigation),
    then straight to its far end."""
    name = (req.value or req.target).strip()
    grid = sim.grid()
    x, y, _ = sim.base_pose()
    stretches = [s for side in _sides(sim, name) if (s := _free_stretch(grid, side)) is not None]
    if not stretches:
        raise ActionFailed(f"no free floor along {name}")
    longest = max(math.dist(*s) for s in stretches)

    def near_end(s: Side) -> float:
        return min(math.hypot(p[0] - x, p[1] - y) for p in s)

    a, b = min((s for s in stretches if math.dist(*s) >= LONG_SIDE * longest), key=near_end)
    if math.hypot(b[0] - x, b[1] - y) < math.hypot(a[0] - x, a[1] - y):
        a, b = b, a
    ensure_stowed(sim)
    path, _ = plan_to(sim, Target("room", name, (a[0], a[1], 0.0), 0.0, sim.world.room_at(*a)))
    sim.drive(path)
    travelled = sim.drive([path[-1], b], speed=0.4)
    return {"along": name, "travelled": round(travelled, 2), "from": [round(v, 2) for v in a],
            "to": [round(v, 2) for v in b], "room": sim.robot_room()}


Side = tuple[tuple[float, float], tuple[float, float]]


def _sides(sim: Sim, name: str) -> list[Side]:
    """The lines ALONG_CLEARANCE off each side of furniture `name` (outside), or of a room's
    walls (inside)."""
    c = ALONG_CLEARANCE
    furniture = next((f for f in sim.world.furniture if f.id == name), None)
    if furniture is not None:
        x0, y0, x1, y1 = furniture.rect
        return [((x0, y0 - c), (x1, y0 - c)), ((x0, y1 + c), (x1, y1 + c)),
                ((x0 - c, y0), (x0 - c, y1)), ((x1 + c, y0), (x1 + c, y1))]
    room_name = sim.robot_room() if name in ("wall", "walls", "") else name
    room = next((r for r in sim.world.rooms if r.name == room_name), None)
    if room is None:
        raise ActionFailed(f"nothing called {name!r} to go along (a furniture id, a room or 'wall')")
    x0, y0, x1, y1 = room.rect
    return [((x0, y0 + c), (x1, y0 + c)), ((x0, y1 - c), (x1, y1 - c)),
            ((x0 + c, y0), (x0 + c, y1)), ((x1 - c, y0), (x1 - c, y1))]


def _free_stretch(grid, side: Side) -> Side | None:
    """The longest run of free cells along `side`, or None when none is ALONG_MIN long."""
    (ax, ay), (bx, by) = side
    length = math.hypot(bx - ax, by - ay)
    n = max(2, int(length / grid.cell) + 1)
    best, run = None, None
    for k in range(n):
        t = k / (n - 1)
        p = (ax + (bx - ax) * t, ay + (by - ay) * t)
        if grid.free(*p):
            run = (run[0], p) if run else (p, p)
            if best is None or math.dist(*run) > math.dist(*best):
                best = run
        else:
            run = None
    return best if best is not None and math.dist(*best) >= ALONG_MIN else None


@handler("GoForward")
def go_forward(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    return _go_straight(sim, number(req.value, 0.5))


@handler("GoBackward")
def go_backward(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    return _go_straight(sim, -number(req.value, 0.5))


def _go_straight(sim: Sim, dist: float) -> dict[str, Any]:
    ensure_stowed(sim)
    x, y, yaw = sim.base_pose()
    goal = (x + dist * math.cos(yaw), y + dist * math.sin(yaw))
    sim.drive([(sim.ctrl_of("base_x"), sim.ctrl_of("base_y")), goal], face_travel=False, speed=0.4)
    nx, ny, _ = sim.base_pose()
    return {"moved": round(math.hypot(nx - x, ny - y), 3)}


@handler("GoLeft")
def go_left(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    return _turn_by(sim, number(req.value, 90.0))


@handler("GoRight")
def go_right(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    return _turn_by(sim, -number(req.value, 90.0))


def _turn_by(sim: Sim, degrees: float) -> dict[str, Any]:
    sim.turn_to(sim.ctrl_of("base_yaw") + math.radians(degrees))
    return {"yaw": round(math.degrees(sim.base_pose()[2]), 1)}


@handler("Stop")
def stop(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    x, y, yaw = sim.base_pose()
    sim.ctrl("base_x", x)
    sim.ctrl("base_y", y)
    sim.ctrl("base_yaw", yaw)
    sim.settle(0.2)
    return {"stopped": True}


@handler("Wait")
def wait(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    seconds = number(req.value, 1.0)
    sim.settle(max(seconds, 0.0))
    return {"waited": seconds}


# ---- vacuuming --------------------------------------------------------------------------
ROW_SPACING = 0.4


@handler("Vacuum")
def vacuum(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    room_name = (req.value or req.target or sim.robot_room()).strip()
    room = next((r for r in sim.world.rooms if r.name == room_name), None)
    if room is None:
        raise ActionFailed(f"no room {room_name!r} to vacuum")
    ensure_stowed(sim)
    grid = sim.grid()
    x, y, _ = sim.base_pose()
    reach = reachable(grid, (x, y))
    # only floor the base can get to counts: pockets walled off by furniture or people do not
    free = _room_cells(grid, room.rect)
    if reach.any():
        free = {c for c in free if reach[c]}
    if not free:
        raise ActionFailed(f"no free floor in {room_name}")
    sim.vacuum.grid, sim.vacuum.cells, sim.vacuum.covered = grid, free, set()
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
        _touch_up(sim, grid, free)
    finally:
        sim.vacuum.grid = None
    return {"room": room_name, "coverage": round(sim.vacuum.coverage(), 3)}


TOUCH_UP_HOPS = 12  # at most this many visits to floor the rows missed
TOUCH_UP_DONE = 0.95  # coverage at which the touch-up stops


def _touch_up(sim: Sim, grid, free: set[tuple[int, int]]) -> None:
    """After the rows, visit the floor they missed (behind a person, between chair legs): the
    nearest uncovered reachable cell, then the next, as a person with a vacuum would."""
    for _ in range(TOUCH_UP_HOPS):
        if sim.vacuum.coverage() >= TOUCH_UP_DONE:
            return
        left = free - sim.vacuum.covered
        if not left:
            return
        x, y, _ = sim.base_pose()
        ci, cj = grid.cell_of(x, y)
        i, j = min(left, key=lambda c: (c[0] - ci) ** 2 + (c[1] - cj) ** 2)
        goal = grid.centre(i, j)
        hop = [(x, y), goal] if line_free(grid, (x, y), goal) else astar(grid, (x, y), goal)
        if hop is None:
            sim.vacuum.covered.add((i, j))  # cannot be reached after all: do not try it again
            continue
        try:
            sim.drive(hop, speed=0.8)
        except ActionFailed:
            sim.vacuum.covered.add((i, j))


@handler("CheckCoverage")
def check_coverage(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    need = number(req.value, 0.8)
    got = sim.vacuum.coverage()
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
