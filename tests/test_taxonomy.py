"""The taxonomy loader: 45 atomic actions, 13 sub-task types, clear errors for a bad file."""

from __future__ import annotations

from pathlib import Path

import pytest

from engine.errors import IdroError
from engine.rtdl.taxonomy import CATEGORIES, EXECUTORS, KINDS, VERIFICATIONS, Taxonomy

REPO = Path(__file__).resolve().parent.parent


def test_shipped_taxonomy_has_45_actions_and_13_subtask_types() -> None:
    tax = Taxonomy.load()
    assert len(tax.actions) == 45
    assert len(tax.subtasks) == 13
    table1 = {"Find_object", "Move_to_location", "Grasp_object", "Throw_object", "Open_door",
              "Handover_object", "Wait", "Get_command", "Push_object", "Pull_object"}  # fmt: skip
    assert table1 <= set(tax.subtasks)


def test_every_action_has_category_verification_kind_executor_and_description() -> None:
    for spec in Taxonomy.load().actions.values():
        assert spec.category in CATEGORIES and spec.verification in VERIFICATIONS
        assert spec.kind in KINDS and spec.executed_by in EXECUTORS
        assert spec.description, spec.name


def test_hybrid_actions_of_fig7_are_vision_checked() -> None:
    tax = Taxonomy.load()
    for name in ("PreshapeGripper", "GraspCylinder"):
        assert tax.actions[name].kind == "hybrid" and tax.actions[name].verification == "vision"
    assert tax.actions["FindLocationFromVision"].choices() == ("far-field", "near-field")
    assert tax.actions["StowArm"].choices() == ()


def test_lookup_helpers() -> None:
    tax = Taxonomy.load()
    assert tax.is_action("Grasp") and not tax.is_action("Grasp_object")
    assert tax.is_subtask("Grasp_object") and not tax.is_subtask("Grasp")
    assert tax.subtasks["Grasp_object"].usual[0] == "CalculateGraspType"


def test_loaded_once_per_path() -> None:
    assert Taxonomy.load() is Taxonomy.load(REPO / "rules" / "taxonomy.yaml")


def test_unknown_kind_names_the_file_line_and_the_choices(tmp_path: Path) -> None:
    bad = tmp_path / "taxonomy.yaml"
    bad.write_text(
        "actions:\n"
        "  Wait: {category: movement, verification: internal, kind: effector, executed_by: robot}\n"
        "  Fly:  {category: movement, verification: internal, kind: rocket, executed_by: robot}\n"
        "subtasks:\n"
        "  Wait: {usual: [Wait]}\n"
    )
    with pytest.raises(
        IdroError, match=rf"^{bad}:3: action 'Fly': kind is 'rocket'; use one of dialogue, effector"
    ):
        Taxonomy.load(bad)


def test_subtask_naming_an_unknown_action_is_refused(tmp_path: Path) -> None:
    bad = tmp_path / "taxonomy.yaml"
    bad.write_text("actions: {}\nsubtasks:\n  Wait: {usual: [Nap]}\n")
    with pytest.raises(IdroError, match=r":3: sub-task 'Wait' lists unknown actions \['Nap'\]"):
        Taxonomy.load(bad)


def test_broken_yaml_names_the_line(tmp_path: Path) -> None:
    bad = tmp_path / "taxonomy.yaml"
    bad.write_text("actions:\n  Wait: {category: [\nsubtasks: {}\n")
    with pytest.raises(IdroError, match=r"taxonomy\.yaml:\d+: not valid YAML"):
        Taxonomy.load(bad)
