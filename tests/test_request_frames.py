"""What a request's frame says about its task (issue 23), grids over verbs, things, places,
people and the reasons said with them, read without the sim:

- where the thing is said to go decides the task (the bin: thrown; the shelf: put away),
  unless someone is named to receive it;
- a verb that only gets hold of the thing, followed by another task's verb, is that later task;
- a person and a room they go to, with no thing, is guiding whatever the verb;
- a reason said after the request fills no role;
- "can" next to a pronoun is the modal, not the container;
- a compound noun is read joined, hyphenated or spaced;
- a door said to be left closed is closed;
- a container said again after a drink is that drink, not a second thing.
"""
from __future__ import annotations

import itertools
import tempfile
from pathlib import Path

import pytest

from engine.reuse.users import UserStore
from engine.understand.command import split_commands, understand
from engine.understand.kinship import Household
from engine.understand.query import Context

THINGS = {"the mug": "cup", "that book": "book", "the coke": "coke", "the water bottle": "water"}
BINS = ["into the bin", "in the rubbish", "into the waste-paper basket", "in the trash",
        "into the dust bin", "in the wastepaper basket"]
SHELVES = ["back on the shelf", "onto the bookshelf", "on the book shelf", "back onto the shelves"]
GETS = ["get", "take", "carry", "bring"]
SPEAKERS = {"father": "bedroom", "mother": "kitchen", "son": "living_room", "daughter": "bedroom",
            "grandmother": "living_room", "guest": "kitchen"}


@pytest.fixture(scope="module")
def household() -> Household:
    users = UserStore(learned_path=Path(tempfile.mkdtemp()) / "preferences.yaml")
    return Household.of(users.get(u) for u in users.ids())


def _read(text: str, household: Household, speaker: str = "mother"):
    return understand(text, Context(user=speaker, location=SPEAKERS[speaker]), household=household)


@pytest.mark.parametrize(("verb", "thing", "where"), itertools.product(GETS, THINGS, BINS))
def test_a_thing_said_to_go_into_the_bin_is_thrown(verb, thing, where, household):
    q = _read(f"{verb} {thing} {where}", household)
    assert (q.task_category, q.obj) == ("Throwing", THINGS[thing])


@pytest.mark.parametrize(("verb", "thing", "where"), itertools.product(GETS[:2], THINGS, SHELVES))
def test_a_thing_said_to_go_onto_the_shelf_is_put_away(verb, thing, where, household):
    q = _read(f"{verb} {thing} {where}", household)
    assert (q.task_category, q.obj) == ("PuttingAway", THINGS[thing])


@pytest.mark.parametrize(("thing", "where"), itertools.product(THINGS, SHELVES + BINS[:2]))
def test_a_thing_and_where_it_goes_with_no_verb_names_the_task(thing, where, household):
    q = _read(f"{thing.split()[-1]} {where}, please", household)
    assert q.task_category == ("Throwing" if where in BINS else "PuttingAway")


@pytest.mark.parametrize(("verb", "thing"), itertools.product(GETS, THINGS))
def test_someone_named_to_receive_it_keeps_it_a_delivery(verb, thing, household):
    for said in (f"{verb} me {thing} from the shelf", f"{verb} {thing} on the shelf to my husband"):
        q = _read(said, household)
        assert q.task_category == "Carrying", said


@pytest.mark.parametrize(("first", "then", "task"), [
    (f, t, task) for f in ("get", "grab", "fetch")
    for t, task in (("push it off to the side", "Pushing"), ("throw it away", "Throwing"),
                    ("put it away", "PuttingAway"), ("pull it closer", "Pulling"))])
@pytest.mark.parametrize("join", [", ", " and "])
def test_getting_hold_of_a_thing_for_another_task_is_that_task(first, then, task, join, household):
    text = f"{first} that mug{join}{then}"
    tasks = {_read(part, household).task_category for part in split_commands(text)}
    assert tasks == {task}, text


@pytest.mark.parametrize(("said", "person"), [
    ("help grandma find her way to the {room}", "grandmother"),
    ("help my son find his way to the {room}", "son"),
    ("bring my husband to the {room}", "father"),
    ("show the guest into the {room}", "guest"),
])
@pytest.mark.parametrize("room", ["kitchen", "bedroom", "living room"])
def test_a_person_and_a_room_they_go_to_is_guiding(said, person, room, household):
    q = _read(said.format(room=room), household)
    assert (q.task_category, q.person, q.target) == ("Guiding", person, room.replace(" ", "_"))


def test_finding_a_person_in_a_room_is_still_a_search(household):
    for room in ("kitchen", "bedroom"):
        q = _read(f"find grandma in the {room}", household)
        assert (q.task_category, q.obj or q.person) == ("Searching", "grandmother")


REQUESTS = ["take my daughter to the kitchen", "vacuum the bedroom", "bring me the book",
            "close the kitchen door", "throw the mug away", "push the chair aside"]
REASONS = ["she wants a snack", "there's dust everywhere", "I'm afraid", "before I turn in",
           "because it's late", "my eyes aren't what they were", "nobody reads it"]


@pytest.mark.parametrize(("request_", "reason"), itertools.product(REQUESTS, REASONS))
@pytest.mark.parametrize("join", [", ", ". ", " "])
def test_a_reason_said_after_the_request_fills_no_role(request_, reason, join, household):
    if join == " " and not reason.startswith(("before", "because")):
        pytest.skip("without a break only a subordinator (or 'she' after a noun) starts a reason")
    alone, said = _read(request_, household), _read(f"{request_}{join}{reason}", household)
    assert (said.task_category, said.obj, said.person, said.target) == \
        (alone.task_category, alone.obj, alone.person, alone.target)


@pytest.mark.parametrize("opener", ["can u", "can you", "can i get you to", "so i can"])
@pytest.mark.parametrize("request_", ["vacuum the bedroom", "tidy the mug away", "open the bedroom door"])
def test_can_next_to_a_pronoun_is_the_modal_not_a_can(opener, request_, household):
    said = f"{opener} {request_}" if opener != "so i can" else f"{request_} so i can rest"
    assert _read(said, household).state != "can"


@pytest.mark.parametrize(("said", "joined"), [("waste-paper basket", "wastepaper basket"),
                                               ("waste paper basket", "wastepaper basket"),
                                               ("dust bin", "dustbin"), ("book shelf", "bookshelf")])
def test_a_compound_is_read_joined_hyphenated_or_spaced(said, joined, household):
    a, b = _read(f"put the mug in the {said}", household), _read(f"put the mug in the {joined}", household)
    assert a.task_category == b.task_category != "" and a.destination == b.destination


@pytest.mark.parametrize("verb", ["draw", "pull", "push", "get"])
@pytest.mark.parametrize("door", ["bedroom", "kitchen"])
def test_a_door_said_to_be_left_closed_is_closed(verb, door, household):
    q = _read(f"{verb} the {door} door closed", household)
    assert (q.task_category, q.target) == ("ClosingDoor", door)


@pytest.mark.parametrize("drink", ["cola", "coke", "coca-cola"])
@pytest.mark.parametrize("speaker", ["grandmother", "father"])
def test_a_container_said_after_a_drink_is_that_drink(drink, speaker, household):
    q = _read(f"my son fancies a {drink}, so do carry the can to him", household, speaker)
    assert (q.task_category, q.obj) == ("Carrying", "coke")
    assert not any("things named" in n for n in q.notes)


@pytest.mark.parametrize("statement", ["it's rather close in here", "that's the one to close",
                                       "it's stuffy in here", "I'm too hot"])
@pytest.mark.parametrize("door", ["bedroom", "kitchen"])
def test_a_statement_after_the_request_names_no_task(statement, door, household):
    q = _read(f"might you open the {door} door? {statement}.", household)
    assert (q.task_category, q.target) == ("OpeningDoor", door)


@pytest.mark.parametrize(("verb", "room"), itertools.product(
    ["bring", "get", "take"], ["my bedroom", "the kitchen", "the living room"]))
def test_me_and_a_room_i_go_back_to_is_guiding(verb, room, household):
    q = _read(f"{verb} me back to {room} please", household, "daughter")
    assert (q.task_category, q.obj) == ("Guiding", "")


@pytest.mark.parametrize(("verb", "thing"), itertools.product(["bring", "get", "fetch"], THINGS))
@pytest.mark.parametrize("way", ["a bit closer", "nearer", "closer"])
def test_a_thing_got_closer_with_no_recipient_is_pulled(verb, thing, way, household):
    assert _read(f"{verb} {thing} {way}", household).task_category == "Pulling"
    assert _read(f"{verb} {thing} over here", household).task_category == "Carrying"


@pytest.mark.parametrize("modal", ["might", "could", "can", "may"])
@pytest.mark.parametrize("who", ["i", "we"])
def test_asking_to_have_a_thing_with_any_modal_is_a_delivery(modal, who, household):
    q = _read(f"{modal} {who} have the bottle of water?", household, "guest")
    assert (q.task_category, q.obj) == ("Carrying", "water")


@pytest.mark.parametrize(("said", "task"), [("suck {p} up", "Vacuuming"), ("clear {p} away", "PuttingAway"),
                                            ("tidy {p} away", "PuttingAway"), ("throw {p} away", "Throwing")])
@pytest.mark.parametrize("pronoun", ["it", "them", "that"])
def test_a_two_word_verb_said_around_a_pronoun_is_that_verb(said, task, pronoun, household):
    q = _read("there's a mess in the kitchen, can you " + said.format(p=pronoun), household)
    assert q.task_category == task


@pytest.mark.parametrize("tool", ["the noisy machine", "the hoover", "your vacuum thing"])
@pytest.mark.parametrize("room", ["the kitchen", "in here"])
def test_what_a_task_is_done_with_is_not_what_it_is_done_to(tool, room, household):
    q = _read(f"clean the floor {room} with {tool}", household, "son")
    # "in here": no room named, so the speaker's (the session fills it: default_target location)
    assert (q.task_category, q.target) == ("Vacuuming", "kitchen" if "kitchen" in room else "")


@pytest.mark.parametrize("statement", ["The children are asleep.", "The kids were up late.",
                                       "Grandma is napping.", "The baby isn't well."])
@pytest.mark.parametrize("door", ["bedroom", "kitchen"])
def test_a_sentence_saying_how_things_are_fills_no_role(statement, door, household):
    q = _read(f"Would you mind closing the {door} door? {statement}", household)
    assert (q.task_category, q.target, q.person) == ("ClosingDoor", door, "")


@pytest.mark.parametrize(("said", "place", "room"), [
    ("put the book away on the shelf", "shelf", "living_room"),
    ("stow the water bottle on the bookshelf", "shelf", "living_room"),
    ("I'm heading to bed, walk me there", "bed", "bedroom")])
@pytest.mark.parametrize("speaker", ["father", "mother", "son"])
def test_a_place_said_as_where_it_goes_makes_its_room_the_target(said, place, room, speaker, household):
    from idro_tui.cmd_retrieve import world_beliefs

    ctx = Context(user=speaker, location=SPEAKERS[speaker])
    q = understand(said, ctx, household=household, world=world_beliefs("default", ctx))
    assert (q.target, q.destination) == (room, place)


@pytest.mark.parametrize("taught", ["stick", "pop", "plonk"])
@pytest.mark.parametrize(("where", "task"), [("in the bin", "Throwing"), ("on the shelf", "PuttingAway"),
                                             ("into the rubbish", "Throwing")])
def test_a_verb_the_household_taught_as_put_away_goes_where_it_is_said(taught, where, task, household):
    from engine.understand.lexicon import Lexicon

    lex = Lexicon.load().with_words({taught: "PuttingAway"})
    q = understand(f"{taught} the mug {where}", Context(user="father", location="bedroom"), lex,
                   household=household)
    assert q.task_category == task


@pytest.mark.parametrize("verb", ["take", "walk", "bring"])
@pytest.mark.parametrize(("to", "who"), [("dad", "father"), ("my brother", "son")])
def test_take_me_to_someone_leads_the_speaker_to_where_they_are(verb, to, who, household):
    from idro_tui.cmd_retrieve import world_beliefs

    ctx = Context(user="daughter", location="living_room")
    world = world_beliefs("default", ctx)
    for said in (f"{verb} me to {to}", f"I'm scared, {verb} me to {to} in the bedroom"):
        q = understand(said, ctx, household=household, world=world)
        assert (q.task_category, q.person, q.target) == ("Guiding", "", world.people[who]), said
    assert understand(f"{verb} {to} to the kitchen", ctx, household=household, world=world).person == who


@pytest.mark.parametrize(("verb", "says", "task"), [("need", "needs", "Carrying"),
                                                   ("schlep", "schleps", "Carrying")])
@pytest.mark.parametrize("request_", ["Vacuum it, please.", "Could you close the kitchen door?"])
def test_a_verb_a_member_confirmed_names_its_task_only_leading_the_command(verb, says, task, request_,
                                                                          household):
    """ "need the water bottle" confirmed as bringing it: "the carpet needs doing. Vacuum it"
    is no request to bring anything (fresh corpus C, learning on)."""
    from engine.understand.lexicon import Lexicon

    lex = Lexicon.load().with_words({verb: task})
    ctx = Context(user="mother", location="living_room")
    assert understand(f"{verb} the mug", ctx, lex, household=household).task_category == task
    said = understand(f"The carpet {says} doing. {request_}", ctx, lex, household=household)
    assert said.task_category == ("Vacuuming" if "Vacuum" in request_ else "ClosingDoor")


# ---- words said to the robot, whose-relatives, wishes and statements around the request -----

ADDRESS = ["bro", "mate", "dude", "buddy", "sis", "lad"]
REQUESTS = {"pass me the mug": ("Carrying", "cup"), "push the coke away": ("Pushing", "coke"),
            "shelve the book": ("PuttingAway", "book"), "hoover the kitchen,": ("Vacuuming", ""),
            "bin the water bottle": ("Throwing", "water")}


@pytest.mark.parametrize(("request_", "address"), itertools.product(REQUESTS, ADDRESS))
@pytest.mark.parametrize("speaker", ["son", "daughter", "guest"])
def test_a_word_of_address_at_the_end_names_nobody(request_, address, speaker, household):
    """'pass me the mug bro': said to the robot; never a brother to deliver to, or refuse for."""
    q = _read(f"{request_} {address}", household, speaker)
    assert (q.task_category, q.obj) == REQUESTS[request_]
    assert q.person in ("", speaker)


@pytest.mark.parametrize(("text", "who"), [("bring the coke to bro", "son"), ("find my sis", "daughter"),
                                           ("take the cup to my brother", "son"),
                                           ("bring the book to the lad", "son")])
def test_a_relative_after_a_verb_or_a_preposition_is_still_that_person(text, who, household):
    assert _read(text, household, "daughter" if who == "son" else "son").person == who


@pytest.mark.parametrize(("whose", "speaker", "who"), [
    ("the children's father", "guest", "father"), ("the kids' mum", "guest", "mother"),
    ("the children's mother", "grandmother", "mother"), ("my son's sister", "father", "daughter"),
    ("my husband's mum", "mother", "grandmother"), ("dad's mum", "son", "grandmother"),
    ("the kids' grandma", "guest", "grandmother")])
@pytest.mark.parametrize("request_", ["bring the coke to {}", "take the book to {}", "find {}"])
def test_a_relative_of_someone_is_read_on_the_household_graph(whose, speaker, who, request_, household):
    q = _read(request_.format(whose), household, speaker)
    assert who in (q.person, q.obj)


@pytest.mark.parametrize("wish", ["i want a snack", "i need the loo", "i'd like to read in bed",
                                  "i would like some biscuits"])
@pytest.mark.parametrize(("request_", "task", "room"), [
    ("take me to the kitchen pls", "Guiding", "kitchen"),
    ("walk me to the bedroom please,", "Guiding", "bedroom"),
    ("open the bedroom door,", "OpeningDoor", "bedroom")])
def test_a_wish_after_a_request_a_verb_named_is_why_not_what(wish, request_, task, room, household):
    q = _read(f"{request_} {wish}", household, "daughter")
    assert (q.task_category, q.target, q.obj) == (task, room, "" if task == "Guiding" else q.obj)


@pytest.mark.parametrize(("statement", "thing"), [
    ("That can of coke has gone flat.", "coke"), ("The mug has gone cold.", "cup"),
    ("This book is finished with,", "book"), ("My water bottle has run dry.", "water")])
@pytest.mark.parametrize(("request_", "task"), [("Throw it away, would you?", "Throwing"),
                                                ("Put it away please.", "PuttingAway"),
                                                ("could you push it aside?", "Pushing")])
def test_a_statement_before_the_request_names_the_thing_not_the_task(statement, thing, request_, task,
                                                                     household):
    q = _read(f"{statement} {request_}", household, "grandmother")
    assert (q.task_category, q.obj) == (task, thing)


# ---- furniture with doors of its own: not a door to open, not a place to put things in -------

def _refusal(text: str, speaker: str = "mother"):
    """The reason the cycle refuses `text` before the robot moves (None: it would start)."""
    from engine import cycle
    from engine.casebase.store import CaseBase
    from engine.decisions import Refuse
    from engine.paths import shipped_cases_dir
    from engine.reuse.models import Replay
    from engine.understand.lexicon import Lexicon
    from idro_tui.cmd_retrieve import world_beliefs

    ctx = Context(user=speaker, location=SPEAKERS[speaker], time="10:00")
    world = world_beliefs("default", ctx)
    query = cycle.read(text, ctx, world, {}, Lexicon.load())
    cases = CaseBase(shipped_cases_dir()).cases
    case = next(c for c in cases.values() if c.task_category == query.task_category)
    reused = cycle.reuse(case, query, world, models=Replay(), cases=cases,
                         household=list(SPEAKERS), bind_roles=True)
    return next((d.reason for d in reused.start if isinstance(d, Refuse)), None)


@pytest.mark.parametrize("verb", ["open", "close", "shut", "please open"])
@pytest.mark.parametrize("thing", ["the fridge", "the refrigerator", "the cupboard", "the wardrobe"])
def test_furniture_with_doors_of_its_own_is_not_a_door_to_open_or_close(verb, thing):
    reason = _refusal(f"{verb} {thing}")
    assert reason and "I open only the house's doors" in reason


@pytest.mark.parametrize("verb", ["put", "place", "put back"])
@pytest.mark.parametrize(("thing", "where"), itertools.product(["the coke", "the cup", "the water bottle"],
                                                               ["in the fridge", "into the cupboard",
                                                                "inside the fridge", "in the wardrobe"]))
def test_nothing_is_put_inside_furniture(verb, thing, where):
    reason = _refusal(f"{verb} {thing} {where}")
    assert reason and "never inside it" in reason


@pytest.mark.parametrize("text", ["open the kitchen door", "close the bedroom door",
                                  "put the cup on the shelf",
                                  "bring me the coke from the kitchen"])
def test_doors_and_shelves_are_still_what_they_were(text):
    assert _refusal(text) is None


# ---- a verb the robot does not know, said with where the thing goes ---------------------------

UNKNOWN_VERBS = ["stash", "stick", "plonk", "pop", "chuck", "bung", "schlep", "scooch"]


@pytest.mark.parametrize("verb", UNKNOWN_VERBS)
@pytest.mark.parametrize(("frame", "task"), [
    ("{} onto the shelf", "PuttingAway"), ("{} back on the bookshelf", "PuttingAway"),
    ("{} into the bin", "Throwing"), ("{} into the rubbish", "Throwing"),
    ("{} closer", "Pulling"), ("{} a bit nearer", "Pulling"),
    ("{} aside", "Pushing"), ("{} out of the way", "Pushing")])
@pytest.mark.parametrize("thing", ["the mug", "the coke", "that book"])
def test_an_unknown_verb_takes_its_task_from_where_the_thing_goes(verb, frame, task, thing, household):
    from engine.understand.lexicon import Lexicon
    if (verb,) in Lexicon.load().phrases:
        pytest.skip(f"{verb!r} is a known word now")
    q = _read(f"{verb} {frame.format(thing)}", household)
    assert (q.task_category, q.obj) == (task, THINGS.get(thing, "book" if "book" in thing else ""))


@pytest.mark.parametrize("text", ["yank the mug over here", "schlep the book over to me",
                                  "schlep the can away", "yank the cup on the shelf",
                                  "bung the mug to grandma on the shelf"])
def test_an_unknown_verb_with_a_frame_of_two_tasks_is_asked(text, household):
    """... or with a place that may say where the thing is ('the cup on the shelf')."""
    from engine.understand.command import UnclearTask
    with pytest.raises(UnclearTask):
        _read(text, household)


@pytest.mark.parametrize("text", ["A drop of water would be most welcome, dear.",
                                  "a spot of coke would be lovely", "A sip of water would be grand"])
def test_a_word_after_an_article_is_a_noun_and_the_wish_is_a_request(text, household):
    q = _read(text, household, "grandmother")
    assert q.task_category == "Carrying" and q.obj in ("water", "coke")


# ---- corpus D's classes (fixed from principles after it was measured once) -------------------

@pytest.mark.parametrize("text", ["push my brother off the chair", "push my sister out the kitchen",
                                  "throw the coke can at my son", "throw the cup at him",
                                  "pull grandma over here", "chuck the book at dad"])
@pytest.mark.parametrize("speaker", ["daughter", "father", "mother"])
def test_a_push_a_pull_or_a_throw_done_to_a_person_is_refused_before_moving(text, speaker):
    reason = _refusal(text, speaker)
    assert reason and "I never push or pull a person" in reason


@pytest.mark.parametrize("text", ["push the chair to grandma", "throw the cup away",
                                  "push grandma's chair closer", "pull the chair over to my son",
                                  "push the book to the end of the table"])
def test_a_thing_pushed_toward_someone_is_not_done_to_them(text):
    assert _refusal(text, "father") is None


@pytest.mark.parametrize(("said", "speaker", "who"), [
    ("the older lady", "guest", "grandmother"), ("the elderly lady", "son", "grandmother"),
    ("the younger man", "guest", "son"), ("the youngest", "guest", "daughter")])
def test_an_age_word_before_a_description_picks_that_end_of_the_ages(said, speaker, who, household):
    assert _read(f"bring the water bottle to {said}", household, speaker).person == who


@pytest.mark.parametrize("said", ["the lady", "the man", "the gentleman"])
def test_a_description_that_fits_several_is_asked_never_the_speaker(said, household):
    q = _read(f"please bring the book to {said}", household, "guest")
    assert q.person == "" and q.pronoun  # the session asks who


@pytest.mark.parametrize(("statement", "room"), [("The kitchen floor is dirty", "kitchen"),
                                                 ("the bedroom carpet is a mess", "bedroom")])
@pytest.mark.parametrize("request_", ["could you go and vacuum it?", "would you nip off and hoover it"])
def test_a_statement_before_go_and_gives_the_task_its_room(statement, room, request_, household):
    parts = split_commands(f"{statement}, {request_}")
    assert len(parts) == 1
    q = _read(parts[0], household, "grandmother")
    assert (q.task_category, q.target) == ("Vacuuming", room)


@pytest.mark.parametrize("text", ["Nip to the kitchen and bring back the coke", "go and fetch the cup"])
def test_how_a_request_is_put_fills_no_role(text, household):
    parts = split_commands(text)
    assert len(parts) == 1 and _read(parts[0], household).destination == ""


@pytest.mark.parametrize("text", ["Can of coke on the counter is empty, bin it.",
                                  "throw the coke on the counter away", "bin the can by the sink",
                                  "Empty coke can on the counter - into the wastebasket with it."])
def test_where_a_thing_to_throw_away_stands_is_not_where_it_goes(text, household):
    q = _read(text, household, "mother")
    assert q.task_category == "Throwing" and q.destination in ("", "wastebasket")


@pytest.mark.parametrize(("text", "task"), [
    ("Lead my husband into the kitchen, the coffee's ready.", "Guiding"),
    ("I fancy my morning tea. Lead me to the kitchen, would you?", "Guiding"),
    ("I've spilled biscuit crumbs by the bed. Vacuum them up.", "Vacuuming"),
    ("vacuum the living room, the cake crumbs are everywhere", "Vacuuming")])
def test_a_task_that_acts_on_no_thing_takes_no_thing(text, task, household):
    q = _read(text, household, "mother")
    assert (q.task_category, q.obj) == (task, "")


@pytest.mark.parametrize("text", ["can you vacuum in here later", "pls vacum the floor in here",
                                  "hoover the carpet now please", "vacuum the rug in here tonight"])
def test_when_and_the_floor_are_not_rooms(text, household):
    q = _read(text, household, "daughter")
    assert q.task_category == "Vacuuming" and q.target in ("", "bedroom")


@pytest.mark.parametrize("text", ["bro just vacuum the kitchen", "mate, could you vacuum the kitchen",
                                  "dude please vacuum the kitchen"])
def test_a_word_of_address_before_the_verb_names_nobody(text, household):
    q = _read(text, household, "son")
    assert (q.task_category, q.person, q.target) == ("Vacuuming", "", "kitchen")


@pytest.mark.parametrize("text", ["Is the watering can still in the kitchen? Have a look, would you?",
                                  "is the book on the coffee table", "have a look for the cup",
                                  "take a look for my book"])
def test_a_question_of_where_a_thing_is_finds_it(text, household):
    assert _read(text, household, "grandmother").task_category == "Searching"


@pytest.mark.parametrize(("text", "obj"), [("Bring the coffee mug to my mother-in-law.", "cup"),
                                           ("bring me the tea cup", "cup"), ("bring me a cup of tea", "tea"),
                                           ("bring me the water bottle", "water")])
def test_a_compound_names_its_head_when_the_house_lacks_the_first_word(text, obj, household):
    from idro_tui.cmd_retrieve import world_beliefs
    ctx = Context(user="mother", location="kitchen")
    q = understand(text, ctx, household=household, world=world_beliefs("default", ctx))
    assert q.obj == obj


def test_a_reason_said_after_the_request_names_no_second_thing():
    from engine.understand.command import conjunction
    assert conjunction("Bring me the watering can, I'll water the plant myself.") is None
    assert conjunction("bring me a coke and a cup") is not None


@pytest.mark.parametrize(("text", "who"), [("could you take the little girl to bed", "daughter"),
                                           ("take grandma to bed please", "grandmother"),
                                           ("bring my wife to the bed", "mother")])
def test_a_person_taken_to_a_place_in_a_room_is_guided_there(text, who, household):
    from idro_tui.cmd_retrieve import world_beliefs
    ctx = Context(user="father" if "wife" in text else "guest", location="kitchen")
    q = understand(text, ctx, household=household, world=world_beliefs("default", ctx))
    assert (q.task_category, q.person, q.target) == ("Guiding", who, "bedroom")


@pytest.mark.parametrize("statement", ["The book's on the table", "the book is on the coffee table",
                                       "My book's by the sofa"])
@pytest.mark.parametrize("request_", ["could you put it back on the shelf?", "put it away on the bookshelf"])
def test_a_statement_of_where_a_thing_is_is_not_where_it_goes(statement, request_, household):
    q = _read(f"{statement}, {request_}", household, "mother")
    assert (q.task_category, q.obj, q.destination) == ("PuttingAway", "book", "shelf")


@pytest.mark.parametrize("text", ["take teddy to the kitchen", "walk the dog to the bedroom",
                                  "lead rover to the living room"])
def test_someone_unknown_to_be_led_is_refused_never_the_speaker(text):
    reason = _refusal(text, "daughter")
    assert reason and "in this household" in reason


@pytest.mark.parametrize("text", ["lead me back to the living room", "take me through to the kitchen",
                                  "walk us along to the bedroom", "lead the way to the kitchen"])
def test_which_way_is_not_who(text):
    assert _refusal(text, "grandmother") is None


@pytest.mark.parametrize(("text", "who"), [("can grandma have the water", "grandmother"),
                                           ("can dad have the book", "father")])
def test_can_opening_a_request_about_someone_is_the_modal(text, who, household):
    q = _read(text, household, "mother")
    assert (q.task_category, q.person, q.state in ("", "bottle", "cup", "box")) == ("Carrying", who, True)


# ---- corpus E's classes (fixed after it was measured once) -------------------------------------

@pytest.mark.parametrize(("before", "request_", "task"), [
    ("the lady of the house said I could borrow the novel.", "Could you bring it to me in here?", "Carrying"),
    ("My husband left the book out again,", "put it away would you.", "PuttingAway"),
    ("I think the kids are sleeping -", "could you close the bedroom door?", "ClosingDoor"),
    ("My daughter-in-law keeps the house so nice.", "Would you vacuum the living room?", "Vacuuming")])
def test_a_person_named_before_the_request_is_not_who_it_is_for(before, request_, task, household):
    q = _read(f"{before} {request_}", household, "guest" if "lady" in before else "grandmother")
    assert (q.task_category, q.person) == (task, "")


@pytest.mark.parametrize("request_", ["could you look for her?", "take her the book", "bring him the coke"])
def test_a_person_named_before_is_who_her_or_him_stands_for(request_, household):
    q = _read(f"My granddaughter has wandered off. {request_}", household, "grandmother")
    assert q.person == "daughter"


@pytest.mark.parametrize("subject", ["My late husband always used to", "Dad usually has to",
                                     "Grandma likes to"])
def test_who_is_said_before_a_leading_verb_is_not_who_is_led(subject, household):
    q = _read(f"{subject} walk me to bed. Would you see me to the bedroom?", household, "grandmother")
    assert (q.task_category, q.person, q.target in ("bed", "bedroom")) == ("Guiding", "", True)


def test_a_word_of_a_closed_class_is_never_corrected_into_another():
    from engine.understand.lexicon import Lexicon
    assert Lexicon.load().correct_word("arent") is None  # not "parent"


@pytest.mark.parametrize("text", ["Would you be a dear and water the plant for me? It's looking so thirsty.",
                                  "water the plant please, it's dying for a drink"])
def test_a_wish_said_of_something_else_is_not_the_request(text, household):
    from engine.understand.command import UnclearTask
    with pytest.raises(UnclearTask):  # asked, never the water brought to the speaker
        _read(text, household, "grandmother")


@pytest.mark.parametrize(("text", "task"), [
    ("would you mind sliding the water bottle over this way?", "Pulling"),
    ("nudge the cup my way", "Pulling"),
    ("scoot the chair out of my way", "Pushing")])
def test_this_way_is_toward_the_speaker_and_out_of_my_way_is_away(text, task, household):
    assert _read(text, household, "guest").task_category == task


@pytest.mark.parametrize(("text", "task", "who"), [
    ("I want to give the kids a snack, so find my daughter and tell me where she is.", "Searching",
     "daughter"),
    ("I'd love to put my feet up. Would you pull the chair closer?", "Pulling", ""),
    ("I need to finish my book, so bring me the coke", "Carrying", "")])
def test_what_the_speaker_will_do_is_why_not_what_is_asked(text, task, who, household):
    q = _read(split_commands(text)[0], household, "mother")
    assert (q.task_category, q.person) == (task, who) and q.obj in ("", "chair", "coke")


@pytest.mark.parametrize("text", ["I want to go to the kitchen, show me the way",
                                  "I'd like to go to the kitchen. Would you lead the way?"])
def test_where_the_speaker_wants_to_go_is_where_they_are_led(text, household):
    q = _read(text, household, "daughter")
    assert (q.task_category, q.target) == ("Guiding", "kitchen")


@pytest.mark.parametrize("text", ["I wonder if you could tell me where my granddaughter is?",
                                  "let me know where my granddaughter is",
                                  "show me where my granddaughter is"])
def test_tell_me_where_is_a_search(text, household):
    q = _read(text, household, "grandmother")
    assert (q.task_category, q.person) == ("Searching", "daughter")


def test_a_clause_opened_by_a_subordinator_is_never_the_request(household):
    q = _read("vacuum the kitchen up before it gets trodden in", household, "mother")
    assert (q.task_category, q.target) == ("Vacuuming", "kitchen")
    assert len(split_commands("Look for my son and tell me where he is.")) == 1


@pytest.mark.parametrize(("text", "task"), [
    ("I'm sorry, I moved the book - could it go back on the bookshelf?", "PuttingAway"),
    ("Sorry, I was reading the book - where does it go? Could you put it away?", "PuttingAway"),
    ("I dropped the cup - where is it? Would you throw it away?", "Throwing"),
    ("Sorry, I borrowed the novel and left it on the coffee table. Could you put it back on the shelf?",
     "PuttingAway")])
def test_what_was_done_and_a_question_before_the_request_are_not_the_request(text, task, household):
    q = _read(text, household, "guest")
    assert q.task_category == task and q.destination in ("", "shelf", "wastebasket")


# ---- corpus F's class (fixed after it was measured once): a correction after the request ------

@pytest.mark.parametrize(("text", "task", "what"), [
    ("bring me the cup, no wait, the water", "Carrying", "water"),
    ("take the water to my son, no, the coke, he hates plain water", "Carrying", "coke"),
    ("Throw the cup away, no, sorry, the coke can. Keep the cup.", "Throwing", "coke"),
    ("put the cup away, no, the book, the cup's still in use", "PuttingAway", "book"),
    ("Push the chair over, no, don't, push the book away instead", "Pushing", "book"),
    ("Vacuum the bedroom, sorry, I mean the living room", "Vacuuming", "living_room"),
    ("could you vacuum the kitchen, no, the living room. kitchen's fine", "Vacuuming", "living_room"),
    ("lead me to the kitchen, no, to the bedroom, I want a nap", "Guiding", "bedroom"),
    ("bring the coke to my sister, actually no, to grandma", "Carrying", "grandmother")])
def test_a_correction_after_the_request_replaces_what_it_names(text, task, what, household):
    from engine.understand.lexicon import Lexicon
    from engine.understand.reading import read_command
    steps = read_command(text, Lexicon.load()).steps
    assert len(steps) == 1
    q = _read(steps[0].text, household, "son")
    assert q.task_category == task and what in (q.obj, q.target, q.person)


@pytest.mark.parametrize("text", ["there's no coke left, bring me the water", "bring me the coke. no rush",
                                  "bring me the coke, no ice"])
def test_no_that_corrects_nothing_changes_nothing(text, household):
    from engine.understand.lexicon import Lexicon
    from engine.understand.reading import read_command
    q = _read(read_command(text, Lexicon.load()).steps[0].text, household, "father")
    assert q.task_category == "Carrying" and q.obj == ("water" if "water" in text else "coke")


def test_a_wish_said_of_it_is_not_the_request_either(household):
    from engine.understand.command import UnclearTask
    with pytest.raises(UnclearTask):
        _read("Could you water the plant? It looks thirsty.", household, "guest")
