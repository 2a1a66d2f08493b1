"""Household actions built on the arm: push and pull, swing doors, pour water."""
from __future__ import annotations

import math
from typing import Any

import numpy as np

from engine.robot import ActionRequest
from sim import arm
from sim.core import ActionFailed, Sim
from sim.reach import extent_along, held_object, reach, solve_at, stow
from sim.registry import handler, number
from sim.targets import door_side, handle_point, located_object, resolve


# ---- push and pull ----------------------------------------------------------------------
@handler("PushWithArm")
def push_with_arm(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    return _push_pull(sim, req, +1.0)


@handler("PullWithArm")
def pull_with_arm(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    return _push_pull(sim, req, -1.0)


PUSH_STEP = 0.02  # m of fingertip travel per arm set-point while pushing
FINGERTIP = 0.05  # the closed fingertips lie this far ahead of the grasp point


def _push_pull(sim: Sim, req: ActionRequest, sign: float) -> dict[str, Any]:
    """Push: closed fingers on the object's near face, then the arm extends `distance` along
    the robot's heading (the base stays put, so a table edge in front does not stop it); what
    the arm cannot reach the base drives. Pull: the base backs up with the held object."""
    distance = number(req.value, 0.3)
    if sign < 0:
        obj = held_object(sim)
    else:
        if sim.arm.holding:
            raise ActionFailed(f"holding {sim.arm.holding}: put it down before pushing")
        obj = located_object(sim, req)
        pos = sim.obj_pos(obj)
        x, y, _ = sim.base_pose()
        yaw = math.atan2(pos[1] - y, pos[0] - x)
        # grasp point's forward distance when the closed fingertips touch the near face
        contact = math.hypot(pos[0] - x, pos[1] - y) - extent_along(sim, obj, yaw) - FINGERTIP
        height = max(float(pos[2]), 0.3)
        face = max(contact - 0.08, 0.3)
        q = arm.solve(face, height)
        if q is None:
            raise ActionFailed("out of reach")
        sim.set_fingers(0.0, 0.2)
        reach(sim, yaw, q, speed=0.6)
    start = sim.obj_pos(obj)
    if sign > 0:
        _extend_arm(sim, face, contact + distance, height)
        sim.settle(0.2)
    pushed = float(np.linalg.norm((sim.obj_pos(obj) - start)[:2]))
    rest = distance - pushed if sign > 0 else distance
    if rest > 0.02:
        x, y, yaw = sim.base_pose()
        goal = (x + sign * rest * math.cos(yaw), y + sign * rest * math.sin(yaw))
        try:
            sim.drive([(sim.ctrl_of("base_x"), sim.ctrl_of("base_y")), goal], face_travel=False,
                      speed=0.25)
        except ActionFailed:
            pass  # the measured displacement below decides
    sim.settle(0.3)
    moved = float(np.linalg.norm((sim.obj_pos(obj) - start)[:2]))
    sim.belief.seen_at[obj] = sim.obj_pos(obj)
    if sign > 0:
        stow(sim)
    if moved < 0.5 * distance:
        raise ActionFailed(f"{obj} moved only {moved:.2f} m of {distance:.2f} m", moved=round(moved, 3))
    return {"object": obj, "moved": round(moved, 3)}


def _extend_arm(sim: Sim, start: float, goal: float, height: float) -> None:
    """Move the grasp point straight ahead from `start` to `goal` m at `height`, in small
    Cartesian steps, until the arm's reach ends or the arm is stopped."""
    steps = max(1, int(math.ceil((goal - start) / PUSH_STEP)))
    for k in range(1, steps + 1):
        q = arm.solve(start + (goal - start) * k / steps, height)
        if q is None:
            return
        try:
            sim.move_arm(q, speed=0.25)
        except ActionFailed:
            return


# ---- doors ------------------------------------------------------------------------------
@handler("SwingDoor")
def swing_door(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    want_open = req.value.strip().lower() not in ("close", "closed", "shut")
    name = req.target if req.target.startswith("door:") else _nearest_door(sim)
    t = resolve(sim, req, name=name)
    joint = f"door_{t.id}"
    angle = sim.q(joint)
    if (abs(angle) > math.radians(60)) if want_open else (abs(angle) < math.radians(10)):
        # Already as asked (the hinge angle says so): nothing to swing, nothing to fail.
        return {"door": t.id, "angle_deg": round(math.degrees(angle), 1), "open": abs(angle) > 0.5,
                "already": True}
    handle = handle_point(sim, t.id)
    yaw, q = solve_at(sim, handle)
    reach(sim, yaw, q, speed=0.7)
    sim.settle(0.2)
    if np.linalg.norm(sim.grasp_point() - np.array(handle)) > 0.1:
        stow(sim)
        raise ActionFailed(f"gripper not at the handle of door {t.id}")
    start = sim.q(joint)
    goal = -door_side(sim, t.id) * math.radians(90) if want_open else 0.0
    sp = sim.ctrl_of(joint)
    for _ in range(int(abs(goal - sp) / (0.8 * 0.02)) + 1):  # hinge driven only at the handle
        sp += max(-0.016, min(0.016, goal - sp))
        sim.ctrl(joint, sp)
        sim.tick()
    sim.settle(1.0)
    angle = sim.q(joint)
    sim.ctrl(joint, angle)
    stow(sim)
    done = abs(angle) > math.radians(60) if want_open else abs(angle) < math.radians(10)
    info = {"door": t.id, "angle_deg": round(math.degrees(angle), 1), "open": abs(angle) > 0.5}
    if not done:
        if abs(angle - start) < math.radians(5):
            raise ActionFailed("door stuck", **info)
        raise ActionFailed(f"door {t.id} did not {'open' if want_open else 'close'} fully", **info)
    return info


def _nearest_door(sim: Sim) -> str:
    x, y, _ = sim.base_pose()
    door = min(sim.world.doors, key=lambda d: math.hypot(d.at[0] - x, d.at[1] - y))
    return f"door:{door.id}"


@handler("CheckDoorState")
def check_door_state(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    name = req.target if req.target.startswith("door:") else _nearest_door(sim)
    t = resolve(sim, req, name=name)
    angle = sim.q(f"door_{t.id}")
    is_open = abs(angle) > 0.5
    info = {"door": t.id, "open": is_open, "angle_deg": round(math.degrees(angle), 1)}
    want = req.value.strip().lower()
    if want in ("open", "closed") and is_open != (want == "open"):
        raise ActionFailed(f"door {t.id} is {'open' if is_open else 'closed'}", **info)
    return info


# ---- pouring and sensing ----------------------------------------------------------------
@handler("Pour")
def pour(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    container = held_object(sim)
    state = sim.pour
    if container not in state.water:
        raise ActionFailed(f"{container} holds no liquid")
    target = resolve(sim, req, name=req.value or req.target or "plant")
    above = (target.point[0], target.point[1], max(target.point[2] + 0.45, 0.75))
    yaw, q = solve_at(sim, above)
    reach(sim, yaw, q, speed=0.6)
    level0 = state.water[container]
    state.flow, state.active = 0.0, (container, target.id)
    try:
        sim.move_arm({"wrist_roll": 1.3}, speed=0.8, tol=0.15)
        sim.settle(2.0)
        sim.move_arm({"wrist_roll": 0.0}, speed=0.8, tol=0.15)
    finally:
        state.active = None
    stow(sim)
    level = state.water[container]
    if level >= level0:
        raise ActionFailed(f"nothing poured: the opening was not over {target.id}",
                           level=round(level, 3))
    return {"container": container, "into": target.id, "poured": round(level0 - level, 3),
            "level": round(level, 3)}


@handler("CheckQuantityWater")
def check_quantity_water(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    water = sim.pour.water
    container = sim.arm.holding if sim.arm.holding in water else located_object(sim, req)
    if container not in water:
        raise ActionFailed(f"{container} holds no liquid")
    return {"container": container, "level": round(water[container], 3)}
