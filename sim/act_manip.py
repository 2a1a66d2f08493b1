"""Arm and gripper actions: plan, move, pre-shape, grasp, hand over, put down, throw."""
from __future__ import annotations

import math
from typing import Any

import numpy as np

from engine.robot import ActionRequest
from sim import arm
from sim.act_household import approach_push, drive_straight, plan_push
from sim.core import ActionFailed, Sim, quat_to_mat
from sim.perception import surface_below
from sim.reach import (
    FOOTPRINT_MARGIN,
    MAX_OPEN,
    TIP_CLEARANCE,
    TOP_REACH,
    extent_along,
    half_width,
    held_object,
    level_grasp_fits,
    reach,
    solve_at,
    stow,
)
from sim.registry import handler
from sim.state import ArmPlan
from sim.targets import handle_point, in_base_frame, located_object, resolve, top_spot

HAND_TOLERANCE = 0.1
MIN_CLEARANCE = 0.01  # m each side of what the open gripper straddles, at the least
MOVED = 0.1  # m between the planned grasp point and the object: it is no longer there


# ---- arm planning -----------------------------------------------------------------------
def _arm_goal_for(sim: Sim, req: ActionRequest) -> tuple[str, tuple[float, float, float], str]:
    """What the arm should reach for this request: (kind, point, id)."""
    target_name = req.target or ""
    holding = sim.arm.holding
    if holding and target_name:
        t = resolve(sim, req)
        if t.kind == "person":
            return "hand", t.point, t.id
        if t.kind == "place" and t.id in {p.id for p in sim.world.places if p.kind == "wastebasket"}:
            return "throw", (t.point[0], t.point[1], t.point[2] + 0.28), t.id
        if t.kind == "place":  # the held object's centre just above the top, not in it
            x, y, _ = sim.base_pose()
            px, py = top_spot(t.rect, x, y) if t.rect is not None else t.point[:2]
            return "place", (px, py, t.point[2] + sim.objects[holding].half_height + 0.03), t.id
    if target_name.startswith("door:"):
        t = resolve(sim, req)
        return "door", handle_point(sim, t.id), t.id
    obj = located_object(sim, req)
    return "grasp", tuple(sim.belief.seen_at[obj]), obj


@handler("InvokeArmMotionPlanner")
def invoke_arm_motion_planner(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    """Plan the arm for what the sub-task does next: a push (closed fingers low on the near
    face), a pull (the held object stays in hand), a grasp, a put-down, a hand-over, a throw,
    a door handle. What the body cannot do fails here, with its reason, before anything moves."""
    if req.subtask == "Push_object" and not sim.arm.holding:
        return _plan_push(sim, located_object(sim, req))
    if req.subtask == "Pull_object" and sim.arm.holding:
        q = sim.arm_q()
        sim.arm.plan = ArmPlan("pull", sim.base_pose()[2], q, q, tuple(sim.grasp_point()))
        return {"plan": "pull", "for": sim.arm.holding}
    kind, point, ident = _arm_goal_for(sim, req)
    if kind == "grasp":
        _check_fits_the_gripper(sim, ident)
        side = _side_grasp(sim, ident, point)
        if side != "level":  # too wide across the only way in, too low or too deep: from above
            try:
                return _plan_top_grasp(sim, ident, point)
            except ActionFailed:
                if side == "no":
                    raise
    top = kind in ("place", "hand") and sim.arm.grip == "top"
    if top:  # what a top grasp took is set down and handed over hanging, as it was taken
        point = (point[0], point[1], point[2] + _hang(sim, sim.arm.holding or ""))
        yaw, goal, pre = _from_above(sim, point, sim.q("wrist_roll"))
    else:
        yaw, goal = solve_at(sim, point)
        # the pre-grasp pose stands clear of the object's near face, however deep it lies (a book
        # approached along its length reaches 0.08 m toward the gripper)
        back = 0.10 if kind != "grasp" else max(0.10, extent_along(sim, ident, yaw) + 0.05)
        _, pre = solve_at(sim, point, back=back)
    sim.arm.plan = ArmPlan(kind, yaw, pre, goal, tuple(float(v) for v in point), sim.base_pose()[:2],
                           "top" if top else "side")
    if kind == "grasp":
        sim.belief.located = ident
    return {"plan": kind, "for": ident, "forward": round(in_base_frame(sim, point)[0], 3),
            "height": round(point[2], 3), "grip": "top" if top else "side"}


# ---- a top grasp: pointing down, the wrist rolled to close across the object's narrow side ----
TOP_DEPTH = 0.05  # m below the object's top the grasp point goes (the pads reach 0.05 lower)
PAD_REACH = 0.05  # m the pads reach past the grasp point along the gripper (pads 0.07-0.17, grasp 0.12)
MIN_OVERLAP = 0.008  # m of a top-grasped object's height the pads must cover
TOP_CLEARANCE = 0.10  # m above the grasp point the pre-pose hovers


SIDE_MAX_DEPTH = 0.05  # m: a box reaching further along a level gripper sticks out past the base


def _side_grasp(sim: Sim, obj: str, point) -> str:
    """Whether a level gripper, from where the base stands, should take the object: "level"
    (yes), "rather not" (a top grasp is better when in reach: carried level, a deep box -- a
    book taken across its thickness -- sticks out past the base's front, into the table the
    base stands under; from above it hangs over the base), "no" (too wide across the way in,
    or too low for a level approach)."""
    if sim.objects[obj].shape != "box":
        return "level"
    x, y, _ = sim.base_pose()
    yaw = math.atan2(point[1] - y, point[0] - x)
    if not level_grasp_fits(sim, obj, float(point[2]), yaw):
        return "no"
    return "rather not" if extent_along(sim, obj, yaw) > SIDE_MAX_DEPTH else "level"


def _narrow_axis(sim: Sim, obj: str) -> float:
    """Heading (world yaw) of the object's narrowest horizontal extent."""
    o = sim.objects[obj]
    rot = quat_to_mat(sim.data.body(obj).xquat)
    axes = [rot[:, i] for i in range(3) if abs(rot[2, i]) < 0.7]  # the horizontal body axes
    size = [o.size[i] for i in range(3) if abs(rot[2, i]) < 0.7]
    a = axes[int(np.argmin(size))] if axes else rot[:, 0]
    return math.atan2(a[1], a[0])


def _roll_for(yaw: float, closing: float) -> float:
    """Wrist roll that turns a down-pointing gripper's closing axis from the base's lateral
    (yaw + 90 deg) onto heading `closing` (an axis: either direction will do)."""
    d = (closing - (yaw + math.pi / 2)) % math.pi
    d = d - math.pi if d > math.pi / 2 else d
    return -d  # the roll axis points down: a positive roll turns the fingers clockwise from above


def _from_above(sim: Sim, point, roll: float | None = None) -> tuple[float, dict, dict]:
    """(yaw, goal, pre): the gripper pointing down at `point`, and hovering TOP_CLEARANCE over
    it; the wrist rolled to `roll` (None: to close across the base's lateral)."""
    yaw, goal = solve_at(sim, point, pitch=arm.TOP)
    _, pre = solve_at(sim, (point[0], point[1], point[2] + TOP_CLEARANCE), pitch=arm.TOP)
    if roll is not None:
        goal["wrist_roll"] = pre["wrist_roll"] = roll
    return yaw, goal, pre


def _plan_top_grasp(sim: Sim, obj: str, point) -> dict[str, Any]:
    o = sim.objects[obj]
    grasp_at = (float(point[0]), float(point[1]), float(point[2]) + _hang(sim, o.id))
    yaw, goal, pre = _from_above(sim, grasp_at)
    roll = _roll_for(yaw, _narrow_axis(sim, obj))
    goal["wrist_roll"] = pre["wrist_roll"] = roll
    sim.arm.plan = ArmPlan("grasp", yaw, pre, goal, grasp_at, sim.base_pose()[:2], "top")
    sim.belief.located = obj
    return {"plan": "grasp", "for": obj, "forward": round(in_base_frame(sim, grasp_at)[0], 3),
            "height": round(grasp_at[2], 3), "grip": "top", "roll": round(roll, 2)}


def _hang(sim: Sim, obj: str) -> float:
    """How far above the object's centre the grasp point of a top grasp is: TOP_DEPTH below its
    top, or higher for a flat object (a remote), so that the pads' tips stay clear of what it
    lies on."""
    if not obj:
        return 0.0
    half = sim.objects[obj].half_height
    return max(half - TOP_DEPTH, PAD_REACH + TIP_CLEARANCE - half)


def _roll_as_held(sim: Sim, *poses: dict[str, float]) -> None:
    """Keep the wrist's roll as it is: the held object turns with it."""
    for q in poses:
        q["wrist_roll"] = sim.q("wrist_roll")


def _plan_push(sim: Sim, obj: str) -> dict[str, Any]:
    push = plan_push(sim, obj, 0.0)
    q = arm.solve(push.contact, push.height)
    assert q is not None  # plan_push checked the contact is in reach
    sim.arm.plan = ArmPlan("push", push.yaw, push.q_pre, q)
    sim.belief.located = obj
    return {"plan": "push", "for": obj, "forward": round(push.contact, 3),
            "height": round(push.height, 3), "back_off": round(push.back, 3)}


def grip_width(o: Any) -> float:
    """The narrowest width a grasp closes across: a cylinder's diameter, a box's smaller side."""
    return 2 * (o.size[0] if o.shape != "box" else min(o.size[0], o.size[1]))


def fits_the_gripper(o: Any) -> bool:
    return grip_width(o) / 2 + 0.02 <= MAX_OPEN


def _check_fits_the_gripper(sim: Sim, obj: str) -> None:
    o = sim.objects[obj]
    width = grip_width(o)
    if not fits_the_gripper(o):
        raise ActionFailed(f"{obj} is too wide for the gripper ({width:.2f} m; it opens "
                           f"{2 * MAX_OPEN - 0.04:.2f} m)", width=round(width, 3))


def _ensure_plan(sim: Sim, req: ActionRequest) -> ArmPlan:
    if sim.arm.plan is None:
        invoke_arm_motion_planner(sim, req)
    assert sim.arm.plan is not None
    return sim.arm.plan


@handler("MoveArm")
def move_arm(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    if req.value.strip().lower() in ("stow", "home", "fold"):
        stow(sim)
        return {"stowed": True}
    plan = _ensure_plan(sim, req)
    if plan.kind == "push":  # the push's own approach: back off if need be, fingers closed
        obj = located_object(sim, req)
        approach_push(sim, plan_push(sim, obj, 0.0))
    elif plan.kind != "pull":
        reach(sim, plan.yaw, plan.pre)
    return {"pose": "pre-" + plan.kind}


CLEAR_OF_FURNITURE = 0.15  # m the base backs off before folding in what sticks out past it


@handler("StowArm")
def stow_arm(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    """Fold the arm over the base. What a level grasp took deep along the gripper (a book taken
    from the kitchen table when the arm could not reach over it) sticks out past the base's
    front once folded: the base first backs off the table it stands under, or folding would
    push the object into it."""
    obj = sim.arm.holding
    backed = False
    if obj and not sim.arm_stowed():
        backed = _back_out_of_margin(sim)  # came in close to a table: fold in from where it plans
    if obj and sim.arm.grip == "side" and not sim.arm_stowed():
        _, _, yaw = sim.base_pose()
        if extent_along(sim, obj, yaw) > SIDE_MAX_DEPTH and _near_furniture(sim):
            backed = drive_straight(sim, -CLEAR_OF_FURNITURE)
    stow(sim)
    out: dict[str, Any] = {"stowed": True, "holding": sim.arm.holding}
    if backed:
        out["backed_off"] = CLEAR_OF_FURNITURE
    return out


def _back_out_of_margin(sim: Sim) -> bool:
    """A base that came nearer furniture than the planner's margin (a straight move in, for an
    object deep on a table) backs straight out to the first free spot behind it before the arm
    folds in what it holds over the table's edge. False when it stood clear already."""
    x, y, yaw = sim.base_pose()
    grid = sim.grid()
    if grid.free(x, y):
        return False
    for d in np.arange(0.05, 0.45, 0.05):
        if grid.free(x - d * math.cos(yaw), y - d * math.sin(yaw)):
            return drive_straight(sim, -float(d))
    return False


def _near_furniture(sim: Sim, within: float = 0.45) -> bool:
    """Furniture within `within` m of the base's front (its edge, not its centre)."""
    x, y, yaw = sim.base_pose()
    fx, fy = x + 0.25 * math.cos(yaw), y + 0.25 * math.sin(yaw)
    return any(math.hypot(fx - min(max(fx, f.rect[0]), f.rect[2]), fy - min(max(fy, f.rect[1]), f.rect[3]))
               < within for f in sim.world.furniture)


@handler("CalculateGraspType")
def calculate_grasp_type(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    obj = located_object(sim, req)
    shape = sim.objects[obj].shape
    return {"grasp_type": "box" if shape == "box" else "cylinder", "object": obj}


# ---- gripper ----------------------------------------------------------------------------
def straddles(sim: Sim, obj: str, opening: float) -> bool:
    """The open pads (0.07 to 0.17 m along the gripper) are either side of the object: level,
    round its centre; from above, round its top part, within its length."""
    p = sim.in_gripper_frame(sim.obj_pos(obj))
    half = half_width(sim, obj)
    o = sim.objects[obj]
    lateral_ok = abs(p[1]) + half < opening - 0.002
    plan = sim.arm.plan
    if plan is not None and plan.grip == "top":
        top = p[0] - o.half_height  # the object's top, along the down-pointing gripper
        across = sim.data.body("gripper").xmat.reshape(3, 3)[:, 2]
        length = extent_along(sim, obj, math.atan2(across[1], across[0]))
        return lateral_ok and 0.05 <= top <= 0.12 + PAD_REACH - MIN_OVERLAP and abs(p[2]) < length
    along_ok = 0.07 <= p[0] <= 0.17
    vertical_ok = abs(p[2]) < o.half_height
    return lateral_ok and along_ok and vertical_ok


@handler("PreshapeGripper")
def preshape_gripper(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    if sim.arm.holding:
        raise ActionFailed(f"already holding {sim.arm.holding}")
    obj = located_object(sim, req)
    plan = _ensure_plan(sim, req)
    true = sim.obj_pos(obj)
    moved = math.hypot(true[0] - plan.point[0], true[1] - plan.point[1])
    if plan.kind == "grasp" and moved > MOVED:
        raise ActionFailed(f"{obj} is not where the arm was planned to grasp it", "missed",
                           moved=round(moved, 2))
    half = half_width(sim, obj)
    # 2 cm round it, as fits_the_gripper allows for; where the wrist's roll is a little off the
    # narrow side (a box exactly as wide as that allows), at least MIN_CLEARANCE
    if half + MIN_CLEARANCE > MAX_OPEN:
        raise ActionFailed(f"{obj} is too wide for the gripper ({2 * half:.2f} m)")
    opening = min(half + 0.02, MAX_OPEN)
    sim.set_fingers(opening, 0.4)
    reach(sim, plan.yaw, plan.goal, speed=0.5)
    sim.settle(0.2)
    if not straddles(sim, obj, sim.finger_gap() / 2):
        raise ActionFailed("gripper not aligned", "missed",
                           offset=[round(float(v), 3) for v in sim.in_gripper_frame(sim.obj_pos(obj))])
    return {"opening": round(2 * opening, 3), "object": obj, "aligned": True}


@handler("Grasp", "GraspCylinder", "GraspBox")
def grasp(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    if sim.arm.holding:
        raise ActionFailed(f"already holding {sim.arm.holding}")
    obj = located_object(sim, req)
    plan = sim.arm.plan
    if plan is not None and not straddles(sim, obj, sim.finger_gap() / 2):
        # after a slip or a miss: open again and come back to the planned grasp pose
        sim.set_fingers(min(half_width(sim, obj) + 0.02, MAX_OPEN), 0.4)
        reach(sim, plan.yaw, plan.goal, speed=0.5)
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
            raise ActionFailed("missed: no pad contact", "missed", left=left, right=right,
                               gap=round(gap, 3))
        if slip is None:
            sim.weld(f"hold_{obj}", "gripper", obj)
        z0 = sim.obj_pos(obj)[2]
        g0 = sim.grasp_point()[2]
        held_at = float(np.linalg.norm(sim.obj_pos(obj) - sim.grasp_point()))  # 0: level; top: above
        sim.move_arm({"lift": sim.q("lift") + 0.06}, speed=0.3)
        sim.settle(0.3)
        rose = sim.obj_pos(obj)[2] - z0
        gripper_rose = sim.grasp_point()[2] - g0
        if rose < 0.6 * gripper_rose or np.linalg.norm(sim.obj_pos(obj) - sim.grasp_point()) > max(
                0.06, held_at + 0.03):
            sim.unweld(f"hold_{obj}")
            # let go of what slid down, or backing the arm out drags it over
            sim.set_fingers(min(half_width(sim, obj) + 0.02, MAX_OPEN), 0.3)
            raise ActionFailed("slipped", "slipped", rose=round(float(rose), 3))
    finally:
        for g, friction, priority in saved:
            sim.model.geom_friction[g] = friction
            sim.model.geom_priority[g] = priority
    sim.arm.holding = obj
    sim.arm.grip = plan.grip if plan is not None else "side"
    p = sim.obj_pos(obj)
    sim.arm.taken_from, sim.arm.set_down = (float(p[0]), float(p[1]), float(z0)), None
    sim.belief.room[obj] = "held"
    sim.arm.plan = None
    return {"object": obj, "grip": round(gap, 3), "lifted": round(float(rose), 3)}


def _release_hold(sim: Sim) -> str:
    obj = sim.arm.holding
    assert obj is not None
    sim.unweld(f"hold_{obj}")
    sim.arm.holding = None
    sim.arm.grip = "side"
    sim.arm.last_released = obj
    sim.arm.taken_from = sim.arm.set_down = None
    return obj


# ---- hand over, put down, throw ---------------------------------------------------------
MANNERS = {"normally": (1.0, 0.0, 0.0), "politely": (0.5, 1.0, 0.0), "carefully": (0.35, 0.5, 0.12)}


@handler("HandOver")
def hand_over(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    obj = held_object(sim)
    t = resolve(sim, req, name=req.target if req.target else "user")
    if t.kind != "person":
        t = resolve(sim, req, name="user")
    speed, pause, below = MANNERS.get(req.value.strip().lower() or "normally", MANNERS["normally"])
    set_aside = _free_hand(sim, t.id)
    hand = np.array(t.point)
    if below:  # carefully: come up to the hand from below
        yaw, q = _carrying_pose(sim, obj, hand - np.array([0, 0, below]))
        reach(sim, yaw, q, speed=speed)
    yaw, q = _carrying_pose(sim, obj, hand)
    reach(sim, yaw, q, speed=speed)
    sim.settle(0.3 + pause)
    before = float(np.linalg.norm(sim.obj_pos(obj) - sim.site_pos(f"hand_{t.id}")))
    if before > HAND_TOLERANCE:
        raise ActionFailed(f"could not reach {t.id}'s hand", at_hand=round(before, 3))
    sim.weld(f"give_{obj}_{t.id}", f"hand_{t.id}", obj)
    _release_hold(sim)
    sim.set_fingers(MAX_OPEN * 0.75, 0.4)
    _back_off(sim, 0.15, 0.0, speed)
    stow(sim, speed)
    sim.settle(0.3)
    dist = float(np.linalg.norm(sim.obj_pos(obj) - sim.site_pos(f"hand_{t.id}")))
    sim.belief.room[obj] = f"with {t.id}"
    sim.people.handed[obj] = t.id
    sim.people.owned[obj] = t.id  # theirs now, also once set down: the robot never takes it back
    sim.follow(None)
    if dist > HAND_TOLERANCE:
        raise ActionFailed(f"{obj} did not stay at {t.id}'s hand", at_hand=round(dist, 3))
    out = {"object": obj, "to": t.id, "at_hand": round(dist, 3), "manner": req.value or "normally"}
    if set_aside:
        out["set_aside"] = set_aside
    return out


SET_ASIDE = 0.45  # m to a person's side where they put down what they held to take the next thing
FLOOR_MARGIN = 0.1  # m a thing set down on the floor keeps from walls and furniture


def _clear_floor(sim: Sim, x: float, y: float) -> bool:
    """Open floor: inside a room clear of its walls, and under no furniture."""
    m = FLOOR_MARGIN
    room = next((r for r in sim.world.rooms if r.rect[0] + m <= x <= r.rect[2] - m
                 and r.rect[1] + m <= y <= r.rect[3] - m), None)
    return room is not None and not any(
        f.rect[0] - m <= x <= f.rect[2] + m and f.rect[1] - m <= y <= f.rect[3] + m
        for f in sim.world.furniture)


def _free_hand(sim: Sim, pid: str) -> list[str]:
    """A person handed a second thing puts down what they hold first, as anyone would to take
    it: on the floor at their side away from the robot's approach. It stays theirs
    (`people.owned`): the robot does not fetch it for anyone. Without this the new object meets
    the old one at the hand and the arm cannot get there."""
    held = [o for o, to in sim.people.handed.items() if to == pid]
    if not held:
        return []
    px, py = sim.person_xy(pid)
    x, y, _ = sim.base_pose()
    towards = math.atan2(py - y, px - x)  # from the robot to the person
    for k, obj in enumerate(held):
        side = towards + (math.pi / 2 if k % 2 == 0 else -math.pi / 2)
        # their side, else the other side (a wall or furniture there), else behind them
        spots = [(px + SET_ASIDE * math.cos(a), py + SET_ASIDE * math.sin(a))
                 for a in (side, side + math.pi, towards)]
        sx, sy = next((p for p in spots if _clear_floor(sim, *p)), spots[-1])
        sim.unweld(f"give_{obj}_{pid}")
        del sim.people.handed[obj]
        pos = (sx, sy, sim.objects[obj].half_height + 0.005)
        sim.teleport(obj, pos)
        sim.belief.seen_at[obj] = np.array(pos)
        sim.belief.room[obj] = sim.world.room_at(sx, sy)
    sim.settle(0.3)
    return held


@handler("Release")
def release(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    """Put the held object down where the arm was planned to (a place), else on the surface in
    front of the robot: the first spot whose whole footprint is on one surface (sensed by rays),
    so that nothing is set down across a table's edge."""
    obj = held_object(sim)
    plan = sim.arm.plan
    x, y, _ = sim.base_pose()
    hang = _hang(sim, obj) if sim.arm.grip == "top" else 0.0
    if plan is not None and plan.kind == "place" and math.dist(plan.base, (x, y)) < 0.03:
        yaw_, q = plan.yaw, plan.goal
        surface = plan.point[2] - hang - sim.objects[obj].half_height - 0.03
    else:
        # pulled closer: set down as near as it stands wholly on the surface, not back out where it was
        px, py, surface = put_down_spot(sim, obj, nearest=req.subtask == "Pull_object",
                                        first=sim.arm.set_down)
        if hang > 0:
            _step_closer(sim, px, py)
        yaw_, q = _carrying_pose(sim, obj, (px, py, surface + sim.objects[obj].half_height + 0.015))
    if hang > 0 and abs(arm.pitch_of(q) - arm.TOP) < 0.05:  # hanging: over the spot, then down
        fwd, h = arm.forward_kinematics(q)
        above = arm.solve(fwd, h + TOP_CLEARANCE, arm.TOP)
        if above is not None:
            _roll_as_held(sim, above)
            reach(sim, yaw_, above, speed=0.5)
    reach(sim, yaw_, q, speed=0.5)
    sim.arm.plan = None
    sim.settle(0.2)
    _release_hold(sim)
    sim.set_fingers(min(half_width(sim, obj) + 0.025, MAX_OPEN), 0.4)
    _back_off(sim, 0.15, 0.03, 0.6, up=hang > 0)
    stow(sim)
    sim.settle(0.5)
    pos = sim.obj_pos(obj)
    sim.belief.seen_at[obj] = pos
    sim.belief.room[obj] = sim.world.room_at(pos[0], pos[1])
    info = stability(sim, obj)
    if not info["stable"]:
        raise ActionFailed(f"{obj} fell over", **info)
    return {"object": obj, "surface": round(surface, 3), **info}


def _carrying_pose(sim: Sim, obj: str, centre) -> tuple[float, dict[str, float]]:
    """Joints that bring the held object's centre to `centre`: a level gripper there, or, for
    what a top grasp took, pointing down above it, the roll kept (level when that is out of
    reach)."""
    if sim.arm.grip == "top":
        try:
            yaw, q = solve_at(sim, (centre[0], centre[1], centre[2] + _hang(sim, obj)), pitch=arm.TOP)
            _roll_as_held(sim, q)
            return yaw, q
        except ActionFailed:
            pass
    return solve_at(sim, centre)


def _step_closer(sim: Sim, px: float, py: float) -> None:
    """Drive straight ahead until the spot is within reach of a gripper pointing down: what hangs
    from it is set down standing, not laid over by a level arm. Stops where it is if the way is
    not free (the level put-down then serves)."""
    x, y, _ = sim.base_pose()
    excess = math.hypot(px - x, py - y) - (TOP_REACH - 0.03)
    if excess > 0:
        drive_straight(sim, excess)


def _back_off(sim: Sim, back: float, rise: float, speed: float, up: bool = False) -> None:
    """Draw the open gripper away from what it let go of: back toward the base, or (pointing
    down) straight up, so the fingers do not sweep it over."""
    fwd, h = arm.forward_kinematics(sim.arm_q())
    q = arm.solve(fwd, h + 0.12, arm.TOP) if up else arm.solve(fwd - back, h + rise)
    if q is not None:
        if up:
            _roll_as_held(sim, q)
        sim.move_arm(q, speed=speed)


PUT_DOWN_AHEAD = (0.58, 0.64, 0.70, 0.76, 0.52, 0.46)  # m ahead of the base, in order of trial


def put_down_spot(sim: Sim, obj: str, *, nearest: bool = False,
                  first: tuple[float, float] | None = None) -> tuple[float, float, float]:
    """(x, y, surface height) ahead of the robot where `obj` stands wholly on one surface; with
    `nearest`, the nearest such spot first; `first` (where a pull brought it), before them."""
    x, y, yaw = sim.base_pose()
    c, s = math.cos(yaw), math.sin(yaw)
    half = sim.objects[obj].size[0] if sim.objects[obj].shape != "box" else max(
        sim.objects[obj].size[:2])
    r = half + FOOTPRINT_MARGIN
    ignore = sim.obj_ids[obj]
    order = sorted(PUT_DOWN_AHEAD) if nearest else list(PUT_DOWN_AHEAD)
    if first is not None:
        order.insert(0, math.hypot(first[0] - x, first[1] - y))
    fallback = None
    for ahead in order:
        px, py = x + ahead * c, y + ahead * s
        under = [surface_below(sim, px + du * c - dv * s, py + du * s + dv * c, ignore)
                 for du, dv in ((0, 0), (r, 0), (-r, 0), (0, r), (0, -r))]
        fallback = fallback or (px, py, under[0])
        if max(under) - min(under) < 0.01:
            return px, py, under[0]
    return fallback  # type: ignore[return-value]


def stability(sim: Sim, obj: str) -> dict[str, Any]:
    axis = quat_to_mat(sim.data.body(obj).xquat)[:, 2]
    tilt = math.degrees(math.acos(max(-1.0, min(1.0, float(axis[2])))))
    j = sim.model.joint(obj).id
    v = sim.model.jnt_dofadr[j]
    speed = float(np.linalg.norm(sim.data.qvel[v:v + 3]))
    return {"stable": tilt < 20 and speed < 0.05, "tilt": round(tilt, 1), "speed": round(speed, 3)}


@handler("CheckStability")
def check_stability(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    obj = sim.arm.last_released or located_object(sim, req)
    info = stability(sim, obj)
    if not info["stable"]:
        raise ActionFailed(f"{obj} is not stable", **info)
    return {"object": obj, **info}


@handler("ThrowObject")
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
    sim.belief.seen_at[obj] = pos
    sim.belief.room[obj] = sim.world.room_at(pos[0], pos[1])
    if not inside:
        raise ActionFailed(f"{obj} missed the {basket.id}", at=[round(float(v), 2) for v in pos])
    return {"object": obj, "in": basket.id}


@handler("CheckGripForce")
def check_grip_force(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    obj = held_object(sim)
    left, right = sim.pads_touch(obj)
    if not (left and right):
        raise ActionFailed("no grip: pads not both in contact", "missed", left=left, right=right)
    return {"object": obj, "grip": round(sim.finger_gap(), 3)}


@handler("DetectContact")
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
