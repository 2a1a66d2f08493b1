"""The generality grid (issue 12): many phrasings, speakers, rooms and times, on the real stack.

A seeded, stratified sample of the grid in generality_grid.yaml (beside this file): every task
category of the shipped cases x every fitting object, door, room and person of the default
world x every household member as the speaker x the three rooms x four times of day x four or
more phrasings per category. Each run is one fresh engine Session (its own temporary case
base, seeded from the shipped cases) over a SimRobot in the default world, with the speaker
(and a person the command names) standing in their room, and every question answered "yes".
Runs go through the sweep runner (runner.py: Dask worker processes, one SimRobot each reused
across its runs); a run not over within the wall-time bound is cancelled through
session.cancel() and counts as a hang.

An ending is `success`; `refused` (an explained refusal: the Done event's reason says why);
`failed` or `aborted` with their reason; `misread` (the command was understood or retrieved as
another task, object, place or person than it names: whatever happened next is not what was
asked); `exception` (a traceback); `hang`. Target: at least 95% of runs end in success or an
explained refusal, no exceptions, a median of at most one question per run.
bench/generality.py is the command line.
"""
from __future__ import annotations

import functools
import itertools
import os
import random
import re
import statistics
import textwrap
import time
import traceback
from collections import Counter
from collections.abc import Callable, Mapping, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import yaml

from engine import events as ev
from engine.scenario import Answer, Say, ScriptedInteraction, parse_scenario
from engine.session import Session

from .pool import GRACE_S, loadavg, replace_section, run_bounded
from .results import Ran, Result, ResultsFile, Tally, blank_particulars
from .runner import DrawnRun, EachRecord, Runner, local_workers

GRID_FILE = Path(__file__).with_name("generality_grid.yaml")
SWEEP = "generality"
SECTION = "## Generality"
ENDINGS = ("success", "refused", "failed", "aborted", "misread", "exception", "hang")
GOOD = frozenset({"success", "refused"})
OTHER = ("aborted", "misread", "exception", "hang")
TARGET_RATE = 0.95
TARGET_MEDIAN_QUESTIONS = 1.0
SLOTS = ("a_obj", "the_obj", "door", "room", "person")
_SLOT_RE = re.compile(r"\{(" + "|".join(SLOTS) + r")\}")


# ---- the grid ----------------------------------------------------------------------------------


@dataclass(frozen=True)
class Grid:
    speakers: tuple[str, ...]
    rooms: tuple[str, ...]
    times: tuple[str, ...]
    answers: tuple[str, ...]
    spots: Mapping[str, tuple[tuple[float, float, float], ...]]
    words: Mapping[str, Any]
    categories: Mapping[str, Mapping[str, Any]]


def load_grid(path: Path = GRID_FILE) -> Grid:
    data = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    cats = {}
    for name, c in data["categories"].items():
        templates = list(c.get("templates") or ())
        if len(templates) < 4:
            raise ValueError(f"{path}: category {name} has {len(templates)} phrasings; give at least 4")
        for t in templates:
            for slot in _SLOT_RE.findall(t):
                key = {"a_obj": "objects", "the_obj": "objects"}.get(slot, slot + "s")
                if not c.get(key):
                    raise ValueError(f"{path}: {name} template {t!r} needs {slot} but lists no {key}")
        cats[name] = dict(c)
    return Grid(tuple(data["speakers"]), tuple(data["rooms"]), tuple(str(t) for t in data["times"]),
                tuple(str(a) for a in data.get("answers", ["yes"] * 4)),
                {r: tuple(tuple(float(v) for v in s) for s in spots)
                 for r, spots in data["spots"].items()},
                data["words"], cats)


# ---- drawing the runs ----------------------------------------------------------------------------


@dataclass(frozen=True)
class RunSpec:
    index: int
    category: str
    template: str
    text: str  # the command as said
    speaker: str  # the session's user
    location: str  # where the speaker is (context.location)
    time: str
    obj: str = ""  # the object kind the command names ("" when none)
    door: str = ""
    room: str = ""
    person: str = ""  # a person the command names
    person_room: str = ""  # where that person stands
    closed_doors: tuple[str, ...] = ()
    answers: tuple[str, ...] = ()

    def people(self, grid: Grid) -> dict[str, dict[str, Any]]:
        """The speaker (and the named person) placed on free spots of their rooms."""
        used: Counter[str] = Counter()
        out = {}
        for pid, room in ((self.speaker, self.location), (self.person, self.person_room)):
            if not pid or pid in out:
                continue
            spots = grid.spots[room]
            x, y, yaw = spots[used[room] % len(spots)]
            used[room] += 1
            out[pid] = {"room": room, "position": [x, y], "yaw": yaw}
        return out

    def scenario(self, grid: Grid) -> dict[str, Any]:
        """The run as a scenario file's data (`idro run` replays it)."""
        world: dict[str, Any] = {"base": "default", "people": self.people(grid)}
        if self.closed_doors:
            world["doors"] = [{"id": d, "open": False} for d in self.closed_doors]
        return {"name": f"generality-{self.index:03d}-{self.category}", "user": self.speaker,
                "context": {"location": self.location, "time": self.time, "noise": "calm"},
                "world": world,
                "turns": [{"say": self.text}] + [{"answer": a} for a in self.answers]}


def _fillings(grid: Grid, cat: Mapping[str, Any], template: str) -> list[dict[str, str]]:
    """Every way to fill a template's slots: canonical values plus the words said for them."""
    slots = _SLOT_RE.findall(template)
    choices: list[list[tuple[str, str, str]]] = []  # per slot: (slot, canonical, words)
    w = grid.words
    for slot in dict.fromkeys(slots):
        if slot in ("a_obj", "the_obj"):
            key = "a" if slot == "a_obj" else "the"
            choices.append([(slot, o, word) for o in cat["objects"] for word in w["objects"][o][key]])
        else:
            section = slot + "s"
            choices.append([(slot, v, word) for v in cat[section] for word in w[section][v]])
    out = []
    for combo in itertools.product(*choices):
        text = template
        values: dict[str, str] = {}
        for slot, canon, word in combo:
            text = text.replace("{" + slot + "}", word)
            values["obj" if slot in ("a_obj", "the_obj") else slot] = canon
        values["text"] = text
        out.append(values)
    return out


def _candidates(grid: Grid, name: str) -> list[dict[str, str]]:
    """The category's full cross product, minus what does not fit (guide a person to where
    they already are; a speaker asked to lead themself)."""
    cat = grid.categories[name]
    out = []
    for template in cat["templates"]:
        for filling in _fillings(grid, cat, template):
            for speaker in grid.speakers:
                if filling.get("person") == speaker:
                    continue
                for location in grid.rooms:
                    if cat.get("away_from_room") and "person" not in filling and \
                            filling.get("room") == location:
                        continue
                    for when in grid.times:
                        out.append({**filling, "template": template, "speaker": speaker,
                                    "location": location, "time": when})
    return out


def _balanced_pick(rng: random.Random, cands: list[dict[str, str]], k: int) -> list[dict[str, str]]:
    """k of the candidates, drawn at random but spread evenly over speakers, rooms, times,
    phrasings and targets (each pick is the first, in a seeded shuffle, of those whose
    values have been drawn least so far)."""
    order = list(cands)
    rng.shuffle(order)
    keys = ("speaker", "location", "time", "template", "obj", "door", "room", "person")
    counts: dict[str, Counter[str]] = {key: Counter() for key in keys}
    taken: set[int] = set()
    picks = []
    for _ in range(min(k, len(order))):
        best, best_score = -1, None
        for i, c in enumerate(order):
            if i in taken:
                continue
            score = sum(counts[key][c[key]] for key in keys if key in c)
            if best_score is None or score < best_score:
                best, best_score = i, score
                if score == 0:
                    break
        taken.add(best)
        c = order[best]
        for key in keys:
            if key in c:
                counts[key][c[key]] += 1
        picks.append(c)
    return picks


def draw_runs(seed: int, n: int, grid: Grid | None = None,
              categories: Sequence[str] | None = None) -> list[RunSpec]:
    """`n` runs drawn with `seed`, an equal share per category, interleaved by category."""
    grid = grid or load_grid()
    names = [c for c in grid.categories if categories is None or c in categories]
    rng = random.Random(seed)
    per_cat: dict[str, list[dict[str, str]]] = {}
    for i, name in enumerate(names):
        share = n // len(names) + (1 if i < n % len(names) else 0)
        per_cat[name] = _balanced_pick(rng, _candidates(grid, name), share)
    specs: list[RunSpec] = []
    for j in itertools.count():
        row = [per_cat[name][j] for name in names if j < len(per_cat[name])]
        if not row:
            break
        for name in names:
            if j >= len(per_cat[name]):
                continue
            c = per_cat[name][j]
            cat = grid.categories[name]
            person_room = ""
            if c.get("person"):
                rooms = [r for r in grid.rooms
                         if not (cat.get("away_from_room") and r == c.get("room"))]
                person_room = rng.choice(rooms)
            closed = (c["door"],) if cat.get("closed_door") and c.get("door") else ()
            specs.append(RunSpec(len(specs), name, c["template"], c["text"], c["speaker"],
                                 c["location"], c["time"], obj=c.get("obj", ""),
                                 door=c.get("door", ""), room=c.get("room", ""),
                                 person=c.get("person", ""), person_room=person_room,
                                 closed_doors=closed, answers=grid.answers))
    return specs


# ---- running a run -------------------------------------------------------------------------------


@dataclass
class RunRecord:
    spec: RunSpec
    ending: str  # ENDINGS
    outcome: str = ""  # the Done event's outcome
    reason: str = ""  # the Done event's reason (or what went wrong)
    questions: list[str] = field(default_factory=list)  # the robot's questions, in order
    understood: dict[str, str] = field(default_factory=dict)  # the query's features
    case_id: str = ""  # the retrieved case
    case_category: str = ""
    misread: list[str] = field(default_factory=list)  # how the reading differs from the command
    wall_s: float = 0.0
    error: str = ""  # a traceback

    def to_json(self) -> dict[str, Any]:
        out = asdict(self)
        out["spec"] = asdict(self.spec)
        out["asked"] = len(self.questions)
        return out

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> RunRecord:
        spec = dict(data["spec"])
        spec["closed_doors"] = tuple(spec.get("closed_doors", ()))
        spec["answers"] = tuple(spec.get("answers", ()))
        fields = {k: v for k, v in data.items() if k in cls.__dataclass_fields__ and k != "spec"}
        return cls(RunSpec(**spec), **fields)


def _misreadings(spec: RunSpec, understood: Mapping[str, Any], case_category: str) -> list[str]:
    """Where what the engine understood (and retrieved) is not what the command names."""
    out = []
    cat = str(understood.get("TaskCategory", ""))
    if cat != spec.category:
        out.append(f"read as task {cat or '(none)'}, not {spec.category}")
    if case_category and case_category != spec.category:
        out.append(f"retrieved a {case_category} case")
    if spec.obj and understood.get("Object") != spec.obj:
        out.append(f"read the object as {understood.get('Object') or '(none)'!r}, not {spec.obj!r}")
    if spec.door and understood.get("Destination") != f"door:{spec.door}":
        out.append(f"read the door as {understood.get('Destination') or '(none)'!r}, "
                   f"not 'door:{spec.door}'")
    if spec.room and understood.get("Target") != spec.room:
        out.append(f"read the room as {understood.get('Target') or '(none)'!r}, not {spec.room!r}")
    if spec.person and understood.get("Person") != spec.person:
        out.append(f"read the person as {understood.get('Person') or '(none)'!r}, not {spec.person!r}")
    return out


def run_one(robot: Any, spec: RunSpec, workdir: Path, timeout_s: float = 90.0,
            grid: Grid | None = None, on_event: Callable[[ev.Event], None] | None = None,
            cases_dir: Path | None = None) -> RunRecord:
    """One run on a fresh Session (case base `cases_dir`, by default `workdir`/cases, seeded
    from the shipped cases when empty) over `robot`; classifies how it ended. Never raises for
    what the engine does."""
    grid = grid or load_grid()
    rec = RunRecord(spec, "exception")
    t0 = time.perf_counter()
    try:
        scenario = parse_scenario(spec.scenario(grid), f"generality run {spec.index}")
        interaction = ScriptedInteraction([Say(spec.text)] + [Answer(a) for a in spec.answers])
        session = Session(robot, cases_dir=cases_dir or Path(workdir) / "cases", interaction=interaction,
                          context=scenario.context, world=scenario.world, faults=scenario.faults)
    except Exception:
        rec.error = "Session() raised:\n" + traceback.format_exc()
        rec.reason = rec.error.strip().splitlines()[-1]
        rec.wall_s = round(time.perf_counter() - t0, 2)
        return rec
    events: list[ev.Event] = []
    session.subscribe(events.append)
    if on_event is not None:
        session.subscribe(on_event)
    text = interaction.next_command() or spec.text
    run = run_bounded(session, text, timeout_s, name=f"generality-run-{spec.index}")
    rec.wall_s = round(time.perf_counter() - t0, 2)
    for e in list(events):
        if isinstance(e, ev.Question):
            rec.questions.append(e.text)
        elif isinstance(e, ev.Understood) and not rec.understood:
            rec.understood = {k: str(v) for k, v in e.query.items()}
        elif isinstance(e, ev.Retrieved) and not rec.case_id:
            rec.case_id = e.case_id
            rec.case_category = str((e.features.get("TaskCategory") or {}).get("case", ""))
    if rec.understood:
        rec.misread = _misreadings(spec, rec.understood, rec.case_category)
    if run.stuck:
        rec.ending = "hang"
        rec.reason = f"still running {GRACE_S:.0f} s after session.cancel(); the robot is stuck"
        return rec
    if run.error or run.done is None:
        rec.error = "session.command raised:\n" + run.error
        rec.reason = (run.error.strip().splitlines() or ["(no traceback)"])[-1]
        return rec
    done = run.done
    rec.outcome, rec.reason = done.outcome, done.reason.strip()
    if run.hung:
        rec.ending = "hang"
        rec.reason = f"not over after {timeout_s:.0f} s wall; cancelled ({done.outcome}: {rec.reason})"
    elif rec.misread:
        rec.ending = "misread"
        then = f"{done.outcome}: {rec.reason}" if rec.reason else done.outcome
        rec.reason = "; ".join(rec.misread) + f" -> {then}"
    elif done.outcome == "success":
        rec.ending = "success"
    elif done.outcome == "refused":
        rec.ending = "refused" if rec.reason else "failed"
        if not rec.reason:
            rec.reason = "refused without saying why"
    elif done.outcome in ("failed", "aborted"):
        rec.ending = done.outcome
        if not rec.reason:
            rec.reason = f"{done.outcome} without saying why"
    else:
        rec.ending = "failed"
        rec.reason = f"unknown outcome {done.outcome!r}: {rec.reason}"
    return rec


# ---- the sweep -----------------------------------------------------------------------------------


@functools.cache
def _shipped_grid() -> Grid:
    return load_grid()


@dataclass(frozen=True)
class GridJob(DrawnRun):
    """One drawn run, as a sweep job (runner.py)."""
    spec: RunSpec
    seed: int
    timeout_s: float = 90.0
    fresh_cases: bool = True
    sweep: str = SWEEP

    @property
    def scenario(self) -> str:
        return f"{SWEEP}-{self.spec.index:03d}-{self.spec.category}"

    @property
    def group(self) -> str:
        return self.spec.category

    def run(self, robot: Any, cases_dir: Path, tally: Tally) -> Ran:
        rec = run_one(robot, self.spec, cases_dir.parent, self.timeout_s, _shipped_grid(), on_event=tally,
                      cases_dir=cases_dir)
        return Ran(rec.ending, rec.outcome, rec.reason, timed_out=rec.ending == "hang",
                   stuck=rec.ending == "hang" and "stuck" in rec.reason, detail=rec.to_json())


def record_of(job: GridJob, result: Result) -> RunRecord:
    """The campaign's record of a sweep result (a run the sweep lost is an exception)."""
    if result.detail.get("spec"):
        return RunRecord.from_json(result.detail)
    return RunRecord(job.spec, "exception", reason=result.reason, error=result.reason or "lost")


def jobs(runs: int, seed: int, *, timeout_s: float = 90.0, categories: Sequence[str] | None = None,
         fresh_cases: bool = True) -> list[GridJob]:
    return [GridJob(s, seed, timeout_s, fresh_cases) for s in draw_runs(seed, runs, categories=categories)]


def campaign(runs: int, seed: int, *, workers: int | None = None, timeout_s: float = 90.0,
             categories: Sequence[str] | None = None, workdir: Path | None = None,
             progress: Callable[[RunRecord], None] | None = None, scheduler: str | None = None,
             ) -> list[RunRecord]:
    """Draw and run the grid on the sweep runner (`workers` local processes, 0 = this process,
    or the Dask `scheduler`); records in run order."""
    todo = jobs(runs, seed, timeout_s=timeout_s, categories=categories)
    workers = max(0, min(local_workers() if workers is None else workers, len(todo) or 1))
    with Runner(scheduler=scheduler, workers=workers, scratch=workdir) as runner:
        done = runner.run(todo, ResultsFile(None), EachRecord(progress, record_of))
    by_key = {j.key: j for j in todo}
    return sorted((record_of(by_key[r.key], r) for r in done), key=lambda r: r.spec.index)


# ---- the report ----------------------------------------------------------------------------------


def _median(values: Sequence[float]) -> float:
    return float(statistics.median(values)) if values else 0.0


def summary(records: Sequence[RunRecord]) -> dict[str, Any]:
    asked = [len(r.questions) for r in records]
    good = sum(r.ending in GOOD for r in records)
    s = {"runs": len(records), "good": good, "rate": good / max(1, len(records)),
         "exceptions": sum(r.ending == "exception" for r in records),
         "hangs": sum(r.ending == "hang" for r in records),
         "questions_median": _median(asked), "questions_mean": sum(asked) / max(1, len(asked))}
    s["met"] = (bool(records) and s["rate"] >= TARGET_RATE and s["exceptions"] == 0
                and s["questions_median"] <= TARGET_MEDIAN_QUESTIONS)
    return s


def table(records: Sequence[RunRecord]) -> str:
    cols = ("runs", "success", "refused", "failed", "other", "aborted", "misread", "exception",
            "hang", "q median", "q mean")
    rows: dict[str, list[RunRecord]] = {}
    for r in records:
        rows.setdefault(r.spec.category, []).append(r)
    width = max([len("category")] + [len(k) for k in rows] + [len("total")]) + 1

    def line(name: str, rs: Sequence[RunRecord]) -> str:
        c = Counter(r.ending for r in rs)
        asked = [len(r.questions) for r in rs]
        vals = [len(rs), c["success"], c["refused"], c["failed"], sum(c[e] for e in OTHER),
                c["aborted"], c["misread"], c["exception"], c["hang"]]
        cells = [f"{v:>{len(h)}}" for v, h in zip(vals, cols, strict=False)]
        cells += [f"{_median(asked):>8.1f}", f"{sum(asked) / max(1, len(asked)):>6.2f}"]
        return f"| {name:<{width}}| " + " | ".join(cells) + " |"

    head = f"| {'category':<{width}}| " + " | ".join(cols) + " |"
    sep = "|" + "|".join("-" * n for n in [width + 1] + [len(h) + 2 for h in cols]) + "|"
    out = [head, sep] + [line(k, rows[k]) for k in rows] + [line("total", records)]
    return "\n".join(out)


def _reason_key(r: RunRecord) -> str:
    """The reason with its particulars (quoted text, numbers) blanked, so like groups with like."""
    text = r.reason.splitlines()[0] if r.reason else "(no reason)"
    return f"[{r.ending}] {blank_particulars(text)}"


def _example(r: RunRecord) -> str:
    s = r.spec
    extra = f", {s.person} in the {s.person_room}" if s.person else ""
    return (f"{s.text!r} ({s.category}; {s.speaker} in the {s.location} at {s.time}{extra}; "
            f"case {r.case_id or '-'}; asked {len(r.questions)})")


def grouped(records: Sequence[RunRecord], endings: Sequence[str]) -> list[str]:
    groups: dict[str, list[RunRecord]] = {}
    for r in records:
        if r.ending in endings:
            groups.setdefault(_reason_key(r), []).append(r)
    lines = []
    for key, rs in sorted(groups.items(), key=lambda kv: (-len(kv[1]), kv[0])):
        cats = Counter(r.spec.category for r in rs)
        lines.append(f"- {len(rs)}× {key}  [{', '.join(f'{c} {n}' for c, n in cats.most_common())}]")
        lines.append(f"    e.g. {_example(rs[0])}")
        lines.append(f"    reason: {rs[0].reason[:300]}")
    return lines


def report(records: Sequence[RunRecord], runs: int, seed: int, workers: int, wall_s: float) -> str:
    s = summary(records)
    walls = sorted(r.wall_s for r in records)
    lines = [f"Generality: {len(records)} of {runs} runs, seed {seed}, {workers} workers, "
             f"{wall_s:.0f} s wall (median run {_median(walls):.1f} s, slowest "
             f"{walls[-1] if walls else 0:.1f} s)", "", table(records), "",
             f"Success or explained refusal: {s['good']}/{s['runs']} ({100 * s['rate']:.1f}%; "
             f"target {100 * TARGET_RATE:.0f}%)",
             f"Exceptions (tracebacks): {s['exceptions']}; hangs: {s['hangs']}",
             f"Questions per run: median {s['questions_median']:.1f} (target ≤ "
             f"{TARGET_MEDIAN_QUESTIONS:g}), mean {s['questions_mean']:.2f}",
             f"Target {'met' if s['met'] else 'NOT met'}."]
    refusals = grouped(records, ("refused",))
    if refusals:
        lines += ["", "Explained refusals (for a person to judge):"] + refusals
    failures = grouped(records, ("failed", "aborted", "misread", "hang", "exception"))
    if failures:
        lines += ["", "Failures by reason:"] + failures
    for r in records:
        if r.error:
            lines += ["", f"run {r.spec.index} traceback ({_example(r)}):", textwrap.indent(r.error, "  ")]
    return "\n".join(lines)


def write_docs(records: Sequence[RunRecord], runs: int, seed: int, workers: int, wall_s: float,
               command: str, path: Path, timeout_s: float = 90.0) -> None:
    """Replace (or append) the grid's section of `path` (a benchmarks.md); other sections stay."""
    s = summary(records)
    intro = (f"`{command}` ({len(records)} of {runs} runs, seed {seed}, {wall_s / 60:.1f} min wall in "
             f"{workers} worker processes on a {os.cpu_count()}-CPU box, load average {loadavg():.1f}; "
             f"one SimRobot per process, a fresh Session and case base per run; per-run bound "
             f"{timeout_s:.0f} s wall, enforced with `session.cancel()`).")
    rules = ("Each run is one command drawn from `sweeps/generality_grid.yaml` (every task "
             "category x every fitting object, door, room and person of the default world x each household "
             "member as the speaker x the three rooms x four times of day x four or more phrasings), "
             "with the speaker standing in their room and every question answered \"yes\". "
             "`refused` = refused with a reason (listed below for a person to judge); `misread` = "
             "understood or retrieved as another task, object, place or person than the command "
             "names; other = aborted, misread, exception, hang.")
    body = [SECTION, "", textwrap.fill(intro, 96), "", textwrap.fill(rules, 96), "", table(records), "",
            f"Success or explained refusal: **{s['good']}/{s['runs']}** ({100 * s['rate']:.1f}%; target "
            f"{100 * TARGET_RATE:.0f}%); exceptions {s['exceptions']}, hangs {s['hangs']}; questions "
            f"per run: median {s['questions_median']:.1f} (target ≤ {TARGET_MEDIAN_QUESTIONS:g}), "
            f"mean {s['questions_mean']:.2f}."]
    refusals = grouped(records, ("refused",))
    if refusals:
        body += ["", "Explained refusals:", ""] + refusals
    failures = grouped(records, ("failed", "aborted", "misread", "hang", "exception"))
    if failures:
        body += ["", "Failures by reason:", ""] + failures
    replace_section(path, SECTION, body)
