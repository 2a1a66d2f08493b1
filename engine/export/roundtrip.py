"""The round trip: a scenario run by IDRO's Robot Task Manager, its plan exported from the run's
events, and the exported py_trees tree ticked on the same robot from the same start. What the
two runs did (actions, questions, outcome, final world) side by side (tests, bench/export.py)."""
from __future__ import annotations

import json
import tempfile
from dataclasses import dataclass
from pathlib import Path

from engine import events as ev
from engine.export import pytrees
from engine.export.model import ExportPlan
from engine.export.runlog import from_run
from engine.robot import Robot, WorldFacts
from engine.rtdl.taxonomy import Taxonomy
from engine.scenario import Scenario, ScriptedInteraction

Log = list[tuple[int, int, str, str]]  # subtask, action id, action, completed | failed


@dataclass(frozen=True)
class Side:
    outcome: str
    actions: Log
    asked: tuple[str, ...]
    world: WorldFacts
    holding: str | None


@dataclass(frozen=True)
class RoundTrip:
    plan: ExportPlan
    manager: Side
    tree: Side
    events: tuple[ev.Event, ...]
    world_before: WorldFacts  # the world as the command began (the PDDL problem's facts)

    @property
    def same(self) -> bool:
        return self.manager == self.tree


def _start(robot: Robot, scenario: Scenario) -> None:
    """The scenario's world, with the speaker where its context says (as the Session does)."""
    robot.load_world(scenario.world, scenario.faults)
    where = scenario.context.location
    if where and robot.world_facts().people.get(scenario.user) != where:
        robot.place_person(scenario.user, where)


def roundtrip(robot: Robot, scenario: Scenario, cases_dir: Path | None = None) -> RoundTrip:
    """Run `scenario`'s first command with the manager, then its exported tree with py_trees."""
    from engine.session import Session

    with tempfile.TemporaryDirectory(prefix="idro-roundtrip-") as tmp:
        interaction = ScriptedInteraction(scenario.turns)
        session = Session(robot, cases_dir=cases_dir or Path(tmp) / "cases", context=scenario.context,
                          interaction=interaction, world=scenario.world, faults=scenario.faults)
        _start(robot, scenario)
        before = robot.world_facts()
        events: list[ev.Event] = []
        session.subscribe(events.append)
        text = interaction.next_command()
        done = session.command(text or "")
        manager = Side(done.outcome, [(e.subtask, e.action_id, e.action, e.status) for e in events
                                      if isinstance(e, ev.ActionEvent) and e.status != "started"],
                       tuple(e.text for e in events if isinstance(e, ev.Question)),
                       robot.world_facts(), robot.status().holding)
        run = Path(tmp) / "run.jsonl"
        run.write_text("".join(json.dumps(e.to_json()) + "\n" for e in events), encoding="utf-8")
        plan = from_run(run, session.casebase.cases)
    _start(robot, scenario)
    answers = ScriptedInteraction(scenario.turns)
    answers.next_command()
    outcome, body = pytrees.replay(plan, robot, Taxonomy.load(), answers)
    tree = Side(outcome, body.log, tuple(body.asked), robot.world_facts(), robot.status().holding)
    return RoundTrip(plan, manager, tree, tuple(events), before)
