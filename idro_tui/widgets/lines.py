"""Scrolling views of ready-made lines whose own size the stylesheet fixes (the chat, the trace).

Textual lays the whole screen out again when a widget's virtual size changes (the reactive is
declared with layout=True): a chat line or a trace row each cost a layout of every pane, 30-120
ms of the UI loop in a long session. A view whose box does not depend on its content needs no
layout for that, only its scrollbar moved; one is done when the scrollbar appears or goes.
"""
from __future__ import annotations

from functools import partial

from rich.console import RenderableType
from textual import events
from textual.geometry import Size
from textual.scroll_view import ScrollView
from textual.strip import Strip

# When the width changes, the log wraps at once the items that fill NOW screens from its end,
# then CHUNK older items every FILL_EVERY seconds.
NOW = 2
CHUNK = 20
FILL_EVERY = 0.03


class FixedScrollView(ScrollView):
    """A ScrollView sized by CSS (not by its content)."""

    def grow(self, size: Size) -> None:
        """The content is now `size`: scroll range and scrollbar, a layout only when needed."""
        if size == self.virtual_size:
            return
        height = self.scrollable_content_region.height
        bar_before = self.virtual_size.height > height
        bar_after = size.height > height
        if bar_before != bar_after or size.width != self.virtual_size.width or not height:
            self.virtual_size = size  # the scrollbar comes or goes: a layout places it
            return
        self.set_reactive(ScrollView.virtual_size, size)
        self._scroll_update(size)
        self.refresh()


class LineLog(FixedScrollView, can_focus=True):
    """Renderables written one after another, each wrapped to the width when written and again
    when the width changes; the view follows the end unless the user scrolled up."""

    DEFAULT_CSS = "LineLog { height: 1fr; overflow-x: hidden; }"

    def __init__(self, *, keep: int = 300, id: str | None = None) -> None:  # noqa: A002
        super().__init__(id=id)
        self.keep = keep
        self._items: list[RenderableType] = []
        self._spans: list[int] = []  # how many lines each item has (0: not wrapped yet)
        self.lines: list[Strip] = []
        self._width = 0
        self._pending = 0  # the items before this one are not in `lines` yet (a re-wrap goes on)
        self._next = 0  # the items before this one are not wrapped at this width yet
        self._older: list[Strip] = []  # the lines of the items from `_next` to `_pending`
        self._generation = 0  # one per re-wrap: a later one stops an earlier one's fill

    def write(self, item: RenderableType) -> None:
        follow = self.scroll_y >= self.max_scroll_y
        self._items.append(item)
        self._trim()
        if self._width:
            strips = self._render(item)
            self._spans.append(len(strips))
            self.lines.extend(strips)
            self.grow(Size(self._width, len(self.lines)))
            self.refresh()
            if follow:
                self.scroll_end(animate=False, immediate=False, x_axis=False)
        else:
            self._spans.append(0)

    def _trim(self) -> None:
        """Keep the last `keep` items (not while a re-wrap's older lines are still being made)."""
        if self._pending or len(self._items) <= self.keep:
            return
        drop = len(self._items) - self.keep
        del self._items[:drop]
        del self.lines[: sum(self._spans[:drop])]
        del self._spans[:drop]

    def clear(self) -> None:
        self._generation += 1
        self._pending = self._next = 0
        self._older = []
        self._items.clear()
        self._spans.clear()
        self.lines.clear()
        self.grow(Size(self._width, 0))
        self.refresh()

    def _render(self, item: RenderableType) -> list[Strip]:
        console = self.app.console
        options = console.options.update_width(self._width)
        return [Strip(line).adjust_cell_length(self._width)
                for line in console.render_lines(item, options, pad=False)] or [Strip.blank(self._width)]

    def on_resize(self, event: events.Resize) -> None:
        width = self.scrollable_content_region.width
        if width and width != self._width:
            self._width = width
            self._rewrap()

    def _rewrap(self) -> None:
        """The items wrapped at the new width: from the end back until NOW screens are filled,
        the older ones a CHUNK at a time between frames (`_fill`), shown together when all are
        made. Re-wrapping a long chat at once held the UI loop 50-70 ms per resize, and adding
        each chunk as made repainted the log and its scrollbar each time (bench/soak.py --slow)."""
        self._generation += 1
        self.lines, self._spans, self._older = [], [0] * len(self._items), []
        want = NOW * max(1, self.scrollable_content_region.height)
        newest: list[list[Strip]] = []
        first, count = len(self._items), 0
        while first > 0 and count < want:
            first -= 1
            strips = self._render(self._items[first])
            self._spans[first] = len(strips)
            newest.append(strips)
            count += len(strips)
        for strips in reversed(newest):
            self.lines.extend(strips)
        self._pending = self._next = first
        self.virtual_size = Size(self._width, len(self.lines))
        self.scroll_end(animate=False, immediate=False, x_axis=False)
        self.refresh()
        if first:
            self.set_timer(FILL_EVERY, partial(self._fill, self._generation))

    def _fill(self, generation: int) -> None:
        """Wrap the CHUNK items before the oldest wrapped one; when none is left, show them."""
        if generation != self._generation or not self._pending:
            return  # the width changed again (or the log was cleared): that re-wrap fills
        start = max(0, self._next - CHUNK)
        older: list[Strip] = []
        for i in range(start, self._next):
            strips = self._render(self._items[i])
            self._spans[i] = len(strips)
            older.extend(strips)
        self._older[0:0] = older
        self._next = start
        if start:
            self.set_timer(FILL_EVERY, partial(self._fill, generation))
            return
        follow = self.scroll_y >= self.max_scroll_y
        before = len(self.lines)
        self.lines[0:0] = self._older
        self._older, self._pending = [], 0
        self._trim()
        self.grow(Size(self._width, len(self.lines)))
        if follow:
            self.scroll_end(animate=False, immediate=False, x_axis=False)
        else:  # the view stays on the lines it shows
            self.scroll_to(y=self.scroll_y + len(self.lines) - before, animate=False, immediate=True)
        self.refresh()

    def render_line(self, y: int) -> Strip:
        line = y + self.scroll_offset.y
        width = self.size.width
        style = self.rich_style
        if 0 <= line < len(self.lines):
            return self.lines[line].apply_style(style).extend_cell_length(width, style).crop(0, width)
        return Strip.blank(width, style)
