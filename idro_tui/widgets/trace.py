"""The live execution trace: one row per atomic action attempt, adaptation and recovery."""
from __future__ import annotations

from rich.text import Text
from textual import on
from textual.app import ComposeResult
from textual.containers import Horizontal, Vertical
from textual.widgets import Label, ProgressBar, Static

from engine import events
from idro_tui.widgets.trace_rows import TraceRows
from idro_tui.wording import for_people

STATUS = {
    "running": Text("⟳ running", style="bold cyan"),
    "completed": Text("✓ done", style="bold green"),
    "failed": Text("✗ failed", style="bold red"),
    "retried": Text("↻ retry", style="bold yellow"),
    "recovery": Text("↩ back", style="yellow"),
    "adapted": Text("⚙ adapt", style="magenta"),
    "replanned": Text("⟳ repair", style="bold magenta"),
    "skipped": Text("· skipped", style="dim"),
}

COLUMNS = ("status", "step", "action", "value", "try", "time", "note")
WIDTHS = {"status": 9, "step": 4, "action": 22, "value": 12, "try": 3, "time": 5}
# The note takes the rest of the table's width, and a longer one wraps onto more lines of its
# row; in a narrow pane the value, then the action, give way to it (nothing scrolls sideways).
MIN_NOTE = 16
DETAIL_LINES = 3  # the row under the cursor, in full below the table
SHRINK_FIRST = (COLUMNS.index("value"), COLUMNS.index("action"))


class TracePane(Vertical):
    """Sub-task progress above a table of the run (TraceRows); fed events from the UI thread. The row
    under the cursor (the latest, while a run goes) is shown whole below the table: a note
    the column cuts (an adaptation's model·rule, a failure's reason) and why."""

    def __init__(self, *, id: str | None = None) -> None:  # noqa: A002 - Textual's name
        super().__init__(id=id)
        self.border_title = "Execution trace"
        self.statuses: dict[str, str] = {}  # row key -> status name (for tests and replay)
        self.details: dict[str, Text] = {}  # row key -> the row in full
        self._open_rows: dict[tuple[int, str], str] = {}  # (subtask, action) -> row key
        self._subtask_names: dict[int, str] = {}
        self._done_subtasks: set[int] = set()
        self._total = 0
        self._n = 0

    def compose(self) -> ComposeResult:
        with Horizontal(id="trace-progress"):
            yield Label("idle", id="trace-subtask")
            yield ProgressBar(total=None, show_eta=False, id="trace-bar")
        yield TraceRows(COLUMNS, [WIDTHS[c] for c in COLUMNS[:-1]], SHRINK_FIRST, MIN_NOTE,
                        id="trace-table")
        yield Static("", id="trace-detail")

    def on_mount(self) -> None:
        self.query_one("#trace-bar", ProgressBar).visible = False
        self.query_one("#trace-detail").display = False
        self._detail_height = 0

    @property
    def table(self) -> TraceRows:
        return self.query_one("#trace-table", TraceRows)

    def clear(self) -> None:
        self.table.clear()
        self.statuses.clear()
        self.details.clear()
        detail = self.query_one("#trace-detail", Static)
        if detail.display:  # shown from the first run on, blank between: no layout per run
            detail.update("", layout=False)
        self._open_rows.clear()
        self._subtask_names.clear()
        self._done_subtasks.clear()
        self._total = 0
        self.query_one("#trace-subtask", Label).update("idle", layout=False)
        bar = self.query_one("#trace-bar", ProgressBar)
        # not indeterminate (that bar animates), and hidden, not removed: no layout per run
        bar.update(total=1, progress=0)
        if bar.visible:
            bar.visible = False

    def rows(self) -> list[tuple[str, ...]]:
        """The rows as plain strings (what a reader sees)."""
        table = self.table
        return [tuple(str(c) for c in table.get_row(key)) for key in table.rows]

    def _add(self, status: str, step: str, action: str, value: str = "", attempt: str = "",
             elapsed: str = "", note: str = "", why: str = "") -> str:
        self._n += 1
        key = f"r{self._n}"
        note = for_people(note)
        self.table.add_row(STATUS[status], step, action, value, attempt, elapsed, note, key=key)
        self.statuses[key] = status
        self.details[key] = self._detail_text(status, step, action, value, note, why)
        self.table.move_cursor(row=self.table.row_count - 1, animate=False)
        self._show_detail(key)
        return key

    @staticmethod
    def _detail_text(status: str, step: str, action: str, value: str, note: str, why: str) -> Text:
        out = Text.assemble(STATUS[status], " ")
        if status in ("adapted", "replanned"):
            out.append(note, style="bold magenta")
            out.append(f"  {action}")
        else:
            out.append(" ".join(x for x in (step, action, value and f"= {value}") if x))
            if note:
                out.append(f"  {note}", style="yellow")
        if why and why not in action:  # a refusal's change already says why
            out.append(f" — {for_people(why)}", style="dim")
        return out

    def _show_detail(self, key: str) -> None:
        """The row in full below the table, up to DETAIL_LINES lines. The box grows to the
        longest row shown and does not shrink back: each change of its height lays the whole
        screen out again (a row of two lines after one of one, and back, did it per row)."""
        detail = self.details.get(key)
        if detail is None:
            return
        box = self.query_one("#trace-detail", Static)
        width = max(1, self.size.width - 2)  # its padding (app.tcss)
        lines = min(DETAIL_LINES, len(detail.wrap(self.app.console, width)) or 1)
        lines = max(lines, self._detail_height)
        if lines != self._detail_height or not box.display:
            self._detail_height = lines
            box.styles.height = lines + 1  # and its top border
            box.display = True
            box.update(detail)
        else:
            box.update(detail, layout=False)

    def detail(self) -> str:
        return str(self.query_one("#trace-detail", Static).render())

    @on(TraceRows.RowHighlighted)
    def _highlighted(self, event: TraceRows.RowHighlighted) -> None:
        self._show_detail(event.key)

    def _set(self, key: str, status: str, elapsed: str = "", note: str = "") -> None:
        table = self.table
        table.update_cell(key, "status", STATUS[status])
        if elapsed:
            table.update_cell(key, "time", elapsed)
        note = for_people(note)
        if note:
            table.update_cell(key, "note", note)
        self.statuses[key] = status
        _, step, action, value, *_, old_note = (str(c) for c in table.get_row(key))
        self.details[key] = self._detail_text(status, step, action, value, note or old_note, "")
        if table.cursor_row == table.get_row_index(key):
            self._show_detail(key)

    def _progress(self, current: int | None = None) -> None:
        label = self.query_one("#trace-subtask", Label)
        bar = self.query_one("#trace-bar", ProgressBar)
        if self._total:
            bar.update(total=self._total, progress=len(self._done_subtasks))
            if not bar.visible:  # setting it again asks for a layout of the screen too
                bar.visible = True
        if current is not None:
            name = self._subtask_names.get(current, "")
            label.update(f"{current}/{self._total or '?'} {name}", layout=False)

    def handle(self, ev: events.Event) -> None:
        if isinstance(ev, events.SubtaskEvent):
            self._subtask_names[ev.subtask] = ev.name
            if ev.total:
                self._total = ev.total
            if ev.status in ("completed", "skipped"):
                self._done_subtasks.add(ev.subtask)
            self._progress(ev.subtask)
        elif isinstance(ev, events.ActionEvent):
            self._action(ev)
        elif isinstance(ev, events.Adapted):
            self._add("adapted", "", ev.change, "", "", "", f"{ev.model}·{ev.rule}", ev.why)
        elif isinstance(ev, events.RecoveryEvent):
            self._add("recovery", str(ev.subtask), ev.action, f"→ {ev.to}", str(ev.attempt), "",
                      ev.reason)
        elif isinstance(ev, events.Replanned):
            diff = "; ".join([*(f"-{x}" for x in ev.removed), *(f"+{x}" for x in ev.added), *ev.rebound])
            self._add("replanned", ev.resume, ev.change, "", "", "", f"task·{ev.rule}",
                      ev.reason + (f" [{diff}]" if diff else ""))
        elif isinstance(ev, events.Done):
            label = self.query_one("#trace-subtask", Label)
            label.update(f"{ev.outcome}" + (f": {ev.reason}" if ev.reason else ""), layout=False)
            if ev.outcome == "success" and self._total:
                self.query_one("#trace-bar", ProgressBar).update(progress=self._total)

    def _action(self, ev: events.ActionEvent) -> None:
        step = f"{ev.subtask}.{ev.action_id}" if ev.action_id else str(ev.subtask)
        slot = (ev.subtask, f"{ev.action_id}:{ev.action}")
        elapsed = f"{ev.elapsed:.1f}s" if ev.elapsed else ""
        if ev.status == "started":
            status = "retried" if ev.attempt > 1 else "running"
            self._open_rows[slot] = self._add(status, step, ev.action, ev.value, str(ev.attempt))
            return
        key = self._open_rows.pop(slot, None)
        if key is None:
            key = self._add("running", step, ev.action, ev.value, str(ev.attempt))
        self._set(key, "completed" if ev.status == "completed" else "failed", elapsed, ev.reason)
