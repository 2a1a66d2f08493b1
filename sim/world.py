"""World files: a shipped name (sim/worlds/NAME.yaml), a YAML file anywhere, or a mapping;
`base:` overrides merged by id; every value checked (sim/worldspec.py) into plain values.

The format is docs/houses.md; the layout checks (overlaps, doors on walls, reachability) are
sim/worldcheck.py's, run by `idro worlds validate`.
"""
from __future__ import annotations

import copy
import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import yaml

from engine.errors import IdroError
from engine.paths import is_world_path, rules_dir
from engine.yamlfile import load_yaml, parsed_once, plain_copy, read_yaml_file

if TYPE_CHECKING:
    from engine.robot import WorldFacts

WORLDS_DIR = Path(__file__).resolve().parent / "worlds"
MAX_WORLD_BYTES = 1 << 20  # a house is a few kilobytes; anything bigger is a mistake
_KEYED_LISTS = ("doors", "furniture", "places", "objects")
_KEYED_MAPS = ("rooms", "people", "synonyms")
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
    on: str = ""  # the furniture it stands on ("" on the floor, or placed by height)

    @property
    def half_height(self) -> float:
        return self.size[1] if self.shape == "cylinder" else self.size[-1]

    @property
    def radius(self) -> float:
        """Half its widest horizontal extent."""
        return max(self.size[:2]) if self.shape == "box" else self.size[0]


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
    synonyms: tuple[tuple[str, str], ...] = field(default=())  # the house's own words -> names
    description: str = ""

    @property
    def away(self) -> tuple[str, ...]:
        placed = {p.id for p in self.people}
        return tuple(pid for pid in self.household if pid not in placed)

    def place_rooms(self) -> dict[str, str]:
        """Each place, by id and by kind (the first of a kind), -> its room: the names said."""
        return {**{p.kind: p.room for p in reversed(self.places)}, **{p.id: p.room for p in self.places}}

    def room_at(self, x: float, y: float) -> str:
        for room in self.rooms:
            if room.contains(x, y):
                return room.name
        return "outside"


def facts(world: World) -> WorldFacts:
    """What the robot believes of a house before any action, from its file alone (no physics);
    SimRobot.world_facts says the same of the live sim."""
    from engine.robot import DoorFact, ObjectFact, WorldFacts

    return WorldFacts(
        tuple(r.name for r in world.rooms),
        tuple(ObjectFact(o.id, o.kind, o.state, o.shape, world.room_at(*o.position[:2]), o.mass, o.hot)
              for o in world.objects),
        tuple(DoorFact(d.id, d.rooms, d.open) for d in world.doors),
        {p.id: p.room for p in world.people}, world.room_at(*world.robot[:2]),
        {f.id: f.room for f in world.furniture}, world.place_rooms(), dict(world.synonyms))


def load(world: str | Path | Mapping[str, Any]) -> World:
    """A world by name (sim/worlds/NAME.yaml), by path (a .yaml file anywhere) or a mapping
    (optionally `base:` + overrides); any problem is one IdroError naming the key."""
    from sim.worldspec import build  # the value checks; they use this module's dataclasses

    raw, name = resolve(world)
    return build(raw, name)


def resolve(world: str | Path | Mapping[str, Any], here: Path | None = None) -> tuple[dict[str, Any], str]:
    """The merged raw data of a world (its `base:` chain applied) and its name."""
    return _resolve(world, here, depth=0), world_name(world)


def world_name(world: str | Path | Mapping[str, Any]) -> str:
    if isinstance(world, Mapping):
        base = world.get("base", "custom")
        return world_name(base) if isinstance(base, str | Path) else "custom"
    text = str(world)
    stem = Path(text).stem if is_path(text) else text
    return re.sub(r"[^A-Za-z0-9_-]", "_", stem)[:60] or "custom"


def is_path(ref: str | Path) -> bool:
    """A world reference that is a file path, not a shipped world's name."""
    return is_world_path(ref)


def shipped() -> tuple[str, ...]:
    return tuple(sorted(p.stem for p in WORLDS_DIR.glob("*.yaml")))


def world_file(ref: str | Path, here: Path | None = None) -> Path:
    """The file a world reference names: a shipped name, or a path (relative to `here`)."""
    if not is_path(ref):
        path = WORLDS_DIR / f"{ref}.yaml"
        if not path.is_file():
            raise IdroError(f"unknown world {str(ref)!r}; known worlds: {', '.join(shipped())} "
                            "(or give the path of a world file, e.g. ./my_house.yaml)")
        return path
    path = Path(ref).expanduser()
    if not path.is_absolute() and here is not None:
        path = here / path
    return path


def read_file(path: Path) -> dict[str, Any]:
    """One world file's own data (no `base:` applied): a YAML mapping."""
    if path.parent == WORLDS_DIR:  # shipped: parsed once per process
        try:
            data = plain_copy(parsed_once(path, path.read_bytes(), _parse_shipped, kind="world"))
        except yaml.YAMLError as exc:
            raise IdroError(f"not valid YAML ({exc})", where=str(path)) from None
    else:
        if not path.exists() and not path.is_symlink():
            raise IdroError(f"no world file {str(path)!r}; check the path, or name a shipped "
                            f"world: {', '.join(shipped())}")
        data = read_yaml_file(path, what="the world file", limit=MAX_WORLD_BYTES)
    if not isinstance(data, dict):
        raise IdroError("a world file must be a mapping of keys (rooms:, doors:, ...); "
                        "see docs/houses.md", where=str(path))
    return {("on" if k is True else k): v for k, v in data.items()}


def _parse_shipped(raw: bytes) -> Any:
    return load_yaml(raw.decode("utf-8"), "world")


def _resolve(world: str | Path | Mapping[str, Any], here: Path | None, depth: int) -> dict[str, Any]:
    if depth > 4:
        raise IdroError("world: the `base:` chain is too deep (a world that bases on itself?); "
                        "base a world on a shipped one or on a file without `base:`")
    if isinstance(world, Mapping):
        data, folder = copy.deepcopy(dict(world)), here
    elif isinstance(world, str | Path):
        path = world_file(world, here)
        data, folder = read_file(path), path.parent
    else:
        raise IdroError(f"world: expected a world name, a file path or a mapping, not "
                        f"{type(world).__name__}")
    base = data.pop("base", None)
    if base is None:
        return data
    if not isinstance(base, str) or not base.strip():
        raise IdroError(f"world key base: expected a world name or a file path, got {base!r}",
                        where=None if isinstance(world, Mapping) else str(world_file(world, here)))
    merged = _merge(_resolve(base.strip(), folder, depth + 1), data)
    if "description" not in data:  # a description says what this file is, not its base
        merged.pop("description", None)
    return merged


def _merge(base: dict[str, Any], over: dict[str, Any]) -> dict[str, Any]:
    out = copy.deepcopy(base)
    for key, value in over.items():
        if key in _KEYED_LISTS and isinstance(value, list) and isinstance(out.get(key, []), list):
            out[key] = _merge_keyed(out.get(key) or [], value)
        elif key in _KEYED_MAPS and isinstance(value, dict) and isinstance(out.get(key, {}), dict):
            merged = dict(out.get(key) or {})
            for k, v in value.items():
                if v is None or (isinstance(v, dict) and v.get("remove") is True):
                    merged.pop(k, None)
                elif isinstance(v, dict) and isinstance(merged.get(k), dict):
                    merged[k] = {**merged[k], **v}
                else:
                    merged[k] = v
            out[key] = merged
        else:
            out[key] = value  # the value checks say what is wrong with it
    return out


def _merge_keyed(base: list[Any], over: list[Any]) -> list[Any]:
    items: dict[Any, Any] = {}
    for n, item in enumerate([*base, *over]):
        entry = fix_on(item) if isinstance(item, dict) else item
        ident = entry.get("id") if isinstance(entry, dict) else None
        if not isinstance(ident, str):  # the value checks say what is wrong with it
            items[("#", n)] = entry
        elif entry.get("remove") is True:
            items.pop(ident, None)
        elif ident in items:
            updated = {**items[ident], **entry}
            if "position" in entry and "on" not in entry and "room" in entry:
                updated.pop("on", None)  # moved off its furniture onto the floor
            items[ident] = updated
        else:
            items[ident] = dict(entry)
    return list(items.values())


def fix_on(entry: Mapping[Any, Any]) -> dict[Any, Any]:
    """YAML 1.1 reads an unquoted `on:` key as True; give it back its name."""
    out = dict(entry)
    if True in out:
        out["on"] = out.pop(True)
    return out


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
