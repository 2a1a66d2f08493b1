"""The cognitive models see the plan as it stands at every hook, not the case as it started:
a rule reading `plan-subtask` facts sees a sub-task inserted after start (real CLIPS, with a
test-only rule added to a copy of rules/)."""
from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from engine.decisions import Adaptation
from engine.execute.manager import TaskManager
from engine.paths import rules_dir
from engine.reuse.models import CognitiveModels
from engine.reuse.plan import Plan
from engine.reuse.users import UserStore
from engine.robot import ActionRequest, DoorFact, Outcome, RobotStatus, WorldFacts
from engine.rtdl.taxonomy import Taxonomy
from tests.test_adapt import coke_query, default_world, fig2_case

# Says which sub-task of the plan as it stands, not yet done, the started case did not have.
SEES_INSERTED = """
(defrule note-subtask-the-case-did-not-have
  (current (subtask ?c))
  (plan-subtask (id ?id) (name ?name) (done FALSE))
  (not (subtask (id ?id)))
  (not (decision (rule "note-subtask-the-case-did-not-have") (key ?id)))
  =>
  (assert (decision (model "task") (rule "note-subtask-the-case-did-not-have") (kind "note")
    (change (str-cat ?id " " ?name)) (key ?id))))
"""
RULE = "note-subtask-the-case-did-not-have"


@pytest.fixture
def models(tmp_path: Path) -> CognitiveModels:
    rules = tmp_path / "rules"
    shutil.copytree(rules_dir(), rules)
    with (rules / "user.clp").open("a", encoding="utf-8") as f:
        f.write(SEES_INSERTED)
    return CognitiveModels(rules, users=UserStore(rules / "users.yaml", tmp_path / "preferences.yaml"))


def test_a_hook_sees_a_subtask_inserted_after_start(models: CognitiveModels) -> None:
    case = fig2_case()
    models.start(coke_query(), case, default_world())
    plan = Plan.from_case(case)
    assert [d.rule for d in models.before_subtask(case.subtasks[0], plan=plan.to_subtasks())] == []
    plan.apply(Adaptation("task", "test", "insert-subtask", "wait before the grasp", "",
                          {"before": "3", "name": "Wait", "target": "", "obj": ""}), Taxonomy.load())
    now = [st.frozen() for st in plan.subtasks]
    # not told the plan, the models still hold the one shown last
    assert [d.rule for d in models.before_subtask(case.subtasks[1])] == []
    seen = [d for d in models.before_subtask(case.subtasks[1], plan=now, done=1) if d.rule == RULE]
    assert [d.change for d in seen] == ["7 Wait"]
    # once the run is past it, it is done: the rule no longer reads it as to come
    plan.apply(Adaptation("task", "test", "insert-subtask", "wait at the end", "",
                          {"at": "end", "name": "Wait", "target": "", "obj": ""}), Taxonomy.load())
    later = [st.frozen() for st in plan.subtasks]
    assert [d.change for d in models.before_subtask(case.subtasks[2], plan=later, done=4)
            if d.rule == RULE] == ["8 Wait"]


class _Willing:
    """Every action succeeds, with nothing sensed."""

    def __init__(self, world: WorldFacts) -> None:
        self.world = world

    def execute(self, request: ActionRequest) -> Outcome:
        return Outcome(True)

    def world_facts(self) -> WorldFacts:
        return self.world

    def status(self) -> RobotStatus:
        return RobotStatus(None, True, False, "living_room", (0.0, 0.0, 0.0), 0.0)

    def safe_stop(self) -> Outcome:
        return Outcome(True)


class _Silent:
    def ask(self, question: object) -> None:
        return None

    def demonstrate(self, prompt: str) -> None:
        return None


def test_the_manager_shows_the_models_the_door_the_start_decisions_inserted(models: CognitiveModels) -> None:
    case = fig2_case()
    world = default_world(doors=(DoorFact("bedroom_door", ("bedroom", "living_room"), True),
                                 DoorFact("kitchen_door", ("kitchen", "living_room"), False)))
    start = models.start(coke_query(), case, world)
    assert "insert-open-door-for-closed-door" in [d.rule for d in start]
    manager = TaskManager(_Willing(world), models, Taxonomy.load(), _Silent(),  # type: ignore[arg-type]
                          lambda e: None)
    result = manager.run(Plan.from_case(case), coke_query(), start)
    assert result.outcome == "success", result.reason
    seen = [a.change for a in result.adaptations if a.rule == RULE]
    assert seen and all("Open_door" in s for s in seen), seen
