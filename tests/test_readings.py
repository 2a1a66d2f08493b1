"""When the words leave the task open (issue 23): the robot offers the best reading, a yes runs
it and teaches the household's verb, a no offers the next and then refuses; nothing is guessed."""
from __future__ import annotations

import itertools

import pytest

from engine import events as ev
from engine.robot import DoorFact, ObjectFact, WorldFacts
from engine.scenario import Answer, ScriptedInteraction
from engine.understand.command import UnclearTask, understand
from engine.understand.lexicon import Lexicon
from engine.understand.query import Context
from engine.understand.readings import readings

WORLD = WorldFacts(("living_room", "kitchen", "bedroom"),
                   (ObjectFact("cup", "cup", "cup", "cylinder", "kitchen", 0.2),
                    ObjectFact("book", "book", "box", "box", "living_room", 0.4)),
                   (DoorFact("bedroom", ("living_room", "bedroom"), True),
                    DoorFact("kitchen", ("living_room", "kitchen"), False)),
                   {"father": "bedroom", "son": "bedroom"}, "living_room")
VERBS = ["yank", "schlep", "wobble", "jiggle", "fiddle with"]


def _partial(text: str, user: str = "son", location: str = "bedroom"):
    with pytest.raises(UnclearTask) as caught:
        understand(text, Context(user=user, location=location))
    return caught.value


@pytest.mark.parametrize(("verb", "thing"), itertools.product(VERBS[:4], ["the cup", "that book"]))
def test_an_unknown_verb_with_a_thing_is_offered_as_the_things_tasks(verb, thing):
    unclear = _partial(f"could you {verb} {thing}?")
    offers = readings(unclear.partial, WORLD, Lexicon.load(), verb=unclear.verb)
    assert unclear.verb == verb
    assert {r.task for r in offers} == {"Carrying", "Throwing", "PuttingAway", "Pushing", "Pulling",
                                        "Searching"}
    assert all(thing.split()[-1] in r.offer for r in offers)


@pytest.mark.parametrize(("tail", "first"), [("over here", "Pulling"), ("over to me", "Carrying"),
                                             ("on the shelf", "PuttingAway"), ("away", "Pushing")])
@pytest.mark.parametrize("verb", VERBS[:3])
def test_the_words_after_the_verb_order_the_offers(verb, tail, first):
    unclear = _partial(f"{verb} the cup {tail}")
    assert readings(unclear.partial, WORLD, Lexicon.load(), verb=unclear.verb)[0].task == first


@pytest.mark.parametrize(("tail", "task"), [("closer", "Pulling"), ("towards me", "Pulling"),
                                            ("along", "Pushing"), ("out of the way", "Pushing")])
@pytest.mark.parametrize("verb", VERBS[:3])
def test_words_that_say_the_one_way_the_thing_goes_leave_nothing_to_ask(verb, tail, task):
    """An unknown verb is read as one that does not say which way ('slide'): the way said decides."""
    q = understand(f"{verb} the cup {tail}", Context(user="son", location="bedroom"))
    assert q.task_category == task and any("the words say where the thing goes" in n for n in q.notes)


@pytest.mark.parametrize("verb", VERBS[:3])
def test_a_door_is_offered_opening_or_closing_by_its_state(verb):
    for door, first in (("kitchen", "OpeningDoor"), ("bedroom", "ClosingDoor")):
        unclear = _partial(f"{verb} the {door} door")
        offers = readings(unclear.partial, WORLD, Lexicon.load(), verb=unclear.verb)
        assert [r.task for r in offers][:2] == [first, ({"OpeningDoor", "ClosingDoor"} - {first}).pop()]


def test_the_offer_names_the_recipient_in_words():
    unclear = _partial("schlep the cup over to grandma")
    offer = readings(unclear.partial, WORLD, Lexicon.load(), verb=unclear.verb)[0]
    assert (offer.offer, offer.command) == ("bring the grandmother the cup", "bring grandmother the cup")


def test_nothing_named_is_no_reading_and_no_question():
    with pytest.raises(Exception) as caught:
        understand("colourless green ideas sleep furiously", Context(user="son", location="bedroom"))
    assert not isinstance(caught.value, UnclearTask)


# ---- in the sim: asked, done, remembered ------------------------------------------------------


def _session(robot, tmp_path, turns, user="son", location="living_room"):
    from engine.session import Session

    session = Session(robot, cases_dir=tmp_path / "cases", interaction=ScriptedInteraction(turns),
                      context=Context(user=user, location=location, time="10:00"), world="default")
    events: list[ev.Event] = []
    session.subscribe(events.append)
    return session, events


def test_a_yes_runs_the_reading_and_the_verb_is_then_known(robot, tmp_path):
    session, events = _session(robot, tmp_path, [Answer("yes")])
    done = session.command("could you yank the book over here?")
    asked = [e for e in events if isinstance(e, ev.Question)]
    assert done.outcome == "success", done.reason
    assert [q.rule for q in asked] == ["ask-the-task-when-the-verb-is-unknown"]
    assert "pull" in asked[0].text
    assert any(isinstance(e, ev.ActionEvent) and e.action == "PullWithArm" and e.status == "completed"
               for e in events)
    assert session.users.get("son").preferences.get("word:yank") == "Pulling"
    # the next time, and for anyone in the household (a fresh session on the same case base)
    again, later = _session(robot, tmp_path, [], user="mother")
    again.reset_world("default")
    assert again.command("yank the book over here").outcome == "success"
    assert not [e for e in later if isinstance(e, ev.Question)]


def test_a_no_to_each_reading_offers_to_learn_the_task_and_nothing_moves(robot, tmp_path):
    session, events = _session(robot, tmp_path, [Answer("no"), Answer("no")])
    done = session.command("jiggle the cup")
    asked = [e.rule for e in events if isinstance(e, ev.Question)]
    assert asked == ["ask-the-task-when-the-verb-is-unknown"] * 2 + ["ask-for-demonstration"]
    assert done.outcome == "aborted"  # no demonstration came: nothing learned, nothing done
    assert not [e for e in events if isinstance(e, ev.ActionEvent)]


def test_a_location_as_people_write_it_places_the_speaker(robot, tmp_path):
    # one sim run; the spellings are a grid in tests/test_household_words.py, the synonym below
    session, events = _session(robot, tmp_path, [Answer("yes")], user="grandmother", location="living room")
    assert session._resolved_context(robot.world_facts()).location == "living_room"
    lounge, _ = _session(robot, tmp_path, [], user="grandmother", location="lounge")
    assert lounge._resolved_context(robot.world_facts()).location == "living_room"
    robot.place_person("grandmother", "kitchen")  # elsewhere: the command puts her where the context says
    done = session.command("where is the book?")
    assert done.outcome == "success", done.reason
    assert robot.world_facts().people["grandmother"] == "living_room"
