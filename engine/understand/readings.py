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
from dataclasses import dataclass, replace

from engine.robot import WorldFacts
from engine.target import Target
from engine.understand.lexicon import Lexicon
from engine.understand.query import Query


@dataclass(frozen=True)
class Reading:
    task: str
    offer: str  # "bring you the book": what the question names
    command: str  # "bring me the book": what runs on a yes
    as_read: bool = False  # the command's own reading (confirmations), not another it could be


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
    kinds = world.kinds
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
    out = []
    for task in order:
        spec = lexicon.tasks.get(task)
        if spec is None or not spec.asks:
            continue
        if spec.has("leads") and not partial.target:  # led where?
            continue
        out.append(offer(task, lexicon, partial.context.user, obj=obj or partial.person,
                         person=partial.person, room=partial.target, door=wanted.room or partial.target))
    return out


def offer(task: str, lexicon: Lexicon, speaker: str, *, obj: str = "", person: str = "", room: str = "",
          door: str = "") -> Reading:
    """`task` on these roles as the robot offers it ("bring you the book") and as the command
    it runs on a yes ("bring me the book"), from the task's `asks` (rules/lexicon.yaml)."""
    spec = lexicon.tasks[task]
    person = person or speaker
    slots = {"object": _spaced(obj), "room": _spaced(room), "door": _spaced(door)}
    said = spec.asks.format(person="you" if person == speaker else f"the {_spaced(person)}", **slots)
    command = spec.asks.format(person="me" if person == speaker else _spaced(person), **slots)
    return Reading(task, said, command)


def confirmations(query: Query, world: WorldFacts, lexicon: Lexicon) -> list[Reading]:
    """What to offer, in order, for a reading whose words also name another thing, room or
    person of the house (`Query.also_named`): the reading itself, then each of the others in
    the role it could fill; the reading last when what it acts on is not in the house ("I
    spilled tea over the book, throw it away": the book before the tea)."""
    spec = lexicon.tasks.get(query.task_category)
    if spec is None or not spec.asks:
        return []
    speaker = query.context.user
    wanted = Target.parse(query.destination)
    door = wanted.room if wanted.is_door else ""
    roles = {"obj": query.obj or (query.person if spec.has("searches") else ""),
             "person": query.person if not spec.has("searches") or query.obj else "",
             "room": query.destination or query.target, "door": door or query.target}
    own = replace(offer(query.task_category, lexicon, speaker, **roles), as_read=True)
    others = []
    for role, value in query.also_named:
        if role == "owner":  # "throw my sister's book away": the reading itself, asked first
            continue
        changed = dict(roles)
        if role == "object" or (role == "person" and spec.has("searches")):
            changed["obj"] = value
        elif role == "person":
            changed["person"] = value
        elif spec.door_state:
            changed["door"] = _door_to(value, speaker_room=query.context.location, world=world)
        else:
            changed["room"] = value
        others.append(offer(query.task_category, lexicon, speaker, **changed))
    kinds = world.kinds | set(world.people)
    absent = bool(query.obj) and query.obj not in kinds
    if "{object}" in spec.asks and not roles["obj"]:  # "pull it nearer": it is one of the others
        return others
    out = [*others, own] if absent else [own, *others]
    return list({r.command: r for r in out}.values())


def _door_to(room: str, *, speaker_room: str, world: WorldFacts) -> str:
    """The door a room names from where the speaker is: the one between them, else the room's."""
    between = [d.id for d in world.doors if set(d.rooms) == {room, speaker_room}]
    return between[0] if len(between) == 1 else room
