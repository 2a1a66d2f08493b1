"""The taxonomy and the sim's handler registry agree: every robot action runs or says why not."""
from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from engine.robot import ActionRequest
from sim.registry import handler, handlers

REPO = Path(__file__).resolve().parent.parent


def taxonomy_actions() -> dict[str, dict]:
    """rules/taxonomy.yaml's actions as written (read raw: the test judges the file itself)."""
    return yaml.safe_load((REPO / "rules" / "taxonomy.yaml").read_text(encoding="utf-8"))["actions"]


def test_every_robot_action_has_a_sim_handler_or_an_unsupported_reason() -> None:
    registered = handlers()
    missing = [name for name, spec in taxonomy_actions().items()
               if spec["executed_by"] == "robot" and name not in registered
               and not str(spec.get("unsupported") or "").strip()]
    assert not missing, f"robot actions with no sim handler and no `unsupported:` reason: {missing}"


def test_every_sim_handler_is_a_robot_action_of_the_taxonomy() -> None:
    actions = taxonomy_actions()
    unknown = [name for name in handlers() if name not in actions]
    dialogue = [name for name in handlers() if name in actions
                and actions[name]["executed_by"] != "robot"]
    assert not unknown, f"sim handlers for names the taxonomy does not have: {unknown}"
    assert not dialogue, f"sim handlers for actions the task manager runs: {dialogue}"


def test_an_action_marked_unsupported_has_no_handler() -> None:
    both = [name for name, spec in taxonomy_actions().items()
            if spec.get("unsupported") and name in handlers()]
    assert not both, f"marked unsupported yet handled by the sim (drop the reason): {both}"


def test_taxonomy_loader_reads_the_unsupported_reason() -> None:
    from engine.rtdl.taxonomy import Taxonomy

    spec = Taxonomy.load().actions["MeasureNoiseLevel"]
    if not hasattr(spec, "unsupported"):
        pytest.skip("ActionSpec has no `unsupported` field yet")
    assert spec.unsupported and not Taxonomy.load().actions["GoAlong"].unsupported


def test_a_second_handler_for_one_action_is_refused() -> None:
    def other(sim, req: ActionRequest) -> dict:
        return {}

    with pytest.raises(RuntimeError, match="two sim handlers for Navigation"):
        handler("Navigation")(other)
    assert handlers()["Navigation"] is not other
