"""The main screen's layout and focus: every pane at once when wide, one pane as tabs when
narrow or low, and typing that reaches the chat wherever the focus is.
"""

from __future__ import annotations

from functools import partial

from textual import events as keys
from textual import on
from textual.dom import DOMNode
from textual.geometry import Size
from textual.screen import Screen
from textual.widgets import Footer, Input, Select, Tabs

from idro_tui.main_screen.base import ScreenPart
from idro_tui.widgets.case_browser import CaseBrowser
from idro_tui.widgets.world import WorldPane

# The panes, in the order the compact layout's tabs list them, and the boxes that hold them.
PANES = {"chat": "Chat", "trace": "Trace", "cases": "Cases", "snapshot": "Snapshot",
         "world": "World", "retrieval": "Retrieval"}
_BOXES = {"#work": ("chat", "cases", "trace"), "#top": ("chat", "cases"),
          "#side": ("snapshot", "world", "retrieval")}
# Narrower or lower than this, the panes are tabs, one at a time (80x24 shows the chat whole).
COMPACT_BELOW = Size(110, 32)
# The compact layout's footer has 80 columns: these keys work there but are not listed.
_WIDE_FOOTER_ONLY = frozenset({"show_world", "switch_camera", "snapshot", "replay", "focus_filter",
                               "show_preferences"})
# Below this width the wide layout's footer has no room for these two either (120 columns cut
# "^p palette"); they keep working, and F1 lists them.
ROOMY_FOOTER = 150
_ROOMY_FOOTER_ONLY = frozenset({"snapshot", "replay"})


# The nodes app.tcss's `.-compact ...` rules select: only they are restyled on a switch.
_COMPACT_STYLED = ("#panes", "Header", "#context .ctx-label", "#context Select", "#ctx-time",
                   *_BOXES, *(f"#{pane}" for pane in PANES))


class PaneLayout(ScreenPart):
    """Which pane shows, and where the focus and the typed keys go."""

    compact: bool
    roomy: bool
    pane: str
    _laid_out_at: Size | None = None  # the size Textual last laid the screen out at

    def on_resize(self, event: keys.Resize) -> None:
        """A switch between the layouts restyles their nodes now and lets Textual lay out and
        paint the screen at the new size on the next turns of the loop, nothing painted between:
        done in one turn, restyle, layout and full repaint held the UI loop 150-250 ms on the
        loaded box (bench/soak.py), and the loop's timers and input wait no longer than a part."""
        if event.size == self._laid_out_at:
            # The screen's own layout posts it a Resize of the size it was just laid out at:
            # Textual laid it out and painted it again, 40-150 ms (not a layout of the panes).
            event.prevent_default()
        elif self.is_current and self._switches(event.size):
            event.prevent_default()  # Screen._on_resize: below, after this turn
            self.app._begin_batch()  # no layout or paint of the half-switched screen meanwhile
            self._layout(event.size)
            # a timer, not call_later: the screen's queued messages run without the loop turning
            self.set_timer(0.005, partial(self._resized, event))
        else:
            self._layout(event.size)
            self._laid_out_at = event.size

    async def _resized(self, event: keys.Resize) -> None:
        try:
            if event.size == self.app.size:  # else a later Resize laid the screen out already
                await Screen._on_resize(self, event)
                self._laid_out_at = event.size
        finally:
            self.app._end_batch()

    def _switches(self, size: Size) -> bool:
        return self._compact_at(size) != self.has_class("-compact")

    @staticmethod
    def _compact_at(size: Size) -> bool:
        return size.width < COMPACT_BELOW.width or size.height < COMPACT_BELOW.height

    def _layout(self, size: Size) -> None:
        """Wide: every pane at once. Narrow or low: the chat or one other pane, as tabs."""
        compact = self._compact_at(size)
        if self.has_class("-compact") != compact:
            # Restyle only what app.tcss's `.-compact` rules select: the screen's class restyled
            # every node under it, 60-170 ms of the UI loop per switch (bench/soak.py --slow).
            self.set_class(compact, "-compact", update=False)
            self.app.stylesheet.update_nodes(self._compact_styled(), animate=False)
        roomy = size.width >= ROOMY_FOOTER
        if compact != self.compact or roomy != self.roomy:
            self.compact, self.roomy = compact, roomy
            self._footer_compact(compact)
            self.refresh_bindings()
        self.show_pane(self.pane)

    def _footer_compact(self, compact: bool) -> None:
        """The footer's style. Its keys are rebuilt for the new bindings right after (the footer
        recomposes when the app has the focus): setting `compact` restyled each old key first,
        ~30 ms of the UI loop per switch (bench/soak.py --slow)."""
        footer = self.query_one(Footer)
        if footer.compact == compact:
            return
        if self.app.app_focus:
            footer.set_reactive(Footer.compact, compact)
            footer.set_class(compact, "-compact", update=False)  # its rules style only its keys
        else:
            footer.compact = compact

    def _compact_styled(self) -> list[DOMNode]:
        nodes: list[DOMNode] = [self]
        for selector in _COMPACT_STYLED:
            nodes.extend(self.query(selector))
        return nodes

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

    @on(CaseBrowser.CaseSelected)
    def _case_selected(self, msg: CaseBrowser.CaseSelected) -> None:
        self.cases.border_subtitle = msg.case_id
