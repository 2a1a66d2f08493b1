"""The plan as a py_trees tree that runs on any `Robot` (engine/robot.py): same shape as the
BehaviorTree.CPP export (engine/export/tree.py), one behaviour per leaf.

A leaf's `initialise` starts its action on a worker thread (the Robot's `execute` blocks),
`update` polls it without blocking, and `terminate` on an interruption cancels the action and
waits for the body to stop. Dialogue leaves ask through the `Interaction` seam the same way.
"""
from __future__ import annotations

import itertools
import time
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass, field

import py_trees
from py_trees.common import Access, Status

from engine import events as ev
from engine.decisions import Ask
from engine.execute.interaction import Interaction
from engine.export import tree as t
from engine.export.model import ExportPlan
from engine.robot import ActionRequest, Outcome, Robot
from engine.rtdl.taxonomy import Taxonomy
from engine.understand.answers import interpret

_trees = itertools.count(1)  # each tree its own blackboard namespace


def yes(text: str) -> bool | None:
    """A yes/no answer read as the session reads one."""
    reading = interpret(text, Ask("interaction", "", "yes-no", text, "yes-no"))
    return {"yes": True, "no": False}.get(reading.polarity)


@dataclass
class Body:
    """What the leaves share: the robot, the person, one worker thread, and the log of what ran."""

    robot: Robot | None  # None: a tree only to draw
    interaction: Interaction | None = None
    read_yes: Callable[[str], bool | None] = yes
    log: list[tuple[int, int, str, str]] = field(default_factory=list)  # subtask, id, action, status
    asked: list[str] = field(default_factory=list)  # the models' questions the tree put (not steps)
    pool: ThreadPoolExecutor = field(default_factory=lambda: ThreadPoolExecutor(1, "idro-bt"))

    def start(self, fn: Callable[[], Outcome]) -> Future[Outcome]:
        return self.pool.submit(fn)


class PlanFacts(py_trees.behaviour.Behaviour):
    """Writes the plan's state and user to the tree's blackboard (BehaviorTree.CPP: a Script)."""

    def __init__(self, name: str, namespace: str, facts: tuple[tuple[str, str], ...]) -> None:
        super().__init__(name)
        self.facts = facts
        self.board = self.attach_blackboard_client(name, namespace=namespace)
        for key, _ in facts:
            self.board.register_key(key, access=Access.WRITE)

    def update(self) -> Status:
        for key, value in self.facts:
            self.board.set(key, value)
        return Status.SUCCESS


class Action(py_trees.behaviour.Behaviour):
    """One atomic action: started in `initialise`, polled in `update`, stopped in `terminate`."""

    def __init__(self, node: t.Node, plan: ExportPlan, body: Body, namespace: str, on_robot: bool) -> None:
        super().__init__(node.name)
        assert node.step is not None and node.part is not None
        self.step, self.part, self.plan, self.body, self.on_robot = node.step, node.part, plan, body, on_robot
        self.board = self.attach_blackboard_client(node.name, namespace=namespace)
        for key in ("state", "user"):
            self.board.register_key(key, access=Access.READ)
        self.future: Future[Outcome] | None = None

    def initialise(self) -> None:
        self.future = self.body.start(self._robot if self.on_robot else self._dialogue)

    def update(self) -> Status:
        if self.future is None or not self.future.done():
            return Status.RUNNING
        outcome = self.future.result()
        if self.step.asked_by:  # a question the models asked in the run: no step of the plan
            self.body.asked.append(self.step.value)
        else:
            self.body.log.append((self.step.subtask, self.step.id, self.step.name,
                                  "completed" if outcome.ok else "failed"))
        self.feedback_message = outcome.reason
        return Status.SUCCESS if outcome.ok else Status.FAILURE

    def terminate(self, new_status: Status) -> None:
        if new_status == Status.INVALID and self.future is not None and not self.future.done():
            assert self.body.robot is not None
            self.body.robot.cancel()  # interrupted: the action fails with 'cancelled'
            self.future.result()  # and the body has stopped before the tree goes on
        self.future = None

    def _robot(self) -> Outcome:
        assert self.body.robot is not None
        return self.body.robot.execute(ActionRequest(
            action=self.step.name, value=self.step.value, subtask=self.part.name, target=self.part.target,
            obj=self.part.obj or self.plan.obj, state=self.board.get("state"), user=self.board.get("user")))

    def _dialogue(self) -> Outcome:
        name, text = self.step.name, self.step.value
        if name in ("PromptToUserText", "PromptToUserVoice"):
            return Outcome(True)
        if self.body.interaction is None:
            return Outcome(False, "no one to ask")
        answer = self.body.interaction.ask(ev.Question(f"bt-{self.step.key}", text or "What should I do?",
                                                       "interaction", self.step.asked_by or name))
        if answer is None:
            return Outcome(False, "no answer")
        if name != "AskUserConfirmation":
            return Outcome(True, "", {"answer": answer})
        agreed = self.body.read_yes(answer)
        if self.step.answer:  # a question the run asked: go on when the answer reads as it did then
            same = agreed is not None and agreed == self.body.read_yes(self.step.answer)
            return Outcome(same, "" if same else "answered otherwise than in the run", {"answer": answer})
        return Outcome(bool(agreed), "" if agreed else "the user declined", {"answer": answer})


class SafeStop(py_trees.behaviour.Behaviour):
    def __init__(self, name: str, body: Body) -> None:
        super().__init__(name)
        self.body = body
        self.future: Future[Outcome] | None = None

    def initialise(self) -> None:
        assert self.body.robot is not None
        self.future = self.body.start(self.body.robot.safe_stop)

    def update(self) -> Status:
        if self.future is None or not self.future.done():
            return Status.RUNNING
        return Status.SUCCESS if self.future.result().ok else Status.FAILURE


def to_pytrees(plan: ExportPlan, body: Body, taxonomy: Taxonomy) -> py_trees.behaviour.Behaviour:
    """The plan's tree as py_trees behaviours bound to `body`."""
    namespace = f"/idro/tree{next(_trees)}"

    def make(node: t.Node) -> py_trees.behaviour.Behaviour:
        if node.kind in (t.SEQUENCE, t.FALLBACK):
            kind = py_trees.composites.Sequence if node.kind == t.SEQUENCE else py_trees.composites.Selector
            return kind(node.name, memory=True, children=[make(c) for c in node.children])
        if node.kind == t.RETRY:
            return py_trees.decorators.Retry(node.name, make(node.children[0]), num_failures=node.attempts)
        if node.kind == t.FACTS:
            return PlanFacts(node.name, namespace, node.facts)
        if node.kind == t.SAFE_STOP:
            return SafeStop(node.name, body)
        if node.kind == t.FAILURE:
            return py_trees.behaviours.Failure(node.name)
        assert node.step is not None
        spec = taxonomy.actions.get(node.step.name)
        return Action(node, plan, body, namespace, on_robot=spec is None or spec.on_robot)

    return make(t.build(plan))


def release(root: py_trees.behaviour.Behaviour) -> None:
    """Take the tree's keys and clients off py_trees' process-wide blackboard (a process that
    builds many trees would otherwise keep them all)."""
    for behaviour in root.iterate():
        for client in behaviour.blackboards:
            client.unregister(clear=True)


def tick(root: py_trees.behaviour.Behaviour, period: float = 0.002, timeout: float = 600.0) -> Status:
    """Tick until the tree ends (SUCCESS or FAILURE); `timeout` wall seconds bound a stuck body."""
    tree = py_trees.trees.BehaviourTree(root)
    deadline = time.monotonic() + timeout
    while True:
        tree.tick()
        if root.status in (Status.SUCCESS, Status.FAILURE):
            return root.status
        if time.monotonic() > deadline:
            root.stop(Status.INVALID)  # every running leaf's terminate: the action is cancelled
            return Status.FAILURE
        time.sleep(period)


def replay(plan: ExportPlan, robot: Robot, taxonomy: Taxonomy,
           interaction: Interaction | None = None) -> tuple[str, Body]:
    """Run the plan's py_trees tree on `robot`: "success" | "failed", and the body's log of what
    ran (`log`) and what it asked (`asked`)."""
    body = Body(robot, interaction)
    root = to_pytrees(plan, body, taxonomy)
    try:
        status = tick(root)
    finally:
        body.pool.shutdown(wait=True)
        release(root)
    return ("success" if status == Status.SUCCESS else "failed"), body


def describe(plan: ExportPlan, taxonomy: Taxonomy) -> str:
    """The tree as py_trees draws it in text."""
    root = to_pytrees(plan, Body(None), taxonomy)
    try:
        return py_trees.display.unicode_tree(root, show_status=False)
    finally:
        release(root)


MODULE = '''"""py_trees tree of the IDRO plan {case_id} ({source}), written by `idro export`.

    from {module_name} import create_tree
    root = create_tree(robot)   # any engine.robot.Robot, e.g. sim.SimRobot or a ROS 2 adapter
    engine.export.pytrees.tick(root)

Run it (`python {module_name}.py`) to draw the tree. It needs IDRO's engine package on the path.
"""
from engine.export.model import from_dict
from engine.export.pytrees import Body, describe, to_pytrees
from engine.rtdl.taxonomy import Taxonomy

PLAN = {plan}


def create_tree(robot, interaction=None):
    """The tree bound to `robot` (and `interaction` for its questions); tick it with pytrees.tick."""
    return to_pytrees(from_dict(PLAN), Body(robot, interaction), Taxonomy.load())


if __name__ == "__main__":
    print(describe(from_dict(PLAN), Taxonomy.load()))
'''


def to_module(plan: ExportPlan, module_name: str = "idro_bt") -> str:
    """A Python module that builds the plan's py_trees tree (`create_tree(robot)`)."""
    import pprint

    from engine.export.model import to_dict

    return MODULE.format(case_id=plan.case_id, source=plan.source, module_name=module_name,
                         plan=pprint.pformat(to_dict(plan), width=100, sort_dicts=False))
