"""The world pane: the house as the robot's world model has it now, between commands too.

The house is not reset between commands, so what a run changed (a can handed over, a door
opened) is shown here: who is where, what the robot holds, what is in each room, which doors
are open, and what left the house (given away or thrown away) and when.
"""
from __future__ import annotations

from rich.table import Table
from rich.text import Text
from textual.app import ComposeResult
from textual.containers import VerticalScroll
from textual.widgets import Static

from engine.robot import WorldFacts
from engine.world import Belonging, object_name


def _room(name: str) -> str:
    return name.replace("_", " ")


def world_rows(facts: WorldFacts, gone: list[Belonging]) -> list[tuple[str, Text]]:
    """(label, what) per line: the robot, the people, each room's objects, the doors, the gone."""
    rows: list[tuple[str, Text]] = []
    held = [object_name(o) for o in facts.objects if o.held]
    rows.append(("robot", Text(f"in the {_room(facts.robot_room)}, "
                               + (f"holding the {', '.join(held)}" if held else "holding nothing"))))
    people = " · ".join(f"{p} {_room(r)}" for p, r in facts.people.items()) or "nobody home"
    rows.append(("people", Text(people)))
    for room in facts.rooms:
        here = [object_name(o) for o in facts.objects
                if o.room == room and not (o.held or o.owner or o.container)]
        if here:
            rows.append((_room(room), Text(", ".join(here))))
    doors = Text()
    for i, d in enumerate(facts.doors):
        if i:
            doors.append(" · ")
        doors.append(f"{_room(d.id)} ")
        doors.append("open" if d.open else "closed", style="green" if d.open else "yellow")
    if facts.doors:
        rows.append(("doors", doors))
    for g in gone:
        when = f" at {g.at}" if g.at else ""
        what = (f"{g.name}: the {g.to}'s, given{when}, {g.where()}" if g.how == "given"
                else f"{g.name} thrown away{when}")
        rows.append(("given" if g.how == "given" else "gone", Text(what, style="dim")))
    return rows


class WorldPane(VerticalScroll):
    """Shows `WorldFacts` (fed from the UI thread; a worker fetches them from the robot)."""

    def __init__(self, *, id: str | None = None) -> None:  # noqa: A002 - Textual's name
        super().__init__(id=id)
        self.border_title = "World"
        self.border_subtitle = "ctrl+w resets it"
        self.facts: WorldFacts | None = None
        self.rows: list[tuple[str, Text]] = []
        self._height = -1  # the lines the rows took when last shown

    def compose(self) -> ComposeResult:
        yield Static("the house is being built…", id="world-text")

    def show(self, facts: WorldFacts, gone: list[Belonging]) -> None:
        self.facts = facts
        self.rows = world_rows(facts, gone)
        table = Table(show_header=False, box=None, padding=(0, 1, 0, 0), expand=True)
        table.add_column(style="bold", no_wrap=True)
        table.add_column(ratio=1)
        for label, what in self.rows:
            table.add_row(label, what)
        text = self.query_one("#world-text", Static)
        # A layout of the screen only when the pane's height changes (the pane is sized by its
        # content): a World pane refreshed after every command laid every pane out again.
        width = text.content_region.width
        height = len(self.app.console.render_lines(
            table, self.app.console.options.update_width(width), pad=False)) if width else -1
        text.update(table, layout=height != self._height or height < 0)
        self._height = height

    def text(self) -> str:
        """What the pane says, one line per row (for tests and readers)."""
        return "\n".join(f"{label} {what.plain}" for label, what in self.rows)
