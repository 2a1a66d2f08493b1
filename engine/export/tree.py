"""One tree for every behaviour-tree format: sub-tasks as Sequences, recovery as Fallbacks.

A step with a recovery route is guarded: `Fallback(RetryUntilSuccessful(num_attempts=RETRIES+1,
the steps from the route's target to it), [each repair the run made: the steps from its resume
point], ask to try again: the confirmation, then those steps once more)`. The whole plan sits
in `Fallback(plan, Sequence(SafeStop, AlwaysFailure))`: a failure stops the robot safely and
fails the tree, as the Robot Task Manager does. Routes that cross (one starts inside another
and ends after it) are widened to start where the outer one starts: a tree nests, routes may not.
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from functools import cache
from pathlib import Path
from typing import Any

import yaml

from engine.export.model import CONFIRM, ExportPlan, Part, Step

SEQUENCE, FALLBACK, RETRY, ACTION, SAFE_STOP, FAILURE, FACTS = (
    "Sequence", "Fallback", "Retry", "Action", "SafeStop", "Failure", "Facts")


@dataclass(frozen=True)
class Node:
    kind: str
    name: str
    children: tuple[Node, ...] = ()
    attempts: int = 0  # Retry: the most attempts of its child
    step: Step | None = None  # Action
    part: Part | None = None  # Action: its sub-task
    facts: tuple[tuple[str, str], ...] = ()  # Facts: the plan's blackboard entries

    def leaves(self) -> list[Node]:
        return [self] if self.kind == ACTION else [x for c in self.children for x in c.leaves()]


@cache
def wording() -> dict[str, Any]:
    return yaml.safe_load((Path(__file__).parent / "export.yaml").read_text(encoding="utf-8"))


@dataclass(frozen=True)
class _Span:
    start: int
    end: int  # the guarded step's index in the flat plan


def build(plan: ExportPlan) -> Node:
    flat = plan.steps()
    spans = _spans(flat)
    body = _group(_items(flat, spans, 0, len(flat) - 1, None), flat, None)
    main = Node(SEQUENCE, plan.case_id or "plan",
                (Node(FACTS, "plan facts", facts=(("state", plan.state), ("user", plan.user))), *body))
    stop = Node(SEQUENCE, "stop safely", (Node(SAFE_STOP, "stop safely"), Node(FAILURE, "task failed")))
    return Node(FALLBACK, f"run {plan.case_id or 'plan'}", (main, stop))


def _spans(flat: list[tuple[Part, Step]]) -> dict[int, _Span]:
    """Each guarded step's span: from its earliest way back (route target, repair resume) to it."""
    index = {s.key: i for i, (_, s) in enumerate(flat)}
    spans: dict[int, _Span] = {}
    for i, (_, s) in enumerate(flat):
        backs = ([s.route.target] if s.route else []) + [r.resume for r in s.repairs]
        starts = [index[b] for b in backs if b in index and index[b] <= i]
        if starts:
            spans[i] = _Span(min(starts), i)
    changed = True
    while changed:  # widen crossing spans until they nest
        changed = False
        for a in list(spans.values()):
            for end, b in list(spans.items()):
                if a.start < b.start <= a.end < b.end:
                    spans[end] = _Span(a.start, b.end)
                    changed = True
    return spans


def _items(flat: list[tuple[Part, Step]], spans: dict[int, _Span], lo: int, hi: int,
           skip: int | None) -> list[tuple[Node, frozenset[int]]]:
    """The nodes for flat[lo..hi], each with the sub-tasks it covers; `skip`: the guard being built."""
    out: list[tuple[Node, frozenset[int]]] = []
    i = lo
    while i <= hi:
        inner = [s for e, s in spans.items() if s.start == i and e <= hi and e != skip]
        if inner:
            span = max(inner, key=lambda s: s.end)
            out.append((_guard(flat, spans, span), frozenset(p.id for p, _ in flat[span.start:span.end + 1])))
            i = span.end + 1
        else:
            part, step = flat[i]
            out.append((Node(ACTION, _label(step), step=step, part=part), frozenset({part.id})))
            i += 1
    return out


def _group(items: list[tuple[Node, frozenset[int]]], flat: list[tuple[Part, Step]],
           within: int | None) -> tuple[Node, ...]:
    """Consecutive nodes of one sub-task under that sub-task's Sequence."""
    parts = {p.id: p for p, _ in flat}
    out: list[Node] = []
    run: list[Node] = []
    run_part: int | None = None
    for node, covers in [*items, (None, frozenset())]:
        one = next(iter(covers)) if len(covers) == 1 else None
        if run and (one is None or one != run_part):
            if run_part == within:
                out.extend(run)
            else:
                p = parts[run_part]
                out.append(Node(SEQUENCE, f"{p.id} {p.name}" + (f" {p.target}" if p.target else ""),
                                tuple(run)))
            run, run_part = [], None
        if node is None:
            break
        if one is None:
            out.append(node)
        else:
            run.append(node)
            run_part = one
    return tuple(out)


def _guard(flat: list[tuple[Part, Step]], spans: dict[int, _Span], span: _Span) -> Node:
    """The Fallback that recovers the step at span.end (see the module docstring)."""
    _, step = flat[span.end]
    own = step.subtask if all(p.id == step.subtask for p, _ in flat[span.start:span.end + 1]) else None

    def steps_from(start: int, name: str) -> Node:
        body = _group(_items(flat, spans, start, span.end, span.end), flat, own)
        return Node(SEQUENCE, name, body)

    start_key = flat[span.start][1].key
    branches: list[Node] = []
    if step.route:
        retry = steps_from(span.start, f"{start_key} to {step.key}")
        branches.append(Node(RETRY, f"retry from {step.route.target}", (retry,),
                             attempts=step.route.retries + 1))
    else:
        branches.append(steps_from(span.start, f"{start_key} to {step.key}"))
    index = {s.key: i for i, (_, s) in enumerate(flat)}
    changed = flat
    for r in step.repairs:  # each with what it and the repairs before it changed
        changed = _changed(changed, r.changes)
        again = Node(SEQUENCE, f"{r.resume} to {step.key}",
                     _group(_items(changed, spans, index.get(r.resume, span.start), span.end, span.end),
                            changed, own))
        node = Node(RETRY, f"repair {r.rule}", (again,), attempts=r.times) if r.times > 1 else \
            Node(SEQUENCE, f"repair {r.rule}", (again,))
        branches.append(node)
    if step.route:
        question = step.ask or wording()["retry_question"].format(action=step.name)
        ask = Step(step.subtask, 0, CONFIRM, question, asked_by="ask-to-retry-when-recovery-exhausted")
        part = flat[span.end][0]
        branches.append(Node(SEQUENCE, "ask to try again",
                             (Node(ACTION, _label(ask), step=ask, part=part),
                              steps_from(span.start, f"{start_key} to {step.key} once more"))))
    return Node(FALLBACK, f"recover {step.key} {step.name}", tuple(branches))


def _changed(flat: list[tuple[Part, Step]], changes: tuple[tuple[int, str, str], ...]
             ) -> list[tuple[Part, Step]]:
    """The plan as a repair left it: its sub-tasks' new targets and objects."""
    if not changes:
        return flat
    parts = {p.id: p for p, _ in flat}
    for sid, key, value in changes:
        if sid in parts:
            parts[sid] = replace(parts[sid], **{key: value})
    return [(parts[p.id], s) for p, s in flat]


def _label(step: Step) -> str:
    return f"{step.key} {step.name}"
