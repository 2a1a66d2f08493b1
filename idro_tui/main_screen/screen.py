"""The app's main Screen: the panes, the session they show, and what typing into the chat does,
assembled from its parts (idro_tui/main_screen/base.py says which part does what).

Threads: the Session and the simulation are built in a background worker after the first
frame; each command runs in an exclusive thread worker that blocks in `Session.command()`.
Engine events and the Interaction's requests reach the UI thread only as posted messages; no
worker touches a widget. What typing does now is one reactive value, `mode`
(idro_tui/modes.py), and `watch_mode` shows it.
"""

from __future__ import annotations

import threading
from collections import deque
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.widgets import Header, Tab, Tabs

from engine import events
from engine.robot import WorldFacts
from engine.understand.query import Context
from idro_tui.interaction_ui import AppInteraction
from idro_tui.main_screen.conversation import Conversation
from idro_tui.main_screen.household import Household
from idro_tui.main_screen.layout import PANES, PaneLayout
from idro_tui.main_screen.runs import Runs
from idro_tui.main_screen.startup import StartUp
from idro_tui.main_screen.world_view import WorldView
from idro_tui.messages import InteractionRequest
from idro_tui.palette import IdroCommands
from idro_tui.session_api import AppSession
from idro_tui.widgets.case_browser import CaseBrowser
from idro_tui.widgets.chat import ChatPane
from idro_tui.widgets.context_bar import ContextBar
from idro_tui.widgets.keys_footer import KeysFooter
from idro_tui.widgets.retrieval import RetrievalPane
from idro_tui.widgets.snapshot import SnapshotPane
from idro_tui.widgets.trace import TracePane
from idro_tui.widgets.world import WorldPane

SessionFactory = Callable[[AppInteraction, Context], AppSession]


class MainScreen(PaneLayout, StartUp, Conversation, Runs, Household, WorldView):
    """The working UI: the panes, the state its parts share, and the keys the footer lists."""

    COMMANDS = {IdroCommands}
    BINDINGS = [
        # priority: the chat's Input has ctrl+w (delete a word); the world key wins everywhere.
        # First: the footer lists in this order when nothing has the focus, and cuts at 80 columns.
        Binding("ctrl+w", "reset_world", "Reset world", priority=True),
        Binding("escape", "stop", "Stop"),  # not priority: an open Select closes on Escape
        Binding("ctrl+s", "stop", "Stop run", show=False, priority=True),
        Binding("f2", "focus_context", "Context"),
        Binding("f3", "show_world", "World"),
        Binding("f4", "switch_camera", "Camera"),
        Binding("f5", "show_preferences", "Learned"),
        Binding("f6", "next_pane", "Next pane"),  # the compact layout only (check_action)
        Binding("shift+f6", "next_pane(-1)", "Previous pane", show=False),
        Binding("ctrl+t", "snapshot", "Snapshot"),
        Binding("ctrl+r", "replay", "Replay"),
        Binding("ctrl+f", "focus_filter", "Find case", priority=True),
        Binding("ctrl+l", "focus_chat", "Chat", show=False),
        # the same keys, unlisted: the compact footer hides the ones above (check_action)
        Binding("f3", "key('show_world')", show=False),
        Binding("f4", "key('switch_camera')", show=False),
        Binding("f5", "key('show_preferences')", show=False),
        Binding("ctrl+t", "key('snapshot')", show=False),
        Binding("ctrl+r", "key('replay')", show=False),
        Binding("ctrl+f", "key('focus_filter')", show=False, priority=True),
    ]

    def __init__(self, *, cases_dir: Path | None, user: str, world: str, location: str,
                 noise: str, clock: Callable[[], str],
                 session_factory: SessionFactory | None = None) -> None:
        super().__init__()
        self.cases_dir = cases_dir
        self.world = world
        self.context = Context(user=user, location=location, time="", noise=noise)
        self.clock = clock
        self.session: AppSession | None = None
        self.interaction = AppInteraction(lambda req: self.post_message(InteractionRequest(req)))
        self._factory = session_factory
        self._queued: list[str] = []
        self._echoed: deque[str] = deque(maxlen=20)  # texts the chat already shows (Said dedupe)
        self._open_question: tuple[str, str] | None = None  # shown, not yet answered
        self.last_done: events.Done | None = None
        self.first_frame_at: float | None = None
        self.ready_at: float | None = None
        self.compact = False
        self.roomy = True  # wide enough for every key in the footer
        self.pane = "chat"  # the pane the compact layout shows
        self.camera = "overview"  # the snapshot pane's view: overview | robot (F4)
        self.world_facts: WorldFacts | None = None
        self._steps: Any = None  # reads each demonstration step as typed (engine.retain.teach)
        self._command_in_teach: str | None = None  # in STOP_TEACHING: the step that read as a command
        self._after_run: str | None = None  # the command to do once the current run ends
        self._busy_since = 0.0
        self._session_calls = threading.Lock()  # one call into the session at a time
        self._moving: tuple[str, str] | None = None  # (user, room): a move the user asked for
        self._facts_lock = threading.Lock()
        self._refused_write: object = None  # the users store's last refused write, once said
        self._facts_busy = self._facts_again = False
        self.failed = ""  # why the engine did not start

    def compose(self) -> ComposeResult:
        yield Header()
        yield ContextBar(user=self.context.user, location=self.context.location,
                         noise=self.context.noise, clock=self.clock, id="context")
        yield Tabs(*(Tab(title, id=f"tab-{pane}") for pane, title in PANES.items()), id="panes")
        with Horizontal(id="main"):
            with Vertical(id="work"):
                with Horizontal(id="top"):
                    yield CaseBrowser(id="cases")
                    yield ChatPane(id="chat")
                yield TracePane(id="trace")
            with Vertical(id="side"):
                yield SnapshotPane(id="snapshot")
                yield WorldPane(id="world")
                yield RetrievalPane(id="retrieval")
        yield KeysFooter()

    def on_mount(self) -> None:
        self.chat.input.focus()
        self._layout(self.app.size)
        self._show_mode()
        self.call_after_refresh(self._first_frame)

    def release(self) -> None:
        """Leaving: release a waiting worker, stop the robot, close the sim."""
        self.interaction.abort()
        if self.session is None:
            return
        self.session.cancel()
        # A run still in flight ends on the cancel but may touch the robot meanwhile.
        if not self.running:
            self.session.robot.close()

    def action_help(self) -> None:
        self.app.action_help()

    def case_ids(self) -> Iterable[str]:
        return sorted(self.cases.cases)


__all__ = ["MainScreen", "SessionFactory"]
