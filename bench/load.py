"""Benchmark: load and validate a 1,000-case RTCD (target <= 1 s).

Run: .venv/bin/python bench/load.py [N]
Copies the seed library under new ids into a temporary directory, then times a cold
CaseBase load (parse + XSD + taxonomy/recovery/CASEREF checks), a warm reload and one add.
"""

from __future__ import annotations

import statistics
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from engine.casebase.store import CaseBase  # noqa: E402
from engine.paths import shipped_cases_dir  # noqa: E402
from engine.rtdl.io import parse_case, write_case  # noqa: E402
from engine.rtdl.taxonomy import Taxonomy  # noqa: E402
from engine.rtdl.validate import schema  # noqa: E402


def make_library(directory: Path, n: int) -> int:
    seeds = [parse_case(p) for p in sorted(shipped_cases_dir().glob("*.xml"))]
    total = 0
    for i in range(n):
        case = replace(seeds[i % len(seeds)], id=f"{seeds[i % len(seeds)].id}-{i:05d}")
        data = write_case(case)
        (directory / f"{case.id}.xml").write_bytes(data)
        total += len(data)
    return total


def timed(fn, repeat: int) -> list[float]:
    out = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        out.append(time.perf_counter() - t)
    return out


def main(argv: list[str]) -> int:
    n = int(argv[0]) if argv else 1000
    t0 = time.perf_counter()
    Taxonomy.load()
    schema()
    setup = time.perf_counter() - t0
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp)
        size = make_library(d, n)
        cold = timed(lambda: CaseBase(d, cache=False), 5)  # every file parsed and validated
        cached = timed(lambda: CaseBase(d, cache=True), 5)  # first one writes the index
        cb = CaseBase(d)
        warm = timed(cb.reload, 5)
        extra = replace(cb.get(next(iter(cb.cases))), id="bench-extra")
        add = timed(lambda: cb.add(extra), 1)
        assert len(cb) == n + 1 and not cb.problems
    rows = [
        ("taxonomy + schema compile (once per process)", setup),
        (f"load + validate {n} files (cold CaseBase), median of 5", statistics.median(cold)),
        (f"load + validate {n} files, worst of 5", max(cold)),
        (f"load {n} files from the cached index (.index/), median of 5", statistics.median(cached)),
        ("reload, nothing changed (stat only), median", statistics.median(warm)),
        ("add one case (lock, re-scan, validate, fsync)", add[0]),
    ]
    print(f"{n} case files, {size / 1024:.0f} KiB in total")
    print(f"{'measure':<58} {'seconds':>9}")
    print("-" * 68)
    for name, secs in rows:
        print(f"{name:<58} {secs:>9.3f}")
    target = statistics.median(cold)
    print("-" * 68)
    print(f"target <= 1.000 s for {n} files: {'met' if target <= 1.0 else 'MISSED'} ({target:.3f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
