"""Fault campaign (issue 7): seeded, randomised faults across the shipped tasks, on the real stack.

    .venv/bin/python bench/faults.py [--runs 200] [--seed 7] [--timeout 60] [--verbose]

Each run drives a fresh engine Session (its own temporary case base, never the user's) over
ONE shared SimRobot, with one drawn fault kind (failed attempts, a moved or missing object,
a blocked path, a stuck door, a slipping grasp, or unhelpful answers) and scripted answers
drawn from yes / no / "a glass please" / gibberish / none at all. After each run the robot
must be stopped, hold nothing in the air and have its arm stowed; a run that is not over
within the wall-time bound is cancelled through session.cancel() and counts as a hang.
Prints a table of endings by task and by fault kind; exit status 1 unless every ending is clean.
The campaign itself lives in idro_tui/sweeps/faults.py; this is its command line.
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from collections.abc import Sequence
from pathlib import Path

import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
os.environ.setdefault("MUJOCO_GL", "osmesa")

from idro_tui.sweeps.faults import (  # noqa: E402
    CLEAN,
    Library,
    RunRecord,
    as_scenario,
    campaign,
    load_library,
    report,
    write_docs,
)

DOCS = Path(__file__).resolve().parent.parent / "docs" / "benchmarks.md"


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", type=int, default=200)
    p.add_argument("--seed", type=int, default=7)
    p.add_argument("--timeout", type=float, default=60.0, help="wall seconds per run before a cancel")
    p.add_argument("--tasks", metavar="ID,ID", help="only these task ids (idro_tui/sweeps/fault_tasks.yaml)")
    p.add_argument("--dump", metavar="DIR", help="write each run that did not end cleanly as a scenario "
                   "YAML into DIR (replay one with `idro run DIR/FILE.yaml --cases /tmp/x`)")
    p.add_argument("--write-docs", action="store_true",
                   help="replace the '## Fault campaign' section of docs/benchmarks.md with this summary")
    p.add_argument("--verbose", action="store_true", help="one line per run as it ends")
    args = p.parse_args(argv)
    lib = load_library()
    if args.tasks:
        wanted = set(args.tasks.split(","))
        unknown = wanted - {t.id for t in lib.tasks}
        if unknown:
            p.error(f"unknown task ids {sorted(unknown)}; known: {', '.join(t.id for t in lib.tasks)}")
        lib = Library(tuple(t for t in lib.tasks if t.id in wanted), lib.rooms, lib.spots)
    t0 = time.perf_counter()

    def progress(r: RunRecord) -> None:
        if args.verbose:
            print(f"{r.spec.index:4d} {r.spec.task.id:<14} {r.spec.kind:<15} {r.ending:<12} "
                  f"{r.wall_s:5.1f}s {r.outcome}: {r.reason[:90]}", flush=True)

    records = campaign(args.runs, args.seed, timeout_s=args.timeout, lib=lib, progress=progress)
    wall = time.perf_counter() - t0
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
        command = f"python bench/faults.py --runs {args.runs} --seed {args.seed}" + (
            f" --timeout {args.timeout:g}" if args.timeout != 60.0 else "") + (
            f" --tasks {args.tasks}" if args.tasks else "")
        write_docs(records, args.runs, args.seed, wall, command, DOCS, timeout_s=args.timeout)
    return 0 if len(records) == args.runs and all(r.ending in CLEAN for r in records) else 1


if __name__ == "__main__":
    sys.exit(main())
