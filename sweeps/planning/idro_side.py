"""IDRO's side of the study: a 1k-case base, the planner under test, and its plan in normal form.

The planner under test is engine.preview.Previewer (the run's own spine, engine/cycle.py);
LocalPlanner does the same road without the cognitive models: understand -> retrieve (k-NN
over the case base) -> adapt the object to the one the world model knows -> route through the
rooms (engine/reuse/routes.py).
"""
from __future__ import annotations

import random
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import yaml

from engine.reuse.routes import room_graph
from engine.robot import ObjectFact, WorldFacts
from engine.rtdl.model import AtomicAction, Case, ContextFeature, Provenance, Recovery, SubTask
from engine.understand.query import Context, Query
from sweeps.planning.houses import USER
from sweeps.planning.validate import Step

SKELETON = Path(__file__).with_name("bring_skeleton.yaml")


def make_cases(n: int = 1000, seed: int = 0) -> list[Case]:
    """`n` bring cases: the Fig. 2 skeleton with varied object, state and context (seeded)."""
    data = yaml.safe_load(SKELETON.read_text())
    vary = data["vary"]
    objects = sorted(vary["objects"].items())
    rng = random.Random(seed)
    cases = []
    for i in range(n):
        obj, states = objects[rng.randrange(len(objects))]
        state = states[rng.randrange(len(states))]
        location = rng.choice(vary["Location"])
        fill = {"obj": obj, "location": rng.choice(vary["Target"])}
        subtasks = []
        for sid, st in enumerate(data["subtasks"], start=1):
            actions = []
            for aid, spec in enumerate(st["actions"], start=1):
                name, value, *rec = spec
                recovery = Recovery(rec[0], int(rec[1])) if rec else None
                actions.append(AtomicAction(aid, name, value.format(**fill), recovery))
            subtasks.append(SubTask(sid, st["name"], st.get("target", "").format(**fill),
                                    st.get("obj", "").format(**fill), tuple(actions)))
        context = (
            ContextFeature("Location", "string", location),
            ContextFeature("Identity", "string", rng.choice(vary["Identity"])),
            ContextFeature("Time", "time", f"{rng.randrange(24):02d}:{rng.randrange(0, 60, 5):02d}"),
            ContextFeature("Target", "string", fill["location"]),
            ContextFeature("Noise", "string", rng.choice(vary["Noise"])),
        )
        cases.append(Case(id=f"bench-bring-{obj}-{state}-{i:04d}", task_category="Carrying",
                          obj=obj, object_state=state, container=state,
                          context=context, subtasks=tuple(subtasks),
                          provenance=Provenance(source="derived"),
                          description=f"bring a {state} of {obj}"))
    return cases


@dataclass(frozen=True)
class PlanStep:
    subtask: str
    action: str
    value: str = ""
    target: str = ""
    obj: str = ""


@dataclass(frozen=True)
class LocalPlan:
    case_id: str
    steps: tuple[PlanStep, ...]
    route: tuple[str, ...]


def _understand():
    try:
        from engine.understand.command import understand
        from engine.understand.lexicon import Lexicon
    except ModuleNotFoundError:
        return None
    lexicon = Lexicon.load()
    return lambda text, context: understand(text, context, lexicon)


def _retriever(cases: Sequence[Case]):
    try:
        from engine.retrieve.similarity import Retriever
    except ModuleNotFoundError:
        return None
    return Retriever.from_cases(cases)


class LocalPlanner:
    """understand + retrieve + adapt object and targets + route: the study's "idro-core"."""

    def __init__(self, cases: Sequence[Case]) -> None:
        self.cases = {c.id: c for c in cases}
        self._understand = _understand()
        self._retriever = _retriever(cases)
        missing = [name for name, part in (("engine.understand.command", self._understand),
                                           ("engine.retrieve.similarity", self._retriever)) if part is None]
        self.label = "IDRO (local: understand+retrieve+route)"
        if missing:
            self.label += " [stand-in for " + ", ".join(missing) + "]"

    def plan(self, text: str, context: Context, world: WorldFacts) -> LocalPlan:
        query = self._understand(text, context) if self._understand else _stand_in_query(text, context)
        if self._retriever is not None:
            case = self.cases[self._retriever.retrieve(query.features(), k=1)[0].case_id]
        else:
            case = _stand_in_retrieve(self.cases, query)
        obj = _find_object(world, query.obj or case.obj, query.state or case.object_state)
        user_room = world.people[context.user]
        graph = room_graph(world)
        route = graph.route(world.robot_room, obj.room) + graph.route(obj.room, user_room)[1:]
        steps = []
        for st in case.subtasks:
            target = obj.id if st.target == case.obj else st.target
            holds = obj.id if st.obj == case.obj else st.obj
            for a in st.actions:
                value = obj.id if a.value == case.obj else a.value
                steps.append(PlanStep(st.name, a.name, value, target, holds))
        return LocalPlan(case.id, tuple(steps), route)


def _find_object(world: WorldFacts, kind: str, state: str) -> ObjectFact:
    """FindLocationFromKB: the object of that kind, preferring the state the plan expects."""
    best = None
    for o in world.objects:
        if o.kind == kind:
            if o.state == state:
                return o
            best = best or o
    if best is None:
        raise LookupError(f"no {kind} in the world")
    return best


def _stand_in_query(text: str, context: Context) -> Query:
    # Only while engine/understand/command.py is missing: the bench's one command shape.
    return Query(text=text, task_category="Carrying", obj=text.lower().split()[-1], context=context)


def _stand_in_retrieve(cases: dict[str, Case], query: Query) -> Case:
    # Only while engine/retrieve/similarity.py is missing: exact-match scoring on Fig. 4's weights.
    weights = {"TaskCategory": 5, "Object": 5, "State": 3, "Location": 3, "Identity": 3,
               "Target": 3, "Noise": 2, "Time": 3}
    q = query.features()

    def score(c: Case) -> tuple[float, str]:
        values = {"TaskCategory": c.task_category, "Object": c.obj,
                  "State": c.object_state}
        d = sum(w for f, w in weights.items()
                if (values.get(f) if f in values else c.feature(f)) != q.get(f))
        return d, c.id

    return min(cases.values(), key=score)


def make_planner(cases: Sequence[Case]):
    """(planner, label): engine.preview.Previewer, the spine a run uses (engine/cycle.py)."""
    from engine.preview import Previewer

    return Previewer(list(cases)), "engine.preview.Previewer"


def to_steps(plan, world: WorldFacts, user: str = USER) -> list[Step]:
    """A plan's moves, grasp and handover in the validator's normal form.

    Each Move_to_location's Navigation walks plan.route on to the room of its target (an
    object id or kind, `user`, or a room); a Grasp* action picks the sub-task's object; HandOver
    gives the held object.
    """
    by_id = {o.id: o for o in world.objects}
    route = tuple(plan.route)
    rooms = set(world.rooms)
    at = 0
    here = route[0] if route else world.robot_room
    held = None
    out: list[Step] = []

    def room_of(target: str) -> str | None:
        if target in by_id:
            return by_id[target].room
        if target == "user":
            return world.people.get(user)
        if target in rooms:
            return target
        return next((o.room for o in world.objects if o.kind == target), None)

    for step in plan.steps:
        if step.subtask == "Move_to_location" and step.action == "Navigation":
            goal = room_of(step.target)
            while here != goal and at + 1 < len(route):
                out.append(("move", route[at], route[at + 1]))
                at += 1
                here = route[at]
        elif step.subtask == "Grasp_object" and step.action.startswith("Grasp"):
            obj = step.obj if step.obj in by_id else next(
                (o.id for o in world.objects if o.kind == step.obj and o.room == here), step.obj)
            out.append(("pick", obj))
            held = obj
        elif step.action == "HandOver" and held is not None:
            out.append(("handover", held))
            held = None
    return out
