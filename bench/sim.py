"""Simulation speed during the Fig. 2 "bring me a coke" action sequence, run on SimRobot.

    .venv/bin/python bench/sim.py [--runs N] [--frames N]

Reports simulated seconds per wall second while actions run (snapshots excluded), the whole
run's wall time with one overview snapshot after each sub-task, and ms per 320x240 snapshot.
"""
from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
os.environ.setdefault("MUJOCO_GL", "osmesa")

from engine.robot import ActionRequest  # noqa: E402
from sim import SimRobot  # noqa: E402

# (sub-task, action, value, target, obj, state): the paper's six sub-tasks of Fig. 2
FIG2 = [
    ("Find_object", "FindLocationFromKB", "", "kitchen", "coke", "glass"),
    ("Find_object", "FindLocationFromVision", "far-field", "kitchen", "coke", "glass"),
    ("Move_to_location", "InvokePathPlanner", "", "coke", "coke", "can"),
    ("Move_to_location", "Navigation", "", "coke", "coke", "can"),
    ("Grasp_object", "FindLocationFromVision", "near-field", "coke", "coke", "can"),
    ("Grasp_object", "CalculateGraspType", "", "coke", "coke", "can"),
    ("Grasp_object", "InvokeArmMotionPlanner", "", "coke", "coke", "can"),
    ("Grasp_object", "MoveArm", "", "coke", "coke", "can"),
    ("Grasp_object", "PreshapeGripper", "cylinder", "coke", "coke", "can"),
    ("Grasp_object", "GraspCylinder", "cylinder", "coke", "coke", "can"),
    ("Grasp_object", "StowArm", "", "coke", "coke", "can"),
    ("Find_object", "FindLocationFromKB", "", "user", "", ""),
    ("Move_to_location", "InvokePathPlanner", "", "user", "coke", "can"),
    ("Move_to_location", "Navigation", "", "user", "coke", "can"),
    ("Handover_object", "IdentifyUser", "", "user", "coke", "can"),
    ("Handover_object", "HandOver", "normally", "user", "coke", "can"),
]


def one_run(robot: SimRobot) -> dict[str, float]:
    robot.load_world("default")
    sim_s = act_wall = snap_wall = 0.0
    start = time.perf_counter()
    for i, (subtask, action, value, target, obj, state) in enumerate(FIG2):
        t0 = time.perf_counter()
        out = robot.execute(ActionRequest(action, value, subtask, target, obj, state, "father"))
        act_wall += time.perf_counter() - t0
        sim_s += out.sim_time
        if not out.ok:
            raise SystemExit(f"{action} failed: {out.reason}")
        if i + 1 == len(FIG2) or FIG2[i + 1][0] != subtask:  # a sub-task ends here
            t1 = time.perf_counter()
            robot.snapshot()
            snap_wall += time.perf_counter() - t1
    total = time.perf_counter() - start
    at_hand = float(((robot.sim.obj_pos("coke_can") - robot.sim.site_pos("hand_father")) ** 2)
                    .sum() ** 0.5)
    return {"sim_s": sim_s, "act_wall": act_wall, "total": total, "snap_wall": snap_wall,
            "at_hand": at_hand}


def session_run(robot: SimRobot) -> dict[str, float]:
    """The whole Fig. 7 command through the engine's Session: understand, retrieve, adapt
    (CLIPS), execute in the sim, a PNG snapshot after each sub-task, retain."""
    import tempfile

    from engine import events as ev
    from engine.scenario import ScriptedInteraction, load_scenario
    from engine.session import Session

    scenario = load_scenario(Path(__file__).resolve().parent.parent / "scenarios" / "fig7_bring_coke.yaml")
    with tempfile.TemporaryDirectory() as tmp:
        interaction = ScriptedInteraction(scenario.turns)
        c = scenario.context
        from engine.understand.query import Context

        session = Session(robot, cases_dir=Path(tmp) / "cases", interaction=interaction,
                          context=Context(scenario.user, c.location, c.time, c.noise),
                          snapshots_dir=Path(tmp) / "snaps", world=scenario.world)
        acts: list[ev.ActionEvent] = []
        session.subscribe(lambda e: acts.append(e) if isinstance(e, ev.ActionEvent)
                          and e.status != "started" else None)
        t0 = time.perf_counter()
        done = session.command(interaction.next_command() or "")
        total = time.perf_counter() - t0
        if done.outcome != "success":
            raise SystemExit(f"the Fig. 7 session run ended {done.outcome}: {done.reason}")
    sim_s = sum(a.sim_time for a in acts)
    act_wall = sum(a.elapsed for a in acts)
    return {"sim_s": sim_s, "act_wall": act_wall, "total": total}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--frames", type=int, default=100)
    args = ap.parse_args()
    with SimRobot(render_size=(320, 240)) as robot:
        runs = [one_run(robot) for _ in range(args.runs)]
        full = [session_run(robot) for _ in range(args.runs)]
        frames = []
        for _ in range(args.frames):
            t0 = time.perf_counter()
            robot.snapshot()
            frames.append((time.perf_counter() - t0) * 1000)
    ratio = statistics.median(r["sim_s"] / r["act_wall"] for r in runs)
    total = statistics.median(r["total"] for r in runs)
    sim_s = statistics.median(r["sim_s"] for r in runs)
    snap = statistics.median(frames)
    rows = [
        ("simulated s per wall s (actions)", f"{ratio:.1f}x", ">= 20x"),
        ("Fig. 2 run, wall s (6 snapshots)", f"{total:.2f}", "<= 10 s"),
        ("Fig. 2 run, simulated s", f"{sim_s:.1f}", ""),
        ("ms per 320x240 snapshot (median)", f"{snap:.1f}", "<= 20 ms"),
        ("can to father's hand at the end, m", f"{max(r['at_hand'] for r in runs):.3f}", "< 0.1"),
        ("full Fig. 7 session run: simulated s per wall s (actions)",
         f"{statistics.median(r['sim_s'] / r['act_wall'] for r in full):.1f}x", ">= 20x"),
        ("full Fig. 7 session run: wall s (understand to retain, 6 PNG snapshots)",
         f"{statistics.median(r['total'] for r in full):.2f}", "<= 10 s"),
    ]
    print(f"| measure ({args.runs} runs, {args.frames} frames) | value | target |")
    print("|---|---|---|")
    for name, value, target in rows:
        print(f"| {name} | {value} | {target} |")


if __name__ == "__main__":
    main()
