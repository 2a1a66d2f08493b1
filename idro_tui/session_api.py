"""What the app needs of its session: exactly the members of `engine.session.Session` it uses.

The app (and a test's `session_factory`) is typed against `AppSession`, not the concrete
class, so a stand-in session only has to provide these. Read-only members are properties:
the app never assigns them.
"""
from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any, Protocol, runtime_checkable

from engine import events
from engine.reuse.users import UserProfile
from engine.robot import WorldFacts
from engine.rtdl.model import Case
from engine.rtdl.validate import Problem
from engine.understand.query import Context


class AppCaseBase(Protocol):
    """The case base as the case browser sees it: the cases, the files skipped, new cases."""

    @property
    def cases(self) -> Mapping[str, Case]: ...

    @property
    def problems(self) -> Sequence[Problem]: ...

    def subscribe(self, callback: Callable[[Case], None]) -> None:
        """`callback(case)` for each case added from now on (from any thread)."""


class AppUsers(Protocol):
    """The household (rules/users.yaml): who can speak, and what was learned about each."""

    @property
    def path_shipped(self) -> Path: ...

    def ids(self) -> list[str]: ...

    def get(self, user_id: str) -> UserProfile: ...

    def learned(self, user: str) -> list[tuple[str, str, str]]:
        """(key, value, where it was learned), by key."""

    def forget(self, user: str, key: str | None = None) -> list[str]:
        """Forget one learned preference, or all of the user's; the keys forgotten."""


class AppRobot(Protocol):
    """The robot as the app sees it: where things and people are, and closing it on exit."""

    def world_facts(self) -> WorldFacts: ...

    def close(self) -> None: ...


@runtime_checkable
class AppSession(Protocol):
    """`isinstance(session, AppSession)` checks that every member is there (not their types)."""

    @property
    def context(self) -> Context: ...

    @property
    def casebase(self) -> AppCaseBase: ...

    @property
    def users(self) -> AppUsers: ...

    @property
    def robot(self) -> AppRobot: ...

    @property
    def world(self) -> Any:
        """engine.world.WorldModel: what the robot believes about the house (the World pane)."""

    def world_now(self) -> WorldFacts:
        """Ask the body and update the world model; the house as a plan may act on it."""

    @property
    def lexicon(self) -> Any:
        """engine.understand.lexicon.Lexicon: reads a demonstration step as a command too."""

    @property
    def taxonomy(self) -> Any:
        """engine.rtdl.taxonomy.Taxonomy: the sub-tasks a demonstration step maps to."""

    @property
    def last_events(self) -> Sequence[events.Event]:
        """The events of the last command, for replay."""

    def subscribe(self, callback: Callable[[events.Event], None]) -> None: ...

    def command(self, text: str) -> events.Done:
        """Run one command to its end; blocks (call it from a worker)."""

    def cancel(self) -> None: ...

    def set_context(self, **changes: str) -> None:
        """Change user, location, time or noise; an unknown user raises IdroError."""

    def reset_world(self, world: str | Mapping[str, Any] | None = None,
                    faults: Sequence[Mapping[str, Any]] = ()) -> None: ...

    #: The camera of the snapshots a run takes (overview | robot); the app's view switch sets it.
    camera: str

    def snapshot(self, label: str = "on demand", camera: str | None = None) -> events.Snapshot:
        """Render now (`camera`, else `self.camera`); blocks on the simulation (call it from a
        worker)."""
