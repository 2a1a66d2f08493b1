"""Sweep throughput (issue 15): the same runs one after another, then on a local Dask cluster.

    .venv/bin/python bench/sweep.py [--runs 40] [--seed 1] [--workers 1,2] [--repeat 3] [--write-docs]

The runs are the first --runs of the generality grid (idro_tui/sweeps/generality.py, seed
--seed), each a fresh Session and case base over its worker's SimRobot. "One after another" is
the sweep runner in this process (`--workers 0`: one SimRobot, no Dask); then a local cluster
of 1 and of 2 worker processes (`idro sweep`'s default cluster, sized down). Each figure's wall
time counts from the start of the cluster to the last result, so the cluster's start-up (worker
processes importing the stack and building their SimRobot) is paid inside it. Every
configuration must give the same endings, run by run. Target: two workers at least 1.8x the
runs per minute of one after another (exit 0, else 1).
"""
from __future__ import annotations

import argparse
import os
import statistics
import sys
import textwrap
import time
from collections.abc import Sequence
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
os.environ.setdefault("MUJOCO_GL", "osmesa")

from idro_tui.sweeps import generality  # noqa: E402
from idro_tui.sweeps.pool import loadavg, replace_section  # noqa: E402
from idro_tui.sweeps.results import ResultsFile  # noqa: E402
from idro_tui.sweeps.runner import Runner  # noqa: E402

DOCS = Path(__file__).resolve().parent.parent / "docs" / "benchmarks.md"
SECTION = "## Sweeps"
TARGET = 1.8


def measure(jobs: Sequence[generality.GridJob], workers: int) -> tuple[float, float, dict[str, tuple]]:
    """(wall seconds from the runner's start to the last result, start-up seconds, endings by key)."""
    t0 = time.perf_counter()
    with Runner(workers=workers) as runner:
        up = time.perf_counter() - t0
        results = runner.run(jobs, ResultsFile(None))
        wall = time.perf_counter() - t0
    return wall, up, {r.key: (r.ending, r.outcome, r.reason, tuple(r.questions)) for r in results}


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", type=int, default=40)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--workers", default="1,2", help="local cluster sizes to measure, after one after another")
    p.add_argument("--repeat", type=int, default=1,
                   help="measure every configuration this many times, interleaved; report the medians "
                        "(a shared box's neighbours come and go)")
    p.add_argument("--write-docs", action="store_true",
                   help=f"replace the '{SECTION}' section of docs/benchmarks.md with these figures")
    args = p.parse_args(argv)
    jobs = generality.jobs(args.runs, args.seed)
    configs = [0] + [int(w) for w in args.workers.split(",") if w.strip()]
    walls: dict[int, list[float]] = {w: [] for w in configs}
    ups: dict[int, list[float]] = {w: [] for w in configs}
    loads: list[float] = []
    base: dict[str, tuple] | None = None
    same = True
    for rep in range(max(1, args.repeat)):
        for workers in configs:
            wall, up, endings = measure(jobs, workers)
            walls[workers].append(wall)
            ups[workers].append(up)
            loads.append(loadavg())
            pace = 60 * len(jobs) / wall
            print(f"[{rep + 1}] {label(workers)}: {len(jobs)} runs in {wall:.1f} s ({pace:.1f} runs/min; "
                  f"start-up {up:.1f} s; load {loads[-1]:.1f})", flush=True)
            if base is None:
                base = endings
            elif endings != base:
                same = False
                differ = sorted(k for k in base if endings.get(k) != base[k])
                print(f"  results differ from the first: {differ}")
    med = {w: statistics.median(v) for w, v in walls.items()}
    seq = med[0]
    speedup = seq / med[2] if 2 in med else float("nan")
    met = same and 2 in med and speedup >= TARGET
    print(f"medians of {max(1, args.repeat)}: " + "; ".join(f"{label(w)} {med[w]:.1f} s" for w in configs))
    print(f"two workers vs one after another: {speedup:.2f}x (target {TARGET}x); "
          f"results identical run by run: {same}; target {'met' if met else 'NOT met'}")
    if args.write_docs:
        table = ["| how | runs | wall (median) | runs/min | speed-up | start-up | walls measured |",
                 "|---|---|---|---|---|---|---|"]
        table += [f"| {label(w)} | {len(jobs)} | {med[w]:.1f} s | {60 * len(jobs) / med[w]:.1f} | "
                  f"{seq / med[w]:.2f}× | {statistics.median(ups[w]):.1f} s | "
                  f"{', '.join(f'{x:.1f}' for x in walls[w])} |" for w in configs]
        body = [SECTION, "", textwrap.fill(
                f"`python bench/sweep.py --runs {args.runs} --seed {args.seed} --repeat {args.repeat}` (the "
                f"first {len(jobs)} runs of the generality grid; every configuration measured {args.repeat}× "
                f"interleaved, medians shown; {os.cpu_count()}-CPU box shared with other sessions, load "
                f"average {min(loads):.1f}–{max(loads):.1f} after each measurement; wall from the runner's "
                "start to the last result, the cluster's start-up included).", 96), "",
                *table, "",
                textwrap.fill(f"Two workers: **{speedup:.2f}×** one after another (target {TARGET}×); the "
                              f"endings, outcomes, reasons and questions are "
                              f"{'identical' if same else 'NOT identical'} run by run in every configuration "
                              "and repetition.", 96)]
        replace_section(DOCS, SECTION, body)
    return 0 if met else 1


def label(workers: int) -> str:
    if workers == 0:
        return "one after another (this process)"
    return f"local Dask cluster, {workers} worker{'s' if workers != 1 else ''}"


if __name__ == "__main__":
    sys.exit(main())
