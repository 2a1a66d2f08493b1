"""The household's own words (issue 23): kinship relative to the speaker, people described,
doors named by the rooms they join, requests put in many ways. Grids, not sentences."""
from __future__ import annotations

import itertools
import tempfile
from pathlib import Path

import pytest

from engine import cycle
from engine.errors import IdroError
from engine.reuse.users import UserStore
from engine.robot import DoorFact, ObjectFact, WorldFacts
from engine.understand.command import split_commands, understand
from engine.understand.kinship import Description, Household, Kin, Member
from engine.understand.query import Context


@pytest.fixture(scope="module")
def household() -> Household:
    users = UserStore(learned_path=Path(tempfile.mkdtemp()) / "preferences.yaml")
    return Household.of(users.get(u) for u in users.ids())


# The shipped household (rules/users.yaml): father and mother married; son and daughter their
# children; grandmother the father's mother. speaker -> relation word -> who it is.
KIN = {
    "father": {"wife": "mother", "mother": "grandmother", "mum": "grandmother", "son": "son",
               "daughter": "daughter", "kids": "son", "boy": "son", "girl": "daughter"},
    "mother": {"husband": "father", "mother-in-law": "grandmother", "son": "son", "daughter": "daughter",
               "hubby": "father"},
    "son": {"sister": "daughter", "dad": "father", "mum": "mother", "grandma": "grandmother",
            "little sister": "daughter", "father": "father", "mother": "mother"},
    "daughter": {"brother": "son", "big brother": "son", "mummy": "mother", "daddy": "father",
                 "granny": "grandmother"},
    "grandmother": {"son": "father", "grandson": "son", "granddaughter": "daughter",
                    "daughter-in-law": "mother", "grandkids": "son"},
}
TEMPLATES = [("Bring my {kin} the cup", "Carrying"), ("Take the book to my {kin}", "Carrying"),
             ("Could you find my {kin}?", "Searching"), ("Walk my {kin} to the kitchen", "Guiding"),
             ("Hand the watering can to our {kin}", "Carrying")]
CASES = [(s, k, who, t, c) for s, rel in KIN.items() for k, who in rel.items() for t, c in TEMPLATES]


@pytest.mark.parametrize(("speaker", "kin", "who", "template", "category"), CASES)
def test_kinship_is_read_relative_to_the_speaker(household, speaker, kin, who, template, category):
    q = understand(template.format(kin=kin), Context(user=speaker, location="living_room"),
                   household=household)
    assert q.task_category == category
    if kin in ("kids", "grandkids"):  # several fit: one of them
        assert q.person in ("son", "daughter")
    else:
        assert q.person == who


@pytest.mark.parametrize("speaker", ["son", "daughter", "mother", "grandmother", "guest"])
@pytest.mark.parametrize("word", ["mum", "grandma", "dad"])
def test_a_household_name_without_my_is_the_household_member(household, speaker, word):
    q = understand(f"bring {word} the cup", Context(user=speaker, location="kitchen"), household=household)
    assert q.person == {"mum": "mother", "grandma": "grandmother", "dad": "father"}[word]


@pytest.mark.parametrize(("speaker", "kin"), [("son", "wife"), ("daughter", "husband"), ("father", "uncle"),
                                              ("mother", "brother"), ("grandmother", "husband"),
                                              ("guest", "sister")])
def test_kinship_the_household_lacks_is_kept_and_not_the_speaker(household, speaker, kin):
    q = understand(f"bring the cup to my {kin}", Context(user=speaker, location="kitchen"),
                   household=household)
    assert q.person == kin and q.person != speaker


@pytest.mark.parametrize(("speaker", "said", "who"), [
    ("guest", "the young man", "son"), ("son", "the old man", "father"),
    ("grandmother", "the old man", "father"),
    ("father", "the little one", "daughter"), ("guest", "the little one", "daughter"),
    ("guest", "the lady of the house", "mother"), ("son", "the young lady", "daughter"),
    ("mother", "the old lady", "grandmother")])
@pytest.mark.parametrize("template", ["Bring {who} a coke", "Could you find {who}?", "Take the mug to {who}"])
def test_a_person_described_is_read_on_ages_and_sexes(household, speaker, said, who, template):
    q = understand(template.format(who=said), Context(user=speaker, location="kitchen"), household=household)
    assert q.person == who


def test_relations_on_a_household_of_another_shape():
    h = Household([Member("ann", "f", 70), Member("bob", "m", 40, parents=("ann",)),
                   Member("cat", "f", 38, spouse="bob"), Member("dan", "m", 10, parents=("bob", "cat")),
                   Member("eve", "f", 36, parents=("ann",))])
    assert h.relative("dan", Kin("parents_sibling", "f")) == ["eve"]
    assert h.relative("cat", Kin("parent_in_law")) == ["ann"]
    assert h.relative("ann", Kin("grandchild")) == ["dan"]
    assert h.relative("bob", Kin("sibling")) == ["eve"]
    assert h.relative("eve", Kin("spouse")) == []
    assert h.described("ann", Description(grown_up=False, pick="youngest")) == ["dan"]


# ---- requests put in many ways -----------------------------------------------------------------

PREAMBLES = ["go and", "run and", "be a dear and", "nip to the kitchen and", "pop upstairs and",
             "hurry and", "would you go and"]
COMMANDS = [("grab the cup for me", "Carrying"), ("vacuum the living room", "Vacuuming"),
            ("shut the kitchen door", "ClosingDoor"), ("bring back the coke", "Carrying"),
            ("throw the can away", "Throwing"), ("find my book", "Searching")]


@pytest.mark.parametrize(("preamble", "command"), itertools.product(PREAMBLES, COMMANDS))
def test_a_preamble_naming_no_task_is_not_a_task_of_its_own(preamble, command):
    text, category = command
    parts = split_commands(f"{preamble} {text}")
    assert len(parts) == 1
    assert understand(parts[0], Context(user="son", location="bedroom")).task_category == category


WISHES = ["I could really use {a}", "I could do with {a}", "I'm so thirsty, might I trouble you for {a}?",
          "let me have {a}, will you?", "{a}, please", "I'd love {a}"]
THINGS = [("a coke", "coke"), ("the cup", "cup"), ("some water", "water"), ("my book", "book")]


@pytest.mark.parametrize(("wish", "thing"), itertools.product(WISHES, THINGS))
def test_a_wish_naming_a_thing_is_a_request_to_bring_it(wish, thing):
    q = understand(wish.format(a=thing[0]), Context(user="father", location="kitchen"))
    assert (q.task_category, q.obj) == ("Carrying", thing[1])


@pytest.mark.parametrize(("verb", "thing"), itertools.product(
    ["bin", "trash", "ditch", "dump", "chuck"], ["the coke", "that cup", "the water bottle"]))
def test_a_bin_said_as_the_verb_throws_the_thing_away(verb, thing):
    assert understand(f"{verb} {thing}", Context(user="son", location="kitchen")).task_category == "Throwing"


@pytest.mark.parametrize(("text", "category"), [
    ("I'd like the {room} vacuumed, please", "Vacuuming"), ("the {room} floor needs vacuuming", "Vacuuming"),
    ("the {room} door has blown shut, would you open it?", "OpeningDoor"),
    ("the {room} door is open, could you close it?", "ClosingDoor"),
    ("pull the {room} door to, please", "ClosingDoor"), ("push the {room} door shut", "ClosingDoor")])
@pytest.mark.parametrize("room", ["kitchen", "bedroom"])
def test_the_verb_asked_for_decides_the_task(text, category, room):
    assert understand(text.format(room=room), Context(user="mother", location="living_room")).task_category \
        == category


@pytest.mark.parametrize("text", ["take Alice to the kitchen", "bring the cup to Margaret",
                                  "could you find Uncle Jim?", "give Sarah the book"])
def test_a_name_the_household_does_not_have_is_not_the_speaker(text):
    q = understand(text, Context(user="father", location="kitchen"))
    assert q.person and q.person != "father"


# ---- doors named by the rooms they join; a room left unsaid ------------------------------------

WORLD = WorldFacts(("living_room", "kitchen", "bedroom"),
                   (ObjectFact("cup", "cup", "cup", "cylinder", "kitchen", 0.2, False, False),),
                   (DoorFact("bedroom", ("living_room", "bedroom"), True),
                    DoorFact("kitchen", ("living_room", "kitchen"), True)),
                   {"father": "bedroom"}, "living_room")


@pytest.mark.parametrize(("location", "text", "door"), [
    ("kitchen", "close the door to the living room", "kitchen"),
    ("bedroom", "shut the door to the lounge", "bedroom"),
    ("living_room", "close the door between the living room and the bedroom", "bedroom"),
    ("living_room", "close the door between the sitting room and the kitchen", "kitchen"),
    ("bedroom", "could you close the door between the bedroom and the living room?", "bedroom"),
    ("kitchen", "shut the door to the bedroom", "bedroom")])
def test_a_door_named_by_the_rooms_it_joins(location, text, door):
    from engine.understand.lexicon import Lexicon

    q = cycle.read(text, Context(user="mother", location=location), WORLD, {}, Lexicon.load())
    assert q.destination == f"door:{door}"


@pytest.mark.parametrize("location", ["living_room", "kitchen", "bedroom"])
@pytest.mark.parametrize("text", ["could you vacuum in here?", "vacuum please", "give it a hoover"])
def test_vacuuming_with_no_room_named_is_where_the_speaker_is(location, text):
    from engine.understand.lexicon import Lexicon

    q = cycle.read(text, Context(user="mother", location=location), WORLD, {}, Lexicon.load())
    assert (q.task_category, q.target) == ("Vacuuming", location)


@pytest.mark.parametrize(("verb", "who", "room"), itertools.product(
    ["bring", "could you bring", "take", "carry"], ["grandma", "my wife", "the guest", "our daughter"],
    ["kitchen", "bedroom", "living room"]))
def test_a_person_and_a_room_with_no_thing_is_guiding_them_there(household, verb, who, room):
    q = understand(f"{verb} {who} to the {room}", Context(user="father", location="kitchen"),
                   household=household)
    assert (q.task_category, q.target) == ("Guiding", room.replace(" ", "_"))


@pytest.mark.parametrize("address", ["bro", "sis", "buddy"])
@pytest.mark.parametrize("command", ["hoover the kitchen", "close the bedroom door", "throw the cup away"])
def test_a_word_said_to_the_robot_at_the_end_is_nobody(household, address, command):
    q = understand(f"{command}, {address}", Context(user="son", location="kitchen"), household=household)
    assert q.person == ""


@pytest.mark.parametrize("place", ["by my bed", "under the sofa", "near the table", "round the fridge"])
@pytest.mark.parametrize("room", ["kitchen", "bedroom", "living room"])
def test_the_room_named_is_vacuumed_not_the_furniture(place, room):
    q = understand(f"there are crumbs {place}, would you vacuum the {room}?",
                   Context(user="son", location="kitchen"))
    assert (q.task_category, q.target) == ("Vacuuming", room.replace(" ", "_"))


@pytest.mark.parametrize("verb", ["slide", "move", "shift", "nudge"])
@pytest.mark.parametrize(("way", "category"), [("closer to me", "Pulling"), ("towards me", "Pulling"),
                                               ("away", "Pushing"), ("aside", "Pushing")])
@pytest.mark.parametrize("thing", ["the book", "the cup", "that mug"])
def test_a_verb_that_says_no_direction_goes_the_way_the_words_say(verb, way, category, thing):
    q = understand(f"{verb} {thing} over {way}", Context(user="mother", location="living_room"))
    assert q.task_category == category


@pytest.mark.parametrize("room", ["garage", "garden", "attic", "snug", "conservatory"])
@pytest.mark.parametrize("template", ["vacuum the {room}", "could you hoover the {room}?"])
def test_a_room_the_house_lacks_is_refused_not_swapped_for_this_one(room, template):
    from engine.understand.lexicon import Lexicon

    q = cycle.read(template.format(room=room), Context(user="son", location="kitchen"), WORLD, {},
                   Lexicon.load())
    assert q.target == room


@pytest.mark.parametrize(("noun", "thing"), itertools.product(["water", "book", "cup"],
                                                               ["the plant", "the flowers", "my tomatoes"]))
def test_a_things_word_said_as_the_verb_is_no_wish(noun, thing):
    from engine.understand.command import UnclearTask

    with pytest.raises(IdroError) as caught:  # not read as a wish to have the thing
        understand(f"{noun} {thing}", Context(user="son", location="kitchen"))
    if isinstance(caught.value, UnclearTask):
        assert caught.value.partial.task_category == ""


@pytest.mark.parametrize(("first", "then", "category"), [
    ("get {thing}", "hand it to mum", "Carrying"), ("grab {thing}", "take it to my son", "Carrying"),
    ("pick up {thing}", "bring it to me", "Carrying"), ("find {thing}", "bring it over here", "Carrying"),
    ("fetch {thing}", "give it to grandma", "Carrying"), ("get {thing}", "put it in the bin", "Throwing"),
    ("take {thing}", "throw it away", "Throwing"),
    ("grab {thing}", "put it away on the shelf", "PuttingAway")])
@pytest.mark.parametrize(("thing", "kind"), [("the book", "book"), ("that mug", "cup"),
                                             ("the water bottle", "water"), ("a can of coke", "coke")])
def test_two_verbs_for_one_thing_are_one_task(household, first, then, category, thing, kind):
    parts = split_commands(f"{first.format(thing=thing)} and {then}")
    assert len(parts) == 1
    q = understand(parts[0], Context(user="daughter", location="bedroom"), household=household)
    assert (q.task_category, q.obj) == (category, kind)
    assert q.person != "daughter" or "me" in then or "here" in then


@pytest.mark.parametrize(("said", "room"), [("living room", "living_room"), ("Living-Room", "living_room"),
                                            ("KITCHEN", "kitchen"), (" bed room ", "bed_room"),
                                            ("dining_room", "dining_room")])
def test_a_place_is_normalised_where_it_enters(said, room):
    from engine.scenario import parse_scenario

    assert Context(location=said).location == room
    scenario = parse_scenario({"name": "x", "user": "son", "context": {"location": said},
                               "turns": [{"say": "vacuum"}]}, "test")
    assert scenario.context.location == room
