"""The house's vocabulary: what a world file declares (rooms, furniture, places, object kinds,
its synonyms) is read in commands said in that house, and only there."""
from __future__ import annotations

from pathlib import Path

import pytest

from engine.robot import WorldFacts
from engine.understand.command import understand
from engine.understand.house import house_lexicon, house_words
from engine.understand.lexicon import Lexicon
from engine.understand.query import Context
from sim import world as world_mod
from tests.test_worlds_cli import docs_example


def facts_of(world: world_mod.World) -> WorldFacts:
    return world_mod.facts(world)


@pytest.fixture(scope="module")
def flat(tmp_path_factory) -> WorldFacts:
    path = Path(tmp_path_factory.mktemp("house")) / "flat.yaml"
    path.write_text(docs_example(), encoding="utf-8")
    return facts_of(world_mod.load(str(path)))


def read(text: str, world: WorldFacts, user: str = "son"):
    return understand(text, Context(user=user), world=world)


@pytest.mark.parametrize("text, task, obj, target, destination", [
    ("bring me the remote", "Carrying", "remote", "", ""),
    ("bring me the book on the nightstand", "Carrying", "book", "bedroom", ""),
    ("bring me the remote from the coffee table", "Carrying", "remote", "living_room", ""),
    ("find the book on the nightstand", "Searching", "book", "bedroom", ""),
    # where it goes: the place is the destination, the room it stands in the Target
    ("put the book on the nightstand", "PuttingAway", "book", "bedroom", "nightstand"),
    ("put the cup on the kitchen table", "PuttingAway", "cup", "kitchen", "kitchen_table"),
    ("vacuum the hallway", "Vacuuming", "", "hallway", ""),
    ("close the bathroom door", "ClosingDoor", "door", "bathroom", "door:bathroom"),
])
def test_every_name_the_house_declares_is_understood(flat, text, task, obj, target, destination):
    q = read(text, flat)
    assert (q.task_category, q.obj, q.target, q.destination) == (task, obj, target, destination)


@pytest.mark.parametrize("text, target, destination", [
    ("close the loo door", "bathroom", "door:bathroom"),
    ("vacuum the loo", "bathroom", ""),
    ("bring me the book from the bedside table", "bedroom", ""),
    ("put the book on the telly stand", "living_room", "tv_stand"),
])
def test_the_world_files_own_synonyms_are_understood(flat, text, target, destination):
    q = read(text, flat)
    assert (q.target, q.destination) == (target, destination)


def test_a_house_word_is_not_a_word_in_another_house(flat):
    default = facts_of(world_mod.load("default"))
    assert read("vacuum the loo", flat).target == "bathroom"
    assert read("vacuum the loo", default).target != "bathroom"
    assert read("put the book on the nightstand", default).destination != "nightstand"


def test_the_house_reading_wins_over_the_shipped_one(flat):
    """The shipped lexicon reads "coffee table" as any table; in a house with one, it is that piece."""
    assert Lexicon.load().lookup("coffee table", ("places",)) == "table"
    assert house_lexicon(Lexicon.load(), flat).lookup("coffee table", ("places",)) == "coffee_table"


def test_a_misspelt_house_word_is_corrected_to_it(flat):
    q = read("find the book on the nightstnd", flat)
    assert q.target == "bedroom" and any("nightstand" in n for n in q.notes)


def test_the_house_lexicon_is_built_once_per_house(flat):
    base = Lexicon.load()
    assert house_lexicon(base, flat) is house_lexicon(base, flat)
    assert house_lexicon(base, None) is base


def test_house_words_list_rooms_furniture_places_kinds_and_synonyms(flat):
    words = {(s, n): p for s, n, p in house_words(flat)}
    assert words["rooms", "hallway"] == ("hallway",)
    assert words["places", "coffee_table"] == ("coffee table",)  # "table": another piece ends so
    assert words["objects", "remote"] == ("remote",)
    assert words["rooms", "bathroom"] == ("bathroom", "loo")
    assert "bedside table" in words["places", "nightstand"]


def test_a_new_object_kind_of_the_house_is_a_word(flat, tmp_path):
    text = docs_example().replace("kind: remote,", "kind: tv_remote,")
    path = tmp_path / "flat2.yaml"
    path.write_text(text, encoding="utf-8")
    house = facts_of(world_mod.load(str(path)))
    assert read("bring me the tv remote", house).obj == "tv_remote"


@pytest.mark.sim
def test_a_word_only_this_house_has_is_understood_and_done_in_the_sim(tmp_path, capsys):
    """The docs' flat, from a scenario's `world:` path relative to it: "the counter" is no word of
    the shipped lexicon, only of this house; the son is handed the can (the sim's percepts say)."""
    import json

    from idro_tui.cli import main

    (tmp_path / "houses").mkdir()
    (tmp_path / "houses" / "flat.yaml").write_text(docs_example(), encoding="utf-8")
    scenario = tmp_path / "coke.yaml"
    scenario.write_text('user: son\ncontext: {location: living_room, time: "20:00"}\n'
                        "world: houses/flat.yaml\nturns:\n  - say: bring me the coke from the counter\n",
                        encoding="utf-8")
    assert Lexicon.load().lookup("counter", ("places", "rooms", "objects")) is None
    code = main(["run", str(scenario), "--json", "--cases", str(tmp_path / "cases")])
    events = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    understood = next(e for e in events if e["event"] == "understood")
    assert understood["query"]["Target"] == "kitchen"
    handed = [e["percepts"] for e in events if e["event"] == "action" and e["action"] == "HandOver"
              and e["status"] == "completed"]
    assert handed and handed[-1]["object"] == "coke_can" and handed[-1]["to"] == "son"
    assert code == 0 and events[-1] == {"event": "done", "outcome": "success", "reason": ""}


def test_a_pieces_last_word_names_it_when_no_other_piece_ends_so():
    default = facts_of(world_mod.load("default"))
    assert read("bring me the water from the counter", default).target == "kitchen"  # kitchen_counter
    lex = house_lexicon(Lexicon.load(), default)
    assert lex.lookup("table", ("places",)) == "table"  # kitchen_table and coffee_table: either
    flat_place = facts_of(world_mod.load({"base": "default", "places": [
        {"id": "bin_kitchen", "kind": "wastebasket", "room": "kitchen", "position": [7.5, 0.4]}]}))
    assert house_lexicon(Lexicon.load(), flat_place).lookup("kitchen", ("places",)) is None  # a room word


def test_a_door_tasks_furniture_is_not_read_as_its_rooms_door():
    """"Open the fridge" must not open the kitchen's door: a wrong action is worse than a refusal."""
    default = facts_of(world_mod.load("default"))
    q = read("open the fridge", default)
    assert q.target != "kitchen" and q.destination != "door:kitchen"


def test_a_door_is_named_by_its_own_id_when_that_is_no_room():
    """'the pantry door', 'the back door': a house's door ids are words for those doors; a door
    named after its room still reads through the room."""
    from engine.robot import DoorFact, ObjectFact, WorldFacts
    from engine.understand.command import understand
    from engine.understand.house import house_lexicon
    from engine.understand.lexicon import Lexicon
    from engine.understand.query import Context
    from engine.understand.referents import resolve

    cup = ObjectFact("cup", "cup", "cup", "cylinder", "kitchen")
    doors = (DoorFact("kitchen", ("hallway", "kitchen"), True),
             DoorFact("pantry", ("kitchen", "larder"), True),
             DoorFact("back_door", ("hallway", "kitchen"), False))
    world = WorldFacts(("hallway", "kitchen", "larder"), (cup,), doors, {"father": "hallway"}, "hallway")
    lex = house_lexicon(Lexicon.load(), world)
    said = {}
    for text in ("close the pantry door", "open the back door", "close the kitchen door"):
        read = understand(text, Context(user="father", location="hallway"), lex, world=world)
        q = resolve(read, world, lex, {})
        said[text] = (q.task_category, q.destination)
    assert said == {"close the pantry door": ("ClosingDoor", "door:pantry"),
                    "open the back door": ("OpeningDoor", "door:back_door"),
                    "close the kitchen door": ("ClosingDoor", "door:kitchen")}
