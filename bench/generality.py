"""Generality benchmark (issue 12): many phrasings, speakers, rooms and times, on the real stack.

    .venv/bin/python bench/generality.py [--runs 400] [--seed 1] [--workers N | --scheduler ADDRESS]
                                         [--category C,C] [--timeout 90] [--verbose] [--jsonl FILE]
                                         [--write-docs]

A seeded, stratified sample of the grid in sweeps/generality_grid.yaml: every task
category of the shipped cases x every fitting object, door, room and person of the default
world x every household member as the speaker x the three rooms x four times of day x four or
more phrasings per category. Each run is one fresh engine Session over a SimRobot, with every
question answered "yes"; runs go through the sweep runner (Dask: local worker processes, or an
existing cluster with --scheduler; one SimRobot per worker), and a run not over within the
wall-time bound is cancelled through session.cancel() (a hang).
Target: at least 95% of runs end in success or an explained refusal, no exceptions, a median
of at most one question per run (exit 0, else 1).
The grid itself lives in sweeps/generality.py; `idro sweep generality` runs the same
grid with a results file, a progress bar and --resume.
"""
from __future__ import annotations

import json
import os
import sys
from collections.abc import Sequence
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
os.environ.setdefault("MUJOCO_GL", "osmesa")

from sweeps.generality import RunRecord, campaign, load_grid, report, summary, write_docs  # noqa: E402
from sweeps.pool import Cli, exit_status, run_campaign  # noqa: E402
from sweeps.runner import local_workers  # noqa: E402

DOCS = Path(__file__).resolve().parent.parent / "docs" / "benchmarks.md"
CLI = Cli("bench/generality.py", "## Generality", runs=400, seed=1, timeout_s=90.0)


def line(r: RunRecord) -> str:
    s = r.spec
    return (f"{s.index:4d} {s.category:<12} {s.speaker:<11} {s.location:<11} {s.time} "
            f"{s.text!r:<44} {r.ending:<9} q{len(r.questions)} {r.wall_s:5.1f}s {r.reason[:140]}")


def main(argv: Sequence[str] | None = None) -> int:
    p = CLI.parser(__doc__)
    p.add_argument("--category", metavar="C,C", help="only these task categories")
    p.add_argument("--jsonl", metavar="FILE", help="write one JSON object per run into FILE")
    args = p.parse_args(argv)
    grid = load_grid()
    categories = None
    if args.category:
        categories = [c.strip() for c in args.category.split(",") if c.strip()]
        unknown = sorted(set(categories) - set(grid.categories))
        if unknown:
            p.error(f"unknown categories {unknown}; known: {', '.join(grid.categories)}")
    workers = local_workers() if args.workers is None else args.workers
    records, wall = run_campaign(
        lambda progress: campaign(args.runs, args.seed, workers=workers, timeout_s=args.timeout,
                                  categories=categories, progress=progress, scheduler=args.scheduler),
        args.verbose, line)
    workers = max(1, min(workers, len(records) or 1))
    print(report(records, args.runs, args.seed, workers, wall))
    if args.jsonl:
        with open(args.jsonl, "w", encoding="utf-8") as f:
            for r in records:
                f.write(json.dumps(r.to_json(), ensure_ascii=False) + "\n")
    if args.write_docs:
        command = CLI.command(args, f" --category {args.category}" if args.category else "")
        write_docs(records, args.runs, args.seed, workers, wall, command, DOCS, timeout_s=args.timeout)
    return exit_status(records, args.runs, summary(records)["met"])


if __name__ == "__main__":
    sys.exit(main())
