"""The working plan: a mutable copy of a retrieved case that the cognitive models adapt.

Sub-task and action ids stay those of the case (recovery routes name them); inserted
sub-tasks get fresh ids. `to_subtasks()` gives frozen RTDL sub-tasks again, renumbered.
"""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace

from engine.decisions import Adaptation
from engine.errors import IdroError
from engine.reuse.roles import rebind_value, token_map
from engine.rtdl.model import AtomicAction, Case, Recovery, SubTask
from engine.rtdl.taxonomy import Taxonomy


@dataclass
class PlanAction:
    id: int
    name: str
    value: str = ""
    on_failure: Recovery | None = None


@dataclass
class PlanSubtask:
    id: int
    name: str
    target: str = ""
    obj: str = ""
    actions: list[PlanAction] = field(default_factory=list)
    # a courtesy the task model added (closing a door the robot opened to pass): when it
    # fails, the robot says so and the task stands
    courtesy: bool = False

    def frozen(self) -> SubTask:
        return SubTask(
            id=self.id,
            name=self.name,
            target=self.target,
            obj=self.obj,
            actions=tuple(AtomicAction(a.id, a.name, a.value, a.on_failure) for a in self.actions),
        )

    def action(self, name_or_id: str) -> PlanAction:
        for a in self.actions:
            if a.name == name_or_id or str(a.id) == name_or_id:
                return a
        raise LookupError(f"sub-task {self.id} {self.name} has no action {name_or_id!r}")


@dataclass
class Plan:
    case_id: str
    task_category: str
    obj: str
    state: str
    container: str
    subtasks: list[PlanSubtask]

    @classmethod
    def from_case(cls, case: Case, cases: Mapping[str, Case] | None = None) -> Plan:
        """Copy a case; a sub-task with CASEREF is replaced by the referenced case's sub-tasks.

        Without references the case's ids are kept; with them, sub-tasks are numbered 1..n
        and each recovery target is remapped within the case it came from.
        """
        flat = _flatten(case, cases or {}, set())
        nested = any(origin != case.id for origin, _ in flat)
        new_id = {(o, st.id): (i + 1 if nested else st.id) for i, (o, st) in enumerate(flat)}
        subtasks = []
        for origin, st in flat:
            actions = []
            for a in st.actions:
                rec = a.on_failure
                if rec is not None and nested:
                    s, _, x = rec.target.partition(".")
                    rec = replace(rec, target=f"{new_id.get((origin, int(s)), s)}.{x}")
                actions.append(PlanAction(a.id, a.name, a.value, rec))
            subtasks.append(PlanSubtask(new_id[(origin, st.id)], st.name, st.target, st.obj, actions))
        return cls(case.id, case.task_category, case.obj, case.object_state,
                   case.container, subtasks)

    def subtask(self, sid: int | str) -> PlanSubtask:
        for st in self.subtasks:
            if st.id == int(sid):
                return st
        raise LookupError(f"no sub-task {sid} in the plan")

    def index(self, sid: int) -> int:
        return next(i for i, st in enumerate(self.subtasks) if st.id == sid)

    def apply(self, adaptation: Adaptation, taxonomy: Taxonomy | None = None) -> None:
        """Apply one typed change (kinds documented in engine/decisions.py); an inserted
        sub-task takes its usual actions from the taxonomy. Kinds that change no plan step are
        applied elsewhere (set-preference: the session; resume: the task manager) or not at all
        (rebind: already bound into the case; note: shown in the trace)."""
        how = _APPLY.get(adaptation.kind)
        if how is None:
            raise IdroError(f"rule {adaptation.rule} produced an unknown adaptation kind {adaptation.kind!r}")
        how(self, dict(adaptation.args), taxonomy)

    def _set_value(self, a: dict[str, str], _: Taxonomy | None) -> None:
        self.subtask(a["subtask"]).action(a["action"]).value = a.get("value", "")

    def _replace_action(self, a: dict[str, str], _: Taxonomy | None) -> None:
        self.subtask(a["subtask"]).action(a["action"]).name = a["name"]

    def _set_object(self, a: dict[str, str], _: Taxonomy | None) -> None:
        old_obj, old_state = self.obj, self.state
        self.obj = a.get("obj") or self.obj
        self.state = a.get("state", self.state)
        if "container" in a:
            self.container = a["container"]
        elif self.container == old_state:
            self.container = self.state  # the container was the state ("glass")
        self._rebind(token_map(old_obj, self.obj) if old_obj != self.obj else {})

    def _insert_subtask(self, a: dict[str, str], taxonomy: Taxonomy | None) -> None:
        name = a["name"]
        new = PlanSubtask(
            id=max(st.id for st in self.subtasks) + 1,
            name=name,
            target=a.get("target", ""),
            obj=a.get("obj", ""),
            actions=[
                PlanAction(i + 1, n, a.get("target", "") if taxonomy.actions[n].takes_target else "")
                for i, n in enumerate(taxonomy.subtasks[name].usual)
            ] if taxonomy is not None and name in taxonomy.subtasks else [],
        )
        if "actions" in a:
            new.actions = _parse_actions(a["actions"])
        new.courtesy = a.get("courtesy", "") == "TRUE"
        if a.get("at") == "end":  # after every sub-task of the plan
            self.subtasks.append(new)
        else:
            self.subtasks.insert(self.index(int(a["before"])), new)

    def _remove_subtask(self, a: dict[str, str], _: Taxonomy | None) -> None:
        self.subtasks.pop(self.index(int(a["subtask"])))

    def _substitute(self, a: dict[str, str], _: Taxonomy | None) -> None:
        self.subtask(a["subtask"]).actions = _parse_actions(a["actions"])

    def _retarget(self, a: dict[str, str], _: Taxonomy | None) -> None:
        self._rebind(token_map(a["from"], a["to"]))

    def _set_target(self, a: dict[str, str], _: Taxonomy | None) -> None:
        self.subtask(a["subtask"]).target = a["target"]

    def _unchanged(self, a: dict[str, str], _: Taxonomy | None) -> None:
        pass

    def _rebind(self, names: dict[str, str]) -> None:
        """One value rebound everywhere it occurs (engine/reuse/roles.py)."""
        for st in self.subtasks:
            st.target = names.get(st.target, st.target)
            st.obj = names.get(st.obj, st.obj)
            for act in st.actions:
                act.value = rebind_value(act.value, names)

    def to_subtasks(self) -> tuple[SubTask, ...]:
        """Frozen, renumbered 1..n, with recovery targets renumbered to match. A courtesy
        (closing a door opened to pass) is the task model's for this run's house, not the
        case's: it is left out."""
        kept = [st for st in self.subtasks if not st.courtesy]
        id_map = {st.id: i + 1 for i, st in enumerate(kept)}
        out = []
        for st in kept:
            actions = []
            for act in st.actions:
                rec = act.on_failure
                if rec is not None:
                    s, _, x = rec.target.partition(".")
                    if int(s) in id_map:
                        rec = replace(rec, target=f"{id_map[int(s)]}.{x}")
                    else:
                        rec = None
                actions.append(AtomicAction(act.id, act.name, act.value, rec))
            out.append(SubTask(id_map[st.id], st.name, st.target, st.obj, tuple(actions)))
        return tuple(out)


def _parse_actions(spec: str) -> list[PlanAction]:
    """'InvokePathPlanner=door;Navigation=door' -> actions numbered from 1."""
    out = []
    for i, part in enumerate(p for p in spec.split(";") if p.strip()):
        name, _, value = part.partition("=")
        out.append(PlanAction(i + 1, name.strip(), value.strip()))
    return out


def _flatten(case: Case, cases: Mapping[str, Case], seen: set[str]) -> list[tuple[str, SubTask]]:
    out: list[tuple[str, SubTask]] = []
    for st in case.subtasks:
        if st.case_ref:
            if st.case_ref in seen | {case.id} or st.case_ref not in cases:
                raise IdroError(f"case {case.id}: sub-task {st.id} refers to case "
                                f"{st.case_ref!r}, which is missing or forms a cycle; "
                                "run `idro cases validate`")
            out.extend(_flatten(cases[st.case_ref], cases, seen | {case.id}))
        else:
            out.append((case.id, st))
    return out


# adaptation kind -> how it changes the plan (engine/decisions.py lists the kinds and their args)
_APPLY = {
    "set-value": Plan._set_value, "replace-action": Plan._replace_action,
    "set-object": Plan._set_object, "insert-subtask": Plan._insert_subtask,
    "remove-subtask": Plan._remove_subtask, "substitute": Plan._substitute,
    "retarget": Plan._retarget, "set-target": Plan._set_target,
    "rebind": Plan._unchanged, "set-preference": Plan._unchanged, "note": Plan._unchanged,
    "resume": Plan._unchanged,
}
