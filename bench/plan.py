"""Planning time: command text -> adapted plan (understand + retrieve + adapt), no execution.

Median over many commands with a case base of 1,000 cases made by varying the shipped
library's contexts. Run: `.venv/bin/python bench/plan.py [--cases N] [--repeat R]`.

Each call is timed from the command text to the adapted, routed plan (Previewer.preview), in
wall time and in the calling thread's CPU time: on a machine other jobs share, wall time
also counts the time the process waited for a core.
"""
from __future__ import annotations

import argparse
import itertools
import statistics
import sys
import time
from dataclasses import replace
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from engine.casebase.store import CaseBase  # noqa: E402
from engine.paths import shipped_cases_dir  # noqa: E402
from engine.preview import Previewer  # noqa: E402
from engine.robot import DoorFact, ObjectFact, WorldFacts  # noqa: E402
from engine.rtdl.model import ContextFeature  # noqa: E402
from engine.understand.query import Context  # noqa: E402

COMMANDS = [
    "Bring me a coke", "could you fetch me a cola please", "get me a glass of coke",
    "brnig me a coke", "throw this can into the wastebasket", "vacuum the living room",
    "guide the guest to the kitchen", "open the bedroom door", "bring me the book",
    "push the chair", "put the cup away", "find my book",
]
USERS = ["father", "son", "daughter", "grandmother", "guest"]
ROOMS = ["bedroom", "kitchen", "living_room"]
TIMES = ["01:00", "07:30", "12:00", "18:45", "22:10"]
NOISES = ["calm", "normal", "noisy"]


def synthetic_cases(n: int) -> dict:
    seed = list(CaseBase(shipped_cases_dir()).cases.values())
    out = {}
    variants = itertools.product(USERS, ROOMS, TIMES, NOISES)
    pairs = zip(itertools.cycle(seed), itertools.cycle(variants))
    for i, (case, (user, room, when, noise)) in enumerate(pairs):
        if i >= n:
            break
        if any(st.case_ref for st in case.subtasks):
            continue
        ctx = {f.name: f for f in case.context}
        ctx["Identity"] = ContextFeature("Identity", "string", user)
        ctx["Location"] = ContextFeature("Location", "string", room)
        ctx["Time"] = ContextFeature("Time", "time", when)
        ctx["Noise"] = ContextFeature("Noise", "string", noise)
        new = replace(case, id=f"{case.id}-v{i:04d}", context=tuple(ctx.values()))
        out[new.id] = new
    return out


def house() -> WorldFacts:
    return WorldFacts(
        rooms=tuple(ROOMS),
        objects=(
            ObjectFact("coke_can", "coke", "can", "cylinder", "kitchen", 0.35),
            ObjectFact("cup", "cup", "cup", "cylinder", "kitchen", 0.25),
            ObjectFact("book", "book", "box", "box", "living_room", 0.4),
            ObjectFact("water_bottle", "water", "bottle", "cylinder", "kitchen", 0.6),
        ),
        doors=(DoorFact("bedroom", ("bedroom", "living_room"), True),
               DoorFact("kitchen", ("kitchen", "living_room"), True)),
        people={"father": "bedroom", "son": "bedroom", "guest": "living_room"},
        robot_room="living_room",
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--cases", type=int, default=1000)
    ap.add_argument("--repeat", type=int, default=30)
    args = ap.parse_args()
    cases = synthetic_cases(args.cases)
    planner = Previewer(cases)
    world = house()
    rows = []
    for text in COMMANDS:
        ctx = Context(user="son", location="bedroom", time="01:00", noise="calm")
        planner.preview(text, ctx, world)  # warm
        wall, cpu = [], []
        for _ in range(args.repeat):
            t0, c0 = time.perf_counter(), time.thread_time()
            plan = planner.preview(text, ctx, world)
            cpu.append((time.thread_time() - c0) * 1000)
            wall.append((time.perf_counter() - t0) * 1000)
        rows.append((text, plan.case_id, len(plan.steps), statistics.median(wall), statistics.median(cpu)))
    print(f"planning time, {len(cases)} cases, median of {args.repeat} runs per command")
    print(f"{'command':<40} {'case':<34} {'steps':>5} {'ms':>7} {'cpu ms':>7}")
    for text, cid, n, ms, cpu_ms in rows:
        print(f"{text:<40} {cid:<34} {n:>5} {ms:>7.2f} {cpu_ms:>7.2f}")
    overall = statistics.median(r[3] for r in rows)
    overall_cpu = statistics.median(r[4] for r in rows)
    print(f"{'median over commands':<81} {overall:>7.2f} {overall_cpu:>7.2f}  (target <= 2 ms, issue 22)")


if __name__ == "__main__":
    main()
