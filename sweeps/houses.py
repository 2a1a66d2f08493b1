"""Every task in any house (issue 24): a house's runs, judged by what the robot physically did.

A house is a world file (the format of sim/worlds/default.yaml) or a shipped world's name. Its
runs are every task category of sweeps/houses.yaml x every fitting object, door, room and
person of that house x a few of its people as the speaker (each in their room) x two times, in
one plain template per category: the house is what is measured, not the words. Each run is one
Session over a SimRobot in that house, the household answering truthfully (sweeps/heldout.py
OracleUser, with words made from the house), judged from the sim's ground truth before and after
(sweeps/heldout.py judge: who was handed what, each door's final state, the room vacuumed, the
person guided and where), never from the run's own outcome.
"""
from __future__ import annotations

import copy
import random
from collections import Counter
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from engine.errors import IdroError
from sim import world as world_mod

from . import heldout
from .results import Ran, Result, ResultsFile, Tally
from .runner import EachRecord, Runner, local_workers

GRID_FILE = Path(__file__).resolve().parent / "houses.yaml"
SWEEP = "houses"
# what counts toward the target: a verified success (asked or not), or an explained refusal
OK = frozenset({"success", "asked_right", "refused_ok", "refused"})
TARGET_OK = 0.9
TARGET_SPEED = 20.0  # x real time


@dataclass(frozen=True)
class House:
    """A house to measure: its name, the world as data (what a scenario's `world:` takes), and
    the household's words for its things (what the oracle answers with)."""
    name: str
    world: Mapping[str, Any]
    words: Mapping[str, Any]
    spec: world_mod.World = field(compare=False)


def _spaced(ident: str) -> str:
    return ident.replace("_", " ")


def load_house(where: str | Path) -> House:
    """A world file's path, or a shipped world's name; checked by sim/world.py."""
    path = Path(where)
    if path.suffix in (".yaml", ".yml") or path.exists():
        if not path.is_file():
            raise IdroError(f"no world file {str(path)!r}; give a YAML world file or a shipped world's name")
        try:
            data = yaml.safe_load(path.read_text(encoding="utf-8"))
        except yaml.YAMLError as exc:
            raise IdroError(f"{path}: not valid YAML ({exc})") from None
        if not isinstance(data, dict):
            raise IdroError(f"{path}: a world file must be a mapping of keys")
        name = path.stem
    else:
        data, name = {"base": str(where)}, str(where)
    try:
        spec = world_mod.load(data)
    except IdroError as exc:
        raise IdroError(f"{where}: {exc}") from None
    return House(name, data, house_words(spec), spec)


def house_words(spec: world_mod.World) -> dict[str, Any]:
    """The oracle's words for this house: the household's own (bench/heldout/household.yaml)
    where it has them, else the thing's id as words."""
    base = heldout.household()["words"]

    def table(key: str, ids: Sequence[str]) -> dict[str, list[str]]:
        known = base.get(key, {})
        return {i: list(known.get(i) or [_spaced(i)]) for i in dict.fromkeys(ids)}

    return {"objects": table("objects", [o.kind for o in spec.objects]),
            "rooms": table("rooms", [r.name for r in spec.rooms]),
            "doors": {d.id: [_spaced(d.id)] for d in spec.doors},
            "people": {**base["people"], **table("people", [p.id for p in spec.people])},
            "effects": base["effects"]}


# ---- the runs ------------------------------------------------------------------------------------


def load_grid(path: Path = GRID_FILE) -> dict[str, Any]:
    return yaml.safe_load(path.read_text(encoding="utf-8"))


def _door_words(door: world_mod.Door) -> str:
    """A door as the household says it: by its id, which a house names after its room or its
    own word ("the bathroom door", "the pantry door")."""
    return f"the {_spaced(door.id)} door"


def items(spec: world_mod.World, grid: Mapping[str, Any]) -> dict[str, list[dict[str, str]]]:
    """What each `over:` of the grid ranges over in this house, one slot mapping each."""
    lift = float(grid["lift_kg"])
    kinds = list(dict.fromkeys(o.kind for o in spec.objects if o.mass <= lift))
    people_room = {p.id: p.room for p in spec.people}
    return {
        "objects": [{"obj": k} for k in kinds],
        "pushables": [{"obj": k} for k in dict.fromkeys(o.kind for o in spec.objects)],
        "doors": [{"door": d.id} for d in spec.doors if d.open and not d.stuck],
        "closed_doors": [{"door": d.id} for d in spec.doors if not d.stuck],
        "rooms": [{"room": r.name} for r in spec.rooms],
        "people": [{"person": p} for p in people_room],
        "people_rooms": [{"person": p, "room": r.name} for p in people_room for r in spec.rooms
                         if r.name != people_room[p]],
    }


def _text(house: House, grid: Mapping[str, Any], cat: Mapping[str, Any], slots: Mapping[str, str],
          speaker: str) -> str:
    words = house.words
    fill = {"the_obj": f"the {words['objects'][slots['obj']][0]}" if "obj" in slots else "",
            "room": _spaced(slots.get("room", "")),
            "person": grid["persons"].get(slots.get("person", ""), _spaced(slots.get("person", ""))),
            "door": ""}
    if "door" in slots:
        door = next(d for d in house.spec.doors if d.id == slots["door"])
        fill["door"] = _door_words(door)
    template = cat["me"] if cat.get("me") and slots.get("person") == speaker else cat["template"]
    return template.format(**fill)


def _expect(effect: str, slots: Mapping[str, str]) -> dict[str, str]:
    e = {"effect": effect}
    if "obj" in slots:
        e["object"] = slots["obj"]
    if effect == "handed":
        e["to"] = "me"
    for key in ("door", "room", "person"):
        if key in slots:
            e[key] = slots[key]
    return e


def commands(house: House, grid: Mapping[str, Any] | None = None) -> list[heldout.Command]:
    """Every run of the house: category x item x speaker x time, in a fixed order."""
    grid = grid or load_grid()
    spec = house.spec
    speakers = sorted(p.id for p in spec.people)[: int(grid["speakers"])]
    rooms = {p.id: p.room for p in spec.people}
    by_over = items(spec, grid)
    out: list[heldout.Command] = []
    for name, cat in grid["categories"].items():
        for slots in by_over[cat["over"]]:
            for speaker in speakers:
                if cat["effect"] == "found" and slots.get("person") == speaker:
                    continue  # nobody asks where they are themselves
                for time in grid["times"]:
                    closed = (slots["door"],) if cat["over"] == "closed_doors" else ()
                    ident = "-".join([name, *slots.values(), speaker, time.replace(":", "")])
                    out.append(heldout.Command(ident, speaker, rooms[speaker], time,
                                               _text(house, grid, cat, slots, speaker),
                                               _expect(cat["effect"], slots), closed, len(out)))
    return out


def category_of(cmd: heldout.Command) -> str:
    return cmd.id.split("-", 1)[0]


def sample(cmds: Sequence[heldout.Command], seed: int, limit: int) -> list[heldout.Command]:
    """`limit` runs (0: all), an equal share per category, drawn with `seed`, interleaved."""
    if not limit or limit >= len(cmds):
        return list(cmds)
    rng = random.Random(seed)
    groups: dict[str, list[heldout.Command]] = {}
    for c in cmds:
        groups.setdefault(category_of(c), []).append(c)
    for g in groups.values():
        rng.shuffle(g)
    out: list[heldout.Command] = []
    depth = 0
    while len(out) < limit:
        for g in groups.values():
            if depth < len(g) and len(out) < limit:
                out.append(g[depth])
        depth += 1
    return out


def scenario_for(house: House, cmd: heldout.Command) -> dict[str, Any]:
    """The run as scenario data: the house as its file has it, `cmd.closed_doors` shut."""
    world = copy.deepcopy(dict(house.world))
    if cmd.closed_doors:
        doors = world.setdefault("doors", [])
        listed = {d.get("id") for d in doors if isinstance(d, dict)}
        for d in doors:
            if isinstance(d, dict) and d.get("id") in cmd.closed_doors:
                d["open"] = False
        doors.extend({"id": d, "open": False} for d in cmd.closed_doors if d not in listed)
    return {"name": f"{SWEEP}-{house.name}-{cmd.id}", "user": cmd.speaker,
            "context": {"location": cmd.room, "time": cmd.time, "noise": "calm"},
            "world": world, "turns": [{"say": cmd.text}]}


# ---- running ------------------------------------------------------------------------------------


@dataclass(frozen=True)
class HouseJob:
    """One run of a house as a sweep job (runner.py)."""
    cmd: heldout.Command
    house: House
    seed: int = 1
    timeout_s: float = 90.0
    sweep: str = SWEEP
    fresh_cases: bool = True

    @property
    def key(self) -> str:
        return f"{SWEEP}-{self.house.name}/{self.cmd.id}"

    @property
    def index(self) -> int:
        return self.cmd.index

    @property
    def scenario(self) -> str:
        return f"{self.house.name}/{self.cmd.id}"

    @property
    def group(self) -> str:
        return f"{self.house.name}/{category_of(self.cmd)}"

    def run(self, robot: Any, cases_dir: Path, tally: Tally) -> Ran:
        rec = heldout.run_one(robot, self.cmd, cases_dir, self.timeout_s, on_event=tally,
                              scenario_data=scenario_for(self.house, self.cmd),
                              house={"words": self.house.words})
        return Ran(rec.verdict, rec.outcome, rec.why or rec.reason, timed_out=rec.verdict == "hang",
                   stuck=rec.verdict == "hang" and "stuck: True" in rec.why, detail=rec.to_json())


@dataclass
class Row:
    """One judged run: its house and category, the held-out record, and its times."""
    house: str
    category: str
    record: heldout.Record
    sim_s: float = 0.0
    wall_s: float = 0.0

    @property
    def verdict(self) -> str:
        return self.record.verdict


def row_of(job: HouseJob, result: Result) -> Row:
    rec = (heldout.Record.from_json(result.detail) if result.detail.get("cmd")
           else heldout.Record(job.cmd, "exception", why=result.reason, error=result.reason or "lost"))
    return Row(job.house.name, category_of(job.cmd), rec, float(result.timings.get("sim_s", 0.0)),
               float(result.timings.get("wall_s", 0.0)))


def jobs_for(houses: Sequence[House], seed: int = 1, limit: int = 0,
             timeout_s: float = 90.0) -> list[HouseJob]:
    """Each house's runs (`limit` per house, a seeded share per category; 0: all)."""
    return [HouseJob(c, h, seed, timeout_s) for h in houses
            for c in sample(commands(h), seed, limit)]


def campaign(jobs: Sequence[HouseJob], *, workers: int | None = None, scheduler: str | None = None,
             out: Path | None = None, progress: Callable[[Row], None] | None = None) -> list[Row]:
    workers = max(0, min(local_workers() if workers is None else workers, len(jobs) or 1))
    with Runner(scheduler=scheduler, workers=workers) as runner:
        done = runner.run(jobs, ResultsFile(out), EachRecord(progress, row_of, HouseJob))
    by_key = {j.key: j for j in jobs}
    return [row_of(by_key[r.key], r) for r in done]


# ---- the report ---------------------------------------------------------------------------------

COLUMNS = ("runs", "verified", "refused", "wrong", "failed", "questions", "tracebacks", "hangs")


def tally(rows: Sequence[Row]) -> dict[str, Any]:
    c = Counter(r.verdict for r in rows)
    n = len(rows)
    sim, wall = sum(r.sim_s for r in rows), sum(r.wall_s for r in rows)
    return {"runs": n, "verified": c["success"] + c["asked_right"],
            "refused": c["refused_ok"] + c["refused"], "wrong": c["wrong"], "failed": c["failed"],
            "questions": sum(len(r.record.questions) for r in rows),
            "tracebacks": c["exception"], "hangs": c["hang"],
            "ok_rate": sum(c[v] for v in OK) / max(1, n),
            "speed": sim / wall if wall > 0 else 0.0}


def met(rows: Sequence[Row]) -> bool:
    """The targets, per house: >= 90% verified or explained refusal, no traceback, no hang,
    and the sim at 20x real time or better."""
    houses: dict[str, list[Row]] = {}
    for r in rows:
        houses.setdefault(r.house, []).append(r)
    return all(t["ok_rate"] >= TARGET_OK and not t["tracebacks"] and not t["hangs"]
               and t["speed"] >= TARGET_SPEED for t in map(tally, houses.values()))


def table(rows: Sequence[Row], key: Callable[[Row], str], title: str) -> str:
    groups: dict[str, list[Row]] = {}
    for r in rows:
        groups.setdefault(key(r), []).append(r)
    width = max([len(title), 5] + [len(k) for k in groups]) + 1

    def line(name: str, rs: Sequence[Row]) -> str:
        t = tally(rs)
        cells = [f"{t[c]:>{max(len(c), 6)}}" for c in COLUMNS]
        cells += [f"{100 * t['ok_rate']:>6.1f}", f"{t['speed']:>5.1f}x"]
        return f"| {name:<{width}}| " + " | ".join(cells) + " |"

    cols = (*COLUMNS, "ok %", "speed")
    head = f"| {title:<{width}}| " + " | ".join(f"{h:>{max(len(h), 6)}}" for h in cols) + " |"
    sep = "|" + "|".join("-" * n for n in [width + 1] + [max(len(h), 6) + 2 for h in cols]) + "|"
    return "\n".join([head, sep] + [line(k, groups[k]) for k in sorted(groups)]
                     + [line("total", rows)])


def report(rows: Sequence[Row], wall_s: float, workers: int) -> str:
    lines = [f"Houses: {len(rows)} runs, {workers} workers, {wall_s:.0f} s wall", "",
             table(rows, lambda r: r.house, "house"), "",
             table(rows, lambda r: f"{r.house}/{r.category}", "house/category")]
    records = [r.record for r in rows]
    for title, verdicts in (("Wrong actions", ("wrong",)), ("Failures", ("failed", "exception", "hang")),
                            ("Refusals", ("refused",))):
        g = heldout.grouped(records, verdicts)
        if g:
            lines += ["", f"{title}:"] + g
    lines += ["", f"Targets (per house: >= {TARGET_OK:.0%} verified or explained refusal, 0 tracebacks, "
              f"0 hangs, sim >= {TARGET_SPEED:.0f}x real time): {'met' if met(rows) else 'NOT met'}"]
    return "\n".join(lines)
