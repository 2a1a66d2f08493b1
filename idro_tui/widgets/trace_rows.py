"""The trace's table: rows of fixed columns that fit the pane's width, the last column wrapping.

Textual's DataTable re-rendered every visible cell whenever one cell changed (a change bumps
a counter that keys all its caches), and its auto-height rows ask for a layout of the screen:
with a run's dozens of rows that cost 10-30 ms of the UI loop per action event. Here each
row is rendered once into strips, again only when one of its cells changes or the width does,
and a new row moves the scrollbar only (FixedScrollView: no layout of the screen).
"""
from __future__ import annotations

from bisect import bisect_right
from collections.abc import Sequence

from rich.segment import Segment
from rich.style import Style
from rich.text import Text
from textual import events
from textual.binding import Binding
from textual.geometry import Region, Size, Spacing
from textual.message import Message
from textual.reactive import reactive
from textual.strip import Strip

from idro_tui.widgets.lines import FixedScrollView

Cell = Text | str


def fit_widths(width: int, wanted: Sequence[int], shrinkable: Sequence[int], min_last: int,
               gap: int = 1) -> list[int]:
    """Column widths that add up to `width`: each fixed column as wanted, the last one the
    rest; when the rest is under `min_last`, the `shrinkable` columns give way first (to 3)."""
    widths = list(wanted) + [0]
    rest = width - sum(widths) - gap * (len(widths) - 1)
    for i in shrinkable:
        if rest >= min_last:
            break
        give = min(widths[i] - 3, min_last - rest)
        if give > 0:
            widths[i] -= give
            rest += give
    widths[-1] = max(1, rest)
    return widths


class TraceRows(FixedScrollView, can_focus=True):
    """A header line and rows of cells; the row under the cursor is highlighted."""

    DEFAULT_CSS = """
    TraceRows { height: 1fr; overflow-x: hidden; scrollbar-gutter: stable; }
    TraceRows > .trace-rows--header { text-style: bold; background: $panel; }
    TraceRows > .trace-rows--cursor { background: $block-cursor-background; color: $block-cursor-foreground; }
    TraceRows:blur > .trace-rows--cursor { background: $block-cursor-blurred-background; }
    TraceRows > .trace-rows--even { background: $surface-lighten-1 10%; }
    """
    COMPONENT_CLASSES = {"trace-rows--header", "trace-rows--cursor", "trace-rows--even"}
    BINDINGS = [
        Binding("up", "move(-1)", "Up", show=False),
        Binding("down", "move(1)", "Down", show=False),
        Binding("home", "move(-1000000)", "First", show=False),
        Binding("end", "move(1000000)", "Last", show=False),
    ]

    class RowHighlighted(Message):
        def __init__(self, key: str) -> None:
            self.key = key
            super().__init__()

    cursor_row: reactive[int] = reactive(-1, init=False)

    def __init__(self, columns: Sequence[str], wanted: Sequence[int], shrinkable: Sequence[int] = (),
                 min_last: int = 16, *, id: str | None = None) -> None:  # noqa: A002
        super().__init__(id=id)
        self.columns = tuple(columns)
        self.wanted = tuple(wanted)  # every column's width but the last (which takes the rest)
        self.shrinkable = tuple(shrinkable)
        self.min_last = min_last
        self._keys: list[str] = []
        self._cells: dict[str, list[Cell]] = {}
        self._strips: dict[str, list[Strip]] = {}  # a row's lines at `_width`, not yet styled
        self._starts: list[int] = []  # each row's first line, in order
        self._width = 0
        self.widths: list[int] = []

    # ---- the rows ----------------------------------------------------------------------------
    @property
    def rows(self) -> list[str]:
        return list(self._keys)

    @property
    def row_count(self) -> int:
        return len(self._keys)

    def get_row(self, key: str) -> list[Cell]:
        return list(self._cells[key])

    def get_row_index(self, key: str) -> int:
        return self._keys.index(key)

    def add_row(self, *cells: Cell, key: str) -> str:
        self._keys.append(key)
        self._cells[key] = list(cells)
        self._starts.append(self._starts[-1] + len(self._lines(self._keys[-2])) if len(self._keys) > 1
                            else 0)
        self._resized()
        return key

    def update_cell(self, key: str, column: str, value: Cell) -> None:
        cells = self._cells[key]
        i = self.columns.index(column)
        if cells[i] == value:
            return
        cells[i] = value
        old = len(self._strips.pop(key, ()))
        if len(self._lines(key)) != old:  # the row grew or shrank: the later rows move
            self._restart(self._keys.index(key))
            self._resized()
        self._refresh_row(key)

    def clear(self) -> None:
        self._keys.clear()
        self._cells.clear()
        self._strips.clear()
        self._starts.clear()
        self.cursor_row = -1
        self._resized()
        self.scroll_to(0, 0, animate=False)
        self.refresh()

    def move_cursor(self, *, row: int, animate: bool = False) -> None:
        if self._keys:
            self.cursor_row = max(0, min(row, len(self._keys) - 1))

    def action_move(self, step: int) -> None:
        self.move_cursor(row=(self.cursor_row if self.cursor_row >= 0 else 0) + step)

    def watch_cursor_row(self, old: int, new: int) -> None:
        for row in (old, new):
            if 0 <= row < len(self._keys):
                self._refresh_row(self._keys[row])
        if 0 <= new < len(self._keys):
            key = self._keys[new]
            start = self._starts[new] + 1  # below the header's line
            if new == len(self._keys) - 1:  # following the run: the end, whatever its size now
                self.call_after_refresh(self.scroll_end, animate=False, immediate=True, x_axis=False)
            else:
                self.scroll_to_region(Region(0, start, 1, len(self._lines(key))), animate=False,
                                      spacing=Spacing(1, 0, 0, 0), immediate=False, force=True,
                                      x_axis=False)
            self.post_message(self.RowHighlighted(key))

    def _on_click(self, event: events.Click) -> None:
        y = event.y + self.scroll_offset.y - 1
        if y >= 0 and self._starts:
            row = bisect_right(self._starts, y) - 1
            if 0 <= row < len(self._keys):
                self.cursor_row = row

    # ---- layout and painting -------------------------------------------------------------------
    def on_resize(self, event: events.Resize) -> None:
        width = self.scrollable_content_region.width
        if width and width != self._width:
            self._width = width
            self.widths = fit_widths(width, self.wanted, self.shrinkable, self.min_last)
            self._strips.clear()
            self._restart(0)
            self._resized()
            self.refresh()

    def _restart(self, row: int) -> None:
        """Each row's first line from `row` on (after a row's height changed)."""
        line = self._starts[row - 1] + len(self._lines(self._keys[row - 1])) if row > 0 else 0
        del self._starts[row:]
        for key in self._keys[row:]:
            self._starts.append(line)
            line += len(self._lines(key))

    def _total_lines(self) -> int:
        if not self._keys:
            return 0
        return self._starts[-1] + len(self._lines(self._keys[-1]))

    def _resized(self) -> None:
        self.grow(Size(self._width, 1 + self._total_lines()))

    def _refresh_row(self, key: str) -> None:
        i = self._keys.index(key)
        top = 1 + self._starts[i] - self.scroll_offset.y
        self.refresh(Region(0, top, self.size.width, len(self._lines(key))))

    def _lines(self, key: str) -> list[Strip]:
        strips = self._strips.get(key)
        if strips is None:
            strips = self._strips[key] = self._render_cells(self._cells[key])
        return strips

    def _render_cells(self, cells: Sequence[Cell]) -> list[Strip]:
        """The row as lines: every column cut to its width, the last one wrapped."""
        if not self.widths:
            return [Strip.blank(1)]
        console = self.app.console
        columns: list[list[list[Segment]]] = []
        for i, (cell, width) in enumerate(zip(cells, self.widths, strict=False)):
            text = cell.copy() if isinstance(cell, Text) else Text(str(cell))
            if i == len(self.widths) - 1:
                lines = text.wrap(console, width, overflow="fold") or [Text()]
            else:
                text.truncate(width, overflow="ellipsis")
                lines = [text]
            columns.append([list(line.render(console)) for line in lines])
        height = max(len(c) for c in columns)
        out = []
        for y in range(height):
            segments: list[Segment] = []
            for i, (col, width) in enumerate(zip(columns, self.widths, strict=False)):
                if i:
                    segments.append(Segment(" "))
                line = Strip(col[y]) if y < len(col) else Strip.blank(width)
                segments.extend(line.adjust_cell_length(width))
            out.append(Strip(segments))
        return out

    def _header(self) -> Strip:
        return self._render_cells([Text(c) for c in self.columns])[0]

    def render_line(self, y: int) -> Strip:
        width = self.size.width
        if y == 0:  # the header stays at the top
            style = self.get_component_rich_style("trace-rows--header")
            return self._header().apply_style(style).extend_cell_length(width, style)
        line = y - 1 + self.scroll_offset.y
        row = bisect_right(self._starts, line) - 1 if self._starts else -1
        base = self.rich_style
        if row < 0 or line >= self._total_lines():
            return Strip.blank(width, base)
        key = self._keys[row]
        strip = self._lines(key)[line - self._starts[row]]
        if row == self.cursor_row:
            style: Style = base + self.get_component_rich_style("trace-rows--cursor")
        elif row % 2:
            style = base + self.get_component_rich_style("trace-rows--even")
        else:
            style = base
        return strip.apply_style(style).extend_cell_length(width, style).crop(0, width)
