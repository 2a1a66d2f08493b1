"""engine/understand/reading.py: a command's text read once, into one frozen Reading."""
from __future__ import annotations

import dataclasses

import pytest

from engine.understand import command
from engine.understand.command import understand
from engine.understand.house import house_lexicon
from engine.understand.lexicon import Lexicon
from engine.understand.query import Context
from engine.understand.reading import Reading, read_command
from idro_tui.cmd_retrieve import world_beliefs


@pytest.fixture(scope="module")
def lex() -> Lexicon:
    return Lexicon.load()


def test_two_tasks_are_two_steps_in_order(lex):
    r = read_command("Get the book and then close the bedroom door", lex)
    assert [s.text for s in r.steps] == ["Get the book", "close the bedroom door"]
    assert r.several and r.teach is None and all(s.negation is None for s in r.steps)


def test_things_joined_by_and_are_one_step_each_the_first_saying_so(lex):
    r = read_command("bring me a coke and a cup", lex)
    assert [s.text for s in r.steps] == ["bring me a coke", "bring me a cup"]
    assert r.steps[0].note and not r.steps[1].note and not r.several


@pytest.mark.parametrize("text", ["please do not vacuum the kitchen", "don't bring me the coke"])
def test_a_negated_task_is_one_step_carrying_its_negation(lex, text):
    r = read_command(text, lex)
    assert len(r.steps) == 1 and r.steps[0].negation is not None


def test_teach_names_the_task_and_nothing_is_split(lex):
    r = read_command("teach: water the plant and the fern", lex)
    assert r.teach == "water the plant and the fern" and len(r.steps) == 1
    assert read_command("teach:", lex).teach == ""


def test_a_reading_is_frozen(lex):
    r = read_command("bring me a coke", lex)
    assert isinstance(r, Reading)
    with pytest.raises(dataclasses.FrozenInstanceError):
        r.text = "x"  # type: ignore[misc]


def test_the_text_is_scanned_once_for_reading_and_understanding(lex, monkeypatch):
    """read_command and then understand (under the house's lexicon, as the session does) run
    each lexical pass over the text once: the second reader takes the first one's pass."""
    calls: list[str] = []
    scan_m, scan_c = command._scan_mentions, command._scan_clauses
    monkeypatch.setattr(command, "_scan_mentions", lambda t, lx: calls.append("m") or scan_m(t, lx))
    monkeypatch.setattr(command, "_scan_clauses", lambda t, lx: calls.append("c") or scan_c(t, lx))
    ctx = Context(user="father", location="living_room", time="10:00")
    world = world_beliefs("default", ctx)
    house = house_lexicon(lex, world)
    text = "bring the water bottle over to grandma in the living room"
    step = read_command(text, house).steps[0]
    understand(step.text, ctx, lex, world=world)
    assert calls.count("m") == 1 and calls.count("c") == 1
