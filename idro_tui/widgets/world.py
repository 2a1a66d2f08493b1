"""The world pane: the house as the robot's world model has it now, between commands too.

The house is not reset between commands, so what a run changed (a can handed over, a door
opened) is shown here: who is where, what the robot holds, what is in each room, which doors
are open, and what left the house (given away or thrown away) and when.
"""
from __future__ import annotations

from dataclasses import dataclass

from rich.text import Text
from textual.app import ComposeResult
from textual.containers import VerticalScroll
from textual.widgets import Static

from engine.robot import ObjectFact, WorldFacts


@dataclass(frozen=True)
class Gone:
    """An object that left the world model in a run: given to a person or thrown away."""

    kind: str
    name: str  # as people say it: "can of coke"
    how: str  # given | thrown away
    to: str  # the person it was given to ("" when thrown away)
    at: str  # HH:MM
    only: bool  # it was the only one of its kind


def object_name(obj: ObjectFact) -> str:
    """'can of coke', 'bottle of water', 'cup', 'watering can'."""
    kind = obj.kind.replace("_", " ")
    if obj.state and obj.state not in (obj.kind, "box") and obj.state not in kind.split():
        return f"{obj.state} of {kind}"
    return kind


def _room(name: str) -> str:
    return name.replace("_", " ")


def world_text(facts: WorldFacts, gone: list[Gone]) -> Text:
    out = Text()

    def row(label: str, body: str | Text) -> None:
        if out:
            out.append("\n")
        out.append(f"{label:<12}", style="bold")
        out.append(body)

    held = [object_name(o) for o in facts.objects if o.held]
    row("robot", f"in the {_room(facts.robot_room)}, "
                 + (f"holding the {', '.join(held)}" if held else "holding nothing"))
    people = " · ".join(f"{p} {_room(r)}" for p, r in facts.people.items()) or "nobody home"
    row("people", people)
    for room in facts.rooms:
        here = [object_name(o) for o in facts.objects if o.room == room and not o.held]
        if here:
            row(_room(room), ", ".join(here))
    doors = Text()
    for i, d in enumerate(facts.doors):
        if i:
            doors.append(" · ")
        doors.append(f"{_room(d.id)} ")
        doors.append("open" if d.open else "closed", style="green" if d.open else "yellow")
    if facts.doors:
        row("doors", doors)
    for g in gone:
        what = f"{g.name} given to {g.to}" if g.how == "given" else f"{g.name} thrown away"
        row("gone", Text(f"{what} at {g.at}", style="dim"))
    return out


class WorldPane(VerticalScroll):
    """Shows `WorldFacts` (fed from the UI thread; a worker fetches them from the robot)."""

    def __init__(self, *, id: str | None = None) -> None:  # noqa: A002 - Textual's name
        super().__init__(id=id)
        self.border_title = "World"
        self.border_subtitle = "ctrl+w resets it"
        self.facts: WorldFacts | None = None

    def compose(self) -> ComposeResult:
        yield Static("the house is being built…", id="world-text")

    def show(self, facts: WorldFacts, gone: list[Gone]) -> None:
        self.facts = facts
        self.query_one("#world-text", Static).update(world_text(facts, gone))

    def text(self) -> str:
        return str(self.query_one("#world-text", Static).render())
