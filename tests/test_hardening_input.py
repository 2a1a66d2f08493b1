"""Issue 16, input files (items 8-11): YAML alias bombs, a recovery route with an absurd
bound, a case base's features.yaml and preferences.yaml, and duplicate keys in a scenario."""
from __future__ import annotations

import shutil
from pathlib import Path

import pytest
from test_hardening_support import REPO, idro, one_line_error

from engine.errors import IdroError
from engine.execute.manager import MAX_ATTEMPTS_PER_RUN, TaskManager
from engine.retrieve.features import FeatureModel
from engine.reuse.models import Replay
from engine.reuse.plan import Plan
from engine.reuse.users import UserStore
from engine.robot import ActionRequest, Outcome, RobotStatus
from engine.rtdl.model import AtomicAction, Case, Recovery, SubTask
from engine.rtdl.taxonomy import Taxonomy
from engine.rtdl.validate import MAX_RETRIES, validate_case
from engine.scenario import load_scenario
from engine.understand.query import Query

SHIPPED_USERS = REPO / "rules" / "users.yaml"
FEATURES = (REPO / "cases" / "features.yaml").read_text()


def _bomb(levels: int = 9) -> str:
    """About 800 bytes that a plain YAML loader expands to 9**levels strings."""
    lines = ['l0: &l0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    for i in range(1, levels):
        lines.append(f"l{i}: &l{i} [" + ", ".join([f"*l{i - 1}"] * 9) + "]")
    return "\n".join(lines) + "\n"


def _one_line(exc: pytest.ExceptionInfo[IdroError], where: Path, limit: int = 400) -> str:
    message = str(exc.value)
    assert "\n" not in message and len(message) < limit and str(where) in message, message
    return message


# ---- 8. alias bombs -------------------------------------------------------------------------------
def test_an_alias_bomb_in_a_scenario_is_refused_before_it_expands(tmp_path: Path) -> None:
    path = tmp_path / "bomb.yaml"
    path.write_text(_bomb() + "user: son\nturns: [say: *l8]\n")
    assert len(path.read_bytes()) < 1000
    with pytest.raises(IdroError, match="aliases expand to over") as exc:
        load_scenario(path)
    _one_line(exc, path)


def test_an_alias_bomb_run_from_the_cli_is_one_line(tmp_path: Path) -> None:
    path = tmp_path / "bomb.yaml"
    path.write_text(_bomb() + "user: son\nturns: [say: *l8]\n")
    result = idro(tmp_path, "run", str(path), timeout=60)  # a bomb would hang or exhaust memory
    assert result.returncode == 2 and "aliases expand to over" in one_line_error(result)


@pytest.mark.parametrize("where", ["features.yaml", "preferences.yaml"])
def test_an_alias_bomb_in_the_case_bases_own_files_is_one_line(case_dir: Path, where: str) -> None:
    path = case_dir / where
    if where == "features.yaml":
        path.write_text(_bomb() + FEATURES.replace("similar: &rooms", "similar: *l8\n    x: &rooms", 1))
        load = lambda: FeatureModel.load(case_dir)  # noqa: E731
    else:
        path.write_text(_bomb() + "preferences: {son: {k: *l8}}\n")
        load = lambda: UserStore(SHIPPED_USERS, path)  # noqa: E731
    with pytest.raises(IdroError, match="aliases expand to over") as exc:
        load()
    _one_line(exc, path)


def test_a_recursive_alias_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "loop.yaml"
    path.write_text("user: son\nturns: &t [say: hi, *t]\n")
    with pytest.raises(IdroError, match="recursive alias") as exc:
        load_scenario(path)
    _one_line(exc, path)


def test_a_big_value_is_quoted_by_a_bounded_prefix_never_whole(tmp_path: Path) -> None:
    path = tmp_path / "big.yaml"
    words = ", ".join(f"word{i}" for i in range(2000))
    path.write_text(f"user: [{words}]\nturns: [say: hi]\n")
    with pytest.raises(IdroError, match="must be a profile id") as exc:
        load_scenario(path)
    assert "word3" in _one_line(exc, path, limit=200) and "word1999" not in str(exc.value)


def test_the_shipped_feature_model_still_uses_its_alias() -> None:
    model = FeatureModel.load()
    location, target = (next(f for f in model.features if f.name == n) for n in ("Location", "Target"))
    assert location.similar == target.similar and location.similar


# ---- 9. recovery routes are bounded --------------------------------------------------------------
def _looping_case(retries: int) -> Case:
    actions = (AtomicAction(1, "InvokePathPlanner", "kitchen"),
               AtomicAction(2, "Navigation", "kitchen"),
               AtomicAction(3, "FindLocationFromVision", "near-field", Recovery("2.3", retries)))
    return Case("loop", "Searching", obj="coke",
                subtasks=(SubTask(1, "Find_object", "kitchen", "coke", ()),
                          SubTask(2, "Move_to_location", "kitchen", "", actions)))


def test_validation_bounds_retries_and_names_the_bound() -> None:
    assert validate_case(_looping_case(MAX_RETRIES)) == []
    (problem,) = validate_case(_looping_case(1_000_000_000))
    assert f"RETRIES 1000000000 is over the bound of {MAX_RETRIES}" in problem.message


class _FailingRobot:
    """Vision never finds anything; counts the attempts."""

    def __init__(self) -> None:
        self.attempts = 0

    def execute(self, request: ActionRequest) -> Outcome:
        self.attempts += 1
        return Outcome(request.action != "FindLocationFromVision", "not found")

    def status(self) -> RobotStatus:
        return RobotStatus(None, True, False, "kitchen", (0.0, 0.0, 0.0), 0.0)

    def safe_stop(self) -> Outcome:
        return Outcome(True)


class _Silent:
    def ask(self, question: object) -> None:
        return None

    def demonstrate(self, prompt: str) -> None:
        return None


def test_the_task_manager_bounds_the_attempts_of_a_run_whatever_the_route_says() -> None:
    robot = _FailingRobot()
    manager = TaskManager(robot, Replay(), Taxonomy.load(), _Silent(), lambda e: None)  # type: ignore[arg-type]
    plan = Plan.from_case(_looping_case(1_000_000_000))  # built in memory: never validated
    result = manager.run(plan, Query("find the coke", "Searching", obj="coke"), [])
    assert result.outcome == "failed"
    assert f"gave up after {MAX_ATTEMPTS_PER_RUN} action attempts" in result.reason
    assert robot.attempts <= MAX_ATTEMPTS_PER_RUN


# ---- 10. features.yaml and preferences.yaml are validated ----------------------------------------
def _features(**changes: str) -> str:
    text = FEATURES
    for old, new in changes.items():
        assert old in text, old
        text = text.replace(old, new, 1)
    return text


BAD_FEATURES = {
    "not UTF-8": (b"features:\n  - name: Loca\xff\n", "not UTF-8"),
    "vocabulary 5": (_features(**{"vocabulary: [rooms, places]": "vocabulary: 5"}),
                     "vocabulary must be a list"),
    "similar 5": (_features(**{"similar: &rooms": "similar: 5\n    x: &rooms"}), "similar must be a list"),
    "weight 1e308": (_features(**{"weight: 3": "weight: 1e308"}), "weight '1e308' must be a number"),
    "weight 1.0e+308": (_features(**{"weight: 3": "weight: 1.0e+308"}), "weight 1e+308 must be a number"),
    "unknown feature": (_features(**{"name: Noise": "name: Loudness"}),
                        "'Loudness' is not one of the query's"),
    "duplicate name": (_features(**{"name: Noise": "name: Location"}), "feature Location is defined twice"),
    "range .inf": (_features(**{'range: "12:00"': "range: .inf"}), "time range inf must be"),
    "negative time range": (_features(**{'range: "12:00"': "range: -60"}), "time range -60 must be"),
    "a feature missing": (FEATURES[:FEATURES.index("  - name: Noise")], "feature Noise missing"),
    "unknown lexicon section": (_features(**{"vocabulary: [noise]": "vocabulary: [colours]"}),
                                "'colours' is not a lexicon section"),
}


@pytest.mark.parametrize("text,expected", BAD_FEATURES.values(), ids=BAD_FEATURES.keys())
def test_a_bad_features_yaml_is_one_line_naming_the_field(case_dir: Path, text: str | bytes,
                                                          expected: str) -> None:
    path = case_dir / "features.yaml"
    path.write_bytes(text if isinstance(text, bytes) else text.encode())
    with pytest.raises(IdroError, match=expected.replace(".", r"\.").replace("+", r"\+")) as exc:
        FeatureModel.load(case_dir)
    _one_line(exc, path)


def test_a_bad_features_yaml_stops_retrieve_with_one_line(case_dir: Path, tmp_path: Path) -> None:
    (case_dir / "features.yaml").write_text(_features(**{"weight: 3": "weight: 1e308"}))
    result = idro(tmp_path, "retrieve", "Vacuum the kitchen", "--cases", str(case_dir))
    assert result.returncode == 2 and "weight" in one_line_error(result)


BAD_PREFERENCES = {
    "not UTF-8": (b"preferences: {son: {k: \xff}}\n", "not UTF-8"),
    "a list of preferences": ("preferences: {son: [1, 2]}\n", r"preferences\.son: must map a key"),
    "a nested value": ("preferences: {son: {k: {a: 1}}}\n", r"preferences\.son\.k: must be a plain value"),
    "a number for a user": ("preferences: {5: {k: v}}\n", "user 5 must be a profile id"),
    "an unknown section": ("preferences: {}\nother: 1\n", "expected 'preferences"),
    "a key twice": ("preferences:\n  son: {k: a}\n  son: {k: b}\n", "given twice"),
}


@pytest.mark.parametrize("text,expected", BAD_PREFERENCES.values(), ids=BAD_PREFERENCES.keys())
def test_a_bad_preferences_yaml_is_one_line_naming_the_field(tmp_path: Path, text: str | bytes,
                                                             expected: str) -> None:
    path = tmp_path / "preferences.yaml"
    path.write_bytes(text if isinstance(text, bytes) else text.encode())
    with pytest.raises(IdroError, match=expected) as exc:
        UserStore(SHIPPED_USERS, path)
    _one_line(exc, path)


def test_a_case_base_with_its_own_good_files_still_loads(case_dir: Path) -> None:
    (case_dir / "preferences.yaml").write_text("preferences: {son: {'accept-state:coke:glass': can}}\n")
    assert UserStore(SHIPPED_USERS, case_dir / "preferences.yaml").get("son").preferences
    shutil.copy(REPO / "cases" / "features.yaml", case_dir / "features.yaml")
    assert FeatureModel.load(case_dir).weights == FeatureModel.load().weights


# ---- 11. a key twice in a scenario ---------------------------------------------------------------
@pytest.mark.parametrize("text,line", [
    ("user: son\nuser: father\nturns: [say: hi]\n", 2),
    ("user: son\ncontext: {location: bedroom, location: kitchen}\nturns: [say: hi]\n", 2),
    ("user: son\nturns:\n  - say: hi\n    say: bye\n", 4),
], ids=["top level", "in a flow mapping", "in a turn"])
def test_a_key_given_twice_in_a_scenario_is_an_error_at_its_line(tmp_path: Path, text: str,
                                                                   line: int) -> None:
    path = tmp_path / "twice.yaml"
    path.write_text(text)
    with pytest.raises(IdroError, match=rf"^{path}:{line}: key '\w+' is given twice") as exc:
        load_scenario(path)
    _one_line(exc, path)


@pytest.mark.parametrize(("location", "world"), [("attic", ""), ("cellar", "world: flat\n"),
                                                 ("garden", "world: dining\n")])
def test_a_scenario_location_not_in_its_house_is_one_line(tmp_path: Path, location: str,
                                                           world: str) -> None:
    path = tmp_path / "where.yaml"
    path.write_text(f"user: father\n{world}context: {{location: {location}}}\n"
                    "turns: [say: bring me a coke]\n")
    line = one_line_error(result := idro(tmp_path, "run", str(path), timeout=60))
    assert result.returncode == 2 and f"{location!r} is not a room of this house; use one of" in line
