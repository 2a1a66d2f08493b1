"""The bring task in PDDL through Unified Planning: move, pick, place, handover; doors as connections.

The domain is engine/export/bring_domain.pddl (types room and item; `connected` holds both
directions of every door), the problem engine/export/pddl.py's for the house. The goal is that
the user holds the coke. Unified Planning hands the problem to Fast Downward (lama-first) or
pyperplan; the plan comes back in the validator's normal form.
"""
from __future__ import annotations

import unified_planning.shortcuts as ups
from unified_planning.engines import PlanGenerationResultStatus
from unified_planning.io import PDDLReader

from engine.export import pddl
from sweeps.planning.houses import Problem
from sweeps.planning.validate import Step

ENGINES = {"fast-downward": "fast-downward", "pyperplan": "pyperplan"}


def build(problem: Problem) -> ups.Problem:
    """The UP problem for a house (not timed: the planners' work starts at solve): the domain is
    engine/export/bring_domain.pddl, the one `idro export --format pddl` writes problems against."""
    goal = [f"(user_has {pddl.name(problem.target)})"]
    text = pddl.problem_text("bring", problem.world(), problem.user_room, goal)
    return PDDLReader().parse_problem_string(pddl.domain_text(), text)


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
