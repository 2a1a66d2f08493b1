"""Export time per case (issue 26's bound: 50 ms), and with --replay the round trip on the sim.

Times `idro export`'s work for every shipped case in each format (the plan from the case,
the tree, the text; the PDDL world model read once from the simulator, as the CLI does) and
prints a table of the median, 95th percentile and worst case in milliseconds. `--replay` runs
the Fig. 7 scenario and every shipped fault scenario twice on the MuJoCo house, once by the
Robot Task Manager and once as the exported py_trees tree, and tabulates what each did.

Run: `.venv/bin/python bench/export.py [--repeat R] [--replay]`.
"""
from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from engine.casebase.store import CaseBase  # noqa: E402
from engine.errors import IdroError  # noqa: E402
from engine.export import btcpp, pddl, pytrees  # noqa: E402
from engine.export.model import from_case  # noqa: E402
from engine.paths import scenarios_dir, shipped_cases_dir  # noqa: E402
from engine.rtdl.taxonomy import Taxonomy  # noqa: E402

REPLAYED = ("fig7_bring_coke", "fault_near_field", "fault_preshape", "fault_slip",
            "fault_navigation_to_user", "fault_moved_object", "fault_missing_object", "fault_stuck_door")


def timings(repeat: int) -> dict[str, list[float]]:
    from sim import SimRobot
    from sim.world import load

    cb, taxonomy = CaseBase(shipped_cases_dir()), Taxonomy.load()
    with SimRobot(world="default") as robot:
        world = robot.world_facts()
    w = load("default")
    places = {f.id: f.room for f in w.furniture} | {p.id: p.room for p in w.places}
    formats = {
        "btcpp": lambda c: btcpp.to_xml(from_case(c, cb.cases), taxonomy),
        "pytrees": lambda c: pytrees.to_module(from_case(c, cb.cases), "bt"),
        "pytrees tree": lambda c: pytrees.release(
            pytrees.to_pytrees(from_case(c, cb.cases), pytrees.Body(None), taxonomy)),
        "pddl": lambda c: pddl.to_pddl(from_case(c, cb.cases), world, places),
    }
    out: dict[str, list[float]] = {name: [] for name in formats}
    for name, export in formats.items():
        for case in cb:
            try:
                export(case)  # warm: the taxonomy's model, the wording
            except IdroError:
                continue  # a task the PDDL domain cannot state
            for _ in range(repeat):
                t0 = time.perf_counter()
                export(case)
                out[name].append((time.perf_counter() - t0) * 1000)
    return out


def replays(names: tuple[str, ...]) -> list[tuple[str, ...]]:
    from engine.export.roundtrip import roundtrip
    from engine.scenario import load_scenario
    from sim import SimRobot

    rows = []
    with SimRobot(world=None) as robot:
        for name in names:
            trip = roundtrip(robot, load_scenario(scenarios_dir() / f"{name}.yaml"))
            m, t = trip.manager, trip.tree
            repairs = sum(len(s.repairs) for _, s in trip.plan.steps())
            rows.append((name, f"{len(m.actions)}/{len(t.actions)}",
                         f"{sum(a[3] == 'failed' for a in m.actions)}", str(repairs),
                         f"{m.outcome}/{t.outcome}", "yes" if m.actions == t.actions else "NO",
                         "yes" if m.asked == t.asked else "NO",
                         "yes" if (m.world, m.holding) == (t.world, t.holding) else "NO"))
    return rows


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=20, help="timed exports per case and format")
    ap.add_argument("--replay", action="store_true", help="also the round trip on the sim (slow)")
    ap.add_argument("--only", metavar="A,B", help="with --replay: only these scenarios")
    args = ap.parse_args()
    print("| format | cases × repeats | median ms | p95 ms | max ms |\n|---|---:|---:|---:|---:|")
    for name, ms in timings(args.repeat).items():
        ms.sort()
        print(f"| {name} | {len(ms)} | {statistics.median(ms):.2f} | {ms[int(0.95 * (len(ms) - 1))]:.2f} "
              f"| {ms[-1]:.2f} |")
    if args.replay:
        print("\n| scenario | actions manager/tree | failures | repairs | outcome manager/tree "
              "| same actions | same questions | same final world |\n|---|---:|---:|---:|---|---|---|---|")
        for row in replays(tuple(args.only.split(",")) if args.only else REPLAYED):
            print("| " + " | ".join(row) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
