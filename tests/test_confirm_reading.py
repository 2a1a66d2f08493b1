"""A reading whose words also name something else of the house (issue 23: a wrong action is
worse than a question). "The kitchen floor is dirty, could you vacuum it?", "I spilled tea on
the book, throw it away", "I want to look at the watering can, pull it nearer": the remark
around the request names a thing, a room or a person that could fill one of the task's roles
and that the reading does not use. The robot asks before it moves, naming the reading in words,
then the others; a yes is remembered for those words; a no to each does nothing.

Grids over remarks, requests, speakers and rooms, read without the sim; two sim runs check
what is done.
"""
from __future__ import annotations

import itertools
import tempfile
from pathlib import Path

import pytest

from engine import events as ev
from engine.reuse.users import UserStore
from engine.robot import DoorFact, ObjectFact, WorldFacts
from engine.scenario import Answer
from engine.understand.command import understand
from engine.understand.kinship import Household
from engine.understand.lexicon import Lexicon
from engine.understand.query import Context
from engine.understand.readings import confirmations
from tests.test_readings import _session as session_of

WORLD = WorldFacts(("living_room", "kitchen", "bedroom"),
                   (ObjectFact("coke", "coke", "can", "cylinder", "kitchen", 0.3),
                    ObjectFact("cup", "cup", "cup", "cylinder", "kitchen", 0.2),
                    ObjectFact("book", "book", "box", "box", "living_room", 0.4),
                    ObjectFact("watering_can", "watering_can", "can", "cylinder", "kitchen", 0.8)),
                   (DoorFact("bedroom", ("living_room", "bedroom"), True),
                    DoorFact("kitchen", ("living_room", "kitchen"), True)),
                   {"father": "bedroom", "mother": "living_room", "son": "bedroom",
                    "daughter": "bedroom", "grandmother": "living_room"}, "living_room")
SPEAKERS = {"father": "bedroom", "mother": "kitchen", "grandmother": "living_room", "son": "bedroom"}
THINGS = {"the book": "book", "that mug": "cup", "the coke": "coke", "the watering can": "watering_can"}


@pytest.fixture(scope="module")
def household() -> Household:
    users = UserStore(learned_path=Path(tempfile.mkdtemp()) / "preferences.yaml")
    return Household.of(users.get(u) for u in users.ids())


def _read(text: str, speaker: str, household: Household):
    return understand(text, Context(user=speaker, location=SPEAKERS[speaker]), world=WORLD,
                      household=household)


REMARKS = ["I'd like to have a look at {t}, the handle seems loose.", "Oh dear, {t} is all sticky.",
           "{t} - I need it for a minute."]
PRONOUN_REQUESTS = {"could you pull it a little nearer?": "Pulling", "push it away, please": "Pushing",
                    "put it away, would you?": "PuttingAway"}


@pytest.mark.parametrize(("remark", "thing", "asked", "speaker"),
                         itertools.product(REMARKS, THINGS, PRONOUN_REQUESTS, SPEAKERS))
def test_a_thing_named_in_the_remark_is_offered_for_it(remark, thing, asked, speaker, household):
    q = _read(f"{remark.format(t=thing)} {asked}", speaker, household)
    assert q.task_category == PRONOUN_REQUESTS[asked]
    if q.obj == THINGS[thing]:
        return  # read as meant: nothing to ask
    offers = confirmations(q, WORLD, Lexicon.load())
    assert ("object", THINGS[thing]) in q.also_named
    assert offers and THINGS[thing].replace("_", " ") in offers[0].offer  # the thing named, first


@pytest.mark.parametrize(("thing", "speaker"), itertools.product(THINGS, SPEAKERS))
def test_a_thing_the_house_lacks_is_offered_after_the_one_it_has(thing, speaker, household):
    q = _read(f"I spilled tea all over {thing} and it's ruined. Throw it away, dear.", speaker, household)
    assert q.task_category == "Throwing"
    if q.obj == THINGS[thing]:
        return
    offers = confirmations(q, WORLD, Lexicon.load())
    assert offers[0].offer == f"throw the {THINGS[thing].replace('_', ' ')} away"


@pytest.mark.parametrize(("room", "speaker"), itertools.product(["kitchen", "bedroom", "living room"],
                                                                 SPEAKERS))
def test_a_room_named_in_the_remark_is_not_left_for_the_speakers(room, speaker, household):
    q = _read(f"The {room} floor is filthy. Could you vacuum it?", speaker, household)
    canon = room.replace(" ", "_")
    assert q.task_category == "Vacuuming"
    assert q.target == canon or ("room", canon) in q.also_named


@pytest.mark.parametrize(("text", "speaker"), itertools.product(
    ["bring me the coke", "vacuum the kitchen", "close the door between the kitchen and the living room",
     "take me to the bedroom, I'm tired", "throw the cup away, it's chipped", "find the book"],
    SPEAKERS))
def test_a_command_that_uses_all_it_names_asks_nothing(text, speaker, household):
    assert _read(text, speaker, household).also_named == ()


def test_the_reading_itself_is_offered_first_when_the_house_has_what_it_acts_on(household):
    q = _read("Bring me the watering can, the coke is for later.", "mother", household)
    assert q.obj == "watering_can" and ("object", "coke") in q.also_named
    offers = confirmations(q, WORLD, Lexicon.load())
    assert [o.as_read for o in offers] == [True, False]
    assert offers[0].offer == "bring you the watering can"


# ---- in the sim: asked before moving, remembered, nothing done on a no ----------------------------


def _session(robot, tmp_path, turns, user="grandmother", location="kitchen"):
    return session_of(robot, tmp_path, turns, user=user, location=location)


TEXT = "I'd like to have a look at that watering can, the spout seems bent. Could you pull it nearer?"


def test_the_thing_offered_is_what_moves_and_a_yes_is_remembered(robot, tmp_path):
    session, events = _session(robot, tmp_path, [Answer("yes")])
    done = session.command(TEXT)
    asked = [e for e in events if isinstance(e, ev.Question)]
    assert done.outcome == "success", done.reason
    assert [q.text for q in asked] == ["Shall I pull the watering can closer?"]
    understood = [e for e in events if isinstance(e, ev.Understood)]
    assert understood and understood[-1].query["Object"] == "watering_can"
    assert any(isinstance(e, ev.ActionEvent) and e.action == "PullWithArm" and e.status == "completed"
               for e in events)
    # the same words again, by anyone in the household: done without asking
    again, later = _session(robot, tmp_path, [], user="mother")
    again.reset_world("default")
    assert again.command(TEXT).outcome == "success"
    assert not [e for e in later if isinstance(e, ev.Question)]


def test_a_no_to_each_offer_does_nothing(robot, tmp_path):
    session, events = _session(robot, tmp_path, [Answer("no")])
    done = session.command(TEXT)
    assert [e.text for e in events if isinstance(e, ev.Question)] == ["Shall I pull the watering can closer?"]
    assert done.outcome == "refused" and "I did nothing" in done.reason
    assert not [e for e in events if isinstance(e, ev.ActionEvent)]


FIRST_PERSON = ["can i have {t}", "I want {t}", "bring me {t}", "could I get {t}"]
NAMED_AFTER = ["{p} said yes", "{p} says it's fine", "{p} wants it later", "{p}"]
PEOPLE = {"mummy": "mother", "grandma": "grandmother", "dad": "father"}


@pytest.mark.parametrize(("ask", "after", "who"), itertools.product(FIRST_PERSON, NAMED_AFTER, PEOPLE))
def test_a_person_named_after_the_thing_of_a_first_person_request_is_confirmed(ask, after, who, household):
    """ "can i have the coke mommy sed yes": the coke is for the speaker, and the robot asks first."""
    q = _read(f"{ask.format(t='the coke')} {after.format(p=who)}", "son", household)
    assert q.task_category == "Carrying" and q.person in ("", "son")
    assert ("person", PEOPLE[who]) in q.also_named
    assert confirmations(q, WORLD, Lexicon.load())[0].offer == "bring you the coke"


@pytest.mark.parametrize(("ask", "who"), itertools.product(
    ["can i have the coke for {p}", "bring the coke to {p}", "give {p} the coke"], PEOPLE))
def test_a_person_named_as_who_gets_it_still_gets_it(ask, who, household):
    q = _read(ask.format(p=who), "son", household)
    assert (q.person, q.also_named) == (PEOPLE[who], ())


@pytest.mark.parametrize("said", ["get the coke to whoever's visiting", "take the cup to whoever wants it",
                                  "bring a coke for whoever's thirsty"])
def test_nobody_in_particular_is_asked_who_never_the_speaker(said, household):
    q = _read(said, "son", household)
    assert q.task_category == "Carrying" and not q.person and q.pronoun.startswith("whoever")


STATES = ["the {d} door is shut", "the {d} door's closed again", "the {d} door has blown shut",
          "both doors are closed", "the {d} door is still open"]
ASKS = {"bring me the coke": ("Carrying", "coke"), "could you throw the cup away": ("Throwing", "cup"),
        "lead me to the kitchen": ("Guiding", "")}


@pytest.mark.parametrize(("state", "door", "asked"), itertools.product(STATES, ["kitchen", "bedroom"], ASKS))
def test_how_a_door_is_said_to_be_is_no_task(state, door, asked, household):
    """ "Kitchen door's shut again, I know. Still, bring me the coke": it brings the coke."""
    q = _read(f"{state.format(d=door)}, I know. Still, {asked}.", "father", household)
    assert (q.task_category, q.obj) == ASKS[asked]


@pytest.mark.parametrize(("door", "other"), [("kitchen", "bedroom"), ("bedroom", "kitchen")])
@pytest.mark.parametrize("leave", ["leave the {o} one", "leave the {o} door", "keep the {o} one open"])
def test_a_clause_saying_what_to_leave_as_it_is_is_left_out(door, other, leave, household):
    from engine.understand.command import split_commands
    from engine.understand.reading import read_command

    said = f"Open the {door} door, {leave.format(o=other)}."
    steps = read_command(said, Lexicon.load()).steps
    assert len(steps) == 1 and other not in split_commands(steps[0].text)[0].split(",")[0]
    q = _read(steps[0].text, "mother", household)
    assert (q.task_category, q.target) == ("OpeningDoor", door)


@pytest.mark.parametrize("said", ["the coke is all gone, can u put it in the trash",
                                  "that coke's finished, throw it away", "the can is empty now, bin it"])
def test_a_thing_said_to_be_gone_is_thrown_when_that_is_asked(said, household):
    assert _read(said, "son", household).task_category == "Throwing"


@pytest.mark.parametrize(("thing", "place", "task"), itertools.product(
    ["book's lying about", "that mug. again", "the coke, honestly"],
    [("shelf", "PuttingAway"), ("bookshelf", "PuttingAway"), ("bin", "Throwing"),
     ("wastebasket", "Throwing")],
    [". {p}.", ". {p}. now.", ", {p} please"]))
def test_a_tasks_place_said_alone_after_the_thing_is_where_it_goes(thing, place, task, household):
    """ "book's lying about. shelf.": put away; "that mug. bin. now.": thrown away."""
    q = _read(thing + task.format(p=place[0]), "father", household)
    assert q.task_category == place[1]


@pytest.mark.parametrize("said", ["the coke from the shelf", "the cup from the bookshelf please"])
def test_a_place_said_as_where_it_comes_from_names_no_task(said, household):
    assert _read(said, "father", household).task_category == "Carrying"


OWNED = [("throw my sisters book away", "daughter"), ("bin dads cup", "father"),
         ("chuck grandmas book in the bin", "grandmother")]


@pytest.mark.parametrize(("said", "owner"), OWNED)
def test_anothers_thing_is_thrown_away_only_once_the_speaker_confirms(said, owner, household):
    q = _read(said, "son", household)
    assert q.task_category == "Throwing" and ("owner", owner) in q.also_named
    assert [o.as_read for o in confirmations(q, WORLD, Lexicon.load())] == [True]


def test_ones_own_thing_is_thrown_away_without_asking(household):
    assert _read("throw my book away", "son", household).also_named == ()


@pytest.mark.parametrize("said", ["could you get the door for me?", "get the kitchen door please",
                                  "grab the door", "can you get the bedroom door, my hands are full"])
def test_a_fetching_verb_on_a_door_opens_it(said, household):
    q = _read(said, "mother", household)
    assert (q.task_category, q.obj) == ("OpeningDoor", "door")
