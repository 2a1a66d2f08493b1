"""The value checks of a world's data: every key known, every number finite and in range,
every name known, each problem a `Problem` (key path, what is wrong; what to change).

`build` raises the first problem as a `WorldError` (an IdroError: one line, exit 2), so no
bad value reaches MuJoCo; `collect` returns them all for `idro worlds validate`.
"""
from __future__ import annotations

import math
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from engine.errors import IdroError
from engine.yamlfile import bounded
from sim.world import SHAPES, Door, Furniture, Obj, Person, Place, Room, World, fix_on, household_ids

COORD = 200.0  # metres from the origin: a house, not a city
MAX_SPAN = 40.0  # metres a house may measure each way (the robot's maps of it stay small)
MAX_ENTRIES = 1000  # entries per list or mapping: a house has far fewer
SIZES = {"cylinder": ("radius", "half-height"), "box": ("half x", "half y", "half z"),
         "sphere": ("radius",)}
TOP_KEYS = ("base", "description", "rooms", "doors", "furniture", "places", "objects", "people",
            "robot", "blocked", "synonyms")
ENTRY_KEYS = {
    "rooms": ("rect", "floor", "remove"),
    "doors": ("id", "between", "at", "width", "open", "stuck", "remove"),
    "furniture": ("id", "room", "rect", "height", "color", "remove"),
    "places": ("id", "kind", "room", "position", "size", "remove"),
    "objects": ("id", "kind", "state", "shape", "size", "on", "position", "room", "mass", "hot",
                "water", "color", "remove"),
    "people": ("room", "position", "yaw", "remove"),
    "robot": ("position", "yaw"),
}
NAME = re.compile(r"^[a-z][a-z0-9_]*$")
WORD = re.compile(r"^[a-z][a-z' -]*[a-z]$")
Path_ = tuple[str | int, ...]


@dataclass(frozen=True)
class Problem:
    path: Path_  # ("objects", "book", "size"): a list entry by its id, a mapping by its key
    message: str  # what is wrong; what to change

    @property
    def key(self) -> str:
        out = ""
        for i, part in enumerate(self.path):
            if isinstance(part, int) or (i == 1 and self.path[0] in ENTRY_KEYS
                                         and self.path[0] not in ("rooms", "people", "robot")):
                out += f"[{part}]"
            else:
                out += f".{part}" if out else str(part)
        return out

    def line(self) -> str:
        return f"world key {self.key}: {self.message}" if self.path else self.message


class WorldError(IdroError):
    """A world's data is wrong; `problems` holds every one found (the message: the first)."""

    def __init__(self, problems: list[Problem]) -> None:
        self.problems = problems
        super().__init__(problems[0].line())


class _Bad(Exception):
    """This entry is recorded as wrong; skip it."""


def build(raw: Mapping[str, Any], name: str) -> World:
    problems: list[Problem] = []
    world = _Checker(problems).world(raw, name)
    if problems or world is None:
        raise WorldError(problems or [Problem((), "the world could not be read")])
    return world


def collect(raw: Mapping[str, Any], name: str) -> tuple[World | None, list[Problem]]:
    problems: list[Problem] = []
    world = _Checker(problems).world(raw, name)
    return world, problems  # with problems: the world without the entries that have them


def closest(word: str, choices: Iterable[str]) -> str | None:
    from rapidfuzz import process

    options = sorted(set(choices))
    best = process.extractOne(word, options) if options and word else None
    return best[0] if best and best[1] >= 70 else None


def show(value: Any) -> str:
    return bounded(value, 40)


class _Checker:  # noqa: PLR0904 - one method per kind of value
    def __init__(self, problems: list[Problem]) -> None:
        self.problems = problems

    def bad(self, path: Path_, message: str) -> _Bad:
        self.problems.append(Problem(path, message))
        return _Bad()

    # ---- values ----------------------------------------------------------------------------
    def nums(self, value: Any, path: Path_, n: int | None, what: str, *, lo: float = -COORD,
             hi: float = COORD) -> tuple[float, ...]:
        seq = value if isinstance(value, list | tuple) else None
        if seq is None or (n is not None and len(seq) != n) or not seq:
            count = f"{n} numbers" if n else "a list of numbers"
            raise self.bad(path, f"expected {count} ({what}), not {show(value)}; write e.g. "
                                 f"[{', '.join(['1.0'] * (n or 2))}]")
        return tuple(self.num(v, path, what, lo=lo, hi=hi) for v in seq)

    def num(self, value: Any, path: Path_, what: str, *, lo: float = -COORD, hi: float = COORD) -> float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.bad(path, f"expected a number ({what}), not {show(value)}")
        v = float(value)
        if not math.isfinite(v):
            raise self.bad(path, f"{show(value)} is not a finite number; give {what} as a plain "
                                 "number such as 1.5")
        if not lo <= v <= hi:
            raise self.bad(path, f"{v:g} is out of range for {what}; use a value from {lo:g} to {hi:g}")
        return v

    def flag(self, entry: Mapping[str, Any], key: str, path: Path_, default: bool) -> bool:
        value = entry.get(key, default)
        if not isinstance(value, bool):
            raise self.bad((*path, key), f"expected true or false, not {show(value)}")
        return value

    def name(self, value: Any, path: Path_, what: str) -> str:
        if not isinstance(value, str) or not NAME.match(value) or len(value) > 40:
            raise self.bad(path, f"{show(value)} is not a valid {what}: use lower-case letters, "
                                 "digits and underscores, starting with a letter (e.g. living_room)")
        return value

    def keys(self, entry: Any, path: Path_, allowed: tuple[str, ...], what: str) -> Mapping[str, Any]:
        if not isinstance(entry, Mapping):
            raise self.bad(path, f"expected a mapping of keys ({what}), not {show(entry)}")
        entry = fix_on(entry)
        for key in entry:
            if key not in allowed:
                hint = closest(str(key), allowed)
                self.bad((*path, str(key)), f"unknown key {show(key)}; "
                         + (f"did you mean {hint!r}?" if hint else f"use one of: {', '.join(allowed)}"))
        return entry

    def need(self, entry: Mapping[str, Any], key: str, path: Path_, example: str) -> Any:
        if key not in entry:
            raise self.bad((*path, key), f"missing; add `{key}: {example}`")
        return entry[key]

    def rect(self, value: Any, path: Path_, what: str) -> tuple[float, float, float, float]:
        x0, y0, x1, y1 = self.nums(value, path, 4, f"{what} [x0, y0, x1, y1]")
        if x1 <= x0 or y1 <= y0:
            raise self.bad(path, f"{show(value)} is empty or inside out: write [x0, y0, x1, y1] "
                                 "with x1 > x0 and y1 > y0 (the south-west, then the north-east corner)")
        return (x0, y0, x1, y1)

    def color(self, entry: Mapping[str, Any], key: str, path: Path_, default: tuple) -> tuple:
        if key not in entry:
            return default
        return self.nums(entry[key], (*path, key), 3, "red, green, blue from 0 to 1", lo=0.0, hi=1.0)

    # ---- the world ---------------------------------------------------------------------------
    def world(self, raw: Mapping[str, Any], name: str) -> World | None:
        for key in raw:
            if key not in TOP_KEYS or key == "base":
                hint = closest(str(key), TOP_KEYS)
                if key != "base":
                    self.bad((str(key),), f"unknown key {show(key)}; "
                             + (f"did you mean {hint!r}?" if hint else
                                f"use one of: {', '.join(TOP_KEYS)}"))
        description = raw.get("description", "")
        if not isinstance(description, str):
            self.bad(("description",), f"expected one line of text, not {show(description)}")
            description = ""
        rooms = self.rooms(raw.get("rooms"))
        names = {r.name for r in rooms}
        doors = self.each(raw, "doors", lambda e, p: self.door(e, p, names))
        furniture = self.each(raw, "furniture", lambda e, p: self.furniture(e, p, names))
        places = self.each(raw, "places", lambda e, p: self.place(e, p, names))
        tops = {f.id: f for f in furniture}
        objects = self.each(raw, "objects", lambda e, p: self.object(e, p, names, tops))
        people = self.people(raw.get("people"), names)
        robot = self.robot(raw.get("robot"))
        blocked = self.blocked(raw.get("blocked"))
        self.unique(doors, furniture, places, objects)
        words = self.synonyms(raw.get("synonyms"), rooms, furniture, places, objects, people)
        if not rooms or robot is None:
            return None
        household = tuple(dict.fromkeys([*household_ids(), *(p.id for p in people)]))
        return World(name, rooms, doors, furniture, places, objects, people, robot, blocked,
                     household, words, description.strip())

    def each(self, raw: Mapping[str, Any], key: str, parse: Any) -> tuple:
        value = raw.get(key)
        if value is None:
            return ()
        if isinstance(value, list) and len(value) > MAX_ENTRIES:
            self.bad((key,), f"{len(value)} entries; a house has at most {MAX_ENTRIES}: describe fewer")
            return ()
        if not isinstance(value, list):
            self.bad((key,), f"expected a list of entries, each with an `id`, not {show(value)}; "
                             f"write `{key}:` then lines starting `- {{id: ...}}`")
            return ()
        out = []
        for n, entry in enumerate(value):
            ident = entry.get("id") if isinstance(entry, Mapping) else None
            path: Path_ = (key, ident if isinstance(ident, str) and ident else n)
            try:
                entry = self.keys(entry, path, ENTRY_KEYS[key], f"one of the {key}")
                out.append(parse(entry, path))
            except _Bad:
                continue
        return tuple(out)

    def mapping(self, value: Any, key: str, example: str) -> Mapping[Any, Any]:
        if value is None:
            return {}
        if not isinstance(value, Mapping):
            self.bad((key,), f"expected a mapping of {example}, not {show(value)}")
            return {}
        if len(value) > MAX_ENTRIES:
            self.bad((key,), f"{len(value)} entries; a house has at most {MAX_ENTRIES}: describe fewer")
            return {}
        return value

    def rooms(self, value: Any) -> tuple[Room, ...]:
        raw = self.mapping(value, "rooms", "room name -> {rect: [x0, y0, x1, y1]}")
        if not raw and (value is None or isinstance(value, Mapping)):
            self.bad(("rooms",), "a house needs at least one room; add `rooms:` with "
                                 "`kitchen: {rect: [0, 0, 4, 3]}`")
        out = []
        for name, entry in raw.items():
            path: Path_ = ("rooms", str(name))
            try:
                self.name(name, path, "room name")
                entry = self.keys(entry, path, ENTRY_KEYS["rooms"], "rect:, floor:")
                rect = self.rect(self.need(entry, "rect", path, "[x0, y0, x1, y1]"), (*path, "rect"),
                                 "the room")
                if min(rect[2] - rect[0], rect[3] - rect[1]) < 1.0:
                    raise self.bad((*path, "rect"), "a room narrower than 1 m has no room for the "
                                                    "robot (0.5 m across); make it at least 1 m each way")
                out.append(Room(name, rect, self.color(entry, "floor", path, (0.8, 0.8, 0.8))))
            except _Bad:
                continue
        if out:
            span = (max(r.rect[2] for r in out) - min(r.rect[0] for r in out),
                    max(r.rect[3] for r in out) - min(r.rect[1] for r in out))
            if max(span) > MAX_SPAN:
                self.bad(("rooms",), f"the rooms span {span[0]:g} m by {span[1]:g} m; a house is at most "
                                     f"{MAX_SPAN:g} m each way: check for a misplaced room or a typo")
        return tuple(out)

    def room_of(self, entry: Mapping[str, Any], path: Path_, names: set[str]) -> str:
        room = self.need(entry, "room", path, "ROOM")
        if room not in names:
            hint = closest(str(room), names)
            raise self.bad((*path, "room"), f"unknown room {show(room)}; "
                           + (f"did you mean {hint!r}?" if hint else f"rooms: {', '.join(sorted(names))}"))
        return str(room)

    def door(self, d: Mapping[str, Any], path: Path_, names: set[str]) -> Door:
        ident = self.name(self.need(d, "id", path, "NAME"), (*path, "id"), "door id")
        between = self.need(d, "between", path, "[ROOM, ROOM]")
        if not isinstance(between, list) or len(between) != 2 or between[0] == between[1] \
                or not all(isinstance(b, str) and b in names for b in between):
            raise self.bad((*path, "between"), f"expected two different rooms of this house, not "
                                               f"{show(between)}; rooms: {', '.join(sorted(names))}")
        at = self.nums(self.need(d, "at", path, "[x, y]"), (*path, "at"), 2, "the doorway's centre [x, y]")
        width = self.num(d.get("width", 1.0), (*path, "width"), "the doorway's width", lo=0.6, hi=2.5)
        return Door(ident, (between[0], between[1]), (at[0], at[1]), width,
                    self.flag(d, "open", path, True), self.flag(d, "stuck", path, False))

    def furniture(self, f: Mapping[str, Any], path: Path_, names: set[str]) -> Furniture:
        ident = self.name(self.need(f, "id", path, "NAME"), (*path, "id"), "furniture id")
        room = self.room_of(f, path, names)
        rect = self.rect(self.need(f, "rect", path, "[x0, y0, x1, y1]"), (*path, "rect"),
                         "the piece's footprint")
        height = self.num(self.need(f, "height", path, "0.75"), (*path, "height"), "its height",
                          lo=0.05, hi=2.5)
        return Furniture(ident, room, rect, height, self.color(f, "color", path, (0.5, 0.4, 0.3)))

    def place(self, p: Mapping[str, Any], path: Path_, names: set[str]) -> Place:
        ident = self.name(self.need(p, "id", path, "NAME"), (*path, "id"), "place id")
        kind = self.name(p.get("kind", ident), (*path, "kind"), "place kind")
        room = self.room_of(p, path, names)
        pos = self.nums(self.need(p, "position", path, "[x, y]"), (*path, "position"), 2, "[x, y]")
        size = self.nums(p.get("size", [0.4, 0.4, 0.35]), (*path, "size"), 3,
                         "[width, depth, height] in metres", lo=0.05, hi=3.0)
        return Place(ident, kind, room, (pos[0], pos[1]), (size[0], size[1], size[2]))

    def object(self, o: Mapping[str, Any], path: Path_, names: set[str],  # noqa: C901
               tops: Mapping[str, Furniture]) -> Obj:
        ident = self.name(self.need(o, "id", path, "NAME"), (*path, "id"), "object id")
        kind = self.name(self.need(o, "kind", path, "KIND"), (*path, "kind"), "object kind")
        shape = o.get("shape", "box")
        if shape not in SHAPES:
            raise self.bad((*path, "shape"), f"{show(shape)} is not a shape; use one of {', '.join(SHAPES)}")
        parts = SIZES[shape]
        size = self.nums(self.need(o, "size", path, f"[{', '.join(parts)}]"), (*path, "size"),
                         len(parts), f"a {shape}: {', '.join(parts)} in metres", lo=0.005, hi=1.0)
        half = size[1] if shape == "cylinder" else size[-1]
        on = o.get("on", "")
        if on:
            top = tops.get(on) if isinstance(on, str) else None
            if top is None:
                hint = closest(str(on), tops)
                raise self.bad((*path, "on"), f"unknown furniture {show(on)}; "
                               + (f"did you mean {hint!r}?" if hint else
                                  f"furniture: {', '.join(sorted(tops)) or 'none'}"))
            x0, y0, x1, y1 = top.rect
            xy = self.nums(o.get("position", [(x0 + x1) / 2, (y0 + y1) / 2]), (*path, "position"),
                           None, "[x, y] on the furniture's top")
            if len(xy) != 2:
                raise self.bad((*path, "position"), f"expected [x, y] on the {on}'s top (it stands on "
                                                    "the top: give no height)")
            pos = (xy[0], xy[1], top.height + half + 0.002)
        else:
            p = self.nums(self.need(o, "position", path, "[x, y]"), (*path, "position"), None,
                          "[x, y] on the floor or [x, y, z] of its centre")
            if len(p) not in (2, 3):
                raise self.bad((*path, "position"), "expected [x, y] (on the floor) or [x, y, z]")
            pos = (p[0], p[1], p[2] if len(p) > 2 else half + 0.002)
        if "room" in o and o["room"] not in names:
            raise self.bad((*path, "room"), f"unknown room {show(o['room'])}; "
                                            f"rooms: {', '.join(sorted(names))}")
        state = o.get("state", shape)
        if not isinstance(state, str) or not NAME.match(state):
            raise self.bad((*path, "state"), f"{show(state)} is not a state word (e.g. can, glass, box)")
        water = o.get("water")
        return Obj(ident, kind, state, shape, pos, size,
                   self.num(o.get("mass", 0.3), (*path, "mass"), "its mass in kg", lo=0.01, hi=50.0),
                   self.flag(o, "hot", path, False),
                   None if water is None else self.num(water, (*path, "water"), "how full, 0 to 1",
                                                       lo=0.0, hi=1.0),
                   self.color(o, "color", path, (0.8, 0.2, 0.2)), str(on or ""))

    def people(self, value: Any, names: set[str]) -> tuple[Person, ...]:
        raw = self.mapping(value, "people", "person id -> {room: ROOM, position: [x, y], yaw: DEGREES}")
        out = []
        for pid, p in raw.items():
            path: Path_ = ("people", str(pid))
            try:
                self.name(pid, path, "person id (a profile id such as son)")
                p = self.keys(p, path, ENTRY_KEYS["people"], "room:, position:, yaw:")
                room = self.room_of(p, path, names)
                xy = self.nums(self.need(p, "position", path, "[x, y]"), (*path, "position"), 2, "[x, y]")
                yaw = self.num(p.get("yaw", 0.0), (*path, "yaw"), "the way they face, in degrees",
                               lo=-3600, hi=3600)
                out.append(Person(pid, room, (xy[0], xy[1]), yaw))
            except _Bad:
                continue
        return tuple(out)

    def robot(self, value: Any) -> tuple[float, float, float] | None:
        try:
            r = self.keys(value or {}, ("robot",), ENTRY_KEYS["robot"], "position:, yaw:")
            xy = self.nums(r.get("position", [0.0, 0.0]), ("robot", "position"), 2, "[x, y]")
            yaw = self.num(r.get("yaw", 0.0), ("robot", "yaw"), "the way it faces, in degrees",
                           lo=-3600, hi=3600)
        except _Bad:
            return None
        return (xy[0], xy[1], yaw)

    def blocked(self, value: Any) -> tuple[tuple[float, float, float, float], ...]:
        if value is None:
            return ()
        if not isinstance(value, list):
            self.bad(("blocked",), f"expected a list of rects [x0, y0, x1, y1], not {show(value)}")
            return ()
        if len(value) > MAX_ENTRIES:
            self.bad(("blocked",), f"{len(value)} entries; a house has at most {MAX_ENTRIES}: describe fewer")
            return ()
        out = []
        for n, rect in enumerate(value):
            try:
                out.append(self.rect(rect, ("blocked", n), "the obstacle"))
            except _Bad:
                continue
        return tuple(out)

    def unique(self, *groups: tuple) -> None:
        """Door ids apart; furniture, places and objects share one set of ids (each is a body)."""
        seen: dict[str, str] = {}
        for key, group in zip(("doors", "furniture", "places", "objects"), groups, strict=True):
            for item in group:
                space = "doors" if key == "doors" else "things"
                other = seen.get(f"{space}:{item.id}")
                if other is not None:
                    self.bad((key, item.id, "id"), f"the id {item.id!r} is also one of the {other}; "
                                                   "give each its own id")
                seen.setdefault(f"{space}:{item.id}", key)

    def synonyms(self, value: Any, *declared: tuple) -> tuple[tuple[str, str], ...]:
        raw = self.mapping(value, "synonyms", "word -> a name this house declares (telly: tv)")
        rooms, furniture, places, objects, people = declared
        names = ({r.name for r in rooms} | {f.id for f in furniture}
                 | {p.id for p in places} | {p.kind for p in places}
                 | {o.kind for o in objects} | {p.id for p in people})
        out = []
        for word, target in raw.items():
            path: Path_ = ("synonyms", str(word))
            if not isinstance(word, str) or not WORD.match(word.lower()) or len(word) > 40:
                self.bad(path, f"{show(word)} is not a word or phrase: use letters, spaces, "
                               "hyphens and apostrophes (e.g. telly, the loo)")
                continue
            if not isinstance(target, str) or target not in names:
                hint = closest(str(target), names)
                self.bad(path, f"{show(target)} is not a room, furniture, place, object kind or "
                               "person of this house; " + (f"did you mean {hint!r}?" if hint else
                                                           "name one the file declares"))
                continue
            out.append((word.lower(), target))
        return tuple(out)
