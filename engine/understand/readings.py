"""When the words leave the task open ("ferry that book over to me", "pitch the can"): the
readings that fit what the command names, best first, each as the robot offers it and as the
command it then runs.

A reading fits the roles named: a thing in the house can be brought, thrown away, put away,
pushed, pulled or looked for; a door opened or closed (the one in the other state first); a room
vacuumed or gone to; a person looked for. Their order is the case base's (the categories of the
nearest cases to the partial query, engine/session.py passes them), then the lexicon's.
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from engine.robot import WorldFacts
from engine.target import Target
from engine.understand.lexicon import Lexicon
from engine.understand.query import Query


@dataclass(frozen=True)
class Reading:
    task: str
    offer: str  # "bring you the book": what the question names
    command: str  # "bring me the book": what runs on a yes


def _spaced(value: str) -> str:
    return value.replace("_", " ")


def hints(verb: str, text: str, lexicon: Lexicon) -> list[str]:
    """Tasks the words hint at, strongest first: a known verb phrase that starts with the unknown
    verb ("shift" of "shift away"), then the particles said (rules/lexicon.yaml `particles`:
    "closer" pulls, "in the bin" throws away)."""
    out: list[str] = []
    if verb:
        for phrase, senses in lexicon.phrases.items():
            if len(phrase) > 1 and phrase[0] == verb:
                out += [c for s, c in senses if s == "tasks"]
    return list(dict.fromkeys([*out, *lexicon.particle_tasks(text)]))


def readings(partial: Query, world: WorldFacts, lexicon: Lexicon,
             ranked: Sequence[str] = (), verb: str = "") -> list[Reading]:
    """The task readings of `partial` (a Query with no task category), best first: hinted by the
    words (`hints`), then as `ranked` (the case base's nearest), then the lexicon's order."""
    ranked = [*hints(verb, partial.text, lexicon), *ranked]
    kinds = {o.kind for o in world.objects}
    obj = partial.obj if partial.obj in kinds else ""
    wanted = Target.parse(partial.destination)
    if wanted.is_door:
        named = wanted.name
        state = next((d.open for d in world.doors if d.id == named), True)
        # the tasks for a door in its state first ("ferry the kitchen door": an open one is closed)
        doors = lexicon.door_tasks()
        fits: tuple[str, ...] = tuple(sorted(doors, key=lambda t: lexicon.tasks[t].door_state
                                             != ("open" if state else "closed")))
        ranked = [t for t in ranked[:1] if t in fits]  # the door's state, unless the words say
    elif obj:
        fits = lexicon.tasks_with("on_thing")
    elif partial.target in world.rooms:
        fits = lexicon.tasks_with("on_room")
    elif partial.person and partial.person in world.people:
        fits = lexicon.tasks_with("on_person")
    else:
        return []
    order = [t for t in ranked if t in fits] + [t for t in fits if t not in ranked]
    speaker = partial.context.user
    out = []
    for task in order:
        spec = lexicon.tasks.get(task)
        if spec is None or not spec.asks:
            continue
        person = partial.person or speaker
        if spec.has("leads") and not partial.target:  # led where?
            continue
        slots = {"object": _spaced(obj or partial.person), "room": _spaced(partial.target),
                 "door": _spaced(wanted.room or partial.target)}
        offer = spec.asks.format(person="you" if person == speaker else f"the {_spaced(person)}", **slots)
        command = spec.asks.format(person="me" if person == speaker else _spaced(person), **slots)
        out.append(Reading(task, offer, command))
    return out
