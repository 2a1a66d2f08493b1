"""`idro sweep`: many runs on Dask distributed (a local cluster, or --scheduler an existing one).

What to run: a folder of scenario files (or the files), `generality` (the generality grid),
`faults` (the fault campaign) or `learning` (the learning curve: one run per variant). One JSON
line per run goes to the results file as runs end; a Rich progress bar on a terminal, one plain
line per run when piped; a summary table at the end.
The runs themselves are sweeps/ (runner.py places them, cluster.py is the Dask side).
"""
from __future__ import annotations

import argparse
import math
import sys
import time
from collections import Counter
from typing import Any

from engine.errors import IdroError

GRIDS = ("generality", "faults", "learning")
DEFAULT_OUT = "sweep-results.jsonl"
TIMEOUTS = {"scenarios": 120.0, "generality": 90.0, "faults": 60.0, "learning": 90.0}  # learning: per command
SWEEP_FAULTS = ("lost", "exception", "timeout", "hang")  # endings that make the exit status 1
# Drawing runs takes time before the first one starts (the generality draw balances every
# pick over the whole grid: 2,000 runs take over 15 s), so more is refused, not waited for.
MAX_RUNS = 5_000
MAX_TIMEOUT_S = 24 * 3600.0
MAX_WORKERS = 256


def add_parser(sub: Any) -> None:
    p = sub.add_parser(
        "sweep", help="run many runs on Dask: scenario folders, the generality grid, the fault campaign, "
                      "the learning curve",
        description="Run a set of runs on Dask distributed: a folder of scenario files (each file one "
                    "run, as `idro run` plays it), `generality` (the generality grid), `faults` (the "
                    "fault campaign) or `learning` (the learning curve: each variant's whole sequence of "
                    "commands is one run on one session). Every run gets a fresh copy of the case "
                    "base and is deterministic by its seed. Without --scheduler a local cluster of "
                    "worker processes (one SimRobot each) is started. Exit 0 when every run ended "
                    "without a sweep fault (lost, exception, timeout, hang), 1 otherwise or when "
                    "interrupted, 2 for bad input.")
    p.add_argument("source", nargs="+", metavar="SOURCE",
                   help="a folder of scenario files, scenario files, or one of: " + ", ".join(GRIDS))
    p.add_argument("--runs", type=int, help="how many runs to draw (generality: 400, faults: 200)")
    p.add_argument("--seed", type=int, help="the draw's seed (generality: 1, faults: 7, learning: 1, "
                                            "scenarios: 0)")
    p.add_argument("--category", metavar="C,C", help="generality: only these task categories")
    p.add_argument("--tasks", metavar="ID,ID", help="faults: only these task ids")
    p.add_argument("--variants", metavar="V,V",
                   help="learning: only these variants (default: all; see bench/learning.py)")
    p.add_argument("--commands", type=int, metavar="N", help="learning: commands in the sequence (100)")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, metavar="N",
                       help="local worker processes (default: the CPU count; 0 = in this process, "
                            "one run after another)")
    where.add_argument("--scheduler", metavar="ADDRESS",
                       help="an existing Dask scheduler (tcp://HOST:8786) whose workers run the sweep")
    p.add_argument("--out", metavar="FILE", default=DEFAULT_OUT,
                   help=f"the results file, one JSON line per run (default: {DEFAULT_OUT})")
    p.add_argument("--resume", action="store_true",
                   help="keep the runs the results file already holds and do only the others")
    p.add_argument("--timeout", type=float, metavar="S",
                   help="wall seconds per run before it is cancelled "
                        "(scenarios 120, generality 90, faults 60; learning: per command, 90)")
    p.add_argument("--cases", dest="sweep_cases", metavar="DIR",
                   help="the case base each run gets a fresh copy of (default: the shipped cases)")
    p.add_argument("--shared-cases", action="store_true",
                   help="scenarios: each worker keeps one case base across its runs (what a run retains, "
                        "that worker's later runs see; results then depend on the order)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from sweeps.results import ResultsFile, check_results_path
    from sweeps.runner import Runner

    kind = args.source[0] if len(args.source) == 1 and args.source[0] in GRIDS else "scenarios"
    timeout = args.timeout if args.timeout is not None else TIMEOUTS[kind]
    if not (math.isfinite(timeout) and 0 < timeout <= MAX_TIMEOUT_S):
        raise IdroError(f"--timeout must be a number of seconds above 0 and at most {MAX_TIMEOUT_S:g}, "
                        f"not {args.timeout}")
    if args.runs is not None and not 1 <= args.runs <= MAX_RUNS:
        raise IdroError(f"--runs must be from 1 to {MAX_RUNS}, not {args.runs}; split a bigger "
                        "campaign into seeds (--seed)")
    if args.workers is not None and not 0 <= args.workers <= MAX_WORKERS:
        raise IdroError(f"--workers must be from 0 (in this process) to {MAX_WORKERS}, not {args.workers}")
    check_results_path(args.out)  # a FIFO or a directory is refused before any worker starts
    plan = _plan(kind, args, timeout)  # bad input fails here, before any worker starts
    t0 = time.perf_counter()
    main: list[Any] = []
    interrupted = False
    with Runner(scheduler=args.scheduler, workers=args.workers,
                cases=args.sweep_cases or args.cases) as runner:
        results = ResultsFile(args.out, resume=args.resume)  # once the workers are there
        progress = RichProgress() if sys.stdout.isatty() else PlainProgress()
        progress.note(f"sweep: {plan.describe} on {runner.where}; results to {args.out}"
                      + (f" ({len(results.done)} kept from before)" if args.resume else ""))
        try:
            main = plan.run(runner, results, progress)
        except KeyboardInterrupt:
            interrupted = True
        finally:
            progress.close()
    wall = time.perf_counter() - t0
    from sweeps.results import summary_table, workers_line

    finished = main or [r for r in results.done.values() if r.sweep == plan.sweep]
    print(summary_table(finished, plan.endings))
    if plan.report is not None and finished:
        print(plan.report(finished, wall))
    kept = len(finished) - sum(r.sweep == plan.sweep for r in results.added)
    print(workers_line(results.added, wall) + (f"; {kept} kept from before" if kept > 0 else ""))
    if interrupted:
        print(f"idro: interrupted; {len(finished)} finished runs are kept in {args.out}. "
              "Run the same command with --resume to do the rest.", file=sys.stderr)
        return 1
    bad = [r for r in finished if r.ending in SWEEP_FAULTS]
    return 1 if bad or len(finished) < plan.total else 0


class _Plan:
    """What a SOURCE means: the jobs (or phases) to run, how to name them, and (some) a report of
    the finished runs printed after the summary table."""

    def __init__(self, sweep: str, describe: str, total: int, endings: tuple[str, ...], run: Any,
                 report: Any = None) -> None:
        self.sweep, self.describe, self.total, self.endings, self.run = sweep, describe, total, endings, run
        self.report = report


def _only(kind: str, args: argparse.Namespace) -> None:
    """An option of one source given to another is bad input."""
    owners = {"category": "generality", "tasks": "faults", "variants": "learning", "commands": "learning"}
    wrong = [f"--{o}" for o, k in owners.items() if getattr(args, o) is not None and k != kind]
    if wrong:
        raise IdroError(f"{', '.join(wrong)} not for this source: --category is for `idro sweep "
                        "generality`, --tasks for `idro sweep faults`, --variants and --commands for "
                        "`idro sweep learning`")


def _plan(kind: str, args: argparse.Namespace, timeout: float) -> _Plan:
    from sweeps import faults, generality, scenarios

    _only(kind, args)
    if kind == "learning":
        return _learning_plan(args, timeout)
    if kind == "generality":
        grid = generality.load_grid()
        categories = None
        if args.category:
            categories = [c.strip() for c in args.category.split(",") if c.strip()]
            unknown = sorted(set(categories) - set(grid.categories))
            if unknown:
                raise IdroError(f"unknown categories {unknown}; known: {', '.join(grid.categories)}")
        seed = 1 if args.seed is None else args.seed
        jobs = generality.jobs(args.runs or 400, seed, timeout_s=timeout, categories=categories)
        return _Plan(generality.SWEEP, f"{len(jobs)} generality runs (seed {seed})", len(jobs),
                     generality.ENDINGS, lambda runner, results, progress: runner.run(jobs, results,
                                                                                      progress))
    if kind == "faults":
        lib = faults.load_library()
        if args.tasks:
            wanted = {t.strip() for t in args.tasks.split(",") if t.strip()}
            unknown = wanted - {t.id for t in lib.tasks}
            if unknown:
                known = ", ".join(t.id for t in lib.tasks)
                raise IdroError(f"unknown task ids {sorted(unknown)}; known: {known}")
            lib = faults.Library(tuple(t for t in lib.tasks if t.id in wanted), lib.rooms, lib.spots)
        seed = 7 if args.seed is None else args.seed
        runs = args.runs or 200

        def run_faults(runner: Any, results: Any, progress: Any) -> list[Any]:
            return faults.sweep(runner, results, runs, seed, lib=lib, timeout_s=timeout, progress=progress)[1]

        return _Plan(faults.SWEEP, f"the fault campaign, {runs} runs (seed {seed}) after "
                     f"{len(lib.tasks)} probes", runs, faults.ENDINGS, run_faults)
    jobs = scenarios.jobs(args.source, seed=args.seed or 0, timeout_s=timeout,
                          fresh_cases=not args.shared_cases)
    return _Plan(scenarios.SWEEP, f"{len(jobs)} scenario runs", len(jobs), scenarios.ENDINGS,
                 lambda runner, results, progress: runner.run(jobs, results, progress))


def _learning_plan(args: argparse.Namespace, timeout: float) -> _Plan:
    """The learning curve: one job per variant, its whole sequence on one session (learning.py)."""
    from sweeps import learning

    variants = list(learning.VARIANTS)
    if args.variants:
        variants = [v.strip() for v in args.variants.split(",") if v.strip()]
        unknown = sorted(set(variants) - set(learning.VARIANTS))
        if unknown or not variants:
            raise IdroError(f"unknown variants {unknown}; known: {', '.join(learning.VARIANTS)}")
    if args.commands is not None and args.commands < 1:
        raise IdroError("--commands must be at least 1")
    if args.runs is not None:
        raise IdroError("--runs is not for `idro sweep learning`: one run per variant (--variants), "
                        "of --commands commands")
    seed = 1 if args.seed is None else args.seed
    commands = args.commands or 100
    jobs = [learning.VariantJob(v, seed, commands, timeout) for v in variants]
    by_key = {j.key: j for j in jobs}

    def report(finished: list[Any], wall_s: float) -> str:
        runs = {by_key[r.key].variant: learning.VariantRun.from_json(
                    {"variant": by_key[r.key].variant, "seed_cases": r.detail.get("seed_cases", 0),
                     "steps": r.detail.get("steps", []), "wall_s": r.timings.get("wall_s", 0.0)})
                for r in finished if r.key in by_key and r.detail.get("steps")}
        return learning.report(runs, seed, wall_s) if runs else ""

    return _Plan(learning.SWEEP, f"the learning curve, {len(jobs)} variants of {commands} commands "
                 f"(seed {seed})", len(jobs), ("success", "hang", "lost", "exception"),
                 lambda runner, results, progress: runner.run(jobs, results, progress), report)


# ---- progress ----------------------------------------------------------------------------------


class PlainProgress:
    """One line per finished run (piped output, logs, CI)."""

    def __init__(self) -> None:
        self.total = self.done = 0
        self.label = ""

    def note(self, text: str) -> None:
        print(text, flush=True)

    def begin(self, label: str, total: int, done: int) -> None:
        self.label, self.total, self.done = label, total, done
        print(f"{label}: {total} runs" + (f", {done} already done" if done else ""), flush=True)

    def ran(self, job: Any, result: Any) -> None:
        self.done += 1
        print(f"[{self.done:>{len(str(self.total))}}/{self.total}] {result.key} {result.ending} "
              f"{result.timings.get('wall_s', 0.0):.1f}s q{len(result.questions)} {result.worker}"
              + (f" — {result.reason[:100]}" if result.ending not in ("success", "probed") else ""),
              flush=True)

    def close(self) -> None:
        pass


class RichProgress:
    """A progress bar with counts by ending and the ETA (a terminal)."""

    def __init__(self) -> None:
        from rich.console import Console
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

        self.console = Console(highlight=False)
        self.bar = Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(),
                            TimeElapsedColumn(), _eta_column(), TextColumn("{task.fields[counts]}"),
                            console=self.console, transient=False)
        self.bar.start()
        self.task: Any = None
        self.counts: Counter[str] = Counter()

    def note(self, text: str) -> None:
        self.console.print(text, markup=False)

    def begin(self, label: str, total: int, done: int) -> None:
        if self.task is not None:
            self.bar.stop_task(self.task)
        self.counts = Counter()
        self.task = self.bar.add_task(label, total=total, completed=done, counts="", ran=0,
                                      began=time.monotonic())

    def ran(self, job: Any, result: Any) -> None:
        self.counts[result.ending] += 1
        counts = " ".join(f"{e} {n}" for e, n in self.counts.most_common())
        self.bar.update(self.task, advance=1, counts=counts, ran=sum(self.counts.values()))
        if result.ending in SWEEP_FAULTS:
            self.console.print(f"{result.key}: {result.ending} — {result.reason[:160]}", markup=False,
                               style="red")

    def close(self) -> None:
        self.bar.stop()


def eta_s(began: float, now: float, ran: int, left: float) -> float | None:
    """Seconds to go at this sweep's pace so far (runs it finished since it began, the cluster's
    start included), or None before its first run ends. Rich's own estimate uses the time
    between recent finishes, which two workers finishing together make far too short."""
    if ran <= 0:
        return None
    return (now - began) / ran * max(0.0, left)


def _eta_column() -> Any:
    from rich.progress import ProgressColumn
    from rich.text import Text

    class Eta(ProgressColumn):
        def render(self, task: Any) -> Text:
            left = eta_s(task.fields["began"], time.monotonic(), task.fields["ran"],
                         (task.total or 0) - task.completed)
            if left is None or task.finished:
                return Text("ETA -:--:--" if not task.finished else "", style="progress.remaining")
            h, rest = divmod(int(left + 0.5), 3600)
            return Text(f"ETA {h}:{rest // 60:02d}:{rest % 60:02d}", style="progress.remaining")

    return Eta()
