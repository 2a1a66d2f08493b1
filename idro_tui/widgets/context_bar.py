"""The context bar: who is speaking, where, when and how noisy it is."""
from __future__ import annotations

from collections.abc import Callable, Iterable

from textual import on
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal
from textual.message import Message
from textual.validation import Function
from textual.widgets import Input, Label, Select

from engine.clock import parse_time

# engine.understand.query.Context documents these three levels; retrieval compares them as strings.
NOISE_LEVELS = ("calm", "normal", "noisy")


def time_problem(text: str) -> str:
    """Why `text` is not a time of day ("" when it is, or empty: the clock's). The one time
    parser reads it, as `idro retrieve --time` does."""
    text = text.strip()
    if not text or parse_time(text) is not None:
        return ""
    return f"time {text!r} is not a time of day; type HH:MM (e.g. 01:00), or leave it empty for the clock"


def as_hhmm(text: str) -> str:
    """A readable time as 24-hour HH:MM ("1 pm" -> "13:00"); "" stays "" (the clock)."""
    minute = parse_time(text.strip()) if text.strip() else None
    return "" if minute is None else f"{minute // 60:02d}:{minute % 60:02d}"


def _rooms(rooms: Iterable[str]) -> list[tuple[str, str]]:
    """(as people say it, the room's id): 'living room' for living_room."""
    return [(r.replace("_", " "), r) for r in rooms]


class TimeField(Input):
    """The time: Enter takes it, Escape leaves it as it is; either way typing goes on in the chat."""

    BINDINGS = [Binding("escape", "leave", "Back to the chat", show=False)]

    def action_leave(self) -> None:
        self.post_message(ContextBar.Left())


class ContextBar(Horizontal):
    """Posts `ContextBar.Changed(field, value)` when the user changes one of the four,
    `ContextBar.Rejected(field, why)` when what they typed is not a value (the time), and
    `ContextBar.Left()` when they are done with the bar (a drop-down's choice, Enter or Escape
    in the time): the app puts the focus back in the chat, so the next keys are a command."""

    class Left(Message):
        pass

    class Changed(Message):
        def __init__(self, field: str, value: str) -> None:
            self.field = field
            self.value = value
            super().__init__()

    class Rejected(Message):
        def __init__(self, field: str, why: str) -> None:
            self.field = field
            self.why = why
            super().__init__()

    def __init__(self, *, user: str, location: str, noise: str, clock: Callable[[], str],
                 users: Iterable[str] = (), rooms: Iterable[str] = (),
                 id: str | None = None) -> None:  # noqa: A002 - Textual's name
        super().__init__(id=id)
        self._clock = clock
        self._user, self._location, self._noise = user, location, noise
        self._users = list(dict.fromkeys([*users, user]))
        self._rooms = list(dict.fromkeys([*rooms, location] if location else rooms))
        self._rejected = ""  # the time text last reported as not a time

    def compose(self) -> ComposeResult:
        yield Label("user", classes="ctx-label")
        yield Select([(u, u) for u in self._users], value=self._user, allow_blank=False,
                     compact=True, id="ctx-user")
        yield Label("location", classes="ctx-label")
        yield Select(_rooms(self._rooms), value=self._location or Select.NULL,
                     allow_blank=not self._location, compact=True, id="ctx-location")
        yield Label("time", classes="ctx-label")
        yield TimeField(placeholder=self._clock(), compact=True, id="ctx-time", max_length=8,
                    tooltip="empty: the clock; or HH:MM to pretend it is another time",
                    validators=[Function(lambda v: not time_problem(v), "not a time of day")],
                    validate_on=("changed", "submitted", "blur"))
        yield Label("noise", classes="ctx-label")
        yield Select([(n, n) for n in NOISE_LEVELS], value=self._noise, allow_blank=False,
                     compact=True, id="ctx-noise")
        yield Label("starting…", id="ctx-status")

    def on_mount(self) -> None:
        self.set_interval(15, self._tick)
        for sel in self.query(Select):
            self.watch(sel, "expanded", self._dropdown_closed, init=False)

    def _dropdown_closed(self, expanded: bool) -> None:
        """A drop-down closed (a choice, or Escape): done with the bar, unless a click moved on."""
        focused = self.screen.focused
        if not expanded and (focused is None or self in focused.ancestors_with_self):
            self.post_message(self.Left())

    def _tick(self) -> None:
        self.query_one("#ctx-time", Input).placeholder = self._clock()

    @property
    def time(self) -> str:
        """The time the user set (as HH:MM), else the clock's."""
        typed = self.query_one("#ctx-time", Input).value
        return as_hhmm(typed) or self._clock()

    @property
    def time_error(self) -> str:
        """Why the typed time is not one ("" when it is, or the field is empty)."""
        return time_problem(self.query_one("#ctx-time", Input).value)

    def set_users(self, users: Iterable[str], current: str) -> None:
        sel = self.query_one("#ctx-user", Select)
        ids = list(dict.fromkeys([*users, current]))
        with self.prevent(Select.Changed):
            sel.set_options([(u, u) for u in ids])
            sel.value = current

    def set_user(self, user: str) -> None:
        sel = self.query_one("#ctx-user", Select)
        with self.prevent(Select.Changed):
            sel.value = user

    def set_rooms(self, rooms: Iterable[str], current: str) -> None:
        sel = self.query_one("#ctx-location", Select)
        self._rooms = list(dict.fromkeys([*rooms, current] if current else rooms))
        with self.prevent(Select.Changed):
            sel.set_options(_rooms(self._rooms))
            if current:
                sel.value = current

    def set_location(self, room: str) -> None:
        """Show `room` as the location (the user moved there), without posting Changed."""
        if room not in self._rooms:
            self.set_rooms(self._rooms, room)
            return
        with self.prevent(Select.Changed):
            self.query_one("#ctx-location", Select).value = room

    def set_status(self, text: str, kind: str = "") -> None:
        status = self.query_one("#ctx-status", Label)
        status.update(text, layout=False)  # one line of a fixed width (app.tcss): no layout
        for k in ("ready", "busy", "waiting", "error"):
            status.set_class(k == kind, f"-{k}")

    @on(Select.Changed)
    def _select(self, event: Select.Changed) -> None:
        event.stop()
        if event.value is Select.NULL or event.select.id is None:
            return
        self.post_message(self.Changed(event.select.id.removeprefix("ctx-"), str(event.value)))

    @on(Input.Submitted, "#ctx-time")
    def _time(self, event: Input.Submitted) -> None:
        event.stop()
        if self._take_time(event.input):
            self.post_message(self.Left())

    @on(Input.Blurred, "#ctx-time")
    def _time_left(self, event: Input.Blurred) -> None:
        self._take_time(event.input)

    def _take_time(self, field: Input) -> bool:
        """Post the time typed, or why it is none (then False: the field keeps the focus)."""
        why = time_problem(field.value)
        if why:
            if field.value != self._rejected:  # once, not again on leaving the field
                self.post_message(self.Rejected("time", why))
            self._rejected = field.value
            return False
        self._rejected = ""
        value = as_hhmm(field.value)
        if field.value != value:
            field.value = value  # "1 pm" reads back as 13:00
        self.post_message(self.Changed("time", value))
        return True
