"""RTDL's value objects: case -> sub-tasks -> atomic actions (the paper's Fig. 1).

NUMST and NUMAT are not stored: they are the lengths of `subtasks` and `actions`; the
parser checks the declared counts and the writer emits the real ones.
"""
from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class ContextFeature:
    """A typed context feature (CONTEXTINFORMATION/FEATURE): string, float, integer, boolean, time."""

    name: str
    type: str
    value: str


@dataclass(frozen=True)
class Recovery:
    """An error-recovery route (Fig. 2's dashed arrows): on failure go back to `target`.

    `target` is an earlier atomic action as "SUBTASK.ACTION" ids (e.g. "3.1"); the step is
    retried at most `retries` times before the route is exhausted.
    """

    target: str
    retries: int = 1


@dataclass(frozen=True)
class AtomicAction:
    id: int
    name: str
    value: str = ""
    on_failure: Recovery | None = None


@dataclass(frozen=True)
class SubTask:
    """A sub-task; with `case_ref` it stands for another case (multi-level cases)."""

    id: int
    name: str
    target: str = ""
    obj: str = ""
    actions: tuple[AtomicAction, ...] = ()
    case_ref: str | None = None


@dataclass(frozen=True)
class AdaptationRecord:
    """One adaptation kept in a derived case's provenance."""

    model: str
    rule: str
    change: str


@dataclass(frozen=True)
class Use:
    """One run that reused the case and was the same as it (the paper's Task Case Update)."""

    when: str  # ISO 8601
    user: str
    location: str = ""
    time: str = ""  # HH:MM of the command's context
    outcome: str = "success"
    command: str = ""


@dataclass(frozen=True)
class Provenance:
    """Where a case came from: hand-written, taught, or derived from another case; and its uses."""

    source: str = "hand-written"  # hand-written | taught | derived
    derived_from: str | None = None
    created: str | None = None  # ISO 8601
    adaptations: tuple[AdaptationRecord, ...] = ()
    uses: tuple[Use, ...] = ()  # the latest MAX_USES_KEPT uses, oldest first
    use_count: int = 0  # every use, also those no longer listed


@dataclass(frozen=True)
class Case:
    id: str
    task_category: str
    obj: str = ""  # CHANDLINGOBJECT: the handled object (Query.obj, ActionRequest.obj)
    object_state: str = ""
    container: str = ""
    context: tuple[ContextFeature, ...] = ()
    subtasks: tuple[SubTask, ...] = ()
    provenance: Provenance = field(default_factory=Provenance)
    description: str = ""

    def feature(self, name: str) -> str | None:
        """A context feature's value by (case-insensitive) name, else None."""
        low = name.lower()
        for f in self.context:
            if f.name.lower() == low:
                return f.value
        return None
