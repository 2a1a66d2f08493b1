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
