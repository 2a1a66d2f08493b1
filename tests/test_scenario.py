"""Scenario files: every shipped one loads; every mistake is one line naming the field."""
from __future__ import annotations

from pathlib import Path

import pytest

from engine.errors import IdroError
from engine.events import Question
from engine.paths import scenarios_dir
from engine.scenario import (
    Answer,
    Say,
    ScriptedInteraction,
    Teach,
    load_scenario,
    parse_scenario,
)

SHIPPED = sorted(scenarios_dir().glob("*.yaml"))
REQUIRED = {
    "fig7_bring_coke", "teach_water_plant", "fault_near_field", "fault_preshape",
    "fault_navigation_to_user", "fault_slip", "fault_stuck_door", "fault_missing_object",
    "refuse_hot_drink_child", "vacuum_late_night", "learned_preference", "guide_guest",
    "throw_can", "open_door",
}


def _write(tmp_path: Path, text: str, name: str = "s.yaml") -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def _error(tmp_path: Path, text: str) -> str:
    with pytest.raises(IdroError) as info:
        load_scenario(_write(tmp_path, text))
    message = str(info.value)
    assert "\n" not in message
    return message


def test_every_required_scenario_is_shipped() -> None:
    assert REQUIRED <= {p.stem for p in SHIPPED}


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_shipped_scenario_validates(path: Path) -> None:
    scenario = load_scenario(path)
    assert scenario.name == path.stem
    assert isinstance(scenario.turns[0], Say)


def test_fig7_scenario_is_the_son_asking_for_a_coke_and_accepting_a_can() -> None:
    s = load_scenario(scenarios_dir() / "fig7_bring_coke.yaml")
    assert s.user == "son" and s.context.user == "son"
    assert s.context.location == "bedroom" and s.context.time == "01:00"
    assert s.turns == (Say("Bring me a coke"), Answer("A can of coke is also O.K."))
    assert s.world["base"] == "default" and s.world["people"]["son"]["room"] == "bedroom"
    assert s.expect["outcome"] == "success"


def test_teach_scenario_carries_the_demonstration_steps() -> None:
    s = load_scenario(scenarios_dir() / "teach_water_plant.yaml")
    teach = next(t for t in s.turns if isinstance(t, Teach))
    assert teach.steps == ("find the watering can", "grasp it", "go to the plant", "pour water",
                           "put the can back")


def test_faults_pass_their_extra_fields_through_unchanged(tmp_path: Path) -> None:
    s = load_scenario(_write(tmp_path, "user: son\nfaults:\n  - {action: FindLocationFromVision,"
                             " value: near-field}\n  - {kind: stuck_door, door: bedroom}\n"
                             "turns: [say: Bring me a coke]\n"))
    assert s.faults == ({"action": "FindLocationFromVision", "value": "near-field"},
                        {"kind": "stuck_door", "door": "bedroom"})


def test_unquoted_yes_no_answers_are_read_as_words(tmp_path: Path) -> None:
    s = load_scenario(_write(tmp_path, "user: son\nturns:\n  - say: Vacuum\n  - answer: no\n"
                             "  - answer: yes\n"))
    assert s.turns[1:] == (Answer("no"), Answer("yes"))


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("turns: [say: hi]\n", "user: missing"),
        ("user: son\n", "turns: missing"),
        ("user: son\nturns: []\n", "turns: must be a non-empty list"),
        ("user: son\ncolour: red\nturns: [say: hi]\n", "colour: unknown key"),
        ("user: son\nturns:\n  - say: hi\n  - shout: HI\n", "turns[1].shout: unknown turn"),
        ("user: son\nturns:\n  - say: hi\n  - teach: grasp it\n", "turns[1].teach: must be a non-empty list"),
        ("user: son\nturns:\n  - say: hi\n  - teach: [grasp it, 3]\n", "turns[1].teach[1]"),
        ("user: son\nturns:\n  - say: 42\n", "turns[0].say: must be the command"),
        ("user: [son]\nturns: [say: hi]\n", "user: must be a profile id"),
        ("user: son\ncontext: {time: '25:00'}\nturns: [say: hi]\n", "context.time"),
        ("user: son\ncontext: {time: 1:30}\nturns: [say: hi]\n", "quote it"),
        ("user: son\ncontext: {noise: loud}\nturns: [say: hi]\n", "context.noise"),
        ("user: son\ncontext: {room: x}\nturns: [say: hi]\n", "context.room: unknown key"),
        ("user: son\nfaults: {action: Grasp}\nturns: [say: hi]\n", "faults: must be a list"),
        ("user: son\nfaults: [{action: Graspp}]\nturns: [say: hi]\n", "did you mean Grasp"),
        ("user: son\nfaults: [{action: Grasp, times: 0}]\nturns: [say: hi]\n", "faults[0].times"),
        ("user: son\nfaults: [{action: Grasp, times: true}]\nturns: [say: hi]\n", "faults[0].times"),
        ("user: son\nfaults: [{kind: earthquake}]\nturns: [say: hi]\n", "faults[0].kind"),
        ("user: son\nfaults: [{times: 2}]\nturns: [say: hi]\n", "exactly one of"),
        ("user: son\nfaults: [{kind: missing_object}]\nturns: [say: hi]\n", "faults[0].object"),
        ("user: son\nfaults: [{kind: stuck_door, door: 3}]\nturns: [say: hi]\n", "faults[0].door"),
        ("user: son\nworld: 3\nturns: [say: hi]\n", "world: must be a world name"),
        ("user: son\nworld: {base: [x]}\nturns: [say: hi]\n", "world.base"),
        ("user: son\nexpect: {outcome: great}\nturns: [say: hi]\n", "expect.outcome"),
        ("user: son\nexpect: {asks: many}\nturns: [say: hi]\n", "expect.asks"),
        ("user: son\nturns: [answer: hi]\n", "no `say:` turn"),
        ("- user: son\n", "top level must be a mapping"),
        ("user: son\nturns: [say: hi\n", "YAML syntax error"),
    ],
)
def test_bad_scenario_is_one_line_naming_the_field(tmp_path: Path, text: str, expected: str) -> None:
    message = _error(tmp_path, text)
    assert expected in message
    assert "s.yaml" in message


def test_error_names_the_yaml_line_of_the_bad_field(tmp_path: Path) -> None:
    message = _error(tmp_path, "user: son\nturns:\n  - say: hi\n  - teach: grasp it\n")
    assert "s.yaml:4: turns[1].teach" in message


def test_unreadable_and_oversized_files_are_user_errors(tmp_path: Path) -> None:
    with pytest.raises(IdroError, match="cannot read"):
        load_scenario(tmp_path / "missing.yaml")
    big = _write(tmp_path, "user: son\n# " + "x" * (1 << 20) + "\nturns: [say: hi]\n")
    with pytest.raises(IdroError, match="1 MiB"):
        load_scenario(big)
    binary = tmp_path / "bin.yaml"
    binary.write_bytes(b"user: \xff\xfe\n")
    with pytest.raises(IdroError, match="UTF-8"):
        load_scenario(binary)


def test_python_object_tags_are_refused_not_constructed(tmp_path: Path) -> None:
    message = _error(tmp_path, "user: !!python/object/apply:os.system ['echo hi']\nturns: [say: hi]\n")
    assert "YAML" in message


def test_parse_scenario_accepts_loaded_data_and_names_its_source() -> None:
    s = parse_scenario({"user": "father", "turns": [{"say": "Bring me a coke"}]}, "inline")
    assert s.world == "default" and s.faults == () and s.context.noise == "calm"
    with pytest.raises(IdroError, match=r"^inline: turns\[0\]"):
        parse_scenario({"user": "father", "turns": [{"say": ""}]}, "inline")


def test_scripted_interaction_answers_only_from_answer_turns() -> None:
    script = ScriptedInteraction(
        (Say("Bring me a coke"), Answer("A can is O.K."), Say("teach: water"), Teach(("grasp it",)))
    )
    assert script.next_command() == "Bring me a coke"
    assert script.demonstrate("show me") is None  # the next turn is an answer, not a demonstration
    assert script.ask(Question(id="q1", text="A can?")) == "A can is O.K."
    assert script.next_command() == "teach: water"
    assert script.ask(Question(id="q2", text="Which room?")) is None
    assert script.unanswered is not None and script.unanswered.text == "Which room?"
    assert script.demonstrate("show me") == ["grasp it"]
    assert script.next_command() is None and script.finished


def test_next_command_skips_and_records_answers_nobody_asked_for() -> None:
    script = ScriptedInteraction((Say("a"), Answer("unused"), Say("b")))
    assert script.next_command() == "a"
    assert script.next_command() == "b"
    assert script.skipped == [Answer("unused")]


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.stem)
def test_shipped_scenario_world_and_faults_load_in_the_sim(path: Path) -> None:
    from sim import faults as sim_faults
    from sim import world as sim_world

    scenario = load_scenario(path)
    world = sim_world.load(scenario.world)
    sim_faults.parse(scenario.faults)
    rooms = {p.id: p.room for p in world.people}
    assert scenario.user in rooms, f"{scenario.user} is not in the scenario's world"
    if scenario.context.location:
        assert scenario.context.location == rooms[scenario.user]
