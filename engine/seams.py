"""The seams between the cycle's phases, as Protocols in one place (the cbrkit way).

A phase names what it needs from another by one of these, never `Any`: the cognitive models
the Robot Task Manager consults, the case store and the retrieval retain writes through, and
the session teaching talks through. The concrete classes (engine/reuse/models.py
CognitiveModels and Replay, engine/casebase/store.py CaseBase, engine/retrieve/similarity.py
Retriever, engine/session.py Session) satisfy them structurally.
"""
from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Protocol

if TYPE_CHECKING:  # types only: no phase is imported at run time from here
    from engine.decisions import Ask, Decision
    from engine.events import Event
    from engine.execute.interaction import Conversation
    from engine.retrieve.features import Match
    from engine.robot import Percepts, RobotStatus, WorldFacts
    from engine.rtdl.model import AtomicAction, Case, SubTask
    from engine.rtdl.taxonomy import Taxonomy
    from engine.understand.lexicon import Lexicon
    from engine.understand.query import Context, Query


class Models(Protocol):
    """The four cognitive models as the manager and the cycle consult them (CLIPS, or the
    replay that decides nothing). Each hook after `start` takes the plan as it stands (`plan`,
    its first `done` sub-tasks done), which the rules see as the current plan."""

    def start(self, query: Query, case: Case, world: WorldFacts, *,
              memory: Mapping[str, tuple[str, float]] | None = None) -> list[Decision]: ...

    def before_subtask(self, subtask: SubTask, *, plan: Sequence[SubTask] | None = None,
                       done: int = 0) -> list[Decision]: ...

    def watches(self, name: str) -> bool: ...

    def reads(self, percepts: Percepts) -> bool: ...

    def perceived(self, subtask: SubTask, action: AtomicAction, percepts: Percepts, *,
                  plan: Sequence[SubTask] | None = None, done: int = 0) -> list[Decision]: ...

    def answered(self, ask: Ask, text: str, *, plan: Sequence[SubTask] | None = None,
                 done: int = 0) -> list[Decision]: ...

    def exhausted(self, subtask: SubTask, action: AtomicAction, reason: str, *, failure: str = "",
                  obj: str = "", repairs: int = 0, plan: Sequence[SubTask] | None = None,
                  done: int = 0, status: RobotStatus | None = None,
                  world: WorldFacts | None = None) -> list[Decision]: ...

    def finished(self, success: bool, *, plan: Sequence[SubTask] | None = None,
                 done: int = 0) -> list[Decision]: ...


class Retrieval(Protocol):
    """Nearest cases by weighted distance, kept in step with the case base."""

    def retrieve(self, query: Mapping[str, str], k: int = 5, *,
                 same: Iterable[str] = ()) -> list[Match]: ...

    def add(self, case: Case) -> None: ...

    def explain(self, case_id: str, query: Mapping[str, str]) -> Match: ...


class CaseStore(Protocol):
    """The RTCD as retain and teaching write it."""

    directory: Path

    @property
    def cases(self) -> Mapping[str, Case]: ...

    def get(self, case_id: str) -> Case: ...

    def new_id(self, base: str) -> str: ...

    def add(self, case: Case, *, retained: bool = False) -> Path: ...

    def update(self, case: Case) -> Path: ...


class FollowedCases(Protocol):
    """A case base retrieval indexes and then follows (engine/casebase/store.py CaseBase): its
    cases, and a call for each case added from then on. One with `summaries` is read from them."""

    @property
    def cases(self) -> Mapping[str, Case]: ...

    def subscribe(self, callback: Callable[[Case], None]) -> None: ...


class Household(Protocol):
    def ids(self) -> list[str]: ...


class TeachingSession(Protocol):
    """What teaching by demonstration uses of the session: its conversation, its knowledge and
    its case base (engine/retain/teach.py)."""

    conversation: Conversation
    taxonomy: Taxonomy
    lexicon: Lexicon
    context: Context
    casebase: CaseStore
    users: Household

    def emit(self, event: Event) -> None: ...

    def yes(self, text: str) -> bool | None: ...

    def world_now(self) -> WorldFacts: ...
