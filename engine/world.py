"""What the robot believes about the house: the engine's one owner of it.

The body (`Robot.world_facts()`) reports what it senses: where each object is (a room, the
gripper, a person's hand, the wastebasket), whose it is since a hand-over, which doors are
open, who is in which room. The session feeds every report and every action event here, and
everything on the engine's side reads the house from here: the cycle (understanding,
retrieval, role binding, the cognitive models' facts), retain, and the front ends' World pane.
One writer per fact:

    where things and people are, doors    the body's report            (observe_facts)
    when a thing was given, to whom       the HandOver action's percepts (observe)
    when a thing was thrown away          the ThrowObject action's percepts
    where vision last saw a kind          FindLocationFromVision's percepts

What was handed to a person stays theirs, in their hand or where they set it down: the plan
never sees it (`planning_view`), so no command takes it back, and a request for another says
where theirs is (`explain_missing`). The same words headless and in the app.
"""
from __future__ import annotations

from dataclasses import dataclass, replace

from engine import events as ev
from engine.robot import ObjectFact, WorldFacts
from engine.understand.referents import spaced


def object_name(obj: ObjectFact) -> str:
    """As people say it: 'can of coke', 'bottle of water', 'cup', 'watering can'."""
    kind = obj.kind.replace("_", " ")
    if obj.state and obj.state not in (obj.kind, "box") and obj.state not in kind.split():
        return f"{obj.state} of {kind}"
    return kind


@dataclass(frozen=True)
class Given:
    obj: str
    to: str  # the person it was handed to
    at: str  # HH:MM, the household's clock (the context's time)


@dataclass(frozen=True)
class Thrown:
    obj: str
    at: str


@dataclass(frozen=True)
class Belonging:
    """An object out of the house's reach: a person's since a hand-over, or thrown away."""

    obj: ObjectFact
    name: str  # "can of coke"
    how: str  # given | thrown away
    to: str  # the person it is with ("" when thrown away)
    at: str  # HH:MM ("" when the robot did not see it happen)

    def where(self, speaker: str = "") -> str:
        """'in your hand', 'beside the mother, in the living room', 'in the wastebasket'."""
        if self.how == "thrown away":
            return f"in the {spaced(self.obj.container)}"
        whose = "you" if self.to == speaker else f"the {self.to}"
        if self.obj.with_person:
            return "in your hand" if self.to == speaker else f"in the {self.to}'s hand"
        return f"where {whose} set it down, in the {spaced(self.obj.room)}"


class WorldModel:
    def __init__(self) -> None:
        self.facts: WorldFacts | None = None
        self.given: dict[str, Given] = {}
        self.thrown: dict[str, Thrown] = {}
        self.sightings: dict[str, tuple[str, float]] = {}  # kind -> (room, sim time seen)

    def reset(self) -> None:
        """The world was loaded again: everything is back where the world file has it."""
        self.facts = None
        self.given.clear()
        self.thrown.clear()
        self.sightings.clear()

    # ---- the writers -------------------------------------------------------------------
    def observe_facts(self, facts: WorldFacts) -> WorldFacts:
        """The body's report; returns the view a plan may act on (`planning_view`)."""
        self.facts = facts
        return self.planning_view()

    def observe(self, event: ev.Event, *, at: str, sim_time: float) -> None:
        """An action's percepts: a hand-over, a throw, a sighting."""
        if not (isinstance(event, ev.ActionEvent) and event.status == "completed"):
            return
        p = event.percepts
        obj = str(p.get("object") or "")
        if event.action == "HandOver" and obj and p.get("to"):
            self.given[obj] = Given(obj, str(p["to"]), at)
            self.thrown.pop(obj, None)
        elif event.action == "ThrowObject" and obj:
            self.thrown[obj] = Thrown(obj, at)
            self.given.pop(obj, None)
        elif event.action == "FindLocationFromVision" and p.get("kind") and p.get("room"):
            self.sightings[str(p["kind"])] = (str(p["room"]), sim_time)

    # ---- the readers -------------------------------------------------------------------
    def planning_view(self) -> WorldFacts:
        """The house as a plan may act on it: without what is a person's or thrown away."""
        if self.facts is None:
            raise RuntimeError("the world model has had no report from the robot yet")
        return replace(self.facts, objects=tuple(o for o in self.facts.objects if self._free(o)))

    def sightings_at(self, now: float) -> dict[str, tuple[str, float]]:
        """Where vision last saw each kind, and how many seconds ago (sim time)."""
        return {k: (room, max(0.0, now - t)) for k, (room, t) in self.sightings.items()}

    def belongings(self) -> list[Belonging]:
        """Every object a person has (since a hand-over) or that was thrown away."""
        out = []
        for o in (self.facts.objects if self.facts else ()):
            if o.container:
                t = self.thrown.get(o.id)
                out.append(Belonging(o, object_name(o), "thrown away", "", t.at if t else ""))
            elif o.owner:
                g = self.given.get(o.id)
                out.append(Belonging(o, object_name(o), "given", o.owner, g.at if g else ""))
        return out

    def explain_missing(self, kind: str, speaker: str) -> str:
        """Why no `kind` is free to act on, when the robot gave or threw it away; else ""."""
        if not kind or self.facts is None or any(o.kind == kind for o in self.planning_view().objects):
            return ""
        mine = [b for b in self.belongings() if b.obj.kind == kind]
        if not mine:
            return ""
        b = next((b for b in mine if b.to == speaker), mine[0])
        only = "the only " if len([o for o in self.facts.objects if o.kind == kind]) == 1 else "the "
        when = f" at {b.at}" if b.at else ""
        if b.how == "thrown away":
            return (f"I threw {only}{b.name} away{when}; it is {b.where()}, and I do not take things "
                    "out of the bin. Reset the world (ctrl+w, or a new run) to have it back.")
        if b.to == speaker:
            return (f"I gave you {only}{b.name}{when}; it is yours, {b.where(speaker)}. "
                    f"There is no other {spaced(kind)} in the house.")
        return (f"{only.capitalize()}{b.name} is the {b.to}'s: I gave it to the {b.to}{when}, and it is "
                f"{b.where(speaker)}. I do not take back what I gave; ask the {b.to} for it.")

    @staticmethod
    def _free(o: ObjectFact) -> bool:
        return not (o.owner or o.container)

