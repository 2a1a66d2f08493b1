"""Planning time: IDRO's case-based planner against GTPyhop (HTN) and PDDL planners.

Every system gets the same problems ("bring me a coke": the coke in room A, the user in the
room B farthest from it) in houses of R rooms holding O objects, and every plan goes through
the same validator (sweeps/planning/validate.py). Times are medians of several runs
of the planning call alone: building the world model / state / PDDL problem is not timed (a
robot holds its world model already). Fast Downward and pyperplan run in a child process
each time, killed at the time bound (recorded as a timeout, i.e. unsolved).

    .venv/bin/python -m bench.planners            # full run, writes docs/benchmarks.md and PNG
    .venv/bin/python -m bench.planners --quick    # small sizes, short bound, prints only
    .venv/bin/python -m bench.planners --systems idro,gtpyhop          # a subset: prints only
    .venv/bin/python -m bench.planners --systems idro,gtpyhop --write  # ... and writes the docs

Only a full run (every system, the full sizes, the default bound) or `--write` writes the
docs and bench/planning/last_run.json: a partial table must not replace the published one.

The study itself lives in sweeps/planning/study.py; this is its command line.
"""
from __future__ import annotations

import argparse
import json
import signal
import sys
import time
from dataclasses import asdict
from pathlib import Path

if __package__ in (None, ""):  # run as a script: make the repository importable
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from sweeps.planning.study import (  # noqa: E402
    FULL_SIZES,
    QUICK_SIZES,
    SYSTEMS,
    Cell,
    plot,
    report,
    run_study,
    runner_notes,
    write_section,
)

REPO = Path(__file__).resolve().parent.parent
RAW = Path(__file__).resolve().parent / "planning" / "last_run.json"  # raw results of the last run
DOCS = REPO / "docs"


def is_full_run(quick: bool, systems: list[str], timeout: float | None) -> bool:
    """Every system at the full sizes and the default bound: the table the docs publish."""
    return not quick and set(systems) == set(SYSTEMS) and timeout in (None, 60.0)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true",
                        help="small sizes and a 10 s bound; prints only")
    parser.add_argument("--timeout", type=float, default=None,
                        help="per-problem bound in seconds (default 60, quick 10)")
    parser.add_argument("--reps", type=int, default=5,
                        help="runs per PDDL cell (IDRO 21, GTPyhop 7 at least)")
    parser.add_argument("--systems", default=",".join(SYSTEMS),
                        help="comma-separated subset of " + ",".join(SYSTEMS))
    parser.add_argument("--from-json", metavar="FILE", type=Path,
                        help="re-render the report and plot from a previous run's raw results")
    parser.add_argument("--write", action="store_true",
                        help="write docs/benchmarks.md and docs/planning_time.png "
                             "(default: only a full run does)")
    args = parser.parse_args(argv)
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))  # run the clean-ups on `kill`
    timeout = args.timeout or (10.0 if args.quick else 60.0)
    systems = [s for s in args.systems.split(",") if s]
    unknown = set(systems) - set(SYSTEMS)
    if unknown:
        parser.error(f"unknown systems {sorted(unknown)}; choose from {', '.join(SYSTEMS)}")
    sizes = QUICK_SIZES if args.quick else FULL_SIZES
    write = args.write or is_full_run(args.quick, systems, args.timeout)
    if args.from_json:
        raw = json.loads(args.from_json.read_text())
        cells = [Cell(**{**c, "size": tuple(c["size"])}) for c in raw["cells"]]
        notes, systems, timeout = raw["notes"], raw["systems"], raw["timeout"]
        command, wall = raw["command"], raw["wall_s"]
        write = args.write or is_full_run(False, systems, timeout)
    else:
        t0 = time.perf_counter()
        cells, runners = run_study(sizes, timeout=timeout, reps=args.reps, systems=systems)
        wall = time.perf_counter() - t0
        notes = runner_notes(runners)
        command = "python -m bench.planners " + " ".join(argv if argv is not None else sys.argv[1:])
        command = command.strip()
    if write and not args.from_json:
        RAW.write_text(json.dumps({"command": command, "wall_s": wall, "timeout": timeout,
                                   "systems": list(systems), "notes": notes,
                                   "cells": [asdict(c) for c in cells]}, indent=1))
    body = report(cells, notes, systems, timeout, command, wall)
    print(body)
    if write:
        write_section(DOCS / "benchmarks.md", body)
        plot(cells, systems, timeout, DOCS / "planning_time.png")
        print("wrote docs/benchmarks.md and docs/planning_time.png")
    else:
        print("a partial run (a subset of systems, --quick or another --timeout): the docs are "
              "left alone; --write writes them anyway", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
