"""The world as the panes show it: the World pane refreshed from the world model by one worker
at a time, the snapshot and its camera (Ctrl+T, F4), and the world reset (Ctrl+W, a world file).
"""

from __future__ import annotations

from pathlib import Path

from textual import on, work

from engine import events
from engine.errors import IdroError
from engine.paths import is_world_path
from idro_tui.main_screen.base import ScreenPart
from idro_tui.messages import RunFinished, WorldChanged
from idro_tui.modes import InputMode
from idro_tui.session_api import AppSession
from idro_tui.widgets.snapshot import VIEWS, SnapshotPane
from idro_tui.widgets.world import WorldPane


class WorldView(ScreenPart):
    """The World and Snapshot panes and the world's resets; calls `show_pane` (layout)."""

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
        self.post_message(RunFinished(events.Done("success", "world reset"), reset=True))
