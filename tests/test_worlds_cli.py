"""`idro worlds list|validate`: every problem one `file:line: key: message` line, exit 2; a valid
house a summary and exit 0; the worked example of docs/houses.md is itself a valid house."""
from __future__ import annotations

import re
from pathlib import Path

import pytest

from idro_tui.cli import main
from sim import world as world_mod

REPO = Path(__file__).resolve().parents[1]
DOCS = REPO / "docs" / "houses.md"


def docs_example() -> str:
    """The worked example's YAML, as docs/houses.md prints it."""
    text = DOCS.read_text(encoding="utf-8")
    start = text.index("# A one-bedroom flat with a hallway down the middle.")
    return text[start:text.index("```", start)]


@pytest.fixture
def flat(tmp_path: Path) -> Path:
    path = tmp_path / "flat.yaml"
    path.write_text(docs_example(), encoding="utf-8")
    return path


def test_the_docs_worked_example_is_valid(flat, capsys):
    assert main(["worlds", "validate", str(flat)]) == 0
    out = capsys.readouterr().out
    assert "valid: 5 rooms (hallway, living_room, bedroom, kitchen, bathroom)" in out


def test_the_docs_mistake_is_reported_as_the_docs_say(flat, capsys, monkeypatch):
    bad = docs_example().replace("at: [4.6, 5.5], width: 0.9", "at: [4.4, 5.5], width: 0.9") \
        .replace("on: kitchen_table, position: [6.3, 3.0]", "position: [6.3, 3.0, 1.5]")
    flat.write_text(bad, encoding="utf-8")
    monkeypatch.chdir(flat.parent)
    assert main(["worlds", "validate", "flat.yaml"]) == 2
    err = capsys.readouterr().err.splitlines()
    docs = DOCS.read_text(encoding="utf-8")
    for line in err:
        assert line in docs, line  # the docs show exactly what validate prints


@pytest.mark.parametrize("name", world_mod.shipped())
def test_every_shipped_house_is_valid(name, capsys):
    path = world_mod.WORLDS_DIR / f"{name}.yaml"
    assert main(["worlds", "validate", str(path)]) == 0, capsys.readouterr().err


def test_worlds_list_names_each_shipped_house_with_rooms_and_people(capsys):
    assert main(["worlds", "list"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert [line.split(":")[0] for line in out] == list(world_mod.shipped())
    default = next(line for line in out if line.startswith("default:"))
    assert "3 rooms" in default and "father (bedroom)" in default


def test_a_missing_file_is_one_line_exit_2(tmp_path, capsys):
    assert main(["worlds", "validate", str(tmp_path / "nowhere.yaml")]) == 2
    err = capsys.readouterr().err
    assert "no world file" in err and "Traceback" not in err


def test_each_problem_line_names_file_line_and_key(flat, capsys):
    flat.write_text(docs_example().replace("height: 0.55}", "hieght: 0.55}", 1), encoding="utf-8")
    assert main(["worlds", "validate", str(flat)]) == 2
    err = capsys.readouterr().err
    assert re.search(rf"{re.escape(str(flat))}:\d+: furniture\[nightstand\]\.hieght: unknown key "
                     r"'hieght'; did you mean 'height'\?", err), err


# Each mistake: (what to replace in the docs' example, with what, the key the error names, a
# phrase of its message). The error's line is the line of the replaced text.
MISTAKES = [
    ("rect: [5.8, 2.6, 6.8, 3.4]", "rect: [7.0, 2.6, 7.6, 3.4]", "furniture[kitchen_table].rect",
     "overlaps the counter"),
    ("at: [3.0, 5.5], width: 1.0", "at: [2.5, 5.5], width: 1.0", "doors[bedroom].at",
     "is not on the wall hallway and bedroom share"),
    ("between: [hallway, bathroom]", "between: [bedroom, bathroom]", "doors[bathroom].between",
     "share no wall"),
    ("on: kitchen_table, position: [6.3, 3.0]", "position: [6.3, 3.0, 1.2]", "objects[cup].position",
     "floats in mid-air"),
    ("on: kitchen_table, position: [6.3, 3.0]", "position: [6.3, 3.0, 0.3]", "objects[cup].position",
     "is inside the kitchen_table"),
    ("on: nightstand, position: [2.35, 6.55]", "on: nightstand, position: [2.58, 6.55]",
     "objects[book].position", "off the top of the nightstand"),
    ("son: {room: living_room, position: [2.2, 2.8]", "son: {room: living_room, position: [2.8, 1.9]",
     "people.son.position", "where the living_room door swings"),
    ("at: [4.6, 5.5], width: 0.9", "at: [4.6, 5.5], width: 0.6", "doors[bathroom].width",
     "0.6 m wide, is too narrow for the robot"),
    ("height: 0.45}\n  - {id: coffee_table", "hieght: 0.45}\n  - {id: coffee_table", "furniture[sofa].hieght",
     "did you mean 'height'?"),
    ("robot: {position: [3.8, 3.3]", "robot: {positon: [3.8, 3.3]", "robot.positon",
     "did you mean 'position'?"),
    ("son: {room: living_room, position: [2.2, 2.8], yaw: 180}", "son: 1", "people.son",
     "expected a mapping"),
    ("son: {room: living_room, position: [2.2, 2.8], yaw: 180}", "son: {room: livingroom, position: "
     "[2.2, 2.8]}", "people.son.room", "did you mean 'living_room'?"),
    ("son: {room: living_room, position: [2.2, 2.8], yaw: 180}",
     "son: {room: living_room, position: [2.2, 2.8], yaw: .nan}", "people.son.yaw", "not a finite number"),
    ("robot: {position: [3.8, 3.3]", "robot: {position: [.inf, 3.3]", "robot.position",
     "not a finite number"),
    ("robot: {position: [3.8, 3.3]", "robot: {position: [1.0e+300, -1.0e+300]", "robot.position",
     "out of range"),
    ("size: [0.04, 0.05]}", "size: [0, 0]}", "objects[cup].size", "out of range"),
    ("size: [0.04, 0.05]}", "size: [-1, -1]}", "objects[cup].size", "out of range"),
    ("size: [0.04, 0.05]}", "size: 0.04}", "objects[cup].size", "expected 2 numbers"),
    ("rect: [0.2, 0.2, 2.2, 1.0]", "rect: [2.2, 0.2, 0.2, 1.0]", "furniture[sofa].rect", "inside out"),
    ("shape: cylinder, on: kitchen_table", "shape: cone, on: kitchen_table", "objects[cup].shape",
     "not a shape"),
    ("on: counter,", "on: countertop,", "objects[coke_can].on", "did you mean 'counter'?"),
]


def _problems(tmp_path: Path, text: str, capsys) -> tuple[int, list[str]]:
    path = tmp_path / "flat.yaml"
    path.write_text(text, encoding="utf-8")
    code = main(["worlds", "validate", str(path)])
    return code, capsys.readouterr().err.splitlines()


@pytest.mark.parametrize("old, new, key, says", MISTAKES, ids=[m[2] + ":" + m[3][:20] for m in MISTAKES])
def test_each_mistake_is_one_line_at_its_file_line_and_key(tmp_path, capsys, old, new, key, says):
    text = docs_example()
    assert old in text, old
    bad = text.replace(old, new, 1)
    line = bad[:bad.index(new)].count("\n") + 1
    if key == "rooms.bathroom":
        line = next(n for n, t in enumerate(bad.splitlines(), 1) if t.lstrip().startswith("bathroom:"))
    code, err = _problems(tmp_path, bad, capsys)
    assert code == 2
    hits = [e for e in err if f"{key}:" in e and says in e]
    assert hits, err
    assert hits[0].startswith(f"idro: {tmp_path / 'flat.yaml'}:{line}: {key}: "), (hits[0], line)
    assert not any("Traceback" in e for e in err)


def test_a_problem_in_the_base_file_is_said_at_the_base_files_line(tmp_path, capsys):
    (tmp_path / "flat.yaml").write_text(docs_example().replace("size: [0.04, 0.05]}", "size: [0, 0]}"),
                                        encoding="utf-8")
    (tmp_path / "guests.yaml").write_text("base: flat.yaml\npeople:\n  guest: {room: hallway, "
                                          "position: [3.8, 6.5]}\n", encoding="utf-8")
    assert main(["worlds", "validate", str(tmp_path / "guests.yaml")]) == 2
    err = capsys.readouterr().err
    line = docs_example().split("size: [0.04, 0.05]}")[0].count("\n") + 1
    assert f"{tmp_path / 'flat.yaml'}:{line}: objects[cup].size:" in err


def test_a_base_by_path_adds_and_removes(tmp_path, capsys):
    (tmp_path / "flat.yaml").write_text(docs_example(), encoding="utf-8")
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "away.yaml").write_text(
        "base: ../flat.yaml\npeople: {father: null}\nobjects:\n  - {id: cup, remove: true}\n",
        encoding="utf-8")
    assert main(["worlds", "validate", str(tmp_path / "sub" / "away.yaml")]) == 0
    out = capsys.readouterr().out
    assert "3 objects" in out and "father" not in out


def _scenario(tmp_path: Path, world: str) -> Path:
    path = tmp_path / "scen.yaml"
    path.write_text(f"user: son\nworld: {world}\nturns:\n  - say: bring me a coke\n", encoding="utf-8")
    return path


@pytest.mark.parametrize("world, says", [
    ("{base: default, people: {p1: 1}}", "people.p1: expected a mapping"),
    ("{base: default, people: [1, 2]}", "people: expected a mapping"),
    ("{base: default, robot: {position: [.nan, 1]}}", "robot.position: nan is not a finite number"),
    ("{base: default, robot: {yaw: .nan}}", "robot.yaw: nan is not a finite number"),
    ("{base: default, robot: {position: [1.0e+300, -1.0e+300]}}", "robot.position: 1e+300 is out of range"),
    ("{base: default, objects: [{id: cup, size: [0, 0]}]}", "objects[cup].size: 0 is out of range"),
    ("{base: default, objects: [{id: cup, size: [-1, -1]}]}", "objects[cup].size: -1 is out of range"),
])
def test_a_scenarios_bad_world_ends_idro_run_with_one_line_exit_2(tmp_path, capsys, world, says):
    path = _scenario(tmp_path, world)
    assert main(["run", str(path), "--json", "--cases", str(tmp_path / "cases")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"idro: {path}:2: world: world key ") and says in err[0], err


def test_run_world_path_overrides_the_scenario_and_names_the_files_line(tmp_path, capsys, monkeypatch):
    bad = docs_example().replace("size: [0.04, 0.05]}", "size: [0, 0]}")
    (tmp_path / "flat.yaml").write_text(bad, encoding="utf-8")
    monkeypatch.chdir(tmp_path)
    path = _scenario(tmp_path, "default")
    assert main(["run", str(path), "--world", "flat.yaml", "--cases", str(tmp_path / "cases")]) == 2
    err = capsys.readouterr().err
    line = bad.split("size: [0, 0]}")[0].count("\n") + 1
    assert f"{tmp_path / 'flat.yaml'}:{line}: world key objects[cup].size:" in err


def test_a_scenarios_world_path_is_relative_to_the_scenario_file(tmp_path, monkeypatch):
    from engine.scenario import load_scenario

    (tmp_path / "houses").mkdir()
    path = tmp_path / "s" / "scen.yaml"
    path.parent.mkdir()
    path.write_text("user: son\nworld: ../houses/flat.yaml\nturns: [say: hi]\n", encoding="utf-8")
    monkeypatch.chdir("/")
    assert load_scenario(path).world == str(tmp_path / "houses" / "flat.yaml")
    path.write_text("user: son\nworld: {base: ../houses/flat.yaml, people: {son: null}}\nturns: [say: hi]\n",
                    encoding="utf-8")
    assert load_scenario(path).world == {"base": str(tmp_path / "houses" / "flat.yaml"),
                                         "people": {"son": None}}
    path.write_text("user: son\nworld: party\nturns: [say: hi]\n", encoding="utf-8")
    assert load_scenario(path).world == "party"


def test_a_sweep_refuses_a_scenario_with_a_bad_world_before_any_run(tmp_path, capsys):
    folder = tmp_path / "scenarios"
    folder.mkdir()
    _scenario(folder, "{base: default, people: {p1: 1}}")
    code = main(["sweep", str(folder), "--out", str(tmp_path / "out.jsonl"), "--workers", "1"])
    err = capsys.readouterr().err
    assert code == 2 and "people.p1: expected a mapping" in err and "Traceback" not in err


def test_the_app_refuses_a_bad_world_file_before_it_starts(tmp_path, capsys):
    bad = tmp_path / "flat.yaml"
    bad.write_text(docs_example().replace("people:\n", "people: [1, 2]\nplaces_: 1\n", 1), encoding="utf-8")
    assert main(["--world", str(bad)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"idro: {bad}:") and "Traceback" not in err[0], err


def test_run_world_option_is_a_name_or_an_absolute_path(tmp_path, monkeypatch):
    import argparse

    from idro_tui.cmd_run import world_option

    monkeypatch.chdir(tmp_path)
    assert world_option(argparse.Namespace(run_world="party", world=None)) == "party"
    given = argparse.Namespace(run_world=None, world="h/flat.yaml")
    assert world_option(given) == str(tmp_path / "h" / "flat.yaml")
    assert world_option(argparse.Namespace(run_world=None, world=None)) == ""


@pytest.mark.sim
async def test_the_palettes_load_a_world_file_runs_the_app_in_that_house(case_dir, tmp_path) -> None:
    """The dialog takes a path; a wrong house is one line in the chat, a valid one resets the sim into it."""
    import os

    os.environ["IDRO_IMAGE"] = "halfcell"  # pinned: terminal probing under pytest picks text
    from idro_tui.app import IdroApp
    from idro_tui.widgets.world_file import WorldFileScreen
    from tests.appsteps import started, until

    (tmp_path / "flat.yaml").write_text(docs_example(), encoding="utf-8")
    (tmp_path / "bad.yaml").write_text(docs_example().replace("yaw: 180}", "yaw: .nan}"), encoding="utf-8")
    app = IdroApp(cases_dir=case_dir, clock=lambda: "12:00")
    async with app.run_test(size=(160, 48)) as pilot:
        await started(pilot)
        for path in (tmp_path / "bad.yaml", tmp_path / "flat.yaml"):
            app.main.action_load_world_file()
            await until(pilot, lambda: isinstance(app.screen, WorldFileScreen)
                        and bool(app.screen.query("#world-path")))
            box = app.screen.query_one("#world-path")
            box.value = str(path)
            await box.action_submit()
            await pilot.pause()
        assert any("not loaded" in t and "people.son.yaw" in t for t in app.main.chat.texts("note"))
        await until(pilot, lambda: "hallway" in app.main.session.robot.world_facts().rooms)
        await app.workers.wait_for_complete()
        assert app.main.world == str(tmp_path / "flat.yaml")


def test_retrieve_reads_a_world_files_words_and_places_the_user_there(flat, capsys, tmp_path):
    import json

    code = main(["--world", str(flat), "retrieve", "bring me the book from the bedside table",
                 "--user", "son", "--json", "--cases", str(tmp_path / "cases")])
    query = json.loads(capsys.readouterr().out)["query"]
    assert code == 0 and query["Target"] == "bedroom" and query["Location"] == "living_room", query
