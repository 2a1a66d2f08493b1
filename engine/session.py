"""One engine session: the object both the app and the headless mode drive.

command text -> understand -> retrieve (RTCD) -> adapt (cognitive models) -> Robot Task
Manager -> retain; or, when no case is close enough, learn the task from a text
demonstration. Every step is an `engine.events` event sent to the subscribers.
"""
from __future__ import annotations

import threading
from collections.abc import Callable, Mapping, Sequence
from dataclasses import replace
from datetime import datetime
from pathlib import Path
from typing import Any

from rapidfuzz import fuzz

from engine import events as ev
from engine.adapt import CognitiveModels
from engine.answers import interpret
from engine.casebase import open_user_casebase
from engine.decisions import Adaptation, Ask
from engine.errors import IdroError
from engine.features import FeatureModel
from engine.interaction import Interaction
from engine.lexicon import Lexicon
from engine.manager import TaskManager
from engine.model import Case
from engine.plan import Plan
from engine.query import Context, Query
from engine.retain import novelty, performed_case, retain
from engine.robot import Robot, WorldFacts
from engine.similarity import Retriever
from engine.taxonomy import Taxonomy
from engine.teach import TEACH_THRESHOLD, StepMapper, Unmapped, build_case, render_tree
from engine.understand import understand
from engine.users import UserStore

TEACH_PREFIX = "teach:"
# How close (rapidfuzz token-sort ratio, 0-100) a command must be to a taught task's text.
TAUGHT_MATCH = 88
# How many times a step that maps to nothing is asked again before teaching gives up.
STEP_RETRIES = 2


class Session:
    def __init__(
        self,
        robot: Robot,
        *,
        cases_dir: Path | None = None,
        context: Context | None = None,
        interaction: Interaction,
        snapshots_dir: Path | None = None,
        world: str | Mapping[str, Any] = "default",
        faults: Sequence[Mapping[str, Any]] = (),
    ) -> None:
        self.robot = robot
        self.interaction = interaction
        self.casebase = open_user_casebase(cases_dir)
        directory = Path(self.casebase.directory)
        own_model = directory / "features.yaml"
        self.feature_model = FeatureModel.load(own_model if own_model.is_file() else None)
        self.lexicon = Lexicon.load()
        self.taxonomy = Taxonomy.load()
        self.retriever = Retriever(self.feature_model, self.lexicon).attach(self.casebase)
        self.users = UserStore(learned_path=directory / "preferences.yaml")
        self.models = CognitiveModels(users=self.users)
        self.context = context or Context()
        self.users.get(self.context.user)  # an unknown user is bad input: say so now
        self.snapshots_dir = snapshots_dir
        self._subscribers: list[Callable[[ev.Event], None]] = []
        self.last_events: list[ev.Event] = []
        self.memory: dict[str, tuple[str, float]] = {}  # object kind -> (room, sim time seen)
        self._snap_count = 0
        self._lock = threading.Lock()
        self._manager: TaskManager | None = None
        self._stop = threading.Event()  # set by cancel(); cleared when a command starts
        self.robot.load_world(world, faults)

    # ---- the event stream --------------------------------------------------------------
    def subscribe(self, callback: Callable[[ev.Event], None]) -> None:
        self._subscribers.append(callback)

    def emit(self, event: ev.Event) -> None:
        self.last_events.append(event)
        for cb in list(self._subscribers):
            cb(event)

    # ---- context and world -------------------------------------------------------------
    def set_context(self, **changes: str) -> None:
        if "user" in changes:
            self.users.get(changes["user"])
        self.context = replace(self.context, **changes)

    def reset_world(self, world: str | Mapping[str, Any] | None = None,
                    faults: Sequence[Mapping[str, Any]] = ()) -> None:
        self.robot.load_world(world or "default", faults)
        self.memory.clear()

    def cancel(self) -> None:
        self._stop.set()  # also honoured when the manager has not started yet
        if self._manager is not None:
            self._manager.cancelled.set()
        self.robot.cancel()

    def snapshot(self, label: str = "on demand") -> ev.Snapshot:
        self._snap_count += 1
        path = None
        if self.snapshots_dir is not None:
            self.snapshots_dir.mkdir(parents=True, exist_ok=True)
            slug = "".join(c if c.isalnum() else "-" for c in label.lower()).strip("-")
            path = str(self.snapshots_dir / f"{self._snap_count:02d}-{slug}.png")
        frame = self.robot.snapshot(path)
        event = ev.Snapshot(label, path, frame)
        self.emit(event)
        return event

    # ---- a command ---------------------------------------------------------------------
    def command(self, text: str) -> ev.Done:
        """Run one command to its end (blocking); returns the Done event."""
        with self._lock:
            self.last_events = []
            self._stop.clear()
            self.emit(ev.Said(text, self.context.user))
            try:
                done = self._command(text)
            except IdroError as exc:
                done = ev.Done("failed", str(exc))
            self.emit(done)
            return done

    def _command(self, text: str) -> ev.Done:
        world = self.robot.world_facts()
        context = self._resolved_context(world)
        stripped = text.strip()
        if stripped.lower().startswith(TEACH_PREFIX):
            task = stripped[len(TEACH_PREFIX):].strip()
            if not task:
                return ev.Done("failed", "say what to teach, e.g. 'teach: water the plant'")
            return self._teach(task, None, context)
        taught = self._taught_case_for(stripped)
        try:
            query = understand(text, context, self.lexicon)
        except IdroError as exc:
            if taught is not None:
                return self._run_case(taught, self._query_from_case(text, taught, context), 0.0, world)
            self.emit(ev.Reply(f"I did not understand: {exc}"))
            if "verb" in str(exc).lower():  # an unknown task: offer to learn it
                return self._teach(stripped, None, context)
            return ev.Done("failed", str(exc))
        query = self._with_world(query, world)
        self.emit(ev.Understood(query.features() | {"Destination": query.destination,
                                                    "Person": query.person},
                                tuple(query.notes)))
        matches = self.retriever.retrieve(query.features(), k=3)
        if not matches or matches[0].distance > TEACH_THRESHOLD:
            if taught is not None:
                return self._run_case(taught, query, 0.0, world)
            best = f" (closest: {matches[0].case_id} at {matches[0].distance:.2f})" if matches else ""
            self.emit(ev.Reply(f"No case in my memory is close enough to {text!r}{best}."))
            return self._teach(stripped, query, context)
        best = matches[0]
        self.emit(ev.Retrieved(best.case_id, round(best.distance, 4),
                               {n: vars(f) for n, f in best.features.items()},
                               tuple((m.case_id, round(m.distance, 4)) for m in matches[1:])))
        return self._run_case(self.casebase.get(best.case_id), query, best.distance, world)

    def _run_case(self, case: Case, query: Query, distance: float, world: WorldFacts,
                  *, taught: bool = False) -> ev.Done:
        plan = Plan.from_case(case, dict(self.casebase.cases))
        sim_now = self.robot.status().sim_time
        memory = {k: (room, max(0.0, sim_now - t)) for k, (room, t) in self.memory.items()}
        start = self.models.start(query, case, world, memory=memory)
        manager = TaskManager(
            self.robot, self.models, self.taxonomy, self.interaction, self._observe,
            on_preference=self._learn_preference, snapshot=self.snapshot,
            interpret_yes=self._yes,
        )
        manager.cancelled = self._stop  # a stop pressed while understanding/retrieving still counts
        self._manager = manager
        try:
            result = manager.run(plan, query, start)
        finally:
            self._manager = None
        if result.outcome != "success":
            return ev.Done(result.outcome, result.reason)
        if taught:
            return ev.Done("success", "")
        performed = performed_case(
            case, plan.to_subtasks(), replace(query, obj=plan.obj or query.obj, state=plan.state),
            [(a.model, a.rule, a.change) for a in result.adaptations],
            self.casebase.new_id(f"{_slug(query.text)}-{query.context.user}"),
        )
        nov = novelty(performed, self.retriever, self.casebase.cases, self.feature_model)
        path = retain(self.casebase, self.retriever, performed, nov) if nov.novel else None
        self.emit(ev.Retained(performed.id if path else (nov.nearest or case.id), nov.novel,
                              round(nov.distance, 4), nov.reason, str(path) if path else None))
        return ev.Done("success", "")

    def _observe(self, event: ev.Event) -> None:
        """Remember where vision saw objects (the task model's 'known and fresh')."""
        if isinstance(event, ev.ActionEvent) and event.status == "completed":
            p = event.percepts
            if p.get("kind") and p.get("room") and event.action == "FindLocationFromVision":
                self.memory[str(p["kind"])] = (str(p["room"]), self.robot.status().sim_time)
        self.emit(event)

    def _learn_preference(self, adaptation: Adaptation) -> None:
        a = dict(adaptation.args)
        self.users.set_preference(a.get("user", self.context.user), a["key"], a["value"])

    def _yes(self, text: str) -> bool | None:
        reading = interpret(text, Ask("interaction", "", "yes-no", text, "yes-no"))
        return {"yes": True, "no": False}.get(reading.polarity)

    # ---- context resolution ------------------------------------------------------------
    def _resolved_context(self, world: WorldFacts) -> Context:
        c = self.context
        location = c.location or world.people.get(c.user, "") or world.robot_room
        when = c.time or datetime.now().strftime("%H:%M")
        return replace(c, location=location, time=when)

    def _with_world(self, query: Query, world: WorldFacts) -> Query:
        """Fill the target from the world model when the command names none (Fig. 4: Kitchen)."""
        if query.target or not query.obj:
            return query
        rooms = sorted({o.room for o in world.objects if o.kind == query.obj
                        and (not query.state or o.state == query.state)})
        remembered = self.memory.get(query.obj)
        room = remembered[0] if remembered else (rooms[0] if rooms else "")
        return replace(query, target=room) if room else query

    # ---- teaching by text demonstration ------------------------------------------------
    def _taught_case_for(self, text: str) -> Case | None:
        """A taught case whose task text matches the command (the lexicon has no verb for a
        taught task, so "water the plants" finds "water the plant" by fuzzy matching)."""
        norm = " ".join(text.lower().split()).rstrip(".!?")
        best: tuple[float, str] | None = None
        for case in self.casebase.cases.values():
            if case.provenance.source != "taught" or not case.description:
                continue
            score = fuzz.token_sort_ratio(norm, " ".join(case.description.lower().split()))
            if score >= TAUGHT_MATCH and (best is None or score > best[0]):
                best = (score, case.id)
        return self.casebase.get(best[1]) if best else None

    def _query_from_case(self, text: str, case: Case, context: Context) -> Query:
        return Query(text, case.task_category, case.handling_object, case.object_state,
                     case.container, case.feature("Target") or "", context=context)

    def _teach(self, task: str, query: Query | None, context: Context) -> ev.Done:
        prompt = (f"I don't know how to {task!r}. Please teach me: type its steps in plain words, "
                  "one per line (e.g. 'find the watering can', 'grasp it', 'go to the plant').")
        self.emit(ev.Question("teach", prompt, "interaction", "ask-for-demonstration"))
        steps = self.interaction.demonstrate(prompt)
        if not steps:
            return ev.Done("aborted", f"the robot asked to be taught {task!r} and got no steps")
        mapper = StepMapper(self.taxonomy, self.lexicon)
        mapped: list[Any] = []
        for raw in steps:
            step = mapper.map_step(raw, mapped)
            tries = 0
            while isinstance(step, Unmapped):
                tries += 1
                if tries > STEP_RETRIES:
                    return ev.Done("aborted", f"could not map the step {step.text!r} to any sub-task")
                hint = ", ".join(f"'{s}'" for s in step.suggestions)
                q = ev.Question(f"teach-step-{len(mapped) + 1}",
                                f"I could not map {step.text!r} to an action I know. "
                                f"Did you mean {hint}? Type the step again.", "interaction",
                                "ask-again-for-unmapped-step", tuple(step.suggestions))
                self.emit(q)
                again = self.interaction.ask(q)
                if again is None:
                    return ev.Done("aborted", f"the step {step.text!r} maps to nothing and no new step came")
                self.emit(ev.Said(again, self.context.user))
                step = mapper.map_step(again, mapped)
            mapped.append(step)
        base_query = query or Query(task, "", context=context)
        case = build_case(task, base_query, mapped, self.casebase.new_id(_slug(task)))
        tree = "\n".join(render_tree(case))
        confirm = ev.Question("teach-confirm", f"I understood:\n{tree}\nShall I do it this way?",
                              "interaction", "confirm-taught-case", ("yes", "no"))
        self.emit(confirm)
        answer = self.interaction.ask(confirm)
        if answer is None:
            return ev.Done("aborted", "the robot asked to confirm the taught steps and got no answer")
        self.emit(ev.Said(answer, self.context.user))
        if self._yes(answer) is False:
            return ev.Done("aborted", "the user did not confirm the taught steps")
        from engine.validate import validate_case  # the parser's checks, before running it

        problems = validate_case(case, self.casebase.cases, self.taxonomy)
        if problems:
            return ev.Done("failed", "the taught case is invalid: " + "; ".join(map(str, problems)))
        world = self.robot.world_facts()
        done = self._run_case(case, base_query, 0.0, world, taught=True)
        if done.outcome != "success":
            return ev.Done(done.outcome, f"{done.reason} (the taught case was not stored)")
        path = self.casebase.add(case)
        self.emit(ev.Taught(case.id, tuple(steps)))
        self.emit(ev.Retained(case.id, True, 1.0, "taught by demonstration", str(path)))
        return done


def _slug(text: str) -> str:
    words = "".join(c if c.isalnum() else " " for c in text.lower()).split()
    return "-".join(words[:6]) or "taught-task"


