"""Retain (the paper's step 20): keep the case as performed when it is novel against the RTCD."""
from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, replace
from datetime import UTC, datetime
from pathlib import Path

from engine.decisions import Adaptation
from engine.retain.ids import grasp_of
from engine.retrieve.features import FeatureModel
from engine.reuse.roles import SPEAKER, case_roles, rebind_value, token_map
from engine.rtdl.model import (
    AdaptationRecord,
    AtomicAction,
    Case,
    ContextFeature,
    Provenance,
    Recovery,
    SubTask,
    Use,
)
from engine.seams import CaseStore, Retrieval
from engine.target import Target
from engine.understand.query import Query

# an adaptation as performed_case takes it: a record, a decision, or (model, rule, change)
Adapted = AdaptationRecord | Adaptation | tuple[str, str, str]

# The nearest cases of the task looked at when no case was reused (the first not the case itself).
CANDIDATES = 2
# A case lists its latest uses; its use count keeps counting.
MAX_USES_KEPT = 50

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
                   adaptations: Sequence[Adapted], new_id: str) -> Case:
    """The case as actually performed: executed sub-tasks renumbered 1..n, context from the query.

    `adaptations` are (model, rule, change) triples or objects with those attributes.
    Recovery routes are renumbered with their sub-tasks; a route whose target was removed
    (or would point forward after renumbering) is dropped.
    """
    records = tuple(_record(a) for a in adaptations)
    obj, state = query.obj or base.obj, query.state or base.object_state
    names = {**token_map(base.obj, obj), **token_map(base.object_state, state)}
    names = {k: v for k, v in names.items() if k != v and ":" not in k}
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
        description=rebind_value(base.description, names, prose=True),  # "glass of coke" -> "can of coke"
    )


def structure(case: Case) -> Structure:
    """What a case does, without ids: (sub-task name, ((action, value), ...)) per sub-task."""
    return tuple((st.name, tuple((a.name, a.value) for a in st.actions)) for st in case.subtasks)


def shape(case: Case) -> tuple:
    """A case's steps without ids and without the values the models set every run (a hand-over
    manner) or the grasp (a role of its own, see plan_roles): per sub-task its name, target,
    object and actions' names; "user" is the one who said the case (the guest's "user" is
    the guest)."""
    said = case.feature("Identity") or SPEAKER

    def who(value: str) -> str:
        return said if value == SPEAKER else value

    return tuple((st.name, who(st.target), who(st.obj), tuple(_untyped(a.name) for a in st.actions))
                 for st in case.subtasks)


def plan_roles(case: Case, household: Iterable[str]) -> dict[str, str]:
    """The roles a plan binds: object, state, place, destination, person, and the grasp it
    takes. The person a case serves as "user" is the one who said it (its Identity): the
    guest's can of coke is not the son's. The place is the Target room where the plan acts
    there; a Target that is only where the object goes is the destination's."""
    roles = {**case_roles(case, household), "grasp": grasp_of(case)}
    if roles["person"] == SPEAKER:
        roles["person"] = case.feature("Identity") or SPEAKER
    place = roles["place"]
    acted = {Target.parse(st.target).name for st in case.subtasks}  # a door by its id
    if place not in acted or place == roles["destination"]:
        roles["place"] = ""
    return roles


def signature(case: Case, household: Iterable[str]) -> tuple:
    """Task category, roles and steps: two cases alike in all three are the same case."""
    roles = plan_roles(case, household)
    return (case.task_category, tuple(sorted(roles.items())), shape(case))


def _untyped(action: str) -> str:
    return "Grasp" if action.startswith("Grasp") else action


def novelty(performed: Case, retriever: Retrieval, cases: Mapping[str, Case], feature_model: FeatureModel,
            household: Iterable[str] = (), *, reused: str | None = None) -> Novelty:
    """Novel unless a stored case of the task -- any, whatever case was retrieved -- holds the
    same roles (object, state, grasp, person, place, destination) and steps: a difference the
    adaptation, a repair or a user's preference made is a new case (the paper's step 20); the
    same plan is one case, its use recorded there. docs/architecture.md."""
    household = tuple(household)
    if not cases:
        return Novelty(True, 1.0, None, "the case base is empty")
    values = {k: str(v) for k, v in feature_model.case_values(performed).items()}
    task = [c for c in cases.values() if c.task_category == performed.task_category
            and c.id != performed.id]
    if not task:
        return Novelty(True, 1.0, None, f"the first case of the task {performed.task_category}")
    same = [c for c in task if c.obj in ("", performed.obj) and _same(c, performed, household)]
    if same:
        match = _first(same, reused, retriever, values)
        d = _distance(retriever, match.id, values)
        how = ("the case reused" if match.id == reused else
               f"though {reused} was retrieved" if reused in cases else "the nearest such case")
        return Novelty(False, d, match.id, f"same task, roles and steps as {match.id} ({how}, "
                                           f"distance {d:.3f}): the use is recorded there")
    if reused in cases and cases[reused].task_category == performed.task_category:
        other = cases[reused]
        d = _distance(retriever, other.id, values)
        where = f"the case reused (distance {d:.3f})"
    else:
        near = [m for m in retriever.retrieve(values, k=min(len(cases), CANDIDATES), same=("TaskCategory",))
                if m.case_id != performed.id and m.case_id in cases]
        if not near:
            return Novelty(True, 1.0, None, f"the first case of the task {performed.task_category}")
        other, d = cases[near[0].case_id], float(near[0].distance)
        where = f"the nearest case of the task (distance {d:.3f})"
    return Novelty(True, d, other.id, f"adds {_what_is_new(performed, other, household)} to {other.id}, "
                                      f"{where}; no case of {performed.task_category} holds this plan")


def _first(same: Sequence[Case], reused: str | None, retriever: Retrieval, values: Mapping[str, str]) -> Case:
    """Of the cases holding the plan: the one reused, else the nearest (ties by id)."""
    for c in same:
        if c.id == reused:
            return c
    return min(same, key=lambda c: (_distance(retriever, c.id, values), c.id))


def _distance(retriever: Retrieval, case_id: str, values: Mapping[str, str]) -> float:
    try:
        return float(retriever.explain(case_id, values).distance)
    except KeyError:  # a retriever that does not index it (yet)
        return 1.0


def _same(stored: Case, performed: Case, household: Iterable[str]) -> bool:
    """Same task, steps and roles; a role the stored case leaves open (a taught case names no
    state: vision tells it each run; a shipped case's untyped Grasp) is not a difference, nor
    is a place either leaves to its steps."""
    if stored.task_category != performed.task_category or shape(stored) != shape(performed):
        return False
    a, b = plan_roles(stored, household), plan_roles(performed, household)
    return all(a[r] in ("", b[r]) or (r in ("grasp", "place") and not b[r]) for r in a)


def open_roles_filled(stored: Case, performed: Case) -> Case:
    """The stored case with what it left open and this run settled: the state seen, the grasp
    taken (its sub-tasks as performed, the same steps)."""
    if stored.object_state and (grasp_of(stored) or not grasp_of(performed)):
        return stored
    out = replace(stored, object_state=stored.object_state or performed.object_state,
                  container=stored.container or performed.container)
    if not grasp_of(stored) and grasp_of(performed):
        out = replace(out, subtasks=performed.subtasks)
    return out


def record_use(case: Case, use: Use) -> Case:
    """The case with one more use in its provenance (the latest MAX_USES_KEPT are listed)."""
    p = case.provenance
    uses = (*p.uses, use)[-MAX_USES_KEPT:]
    count = max(p.use_count, len(p.uses)) + 1
    return replace(case, provenance=replace(p, uses=uses, use_count=count))


def _what_is_new(mine: Case, other: Case, household: Iterable[str]) -> str:
    a, b = plan_roles(mine, household), plan_roles(other, household)
    changed = [f"{role} {a[role] or '-'} (not {b[role] or '-'})" for role in a
               if a[role] != b[role] and b[role] and not (role in ("grasp", "place") and not a[role])]
    if changed:
        return "another role binding: " + ", ".join(changed)
    return "another structure: " + _first_difference(shape(mine), shape(other))


def retain(casebase: CaseStore, retriever: Retrieval, performed: Case, novelty: Novelty) -> Path | None:
    """Store a novel case; retrieval sees it at once.

    A retriever subscribed to the case base (`Retriever.attach`) is told by `casebase.add`;
    one that is not is given the case here.
    """
    if not novelty.novel:
        return None
    path = casebase.add(performed, retained=True)  # the id may change: see the path
    stored = replace(performed, id=path.stem) if path.stem != performed.id else performed
    if stored.id not in getattr(retriever, "ids", (stored.id,)):
        retriever.add(stored)
    return path


def _record(a: Adapted) -> AdaptationRecord:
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


def _first_difference(a: tuple, b: tuple) -> str:
    """The first way two shapes (see `shape`) differ, in words."""
    for i, (x, y) in enumerate(zip(a, b, strict=False), start=1):
        if x == y:
            continue
        if x[0] != y[0]:
            return f"sub-task {i} is {x[0]}, not {y[0]}"
        if x[1] != y[1]:
            return f"sub-task {i} ({x[0]}) acts on {x[1] or '-'}, not {y[1] or '-'}"
        if x[2] != y[2]:
            return f"sub-task {i} ({x[0]}) handles {x[2] or '-'}, not {y[2] or '-'}"
        return f"sub-task {i} ({x[0]}) acts {', '.join(x[3])}, not {', '.join(y[3])}"
    return f"{len(a)} sub-tasks, not {len(b)}"
