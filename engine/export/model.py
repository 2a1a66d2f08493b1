"""The plan to export, from a case or from a run: sub-tasks of steps, each with its recovery.

A step's `route` is the case's ONFAILURE (retry from an earlier step, bounded); its `repairs`
are what the task model did in a run when recovery ran out (rules/repair.clp), kept as a
second way back. Both become the tree's own structure (engine/export/tree.py).
"""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import asdict, dataclass
from typing import Any

from engine.reuse.plan import Plan
from engine.rtdl.model import Case, Recovery

CONFIRM = "AskUserConfirmation"  # the taxonomy's yes/no question: a confirmation is its own node


@dataclass(frozen=True)
class Repair:
    rule: str  # the rules/repair.clp rule that repaired the plan
    resume: str  # "SUBTASK.ACTION" where the run went on
    times: int = 1  # how often the run took it
    # what it changed in sub-tasks kept: (sub-task id, "target" | "obj", the new value)
    changes: tuple[tuple[int, str, str], ...] = ()


@dataclass(frozen=True)
class Step:
    subtask: int
    id: int
    name: str  # a taxonomy action
    value: str = ""
    route: Recovery | None = None
    repairs: tuple[Repair, ...] = ()
    asked_by: str = ""  # a confirmation the cognitive models put in the run: the rule (id < 0)
    ask: str = ""  # the retry question a run asked when this step's recovery ran out
    answer: str = ""  # what the user answered the run's confirmation (the tree goes on on the same)

    @property
    def key(self) -> str:
        return f"{self.subtask}.{self.id}" if self.id > 0 else f"{self.subtask}.q{-self.id}"


@dataclass(frozen=True)
class Part:
    """A sub-task: a Sequence of its steps."""

    id: int
    name: str
    target: str = ""
    obj: str = ""
    steps: tuple[Step, ...] = ()


@dataclass(frozen=True)
class ExportPlan:
    case_id: str
    task_category: str
    obj: str
    state: str
    user: str  # whom "user" targets mean: the case's Identity, or the run's speaker
    parts: tuple[Part, ...]
    location: str = ""  # where the user is: the case's Location, or the command's
    source: str = "case"  # case | run
    outcome: str = ""  # a run's outcome

    def steps(self) -> list[tuple[Part, Step]]:
        return [(p, s) for p in self.parts for s in p.steps]


def from_case(case: Case, cases: Mapping[str, Case] | None = None) -> ExportPlan:
    """A case as it is stored (CASEREF sub-tasks expanded, as the manager would run it)."""
    plan = Plan.from_case(case, cases)
    parts = tuple(
        Part(st.id, st.name, st.target, st.obj,
             tuple(Step(st.id, a.id, a.name, a.value, a.on_failure) for a in st.actions))
        for st in plan.subtasks)
    return ExportPlan(case.id, case.task_category, plan.obj, plan.state,
                      case.feature("Identity") or "", parts, location=case.feature("Location") or "")


def to_dict(plan: ExportPlan) -> dict[str, Any]:
    """Plain data (JSON, a Python literal) that `from_dict` reads back."""
    return asdict(plan)


def from_dict(data: dict[str, Any]) -> ExportPlan:
    def step(s: dict[str, Any]) -> Step:
        route = Recovery(**s["route"]) if s.get("route") else None
        repairs = tuple(Repair(**{**r, "changes": tuple(tuple(c) for c in r.get("changes", ()))})
                        for r in s.get("repairs", ()))
        return Step(**{**s, "route": route, "repairs": repairs})

    parts = tuple(Part(**{**p, "steps": tuple(step(s) for s in p["steps"])}) for p in data["parts"])
    return ExportPlan(**{**data, "parts": parts})
