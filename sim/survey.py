"""Which surfaces of a room the head camera has in view, and where to look from to see the rest.

A room's surfaces are the tops of its furniture and its free floor, each sampled as points just
above it (where a flat object's centre would be). A point is in view from an eye point when it is
within range and within the camera's vertical view and the first thing a ray to it meets lies
beyond it; a surface has been seen when nearly all its points have been in view, from one spot
or several (a person at the desk hides part of it from the door). The search
(sim/perception.py search_room) drives to the reachable spot that brings the most of what is
not seen yet into view, until every surface has been.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from sim.core import Sim
from sim.planning import reachable

SAMPLE_STEP = 0.2  # m between the points sampled on a furniture top
FLOOR_STEP = 0.4  # ... and on the free floor
EDGE_INSET = 0.04  # m inside a top's edge: an object against a wall or in a corner is there
ABOVE = 0.012  # m above a surface: the centre of a 2.5 cm-high object lying on it
SEEN_SHARE = 0.6  # a surface is in view when this share of its points is
FLOOR = "floor"
LOOK_DOWN = math.radians(44)  # the head camera's view reaches this far below level (tilt + fovy/2)
VANTAGE_STEP = 0.4  # m between the spots considered for looking from
# mj_ray geom groups: 0 world/objects, 1 robot (excluded), 2 floors and decorations
RAY_GROUPS = np.array([1, 0, 1, 0, 0, 0], dtype=np.uint8)


@dataclass(frozen=True)
class Surface:
    id: str  # a furniture id, or FLOOR
    points: np.ndarray  # (n, 3)


def _lattice(rect: tuple[float, float, float, float], step: float, inset: float) -> list[tuple[float, float]]:
    x0, y0, x1, y1 = rect
    x0, y0, x1, y1 = x0 + inset, y0 + inset, x1 - inset, y1 - inset
    if x0 > x1 or y0 > y1:
        return [((rect[0] + rect[2]) / 2, (rect[1] + rect[3]) / 2)]
    nx, ny = max(1, math.ceil((x1 - x0) / step)), max(1, math.ceil((y1 - y0) / step))
    return [(x0 + (x1 - x0) * i / nx, y0 + (y1 - y0) * j / ny) for i in range(nx + 1) for j in range(ny + 1)]


def surfaces(sim: Sim, room: str) -> list[Surface]:
    """The room's furniture tops below the camera and its free floor, as sampled points."""
    out = []
    pieces = [f for f in sim.world.furniture if f.room == room]
    eye = float(sim.data.cam("head_cam").xpos[2])
    for f in pieces:
        if f.height > eye - 0.1:  # a top at or above the camera (a fridge's) is never in view
            continue
        pts = [(x, y, f.height + ABOVE) for x, y in _lattice(f.rect, SAMPLE_STEP, EDGE_INSET)]
        out.append(Surface(f.id, np.array(pts)))
    r = next(r for r in sim.world.rooms if r.name == room)

    def under(x: float, y: float) -> bool:
        return any(f.rect[0] - 0.05 <= x <= f.rect[2] + 0.05 and f.rect[1] - 0.05 <= y <= f.rect[3] + 0.05
                   for f in pieces)

    floor = [(x, y, ABOVE) for x, y in _lattice(r.rect, FLOOR_STEP, 0.15) if not under(x, y)]
    if floor:
        out.append(Surface(FLOOR, np.array(floor)))
    return out


def eye_at(sim: Sim, x: float, y: float) -> np.ndarray:
    """The head camera's position with the base at (x, y) (it sits near the base's axis)."""
    return np.array([x, y, float(sim.data.cam("head_cam").xpos[2])])


def points_in_view(sim: Sim, eye: np.ndarray, surface: Surface, max_range: float,
                   among: np.ndarray | None = None) -> np.ndarray:
    """Which of the surface's points are seen from `eye`, turning round as needed (only `among`'s
    are cast for; the others count as not seen)."""
    vec = surface.points - eye
    dist = np.linalg.norm(vec, axis=1)
    horizontal = np.hypot(vec[:, 0], vec[:, 1])
    ok = (horizontal <= max_range) & (np.arctan2(-vec[:, 2], np.maximum(horizontal, 1e-6)) <= LOOK_DOWN)
    if among is not None:
        ok &= among
    idx = np.flatnonzero(ok)
    if not len(idx):
        return ok
    unit = (vec[idx] / dist[idx, None]).ravel()
    n = len(idx)
    geomid = np.full(n, -1, dtype=np.int32)
    hit = np.zeros(n)
    mujoco.mj_multiRay(sim.model, sim.data, eye, unit, RAY_GROUPS, 1, -1, geomid, hit, None, n,
                       max_range + 2.0)
    ok[idx] = (hit < 0) | (hit >= dist[idx] - 0.02)
    return ok


Seen = dict[str, np.ndarray]  # per surface, which of its points have been in view so far


def look_from(sim: Sim, eye: np.ndarray, surfs: list[Surface], max_range: float, seen: Seen) -> None:
    """Add what is in view from `eye` to `seen`."""
    for s in surfs:
        now = points_in_view(sim, eye, s, max_range)
        seen[s.id] = seen[s.id] | now if s.id in seen else now


def surfaces_seen(surfs: list[Surface], seen: Seen, share: float = SEEN_SHARE) -> set[str]:
    """The surfaces `share` of whose points have been in view, from one spot or several;
    with COVERED, those the search need not look at again (a person or a lamp hides part of a
    desk from the door, which another spot then shows)."""
    return {s.id for s in surfs if s.id in seen and seen[s.id].sum() >= share * len(s.points)}


COVERED = 0.9  # share of a surface's points in view, over all spots, past which the search moves on
MIN_NEW = 0.15  # a spot is worth driving to when it shows this share of a surface not seen before


def next_vantage(sim: Sim, room: str, surfs: list[Surface], seen: Seen, tried: set[tuple[float, float]],
                 max_range: float, extra: list[tuple[float, float]] = ()) -> tuple[float, float] | None:
    """The reachable spot (in the room, or one of `extra`: where it can be looked into from a
    doorway) that brings the most of the surfaces' parts not seen yet into view (each surface
    counting as one, a spot counting only for one it shows MIN_NEW of), the nearest of equals;
    None when no spot adds any."""
    grid = sim.grid()
    x, y, _ = sim.base_pose()
    start = (x, y) if grid.free(x, y) else (grid.nearest_free(x, y, 0.5) or (x, y))
    reach = reachable(grid, start)
    r = next(r for r in sim.world.rooms if r.name == room)
    spots = [*extra, *_lattice(r.rect, VANTAGE_STEP, 0.3)]
    done = surfaces_seen(surfs, seen, COVERED)
    todo = [(s, ~seen[s.id] if s.id in seen else None) for s in surfs if s.id not in done]
    best, best_key = None, None
    for spot in spots:
        key_spot = (round(spot[0], 2), round(spot[1], 2))
        if key_spot in tried or not grid.free(*spot) or not reach[grid.cell_of(*spot)]:
            continue
        eye = eye_at(sim, *spot)
        gain = 0.0
        for s, unseen in todo:
            share = points_in_view(sim, eye, s, max_range, unseen).sum() / len(s.points)
            if share >= (MIN_NEW if unseen is not None else SEEN_SHARE):
                gain += share
        if not gain:
            continue
        key = (-gain, math.hypot(spot[0] - x, spot[1] - y))
        if best_key is None or key < best_key:
            best, best_key = key_spot, key
    return best
