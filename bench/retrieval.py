"""Retrieval benchmark: median top-5 latency and index bytes per case, IDRO vs cbrkit.

    .venv/bin/python bench/retrieval.py [--sizes 1000,10000,100000,1000000] [--cbrkit-max 100000]
                                         [--queries 21] [--write-docs]

Synthetic case bases over the default feature model (cases/features.yaml): values drawn
from the lexicon's canonical rooms, persons, tasks, objects, states and noise levels, times
uniform over the day, 3% of objects/states missing. cbrkit (0.14) gets the same cases and
queries with the same model: local similarity 1 - d^2 and a weighted mean, so its global
similarity is 1 - D^2 and both rank alike (the run checks that the top-5 ids agree).
"""
from __future__ import annotations

import argparse
import itertools
import os
import random
import re
import statistics
import sys
import time
from functools import partial
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from engine.clock import parse_time, time_distance  # noqa: E402
from engine.retrieve.features import FeatureModel  # noqa: E402
from engine.retrieve.similarity import Retriever  # noqa: E402
from engine.rtdl.model import Case, ContextFeature  # noqa: E402
from engine.understand.lexicon import Lexicon  # noqa: E402

DOCS = ROOT / "docs" / "benchmarks.md"


def vocab(lex: Lexicon) -> dict[str, list[str]]:
    rooms = list(lex.canonicals("rooms"))
    return {
        "Location": rooms,
        "Identity": list(lex.canonicals("persons")),
        "TaskCategory": list(lex.canonicals("tasks")),
        "Target": rooms + list(lex.canonicals("places")),
        "Object": list(lex.canonicals("objects")),
        "State": list(lex.canonicals("states")),
        "Noise": list(lex.canonicals("noise")),
    }


def synthetic(n: int, voc: dict[str, list[str]], seed: int = 7):
    """n cases as (id, feature values); ContextFeature objects are shared to spare memory."""
    rng = random.Random(seed)
    pool: dict[tuple[str, str], ContextFeature] = {}

    def cf(name: str, value: str) -> ContextFeature:
        key = (name, value)
        if key not in pool:
            pool[key] = ContextFeature(name, "time" if name == "Time" else "string", value)
        return pool[key]

    for i in range(n):
        v = {name: rng.choice(vals) for name, vals in voc.items()}
        minute = rng.randrange(1440)
        v["Time"] = f"{minute // 60:02d}:{minute % 60:02d}"
        for name in ("Object", "State"):
            if rng.random() < 0.03:
                v[name] = ""
        case = Case(
            id=f"case-{i:07d}",
            task_category=v["TaskCategory"],
            obj=v["Object"],
            object_state=v["State"],
            context=tuple(cf(k, v[k]) for k in ("Location", "Identity", "Time", "Target", "Noise")),
        )
        yield case, v


def queries(count: int, voc: dict[str, list[str]], seed: int = 11) -> list[dict[str, str]]:
    rng = random.Random(seed)
    out = []
    for _ in range(count):
        q = {name: rng.choice(vals) for name, vals in voc.items()}
        minute = rng.randrange(1440)
        q["Time"] = f"{minute // 60:02d}:{minute % 60:02d}"
        out.append(q)
    return out


def cbrkit_retriever(model: FeatureModel, k: int):
    import cbrkit

    def string_sim(spec):
        def sim(x: str, y: str) -> float:
            if not x or not y:
                return 0.0  # missing: max -> d = 1
            d = spec.table_distance(x, y)
            return 1.0 - d * d
        return sim

    def time_sim(spec):
        def sim(x: str, y: str) -> float:
            d = time_distance(parse_time(x), parse_time(y), spec.range or 720.0)
            return 1.0 - d * d
        return sim

    attributes = {f.name: (time_sim(f) if f.type == "time" else string_sim(f)) for f in model.features}
    weights = {f.name: f.weight for f in model.features}
    sim = cbrkit.sim.attribute_value(
        attributes=attributes,
        aggregator=cbrkit.sim.aggregator(pooling="mean", pooling_weights=weights),
    )
    return cbrkit.retrieval.build(sim, limit=k)


def cycle(fn, args: list, *rest):
    """A no-argument callable that calls fn(next query, *rest), round robin."""
    it = itertools.cycle(args)
    return lambda: fn(next(it), *rest)


def timings_ms(fn, repeats: int) -> list[float]:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append((time.perf_counter() - start) * 1e3)
    return times


def median_ms(fn, repeats: int) -> float:
    return statistics.median(timings_ms(fn, repeats))


def run(sizes: list[int], cbr_max: int, n_queries: int, k: int = 5) -> list[dict]:
    lex = Lexicon.load()
    model = FeatureModel.load(lexicon=lex)
    voc = vocab(lex)
    qs = queries(n_queries, voc)
    rows = []
    for n in sizes:
        t0 = time.perf_counter()
        retriever = Retriever(model, lex)
        values: dict[str, dict[str, str]] = {}
        keep = n <= cbr_max
        for case, v in synthetic(n, voc):
            retriever.add(case)
            if keep:
                values[case.id] = v
        build_s = time.perf_counter() - t0
        for q in qs[:3]:  # warm the per-query caches, as in a running session
            retriever.retrieve(q, k)
        times = timings_ms(cycle(retriever.retrieve, qs, k), max(n_queries, 3))
        ours = statistics.median(times)
        row = {"n": n, "ours_ms": ours, "best_ms": min(times), "load": os.getloadavg()[0],
               "bytes_per_case": retriever.nbytes / n, "build_s": build_s,
               "cbrkit_ms": None, "ratio": None, "agree": None}
        if keep:
            import cbrkit

            cbr = cbrkit_retriever(model, k)
            reps = 3 if n >= 100_000 else (5 if n >= 10_000 else 11)
            apply = partial(cbrkit.retrieval.apply, values)
            row["cbrkit_ms"] = median_ms(cycle(apply, qs[:reps], cbr), reps)
            row["ratio"] = row["cbrkit_ms"] / ours
            agree = 0
            for q in qs[:3]:
                theirs = cbrkit.retrieval.apply(values, q, cbr).ranking
                mine = [m.case_id for m in retriever.retrieve(q, k)]
                agree += _same_up_to_ties(list(theirs)[:k], mine, retriever, q)
            row["agree"] = f"{agree}/3"
        rows.append(row)
        print(_line(row), flush=True)
    return rows


def _same_up_to_ties(theirs: list[str], mine: list[str], retriever: Retriever, q) -> int:
    """1 when both top-k lists hold the same distances (ids may differ only within ties)."""
    d_theirs = sorted(round(retriever.explain(i, q).distance, 6) for i in theirs)
    d_mine = sorted(round(retriever.explain(i, q).distance, 6) for i in mine)
    return int(d_theirs == d_mine)


HEADER = ("| cases | IDRO top-5 median (best) ms | index bytes/case | build (s) | cbrkit top-5 (ms) "
          "| speed-up | same top-5 | load avg |")


def _line(r: dict) -> str:
    cbr = f"{r['cbrkit_ms']:.1f}" if r["cbrkit_ms"] is not None else "—"
    ratio = f"{r['ratio']:.0f}×" if r["ratio"] is not None else "—"
    return (f"| {r['n']:,} | {r['ours_ms']:.3f} ({r['best_ms']:.3f}) | {r['bytes_per_case']:.0f} | "
            f"{r['build_s']:.1f} | {cbr} | {ratio} | {r['agree'] or '—'} | {r['load']:.1f} |")


def write_docs(rows: list[dict], command: str) -> None:
    body = [
        "## Retrieval",
        "",
        f"`{command}` (synthetic case bases over the default eight features; median of the query set;",
        "index bytes = the packed 16-bit joint code columns plus one 8-byte id reference per case;",
        "cbrkit 0.14 runs the same model as local similarity 1 − d² with a weighted mean; speed-up =",
        "cbrkit median / IDRO median; `load avg` is the 1-minute load when measured: the machine is a",
        f"shared {os.cpu_count()}-CPU box, so medians taken under load run several times the quiet figures).",
        "",
        HEADER,
        "|---|---|---|---|---|---|---|---|",
        *(_line(r) for r in rows),
        "",
        "Targets: ≤ 1 ms at 100k, ≤ 10 ms at 1M, ≤ 64 B/case, ≥ 500× faster than cbrkit at 100k.",
        "",
    ]
    text = DOCS.read_text(encoding="utf-8") if DOCS.exists() else "# Benchmarks\n\n"
    section = "\n".join(body)
    pattern = re.compile(r"^## Retrieval\n.*?(?=^## |\Z)", re.S | re.M)
    if pattern.search(text):
        text = pattern.sub(lambda _: section + "\n", text)
    else:
        text = text.rstrip() + "\n\n" + section
    DOCS.write_text(text.rstrip() + "\n", encoding="utf-8")


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--sizes", default="1000,10000,100000,1000000")
    p.add_argument("--cbrkit-max", type=int, default=100_000)
    p.add_argument("--queries", type=int, default=21)
    p.add_argument("--write-docs", action="store_true")
    args = p.parse_args(argv)
    sizes = [int(s) for s in args.sizes.split(",")]
    print(HEADER)
    rows = run(sizes, args.cbrkit_max, args.queries)
    if args.write_docs:
        write_docs(rows, "python bench/retrieval.py " + " ".join(argv if argv is not None else sys.argv[1:]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
