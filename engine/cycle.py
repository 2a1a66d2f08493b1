"""The CBR cycle in one screen (the paper's Fig. 3): the spine every front end calls.

    propose  text + context + world -> Query (understand, target from the world; "the door"
             and "her" from the house and the conversation) -> cases of the command's task
             category, nearest first (retrieve); or teach, or not understood
    reuse    the case with the query's roles bound in (engine/reuse/roles.py) -> a working plan
             and the cognitive models' first decisions (CLIPS)
    execute  the Robot Task Manager runs the plan on the robot (engine/execute/manager.py)
    retain   the performed case, stored when no case of its task holds its plan, under an id
             its roles give it (engine/retain/novelty.py, ids.py)

The session, `idro retrieve` and the planning benchmark all call these, so the same command
in the same context gives the same query, distance and explanation everywhere.
"""
from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, replace
from pathlib import Path

from engine.casebase.store import StoredMeanwhile
from engine.clock import now_iso
from engine.decisions import Adaptation, Decision, Refuse
from engine.errors import IdroError, StorageError
from engine.execute.manager import RunResult, TaskManager
from engine.retain import ids
from engine.retain.novelty import (
    Novelty,
    novelty,
    open_roles_filled,
    performed_case,
    record_use,
    retain,
)
from engine.retain.teach import TEACH_THRESHOLD
from engine.retrieve.features import FeatureModel, Match
from engine.reuse.plan import Plan
from engine.reuse.roles import SPEAKER, Binding, bind, where_it_is
from engine.robot import WorldFacts
from engine.rtdl.model import Case, Use
from engine.seams import CaseStore, Models, Retrieval
from engine.target import Target
from engine.understand.command import UnclearTask, understand
from engine.understand.kinship import Household
from engine.understand.lexicon import Lexicon
from engine.understand.query import Context, Query
from engine.understand.referents import resolve, who_refusal

Sightings = Mapping[str, tuple[str, float]]  # object kind -> (room, seconds since vision saw it)
SAME_TASK = ("TaskCategory",)  # a case of another task category is never reused


@dataclass(frozen=True)
class Proposal:
    text: str
    query: Query | None
    matches: tuple[Match, ...] = ()  # of the command's task category, nearest first
    passed_over: Match | None = None  # a nearer case of another category, not reused
    problem: str = ""  # why the text was not understood ("" when it was)
    teach: bool = False  # no case of this task is close enough: offer to learn it
    partial: Query | None = None  # no task named, but what to act on is: ask what to do with it
    verb: str = ""  # the unknown word that may have named the task

    @property
    def best(self) -> Match | None:
        return self.matches[0] if self.matches else None


def read(text: str, context: Context, world: WorldFacts, sightings: Sightings, lexicon: Lexicon,
         previous: str = "", referents: Mapping[str, str] | None = None,
         household: Household | None = None) -> Query:
    """Understand the command, then fill the Target from the world model (Fig. 4: Kitchen).
    `previous` is the object of the last command: "now bring it to me" after "find the cup";
    `referents` what the conversation settled (engine/understand/referents.py): "her" -> the
    person named before, "door" -> the door the user chose."""
    query = understand(text, context, lexicon, world=world, household=household)
    deictic = next((n for n in query.notes if n.startswith("no object named")), None)
    if not query.obj and deictic and previous:
        notes = tuple(n for n in query.notes if n is not deictic)
        said = f"'it' read as the {previous} of the last command"
        query = replace(query, obj=previous, notes=(*notes, said))
    query = resolve(query, world, lexicon, referents)  # "her", "the door"
    if lexicon.has_trait(query.task_category, "searches") and not query.obj and query.person:
        query = replace(query, obj=query.person)  # "where's dad?": the person is what is searched for
    spec = lexicon.tasks.get(query.task_category)
    if spec is not None and spec.default_target == "location" and not query.target and \
            context.location in world.rooms:  # "could you vacuum in here?"
        return replace(query, target=context.location,
                       notes=(*query.notes, f"no room named: the {context.location.replace('_', ' ')}, "
                                            "where the speaker is"))
    if query.target or not query.obj or (spec is not None and spec.target != "source"):
        return query  # a put-away's Target is where the object goes, not where it is
    remembered = sightings.get(query.obj)
    room = remembered[0] if remembered else where_it_is(query.obj, query.state, world)
    if not room and lexicon.has_trait(query.task_category, "searches") and query.obj in world.people:
        room = world.people[query.obj]
    return replace(query, target=room) if room else query


def propose(text: str, context: Context, world: WorldFacts, sightings: Sightings, *,
            lexicon: Lexicon, retriever: Retrieval, k: int = 3, previous: str = "",
            referents: Mapping[str, str] | None = None, household: Household | None = None) -> Proposal:
    try:
        query = read(text, context, world, sightings, lexicon, previous, referents, household)
    except UnclearTask as exc:
        return Proposal(text, None, problem=str(exc), partial=exc.partial, verb=exc.verb)
    except IdroError as exc:
        return Proposal(text, None, problem=str(exc))
    features = query.features()
    matches = tuple(retriever.retrieve(features, k=k, same=SAME_TASK))
    nearest = retriever.retrieve(features, k=1)
    passed = None
    if nearest and (not matches or nearest[0].distance < matches[0].distance) \
            and (not matches or nearest[0].case_id != matches[0].case_id):
        passed = nearest[0]
    # The nearest case of the command's own task is reused however far its context is (role
    # binding adapts it); the robot asks to be taught only a task it has no case of.
    return Proposal(text, query, matches, passed, teach=not matches)


def far(match: Match) -> bool:
    """Farther than rules/teach.yaml `threshold`: reused, but said to be a long way from the command."""
    return match.distance > TEACH_THRESHOLD


@dataclass(frozen=True)
class Reuse:
    case: Case  # the case with the query's roles bound in
    plan: Plan
    start: tuple[Decision, ...]  # the role bindings, then the cognitive models' first decisions
    bindings: tuple[Binding, ...]


def reuse(case: Case, query: Query, world: WorldFacts, *, models: Models, cases: Mapping[str, Case],
          household: Iterable[str], sightings: Sightings | None = None, bind_roles: bool = True) -> Reuse:
    bound, bindings = bind(case, query, world, household) if bind_roles else (case, [])
    start: list[Decision] = [
        Adaptation("task", f"rebind-{b.role}", "rebind", b.change, b.why,
                   {"role": b.role, "from": b.old, "to": b.new}) for b in bindings]
    household = set(household)
    absent = _missing(bound, query, world, household)
    if absent:  # before anything the models decide: nothing is done
        start.append(Refuse("needs", absent[0], absent[1]))
    plan = Plan.from_case(bound, cases)  # read only: no copy of the case base per command
    start += models.start(query, bound, world, memory=sightings or {})
    return Reuse(bound, plan, tuple(start), tuple(bindings))


def execute(manager: TaskManager, reused: Reuse, query: Query) -> RunResult:
    """The Robot Task Manager runs the plan (returns its RunResult)."""
    return manager.run(reused.plan, query, list(reused.start))


def keep(reused: Reuse, plan: Plan, query: Query, adaptations: Iterable[Adaptation], *,
         casebase: CaseStore, retriever: Retrieval, feature_model: FeatureModel, household: Iterable[str],
         verbs: Mapping[str, str], asked: int = 0, repairs: int = 0) -> tuple[Case, Novelty, Path | None]:
    """Retain: the plan as performed, when no case of its task holds the same roles and steps,
    is stored under an id its roles give it (engine/retain/ids.py); the same plan updates the
    case that holds it, its use recorded in the provenance (the paper's Task Case Update).
    Returns the case kept or updated, its novelty and its file. `asked` and `repairs` are
    no longer part of the verdict: a difference a question or a repair made is a new case."""
    household = tuple(household)
    records = [(a.model, a.rule, a.change) for a in adaptations]
    done = replace(query, obj=plan.obj or query.obj, state=plan.state, container=plan.container)
    performed = performed_case(reused.case, plan.to_subtasks(), done, records, "performed")
    nov = novelty(performed, retriever, casebase.cases, feature_model, household, reused=reused.case.id)
    speaker = query.context.user
    if nov.novel:
        cases = casebase.cases
        base = ids.readable_id(performed, speaker, household, Lexicon.load().data, verbs)
        performed = replace(performed, id=ids.unique_id(
            performed, base, lambda cid: casebase.new_id(cid) != cid, cases.get, speaker, household))
        try:
            path = retain(casebase, retriever, performed, nov)
        except StoredMeanwhile as same:  # another run stored this very case: update it instead
            nov = replace(nov, novel=False, nearest=same.case_id,
                          reason=f"the same case as {same.case_id}, which another run stored meanwhile")
        except StorageError as exc:
            return performed, replace(nov, reason=f"not stored: {exc}"), None
        else:  # the id may have been taken meanwhile: the case base chose the next one
            return (replace(performed, id=path.stem) if path is not None else performed), nov, path
    c = query.context
    use = Use(when=now_iso(), user=c.user, location=c.location,
              time=c.time, outcome="success", command=query.text[:120])
    updated = record_use(open_roles_filled(casebase.get(nov.nearest), performed), use)
    try:
        return updated, nov, casebase.update(updated)
    except StorageError as exc:
        return updated, replace(nov, reason=f"not stored: {exc}"), None


def _missing(case: Case, query: Query, world: WorldFacts, household: set[str]) -> tuple[str, str] | None:
    """(rule, reason) when the task cannot start because what it needs is not in the house: the
    object, the room, the door, or a person it must reach. None when everything is there."""
    if query.pronoun and not query.person:  # nobody said who: never the speaker by default
        return ("refuse-pronoun-without-person", who_refusal(query, Lexicon.load()))
    if query.at_person:  # "push my brother off the chair", "throw the can at my son"
        ap = query.at_person
        who = "you" if ap == query.context.user else \
            f"the {ap.replace('_', ' ')}" if ap in household else "them"
        return ("refuse-a-task-done-to-a-person",
                f"I will not do that to {who}: I never push or pull a person, nor throw anything at anyone")
    if query.person and query.person not in household:
        return ("refuse-person-not-in-the-household",
                f"I know no {query.person.replace('_', ' ')} in this household "
                f"({', '.join(sorted(household))})")
    kinds = world.kinds
    acted_on = {st.target for st in case.subtasks} - {case.obj}  # "water the plants": a place
    if query.obj and query.obj not in ("door", *kinds, *household, *acted_on):
        known = ", ".join(sorted(kinds))
        return ("refuse-object-not-in-the-house",
                f"I know of no {query.obj.replace('_', ' ')} in the house (I know of: {known})")
    lexicon = Lexicon.load()
    closed = lexicon.words_of("closed_furniture")
    doors_task = query.task_category in lexicon.door_tasks()
    for place in (query.destination, query.target if doors_task else ""):
        if place and place not in world.rooms and set(place.split("_")) & closed:
            return ("refuse-furniture-closed-to-me",
                    f"I cannot open the {place.replace('_', ' ')}: I open only the house's doors, "
                    "and I put things on furniture, never inside it")
    door_ids = {d.id for d in world.doors}
    destination = Target.parse(query.destination)
    for room in (query.target, destination.name):
        if room and room not in world.rooms and room not in world.furniture and room not in world.places \
                and room not in door_ids \
                and (_is_room_word(room) or not _is_place_word(room)):
            return ("refuse-room-not-in-the-house",
                    f"this house has no {room.replace('_', ' ')} (its rooms: {', '.join(world.rooms)})")
    if destination.is_door and destination.name:
        room = destination.room
        if room in world.rooms and not any(room in d.rooms for d in world.doors):
            return ("refuse-door-not-in-the-house", f"the {room.replace('_', ' ')} has no door")
    wanted = {st.target for st in case.subtasks if st.target and st.target != SPEAKER}
    speaker = query.context.user
    if any(st.target == SPEAKER for st in case.subtasks) and speaker not in world.people:
        return ("refuse-person-not-in-the-house",
                f"the {speaker} is not in the house, so I cannot reach you; say which room you are in")
    for person in sorted(wanted & household):
        if person not in world.people and person != speaker:
            return ("refuse-person-not-in-the-house",
                    f"the {person} is not in the house, so I cannot reach them")
    return None


def _is_place_word(value: str) -> bool:
    """A place or furniture the lexicon knows (the sofa, the table), or "door", "user"."""
    return Target.parse(value).kind in ("door", "user") or value in Lexicon.load().canonicals("places")


def _is_room_word(value: str) -> bool:
    """A room the lexicon knows (rules/lexicon.yaml `rooms`), whether or not this house has it."""
    return value in Lexicon.load().canonicals("rooms")

