"""Reuse by role binding: a case's concrete values are roles that the query rebinds everywhere.

A case written for "bring the son a bottle of water from the kitchen" names the water, its
bottle, the kitchen and the son in its sub-tasks' objects and targets, its action values and
its prose. Reusing it for "bring me a coke" rebinds each role to the query's value wherever it
occurs, by one mechanism for every task category:

- object       CHANDLINGOBJECT, SHOBJECT, STARGET and VALUEs naming it ("water" -> "coke")
- state        COBJECTSTATE and the CONTAINER that was the state ("bottle" -> "can")
- place        the Target room and its door ("kitchen", "door:kitchen" -> "bedroom", "door:bedroom")
- destination  where the object goes (the Place_object / Throw_object target: "shelf" -> "table")
- person       who is guided or found, or who receives the object ("daughter" -> "user")

The cognitive models (CLIPS) then make the structural and parameter decisions on the bound case.
"""
from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, replace

from engine.reuse.things import things
from engine.robot import WorldFacts
from engine.rtdl.model import Case, ContextFeature, SubTask
from engine.target import SPEAKER, Target  # SPEAKER: the STARGET/VALUE "user"
from engine.understand.lexicon import Lexicon
from engine.understand.query import Query

_DESTINATION_SUBTASKS = ("Place_object", "Throw_object")
_PERSON_SUBTASKS = ("Find_object", "Move_to_location", "Handover_object", "Get_command")


@dataclass(frozen=True)
class Binding:
    role: str  # object | state | place | destination | person | door
    old: str
    new: str
    why: str

    @property
    def change(self) -> str:
        return f"{self.role} {self.old or '-'} -> {self.new or '-'}"


def case_roles(case: Case, people: Iterable[str]) -> dict[str, str]:
    """The concrete values a case was written for, by role ("" when the case has none)."""
    people = set(people)
    destination = next((st.target for st in reversed(case.subtasks)
                        if st.name in _DESTINATION_SUBTASKS and st.target), "")
    person = next((st.target for st in case.subtasks
                   if st.name in _PERSON_SUBTASKS and st.target in people), "")
    if not person and any(st.target == SPEAKER for st in case.subtasks):
        person = SPEAKER
    place = case.feature("Target") or ""
    if place and place == destination:  # a case kept with its Target at the shelf it puts on:
        place = ""  # the shelf is its destination, no room to rebind
    return {"object": case.obj, "state": case.object_state, "place": place,
            "destination": destination, "person": person}


def query_roles(query: Query, case: Case, world: WorldFacts) -> dict[str, str]:
    """What the command asks for in each role, resolved against the world model."""
    obj, person = query.obj, query.person
    if obj and obj != case.obj and any(st.target == obj for st in case.subtasks):
        obj = ""  # "water the plants": the plant is where the case acts, not what it handles
    lex = Lexicon.load()
    if lex.has_trait(query.task_category, "searches") and person and obj in ("", person):
        obj, person = person, ""  # "find dad": the person is what is searched for, told the speaker
    state = query.state
    if obj and obj != case.obj and not state:
        # the case's state belonged to its object; the world tells the state of this one
        states = {o.state for o in things(world).of((obj,))}
        state = states.pop() if len(states) == 1 else ""
    speaker = query.context.user
    if person == speaker:
        person = SPEAKER
    if not person and any(lex.has_trait(query.task_category, t) for t in ("delivers", "leads")):
        person = SPEAKER  # "guide me to the kitchen", "I'd like a coke": the speaker
    # a room is where the object goes only for a task whose place is its destination ("put the
    # cup away in the kitchen": onto a top there); elsewhere a room is the Target ("throw the
    # can in the kitchen" still throws it into the wastebasket)
    spec = lex.tasks.get(query.task_category)
    rooms_go = spec is not None and spec.target == "destination" and not spec.destination_template
    destination = query.destination if query.destination and not Target.parse(query.destination).is_door \
        and (rooms_go or query.destination not in world.rooms) else ""
    place = query.target if query.target in world.rooms else ""  # a room; a table is a destination
    if rooms_go:  # the Target says where it goes: the case acts first where the thing is
        place = where_it_is(obj or case.obj, state, world) or place
    return {"object": obj, "state": state if (obj or state) else "", "place": place,
            "destination": destination, "person": person}


def where_it_is(kind: str, state: str, world: WorldFacts) -> str:
    """The room the world model has a free thing of `kind` in (of several rooms, the first by
    name, as the cycle's Target does); "" when it knows none."""
    rooms = sorted({o.room for o in things(world).of((kind,)) if not o.held
                    and (not state or o.state == state)} - {""})
    return rooms[0] if rooms else ""


def bind(case: Case, query: Query, world: WorldFacts, household: Iterable[str]) -> tuple[Case, list[Binding]]:
    """The case with the query's roles in place of its own, and each rebinding made."""
    people = set(household) | set(world.people)
    have = case_roles(case, people)
    want = query_roles(query, case, world)
    bindings: list[Binding] = []
    for role in ("object", "state", "place", "destination", "person"):
        old, new = have[role], want[role]
        if not new or new == old:
            continue
        if role == "state" and not (old or have["object"]):
            continue  # a case with no object (vacuuming) has no state to change
        if role == "person" and not old:
            continue  # the case has no person role to rebind
        if role == "destination" and not old:
            continue
        bindings.append(Binding(role, old, new, _why(role, old, new, case)))
    bound = case
    for b in bindings:
        bound = rebind_case(bound, b)
    door = query.destination if _a_door(query.destination) else ""
    doors = {st.target for st in bound.subtasks if _a_door(st.target)}
    if door and len(doors) == 1 and door not in doors:
        # "close the pantry door": a door the house names by its own id, not by a room the
        # Target rebinding made of the case's door
        b = Binding("door", doors.pop(), door, _why("door", "", door, case))
        bindings.append(b)
        bound = rebind_case(bound, b)
    return bound, bindings


def _a_door(wire: str) -> bool:
    """A target naming one door ("door:kitchen"), not some door ("door")."""
    target = Target.parse(wire)
    return target.is_door and bool(target.name)


def rebind_case(case: Case, b: Binding) -> Case:
    names = {"state": {}, "door": {b.old: b.new}}.get(b.role, token_map(b.old, b.new))
    subtasks = tuple(_rebind_subtask(st, names) for st in case.subtasks)
    described = rebind_value(case.description, token_map(b.old, b.new), prose=True)
    changes: dict[str, object] = {"subtasks": subtasks, "description": described}
    if b.role == "object":
        changes["obj"] = b.new
    elif b.role == "state":
        changes["object_state"] = b.new
        if case.container == b.old:
            changes["container"] = b.new
    elif b.role == "place":
        changes["context"] = tuple(ContextFeature(f.name, f.type, b.new) if f.name.lower() == "target" else f
                                   for f in case.context)
    return replace(case, **changes)


def _rebind_subtask(st: SubTask, names: Mapping[str, str]) -> SubTask:
    """The sub-task with `names` bound into its target, object and action values; the same
    (frozen) value where nothing names a role: a case's sub-tasks are copied only where they change."""
    actions = tuple(a if (value := rebind_value(a.value, names)) == a.value else replace(a, value=value)
                    for a in st.actions)
    target, obj = names.get(st.target, st.target), names.get(st.obj, st.obj)
    same = all(x is y for x, y in zip(actions, st.actions, strict=True))
    if same and target == st.target and obj == st.obj:
        return st
    return replace(st, target=target, obj=obj, actions=actions)


def token_map(old: str, new: str) -> dict[str, str]:
    """A value and the door form of it: "kitchen" -> "bedroom", "door:kitchen" -> "door:bedroom"."""
    if not old:
        return {}
    return {old: new, str(Target.door(old)): str(Target.door(new))}


def rebind_value(value: str, names: Mapping[str, str], *, prose: bool = False) -> str:
    """A token is replaced whole; prose ("please follow me to the kitchen") word by word."""
    if not value or not names:
        return value
    if value in names:
        return names[value]
    if not prose and " " not in value:
        return value
    for old, new in names.items():
        if ":" in old:
            continue
        said_old, said_new = old.replace("_", " "), _said(new)
        value = re.sub(rf"\b{re.escape(said_old)}\b", said_new, value)
    return value


def _said(value: str) -> str:
    return "you" if value == SPEAKER else value.replace("_", " ")



def _why(role: str, old: str, new: str, case: Case) -> str:
    def shown(value: str) -> str:
        return "the speaker" if value == SPEAKER else value

    return f"the command's {role} is {shown(new)}; case {case.id} was written for {shown(old)}"
