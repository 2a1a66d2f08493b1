"""Analytic IK for the lift + shoulder/elbow/wrist arm in the base's forward-vertical plane."""
from __future__ import annotations

import math

from sim.house import GRASP_X, LIFT_Z0, LINK1, LINK2, SHOULDER_X

LIFT_RANGE = (0.0, 0.75)
LIMITS = {"shoulder": 1.7, "elbow": 2.95, "wrist_pitch": 2.6}
# Folded over the base: a held object rides above the base, inside the inflated footprint.
STOW = {"lift": 0.25, "shoulder": 1.5, "elbow": -2.9, "wrist_pitch": 1.4, "wrist_roll": 0.0}
# The same fold with the gripper pointing down: an object taken from above (a top grasp) hangs
# from it over the base, its bottom clear of the base's top, not sticking out ahead.
TOP = -math.pi / 2  # the gripper's pitch pointing straight down
STOW_TOP = {**STOW, "wrist_pitch": TOP - (STOW["shoulder"] + STOW["elbow"])}


def solve(forward: float, height: float, pitch: float = 0.0) -> dict[str, float] | None:
    """Joints that put the grasp point `forward` m ahead of the base centre at `height` m.

    `pitch` is the gripper's angle above horizontal. Prefers the lift that keeps the forearm
    level with the target; None when no lift height gives a solution within the joint limits.
    """
    reach_x = forward - SHOULDER_X - GRASP_X * math.cos(pitch)
    reach_z = height - GRASP_X * math.sin(pitch)
    ideal = min(max(reach_z - LIFT_Z0, LIFT_RANGE[0]), LIFT_RANGE[1])
    candidates = sorted({round(min(max(ideal + d, 0.0), 0.75), 3)
                         for d in [k * 0.05 for k in range(-16, 17)]},
                        key=lambda v: abs(v - ideal))
    for lift in candidates:
        sol = _two_link(reach_x, reach_z - (LIFT_Z0 + lift), pitch)
        if sol is not None:
            return {"lift": lift, **sol, "wrist_roll": 0.0}
    return None


def _two_link(wx: float, wz: float, pitch: float) -> dict[str, float] | None:
    c2 = (wx * wx + wz * wz - LINK1**2 - LINK2**2) / (2 * LINK1 * LINK2)
    if abs(c2) > 0.999:
        return None
    q2 = -math.acos(c2)  # elbow above the line shoulder-wrist
    q1 = math.atan2(wz, wx) - math.atan2(LINK2 * math.sin(q2), LINK1 + LINK2 * math.cos(q2))
    q3 = pitch - q1 - q2
    sol = {"shoulder": q1, "elbow": q2, "wrist_pitch": q3}
    if any(abs(sol[k]) > LIMITS[k] for k in sol):
        return None
    return sol


def pitch_of(q: dict[str, float]) -> float:
    """The gripper's angle above horizontal for joint values."""
    return q["shoulder"] + q["elbow"] + q["wrist_pitch"]


def forward_kinematics(q: dict[str, float]) -> tuple[float, float]:
    """(forward, height) of the grasp point for joint values (the inverse of `solve`)."""
    a1 = q["shoulder"]
    a2 = a1 + q["elbow"]
    a3 = a2 + q["wrist_pitch"]
    x = SHOULDER_X + LINK1 * math.cos(a1) + LINK2 * math.cos(a2) + GRASP_X * math.cos(a3)
    z = LIFT_Z0 + q["lift"] + LINK1 * math.sin(a1) + LINK2 * math.sin(a2) + GRASP_X * math.sin(a3)
    return x, z
