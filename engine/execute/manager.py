"""The Robot Task Manager: runs an adapted plan atomic action by atomic action.

It watches each action's COMPLETION or FAILURE, follows the case's recovery routes within
their retry bounds, puts the cognitive models' questions to the user, and on a refusal,
an unanswered question, exhausted routes or a cancel brings the robot to a safe stop.
"""
from __future__ import annotations

import threading
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field

from engine import events as ev
from engine.decisions import Adaptation, Ask, Decision, GiveUp, Refuse
from engine.execute.interaction import Conversation, Interaction
from engine.reuse.plan import Plan, PlanAction, PlanSubtask
from engine.robot import ActionRequest, Outcome, Percepts, Robot, WorldFacts
from engine.rtdl.model import AtomicAction, SubTask
from engine.rtdl.taxonomy import Taxonomy
from engine.seams import Models
from engine.target import Target
from engine.understand.query import Query

# Verifications that make an outcome's percepts something the robot sensed, which the
# cognitive models may react to; a world-model lookup (internal) is a belief, not a percept.
SENSED = frozenset({"vision", "sound", "force-tactile"})
# A route the user re-opens after it ran out gets this many more attempts, once per action.
USER_GRANTED_RETRIES = 1
# The most atomic actions one run executes, retries and recoveries included: a backstop for a
# plan whose routes loop (validation bounds RETRIES; a plan built in memory is not validated).
MAX_ATTEMPTS_PER_RUN = 2000
UNCLEAR_CONFIRMATIONS = 2  # a confirmation answered unclearly is asked again this many times
# Actions that plan what the next ones follow: a retry without a route starts again from them.


class Stop(Exception):
    """Ends a run: outcome is failed | aborted | refused."""

    def __init__(self, outcome: str, reason: str) -> None:
        super().__init__(reason)
        self.outcome = outcome
        self.reason = reason


@dataclass
class RunResult:
    outcome: str
    reason: str
    plan: Plan
    adaptations: list[Adaptation] = field(default_factory=list)
    asked: int = 0
    repairs: int = 0


class TaskManager:
    def __init__(
        self,
        robot: Robot,
        models: Models,  # engine.reuse.models.CognitiveModels (or Replay)
        taxonomy: Taxonomy,
        interaction: Interaction,
        emit: Callable[[ev.Event], None],
        *,
        on_preference: Callable[[Adaptation], None] = lambda a: None,
        snapshot: Callable[[str], None] = lambda label: None,
        interpret_yes: Callable[[str], bool | None] = lambda text: None,
        world: Callable[[], WorldFacts] | None = None,
    ) -> None:
        self.robot = robot
        # the house as the plan may act on it (the session's world model); the body's report
        # when the manager runs alone
        self.world = world or (lambda: robot.world_facts())
        self.models = models
        self.taxonomy = taxonomy
        # every question goes through one Conversation (the session's, or one of its own)
        self.conversation = interaction if isinstance(interaction, Conversation) else \
            Conversation(interaction, emit, lambda: self._speaker)
        self._speaker = "user"
        self.emit = emit
        self.on_preference = on_preference
        self.snapshot = snapshot
        self.interpret_yes = interpret_yes
        self.cancelled = threading.Event()
        self._percepts: dict[str, Percepts] = {}
        self._resume: Adaptation | None = None  # a repair's `resume`, taken by the run loop
        self._at = 0  # the plan's sub-tasks before this one are done: what the models are told

    # ---- decisions ---------------------------------------------------------------------
    def handle(self, decisions: Iterable[Decision], plan: Plan, result: RunResult) -> list[str]:
        """Apply adaptations, ask questions, stop on refusals; returns the answers given."""
        answers: list[str] = []
        for d in decisions:
            if isinstance(d, Adaptation):
                if d.kind == "set-preference":
                    self.on_preference(d)
                elif d.kind == "resume":
                    self._resume = d  # shown as the run's `replanned` event, with the plan's diff
                    continue
                else:
                    try:
                        plan.apply(d, self.taxonomy)
                    except LookupError as exc:  # a rule named a step the plan no longer has
                        self.emit(ev.Reply(f"(rule {d.rule} did not apply: {exc})"))
                        continue
                result.adaptations.append(d)
                self.emit(ev.Adapted(d.model, d.rule, d.change, d.kind, d.why))
            elif isinstance(d, Ask):
                result.asked += 1
                text = self.conversation.ask(ev.Question(d.id, d.text, d.model, d.rule, d.options))
                if text is None:
                    raise Stop("aborted", f"the robot asked {d.text!r} and got no answer")
                answers.append(text)
                answers.extend(self.handle(self.models.answered(d, text, plan=_now(plan), done=self._at),
                                           plan, result))
            elif isinstance(d, Refuse):
                self.emit(ev.Adapted(d.model, d.rule, f"refuse: {d.reason}", "refuse", d.reason))
                raise Stop("refused", d.reason)
            elif isinstance(d, GiveUp):
                self.emit(ev.Adapted(d.model, d.rule, f"give up: {d.reason}", "give-up", d.reason))
                raise Stop("failed", d.reason)
        return answers

    def _exhausted(self, plan: Plan, query: Query, result: RunResult, st: PlanSubtask, ai: int,
                   outcome: Outcome, granted: set[tuple[int, int]], si: int,
                   entered: int | None, attempt: int) -> tuple[int, int, int | None]:
        """Where the run goes on when an action's recovery route is spent: a repair's resume
        point, or the route's start again when the user agreed to try again; else Stop."""
        act = st.actions[ai]
        key, route = (st.id, act.id), act.on_failure
        before = result.asked
        shape = _shape(plan)
        self._resume = None
        answers = self.handle(self.models.exhausted(
            st.frozen(), _frozen(act), outcome.reason, failure=outcome.failure,
            obj=_handled(st, plan, query), repairs=result.repairs,
            plan=_now(plan), done=si, status=self.robot.status(),
            world=self.world()), plan, result)
        if self._resume is not None:
            repair, self._resume = self._resume, None
            result.repairs += 1
            si2, ai2 = _repair_point(plan, repair, st, ai, self.taxonomy, outcome.reason)
            at = plan.subtasks[si2] if si2 < len(plan.subtasks) else None
            removed, added, rebound = _diff(shape, _shape(plan))
            self.emit(ev.Replanned(repair.rule, repair.why, repair.change,
                                   f"{at.id}.{at.actions[ai2].id}" if at and ai2 < len(at.actions)
                                   else "end", removed, added, rebound))
            return si2, ai2, (entered if at is st else None)  # a sub-task entered afresh: say so
        agreed = any(self.interpret_yes(a) for a in answers)
        if result.asked > before and agreed and key not in granted:
            granted.add(key)
            # Try again from where the route starts; without one, from the last planning
            # step before the failed action (a lone Navigation retry finds its planned
            # path gone), else the action itself (re-running a pull after a failed
            # release would find nothing held).
            again = route.target if route else _replan_point(st, ai, self.taxonomy)
            si2, ai2 = _resume_at(plan, again, act.name, outcome.reason)
            self.emit(ev.RecoveryEvent(st.id, act.name, again, attempt, "the user asked to try again"))
            return si2, ai2, (plan.subtasks[si2].id if si2 != si else entered)
        raise Stop("failed", f"{act.name} failed: {outcome.reason}"
                   + (" (recovery routes exhausted)" if route else ""))

    def _courtesy_failed(self, st: PlanSubtask, reason: str) -> None:
        door = Target.parse(st.target).name.replace("_", " ")
        self.emit(ev.SubtaskEvent(st.id, st.name, "failed", st.target, st.obj, 0))
        self.emit(ev.Reply(f"I could not close the {door} door behind me ({reason}), so I left it "
                           "open; close it yourself or ask me again."))

    # ---- the run -----------------------------------------------------------------------
    def run(self, plan: Plan, query: Query, start: list[Decision]) -> RunResult:
        result = RunResult("success", "", plan)
        self._speaker = query.context.user or "user"
        self._at = 0
        moved = False  # `cancelled` is not cleared: a stop that came before the run still counts
        try:
            if self.cancelled.is_set():
                raise Stop("aborted", "stopped by the user")
            self.handle(start, plan, result)
            failures: dict[tuple[int, int], int] = {}
            granted: set[tuple[int, int]] = set()
            si, ai = 0, 0
            executed = 0
            entered: int | None = None
            while si < len(plan.subtasks):
                if self.cancelled.is_set():
                    raise Stop("aborted", "stopped by the user")
                st = plan.subtasks[si]
                self._at = si
                if entered != st.id:
                    if not self._enter(plan, st, si, ai, result):
                        continue  # the models removed it or inserted one before it
                    entered = st.id
                if ai >= len(st.actions):
                    self.emit(ev.SubtaskEvent(st.id, st.name, "completed", st.target, st.obj,
                                              len(plan.subtasks)))
                    self.snapshot(f"after sub-task {si + 1} {st.name}")
                    si, ai, entered = si + 1, 0, None
                    continue
                act = st.actions[ai]
                key = (st.id, act.id)
                attempt = failures.get(key, 0) + 1
                executed += 1
                if executed > MAX_ATTEMPTS_PER_RUN:
                    raise Stop("failed", f"gave up after {MAX_ATTEMPTS_PER_RUN} action attempts in one "
                               "run: the plan's recovery routes loop (see its ONFAILURE RETRIES)")
                outcome = self._execute(plan, st, act, query, attempt)
                moved = moved or self._is_robot_action(act.name)
                if self.cancelled.is_set():
                    raise Stop("aborted", "stopped by the user")
                if outcome.ok:
                    if outcome.percepts and self._sensed(act.name) and self.models.reads(outcome.percepts):
                        self.handle(self.models.perceived(st.frozen(), _frozen(act), outcome.percepts,
                                                          plan=_now(plan), done=si), plan, result)
                    ai += 1
                    continue
                if st.courtesy:  # closing a door opened to pass: say why not, the task stands
                    self._courtesy_failed(st, outcome.reason)
                    si, ai, entered = si + 1, 0, None
                    continue
                failures[key] = attempt
                route = act.on_failure
                limit = (route.retries if route else 0) + (USER_GRANTED_RETRIES if key in granted else 0)
                if route is not None and attempt <= limit:
                    si2, ai2 = _resume_at(plan, route.target, act.name, outcome.reason)
                    self.emit(ev.RecoveryEvent(st.id, act.name, route.target, attempt, outcome.reason))
                    if si2 != si:
                        entered = plan.subtasks[si2].id  # resuming an earlier sub-task mid-way
                    si, ai = si2, ai2
                    continue
                # The route is exhausted (or there is none): the task model may repair the plan
                # from the robot's state now; else the interaction model may ask; else it fails.
                si, ai, entered = self._exhausted(plan, query, result, st, ai, outcome, granted,
                                                  si, entered, attempt)
            self._at = len(plan.subtasks)
            self.handle(self.models.finished(True, plan=_now(plan), done=self._at), plan, result)
        except Stop as stop:
            result.outcome, result.reason = stop.outcome, stop.reason
            if moved or self.robot.status().holding:
                self._make_safe()
            try:
                self.handle(self.models.finished(False, plan=_now(plan), done=self._at), plan,
                            RunResult("", "", plan))
            except Stop:
                pass
        return result

    def _enter(self, plan: Plan, st: PlanSubtask, si: int, ai: int, result: RunResult) -> bool:
        """Start the sub-task `st` (plan.subtasks[si]); a rule that watches it is asked first
        (only from its first action). False: the models removed it or inserted one before it."""
        if ai == 0 and self.models.watches(st.name):  # only a sub-task a rule watches
            self.handle(self.models.before_subtask(st.frozen(), plan=_now(plan), done=si), plan, result)
            if not any(x is st for x in plan.subtasks):  # the models removed it
                self.emit(ev.SubtaskEvent(st.id, st.name, "skipped", st.target, st.obj, len(plan.subtasks)))
                return False
            if plan.subtasks[si] is not st:  # the models inserted one before it
                return False
        self.emit(ev.SubtaskEvent(st.id, st.name, "started", st.target, st.obj, len(plan.subtasks)))
        return True

    def _make_safe(self) -> None:
        held = self.robot.status().holding
        out = self.robot.safe_stop()
        if out.ok:
            did = f"put the {held} down and " if held else ""
            self.emit(ev.Reply(f"I stopped, {did}stowed my arm: I am safe."))
        else:
            self.emit(ev.Reply(f"I tried to stop safely but: {out.reason}"))

    def _execute(self, plan: Plan, st: PlanSubtask, act: PlanAction, query: Query, attempt: int) -> Outcome:
        self.emit(ev.ActionEvent(st.id, act.name, "started", attempt, act.id, act.value))
        t0 = time.perf_counter()
        if self._is_robot_action(act.name):
            req = ActionRequest(
                action=act.name, value=act.value, subtask=st.name, target=st.target,
                obj=st.obj or plan.obj, state=plan.state, user=query.context.user,
            )
            outcome = self.robot.execute(req)
        else:
            outcome = self._dialogue(act)
        status = "completed" if outcome.ok else "failed"
        self.emit(ev.ActionEvent(st.id, act.name, status, attempt, act.id, act.value, outcome.reason,
                                 round(time.perf_counter() - t0, 4), round(outcome.sim_time, 3),
                                 dict(outcome.percepts)))
        return outcome

    def _dialogue(self, act: PlanAction) -> Outcome:
        """User-interaction actions run here, through the Interaction seam."""
        if act.name in ("PromptToUserText", "PromptToUserVoice"):
            self.emit(ev.Reply(act.value))
            return Outcome(True)
        text = act.value or "What should I do?"
        confirm = act.name == "AskUserConfirmation"
        # a confirmation answered unclearly ("not sure", "what?") is asked again, never taken as
        # a yes; any other answer is what it is
        got = self.conversation.ask_until_clear(
            ev.Question(f"action-{act.name}-{act.id}", text, "interaction", act.name),
            self.interpret_yes if confirm else (lambda a: a), UNCLEAR_CONFIRMATIONS + 1 if confirm else 1)
        if got is None:
            raise Stop("aborted", f"the robot asked {text!r} and got no answer")
        answer, reading = got
        if reading is None:
            return Outcome(False, "no clear answer", {"answer": answer})
        if reading is False:
            return Outcome(False, "the user declined", {"answer": answer})
        return Outcome(True, "", {"answer": answer})

    def _is_robot_action(self, name: str) -> bool:
        spec = self.taxonomy.actions.get(name)
        return spec is None or spec.on_robot

    def _sensed(self, name: str) -> bool:
        spec = self.taxonomy.actions.get(name)
        return spec is not None and spec.verification in SENSED


def _resume_at(plan: Plan, target: str, action: str, reason: str) -> tuple[int, int]:
    """The (sub-task index, action index) of a route target "S.A", or Stop when it is gone."""
    to_s, _, to_a = target.partition(".")
    try:
        si = plan.index(int(to_s))
        ai = next(i for i, a in enumerate(plan.subtasks[si].actions) if a.id == int(to_a))
    except (StopIteration, ValueError):
        raise Stop("failed", f"{action} failed ({reason}) and its recovery route {target} is no "
                   "longer in the plan") from None
    return si, ai


def _replan_point(st: PlanSubtask, ai: int, taxonomy: Taxonomy) -> str:
    """ "S.A" of the latest planner action at or before index `ai` in the sub-task, else ai's."""
    for act in reversed(st.actions[: ai + 1]):
        spec = taxonomy.actions.get(act.name)
        if spec is not None and spec.planner:
            return f"{st.id}.{act.id}"
    return f"{st.id}.{st.actions[ai].id}"


def _handled(st: PlanSubtask, plan: Plan, query: Query) -> str:
    """The object kind a sub-task works for: its own, else the plan's; "" for one about a person
    (a person not found is no object to search the rooms for)."""
    person = Target.parse(st.target).is_speaker or \
        (st.target and st.target in (query.person, query.context.user))
    return st.obj or ("" if person else plan.obj)


def _repair_point(plan: Plan, repair: Adaptation, failed: PlanSubtask, ai: int, taxonomy: Taxonomy,
                  reason: str) -> tuple[int, int]:
    """Where a repair's `resume` (engine/decisions.py) continues the run."""
    how = repair.args.get("from", "start")
    if how == "again":
        return plan.index(failed.id), ai
    if how == "retry":
        return _resume_at(plan, _replan_point(failed, min(ai, len(failed.actions) - 1), taxonomy),
                          failed.actions[ai].name if ai < len(failed.actions) else "", reason)
    try:
        si = plan.index(int(repair.args["subtask"]))
    except (KeyError, ValueError, LookupError):
        raise Stop("failed", f"repair {repair.rule} names a sub-task the plan does not have "
                   f"({repair.args.get('subtask')!r})") from None
    if how == "next":
        return si + 1, 0
    if how.startswith("action:"):
        name = how.partition(":")[2]
        return si, next((i for i, a in enumerate(plan.subtasks[si].actions) if a.name == name), 0)
    return si, 0


Shape = dict[int, tuple[str, str, str, tuple[tuple[str, str], ...]]]


def _shape(plan: Plan) -> Shape:
    """What a repair may change: each sub-task's name, target, object and actions."""
    return {st.id: (st.name, st.target, st.obj, tuple((a.name, a.value) for a in st.actions))
            for st in plan.subtasks}


def _diff(before: Shape, after: Shape) -> tuple[tuple[str, ...], tuple[str, ...], tuple[str, ...]]:
    """Sub-tasks removed, added, and what changed in those kept (the `replanned` event)."""
    removed = tuple(f"{i} {before[i][0]}" for i in before if i not in after)
    added = tuple(f"{i} {after[i][0]}" for i in after if i not in before)
    rebound = []
    for i in (i for i in after if i in before):
        (name, t0, o0, a0), (_, t1, o1, a1) = before[i], after[i]
        if t0 != t1:
            rebound.append(f"{i} {name} target {t0 or '-'} -> {t1 or '-'}")
        if o0 != o1:
            rebound.append(f"{i} {name} object {o0 or '-'} -> {o1 or '-'}")
        for (n0, v0), (n1, v1) in zip(a0, a1, strict=False):
            if (n0, v0) != (n1, v1):
                rebound.append(f"{i} {name} {n0}={v0 or '-'} -> {n1}={v1 or '-'}")
        if len(a0) != len(a1):
            rebound.append(f"{i} {name} {len(a0)} -> {len(a1)} actions")
    return removed, added, tuple(rebound)


def _now(plan: Plan) -> list[SubTask]:
    """The plan as it stands, as the cognitive models read it at a hook."""
    return [st.frozen() for st in plan.subtasks]


def _frozen(act: PlanAction) -> AtomicAction:
    return AtomicAction(act.id, act.name, act.value, act.on_failure)
