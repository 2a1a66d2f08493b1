"""Moving the arm safely: where it can reach, coming in via the retract pose, folding it."""
from __future__ import annotations

import math
from typing import Any

import numpy as np

from sim import arm
from sim.core import ActionFailed, Sim, quat_to_mat

MAX_OPEN = 0.08  # per finger
RETRACT_FORWARD = 0.30
# Farthest base-to-object distance for a grasp from above (the gripper pointing down reaches
# 0.12 m less far than level: arm.solve), kept short for the navigation's error.
TOP_REACH = 0.70
PAD_HALF = 0.022  # m: a pad's half height across the gripper (sim/house.py pad size)
TIP_CLEARANCE = 0.006  # m the pads' tips keep above the surface a flat object lies on
SIDE_MIN_HEIGHT = 0.25  # m: an object's centre lower than this (on the floor) is taken from above
FOOTPRINT_MARGIN = 0.03  # m around a set-down object's footprint that must be on the same surface


def solve_at(sim: Sim, point, back: float = 0.0, pitch: float = 0.0) -> tuple[float, dict]:
    """Base yaw that puts `point` in the arm's plane, and joints reaching it (`back` m short)."""
    x, y, _ = sim.base_pose()
    yaw = math.atan2(point[1] - y, point[0] - x)
    forward = math.hypot(point[0] - x, point[1] - y) - back
    q = arm.solve(forward, float(point[2]), pitch)
    if q is None:
        raise ActionFailed("out of reach", "missed", forward=round(forward, 3),
                           height=round(float(point[2]), 3))
    return yaw, q


def _via_retract(sim: Sim, height: float, speed: float = 1.0, pitch: float = 0.0) -> None:
    """Lift the gripper close to the base before reaching out or folding (clears counters)."""
    q = arm.solve(RETRACT_FORWARD, min(max(height, 0.55), 1.15), pitch)
    if q is not None:
        sim.move_arm(q, speed=speed)


def stow(sim: Sim, speed: float = 1.0) -> None:
    if sim.arm_stowed():
        return
    forward, height = arm.forward_kinematics(sim.arm_q())
    top = bool(sim.arm.holding) and sim.arm.grip == "top"
    if forward > RETRACT_FORWARD + 0.05:
        _via_retract(sim, height + 0.05, speed, arm.TOP if top else 0.0)
    sim.move_arm(dict(arm.STOW_TOP if top else arm.STOW), speed=speed)


def reach(sim: Sim, yaw: float, q: dict[str, float], speed: float = 1.0, **kw: Any) -> None:
    """From wherever the arm is: face `yaw`, come in via the retract pose, move to `q`."""
    forward, height = arm.forward_kinematics(sim.arm_q())
    sim.turn_to(yaw)
    _, goal_h = arm.forward_kinematics(q)
    if forward < RETRACT_FORWARD + 0.05:
        _via_retract(sim, max(height, goal_h) + 0.05, speed, arm.pitch_of(q))
    sim.move_arm(q, speed=speed, **kw)


def held_object(sim: Sim) -> str:
    if not sim.arm.holding:
        raise ActionFailed("not holding anything", "lost")
    return sim.arm.holding


def half_width(sim: Sim, obj: str) -> float:
    """Half the object's extent across the gripper's closing axis: the base's lateral for a
    side grasp, wherever the wrist's roll turned it for a top grasp."""
    closing = sim.data.body("gripper").xmat.reshape(3, 3)[:, 1]
    return extent_along(sim, obj, math.atan2(closing[1], closing[0]))


def extent_along(sim: Sim, obj: str, yaw: float) -> float:
    """Half the object's extent along a horizontal heading (its near face's distance)."""
    o = sim.objects[obj]
    if o.shape != "box":
        return o.size[0]
    heading = np.array([math.cos(yaw), math.sin(yaw), 0.0])
    rot = quat_to_mat(sim.data.body(obj).xquat)
    return float(np.abs(rot.T @ heading) @ np.array(o.size))


def level_grasp_fits(sim: Sim, obj: str, height: float, heading: float) -> bool:
    """Whether a level gripper, coming in along `heading`, can take the box `obj` (its centre
    `height` m up): its side across the gripper narrow enough, not on the floor, and not so
    flat that the level pads would hit what it lies on."""
    return (extent_along(sim, obj, heading + math.pi / 2) + 0.02 <= MAX_OPEN and height >= SIDE_MIN_HEIGHT
            and sim.objects[obj].half_height >= PAD_HALF + TIP_CLEARANCE)


def box_graspable_from(sim: Sim, obj: str, at, spot) -> bool:
    """Whether the arm can take the box `obj` (its centre at `at`) with the base at `spot`:
    level (level_grasp_fits); or from above, within TOP_REACH (sim/act_manip.py picks which)."""
    heading = math.atan2(at[1] - spot[1], at[0] - spot[0])
    height = float(sim.belief.seen_at[obj][2])
    return (level_grasp_fits(sim, obj, height, heading)
            or math.hypot(at[0] - spot[0], at[1] - spot[1]) <= TOP_REACH)
