"""The retrieval explanation (the paper's Fig. 4): why this case was chosen, per feature."""
from __future__ import annotations

from typing import Any

from rich.text import Text
from textual.app import ComposeResult
from textual.containers import Vertical
from textual.widgets import DataTable, Label

from engine.events import Retrieved

COLUMNS = ("feature", "w", "query", "case", "contrib")


def _num(value: Any, fmt: str) -> str:
    try:
        return format(float(value), fmt)
    except (TypeError, ValueError):
        return "" if value is None else str(value)


class RetrievalPane(Vertical):
    """A table of each feature's weight, query value, case value and contribution."""

    def __init__(self, *, id: str | None = None) -> None:  # noqa: A002 - Textual's name
        super().__init__(id=id)
        self.border_title = "Retrieval (Fig. 4)"
        self.case_id: str | None = None
        self._shown: Retrieved | None = None
        self._width = 0  # the pane's width when the table was last built

    def compose(self) -> ComposeResult:
        yield Label("no case retrieved yet", id="retrieval-summary")
        yield DataTable(id="retrieval-table", cursor_type="none", zebra_stripes=True, cell_padding=0)
        yield Label("", id="retrieval-alternatives")

    def on_mount(self) -> None:
        table = self.query_one("#retrieval-table", DataTable)
        for col in COLUMNS:
            table.add_column(col, key=col)

    def _columns(self, rows: list[tuple[str, ...]]) -> None:
        """Size each column to its content (capped), then narrow the widest words' columns
        until the table fits the pane: nothing scrolls sideways or is cut at the edge."""
        table = self.query_one("#retrieval-table", DataTable)
        table.clear(columns=True)
        # each column its content and one space after it (no cell padding: 8 columns of a 40
        # column pane went to padding)
        widths = [min(max([len(col), *(len(r[i]) for r in rows)]), 12) + 1
                  for i, col in enumerate(COLUMNS)]
        room = table.size.width - 1  # the scrollbar
        for name, least in (("query", 8), ("case", 8), ("feature", 7)):  # values give way first
            i = COLUMNS.index(name)
            while table.size.width and sum(widths) > room and widths[i] > least:
                widths[i] -= 1
        for col, width in zip(COLUMNS, widths, strict=True):
            table.add_column(col, key=col, width=width)

    def on_resize(self) -> None:
        # the columns fit the new width; a pane shown again at its width (the compact layout
        # hid it) is as it was: rebuilding the table there cost a layout of the screen
        if self._shown is not None and self.size.width != self._width:
            self.show(self._shown)

    def rows(self) -> list[tuple[str, ...]]:
        table = self.query_one("#retrieval-table", DataTable)
        return [tuple(str(c) for c in table.get_row(k)) for k in table.rows]

    def show(self, ev: Retrieved) -> None:
        self.case_id = ev.case_id
        self._shown = ev
        self._width = self.size.width
        self.query_one("#retrieval-summary", Label).update(
            Text.assemble((ev.case_id, "bold"), ("  distance ", "dim"),
                          (f"{ev.distance:.3f}", "bold cyan")), layout=False)  # one line (app.tcss)
        plain = []
        for name, f in ev.features.items():
            f = f if isinstance(f, dict) else {}
            plain.append((name, _num(f.get("weight"), "g"), str(f.get("query", "")),
                          str(f.get("case", "")), _num(f.get("contribution"), ".3f")))
        self._columns(plain)
        table = self.query_one("#retrieval-table", DataTable)
        for name, weight, query, case, contrib in plain:
            same = query.lower() == case.lower()
            table.add_row(name, weight, query, Text(case, style="" if same else "bold yellow"),
                          Text(contrib, style="dim" if same else "bold"), key=name)
        alts = ", ".join(f"{cid} {d:.3f}" for cid, d in ev.alternatives)
        lines = [f"next: {alts}"] if alts else []
        if ev.passed_over:
            p = ev.passed_over
            shown = f"{p.get('case_id')} {float(p.get('distance', 0)):.3f}"
            lines.append(f"passed over: {shown} ({p.get('why', '')})")
        self.query_one("#retrieval-alternatives", Label).update("\n".join(lines), layout=False)
