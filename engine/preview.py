"""A plan before running it: the cycle's propose and reuse, with the perceptions a run would
make replaced by the world model's beliefs.

Used by `bench/plan.py` and the planning-time study (`bench/planners.py`), and by anyone who
wants to see what the robot would do. It calls the same spine as a run (engine/cycle.py), so
the case, distance and adaptations are the ones a run would start from.
"""
from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from engine import cycle
from engine.decisions import Adaptation, Ask, Decision, Refuse
from engine.errors import IdroError
from engine.retrieve.features import FeatureModel
from engine.retrieve.similarity import Retriever
from engine.reuse.models import CognitiveModels
from engine.reuse.routes import plan_legs
from engine.reuse.routes import route as rooms_between
from engine.reuse.users import UserStore
from engine.robot import WorldFacts
from engine.rtdl.model import Case
from engine.rtdl.taxonomy import Taxonomy
from engine.understand.lexicon import Lexicon
from engine.understand.query import Context, Query


@dataclass(frozen=True)
class PreviewStep:
    subtask: str
    action: str
    value: str
    target: str
    obj: str


@dataclass(frozen=True)
class PlanPreview:
    query: Query
    case_id: str
    distance: float
    steps: tuple[PreviewStep, ...]
    route: tuple[str, ...]  # rooms the robot passes, in order
    decisions: tuple[Decision, ...]
    open_questions: tuple[Ask, ...]  # what a run would ask the user before going on
    refused: str = ""


class Previewer:
    def __init__(self, cases: Iterable[Case] | Mapping[str, Case], *, models: CognitiveModels | None = None,
                 lexicon: Lexicon | None = None, feature_model: FeatureModel | None = None,
                 taxonomy: Taxonomy | None = None) -> None:
        self.cases = dict(cases) if isinstance(cases, Mapping) else {c.id: c for c in cases}
        self.lexicon = lexicon or Lexicon.load()
        self.retriever = Retriever.from_cases(self.cases.values(), feature_model, self.lexicon)
        self.models = models or CognitiveModels()
        self.taxonomy = taxonomy or Taxonomy.load()
        self.household = UserStore().ids() if models is None else self.models.users.ids()

    def preview(self, text: str, context: Context, world: WorldFacts,
                sightings: cycle.Sightings | None = None) -> PlanPreview:
        proposal = cycle.propose(text, context, world, sightings or {}, lexicon=self.lexicon,
                                 retriever=self.retriever, k=1)
        if proposal.query is None:
            raise IdroError(proposal.problem)
        best = proposal.best
        if best is None:
            raise IdroError(f"no case of the task {proposal.query.task_category} in the case base")
        query = proposal.query
        reused = cycle.reuse(self.cases[best.case_id], query, world, models=self.models, cases=self.cases,
                             household=self.household, sightings=sightings)
        plan = reused.plan
        decisions: list[Decision] = []
        asks: list[Ask] = []
        refused = ""

        def take(ds: Iterable[Decision]) -> None:
            nonlocal refused
            for d in ds:
                decisions.append(d)
                if isinstance(d, Adaptation) and d.kind != "set-preference":
                    try:
                        plan.apply(d, self.taxonomy)
                    except LookupError:  # a rule named a step the plan no longer has: a run says so
                        decisions.append(Refuse(d.model, d.rule, f"did not apply: {d.change}"))
                elif isinstance(d, Ask):
                    asks.append(d)
                elif isinstance(d, Refuse):
                    refused = d.reason

        take(reused.start)
        if not refused:
            for st in list(plan.subtasks):
                if any(x is st for x in plan.subtasks) and self.models.watches(st.name):
                    done = next(i for i, x in enumerate(plan.subtasks) if x is st)
                    take(self.models.before_subtask(st.frozen(), plan=[s.frozen() for s in plan.subtasks],
                                                    done=done))
        route = [world.robot_room]
        for leg in plan_legs(plan.to_subtasks(), world, obj=plan.obj, state=plan.state,
                             speaker=context.user, speaker_room=query.context.location):
            route.extend(rooms_between(world, leg.start, leg.goal)[1:])
        steps = tuple(PreviewStep(st.name, a.name, a.value, st.target, st.obj or plan.obj)
                      for st in plan.subtasks for a in st.actions)
        return PlanPreview(query, best.case_id, best.distance, steps, tuple(route), tuple(decisions),
                           tuple(asks), refused)

