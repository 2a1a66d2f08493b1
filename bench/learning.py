"""Learning-curve benchmark (issue 13): does the robot get better with use?

    .venv/bin/python bench/learning.py [--seed 1] [--commands 100] [--variants full,replay]
                                       [--workers N | --scheduler ADDRESS] [--timeout 90]
                                       [--jsonl FILE | --from FILE] [--write-docs]

A seeded sequence of household commands (sweeps/learning.yaml: generality-grid
commands, the household's habits among them, and tasks no shipped case covers, each with its
demonstration) runs in order on one session and one fresh copy of the shipped case base, the
world reset between commands. Four variants on the same sequence, side by side on the sweep
runner: the full system, no retain, no preference learning, and the nearest case replayed
without the cognitive models. Per block of ten: successes, questions, demonstrations, case-base
size, the chosen case's distance, near-copies. --write-docs writes the table and docs/learning_curve.png into
docs/benchmarks.md. Targets: questions + demonstrations per command over commands 51-100 at most
half of those over 1-50, with no fewer successes; each ablation worse than the full system on
successes or on questions + demonstrations; at most 25 new cases and no near-copies (two cases
of a task closer than rules/retain.yaml's near_copy, as `idro cases stats` counts them) after
the sequence (exit 0, else 1).
The sequence and the figures live in sweeps/learning.py.
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import time
from collections.abc import Sequence
from dataclasses import asdict
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
os.environ.setdefault("MUJOCO_GL", "osmesa")

from sweeps.learning import (  # noqa: E402
    VARIANTS,
    VariantRun,
    campaign,
    report,
    targets,
    write_docs,
)

ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs" / "benchmarks.md"
PNG = ROOT / "docs" / "learning_curve.png"


def main(argv: Sequence[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--commands", type=int, default=100)
    p.add_argument("--variants", metavar="V,V", default=",".join(VARIANTS),
                   help=f"which of: {', '.join(VARIANTS)}")
    p.add_argument("--timeout", type=float, default=90.0, help="wall seconds per command before a cancel")
    p.add_argument("--workers", type=int, default=None, metavar="N",
                   help="local Dask worker processes (default: one per variant; 0 = this process)")
    p.add_argument("--scheduler", metavar="ADDRESS", help="an existing Dask cluster (tcp://HOST:8786)")
    p.add_argument("--jsonl", metavar="FILE", help="write one JSON object per variant into FILE")
    p.add_argument("--from", dest="source", metavar="FILE",
                   help="report (and --write-docs) the runs a --jsonl FILE holds instead of running")
    p.add_argument("--write-docs", action="store_true",
                   help="replace the '## Learning curve' section of docs/benchmarks.md and draw the plot")
    args = p.parse_args(argv)
    variants = [v.strip() for v in args.variants.split(",") if v.strip()]
    unknown = sorted(set(variants) - set(VARIANTS))
    if unknown:
        p.error(f"unknown variants {unknown}; known: {', '.join(VARIANTS)}")
    workers = len(variants) if args.workers is None else args.workers
    where = (f"the Dask scheduler at {args.scheduler}" if args.scheduler else
             "this process, one after another" if workers == 0 else
             f"a local Dask cluster of {min(workers, len(variants))} worker processes")
    if args.source:
        rows = [json.loads(line) for line in Path(args.source).read_text(encoding="utf-8").splitlines()]
        runs = {r["variant"]: VariantRun.from_json(r) for r in rows}
        sweep = rows[0].get("sweep") or {}
        wall = float(sweep.get("wall_s", max(r.wall_s for r in runs.values())))
        where, load = str(sweep.get("where", where)), sweep.get("load")
    else:
        t0 = time.perf_counter()
        runs = campaign(args.seed, commands=args.commands, variants=variants, workers=workers,
                        timeout_s=args.timeout, scheduler=args.scheduler)
        wall = time.perf_counter() - t0
        load = os.getloadavg()[0]
    print(report(runs, args.seed, wall))
    if args.jsonl:
        with open(args.jsonl, "w", encoding="utf-8") as f:
            for run in runs.values():
                row = asdict(run) | {"sweep": {"wall_s": wall, "where": where, "seed": args.seed,
                                            "load": load}}
                f.write(json.dumps(row, ensure_ascii=False) + "\n")
    if args.write_docs:
        command = f"python bench/learning.py --seed {args.seed}" + (
            f" --commands {args.commands}" if args.commands != 100 else "")
        write_docs(runs, args.seed, wall, command, DOCS, PNG, where, load)
    return 0 if targets(runs).get("met") and all(not r.error for r in runs.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
