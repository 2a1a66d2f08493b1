"""Reuse by role binding (engine/reuse/roles.py): the query's roles replace the case's everywhere.

A grid over the shipped cases rather than single sentences: for every shipped case and every
fitting value of each role in the default world, the bound case names the new value wherever
the old one stood and the old one nowhere.
"""
from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from engine.casebase.store import CaseBase
from engine.reuse.plan import Plan
from engine.reuse.roles import SPEAKER, bind, case_roles
from engine.robot import ObjectFact
from engine.rtdl.model import Case
from engine.understand.query import Context, Query
from tests.test_adapt import default_world, door_case

REPO = Path(__file__).resolve().parent.parent
HOUSEHOLD = ("father", "mother", "son", "daughter", "grandmother", "guest")
OBJECTS = (ObjectFact("coke_can", "coke", "can", "cylinder", "kitchen", 0.35),
           ObjectFact("cup", "cup", "cup", "cylinder", "kitchen", 0.2),
           ObjectFact("water_bottle", "water", "bottle", "cylinder", "kitchen", 0.5),
           ObjectFact("book", "book", "box", "box", "living_room", 0.4),
           ObjectFact("chair", "chair", "box", "box", "living_room", 3.0))
WORLD = default_world(*OBJECTS)
SHIPPED = {c.id: c for c in CaseBase(REPO / "cases").cases.values()}


def _values(case: Case) -> list[str]:
    out = [case.obj, case.description]
    for st in case.subtasks:
        out += [st.target, st.obj, *(a.value for a in st.actions)]
    return out


def _query(case: Case, **kw: str) -> Query:
    context = Context(kw.pop("user", "son"), kw.pop("location", "bedroom"), "14:00")
    return Query(kw.pop("text", "a command"), case.task_category, context=context, **kw)


OBJECT_CASES = sorted(cid for cid, c in SHIPPED.items() if c.obj and c.task_category != "OpeningDoor"
                      and c.task_category != "ClosingDoor")


@pytest.mark.parametrize("case_id", OBJECT_CASES)
@pytest.mark.parametrize("kind", ["coke", "cup", "water", "book", "chair"])
def test_the_object_is_rebound_in_every_subtask_target_and_action_value(case_id: str, kind: str) -> None:
    case = SHIPPED[case_id]
    if kind == case.obj:
        pytest.skip("same object")
    room = next(o.room for o in OBJECTS if o.kind == kind)
    bound, bindings = bind(case, _query(case, obj=kind, target=room), WORLD, HOUSEHOLD)
    assert bound.obj == kind
    assert case.obj not in [v for v in _values(bound)[2:] if " " not in v]  # tokens, not prose
    assert "object" in {b.role for b in bindings}
    world_state = next(o.state for o in OBJECTS if o.kind == kind)
    assert bound.object_state == world_state  # the case's state belonged to its object
    plan = Plan.from_case(bound)
    assert all(st.obj in ("", kind) for st in plan.subtasks)


def test_water_case_reused_for_coke_drives_to_the_coke() -> None:
    case = SHIPPED["bring-bottle-of-water"]
    bound, _ = bind(case, _query(case, obj="coke", target="kitchen"), WORLD, HOUSEHOLD)
    move = next(st for st in bound.subtasks if st.name == "Move_to_location")
    assert move.target == "coke" and [a.value for a in move.actions][:2] == ["coke", "coke"]
    assert (bound.object_state, bound.container) == ("can", "can")


@pytest.mark.parametrize("old,new", [("bedroom", "kitchen"), ("kitchen", "bedroom")])
def test_a_door_case_is_rebound_to_the_commanded_door(old: str, new: str) -> None:
    case = door_case(old)
    bound, bindings = bind(case, _query(case, obj="door", target=new), WORLD, HOUSEHOLD)
    assert [b.role for b in bindings] == ["place"]
    assert [st.target for st in bound.subtasks] == [f"door:{new}"] * 2
    assert bound.subtasks[1].actions[1].value == "close"  # not a place: untouched
    assert bound.feature("Target") == new


def test_the_same_place_is_not_rebound() -> None:
    case = door_case("bedroom")
    _, bindings = bind(case, _query(case, obj="door", target="bedroom"), WORLD, HOUSEHOLD)
    assert bindings == []


@pytest.mark.parametrize("speaker", HOUSEHOLD)
def test_guide_me_guides_the_speaker_not_the_person_of_the_case(speaker: str) -> None:
    case = SHIPPED["guide-guest-to-kitchen"]
    bound, bindings = bind(case, _query(case, user=speaker, target="kitchen"), WORLD, HOUSEHOLD)
    assert case_roles(bound, HOUSEHOLD)["person"] == SPEAKER
    assert "guest" not in [st.target for st in bound.subtasks]
    assert any(b.role == "person" and b.new == SPEAKER for b in bindings)


def test_guide_the_named_person_rebinds_to_them_and_the_prose_follows_the_place() -> None:
    case = SHIPPED["guide-daughter-to-kitchen"]
    bound, _ = bind(case, _query(case, user="father", person="guest", target="living_room"),
                    WORLD, HOUSEHOLD)
    targets = [st.target for st in bound.subtasks]
    assert "daughter" not in targets and "guest" in targets and "living_room" in targets
    prompts = [a.value for st in bound.subtasks for a in st.actions if " " in a.value]
    assert any("living room" in p for p in prompts) and not any("kitchen" in p for p in prompts)


def test_bring_it_to_someone_else_rebinds_the_recipient() -> None:
    case = SHIPPED["bring-cup-to-son"]
    bound, bindings = bind(case, _query(case, user="father", obj="cup", person="grandmother",
                                        target="kitchen"), WORLD, HOUSEHOLD)
    assert any(b.role == "person" and b.new == "grandmother" for b in bindings)
    hand = next(st for st in bound.subtasks if st.name == "Handover_object")
    assert hand.target == "grandmother"


def test_a_put_away_looks_for_the_thing_where_the_world_model_has_it():
    """'put the remote away': the Target names where a put-away ends, so its search is bound to
    the room the world model has the thing in, not the case's own room (found by the held-out
    flat of bench/houses/set_a, where the case's bedroom and then the bathroom were searched)."""
    from engine.reuse.roles import query_roles
    from engine.robot import WorldFacts
    from engine.rtdl.io import parse_case

    case = parse_case(Path(__file__).resolve().parent.parent / "cases" / "put-water-bottle-away.xml")
    world = WorldFacts(("bedroom", "living_room"),
                       (ObjectFact("remote", "remote", "box", "box", "living_room"),), (),
                       {"father": "bedroom"}, "bedroom")
    query = Query("put the remote away", "PuttingAway", obj="remote", state="box",
                  context=Context(user="father", location="bedroom"))
    assert query_roles(query, case, world)["place"] == "living_room"


@pytest.mark.parametrize("old", ["bedroom", "kitchen"])
@pytest.mark.parametrize(("room", "door"), [("living_room", "pantry"), ("kitchen", "back_door"),
                                            ("bedroom", "wardrobe")])
def test_a_door_the_house_names_by_its_own_id_is_the_door_acted_on(old: str, room: str, door: str) -> None:
    """ "close the pantry door" (the pantry door between the kitchen and the living room): the
    Target room rebinding must not make the living room's door of the case's door."""
    case = door_case(old)
    query = _query(case, obj="door", target=room, destination=f"door:{door}")
    bound, bindings = bind(case, query, WORLD, HOUSEHOLD)
    assert [st.target for st in bound.subtasks] == [f"door:{door}"] * 2
    assert bindings[-1].role == "door"


@pytest.mark.parametrize("room", ["kitchen", "bedroom", "living_room"])
@pytest.mark.parametrize("place", ["shelf", "table"])
def test_a_kept_case_whose_target_is_the_place_it_puts_on_keeps_that_place(room: str, place: str) -> None:
    """A put-away kept with its Target at the shelf it puts on (as cases kept before the Target
    was the shelf's room read): a command in another room rebinds no room onto the shelf (it put
    the water bottle back in the kitchen and said it was done)."""
    case = SHIPPED["put-book-on-shelf"]
    kept = Case(case.id + "-kept", case.task_category, case.obj, case.object_state, case.container,
                tuple(replace(f, value=place) if f.name == "Target" else f for f in case.context),
                tuple(replace(st, target=place if st.target == "shelf" else st.target)
                      for st in case.subtasks))
    assert case_roles(kept, HOUSEHOLD)["place"] == ""
    bound, _ = bind(kept, _query(kept, obj="book", target=room, location=room), WORLD, HOUSEHOLD)
    assert [st.target for st in bound.subtasks if st.name == "Place_object"] == [place]
