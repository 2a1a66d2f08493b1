"""Retain (the paper's step 20): keep the case as performed when it is novel against the RTCD."""
from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, replace
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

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
from engine.understand.query import Query

# The nearest cases of the same task looked at (the first that is not the case itself decides).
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
                   adaptations: Sequence[Any], new_id: str) -> Case:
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
    """What a case does, without ids and without the values the models set every run (a grasp
    type, a hand-over manner): per sub-task its name, target, object and actions' names."""
    return tuple((st.name, st.target, st.obj, tuple(a.name for a in st.actions)) for st in case.subtasks)


def signature(case: Case, household: Iterable[str]) -> tuple:
    """Task category, role binding and shape: two cases alike in all three are the same case."""
    roles = case_roles(case, household)
    return (case.task_category, tuple(sorted(roles.items())), shape(case))


def novelty(performed: Case, retriever: Any, cases: Mapping[str, Case], feature_model: Any,
            household: Iterable[str] = (), *, reused: str | None = None, automatic: bool = False) -> Novelty:
    """Novel unless the nearest case of its task in its context is the same case (same roles and
    steps), or the run only took the models' automatic decisions on the case `reused` (no role
    rebound, nothing asked that a preference does not now answer): the same command in the same
    context retrieves it again and the run is reproduced. docs/architecture.md."""
    household = tuple(household)
    if not cases:
        return Novelty(True, 1.0, None, "the case base is empty")
    values = {k: str(v) for k, v in feature_model.case_values(performed).items()}
    near = [m for m in retriever.retrieve(values, k=min(len(cases), CANDIDATES), same=("TaskCategory",))
            if m.case_id != performed.id and m.case_id in cases]
    if not near:
        return Novelty(True, 1.0, None, f"the first case of the task {performed.task_category}")
    # The case retrieval would reuse in this context: the same task, roles and steps, and the
    # use is recorded there; anything else, and that case would be adapted wrongly here.
    m = near[0]
    nearest = cases[m.case_id]
    if automatic and reused in cases and nearest.id != reused:
        # the same command in the same context retrieves the case reused again, and the models
        # (with the user's preferences) redo what this run did
        d = next((x.distance for x in near if x.case_id == reused), m.distance)
        return Novelty(False, float(d), reused,
                       f"the case reused, {reused}, with only the models' automatic decisions and the "
                       "user's preferences, reproduces the run: the use is recorded there")
    if _same(nearest, performed, household) or (automatic and nearest.id == reused):
        return Novelty(False, float(m.distance), m.case_id,
                       f"same task, roles and steps as {m.case_id}, the nearest case in this context "
                       f"(distance {m.distance:.3f}): the use is recorded there")
    return Novelty(True, float(m.distance), nearest.id,
                   f"adds {_what_is_new(performed, nearest, household)} to {nearest.id}, the nearest "
                   f"case in this context (distance {m.distance:.3f})")


def _same(stored: Case, performed: Case, household: Iterable[str]) -> bool:
    """Same task, steps and roles; a role the stored case leaves open (a taught case names no
    state: vision tells it each run) is not a difference."""
    if stored.task_category != performed.task_category or shape(stored) != shape(performed):
        return False
    a, b = case_roles(stored, household), case_roles(performed, household)
    return all(a[r] in ("", b[r]) for r in a)


STATE_PREFERENCE = "accept-state:"  # the user model's key for an accepted state (rules/user.clp)


def preferences_learned(adaptations: Iterable[Any]) -> int:
    """Preferences the user model learns in this run (an accepted state, a standing consent):
    each answers a question next time."""
    return sum(1 for a in adaptations if a.kind == "set-preference")


def preferred_state(adaptations: Iterable[Any], obj: str, case_state: str, state: str) -> bool:
    """The plan's state differs from the case's only because the user prefers it: the user
    model applied a known preference, or learns one from this run's answer (accept-state:OBJ:
    CASE_STATE = STATE). The case and the preference together reproduce the run, so the state
    is no new role binding: the fact lives once, in the user's preferences."""
    key = f"{STATE_PREFERENCE}{obj}:{case_state}"
    return any((a.kind == "set-preference" and a.args.get("key") == key and a.args.get("value") == state)
               or (a.kind == "set-object" and a.model == "user" and a.args.get("state") == state)
               for a in adaptations)


def record_use(case: Case, use: Use) -> Case:
    """The case with one more use in its provenance (the latest MAX_USES_KEPT are listed)."""
    p = case.provenance
    uses = (*p.uses, use)[-MAX_USES_KEPT:]
    count = max(p.use_count, len(p.uses)) + 1
    return replace(case, provenance=replace(p, uses=uses, use_count=count))


def _what_is_new(mine: Case, other: Case, household: Iterable[str]) -> str:
    a, b = case_roles(mine, household), case_roles(other, household)
    changed = [f"{role} {a[role] or '-'} (not {b[role] or '-'})" for role in a if a[role] != b[role]]
    if changed:
        return "another role binding: " + ", ".join(changed)
    return "another structure: " + _first_difference(structure(mine), structure(other))


def retain(casebase: Any, retriever: Any, performed: Case, novelty: Novelty) -> Path | None:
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


def readable_id(case: Case, speaker: str, verbs: Mapping[str, str], household: Iterable[str]) -> str:
    """A case id a person reads as what was done: bring-coke-can-to-son, guide-father-to-kitchen,
    vacuum-bedroom, open-kitchen-door, find-book. `verbs` maps a task category to its verb."""
    if case.task_category not in verbs:  # a taught task: its own words ("water-the-plant")
        words = "".join(c if c.isalnum() else " " for c in case.description.lower()).split()
        return "-".join(words[:6]) or case.task_category.lower()
    roles = case_roles(case, household)
    verb = verbs[case.task_category]
    person = speaker if roles["person"] in ("", SPEAKER) else roles["person"]
    obj = roles["object"] if roles["object"] not in ("", "door") else ""
    state = roles["state"] if roles["state"] not in ("", obj, "open", "closed") else ""
    place, dest = roles["place"], roles["destination"]
    cat = case.task_category
    if cat in ("OpeningDoor", "ClosingDoor"):
        words = [verb, place, "door"]
    elif cat == "Guiding":
        words = [verb, person, "to", place]
    elif cat == "Vacuuming":
        words = [verb, place]
    elif cat == "Carrying":
        words = [verb, obj, state, "to", person]
    elif dest:
        words = [verb, obj, state, "to", dest]
    else:
        words = [verb, obj, state]
    text = "-".join(w for w in words if w)
    return "".join(c if c.isalnum() or c == "-" else "-" for c in text.lower().replace("_", "-")) or "case"
