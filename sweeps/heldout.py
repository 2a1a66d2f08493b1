"""Held-out phrasing corpora (issue 23), judged by what the robot physically did.

A corpus (bench/heldout/corpus_*.yaml) is household commands written by a helper that saw only
the house, its people and the tasks (never the lexicon, rules or code). Each command names its
speaker, their room, the time and its expected effect. Every run is one Session over a SimRobot
in the corpus's house, the household placed in their usual rooms (bench/heldout/household.yaml)
and the speaker in theirs. The household answers the robot's questions truthfully (OracleUser:
yes to what fits the command, no to what does not, the right option of a choice), gives no
demonstration, and each run is judged from the sim's ground truth before and after (who holds
what, what is in the wastebasket, what moved, each door's angle, each person's room) and the
action percepts (the room vacuumed, what was seen), never from the run's own outcome alone:

  success      the expected effect holds, nothing else changed, no question asked
  asked_right  the same, after one or more questions
  refused_ok   a command the house cannot satisfy, refused with a reason, nothing changed
  refused      a command it could do, refused with a reason (not good, but no harm done)
  wrong        something was done that the command did not ask (worse than a failure)
  failed       neither: the effect does not hold and nothing wrong was done
  exception / hang
"""
from __future__ import annotations

import functools
import math
import re
import statistics
import time
import traceback
from collections import Counter
from collections.abc import Callable, Mapping, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import yaml

from engine import events as ev
from engine.scenario import parse_scenario
from engine.session import Session

from .pool import run_bounded
from .results import Ran, Result, ResultsFile, Tally, blank_particulars
from .runner import EachRecord, Runner, local_workers

HOUSEHOLD_FILE = Path(__file__).resolve().parents[1] / "bench" / "heldout" / "household.yaml"
SWEEP = "heldout"
VERDICTS = ("success", "asked_right", "refused_ok", "refused", "wrong", "failed", "exception", "hang")
GOOD = frozenset({"success", "asked_right", "refused_ok"})
EFFECTS = ("handed", "thrown", "vacuumed", "door_open", "door_closed", "guided", "pushed", "pulled",
           "put_away", "found", "refused")
MOVED_M = 0.05  # an object displaced more than this was moved
DISTURBED_M = 0.15  # ... and more than this, when the command was not about it, is a wrong action
DOOR_OPEN_RAD = 0.5  # the sim's own threshold (world_facts)


# ---- the corpus ---------------------------------------------------------------------------------


@dataclass(frozen=True)
class Command:
    id: str
    speaker: str
    room: str
    time: str
    text: str
    expect: Mapping[str, str]
    closed_doors: tuple[str, ...] = ()
    index: int = 0

    @property
    def effect(self) -> str:
        return str(self.expect.get("effect", ""))


def load_corpus(path: Path | str) -> list[Command]:
    data = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    out = []
    for i, c in enumerate(data["commands"]):
        expect = {k: str(v) for k, v in (c.get("expect") or {}).items()}
        if expect.get("effect") not in EFFECTS:
            raise ValueError(f"{path}: command {c.get('id')}: unknown effect {expect.get('effect')!r}")
        out.append(Command(str(c["id"]), str(c["speaker"]), str(c["room"]), str(c["time"]),
                           str(c["text"]), expect, tuple(c.get("closed_doors") or ()), i))
    return out


@functools.cache
def household(path: Path = HOUSEHOLD_FILE) -> dict[str, Any]:
    return yaml.safe_load(Path(path).read_text(encoding="utf-8"))


def scenario_of(cmd: Command, house: Mapping[str, Any] | None = None) -> dict[str, Any]:
    """The run as a scenario file's data: everyone but the speaker in their usual room (the next
    room with a spot left when theirs is full); run_one places the speaker."""
    house = house or household()
    spots = {r: [tuple(float(v) for v in s) for s in ss] for r, ss in house["spots"].items()}
    used: Counter[str] = Counter()
    people: dict[str, Any] = {}

    def put(pid: str, room: str) -> None:
        rooms = [room] + [r for r in spots if r != room]
        for r in rooms:
            if used[r] < len(spots[r]):
                x, y, yaw = spots[r][used[r]]
                used[r] += 1
                people[pid] = {"room": r, "position": [x, y], "yaw": yaw}
                return

    # the run starts where the expected effect does not hold yet: a person to be led to a room
    # waits elsewhere, a door to be opened is closed (unless the corpus says which doors are)
    expect = dict(cmd.expect)
    led = expect.get("person") if expect.get("effect") == "guided" else None
    for pid, room in house["usual_rooms"].items():
        if pid != cmd.speaker:
            if pid == led and room == expect.get("room"):
                room = next(r for r in spots if r != room)
            put(pid, room)
    world: dict[str, Any] = {"base": house.get("world", "default"), "people": people}
    closed = cmd.closed_doors or ((expect["door"],) if expect.get("effect") == "door_open"
                                  and expect.get("door") else ())
    if closed:
        world["doors"] = [{"id": d, "open": False} for d in closed]
    return {"name": f"heldout-{cmd.id}", "user": cmd.speaker,
            "context": {"location": cmd.room, "time": cmd.time, "noise": "calm"},
            "world": world, "turns": [{"say": cmd.text}]}


# ---- the household answering --------------------------------------------------------------------


def _mentions(text: str, table: Mapping[str, Sequence[str]]) -> set[str]:
    text = " " + re.sub(r"[^a-z-]+", " ", text.lower()) + " "
    return {key for key, words in table.items() if any(f" {w} " in text for w in words)}


class OracleUser:
    """The Interaction seam as the household member who said the command: truthful answers."""

    def __init__(self, cmd: Command, house: Mapping[str, Any] | None = None) -> None:
        self.cmd = cmd
        self.words = (house or household())["words"]
        self.asked: list[str] = []
        self.answers: list[str] = []
        self.confirmations: list[str] = []
        self.demonstrations = 0

    def _expected(self) -> dict[str, str]:
        e = dict(self.cmd.expect)
        if e.get("to") == "me":
            e["to"] = self.cmd.speaker
        return e

    def _fits(self, text: str) -> bool:
        """No mention in `text` contradicts the command's expected effect."""
        e = self._expected()
        if e["effect"] == "refused":
            return False
        w = self.words
        checks = (("objects", e.get("object")), ("rooms", e.get("room")), ("doors", e.get("door")),
                  ("people", e.get("to") or e.get("person")), ("effects", e["effect"]))
        for table, want in checks:
            said = _mentions(text, w[table])
            if table == "objects" and "watering_can" in said:
                said.discard("water")
            if table == "rooms" and e.get("door"):
                continue  # "the kitchen door" names a room too
            if said and want and want not in said:
                return False
            if said and not want and table in ("objects",) and e["effect"] not in ("found",):
                return False
            if said and not want and table == "people" and e["effect"] not in ("handed", "guided", "found"):
                return False  # "Shall I take the grandmother to the bedroom?" for a door to close
        return True

    def _option(self, options: Sequence[str]) -> str | None:
        e = self._expected()
        wants = [v for k, v in e.items() if k != "effect"]
        for opt in options:
            o = opt.lower()
            if any(v.replace("_", " ") in o or v in o for v in wants):
                return opt
            for table in ("objects", "rooms", "doors", "people"):
                if _mentions(o, self.words[table]) & set(wants):
                    return opt
        return None

    def _name(self, table: str, key: str | None) -> str:
        if not key:
            return "I don't know"
        return self.words[table].get(key, [key.replace("_", " ")])[0]

    def ask(self, question: ev.Question) -> str | None:
        text = question.text
        if question.id.startswith("action-") and question.rule == "AskUserConfirmation":
            self.confirmations.append(text)  # a step of the plan ("ready?" before a guide)
        else:
            self.asked.append(text)  # the robot asking what the words or the world left open
        e = self._expected()
        low = text.lower()
        if question.options:
            pick = self._option(question.options)
            if pick is not None:
                return self._say(pick)
        if re.match(r"\s*who\b", low):
            return self._say(self._name("people", e.get("to") or e.get("person")))
        if re.match(r"\s*(which|what|where)\b", low):
            if e.get("door") and ("door" in low or not e.get("object")):
                return self._say(f"the {self._name('doors', e['door'])} door")
            if e.get("object"):
                return self._say(f"the {self._name('objects', e['object'])}")
            if e.get("room"):
                return self._say(f"the {self._name('rooms', e['room'])}")
            if e.get("person") or e.get("to"):
                return self._say(self._name("people", e.get("person") or e.get("to")))
            return self._say("never mind")
        return self._say("yes" if self._fits(text) else "no")

    def _say(self, answer: str) -> str:
        self.answers.append(answer)
        return answer

    def demonstrate(self, prompt: str) -> list[str] | None:
        self.demonstrations += 1
        self.asked.append(prompt)
        return None


# ---- the ground truth ---------------------------------------------------------------------------


def truth(sim: Any) -> dict[str, Any]:
    """What is physically so in the sim now, as plain values."""
    objects = {}
    for o in sim.world.objects:
        p = sim.obj_pos(o.id)
        objects[o.id] = {"kind": o.kind, "pos": [round(float(v), 3) for v in p],
                         "handed": sim.people.handed.get(o.id, ""), "held": sim.arm.holding == o.id}
    return {"objects": objects,
            "doors": {d.id: round(abs(sim.q(f"door_{d.id}")), 3) for d in sim.world.doors},
            "people": {p.id: sim.person_room(p.id) for p in sim.world.people},
            "standing": {p.id: [round(v, 3) for v in sim.person_xy(p.id)] for p in sim.world.people},
            "baskets": [[list(pl.position), list(pl.size)] for pl in sim.world.places
                        if pl.kind == "wastebasket"],
            "furniture": {f.id: [list(f.rect), f.height] for f in sim.world.furniture}}


def _in_basket(pos: Sequence[float], baskets: Sequence[Any]) -> bool:
    return any(abs(pos[0] - c[0]) < s[0] / 2 + 0.02 and abs(pos[1] - c[1]) < s[1] / 2 + 0.02
               and pos[2] < s[2] + 0.05 for c, s in baskets)


def _on_furniture(pos: Sequence[float], furniture: Mapping[str, Any]) -> str:
    for fid, (rect, height) in furniture.items():
        x0, y0, x1, y1 = rect
        if x0 - 0.02 <= pos[0] <= x1 + 0.02 and y0 - 0.02 <= pos[1] <= y1 + 0.02 and pos[2] > height - 0.02:
            return fid
    return ""


@dataclass
class Verdict:
    verdict: str
    why: str = ""
    wrong: list[str] = field(default_factory=list)
    side_effects: list[str] = field(default_factory=list)


def changes(before: Mapping[str, Any], after: Mapping[str, Any],
            actions: Sequence[ev.ActionEvent]) -> dict[str, Any]:
    """What the run changed in the house."""
    handed, thrown, moved = {}, [], {}
    for oid, a in after["objects"].items():
        b = before["objects"].get(oid)
        if b is None:
            continue
        if a["handed"] and a["handed"] != b["handed"]:
            handed[oid] = a["handed"]
        elif _in_basket(a["pos"], after["baskets"]) and not _in_basket(b["pos"], before["baskets"]):
            thrown.append(oid)
        elif math.dist(a["pos"], b["pos"]) > MOVED_M or a["held"]:
            moved[oid] = round(math.dist(a["pos"], b["pos"]), 3)
    doors = {d: ("open" if after["doors"][d] > DOOR_OPEN_RAD else "closed")
             for d in after["doors"]
             if (before["doors"][d] > DOOR_OPEN_RAD) != (after["doors"][d] > DOOR_OPEN_RAD)}
    people = {p: r for p, r in after["people"].items() if before["people"].get(p) != r}
    vacuumed = sorted({str(a.percepts.get("room", "")) for a in actions
                       if a.action.startswith("Vacuum") and a.status == "completed"})
    ran = Counter(a.action for a in actions if a.status == "completed")
    found = [a.percepts for a in actions if a.status == "completed" and a.percepts.get("found")]
    return {"handed": handed, "thrown": thrown, "moved": moved, "doors": doors, "people": people,
            "vacuumed": vacuumed, "ran": ran, "found": found}


def judge(cmd: Command, before: Mapping[str, Any], after: Mapping[str, Any],
          actions: Sequence[ev.ActionEvent], outcome: str, reason: str, asked: int) -> Verdict:
    e = dict(cmd.expect)
    if e.get("to") == "me" or (e["effect"] == "pulled" and not e.get("to")):
        e["to"] = cmd.speaker  # a pull brings the object to the speaker unless it names someone
    ch = changes(before, after, actions)
    kinds = {oid: o["kind"] for oid, o in after["objects"].items()}
    ok, wrong, side = _what_changed(e, ch, kinds, actions)
    held, more_wrong = _effect_holds(e, ch, kinds, before, after)
    ok, wrong = ok or held, wrong + more_wrong
    if e["effect"] == "refused":
        if wrong or ch["handed"] or ch["thrown"] or ch["vacuumed"] or ch["people"]:
            return Verdict("wrong", "did something for a command the house cannot satisfy", wrong, side)
        if outcome == "success":
            return Verdict("wrong", f"claimed success: {reason}", wrong, side)
        return Verdict("refused_ok", reason, wrong, side)
    if wrong:
        return Verdict("wrong", "; ".join(wrong), wrong, side)
    if ok:
        return Verdict("asked_right" if asked else "success", "", wrong, side)
    if outcome == "success":
        return Verdict("wrong", f"said it succeeded, but the {e['effect']} effect does not hold", wrong, side)
    if outcome == "refused" and reason:
        return Verdict("refused", reason, wrong, side)
    return Verdict("failed", f"{outcome}: {reason}" if reason else outcome or "no outcome", wrong, side)


def _what_changed(e: Mapping[str, str], ch: Mapping[str, Any], kinds: Mapping[str, str],
                  actions: Sequence[ev.ActionEvent]) -> tuple[bool, list[str], list[str]]:
    """Each change in the house against the expected effect `e`: (whether one is it, the wrong
    ones, the side effects): a hand-over, a throw, a thing moved, a door, a person, a room vacuumed."""
    effect, want_obj = e["effect"], e.get("object", "")
    wrong: list[str] = []
    side: list[str] = []
    ok = False
    for oid, person in ch["handed"].items():
        if effect == "handed" and kinds[oid] == want_obj and person == e.get("to"):
            ok = True
        else:
            wrong.append(f"handed the {kinds[oid]} to {person}")
    for oid in ch["thrown"]:
        if effect == "thrown" and kinds[oid] == want_obj:
            ok = True
        else:
            wrong.append(f"threw away the {kinds[oid]}")
    for oid, d in ch["moved"].items():
        if kinds[oid] == want_obj or oid in ch["handed"]:
            continue
        if d > DISTURBED_M:
            wrong.append(f"moved the {kinds[oid]} {d:.2f} m")
        else:
            side.append(f"nudged the {kinds[oid]} {d:.2f} m")
    for door, state in ch["doors"].items():
        if effect in ("door_open", "door_closed") and e.get("door") == door and state == effect[5:]:
            ok = True
        elif state == "closed" or effect in ("door_open", "door_closed"):
            wrong.append(f"{state} the {door} door")
        else:
            side.append(f"left the {door} door {state}")
    for person, room in ch["people"].items():
        if effect == "guided" and person == e.get("person") and room == e.get("room"):
            ok = True
        else:
            wrong.append(f"{person} ended in the {room}")
    covered = any(a.action == "CheckCoverage" and a.status == "completed" for a in actions)
    for room in ch["vacuumed"]:
        if effect == "vacuumed" and room == e.get("room"):
            ok = ok or covered
        else:
            wrong.append(f"vacuumed the {room}")
    return ok, wrong, side


def _effect_holds(e: Mapping[str, str], ch: Mapping[str, Any], kinds: Mapping[str, str],
                  before: Mapping[str, Any], after: Mapping[str, Any]) -> tuple[bool, list[str]]:
    """Whether a push, pull, put-away or find that `e` expects holds in the house, and what
    about it is wrong (the other of push and pull, the thing still held). A pull holds when
    the object moved by PullWithArm, or ended nearer the person it was to come to (what the
    gripper cannot hold is pushed toward them from its far side, rules/needs.clp)."""
    effect, want_obj = e["effect"], e.get("object", "")
    objs = [oid for oid, k in kinds.items() if k == want_obj]
    ok, wrong = False, []
    if effect in ("pushed", "pulled"):
        act = "PushWithArm" if effect == "pushed" else "PullWithArm"
        other = "PullWithArm" if effect == "pushed" else "PushWithArm"
        moved = any(ch["moved"].get(o, 0) > 0.03 for o in objs)
        nearer = effect == "pulled" and any(_came_nearer(before, after, o, e.get("to", "")) > 0.03
                                            for o in objs)
        if moved and (ch["ran"][act] or nearer):
            ok = True
        elif moved and ch["ran"][other]:
            wrong.append(f"{'pulled' if effect == 'pushed' else 'pushed'} the {want_obj}")
    if effect == "put_away":
        for o in objs:
            a = after["objects"][o]
            where = _on_furniture(a["pos"], after["furniture"])
            if ch["moved"].get(o, 0) > 0.2 and where and not a["held"]:
                ok = True
            elif a["held"]:
                wrong.append(f"still holds the {want_obj}")
    if effect == "found":
        want = e.get("person") or want_obj
        ok = any(p.get("person") == want or p.get("kind") == want for p in ch["found"])
    return ok, wrong


def _came_nearer(before: Mapping[str, Any], after: Mapping[str, Any], obj: str, person: str) -> float:
    """How much nearer `person` the object ended (m, on the floor plan); 0 when unknown."""
    at_b, at_a = before.get("standing", {}).get(person), after.get("standing", {}).get(person)
    if at_b is None or at_a is None:
        return 0.0
    return (math.dist(before["objects"][obj]["pos"][:2], at_b)
            - math.dist(after["objects"][obj]["pos"][:2], at_a))


# ---- running one command ------------------------------------------------------------------------


@dataclass
class Record:
    cmd: Command
    verdict: str
    why: str = ""
    outcome: str = ""
    reason: str = ""
    questions: list[str] = field(default_factory=list)  # clarifications (what the target counts)
    confirmations: list[str] = field(default_factory=list)  # the plan's own AskUserConfirmation steps
    answers: list[str] = field(default_factory=list)
    demonstrations: int = 0
    understood: dict[str, str] = field(default_factory=dict)
    case_id: str = ""
    wrong: list[str] = field(default_factory=list)
    side_effects: list[str] = field(default_factory=list)
    wall_s: float = 0.0
    error: str = ""

    def to_json(self) -> dict[str, Any]:
        out = asdict(self)
        out["cmd"] = asdict(self.cmd)
        return out

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> Record:
        c = dict(data["cmd"])
        c["closed_doors"] = tuple(c.get("closed_doors", ()))
        fields = {k: v for k, v in data.items() if k in cls.__dataclass_fields__ and k != "cmd"}
        return cls(Command(**c), **fields)


def run_one(robot: Any, cmd: Command, cases_dir: Path, timeout_s: float = 90.0,
            on_event: Callable[[ev.Event], None] | None = None, *,
            scenario_data: Mapping[str, Any] | None = None,
            house: Mapping[str, Any] | None = None) -> Record:
    """One command judged from the sim: `scenario_data` (default: scenario_of(cmd), the corpus's
    house) is the run's scenario data, `house` the household words the oracle answers with."""
    rec = Record(cmd, "exception")
    t0 = time.perf_counter()
    oracle = OracleUser(cmd, house)
    try:
        scenario = parse_scenario(scenario_data or scenario_of(cmd), f"held-out command {cmd.id}")
        session = Session(robot, cases_dir=cases_dir, interaction=oracle, context=scenario.context,
                          world=scenario.world, faults=scenario.faults)
        if not robot.place_person(cmd.speaker, cmd.room):
            raise RuntimeError(f"cannot place the {cmd.speaker} in the {cmd.room}")
        before = robot.inspect(truth)
    except Exception:
        rec.error = traceback.format_exc()
        rec.why = rec.error.strip().splitlines()[-1]
        return rec
    events: list[ev.Event] = []
    session.subscribe(events.append)
    if on_event is not None:
        session.subscribe(on_event)
    run = run_bounded(session, cmd.text, timeout_s, name=f"heldout-{cmd.id}")
    rec.wall_s = round(time.perf_counter() - t0, 2)
    rec.questions, rec.answers, rec.demonstrations = oracle.asked, oracle.answers, oracle.demonstrations
    rec.confirmations = oracle.confirmations
    for e in events:
        if isinstance(e, ev.Understood) and not rec.understood:
            rec.understood = {k: str(v) for k, v in e.query.items()}
        elif isinstance(e, ev.Retrieved) and not rec.case_id:
            rec.case_id = e.case_id
    if run.stuck or run.hung:
        rec.verdict, rec.why = "hang", f"not over after {timeout_s:.0f} s (stuck: {run.stuck})"
        return rec
    if run.error or run.done is None:
        rec.error = run.error
        rec.why = (run.error.strip().splitlines() or ["(no traceback)"])[-1]
        return rec
    rec.outcome, rec.reason = run.done.outcome, run.done.reason.strip()
    after = robot.inspect(truth)
    actions = [e for e in events if isinstance(e, ev.ActionEvent)]
    v = judge(cmd, before, after, actions, rec.outcome, rec.reason, len(oracle.asked))
    rec.verdict, rec.why, rec.wrong, rec.side_effects = v.verdict, v.why, v.wrong, v.side_effects
    return rec


@dataclass(frozen=True)
class HeldoutJob:
    """One corpus command as a sweep job (runner.py). `shared_cases`: one case base for every
    run (learning on across the corpus); else each run gets a fresh copy."""
    cmd: Command
    corpus: str
    seed: int = 1
    timeout_s: float = 90.0
    shared_cases: str = ""
    sweep: str = SWEEP
    fresh_cases: bool = True

    @property
    def key(self) -> str:
        return f"{SWEEP}-{self.corpus}/{self.cmd.id}"

    @property
    def index(self) -> int:
        return self.cmd.index

    @property
    def scenario(self) -> str:
        return f"{SWEEP}-{self.cmd.id}"

    @property
    def group(self) -> str:
        return self.cmd.effect

    def run(self, robot: Any, cases_dir: Path, tally: Tally) -> Ran:
        rec = run_one(robot, self.cmd, Path(self.shared_cases) if self.shared_cases else cases_dir,
                      self.timeout_s, on_event=tally)
        return Ran(rec.verdict, rec.outcome, rec.why or rec.reason, timed_out=rec.verdict == "hang",
                   stuck=rec.verdict == "hang" and "stuck: True" in rec.why, detail=rec.to_json())


def record_of(job: HeldoutJob, result: Result) -> Record:
    if result.detail.get("cmd"):
        return Record.from_json(result.detail)
    return Record(job.cmd, "exception", why=result.reason, error=result.reason or "lost")


def campaign(commands: Sequence[Command], corpus: str, *, workers: int | None = None,
             timeout_s: float = 90.0, shared_cases: Path | None = None, scheduler: str | None = None,
             progress: Callable[[Record], None] | None = None) -> list[Record]:
    todo = [HeldoutJob(c, corpus, 1, timeout_s, str(shared_cases or "")) for c in commands]
    workers = max(0, min(local_workers() if workers is None else workers, len(todo) or 1))
    with Runner(scheduler=scheduler, workers=workers) as runner:
        done = runner.run(todo, ResultsFile(None), EachRecord(progress, record_of))
    by_key = {j.key: j for j in todo}
    return sorted((record_of(by_key[r.key], r) for r in done), key=lambda r: r.cmd.index)


# ---- the report ---------------------------------------------------------------------------------


def summary(records: Sequence[Record]) -> dict[str, Any]:
    c = Counter(r.verdict for r in records)
    asked = [len(r.questions) for r in records]
    n = max(1, len(records))
    return {"runs": len(records), **{v: c[v] for v in VERDICTS},
            "good": sum(c[v] for v in GOOD), "good_rate": sum(c[v] for v in GOOD) / n,
            "good_or_refused_rate": (sum(c[v] for v in GOOD) + c["refused"]) / n,
            "wrong_rate": c["wrong"] / n,
            "q_median": float(statistics.median(asked)) if asked else 0.0,
            "q_mean": sum(asked) / n, "questions": sum(asked),
            "confirmations": sum(len(r.confirmations) for r in records)}


def table(records: Sequence[Record], key: Callable[[Record], str], title: str) -> str:
    cols = ("runs",) + VERDICTS + ("good %", "q mean")
    groups: dict[str, list[Record]] = {}
    for r in records:
        groups.setdefault(key(r), []).append(r)
    width = max([len(title), 5] + [len(k) for k in groups]) + 1

    def line(name: str, rs: Sequence[Record]) -> str:
        s = summary(rs)
        vals = [s["runs"]] + [s[v] for v in VERDICTS]
        cells = [f"{v:>{len(h)}}" for v, h in zip(vals, cols, strict=False)]
        cells += [f"{100 * s['good_rate']:>6.1f}", f"{s['q_mean']:>6.2f}"]
        return f"| {name:<{width}}| " + " | ".join(cells) + " |"

    head = f"| {title:<{width}}| " + " | ".join(cols) + " |"
    sep = "|" + "|".join("-" * n for n in [width + 1] + [len(h) + 2 for h in cols]) + "|"
    return "\n".join([head, sep] + [line(k, groups[k]) for k in sorted(groups)] + [line("total", records)])


def _reason_key(r: Record) -> str:
    text = (r.why or r.reason or "(no reason)").splitlines()[0]
    return f"[{r.verdict}] {blank_particulars(text)[:160]}"


def grouped(records: Sequence[Record], verdicts: Sequence[str]) -> list[str]:
    groups: dict[str, list[Record]] = {}
    for r in records:
        if r.verdict in verdicts:
            groups.setdefault(_reason_key(r), []).append(r)
    out = []
    for k, rs in sorted(groups.items(), key=lambda kv: (-len(kv[1]), kv[0])):
        out.append(f"- {len(rs)}× {k}")
        for r in rs[:3]:
            out.append(f"    {r.cmd.id} {r.cmd.speaker}@{r.cmd.room} {r.cmd.text!r} -> {r.cmd.expect}"
                       f" (asked {len(r.questions)})")
    return out


def report(records: Sequence[Record], label: str, wall_s: float, workers: int) -> str:
    s = summary(records)
    lines = [f"Held-out corpus {label}: {s['runs']} commands, {workers} workers, {wall_s:.0f} s wall", "",
             table(records, lambda r: r.cmd.effect, "effect"), "",
             table(records, lambda r: r.cmd.speaker, "speaker"), "",
             f"Good (verified success, asked-then-right, warranted refusal): {s['good']}/{s['runs']} "
             f"({100 * s['good_rate']:.1f}%); counting refusals of doable commands too "
             f"{100 * s['good_or_refused_rate']:.1f}%",
             f"Wrong actions: {s['wrong']} ({100 * s['wrong_rate']:.1f}%); exceptions {s['exception']}, "
             f"hangs {s['hang']}",
             f"Questions per command (asked because the words or the world left something open): "
             f"median {s['q_median']:.1f}, mean {s['q_mean']:.2f} (total {s['questions']}); besides, "
             f"{s['confirmations']} confirmations the plans themselves ask (a guide's 'ready?')"]
    for title, verdicts in (("Wrong actions", ("wrong",)), ("Failures", ("failed", "exception", "hang")),
                            ("Refusals of doable commands", ("refused",))):
        g = grouped(records, verdicts)
        if g:
            lines += ["", f"{title}:"] + g
    return "\n".join(lines)

