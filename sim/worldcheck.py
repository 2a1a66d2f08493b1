"""`idro worlds validate`: a world file's value checks (sim/worldspec.py) and its layout checks,
each problem one `file:line: key: what is wrong; what to change` line.

The layout checks: rooms that overlap, a door not on the wall its two rooms share, furniture
that overlaps or leaves its room, an object in mid-air, inside furniture or off its top, a
person or a thing where a door swings, and a room the robot's base cannot reach through the
doorways from where it starts.
"""
from __future__ import annotations

import math
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from engine.errors import IdroError
from sim import world as world_mod
from sim.world import Door, World
from sim.worldspec import ENTRY_KEYS, Problem, WorldError, collect

BASE_RADIUS = 0.27  # the robot's base (0.25 m) and a little clearance: the footprint checks
PERSON_RADIUS = 0.2
TOL = 0.02  # metres: what counts as touching, standing on, or on a wall
SWING = 1.75  # radians a door's panel turns either way (sim/house.py's hinge range)


@dataclass(frozen=True)
class Report:
    path: str
    world: World | None
    lines: tuple[str, ...]  # one per problem: "file:line: key: message"

    @property
    def ok(self) -> bool:
        return not self.lines

    def summary(self) -> str:
        w = self.world
        if w is None:
            return f"{self.path}: not valid"
        people = ", ".join(f"{p.id} ({p.room})" for p in w.people) or "nobody at home"
        return (f"{self.path}: valid: {len(w.rooms)} rooms ({', '.join(r.name for r in w.rooms)}), "
                f"{len(w.doors)} doors, {len(w.furniture)} furniture, {len(w.places)} places, "
                f"{len(w.objects)} objects; people: {people}")


def validate(path: str | Path) -> Report:
    """Every problem of one world file (a path, or a shipped world's name)."""
    try:
        file = world_mod.world_file(path)
        raw, name = world_mod.resolve(file)
        chain = _chain(file)
    except IdroError as exc:
        return Report(str(path), None, (str(exc),))
    world, problems = collect(raw, name)
    if world is not None:  # the entries whose values are right: their layout too
        problems = [*problems, *layout(world, reach=not problems)]
    lines = tuple(f"{where}: {p.key + ': ' if p.path else ''}{p.message}"
                  for p, where in ((p, _where(p, chain)) for p in problems))
    return Report(str(path), None if lines else world, lines)


def layout(world: World, *, reach: bool = True) -> list[Problem]:
    """The layout problems of a world (reach: whether each room is reachable, which a door
    left out for a bad value would falsify)."""
    walls = [*_rooms(world), *_doors(world)]  # a door off its wall would make a room unreachable
    return [*walls, *_furniture(world), *_things(world), *_objects(world), *_people(world),
            *_swings(world), *(_reach(world) if reach and not walls else ())]


# ---- layout -------------------------------------------------------------------------------

Rect = tuple[float, float, float, float]


def _overlap(a: Rect, b: Rect, tol: float = TOL) -> bool:
    return min(a[2], b[2]) - max(a[0], b[0]) > tol and min(a[3], b[3]) - max(a[1], b[1]) > tol


def _inside(inner: Rect, outer: Rect, tol: float = TOL) -> bool:
    return (inner[0] >= outer[0] - tol and inner[1] >= outer[1] - tol
            and inner[2] <= outer[2] + tol and inner[3] <= outer[3] + tol)


def _box(x: float, y: float, r: float) -> Rect:
    return (x - r, y - r, x + r, y + r)


def _fmt(values: tuple[float, ...]) -> str:
    return "[" + ", ".join(f"{v:g}" for v in values) + "]"


def _rooms(world: World) -> Iterator[Problem]:
    for i, a in enumerate(world.rooms):
        for b in world.rooms[i + 1:]:
            if _overlap(a.rect, b.rect):
                yield Problem(("rooms", b.name, "rect"), f"overlaps the room {a.name} {_fmt(a.rect)}; "
                              "rooms meet at walls: make their rects share an edge")


def shared_wall(world: World, door: Door) -> tuple[str, float, float, float] | None:
    """The wall the door's two rooms share: ("x" or "y", the line's coordinate, from, to)."""
    a, b = (next(r for r in world.rooms if r.name == n).rect for n in door.rooms)
    for axis, (a_lo, a_hi, b_lo, b_hi), (s_lo, s_hi) in (
            ("x", (a[0], a[2], b[0], b[2]), (max(a[1], b[1]), min(a[3], b[3]))),
            ("y", (a[1], a[3], b[1], b[3]), (max(a[0], b[0]), min(a[2], b[2])))):
        for line, other in ((a_hi, b_lo), (a_lo, b_hi)):
            if abs(line - other) <= TOL and s_hi - s_lo > TOL:
                return (axis, line, s_lo, s_hi)
    return None


def _doors(world: World) -> Iterator[Problem]:
    for d in world.doors:
        wall = shared_wall(world, d)
        a, b = d.rooms
        if wall is None:
            yield Problem(("doors", d.id, "between"), f"the rooms {a} and {b} share no wall; a door "
                          "joins two rooms whose rects touch along an edge")
            continue
        axis, line, lo, hi = wall
        along, across = (d.at[1], d.at[0]) if axis == "x" else (d.at[0], d.at[1])
        mid = (lo + hi) / 2
        example = _fmt((line, mid) if axis == "x" else (mid, line))
        if abs(across - line) > TOL:
            yield Problem(("doors", d.id, "at"), f"{_fmt(d.at)} is not on the wall {a} and {b} share "
                          f"({axis} = {line:g}, from {lo:g} to {hi:g}); move it there, e.g. at: {example}")
        elif along - d.width / 2 < lo - TOL or along + d.width / 2 > hi + TOL:
            yield Problem(("doors", d.id, "at"), f"a {d.width:g} m doorway at {_fmt(d.at)} runs past the "
                          f"end of the shared wall (from {lo:g} to {hi:g}); move it along the wall "
                          "or make it narrower")
    from sim.planning import DOORWAY_MIN

    for d in world.doors:
        if d.width < DOORWAY_MIN - 1e-9:
            yield Problem(("doors", d.id, "width"), f"the {d.id} doorway, {d.width:g} m wide, is too narrow "
                          f"for the robot: its 0.5 m base needs a doorway of at least {DOORWAY_MIN:g} m "
                          f"(its clearance each side and the open panel); widen it to {DOORWAY_MIN:g} m "
                          "or more")
    for i, d in enumerate(world.doors):
        for e in world.doors[i + 1:]:
            if shared_wall(world, e) and math.dist(d.at, e.at) < (d.width + e.width) / 2 + 0.2 \
                    and (abs(d.at[0] - e.at[0]) < TOL or abs(d.at[1] - e.at[1]) < TOL):
                yield Problem(("doors", e.id, "at"), f"overlaps the door {d.id}; keep doorways apart")


def _furniture(world: World) -> Iterator[Problem]:
    rooms = {r.name: r for r in world.rooms}
    for i, f in enumerate(world.furniture):
        if not _inside(f.rect, rooms[f.room].rect):
            yield Problem(("furniture", f.id, "rect"), f"{_fmt(f.rect)} reaches outside its room "
                          f"{f.room} {_fmt(rooms[f.room].rect)}; move it into the room")
        for g in world.furniture[:i]:
            if _overlap(f.rect, g.rect):
                yield Problem(("furniture", f.id, "rect"), f"overlaps the {g.id} {_fmt(g.rect)}; "
                              "move one of them (pieces may touch, not overlap)")


def _place_rect(p: world_mod.Place) -> Rect:
    (x, y), (sx, sy, _) = p.position, p.size
    return (x - sx / 2, y - sy / 2, x + sx / 2, y + sy / 2)


def _things(world: World) -> Iterator[Problem]:
    rooms = {r.name: r for r in world.rooms}
    for p in world.places:
        rect = _place_rect(p)
        if not _inside(rect, rooms[p.room].rect):
            yield Problem(("places", p.id, "position"), f"{_fmt(p.position)} is not inside its room "
                          f"{p.room} {_fmt(rooms[p.room].rect)}; move it into the room")
        for f in world.furniture:
            if _overlap(rect, f.rect):
                yield Problem(("places", p.id, "position"), f"stands inside the {f.id}; move it "
                              "to free floor")
    for n, b in enumerate(world.blocked):
        if world.room_at((b[0] + b[2]) / 2, (b[1] + b[3]) / 2) == "outside":
            yield Problem(("blocked", n), f"{_fmt(b)} is outside every room; remove it or move it in")


def _objects(world: World) -> Iterator[Problem]:
    tops = {f.id: f for f in world.furniture}
    for i, o in enumerate(world.objects):
        x, y, z = o.position
        path = ("objects", o.id, "position")
        room = world.room_at(x, y)
        if room == "outside":
            yield Problem(path, f"{_fmt(o.position[:2])} is outside every room; move it into one")
            continue
        foot = _box(x, y, o.radius)
        if o.on:
            if not _inside(foot, tops[o.on].rect, tol=0.0):
                yield Problem(path, f"{_fmt((x, y))} is off the top of the {o.on} {_fmt(tops[o.on].rect)} "
                              "(or hangs over its edge); give an [x, y] well inside that rect")
        else:
            yield from _support(world, o, foot)
        for other in world.objects[:i]:
            if math.dist((x, y), other.position[:2]) < o.radius + other.radius - 0.005 \
                    and abs(z - other.position[2]) < o.half_height + other.half_height:
                yield Problem(path, f"overlaps the object {other.id}; move one of them apart")


def _support(world: World, o: world_mod.Obj, foot: Rect) -> Iterator[Problem]:
    """An object placed by position: on the floor, or at the height of the furniture under it."""
    x, y, z = o.position
    path = ("objects", o.id, "position")
    bottom = z - o.half_height
    under = next((f for f in world.furniture if _overlap(foot, f.rect, tol=0.0)), None)
    if under is not None:
        if bottom < under.height - TOL:
            yield Problem(path, f"is inside the {under.id} (its bottom is {bottom:.2f} m up, the top "
                          f"is at {under.height:g} m); write `on: {under.id}` instead of a position height")
        elif bottom > under.height + TOL:
            yield Problem(path, f"floats in mid-air {bottom - under.height:.2f} m above the {under.id}; "
                          f"write `on: {under.id}` with [x, y] only")
        return
    for n, b in enumerate(world.blocked):
        if _overlap(foot, b, tol=0.0):
            yield Problem(path, f"is inside the obstacle blocked[{n}]; move it")
            return
    if bottom > TOL:
        yield Problem(path, f"floats in mid-air: its bottom is {bottom:.2f} m above the floor; give "
                      "[x, y] only (it stands on the floor) or put it `on:` a piece of furniture")
    elif bottom < -TOL:
        yield Problem(path, f"sinks {-bottom:.2f} m into the floor; give [x, y] only")


def _people(world: World) -> Iterator[Problem]:
    for p in world.people:
        path = ("people", p.id, "position")
        here = world.room_at(*p.position)
        if here != p.room:
            yield Problem(path, f"{_fmt(p.position)} is in {here}, not in the {p.room}; move them "
                          "or change `room:`")
        yield from _clear(world, _box(*p.position, PERSON_RADIUS), path, "stands")
    x, y, _ = world.robot
    if world.room_at(x, y) == "outside":
        yield Problem(("robot", "position"), f"{_fmt((x, y))} is outside every room; start the robot "
                      "in a room")
    else:
        yield from _clear(world, _box(x, y, BASE_RADIUS - 0.02), ("robot", "position"),
                          "starts (its base is 0.5 m across)")
        for p in world.people:
            if math.dist((x, y), p.position) < BASE_RADIUS + PERSON_RADIUS:
                yield Problem(("robot", "position"), f"starts on top of {p.id}; move it at least "
                              "0.5 m away")


def _clear(world: World, foot: Rect, path: tuple, verb: str) -> Iterator[Problem]:
    for f in world.furniture:
        if _overlap(foot, f.rect, tol=0.0):
            yield Problem(path, f"{verb} inside the {f.id} {_fmt(f.rect)}; move to free floor")
    for pl in world.places:
        if _overlap(foot, _place_rect(pl), tol=0.0):
            yield Problem(path, f"{verb} inside the {pl.id}; move to free floor")
    for n, b in enumerate(world.blocked):
        if _overlap(foot, b, tol=0.0):
            yield Problem(path, f"{verb} inside the obstacle blocked[{n}]; move to free floor")


def in_swing(door: Door, world: World, x: float, y: float, margin: float = 0.05) -> bool:
    """(x, y) lies where the door's panel sweeps, opening either way."""
    from sim.house import door_geometry

    g = door_geometry(door, world)
    dx, dy = x - g["hx"], y - g["hy"]
    r = math.hypot(dx, dy)
    if r > g["length"] + margin:
        return False
    angle = math.remainder(math.atan2(dy, dx) - g["yaw"], 2 * math.pi)  # 0 along the closed panel
    return abs(angle) <= SWING + margin / max(r, 0.1)


def _corners(rect: Rect) -> list[tuple[float, float]]:
    x0, y0, x1, y1 = rect
    return [(x0, y0), (x1, y0), (x0, y1), (x1, y1), ((x0 + x1) / 2, (y0 + y1) / 2),
            ((x0 + x1) / 2, y0), ((x0 + x1) / 2, y1), (x0, (y0 + y1) / 2), (x1, (y0 + y1) / 2)]


def _swings(world: World) -> Iterator[Problem]:
    doors = [d for d in world.doors if shared_wall(world, d) is not None]
    things: list[tuple[tuple, str, Rect]] = [
        *((("furniture", f.id, "rect"), f"the {f.id}", f.rect) for f in world.furniture),
        *((("places", p.id, "position"), f"the {p.id}", _place_rect(p)) for p in world.places),
        *((("objects", o.id, "position"), f"the {o.id}", _box(*o.position[:2], o.radius))
          for o in world.objects),
        *((("people", p.id, "position"), p.id, _box(*p.position, PERSON_RADIUS)) for p in world.people)]
    for path, what, rect in things:
        for d in doors:
            if any(in_swing(d, world, *pt) for pt in _corners(rect)):
                verb = "stands" if path[0] == "people" else "is"
                yield Problem(path, f"{what} {verb} where the {d.id} door swings (within "
                              f"{d.width - 0.06:.2f} m of its hinge, on either side); move "
                              f"{'them' if path[0] == 'people' else 'it'} clear of the doorway")
                break


def _reach(world: World) -> Iterator[Problem]:
    """Each room has floor the robot's base reaches from its start, through the doorways: on the
    planner's tight grid (sim/planning.py TIGHT_INFLATE, TIGHT_CELL: the clearance the base
    needs, the last grid the planner tries), with each open door's panel where it stands (square
    to its wall, in the room it swings into: sim/house.py panel_rect), as the planner sees them.
    People keep the comfortable INFLATE margin there too, as on the planner's grids."""
    from sim.house import _walls, bounds, door_geometry, panel_rect
    from sim.planning import INFLATE, TIGHT_CELL, TIGHT_INFLATE, Grid, reachable

    panels = {d.id: panel_rect(d, world, door_geometry(d, world)["sign"] * math.pi / 2)
              for d in world.doors if d.open and shared_wall(world, d) is not None}

    def grid_without(gone: str | None, flipped: bool = False) -> Grid:
        grid = Grid(bounds(world), cell=TIGHT_CELL)
        for cx, cy, hx, hy in _walls(world):
            grid.mark_box(cx - hx, cy - hy, cx + hx, cy + hy, TIGHT_INFLATE)
        moved = {d.id: panel_rect(d, world, -door_geometry(d, world)["sign"] * math.pi / 2)
                 for d in world.doors if d.id == gone and flipped}
        for rect in [*(f.rect for f in world.furniture), *(_place_rect(p) for p in world.places),
                     *world.blocked, *(r for d, r in panels.items() if d != gone), *moved.values()]:
            grid.mark_box(*rect, TIGHT_INFLATE)
        for p in world.people:
            grid.mark_box(*_box(*p.position, PERSON_RADIUS), INFLATE)
        return grid

    grid = grid_without(None)
    rx, ry, _ = world.robot
    start = grid.nearest_free(rx, ry, radius=0.6)  # the planner, too, starts from the free cell nearest
    if start is None:
        yield Problem(("robot", "position"), "the robot starts boxed in (no free floor within 0.6 m); "
                      "start it in the open, away from walls and furniture")
        return
    reach = reachable(grid, start)

    def reached(reach, room) -> bool:
        i0, j0 = grid.cell_of(room.rect[0], room.rect[1])
        i1, j1 = grid.cell_of(room.rect[2], room.rect[3])
        return bool(reach[max(i0, 0):i1 + 1, max(j0, 0):j1 + 1].any())

    for room in world.rooms:
        if reached(reach, room):
            continue
        culprits = [d for d in world.doors
                    if d.id in panels and reached(reachable(grid_without(d.id), start), room)]
        if any(reached(reachable(grid_without(d.id, flipped=True), start), room) for d in culprits):
            continue  # the robot swings that panel into its other room on its way (sim/door_aside.py)
        culprit = culprits[0] if culprits else None
        if culprit is not None:
            into, other = culprit.rooms[1], culprit.rooms[0]
            yield Problem(("doors", culprit.id, "between"),
                          f"open, the {culprit.id} door's panel stands in the {into}, square to its "
                          f"wall, and closes off the way to the {room.name} (the robot's base needs "
                          f"{2 * TIGHT_INFLATE:g} m of floor past it); let it swing into the {other} "
                          f"instead (between: [{into}, {other}]) or move it along its wall")
            continue
        doors = [d.id for d in world.doors if room.name in d.rooms]
        how = (f"widen its door{'s' if len(doors) > 1 else ''} ({', '.join(doors)}) or clear the floor "
               "in front" if doors else "add a door to a room the robot reaches")
        yield Problem(("rooms", room.name), "the robot cannot reach this room from where it starts "
                      f"(its base is 0.5 m across and keeps {TIGHT_INFLATE:g} m from walls, furniture and "
                      f"open door panels): {how}")


# ---- lines --------------------------------------------------------------------------------


def _chain(file: Path) -> list[tuple[Path, yaml.Node | None]]:
    """The file and the files its `base:` names, each with its composed YAML (for line marks)."""
    out: list[tuple[Path, yaml.Node | None]] = []
    here: Path | None = file
    while here is not None and len(out) < 6:
        try:
            node = yaml.compose(here.read_text(encoding="utf-8"), Loader=yaml.SafeLoader)
        except (OSError, UnicodeDecodeError, yaml.YAMLError):
            node = None
        out.append((here, node))
        base = _value(node, "base")
        here = (world_mod.world_file(base.value, here.parent)
                if isinstance(base, yaml.ScalarNode) and base.value else None)
    return out


def _value(node: yaml.Node | None, key: str) -> yaml.Node | None:
    if isinstance(node, yaml.MappingNode):
        for k, v in node.value:
            if getattr(k, "value", None) == key or (key == "on" and k.tag.endswith("bool")
                                                     and k.value in ("on", "On", "ON")):
                return v
    return None


def line_of(root: yaml.Node | None, path: tuple) -> int | None:
    """The line a key path points at in a composed document (None when the file lacks it)."""
    node = root
    if node is None or not path:
        return None
    for n, part in enumerate(path):
        child: yaml.Node | None = None
        if isinstance(node, yaml.SequenceNode):
            if isinstance(part, int) and part < len(node.value):
                child = node.value[part]
            else:
                child = next((item for item in node.value if getattr(_value(item, "id"), "value", None)
                              == part), None)
        elif isinstance(node, yaml.MappingNode):
            child = _value(node, str(part))
            if child is None and n > 0:  # an unknown key or a missing one: the entry's own line
                key = next((k for k, _ in node.value if getattr(k, "value", None) == str(part)), None)
                return (key or node).start_mark.line + 1
        if child is None:
            return None if n == 0 or (n == 1 and path[0] in ENTRY_KEYS) else node.start_mark.line + 1
        node = child
    return node.start_mark.line + 1


def _where(problem: Problem, chain: list[tuple[Path, yaml.Node | None]]) -> str:
    for path, node in chain:
        line = line_of(node, problem.path)
        if line is not None:
            return f"{path}:{line}"
    return f"{chain[0][0]}:1"


def load_checked(world: str | Path | Mapping[str, Any], scenario: str | None = None) -> World:
    """`sim.world.load`, its first problem said at its line: in the world file, or in the
    scenario file whose `world:` mapping holds the wrong value."""
    try:
        return world_mod.load(world)
    except WorldError as exc:
        problem = exc.problems[0]
        if isinstance(world, Mapping):
            where = None
            if scenario:
                try:
                    root = yaml.compose(Path(scenario).read_text(encoding="utf-8"), Loader=yaml.SafeLoader)
                except (OSError, UnicodeDecodeError, yaml.YAMLError):
                    root = None
                line = line_of(_value(root, "world"), problem.path)
                where = f"{scenario}:{line}" if line else scenario
            base = world.get("base")
            if where is None and isinstance(base, str):
                where = _where(problem, _chain(world_mod.world_file(base)))
            raise IdroError(f"world: {problem.line()}", where=where) from None
        where = _where(problem, _chain(world_mod.world_file(world)))
        raise IdroError(problem.line(), where=where) from None
