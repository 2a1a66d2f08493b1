"""Command text -> an adapted, executable plan, without executing it.

The same road as a session (understand, retrieve, adapt) with the perceptions a run would
make replaced by the world model's beliefs; used by `bench/plan.py` and the planning-time
study (`bench/planners.py`), and by anyone who wants to see a plan before running it.
"""
from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, replace

from engine.decisions import Adaptation, Ask, Decision, Refuse
from engine.retrieve.features import FeatureModel
from engine.retrieve.similarity import Retriever
from engine.reuse.models import CognitiveModels
from engine.reuse.plan import Plan as WorkingPlan
from engine.reuse.routes import room_graph
from engine.robot import WorldFacts
from engine.rtdl.model import Case
from engine.rtdl.taxonomy import Taxonomy
from engine.understand.command import understand
from engine.understand.lexicon import Lexicon
from engine.understand.query import Context, Query


@dataclass(frozen=True)
class PlanStep:
    subtask: str
    action: str
    value: str
    target: str
    obj: str


@dataclass(frozen=True)
class Plan:
    query: Query
    case_id: str
    distance: float
    steps: tuple[PlanStep, ...]
    route: tuple[str, ...]  # rooms the robot passes: its room -> the object's -> the user's
    decisions: tuple[Decision, ...]
    open_questions: tuple[Ask, ...]  # what a run would ask the user before going on
    refused: str = ""


class Planner:
    def __init__(self, cases: Iterable[Case] | Mapping[str, Case], *, models: CognitiveModels | None = None,
                 lexicon: Lexicon | None = None, feature_model: FeatureModel | None = None,
                 taxonomy: Taxonomy | None = None) -> None:
        self.cases = dict(cases) if isinstance(cases, Mapping) else {c.id: c for c in cases}
        self.lexicon = lexicon or Lexicon.load()
        self.retriever = Retriever.from_cases(self.cases.values(), feature_model, self.lexicon)
        self.models = models or CognitiveModels()
        self.taxonomy = taxonomy or Taxonomy.load()
        self._usual = {n: list(s.usual) for n, s in self.taxonomy.subtasks.items()}

    def plan(self, text: str, context: Context, world: WorldFacts) -> Plan:
        query = understand(text, context, self.lexicon)
        obj_room = next((o.room for o in world.objects if o.kind == query.obj
                         and (not query.state or o.state == query.state)), "")
        if not query.target and obj_room:
            query = replace(query, target=obj_room)
        best = self.retriever.retrieve(query.features(), k=1)[0]
        case = self.cases[best.case_id]
        plan = WorkingPlan.from_case(case, self.cases)
        decisions: list[Decision] = []
        asks: list[Ask] = []
        refused = ""

        def take(ds: Iterable[Decision]) -> None:
            nonlocal refused
            for d in ds:
                decisions.append(d)
                if isinstance(d, Adaptation) and d.kind != "set-preference":
                    try:
                        plan.apply(d, self._usual)
                    except LookupError:
                        pass
                elif isinstance(d, Ask):
                    asks.append(d)
                elif isinstance(d, Refuse):
                    refused = d.reason

        take(self.models.start(query, case, world))
        for st in list(plan.subtasks):
            if any(x is st for x in plan.subtasks):
                take(self.models.before_subtask(st.frozen()))
        graph = room_graph(world)
        user_room = world.people.get(context.user, context.location) or world.robot_room
        legs = [world.robot_room] + ([obj_room] if obj_room else []) + [user_room]
        route: list[str] = [world.robot_room]
        for a, b in zip(legs, legs[1:], strict=False):
            route.extend(graph.route(a, b)[1:])
        steps = tuple(PlanStep(st.name, a.name, a.value, st.target, st.obj or plan.obj)
                      for st in plan.subtasks for a in st.actions)
        return Plan(query, case.id, best.distance, steps, tuple(route), tuple(decisions),
                    tuple(asks), refused)
