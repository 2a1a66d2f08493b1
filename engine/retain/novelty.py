"""Retain (the paper's step 20): keep the case as performed when it is novel against the RTCD."""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from engine.rtdl.model import (
    AdaptationRecord,
    AtomicAction,
    Case,
    ContextFeature,
    Provenance,
    Recovery,
    SubTask,
)
from engine.understand.query import Query

# Below this normalised distance (0..1) a performed case repeats a stored one unless its
# actions differ: 0.05 is less than any one feature's mismatch (Noise, the lightest at
# weight 2 of 27, alone gives about 0.27), so only identical contexts count as "the same".
NOVELTY_THRESHOLD = 0.05

_CONTEXT = (("Location", "string"), ("Identity", "string"), ("Time", "time"),
            ("Target", "string"), ("Noise", "string"))

Structure = tuple[tuple[str, tuple[tuple[str, str], ...]], ...]


@dataclass(frozen=True)
class Novelty:
    novel: bool
    distance: float  # to the nearest stored case (1.0 when the case base is empty)
    nearest: str | None
    reason: str


def query_context(query: Query, target: str = "", base: Case | None = None) -> tuple[ContextFeature, ...]:
    """CONTEXTINFORMATION from the query; a value the query lacks comes from `base`."""
    c = query.context
    values = {"Location": c.location, "Identity": c.user, "Time": c.time,
              "Target": query.target or target, "Noise": c.noise}
    out = []
    for name, kind in _CONTEXT:
        value = values[name] or (base.feature(name) if base is not None else "") or ""
        if value:
            out.append(ContextFeature(name, kind, value))
    return tuple(out)


def performed_case(base: Case, executed: Sequence[SubTask], query: Query,
                   adaptations: Sequence[Any], new_id: str) -> Case:
    """The case as actually performed: executed sub-tasks renumbered 1..n, context from the query.

    `adaptations` are (model, rule, change) triples or objects with those attributes.
    Recovery routes are renumbered with their sub-tasks; a route whose target was removed
    (or would point forward after renumbering) is dropped.
    """
    records = tuple(_record(a) for a in adaptations)
    return Case(
        id=new_id,
        task_category=query.task_category or base.task_category,
        obj=query.obj or base.obj,
        object_state=query.state or base.object_state,
        container=query.container or base.container,
        context=query_context(query, base.feature("Target") or "", base),
        subtasks=_renumber(executed),
        provenance=Provenance(source="derived", derived_from=base.id,
                              created=datetime.now(UTC).isoformat(timespec="seconds"),
                              adaptations=records),
        description=base.description,
    )


def structure(case: Case) -> Structure:
    """What a case does, without ids: (sub-task name, ((action, value), ...)) per sub-task."""
    return tuple((st.name, tuple((a.name, a.value) for a in st.actions)) for st in case.subtasks)


def novelty(performed: Case, retriever: Any, cases: Mapping[str, Case], feature_model: Any,
            threshold: float = NOVELTY_THRESHOLD) -> Novelty:
    """Novel when every stored case is farther than `threshold`, or every one within it acts differently."""
    if not cases:
        return Novelty(True, 1.0, None, "the case base is empty")
    values = {k: str(v) for k, v in feature_model.case_values(performed).items()}
    matches = [m for m in retriever.retrieve(values, k=len(cases)) if m.case_id != performed.id]
    if not matches:
        return Novelty(True, 1.0, None, "no stored case to compare with")
    nearest = matches[0]
    if nearest.distance > threshold:
        return Novelty(True, float(nearest.distance), nearest.case_id,
                       f"farther than {threshold} from every case (nearest {nearest.case_id} "
                       f"at {nearest.distance:.3f})")
    mine = structure(performed)
    close = [m for m in matches if m.distance <= threshold]
    for m in close:
        other = cases.get(m.case_id)
        if other is not None and structure(other) == mine:
            return Novelty(False, float(m.distance), m.case_id,
                           f"same context and actions as {m.case_id} (distance {m.distance:.3f})")
    return Novelty(True, float(nearest.distance), nearest.case_id,
                   f"as close as {nearest.distance:.3f} to {nearest.case_id} but its actions differ: "
                   + _first_difference(mine, structure(cases[nearest.case_id]))
                   if nearest.case_id in cases else "its actions differ")


def retain(casebase: Any, retriever: Any, performed: Case, novelty: Novelty) -> Path | None:
    """Store a novel case; retrieval sees it at once.

    A retriever subscribed to the case base (`Retriever.attach`) is told by `casebase.add`;
    one that is not is given the case here.
    """
    if not novelty.novel:
        return None
    path = casebase.add(performed)
    if performed.id not in getattr(retriever, "ids", (performed.id,)):
        retriever.add(performed)
    return path


def _record(a: Any) -> AdaptationRecord:
    if isinstance(a, AdaptationRecord):
        return a
    if hasattr(a, "model") and hasattr(a, "rule") and hasattr(a, "change"):
        return AdaptationRecord(str(a.model), str(a.rule), str(a.change))
    model, rule, change = a
    return AdaptationRecord(str(model), str(rule), str(change))


def _renumber(executed: Sequence[SubTask]) -> tuple[SubTask, ...]:
    sub_ids: dict[int, int] = {}
    act_ids: dict[int, dict[int, int]] = {}
    for new_s, st in enumerate(executed, start=1):
        if st.id in sub_ids:  # a repeated id (an inserted sub-task): routes keep the first
            continue
        sub_ids[st.id] = new_s
        act_ids[st.id] = {}
        for new_a, act in enumerate(st.actions, start=1):
            act_ids[st.id].setdefault(act.id, new_a)
    out = []
    for new_s, st in enumerate(executed, start=1):
        actions = []
        for new_a, act in enumerate(st.actions, start=1):
            route = None
            if act.on_failure is not None:
                route = _remap(act.on_failure, sub_ids, act_ids, (new_s, new_a))
            actions.append(AtomicAction(new_a, act.name, act.value, route))
        out.append(SubTask(new_s, st.name, st.target, st.obj, tuple(actions), st.case_ref))
    return tuple(out)


def _remap(route: Recovery, sub_ids: Mapping[int, int], act_ids: Mapping[int, Mapping[int, int]],
           here: tuple[int, int]) -> Recovery | None:
    s, _, a = route.target.partition(".")
    try:
        old_s, old_a = int(s), int(a)
    except ValueError:
        return None
    if old_s not in sub_ids or old_a not in act_ids[old_s]:
        return None
    new = (sub_ids[old_s], act_ids[old_s][old_a])
    if new > here:  # recovery goes back, never forward
        return None
    return Recovery(f"{new[0]}.{new[1]}", route.retries)


def _first_difference(a: Structure, b: Structure) -> str:
    for i, (x, y) in enumerate(zip(a, b, strict=False), start=1):
        if x != y:
            if x[0] != y[0]:
                return f"sub-task {i} is {x[0]}, not {y[0]}"
            return f"sub-task {i} ({x[0]}) acts {_acts(x[1])}, not {_acts(y[1])}"
    return f"{len(a)} sub-tasks, not {len(b)}"


def _acts(actions: tuple[tuple[str, str], ...]) -> str:
    return ", ".join(f"{n}={v}" if v else n for n, v in actions)
