"""A command's run: its exclusive thread worker, the engine's events routed to the panes as
they come, the end of the run, and Escape and Ctrl+R (replay). No worker touches a widget: they
post messages (idro_tui/messages.py).
"""

from __future__ import annotations

import gc
from functools import partial

from textual import on, work
from textual.worker import Worker, WorkerState

from engine import events
from engine.errors import IdroError
from idro_tui import wording
from idro_tui.main_screen.base import ScreenPart
from idro_tui.messages import EngineEvent, RunFinished
from idro_tui.modes import InputMode
from idro_tui.session_api import AppSession
from idro_tui.widgets.retrieval import RetrievalPane
from idro_tui.widgets.snapshot import SnapshotPane


class Runs(ScreenPart):
    """Runs commands; calls `_echo` and `_show_question` (conversation), `_names` and
    `follow_speaker` (household), `_refresh_world` (world_view)."""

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
        self.set_timer(0.3, partial(self._collect_garbage, young=msg.reset))
        if self.session is not None:
            self._say_refused_write(self.session)
            self._refresh_world(self.session)
            if self._after_run:
                text, self._after_run = self._after_run, None
                self._echo("user", text)
                self._start(self.session, text)

    def _collect_garbage(self, young: bool = False) -> None:
        """The cycles a command left, collected while no run goes; what outlives the command
        (the chat's lines, the trace, cases retained) is then frozen out of later passes. Without
        it each full pass walked everything the session had made: 40-70 ms at command 40, 115-190
        ms later, every thread stopped (bench/soak.py --slow). A cycle among frozen objects that
        dies later is not reclaimed; the soak's RSS row shows what that costs. After a world
        reset only the young generations are collected: what the reset built is the new house,
        which lives on, and a full pass over it stopped the UI loop 70-90 ms."""
        if not self.running:
            gc.collect(1 if young else 2)
            gc.freeze()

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

    def _case_from_session(self, case_id: str) -> None:
        if self.session is None:
            return
        case = self.session.casebase.cases.get(case_id)
        if case is not None:
            self.cases.add_case(case)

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
