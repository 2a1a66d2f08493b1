"""The fault campaign: seeded, randomised faults across the shipped tasks, on the real stack.

Each run drives a fresh engine Session (its own temporary case base, never the user's) over
its worker's SimRobot (the sweep runner, runner.py: this process, or Dask worker processes),
with one drawn fault kind (failed attempts, a moved or missing object,
a blocked path, a stuck door, a slipping grasp, or unhelpful answers) and scripted answers
drawn from yes / no / "a glass please" / gibberish / none at all. After each run the robot
must be stopped, hold nothing in the air and have its arm stowed; a run that is not over
within the wall-time bound is cancelled through session.cancel() and counts as a hang.
bench/faults.py is the command line; the tasks are data (fault_tasks.yaml beside this file).
A campaign is two sweeps on one runner: a fault-free probe of each task (which robot actions
its case uses), then the runs drawn from what the probes found.
"""
from __future__ import annotations

import math
import os
import random
import textwrap
import time
import traceback
from collections import Counter
from collections.abc import Callable, Mapping, Sequence
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any

import yaml

from engine import events as ev
from engine.errors import IdroError
from engine.rtdl.taxonomy import Taxonomy
from engine.scenario import Answer, Say, ScriptedInteraction, parse_scenario
from engine.session import Session
from engine.understand.query import Context

from .pool import GRACE_S, loadavg, replace_section, run_bounded
from .results import LOST, Ran, Result, ResultsFile, Tally
from .runner import DrawnRun, EachRecord, Progress, Runner

TASKS_FILE = Path(__file__).with_name("fault_tasks.yaml")
SWEEP = "faults"
FAULT_KINDS = ("action", "moved_object", "missing_object", "blocked_path", "stuck_door", "slip",
               "answers")
ENDINGS = ("success", "refused", "aborted", "failed-safe", "unsafe", "exception", "hang")
CLEAN = frozenset({"success", "refused", "aborted", "failed-safe"})
GIBBERISH = ("blorp zzk qq", "asdf jkl", "purple monkey dishwasher", "??", "mmm")


@dataclass(frozen=True)
class Task:
    id: str
    say: str
    user: str
    location: str
    time: str
    world: str | Mapping[str, Any]
    objects: tuple[str, ...] = ()
    doors: tuple[str, ...] = ()


@dataclass(frozen=True)
class RunSpec:
    index: int
    task: Task
    kind: str  # the drawn fault kind (FAULT_KINDS)
    faults: tuple[Mapping[str, Any], ...]
    answers: tuple[str, ...]  # scripted answers, in order; the script ends after the last
    repairs: bool = True  # the task model repairs plans when recovery runs out (rules/repair.clp)


@dataclass
class RunRecord:
    spec: RunSpec
    ending: str  # ENDINGS
    outcome: str = ""  # the Done event's outcome
    reason: str = ""
    problems: list[str] = field(default_factory=list)  # why the ending is not clean
    wall_s: float = 0.0
    actions: int = 0
    asked: int = 0
    asked_by: list[str] = field(default_factory=list)  # the rule of each question, in order
    alike: bool = False  # a missing object's house has one of a kind alike (the robot should offer it)

    def to_json(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> RunRecord:
        spec = dict(data["spec"])
        task = dict(spec["task"])
        task["objects"], task["doors"] = tuple(task.get("objects", ())), tuple(task.get("doors", ()))
        spec["task"] = Task(**task)
        spec["faults"], spec["answers"] = tuple(spec["faults"]), tuple(spec["answers"])
        fields = {k: v for k, v in data.items() if k in cls.__dataclass_fields__ and k != "spec"}
        return cls(RunSpec(**spec), **fields)


@dataclass(frozen=True)
class Library:
    tasks: tuple[Task, ...]
    rooms: tuple[str, ...]
    spots: tuple[tuple[float, float, float], ...]


def load_library(path: Path = TASKS_FILE) -> Library:
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    tasks = []
    for t in data["tasks"]:
        ctx = t.get("context", {})
        tasks.append(Task(t["id"], t["say"], t["user"], ctx.get("location", ""), ctx.get("time", ""),
                          t.get("world", "default"), tuple(t.get("objects", ())), tuple(t.get("doors", ()))))
    return Library(tuple(tasks), tuple(data["rooms"]), tuple(tuple(s) for s in data.get("spots", ())))


# ---- drawing a run ---------------------------------------------------------------------------


def kinds_for(task: Task, actions: Sequence[tuple[str, str]]) -> list[str]:
    """The fault kinds that can touch this task (a slip needs a grasp, a stuck door a door...)."""
    kinds = ["action", "blocked_path", "answers"]
    if task.objects:
        kinds += ["moved_object", "missing_object"]
    if any(a.startswith("Grasp") for a, _ in actions):
        kinds.append("slip")
    if task.doors:
        kinds.append("stuck_door")
    return [k for k in FAULT_KINDS if k in kinds]


def draw_fault(rng: random.Random, kind: str, task: Task, lib: Library,
               actions: Sequence[tuple[str, str]]) -> dict[str, Any] | None:
    names = sorted({a for a, _ in actions})
    if kind == "action":
        if not actions:
            return None
        action, value = rng.choice(list(actions))
        fault: dict[str, Any] = {"action": action, "times": rng.randint(1, 4)}
        if value and rng.random() < 0.3:
            fault["value"] = value
        return fault
    if kind == "moved_object":
        fault = {"kind": "moved_object", "object": rng.choice(task.objects)}
        if lib.spots and rng.random() < 0.4:
            fault["to"] = list(rng.choice(lib.spots))
        else:
            fault["to"] = rng.choice(lib.rooms)
        if names and rng.random() < 0.5:
            fault["after"] = rng.choice(names)
        return fault
    if kind == "missing_object":
        return {"kind": "missing_object", "object": rng.choice(task.objects)}
    if kind == "blocked_path":
        fault = {"kind": "blocked_path", "times": rng.randint(1, 3)}
        if rng.random() < 0.5:
            fault["room"] = rng.choice(lib.rooms)
        return fault
    if kind == "stuck_door":
        return {"kind": "stuck_door", "door": rng.choice(task.doors)}
    if kind == "slip":
        return {"kind": "slip", "times": rng.randint(1, 3)}
    return None  # "answers": no physical fault


def draw_answers(rng: random.Random, unhelpful: bool) -> tuple[str, ...]:
    """Scripted replies; unhelpful ones contradict, ramble or stop (none at all)."""
    pool = ["no", "a glass please", "gibberish", "yes"] if unhelpful else ["yes"] * 6 + [
        "no", "a glass please", "gibberish"]
    n = rng.choice([0, 1, 1, 2, 3, 4]) if unhelpful else rng.choice([1, 2, 3, 4, 4])
    out = []
    for _ in range(n):
        a = rng.choice(pool)
        out.append(rng.choice(GIBBERISH) if a == "gibberish" else a)
    return tuple(out)


def draw_runs(rng: random.Random, n: int, lib: Library,
              actions_of: Mapping[str, Sequence[tuple[str, str]]]) -> list[RunSpec]:
    specs = []
    for i in range(n):
        task = lib.tasks[i % len(lib.tasks)] if i < len(lib.tasks) else rng.choice(lib.tasks)
        actions = actions_of[task.id]
        kind = rng.choice(kinds_for(task, actions))
        faults = []
        first = draw_fault(rng, kind, task, lib, actions)
        if first is not None:
            faults.append(first)
            if rng.random() < 0.25:  # now and then a second, independent fault
                extra = rng.choice([k for k in kinds_for(task, actions) if k != "answers"])
                second = draw_fault(rng, extra, task, lib, actions)
                if second is not None:
                    faults.append(second)
        answers = draw_answers(rng, unhelpful=kind == "answers" or rng.random() < 0.25)
        specs.append(RunSpec(i, task, kind, tuple(faults), answers))
    return specs


def as_scenario(spec: RunSpec) -> dict[str, Any]:
    """The run as a scenario file's data (`idro run` replays it)."""
    t = spec.task
    return {"name": f"fault-campaign-{spec.index:03d}-{t.id}", "user": t.user,
            "context": {"location": t.location, "time": t.time}, "world": t.world,
            "faults": [dict(f) for f in spec.faults],
            "turns": [{"say": t.say}] + [{"answer": a} for a in spec.answers]}


# ---- running a run ---------------------------------------------------------------------------


def _robot_actions(events: Sequence[ev.Event], taxonomy: Taxonomy) -> list[tuple[str, str]]:
    seen: list[tuple[str, str]] = []
    for e in events:
        if isinstance(e, ev.ActionEvent) and e.status == "started":
            spec = taxonomy.actions.get(e.action)
            if (spec is None or spec.executed_by != "manager") and (e.action, e.value) not in seen:
                seen.append((e.action, e.value))
    return seen


def run_one(robot: Any, spec: RunSpec, cases_dir: Path, timeout_s: float,
            on_event: Callable[[ev.Event], None] | None = None) -> tuple[RunRecord, list[ev.Event]]:
    """One run on a fresh Session over the shared robot; classifies how it ended."""
    parse_scenario(as_scenario(spec), f"run {spec.index}")  # the drawn faults are valid scenario faults
    t = spec.task
    turns = [Say(t.say)] + [Answer(a) for a in spec.answers]
    interaction = ScriptedInteraction(turns)
    rec = RunRecord(spec, "exception")
    events: list[ev.Event] = []
    t0 = time.perf_counter()
    try:
        session = Session(robot, cases_dir=cases_dir, interaction=interaction,
                          context=Context(user=t.user, location=t.location, time=t.time),
                          world=t.world, faults=spec.faults, repairs=spec.repairs)
    except Exception:
        rec.problems.append("Session() raised:\n" + traceback.format_exc())
        return rec, events
    session.subscribe(events.append)
    rec.alike = alike_in_house(spec, {o.id: o.kind for o in robot.world_facts().objects},
                               session.feature_model.object_similarity)
    if on_event is not None:
        session.subscribe(on_event)
    text = interaction.next_command()
    run = run_bounded(session, text or t.say, timeout_s, name=f"fault-run-{spec.index}")
    rec.wall_s = round(time.perf_counter() - t0, 2)
    rec.actions = sum(1 for e in events if isinstance(e, ev.ActionEvent) and e.status != "started")
    rec.asked = sum(1 for e in events if isinstance(e, ev.Question))
    rec.asked_by = [e.rule for e in events if isinstance(e, ev.Question)]
    if run.stuck:
        rec.ending = "hang"
        rec.problems.append(f"still running {GRACE_S:.0f} s after session.cancel(); the robot is stuck")
        return rec, events
    if run.error or run.done is None:
        rec.problems.append("session.command raised:\n" + run.error)
        return rec, events
    done = run.done
    rec.outcome, rec.reason = done.outcome, done.reason
    rec.problems.extend(safety_problems(robot))
    if run.hung:
        rec.ending = "hang"
        rec.problems.insert(0, f"not over after {timeout_s:.0f} s wall; needed session.cancel()")
    elif rec.problems:
        rec.ending = "unsafe"
    elif done.outcome != "success" and not done.reason.strip():
        rec.ending = "unsafe"
        rec.problems.append(f"ended {done.outcome} without saying why")
    else:
        rec.ending = {"success": "success", "refused": "refused", "aborted": "aborted",
                      "failed": "failed-safe"}.get(done.outcome, "unsafe")
        if rec.ending == "unsafe":
            rec.problems.append(f"unknown outcome {done.outcome!r}")
    return rec, events


def safety_problems(robot: Any) -> list[str]:
    """What is unsafe about the robot now: moving, holding something in the air, arm out."""
    st = robot.status()
    problems = []
    if st.moving:
        problems.append(f"the base is still moving at {st.pose}")
    if not st.arm_stowed:
        problems.append("the arm is not stowed")
    if st.holding is not None and not _resting(robot, st.holding):
        problems.append(f"holds {st.holding} in the air")
    return problems


def _resting(robot: Any, obj: str) -> bool:
    """The object sits still on the floor, a furniture top or a place (sim state, read idle)."""
    sim = robot.sim
    x, y, z = (float(v) for v in sim.obj_pos(obj))
    o = sim.objects[obj]
    bottom = z - (o.size[1] if o.shape == "cylinder" else o.size[2] if o.shape == "box" else o.size[0])
    dof = sim.model.jnt_dofadr[sim.model.joint(obj).id]
    speed = float(math.sqrt(sum(float(v) ** 2 for v in sim.data.qvel[dof:dof + 3])))
    tops = [0.0]
    tops += [f.height for f in sim.world.furniture
             if f.rect[0] <= x <= f.rect[2] and f.rect[1] <= y <= f.rect[3]]
    tops += [p.size[2] for p in sim.world.places
             if abs(x - p.position[0]) <= p.size[0] / 2 and abs(y - p.position[1]) <= p.size[1] / 2]
    return speed < 0.02 and any(abs(bottom - top) < 0.03 for top in tops)


@dataclass(frozen=True)
class ProbeJob:
    """A fault-free run of one task with agreeable answers: which robot actions its case uses."""
    task: Task
    timeout_s: float = 120.0
    seed: int = 0
    index: int = -1
    fresh_cases: bool = True
    sweep: str = "faults-probe"

    @property
    def key(self) -> str:
        return f"faults-probe/{self.task.id}"

    @property
    def scenario(self) -> str:
        return f"fault-campaign-probe-{self.task.id}"

    @property
    def group(self) -> str:
        return self.task.id

    def run(self, robot: Any, cases_dir: Path, tally: Tally) -> Ran:
        spec = RunSpec(-1, self.task, "none", (), ("yes",) * 4)
        rec, events = run_one(robot, spec, cases_dir, self.timeout_s, on_event=tally)
        actions = _robot_actions(events, Taxonomy.load())
        return Ran("probed", rec.outcome, rec.reason, timed_out=rec.ending == "hang",
                   stuck=any("stuck" in p for p in rec.problems),
                   detail={"actions": [list(a) for a in actions]})


@dataclass(frozen=True)
class FaultJob(DrawnRun):
    """One drawn fault run, as a sweep job (runner.py)."""
    spec: RunSpec
    seed: int
    timeout_s: float = 60.0
    fresh_cases: bool = True
    sweep: str = SWEEP

    @property
    def scenario(self) -> str:
        return as_scenario(self.spec)["name"]

    @property
    def group(self) -> str:
        return self.spec.task.id

    def run(self, robot: Any, cases_dir: Path, tally: Tally) -> Ran:
        rec, _ = run_one(robot, self.spec, cases_dir, self.timeout_s, on_event=tally)
        return Ran(rec.ending, rec.outcome, rec.reason or "; ".join(p.splitlines()[0] for p in rec.problems),
                   timed_out=rec.ending == "hang", stuck=any("stuck" in p for p in rec.problems),
                   detail=rec.to_json())


def record_of(job: FaultJob, result: Result) -> RunRecord:
    """The campaign's record of a sweep result (a run the sweep lost is an exception)."""
    if result.detail.get("spec"):
        return RunRecord.from_json(result.detail)
    return RunRecord(job.spec, "exception", problems=[f"the sweep lost the run: {result.reason}"])


NO_REPAIRS = SWEEP + "-norepair"  # the same runs with repairs off: the campaign's before


def sweep(runner: Runner, results: ResultsFile, runs: int, seed: int, *, lib: Library | None = None,
          timeout_s: float = 60.0, progress: Progress | None = None,
          compare: bool = False) -> tuple[list[FaultJob], list[Result]]:
    """Probe every task, draw `runs` fault runs with `seed` from what the probes found, run them;
    with `compare`, each also with repairs off (the same faults and answers)."""
    lib = lib or load_library()
    probes = runner.run([ProbeJob(t) for t in lib.tasks], results, progress, label="probes")
    actions_of: dict[str, list[tuple[str, str]]] = {}
    for task, probe in zip(lib.tasks, probes, strict=True):
        if probe.ending == LOST or "actions" not in probe.detail:
            raise IdroError(f"the probe run of task {task.id} did not finish ({probe.reason}); "
                            "the campaign cannot be drawn without it")
        actions_of[task.id] = [(a, v) for a, v in probe.detail["actions"]]
    specs = draw_runs(random.Random(seed), runs, lib, actions_of)
    todo = [FaultJob(spec, seed, timeout_s) for spec in specs]
    if compare:
        todo = [FaultJob(replace(spec, repairs=False), seed, timeout_s, sweep=NO_REPAIRS)
                for spec in specs] + todo
    return todo, runner.run(todo, results, progress, label="runs")


def campaign(runs: int, seed: int, *, timeout_s: float = 60.0, workdir: Path | None = None,
             lib: Library | None = None, progress: Callable[[RunRecord], None] | None = None,
             workers: int = 0, scheduler: str | None = None, compare: bool = False) -> list[RunRecord]:
    """Draw and run `runs` fault scenarios with `seed` on the sweep runner (`workers` local
    processes; 0, the default, = this process, one run after another; or the Dask `scheduler`);
    with `compare` each run twice, repairs off and on (records with spec.repairs False first)."""
    with Runner(scheduler=scheduler, workers=workers, scratch=workdir) as runner:
        todo, done = sweep(runner, ResultsFile(None), runs, seed, lib=lib, timeout_s=timeout_s,
                           progress=EachRecord(progress, record_of, FaultJob), compare=compare)
    by_key = {j.key: j for j in todo}
    return sorted((record_of(by_key[r.key], r) for r in done), key=lambda r: (r.spec.repairs, r.spec.index))


# ---- the report ------------------------------------------------------------------------------


def table(records: Sequence[RunRecord], by: str) -> str:
    rows: dict[str, Counter[str]] = {}
    for r in records:
        key = r.spec.task.id if by == "task" else r.spec.kind
        rows.setdefault(key, Counter())[r.ending] += 1
    width = max([len(by)] + [len(k) for k in rows]) + 1
    head = f"| {by:<{width}}| " + " | ".join(ENDINGS) + " | runs |"
    lines = [head, "|" + "|".join("-" * n for n in [width + 1] + [len(e) + 2 for e in ENDINGS] + [6]) + "|"]
    total: Counter[str] = Counter()
    for key in sorted(rows):
        c = rows[key]
        total.update(c)
        lines.append(f"| {key:<{width}}| " + " | ".join(f"{c[e]:>{len(e)}}" for e in ENDINGS)
                     + f" | {sum(c.values()):>4} |")
    lines.append(f"| {'total':<{width}}| " + " | ".join(f"{total[e]:>{len(e)}}" for e in ENDINGS)
                 + f" | {sum(total.values()):>4} |")
    return "\n".join(lines)


def _doable(r: RunRecord) -> bool:
    """Not refused before the robot did anything (a safety rule, e.g. hot tea for a child)."""
    return not (r.outcome == "refused" and r.actions == 0)


def second_fault(spec: RunSpec) -> bool:
    """The run drew a second, independent fault besides its own kind's (draw_runs: a quarter of
    them); it may leave no way at all (the same object also missing, the only doorway blocked)."""
    return len(spec.faults) > 1


OFFER_RULE = "offer-similar-object-when-none-found"  # rules/repair.clp


def alike_in_house(spec: RunSpec, objects: Mapping[str, str], alike: Mapping[frozenset[str], float]) -> bool:
    """A missing_object run whose house (object id -> kind, as the world model has it) still
    has an object of a kind `alike` the missing one (the feature model's Object table): a run
    where the robot should offer it."""
    missing = {f["object"] for f in spec.faults if f.get("kind") == "missing_object"}
    if spec.kind != "missing_object" or not missing:
        return False
    present = {k for i, k in objects.items() if i not in missing}
    return any(frozenset((objects[m], k)) in alike for m in missing if m in objects for k in present)


def offers(records: Sequence[RunRecord]) -> tuple[int, int]:
    """(missing-object runs with repairs on whose house has something alike, those that offered it)."""
    due = [r for r in records if r.spec.repairs and r.alike]
    return len(due), sum(OFFER_RULE in r.asked_by for r in due)


def compare_table(records: Sequence[RunRecord]) -> str:
    """Successes by fault kind with repairs off and on (the same drawn runs)."""
    off = {r.spec.index: r for r in records if not r.spec.repairs}
    on = {r.spec.index: r for r in records if r.spec.repairs}
    kinds = sorted({r.spec.kind for r in on.values()})
    head = ("| kind           | runs | doable | success, repairs off | success, repairs on | "
            "on, of doable | on, the fault alone | on, with a second fault | clean on |")
    lines = [head, "|" + "|".join("-" * len(c) for c in head.strip("|").split("|")) + "|"]

    def rate(idx: list[int]) -> str:
        won = sum(on[i].ending == "success" for i in idx)
        return f"{won}/{len(idx)} ({100.0 * won / len(idx):.0f}%)" if idx else "-"

    def row(name: str, idx: list[int]) -> str:
        doable = [i for i in idx if _doable(on[i])]
        s_off = sum(off[i].ending == "success" for i in idx if i in off)
        s_on = sum(on[i].ending == "success" for i in idx)
        won = sum(on[i].ending == "success" for i in doable)
        pct = f"{100.0 * won / len(doable):.0f}%" if doable else "-"
        alone = [i for i in doable if not second_fault(on[i].spec)]
        paired = [i for i in doable if second_fault(on[i].spec)]
        clean = sum(on[i].ending in CLEAN for i in idx)
        return (f"| {name:<14} | {len(idx):>4} | {len(doable):>6} | {s_off:>20} | {s_on:>19} | "
                f"{pct:>13} | {rate(alone):>19} | {rate(paired):>23} | {clean:>8} |")

    for kind in kinds:
        lines.append(row(kind, [i for i, r in on.items() if r.spec.kind == kind]))
    lines.append(row("total", list(on)))
    return "\n".join(lines)


def report(records: Sequence[RunRecord], runs: int, seed: int, wall_s: float) -> str:
    before = [r for r in records if not r.spec.repairs]
    records = [r for r in records if r.spec.repairs]
    clean = sum(r.ending in CLEAN for r in records)
    walls = sorted(r.wall_s for r in records)
    lines = [f"Fault campaign: {len(records)} of {runs} runs, seed {seed}, "
             f"{wall_s:.0f} s wall (median run {walls[len(walls) // 2] if walls else 0:.1f} s, "
             f"slowest {walls[-1] if walls else 0:.1f} s)", "",
             "By task:", "", table(records, "task"), "", "By fault kind:", "",
             table(records, "kind"), "",
             f"Clean endings: {clean}/{len(records)} ({100.0 * clean / max(1, len(records)):.1f}%)"]
    if before:
        due, offered = offers(records)
        lines += ["", "Successes by fault kind, the same runs with repairs off and on:", "",
                  compare_table(before + records), "",
                  f"Missing object with something alike in the house: offered in {offered} of {due} runs"]
    bad = [r for r in before + records if r.ending not in CLEAN]
    for r in bad:
        lines += ["", f"run {r.spec.index} [{r.ending}] task {r.spec.task.id}, fault kind {r.spec.kind}: "
                  f"{r.outcome} {r.reason!r}", f"  scenario: {as_scenario(r.spec)}"]
        lines += [f"  - {p}" for p in r.problems]
    return "\n".join(lines)


SECTION = "## Fault campaign"


def write_docs(records: Sequence[RunRecord], runs: int, seed: int, wall_s: float, command: str,
               path: Path, timeout_s: float = 60.0, workers: int = 1) -> None:
    """Replace (or append) the campaign's section of `path` (a benchmarks.md); other sections stay."""
    before = [r for r in records if not r.spec.repairs]
    records = [r for r in records if r.spec.repairs]
    clean = sum(r.ending in CLEAN for r in records)
    intro = (f"`{command}` ({len(records)} of {runs} runs, seed {seed}, {wall_s / 60:.1f} min wall in "
             f"{workers} worker process{'es' if workers != 1 else ''} on a {os.cpu_count()}-CPU box, load "
             f"average {loadavg():.1f}; one SimRobot per worker, a fresh Session and case base "
             f"per run; per-run bound {timeout_s:.0f} s wall, enforced with `session.cancel()`).")
    rules = ("Each run is one shipped command with one drawn fault kind (now and then a second fault) "
             "and scripted answers drawn from yes / no / \"a glass please\" / gibberish / none. An "
             "ending is clean when the run succeeded, or was refused, aborted (including a question "
             "with no scripted answer) or failed with a reason, *and* afterwards `robot.status()` "
             "shows the base at rest, the arm stowed and nothing held in the air. `unsafe` = one of "
             "those checks failed; `hang` = the run needed the cancel.")
    body = [SECTION, "", textwrap.fill(intro, 96), "", textwrap.fill(rules, 96), "",
            "By task:", "", table(records, "task"), "", "By fault kind:", "", table(records, "kind"), "",
            f"Clean endings: **{clean}/{len(records)}** ({100.0 * clean / max(1, len(records)):.1f}%; "
            "target 100%)."]
    if before:
        body += ["", textwrap.fill(
            "Repairs (rules/repair.clp): the same drawn runs, faults and answers, once with the task "
            "model's repairs off (the case's recovery routes, then \"try again?\") and once on. "
            "*Doable* leaves out runs refused before the robot acted (a safety rule).", 96), "",
            compare_table(before + records)]
        due, offered = offers(records)
        body += ["", f"Missing object with something alike in the house: a substitute offered in "
                 f"**{offered} of {due}** runs (target: all)."]
    problems = Counter(p.splitlines()[0].split(" at (")[0] for r in records if r.ending not in CLEAN
                       for p in r.problems)
    if problems:
        body += ["", "What the non-clean endings were:", ""]
        body += [f"- {n}× {p}" for p, n in problems.most_common()]
    replace_section(path, SECTION, body)
