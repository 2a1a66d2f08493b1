"""What the sim tests share: running steps that must each complete (the `robot` fixture,
one SimRobot per test module, is in conftest.py)."""
from __future__ import annotations

from engine.robot import ActionRequest, Outcome
from sim import SimRobot


def run(robot: SimRobot, steps: list[ActionRequest]) -> Outcome | None:
    """Execute each step, failing the test at the first that does not complete."""
    out = None
    for step in steps:
        out = robot.execute(step)
        assert out.ok, f"{step.action} failed: {out.reason} {dict(out.percepts)}"
    return out
