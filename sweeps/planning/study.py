"""Planning time: IDRO's case-based planner against GTPyhop (HTN) and PDDL planners.

Every system gets the same problems ("bring me a coke": the coke in room A, the user in the
room B farthest from it) in houses of R rooms holding O objects, and every plan goes through
the same validator (validate.py). Times are medians of several runs of the planning call
alone: building the world model / state / PDDL problem is not timed (a robot holds its world
model already). Fast Downward and pyperplan run in a child process each time, killed at the
time bound (recorded as a timeout, i.e. unsolved). GTPyhop, Unified Planning and matplotlib
load only inside the calls that use them. bench/planners.py is the command line.
"""
from __future__ import annotations

import multiprocessing as mp
import os
import resource
import signal
import statistics
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from sweeps.planning.houses import COMMAND, USER, Problem, make_house
from sweeps.planning.validate import Step, validate

SECTION = "## Planning time vs HTN and PDDL"
FULL_SIZES = [(r, o) for r in (5, 20, 100) for o in (10, 100, 1000)]
QUICK_SIZES = [(5, 10), (20, 100)]
SYSTEMS = ("idro", "idro-core", "gtpyhop", "fast-downward", "pyperplan")
TITLES = {"idro": "IDRO", "idro-core": "IDRO w/o CLIPS adapt", "gtpyhop": "GTPyhop (HTN)",
          "fast-downward": "Fast Downward lama-first", "pyperplan": "pyperplan"}
MEMORY_LIMIT = 8 << 30  # bytes of address space a PDDL child may take


@dataclass
class Cell:
    """One system on one problem: each run's time (ms) and what came of it."""

    system: str
    size: tuple[int, int]
    times_ms: list[float] = field(default_factory=list)
    solved: int = 0
    runs: int = 0
    length: int | None = None
    failure: str = ""  # timeout | invalid: ... | memout | unsolvable ...

    @property
    def median_ms(self) -> float | None:
        return statistics.median(self.times_ms) if self.times_ms else None

    def record(self, ms: float, steps: Sequence[Step] | None, problem: Problem, status: str = "") -> None:
        self.runs += 1
        if steps is None:
            self.failure = status or "no plan"
            return
        verdict = validate(problem, steps)
        if not verdict.ok:
            self.failure = f"invalid: {verdict.reason}"
            return
        self.solved += 1
        self.times_ms.append(ms)
        self.length = verdict.length


# ---- IDRO and GTPyhop run in this process -------------------------------------------------

class IdroRunner:
    """One IDRO planner kept for the whole study, as a robot keeps it between commands.

    `system` "idro" is engine.preview.Previewer (understand, retrieve, CLIPS adaptation, route);
    "idro-core" is the same road without the cognitive models (idro_side.py's
    LocalPlanner), to show what adaptation costs.
    """

    def __init__(self, system: str = "idro", n_cases: int = 1000) -> None:
        from engine.understand.query import Context
        from sweeps.planning.idro_side import LocalPlanner, make_cases, make_planner

        cases = make_cases(n_cases)
        self.system = system
        if system == "idro":
            previewer, self.label = make_planner(cases)
            self.plan = previewer.preview
        else:
            local = LocalPlanner(cases)
            self.plan, self.label = local.plan, local.label
        self.cold_ms: dict[tuple[int, int], float] = {}
        self.asking: dict[tuple[int, int], int] = {}  # plans that would ask the user first
        self.plans = 0
        # (size, median ms there first, plans made since, median ms there again at the end)
        self.drift: tuple[tuple[int, int], float | None, int, float | None] | None = None
        # A robot has its lexicon, rules and index loaded before the first command: warm up once.
        warm = make_house(3, 2, seed=99)
        self.plan(COMMAND, Context(user=USER, location=warm.user_room), warm.world())

    def run(self, problem: Problem, reps: int) -> Cell:
        from engine.understand.query import Context
        from sweeps.planning.idro_side import to_steps

        world = problem.world()
        context = Context(user=USER, location=problem.user_room, time="13:00")
        cell = Cell(self.system, problem.size)
        for i in range(reps):
            t = time.perf_counter()
            plan = self.plan(COMMAND, context, world)
            ms = (time.perf_counter() - t) * 1000
            self.plans += 1
            if i == 0:
                self.cold_ms.setdefault(problem.size, ms)
            if getattr(plan, "open_questions", ()):
                self.asking[problem.size] = self.asking.get(problem.size, 0) + 1
            if getattr(plan, "refused", ""):
                cell.record(ms, None, problem, f"refused: {plan.refused}")
                continue
            cell.record(ms, to_steps(plan, world, USER), problem)
        return cell


def run_gtpyhop(problem: Problem, reps: int) -> Cell:
    from sweeps.planning import htn_domain

    cell = Cell("gtpyhop", problem.size)
    for _ in range(reps):
        state, todo = htn_domain.load(problem)
        t = time.perf_counter()
        steps = htn_domain.solve(state, todo)
        cell.record((time.perf_counter() - t) * 1000, steps, problem, "no plan")
    return cell


# ---- PDDL planners run in a child process each time, killed at the bound ------------------

def _pddl_child(conn, problem: Problem, engine: str, timeout: float) -> None:
    os.setsid()  # its own process group, so a kill takes Fast Downward's subprocess too
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))
    import warnings

    warnings.filterwarnings("ignore")
    try:
        from sweeps.planning import pddl_domain

        up_problem = pddl_domain.build(problem)
        t = time.perf_counter()
        status, steps = pddl_domain.solve(up_problem, engine, timeout)
        conn.send((status, (time.perf_counter() - t) * 1000, steps))
    except MemoryError:
        conn.send(("memout", 0.0, None))
    except Exception as exc:  # a planner's crash is a result too: report it, don't die silently
        conn.send((f"error: {type(exc).__name__}: {exc}"[:120], 0.0, None))


def run_pddl(problem: Problem, engine: str, reps: int, timeout: float, budget: float) -> Cell:
    """Up to `reps` runs; stops after a failure or once `budget` seconds are spent."""
    ctx = mp.get_context("fork")
    cell = Cell(engine, problem.size)
    spent = 0.0
    for _ in range(reps):
        parent, child = ctx.Pipe(duplex=False)
        proc = ctx.Process(target=_pddl_child, args=(child, problem, engine, timeout))
        start = time.perf_counter()
        proc.start()
        child.close()
        try:
            # building the UP problem is not timed but must not hang either
            result = parent.recv() if parent.poll(timeout + 60) else None
        finally:  # also when this run is interrupted: never leave a planner behind
            if proc.is_alive():
                try:
                    os.killpg(proc.pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
            proc.join()
        spent += time.perf_counter() - start
        if result is None:
            cell.record(0.0, None, problem, "timeout")
            break
        status, ms, steps = result
        if steps is not None and ms > timeout * 1000:
            steps, status = None, "timeout"
        if status.startswith("timeout") or status == "timeout":
            status = "timeout"
        cell.record(ms, steps, problem, status)
        if steps is None or spent > budget:
            break
    return cell


# ---- the study ----------------------------------------------------------------------------

def run_study(sizes: Sequence[tuple[int, int]], *, timeout: float, reps: int = 5,
              systems: Sequence[str] = SYSTEMS, budget: float = 90.0,
              log: Callable[[str], None] = print) -> tuple[list[Cell], dict[str, IdroRunner]]:
    runners = {s: IdroRunner(s) for s in systems if s.startswith("idro")}
    cells = []
    for r, o in sizes:
        problem = make_house(r, o)
        for system in systems:
            if system in runners:
                cell = runners[system].run(problem, max(reps, 21))
            elif system == "gtpyhop":
                cell = run_gtpyhop(problem, max(reps, 7))
            else:
                cell = run_pddl(problem, system, reps, timeout, budget)
            cells.append(cell)
            med = f"{cell.median_ms:.2f} ms" if cell.median_ms is not None else cell.failure
            log(f"R={r:<4} O={o:<5} {system:<14} {med} ({cell.solved}/{cell.runs} valid)")
    # Drift probe: the first size again, after every plan the runner has made in the study.
    for runner in runners.values():
        first = next(c for c in cells if c.system == runner.system)
        plans = runner.plans
        again = runner.run(make_house(*first.size), max(reps, 21))
        runner.drift = (first.size, first.median_ms, plans, again.median_ms)
    return cells, runners


def time_rooms(rooms: int = 100, objects: int = 1000) -> str:
    """engine/reuse/routes.py alone on the biggest house: graph build, first and cached route."""
    import timeit

    from engine.reuse.routes import RoomGraph

    problem = make_house(rooms, objects)
    world = problem.world()
    a, b = problem.robot_room, problem.object_room
    n = 2000
    first = timeit.timeit(lambda: RoomGraph(world).route(a, b), number=n) / n * 1e6
    graph = RoomGraph(world)
    graph.route(a, b)
    cached = timeit.timeit(lambda: graph.route(a, b), number=n * 10) / (n * 10) * 1e6
    return (f"engine/reuse/routes.py at R={rooms} ({len(problem.doors)} doors): building the RoomGraph "
            f"and routing once {first:.0f} µs, a cached route {cached:.1f} µs "
            f"({len(graph.route(a, b)) - 1} doors long).")


def _fmt_ms(ms: float | None) -> str:
    if ms is None:
        return "—"
    return f"{ms:.2f}" if ms < 10 else f"{ms:.0f}" if ms >= 100 else f"{ms:.1f}"


def table(cells: Sequence[Cell], systems: Sequence[str], timeout: float) -> str:
    sizes = sorted({c.size for c in cells})
    by = {(c.system, c.size): c for c in cells}
    head = ["R", "O"]
    for s in systems:
        head += [f"{TITLES[s]} ms", "solved", "length"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for size in sizes:
        row = [str(size[0]), str(size[1])]
        for s in systems:
            c = by.get((s, size))
            if c is None:
                row += ["", "", ""]
                continue
            solved = f"{c.solved}/{c.runs}"
            if c.failure:
                solved += f" ({c.failure if c.failure != 'timeout' else f'timeout {timeout:g} s'})"
            row += [_fmt_ms(c.median_ms) if c.solved else f"> {timeout * 1000:.0f}"
                    if c.failure == "timeout" else "—", solved, str(c.length or "—")]
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines)


def plot(cells: Sequence[Cell], systems: Sequence[str], timeout: float, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    sizes = sorted({c.size for c in cells}, key=lambda s: (s[0] * s[1], s))
    x = {s: i for i, s in enumerate(sizes)}
    by = {(c.system, c.size): c for c in cells}
    fig, ax = plt.subplots(figsize=(9, 5), dpi=110)
    markers = {"idro": "o", "idro-core": "P", "gtpyhop": "s", "fast-downward": "^", "pyperplan": "D"}
    for s in systems:
        xs, ys, tx = [], [], []
        for size in sizes:
            c = by.get((s, size))
            if c is None:
                continue
            if c.solved:
                xs.append(x[size])
                ys.append(c.median_ms)
            else:
                tx.append(x[size])
        line = ax.plot(xs, ys, marker=markers[s], label=TITLES[s])[0]
        if tx:
            nudge = 0.08 * (systems.index(s) - len(systems) / 2)  # keep coinciding marks apart
            ax.scatter([t + nudge for t in tx], [timeout * 1000] * len(tx), marker="x", s=70,
                       color=line.get_color(),
                       label=f"{TITLES[s]}: unsolved within {timeout:g} s")
    ax.axhline(timeout * 1000, color="grey", lw=0.8, ls="--")
    ax.set_yscale("log")
    ax.set_xticks(range(len(sizes)), [f"R={r}\nO={o}" for r, o in sizes], fontsize=8)
    ax.set_xlabel("problem size (rooms R, objects O), ordered by R·O")
    ax.set_ylabel("median planning time (ms, log scale)")
    ax.set_title("Bring me a coke: planning time by problem size")
    ax.grid(True, which="both", axis="y", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def write_section(doc: Path, body: str) -> None:
    """Replace (or append) this study's section of docs/benchmarks.md, leaving others alone."""
    text = doc.read_text() if doc.exists() else "# Benchmarks\n"
    start = text.find(SECTION)
    block = f"{SECTION}\n\n{body.strip()}\n"
    if start < 0:
        text = text.rstrip("\n") + "\n\n" + block
    else:
        end = text.find("\n## ", start + len(SECTION))
        text = text[:start] + block + ("\n" + text[end + 1:] if end >= 0 else "")
    doc.write_text(text)


def findings(cells: Sequence[Cell], timeout: float) -> list[str]:
    """The targets, checked against the numbers of this run."""
    out = []
    by = {(c.system, c.size): c for c in cells}
    big = max(c.size for c in cells)
    for system in ("idro", "idro-core"):
        mine = [c for c in cells if c.system == system]
        if not mine:
            continue
        meds = [c.median_ms for c in mine if c.median_ms is not None]
        valid = all(c.solved == c.runs for c in mine)
        if not meds:
            continue
        ok = max(meds) <= 5.0
        out.append(f"{TITLES[system]}: median {min(meds):.2f}–{max(meds):.2f} ms over the sizes "
                   f"(max/min {max(meds) / min(meds):.1f}×); ≤ 5 ms at every size: "
                   f"{'yes' if ok else 'no'}; every plan valid: {'yes' if valid else 'no'}.")
        me = by.get((system, big))
        if me is None or me.median_ms is None:
            continue
        beats = []
        for other in ("gtpyhop", "fast-downward", "pyperplan"):
            c = by.get((other, big))
            if c is None:
                continue
            if c.median_ms is None:
                beats.append(f"{TITLES[other]} unsolved within {timeout:g} s")
            else:
                beats.append(f"{TITLES[other]} {c.median_ms:.1f} ms "
                             f"({c.median_ms / me.median_ms:.1f}× {TITLES[system]}'s time)")
        out.append(f"{TITLES[system]} at R={big[0]}/O={big[1]}: " + "; ".join(beats) + ".")
    return out


def runner_notes(runners: dict[str, IdroRunner]) -> list[str]:
    notes = []
    for runner in runners.values():
        title = TITLES[runner.system]
        firsts = list(runner.cold_ms.values())
        notes.append(f"{title}: planner `{runner.label}`; its first call on each house took "
                     f"{statistics.median(firsts):.2f} ms median, {max(firsts):.2f} ms at most.")
        asks = sum(runner.asking.values())
        if asks:
            notes.append(f"{title}: {asks} plans hold an open question for the user (e.g. can "
                         "instead of glass); they are timed and validated like the others.")
        drift = runner.drift
        if drift and drift[1] is not None and drift[3] is not None:
            (r, o), before, plans, after = drift
            notes.append(f"{title}: drift probe — R={r}/O={o} took {before:.2f} ms at the start "
                         f"and {after:.2f} ms after {plans} plans on the same planner.")
    return notes


def report(cells: Sequence[Cell], notes: Sequence[str], systems: Sequence[str],
           timeout: float, command: str, wall_s: float) -> str:
    notes = [*notes, *findings(cells, timeout)]
    idro_notes = "\n".join(f"- {n}" for n in notes)
    return f"""
`{command}` (wall time {wall_s / 60:.1f} min, {os.cpu_count()} CPUs, shared with other work).

The task: "{COMMAND}" — the house's only coke is in room A, the user ({USER}) and the robot
in the room B farthest from A (a BFS diameter pair), houses of R rooms joined by doors (a
seeded random spanning tree plus R/10 extra doors) holding O objects. One validator checks
every plan (right object picked, each move along a door, the user ends holding the coke);
length counts moves + pick + handover. Median planning-call time in ms: building the world
model, the HTN state or the PDDL problem is not timed; IDRO is timed from command text to
an adapted, routed plan over a 1000-case base, median of 21 calls on one planner kept for the
whole study. PDDL planners run in a child process per run, bounded by {timeout:g} s (a timeout
counts as unsolved), at most 5 runs or 90 s per cell; GTPyhop 7 runs.

{idro_notes}

{table(cells, systems, timeout)}

{time_rooms()}

![planning time](planning_time.png)
"""
