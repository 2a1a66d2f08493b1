"""What every part of the main screen shares: the input mode and how it is shown, and the panes.

The main screen is one `Screen` assembled from parts, one job each (idro_tui/main_screen/):
`layout` (wide or compact, which pane shows, where a key goes), `startup` (the engine and sim
built off the UI thread), `conversation` (what typing into the chat does: a command, an
answer, a demonstration step), `runs` (a command's worker and its event stream in the panes),
`household` (who speaks, from which room, what is learned about them), `world_view` (the World
and Snapshot panes, the world reset). Each part is a `ScreenPart`, so its `@on` handlers are
Textual's own. A part calls another part's methods only as its class docstring names them;
`base` imports no part, the parts import only `base`, and `screen` assembles them.
"""

from __future__ import annotations

import time

from textual.reactive import var
from textual.screen import Screen

from engine.understand.query import Context
from idro_tui.interaction_ui import AppInteraction, Asked
from idro_tui.modes import BUSY, LOOKS, InputMode
from idro_tui.session_api import AppSession
from idro_tui.widgets.case_browser import CaseBrowser
from idro_tui.widgets.chat import ChatPane
from idro_tui.widgets.context_bar import ContextBar
from idro_tui.widgets.trace import TracePane

# A run shorter than this still shows its busy sign this long (a refusal takes 50 ms).
MIN_BUSY_SECONDS = 0.6


class ScreenPart(Screen[None]):
    """The state and panes all parts read (MainScreen.__init__ sets the state)."""

    mode: var[InputMode] = var(InputMode.STARTING, always_update=True, init=False)
    session: AppSession | None
    context: Context
    interaction: AppInteraction
    _busy_since: float

    @property
    def running(self) -> bool:
        return self.mode in BUSY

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
