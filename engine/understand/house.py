"""The house's own words: every room, piece of furniture, place and object kind the world
declares, and the world file's `synonyms:`, are words of the lexicon for commands said in it.

The world's description reaches the engine as `WorldFacts` (the Robot seam); nothing here
names a house's words. A house's word wins over the shipped lexicon's reading of the same
phrase: in a house with a `coffee_table`, "the coffee table" is that piece, not any table.
A piece's last word names it too when no other piece ends so ("the counter" is the
kitchen_counter; "the table" stays any table in a house with two). A piece of furniture or a
place said as where a thing is ("the book on the nightstand",
"the remote from the coffee table") names the room it stands in: the Target is a room.
"""
from __future__ import annotations

from functools import lru_cache

from engine.robot import WorldFacts
from engine.target import Target
from engine.understand.lexicon import Lexicon, normalise

Entry = tuple[str, str, tuple[str, ...]]  # lexicon section, canonical name, phrases said for it
HEAD = "\u2190"  # marks a piece's last word, a phrase only where the lexicon has no other reading


def spoken(name: str) -> str:
    """A name as people say it: `coffee_table` -> "coffee table"."""
    return normalise(name)


def house_words(world: WorldFacts) -> tuple[Entry, ...]:
    """The lexicon entries a world declares, the file's synonyms with the name they stand for."""
    names: dict[tuple[str, str], list[str]] = {}

    def add(section: str, name: str, phrase: str) -> None:
        phrases = names.setdefault((section, name), [])
        if phrase and phrase not in phrases:
            phrases.append(phrase)

    for room in world.rooms:
        add("rooms", room, spoken(room))
    things = tuple(dict.fromkeys((*world.furniture, *world.places)))
    heads = [spoken(t).split()[-1] for t in things]
    for thing, head in zip(things, heads, strict=True):
        add("places", thing, spoken(thing))
        if heads.count(head) == 1 and head != spoken(thing):  # "the counter": the one counter
            add("places", thing, HEAD + head)
    for door in world.doors:  # "the pantry door", "the back door": a door by its own name
        if door.id not in world.rooms:
            said = spoken(door.id)
            phrase = said if said.endswith(" door") else f"{said} door"
            add("places", str(Target.door(door.id)), phrase)
            add("objects", "door", phrase)  # and it is a door, what the door tasks act on
    for kind in dict.fromkeys(o.kind for o in world.objects):
        add("objects", kind, spoken(kind))
    for word, name in sorted(world.synonyms.items()):
        section = _section_of(name, world)
        if section:
            add(section, name, normalise(word))
    return tuple((section, name, tuple(phrases)) for (section, name), phrases in names.items())


def _section_of(name: str, world: WorldFacts) -> str:
    if name in world.rooms:
        return "rooms"
    if name in world.furniture or name in world.places:
        return "places"
    if any(o.kind == name for o in world.objects):
        return "objects"
    return "persons" if name in world.people else ""


def house_lexicon(lexicon: Lexicon, world: WorldFacts | None) -> Lexicon:
    """`lexicon` with the words of the house `world` describes (the same lexicon without one)."""
    if world is None:
        return lexicon
    return _with_house(lexicon, house_words(world))


@lru_cache(maxsize=16)
def _with_house(lexicon: Lexicon, entries: tuple[Entry, ...]) -> Lexicon:
    """Built once per lexicon and house: a house's entries first in their sections, so that a
    phrase both know is read as the house's name."""
    fresh = [(s, n, new) for s, n, p in entries if (new := tuple(_new_phrases(lexicon, p, n)))]
    if not fresh:
        return lexicon
    data = dict(lexicon.data)
    for section in dict.fromkeys(s for s, _, _ in fresh):
        shipped = {str(k): list(v or ()) for k, v in (data.get(section) or {}).items()}
        house = {name: [*phrases, *shipped.get(name, ())] for s, name, phrases in fresh if s == section}
        data[section] = {**house, **{k: v for k, v in shipped.items() if k not in house}}
    return Lexicon(data, where=lexicon.where)


def _new_phrases(lexicon: Lexicon, phrases: tuple[str, ...], name: str) -> list[str]:
    """The phrases that tell the lexicon something new: not already read as `name`; a last word
    only when the lexicon knows it for nothing at all ("counter", not "table" nor "kitchen")."""
    out = []
    for phrase in phrases:
        if phrase.startswith(HEAD):
            head = phrase.removeprefix(HEAD)
            if tuple(head.split()) not in lexicon.phrases:
                out.append(head)
        elif not _known(lexicon, phrase, name):
            out.append(phrase)
    return out


def _known(lexicon: Lexicon, phrase: str, name: str) -> bool:
    """The lexicon reads `phrase` as `name` already, in some section ("plant": an object the
    shipped tasks act on; the house adds nothing)."""
    return any(canon == name for _, canon in lexicon.phrases.get(tuple(normalise(phrase).split()), ()))


def destination_room(place: str, world: WorldFacts, notes: list[str]) -> str:
    """A piece of furniture or a place said as where the thing goes (or the person is led):
    the Target is the room it stands in; the place stays the destination."""
    room = "" if place in world.rooms else (world.furniture.get(place) or world.places.get(place) or "")
    if not room:
        return place
    notes.append(f"the {spoken(place)} is in the {spoken(room)}")
    return room


def source_room(target: str, obj: str, world: WorldFacts, notes: list[str]) -> str:
    """A piece of furniture or a place said as where the thing `obj` is: the room it stands in
    (not the place acted on itself: "water the plant")."""
    if not target or target in world.rooms or target == obj:
        return target
    room = world.furniture.get(target) or world.places.get(target)
    if not room:
        return target
    notes.append(f"the {spoken(target)} is in the {spoken(room)}: the thing is looked for there")
    return room
