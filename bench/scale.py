"""Benchmark: a 100k-case RTCD: cold and warm (cached) load, Retriever build, retrieve, add.

Run: .venv/bin/python bench/scale.py [--n 100000] [--dir DIR] [--write-docs]
The library (the seed cases under new ids, with Location, Identity, Time and Noise drawn at
random, seeded) is generated once into DIR (default $TMPDIR/idro-scale-N) and reused; each
run copies nothing, it only deletes the cache and the cases a previous run added.
Target: a session starts (warm load + Retriever build) in <= 2 s with 100k cases.
"""

from __future__ import annotations

import argparse
import random
import shutil
import statistics
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from engine.case_cache import CACHE_DIR  # noqa: E402
from engine.casebase import CaseBase  # noqa: E402
from engine.lexicon import Lexicon  # noqa: E402
from engine.model import ContextFeature  # noqa: E402
from engine.paths import shipped_cases_dir  # noqa: E402
from engine.rtdl import parse_case, write_case  # noqa: E402
from engine.similarity import Retriever  # noqa: E402
from engine.taxonomy import Taxonomy  # noqa: E402
from engine.validate import schema  # noqa: E402

DOCS = ROOT / "docs" / "benchmarks.md"
SECTION = "## Case base scale"
_DONE = ".generated"  # written last: a library without it is regenerated


def make_library(directory: Path, n: int, seed: int = 5) -> None:
    """n case files: seed cases with new ids and a varied context (Location, Identity, Time, Noise)."""
    if (directory / _DONE).exists():
        return
    shutil.rmtree(directory, ignore_errors=True)
    directory.mkdir(parents=True)
    lex = Lexicon.load()
    varied = {
        "Location": list(lex.canonicals("rooms")),
        "Identity": list(lex.canonicals("persons")),
        "Noise": list(lex.canonicals("noise")),
    }
    seeds = [parse_case(p) for p in sorted(shipped_cases_dir().glob("*.xml"))]
    rng = random.Random(seed)
    for i in range(n):
        base = seeds[i % len(seeds)]
        minute = rng.randrange(1440)
        values = {name: rng.choice(options) for name, options in varied.items()}
        values["Time"] = f"{minute // 60:02d}:{minute % 60:02d}"
        context = tuple(
            ContextFeature(f.name, f.type, values.get(f.name, f.value)) for f in base.context
        )
        case = replace(base, id=f"{base.id}-{i:06d}", context=context)
        (directory / f"{case.id}.xml").write_bytes(write_case(case))
    (directory / _DONE).touch()


def timed(fn):
    t = time.perf_counter()
    value = fn()
    return time.perf_counter() - t, value


def measure(directory: Path, n: int, warm_runs: int = 3) -> dict:
    for stale in directory.glob(f"{ADDED}*.xml"):  # left by an earlier run
        stale.unlink()
    shutil.rmtree(directory / CACHE_DIR, ignore_errors=True)
    setup, _ = timed(lambda: (Taxonomy.load(), schema()))
    cold, cb_cold = timed(lambda: CaseBase(directory))
    assert len(cb_cold) == n and not cb_cold.problems, (len(cb_cold), cb_cold.problems[:3])
    cache_bytes = (directory / CACHE_DIR / "cases.pickle").stat().st_size
    warm = []
    for _ in range(warm_runs):
        secs, cb = timed(lambda: CaseBase(directory))
        warm.append(secs)
    assert dict(cb.cases) == dict(cb_cold.cases) and cb.problems == []  # the cache serves the same cases
    del cb_cold
    model_secs, retriever = timed(Retriever)
    attach_secs, _ = timed(lambda: retriever.attach(cb))
    probe = cb.get(next(iter(cb.cases)))
    query = retriever.model.case_values(probe)
    retrieve_secs, matches = timed(lambda: retriever.retrieve(query, k=5))
    assert matches and matches[0].distance == 0.0, matches[:1]

    seed = cb.get(next(iter(cb.cases)))
    context = tuple(
        replace(f, value={"Time": "03:33", "Location": "bathroom", "Identity": "guest"}.get(f.name, f.value))
        for f in seed.context
    )
    added = replace(seed, id=f"{ADDED}{time.time_ns()}", context=context)
    add_secs, _ = timed(lambda: cb.add(added))
    seen_secs, seen = timed(lambda: retriever.retrieve(retriever.model.case_values(added), k=5))
    best = seen[0].distance
    assert best == 0.0 and added.id in {m.case_id for m in seen if m.distance == best}, seen
    assert len(cb) == n + 1 and len(retriever) == n + 1
    reload_secs, _ = timed(lambda: CaseBase(directory))  # the next session: one new file to parse
    return {
        "n": n,
        "setup": setup,
        "cold": cold,
        "cache_mib": cache_bytes / 2**20,
        "warm": statistics.median(warm),
        "warm_worst": max(warm),
        "model": model_secs,
        "attach": attach_secs,
        "retrieve_ms": retrieve_secs * 1000,
        "add": add_secs,
        "seen_ms": seen_secs * 1000,
        "after_add": reload_secs,
    }


ADDED = "scale-added-"


def rows(r: dict) -> list[tuple[str, str]]:
    start = r["warm"] + r["model"] + r["attach"]
    return [
        ("taxonomy + schema compile (once per process)", f"{r['setup']:.3f} s"),
        (f"cold load, no cache: parse + validate {r['n']:,} files, write the cache", f"{r['cold']:.1f} s"),
        ("cache file size", f"{r['cache_mib']:.1f} MiB"),
        ("warm load from the cache (scan + stat + unpickle + CASEREF checks), median of 3",
         f"{r['warm']:.3f} s"),
        ("warm load, worst of 3", f"{r['warm_worst']:.3f} s"),
        ("Retriever() (lexicon + feature model)", f"{r['model']:.3f} s"),
        (f"Retriever.attach(casebase): index {r['n']:,} cases", f"{r['attach']:.3f} s"),
        ("session start = warm load + Retriever build", f"{start:.3f} s"),
        ("one retrieve, top-5", f"{r['retrieve_ms']:.1f} ms"),
        ("add one case (lock, scan, validate, write, fsync)", f"{r['add'] * 1000:.0f} ms"),
        ("retrieve after the add: the new case is nearest", f"{r['seen_ms']:.1f} ms"),
        ("next session's load (one new file parsed, cache rewritten)", f"{r['after_add']:.3f} s"),
    ]


def table(r: dict) -> str:
    lines = ["| measure | value |", "|---|---|"]
    lines += [f"| {name} | {value} |" for name, value in rows(r)]
    return "\n".join(lines)


def write_docs(r: dict, command: str) -> None:
    start = r["warm"] + r["model"] + r["attach"]
    verdict = "met" if start <= 2.0 else "missed"
    text = (
        f"{SECTION}\n\n"
        f"`{command}` ({r['n']:,} case files generated once from the seed library with Location, "
        "Identity, Time and Noise drawn at random; one run; 2-core machine shared with other jobs, "
        "so expect ±30%).\n\n"
        f"{table(r)}\n\n"
        f"Target: a session starts with {r['n']:,} cases in ≤ 2 s — {verdict} ({start:.2f} s). "
        "The cache (`<casebase>/.index/cases.pickle`, engine/case_cache.py) is keyed per file by "
        "mtime_ns, size and inode; equal sub-tasks and features are stored once. The stat of every "
        "file (~5 µs each here) is the floor of a warm load.\n"
    )
    doc = DOCS.read_text(encoding="utf-8") if DOCS.exists() else "# Benchmarks\n"
    start_at = doc.find(SECTION)
    if start_at < 0:
        doc = doc.rstrip("\n") + "\n\n" + text
    else:
        nxt = doc.find("\n## ", start_at + len(SECTION))
        doc = doc[:start_at] + text + ("\n" + doc[nxt + 1 :] if nxt >= 0 else "")
    DOCS.write_text(doc, encoding="utf-8")


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=100_000)
    parser.add_argument("--dir", type=Path)
    parser.add_argument("--write-docs", action="store_true")
    args = parser.parse_args(argv)
    directory = args.dir or Path(tempfile.gettempdir()) / f"idro-scale-{args.n}"
    secs, _ = timed(lambda: make_library(directory, args.n))
    print(f"library: {directory} ({secs:.1f} s to generate or find)")
    r = measure(directory, args.n)
    width = max(len(name) for name, _ in rows(r))
    for name, value in rows(r):
        print(f"{name:<{width}}  {value:>10}")
    if args.write_docs:
        command = ".venv/bin/python bench/scale.py" + (f" --n {args.n}" if args.n != 100_000 else "")
        write_docs(r, command + " --write-docs")
        print(f"wrote {DOCS} ({SECTION})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
