"""Occupancy grid from the scene's geoms and A* with line-of-sight shortcutting."""
from __future__ import annotations

import heapq
import math
from collections.abc import Iterable

import mujoco
import numpy as np

from sim.house import PANEL_HALF_T

CELL = 0.05
INFLATE = 0.32  # base radius 0.25 plus a margin
# The tight grid: a free cell's centre lies TIGHT_INFLATE + half a cell (0.2825 m) from
# everything, past the base's body (0.25 m) and its front bumper's corner (0.277 m), so the base
# turns on the spot at any waypoint; a straight run between them keeps 0.27 m. The fine cells
# keep their rounding from closing a gap the base fits through (0.6 m between a bed and a
# dresser). The stowed gripper's pads reach farther, 0.30 m ahead at 0.68-0.72 m (sim/arm.py
# STOW): a spot on this grid is stood at only when what rises above HAND_LOW leaves them clear
# where the robot faces (sim/approach.py _pads_clear).
TIGHT_INFLATE = 0.27
HAND_LOW = 0.66
TIGHT_CELL = 0.025
# The narrowest doorway the base passes, and the one fact `idro worlds validate` and the
# planner share about doorways: the tight grid's clearance each side, the open panel's half
# thickness that stands into the doorway at its hinge end (sim/house.py), and a cell each side
# the grid's rounding may close.
DOORWAY_MIN = round(2 * TIGHT_INFLATE + PANEL_HALF_T + 2 * TIGHT_CELL, 2)
_D = math.sqrt(2.0)
_BOX, _SPHERE = int(mujoco.mjtGeom.mjGEOM_BOX), int(mujoco.mjtGeom.mjGEOM_SPHERE)
_CYLINDER, _CAPSULE = int(mujoco.mjtGeom.mjGEOM_CYLINDER), int(mujoco.mjtGeom.mjGEOM_CAPSULE)


class Grid:
    """Cells a robot centre may occupy: True = blocked (obstacles inflated by the base radius)."""

    def __init__(self, bounds: tuple[float, float, float, float], cell: float = CELL) -> None:
        self.x0, self.y0, x1, y1 = bounds
        self.cell = cell
        self.nx = int(math.ceil((x1 - self.x0) / cell))
        self.ny = int(math.ceil((y1 - self.y0) / cell))
        self.blocked = np.zeros((self.nx, self.ny), dtype=bool)

    def cell_of(self, x: float, y: float) -> tuple[int, int]:
        return (int((x - self.x0) / self.cell), int((y - self.y0) / self.cell))

    def centre(self, i: int, j: int) -> tuple[float, float]:
        return (self.x0 + (i + 0.5) * self.cell, self.y0 + (j + 0.5) * self.cell)

    def inside(self, i: int, j: int) -> bool:
        return 0 <= i < self.nx and 0 <= j < self.ny

    def free(self, x: float, y: float) -> bool:
        i, j = self.cell_of(x, y)
        return self.inside(i, j) and not self.blocked[i, j]

    def mark_box(self, x0: float, y0: float, x1: float, y1: float, inflate: float) -> None:
        i0, j0 = self.cell_of(x0 - inflate, y0 - inflate)
        i1, j1 = self.cell_of(x1 + inflate, y1 + inflate)
        self.blocked[max(i0, 0):max(i1 + 1, 0), max(j0, 0):max(j1 + 1, 0)] = True

    def nearest_free(self, x: float, y: float, radius: float = 0.6,
                     within: np.ndarray | None = None) -> tuple[float, float] | None:
        """The free cell nearest (x, y) within `radius`; only among `within`'s cells (e.g. those
        reachable from the robot) when given."""
        ci, cj = self.cell_of(x, y)
        r = int(radius / self.cell)
        best, best_d = None, math.inf
        for i in range(ci - r, ci + r + 1):
            for j in range(cj - r, cj + r + 1):
                if self.inside(i, j) and not self.blocked[i, j] and (within is None or within[i, j]):
                    d = (i - ci) ** 2 + (j - cj) ** 2
                    if d < best_d:
                        best, best_d = (i, j), d
        return None if best is None else self.centre(*best)


def geom_aabb(model: mujoco.MjModel, data: mujoco.MjData, g: int) -> tuple[float, ...]:
    """World-axis bounding box (x0, y0, z0, x1, y1, z1) of one geom at its current pose."""
    t = int(model.geom_type[g])
    size = model.geom_size[g]
    pos = data.geom_xpos[g]
    mat = data.geom_xmat[g].reshape(3, 3)
    if t == _BOX:
        half = np.abs(mat) @ size
    elif t == _SPHERE:
        half = np.full(3, size[0])
    elif t in (_CYLINDER, _CAPSULE):
        axis = mat[:, 2]
        extra = size[0] if t == _CAPSULE else 0.0
        half = np.abs(axis) * (size[1] + extra) + size[0] * np.sqrt(np.clip(1 - axis**2, 0, 1))
    else:
        half = np.full(3, model.geom_rbound[g])
    return (*(pos - half), *(pos + half))


def build_grid(model: mujoco.MjModel, data: mujoco.MjData, bounds: tuple[float, float, float, float],
               skip_bodies: Iterable[int], inflate: float = INFLATE, cell: float = CELL,
               wide_bodies: Iterable[int] = (), above: float = 0.01) -> Grid:
    """Mark every colliding geom that reaches the base's height band (below 1.8 m, above
    `above`: 1 cm, or HAND_LOW for what the stowed pads meet); `wide_bodies` (people) keep at
    least the comfortable INFLATE margin however tight `inflate`."""
    grid = Grid(bounds, cell)
    skip = set(skip_bodies)
    wide = set(wide_bodies)
    for g in range(model.ngeom):
        if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_PLANE or model.geom_contype[g] == 0:
            continue
        if model.geom_bodyid[g] in skip or model.geom_contype[g] == 2:
            continue
        x0, y0, z0, x1, y1, z1 = geom_aabb(model, data, g)
        if z1 < above or z0 > 1.8:
            continue
        grid.mark_box(x0, y0, x1, y1, max(inflate, INFLATE) if model.geom_bodyid[g] in wide else inflate)
    return grid


Point = tuple[float, float]


def astar(grid: Grid, start: Point, goal: Point | list[Point]) -> list[Point] | None:
    """Shortest 8-connected path (no corner cutting) to the nearest of the goals, LOS-shortcut.

    With several goals the heuristic is the distance to the closest one (still admissible), so
    one search finds the best approach point.
    """
    goals = [goal] if isinstance(goal, tuple) else list(goal)
    s = grid.cell_of(*start)
    targets = {grid.cell_of(*g): g for g in goals}
    targets = {c: g for c, g in targets.items() if grid.inside(*c) and not grid.blocked[c]}
    if not grid.inside(*s) or not targets:
        return None
    blocked = grid.blocked
    steps = [(1, 0, 1.0), (-1, 0, 1.0), (0, 1, 1.0), (0, -1, 1.0),
             (1, 1, _D), (1, -1, _D), (-1, 1, _D), (-1, -1, _D)]
    tcells = list(targets)

    def h(i: int, j: int) -> float:
        return min(math.hypot(i - gi, j - gj) for gi, gj in tcells)

    came: dict[tuple[int, int], tuple[int, int]] = {}
    cost = {s: 0.0}
    heap = [(h(*s), s)]
    nx, ny = grid.nx, grid.ny
    reached = None
    while heap:
        _, cur = heapq.heappop(heap)
        if cur in targets:
            reached = cur
            break
        ci, cj = cur
        base = cost[cur]
        for di, dj, c in steps:
            ni, nj = ci + di, cj + dj
            if not (0 <= ni < nx and 0 <= nj < ny) or blocked[ni, nj]:
                continue
            if di and dj and (blocked[ci + di, cj] or blocked[ci, cj + dj]):
                continue
            nc = base + c
            nxt = (ni, nj)
            if nc < cost.get(nxt, math.inf):
                cost[nxt] = nc
                came[nxt] = cur
                heapq.heappush(heap, (nc + h(ni, nj), nxt))
    if reached is None:
        return None
    cells = [reached]
    while cells[-1] != s:
        cells.append(came[cells[-1]])
    cells.reverse()
    points = [start] + [grid.centre(*c) for c in cells[1:-1]] + [targets[reached]]
    return shortcut(grid, points)


def line_free(grid: Grid, a: tuple[float, float], b: tuple[float, float]) -> bool:
    n = max(2, int(math.hypot(b[0] - a[0], b[1] - a[1]) / (grid.cell * 0.5)))
    for k in range(n + 1):
        t = k / n
        i, j = grid.cell_of(a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t)
        if not grid.inside(i, j) or grid.blocked[i, j]:
            return False
    return True


def shortcut(grid: Grid, points: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """Greedy line-of-sight shortcutting: from each kept point, jump to the farthest visible one."""
    out = [points[0]]
    i = 0
    while i < len(points) - 1:
        j = len(points) - 1
        while j > i + 1 and not line_free(grid, points[i], points[j]):
            j -= 1
        out.append(points[j])
        i = j
    return out


def path_length(path: list[tuple[float, float]]) -> float:
    return sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(path, path[1:], strict=False))


def reachable(grid: Grid, start: tuple[float, float]) -> np.ndarray:
    """Free cells connected to `start` (4-neighbours: what A* without corner cutting reaches)."""
    free = ~grid.blocked
    reach = np.zeros_like(free)
    i, j = grid.cell_of(*start)
    if not grid.inside(i, j) or not free[i, j]:
        return reach
    reach[i, j] = True
    count = 1
    while True:
        grow = reach.copy()
        grow[1:, :] |= reach[:-1, :]
        grow[:-1, :] |= reach[1:, :]
        grow[:, 1:] |= reach[:, :-1]
        grow[:, :-1] |= reach[:, 1:]
        grow &= free
        n = int(grow.sum())
        if n == count:
            return grow
        reach, count = grow, n
