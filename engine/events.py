"""The typed event stream one session emits and every front end consumes.

Each event is a frozen dataclass whose `event` class attribute is its JSON name;
`to_json()` gives the `--json` line's object (BRIEF.md section 2).
"""
from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any, ClassVar


@dataclass(frozen=True)
class Event:
    event: ClassVar[str] = "event"

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {"event": self.event}
        out.update({k: v for k, v in asdict(self).items() if k != "frame"})
        return out


@dataclass(frozen=True)
class Said(Event):
    """The user's command or reply, as typed."""

    event: ClassVar[str] = "said"
    text: str
    user: str


@dataclass(frozen=True)
class Understood(Event):
    event: ClassVar[str] = "understood"
    query: dict[str, Any]
    notes: tuple[str, ...] = ()  # e.g. "'brnig' read as 'bring'"


@dataclass(frozen=True)
class Retrieved(Event):
    event: ClassVar[str] = "retrieved"
    case_id: str
    distance: float
    features: dict[str, Any] = field(default_factory=dict)  # Fig. 4 explanation
    alternatives: tuple[tuple[str, float], ...] = ()
    # the nearest case of another task category, not reused: case_id, distance, why
    passed_over: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class Adapted(Event):
    event: ClassVar[str] = "adapted"
    model: str  # task | interaction | needs | user
    rule: str
    change: str
    kind: str = ""
    why: str = ""


@dataclass(frozen=True)
class Question(Event):
    event: ClassVar[str] = "question"
    id: str
    text: str
    model: str = "interaction"
    rule: str = ""
    options: tuple[str, ...] = ()


@dataclass(frozen=True)
class Reply(Event):
    """Something the robot says that is not a question."""

    event: ClassVar[str] = "reply"
    text: str


@dataclass(frozen=True)
class SubtaskEvent(Event):
    event: ClassVar[str] = "subtask"
    subtask: int
    name: str
    status: str  # started | completed | failed | skipped
    target: str = ""
    obj: str = ""
    total: int = 0


@dataclass(frozen=True)
class ActionEvent(Event):
    event: ClassVar[str] = "action"
    subtask: int
    action: str
    status: str  # started | completed | failed
    attempt: int = 1
    action_id: int = 0
    value: str = ""
    reason: str = ""
    elapsed: float = 0.0  # wall seconds
    sim_time: float = 0.0  # simulated seconds for this action
    percepts: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class RecoveryEvent(Event):
    event: ClassVar[str] = "recovery"
    subtask: int
    action: str
    to: str  # "SUBTASK.ACTION"
    attempt: int
    reason: str = ""


@dataclass(frozen=True)
class Replanned(Event):
    """The task model repaired the plan after recovery ran out (rules/repair.clp)."""

    event: ClassVar[str] = "replanned"
    rule: str
    reason: str  # why the repair applies
    change: str  # what the repair does, in words
    resume: str  # "SUBTASK.ACTION" where the run goes on
    removed: tuple[str, ...] = ()  # sub-tasks taken out, "3 Grasp_object"
    added: tuple[str, ...] = ()  # sub-tasks put in
    rebound: tuple[str, ...] = ()  # changes to kept sub-tasks: "1 Find_object target kitchen -> bedroom"


@dataclass(frozen=True)
class Snapshot(Event):
    event: ClassVar[str] = "snapshot"
    label: str
    path: str | None = None
    frame: Any = None  # HxWx3 uint8 numpy array; not in JSON
    camera: str = "overview"  # overview | robot (the robot's head camera)


@dataclass(frozen=True)
class Retained(Event):
    event: ClassVar[str] = "retained"
    case_id: str
    novel: bool
    distance: float = 0.0
    reason: str = ""
    path: str | None = None


@dataclass(frozen=True)
class Taught(Event):
    event: ClassVar[str] = "taught"
    case_id: str
    steps: tuple[str, ...] = ()


@dataclass(frozen=True)
class ContextChanged(Event):
    """The speaker's context moved: the robot guided them to another room, or the user said
    they are somewhere else (the session placed them there)."""

    event: ClassVar[str] = "context"
    user: str
    location: str
    why: str = ""


@dataclass(frozen=True)
class Done(Event):
    event: ClassVar[str] = "done"
    outcome: str  # success | failed | aborted | refused
    reason: str = ""
