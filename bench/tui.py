"""The app's responsiveness: start-up to the first frame, and frame gaps while the robot works.

    .venv/bin/python bench/tui.py [--runs 3] [--write-docs]

Each run is a fresh process (so imports count) that runs the app headless at 160x48 with
the real engine, CLIPS and MuJoCo on a temporary copy of cases/, and types "Bring me a coke"
and "A can of coke is also O.K.". Measured in the child:
  first frame  process start -> the app's first frame is composed (the engine and the sim
               load in a worker right after it)
  ready        process start -> engine, sim and case base loaded (typing runs a command)
  worst gap    the longest interval between ticks of a 60 Hz UI-thread timer while the run
               executes: a frame cannot be painted more often than the loop turns, so this
               bounds the worst frame gap the user sees.
"""
from __future__ import annotations

import argparse
import asyncio
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent


def child(t0: float) -> None:
    """Runs in the measured process: prints one JSON line with the timings."""
    sys.path.insert(0, str(REPO))
    os.environ.setdefault("MUJOCO_GL", "osmesa")
    os.environ.setdefault("IDRO_IMAGE", "halfcell")
    from idro_tui.app import IdroApp
    from idro_tui.interaction_ui import Asked

    offset = time.time() - time.perf_counter()  # perf_counter -> wall clock
    tmp = Path(tempfile.mkdtemp())
    shutil.copytree(REPO / "cases", tmp / "cases")
    app = IdroApp(cases_dir=tmp / "cases")
    ticks: list[float] = []

    async def drive() -> dict[str, object]:
        async with app.run_test(size=(160, 48)) as pilot:
            while app.main.first_frame_at is None:
                await pilot.pause(0.001)
            first_cpu = time.process_time()  # CPU the process used: what load cannot inflate
            while app.main.session is None:
                await pilot.pause(0.01)
            app.set_interval(1 / 60, lambda: ticks.append(time.perf_counter()))
            app.main.chat.input.value = "Bring me a coke"
            await app.main.chat.input.action_submit()
            run_start = time.perf_counter()
            answered = False
            while app.main.running or not answered and time.perf_counter() - run_start < 120:
                if isinstance(app.main.interaction.pending, Asked) and not answered:
                    app.main.chat.input.value = "A can of coke is also O.K."
                    await app.main.chat.input.action_submit()
                    answered = True
                await pilot.pause(0.05)
            run_end = time.perf_counter()
            during = [t for t in ticks if run_start <= t <= run_end]
            gaps = [b - a for a, b in zip(during, during[1:], strict=False)]
            outcome = app.main.last_done.outcome if app.main.last_done else "none"
            return {
                "first_frame": app.main.first_frame_at + offset - t0,
                "first_frame_cpu": first_cpu,
                "ready": app.main.ready_at + offset - t0,
                "run_s": run_end - run_start,
                "worst_gap_ms": 1000 * max(gaps) if gaps else float("nan"),
                "p99_gap_ms": 1000 * sorted(gaps)[int(0.99 * (len(gaps) - 1))] if gaps else float("nan"),
                "ticks": len(during),
                "outcome": outcome,
                "trace_rows": len(app.main.trace.rows()),
            }

    result = asyncio.run(drive())
    shutil.rmtree(tmp, ignore_errors=True)
    print("BENCH " + json.dumps(result), flush=True)


def measure(runs: int) -> list[dict[str, float]]:
    out = []
    for _ in range(runs):
        t0 = time.time()
        proc = subprocess.run([sys.executable, __file__, "--child", repr(t0)], capture_output=True,
                              text=True, cwd=REPO, env={**os.environ, "COLORTERM": "truecolor"})
        line = [ln for ln in proc.stdout.splitlines() if ln.startswith("BENCH ")]
        if proc.returncode or not line:
            sys.exit(f"bench/tui.py: the measured app failed:\n{proc.stderr[-2000:]}")
        out.append(json.loads(line[-1][6:]))
    return out


def table(results: list[dict[str, float]]) -> str:
    def med(key: str) -> float:
        return statistics.median(float(r[key]) for r in results)

    worst = max(float(r["worst_gap_ms"]) for r in results)
    rows = [
        ("process start → first frame, s", f"{med('first_frame'):.2f}", "≤ 1 s"),
        ("  CPU seconds the process used by then", f"{med('first_frame_cpu'):.2f}", ""),
        ("process start → engine, sim, case base ready, s", f"{med('ready'):.2f}", ""),
        ("Fig. 7 run in the app, wall s", f"{med('run_s'):.1f}", ""),
        ("worst UI-loop gap during the run, ms (worst of runs)", f"{worst:.0f}", "≤ 100 ms"),
        ("99th-percentile UI-loop gap, ms (median)", f"{med('p99_gap_ms'):.0f}", ""),
    ]
    outcomes = ", ".join(sorted({str(r["outcome"]) for r in results}))
    lines = ["| measure | value | target |", "|---|---|---|"]
    lines += [f"| {a} | {b} | {c} |" for a, b, c in rows]
    load = os.getloadavg()[0]
    lines.append(f"\n{len(results)} runs; run outcomes: {outcomes}; 1-minute load average while "
                 f"measuring {load:.1f} on {os.cpu_count()} cores (other jobs share the machine: "
                 "wall times stretch, CPU seconds do not).")
    return "\n".join(lines)


def write_docs(text: str) -> None:
    path = REPO / "docs" / "benchmarks.md"
    doc = path.read_text(encoding="utf-8") if path.exists() else "# Benchmarks\n"
    section = ("## App\n\n`.venv/bin/python bench/tui.py --write-docs` (each run a fresh process: "
               "the app headless at 160×48 with the real engine, CLIPS and MuJoCo on a copy of "
               "cases/, typing \"Bring me a coke\" and the can answer; a 60 Hz timer on the UI "
               "thread measures the loop's worst gap while the run executes; 2-core machine "
               "shared with other jobs).\n\n" + text + "\n")
    start = doc.find("## App\n")
    if start == -1:
        doc = doc.rstrip("\n") + "\n\n" + section
    else:
        end = doc.find("\n## ", start + 1)
        doc = doc[:start] + section + (doc[end + 1:] if end != -1 else "")
    path.write_text(doc, encoding="utf-8")


def main() -> int:
    parser = argparse.ArgumentParser(description="the app's start-up and frame gaps")
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--write-docs", action="store_true")
    parser.add_argument("--child", type=float, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child is not None:
        child(args.child)
        return 0
    text = table(measure(args.runs))
    print(text)
    if args.write_docs:
        write_docs(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
