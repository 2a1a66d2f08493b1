"""Generality (issue 12): ordinary household commands over every speaker, room and time.

Grids, not sentences: understanding and retrieval are checked over phrasings x speakers x rooms
x times without the sim (fast); a few whole sim runs check each failure class end to end on
more than one phrasing and context.
"""
from __future__ import annotations

import itertools
from pathlib import Path

import pytest

from engine import cycle
from engine import events as ev
from engine.casebase.store import CaseBase
from engine.retrieve.similarity import Retriever
from engine.understand.command import task_phrase, understand
from engine.understand.lexicon import Lexicon
from engine.understand.query import Context
from tests.test_roles import WORLD

REPO = Path(__file__).resolve().parent.parent
SPEAKERS = ("father", "mother", "son", "daughter", "grandmother", "guest")
ROOMS = ("bedroom", "kitchen", "living_room")
TIMES = ("08:00", "14:00", "19:30", "23:40")

# (command, category, object, person) -- the phrasings a household uses, several per category
PHRASINGS = [
    ("Bring me a coke", "Carrying", "coke", ""),
    ("I'd like some water please", "Carrying", "water", ""),
    ("Would you bring me a coke, dear?", "Carrying", "coke", ""),
    ("Can I have a cup?", "Carrying", "cup", ""),
    ("could you grab my book for me", "Carrying", "book", ""),
    ("Throw the can in the trash", "Throwing", "coke", ""),
    ("get rid of the cup", "Throwing", "cup", ""),
    ("put the bottle of water in the bin", "Throwing", "water", ""),
    ("Guide me to the kitchen", "Guiding", "", ""),
    ("Take me to the kitchen", "Guiding", "", ""),
    ("show me the way to the bedroom", "Guiding", "", ""),
    ("walk the guest to the living room", "Guiding", "", "guest"),
    ("Pull the chair towards me", "Pulling", "chair", ""),
    ("drag the book closer", "Pulling", "book", ""),
    ("Push the chair", "Pushing", "chair", ""),
    ("shove the cup aside", "Pushing", "cup", ""),
    ("tidy up the cup", "PuttingAway", "cup", ""),
    ("put the book away", "PuttingAway", "book", ""),
    ("hoover the bedroom", "Vacuuming", "", ""),
    ("clean the kitchen floor", "Vacuuming", "", ""),
    ("open the kitchen door", "OpeningDoor", "door", ""),
    ("shut the bedroom door", "ClosingDoor", "door", ""),
    ("where did I leave my book?", "Searching", "book", ""),
    ("find the cup", "Searching", "cup", ""),
]


@pytest.fixture(scope="module")
def retriever() -> Retriever:
    return Retriever.from_cases(CaseBase(REPO / "cases").cases.values())


@pytest.mark.parametrize("text,category,obj,person", PHRASINGS)
def test_every_phrasing_reads_as_its_task_and_object(text: str, category: str, obj: str,
                                                    person: str) -> None:
    q = understand(text, Context("son", "bedroom", "14:00"), world=WORLD)
    assert (q.task_category, q.obj, q.person) == (category, obj, person), q.notes


@pytest.mark.parametrize("text,category,obj,person", PHRASINGS)
def test_the_retrieved_case_is_always_of_the_commands_task(retriever: Retriever, text: str, category: str,
                                                          obj: str, person: str) -> None:
    lexicon = Lexicon.load()
    for speaker, room, when in itertools.product(SPEAKERS, ROOMS, TIMES):
        p = cycle.propose(text, Context(speaker, room, when), WORLD, {}, lexicon=lexicon,
                          retriever=retriever)
        assert p.best is not None and not p.teach, (text, speaker, room, when)
        assert p.best.features["TaskCategory"].case == category, (text, speaker, room, when)
        if p.passed_over is not None:
            assert p.passed_over.features["TaskCategory"].case != category


@pytest.mark.parametrize("text", ["colorless green ideas sleep furiously", "asdf jkl", "??",
                                  "purple monkey dishwasher", "the weather is nice today", "blorp zzk qq"])
def test_text_that_names_no_task_is_not_understood_and_starts_no_teaching(text: str) -> None:
    lexicon = Lexicon.load()
    p = cycle.propose(text, Context("father", "bedroom", "10:00"), WORLD, {}, lexicon=lexicon,
                      retriever=Retriever.from_cases([]))
    assert p.query is None and p.problem
    assert not task_phrase(text, lexicon)


@pytest.mark.parametrize("text", ["water the plant", "dust the shelf", "feed the cat", "iron my shirt"])
def test_a_recognisable_task_phrase_with_no_case_can_be_taught(text: str) -> None:
    assert task_phrase(text)


@pytest.mark.parametrize("word,sentence", [("dear", "Would you bring me a coke, dear?"),
                                           ("sleep", "sleep well and bring me a cup"),
                                           ("darling", "fetch the book darling")])
def test_ordinary_english_words_are_never_spelling_corrected(word: str, sentence: str) -> None:
    q = understand(sentence, Context("son", "bedroom", "14:00"), world=WORLD)
    assert not any(f"{word!r} read as" in n for n in q.notes)


@pytest.mark.parametrize("typo,meant,sentence", [("brnig", "bring", "brnig me a coke"),
                                                 ("vacum", "vacuum", "vacum the bedroom"),
                                                 ("kichen", "kitchen", "vacuum the kichen")])
def test_real_typos_are_still_corrected(typo: str, meant: str, sentence: str) -> None:
    q = understand(sentence, Context("son", "bedroom", "14:00"), world=WORLD)
    assert any(f"{typo!r} read as {meant!r}" in n for n in q.notes)


def test_the_can_is_the_coke_when_it_is_the_only_can_and_a_question_when_there_are_two() -> None:
    from dataclasses import replace

    from engine.robot import ObjectFact

    ctx = Context("son", "bedroom", "14:00")
    assert understand("throw the can away", ctx, world=WORLD).obj == "coke"
    wcan = ObjectFact("wcan", "watering_can", "can", "cylinder", "kitchen", 0.6)
    two = replace(WORLD, objects=WORLD.objects + (wcan,))
    q = understand("throw the can away", ctx, world=two)
    assert q.obj == "" and any("ask which" in n for n in q.notes)


@pytest.mark.parametrize("text,why", [
    ("bring me a pizza", "no pizza"), ("vacuum the bathroom", "no bathroom"),
    ("bring the cup to grandma", "grandmother is not in the house")])
def test_what_the_house_lacks_is_refused_before_any_action(retriever: Retriever, text: str, why: str) -> None:
    from dataclasses import replace

    from engine.reuse.models import CognitiveModels

    world = replace(WORLD, people={"father": "bedroom", "son": "bedroom"})
    lexicon = Lexicon.load()
    p = cycle.propose(text, Context("father", "bedroom", "10:00"), world, {}, lexicon=lexicon,
                      retriever=retriever)
    assert p.query is not None and p.best is not None
    cases = CaseBase(REPO / "cases").cases
    reused = cycle.reuse(cases[p.best.case_id], p.query, world, models=CognitiveModels(), cases=cases,
                         household=SPEAKERS)
    refusals = [d for d in reused.start if type(d).__name__ == "Refuse"]
    assert refusals and all(w in refusals[0].reason for w in why.split())


# ---- whole runs in the sim: one per failure class, over more than one phrasing and context --------

def _session(robot, tmp_path: Path, user: str, location: str, when: str, answers=("yes", "yes", "yes")):
    from engine.scenario import Answer, ScriptedInteraction
    from engine.session import Session

    interaction = ScriptedInteraction([Answer(a) for a in answers])
    session = Session(robot, cases_dir=tmp_path / "cases", interaction=interaction,
                      context=Context(user, location, when))
    events: list[ev.Event] = []
    session.subscribe(events.append)
    return session, events


@pytest.mark.sim
@pytest.mark.parametrize("text,user,location,when", [
    ("Bring me a coke", "son", "bedroom", "14:00"),
    ("could you get me a can of coke please", "mother", "living_room", "19:30"),
])
def test_a_case_for_another_object_brings_the_commanded_one(robot, tmp_path, text, user, location,
                                                            when) -> None:
    session, events = _session(robot, tmp_path, user, location, when)
    done = session.command(text)
    assert done.outcome == "success", done.reason
    moves = [e.value for e in events if isinstance(e, ev.ActionEvent) and e.action == "Navigation"]
    assert "water" not in moves and "cup" not in moves
    handed = [e for e in events if isinstance(e, ev.ActionEvent) and e.action == "HandOver"
              and e.status == "completed"]
    assert handed and robot.world_facts().people.get(user) == location


@pytest.mark.sim
@pytest.mark.parametrize("text,user,location", [
    ("Guide me to the kitchen", "father", "bedroom"),
    ("Take me to the bedroom", "daughter", "kitchen"),
])
def test_guide_me_guides_the_speaker(robot, tmp_path, text, user, location) -> None:
    session, events = _session(robot, tmp_path, user, location, "10:00")
    done = session.command(text)
    assert done.outcome == "success", done.reason
    seen = {e.percepts.get("person") for e in events if isinstance(e, ev.ActionEvent)
            and e.action == "IdentifyUser" and e.status == "completed"}
    assert seen == {user}


@pytest.mark.sim
@pytest.mark.parametrize("answer", ["no, a glass please", "no thanks, I want it in a glass"])
def test_declining_the_can_never_brings_it(robot, tmp_path, answer) -> None:
    session, events = _session(robot, tmp_path, "son", "bedroom", "01:00", answers=(answer, "no"))
    done = session.command("Bring me a coke")
    assert done.outcome in ("refused", "failed") and "glass" in done.reason
    assert not any(isinstance(e, ev.ActionEvent) and e.action == "HandOver" for e in events)
    assert not any(isinstance(e, ev.Retained) for e in events)


@pytest.mark.sim
@pytest.mark.parametrize("text,user,location,when,category", [
    ("Pull the cup towards me", "father", "bedroom", "23:40", "Pulling"),
    ("push the book away", "daughter", "kitchen", "08:00", "Pushing"),
])
def test_a_case_of_another_task_is_never_run(robot, tmp_path, text, user, location, when, category) -> None:
    session, events = _session(robot, tmp_path, user, location, when)
    done = session.command(text)
    retrieved = next(e for e in events if isinstance(e, ev.Retrieved))
    assert session.casebase.get(retrieved.case_id).task_category == category
    assert not any(isinstance(e, ev.ActionEvent) and e.action == "Vacuum" for e in events)
    assert done.outcome == "success", done.reason


@pytest.mark.sim
@pytest.mark.parametrize("text", ["bring the cup to grandma", "guide the guest to the kitchen"])
def test_a_person_not_in_the_house_is_refused_before_any_action(robot, tmp_path, text) -> None:
    session, events = _session(robot, tmp_path, "father", "bedroom", "10:00")
    done = session.command(text)
    assert done.outcome == "refused" and "not in the house" in done.reason
    assert not any(isinstance(e, ev.ActionEvent) for e in events)


@pytest.mark.sim
def test_a_second_command_after_the_first_runs_in_the_same_house(robot, tmp_path) -> None:
    session, events = _session(robot, tmp_path, "son", "bedroom", "14:00")
    assert session.command("Bring me a coke").outcome == "success"
    first = [e for e in events if isinstance(e, ev.Retained)]
    assert first and first[0].novel and first[0].case_id == "bring-can-of-coke-to-son"
    events.clear()
    done = session.command("close the bedroom door")
    assert done.outcome == "success", done.reason
    again = session.command("Bring me a coke")  # the only can was handed over: said, not attempted
    assert again.outcome == "refused" and "coke" in again.reason
