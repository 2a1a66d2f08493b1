"""People in the robot's way step aside when it asks ("excuse me"), as a household would.

Used by the path planner (sim/approach.py plan_to) when no path exists with everyone where they
stand: the path is planned as if the people were not there, and each person standing on it
walks to the nearest free spot in their own room clear of it. Nobody is moved into another
room, nobody the robot is leading or heading for, and nothing changes when even an empty house
has no way.
"""
from __future__ import annotations

from collections.abc import Callable, Sequence

import mujoco
import numpy as np

from sim.core import Sim
from sim.planning import Grid

Point = tuple[float, float]
ON_PATH = 0.75  # m from the path within which a person's body stands in the robot's way
CLEAR_OF_PATH = 0.95  # m from the path the spot they step to keeps
STEP_RANGE = 2.5  # m: the farthest they walk to make way
# m from furniture and walls a spot they step to keeps: their body's radius (0.17, sim/house.py)
# and a margin; a person stands where the robot's base would not fit (beside an open door)
PERSON_CLEARANCE = 0.25


def _distance_to_path(points: np.ndarray, path: Sequence[Point]) -> np.ndarray:
    """Each point's distance to the polyline `path`."""
    best = np.full(len(points), np.inf)
    for a, b in zip(path, path[1:], strict=False):
        ax, ay = a
        dx, dy = b[0] - ax, b[1] - ay
        seg = dx * dx + dy * dy
        t = np.clip(((points[:, 0] - ax) * dx + (points[:, 1] - ay) * dy) / seg, 0, 1) if seg else 0.0
        d = np.hypot(points[:, 0] - (ax + t * dx), points[:, 1] - (ay + t * dy))
        best = np.minimum(best, d)
    return best


def in_the_way(sim: Sim, path: Sequence[Point], spare: Sequence[str]) -> list[str]:
    """The people (not `spare`) standing within ON_PATH of the path."""
    out = []
    for p in sim.world.people:
        if p.id in spare:
            continue
        xy = np.array([sim.person_xy(p.id)])
        if len(path) > 1 and _distance_to_path(xy, path)[0] < ON_PATH:
            out.append(p.id)
    return out


def step_aside(sim: Sim, pid: str, path: Sequence[Point], clear: Grid) -> bool:
    """Walk `pid` to the nearest free spot of their room at least CLEAR_OF_PATH from the path
    (on `clear`, the grid of where a person may stand); False, nobody moved, when there is none."""
    px, py = sim.person_xy(pid)
    room = sim.world.room_at(px, py)
    ci, cj = clear.cell_of(px, py)
    r = int(STEP_RANGE / clear.cell)
    i0, j0 = max(ci - r, 0), max(cj - r, 0)
    i1, j1 = min(ci + r + 1, clear.nx), min(cj + r + 1, clear.ny)
    ii, jj = np.nonzero(~clear.blocked[i0:i1, j0:j1])
    if not len(ii):
        return False
    pts = np.column_stack([clear.x0 + (ii + i0 + 0.5) * clear.cell, clear.y0 + (jj + j0 + 0.5) * clear.cell])
    ok = _distance_to_path(pts, path) >= CLEAR_OF_PATH
    order = np.argsort(np.hypot(pts[:, 0] - px, pts[:, 1] - py))
    for k in order:
        if ok[k] and sim.world.room_at(*pts[k]) == room:
            mocap = sim.model.body(f"person_{pid}").mocapid[0]
            sim.data.mocap_pos[mocap, :2] = pts[k]
            mujoco.mj_forward(sim.model, sim.data)
            return True
    return False


def make_way(sim: Sim, plan: Callable[[tuple[str, ...]], list[Point] | None], skip: tuple[str, ...],
             spare: Sequence[str]) -> list[str]:
    """When `plan` (a path on the grids built without the bodies it is given) finds one only
    without the people: ask those on it to step aside. Returns who did (the caller plans again
    on the new grids); [] otherwise."""
    people = [p.id for p in sim.world.people if p.id not in spare]
    if not people:
        return []
    bodies = tuple(f"person_{p}" for p in people)
    path = plan((*skip, *bodies))
    if path is None:
        return []
    stand = sim.grid(bodies, inflate=PERSON_CLEARANCE)
    return [pid for pid in in_the_way(sim, path, spare) if step_aside(sim, pid, path, stand)]


def spared(sim: Sim, target_kind: str, target_id: str) -> list[str]:
    """Who never steps aside: the person the robot is heading for, and the one it leads."""
    out = [target_id] if target_kind == "person" else []
    if sim.people.follower:
        out.append(sim.people.follower)
    return out

