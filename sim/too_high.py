"""Things the body cannot get at from the floor: a top above what the head camera sees, or an
object higher than the arm reaches from the nearest place the base can stand (a jar on a 1.9 m
dresser). Judged from the world model before the robot moves, so the task is refused with the
reason (failure kind "unsupported": rules/needs.clp refuse-what-the-body-cannot-do) instead of
failing after a search."""
from __future__ import annotations

import math

from sim import arm
from sim.core import Sim
from sim.world import Furniture

BASE_FRONT = 0.28  # m from the base centre to its front bumper and a margin (sim/approach.py CLOSE_IN)
VIEW_MARGIN = 0.1  # m below the camera a top must be for its face to be in view (sim/survey.py)


def support(sim: Sim, obj: str) -> Furniture | None:
    """The furniture whose top the object is believed to stand on (None: the floor, a hand)."""
    p = sim.belief.seen_at.get(obj)
    where = str(sim.belief.room.get(obj, ""))
    if p is None or where in ("held", "") or where.startswith("with "):
        return None
    bottom = float(p[2]) - sim.objects[obj].half_height
    for f in sim.world.furniture:
        x0, y0, x1, y1 = f.rect
        inside = x0 - 1e-3 <= p[0] <= x1 + 1e-3 and y0 - 1e-3 <= p[1] <= y1 + 1e-3
        if inside and abs(bottom - f.height) < 0.03:
            return f
    return None


def highest_reach(forward: float) -> float:
    """The highest point the grasp point reaches `forward` m ahead of the base centre, level or
    pointing down (0 when neither)."""
    best = 0.0
    for pitch in (0.0, -math.pi / 2):
        for cm in range(250, 0, -2):
            if arm.solve(forward, cm / 100, pitch) is not None:
                best = max(best, cm / 100)
                break
    return best


def out_of_reach(sim: Sim, obj: str) -> str | None:
    """Why the arm cannot take the object from the floor, or None: its centre stands higher than
    the arm reaches from the base against its support's nearest side (or so far in from every
    side that the arm reaches no height there)."""
    f = support(sim, obj)
    if f is None:
        return None
    p = sim.belief.seen_at[obj]
    x0, y0, x1, y1 = f.rect
    inset = min(p[0] - x0, x1 - p[0], p[1] - y0, y1 - p[1])
    top = highest_reach(inset + BASE_FRONT)
    if float(p[2]) <= top:
        return None
    kind, where = sim.objects[obj].kind.replace("_", " "), f.id.replace("_", " ")
    if top <= 0:  # deep in the middle of a wide top: beyond the arm's length from any side
        return (f"the {kind} stands {inset:.2f} m in from the nearest edge of the {where}, farther than "
                f"my arm reaches from beside it")
    return (f"the {kind} is on top of the {where}, {f.height:.2f} m up: my arm reaches "
            f"{top:.2f} m at most that far in, so I cannot take it from there")


def out_of_view(sim: Sim, obj: str) -> str | None:
    """Why the head camera cannot look at where the object is believed to be, or None: it
    stands on a top at or above the camera."""
    f = support(sim, obj)
    eye = float(sim.data.cam("head_cam").xpos[2])
    if f is None or f.height <= eye - VIEW_MARGIN:
        return None
    kind = sim.objects[obj].kind.replace("_", " ")
    return (f"the {kind} should be on top of the {f.id.replace('_', ' ')}, {f.height:.2f} m up, and my "
            f"camera ({eye:.2f} m) cannot see that top")
