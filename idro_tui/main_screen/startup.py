"""Start-up: the Session and the simulation are built in a background worker after the first
frame (start-up stays fast), then the panes are filled and the collector tuned for a long session.
"""

from __future__ import annotations

import gc
import time
from dataclasses import replace

from textual import on, work

from engine import events
from engine.rtdl.model import Case
from idro_tui import wording
from idro_tui.main_screen.base import ScreenPart
from idro_tui.messages import CaseAdded, EngineEvent, SessionFailed, SessionReady, WorldChanged
from idro_tui.modes import InputMode
from idro_tui.session_api import AppSession
from idro_tui.widgets.snapshot import SnapshotPane, halfcell_strips, renderer

# The sim's frame size: a terminal with Sixel or kitty graphics shows real pixels, so it gets
# more of them; half-block cells show at most ~120x80 "pixels" and are built from 320x240.
FRAME_SIZE = {"graphics": (640, 480)}
# The collector's full pass after this many of its middle ones (Python's default: 10); the app
# collects between commands itself (runs.py).
FULL_GC_EVERY = 100


class StartUp(ScreenPart):
    """Builds the session off the UI thread; then calls `_world` (world_view) and `_start`
    (runs, for commands typed meanwhile)."""

    def _first_frame(self) -> None:
        self.first_frame_at = time.perf_counter()
        self._load_session()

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

    @on(CaseAdded)
    def _case_added(self, msg: CaseAdded) -> None:
        self.cases.add_case(msg.case)
