"""The messages the app's workers post to the app: the only road from a worker to the UI.

A widget's own messages are nested in it (`ChatPane.Submitted`, `ContextBar.Changed`,
`CaseBrowser.CaseSelected`); these have no widget to belong to.
"""
from __future__ import annotations

from typing import Any

from textual.message import Message
from textual.strip import Strip

from engine import events
from engine.robot import WorldFacts
from engine.rtdl.model import Case
from idro_tui.interaction_ui import Request
from idro_tui.session_api import AppSession


class EngineEvent(Message):
    """One event of the session's stream."""

    def __init__(self, event: events.Event, strips: list[Strip] | None = None) -> None:
        self.event = event
        self.strips = strips  # a Snapshot's half-block lines, built off the UI thread
        super().__init__()


class InteractionRequest(Message):
    """The engine waits for the user: an answer or a demonstration."""

    def __init__(self, request: Request) -> None:
        self.request = request
        super().__init__()


class SessionReady(Message):
    def __init__(self, session: AppSession, facts: WorldFacts, location: str,
                 steps: Any = None) -> None:
        self.session = session
        self.facts = facts
        self.location = location  # the user's room as the world places them, else the app's
        self.steps = steps  # engine.retain.teach.StepMapper: reads demonstration steps as typed
        super().__init__()


class WorldChanged(Message):
    """The robot's world model now (after a run, a reset, a user placed)."""

    def __init__(self, facts: WorldFacts, belongings: list[Any] | None = None) -> None:
        self.facts = facts
        self.belongings = belongings or []  # engine.world.Belonging: given away or thrown away
        super().__init__()


class SessionFailed(Message):
    def __init__(self, error: str) -> None:
        self.error = error
        super().__init__()


class RunFinished(Message):
    """A command, a world reset or a snapshot ended (`done` is None when it raised)."""

    def __init__(self, done: events.Done | None, error: str = "", reset: bool = False) -> None:
        self.done = done
        self.error = error
        self.reset = reset  # the world was reset
        super().__init__()


class CaseAdded(Message):
    def __init__(self, case: Case) -> None:
        self.case = case
        super().__init__()


class UserPlaced(Message):
    """Where the world places the user now speaking; `room` is "" when it does not."""

    def __init__(self, user: str, room: str) -> None:
        self.user = user
        self.room = room
        super().__init__()


class SpeakerMoved(Message):
    """The session placed `user` in `room`, as the user said (`error`: why it could not)."""

    def __init__(self, user: str, room: str, error: str = "") -> None:
        self.user = user
        self.room = room
        self.error = error
        super().__init__()


class Forgotten(Message):
    """The user store forgot `keys` of `user` (`error`: why it could not)."""

    def __init__(self, user: str, keys: list[str], error: str = "") -> None:
        self.user = user
        self.keys = keys
        self.error = error
        super().__init__()
