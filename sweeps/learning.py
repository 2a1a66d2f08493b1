"""The learning curve (issue 13): does the robot get better with use?

A seeded sequence of household commands (learning.yaml beside this file: most drawn from the
generality grid, a few tasks no shipped case covers, each with its demonstration) runs in order
on ONE session and ONE case base, a fresh copy of the shipped cases. Between commands the world
is reset (what was handed over is back) and the speaker, room and time change; the case base
and the learned preferences stay: that is what learns. A householder answers as a user would
("yes" to a confirmation or "is a can O.K.?", the demonstration when asked to be taught).

Per block of ten commands: successes, questions, demonstrations, the case base's size and the
chosen case's distance. The variants run the same sequence (the engine's `Learning` switches):
the full system, the issue's three ablations (no retain, no preference learning, the nearest case
replayed without the cognitive models) and, to show what retain and preferences cover for each
other, both of those off. Each variant is one sweep job (runner.py), so they run side by side.
bench/learning.py is the command line.
"""
from __future__ import annotations

import os
import random
import statistics
import textwrap
import time
from collections import Counter
from collections.abc import Callable, Mapping, Sequence
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any

import yaml

from engine import events as ev
from engine.session import Learning, Session
from engine.understand.query import Context

from .generality import Grid, RunSpec, _candidates, _misreadings, draw_runs, load_grid
from .pool import GRACE_S, replace_section, run_bounded
from .results import Ran, Result, ResultsFile, Tally
from .runner import Runner

PLAN_FILE = Path(__file__).with_name("learning.yaml")
SWEEP = "learning"
SECTION = "## Learning curve"
BLOCK = 10
VARIANTS: dict[str, Learning] = {
    "full": Learning(),
    "no retain": Learning(retain=False),
    "no preferences": Learning(preferences=False),
    "replay": Learning(adapt=False),
    # not one of the ablations: both learning switches off, to show what each covers for
    # the other (a substitution accepted once is in the retained case AND in the preferences)
    "no retain + no preferences": Learning(retain=False, preferences=False),
}
ABLATIONS = ("no retain", "no preferences", "replay")  # the targets are judged on these
# the user model's rules that act on a learned preference (rules/user.clp) instead of asking
PREFERENCE_RULES = frozenset({"apply-known-state-preference", "vacuum-late-with-standing-consent"})
MAX_NEW_CASES = 25  # target: at most this many cases added over the whole sequence
# the session's offer of a reading when the verb is unknown ("Shall I bring you the water?")
READING_RULE = "ask-the-task-when-the-verb-is-unknown"


# ---- the sequence ------------------------------------------------------------------------------


@dataclass(frozen=True)
class TaughtTask:
    name: str
    category: str
    phrasings: tuple[str, ...]
    demonstration: tuple[str, ...]
    commands: int


@dataclass(frozen=True)
class Plan:
    commands: int
    teach_before: int
    answer: str
    answer_limit: int
    taught: tuple[TaughtTask, ...]
    habits: int = 12
    habit_share: float = 0.8
    pinned: tuple[Mapping[str, str], ...] = ()


def load_plan(path: Path = PLAN_FILE) -> Plan:
    data = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    taught = tuple(TaughtTask(name, str(t["category"]), tuple(t["phrasings"]),
                              tuple(t["demonstration"]), int(t["commands"]))
                   for name, t in data["taught"].items())
    for t in taught:
        if not t.phrasings or not t.demonstration or t.commands < 1:
            raise ValueError(f"{path}: taught task {t.name} needs phrasings, a demonstration and commands")
    answers = data.get("answers") or {}
    routine = data.get("routine") or {}
    pinned = tuple({k: str(v or "") for k, v in p.items()} for p in routine.get("pinned") or ())
    return Plan(int(data["commands"]), int(data["teach_before"]), str(answers.get("default", "yes")),
                int(answers.get("limit", 6)), taught, int(routine.get("habits", 0)),
                float(routine.get("share", 0.0)), pinned)


@dataclass(frozen=True)
class Command:
    """One command of the sequence: who says what, where, when, in which world."""
    index: int  # 0-based position in the sequence
    text: str
    category: str  # the grid's task category, or the taught task's
    speaker: str
    location: str
    time: str
    world: Mapping[str, Any]  # the world for this command (the default house, people placed)
    taught: str = ""  # the taught task's name ("" for a grid command)
    demonstration: tuple[str, ...] = ()  # what the user types when asked to teach this
    spec: RunSpec | None = None  # the grid run it was drawn as


def _taught_world(grid: Grid, speaker: str, room: str) -> dict[str, Any]:
    x, y, yaw = grid.spots[room][0]
    return {"base": "default", "people": {speaker: {"room": room, "position": [x, y], "yaw": yaw}}}


def _as_spec(grid: Grid, c: Mapping[str, str], rng: random.Random) -> RunSpec:
    """A grid candidate as a run (generality.draw_runs' rules: where a named person stands, the
    named door closed when opening it is the task)."""
    cat = grid.categories[c["category"]]
    person_room = ""
    if c.get("person"):
        person_room = rng.choice([r for r in grid.rooms
                                  if not (cat.get("away_from_room") and r == c.get("room"))])
    closed = (c["door"],) if cat.get("closed_door") and c.get("door") else ()
    return RunSpec(0, c["category"], c["template"], c["text"], c["speaker"], c["location"], c["time"],
                   obj=c.get("obj", ""), door=c.get("door", ""), room=c.get("room", ""),
                   person=c.get("person", ""), person_room=person_room, closed_doors=closed,
                   answers=grid.answers)


def _cands(grid: Grid, category: str) -> list[dict[str, str]]:
    return [{**c, "category": category} for c in _candidates(grid, category)]


def _pinned_habit(grid: Grid, pin: Mapping[str, str], rng: random.Random) -> RunSpec:
    fits = [c for c in _cands(grid, pin["category"])
            if all(c.get(k, "") == v for k, v in pin.items() if k != "category")]
    if not fits:
        raise ValueError(f"{PLAN_FILE}: no grid run fits the pinned habit {dict(pin)}")
    return _as_spec(grid, rng.choice(fits), rng)


def _again(grid: Grid, habit: RunSpec, rng: random.Random) -> RunSpec:
    """The habit said again: the same task, target, speaker and room, a fresh phrasing and time."""
    fits = [c for c in _cands(grid, habit.category)
            if c["speaker"] == habit.speaker and c["location"] == habit.location
            and all(c.get(k, "") == getattr(habit, k) for k in ("obj", "door", "room", "person"))]
    c = rng.choice(fits)
    return replace(habit, template=c["template"], text=c["text"], time=c["time"])


def draw_sequence(seed: int, plan: Plan | None = None, grid: Grid | None = None,
                  n: int | None = None) -> list[Command]:
    """The seeded sequence. The taught tasks' commands sit at seeded positions (the first of
    each, in its first phrasing, before `teach_before`); the others are grid commands, a
    `share` of them the household's habits said again, the rest one-off grid draws."""
    plan = plan or load_plan()
    grid = grid or load_grid()
    n = plan.commands if n is None else n
    rng = random.Random(f"learning:{seed}")
    slots: dict[int, tuple[TaughtTask, int]] = {}  # position -> (task, its k-th command)
    early = list(range(min(plan.teach_before - 1, n)))
    for task in plan.taught:
        free_early = [i for i in early if i not in slots]
        if not free_early:
            break
        first = rng.choice(free_early)
        later = [i for i in range(first + 1, n) if i not in slots]
        picks = sorted(rng.sample(later, min(task.commands - 1, len(later))))
        for k, pos in enumerate([first, *picks]):
            slots[pos] = (task, k)
    m = n - len(slots)
    habits = [_pinned_habit(grid, pin, rng) for pin in plan.pinned][:plan.habits]
    said = round(plan.habit_share * m) if plan.habits else 0
    drawn = draw_runs(seed, plan.habits - len(habits) + (m - said), grid)
    habits += drawn[:plan.habits - len(habits)]
    runs = drawn[len(drawn) - (m - said):] if m > said else []
    order = [habits[k % len(habits)] for k in range(said)] if habits else []
    runs += [_again(grid, h, rng) for h in order]
    rng.shuffle(runs)
    out: list[Command] = []
    grid_runs = iter(runs)
    for i in range(n):
        if i in slots:
            task, k = slots[i]
            text = task.phrasings[0] if k == 0 else rng.choice(task.phrasings)
            speaker, room, when = rng.choice(grid.speakers), rng.choice(grid.rooms), rng.choice(grid.times)
            out.append(Command(i, text, task.category, speaker, room, when,
                               _taught_world(grid, speaker, room), task.name, task.demonstration))
        else:
            s = replace(next(grid_runs), index=i)
            out.append(Command(i, s.text, s.category, s.speaker, s.location, s.time,
                               dict(s.scenario(grid)["world"]), spec=s))
    return out


# ---- the householder ---------------------------------------------------------------------------


class Householder:
    """The Interaction seam as a user of the house answers: the plan's reply to a question
    (a confirmation, "is a can O.K.?"), the named object when asked which one, and the
    command's demonstration when asked to be taught. After `limit` answers it goes quiet."""

    def __init__(self, answer: str = "yes", limit: int = 6) -> None:
        self.answer, self.limit = answer, limit
        self.command: Command | None = None
        self.answered = 0
        self.demonstrated = 0

    def expect(self, command: Command) -> None:
        self.command, self.answered, self.demonstrated = command, 0, 0

    def ask(self, question: ev.Question) -> str | None:
        if self.answered >= self.limit:
            return None
        self.answered += 1
        if question.rule.startswith("ask-which") and question.options:
            named = self.command.spec.obj if self.command and self.command.spec else ""
            return named if named in question.options else question.options[0]
        if question.rule == READING_RULE and self.command is not None and self.command.taught:
            return "no"  # "Shall I bring you the water?" to one who means to water the plant
        return self.answer

    def demonstrate(self, prompt: str) -> list[str] | None:
        if self.command is None or not self.command.demonstration:
            return None  # a user asked to teach a task they meant as another does not
        self.demonstrated += 1
        return list(self.command.demonstration)


# ---- running the sequence ----------------------------------------------------------------------


@dataclass
class Step:
    """What one command of the sequence did."""
    index: int
    text: str
    category: str
    taught: str
    speaker: str
    ending: str  # success | wrong | refused | failed | aborted | misread | hang | exception | not run
    reason: str = ""
    questions: list[str] = field(default_factory=list)  # asked, not counting demonstration requests
    demonstrations: int = 0  # demonstrations asked for
    case_id: str = ""  # the retrieved case ("" when none was: taught, not understood)
    distance: float | None = None  # its distance
    retained: str = ""  # new | updated | "" (nothing kept)
    kept: str = ""  # the case stored or updated
    why: str = ""  # the novelty verdict's reason
    asked_by: list[str] = field(default_factory=list)  # each question's rule, as `questions`
    preferred: int = 0  # decisions taken from a learned preference instead of asking
    case_count: int = 0  # the case base's size after the command
    wall_s: float = 0.0


def _acted_on(events: Sequence[ev.Event]) -> set[str]:
    """The objects and targets of the sub-tasks the robot completed."""
    out: set[str] = set()
    for e in events:
        if isinstance(e, ev.SubtaskEvent) and e.status == "completed":
            out.update(v for v in (e.obj, e.target) if v)
    return out


def _not_as_asked(command: Command, events: Sequence[ev.Event], grid: Grid) -> list[str]:
    """What the command names that the completed sub-tasks never acted on (a run can end in
    success and have fetched another object, cleaned another room, guided another person)."""
    s = command.spec
    if s is None:
        return []
    acted = _acted_on(events)
    out = []
    if s.obj and not {s.obj, str(grid.words["objects"][s.obj]["id"])} & acted:
        out.append(f"handled no {s.obj}")
    if s.door and f"door:{s.door}" not in acted:
        out.append(f"worked no door:{s.door}")
    if s.room and s.room not in acted:
        out.append(f"went to no {s.room}")
    if s.person and s.person not in acted:
        out.append(f"reached no {s.person}")
    if not s.person and s.category in ("Carrying", "Guiding") and not {"user", s.speaker} & acted:
        out.append(f"served another than the speaker ({s.speaker})")
    return out


def _ending(command: Command, events: Sequence[ev.Event], done: ev.Done, grid: Grid) -> tuple[str, str]:
    understood = next((e for e in events if isinstance(e, ev.Understood)), None)
    retrieved = next((e for e in events if isinstance(e, ev.Retrieved)), None)
    case_cat = str((retrieved.features.get("TaskCategory") or {}).get("case", "")) if retrieved else ""
    reason = done.reason.strip()
    if command.spec is not None and understood is not None:
        wrong = _misreadings(command.spec, {k: str(v) for k, v in understood.query.items()}, case_cat)
    elif command.taught and case_cat and case_cat.lower() != command.category.lower():
        wrong = [f"retrieved a {case_cat} case, not {command.category}"]
    else:
        wrong = []
    if wrong:
        return "misread", "; ".join(wrong) + f" -> {done.outcome}" + (f": {reason}" if reason else "")
    if done.outcome == "success":
        missed = _not_as_asked(command, events, grid)
        if missed:
            return "wrong", "ended in success but " + ", ".join(missed)
    if done.outcome in ("success", "refused", "failed", "aborted"):
        return done.outcome, reason
    return "failed", f"unknown outcome {done.outcome!r}: {reason}"


def run_sequence(robot: Any, commands: Sequence[Command], cases_dir: Path, learning: Learning, *,
                 plan: Plan | None = None, timeout_s: float = 90.0,
                 on_event: Callable[[ev.Event], None] | None = None,
                 on_step: Callable[[Step], None] | None = None) -> tuple[list[Step], bool]:
    """The commands in order on one Session (case base `cases_dir`, seeded from the shipped
    cases when empty). Returns the steps and whether the robot was left stuck (the rest of the
    sequence is then `not run`)."""
    plan = plan or load_plan()
    grid = load_grid()
    user = Householder(plan.answer, plan.answer_limit)
    first = commands[0] if commands else None
    session = Session(robot, cases_dir=cases_dir, interaction=user, learning=learning,
                      context=Context(first.speaker, first.location, first.time) if first else None,
                      world=first.world if first else "default")
    events: list[ev.Event] = []
    session.subscribe(events.append)
    if on_event is not None:
        session.subscribe(on_event)
    steps: list[Step] = []
    stuck = False
    for c in commands:
        if stuck:
            steps.append(Step(c.index, c.text, c.category, c.taught, c.speaker, "not run",
                              "an earlier command left the robot stuck"))
            continue
        events.clear()
        session.reset_world(c.world)
        session.set_context(user=c.speaker, location=c.location, time=c.time)
        user.expect(c)
        t0 = time.perf_counter()
        run = run_bounded(session, c.text, timeout_s, name=f"learning-{c.index}")
        if c.taught and run.done is not None and run.done.outcome == "refused" \
                and f"teach: {c.text[:60]}" in run.done.reason:  # as the robot says: "teach: ..."
            run = run_bounded(session, f"teach: {c.text}", timeout_s, name=f"learning-{c.index}-teach")
        step = Step(c.index, c.text, c.category, c.taught, c.speaker, "exception",
                    wall_s=round(time.perf_counter() - t0, 2))
        seen = list(events)
        step.questions = [e.text for e in seen if isinstance(e, ev.Question) and e.id != "teach"]
        step.demonstrations = sum(isinstance(e, ev.Question) and e.id == "teach" for e in seen)
        retrieved = next((e for e in seen if isinstance(e, ev.Retrieved)), None)
        if retrieved is not None:
            step.case_id, step.distance = retrieved.case_id, float(retrieved.distance)
        step.asked_by = [e.rule or e.id for e in seen if isinstance(e, ev.Question) and e.id != "teach"]
        step.preferred = sum(isinstance(e, ev.Adapted) and e.rule in PREFERENCE_RULES for e in seen)
        kept = next((e for e in seen if isinstance(e, ev.Retained) and (e.novel or e.path)), None)
        if kept is not None:
            step.retained = "new" if kept.novel else "updated"
            step.kept, step.why = kept.case_id, kept.reason
        if run.stuck:
            step.ending, step.reason = "hang", f"still running {GRACE_S:.0f} s after session.cancel()"
            stuck = True
        elif run.error or run.done is None:
            step.reason = (run.error.strip().splitlines() or ["(no traceback)"])[-1]
        elif run.hung:
            step.ending = "hang"
            step.reason = f"not over after {timeout_s:.0f} s wall; cancelled"
        else:
            step.ending, step.reason = _ending(c, seen, run.done, grid)
        step.case_count = len(session.casebase.cases)
        steps.append(step)
        if on_step is not None:
            on_step(step)
    return steps, stuck


# ---- the sweep: one job per variant ------------------------------------------------------------


@dataclass(frozen=True)
class VariantJob:
    """One variant's whole sequence, as a sweep job (runner.py): one session, in order."""
    variant: str
    seed: int
    commands: int = 100
    timeout_s: float = 90.0  # per command
    fresh_cases: bool = True
    sweep: str = SWEEP

    @property
    def key(self) -> str:
        return f"{SWEEP}-{self.seed}/{self.variant}"

    @property
    def scenario(self) -> str:
        return f"{SWEEP}-{self.variant.replace(' ', '-')}"

    @property
    def group(self) -> str:
        return self.variant

    @property
    def index(self) -> int:
        return list(VARIANTS).index(self.variant)

    def run(self, robot: Any, cases_dir: Path, tally: Tally) -> Ran:
        commands = draw_sequence(self.seed, n=self.commands)
        seed_count = _seed_count(cases_dir)
        steps, stuck = run_sequence(robot, commands, cases_dir, VARIANTS[self.variant],
                                    timeout_s=self.timeout_s, on_event=tally)
        good = sum(s.ending == "success" for s in steps)
        return Ran("success" if not stuck else "hang", reason=f"{good}/{len(steps)} successes",
                   stuck=stuck, detail={"seed_cases": seed_count, "steps": [asdict(s) for s in steps],
                                        "near_copies": near_copies(cases_dir)})


def _seed_count(cases_dir: Path) -> int:
    """The size of the case base the sequence starts from (the shipped cases when it is empty)."""
    from engine.casebase.store import open_user_casebase

    return len(open_user_casebase(cases_dir).cases)


def near_copies(cases_dir: Path) -> list[list[Any]]:
    """The near-copies in the case base after the sequence (`idro cases stats`): [a, b, distance]."""
    from engine.casebase.stats import case_stats
    from engine.casebase.store import CaseBase
    from engine.retain.ids import retain_rules
    from engine.retrieve.features import FeatureModel
    from engine.retrieve.similarity import Retriever

    cb = CaseBase(cases_dir)
    model = FeatureModel.load(cb.directory)
    stats = case_stats(cb.cases, Retriever.from_cases(cb.cases.values(), model), model,
                       float(retain_rules()["near_copy"]))
    return [[p.a, p.b, round(p.distance, 4)] for p in stats.near_copies]


@dataclass
class VariantRun:
    variant: str
    seed_cases: int
    steps: list[Step]
    wall_s: float = 0.0
    error: str = ""
    near_copies: list[list[Any]] = field(default_factory=list)  # [a, b, distance] after the sequence

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> VariantRun:
        return cls(data["variant"], int(data["seed_cases"]), [Step(**s) for s in data["steps"]],
                   float(data.get("wall_s", 0.0)), str(data.get("error", "")),
                   [list(p) for p in data.get("near_copies") or ()])


def campaign(seed: int, *, commands: int = 100, variants: Sequence[str] = tuple(VARIANTS),
             workers: int | None = None, timeout_s: float = 90.0, scheduler: str | None = None,
             workdir: Path | None = None) -> dict[str, VariantRun]:
    """Every variant's sequence on the sweep runner, side by side (`workers` processes;
    0 = this process, one after another; or the Dask `scheduler`)."""
    todo = [VariantJob(v, seed, commands, timeout_s) for v in variants]
    workers = len(todo) if workers is None else workers
    with Runner(scheduler=scheduler, workers=min(workers, len(todo)), scratch=workdir) as runner:
        done = runner.run(todo, ResultsFile(None))
    return {j.variant: _variant_run(j, r) for j, r in zip(todo, done, strict=True)}


def _variant_run(job: VariantJob, result: Result) -> VariantRun:
    steps = [Step(**s) for s in result.detail.get("steps", ())]
    return VariantRun(job.variant, int(result.detail.get("seed_cases", 0)), steps,
                      result.timings.get("wall_s", 0.0),
                      "" if steps else (result.reason or result.ending),
                      [list(p) for p in result.detail.get("near_copies") or ()])


# ---- the figures -------------------------------------------------------------------------------


@dataclass(frozen=True)
class Block:
    first: int  # 1-based number of its first command
    last: int
    successes: int
    questions: int
    demonstrations: int
    cases: int  # the case base's size after its last command
    distance: float | None  # the mean distance of the cases chosen in it


def blocks(steps: Sequence[Step], size: int = BLOCK) -> list[Block]:
    out = []
    for start in range(0, len(steps), size):
        part = steps[start:start + size]
        dists = [s.distance for s in part if s.distance is not None]
        out.append(Block(start + 1, start + len(part), sum(s.ending == "success" for s in part),
                         sum(len(s.questions) for s in part), sum(s.demonstrations for s in part),
                         part[-1].case_count, statistics.fmean(dists) if dists else None))
    return out


@dataclass(frozen=True)
class Half:
    commands: int
    successes: int
    questions: int
    demonstrations: int

    @property
    def burden(self) -> float:
        """Questions plus demonstrations per command."""
        return (self.questions + self.demonstrations) / max(1, self.commands)


def halves(steps: Sequence[Step]) -> tuple[Half, Half]:
    mid = len(steps) // 2

    def half(part: Sequence[Step]) -> Half:
        return Half(len(part), sum(s.ending == "success" for s in part),
                    sum(len(s.questions) for s in part), sum(s.demonstrations for s in part))

    return half(steps[:mid]), half(steps[mid:])


def new_cases(run: VariantRun) -> int:
    return (run.steps[-1].case_count - run.seed_cases) if run.steps else 0


def targets(runs: Mapping[str, VariantRun]) -> dict[str, Any]:
    """The issue's three targets, each with the figures it is judged on."""
    full = runs.get("full")
    out: dict[str, Any] = {}
    if full is None or not full.steps:
        return {"met": False}
    a, b = halves(full.steps)
    out["curve"] = {"first": a.burden, "second": b.burden, "successes": (a.successes, b.successes),
                    "met": b.burden <= a.burden / 2 and b.successes >= a.successes}
    total_full = sum(s.ending == "success" for s in full.steps)
    burden_full = _burden(full.steps)
    abl = {}
    for name, run in runs.items():
        if name not in ABLATIONS:
            continue
        ok = sum(s.ending == "success" for s in run.steps)
        burden = _burden(run.steps)
        abl[name] = {"successes": ok, "burden": burden,
                     "met": bool(run.steps) and (ok < total_full or burden > burden_full)}
    out["ablations"] = abl
    out["full"] = {"successes": total_full, "burden": burden_full}
    out["new_cases"] = {"count": new_cases(full), "met": new_cases(full) <= MAX_NEW_CASES}
    out["near_copies"] = {"count": len(full.near_copies), "met": not full.near_copies}
    out["met"] = (out["curve"]["met"] and all(v["met"] for v in abl.values()) and out["new_cases"]["met"]
                  and out["near_copies"]["met"])
    return out


def _burden(steps: Sequence[Step]) -> float:
    return sum(len(s.questions) + s.demonstrations for s in steps) / max(1, len(steps))


def _cell(v: float | None, fmt: str = ".2f") -> str:
    return "-" if v is None else format(v, fmt)


def full_table(steps: Sequence[Step]) -> str:
    """The full system per block of ten, one figure per column."""
    rows = ["| commands | successes | questions | demonstrations | cases after | mean distance |",
            "|---|---|---|---|---|---|"]
    rows += [f"| {b.first}–{b.last} | {b.successes} | {b.questions} | {b.demonstrations} | {b.cases} | "
             f"{_cell(b.distance, '.3f')} |" for b in blocks(steps)]
    return "\n".join(rows)


def asked(steps: Sequence[Step]) -> str:
    """The questions by the rule or action that asked them, in each half."""
    mid = len(steps) // 2
    parts = []
    for label, part in (("1–50", steps[:mid]), ("51–100", steps[mid:])):
        c = Counter(r for s in part for r in s.asked_by)
        d = sum(s.demonstrations for s in part)
        what = ", ".join(f"{r} {n}" for r, n in c.most_common()) or "none"
        parts.append(f"{label}: {what}; demonstrations {d}")
    return "; ".join(parts)


def block_table(runs: Mapping[str, VariantRun]) -> str:
    """Per block of ten: successes / questions / demonstrations / cases / distance, per variant."""
    names = list(runs)
    head = "| commands | " + " | ".join(names) + " |"
    sep = "|---|" + "|".join("---" for _ in names) + "|"
    per = {n: blocks(runs[n].steps) for n in names}
    rows = []
    for i in range(max((len(b) for b in per.values()), default=0)):
        cells = []
        label = ""
        for n in names:
            if i >= len(per[n]):
                cells.append("")
                continue
            b = per[n][i]
            label = label or f"{b.first}–{b.last}"
            cells.append(f"{b.successes} · {b.questions} · {b.demonstrations} · {b.cases} · "
                         f"{_cell(b.distance)}")
        rows.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n".join([head, sep, *rows])


def summary_table(runs: Mapping[str, VariantRun]) -> str:
    cols = ("variant", "successes 1–50", "51–100", "questions 1–50", "51–100", "demos 1–50", "51–100",
            "(q+d)/cmd 1–50", "51–100", "refused", "wrong", "new cases", "near-copies", "updates",
            "from preferences", "mean distance")
    rows = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for name, run in runs.items():
        a, b = halves(run.steps)
        dists = [s.distance for s in run.steps if s.distance is not None]
        cells = [name, a.successes, b.successes, a.questions, b.questions, a.demonstrations,
                 b.demonstrations, f"{a.burden:.2f}", f"{b.burden:.2f}",
                 sum(s.ending == "refused" for s in run.steps),
                 sum(s.ending in ("wrong", "misread") for s in run.steps), new_cases(run),
                 len(run.near_copies), sum(s.retained == "updated" for s in run.steps),
                 sum(s.preferred for s in run.steps),
                 _cell(statistics.fmean(dists) if dists else None, ".3f")]
        rows.append("| " + " | ".join(map(str, cells)) + " |")
    return "\n".join(rows)


def plot(runs: Mapping[str, VariantRun], path: Path) -> None:
    """Four panels per block of ten: successes, questions + demonstrations, cases, distance."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(10, 7), sharex=True)
    panels = ((axes[0][0], "successes per block", lambda b: b.successes),
              (axes[0][1], "questions + demonstrations per block", lambda b: b.questions + b.demonstrations),
              (axes[1][0], "cases in the case base", lambda b: b.cases),
              (axes[1][1], "mean distance of the chosen case", lambda b: b.distance))
    styles = {"full": ("black", "-", "o"), "no retain": ("tab:blue", "--", "s"),
              "no preferences": ("tab:green", "-.", "^"), "replay": ("tab:red", ":", "v"),
              "no retain + no preferences": ("tab:gray", "--", "x")}
    for name, run in runs.items():
        bs = blocks(run.steps)
        xs = [b.last for b in bs]
        color, line, marker = styles.get(name, ("gray", "-", "."))
        for ax, _, value in panels:
            ys = [value(b) for b in bs]
            ax.plot(xs, [float("nan") if y is None else y for y in ys], color=color, linestyle=line,
                    marker=marker, label=name)
    for ax, title, _ in panels:
        ax.set_title(title, fontsize=10)
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("commands")
    axes[0][1].legend(fontsize=8)
    fig.suptitle("IDRO learning curve: 100 household commands on one case base, per block of ten")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def report(runs: Mapping[str, VariantRun], seed: int, wall_s: float) -> str:
    t = targets(runs)
    full = runs.get("full")
    lines = [f"Learning curve: seed {seed}, {wall_s:.0f} s wall", "", summary_table(runs), ""]
    if full is not None:
        lines += ["Full system per block:", "", full_table(full.steps), "",
                  f"Full system, questions by rule: {asked(full.steps)}", ""]
    lines += ["Per block of ten (successes, questions, demonstrations, cases after the block, mean "
              "distance of the chosen case):", "", block_table(runs), ""]
    lines += _target_lines(t)
    for name, run in runs.items():
        if run.error:
            lines.append(f"{name}: {run.error}")
        if run.near_copies:
            pairs = ", ".join(f"{a} ~ {b} ({d:.3f})" for a, b, d in run.near_copies)
            lines.append(f"{name}: near-copies: {pairs}")
        bad = [s for s in run.steps if s.ending != "success"]
        if bad:
            lines.append(f"{name}: not successful:")
            lines += [f"  {s.index + 1:3d} {s.text!r} ({s.speaker}): {s.ending}: {s.reason[:160]}"
                      for s in bad]
    return "\n".join(lines)


def _target_lines(t: Mapping[str, Any]) -> list[str]:
    if "curve" not in t:
        return ["Targets: no run of the full system."]
    c = t["curve"]
    out = [f"- Questions + demonstrations per command: {c['first']:.2f} over commands 1–50, "
           f"{c['second']:.2f} over 51–100 (target ≤ {c['first'] / 2:.2f}), successes "
           f"{c['successes'][0]} then {c['successes'][1]} (target: no fewer): "
           f"**{'met' if c['met'] else 'NOT met'}**."]
    f = t["full"]
    for name, a in t["ablations"].items():
        out.append(f"- {name}: {a['successes']} successes, {a['burden']:.2f} questions + demonstrations "
                   f"per command (full system: {f['successes']}, {f['burden']:.2f}): "
                   f"**{'worse than the full system' if a['met'] else 'NOT worse'}**.")
    n = t["new_cases"]
    out.append(f"- New cases after the sequence: {n['count']} (target ≤ {MAX_NEW_CASES}): "
               f"**{'met' if n['met'] else 'NOT met'}**.")
    nc = t["near_copies"]
    out.append(f"- Near-copies after the sequence (`idro cases stats`: two cases of a task closer than "
               f"rules/retain.yaml's near_copy): {nc['count']} (target 0): "
               f"**{'met' if nc['met'] else 'NOT met'}**.")
    return out


def write_docs(runs: Mapping[str, VariantRun], seed: int, wall_s: float, command: str, path: Path,
               png: Path, where: str, load_avg: float | None = None) -> None:
    """Replace (or append) the learning section of `path` (a benchmarks.md) and draw `png`."""
    plot(runs, png)
    full = runs.get("full")
    n = len(full.steps) if full else 0
    taught = sorted({s.taught for s in full.steps if s.taught}) if full else []
    load = f", load average {load_avg:.1f}" if load_avg is not None else ""
    intro = (f"`{command}` ({n} commands, seed {seed}, {wall_s / 60:.1f} min wall; the {len(runs)} variants "
             f"ran side by side in {where} on a {os.cpu_count()}-CPU box{load}).")
    plan = load_plan()
    rules = ("The commands run in order on one session and one case base, a fresh copy of the shipped "
             f"cases ({full.seed_cases if full else '?'}). {n - sum(t.commands for t in plan.taught)} come "
             f"from the generality grid (mixed speakers, rooms, times, objects, phrasings): "
             f"{round(100 * plan.habit_share)}% of them are the household's {plan.habits} habits (a grid "
             "run -- task, object or place, speaker, room -- said again in a fresh phrasing at a fresh "
             "time; one pinned: the son's coke of Fig. 7), the rest one-off grid draws. "
             f"{sum(t.commands for t in plan.taught)} name {len(taught)} tasks no shipped case covers "
             f"({', '.join(taught)}), first said before command {plan.teach_before}; "
             "`sweeps/learning.yaml` holds their phrasings and demonstrations. Before each "
             "command the world is reset and the speaker, room and time change; the case base and the "
             "learned preferences stay. The householder answers \"yes\" to a question and gives the "
             "demonstration whenever asked to be taught. A success is a run that ends in success having "
             "acted on what the command names (the object, door, room, person; the speaker for \"me\"): "
             "one that did something else is `wrong`. Questions exclude the request for a demonstration, "
             "counted as a demonstration; `from preferences` counts the decisions the user model took "
             "from a learned preference instead of asking; `near-copies` counts the pairs of cases of "
             "a task closer than rules/retain.yaml's near_copy after the sequence (`idro cases stats`). "
             "Variants: `no retain` keeps and updates no "
             "performed case, "
             "`no preferences` learns no user preference, `replay` reuses the nearest case as it is "
             "(no role binding, no cognitive models); `no retain + no preferences` is not one of the "
             "three ablations: it shows what the two cover for each other.")
    body = [SECTION, "", textwrap.fill(intro, 96), "", textwrap.fill(rules, 96), "",
            summary_table(runs), ""]
    if full is not None:
        body += ["The full system per block of ten:", "", full_table(full.steps), "",
                 textwrap.fill(f"Its questions by the rule or action that asked them: "
                               f"{asked(full.steps)}.", 96), ""]
    body += ["Every variant per block of ten (successes, questions, demonstrations, cases after the "
             "block, mean distance of the chosen case):", "", block_table(runs), "",
             *_target_lines(targets(runs)), "", f"![learning curve]({png.name})"]
    replace_section(path, SECTION, body)
