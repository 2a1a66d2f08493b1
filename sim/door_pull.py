"""Pulling an open door shut: for a panel open against a corner or a wall where no spot lets
the arm push it (nothing fits behind it, nor beyond its free end), the robot stands on the side
the panel swings toward, out of its sweep, takes the handle and draws it shut, the hand leading
the panel step by step, turning the base to keep the handle in the arm's plane, as a person
pulls a door closed behind them."""
from __future__ import annotations

import math

import numpy as np

from sim import arm
from sim.core import ActionFailed, Sim
from sim.reach import reach, solve_at, stow

OUT_OF_SWEEP = (0.32, 0.4, 0.48)  # m beyond the panel's free end the base centre stands
SPOT_ANGLES = range(15, 85, 5)  # deg from the closed panel toward the open one
REACH = (0.3, 0.82)  # m from the base centre the handle may be, at 1 m (sim/arm.py solve)
PULL_STEPS = 8  # the hand leads the panel in this many steps
HANDLE_LEAD = 0.07  # m off the panel's face, on the robot's side, the hand keeps at the handle
GRIP_IN = 0.05  # m in from the free end where the hand holds the panel
PAST = math.radians(15)  # how far past the robot's bearing the panel is drawn before it is pushed
HOLD = 0.12  # m: farther than this from the handle, the hand has lost it


def _frame(sim: Sim, door: str) -> tuple[np.ndarray, float, float, float, float]:
    """The hinge, the closed panel's heading, the hinge angle now, the distances from the hinge
    of where the hand takes hold (just in from the free end: the arm comes from beyond it, so
    no part of the panel swings into the arm) and of the free end."""
    body = sim.data.body(f"door_{door}")
    rot = body.xmat.reshape(3, 3)
    angle = sim.q(f"door_{door}")
    closed = math.atan2(rot[1, 0], rot[0, 0]) - angle
    hinge = body.xpos[:2].copy()
    end = float(np.linalg.norm(sim.site_pos(f"handle_{door}")[:2] - hinge)) / 0.85 + 0.03
    return hinge, closed, angle, end - GRIP_IN, end


def _handle_at(hinge: np.ndarray, closed: float, phi: float, r: float) -> np.ndarray:
    return hinge + r * np.array([math.cos(closed + phi), math.sin(closed + phi)])


def pull_spots(sim: Sim, door: str) -> tuple[tuple[tuple[float, float], ...], ...]:
    """Rings of spots out of the open panel's sweep, on the side it closes toward, from which the
    hand holds the panel's end while it is drawn to PAST the spot's own bearing (then it is
    pushed, or drawn again from a spot nearer the wall): the smallest bearing first, as each
    draws it farther; () for a shut door."""
    hinge, closed, angle, r, end = _frame(sim, door)
    if abs(angle) <= 0.5:
        return ()
    sign = math.copysign(1.0, angle)
    rings = []
    for deg in SPOT_ANGLES:
        bearing = math.radians(deg)
        if bearing + PAST >= abs(angle) - math.radians(5):
            break
        ring = []
        psi = closed + sign * bearing
        arc = [_handle_at(hinge, closed, sign * (bearing + PAST + (abs(angle) - bearing - PAST) * k / 6), r)
               for k in range(7)]
        for extra in OUT_OF_SWEEP:
            spot = hinge + (end + extra) * np.array([math.cos(psi), math.sin(psi)])
            if all(REACH[0] <= float(np.linalg.norm(h - spot)) <= REACH[1] for h in arc):
                ring.append((float(spot[0]), float(spot[1])))
        rings.append(tuple(ring))
    return tuple(rings)


def _bearing(sim: Sim, hinge: np.ndarray, closed: float) -> tuple[float, float]:
    """The robot's distance from the hinge and its bearing from the shut panel's line."""
    x, y, _ = sim.base_pose()
    rel = np.array([x, y]) - hinge
    return float(np.linalg.norm(rel)), math.remainder(math.atan2(rel[1], rel[0]) - closed, 2 * math.pi)


def on_pull_side(sim: Sim, door: str) -> bool:
    """Whether the robot stands where the open panel swings toward, beyond its free end, short
    of the panel's bearing by more than PAST (so it must be drawn before it can be pushed)."""
    hinge, closed, angle, _, end = _frame(sim, door)
    if abs(angle) <= 0.5:
        return False
    dist, bearing = _bearing(sim, hinge, closed)
    return dist > end + 0.2 and 0 < bearing * math.copysign(1.0, angle) < abs(angle) - PAST


def pull_past(sim: Sim, door: str) -> dict[str, float]:
    """Take hold of the panel just in from its free end and draw it toward the robot until it
    has swung PAST the robot's own bearing, the hand a step ahead of it each time; the rest of
    the way it is pushed shut from the same spot (SwingDoor)."""
    joint = f"door_{door}"
    hinge, closed, angle, r, _ = _frame(sim, door)
    x, y, _ = sim.base_pose()
    goal = math.copysign(abs(_bearing(sim, hinge, closed)[1]) + PAST, angle)

    def hand_point(phi: float) -> tuple[float, float, float]:  # off the face on the robot's side
        h = _handle_at(hinge, closed, phi, r)
        n = np.array([-math.sin(closed + phi), math.cos(closed + phi)])
        if float(n @ (np.array([x, y]) - h)) < 0:
            n = -n
        h = h + HANDLE_LEAD * n
        return (float(h[0]), float(h[1]), 1.0)

    yaw, q = solve_at(sim, hand_point(angle))
    q["wrist_roll"] = math.pi / 2
    reach(sim, yaw, q, speed=0.7)
    sim.settle(0.2)
    sp = sim.ctrl_of(joint)
    for k in range(1, PULL_STEPS + 1):
        phi = angle + (goal - angle) * k / PULL_STEPS
        yaw, q = solve_at(sim, hand_point(phi))
        q["wrist_roll"] = math.pi / 2
        sim.turn_to(yaw)
        sim.move_arm(q, speed=0.5)
        while abs(phi - sp) > 1e-6:  # the panel follows the hand
            sp += max(-0.016, min(0.016, phi - sp))
            sim.ctrl(joint, sp)
            sim.tick()
        sim.settle(0.3)  # the panel catches up with its set-point
        off = float(np.linalg.norm(sim.grasp_point()[:2] - np.array(hand_point(sim.q(joint))[:2])))
        if off > HOLD:  # the hand is no longer at the panel: it did not follow
            _release(sim)
            raise ActionFailed(f"the hand lost hold of door {door} while drawing it shut", "stuck",
                               off=round(off, 3), step=k)
    _release(sim)
    return {"drawn_to_deg": round(math.degrees(sim.q(joint)), 1)}
def _release(sim: Sim) -> None:
    """Let go of the handle: draw the hand back toward the base before folding the arm."""
    f, h = arm.forward_kinematics(sim.arm_q())
    q = arm.solve(max(f - 0.15, 0.3), h)
    if q is not None:
        try:
            sim.move_arm(q, speed=0.5)
        except ActionFailed:
            pass
    stow(sim)
