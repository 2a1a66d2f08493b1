"""What the sim tests share: running steps that must each complete, and a shipped scenario's
commands through one real Session (the `robot` fixture, one SimRobot per test module, is in
conftest.py)."""
from __future__ import annotations

from pathlib import Path

from engine import events as ev
from engine.robot import ActionRequest, Outcome
from sim import SimRobot

SCENARIOS = Path(__file__).resolve().parent.parent / "scenarios"


def run(robot: SimRobot, steps: list[ActionRequest]) -> Outcome | None:
    """Execute each step, failing the test at the first that does not complete."""
    out = None
    for step in steps:
        out = robot.execute(step)
        assert out.ok, f"{step.action} failed: {out.reason} {dict(out.percepts)}"
    return out


def run_scenario(robot: SimRobot, tmp_path: Path, name: str,
                 turns=None) -> tuple[list[ev.Done], list[ev.Event]]:
    """Every command of scenarios/NAME.yaml (its own turns, or `turns`) through one Session on
    its world: the Done of each command, and every event."""
    from engine.scenario import ScriptedInteraction, load_scenario
    from engine.session import Session

    scenario = load_scenario(SCENARIOS / f"{name}.yaml")
    interaction = ScriptedInteraction(scenario.turns if turns is None else turns)
    session = Session(robot, cases_dir=tmp_path / "cases", context=scenario.context,
                      interaction=interaction, world=scenario.world, faults=scenario.faults)
    events: list[ev.Event] = []
    session.subscribe(events.append)
    dones = []
    while (text := interaction.next_command()) is not None:
        dones.append(session.command(text))
    return dones, events
