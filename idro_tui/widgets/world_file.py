"""A small dialog asking for a world file's path (the palette's "Load a world file")."""
from __future__ import annotations

from textual import on
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Vertical
from textual.screen import ModalScreen
from textual.widgets import Input, Static


class WorldFileScreen(ModalScreen[str | None]):
    """Returns the path typed (stripped), or None when dismissed with Escape."""

    DEFAULT_CSS = """
    WorldFileScreen { align: center middle; }
    WorldFileScreen > Vertical { width: 70; height: auto; border: round $accent; padding: 1 2;
                                 background: $surface; }
    """
    BINDINGS = [Binding("escape", "cancel", "Cancel")]

    def compose(self) -> ComposeResult:
        with Vertical():
            yield Static("Load a world file: the path of a house's YAML file (docs/houses.md), "
                         "or a shipped world's name. Enter loads it, Escape cancels.")
            yield Input(placeholder="./my_house.yaml", id="world-path")

    @on(Input.Submitted, "#world-path")
    def _submitted(self, event: Input.Submitted) -> None:
        self.dismiss(event.value.strip() or None)

    def action_cancel(self) -> None:
        self.dismiss(None)
