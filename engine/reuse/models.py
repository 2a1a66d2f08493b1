"""The four cognitive models (task, interaction, needs, user) as CLIPS rules via clipspy.

One `CognitiveModels` per session: the rules (rules/*.clp) load once and the robot's
capabilities are asserted once; each task run forgets the last run's facts (templates.clp's
forget-run, a reset that keeps the capabilities) and asserts its own. Python only asserts
facts, slot value by slot value through the C fact builder, and reads `decision` facts back
as engine/decisions.py values slot by slot (engine/reuse/facts.py): user text and world
names are string values, never rule text (tests/test_rules_safety.py).
"""
from __future__ import annotations

import re
from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

import clips
import yaml

from engine import paths
from engine.clock import minutes_of
from engine.decisions import Adaptation, Ask, Decision, GiveUp, Refuse
from engine.errors import IdroError
from engine.reuse.facts import DecisionReader, FactWriter
from engine.reuse.reads import RuleReads
from engine.reuse.routes import RoomGraph, plan_legs, room_graph
from engine.reuse.things import things
from engine.reuse.users import UserStore
from engine.robot import Percepts, RobotStatus, WorldFacts
from engine.rtdl.model import AtomicAction, Case, SubTask
from engine.target import Target
from engine.understand.answers import interpret, load_words
from engine.understand.query import Query

RULE_FILES = ("templates.clp", "task.clp", "interaction.clp", "needs.clp", "user.clp")
REPAIR_RULES = "repair.clp"  # what the models do when recovery runs out; loaded when repairs are on
_RUN_LIMIT = 10_000  # a run that fires this many rules is looping: a bug in the rules
_TRUE, _FALSE = clips.Symbol("TRUE"), clips.Symbol("FALSE")


def load_capabilities(path: Path) -> dict[str, Any]:
    try:
        data = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise IdroError(f"cannot read the robot's capabilities ({exc})", where=str(path)) from exc
    if not isinstance(data, dict):
        raise IdroError("expected a mapping (base, hands, limits, grasp_types, effectors)",
                        where=str(path))
    return data


def capability_facts(caps: Mapping[str, Any]) -> tuple[list[tuple[str, str]],
                                                        list[tuple[str, float]],
                                                        list[tuple[str, str]]]:
    """rules/robot.yaml -> (capability name/value, limit name/number, grasp-type shape/action)."""
    def number(name: str, value: Any) -> float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise IdroError(f"robot capability {name!r} must be a number, not {value!r}",
                            where="robot.yaml")
        return value  # an int stays an int: "2 grippers", not "2.0"

    def dashed(name: str) -> str:
        return str(name).replace("_", "-")

    symbols: list[tuple[str, str]] = []
    limits: list[tuple[str, float]] = []
    if caps.get("base"):
        symbols.append(("base", str(caps["base"])))
    hands = caps.get("hands") or {}
    if "grippers" in hands:
        limits.append(("grippers", number("grippers", hands["grippers"])))
    symbols.append(("multi-fingered-hand", "yes" if hands.get("multi_fingered") else "no"))
    sensors = caps.get("sensors") or {}
    if "ultrasonic" in sensors:
        limits.append(("ultrasonic-sensors", number("ultrasonic", sensors["ultrasonic"])))
    for name, value in (sensors.get("camera") or {}).items():
        limits.append((dashed(name), number(name, value)))
    for name, value in (caps.get("limits") or {}).items():
        limits.append((dashed(name), number(name, value)))
    grasps = [(str(shape), str(action)) for shape, action in (caps.get("grasp_types") or {}).items()]
    symbols.extend(("effector", str(e)) for e in caps.get("effectors") or ())
    return symbols, limits, grasps


_CURRENT = re.compile(r"\(current\s+((?:\([^()]*\)\s*)*)\)")
_NAMED = re.compile(r'\(name\s+"([^"]+)"\)')


def watched_subtasks(texts: Iterable[str]) -> frozenset[str] | None:
    """The sub-task names the rules' `current` patterns match (rules/templates.clp `current`:
    the sub-task about to run); None when a pattern names none (it watches every sub-task)."""
    names: set[str] = set()
    for text in texts:
        body = "\n".join(line.split(";", 1)[0] for line in text.splitlines())
        for m in _CURRENT.finditer(body):
            named = _NAMED.search(m.group(1))
            if named is None:
                if "(turn" in m.group(1):
                    continue  # templates.clp's own bookkeeping: forgetting the last turn's facts
                return None
            names.add(named.group(1))
    return frozenset(names)


# the percepts a `percept` fact (rules/templates.clp) is made of, besides the object's id
PERCEPT_SLOTS = ("found", "kind", "state", "shape")
# the slots start() fills, in the order of its rows (rules/templates.clp)
QUERY_SLOTS = ("text", "category", "obj", "state", "container", "target", "destination", "person",
               "unnamed")
CONTEXT_SLOTS = ("user", "location", "time", "minutes", "noise")
CASE_SLOTS = ("id", "category", "obj", "state", "container")
SUBTASK_SLOTS = ("id", "name", "target", "obj", "case-ref")
ACTION_SLOTS = ("subtask", "id", "name", "value")
USER_SLOTS = ("id", "name", "age", "relation", "manner")
THING_SLOTS = ("id", "kind", "state", "shape", "room", "mass", "hot", "held", "width", "fits-gripper")
DOOR_SLOTS = ("id", "room-a", "room-b", "open")
PLAN_SUBTASK_SLOTS = ("n", "id", "pos", "name", "target", "obj", "done")

class CognitiveModels:
    def __init__(self, rules_dir: Path | None = None, users: UserStore | None = None,
                 capabilities: Mapping | None = None, *,
                 similar: Mapping[frozenset[str], float] | None = None, repairs: bool = True) -> None:
        """`similar`: object kinds alike enough to offer one for the other (the retrieval's
        Object table, cases/features.yaml); `repairs`: load rules/repair.clp."""
        self.rules_dir = Path(rules_dir) if rules_dir else paths.rules_dir()
        self.users = users if users is not None else UserStore(self.rules_dir / "users.yaml")
        caps = capabilities if capabilities is not None else load_capabilities(
            self.rules_dir / "robot.yaml")
        self._caps = capability_facts(caps)  # asserted once: forget-run keeps them
        self._words = load_words(self.rules_dir / "answers.yaml")
        self._env = clips.Environment()
        self.repairs = repairs
        files = RULE_FILES + ((REPAIR_RULES,) if repairs else ())
        for name in files:
            self._env.load(str(self.rules_dir / name))
        texts = [(self.rules_dir / n).read_text(encoding="utf-8") for n in files]
        self._watched = watched_subtasks(texts)
        self._reads = RuleReads(texts)  # the case's and the world's facts a rule can match
        self._put = FactWriter(self._env)
        self._decisions = DecisionReader(self._env)
        self._fact_rows = self._env.find_function("fact-rows")
        self._forget_run = self._env.find_function("forget-run")
        self._forget_plan = self._env.find_function("forget-plan")
        self._env.reset()  # the models' tables (deffacts); then the robot's body, once
        symbols, limits, grasps = self._caps
        for name, value in symbols:
            self._put("capability", name=name, value=value)
        for name, number in limits:
            self._put("limit", name=name, value=number)
        for shape, action in grasps:
            self._put("grasp-type", shape=shape, action=action)
        self._similar: dict[str, set[str]] = {}
        for pair, distance in sorted((similar or {}).items(), key=lambda kv: sorted(kv[0])):
            if len(pair) != 2:
                continue
            a, b = sorted(pair)
            self._similar.setdefault(a, set()).add(b)
            self._similar.setdefault(b, set()).add(a)
            for kind, other in ((a, b), (b, a)):
                self._put("similar-kind", kind=kind, other=other, distance=float(distance))
        self._seen = 0
        self._exhausted = 0  # failures handed to exhausted() in this run: their facts' n
        self._failures: Counter[tuple[int, str]] = Counter()
        self._turn = 0  # counts before_subtask calls in this run
        self._query: Query | None = None
        self._case: Case | None = None
        self._world: WorldFacts | None = None
        self._shown: tuple | None = None  # the plan as CLIPS holds it (plan-subtask facts)
        self.rules_fired = 0  # in this run; explains and pins what the rules did

    # ---- the run --------------------------------------------------------------------------

    def start(self, query: Query, case: Case, world: WorldFacts, *,
              memory: Mapping[str, tuple[str, float]] | None = None) -> list[Decision]:
        self._forget_run()
        self._seen = 0  # the last decision's fact index returned in this run
        self._failures.clear()
        self._exhausted = 0
        self._turn = 0
        self._shown = None
        self._query, self._case, self._world = query, case, world
        self.rules_fired = 0
        put = self._put
        c = query.context
        put.many("query", QUERY_SLOTS, ((query.text, query.task_category, query.obj, query.state,
                                         query.container, query.target, query.destination,
                                         query.person, query.unnamed),))
        put.many("context", CONTEXT_SLOTS, ((c.user, c.location, c.time, minutes_of(c.time), c.noise),))
        self._put_case(case)
        self._put_user(query)
        self._put_world(query, case, world)
        put.many("memory", ("kind", "room", "age"),
                 [(kind, room, float(age)) for kind, (room, age) in sorted((memory or {}).items())])
        return self._run()

    def _put_read(self, template: str, slots: tuple[str, ...], rows: Iterable[Sequence[object]]) -> None:
        """The rows a rule pattern can match (RuleReads: no rule reads a Navigation action)."""
        self._put.many(template, slots, self._reads.matched(template, slots, rows))

    def _put_case(self, case: Case) -> None:
        """The retrieved case, roles bound: its features, sub-tasks and actions, in plan order."""
        put = self._put_read
        put("case", CASE_SLOTS, ((case.id, case.task_category, case.obj, case.object_state,
                                  case.container),))
        put("case-feature", ("name", "value"), [(f.name, f.value) for f in case.context])
        for st in case.subtasks:
            put("subtask", SUBTASK_SLOTS, ((st.id, st.name, st.target, st.obj, st.case_ref or ""),))
            put("action", ACTION_SLOTS, [(st.id, a.id, a.name, a.value) for a in st.actions])
        put("plan-object", ("kind", "state"), ((case.obj, case.object_state),))

    def _put_user(self, query: Query) -> None:
        """The speaker's profile, the recipient's when the command names another member, and
        the speaker's preferences."""
        profile = self.users.get(query.context.user)
        recipient = profile
        if query.person and query.person != profile.id and query.person in self.users.ids():
            recipient = self.users.get(query.person)
        people = (profile,) if recipient is profile else (profile, recipient)  # speaker, receiver
        put = self._put
        put.many("user", USER_SLOTS, [(p.id, p.name, -1 if p.age is None else p.age, p.relation,
                                       p.manner or "") for p in people])
        put.many("recipient", ("id",), ((recipient.id,),))
        put.many("preference", ("user", "key", "value"),
                 [(profile.id, key, value) for key, value in sorted(profile.preferences.items())])

    def _put_world(self, query: Query, case: Case, world: WorldFacts) -> None:
        """The part of the world model the rules reason about (_relevant) and the case's legs
        (engine/reuse/routes.py: each leg's rooms and doors, computed once)."""
        put = self._put_read
        c = query.context
        objects, doors, rooms = _relevant(world, query, case, self._similar)
        put("room", ("id",), [(room,) for room in rooms])
        put("thing", THING_SLOTS, [
            (o.id, o.kind, o.state, o.shape, o.room, float(o.mass), _TRUE if o.hot else _FALSE,
             _TRUE if o.held else _FALSE, float(o.width), _TRUE if o.fits_gripper else _FALSE)
            for o in objects])
        put("door", DOOR_SLOTS, [(d.id, d.rooms[0], d.rooms[1], _TRUE if d.open else _FALSE)
                                 for d in doors])
        put("person", ("id", "room"), sorted(world.people.items()))
        put("robot", ("room",), ((world.robot_room,),))
        for leg in plan_legs(case.subtasks, world, obj=case.obj, state=case.object_state,
                             speaker=c.user, speaker_room=c.location):
            put("leg", ("subtask", "from", "to"), ((leg.subtask, leg.start, leg.goal),))
            put("leg-door", ("subtask", "door", "hop"),
                [(leg.subtask, door, hop) for hop, door in enumerate(leg.doors, 1)])

    def before_subtask(self, subtask: SubTask, *, plan: Sequence[SubTask] | None = None,
                       done: int = 0) -> list[Decision]:
        """Grasp type and typed grasp before Grasp_object; hand-over manner before Handover.

        Every hook takes the plan as it stands (`plan`, of which the first `done` sub-tasks
        are done) and shows it to the rules as plan-subtask facts; None keeps the last shown."""
        self._require_run()
        self._show_plan(plan, done)
        # The rules forget the previous sub-task (templates.clp): Python retracting facts it
        # holds leaves CLIPS garbage that is reported when the environment is destroyed.
        self._turn += 1
        put = self._put
        put.many("current", ("subtask", "name", "target", "obj", "turn"),
                 ((subtask.id, subtask.name, subtask.target, subtask.obj, self._turn),))
        put.many("current-action", ("subtask", "id", "name", "value", "turn"),
                 [(subtask.id, a.id, a.name, a.value, self._turn) for a in subtask.actions])
        return self._run()

    def watches(self, name: str) -> bool:
        """Whether a rule watches the sub-task `name` as the current one (a `current` pattern
        naming it, or naming none): for the others before_subtask has nothing to decide."""
        return self._watched is None or name in self._watched

    @staticmethod
    def reads(percepts: Percepts) -> bool:
        """Whether `percepts` say something the rules' `percept` facts hold: whether a thing was
        found, and its kind, state or shape. Other percepts (a grip force, a door's angle)
        need no round trip to the models."""
        return any(k in percepts for k in PERCEPT_SLOTS)

    def perceived(self, subtask: SubTask, action: AtomicAction, percepts: Percepts, *,
                  plan: Sequence[SubTask] | None = None, done: int = 0) -> list[Decision]:
        """What sensing found, e.g. a can where the plan expects a glass (Fig. 7, step 5)."""
        self._require_run()
        self._show_plan(plan, done)
        known = next((o for o in self._world.objects if o.id == percepts.get("object")), None)

        def field(name: str) -> str:
            value = percepts.get(name)
            if value in (None, "") and known is not None:
                value = getattr(known, name)
            return "" if value is None else str(value)

        self._put("percept",
            subtask=subtask.id, action=action.name,
            found=_TRUE if percepts.get("found", True) else _FALSE,
            object=str(percepts.get("object") or ""), kind=field("kind"), state=field("state"),
            shape=field("shape"), room=field("room"))
        return self._run()

    def answered(self, ask: Ask, text: str, *, plan: Sequence[SubTask] | None = None,
                 done: int = 0) -> list[Decision]:
        """The user's plain-words answer, understood (engine/understand/answers.py), then decided on."""
        self._require_run()
        self._show_plan(plan, done)
        if ask.topic == "which-object":
            vocabulary = set(self._world.kinds)
            vocabulary |= {self._case.obj, self._query.obj}
        else:  # the states the world has, and those the question is about ("a glass please")
            vocabulary = {o.state for o in self._world.objects} | set(ask.options)
            vocabulary |= {self._case.object_state, self._query.state}
        vocabulary.discard("")
        reading = interpret(text, ask, sorted(vocabulary), words=self._words)
        self._put("answer", question=ask.id, topic=ask.topic, polarity=reading.polarity,
                                      value=reading.value or "", text=text)
        return self._run()

    def exhausted(self, subtask: SubTask, action: AtomicAction, reason: str, *, failure: str = "",
                  obj: str = "", repairs: int = 0, plan: Sequence[SubTask] | None = None,
                  done: int = 0, status: RobotStatus | None = None,
                  world: WorldFacts | None = None) -> list[Decision]:
        """A recovery route ran out: the task model may repair the plan from the robot's state
        now (rules/repair.clp), else the interaction model asks to try again or gives up.

        failure: the body's failure kind; obj: the object kind the plan handles; repairs: how
        many this run has made; plan: the plan as it stands, numbered by this failure's n (done:
        how many of its sub-tasks are done); status, world: the robot now."""
        self._require_run()
        self._failures[(subtask.id, action.name)] += 1
        self._exhausted += 1
        n = self._exhausted
        put = self._put
        put("failure", subtask=subtask.id, action=action.name, reason=reason,
            count=self._failures[(subtask.id, action.name)], n=n, kind=failure,
            target=subtask.target, obj=obj, value=action.value, repairs=repairs,
            **{"subtask-name": subtask.name})
        if status is not None:
            held = next((o.kind for o in (world.objects if world else ()) if o.id == status.holding), "")
            put("robot-now", n=n, room=status.room, holding=status.holding or "",
                **{"holding-kind": held})
        self._show_plan(plan, done)
        if world is not None and status is not None and status.room in world.rooms:
            graph = room_graph(world)
            for room in world.rooms:
                try:
                    hops = len(graph.route(status.room, room)) - 1
                except IdroError:
                    continue  # no way there: not a room to search
                put("room-distance", n=n, room=room, hops=hops)
            stuck = Target.parse(subtask.target)
            if failure == "stuck" and stuck.is_door:
                door = stuck.name
                around = RoomGraph(replace(world, doors=tuple(d for d in world.doors if d.id != door)))
                for room in world.rooms:
                    try:
                        around.route(status.room, room)
                    except IdroError:
                        continue
                    put("reachable-without", n=n, door=subtask.target, room=room)
            for o in world.objects:  # what the robot's world model has now (a search updates it)
                if o.kind in self._similar.get(obj, ()) or o.kind == obj:
                    put("thing", id=o.id, kind=o.kind, state=o.state, shape=o.shape, room=o.room,
                        mass=float(o.mass), hot=_TRUE if o.hot else _FALSE,
                        held=_TRUE if o.held else _FALSE)
        return self._run()

    def finished(self, success: bool, *, plan: Sequence[SubTask] | None = None,
                 done: int = 0) -> list[Decision]:
        """User-model learning: set-preference decisions, which the task manager hands to the
        session to persist (one place: the session's UserStore)."""
        self._require_run()
        self._show_plan(plan, done)
        self._put("outcome", success=_TRUE if success else _FALSE)
        return self._run()

    def facts(self) -> list[str]:
        """The working memory as CLIPS prints it, one fact a line (for explanations)."""
        flat, out, i = list(self._fact_rows()), [], 0
        while i < len(flat):
            relation, n = flat[i + 1], flat[i + 2]
            i += 3
            slots = []
            for _ in range(n):
                name, multi = flat[i], flat[i + 1]
                if multi:
                    count = flat[i + 2]
                    values = flat[i + 3:i + 3 + count]
                    i += 3 + count
                else:
                    values = [flat[i + 2]]
                    i += 3
                slots.append(f"({' '.join([str(name), *map(_clips_text, values)])})")
            out.append(f"({' '.join([str(relation), *slots])})")
        return out

    def _show_plan(self, plan: Sequence[SubTask] | None, done: int) -> None:
        """The plan as it stands, as plan-subtask facts numbered by the failures so far: the
        old ones retracted and these asserted, when they differ from what CLIPS holds."""
        if plan is None:
            return
        n = self._exhausted
        shown = (n, done, tuple((st.id, st.name, st.target, st.obj) for st in plan))
        if shown == self._shown:
            return
        if self._shown is not None:  # start's forget-run left none
            self._forget_plan()
        self._shown = shown
        self._put.many("plan-subtask", PLAN_SUBTASK_SLOTS, [
            (n, sid, pos, name, target, obj, _TRUE if pos < done else _FALSE)
            for pos, (sid, name, target, obj) in enumerate(shown[2])])

    # ---- reading decisions back -----------------------------------------------------------

    def _require_run(self) -> None:
        if self._case is None:
            raise RuntimeError("CognitiveModels.start() must begin a run first")

    def _run(self) -> list[Decision]:
        fired = self._env.run(_RUN_LIMIT)
        if fired >= _RUN_LIMIT:
            raise RuntimeError(f"the cognitive models fired {fired} rules: a loop in rules/*.clp")
        self.rules_fired += fired
        if not fired:  # only a rule asserts a decision
            return []
        rows = self._decisions.after(self._seen)
        if rows:
            self._seen = max(r[0] for r in rows)
        rows.sort(key=lambda r: (-r[1], r[3], r[0]))  # salience, rule name, fact index
        return [_decision(str(model), str(rule), str(kind), str(change), str(why), args, options)
                for _, _, model, rule, kind, change, why, args, options in rows]


def _clips_text(value: object) -> str:
    """A slot value as CLIPS writes it: strings quoted and escaped, symbols and numbers bare."""
    if isinstance(value, clips.Symbol) or not isinstance(value, str):
        return str(value)
    return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _decision(model: str, rule: str, kind: str, change: str, why: str, pairs: tuple,
              options: tuple) -> Decision:
    args = {str(k): str(v) for k, v in zip(pairs[::2], pairs[1::2], strict=True)}
    if kind == "ask":
        return Ask(model=model, rule=rule, id=args["id"], text=change, topic=args["topic"],
                   why=why, options=tuple(str(o) for o in options))
    if kind == "refuse":
        return Refuse(model=model, rule=rule, reason=change)
    if kind == "give-up":
        return GiveUp(model=model, rule=rule, reason=change)
    return Adaptation(model=model, rule=rule, kind=kind, change=change, why=why, args=args)


def _relevant(world: WorldFacts, query: Query, case: Case,
              similar: Mapping[str, set[str]] | None = None) -> tuple[list, list, list]:
    """The part of the world the rules reason about: objects of the kinds the task handles
    (or held, or alike enough to offer instead), and the doors and rooms on the robot's route
    (its room -> the object's -> the user's), plus rooms the case names as targets.

    Asserting a whole house (1,000 objects, 100 rooms) would make every run pay for what no
    rule looks at; the route comes from engine/reuse/routes.py. Unreachable rooms keep everything.
    """
    kinds = {k for k in (query.obj, case.obj) if k}
    alike = set().union(*((similar or {}).get(k, set()) for k in kinds)) - kinds
    index = things(world)
    objects = index.of(kinds, held=True)
    objects += [o for o in index.of(alike) if not o.held]
    if len(world.doors) <= 8:
        return objects, list(world.doors), list(world.rooms)
    graph = room_graph(world)
    stops = [world.robot_room, *sorted({o.room for o in objects})]
    person = world.people.get(query.person or query.context.user)
    stops += [r for r in (person, query.target, query.destination) if r and graph.has(r)]
    on_route: set[str] = set()
    rooms: set[str] = set(stops)
    try:
        for a, b in zip(stops, stops[1:], strict=False):
            leg = graph.route(a, b)
            rooms.update(leg)
            on_route.update(d.id for d in graph.doors_on(leg))
    except IdroError:
        return objects, list(world.doors), list(world.rooms)
    rooms.update(st.target for st in case.subtasks if graph.has(st.target))
    return (objects, [d for d in world.doors if d.id in on_route],
            [r for r in world.rooms if r in rooms])


class Replay:
    """The cognitive models switched off (an ablation of the learning-curve benchmark): every
    call decides nothing, so the retrieved case runs as written."""

    rules_fired = 0

    def start(self, query: Query, case: Case, world: WorldFacts, *,
              memory: Mapping[str, tuple[str, float]] | None = None) -> list[Decision]:
        return []

    def before_subtask(self, subtask: SubTask, *, plan: Sequence[SubTask] | None = None,
                       done: int = 0) -> list[Decision]:
        return []

    def watches(self, name: str) -> bool:
        return False

    def perceived(self, subtask: SubTask, action: AtomicAction, percepts: Percepts, *,
                  plan: Sequence[SubTask] | None = None, done: int = 0) -> list[Decision]:
        return []

    @staticmethod
    def reads(percepts: Percepts) -> bool:
        return False

    def answered(self, ask: Ask, text: str, *, plan: Sequence[SubTask] | None = None,
                 done: int = 0) -> list[Decision]:
        return []

    def exhausted(self, subtask: SubTask, action: AtomicAction, reason: str, *, failure: str = "",
                  obj: str = "", repairs: int = 0, plan: Sequence[SubTask] | None = None,
                  done: int = 0, status: RobotStatus | None = None,
                  world: WorldFacts | None = None) -> list[Decision]:
        return []

    def finished(self, success: bool, *, plan: Sequence[SubTask] | None = None,
                 done: int = 0) -> list[Decision]:
        return []
