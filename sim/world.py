"""World files: load sim/worlds/*.yaml, merge `base:` overrides, validate into plain values."""
from __future__ import annotations

import copy
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from engine.errors import IdroError
from engine.paths import rules_dir
from engine.yamlfile import parsed_once, safe_load_file

WORLDS_DIR = Path(__file__).resolve().parent / "worlds"
_KEYED_LISTS = ("doors", "furniture", "places", "objects")
_KNOWN_KEYS = {"base", "rooms", "doors", "furniture", "places", "objects", "people", "robot",
               "blocked"}
SHAPES = ("cylinder", "box", "sphere")


@dataclass(frozen=True)
class Room:
    name: str
    rect: tuple[float, float, float, float]
    floor: tuple[float, float, float]

    @property
    def centre(self) -> tuple[float, float]:
        x0, y0, x1, y1 = self.rect
        return ((x0 + x1) / 2, (y0 + y1) / 2)

    def contains(self, x: float, y: float) -> bool:
        x0, y0, x1, y1 = self.rect
        return x0 <= x <= x1 and y0 <= y <= y1


@dataclass(frozen=True)
class Door:
    id: str
    rooms: tuple[str, str]
    at: tuple[float, float]
    width: float
    open: bool
    stuck: bool


@dataclass(frozen=True)
class Furniture:
    id: str
    room: str
    rect: tuple[float, float, float, float]
    height: float
    color: tuple[float, float, float]


@dataclass(frozen=True)
class Place:
    id: str
    kind: str
    room: str
    position: tuple[float, float]
    size: tuple[float, float, float]


@dataclass(frozen=True)
class Obj:
    id: str
    kind: str
    state: str
    shape: str
    position: tuple[float, float, float]  # centre
    size: tuple[float, ...]  # cylinder: radius, half-height; box: half extents
    mass: float
    hot: bool
    water: float | None
    color: tuple[float, float, float]

    @property
    def half_height(self) -> float:
        return self.size[1] if self.shape == "cylinder" else self.size[-1]


@dataclass(frozen=True)
class Person:
    id: str
    room: str
    position: tuple[float, float]
    yaw: float  # degrees


@dataclass(frozen=True)
class World:
    name: str
    rooms: tuple[Room, ...]
    doors: tuple[Door, ...]
    furniture: tuple[Furniture, ...]
    places: tuple[Place, ...]
    objects: tuple[Obj, ...]
    people: tuple[Person, ...]
    robot: tuple[float, float, float]  # x, y, yaw (degrees)
    blocked: tuple[tuple[float, float, float, float], ...] = field(default=())
    # Every household member (rules/users.yaml, plus anyone the file places): each has a
    # person body; one not in `people` is away (parked out of the house).
    household: tuple[str, ...] = field(default=())

    @property
    def away(self) -> tuple[str, ...]:
        placed = {p.id for p in self.people}
        return tuple(pid for pid in self.household if pid not in placed)

    def room_at(self, x: float, y: float) -> str:
        for room in self.rooms:
            if room.contains(x, y):
                return room.name
        return "outside"


def load(world: str | Mapping[str, Any]) -> World:
    """A world by name (sim/worlds/NAME.yaml) or a mapping (optionally `base:` + overrides)."""
    raw = _resolve(world, depth=0)
    name = world if isinstance(world, str) else str(world.get("base", "custom"))
    return _validate(raw, name)


def _read(name: str) -> dict[str, Any]:
    path = WORLDS_DIR / f"{name}.yaml"
    if not path.is_file():
        known = ", ".join(sorted(p.stem for p in WORLDS_DIR.glob("*.yaml")))
        raise IdroError(f"unknown world {name!r}; known worlds: {known}")
    try:
        data = safe_load_file(path, kind="world")  # parsed once per content; the caller's own copy
    except yaml.YAMLError as exc:
        raise IdroError(f"{path}: not valid YAML ({exc})") from None
    if not isinstance(data, dict):
        raise IdroError(f"{path}: a world file must be a mapping of keys")
    return data


def _resolve(world: str | Mapping[str, Any], depth: int) -> dict[str, Any]:
    if depth > 4:
        raise IdroError("world: `base:` chain is too deep (a world that bases on itself?)")
    data = _read(world) if isinstance(world, str) else copy.deepcopy(dict(world))
    base = data.pop("base", None)
    if base is None:
        return data
    if not isinstance(base, str):
        raise IdroError(f"world key 'base': expected a world name, got {base!r}")
    return _merge(_resolve(base, depth + 1), data)


def _merge(base: dict[str, Any], over: dict[str, Any]) -> dict[str, Any]:
    out = copy.deepcopy(base)
    for key, value in over.items():
        if key in _KEYED_LISTS:
            out[key] = _merge_keyed(out.get(key) or [], value, key)
        elif key in ("rooms", "people") and isinstance(value, dict):
            merged = dict(out.get(key) or {})
            for k, v in value.items():
                if v is None or (isinstance(v, dict) and v.get("remove")):
                    merged.pop(k, None)
                elif isinstance(v, dict) and isinstance(merged.get(k), dict):
                    merged[k] = {**merged[k], **v}
                else:
                    merged[k] = v
            out[key] = merged
        else:
            out[key] = value
    return out


def _merge_keyed(base: list[Any], over: Any, key: str) -> list[Any]:
    if not isinstance(over, list):
        raise IdroError(f"world key {key!r}: expected a list of entries with an 'id'")
    items = {item["id"]: _fix_on(item) for item in base}
    for entry in over:
        if not isinstance(entry, dict) or "id" not in entry:
            raise IdroError(f"world key {key!r}: each entry needs an 'id' (got {entry!r})")
        entry = _fix_on(entry)
        ident = entry["id"]
        if entry.get("remove"):
            items.pop(ident, None)
        elif ident in items:
            updated = {**items[ident], **entry}
            if "position" in entry and "on" not in entry and "room" in entry:
                updated.pop("on", None)
            items[ident] = updated
        else:
            items[ident] = dict(entry)
    return list(items.values())


def _fix_on(entry: Mapping[Any, Any]) -> dict[Any, Any]:
    """YAML 1.1 reads an unquoted `on:` key as True; give it back its name."""
    out = dict(entry)
    if True in out:
        out["on"] = out.pop(True)
    return out


def _num(value: Any, where: str, n: int | None = None) -> tuple[float, ...]:
    seq = value if isinstance(value, list | tuple) else [value]
    if n is not None and len(seq) != n:
        raise IdroError(f"world key {where}: expected {n} numbers, got {value!r}")
    try:
        return tuple(float(v) for v in seq)
    except (TypeError, ValueError):
        raise IdroError(f"world key {where}: expected numbers, got {value!r}") from None


def _need(entry: Mapping[str, Any], key: str, where: str) -> Any:
    if key not in entry:
        raise IdroError(f"world key {where}: missing {key!r}")
    return entry[key]


def _validate(raw: dict[str, Any], name: str) -> World:
    unknown = set(raw) - _KNOWN_KEYS
    if unknown:
        raise IdroError(f"world key {sorted(unknown)[0]!r} is not known; "
                        f"use one of: {', '.join(sorted(_KNOWN_KEYS - {'base'}))}")
    rooms_raw = raw.get("rooms") or {}
    if not isinstance(rooms_raw, dict) or not rooms_raw:
        raise IdroError("world key 'rooms': expected a mapping of room name -> {rect: [...]}")
    rooms = tuple(
        Room(n, _num(_need(r, "rect", f"rooms.{n}"), f"rooms.{n}.rect", 4),  # type: ignore[arg-type]
             _num(r.get("floor", [0.8, 0.8, 0.8]), f"rooms.{n}.floor", 3))  # type: ignore[arg-type]
        for n, r in rooms_raw.items())
    names = {r.name for r in rooms}

    def room_of(entry: Mapping[str, Any], where: str) -> str:
        room = _need(entry, "room", where)
        if room not in names:
            raise IdroError(f"world key {where}.room: unknown room {room!r}; rooms: "
                            f"{', '.join(sorted(names))}")
        return str(room)

    doors = []
    for d in raw.get("doors") or []:
        where = f"doors[{d.get('id')}]"
        between = tuple(_need(d, "between", where))
        if len(between) != 2 or not set(between) <= names:
            raise IdroError(f"world key {where}.between: expected two known rooms, got {between!r}")
        doors.append(Door(str(d["id"]), between, _num(_need(d, "at", where), f"{where}.at", 2),  # type: ignore[arg-type]
                          float(d.get("width", 1.0)), bool(d.get("open", True)),
                          bool(d.get("stuck", False))))
    furniture = tuple(
        Furniture(str(f["id"]), room_of(f, f"furniture[{f['id']}]"),
                  _num(_need(f, "rect", f"furniture[{f['id']}]"), f"furniture[{f['id']}].rect", 4),  # type: ignore[arg-type]
                  float(_need(f, "height", f"furniture[{f['id']}]")),
                  _num(f.get("color", [0.5, 0.4, 0.3]), f"furniture[{f['id']}].color", 3))  # type: ignore[arg-type]
        for f in raw.get("furniture") or [])
    tops = {f.id: f for f in furniture}
    places = tuple(
        Place(str(p["id"]), str(p.get("kind", p["id"])), room_of(p, f"places[{p['id']}]"),
              _num(_need(p, "position", f"places[{p['id']}]"), f"places[{p['id']}].position", 2),  # type: ignore[arg-type]
              _num(p.get("size", [0.4, 0.4, 0.35]), f"places[{p['id']}].size", 3))  # type: ignore[arg-type]
        for p in raw.get("places") or [])
    objects = tuple(_object(o, tops, names) for o in raw.get("objects") or [])
    ids = [o.id for o in objects]
    if len(set(ids)) != len(ids):
        raise IdroError("world key 'objects': object ids must be unique")
    people_raw = raw.get("people") or {}
    people = tuple(
        Person(str(pid), room_of(p, f"people.{pid}"),
               _num(_need(p, "position", f"people.{pid}"), f"people.{pid}.position", 2),  # type: ignore[arg-type]
               float(p.get("yaw", 0.0)))
        for pid, p in people_raw.items())
    robot = raw.get("robot") or {}
    rxy = _num(robot.get("position", [0.0, 0.0]), "robot.position", 2)
    blocked = tuple(_num(b, "blocked[]", 4) for b in raw.get("blocked") or [])
    household = tuple(dict.fromkeys([*household_ids(), *(p.id for p in people)]))
    return World(name, rooms, tuple(doors), furniture, places, objects, people,
                 (rxy[0], rxy[1], float(robot.get("yaw", 0.0))), blocked,  # type: ignore[arg-type]
                 household)


def household_ids() -> tuple[str, ...]:
    """The user ids in rules/users.yaml (the engine's UserStore reports a broken file)."""
    path = rules_dir() / "users.yaml"
    try:
        return parsed_once(path, path.read_bytes(), _household, kind="household")
    except (OSError, UnicodeDecodeError, yaml.YAMLError):
        return ()


def _household(raw: bytes) -> tuple[str, ...]:
    data = yaml.safe_load(raw.decode("utf-8"))
    users = data.get("users") if isinstance(data, dict) else None
    return tuple(dict.fromkeys(str(u["id"]) for u in users or []
                               if isinstance(u, dict) and isinstance(u.get("id"), str) and u["id"]))


def _object(o: Mapping[str, Any], tops: Mapping[str, Furniture], rooms: set[str]) -> Obj:
    o = _fix_on(o)
    where = f"objects[{o.get('id')}]"
    ident = str(_need(o, "id", where))
    shape = str(o.get("shape", "box"))
    if shape not in SHAPES:
        raise IdroError(f"world key {where}.shape: {shape!r} is not one of {', '.join(SHAPES)}")
    size = _num(_need(o, "size", where), f"{where}.size")
    if len(size) != {"cylinder": 2, "box": 3, "sphere": 1}[shape]:
        raise IdroError(f"world key {where}.size: a {shape} needs "
                        f"{ {'cylinder': 2, 'box': 3, 'sphere': 1}[shape]} numbers")
    half = size[1] if shape == "cylinder" else size[-1]
    if "on" in o:
        top = tops.get(o["on"])
        if top is None:
            raise IdroError(f"world key {where}.on: unknown furniture {o['on']!r}; "
                            f"furniture: {', '.join(sorted(tops))}")
        x0, y0, x1, y1 = top.rect
        xy = _num(o.get("position", [(x0 + x1) / 2, (y0 + y1) / 2]), f"{where}.position")[:2]
        pos = (xy[0], xy[1], top.height + half + 0.002)
    else:
        p = _num(_need(o, "position", where), f"{where}.position")
        pos = (p[0], p[1], p[2] if len(p) > 2 else half + 0.002)
    if "room" in o and o["room"] not in rooms:
        raise IdroError(f"world key {where}.room: unknown room {o['room']!r}")
    water = o.get("water")
    return Obj(ident, str(_need(o, "kind", where)), str(o.get("state", shape)), shape, pos, size,
               float(o.get("mass", 0.3)), bool(o.get("hot", False)),
               None if water is None else float(water),
               _num(o.get("color", [0.8, 0.2, 0.2]), f"{where}.color", 3))  # type: ignore[arg-type]
