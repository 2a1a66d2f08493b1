"""Benchmark: a 100k-case RTCD: cold and warm (indexed) load, Retriever build, retrieve, add.

Run: .venv/bin/python bench/scale.py [--n 100000] [--dir DIR] [--write-docs]
The library (the seed cases under new ids, with Location, Identity, Time and Noise drawn at
random, seeded) is generated once into DIR (default $TMPDIR/idro-scale-N) and reused; each
run copies nothing, it only deletes the index and the cases a previous run added.
Target: a session starts (warm load + Retriever build) in <= 2 s with 100k cases.
`--answers --n 50000`: issue 27's targets, what a user waits for: the first answer of a fresh
`idro retrieve` <= 3 s, a later one <= 0.3 s, <= 250 MiB, and `idro cases stats` at 20k <= 2 s.
Each process's wall time is given with its CPU time: on a shared machine the wall time is
the CPU time plus the wait for a core.
"""

from __future__ import annotations

import argparse
import json
import random
import shutil
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from engine.casebase.cache import CACHE_DIR, CACHE_FILE  # noqa: E402
from engine.casebase.store import CaseBase  # noqa: E402
from engine.paths import shipped_cases_dir  # noqa: E402
from engine.retrieve.similarity import Retriever  # noqa: E402
from engine.rtdl.io import parse_case, write_case  # noqa: E402
from engine.rtdl.model import ContextFeature  # noqa: E402
from engine.rtdl.taxonomy import Taxonomy  # noqa: E402
from engine.rtdl.validate import schema  # noqa: E402
from engine.understand.lexicon import Lexicon  # noqa: E402

DOCS = ROOT / "docs" / "benchmarks.md"
SECTION = "## Case base scale"
ANSWERS_SECTION = "### What a user waits for: a 50k-case base (issue 27)"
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


class Clock:
    """Wall and CPU seconds of each named step (the machine may be shared: CPU shows the work)."""

    def __init__(self) -> None:
        self.steps: dict[str, tuple[float, float]] = {}

    def __call__(self, name: str, fn):
        wall, cpu = time.perf_counter(), time.process_time()
        value = fn()
        self.steps[name] = (time.perf_counter() - wall, time.process_time() - cpu)
        return value


ADDED = "scale-added-"


def measure(directory: Path, n: int, warm_runs: int = 3, cold: dict | None = None) -> dict:
    """Every figure; with `cold` (an earlier run's figures) the cold load is not repeated."""
    for stale in directory.glob(f"{ADDED}*.xml"):  # left by an earlier run
        stale.unlink()
    clock = Clock()
    clock("setup", lambda: (Taxonomy.load(), schema()))
    if cold is None:
        shutil.rmtree(directory / CACHE_DIR, ignore_errors=True)
        cb_cold = clock("cold", lambda: CaseBase(directory))
        assert len(cb_cold) == n and not cb_cold.problems, (len(cb_cold), cb_cold.problems[:3])
        reference = dict(cb_cold.cases)
        del cb_cold
    else:
        clock.steps["cold"] = tuple(cold["steps"]["cold"])
        CaseBase(directory)  # brings the cache up to date with the files
        reference = dict(CaseBase(directory, cache=False).cases) if n <= 10_000 else None
    cache_bytes = (directory / CACHE_DIR / CACHE_FILE).stat().st_size
    warm = []
    for i in range(warm_runs):
        cb = clock(f"warm{i}", lambda: CaseBase(directory))
        warm.append(clock.steps[f"warm{i}"])
        assert len(cb) == n and cb.problems == []
    assert reference is None or dict(cb.cases) == reference  # the index serves the parsed cases
    clock.steps["warm"] = sorted(warm)[len(warm) // 2]
    clock.steps["warm_worst"] = max(warm)
    retriever = clock("model", Retriever)
    clock("attach", lambda: retriever.attach(cb))
    probe = cb.get(next(iter(cb.cases)))
    matches = clock("retrieve", lambda: retriever.retrieve(retriever.model.case_values(probe), k=5))
    assert matches and matches[0].distance == 0.0, matches[:1]

    seed = cb.get(next(iter(cb.cases)))
    context = tuple(
        replace(f, value={"Time": "03:33", "Location": "bathroom", "Identity": "guest"}.get(f.name, f.value))
        for f in seed.context
    )
    added = replace(seed, id=f"{ADDED}{time.time_ns()}", context=context)
    clock("add", lambda: cb.add(added))
    seen = clock("seen", lambda: retriever.retrieve(retriever.model.case_values(added), k=5))
    best = seen[0].distance
    assert best == 0.0 and added.id in {m.case_id for m in seen if m.distance == best}, seen
    assert len(cb) == n + 1 and len(retriever) == n + 1
    other = clock("after_add", lambda: CaseBase(directory))  # the next session: one new file to parse
    assert other.get(added.id) == added
    second = replace(added, id=f"{ADDED}{time.time_ns()}")
    other.add(second)
    clock("add_after_other", lambda: cb.add(replace(added, id=f"{ADDED}{time.time_ns()}")))
    assert second.id in cb and len(cb) == n + 3  # the add re-scanned and saw the other's case
    return {"n": n, "cache_mib": cache_bytes / 2**20, "steps": clock.steps}


# ---- issue 27's figures: what a user waits for ------------------------------------------------
#: Targets for a 50k-case base (first answer cold and warm, memory) and `cases stats` at 20k.
TARGETS = {"first_cold_s": 3.0, "second_s": 0.3, "rss_mib": 250.0, "stats_s": 2.0}
COMMAND = "Bring me a coke"


def _child(args: list[str]) -> tuple[float, float, float]:
    """Wall seconds, peak RSS (MiB) and CPU seconds of one `idro ARGS` process (this worktree's code)."""
    import os
    import subprocess

    env = {**os.environ, "PYTHONPATH": str(ROOT), "MUJOCO_GL": "osmesa"}
    t = time.perf_counter()
    proc = subprocess.Popen([sys.executable, "-m", "idro_tui.cli", *args], cwd=ROOT, env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - t
    proc.returncode = os.waitstatus_to_exitcode(status)
    err = proc.stderr.read().decode() if proc.stderr else ""
    assert proc.returncode == 0, err[-500:]
    return wall, usage.ru_maxrss / 1024, usage.ru_utime + usage.ru_stime


def answers(directory: Path, stats_dir: Path | None) -> dict:
    """`idro retrieve` in a fresh process with no index (cold) and with it (warm), a second
    answer in the same process, and `idro cases stats` (cold, then with its index)."""
    retrieve = ["retrieve", COMMAND, "--json", "--k", "5", "--cases", str(directory)]
    shutil.rmtree(directory / CACHE_DIR, ignore_errors=True)
    out: dict = {"no_index": _child(retrieve), "first": _child(retrieve)}
    out["first_again"] = _child(retrieve)
    out["tiny"] = _child(["retrieve", COMMAND, "--json", "--k", "5", "--cases", str(shipped_cases_dir())])
    from engine import cycle
    from engine.understand.query import Context
    from idro_tui.cmd_retrieve import world_beliefs

    cb = CaseBase(directory)
    lexicon = Lexicon.load()
    retriever = Retriever(lexicon=lexicon).attach(cb)
    context = Context(user="son", location="bedroom", time="01:00")
    world = world_beliefs("default", context)
    ask = lambda: cycle.propose(COMMAND, context, world, {}, lexicon=lexicon, retriever=retriever, k=5)  # noqa: E731
    first = time.perf_counter()
    ask()
    out["first_in_process_s"] = time.perf_counter() - first
    t = time.perf_counter()
    assert ask().matches
    out["second_s"] = time.perf_counter() - t
    if stats_dir is not None:
        stats = ["cases", "stats", "--json", "--cases", str(stats_dir)]
        shutil.rmtree(stats_dir / CACHE_DIR, ignore_errors=True)
        out["stats_no_index"] = _child(stats)
        out["stats"] = _child(stats)
        # One case file edited behind the index: its task category's statistics are computed again.
        edited = min(stats_dir.glob("find-*.xml"))
        original = edited.read_bytes()
        try:
            edited.write_bytes(original.replace(b"</CASE>", b"<!-- edited -->\n</CASE>", 1))
            out["stats_one_edit"] = _child(stats)
        finally:
            edited.write_bytes(original)  # the library as generated (its category is computed again)
    return out


def answer_rows(a: dict) -> list[tuple[str, str, str]]:
    met = lambda v, t: "met" if v <= t else "missed"  # noqa: E731

    def proc(key: str) -> str:
        wall, rss, *cpu = a[key]
        return f"{wall:.2f} s ({cpu[0]:.2f} s CPU), {rss:.0f} MiB" if cpu else f"{wall:.2f} s, {rss:.0f} MiB"

    def target(key: str, limit: str) -> str:
        wall, _, *cpu = a[key]
        said = f"≤ {TARGETS[limit]:g} s: {met(wall, TARGETS[limit])}"
        return said + (f" (CPU: {met(cpu[0], TARGETS[limit])})" if cpu and wall > TARGETS[limit] else "")

    rows = [
        ("`idro retrieve`, fresh process, no index yet (parse + validate every file)", proc("no_index"), ""),
        ("`idro retrieve`, fresh process, index on disk: the first answer", proc("first"),
         f"{target('first', 'first_cold_s')}; ≤ {TARGETS['rss_mib']:g} MiB: "
         f"{met(a['first'][1], TARGETS['rss_mib'])}"),
    ]
    if "first_again" in a:
        rows += [("the same, once more", proc("first_again"), target("first_again", "first_cold_s")),
                 ("the same on the 44 shipped cases (what any command costs)", proc("tiny"), "")]
    rows.append(("a later answer in the same process", f"{a['second_s'] * 1000:.0f} ms",
                 f"≤ {TARGETS['second_s'] * 1000:g} ms: {met(a['second_s'], TARGETS['second_s'])}"))
    if "stats" in a:
        rows += [("`idro cases stats` (20k), no index yet", proc("stats_no_index"), ""),
                 ("`idro cases stats` (20k), index on disk", proc("stats"), target("stats", "stats_s"))]
    if "stats_one_edit" in a:
        rows += [("`idro cases stats` (20k) after one case file was edited (its category again)",
                  proc("stats_one_edit"), target("stats_one_edit", "stats_s"))]
    return rows


def _fmt(pair: tuple[float, float], unit: str = "s") -> str:
    wall, cpu = pair
    if unit == "ms":
        return f"{wall * 1000:.1f} ms | {cpu * 1000:.1f} ms"
    return f"{wall:.3f} s | {cpu:.3f} s"


def rows(r: dict) -> list[tuple[str, str]]:
    s = r["steps"]
    start = tuple(s["warm"][i] + s["model"][i] + s["attach"][i] for i in (0, 1))
    n = f"{r['n']:,}"
    return [
        ("taxonomy + schema compile (once per process)", _fmt(s["setup"])),
        (f"cold load, no cache: parse + validate {n} files, write the cache", _fmt(s["cold"])),
        (f"warm load from the index ({r['cache_mib']:.1f} MiB): scan + stat + read the summaries, "
         "median of 3",
         _fmt(s["warm"])),
        ("warm load, worst of 3", _fmt(s["warm_worst"])),
        ("Retriever() (lexicon + feature model)", _fmt(s["model"])),
        (f"Retriever.attach(casebase): index {n} cases", _fmt(s["attach"])),
        ("**session start = warm load + Retriever build**", _fmt(start)),
        ("one retrieve, top-5", _fmt(s["retrieve"], "ms")),
        ("add one case (lock, validate, write, fsync; no other writer since)", _fmt(s["add"], "ms")),
        ("retrieve after the add: the new case is nearest", _fmt(s["seen"], "ms")),
        ("next session's load (one new file parsed; the index is rewritten after 200)", _fmt(s["after_add"])),
        ("add after another process added (re-scan of every file first)", _fmt(s["add_after_other"], "ms")),
    ]


def table(r: dict) -> str:
    lines = ["| measure | wall | CPU |", "|---|---|---|"]
    lines += [f"| {name} | {value} |" for name, value in rows(r)]
    return "\n".join(lines)


ANSWERS_NOTE = (
    "Where a first answer's time goes: the 44-case row is what any `idro retrieve` costs before "
    "the case base (Python, numpy, the CLI's parser and taxonomy through pure-Python YAML, as this "
    "PyYAML has no libyaml, and `sim.world`, whose package imports MuJoCo and OpenGL for the world "
    "file alone: about 0.4 s CPU and 85 MiB). A 50k-case base adds one stat per file (about 0.3 s "
    "CPU), the summaries' columns from `.index/cases.sqlite` (about 0.25 s) and the Retriever filled "
    "from them (`Retriever.add_many`, about 0.3 s); no case file is parsed and no case is built. "
    "`idro cases stats` keeps each task category's rows in the index under a digest of its cases' "
    "files (name and stamp), the feature model, the near-copy distance and the code that computes "
    "them: from the index no retrieval runs; a category with a changed file is computed again, one "
    "retrieval per case (20k cases: the edited file's category, about 1.8k cases). The cold rows "
    "parse, validate and summarise every file and store each case in the index.")


def write_answers_docs(a: dict, n: int, stats_n: int, command: str, before: dict | None = None,
                       before_label: str = "before", before_note: str = "") -> None:
    """The answers' table, as a sub-section at the end of the scale section; with `before` (an
    earlier run's --json) a column of its figures."""
    lines = [ANSWERS_SECTION, "",
             f"`{command}` ({n:,} case files for `idro retrieve`, {stats_n:,} for `idro cases stats`; "
             "each figure one fresh process, its wall time, CPU time and peak RSS; a 2-core machine "
             "shared with other sessions, so the wall time is the CPU time plus the wait for a core).", ""]
    if before is None:
        lines += ["| measure | figure | target |", "|---|---|---|"]
        lines += [f"| {name} | {value} | {target} |" for name, value, target in answer_rows(a)]
    else:
        earlier = {name: value for name, value, _ in answer_rows(before)}
        lines += [f"| measure | {before_label} | now | target |", "|---|---|---|---|"]
        lines += [f"| {name} | {earlier.get(name, '')} | {value} | {target} |"
                  for name, value, target in answer_rows(a)]
    lines += ["", *([before_note, ""] if before_note else []), ANSWERS_NOTE]
    text = "\n".join(lines) + "\n"
    doc = DOCS.read_text(encoding="utf-8")
    start = doc.find(SECTION)
    assert start >= 0, "write the scale section first (bench/scale.py --write-docs)"
    end = doc.find("\n## ", start + len(SECTION))
    end = len(doc) if end < 0 else end + 1
    body = doc[start:end]
    at = body.find(ANSWERS_SECTION)
    body = (body[:at] if at >= 0 else body.rstrip("\n") + "\n\n") + text + "\n"
    DOCS.write_text(doc[:start] + body + doc[end:], encoding="utf-8")


def write_docs(r: dict, command: str) -> None:
    s = r["steps"]
    start = tuple(s["warm"][i] + s["model"][i] + s["attach"][i] for i in (0, 1))
    load = s["warm"]
    text = (
        f"{SECTION}\n\n"
        f"`{command}` ({r['n']:,} case files generated once from the seed library with Location, "
        "Identity, Time and Noise drawn at random; one run; a 2-core machine shared with other jobs, "
        "so wall time runs above CPU time).\n\n"
        f"{table(r)}\n\n"
        f"Target: a session starts with {r['n']:,} cases in ≤ 2 s: "
        f"{'met' if start[0] <= 2.0 else 'missed'} on this machine ({start[0]:.2f} s wall). The work "
        f"itself is {start[1]:.2f} s of CPU: {load[1]:.2f} s loading the case base and "
        f"{s['model'][1] + s['attach'][1]:.2f} s building the Retriever (the sum of the steps above).\n\n"
        "Where a warm load goes: one stat per file (~5 µs each), reading the summaries' columns "
        "from the index (`<casebase>/.index/cases.sqlite`, engine/casebase/cache.py: each file's "
        "stamp, problems and CaseSummary as columns of one JSON value, and each whole case as a "
        "row read only when a case is asked for), the rest building the id index; no case is "
        "built, and the Retriever is filled from the summaries (Retriever.add_many). The index is "
        "keyed per file by mtime_ns, size, inode and ctime_ns and used from 500 files on; a few new "
        "files are parsed again rather than the index rewritten until 200 (or 1%) are new. An add "
        "re-scans the directory only when the write count in `<casebase>/.lock` says another "
        "process wrote since; the cold figure is from the first run (`--skip-cold` keeps it).\n"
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
    parser.add_argument("--json", type=Path, help="write the figures here (or read them)")
    parser.add_argument("--from-json", action="store_true", help="re-render the figures in --json, no run")
    parser.add_argument("--skip-cold", action="store_true", help="keep the cold-load figure in --json")
    parser.add_argument("--answers", action="store_true",
                        help="issue 27's figures only: the first and a later answer, memory, and "
                             "`cases stats` on a --stats-n library")
    parser.add_argument("--stats-n", type=int, default=20_000)
    parser.add_argument("--before", type=Path, help="--answers: an earlier run's --json, shown beside")
    parser.add_argument("--before-label", default="before", help="the heading of --before's column")
    parser.add_argument("--before-note", default="", help="a paragraph on --before, under the table")
    args = parser.parse_args(argv)
    if args.answers:
        if args.from_json:
            a = json.loads(args.json.read_text(encoding="utf-8"))
            args.json = None
            args.n, args.stats_n = a.get("n", args.n), a.get("stats_n", args.stats_n)
        else:
            directory = args.dir or Path(tempfile.gettempdir()) / f"idro-scale-{args.n}"
            make_library(directory, args.n)
            stats_dir = Path(tempfile.gettempdir()) / f"idro-scale-{args.stats_n}"
            make_library(stats_dir, args.stats_n)
            a = answers(directory, stats_dir) | {"n": args.n, "stats_n": args.stats_n}
        print(f"{args.n:,} cases; stats on {args.stats_n:,}")
        for name, value, target in answer_rows(a):
            print(f"{name:<82} {value:<32} {target}")
        if args.json:
            args.json.write_text(json.dumps(a, indent=1), encoding="utf-8")
        if args.write_docs:
            before = json.loads(args.before.read_text(encoding="utf-8")) if args.before else None
            write_answers_docs(a, args.n, args.stats_n,
                               f".venv/bin/python bench/scale.py --answers --n {args.n} --write-docs",
                               before, args.before_label, args.before_note)
            print(f"wrote {DOCS} ({ANSWERS_SECTION})")
        return 0
    if args.from_json:
        r = json.loads(args.json.read_text(encoding="utf-8"))
    else:
        directory = args.dir or Path(tempfile.gettempdir()) / f"idro-scale-{args.n}"
        t = time.perf_counter()
        make_library(directory, args.n)
        print(f"library: {directory} ({time.perf_counter() - t:.1f} s to generate or find)")
        earlier = json.loads(args.json.read_text(encoding="utf-8")) if args.skip_cold else None
        r = measure(directory, args.n, cold=earlier)
        if args.json:
            args.json.write_text(json.dumps(r, indent=1), encoding="utf-8")
    width = max(len(name) for name, _ in rows(r))
    print(f"{'measure':<{width}}  wall | CPU")
    for name, value in rows(r):
        print(f"{name:<{width}}  {value}")
    if args.write_docs:
        command = ".venv/bin/python bench/scale.py" + (f" --n {r['n']}" if r["n"] != 100_000 else "")
        write_docs(r, command + " --write-docs")
        print(f"wrote {DOCS} ({SECTION})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
