"""Arm and gripper actions: plan, move, pre-shape, grasp, hand over, put down, throw."""
from __future__ import annotations

import math
from typing import Any

import mujoco
import numpy as np

from engine.robot import ActionRequest
from sim import arm
from sim.act_move import RAY_GROUPS
from sim.core import ActionFailed, Sim, quat_to_mat
from sim.targets import door_side, in_base_frame, located_object, resolve, top_spot

MAX_OPEN = 0.08  # per finger
RETRACT_FORWARD = 0.30
HAND_TOLERANCE = 0.1


# ---- arm planning -----------------------------------------------------------------------
def solve_at(sim: Sim, point, back: float = 0.0, pitch: float = 0.0) -> tuple[float, dict]:
    """Base yaw that puts `point` in the arm's plane, and joints reaching it (`back` m short)."""
    x, y, _ = sim.base_pose()
    yaw = math.atan2(point[1] - y, point[0] - x)
    forward = math.hypot(point[0] - x, point[1] - y) - back
    q = arm.solve(forward, float(point[2]), pitch)
    if q is None:
        raise ActionFailed("out of reach", forward=round(forward, 3), height=round(float(point[2]), 3))
    return yaw, q


def half_width(sim: Sim, obj: str) -> float:
    """Half the object's extent across the gripper's closing axis (world-horizontal lateral)."""
    o = sim.objects[obj]
    if o.shape != "box":
        return o.size[0]
    _, _, yaw = sim.base_pose()
    lateral = np.array([-math.sin(yaw), math.cos(yaw), 0.0])
    rot = quat_to_mat(sim.data.body(obj).xquat)
    return float(np.abs(rot.T @ lateral) @ np.array(o.size))


def _arm_goal_for(sim: Sim, req: ActionRequest) -> tuple[str, tuple[float, float, float], str]:
    """What the arm should reach for this request: (kind, point, id)."""
    target_name = req.target or ""
    if sim.holding and target_name:
        t = resolve(sim, req)
        if t.kind == "person":
            return "hand", t.point, t.id
        if t.kind == "place" and t.id in {p.id for p in sim.world.places if p.kind == "wastebasket"}:
            return "throw", (t.point[0], t.point[1], t.point[2] + 0.28), t.id
        if t.kind == "place":  # the held object's centre just above the top, not in it
            x, y, _ = sim.base_pose()
            px, py = top_spot(t.rect, x, y) if t.rect is not None else t.point[:2]
            return "place", (px, py, t.point[2] + sim.objects[sim.holding].half_height + 0.03), t.id
    if target_name.startswith("door:"):
        t = resolve(sim, req)
        return "door", handle_point(sim, t.id), t.id
    obj = located_object(sim, req)
    return "grasp", tuple(sim.seen_at[obj]), obj


def handle_point(sim: Sim, door: str) -> tuple[float, float, float]:
    """The handle's face on the robot's side of the panel."""
    handle = sim.site_pos(f"handle_{door}")
    rot = sim.data.body(f"door_{door}").xmat.reshape(3, 3)
    normal = rot[:, 1] * door_side(sim, door)
    p = handle + normal * 0.06
    return (float(p[0]), float(p[1]), float(p[2]))


def invoke_arm_motion_planner(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    kind, point, ident = _arm_goal_for(sim, req)
    yaw, goal = solve_at(sim, point)
    _, pre = solve_at(sim, point, back=0.10)
    sim.arm_plan = {"yaw": {"yaw": yaw}, "pre": pre, "goal": goal}
    sim.arm_goal = kind
    if kind == "grasp":
        sim.located = ident
    return {"plan": kind, "for": ident, "forward": round(in_base_frame(sim, point)[0], 3),
            "height": round(point[2], 3)}


def _ensure_plan(sim: Sim, req: ActionRequest) -> None:
    if sim.arm_plan is None:
        invoke_arm_motion_planner(sim, req)


def _via_retract(sim: Sim, height: float, speed: float = 1.0) -> None:
    """Lift the gripper close to the base before reaching out or folding (clears counters)."""
    q = arm.solve(RETRACT_FORWARD, min(max(height, 0.55), 1.15))
    if q is not None:
        sim.move_arm(q, speed=speed)


def stow(sim: Sim, speed: float = 1.0) -> None:
    if sim.arm_stowed():
        return
    _, height = arm.forward_kinematics(sim.arm_q())
    forward, _ = arm.forward_kinematics(sim.arm_q())
    if forward > RETRACT_FORWARD + 0.05:
        _via_retract(sim, height + 0.05, speed)
    sim.move_arm(dict(arm.STOW), speed=speed)


def reach(sim: Sim, yaw: float, q: dict[str, float], speed: float = 1.0, **kw: Any) -> None:
    """From wherever the arm is: face `yaw`, come in via the retract pose, move to `q`."""
    forward, height = arm.forward_kinematics(sim.arm_q())
    sim.turn_to(yaw)
    _, goal_h = arm.forward_kinematics(q)
    if forward < RETRACT_FORWARD + 0.05:
        _via_retract(sim, max(height, goal_h) + 0.05, speed)
    sim.move_arm(q, speed=speed, **kw)


def move_arm(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    if req.value.strip().lower() in ("stow", "home", "fold"):
        stow(sim)
        return {"stowed": True}
    _ensure_plan(sim, req)
    plan = sim.arm_plan
    assert plan is not None
    reach(sim, plan["yaw"]["yaw"], plan["pre"])
    return {"pose": "pre-" + sim.arm_goal}


def stow_arm(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    stow(sim)
    return {"stowed": True, "holding": sim.holding}


def calculate_grasp_type(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    obj = located_object(sim, req)
    shape = sim.objects[obj].shape
    return {"grasp_type": "box" if shape == "box" else "cylinder", "object": obj}


# ---- gripper ----------------------------------------------------------------------------
def straddles(sim: Sim, obj: str, opening: float) -> bool:
    p = sim.in_gripper_frame(sim.obj_pos(obj))
    half = half_width(sim, obj)
    o = sim.objects[obj]
    lateral_ok = abs(p[1]) + half < opening - 0.002
    along_ok = 0.07 <= p[0] <= 0.17
    vertical_ok = abs(p[2]) < o.half_height
    return lateral_ok and along_ok and vertical_ok


def preshape_gripper(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    if sim.holding:
        raise ActionFailed(f"already holding {sim.holding}")
    obj = located_object(sim, req)
    _ensure_plan(sim, req)
    plan = sim.arm_plan
    assert plan is not None
    half = half_width(sim, obj)
    opening = half + 0.02
    if opening > MAX_OPEN:
        raise ActionFailed(f"{obj} is too wide for the gripper ({2 * half:.2f} m)")
    sim.set_fingers(opening, 0.4)
    reach(sim, plan["yaw"]["yaw"], plan["goal"], speed=0.5)
    sim.settle(0.2)
    if not straddles(sim, obj, sim.finger_gap() / 2):
        raise ActionFailed("gripper not aligned",
                           offset=[round(float(v), 3) for v in sim.in_gripper_frame(sim.obj_pos(obj))])
    return {"opening": round(2 * opening, 3), "object": obj, "aligned": True}


def grasp(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    if sim.holding:
        raise ActionFailed(f"already holding {sim.holding}")
    obj = located_object(sim, req)
    plan = sim.arm_plan
    if plan is not None and not straddles(sim, obj, sim.finger_gap() / 2):
        # after a slip or a miss: open again and come back to the planned grasp pose
        sim.set_fingers(min(half_width(sim, obj) + 0.02, MAX_OPEN), 0.4)
        reach(sim, plan["yaw"]["yaw"], plan["goal"], speed=0.5)
    b = sim.obj_ids[obj]
    slip = sim.faults.take("slip")
    geoms = [g for g in range(sim.model.ngeom) if sim.model.geom_bodyid[g] == b]
    saved = [(g, sim.model.geom_friction[g].copy(), int(sim.model.geom_priority[g])) for g in geoms]
    if slip is not None:  # a slippery object: its low friction wins every contact
        for g in geoms:
            sim.model.geom_priority[g] = 5
            sim.model.geom_friction[g] = (0.05, 0.001, 0.0001)
    try:
        sim.set_fingers(0.0, 0.6)
        left, right = sim.pads_touch(obj)
        gap = sim.finger_gap()
        if not (left and right) or gap < 0.01:
            sim.set_fingers(0.03, 0.3)
            raise ActionFailed("missed: no pad contact", left=left, right=right,
                               gap=round(gap, 3))
        if slip is None:
            sim.weld(f"hold_{obj}", "gripper", obj)
        z0 = sim.obj_pos(obj)[2]
        g0 = sim.grasp_point()[2]
        sim.move_arm({"lift": sim.q("lift") + 0.06}, speed=0.3)
        sim.settle(0.3)
        rose = sim.obj_pos(obj)[2] - z0
        gripper_rose = sim.grasp_point()[2] - g0
        if rose < 0.6 * gripper_rose or np.linalg.norm(sim.obj_pos(obj) - sim.grasp_point()) > 0.06:
            sim.unweld(f"hold_{obj}")
            # let go of what slid down, or backing the arm out drags it over
            sim.set_fingers(min(half_width(sim, obj) + 0.02, MAX_OPEN), 0.3)
            raise ActionFailed("slipped", rose=round(float(rose), 3))
    finally:
        for g, friction, priority in saved:
            sim.model.geom_friction[g] = friction
            sim.model.geom_priority[g] = priority
    sim.holding = obj
    sim.belief[obj] = "held"
    sim.arm_plan = None
    return {"object": obj, "grip": round(gap, 3), "lifted": round(float(rose), 3)}


def _release_hold(sim: Sim) -> str:
    obj = sim.holding
    assert obj is not None
    sim.unweld(f"hold_{obj}")
    sim.holding = None
    sim.last_released = obj
    return obj


def held_object(sim: Sim) -> str:
    if not sim.holding:
        raise ActionFailed("not holding anything")
    return sim.holding


# ---- hand over, put down, throw ---------------------------------------------------------
MANNERS = {"normally": (1.0, 0.0, 0.0), "politely": (0.5, 1.0, 0.0), "carefully": (0.35, 0.5, 0.12)}


def hand_over(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    obj = held_object(sim)
    t = resolve(sim, req, name=req.target if req.target else "user")
    if t.kind != "person":
        t = resolve(sim, req, name="user")
    speed, pause, below = MANNERS.get(req.value.strip().lower() or "normally", MANNERS["normally"])
    hand = np.array(t.point)
    if below:  # carefully: come up to the hand from below
        yaw, q = solve_at(sim, hand - np.array([0, 0, below]))
        reach(sim, yaw, q, speed=speed)
    yaw, q = solve_at(sim, hand)
    reach(sim, yaw, q, speed=speed)
    sim.settle(0.3 + pause)
    before = float(np.linalg.norm(sim.obj_pos(obj) - sim.site_pos(f"hand_{t.id}")))
    if before > HAND_TOLERANCE:
        raise ActionFailed(f"could not reach {t.id}'s hand", at_hand=round(before, 3))
    sim.weld(f"give_{obj}_{t.id}", f"hand_{t.id}", obj)
    _release_hold(sim)
    sim.set_fingers(MAX_OPEN * 0.75, 0.4)
    fwd, h = arm.forward_kinematics(sim.arm_q())
    back = arm.solve(fwd - 0.15, h)
    if back is not None:
        sim.move_arm(back, speed=speed)
    stow(sim, speed)
    sim.settle(0.3)
    dist = float(np.linalg.norm(sim.obj_pos(obj) - sim.site_pos(f"hand_{t.id}")))
    sim.belief[obj] = f"with {t.id}"
    sim.handed[obj] = t.id
    sim.follow(None)
    if dist > HAND_TOLERANCE:
        raise ActionFailed(f"{obj} did not stay at {t.id}'s hand", at_hand=round(dist, 3))
    return {"object": obj, "to": t.id, "at_hand": round(dist, 3), "manner": req.value or "normally"}


def release(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    """Put the held object down on the surface in front of the robot (sensed by a ray)."""
    obj = held_object(sim)
    x, y, yaw = sim.base_pose()
    px, py = x + 0.58 * math.cos(yaw), y + 0.58 * math.sin(yaw)
    geomid = np.array([-1], dtype=np.int32)
    top = np.array([px, py, 2.5])
    dist = mujoco.mj_ray(sim.model, sim.data, top, np.array([0.0, 0.0, -1.0]), RAY_GROUPS, 1,
                         sim.obj_ids[obj], geomid)
    surface = 0.0 if dist < 0 else 2.5 - dist
    point = (px, py, surface + sim.objects[obj].half_height + 0.015)
    yaw_, q = solve_at(sim, point)
    reach(sim, yaw_, q, speed=0.5)
    sim.settle(0.2)
    _release_hold(sim)
    sim.set_fingers(min(half_width(sim, obj) + 0.025, MAX_OPEN), 0.4)
    fwd, h = arm.forward_kinematics(sim.arm_q())
    back = arm.solve(fwd - 0.15, h + 0.03)
    if back is not None:
        sim.move_arm(back, speed=0.6)
    stow(sim)
    sim.settle(0.5)
    pos = sim.obj_pos(obj)
    sim.seen_at[obj] = pos
    sim.belief[obj] = sim.world.room_at(pos[0], pos[1])
    info = stability(sim, obj)
    if not info["stable"]:
        raise ActionFailed(f"{obj} fell over", **info)
    return {"object": obj, "surface": round(surface, 3), **info}


def stability(sim: Sim, obj: str) -> dict[str, Any]:
    axis = quat_to_mat(sim.data.body(obj).xquat)[:, 2]
    tilt = math.degrees(math.acos(max(-1.0, min(1.0, float(axis[2])))))
    j = sim.model.joint(obj).id
    v = sim.model.jnt_dofadr[j]
    speed = float(np.linalg.norm(sim.data.qvel[v:v + 3]))
    return {"stable": tilt < 20 and speed < 0.05, "tilt": round(tilt, 1), "speed": round(speed, 3)}


def check_stability(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    obj = sim.last_released or located_object(sim, req)
    info = stability(sim, obj)
    if not info["stable"]:
        raise ActionFailed(f"{obj} is not stable", **info)
    return {"object": obj, **info}


def throw_object(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    obj = held_object(sim)
    t = resolve(sim, req, name=req.target or "wastebasket")
    basket = next((p for p in sim.world.places if p.id == t.id and p.kind == "wastebasket"), None)
    if basket is None:
        raise ActionFailed(f"{t.id} is not a wastebasket")
    above = (basket.position[0], basket.position[1], basket.size[2] + 0.28)
    yaw, pre = solve_at(sim, above, back=0.15)
    _, q = solve_at(sim, above)
    reach(sim, yaw, pre)
    released = []

    def let_go(frac: float) -> None:  # release while the arm is still moving
        if frac >= 0.7 and not released:
            released.append(_release_hold(sim))
            sim.ctrl("finger_l", MAX_OPEN)
            sim.ctrl("finger_r", MAX_OPEN)

    sim.move_arm(q, speed=0.5, during=let_go)
    if not released:
        let_go(1.0)
    sim.settle(0.8)
    stow(sim)
    sim.settle(0.5)
    pos = sim.obj_pos(obj)
    cx, cy = basket.position
    sx, sy, h = basket.size
    inside = abs(pos[0] - cx) < sx / 2 and abs(pos[1] - cy) < sy / 2 and pos[2] < h
    sim.seen_at[obj] = pos
    sim.belief[obj] = sim.world.room_at(pos[0], pos[1])
    if not inside:
        raise ActionFailed(f"{obj} missed the {basket.id}", at=[round(float(v), 2) for v in pos])
    return {"object": obj, "in": basket.id}


def check_grip_force(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    obj = held_object(sim)
    left, right = sim.pads_touch(obj)
    if not (left and right):
        raise ActionFailed("no grip: pads not both in contact", left=left, right=right)
    return {"object": obj, "grip": round(sim.finger_gap(), 3)}


def detect_contact(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    d, m = sim.data, sim.model
    touching = set()
    for i in range(d.ncon):
        c = d.contact[i]
        for mine, other in ((c.geom[0], c.geom[1]), (c.geom[1], c.geom[0])):
            if mine in (sim.pad_l, sim.pad_r):
                touching.add(str(m.body(int(m.geom_bodyid[other])).name))
    if not touching:
        raise ActionFailed("no contact")
    return {"contact": sorted(touching)}


HANDLERS = {
    "CalculateGraspType": calculate_grasp_type,
    "InvokeArmMotionPlanner": invoke_arm_motion_planner,
    "MoveArm": move_arm,
    "StowArm": stow_arm,
    "PreshapeGripper": preshape_gripper,
    "Grasp": grasp,
    "GraspCylinder": grasp,
    "GraspBox": grasp,
    "HandOver": hand_over,
    "Release": release,
    "ThrowObject": throw_object,
    "CheckStability": check_stability,
    "CheckGripForce": check_grip_force,
    "DetectContact": detect_contact,
}
