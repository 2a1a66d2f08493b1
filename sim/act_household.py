"""Household actions built on the arm: push and pull, swing doors, pour water."""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from engine.robot import ActionRequest
from sim import arm
from sim.approach import plan_to
from sim.core import ActionFailed, Sim, wrap
from sim.door_pull import on_pull_side, pull_past
from sim.planning import TIGHT_CELL
from sim.reach import FOOTPRINT_MARGIN, extent_along, held_object, reach, solve_at, stow
from sim.registry import handler, number
from sim.targets import door_side, handle_point, located_object, person_id, resolve
from sim.world import Furniture

# ---- push and pull ----------------------------------------------------------------------
PUSH_STEP = 0.02  # m of fingertip travel per arm set-point while pushing
FINGERTIP = 0.05  # the closed fingertips lie this far ahead of the grasp point
PUSH_GAP = 0.06  # before pushing, the fingertips wait this far short of the near face
PAD_CLEAR = 0.035  # the pads' centre (half-height 0.022) at least this far above the support
# Below the base's top the hand must stay ahead of the base's body: the grasp point at least
# this far forward (wrist 0.34 m out, past the 0.25 m base and its front bumper).
LOW_HAND = 0.45
LOW_FORWARD = 0.46
HIGH_FORWARD = 0.30  # above it, only the retract pose's distance
EDGE_MARGIN = 0.03  # m a push stops short of its support's edge
MIN_PUSH = 0.05  # m: a push that cannot go this far (nor half as far as asked) is not done
HAND_CLEAR = 0.08  # m above the push height the hand comes down from and goes back up to


@dataclass(frozen=True)
class Push:
    """Where and how the closed fingers push `obj`: from `pre` m ahead of the base to the
    contact at `contact` m, at `height`, facing `yaw`, after backing the base `back` m."""

    obj: str
    yaw: float
    height: float
    pre: float
    contact: float
    back: float
    q_pre: dict[str, float]
    distance: float = 0.0  # how far it goes: as asked, or to EDGE_MARGIN short of the edge


def plan_push(sim: Sim, obj: str, distance: float) -> Push:
    """The push of `obj` by `distance` m straight away from the robot, or ActionFailed with
    the physical reason it cannot be done (before anything moves).

    The fingers push low (half the object's depth above its support, up to its centre, at
    least PAD_CLEAR): an object pushed high tips over instead of sliding; a flat one (keys, a
    remote) is pushed by the pads' lower edge, which never goes into what it lies on. A low push
    needs the hand clear of the base, so the base backs off first when it stands too close.
    """
    o = sim.objects[obj]
    pos = sim.obj_pos(obj)
    x, y, _ = sim.base_pose()
    yaw = math.atan2(pos[1] - y, pos[0] - x)
    depth = extent_along(sim, obj, yaw)
    bottom = float(pos[2]) - o.half_height
    height = bottom + max(PAD_CLEAR, min(depth / 2, o.half_height))
    contact = math.hypot(pos[0] - x, pos[1] - y) - depth - FINGERTIP
    least = LOW_FORWARD if height < LOW_HAND else HIGH_FORWARD
    back = max(0.0, least - (contact - PUSH_GAP))
    if not back and arm.solve(contact + 0.02, height) is None:  # deep on a table: step in first
        back = -_step_in(sim, obj, yaw, contact + 0.02 - _farthest(height) + 0.03)
    pre, contact = contact - PUSH_GAP + back, contact + back
    q_pre = arm.solve(pre, height)
    if q_pre is None or arm.solve(contact + 0.02, height) is None:
        raise ActionFailed(f"{obj} is out of reach for a push ({contact:.2f} m ahead, "
                           f"{height:.2f} m high)", forward=round(contact, 3), height=round(height, 3))
    top = _support(sim, obj, bottom)
    if top is not None:  # as far as asked, or as far as the top goes (a book against a wall)
        ahead = _to_edge(top.rect, float(pos[0]), float(pos[1]), yaw) - depth
        if distance > ahead - EDGE_MARGIN:
            if distance and ahead - EDGE_MARGIN < max(MIN_PUSH, distance / 2):
                raise ActionFailed(f"pushing {obj} {distance:.2f} m would push it off the {top.id} "
                                   f"(its edge is {max(ahead, 0.0):.2f} m ahead)", edge=round(ahead, 3))
            distance = max(0.0, min(distance, ahead - EDGE_MARGIN))
    return Push(obj, yaw, height, pre, contact, back, q_pre, distance)


STEP_IN = 0.35  # m: the farthest the base steps straight in toward what it pushes
STEP_IN_CLEAR = 0.28  # m from everything the base centre keeps there (its radius and a margin)


def _farthest(height: float) -> float:
    """How far ahead of the base centre the grasp point reaches at `height`."""
    return next((f / 100 for f in range(90, 20, -1) if arm.solve(f / 100, height) is not None), 0.0)


def _step_in(sim: Sim, obj: str, yaw: float, short: float) -> float:
    """How far the base can step straight in toward `obj` (facing `yaw`) to bring it `short` m
    nearer, on free floor STEP_IN_CLEAR from everything; 0 when it cannot."""
    if short <= 0 or short > STEP_IN:
        return 0.0
    x, y, _ = sim.base_pose()
    grid = sim.grid((obj,), inflate=STEP_IN_CLEAR, cell=TIGHT_CELL)
    steps = [short * k / 6 for k in range(1, 7)]
    ok = all(grid.free(x + d * math.cos(yaw), y + d * math.sin(yaw)) for d in steps)
    return short if ok else 0.0


def approach_push(sim: Sim, push: Push) -> None:
    """Back off as the push needs, close the fingers, and bring them to the near face."""
    if abs(push.back) > 0.01:  # back off (or, deep on a table, step in)
        stow(sim)
        x, y, _ = sim.base_pose()
        goal = (x - push.back * math.cos(push.yaw), y - push.back * math.sin(push.yaw))
        sim.turn_to(push.yaw)
        try:
            sim.drive([(sim.ctrl_of("base_x"), sim.ctrl_of("base_y")), goal], face_travel=False,
                      speed=0.25)
        except ActionFailed:
            raise ActionFailed(f"no room to {'back off' if push.back > 0 else 'step in'} "
                               f"{abs(push.back):.2f} m for the push") from None
    sim.set_fingers(0.0, 0.2)
    above = arm.solve(push.pre, push.height + HAND_CLEAR)
    if above is None:
        reach(sim, push.yaw, push.q_pre, speed=0.6)
        return
    reach(sim, push.yaw, above, speed=0.6)  # then straight down: never swept in at the top's height
    sim.move_arm(push.q_pre, speed=0.4)


def lift_clear(sim: Sim) -> None:
    """Raise the hand HAND_CLEAR straight up from where it pushed, before folding the arm (a
    fold from low over a table drags the hand across its top)."""
    fwd, h = arm.forward_kinematics(sim.arm_q())
    q = arm.solve(fwd, h + HAND_CLEAR)
    if q is not None:
        try:
            sim.move_arm(q, speed=0.4)
        except ActionFailed:
            pass  # the fold below still tries


@handler("PushWithArm")
def push_with_arm(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    """Closed fingers low on the object's near face, then the arm extends `distance` along the
    robot's heading (the base stays put, so a table edge in front does not stop it); what the
    arm cannot reach the base drives. When the sub-task's target is a person (a pull of what the
    gripper cannot hold, rules/needs.clp), the robot stands on the object's far side from them
    (target "far-side:PERSON", sim/targets.py) and the push goes toward them, stopping
    PERSON_CLEARANCE short."""
    distance = number(req.value, 0.3)
    if sim.arm.holding:
        raise ActionFailed(f"holding {sim.arm.holding}: put it down before pushing")
    obj = located_object(sim, req)
    pid = person_id(sim, req, req.target) if req.target else None
    asked, short_of = distance, ""
    if pid is not None:
        room, short_of = _room_toward(sim, obj, pid)
        distance = min(distance, room)
    push = plan_push(sim, obj, distance)
    approach_push(sim, push)
    start = sim.obj_pos(obj)
    _extend_arm(sim, push.pre, push.contact + push.distance, push.height)
    sim.settle(0.2)
    _drive_rest(sim, obj, start, push.distance, +1.0)
    lift_clear(sim)
    stow(sim)
    out = _moved(sim, obj, start, push.distance)
    if pid is not None:
        px, py = sim.person_xy(pid)
        now, was = sim.obj_pos(obj), start
        out["toward"] = pid
        out["nearer"] = round(math.hypot(was[0] - px, was[1] - py) - math.hypot(now[0] - px, now[1] - py), 3)
        if distance < asked:
            out["stopped_short_of"] = short_of
    return {**out, "to_edge": True} if push.distance < distance else out


PERSON_CLEARANCE = 0.4  # m from a person's centre (their body's radius is 0.17) to the near face of
# what is pushed toward them: it stops at their feet, never against them
FAR_SIDE_SLANT = math.radians(20)  # the robot stands within this of the line beyond the object


def _room_toward(sim: Sim, obj: str, pid: str) -> tuple[float, str]:
    """How far `obj` can be pushed toward person `pid` from where the robot stands, and what
    stops it there: `pid` (PERSON_CLEARANCE from them) or "something in the way" (where it no
    longer slides clear of everything else, _free_run). ActionFailed, before anything moves,
    when the robot is not on the object's far side from them, the object is already that near,
    or something is right in its way."""
    x, y, _ = sim.base_pose()
    pos = sim.obj_pos(obj)
    px, py = sim.person_xy(pid)
    heading = math.atan2(pos[1] - y, pos[0] - x)
    toward = math.atan2(py - pos[1], px - pos[0])
    kind = sim.objects[obj].kind.replace("_", " ")
    if abs(wrap(heading - toward)) > FAR_SIDE_SLANT:
        raise ActionFailed(f"not on the far side of the {kind} from {pid}: a push would not send it "
                           f"toward them ({math.degrees(abs(wrap(heading - toward))):.0f} deg off)")
    room = math.hypot(px - pos[0], py - pos[1]) - extent_along(sim, obj, toward) - PERSON_CLEARANCE
    if room < MIN_PUSH:
        raise ActionFailed(f"the {kind} is already as near {pid} as is safe ({max(room, 0.0):.2f} m "
                           "more would bring it against them)", near=round(room, 3))
    run = _free_run(sim, obj, heading, room, spare=(f"person_{pid}", f"hand_{pid}"))
    if run < MIN_PUSH:
        raise ActionFailed(f"the {kind} cannot slide toward {pid}: something stands in its way "
                           f"{run:.2f} m ahead", free=round(run, 3))
    return run, (pid if run >= room else "something in the way")


SLIDE_STEP = 0.02  # m between the positions of a floor slide checked
SLIDE_MARGIN = 0.03  # m the leading face keeps from what it would meet


def _free_run(sim: Sim, obj: str, yaw: float, distance: float, spare: tuple[str, ...] = ()) -> float:
    """How far `obj` slides along `yaw` (up to `distance`) before its leading face meets a wall,
    furniture or another thing (SLIDE_MARGIN short), or comes within the planner's margin of a
    person other than those in `spare` (the one it is pushed toward keeps PERSON_CLEARANCE)."""
    pos = sim.obj_pos(obj)
    depth = extent_along(sim, obj, yaw)
    half = extent_along(sim, obj, yaw + math.pi / 2)
    grid = sim.grid((obj, *spare), inflate=SLIDE_MARGIN, cell=TIGHT_CELL)
    c, s = math.cos(yaw), math.sin(yaw)
    across = np.linspace(-half, half, max(3, int(2 * half / TIGHT_CELL) + 1))
    run = 0.0
    for k in range(1, int(distance / SLIDE_STEP) + 1):
        ahead = depth + k * SLIDE_STEP
        if not all(grid.free(pos[0] + ahead * c - t * s, pos[1] + ahead * s + t * c) for t in across):
            return run
        run = k * SLIDE_STEP
    return distance


@handler("PullWithArm")
def pull_with_arm(sim: Sim, req: ActionRequest) -> dict[str, Any]:
    """The base backs up `distance` with the held object, or as far as it still stands wholly
    on the top it was taken from (a bottle near a nightstand's edge); Release then sets it down
    that much nearer than it stood. Fails, before moving, when that is less than MIN_PUSH."""
    asked = number(req.value, 0.3)
    obj = held_object(sim)
    room, top = _pull_room(sim, obj)
    distance = min(asked, room)
    if distance < MIN_PUSH:
        raise ActionFailed(f"{obj} stands at the {top}'s near edge: pulling it closer would take it "
                           f"off (it can come {max(room, 0.0):.2f} m)", edge=round(room, 3))
    start = sim.obj_pos(obj)
    _drive_rest(sim, obj, start, distance, -1.0)
    out = _moved(sim, obj, start, distance)
    taken = sim.arm.taken_from
    if taken is not None:
        now = sim.obj_pos(obj)
        sim.arm.set_down = (taken[0] + float(now[0] - start[0]), taken[1] + float(now[1] - start[1]))
    return {**out, "to_edge": True} if distance < asked else out


def _pull_room(sim: Sim, obj: str) -> tuple[float, str]:
    """How far the held object can come toward the base and still stand wholly on the top it
    was taken from (FOOTPRINT_MARGIN and a centimetre inside its near edge), and that top's id;
    (inf, "") when it came from the floor."""
    at = sim.arm.taken_from
    if at is None:
        return math.inf, ""
    top = _support(sim, obj, at[2] - sim.objects[obj].half_height, at=at[:2])
    if top is None:
        return math.inf, ""
    toward = sim.base_pose()[2] + math.pi
    half = extent_along(sim, obj, toward)
    return _to_edge(top.rect, at[0], at[1], toward) - half - FOOTPRINT_MARGIN - 0.01, top.id


def _drive_rest(sim: Sim, obj: str, start: np.ndarray, distance: float, sign: float) -> None:
    """Drive the base along its heading for what the object has not moved yet (the measured
    displacement decides, so a drive cut short is no failure here)."""
    rest = distance - float(np.linalg.norm((sim.obj_pos(obj) - start)[:2]))
    if rest > 0.02:
        drive_straight(sim, sign * rest, only_if_free=False)


def drive_straight(sim: Sim, distance: float, *, only_if_free: bool = True) -> bool:
    """Drive the base `distance` m along its heading (negative: back), still facing the same
    way; with `only_if_free`, only if the spot it ends at is free. False when it did not get
    there (or did not go)."""
    x, y, yaw = sim.base_pose()
    goal = (x + distance * math.cos(yaw), y + distance * math.sin(yaw))
    if only_if_free and not sim.grid().free(*goal):
        return False
    try:
        sim.drive([(sim.ctrl_of("base_x"), sim.ctrl_of("base_y")), goal], face_travel=False,
                  speed=0.25)
    except ActionFailed:
        return False
    return True


def _moved(sim: Sim, obj: str, start: np.ndarray, distance: float) -> dict[str, Any]:
    sim.settle(0.3)
    pos = sim.obj_pos(obj)
    moved = float(np.linalg.norm((pos - start)[:2]))
    sim.belief.seen_at[obj] = pos
    if sim.arm.holding != obj:
        sim.belief.room[obj] = sim.world.room_at(pos[0], pos[1])
    if moved < 0.5 * distance:
        raise ActionFailed(f"{obj} moved only {moved:.2f} m of {distance:.2f} m", moved=round(moved, 3))
    return {"object": obj, "moved": round(moved, 3)}


def _support(sim: Sim, obj: str, bottom: float,
             at: tuple[float, float] | None = None) -> Furniture | None:
    """The furniture top `obj` stands on, its bottom at `bottom` (where it is, or `at`; None:
    the floor)."""
    x, y = at if at is not None else sim.obj_pos(obj)[:2]
    return next((f for f in sim.world.furniture
                 if f.rect[0] <= x <= f.rect[2] and f.rect[1] <= y <= f.rect[3]
                 and abs(f.height - bottom) < 0.03), None)


def _to_edge(rect: tuple[float, float, float, float], x: float, y: float, yaw: float) -> float:
    """Distance from (x, y) inside `rect` to its edge along heading `yaw`."""
    c, s = math.cos(yaw), math.sin(yaw)
    out = math.inf
    if c > 1e-9:
        out = min(out, (rect[2] - x) / c)
    elif c < -1e-9:
        out = min(out, (rect[0] - x) / c)
    if s > 1e-9:
        out = min(out, (rect[3] - y) / s)
    elif s < -1e-9:
        out = min(out, (rect[1] - y) / s)
    return out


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
    drawn = _draw_shut(sim, t.id) if not want_open else {}
    handle = handle_point(sim, t.id)
    yaw, q = solve_at(sim, handle)
    q["wrist_roll"] = math.pi / 2  # fingers one above the other: none pokes the panel from a slant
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
    info = {"door": t.id, "angle_deg": round(math.degrees(angle), 1), "open": abs(angle) > 0.5, **drawn}
    if not done:
        if abs(angle - start) < math.radians(5):
            raise ActionFailed("door stuck", "stuck", **info)
        raise ActionFailed(f"door {t.id} did not {'open' if want_open else 'close'} fully", "stuck", **info)
    return info


DRAWS = 3  # times an open panel no spot lets the arm push is drawn toward the robot, at most


def _draw_shut(sim: Sim, door: str) -> dict[str, Any]:
    """A panel open toward where the robot stands (nowhere behind it to push from): drawn past
    the robot's bearing, from the spot nearest the wall that holds it, until a spot to push it
    shut from is free (sim/door_pull.py); {} when the robot stands where it pushes."""
    drawn: dict[str, Any] = {}
    for _ in range(DRAWS):
        if not on_pull_side(sim, door):
            break
        drawn = pull_past(sim, door)
        path, yaw = plan_to(sim, resolve(sim, ActionRequest("SwingDoor", target=f"door:{door}")))
        sim.drive(path, final_yaw=yaw)
    return drawn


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
