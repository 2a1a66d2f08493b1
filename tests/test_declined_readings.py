"""What a phrasing does not mean is learned too (issue 23, "learn the household's words"): the
readings a member said no to, and a demonstration they cancelled, are not offered again for the
same words; 'teach: ...' still teaches it. One real Session on the sim, real user files."""
from __future__ import annotations

from pathlib import Path

import pytest

from engine import events as ev
from engine.scenario import Answer, Say, ScriptedInteraction
from engine.session import Session
from engine.understand.query import Context


def _session(robot, tmp_path: Path, turns, user: str = "daughter") -> tuple[Session, list[ev.Event]]:
    interaction = ScriptedInteraction(turns)
    session = Session(robot, cases_dir=tmp_path / "cases", interaction=interaction,
                      context=Context(user=user, location="living_room", time="12:15"))
    events: list[ev.Event] = []
    session.subscribe(events.append)
    while (text := interaction.next_command()) is not None:
        session.command(text)
    return session, events


def _asked(events: list[ev.Event]) -> list[list[str]]:
    """The questions asked, per command (each command ends with its Done)."""
    out: list[list[str]] = [[]]
    for e in events:
        if isinstance(e, ev.Question):
            out[-1].append(e.text)
        elif isinstance(e, ev.Done):
            out.append([])
    return out[:-1]


@pytest.mark.parametrize("text", ["can you water the plant", "deal with the mug"])
def test_readings_said_no_to_are_not_offered_again_for_the_same_words(robot, tmp_path, text):
    no = [Answer("no")] * 3
    session, events = _session(robot, tmp_path, [Say(text), *no, Say(text), *no, Say("bring me the cup")])
    first, second, other = _asked(events)
    assert first and not second, (first, second)
    done = [e for e in events if isinstance(e, ev.Done)]
    assert done[1].outcome == "refused" and "you told me before" in done[1].reason
    assert done[2].outcome == "success"  # other words are read as ever
    learned = {k: v for u in session.users.ids() for k, v in session.users.get(u).preferences.items()
               if k.startswith("declined:")}
    assert list(learned) == [f"declined:{text}"]


def test_a_demonstration_cancelled_is_not_asked_again_but_teach_still_teaches(robot, tmp_path):
    text = "feed the dog please"
    session, events = _session(robot, tmp_path, [Say(text), Say(text), Say(f"teach: {text}")])
    asked = _asked(events)
    assert len(asked[0]) == 1 and asked[1] == [] and len(asked[2]) == 1  # the third is asked for
    done = [e for e in events if isinstance(e, ev.Done)]
    assert done[1].outcome == "refused" and f"teach: {text}" in done[1].reason


def test_a_no_is_remembered_across_sessions_and_for_the_household(robot, tmp_path):
    text = "can you water the plant"
    _session(robot, tmp_path, [Say(text), *[Answer("no")] * 3])
    _, events = _session(robot, tmp_path, [Say(text)], user="son")
    assert _asked(events) == [[]]


@pytest.mark.parametrize("text", ["yank the chair over to me", "schlep the chair to me"])
def test_a_reading_the_robot_would_refuse_is_offered_after_one_it_can_do(robot, tmp_path, text):
    """The chair is too heavy to lift: 'bring you the chair' is not the first offer, pulling is."""
    _, events = _session(robot, tmp_path, [Say(text), Answer("no"), Answer("no"), Answer("no")], user="son")
    first = _asked(events)[0]
    assert first and "pull the chair" in first[0], first
