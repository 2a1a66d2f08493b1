"""The chat pane: the user's commands and answers, the robot's replies and questions."""
from __future__ import annotations

from dataclasses import dataclass

from rich.text import Text
from textual import events, on
from textual.app import ComposeResult
from textual.binding import Binding
from textual.color import Color
from textual.containers import Vertical
from textual.message import Message
from textual.widgets import Input

from idro_tui.widgets.lines import LineLog
from idro_tui.wording import for_people


class HistoryInput(Input):
    """An Input that recalls earlier entries with Up and Down; `?` on an empty line is help."""

    BINDINGS = [
        Binding("up", "history(-1)", "Previous", show=False),
        Binding("down", "history(1)", "Next", show=False),
        # A line typed before the app took the terminal ends in a newline (the tty turned the
        # Enter into one), which reads as ctrl+j: it sends the line too, as Enter does, rather
        # than leave it in the field for the next words to be glued on ("Bring me a cokeyes").
        Binding("ctrl+j", "submit", "Send", show=False),
    ]

    def __init__(self, *args, **kwargs) -> None:  # noqa: ANN002, ANN003 - Input's signature
        super().__init__(*args, **kwargs)
        self.history: list[str] = []
        self._cursor = 0

    def remember(self, text: str) -> None:
        if text and (not self.history or self.history[-1] != text):
            self.history.append(text)
        self._cursor = len(self.history)

    async def _on_key(self, event: events.Key) -> None:
        """`?` as the first character opens help, as F1 does: the help lists the key, and the
        chat has the focus nearly always. Later in a line it is a question mark."""
        if event.character == "?" and not self.value:
            event.prevent_default()  # not Input's handler too: it would type the "?"
            event.stop()
            await self.run_action("app.help")

    def _on_paste(self, event: events.Paste) -> None:
        """Pasted lines are entered one by one (Input keeps only the first): a pasted list of
        demonstration steps becomes that many steps."""
        lines = [line.strip() for line in event.text.splitlines() if line.strip()]
        if len(lines) <= 1:
            return  # Input's own handler (Textual calls each class's) inserts the one line
        event.prevent_default()  # not Input's handler too: it would insert the first line again
        event.stop()
        lines[0] = self.value + lines[0]
        self.value = ""
        for line in lines:
            self.post_message(Input.Submitted(self, line))

    def action_history(self, step: int) -> None:
        if not self.history:
            return
        self._cursor = max(0, min(len(self.history), self._cursor + step))
        self.value = self.history[self._cursor] if self._cursor < len(self.history) else ""
        self.cursor_position = len(self.value)


@dataclass(frozen=True)
class Line:
    kind: str  # user | robot | question | answer | note | error
    text: str


_PREFIX = {"user": "you", "answer": "you", "robot": "IDRO", "question": "IDRO asks", "error": "IDRO"}
# The log keeps this many lines on screen (re-wrapped when its width changes); `lines` keeps KEEP.
SHOWN = 300
KEEP = 5000


class ChatLog(LineLog):
    """The messages as one log widget, each wrapped to the width once when it is written.

    One Static per message made every layout measure hundreds of widgets and every style
    change re-style them: with a long session's chat a layout cost 50-180 ms of the UI loop."""

    def __init__(self, *, id: str | None = None) -> None:  # noqa: A002 - Textual's name
        super().__init__(keep=SHOWN, id=id)
        self._styles: dict[str, tuple[str, str]] = {}

    def _looks(self) -> dict[str, tuple[str, str]]:
        """(the text's style, the prefix's style) per kind, in the theme's colours."""
        if not self._styles:
            v = self.app.get_css_variables()
            base = Color.parse(v.get("surface", "#1e1e1e"))
            warn = Color.parse(v.get("warning", "#fea62b"))
            ask = f"on {base.blend(warn, 0.12).hex}"
            self._styles = {
                "user": (v.get("text-accent", "yellow"), "bold"),
                "answer": (v.get("text-accent", "yellow"), "bold"),
                "robot": (v.get("text-success", "green"), "bold"),
                "question": (ask, f"bold {warn.hex} {ask}"),
                "note": ("dim italic", ""),
                "error": (f"bold {v.get('text-error', 'red')}", "bold"),
            }
        return self._styles

    def message(self, line: Line) -> Text:
        text_style, prefix_style = self._looks().get(line.kind, ("", "bold"))
        body = Text(style=text_style)
        if line.kind == "question":
            body.append("▌", style=prefix_style)
        who = _PREFIX.get(line.kind, "")
        if who:
            body.append(f"{who}: ", style=prefix_style or "bold")
        body.append(line.text)
        return body

    def add(self, line: Line) -> None:
        self.write(self.message(line))


class ChatPane(Vertical):
    """Messages above, the command Input below; posts `ChatPane.Submitted`."""

    class Submitted(Message):
        def __init__(self, text: str) -> None:
            self.text = text
            super().__init__()

    def __init__(self, *, id: str | None = None) -> None:  # noqa: A002 - Textual's name
        super().__init__(id=id)
        self.lines: list[Line] = []
        self.border_title = "Chat"
        self._hints = ("Tell IDRO what to do", "Tell IDRO what to do")

    def compose(self) -> ComposeResult:
        yield ChatLog(id="chat-log")
        # select_on_focus off: text typed elsewhere is moved here, and must not be overtyped
        yield HistoryInput(placeholder="Tell IDRO what to do", id="chat-input", select_on_focus=False)

    @property
    def input(self) -> HistoryInput:
        return self.query_one("#chat-input", HistoryInput)

    @property
    def log_view(self) -> ChatLog:
        return self.query_one("#chat-log", ChatLog)

    def add(self, kind: str, text: str) -> None:
        line = Line(kind, for_people(text))
        self.lines.append(line)
        if len(self.lines) > KEEP:
            del self.lines[: len(self.lines) - KEEP]
        self.log_view.add(line)

    def texts(self, kind: str | None = None) -> list[str]:
        return [ln.text for ln in self.lines if kind is None or ln.kind == kind]

    def set_mode(self, placeholder: str, waiting: bool, short: str = "") -> None:
        """Show what typing does now (a command, an answer, a step of a demonstration); `short`
        where the whole placeholder does not fit the input."""
        self._hints = (placeholder, short or placeholder)
        self._fit_hint()
        self.input.set_class(waiting, "-waiting")  # the input alone: restyling the pane costs more

    def _fit_hint(self) -> None:
        whole, short = self._hints
        room = self.input.content_size.width - 1  # the cursor's cell
        placeholder = whole if room <= 0 or len(whole) <= room else short
        if self.input.placeholder != placeholder:
            self.input.placeholder = placeholder

    def on_resize(self) -> None:
        self.call_after_refresh(self._fit_hint)

    @on(Input.Submitted, "#chat-input")
    def _submitted(self, event: Input.Submitted) -> None:
        event.stop()
        text = event.value.strip()
        if not text:
            return
        self.input.remember(text)
        self.input.value = ""
        self.post_message(self.Submitted(text))
