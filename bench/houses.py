"""Every task in any house (issue 24): each house's runs judged by what the robot physically did.

    .venv/bin/python bench/houses.py WORLD [WORLD ...] [--limit N] [--seed 1] [--workers N |
                                     --scheduler ADDRESS] [--timeout 90] [--out FILE] [--verbose]

WORLD is a world file (the format of sim/worlds/default.yaml) or a shipped world's name. For
each house: every task category x every fitting object, door, room and person of the house x
a few of its people as the speaker x two times, one plain phrasing per category
(sweeps/houses.yaml); --limit N takes a seeded share per category of N runs per house. The runs
go through the sweep runner; the household answers truthfully; each run is judged from the
sim's ground truth (sweeps/houses.py, sweeps/heldout.py). The report is per house and per
category: verified successes, explained refusals, wrong actions, failures, questions,
tracebacks, hangs, and the sim's speed (simulated over wall seconds).
Targets per house: >= 90% verified success or explained refusal, 0 tracebacks, 0 hangs, the sim
at 20x real time or better (exit 0, else 1; 2 for a bad world file).
"""
from __future__ import annotations

import argparse
import os
import sys
import time
from collections.abc import Sequence
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
os.environ.setdefault("MUJOCO_GL", "osmesa")

from engine.errors import IdroError  # noqa: E402
from sweeps.houses import Row, campaign, jobs_for, load_house, met, report  # noqa: E402
from sweeps.runner import local_workers  # noqa: E402


def line(r: Row) -> str:
    c = r.record.cmd
    return (f"{r.house:<10} {c.id:<44} {c.text!r:<48} {r.verdict:<11} q{len(r.record.questions)} "
            f"{r.wall_s:5.1f}s {(r.record.why or r.record.reason)[:120]}")


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("worlds", nargs="+", help="world files (or shipped world names)")
    p.add_argument("--limit", type=int, default=0, help="at most N runs per house (0: all)")
    p.add_argument("--only", action="append", default=[], metavar="TEXT",
                   help="only the runs whose id contains TEXT (repeatable; e.g. ClosingDoor-study)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--timeout", type=float, default=90.0, help="wall seconds per run before a cancel")
    p.add_argument("--workers", type=int, default=None, metavar="N",
                   help="local worker processes (default: the CPU count; 0 = in this process)")
    p.add_argument("--scheduler", metavar="ADDRESS", help="an existing Dask cluster instead")
    p.add_argument("--out", type=Path, default=None, help="the results as JSON lines")
    p.add_argument("--verbose", action="store_true", help="one line per run as it ends")
    args = p.parse_args(argv)
    try:
        houses = [load_house(w) for w in args.worlds]
    except IdroError as exc:
        print(f"bench/houses.py: {exc}", file=sys.stderr)
        return 2
    jobs = jobs_for(houses, args.seed, args.limit, args.timeout)
    if args.only:
        jobs = [j for j in jobs if any(t in j.cmd.id for t in args.only)]
    workers = local_workers() if args.workers is None else args.workers
    t0 = time.perf_counter()
    rows = campaign(jobs, workers=workers, scheduler=args.scheduler, out=args.out,
                    progress=(lambda r: print(line(r), flush=True)) if args.verbose else None)
    print(report(rows, time.perf_counter() - t0, max(1, min(workers, len(jobs)))))
    return 0 if len(rows) == len(jobs) and met(rows) else 1


if __name__ == "__main__":
    sys.exit(main())
