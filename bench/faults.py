"""Fault campaign (issue 7): seeded, randomised faults across the shipped tasks, on the real stack.

    .venv/bin/python bench/faults.py [--runs 200] [--seed 7] [--timeout 60] [--tasks ID,ID]
                                     [--workers N | --scheduler ADDRESS] [--dump DIR] [--verbose]
                                     [--repairs compare|on]

Every run is one shipped command with drawn faults and scripted answers, on a fresh Session
over its worker's SimRobot (the sweep runner: local Dask worker processes, one SimRobot each,
or an existing cluster with --scheduler; --workers 0 runs them here, one after another),
bounded in wall time (a run over the bound is cancelled: a hang), and afterwards checked for a
safe robot (base at rest, arm stowed, nothing held in the air).
Prints a table of endings by task and by fault kind, and (by default) the successes by fault kind
of the same runs with the task model's repairs off and on; exit status 1 unless every ending is
clean.
The campaign itself lives in sweeps/faults.py; `idro sweep faults` runs the same
campaign with a results file, a progress bar and --resume.
"""
from __future__ import annotations

import os
import sys
from collections.abc import Sequence
from pathlib import Path

import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
os.environ.setdefault("MUJOCO_GL", "osmesa")

from sweeps.faults import (  # noqa: E402
    CLEAN,
    Library,
    RunRecord,
    as_scenario,
    campaign,
    load_library,
    report,
    write_docs,
)
from sweeps.pool import Cli, exit_status, run_campaign  # noqa: E402
from sweeps.runner import local_workers  # noqa: E402

DOCS = Path(__file__).resolve().parent.parent / "docs" / "benchmarks.md"
CLI = Cli("bench/faults.py", "## Fault campaign", runs=200, seed=7, timeout_s=60.0)


def line(r: RunRecord) -> str:
    """One run: index, repairs on/off, task, fault kind (+ the second fault's), ending, reason."""
    second = "+" + str(r.spec.faults[1].get("kind", "action")) if len(r.spec.faults) > 1 else ""
    return (f"{r.spec.index:4d} {'on ' if r.spec.repairs else 'off'} {r.spec.task.id:<14} "
            f"{r.spec.kind + second:<28} {r.ending:<12} {r.wall_s:5.1f}s {r.outcome}: {r.reason[:90]}")


def main(argv: Sequence[str] | None = None) -> int:
    p = CLI.parser(__doc__)
    p.add_argument("--tasks", metavar="ID,ID", help="only these task ids (sweeps/fault_tasks.yaml)")
    p.add_argument("--repairs", choices=("compare", "on"), default="compare",
                   help="compare (the default): every run twice, repairs off then on, with a table of "
                   "successes by fault kind before and after; on: each run once, repairs on")
    p.add_argument("--dump", metavar="DIR", help="write each run that did not end cleanly as a scenario "
                   "YAML into DIR (replay one with `idro run DIR/FILE.yaml --cases /tmp/x`)")
    args = p.parse_args(argv)
    lib = load_library()
    if args.tasks:
        wanted = set(args.tasks.split(","))
        unknown = wanted - {t.id for t in lib.tasks}
        if unknown:
            p.error(f"unknown task ids {sorted(unknown)}; known: {', '.join(t.id for t in lib.tasks)}")
        lib = Library(tuple(t for t in lib.tasks if t.id in wanted), lib.rooms, lib.spots)
    workers = local_workers() if args.workers is None else args.workers
    records, wall = run_campaign(
        lambda progress: campaign(args.runs, args.seed, timeout_s=args.timeout, lib=lib, progress=progress,
                                  workers=workers, scheduler=args.scheduler,
                                  compare=args.repairs == "compare"),
        args.verbose, line)
    print(report(records, args.runs, args.seed, wall))
    if args.dump:
        out = Path(args.dump)
        out.mkdir(parents=True, exist_ok=True)
        for r in records:
            if r.ending not in CLEAN:
                data = as_scenario(r.spec)
                (out / f"{data['name']}.yaml").write_text(
                    f"# {r.ending}: " + "; ".join(p.splitlines()[0] for p in r.problems) + "\n"
                    + yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    if args.write_docs:
        command = CLI.command(args, f" --tasks {args.tasks}" if args.tasks else "")
        write_docs(records, args.runs, args.seed, wall, command, DOCS, timeout_s=args.timeout,
                   workers=max(1, workers))
    return exit_status(records, args.runs, all(r.ending in CLEAN for r in records))


if __name__ == "__main__":
    sys.exit(main())
