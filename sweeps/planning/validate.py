"""The one validator every system's plan goes through, in one normal form.

A plan is a sequence of steps: ("move", from, to), ("pick", object), ("place", object) or
("handover", object). The validator simulates it on the problem: a move must leave the
robot's current room along a door; pick needs an empty hand and the object in the robot's
room; handover needs the held object and the user in the robot's room. The plan is valid when
the user ends up holding the problem's target.
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from sweeps.planning.houses import Problem

Step = tuple[str, ...]


@dataclass(frozen=True)
class Verdict:
    ok: bool
    length: int
    reason: str = ""


def validate(problem: Problem, steps: Sequence[Step]) -> Verdict:
    doors = {frozenset(d) for d in problem.doors}
    where = {o.id: o.room for o in problem.objects}
    robot = problem.robot_room
    held: str | None = None
    given: str | None = None

    def bad(i: int, why: str) -> Verdict:
        return Verdict(False, len(steps), f"step {i + 1} {steps[i]}: {why}")

    for i, step in enumerate(steps):
        op, args = step[0], step[1:]
        if op == "move":
            src, dst = args
            if src != robot:
                return bad(i, f"the robot is in {robot}, not {src}")
            if frozenset((src, dst)) not in doors:
                return bad(i, f"no door joins {src} and {dst}")
            robot = dst
        elif op == "pick":
            (obj,) = args
            if held is not None:
                return bad(i, f"the hand already holds {held}")
            if where.get(obj) != robot:
                return bad(i, f"{obj} is not in {robot}")
            held, where[obj] = obj, ""
        elif op == "place":
            (obj,) = args
            if held != obj:
                return bad(i, f"the robot does not hold {obj}")
            held, where[obj] = None, robot
        elif op == "handover":
            (obj,) = args
            if held != obj:
                return bad(i, f"the robot does not hold {obj}")
            if robot != problem.user_room:
                return bad(i, f"the user is in {problem.user_room}, the robot in {robot}")
            held, given = None, obj
        else:
            return bad(i, f"unknown step {op!r}")
    if given != problem.target:
        return Verdict(False, len(steps), f"the user ends holding {given!r}, not {problem.target!r}")
    return Verdict(True, len(steps))
