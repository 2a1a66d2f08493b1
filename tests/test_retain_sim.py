"""Retain in the sim (issue 25): real CLIPS, real MuJoCo, real files in a temporary case base.
The can a speaker accepts is a new case of theirs; said again, at another hour, in other words,
the robot asks nothing and adds nothing, the use recorded in that case."""
from __future__ import annotations

from pathlib import Path

import pytest

from engine import events as ev
from engine.understand.query import Context

pytestmark = pytest.mark.sim


def _world(speaker: str) -> dict:
    return {"base": "default", "people": {speaker: {"room": "bedroom", "position": [2.9, 6.5], "yaw": -90}}}


def _session(robot, cases: Path, speaker: str, answers: tuple[str, ...]):
    from engine.scenario import Answer, ScriptedInteraction
    from engine.session import Session

    session = Session(robot, cases_dir=cases, interaction=ScriptedInteraction([Answer(a) for a in answers]),
                      context=Context(speaker, "bedroom", "01:00"), world=_world(speaker))
    events: list[ev.Event] = []
    session.subscribe(events.append)
    return session, events


def _say(session, events: list, speaker: str, text: str, time: str) -> tuple[ev.Done, list]:
    events.clear()
    session.reset_world(_world(speaker))
    session.set_context(user=speaker, location="bedroom", time=time)
    done = session.command(text)
    return done, list(events)


def _retained(seen: list) -> ev.Retained:
    kept = [e for e in seen if isinstance(e, ev.Retained)]
    assert len(kept) == 1, kept
    return kept[0]


@pytest.mark.parametrize("speaker", ["son", "father", "mother"])
def test_a_can_accepted_for_a_glass_is_the_speakers_new_case_and_asks_nothing_next_time(
        robot, tmp_path: Path, speaker: str) -> None:
    session, events = _session(robot, tmp_path / "cases", speaker, ("A can of coke is also O.K.",))
    before = len(session.casebase.cases)
    done, seen = _say(session, events, speaker, "Bring me a glass of coke", "01:00")
    assert done.outcome == "success", done.reason
    assert [e for e in seen if isinstance(e, ev.Question)], "the glass case and a can in the house: asked"
    first = _retained(seen)
    assert first.novel and first.case_id == f"bring-can-of-coke-to-{speaker}", first.reason
    assert len(session.casebase.cases) == before + 1
    case = session.casebase.get(first.case_id)
    assert (case.obj, case.object_state, case.container) == ("coke", "can", "can")
    assert any(a.name == "GraspCylinder" for st in case.subtasks for a in st.actions)

    done, seen = _say(session, events, speaker, "Bring me a coke", "01:00")
    assert done.outcome == "success", done.reason
    assert next(e for e in seen if isinstance(e, ev.Retrieved)).case_id == first.case_id
    assert not [e for e in seen if isinstance(e, ev.Question)]
    again = _retained(seen)
    assert not again.novel and again.case_id == first.case_id and "the case reused" in again.reason
    assert len(session.casebase.cases) == before + 1


def test_after_fig7_the_sons_coke_in_other_words_at_other_hours_adds_no_near_copy(
        robot, tmp_path: Path) -> None:
    session, events = _session(robot, tmp_path / "cases", "son", ("A can of coke is also O.K.",))
    done, seen = _say(session, events, "son", "Bring me a coke", "01:00")  # Fig. 7
    assert done.outcome == "success" and _retained(seen).case_id == "bring-can-of-coke-to-son"
    size = len(session.casebase.cases)
    retrieved = {}
    for text, time in (("could you get me a coke", "09:30"), ("I'd like a coke", "13:00"),
                       ("fetch me a coke please", "20:00"), ("Bring me a coke", "03:15")):
        done, seen = _say(session, events, "son", text, time)
        assert done.outcome == "success", (text, done.reason)
        assert not [e for e in seen if isinstance(e, ev.Question)], (text, time)
        kept = _retained(seen)
        # whatever case retrieval chose at this hour, the plan is the son's can of coke
        assert not kept.novel and kept.case_id == "bring-can-of-coke-to-son", (text, time, kept.reason)
        retrieved[time] = next(e for e in seen if isinstance(e, ev.Retrieved)).case_id
        assert len(session.casebase.cases) == size
    assert retrieved["03:15"] == "bring-can-of-coke-to-son"
    assert session.casebase.get("bring-can-of-coke-to-son").provenance.use_count == 4  # the four said again
