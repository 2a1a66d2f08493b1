"""User profiles: the shipped household, learned preferences, atomic persistence."""
from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from engine.errors import IdroError
from engine.paths import default_state_dir
from engine.reuse.users import UserStore

REPO = Path(__file__).resolve().parent.parent
SHIPPED = REPO / "rules" / "users.yaml"


def test_the_default_household_has_the_briefs_users() -> None:
    store = UserStore(SHIPPED)
    ages = {uid: store.get(uid).age for uid in store.ids()}
    assert {k: ages[k] for k in ("father", "son", "daughter", "grandmother", "guest")} == {
        "father": 45, "son": 20, "daughter": 8, "grandmother": 78, "guest": None}
    assert store.get("guest").relation == "guest"
    assert store.get("daughter").relation == "child"


def test_an_unknown_user_names_the_known_ones() -> None:
    with pytest.raises(IdroError, match="unknown user 'uncle'.*father.*son.*guest"):
        UserStore(SHIPPED).get("uncle")


def test_learned_preferences_persist_and_overlay_the_shipped(tmp_path: Path) -> None:
    learned = tmp_path / "state" / "preferences.yaml"
    store = UserStore(SHIPPED, learned)
    store.set_preference("son", "accept-state:coke:glass", "can")
    assert store.get("son").preferences == {"accept-state:coke:glass": "can"}
    assert store.get("father").preferences == {}
    again = UserStore(SHIPPED, learned)
    assert again.get("son").preferences == {"accept-state:coke:glass": "can"}
    assert yaml.safe_load(learned.read_text()) == {
        "preferences": {"son": {"accept-state:coke:glass": "can"}}}
    assert [p.name for p in learned.parent.iterdir()] == ["preferences.yaml"]  # no temp files


def test_a_learned_preference_overrides_a_shipped_one(tmp_path: Path) -> None:
    shipped = tmp_path / "users.yaml"
    shipped.write_text("users:\n  - {id: son, age: 20, preferences: {drink: tea}}\n")
    store = UserStore(shipped, tmp_path / "p.yaml")
    store.set_preference("son", "drink", "coke")
    assert UserStore(shipped, tmp_path / "p.yaml").get("son").preferences == {"drink": "coke"}


def test_preferences_default_to_the_users_state_directory() -> None:
    store = UserStore(SHIPPED)
    assert store.learned_path == default_state_dir() / "preferences.yaml"
    store.set_preference("son", "k", "v")  # conftest points the state at a temporary directory
    assert store.learned_path.exists()


def test_preferences_for_an_unknown_user_are_refused(tmp_path: Path) -> None:
    with pytest.raises(IdroError, match="unknown user"):
        UserStore(SHIPPED, tmp_path / "p.yaml").set_preference("uncle", "k", "v")
    assert not (tmp_path / "p.yaml").exists()


@pytest.mark.parametrize(("text", "message"), [
    ("users: [\n  {id: son", "not valid YAML"),
    ("people: []\n", "expected 'users:'"),
    ("users:\n  - {name: Nobody}\n", "needs an 'id'"),
    ("users:\n  - {id: son, age: twenty}\n", "age must be"),
    ("users:\n  - {id: son, manner: rudely}\n", "manner must be"),
    ("users:\n  - {id: son}\n  - {id: son}\n", "listed twice"),
])
def test_a_bad_profile_file_names_the_file_and_the_fix(tmp_path: Path, text: str,
                                                      message: str) -> None:
    bad = tmp_path / "users.yaml"
    bad.write_text(text)
    with pytest.raises(IdroError, match=message) as err:
        UserStore(bad, tmp_path / "p.yaml")
    assert str(bad) in str(err.value)


def test_a_corrupt_learned_file_says_to_fix_or_delete_it(tmp_path: Path) -> None:
    learned = tmp_path / "p.yaml"
    learned.write_text("preferences: [1, 2]\n")
    with pytest.raises(IdroError, match="fix or delete") as err:
        UserStore(SHIPPED, learned)
    assert str(learned) in str(err.value)


def test_forget_removes_a_learned_preference_and_the_next_run_asks_again(tmp_path) -> None:
    from engine.decisions import Ask
    from engine.reuse.models import CognitiveModels
    from tests.test_adapt import CAN, coke_query, default_world, fig2_case, run_fig7, sub

    users = UserStore(REPO / "rules" / "users.yaml", tmp_path / "preferences.yaml")
    first = CognitiveModels(users=users)
    run_fig7(first)
    learned = next(d for d in first.finished(True) if d.rule == "learn-accepted-substitution")
    users.set_preference(**learned.args, source="user model, rule learn-accepted-substitution")
    assert [(k, v) for k, v, _ in users.learned("son")] == [("accept-state:coke:glass", "can")]
    assert "learn-accepted-substitution" in users.learned("son")[0][2]

    assert UserStore(REPO / "rules" / "users.yaml", tmp_path / "preferences.yaml").forget("son") == [
        "accept-state:coke:glass"]
    again = UserStore(REPO / "rules" / "users.yaml", tmp_path / "preferences.yaml")
    assert again.learned("son") == []
    models = CognitiveModels(users=again)
    case = fig2_case()
    models.start(coke_query(), case, default_world())
    assert any(isinstance(d, Ask) for d in models.perceived(sub(case, 1), sub(case, 1).actions[1], CAN))


def test_idro_users_show_and_forget(tmp_path, capsys) -> None:
    from idro_tui.cli import main

    cases = tmp_path / "cases"
    assert main(["users", "--cases", str(cases), "show", "son"]) == 0
    assert "nothing learned yet" in capsys.readouterr().out
    UserStore(REPO / "rules" / "users.yaml", cases / "preferences.yaml").set_preference(
        "son", "accept-state:coke:glass", "can", "user model, rule learn-accepted-substitution")
    assert main(["users", "--cases", str(cases), "show", "son"]) == 0
    out = capsys.readouterr().out
    assert "accept-state:coke:glass = can" in out and "learn-accepted-substitution" in out
    assert main(["users", "--cases", str(cases), "forget", "son", "accept-state:coke:glass"]) == 0
    assert main(["users", "--cases", str(cases), "forget", "son", "nope"]) == 2
    assert "no learned preference 'nope'" in capsys.readouterr().err
