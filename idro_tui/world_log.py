"""What left the house in the app's runs, so a later command's "no coke" can say where it went.

The world model forgets an object once it is handed over or thrown away (it is the person's
now, or rubbish); the app remembers it from the event stream, with the time, to tell the user
("I gave you the only can of coke at 12:03") and to show it in the world pane.
"""
from __future__ import annotations

import re

from engine import events
from engine.robot import WorldFacts
from idro_tui.widgets.world import Gone, object_name

_LEAVES = {"Handover_object": "given", "Throw_object": "thrown away"}
_NOT_KNOWN = re.compile(r"I know of no (?P<kind>[\w ]+?) in the house")


class WorldLog:
    def __init__(self) -> None:
        self.gone: list[Gone] = []
        self._before: WorldFacts | None = None  # the facts when the current run started

    def run_starts(self, facts: WorldFacts | None) -> None:
        self._before = facts

    def reset(self) -> None:
        """The world was reset: everything is back."""
        self.gone.clear()

    def observe(self, ev: events.Event, speaker: str, at: str) -> None:
        if not (isinstance(ev, events.SubtaskEvent) and ev.status == "completed"
                and ev.name in _LEAVES and ev.obj):
            return
        objs = [o for o in (self._before.objects if self._before else ()) if o.kind == ev.obj]
        name = object_name(objs[0]) if objs else ev.obj.replace("_", " ")
        to = speaker if ev.target in ("user", "") else ev.target
        self.gone.append(Gone(ev.obj, name, _LEAVES[ev.name], to if _LEAVES[ev.name] == "given" else "",
                              at, len(objs) <= 1))

    def explain(self, done: events.Done, speaker: str) -> str:
        """Where the object a refused command asked for went, or ""."""
        m = _NOT_KNOWN.search(done.reason or "")
        if done.outcome != "refused" or m is None:
            return ""
        kind = m.group("kind").replace(" ", "_")
        gone = [g for g in self.gone if g.kind == kind]
        if not gone:
            return ""
        g = gone[-1]
        only = "the only " if g.only else "the "
        if g.how == "given":
            whom = "you" if g.to == speaker else f"the {g.to}"
            what = f"I gave {whom} {only}{g.name} at {g.at}"
        else:
            what = f"I threw {only}{g.name} away at {g.at}"
        return f"{what}; ctrl+w resets the world and puts it back."
