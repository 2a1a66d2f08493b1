"""The bring task in PDDL through Unified Planning: move, pick, place, handover; doors as connections.

Types room and item; `connected` holds both directions of every door. The goal is that the
user holds the coke. Unified Planning hands the problem to Fast Downward (lama-first) or
pyperplan; the plan comes back in the validator's normal form.
"""
from __future__ import annotations

import unified_planning.shortcuts as ups
from unified_planning.engines import PlanGenerationResultStatus

from sweeps.planning.houses import Problem
from sweeps.planning.validate import Step

ENGINES = {"fast-downward": "fast-downward", "pyperplan": "pyperplan"}


def build(problem: Problem) -> ups.Problem:
    """The UP problem for a house (not timed: the planners' work starts at solve)."""
    Room = ups.UserType("room")
    Item = ups.UserType("item")
    robot_at = ups.Fluent("robot_at", ups.BoolType(), r=Room)
    at = ups.Fluent("at", ups.BoolType(), o=Item, r=Room)
    connected = ups.Fluent("connected", ups.BoolType(), a=Room, b=Room)
    holding = ups.Fluent("holding", ups.BoolType(), o=Item)
    hand_empty = ups.Fluent("hand_empty", ups.BoolType())
    user_at = ups.Fluent("user_at", ups.BoolType(), r=Room)
    user_has = ups.Fluent("user_has", ups.BoolType(), o=Item)

    move = ups.InstantaneousAction("move", src=Room, dst=Room)
    src, dst = move.parameters
    move.add_precondition(robot_at(src))
    move.add_precondition(connected(src, dst))
    move.add_effect(robot_at(src), False)
    move.add_effect(robot_at(dst), True)

    pick = ups.InstantaneousAction("pick", o=Item, r=Room)
    o, r = pick.parameters
    pick.add_precondition(robot_at(r))
    pick.add_precondition(at(o, r))
    pick.add_precondition(hand_empty)
    pick.add_effect(at(o, r), False)
    pick.add_effect(hand_empty, False)
    pick.add_effect(holding(o), True)

    place = ups.InstantaneousAction("place", o=Item, r=Room)
    o, r = place.parameters
    place.add_precondition(robot_at(r))
    place.add_precondition(holding(o))
    place.add_effect(holding(o), False)
    place.add_effect(hand_empty, True)
    place.add_effect(at(o, r), True)

    handover = ups.InstantaneousAction("handover", o=Item, r=Room)
    o, r = handover.parameters
    handover.add_precondition(robot_at(r))
    handover.add_precondition(user_at(r))
    handover.add_precondition(holding(o))
    handover.add_effect(holding(o), False)
    handover.add_effect(hand_empty, True)
    handover.add_effect(user_has(o), True)

    up_problem = ups.Problem("bring")
    for f in (robot_at, at, connected, holding, hand_empty, user_at, user_has):
        up_problem.add_fluent(f, default_initial_value=False)
    for a in (move, pick, place, handover):
        up_problem.add_action(a)
    rooms = {name: ups.Object(name, Room) for name in problem.rooms}
    items = {obj.id: ups.Object(obj.id, Item) for obj in problem.objects}
    up_problem.add_objects(rooms.values())
    up_problem.add_objects(items.values())
    for a, b in problem.doors:
        up_problem.set_initial_value(connected(rooms[a], rooms[b]), True)
        up_problem.set_initial_value(connected(rooms[b], rooms[a]), True)
    for obj in problem.objects:
        up_problem.set_initial_value(at(items[obj.id], rooms[obj.room]), True)
    up_problem.set_initial_value(robot_at(rooms[problem.robot_room]), True)
    up_problem.set_initial_value(user_at(rooms[problem.user_room]), True)
    up_problem.set_initial_value(hand_empty, True)
    up_problem.add_goal(user_has(items[problem.target]))
    return up_problem


SOLVED = (PlanGenerationResultStatus.SOLVED_SATISFICING, PlanGenerationResultStatus.SOLVED_OPTIMALLY)


def solve(up_problem: ups.Problem, engine: str, timeout: float) -> tuple[str, list[Step] | None]:
    """(status, normal-form steps or None) from one planner call bounded by `timeout` seconds."""
    ups.get_environment().credits_stream = None
    with ups.OneshotPlanner(name=ENGINES[engine]) as planner:
        result = planner.solve(up_problem, timeout=timeout)
    if result.status not in SOLVED or result.plan is None:
        return result.status.name.lower(), None
    return "solved", [_normal(a) for a in result.plan.actions]


def _normal(action) -> Step:
    name = action.action.name
    args = [str(p) for p in action.actual_parameters]
    if name == "move":
        return ("move", args[0], args[1])
    return (name, args[0])
