"""Validation reports every problem with file:line; the shipped library is valid and runnable;
`idro cases validate` exits 0 or 2 with one line per problem."""

from __future__ import annotations

import re
import shutil
from collections import Counter
from pathlib import Path

import pytest

from engine.rtdl.io import parse_case
from engine.rtdl.model import Case, SubTask
from engine.rtdl.taxonomy import Taxonomy
from engine.rtdl.validate import Problem, validate_case, validate_casebase, validate_file
from idro_tui.cli import main

REPO = Path(__file__).resolve().parent.parent
BAD = REPO / "tests" / "data" / "bad_cases"
BAD_FILES = sorted(BAD.glob("*.xml"))
SHIPPED = sorted((REPO / "cases").glob("*.xml"))
_EXPECT = re.compile(r"<!-- expect (\d+): (.*?) -->")

# What the simulation implements (sim/); shipped cases may use only these.
SIM_ACTIONS = set(
    "InvokePathPlanner Navigation GoToward GoForward GoBackward TurnToward Stop Wait CalculateGraspType "
    "InvokeArmMotionPlanner MoveArm PreshapeGripper Grasp GraspCylinder GraspBox HandOver Release "
    "ThrowObject StowArm PushWithArm PullWithArm SwingDoor Vacuum CheckCoverage FindLocationFromVision "
    "FindLocationFromKB "
    "CheckDoorState CheckStability IdentifyUser DetectObstacle CheckGripForce Pour CheckQuantityWater "
    "PromptToUserText PromptToUserVoice AskUserConfirmation".split()
)
SIM_OBJECTS = {"coke", "cup", "book", "water"}
HOUSEHOLD = {"father", "son", "daughter", "grandmother", "guest"}
ROOMS = {"bedroom", "kitchen", "living_room"}


def expectations(path: Path) -> list[tuple[int, str]]:
    return [(int(line), text) for line, text in _EXPECT.findall(path.read_text(encoding="utf-8"))]


def test_problem_prints_as_file_line_message() -> None:
    assert str(Problem("cases/x.xml", 12, "NUMST says 2")) == "cases/x.xml:12: NUMST says 2"


@pytest.mark.parametrize("path", BAD_FILES, ids=[p.stem for p in BAD_FILES])
def test_each_validation_rule_has_a_failing_file(path: Path) -> None:
    expected = expectations(path)
    assert expected, f"{path.name} states what it expects in <!-- expect LINE: TEXT --> comments"
    problems = validate_file(path)
    for line, text in expected:
        assert any(p.line == line and text in p.message and p.file == str(path) for p in problems), (
            f"expected line {line}: {text!r}; got {[str(p) for p in problems]}"
        )


def test_a_file_with_many_problems_reports_every_one() -> None:
    path = BAD / "many_problems.xml"
    assert len(validate_file(path)) == len(expectations(path)) == 4


def test_casebase_rules_duplicate_ids_dangling_and_cyclic_caserefs() -> None:
    files = sorted((BAD / "casebase").glob("*.xml"))
    loaded = [(parse_case(p), p) for p in files]
    problems = validate_casebase(loaded)
    for path in files:
        mine = [p for p in problems if p.file == str(path)]
        expected = expectations(path)
        assert len(mine) == len(expected), (path.name, [str(p) for p in mine])
        for line, text in expected:
            assert any(p.line == line and text in p.message for p in mine), (
                path.name,
                [str(p) for p in mine],
            )


def test_self_reference_is_a_cycle() -> None:
    case = Case("loop", "Searching", subtasks=(SubTask(1, "Find_object", case_ref="loop"),))
    problems = validate_casebase([(case, "loop.xml")])
    assert [p.message for p in problems] == ["CASEREF cycle loop -> loop; break it"]


def test_validate_case_checks_caserefs_against_the_given_cases() -> None:
    case = Case("parent", "Searching", subtasks=(SubTask(1, "Find_object", case_ref="child"),))
    assert validate_case(case) == []  # no case base given: only the file's own rules
    assert "not in the case base" in validate_case(case, {})[0].message
    child = Case("child", "Searching")
    assert validate_case(case, {"child": child}) == []


def test_every_shipped_case_is_valid() -> None:
    for path in SHIPPED:
        assert validate_file(path) == [], path
    assert validate_casebase([(parse_case(p), p) for p in SHIPPED]) == []


def test_shipped_library_covers_ten_categories_with_full_context() -> None:
    cases = [parse_case(p) for p in SHIPPED]
    assert len(cases) >= 40
    categories = Counter(c.task_category for c in cases)
    assert set(categories) >= {
        "Carrying", "Throwing", "Vacuuming", "OpeningDoor", "ClosingDoor",
        "Guiding", "Pushing", "Pulling", "PuttingAway", "Searching",
    }  # fmt: skip
    for case in cases:
        assert [f.name for f in case.context] == ["Location", "Identity", "Time", "Target", "Noise"], case.id
        assert case.feature("Identity") in HOUSEHOLD, case.id
        assert case.feature("Location") in ROOMS, case.id
        assert re.fullmatch(r"\d\d:\d\d", case.feature("Time") or ""), case.id
        assert case.feature("Noise") in {"calm", "normal", "noisy"}, case.id
        assert case.id == Path(case.id).name and (REPO / "cases" / f"{case.id}.xml").is_file()


def test_shipped_cases_use_only_what_the_simulation_implements() -> None:
    taxonomy = Taxonomy.load()
    for path in SHIPPED:
        case = parse_case(path)
        assert case.obj in SIM_OBJECTS | {"", "door"}, case.id
        for st in case.subtasks:
            for aa in st.actions:
                assert aa.name in SIM_ACTIONS, (case.id, aa.name)
                choices = taxonomy.actions[aa.name].choices()
                if choices and aa.value:
                    assert aa.value in choices, (case.id, aa.name, aa.value)


# ---- idro cases validate ---------------------------------------------------------------------
def test_cli_validate_shipped_library_exits_0(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--cases", str(REPO / "cases"), "cases", "validate"]) == 0
    assert f"{len(SHIPPED)} case file(s) valid" in capsys.readouterr().out


def test_cli_validate_bad_files_exits_2_with_one_line_per_problem(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    for name in ("numst_mismatch.xml", "unknown_action.xml"):
        shutil.copy(BAD / name, tmp_path / name)
    assert main(["cases", "validate", str(tmp_path), "--cases", str(tmp_path)]) == 2
    captured = capsys.readouterr()
    lines = captured.out.splitlines()
    assert lines == [
        f"{tmp_path}/numst_mismatch.xml:6: NUMST says 2 but there are 1; set NUMST to 1",
        f"{tmp_path}/unknown_action.xml:10: atomic action 'Teleport' is not in the taxonomy "
        "(rules/taxonomy.yaml); fix the NAME or add it there",
    ]
    assert captured.err.strip() == "idro: 2 problem(s) in 2 of 2 case file(s)"


def test_cli_validate_resolves_caserefs_in_the_case_base(tmp_path: Path, case_dir: Path) -> None:
    parent = tmp_path / "parent.xml"
    parent.write_text(
        '<CASE ID="parent"><CTASKCATEGORY>Carrying</CTASKCATEGORY><NUMST>1</NUMST>'
        '<SUBTASK ID="1" NAME="Find_object" CASEREF="bring-glass-of-coke"/></CASE>'
    )
    assert main(["--cases", str(case_dir), "cases", "validate", str(parent)]) == 0
    assert main(["--cases", str(tmp_path), "cases", "validate", str(parent)]) == 2


def test_cli_validate_missing_path_is_one_line_exit_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["cases", "validate", str(tmp_path / "nope.xml")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "no such case file" in err and "Traceback" not in err
