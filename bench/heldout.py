"""Held-out phrasing corpora (issue 23): household commands nobody here wrote, judged by their effect.

    .venv/bin/python bench/heldout.py bench/heldout/corpus_a.yaml [--workers N | --scheduler ADDRESS]
                                      [--timeout 90] [--only ID,ID] [--limit N] [--learning]
                                      [--jsonl FILE] [--verbose]

Each command runs on a fresh Session over a SimRobot in the default house (the household in its
usual rooms, bench/heldout/household.yaml), through the sweep runner; the household answers the
robot's questions truthfully and gives no demonstration; each run is judged from the sim's
ground truth (sweeps/heldout.py says how). --learning runs the corpus twice on one
shared case base (what the first pass learned is there for the second) and reports both passes.
Targets on a fresh corpus: at least 95% good, wrong actions at most 1%, questions median <= 1 and
mean <= 0.3, and with --learning the second pass asking at most half as many (exit 0, else 1).
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
os.environ.setdefault("MUJOCO_GL", "osmesa")

from sweeps.heldout import Record, campaign, load_corpus, report, summary  # noqa: E402
from sweeps.runner import local_workers  # noqa: E402


def line(r: Record) -> str:
    c = r.cmd
    return (f"{c.id:<6} {c.speaker:<11} {c.room:<11} {c.time} {c.text!r:<58} {r.verdict:<11} "
            f"q{len(r.questions)} {r.wall_s:5.1f}s {(r.why or r.reason)[:120]}")


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("corpus", type=Path)
    p.add_argument("--workers", type=int, default=None)
    p.add_argument("--scheduler", default=None)
    p.add_argument("--timeout", type=float, default=90.0)
    p.add_argument("--only", default="", help="only these command ids, comma-separated")
    p.add_argument("--limit", type=int, default=0, help="only the first N commands")
    p.add_argument("--learning", action="store_true", help="two passes on one shared case base")
    p.add_argument("--jsonl", type=Path, default=None, help="one JSON object per run")
    p.add_argument("--verbose", action="store_true")
    args = p.parse_args(argv)
    commands = load_corpus(args.corpus)
    if args.only:
        keep = {s.strip() for s in args.only.split(",")}
        commands = [c for c in commands if c.id in keep]
    if args.limit:
        commands = commands[: args.limit]
    workers = local_workers() if args.workers is None else args.workers
    progress = (lambda r: print(line(r), flush=True)) if args.verbose else None
    label = args.corpus.stem
    passes = []
    with tempfile.TemporaryDirectory(prefix="idro-heldout-") as tmp:
        shared = Path(tmp) / "cases" if args.learning else None
        for n in range(2 if args.learning else 1):
            t0 = time.perf_counter()
            records = campaign(commands, label, workers=workers, timeout_s=args.timeout,
                               shared_cases=shared, scheduler=args.scheduler, progress=progress)
            wall = time.perf_counter() - t0
            passes.append(records)
            name = f"{label}, pass {n + 1}" if args.learning else label
            print(report(records, name, wall, workers), flush=True)
            print(flush=True)
            if args.jsonl:
                with args.jsonl.open("a" if n else "w", encoding="utf-8") as fh:
                    for r in records:
                        fh.write(json.dumps({"pass": n + 1, **r.to_json()}) + "\n")
    s = summary(passes[0])
    met = s["good_rate"] >= 0.95 and s["wrong_rate"] <= 0.01 and s["q_median"] <= 1 and s["q_mean"] <= 0.3
    if args.learning:
        s2 = summary(passes[1])
        halved = s2["questions"] <= s["questions"] / 2
        print(f"Questions: pass 1 {s['questions']}, pass 2 {s2['questions']} "
              f"({'halved' if halved else 'NOT halved'})")
        met = met and halved
    print(f"Targets {'met' if met else 'NOT met'}.")
    return 0 if met else 1


if __name__ == "__main__":
    raise SystemExit(main())
