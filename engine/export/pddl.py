"""The plan's task as a PDDL problem: the world model's facts now and the task's goal, against
the planning study's domain (bring_domain.pddl, which sweeps/planning reads too).

Unified Planning (the `bench` extra) is imported only by `solve`.
"""
from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from functools import cache
from pathlib import Path

from engine.errors import IdroError
from engine.export.model import ExportPlan
from engine.export.tree import wording
from engine.robot import ObjectFact, WorldFacts
from engine.target import Target
from engine.world import WorldModel

DOMAIN = Path(__file__).with_name("bring_domain.pddl")
PLACING = ("Place_object", "Throw_object")  # the sub-tasks whose target is where the object goes


@cache
def domain_text() -> str:
    return DOMAIN.read_text(encoding="utf-8")


def name(text: str) -> str:
    """A PDDL name for an id ("living_room", "coke_can")."""
    out = re.sub(r"[^a-z0-9_-]", "_", text.lower())
    return out if out[:1].isalpha() else f"x{out}"


def problem_text(problem: str, world: WorldFacts, user_room: str, goal: Sequence[str]) -> str:
    """A problem of the domain: rooms, items, doors as connections, where everything is."""
    rooms = [name(r) for r in world.rooms]
    items = [name(o.id) for o in world.objects]
    init = [f"(robot_at {name(world.robot_room)})"]
    for d in world.doors:
        a, b = (name(r) for r in d.rooms)
        init += [f"(connected {a} {b})", f"(connected {b} {a})"]
    held = [o for o in world.objects if o.held]
    init += [f"(holding {name(o.id)})" if o.held else f"(at {name(o.id)} {name(o.room)})"
             for o in world.objects if o.room in world.rooms or o.held]
    if not held:
        init.append("(hand_empty)")
    if user_room:
        init.append(f"(user_at {name(user_room)})")
    objects = f"    {' '.join(rooms)} - room" + (f"\n    {' '.join(items)} - item" if items else "")
    lines = "\n    ".join(init)
    return (f"(define (problem {name(problem)})\n  (:domain bring)\n  (:objects\n{objects})\n"
            f"  (:init\n    {lines})\n  (:goal (and {' '.join(goal)})))\n")


def to_pddl(plan: ExportPlan, world: WorldFacts, places: Mapping[str, str] | None = None) -> str:
    """The PDDL problem of the plan's task in `world` (as the engine's world model lets a plan see
    it); `places` maps a place (shelf, wastebasket) to its room. IdroError when the domain cannot
    state the task's goal."""
    goals = stateable(plan)
    world = WorldModel().observe_facts(world)  # what a plan may act on: not a person's, not thrown away
    obj = _the_object(plan, world)
    person = _person(plan)
    user_room = world.people.get(person, "") if person != plan.user or not plan.location else plan.location
    values = {"object": name(obj.id), "object_room": name(obj.room),
              "destination_room": name(_destination(plan, world, places or {}))}
    goal = [g.format(**values) for g in goals[plan.task_category]]
    return problem_text(plan.case_id or "plan", world, user_room, goal)


def stateable(plan: ExportPlan) -> dict[str, list[str]]:
    """The goal templates, when the domain can state the plan's task; else IdroError."""
    goals = wording()["pddl_goals"]
    if plan.task_category not in goals:
        raise IdroError(f"the planning domain (move, pick, place, handover) states no goal for a "
                        f"{plan.task_category or 'unknown'} task; export it as btcpp or "
                        f"pytrees (PDDL goals: {', '.join(goals)})")
    return goals


def _the_object(plan: ExportPlan, world: WorldFacts) -> ObjectFact:
    kind = [o for o in world.objects if o.kind == plan.obj]
    best = [o for o in kind if o.state == plan.state] or kind
    if not best:
        raise IdroError(f"the world has no {plan.obj or 'object'} for {plan.case_id}; load a world "
                        "that has one (--world)")
    return best[0]


def _person(plan: ExportPlan) -> str:
    """Whom the object goes to: the hand-over's target ("user": the plan's user)."""
    for part in plan.parts:
        if part.name == "Handover_object" and part.target:
            return plan.user if Target.parse(part.target).is_speaker else part.target
    return plan.user


def _destination(plan: ExportPlan, world: WorldFacts, places: Mapping[str, str]) -> str:
    for part in plan.parts:
        if part.name in PLACING and part.target:
            room = part.target if part.target in world.rooms else places.get(part.target, "")
            if not room:
                raise IdroError(f"{plan.case_id} puts the object at {part.target!r}, which is no room "
                                "or place of this world; load a world that has it (--world)")
            return room
    return world.robot_room


def solve(problem: str, engine: str = "pyperplan", timeout: float = 30.0) -> list[str] | None:
    """A plan for the problem from a PDDL planner through Unified Planning ("(move a b)" steps),
    None when it finds none. Needs the `bench` extra (unified-planning, up-pyperplan)."""
    try:
        import unified_planning.shortcuts as ups
        from unified_planning.io import PDDLReader
    except ImportError as exc:
        raise IdroError("Unified Planning is not installed; `pip install 'idro[bench]'` to solve "
                        "the problem") from exc
    ups.get_environment().credits_stream = None
    up_problem = PDDLReader().parse_problem_string(domain_text(), problem)
    with ups.OneshotPlanner(name=engine) as planner:
        result = planner.solve(up_problem, timeout=timeout)
    if result.plan is None:
        return None
    return [f"({a.action.name} {' '.join(str(p) for p in a.actual_parameters)})" for a in result.plan.actions]
