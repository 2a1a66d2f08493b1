"""Issue 27 item 8: a scenario far bigger than a script is refused early: a 60k-entry map
under an unknown key is refused before its values are built, and so are too many turns or
taught steps."""
from __future__ import annotations

from pathlib import Path

import pytest

from engine.errors import IdroError
from engine.scenario import MAX_STEPS, MAX_TURNS, load_scenario

HEAD = 'user: father\ncontext: {location: bedroom, time: "10:00"}\n'


def _scenario(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "s.yaml"
    path.write_text(HEAD + text, encoding="utf-8")
    return path


def test_a_60k_entry_map_under_an_unknown_key_is_refused_by_its_size(tmp_path: Path) -> None:
    junk = "".join(f"  k{i}: {i}\n" for i in range(60_000))
    path = _scenario(tmp_path, "turns: [say: Bring me a coke]\nextra:\n" + junk)
    assert path.stat().st_size > 800_000
    with pytest.raises(IdroError, match=r"the scenario has over 20000 entries") as err:
        load_scenario(path)
    assert str(path) in str(err.value)


def test_too_many_turns_are_refused(tmp_path: Path) -> None:
    turns = "".join("  - say: Bring me a coke\n" for _ in range(MAX_TURNS + 1))
    with pytest.raises(IdroError, match=rf"turns: has {MAX_TURNS + 1} turns, over the {MAX_TURNS}"):
        load_scenario(_scenario(tmp_path, "turns:\n" + turns))


def test_a_demonstration_of_too_many_steps_is_refused(tmp_path: Path) -> None:
    steps = "".join("      - grasp it\n" for _ in range(MAX_STEPS + 1))
    with pytest.raises(IdroError, match=rf"turns\[1\]\.teach: has {MAX_STEPS + 1} steps"):
        load_scenario(_scenario(tmp_path, "turns:\n  - say: 'teach: water the plant'\n  - teach:\n" + steps))


def test_a_scenario_at_the_caps_is_read(tmp_path: Path) -> None:
    turns = "".join("  - say: Bring me a coke\n" for _ in range(MAX_TURNS))
    assert len(load_scenario(_scenario(tmp_path, "turns:\n" + turns)).turns) == MAX_TURNS
