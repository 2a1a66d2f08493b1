"""What a command's words point at beyond the words: the door "the door" means in the room the
speaker is in, and the person a pronoun stands for ("bring her the book": the person named before).

`resolve` settles what one candidate or the conversation settles (engine/cycle.py read calls it);
`pending` says what is left to ask (the session asks it before retrieving, so the case retrieved
and the case retained are the ones for the door or person meant); `reading` reads the answer.
`referents` maps a word of the command to what it refers to: a pronoun -> a person id, and
"door" -> a door id.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace

from engine.robot import DoorFact, WorldFacts
from engine.understand.lexicon import Lexicon, TaskSpec, normalise
from engine.understand.query import Query

DOOR = "door"  # the referents key of the door chosen for "the door"
_ORDINALS = {"first": 0, "second": 1, "third": 2, "fourth": 3}


@dataclass(frozen=True)
class Clarification:
    """A question the command leaves open, to ask before retrieval."""

    key: str  # the referents key the answer fills: a pronoun, or DOOR
    id: str  # the question's id
    rule: str  # what decided to ask, as the trace names it
    text: str
    refusal: str  # one line when no answer names one: what to say instead
    options: tuple[str, ...] = ()  # door ids; persons are named freely
    rooms: tuple[str, ...] = ()  # the room each door is named for ("the kitchen door")


def spaced(name: str) -> str:
    return name.replace("_", " ")


def referents(named: Sequence[str], relations: Mapping[str, str], lexicon: Lexicon) -> dict[str, str]:
    """pronoun -> the most recently named person (`named`: most recent first) it agrees with:
    their id or relation (rules/users.yaml) is in the pronoun's list (rules/lexicon.yaml
    `pronouns`), the list is empty, or no pronoun lists either (a guest agrees with any)."""
    gendered = {a for agrees in lexicon.pronouns.values() for a in agrees}
    nobody = lexicon.words_of("indefinite_people")  # "whoever's visiting": asked, never carried over
    out: dict[str, str] = {}
    for word, agrees in lexicon.pronouns.items():
        if word in nobody:
            continue
        for who in named:
            said = {who, relations.get(who, "")} - {""}
            if not agrees or said & set(agrees) or not said & gendered:
                out[word] = who
                break
    return out


def door_candidates(spec: TaskSpec, location: str, world: WorldFacts) -> list[DoorFact]:
    """The doors "the door" may mean said in `location`: that room's doors, and of those the ones
    in the state the task acts on (an open one to close) when there are any."""
    doors = [d for d in world.doors if location in d.rooms]
    fitting = [d for d in doors if spec.door_state and d.open == (spec.door_state == "open")]
    return fitting or doors


def resolve(query: Query, world: WorldFacts, lexicon: Lexicon,
            known: Mapping[str, str] | None = None) -> Query:
    """The query with its pronoun and its unnamed door resolved where `known` (the referents)
    or the house leave one candidate; each reading a note."""
    known = known or {}
    if query.pronoun and not query.person and query.pronoun in known:
        who = known[query.pronoun]
        said = f"{query.pronoun!r} read as the {spaced(who)}"
        query = replace(query, person=who, notes=(*query.notes, said))
    spec = lexicon.tasks.get(query.task_category)
    if spec is not None and spec.destination_template and query.destination.startswith(DOOR + ":"):
        query = _door_by_rooms(query, spec, world)
    if spec is None or not spec.destination_template or query.destination != DOOR:
        return query
    location = query.context.location
    doors = door_candidates(spec, location, world)
    chosen = next((d for d in world.doors if d.id == known.get(DOOR)), None)
    if chosen is None and len(doors) == 1:
        chosen = doors[0]
        why = (f"the only door of the {spaced(location)}" if len(_doors_of(location, world)) == 1 else
               f"the only {spec.door_state} door of the {spaced(location)}")
    else:
        why = "the one you chose"
    if chosen is None:
        if len(doors) > 1:
            return replace(query, notes=(*query.notes, f"'the door' could be "
                                         f"{_listed(doors, location, world, 'or')}: ask which"))
        return query
    room = door_room(chosen, location, world)
    return replace(query, target=room, destination=spec.destination_template.format(room=chosen.id),
                   notes=(*query.notes, f"'the door' read as the {spaced(room)} door: {why}"))


def _door_by_rooms(query: Query, spec: TaskSpec, world: WorldFacts) -> Query:
    """ "the door to the living room", "the door between the bedroom and the living room": a
    door named by a room that is no door's id is the door of the rooms named (both, when two
    are); of several, the one on the speaker's side, then the one in the state the task acts on.
    Left as "the door" (asked which) when that still leaves more than one."""
    named = query.destination.split(":", 1)[1]
    door = next((d for d in world.doors if d.id == named), None)
    if door is not None:  # a door by its id: the room it is named for, when none was said
        return query if query.target else \
            replace(query, target=door_room(door, query.context.location, world))
    rooms = [r for r in query.rooms if r in world.rooms] or [named]
    doors = [d for d in world.doors if all(r in d.rooms for r in rooms[:2])]
    location = query.context.location
    if len(doors) > 1 and location not in rooms[:1]:
        doors = [d for d in doors if location in d.rooms] or doors
    if len(doors) > 1 and spec.door_state:
        doors = [d for d in doors if d.open == (spec.door_state == "open")] or doors
    if len(doors) != 1:
        return replace(query, destination=DOOR)
    door = doors[0]
    said = " and the ".join(spaced(r) for r in rooms[:2])
    return replace(query, target=door_room(door, location, world),
                   destination=spec.destination_template.format(room=door.id),
                   notes=(*query.notes, f"the door of the {said} read as the {spaced(door.id)} door"))


def door_room(door: DoorFact, location: str, world: WorldFacts) -> str:
    """The room a door is named for: the room its id names ("door:kitchen"), else the one on
    the side away from `location`."""
    if door.id in world.rooms:
        return door.id
    away = [r for r in door.rooms if r != location]
    return away[0] if away else door.rooms[0]


def pending(query: Query, world: WorldFacts, lexicon: Lexicon) -> Clarification | None:
    """What `query` (already resolved) still leaves open: who a pronoun is, or which door."""
    if query.pronoun and not query.person:
        word = query.pronoun
        return Clarification(word, f"who:{word}", "ask-who-the-pronoun-means",
                             f"Who is {word!r}? Say a name, e.g. {example_name(word, lexicon)!r}.",
                             who_refusal(query, lexicon))
    spec = lexicon.tasks.get(query.task_category)
    if spec is None or not spec.destination_template or query.destination != DOOR:
        return None
    doors = door_candidates(spec, query.context.location, world)
    if len(doors) < 2:
        return None
    verb = spec.verbs[0] if spec.verbs else "open"
    location = query.context.location
    rooms = tuple(door_room(d, location, world) for d in doors)
    return Clarification(DOOR, "which-door", "ask-which-door-when-several",
                         f"Which door: {_listed(doors, location, world, 'or')}?",
                         f"Which door? Say it, e.g. '{verb} the {spaced(rooms[0])} door'",
                         tuple(d.id for d in doors), rooms)


def reading(ask: Clarification, answer: str, lexicon: Lexicon) -> str | None:
    """The person or the door id an answer names ("grandma", "the kitchen one"), else None."""
    text = f" {normalise(answer)} "
    if ask.key != DOOR:
        return named_person(answer, lexicon)
    said = {canon for phrase, canon in lexicon.phrase_table(["rooms"]).items() if f" {phrase} " in text}
    said |= {o for o in (*ask.options, *ask.rooms) if f" {spaced(o)} " in text}
    hits = [o for o, room in zip(ask.options, ask.rooms or ask.options, strict=False)
            if o in said or room in said]
    if len(hits) == 1:
        return hits[0]
    words = text.split()
    if "last" in words or ("other" in words and len(ask.options) == 2):
        return ask.options[-1]
    nth = next((_ORDINALS[w] for w in words if w in _ORDINALS), None)
    return ask.options[nth] if nth is not None and nth < len(ask.options) else None


def named_person(text: str, lexicon: Lexicon) -> str | None:
    """The household word a text names (rules/lexicon.yaml `persons`: "grandma", "my father")."""
    words = normalise(text).split()
    for n in range(min(4, len(words)), 0, -1):
        for i in range(len(words) - n + 1):
            who = lexicon.lookup(" ".join(words[i:i + n]), ["persons"])
            if who is not None:
                return who
    return None


def who_refusal(query: Query, lexicon: Lexicon) -> str:
    """ "Who is 'her'? Say a name, e.g. 'bring grandma the book'" """
    word = query.pronoun
    return f"Who is {word!r}? Say a name, e.g. {example_command(query, example_name(word, lexicon))!r}"


def example_name(pronoun: str, lexicon: Lexicon) -> str:
    """How one would say a person the pronoun agrees with: 'grandma' for her, 'dad' for him."""
    persons = lexicon.data.get("persons") or {}
    agrees = lexicon.pronouns.get(pronoun, ())
    for canon in (*(a for a in agrees if a in persons), *persons):
        said = list(persons.get(canon) or ())
        return str(said[0]) if said else str(canon)
    return "grandma"


def example_command(query: Query, name: str) -> str:
    """The command said with a name in place of the pronoun, as a hint."""
    lex = Lexicon.load()
    if lex.has_trait(query.task_category, "delivers"):
        return f"bring {name} the {spaced(query.obj)}" if query.obj else f"bring {name} a coke"
    if lex.has_trait(query.task_category, "leads"):
        return f"guide {name} to the {spaced(query.target or 'kitchen')}"
    return f"find {name}"


def _doors_of(room: str, world: WorldFacts) -> list[DoorFact]:
    return [d for d in world.doors if room in d.rooms]


def _listed(doors: Sequence[DoorFact], location: str, world: WorldFacts, joiner: str) -> str:
    names = [f"the {spaced(door_room(d, location, world))} door" for d in doors]
    return names[0] if len(names) == 1 else f"{', '.join(names[:-1])} {joiner} {names[-1]}"
