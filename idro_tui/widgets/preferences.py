"""What the robot knows about the user speaking (F5): their profile, the preferences written in
the users file, and the ones it learned, each with where it came from; learned ones can be
forgotten one at a time or all at once.

The screen only shows and asks: forgetting is the app's (a worker calls the same
`UserStore.forget` as `idro users forget`), which then calls `show()` again with the store's
new state.
"""
from __future__ import annotations

from rich.text import Text
from textual import on
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.message import Message
from textual.screen import ModalScreen
from textual.widgets import Button, DataTable, Static

from engine.reuse.users import UserProfile
from idro_tui.wording import for_people, preference


def profile_line(p: UserProfile) -> str:
    age = "age unknown" if p.age is None else f"{p.age} years"
    return (f"{p.name} ({p.id}): {age}, {p.relation}"
            + (f", hand-over manner {p.manner}" if p.manner else ""))


class PreferencesScreen(ModalScreen[None]):
    """`learned` is UserStore.learned(user): (key, value, where it was learned)."""

    BINDINGS = [
        Binding("escape,f5,q", "dismiss", "Close"),
        Binding("d,delete", "forget", "Forget selected"),
        Binding("A", "forget_all", "Forget all"),
    ]

    class Forget(Message):
        """Forget `key` of `user` (None: every learned preference of theirs)."""

        def __init__(self, user: str, key: str | None) -> None:
            self.user = user
            self.key = key
            super().__init__()

    def __init__(self, profile: UserProfile, learned: list[tuple[str, str, str]],
                 shipped_in: str) -> None:
        super().__init__()
        self.profile = profile
        self.learned = learned
        self.shipped_in = shipped_in

    def compose(self) -> ComposeResult:
        with Vertical(id="prefs-box") as box:
            box.border_title = "Learned preferences (F5)"
            yield Static(id="prefs-who")
            yield DataTable(id="prefs-table", cursor_type="row", zebra_stripes=True)
            yield Static(id="prefs-note")
            with Horizontal(id="prefs-buttons"):
                yield Button("Forget selected (d)", id="prefs-forget", variant="warning")
                yield Button("Forget all (A)", id="prefs-forget-all", variant="error")
                yield Button("Close (Esc)", id="prefs-close")

    def on_mount(self) -> None:
        self.query_one(DataTable).focus()
        self.call_after_refresh(self.show, self.profile, self.learned)

    def _fit_columns(self, table: DataTable) -> None:
        """Two columns sharing the table's width; a longer text wraps in its row, none is cut."""
        width = max(40, table.size.width - 4 * table.cell_padding - 1)
        table.clear(columns=True)
        table.add_column("what I know", key="what", width=width * 9 // 20)
        table.add_column("where it came from", key="source", width=width - width * 9 // 20)

    def show(self, profile: UserProfile, learned: list[tuple[str, str, str]], note: str = "") -> None:
        """Fill the table: learned rows first (keyed by their key, forgettable), then written ones."""
        self.profile, self.learned = profile, learned
        self.query_one("#prefs-who", Static).update(
            Text.assemble(("What I know about ", ""), (profile_line(profile), "bold")))
        table = self.query_one(DataTable)
        self._fit_columns(table)
        learned_keys = {k for k, _, _ in learned}
        for key, value, source in learned:
            table.add_row(preference(key, value), Text(for_people(
                f"learned: {source or 'no record of where'}")), key=key, height=None)
        for key, value in sorted(profile.preferences.items()):
            if key not in learned_keys:
                table.add_row(preference(key, value), Text(f"written in {self.shipped_in}", style="dim"),
                              height=None)
        if not learned:
            note = note or "nothing learned yet"
        note = note or "a forgotten preference is asked for again the next time it matters"
        self.query_one("#prefs-note", Static).update(note)
        self.query_one("#prefs-forget", Button).disabled = not learned
        self.query_one("#prefs-forget-all", Button).disabled = not learned

    def learned_keys(self) -> list[str]:
        """The learned keys the table lists (for tests and readers)."""
        return [k for k, _, _ in self.learned]

    def _selected(self) -> str | None:
        table = self.query_one(DataTable)
        if not table.row_count:
            return None
        key = table.coordinate_to_cell_key(table.cursor_coordinate).row_key.value
        return key if key in self.learned_keys() else None

    def action_forget(self) -> None:
        key = self._selected()
        if key is None:
            self.query_one("#prefs-note", Static).update(
                "select a learned preference; the written ones are edited in the users file")
            return
        self.post_message(self.Forget(self.profile.id, key))

    def action_forget_all(self) -> None:
        if self.learned:
            self.post_message(self.Forget(self.profile.id, None))

    @on(Button.Pressed, "#prefs-forget")
    def _forget_pressed(self) -> None:
        self.action_forget()

    @on(Button.Pressed, "#prefs-forget-all")
    def _forget_all_pressed(self) -> None:
        self.action_forget_all()

    @on(Button.Pressed, "#prefs-close")
    def _close_pressed(self) -> None:
        self.dismiss()
