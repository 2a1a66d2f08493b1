"""An open door whose panel stands in the robot's way is swung to its other side, as a person
would: shut from the side it stands in, then pushed open into the other room.

A door is movable: in a narrow passage an open panel may stand in front of another doorway, or
close off the corner behind it. When no way exists with the doors as they stand, the planner
asks whether swinging one open door (never the one the task is about, nor a stuck one, nor with
something in the hand or someone led behind) to its other side would give one, judged on the real
model with the panel set there for a moment, then done with the arm (SwingDoor; drawn shut
when nothing fits behind the panel to push it: sim/door_pull.py). The door stays
open, so it is left as found: open; only its panel stands in the other room (the house's rule
that nothing stands within a door-width of the hinge on either side keeps that side free).
"""
from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace

import mujoco

from engine.robot import ActionRequest
from sim.core import ActionFailed, Sim
from sim.planning import TIGHT_CELL, TIGHT_INFLATE, reachable
from sim.targets import Target, resolve

MAX_DOORS = 3  # open doors tried, nearest first: a passage has few
OPENS_UP = 0.1  # m2 of free floor beyond a panel that makes it worth swinging


def _movable(sim: Sim, avoid: str) -> list[str]:
    """The open doors that may be swung and whose panel closes off floor the robot could reach
    without it (a cheap look at the base's own grid first), nearest the robot first."""
    stuck = {d.id for d in sim.world.doors if d.stuck} | {f.door for f in sim.faults.of("stuck_door")}
    x, y, _ = sim.base_pose()
    doors = [d for d in sim.world.doors if d.id != avoid and d.id not in stuck
             and abs(sim.q(f"door_{d.id}")) > 0.5]
    doors.sort(key=lambda d: math.hypot(d.at[0] - x, d.at[1] - y))
    now = sim.grid(inflate=TIGHT_INFLATE, cell=TIGHT_CELL)
    start = now.nearest_free(x, y, 0.3)
    if start is None:
        return []
    closed_off = ~now.blocked & ~reachable(now, start)  # free floor the robot cannot get to now
    out = []
    for d in doors:
        without = sim.grid((f"door_{d.id}",), inflate=TIGHT_INFLATE, cell=TIGHT_CELL)
        if int((reachable(without, start) & closed_off).sum()) > OPENS_UP / TIGHT_CELL ** 2:
            out.append(d.id)
    return out[:MAX_DOORS]


def _would_work(sim: Sim, door: str, works: Callable[[], bool]) -> bool:
    """Whether `works()` holds with the door's panel standing open in its other room; the model,
    the people and the planner's notes are as they were afterwards."""
    m, d = sim.model, sim.data
    joint = m.joint(f"door_{door}")
    adr = int(joint.qposadr[0])
    saved = (d.qpos[adr], d.mocap_pos.copy(), d.mocap_quat.copy(), list(sim.people.made_way))
    d.qpos[adr] = -saved[0]
    mujoco.mj_forward(m, d)
    try:
        ok = works()
    except ActionFailed:
        ok = False
    finally:
        d.qpos[adr], d.mocap_pos[:], d.mocap_quat[:] = saved[0], saved[1], saved[2]
        sim.people.made_way = saved[3]
        mujoco.mj_forward(m, d)
    return ok


def _panel_room(sim: Sim, door: str) -> str:
    """The room the open panel stands in (its middle's)."""
    body = sim.data.body(f"door_{door}")
    mid = body.xpos[:2] + body.xmat.reshape(3, 3)[:2, 0] * 0.4
    return sim.world.room_at(float(mid[0]), float(mid[1]))


def _go_to(sim: Sim, target: Target, plan: Callable[[Target], tuple[list, float]]) -> None:
    path, yaw = plan(target)
    if not sim.arm_stowed():
        from sim.reach import stow
        stow(sim)
    sim.drive(path, final_yaw=yaw)


def _swing_over(sim: Sim, door: str, plan: Callable[[Target], tuple[list, float]]) -> None:
    """Shut the door from the room its panel stands in, then push it open into the other one
    from the same room."""
    from sim.registry import handlers

    swing = handlers()["SwingDoor"]
    side = _panel_room(sim, door)
    req = ActionRequest("SwingDoor", value="close", target=f"door:{door}")
    _go_to(sim, resolve(sim, req), plan)
    swing(sim, req)
    target = resolve(sim, req)  # shut now: spots on both sides; keep to the panel's side
    rings = tuple(tuple(s for s in ring if sim.world.room_at(*s) == side) for ring in target.spots)
    _go_to(sim, replace(target, spots=rings), plan)
    if sim.world.room_at(*sim.base_pose()[:2]) != side:
        raise ActionFailed(f"the {door.replace('_', ' ')} door: no room to push it open the other way")
    swing(sim, replace(req, value="open"))


def swing_aside(sim: Sim, works: Callable[[], bool], plan: Callable[[Target], tuple[list, float]],
                avoid: str = "") -> str | None:
    """Swing the first open door whose panel, standing in its other room, lets `works()` hold;
    its id, or None when no door does (nothing moved). `plan` plans the way to a door."""
    if sim.arm.holding or sim.people.follower:  # a held thing, or someone led close behind
        return None
    for door in _movable(sim, avoid):
        if _would_work(sim, door, works):
            _swing_over(sim, door, plan)
            sim.route.swung = [*sim.route.swung, door]
            return door
    return None
