"""The app's main Screen: the panes, the session they show, and what typing into the chat does.

Threads: the Session and the simulation are built in a background worker after the first
frame (start-up stays fast); each command runs in an exclusive thread worker that blocks in
`Session.command()`. Engine events and the Interaction's requests reach the UI thread only
as posted messages; no worker touches a widget. What typing does now is one reactive value,
`mode` (idro_tui/modes.py), and `watch_mode` shows it.
"""
from __future__ import annotations

import gc
import threading
import time
from collections import deque
from collections.abc import Callable, Iterable
from dataclasses import replace
from pathlib import Path
from typing import Any

from textual import events as keys
from textual import on, work
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.geometry import Size
from textual.reactive import var
from textual.screen import Screen
from textual.widgets import Footer, Header, Input, Select, Tab, Tabs
from textual.worker import Worker, WorkerState

from engine import events
from engine.decisions import Ask
from engine.errors import IdroError
from engine.paths import is_world_path
from engine.robot import WorldFacts
from engine.rtdl.model import Case
from engine.understand.answers import interpret
from engine.understand.query import Context
from idro_tui import wording
from idro_tui.interaction_ui import AppInteraction, Asked, DemonstrationWanted
from idro_tui.messages import (
    CaseAdded,
    EngineEvent,
    Forgotten,
    InteractionRequest,
    RunFinished,
    SessionFailed,
    SessionReady,
    SpeakerMoved,
    UserPlaced,
    WorldChanged,
)
from idro_tui.modes import BUSY, LOOKS, InputMode
from idro_tui.palette import IdroCommands
from idro_tui.session_api import AppSession
from idro_tui.widgets.case_browser import CaseBrowser
from idro_tui.widgets.chat import ChatPane
from idro_tui.widgets.context_bar import ContextBar
from idro_tui.widgets.help import HelpScreen
from idro_tui.widgets.preferences import PreferencesScreen
from idro_tui.widgets.retrieval import RetrievalPane
from idro_tui.widgets.snapshot import VIEWS, SnapshotPane, halfcell_strips, renderer
from idro_tui.widgets.trace import TracePane
from idro_tui.widgets.world import WorldPane

SessionFactory = Callable[[AppInteraction, Context], AppSession]

# The panes, in the order the compact layout's tabs list them, and the boxes that hold them.
PANES = {"chat": "Chat", "trace": "Trace", "cases": "Cases", "snapshot": "Snapshot",
         "world": "World", "retrieval": "Retrieval"}
_BOXES = {"#work": ("chat", "cases", "trace"), "#top": ("chat", "cases"),
          "#side": ("snapshot", "world", "retrieval")}
# Narrower or lower than this, the panes are tabs, one at a time (80x24 shows the chat whole).
COMPACT_BELOW = Size(110, 32)
# The sim's frame size: a terminal with Sixel or kitty graphics shows real pixels, so it gets
# more of them; half-block cells show at most ~120x80 "pixels" and are built from 320x240.
FRAME_SIZE = {"graphics": (640, 480)}
# A run shorter than this still shows its busy sign this long (a refusal takes 50 ms).
MIN_BUSY_SECONDS = 0.6
# The collector's full pass after this many of its middle ones (Python's default: 10); the app
# collects between commands itself.
FULL_GC_EVERY = 100
# The compact layout's footer has 80 columns: these keys work there but are not listed.
_WIDE_FOOTER_ONLY = frozenset({"show_world", "switch_camera", "snapshot", "replay", "focus_filter",
                               "show_preferences"})
# Below this width the wide layout's footer has no room for these two either (120 columns cut
# "^p palette"); they keep working, and F1 lists them.
ROOMY_FOOTER = 150
_ROOMY_FOOTER_ONLY = frozenset({"snapshot", "replay"})


class MainScreen(Screen[None]):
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

    mode: var[InputMode] = var(InputMode.STARTING, always_update=True, init=False)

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

    @property
    def running(self) -> bool:
        return self.mode in BUSY

    # ---- layout -------------------------------------------------------------------------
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
        yield Footer()

    def on_mount(self) -> None:
        self.chat.input.focus()
        self._layout(self.app.size)
        self._show_mode()
        self.call_after_refresh(self._first_frame)

    def on_resize(self, event: keys.Resize) -> None:
        self._layout(event.size)

    def _layout(self, size: Size) -> None:
        """Wide: every pane at once. Narrow or low: the chat or one other pane, as tabs."""
        compact = size.width < COMPACT_BELOW.width or size.height < COMPACT_BELOW.height
        self.set_class(compact, "-compact")
        self.query_one(Footer).compact = compact
        roomy = size.width >= ROOMY_FOOTER
        if compact != self.compact or roomy != self.roomy:
            self.compact, self.roomy = compact, roomy
            self.refresh_bindings()
        self.show_pane(self.pane)

    def show_pane(self, pane: str) -> None:
        """The pane the compact layout shows (the wide layout shows them all)."""
        self.pane = pane
        for name in PANES:
            self.query_one(f"#{name}").set_class(name == pane, "-shown")
        for box, holds in _BOXES.items():
            self.query_one(box).set_class(pane in holds, "-holds")
        tabs = self.query_one("#panes", Tabs)
        if tabs.active != f"tab-{pane}":
            tabs.active = f"tab-{pane}"

    @on(Tabs.TabActivated, "#panes")
    def _tab(self, event: Tabs.TabActivated) -> None:
        """A tab the user chose. One activated by `show_pane` arrives later; by then another
        show_pane may have moved on, and following the stale one flipped the two for ever."""
        if event.tab.id != event.tabs.active:
            return
        pane = (event.tab.id or "").removeprefix("tab-")
        if pane in PANES and pane != self.pane:
            self.show_pane(pane)
            if pane == "chat":
                self.chat.input.focus()

    def _to_chat(self) -> None:
        """Where the user must type next: the chat, shown in the compact layout too."""
        if self.compact and self.pane != "chat":
            self.show_pane("chat")
        if self.app.screen is self:
            self.chat.input.focus()

    def check_action(self, action: str, parameters: tuple[object, ...]) -> bool | None:
        if action == "next_pane":
            return self.compact  # False hides it from the footer of the wide layout
        if action in _WIDE_FOOTER_ONLY:
            return not self.compact and (self.roomy or action not in _ROOMY_FOOTER_ONLY)
            # the key still works: its unlisted twin below
        return True

    def action_key(self, action: str) -> None:
        """The unlisted twin of a key the compact footer has no room for."""
        getattr(self, f"action_{action}")()

    def on_key(self, event: keys.Key) -> None:
        """Text typed while no text field has the focus goes to the chat (after a click in the
        case tree, a drop-down's choice, the world pane): a command, not lost. A focused
        drop-down keeps Space, which opens it. Enter with no widget focused (keys typed while
        the app starts, before the chat has the focus) sends what the chat holds: kept as the
        command, not glued to what is typed later ("Bring me a cokeyes")."""
        if event.key == "enter" and self.focused is None and self.chat.input.value.strip():
            event.stop()
            event.prevent_default()
            self._to_chat()
            self.chat.input.post_message(Input.Submitted(self.chat.input, self.chat.input.value))
            return
        if not event.is_printable or not event.character:
            return
        focused = self.focused
        bound = self.active_bindings.get(event.key)
        if isinstance(focused, Input) or (bound is not None and bound.node in (self, self.app)):
            return  # a text field types it; ? is help outside one
        if isinstance(focused, Select) and event.key == "space":
            return
        event.stop()
        event.prevent_default()  # not the focused widget's binding (the tree's Space) too
        self._to_chat()
        self.chat.input.insert_text_at_cursor(event.character)

    def release(self) -> None:
        """Leaving: release a waiting worker, stop the robot, close the sim."""
        self.interaction.abort()
        if self.session is None:
            return
        self.session.cancel()
        # A run still in flight ends on the cancel but may touch the robot meanwhile.
        if not self.running:
            self.session.robot.close()

    def _first_frame(self) -> None:
        self.first_frame_at = time.perf_counter()
        self._load_session()

    @property
    def chat(self) -> ChatPane:
        return self.query_one(ChatPane)

    @property
    def trace(self) -> TracePane:
        return self.query_one(TracePane)

    @property
    def cases(self) -> CaseBrowser:
        return self.query_one(CaseBrowser)

    @property
    def bar(self) -> ContextBar:
        return self.query_one(ContextBar)

    # ---- the input mode ------------------------------------------------------------------
    def watch_mode(self, old: InputMode, new: InputMode) -> None:
        if new in BUSY and old not in BUSY:
            self._busy_since = time.perf_counter()
        self._show_mode()

    def _show_mode(self) -> None:
        mode = self.mode
        look = LOOKS[mode]
        pending = self.interaction.pending
        opts = pending.question.options if isinstance(pending, Asked) else ()
        fill = {"options": f": {' / '.join(opts)}" if opts else "",
                "step": len(self.interaction.steps) + 1}
        self.chat.set_mode(look.placeholder.format(**fill), look.waiting,
                           (look.short or look.placeholder).format(**fill))
        left = MIN_BUSY_SECONDS - (time.perf_counter() - self._busy_since)
        if mode not in BUSY and self._busy_since and left > 0:
            self.set_timer(left, self._show_mode)  # a short run's busy sign stays a moment
            return
        self.bar.set_status(look.status, look.kind)

    # ---- start-up: engine and sim in the background -------------------------------------
    @work(thread=True, exclusive=True, exit_on_error=False, group="load")
    def _load_session(self) -> None:
        try:
            if self._factory is not None:
                session = self._factory(self.interaction, self.context)
            else:
                session = self._default_session()
            facts = session.robot.world_facts()
            location = facts.people.get(self.context.user, self.context.location)
            if location != session.context.location:
                session.set_context(location=location)  # where the world has them: nobody moves
            session.subscribe(self._forward)
            session.casebase.subscribe(self._case_stored)
            from engine.retain.teach import StepMapper  # rapidfuzz and the rules: off the UI thread

            steps = StepMapper(session.taxonomy, session.lexicon)
        except Exception as exc:  # noqa: BLE001 - shown to the user; the app stays usable
            self.post_message(SessionFailed(f"{type(exc).__name__}: {exc}"))
            return
        self.post_message(SessionReady(session, facts, location, steps))

    def _forward(self, ev: events.Event) -> None:
        """On the engine's thread: post the event, a snapshot with its cells already drawn."""
        strips = None
        if isinstance(ev, events.Snapshot) and ev.frame is not None:
            cols, rows = self.query_one(SnapshotPane).cells
            strips = halfcell_strips(ev.frame, cols, rows) if cols else None
        self.post_message(EngineEvent(ev, strips))

    def _case_stored(self, case: Case) -> None:
        """On the thread that stored it (a run, or another process seen on reload)."""
        self.post_message(CaseAdded(case))

    def _default_session(self) -> AppSession:
        from engine.session import Session
        from sim import SimRobot

        size = FRAME_SIZE.get(renderer(), (320, 240))
        robot = SimRobot(world=None, render_size=size)  # the session loads the world, once
        return Session(robot, cases_dir=self.cases_dir, context=self.context,
                       interaction=self.interaction, snapshots_dir=None, world=self.world)

    @on(SessionReady)
    def _session_ready(self, msg: SessionReady) -> None:
        self.session = msg.session
        self.session.camera = self.camera  # F4 may have been pressed while it started
        self._steps = msg.steps
        self.ready_at = time.perf_counter()
        bar = self.bar
        bar.set_users(msg.session.users.ids(), self.context.user)
        if msg.facts.rooms:
            bar.set_rooms(msg.facts.rooms, msg.location)
        if msg.location != self.context.location:
            self.context = replace(self.context, location=msg.location)
        self._world(WorldChanged(msg.facts))
        self.refresh_cases()
        self.mode = InputMode.COMMAND
        name = msg.session.users.get(self.context.user).name
        self.chat.add("robot", wording.hello(name, self.context.location))
        for text in self._queued:
            self._start(msg.session, text)
        self._queued.clear()
        # The engine, sim and case base are long-lived: move them out of the collector's
        # reach, so full collections during a run do not stall the UI loop.
        gc.collect()
        gc.freeze()
        # A run leaves thousands of objects in reference cycles; the collector's full passes
        # (30-70 ms, every thread stopped) came at random moments of a run. They are made rare
        # and the garbage collected once per command, between commands (`_collect_garbage`).
        first, second, _ = gc.get_threshold()
        gc.set_threshold(first, second, FULL_GC_EVERY)

    @on(SessionFailed)
    def _failed(self, msg: SessionFailed) -> None:
        self.failed = msg.error
        self._queued.clear()
        self.mode = InputMode.FAILED
        self.chat.add("error", f"The engine could not start: {msg.error}")

    def refresh_cases(self) -> None:
        if self.session is None:
            return
        cb = self.session.casebase
        self.cases.load(dict(cb.cases), cb.problems)

    # ---- chat: commands, answers, demonstrations ------------------------------------------
    @on(ChatPane.Submitted)
    def _submitted(self, msg: ChatPane.Submitted) -> None:
        self.submit(msg.text)

    def submit(self, text: str) -> None:
        """What typing `text` into the chat does now: the mode says."""
        mode = self.mode
        if mode is InputMode.STOP_TEACHING:
            self._echo("answer", text)
            self._stop_teaching_answer(self._command_in_teach or "", text)
        elif mode is InputMode.TEACH:
            self._echo("answer", text)
            self._step(text)
        elif mode is InputMode.ANSWER and isinstance(self.interaction.pending, Asked):
            self._echo("answer", text)
            self._open_question = None
            self.interaction.answer(text)
            self.mode = InputMode.RUNNING
        elif mode in BUSY:
            self.chat.add("note", "I am busy with the current task: wait, or press Escape to stop it.")
        elif mode is InputMode.FAILED:
            self._echo("user", text)
            self.chat.add("error", "The engine did not start (see above): fix that and start "
                                   "idro again; ctrl+q quits.")
        elif self.session is None:
            self._echo("user", text)
            self._queued.append(text)
            self.chat.add("note", "I am still starting the engine and the simulation; I will do it then.")
        else:
            self._echo("user", text)
            self._start(self.session, text)

    def _step(self, text: str) -> None:
        """One line of a demonstration, unless it reads like a new command (then: ask)."""
        if self._reads_like_a_command(text):
            self._command_in_teach = text
            self.chat.add("question", f"{text!r} reads like a new command, not a step. Stop "
                                      "teaching and do it instead?  [yes / no]")
            self.mode = InputMode.STOP_TEACHING
            return
        if self.interaction.add_step(text):
            self.chat.add("note", f"{len(self.interaction.steps)} steps taken; mapping them…")
            self.mode = InputMode.RUNNING
        else:
            self.mode = InputMode.TEACH

    def _reads_like_a_command(self, text: str) -> bool:
        if self._steps is None or self.session is None or text.strip().lower() in AppInteraction.DONE_WORDS:
            return False
        from engine.retain.teach import TEACH_PREFIX, reads_like_a_command

        if text.strip().lower().startswith(TEACH_PREFIX):
            return True
        return reads_like_a_command(text, self.interaction.steps, self._steps,
                                    self.session.lexicon, self.context)

    def _stop_teaching_answer(self, command: str, text: str) -> None:
        """yes: the demonstration is cancelled and `command` runs next; no: it is a step."""
        reading = interpret(text, Ask("interaction", "", "stop-teaching", text, "yes-no"))
        if reading.polarity is None:
            self.chat.add("question", "yes (stop teaching and do it) or no (it is a step)?")
            return
        self._command_in_teach = None
        if reading.polarity == "yes":
            self._after_run = command
            n = len(self.interaction.steps)
            self.chat.add("note", f"teaching stopped: the {n} step{'s' if n != 1 else ''} typed "
                                  f"{'are' if n != 1 else 'is'} dropped; then {command!r}")
            self.mode = InputMode.RUNNING
            self.interaction.abort()
        else:
            self.interaction.add_step(command)
            self.chat.add("note", f"kept as step {len(self.interaction.steps)}")
            self.mode = InputMode.TEACH

    def _echo(self, kind: str, text: str) -> None:
        self._echoed.append(text)
        self.chat.add(kind, text)

    def _start(self, session: AppSession, text: str) -> None:
        bar = self.bar
        if bar.time_error:
            self.chat.add("error", f"{bar.time_error}; then send the command again")
            return
        self.mode = InputMode.RUNNING
        self.trace.clear()
        self.cases.clear_in_use()
        self._open_question = None
        self._run(session, text, bar.time)

    @work(thread=True, exclusive=True, exit_on_error=False, group="run")
    def _run(self, session: AppSession, text: str, at: str) -> None:
        try:
            with self._session_calls:  # after a speaker's move the user asked for
                session.set_context(time=at)
                done = session.command(text)
        except IdroError as exc:
            self.post_message(RunFinished(None, str(exc)))
            return
        self.post_message(RunFinished(done))

    def on_worker_state_changed(self, event: Worker.StateChanged) -> None:
        if event.state is not WorkerState.ERROR:
            return
        error = f"{type(event.worker.error).__name__}: {event.worker.error}"
        if event.worker.group in ("run", "world", "snap"):
            self.post_message(RunFinished(None, error))
        elif event.worker.group == "prefs":
            self.chat.add("error", f"I could not forget it: {error}")
        elif event.worker.group == "context":
            self._moving = None
            self.chat.add("error", f"I could not move {self.context.user} there: {error}")
        elif event.worker.group == "user":
            self.chat.add("error", f"I cannot tell where {self.context.user} is: {error}")

    @on(RunFinished)
    def _finished(self, msg: RunFinished) -> None:
        if msg.error:
            self.chat.add("error", msg.error)
        if msg.done is not None:
            self._show_done(msg.done)
        self.interaction.abort()
        self._command_in_teach = None
        self.mode = InputMode.COMMAND
        self.set_timer(0.3, self._collect_garbage)
        if self.session is not None:
            self._say_refused_write(self.session)
            self._refresh_world(self.session)
            if self._after_run:
                text, self._after_run = self._after_run, None
                self._echo("user", text)
                self._start(self.session, text)

    def _collect_garbage(self) -> None:
        """The cycles a command left, collected while no run goes (~40 ms of the UI loop)."""
        if not self.running:
            gc.collect()

    def _say_refused_write(self, session: AppSession) -> None:
        """A preference the run learned that the disk refused to save (read-only, full): one
        line naming the file, once, as `idro run` says it; the session still uses it."""
        error = getattr(session.users, "write_error", None)
        if error is not None and error is not self._refused_write:
            self._refused_write = error
            self.chat.add("error", f"Not saved, only remembered until you quit: {error}")

    def _show_done(self, done: events.Done) -> None:
        if done is self.last_done:
            return
        self.last_done = done
        kind = "robot" if done.outcome == "success" else "error"
        self.chat.add(kind, wording.done(done))

    def _refresh_world(self, session: AppSession) -> None:
        """The World pane from the world model now: one worker asks the body; asked again
        meanwhile, it asks once more when done (not a cancelled worker per request)."""
        with self._facts_lock:
            if self._facts_busy:
                self._facts_again = True
                return
            self._facts_busy = True
        self._fetch_world(session)

    @work(thread=True, exit_on_error=False, group="facts")
    def _fetch_world(self, session: AppSession) -> None:
        try:
            while True:
                session.world_now()  # the world model asks the body
                self.post_message(WorldChanged(session.world.facts, session.world.belongings()))
                with self._facts_lock:
                    if not self._facts_again:
                        return
                    self._facts_again = False
        finally:
            with self._facts_lock:
                self._facts_busy = self._facts_again = False

    @on(WorldChanged)
    def _world(self, msg: WorldChanged) -> None:
        self.world_facts = msg.facts
        self.query_one(WorldPane).show(msg.facts, msg.belongings)

    @on(InteractionRequest)
    def _request(self, msg: InteractionRequest) -> None:
        req = msg.request
        if self.interaction.pending != req:
            return  # answered or aborted meanwhile
        if isinstance(req, Asked):
            self._show_question(req.question)
            self.mode = InputMode.ANSWER
        elif isinstance(req, DemonstrationWanted):
            if req.prompt not in self.chat.texts("question")[-1:]:
                self.chat.add("question", req.prompt)
            self.chat.add("note", "type the steps one per line; 'done' ends the demonstration, "
                                  "Escape cancels it")
            self.mode = InputMode.TEACH
        self._to_chat()

    def _show_question(self, q: events.Question) -> None:
        if self._open_question == (q.id, q.text):
            return  # the Question event and the Interaction's request: shown once
        self._open_question = (q.id, q.text)
        opts = f"  [{' / '.join(q.options)}]" if q.options else ""
        self.chat.add("question", q.text + opts)
        self._to_chat()  # a question is answered in the chat: the chat is on screen

    # ---- the engine's event stream ----------------------------------------------------------
    @on(EngineEvent)
    def _engine_event(self, msg: EngineEvent) -> None:
        self.show_event(msg.event, strips=msg.strips)

    def show_event(self, ev: events.Event, replay: bool = False, strips: list | None = None) -> None:
        """Route one engine event to its panes (also used to replay the last run)."""
        self.trace.handle(ev)
        if isinstance(ev, events.ContextChanged) and not replay:
            self.follow_speaker(ev.location, ev.user)
            if (ev.user, ev.location) != self._moving:  # a move the user asked for: said once
                self.chat.add("note", ev.why)
        if isinstance(ev, events.Said):
            if ev.text in self._echoed:
                self._echoed.remove(ev.text)
            else:
                self.chat.add("user", ev.text)
        elif isinstance(ev, events.Understood):
            self.chat.add("note", wording.understood(ev, self._names()))
        elif isinstance(ev, events.Retrieved):
            self.query_one(RetrievalPane).show(ev)
            self.cases.mark(ev.case_id, "in-use")
            self.chat.add("note", wording.retrieved(ev))
        elif isinstance(ev, events.Question):
            if not replay:
                self._show_question(ev)
        elif isinstance(ev, events.Reply):
            self.chat.add("robot", ev.text)
        elif isinstance(ev, events.Replanned):  # the robot says what it does instead
            self.chat.add("note", wording.replanned(ev))
        elif isinstance(ev, events.Snapshot):
            self.query_one(SnapshotPane).show(ev.frame, ev.label, strips, ev.camera)
        elif isinstance(ev, events.Retained | events.Taught):
            self._stored(ev)
        elif isinstance(ev, events.Done) and not replay:
            self._show_done(ev)

    def _stored(self, ev: events.Retained | events.Taught) -> None:
        """A case the run kept, updated or was taught: in the browser, and said in the chat."""
        mark = ("taught" if isinstance(ev, events.Taught) else "retained" if ev.novel
                else "updated" if ev.path else None)
        if mark is not None:
            self._case_from_session(ev.case_id)
            self.cases.mark(ev.case_id, mark)
            if mark != "updated":
                self.cases.reveal(ev.case_id)
        self.chat.add("note", wording.stored(ev))

    def _names(self) -> dict[str, str]:
        """Each household member's id -> the name the house calls them, the speaker as 'you'."""
        names = {}
        if self.session is not None:
            names = {uid: self.session.users.get(uid).name for uid in self.session.users.ids()}
        names[self.context.user] = "you"
        return names

    def _case_from_session(self, case_id: str) -> None:
        if self.session is None:
            return
        case = self.session.casebase.cases.get(case_id)
        if case is not None:
            self.cases.add_case(case)

    @on(CaseAdded)
    def _case_added(self, msg: CaseAdded) -> None:
        self.cases.add_case(msg.case)

    @on(ContextBar.Changed)
    def _context_changed(self, msg: ContextBar.Changed) -> None:
        if msg.field == "user":
            if msg.value != self.context.user:  # a Select posts its first value on mount too
                self.switch_user(msg.value)
        elif msg.field == "location":
            if msg.value != self.context.location:  # not a Select's first value, nor the bar
                self.move_speaker(msg.value)        # following the speaker
        else:
            self._set_context(msg.field, msg.value)

    @on(ContextBar.Rejected)
    def _context_rejected(self, msg: ContextBar.Rejected) -> None:
        self.chat.add("error", msg.why)

    @on(ContextBar.Left)
    def _context_left(self) -> None:
        """A choice made in the bar (or the time entered, or Escape): typing goes on in the chat."""
        self._to_chat()

    def _set_context(self, field: str, value: str) -> bool:
        """Change the user, time or noise in the app and the session (no sim call: at once);
        False when the session refused. A location moves the speaker: `move_speaker`."""
        if self.session is not None and field != "time":
            try:
                self.session.set_context(**{field: value})
            except IdroError as exc:
                self.chat.add("error", str(exc))
                return False
        self.context = replace(self.context, **{field: value})
        return True

    def move_speaker(self, room: str) -> None:
        """The user said the speaker is in `room`: the session places them there, in a worker
        (the sim does it; on the UI thread it stalled the loop), and the chat says so. A command
        sent meanwhile waits for it (`_session_calls`)."""
        self.context = replace(self.context, location=room)
        if self.session is not None:
            self._moving = (self.context.user, room)
            self._place_speaker(self.session, self.context.user, room)

    @work(thread=True, exit_on_error=False, group="context")
    def _place_speaker(self, session: AppSession, user: str, room: str) -> None:
        with self._session_calls:
            try:
                session.set_context(location=room)
            except IdroError as exc:
                self.post_message(SpeakerMoved(user, room, str(exc)))
                return
        self.post_message(SpeakerMoved(user, room))

    @on(SpeakerMoved)
    def _speaker_moved(self, msg: SpeakerMoved) -> None:
        self._moving = None
        if msg.error:
            self.chat.add("error", msg.error)
            if self.session is not None and msg.room == self.context.location:
                self.follow_speaker(self.session.context.location)  # where the session has them
            return
        self.chat.add("note", wording.moved(self._names().get(msg.user, "you"), msg.room))
        if self.session is not None and not self.running:
            self._refresh_world(self.session)

    # ---- the household: who is speaking, and from where ----------------------------------
    def switch_user(self, user: str) -> None:
        """Let `user` speak: the context bar's dropdown and the palette's "Switch user" both
        come here. Where they are is the world's to say (a worker asks the sim)."""
        bar = self.bar
        if not self._set_context("user", user):
            bar.set_user(self.context.user)
            return
        bar.set_user(user)
        if self.session is None:
            self._say_speaker(user, placed=False)
        else:
            self._place_user(self.session, user)

    @work(thread=True, exclusive=True, exit_on_error=False, group="user")
    def _place_user(self, session: AppSession, user: str) -> None:
        """Where the world has the new speaker: the context's location (sim calls: a worker)."""
        room = session.robot.world_facts().people.get(user, "")
        if room and room != session.context.location:
            with self._session_calls:
                session.set_context(location=room)  # they are there: nobody moves
        self.post_message(UserPlaced(user, room))

    @on(UserPlaced)
    def _user_placed(self, msg: UserPlaced) -> None:
        if msg.user != self.context.user:
            return  # switched again meanwhile: the later switch speaks
        if msg.room and msg.room != self.context.location:
            self.context = replace(self.context, location=msg.room)
            self.bar.set_location(msg.room)
        self._say_speaker(msg.user, placed=bool(msg.room) and msg.room == self.context.location)
        if self.session is not None:
            self._refresh_world(self.session)

    def follow_speaker(self, room: str, user: str = "") -> None:
        """The session moved the speaker (guided them to another room, or placed them where the
        user said): the context bar follows them."""
        if user and user != self.context.user:
            return
        if room and room != self.context.location:
            self.context = replace(self.context, location=room)
            self.bar.set_location(room)

    def _say_speaker(self, user: str, placed: bool) -> None:
        name = self.session.users.get(user).name if self.session is not None else user
        where = self.context.location.replace("_", " ")
        if not where:
            self.chat.add("note", f"{name} is speaking; the house does not place them: "
                                  "set the location above")
        elif placed:
            self.chat.add("note", f"{name} is speaking from the {where}")
        else:
            self.chat.add("note", f"{name} is speaking from the {where} (not in the house yet: "
                                  "the robot will find them there)")

    @on(CaseBrowser.CaseSelected)
    def _case_selected(self, msg: CaseBrowser.CaseSelected) -> None:
        self.cases.border_subtitle = msg.case_id

    # ---- actions (keys and the command palette) ------------------------------------------
    def action_stop(self) -> None:
        if not self.running:
            return
        if self.mode in (InputMode.TEACH, InputMode.STOP_TEACHING):
            n = len(self.interaction.steps)
            self.chat.add("note", f"teaching cancelled: the {n} step{'s' if n != 1 else ''} typed "
                                  f"{'are' if n != 1 else 'is'} dropped; nothing is learned")
        else:
            self.chat.add("note", "stopping: the robot stops, puts down what it holds, stows its arm")
        if self.session is not None:
            self.session.cancel()
        self.interaction.abort()

    def action_help(self) -> None:
        self.app.action_help()

    def action_snapshot(self) -> None:
        if self.session is not None:
            self._snapshot(self.session)

    @work(thread=True, exclusive=True, exit_on_error=False, group="snap")
    def _snapshot(self, session: AppSession) -> None:
        session.snapshot()  # the session emits it: `_forward` posts it to the pane

    def action_switch_camera(self) -> None:
        """F4: the snapshot pane between the overview and the robot's head camera; the run's
        snapshots after each sub-task follow it, and a frame of the new view is taken now."""
        self.camera = "robot" if self.camera == "overview" else "overview"
        self.query_one(SnapshotPane).set_camera(self.camera)
        self.chat.add("note", f"the snapshot pane shows the {VIEWS[self.camera]} (F4 switches back)")
        if self.compact:
            self.show_pane("snapshot")
        if self.session is not None:
            self.session.camera = self.camera
            self._snapshot(self.session)

    # ---- what the robot knows about the user (F5) ------------------------------------------
    def action_show_preferences(self) -> None:
        if self.session is None:
            self.chat.add("note", "starting the engine…; what I know about you shows once it runs")
            return
        users = self.session.users
        user = self.context.user
        self.app.push_screen(PreferencesScreen(users.get(user), users.learned(user),
                                               _short(users.path_shipped)))

    def forget(self, user: str, key: str | None) -> None:
        """F5's Forget (the screen's message reaches the app, which hands it here)."""
        if self.session is not None:
            self._forget_in_store(self.session, user, key)

    @work(thread=True, exclusive=True, exit_on_error=False, group="prefs")
    def _forget_in_store(self, session: AppSession, user: str, key: str | None) -> None:
        """The store's own forget (as `idro users forget`): it writes preferences.yaml."""
        try:
            keys = session.users.forget(user, key)
        except IdroError as exc:
            self.post_message(Forgotten(user, [], str(exc)))
            return
        self.post_message(Forgotten(user, keys))

    @on(Forgotten)
    def _forgotten(self, msg: Forgotten) -> None:
        if msg.error:
            note = msg.error
            self.chat.add("error", msg.error)
        else:
            note = wording.forgotten(msg.user, msg.keys)
            self.chat.add("note", note)
        screen = self.app.screen
        if isinstance(screen, PreferencesScreen) and self.session is not None:
            users = self.session.users
            screen.show(users.get(msg.user), users.learned(msg.user), note)

    def action_replay(self) -> None:
        if self.session is None or self.running:
            return
        past = list(self.session.last_events)
        if not past:
            self.chat.add("note", "no run to replay yet")
            return
        self.trace.clear()
        self.chat.add("note", f"replaying the last run ({len(past)} events)")
        snaps = [ev for ev in past if isinstance(ev, events.Snapshot)]
        for ev in past:
            if isinstance(ev, events.Said | events.Reply | events.Understood):
                continue
            if isinstance(ev, events.Snapshot) and ev is not snaps[-1]:
                continue  # rendering every frame again only delays the last one
            self.show_event(ev, replay=True)

    def action_reset_world(self) -> None:
        if self.running:
            self.chat.add("note", "stop the run first (Escape)")
        if self.session is None or self.running:
            return
        self.trace.clear()
        self.chat.add("note", f"resetting the world '{self.world}': everything back where the "
                              "world file puts it")
        self.mode = InputMode.RUNNING
        self._reset_world(self.session)

    def action_load_world_file(self) -> None:
        from idro_tui.widgets.world_file import WorldFileScreen

        self.app.push_screen(WorldFileScreen(), self.load_world_file)

    def load_world_file(self, world: str | None) -> None:
        """Check the house (one line in the chat when it is wrong), then reset the sim into it."""
        from idro_tui.app import check_start_options

        if not world:
            return
        if is_world_path(world):
            world = str(Path(world).expanduser().resolve())
        try:
            check_start_options(self.context.user, world)
        except IdroError as exc:
            self.chat.add("note", f"not loaded: {exc}")
            return
        self.world = world
        self.action_reset_world()

    @work(thread=True, exclusive=True, exit_on_error=False, group="world")
    def _reset_world(self, session: AppSession) -> None:
        with self._session_calls:
            session.reset_world(self.world)
        session.snapshot("the world reset")  # emitted: the pane shows the house as it is now
        self.post_message(RunFinished(events.Done("success", "world reset")))

    def action_focus_filter(self) -> None:
        if self.compact:
            self.show_pane("cases")
        self.query_one("#case-filter").focus()

    def action_focus_chat(self) -> None:
        self._to_chat()

    def action_focus_context(self) -> None:
        """F2: the context bar's first field (Tab moves on to location, time and noise)."""
        self.query_one("#ctx-user").focus()

    def action_show_world(self) -> None:
        if self.compact:
            self.show_pane("world")
        self.query_one(WorldPane).focus()

    def action_next_pane(self, step: int = 1) -> None:
        names = list(PANES)
        self.show_pane(names[(names.index(self.pane) + step) % len(names)])
        if self.pane == "chat":
            self.chat.input.focus()

    def show_case(self, case_id: str) -> None:
        if not self.cases.show_case(case_id):
            self.chat.add("note", f"no case {case_id} (is a filter hiding it?)")
        elif self.compact:
            self.show_pane("cases")

    def case_ids(self) -> Iterable[str]:
        return sorted(self.cases.cases)

    def user_ids(self) -> Iterable[str]:
        return self.session.users.ids() if self.session is not None else [self.context.user]


def _short(path: Path) -> str:
    """A path as the help and the screens say it: relative to the repository when inside it."""
    try:
        return str(Path(path).resolve().relative_to(Path(__file__).resolve().parent.parent))
    except ValueError:
        return str(path)


__all__ = ["HelpScreen", "MainScreen", "SessionFactory"]
