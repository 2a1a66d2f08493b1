"""Sweep throughput (issue 15): the same runs one after another, then on a local Dask cluster.

    .venv/bin/python bench/sweep.py [--runs 40] [--seed 1] [--workers 1,2] [--repeat 3] [--write-docs]

The runs are the first --runs of the generality grid (sweeps/generality.py, seed
--seed), each a fresh Session and case base over its worker's SimRobot. "One after another" is
the sweep runner with no Dask (`idro sweep --workers 0`: one SimRobot in one process); then a
local cluster of 1 and of 2 worker processes (`idro sweep`'s default cluster, sized down).

Every measurement is a fresh process, timed from its start to the last result, the way a user
meets `idro sweep`: each configuration pays its own imports, its SimRobots' construction, its
cold caches (and a cluster its start); none inherits a warm process from an earlier one. The
configurations are interleaved --repeat times and the medians reported. Beside each wall: our
process tree's CPU seconds, and how many CPUs the machine's other processes kept busy meanwhile
(/proc/stat less our tree), since on a shared box that decides what two workers can get. Every
configuration must give the same endings, run by run. Target: two workers at least 1.8x the
runs per minute of one after another (exit 0, else 1).
"""
from __future__ import annotations

import time

STARTED = time.perf_counter()  # before the stack is imported: a measurement pays its imports

import argparse  # noqa: E402
import json  # noqa: E402
import os  # noqa: E402
import statistics  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import textwrap  # noqa: E402
from collections.abc import Sequence  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import Any  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
os.environ.setdefault("MUJOCO_GL", "osmesa")

DOCS = ROOT / "docs" / "benchmarks.md"
SECTION = "## Sweeps"
TARGET = 1.8


# ---- one measurement (a child process) -----------------------------------------------------------


def measure(runs: int, seed: int, workers: int) -> dict[str, Any]:
    """The runs on `workers` (0 = this process), timed from this process's start."""
    import psutil

    from sweeps import generality
    from sweeps.results import ResultsFile
    from sweeps.runner import Runner

    jobs = generality.jobs(runs, seed)
    arrived: dict[str, float] = {}  # worker -> when its last result arrived

    class Arrivals:
        first = 0.0

        def begin(self, label: str, total: int, done: int) -> None:
            pass

        def ran(self, job: Any, result: Any) -> None:
            now = time.perf_counter()
            self.first = self.first or now
            arrived[result.worker] = now

    me = psutil.Process()
    seen = Arrivals()
    with Runner(workers=workers) as runner:
        up = time.perf_counter()
        results = runner.run(jobs, ResultsFile(None), seen)
        end = time.perf_counter()
        tree = [me, *me.children(recursive=True)]  # the workers, before the cluster closes
        cpu = 0.0
        for p in tree:
            try:
                t = p.cpu_times()
                cpu += t.user + t.system
            except psutil.Error:
                pass
    return {"workers": workers, "wall": end - STARTED, "up": up - STARTED, "first": seen.first - STARTED,
            "pace": 60 * (len(results) - 1) / max(1e-9, end - seen.first),  # runs/min once one has ended
            "idle_end": sum(end - t for t in arrived.values()), "cpu": cpu,
            "runs_cpu": sum(r.timings.get("cpu_s", 0.0) for r in results),
            "by_worker": sorted(sum(r.worker == w for r in results) for w in arrived),
            "endings": {r.key: [r.ending, r.outcome, r.reason, r.questions] for r in results}}


# ---- the benchmark ---------------------------------------------------------------------------------


def busy_cpu_s() -> float:
    """CPU seconds the whole machine has been busy (all CPUs), or nan off Linux."""
    try:
        with open("/proc/stat", encoding="ascii") as f:
            ticks = [int(x) for x in f.readline().split()[1:]]
    except OSError:
        return float("nan")
    return (sum(ticks[:8]) - ticks[3] - ticks[4]) / os.sysconf("SC_CLK_TCK")  # less idle and iowait


def run_child(runs: int, seed: int, workers: int) -> dict[str, Any]:
    busy0, t0 = busy_cpu_s(), time.perf_counter()
    out = subprocess.run([sys.executable, __file__, "--measure", str(workers), "--runs", str(runs),
                          "--seed", str(seed)], capture_output=True, text=True, check=False)
    busy, span = busy_cpu_s() - busy0, time.perf_counter() - t0
    if out.returncode != 0:
        raise SystemExit(f"the measurement with {workers} workers failed:\n{out.stderr[-3000:]}")
    m = json.loads(out.stdout.strip().splitlines()[-1])
    m["others"] = max(0.0, (busy - m["cpu"]) / span)  # CPUs the rest of the machine kept busy
    m["load"] = os.getloadavg()[0]
    return m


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
    p.add_argument("--measure", type=int, metavar="N", help=argparse.SUPPRESS)  # one child measurement
    args = p.parse_args(argv)
    if args.measure is not None:
        print(json.dumps(measure(args.runs, args.seed, args.measure)))
        return 0
    configs = [0] + [int(w) for w in args.workers.split(",") if w.strip()]
    got: dict[int, list[dict[str, Any]]] = {w: [] for w in configs}
    base: dict[str, Any] | None = None
    same = True
    for rep in range(max(1, args.repeat)):
        for workers in configs:
            m = run_child(args.runs, args.seed, workers)
            got[workers].append(m)
            print(f"[{rep + 1}] {label(workers)}: {args.runs} runs in {m['wall']:.1f} s "
                  f"({60 * args.runs / m['wall']:.1f} runs/min; first result at {m['first']:.1f} s, "
                  f"then {m['pace']:.1f} runs/min; idle at "
                  f"the end {m['idle_end']:.1f} s; our CPU {m['cpu']:.1f} s; runs by worker "
                  f"{m['by_worker']}; the rest of the machine busy {m['others']:.2f} CPUs; "
                  f"load {m['load']:.1f})", flush=True)
            if base is None:
                base = m["endings"]
            elif m["endings"] != base:
                same = False
                differ = sorted(k for k in base if m["endings"].get(k) != base[k])
                print(f"  results differ from the first: {differ}")
    med = {w: statistics.median(m["wall"] for m in ms) for w, ms in got.items()}
    seq = med[0]
    speedup = seq / med[2] if 2 in med else float("nan")
    met = same and 2 in med and speedup >= TARGET
    print(f"medians of {max(1, args.repeat)}: " + "; ".join(f"{label(w)} {med[w]:.1f} s" for w in configs))
    best = {w: min(m["wall"] for m in ms) for w, ms in got.items()}
    if 2 in best:
        print(f"best walls: two workers {best[2]:.1f} s, one after another {best[0]:.1f} s "
              f"({best[0] / best[2]:.2f}x)")
    print(f"two workers vs one after another: {speedup:.2f}x (target {TARGET}x); "
          f"results identical run by run: {same}; target {'met' if met else 'NOT met'}")
    if args.write_docs:
        write_docs(args, got, med, speedup, same)
    return 0 if met else 1


def write_docs(args: argparse.Namespace, got: dict[int, list[dict[str, Any]]], med: dict[int, float],
               speedup: float, same: bool) -> None:
    from sweeps.pool import replace_section

    def mid(w: int, field: str) -> float:
        return statistics.median(m[field] for m in got[w])

    every = [m for ms in got.values() for m in ms]
    table = ["| how | wall (median) | runs/min | speed-up | best wall | speed-up of the best | "
             "first result | pace after it | idle at the end | our CPU | others' CPUs | walls measured |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    best = {v: min(m["wall"] for m in got[v]) for v in got}
    for w in got:
        walls = ", ".join(f"{m['wall']:.1f}" for m in got[w])
        table.append(f"| {label(w)} | {med[w]:.1f} s | {60 * args.runs / med[w]:.1f} | "
                     f"{med[0] / med[w]:.2f}× | {best[w]:.1f} s | {best[0] / best[w]:.2f}× | "
                     f"{mid(w, 'first'):.1f} s | {mid(w, 'pace'):.1f}/min | {mid(w, 'idle_end'):.1f} s | "
                     f"{mid(w, 'cpu'):.1f} s | {mid(w, 'others'):.2f} | {walls} |")
    body = [SECTION, "", textwrap.fill(
            f"`python bench/sweep.py --runs {args.runs} --seed {args.seed} --repeat {args.repeat}` (the "
            f"first {args.runs} runs of the generality grid; every configuration measured {args.repeat}× "
            "interleaved, each in a fresh process timed from its start to the last result, medians shown; "
            f"{os.cpu_count()}-CPU box shared with other sessions: load average "
            f"{min(m['load'] for m in every):.1f}–{max(m['load'] for m in every):.1f} after the "
            "measurements, and \"others' CPUs\" is how many CPUs the rest of the machine kept busy "
            "during one, from "
            "/proc/stat less our process tree; \"pace after it\" counts the runs that ended after the "
            "first one, so without the start-up; \"best wall\" is the least disturbed measurement).", 96),
            "", *table, "",
            textwrap.fill(f"Two workers: **{speedup:.2f}×** one after another (target {TARGET}×); the "
                          "endings, outcomes, reasons and questions are "
                          f"{'identical' if same else 'NOT identical'} run by run in every configuration and "
                          "repetition.", 96)]
    replace_section(DOCS, SECTION, body)


def label(workers: int) -> str:
    if workers == 0:
        return "one after another (one process)"
    return f"local Dask cluster, {workers} worker{'s' if workers != 1 else ''}"


if __name__ == "__main__":
    sys.exit(main())
