"""The engine's one world model (engine/world.py) and the world invariant (sim/invariants.py).

Unit tests over WorldFacts values, the invariant on a real sim (an object put in mid-air or
inside furniture breaks it), and one household session: what was handed to the mother stays
hers, a second request says where it is (headless, the same words the app shows), and the
context follows a guided speaker.
"""
from __future__ import annotations

import pytest

from engine import events as ev
from engine.robot import DoorFact, ObjectFact, WorldFacts
from engine.world import WorldModel, object_name

COKE = ObjectFact("coke_can", "coke", "can", "cylinder", "kitchen")
CUP = ObjectFact("cup", "cup", "cup", "cylinder", "kitchen")


def facts(*objects: ObjectFact, people=None) -> WorldFacts:
    door = DoorFact("kitchen", ("living_room", "kitchen"), True)
    return WorldFacts(("living_room", "kitchen"), objects, (door,),
                      people or {"mother": "living_room", "father": "kitchen"}, "kitchen")


def handed(event_obj: str, to: str) -> ev.ActionEvent:
    return ev.ActionEvent(3, "HandOver", "completed", percepts={"object": event_obj, "to": to})


def test_what_is_free_is_all_a_plan_sees():
    model = WorldModel()
    view = model.observe_facts(facts(COKE, CUP))
    assert [o.id for o in view.objects] == ["coke_can", "cup"]
    assert model.explain_missing("coke", "mother") == ""


def test_a_thing_given_stays_the_persons_and_a_second_request_says_where():
    model = WorldModel()
    model.observe_facts(facts(COKE, CUP))
    model.observe(handed("coke_can", "mother"), at="12:03", sim_time=40.0)
    given = ObjectFact("coke_can", "coke", "can", "cylinder", "living_room", owner="mother", with_person=True)
    view = model.observe_facts(facts(given, CUP))
    assert [o.id for o in view.objects] == ["cup"]  # never fetched again for anyone
    assert model.explain_missing("coke", "mother") == (
        "I gave you the only can of coke at 12:03; it is yours, in your hand. "
        "There is no other coke in the house.")
    other = model.explain_missing("coke", "father")
    assert other.startswith("The only can of coke is the mother's: I gave it to the mother at 12:03")
    assert "in the mother's hand" in other
    set_down = ObjectFact("coke_can", "coke", "can", "cylinder", "living_room", owner="mother")
    model.observe_facts(facts(set_down, CUP))
    assert "where you set it down, in the living room" in model.explain_missing("coke", "mother")
    assert model.explain_missing("cup", "mother") == ""  # a cup is free: nothing to explain


def test_thrown_away_is_rubbish_and_says_how_to_have_it_back():
    model = WorldModel()
    threw = ev.ActionEvent(4, "ThrowObject", "completed",
                           percepts={"object": "coke_can", "in": "wastebasket"})
    model.observe(threw, at="09:15", sim_time=1.0)
    binned = ObjectFact("coke_can", "coke", "can", "cylinder", "living_room", container="wastebasket")
    assert model.observe_facts(facts(binned)).objects == ()
    why = model.explain_missing("coke", "father")
    assert why.startswith("I threw the only can of coke away at 09:15; it is in the wastebasket")
    assert [b.how for b in model.belongings()] == ["thrown away"]


def test_sightings_age_and_reset_forgets_everything():
    model = WorldModel()
    model.observe(ev.ActionEvent(1, "FindLocationFromVision", "completed",
                                 percepts={"kind": "cup", "room": "kitchen"}), at="", sim_time=10.0)
    assert model.sightings_at(25.0) == {"cup": ("kitchen", 15.0)}
    model.observe(handed("coke_can", "mother"), at="12:00", sim_time=0)
    model.reset()
    assert model.sightings == {} and model.given == {} and model.facts is None


def test_object_names():
    assert object_name(COKE) == "can of coke" and object_name(CUP) == "cup"


# ---- the invariant, on the physics -----------------------------------------------------------


@pytest.mark.breaks_the_world
def test_the_invariant_sees_mid_air_and_inside_furniture(robot):
    from sim import invariants

    robot.load_world("default")
    sim = robot.sim
    assert robot._call(lambda: invariants.problems(sim)) == []
    robot._call(lambda: sim.teleport("cup", (6.5, 1.5, 0.6)))  # over the kitchen floor, in the air
    found = robot._call(lambda: invariants.problems(sim))
    assert len(found) == 1 and found[0].startswith("cup is in no place")
    robot._call(lambda: sim.teleport("cup", (8.7, 2.0, 0.4)))  # inside the kitchen counter
    assert robot._call(lambda: invariants.problems(sim))[0].startswith("cup is in no place")
    robot.load_world("default")


def test_a_household_session_keeps_what_was_given_and_follows_the_speaker(robot, tmp_path):
    """Headless, as the app: the mother gets the coke and the book; a second coke is refused
    with where hers is, and the can is still hers (the physics says so); the daughter guided
    to the kitchen is in the kitchen for her next command too."""
    from engine.scenario import Answer, ScriptedInteraction
    from engine.session import Session
    from engine.understand.query import Context

    interaction = ScriptedInteraction([Answer("yes"), Answer("yes")])  # the can; "ready?"
    session = Session(robot, cases_dir=tmp_path / "cases", interaction=interaction,
                      context=Context(user="mother", location="living_room", time="12:03"))
    seen: list[ev.Event] = []
    session.subscribe(seen.append)
    assert session.command("bring me a coke").outcome == "success"
    assert session.command("bring me the book").outcome == "success"
    again = session.command("bring me a coke")
    assert again.outcome == "refused"
    assert again.reason.startswith(
        "I gave you the only can of coke at 12:03; it is yours, where you set it down")
    truth = robot._call(lambda: (robot.sim.people.owned.get("coke_can"), robot.sim.people.handed.get("book")))
    assert truth == ("mother", "mother")
    session.set_context(user="daughter", location="bedroom")
    assert any(isinstance(e, ev.ContextChanged) and e.location == "bedroom" for e in seen)
    assert session.command("take me to the kitchen").outcome == "success"
    assert session.context.location == "kitchen"
    assert robot.world_facts().people["daughter"] == "kitchen"
