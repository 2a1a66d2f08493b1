"""Commands that name more, or less, than one thing: two objects joined by "and", a pronoun
recipient, "the door" where a room has two (engine/understand/command.py, referents.py, the
session's questions before retrieval).

Grids over the household's objects, people, pronouns, phrasings and rooms run without the sim;
one whole run per class in the sim (scenarios/ambiguous_*.yaml)."""
from __future__ import annotations

import itertools
from pathlib import Path

import pytest
import yaml

from engine import cycle
from engine import events as ev
from engine.casebase.store import CaseBase
from engine.decisions import Refuse
from engine.reuse.models import Replay
from engine.reuse.users import UserStore
from engine.robot import DoorFact, ObjectFact, WorldFacts
from engine.understand.command import conjunction, understand
from engine.understand.lexicon import Lexicon
from engine.understand.query import Context
from engine.understand.referents import DOOR, pending, reading, referents
from tests.simsteps import run_scenario

REPO = Path(__file__).resolve().parent.parent
LEX = Lexicon.load()
USERS = UserStore(REPO / "rules" / "users.yaml", REPO / "nonexistent-preferences.yaml")
RELATIONS = {u: USERS.get(u).relation for u in USERS.ids()}


def _house(doors_open: dict[str, bool] | None = None) -> WorldFacts:
    """The default world's rooms, doors and objects as the robot's world model has them,
    read from sim/worlds/default.yaml (so the grid follows the house, not a copy of it)."""
    data = yaml.safe_load((REPO / "sim" / "worlds" / "default.yaml").read_text(encoding="utf-8"))
    doors = tuple(DoorFact(d["id"], tuple(d["between"]), (doors_open or {}).get(d["id"], d["open"]))
                  for d in data["doors"])
    objects = tuple(ObjectFact(o["id"], o["kind"], o["state"], o["shape"], "kitchen", o["mass"])
                    for o in data["objects"])
    people = {p: v["room"] for p, v in data["people"].items()} | {"grandmother": "living_room"}
    return WorldFacts(tuple(data["rooms"]), objects, doors, people, "living_room")


HOUSE = _house()


def _ctx(location: str = "bedroom", user: str = "father") -> Context:
    return Context(user=user, location=location, time="10:00")


# ---- two objects joined by "and" --------------------------------------------------------------

THINGS = {"coke": "a coke", "cup": "the cup", "water": "some water", "book": "the book"}
PAIR_PHRASINGS = [
    "Bring me {a} and {b}",
    "could you fetch {a} and {b}?",
    "I'd like {a} and {b} please",
    "get me {a}, {b}",
    "please bring me {a} and also {b}",
]


@pytest.mark.parametrize("phrasing", PAIR_PHRASINGS)
@pytest.mark.parametrize(("first", "second"), list(itertools.permutations(THINGS, 2)))
def test_two_objects_joined_by_and_are_two_commands_in_the_order_said(phrasing, first, second) -> None:
    text = phrasing.format(a=THINGS[first], b=THINGS[second])
    things = conjunction(text, LEX)
    assert things is not None and things.kinds == (first, second)
    for part, kind in zip(things.parts, things.kinds, strict=True):
        q = understand(part, _ctx(), LEX)
        assert (q.task_category, q.obj) == ("Carrying", kind), part
        assert not any("things named" in n for n in q.notes)
    whole = understand(text, _ctx(), LEX)
    assert whole.obj == first and whole.state != second  # never "coke in a cup"
    assert any("2 things named" in n for n in whole.notes)


def test_the_robot_says_it_will_bring_both_in_turn() -> None:
    things = conjunction("Bring me a coke and a cup", LEX)
    assert things is not None
    assert things.parts == ("bring me a coke", "bring me a cup")
    assert things.note() == "Two things: I will bring the coke first, then the cup."
    three = conjunction("Bring me a coke, a cup and the book", LEX)
    assert three is not None and three.kinds == ("coke", "cup", "book")
    assert three.note() == "Three things: I will bring the coke first, then the cup, then the book."


@pytest.mark.parametrize(("text", "parts"), [
    ("bring a coke and a cup to grandma", ("bring a coke to grandma", "bring a cup to grandma")),
    ("bring grandma a coke and the book", ("bring grandma a coke", "bring grandma the book")),
    ("bring me a coke from the kitchen and the book from the living room",
     ("bring me a coke from the kitchen", "bring me the book from the living room")),
    ("bring me a glass of coke and a cup", ("bring me a glass of coke", "bring me a cup")),
    ("throw the can and the cup away", ("throw the can away", "throw the cup away")),
    ("put the book and the cup away", ("put the book away", "put the cup away")),
])
def test_words_before_the_objects_and_a_shared_ending_go_with_each(text, parts) -> None:
    things = conjunction(text, LEX)
    assert things is not None and things.parts == parts


@pytest.mark.parametrize("verb", ["Bring me", "Could you get me", "I'd like", "fetch"])
@pytest.mark.parametrize(("said", "obj", "state"), [
    ("a glass of coke", "coke", "glass"),
    ("a can of coke", "coke", "can"),
    ("coke in a glass", "coke", "glass"),
    ("a bottle of water", "water", "bottle"),
    ("water in a cup", "water", "cup"),
])
def test_an_object_in_its_container_is_one_object(verb, said, obj, state) -> None:
    text = f"{verb} {said}"
    assert conjunction(text, LEX) is None
    q = understand(text, _ctx(), LEX)
    assert (q.obj, q.state) == (obj, state)
    assert not any("things named" in n for n in q.notes)


@pytest.mark.parametrize("text", ["Bring me a coke", "close the kitchen door", "vacuum the kitchen and "
                                  "the bedroom", "please, a coke, bring it"])
def test_one_object_or_no_object_is_not_split(text) -> None:
    assert conjunction(text, LEX) is None


# ---- pronoun recipients -----------------------------------------------------------------------

RECIPIENT_PHRASINGS = [
    ("Bring {p} the book", "book"),
    ("give {p} a coke", "coke"),
    ("take {p} the cup", "cup"),
    ("bring the book to {p}", "book"),
    ("could you take the cup to {p}?", "cup"),
    ("get a coke for {p}", "coke"),
    ("please hand {p} the water", "water"),
]


@pytest.mark.parametrize("pronoun", ["her", "him", "them"])
@pytest.mark.parametrize(("phrasing", "obj"), RECIPIENT_PHRASINGS)
def test_a_pronoun_recipient_is_not_the_speaker(pronoun, phrasing, obj) -> None:
    q = understand(phrasing.format(p=pronoun), _ctx(), LEX)
    assert (q.task_category, q.obj, q.pronoun, q.person) == ("Carrying", obj, pronoun, "")


@pytest.mark.parametrize(("text", "category"), [
    ("guide her to the kitchen", "Guiding"), ("take him to the bedroom", "Guiding"),
    ("find her", "Searching"), ("where is she?", "Searching"),
])
def test_a_pronoun_is_also_the_person_guided_or_looked_for(text, category) -> None:
    q = understand(text, _ctx(), LEX)
    assert q.task_category == category and q.pronoun in ("her", "him", "she") and q.person == ""


@pytest.mark.parametrize("text", ["bring me her book", "find her keys", "bring grandma her book",
                                  "bring them"])
def test_a_possessive_or_a_thing_is_no_recipient(text) -> None:
    assert understand(text, _ctx(), LEX).pronoun == ""


@pytest.mark.parametrize(("named", "expected"), [
    (["grandmother"], {"her": "grandmother", "she": "grandmother", "them": "grandmother"}),
    (["father"], {"him": "father", "he": "father", "them": "father"}),
    (["grandmother", "son"], {"her": "grandmother", "she": "grandmother", "him": "son", "he": "son",
                              "them": "grandmother"}),
    (["son", "mother"], {"her": "mother", "she": "mother", "him": "son", "he": "son", "them": "son"}),
    (["daughter"], {"her": "daughter", "she": "daughter", "them": "daughter"}),  # relation: child
    (["guest"], {w: "guest" for w in ("her", "she", "him", "he", "them")}),  # no gender known: any
    ([], {}),
])
def test_a_pronoun_is_the_last_person_named_who_agrees_with_it(named, expected) -> None:
    assert referents(named, RELATIONS, LEX) == expected


@pytest.mark.parametrize(("before", "text", "person"), [
    ("grandmother", "Bring her the book", "grandmother"),
    ("father", "give him a coke", "father"),
    ("guest", "take them the cup", "guest"),
    ("grandmother", "find her", "grandmother"),
])
def test_read_gives_the_pronoun_the_person_named_before(before, text, person) -> None:
    known = referents([before], RELATIONS, LEX)
    q = cycle.read(text, _ctx(), HOUSE, {}, LEX, referents=known)
    assert q.person == person and pending(q, HOUSE, LEX) is None
    if q.task_category == "Searching":
        assert q.obj == person and q.target == "living_room"  # where the house has her


def test_with_nobody_named_the_robot_asks_who_and_never_defaults_to_the_speaker() -> None:
    q = cycle.read("Bring her the book", _ctx(), HOUSE, {}, LEX, referents={})
    assert q.person == "" and q.pronoun == "her"
    ask = pending(q, HOUSE, LEX)
    assert ask is not None and ask.text == "Who is 'her'? Say a name, e.g. 'grandma'."
    assert ask.refusal == "Who is 'her'? Say a name, e.g. 'bring grandma the book'"
    # any path that reuses a case without asking (a preview, a sweep) refuses rather than hand
    # the book to the speaker
    cases = CaseBase(REPO / "cases").cases
    reused = cycle.reuse(cases["bring-book-to-father"], q, HOUSE, models=Replay(), cases=cases,
                         household=USERS.ids())
    refusals = [d for d in reused.start if isinstance(d, Refuse)]
    assert refusals and refusals[0].rule == "refuse-pronoun-without-person"
    assert refusals[0].reason == ask.refusal


@pytest.mark.parametrize(("answer", "person"), [
    ("grandma", "grandmother"), ("It's my father", "father"), ("the guest", "guest"), ("Mum", "mother"),
    ("my daughter", "daughter"), ("nobody", None), ("I don't know", None),
])
def test_an_answer_to_who_is_read_as_a_household_member(answer, person) -> None:
    ask = pending(cycle.read("give him a coke", _ctx(), HOUSE, {}, LEX), HOUSE, LEX)
    assert ask is not None and reading(ask, answer, LEX) == person


# ---- "the door" in a room with more than one --------------------------------------------------

def test_the_default_living_room_has_two_doors_and_the_others_one() -> None:
    count = {room: sum(room in d.rooms for d in HOUSE.doors) for room in HOUSE.rooms}
    assert count == {"living_room": 2, "kitchen": 1, "bedroom": 1}


DOOR_PHRASINGS = ["close the door", "Shut the door", "could you close the door please?",
                  "please shut the door"]


@pytest.mark.parametrize("phrasing", DOOR_PHRASINGS)
@pytest.mark.parametrize("room", ["kitchen", "bedroom"])
def test_the_door_of_a_room_with_one_door_is_that_door(phrasing, room) -> None:
    q = cycle.read(phrasing, _ctx(room), HOUSE, {}, LEX)
    assert (q.target, q.destination) == (room, f"door:{room}")
    assert pending(q, HOUSE, LEX) is None


@pytest.mark.parametrize("phrasing", [*DOOR_PHRASINGS, "open the door"])
def test_the_door_of_a_room_with_two_asks_which(phrasing) -> None:
    world = HOUSE if "open" not in phrasing else _house({"bedroom": False, "kitchen": False})
    q = cycle.read(phrasing, _ctx("living_room"), world, {}, LEX)
    assert q.destination == "door"
    ask = pending(q, world, LEX)
    assert ask is not None and ask.key == DOOR
    assert ask.text == "Which door: the bedroom door or the kitchen door?"
    assert ask.options == ("bedroom", "kitchen")


@pytest.mark.parametrize("phrasing", ["close the kitchen door", "shut the door to the bedroom",
                                      "open the bedroom door"])
def test_a_named_door_never_asks(phrasing) -> None:
    q = cycle.read(phrasing, _ctx("living_room"), HOUSE, {}, LEX)
    assert q.destination.startswith("door:") and pending(q, HOUSE, LEX) is None


@pytest.mark.parametrize(("text", "open_doors", "door"), [
    ("close the door", {"bedroom": True, "kitchen": False}, "bedroom"),  # the only open one
    ("open the door", {"bedroom": True, "kitchen": False}, "kitchen"),  # the only closed one
])
def test_of_two_doors_the_only_one_the_task_can_act_on_is_meant(text, open_doors, door) -> None:
    world = _house(open_doors)
    q = cycle.read(text, _ctx("living_room"), world, {}, LEX)
    assert (q.target, q.destination) == (door, f"door:{door}") and pending(q, world, LEX) is None


@pytest.mark.parametrize(("answer", "door"), [
    ("the kitchen one", "kitchen"), ("kitchen", "kitchen"), ("the bedroom door", "bedroom"),
    ("Kitchen door, please", "kitchen"), ("the one to the bed room", "bedroom"), ("the first one", "bedroom"),
    ("the other one", "kitchen"), ("the garage", None), ("both", None), ("the living room one", None),
])
def test_an_answer_to_which_door_names_one_of_them(answer, door) -> None:
    ask = pending(cycle.read("close the door", _ctx("living_room"), HOUSE, {}, LEX), HOUSE, LEX)
    assert ask is not None and reading(ask, answer, LEX) == door


def test_the_chosen_door_is_the_one_the_command_acts_on() -> None:
    q = cycle.read("close the door", _ctx("living_room"), HOUSE, {}, LEX, referents={DOOR: "kitchen"})
    assert (q.target, q.destination) == ("kitchen", "door:kitchen")


# ---- whole runs in the sim ---------------------------------------------------------------------

def _handed(events: list[ev.Event]) -> list[str]:
    """The object of each sub-task in which a HandOver completed, in order."""
    current, out = "", []
    for e in events:
        if isinstance(e, ev.SubtaskEvent) and e.status == "started":
            current = e.obj
        if isinstance(e, ev.ActionEvent) and e.action == "HandOver" and e.status == "completed":
            out.append(current)
    return out


@pytest.mark.sim
def test_bring_me_a_coke_and_a_cup_brings_both_in_turn(robot, tmp_path) -> None:
    dones, events = run_scenario(robot, tmp_path, "ambiguous_two_things")
    assert [d.outcome for d in dones] == ["success"], dones
    said = [e.text for e in events if isinstance(e, ev.Reply)]
    assert "Two things: I will bring the coke first, then the cup." in said
    assert [e.query["Object"] for e in events if isinstance(e, ev.Understood)] == ["coke", "cup"]
    assert _handed(events) == ["coke", "cup"]


@pytest.mark.sim
def test_her_is_the_person_named_before(robot, tmp_path) -> None:
    dones, events = run_scenario(robot, tmp_path, "ambiguous_pronoun")
    assert [d.outcome for d in dones] == ["success", "success"], dones
    assert not any(isinstance(e, ev.Question) for e in events)
    last = [e for e in events if isinstance(e, ev.Understood)][-1]
    assert last.query["Person"] == "grandmother" and last.query["Object"] == "book"
    assert _handed(events) == ["cup", "book"]
    # she put the cup down beside her to take the book: on the living room floor, the house's again
    second = [e for e in events if isinstance(e, ev.ActionEvent) and e.action == "HandOver"
              and e.status == "completed"][-1]
    assert second.percepts["set_aside"] == ["cup"]
    cup = next(o for o in robot.world_facts().objects if o.id == "cup")
    assert cup.room == "living_room" and not cup.held


@pytest.mark.sim
def test_her_with_nobody_named_asks_who_and_brings_it_to_her(robot, tmp_path) -> None:
    dones, events = run_scenario(robot, tmp_path, "ambiguous_pronoun_unnamed")
    assert [d.outcome for d in dones] == ["success"], dones
    asked = [e.text for e in events if isinstance(e, ev.Question)]
    assert asked == ["Who is 'her'? Say a name, e.g. 'grandma'."]
    assert [e for e in events if isinstance(e, ev.Understood)][-1].query["Person"] == "grandmother"
    assert _handed(events) == ["book"]


@pytest.mark.sim
@pytest.mark.parametrize(("answers", "outcome"), [((), "aborted"), (("nobody", "no idea"), "refused")])
def test_her_unanswered_is_never_delivered_to_the_speaker(robot, tmp_path, answers, outcome) -> None:
    from engine.scenario import Answer, Say

    turns = [Say("Bring her the book"), *(Answer(a) for a in answers)]
    dones, events = run_scenario(robot, tmp_path, "ambiguous_pronoun_unnamed", turns)
    assert [d.outcome for d in dones] == [outcome]
    assert "\n" not in dones[0].reason and "her" in dones[0].reason
    if outcome == "refused":
        assert dones[0].reason == "Who is 'her'? Say a name, e.g. 'bring grandma the book'"
    assert not any(isinstance(e, ev.ActionEvent) for e in events)


@pytest.mark.sim
def test_close_the_door_in_the_living_room_asks_which_and_closes_that_one(robot, tmp_path) -> None:
    dones, events = run_scenario(robot, tmp_path, "ambiguous_door")
    assert [d.outcome for d in dones] == ["success"], dones
    asked = [e.text for e in events if isinstance(e, ev.Question)]
    assert asked == ["Which door: the bedroom door or the kitchen door?"]
    doors = {d.id: d.open for d in robot.world_facts().doors}
    assert doors == {"bedroom": True, "kitchen": False}


@pytest.mark.parametrize("verb", ["close", "shut", "open"])
@pytest.mark.parametrize("said", ["{v} the kitchen door and the bedroom door",
                                  "please {v} the kitchen and bedroom doors",
                                  "{v} the kitchen door, and the bedroom door too"])
def test_the_doors_of_two_rooms_are_two_commands_in_the_order_said(verb: str, said: str) -> None:
    c = conjunction(said.format(v=verb), LEX)
    assert c is not None and c.parts == (f"{verb} the kitchen door", f"{verb} the bedroom door")
    assert c.note() == f"Two things: I will {verb} the kitchen door first, then the bedroom door."


@pytest.mark.parametrize("said", ["close the door between the kitchen and the living room",
                                  "close the kitchen door", "open the door"])
def test_one_door_however_named_is_one_command(said: str) -> None:
    assert conjunction(said, LEX) is None


@pytest.mark.sim
def test_two_doors_are_closed_in_turn_and_a_door_opened_again_on_the_way_is_said(robot, tmp_path) -> None:
    dones, events = run_scenario(robot, tmp_path, "ambiguous_two_doors")
    assert [d.outcome for d in dones] == ["success"], dones
    targets = [e.query.get("Target") for e in events if isinstance(e, ev.Understood)]
    assert targets == ["kitchen", "bedroom"]
    doors = {d.id: d.open for d in robot.world_facts().doors}
    said = [e.text for e in events if isinstance(e, ev.Reply)]
    assert not doors["bedroom"]
    assert doors["kitchen"] == any("The kitchen door is open again" in t for t in said), said
