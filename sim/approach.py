"""Where the base stands to act on a target, and the way there: the rings of spots for a person,
an object, a piece of furniture, a place, a door or a room, A* to the first ring with a reachable
one, a straight move in for an object deep on a table, people asked to step aside or to turn."""
from __future__ import annotations

import math
from dataclasses import replace

import mujoco
import numpy as np

from sim.core import ActionFailed, Sim
from sim.door_aside import swing_aside
from sim.house import PERSON_HAND
from sim.make_way import make_way, spared
from sim.planning import CELL, HAND_LOW, INFLATE, TIGHT_CELL, TIGHT_INFLATE, Grid, astar, line_free, reachable
from sim.reach import box_graspable_from
from sim.targets import Target, stand_spots, top_spot


def plan_to(sim: Sim, target: Target) -> tuple[list[tuple[float, float]], float]:
    """The way to the target (_plan); when there is none with the doors as they stand, an open
    door whose panel is in the way is swung to its other side first (sim/door_aside.py)."""
    try:
        return _plan(sim, target)
    except ActionFailed as exc:
        if exc.failure != "no-path":
            raise
        swung = swing_aside(sim, lambda: _plan(sim, target) is not None, lambda t: _plan(sim, t),
                            avoid=target.id if target.kind == "door" else "")
        if swung is None:
            raise
    return _plan(sim, target)


def _plan(sim: Sim, target: Target) -> tuple[list[tuple[float, float]], float]:
    """A path from the robot to an approach point for the target, and the final heading. Tried
    on the comfortable grid, then on the tight one (TIGHT_INFLATE: past furniture the base fits
    by, never nearer people); with no way past the people standing about, those in the way are
    asked to step aside (sim/make_way.py; who did is kept in sim.people.made_way for the
    planner's percepts); a person whose hand no spot reaches turns toward the robot."""
    skip = (target.id,) if target.kind == "object" else ()
    x, y, _ = sim.base_pose()
    tiers = [_Tier(sim, skip, (x, y), inflate, cell, reach)
             for inflate, cell, reach in ((INFLATE, CELL, 0.5), (TIGHT_INFLATE, TIGHT_CELL, 0.1))]
    best = None
    for phase in ("fit", "rest"):  # a box: spots the gripper takes it from, on either grid, first
        for tier in tiers:
            if tier.start is not None:
                best, _ = _search(sim, target, tier.grid, tier.start, phase=phase,
                                  close_in=tier is tiers[0] and phase == "rest", tall=tier.tall)
                if best is not None:
                    return _ending(tier, best, target)
    for tier in tiers:
        if tier.start is None:
            continue
        moved = make_way(sim, lambda without, t=tier: _search(sim, target, t.grid_of(without), t.start,
                                                              close_in=t is tiers[0],
                                                              tall=t.tall_of(without))[0],
                         skip, spared(sim, target.kind, target.id))
        if moved:
            sim.people.made_way = [*sim.people.made_way, *moved]
            tier.grid, tier.tall = tier.grid_of(skip), tier.tall_of(skip)
            best, _ = _search(sim, target, tier.grid, tier.start, close_in=tier is tiers[0], tall=tier.tall)
            if best is not None:
                return _ending(tier, best, target)
    for tier in tiers if target.kind == "person" else ():  # their hand faces a wall or a bed
        if tier.start is not None:
            best, turned = _turn_to_robot(sim, target, tier.grid, tier.start)
            if best is not None:
                return _ending(tier, best, turned)
    first = tiers[0]
    if first.start is None:
        raise ActionFailed(f"no path to {target.id}: the robot is boxed in", "no-path")
    rings = _rings(sim, target, first.grid, first.start)
    raise ActionFailed(*_no_path_reason(sim, target, first.grid, first.start, rings), "no-path")




class _Tier:
    """One grid the planner tries: its inflation and cell, and where the robot starts on it (the
    nearest free cell within `reach` when it stands inside the margin; None: none there)."""

    def __init__(self, sim: Sim, skip: tuple[str, ...], here: tuple[float, float], inflate: float,
                 cell: float, reach: float) -> None:
        self.grid_of = lambda s: sim.grid(s, inflate=inflate, cell=cell)
        # on the tight grid, what the stowed pads would meet where the robot faces (raw, no
        # margin), built without the same bodies as the grid it checks spots of
        self.tall_of = ((lambda s: sim.grid(s, inflate=0.0, cell=cell, above=HAND_LOW))
                        if inflate < INFLATE else (lambda s: None))
        self.grid = self.grid_of(skip)
        self.here = here
        self.start = here if self.grid.free(*here) else self.grid.nearest_free(*here, reach)
        self.tall = self.tall_of(skip)


def _ending(tier: _Tier, best: list[tuple[float, float]], target: Target) -> tuple[list, float]:
    """The path from where the robot stands, and the heading at its end: toward the target, or
    (a room) the way it drove in."""
    path = best if tier.start == tier.here else [tier.here, *best]
    end = path[-1]
    tx, ty = target.point[0], target.point[1]
    if target.rect is not None:
        tx, ty = top_spot(target.rect, *end)
    start = best[0]
    yaw = math.atan2(ty - end[1], tx - end[0]) if target.standoff > 0 else math.atan2(
        end[1] - start[1], end[0] - start[0])
    return path, yaw


Rings = list[list[tuple[float, float]]]


def _turn_to_robot(sim: Sim, target: Target, grid: Grid,
                   start: tuple[float, float]) -> tuple[list | None, Target]:
    """A person whose hand can be reached from no free spot (they face a wall or the bed) turns
    toward the robot, as someone about to be handed a thing or led would: the headings nearest
    the one facing the robot first; the first with a reachable spot by the hand is taken (the
    person turns then). (None, target) when no heading serves."""
    pid = target.id
    px, py = sim.person_xy(pid)
    hx, hy = PERSON_HAND[0], PERSON_HAND[2]
    toward = math.atan2(start[1] - py, start[0] - px)
    for k in sorted(range(-6, 7), key=abs):
        yaw = toward + k * math.pi / 6
        turned = replace(target, point=(px + hx * math.cos(yaw), py + hx * math.sin(yaw), hy))
        best, _ = _search(sim, turned, grid, start)
        if best is not None:
            mocap = sim.model.body(f"person_{pid}").mocapid[0]
            sim.data.mocap_quat[mocap] = (math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2))
            mujoco.mj_forward(sim.model, sim.data)
            return best, turned
    return None, target


def _search(sim: Sim, target: Target, grid: Grid, start: tuple[float, float],
            close_in: bool = True, phase: str = "all", tall: Grid | None = None) -> tuple[list | None, Rings]:
    """The path on `grid` to the first ring of spots (of `phase`, _rings) with a reachable one
    (or, for an object deep on a table, a straight move in, unless not `close_in`), and the
    rings. Only spots connected to the start are searched for: A* finds one, and a ring with
    none costs no search."""
    rings = _rings(sim, target, grid, start, phase)
    reach = reachable(grid, start)
    best = None
    for goals in rings:
        goals = [g for g in goals if reach[grid.cell_of(*g)]
                 and (tall is None or target.standoff <= 0 or _pads_clear(tall, g, target))]
        best = astar(grid, start, goals[:32 if target.spots else 12]) if goals else None
        if best is not None:
            break
    if best is None and close_in and target.kind == "object":
        best = _close_in(sim, target, grid, start, reach)
    return best, rings


PADS_AHEAD = (0.12, 0.2, 0.26, 0.32)  # m ahead of the base centre the stowed pads' tips reach
# (0.30 m) and a margin, checked along the way the robot faces at a spot


def _pads_clear(tall: Grid, spot: tuple[float, float], target: Target) -> bool:
    """Whether the stowed pads, the robot at `spot` facing where it acts on the target, stay
    clear of everything above HAND_LOW (a table's side 0.28 m ahead is not)."""
    tx, ty = target.point[0], target.point[1]
    if target.rect is not None:
        tx, ty = top_spot(target.rect, *spot)
    yaw = math.atan2(ty - spot[1], tx - spot[0])
    c, s = math.cos(yaw), math.sin(yaw)
    return all(tall.free(spot[0] + d * c, spot[1] + d * s) for d in PADS_AHEAD)


def _rings(sim: Sim, target: Target, grid: Grid, start: tuple[float, float],
           phase: str = "all") -> Rings:
    """Where to stand for the target, as rings of free spots tried in order. For a box, the
    spots the gripper can take it from (phase "fit"), then the others, which may still serve a
    push ("rest"); "all": both. Any other target has only the first."""
    box = target.kind == "object" and sim.objects[target.id].shape == "box"
    if phase == "rest" and not box:
        return []
    tx, ty = target.point[0], target.point[1]
    if target.spots:  # a door: the first ring with a reachable free spot
        return [[g for g in ring if grid.free(*g)] for ring in target.spots]
    if target.approach is not None:
        ax, ay = target.approach
        goal = (ax, ay) if grid.free(ax, ay) else grid.nearest_free(ax, ay, 0.3)
        return [[goal] if goal else []]
    if target.rect is not None:  # furniture: stand off a spot near its edge, any side
        return [sorted((g for g in stand_spots(target.rect, target.standoff)
                        if grid.free(*g) and top_clear(sim, target, top_spot(target.rect, *g))
                        and not wall_between(sim, g, top_spot(target.rect, *g))),
                       key=lambda g: math.hypot(g[0] - start[0], g[1] - start[1]))]
    if target.standoff <= 0:  # a room: its centre, else the nearest spot the robot can get to
        reach = reachable(grid, start)  # not a pocket walled off by furniture and people
        within = reach if reach.any() else None
        ok = grid.free(tx, ty) and (within is None or within[grid.cell_of(tx, ty)])
        goal = (tx, ty) if ok else grid.nearest_free(tx, ty, 1.5, within)
        return [[goal] if goal else []]
    rings = [sorted((g for g in ((tx + r * math.cos(a), ty + r * math.sin(a))
                                 for a in np.linspace(0, 2 * math.pi, RING_SPOTS, endpoint=False))
                     if grid.free(*g) and not wall_between(sim, g, (tx, ty))),
                    key=lambda g: math.hypot(g[0] - start[0], g[1] - start[1]))
             for r in standoffs(target)]  # the nearest ring with a reachable free spot on any side
    if box:
        fit = [_fitting(sim, target.id, (tx, ty), r) for r in rings]
        return fit if phase == "fit" else rings if phase == "rest" else fit + rings
    return rings


CLOSE_IN = 0.28  # m: the base's radius and 3 cm, how near furniture a last straight move may go
CLOSE_IN_RUN = 0.35  # m: the longest such move
# m: how far the object may be after it; the arm reaches ~0.87 m at table heights (sim/arm.py),
# and a slow straight move ends nearer its goal than a navigation (GRASP_REACH keeps 0.1 m)
CLOSE_REACH = 0.84


def _close_in(sim: Sim, target: Target, grid: Grid, start: tuple[float, float],
              reach: np.ndarray) -> list | None:
    """An object deep on a table (its grasp ring lies inside the planner's margin round the
    table, on every side): a path to a free spot on the planner's grid, then a short straight
    move in toward the object, on the grid of the base's own size, to a spot within reach.
    Tried on the side the path reaches first; None when no side serves."""
    tight = sim.grid((target.id,), inflate=CLOSE_IN)
    tx, ty = target.point[0], target.point[1]
    pairs: dict[tuple[float, float], tuple[float, float]] = {}
    for a in np.linspace(0, 2 * math.pi, 32, endpoint=False):
        ux, uy = math.cos(a), math.sin(a)
        near = next(((tx + r * ux, ty + r * uy)
                     for r in np.arange(target.standoff, CLOSE_REACH + 1e-9, 0.03)
                     if tight.free(tx + r * ux, ty + r * uy)), None)
        if near is None or wall_between(sim, near, (tx, ty)):  # not through the next room's wall
            continue
        r0 = math.hypot(near[0] - tx, near[1] - ty)
        out = next(((tx + (r0 + d) * ux, ty + (r0 + d) * uy)
                    for d in np.arange(0.05, CLOSE_IN_RUN + 1e-9, 0.05)
                    if grid.free(tx + (r0 + d) * ux, ty + (r0 + d) * uy)), None)
        if out is not None and reach[grid.cell_of(*out)] and line_free(tight, out, near):
            pairs[out] = near
    if not pairs:
        return None
    path = astar(grid, start, list(pairs))
    return None if path is None else [*path, pairs[path[-1]]]


_WALLS: dict[tuple[int, int, float], np.ndarray] = {}  # one model's wall rects


def wall_between(sim: Sim, a: tuple[float, float], b: tuple[float, float]) -> bool:
    """Whether a wall stands between two floor points (a spot behind a shelf's wall, in the
    next room, is no spot to reach the shelf from)."""
    m = sim.model
    key = (id(m), m.ngeom, float(m.geom_size.sum()))  # an id alone may be a freed model's
    walls = _WALLS.get(key)
    if walls is None:
        ids = [g for g in range(m.ngeom) if (mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) or "")
               .startswith("wall_")]
        walls = np.array([[*(sim.data.geom_xpos[g][:2] - m.geom_size[g][:2]),
                           *(sim.data.geom_xpos[g][:2] + m.geom_size[g][:2])] for g in ids]).reshape(-1, 4)
        _WALLS.clear()
        _WALLS[key] = walls
    t = np.linspace(0.0, 1.0, max(2, int(math.dist(a, b) / 0.02) + 1))[:, None]
    pts = np.asarray(a) + t * (np.asarray(b) - np.asarray(a))
    inside = ((pts[:, None, 0] >= walls[None, :, 0]) & (pts[:, None, 0] <= walls[None, :, 2])
              & (pts[:, None, 1] >= walls[None, :, 1]) & (pts[:, None, 1] <= walls[None, :, 3]))
    return bool(inside.any())


def top_clear(sim: Sim, target: Target, spot: tuple[float, float]) -> bool:
    """Whether the held object can be put down at `spot` on the target's top: nothing else
    stands there (a book on the shelf is not put down upon). True when nothing is held."""
    held = sim.arm.holding
    if not held:
        return True

    def radius(obj: str) -> float:
        o = sim.objects[obj]
        return o.size[0] if o.shape != "box" else max(o.size[:2])

    for other in sim.objects:
        if other in (held, *sim.missing):
            continue
        p = sim.obj_pos(other)
        if abs(p[2] - sim.objects[other].half_height - target.point[2]) < 0.03 and math.hypot(
                p[0] - spot[0], p[1] - spot[1]) < radius(held) + radius(other) + 0.04:
            return False
    return True


def _no_path_reason(sim: Sim, target: Target, grid: Grid, start: tuple[float, float],
                    rings: list[list[tuple[float, float]]]) -> tuple[str]:
    """Why the planner found no way: an open doorway something fills (a closed door fills its
    own: that is not "blocked"), or something not in the house's map (not furniture, not a
    wall) with no way round it, or just no way."""
    skip = (target.id,) if target.kind == "object" else ()
    tight = sim.grid(skip, inflate=TIGHT_INFLATE, cell=TIGHT_CELL)  # the grid the base squeezes by
    at = {d.id: d.at for d in sim.world.doors if abs(sim.q(f"door_{d.id}")) > 0.5}  # the open doors
    here = reachable(tight, start) if tight.free(*start) else None
    near = tight.nearest_free(target.point[0], target.point[1], 0.6)  # a room's centre, say
    goals = [g for ring in rings for g in ring if tight.free(*g)] + ([near] if near else [])
    shut = [d for d, xy in at.items() if not grid.free(*xy) and not tight.free(*xy)
            and _cuts_off(sim, d, tight, here, goals)]

    def by(door: str) -> str:  # another door's open panel standing in front of this doorway
        panel = next((e for e in at if e != door and sim.grid(
            (*skip, f"door_{e}"), inflate=TIGHT_INFLATE, cell=TIGHT_CELL).free(*at[door])), None)
        return f" by the {panel} door's open panel" if panel else ""

    if shut:
        which = " and the ".join(f"{d} doorway is blocked{by(d)}" for d in shut)
        return (f"no path to {target.id}: the {which} and the house has no other way",)
    clear = sim.grid((*skip, "fault_obstacle"))  # the map without what is not furniture or wall
    if any(astar(clear, start, [g for g in goals if clear.free(*g)][:12]) for goals in rings if goals):
        return (f"no path to {target.id}: something in the way, and no way round it",)
    return (f"no path to {target.id}",)


def _cuts_off(sim: Sim, door: str, tight: Grid, here: np.ndarray | None,
              goals: list[tuple[float, float]]) -> bool:
    """Whether the blocked doorway stands between the robot and the target: the floor on one
    side of it is the robot's, the floor on the other side reaches a spot by the target (no free
    spot by the target at all: not the doorway's doing)."""
    from sim.house import _on_horizontal_wall

    if here is None or not goals:
        return False
    d = next(d for d in sim.world.doors if d.id == door)
    nx, ny = (0.0, 1.0) if _on_horizontal_wall(d, sim.world) else (1.0, 0.0)
    sides = [tight.nearest_free(d.at[0] + k * nx * 0.45, d.at[1] + k * ny * 0.45, radius=0.3)
             for k in (-1, 1)]
    mine = [p is not None and bool(here[tight.cell_of(*p)]) for p in sides]
    for p, reached in zip(sides, mine, strict=True):
        if p is not None and not reached and any(mine):
            beyond = reachable(tight, p)
            if any(beyond[tight.cell_of(*g)] for g in goals):
                return True
    return False


def _fitting(sim: Sim, obj: str, at: tuple[float, float],
             spots: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """The spots from which the arm can take a box (a book seen from its spine's end, or near
    enough to take it from above): tried before the others, which may still serve a push."""
    return [g for g in spots if box_graspable_from(sim, obj, at, g)]


STANDOFF_STEP = 0.03  # m between rings, and RING_SPOTS spots on each (5.6 deg apart): a narrow
RING_SPOTS = 64  # free patch by a washbasin between a shower and a wall is not stepped over


def standoffs(target: Target) -> list[float]:
    """Rings to stand on, nearest first: an object deep on a table (its inflated footprint
    covers the grasp ring) is approached from farther out, but never beyond the arm's reach."""
    out = [target.standoff]
    while out[-1] + STANDOFF_STEP <= target.reach + 1e-9:
        out.append(out[-1] + STANDOFF_STEP)
    return out
