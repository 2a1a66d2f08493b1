"""Headless scenario scripts (BRIEF.md section 2): load, validate, and replay them.

A scenario names the user, the context, optionally the world and injected faults, and a
list of turns: `say` (a command), `answer` (the reply to the robot's next question) and
`teach` (a text demonstration). Every mistake in a file is one IdroError line naming the
file, the YAML line when known, the field path (`turns[2].teach`) and the fix.
"""
from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from engine.clock import hhmm, is_hhmm
from engine.errors import IdroError
from engine.events import Question
from engine.files import read_regular
from engine.paths import is_world_path, rules_dir
from engine.understand.query import Context
from engine.yamlfile import bounded, load_yaml

MAX_BYTES = 1 << 20  # a scenario is a short script; anything bigger is a mistake
MAX_NODES = 20_000  # YAML nodes (keys, values, items): the shipped scenarios have under 100
MAX_TURNS = 1_000
MAX_STEPS = 100  # steps of one taught demonstration
FAULT_KINDS = ("slip", "blocked_path", "moved_object", "missing_object", "stuck_door")
# the field each kind of fault cannot do without, and what it holds (sim/faults.py reads them)
_FAULT_NEEDS = {"moved_object": ("object", "OBJECT_ID"), "missing_object": ("object", "OBJECT_ID"),
                "stuck_door": ("door", "DOOR_ID")}
NOISE_LEVELS = ("calm", "normal", "noisy")
OUTCOMES = ("success", "failed", "aborted", "refused")
_TOP_KEYS = ("user", "context", "world", "faults", "turns", "name", "description", "expect")
_CONTEXT_KEYS = ("location", "time", "noise")
_EXPECT_KEYS = ("outcome", "asks", "retained")
_ID = re.compile(r"^[A-Za-z][A-Za-z0-9_-]*$")


@dataclass(frozen=True)
class Say:
    text: str


@dataclass(frozen=True)
class Answer:
    text: str


@dataclass(frozen=True)
class Teach:
    steps: tuple[str, ...]


Turn = Say | Answer | Teach


@dataclass(frozen=True)
class Scenario:
    user: str
    context: Context
    world: str | Mapping[str, Any]
    faults: tuple[Mapping[str, Any], ...]
    turns: tuple[Turn, ...]
    name: str
    description: str = ""
    expect: Mapping[str, Any] = field(default_factory=dict)
    source: str = ""


def load_scenario(path: Path) -> Scenario:
    """Read and validate a scenario file; any problem is one IdroError line."""
    path = Path(path)
    where = str(path)
    raw = read_regular(path, limit=MAX_BYTES, what="the scenario (a short script, at most 1 MiB)")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise IdroError(f"not UTF-8 text (byte {exc.start}); save the file as UTF-8",
                        where=where) from None
    data = _safe_load(text, where)
    try:
        return parse_scenario(data, where, default_name=path.stem)
    except IdroError as exc:
        raise _with_line(exc, text, where) from None


def parse_scenario(data: Any, source: str, *, default_name: str = "") -> Scenario:
    """Validate already-loaded YAML data (`source` names it in errors)."""
    v = _Validator(source)
    if not isinstance(data, Mapping):
        v.fail("", f"the top level must be a mapping with `user` and `turns`, not {_kind(data)}")
    v.keys(data, "", _TOP_KEYS)
    user = v.identifier(data, "user", required=True)
    context = v.context(data.get("context"), user)
    world = v.world(data.get("world", "default"))
    faults = v.faults(data.get("faults", []))
    turns = v.turns(data.get("turns"))
    name = v.text(data, "name") or default_name or Path(source).stem
    description = v.text(data, "description")
    expect = v.expect(data.get("expect", {}))
    return Scenario(user=user, context=context, world=world, faults=faults, turns=turns,
                    name=name, description=description, expect=expect, source=source)


class ScriptedInteraction:
    """The Interaction seam over a scenario's turns, one shared cursor for all three calls.

    `next_command()` gives the next `say` (None at the end); `ask()` consumes the next turn
    only if it is an `answer`; `demonstrate()` only if it is a `teach`. A question with no
    scripted answer is kept in `unanswered` (the Question) so the runner can say which one it was.
    """

    def __init__(self, turns: Sequence[Turn]) -> None:
        self.turns = tuple(turns)
        self.cursor = 0
        self.unanswered: Question | None = None
        self.skipped: list[Turn] = []  # answer/teach turns no question consumed

    def next_command(self) -> str | None:
        while self.cursor < len(self.turns):
            turn = self.turns[self.cursor]
            self.cursor += 1
            if isinstance(turn, Say):
                return turn.text
            self.skipped.append(turn)
        return None

    def ask(self, question: Question | str) -> str | None:
        turn = self._peek()
        if isinstance(turn, Answer):
            self.cursor += 1
            return turn.text
        self.unanswered = question if isinstance(question, Question) else Question("", str(question))
        return None

    def demonstrate(self, prompt: str) -> list[str] | None:
        turn = self._peek()
        if isinstance(turn, Teach):
            self.cursor += 1
            return list(turn.steps)
        self.unanswered = Question("teach", prompt, rule="ask-for-demonstration")
        return None

    @property
    def finished(self) -> bool:
        return self.cursor >= len(self.turns)

    def _peek(self) -> Turn | None:
        return self.turns[self.cursor] if self.cursor < len(self.turns) else None


# ---- validation ---------------------------------------------------------------------------


class _Validator:
    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, path: str, message: str) -> None:
        raise IdroError(f"{path}: {message}" if path else message, where=self.source)

    def keys(self, data: Mapping, path: str, allowed: Sequence[str]) -> None:
        for key in data:
            if key not in allowed:
                shown = str(key) if _ID.fullmatch(str(key)) else _show(key)  # no raw line breaks
                here = f"{path}.{shown}" if path else shown
                self.fail(here, f"unknown key {_show(key)}; allowed: {', '.join(allowed)}")

    def text(self, data: Mapping, key: str, path: str = "") -> str:
        value = data.get(key, "")
        here = f"{path}.{key}" if path else key
        if value is None:
            return ""
        if not isinstance(value, str):
            self.fail(here, f"must be text, not {_kind(value)}; quote it")
        return value.strip()

    def identifier(self, data: Mapping, key: str, *, required: bool) -> str:
        if key not in data:
            if required:
                self.fail(key, f"missing; add `{key}: ID` (a profile id from rules/users.yaml)")
            return ""
        value = data[key]
        if not isinstance(value, str) or not _ID.match(value):
            self.fail(key, f"must be a profile id such as `son`, not {_show(value)}")
        return value

    def context(self, ctx: Any, user: str) -> Context:
        if ctx is None:
            return Context(user=user)
        if not isinstance(ctx, Mapping):
            self.fail("context", f"must be a mapping (location, time, noise), not {_kind(ctx)}")
        self.keys(ctx, "context", _CONTEXT_KEYS)
        location = self.text(ctx, "location", "context")
        time = ctx.get("time", "")
        if isinstance(time, int) and not isinstance(time, bool):
            # YAML 1.1 reads an unquoted 01:00 as a base-60 number (60); show the fix
            self.fail("context.time", f"read as the number {time}; quote it: time: \"HH:MM\"")
        time = self.text(ctx, "time", "context")
        if time and not is_hhmm(time):
            self.fail("context.time", f"{_show(time)} is not a 24-hour time; write it as \"HH:MM\"")
        time = hhmm(time)
        noise = self.text(ctx, "noise", "context") or "calm"
        if noise not in NOISE_LEVELS:
            self.fail("context.noise", f"{_show(noise)} is not one of {', '.join(NOISE_LEVELS)}")
        return Context(user=user, location=location, time=time, noise=noise)

    def world(self, world: Any) -> str | Mapping[str, Any]:
        """A shipped world's name, a world file's path (relative to the scenario file: made
        absolute here), or a mapping whose `base:` is either."""
        if isinstance(world, str) and world.strip():
            return self._world_ref(world.strip())
        if isinstance(world, Mapping):
            for key in world:
                if not isinstance(key, str):
                    self.fail("world", f"keys must be text, not {_show(key)}")
            base = world.get("base", "default")
            if not isinstance(base, str) or not base.strip():
                self.fail("world.base", f"must be a world name such as `default` or a world file's "
                          f"path, not {_show(base)}")
            return {**world, "base": self._world_ref(base.strip())} if "base" in world else dict(world)
        self.fail("world", f"must be a world name, a world file's path or a mapping with `base:`, "
                  f"not {_show(world)}")
        raise AssertionError  # unreachable

    def _world_ref(self, ref: str) -> str:
        if not is_world_path(ref):
            return ref
        path = Path(ref).expanduser()
        if not path.is_absolute() and self.source and Path(self.source).parent.is_dir():
            path = Path(self.source).parent / path
        return str(path.resolve())

    def faults(self, faults: Any) -> tuple[Mapping[str, Any], ...]:
        if faults is None:
            return ()
        if not isinstance(faults, list):
            self.fail("faults", f"must be a list of mappings, not {_kind(faults)}")
        actions = _taxonomy_actions()
        out = []
        for i, fault in enumerate(faults):
            here = f"faults[{i}]"
            if not isinstance(fault, Mapping):
                self.fail(here, f"must be a mapping like {{action: NAME, times: N}}, not {_kind(fault)}")
            for key in fault:
                if not isinstance(key, str):
                    self.fail(here, f"keys must be text, not {_show(key)}")
            has_action, has_kind = "action" in fault, "kind" in fault
            if has_action == has_kind:
                self.fail(here, "give exactly one of `action: NAME` or `kind: "
                          + "|".join(FAULT_KINDS) + "`")
            if has_action:
                name = fault["action"]
                if not isinstance(name, str) or (actions and name not in actions):
                    hint = _closest(str(name), actions)
                    self.fail(f"{here}.action", f"{_show(name)} is not a taxonomy action"
                              + (f"; did you mean {hint}?" if hint else "; see rules/taxonomy.yaml"))
            else:
                kind = fault["kind"]
                if kind not in FAULT_KINDS:
                    self.fail(f"{here}.kind", f"{_show(kind)} is not one of {', '.join(FAULT_KINDS)}")
                need = _FAULT_NEEDS.get(kind)
                if need and not (isinstance(fault.get(need[0]), str) and fault[need[0]].strip()):
                    self.fail(f"{here}.{need[0]}", f"a {kind} fault needs `{need[0]}: {need[1]}`")
            if "times" in fault:  # absent: the sim's default (1; for lasting kinds, always)
                times = fault["times"]
                if isinstance(times, bool) or not isinstance(times, int) or times < 1:
                    self.fail(f"{here}.times", f"must be a positive whole number, not {_show(times)}")
            out.append(dict(fault))
        return tuple(out)

    def turns(self, turns: Any) -> tuple[Turn, ...]:
        if turns is None:
            self.fail("turns", "missing; add a list such as `turns: [say: Bring me a coke]`")
        if not isinstance(turns, list) or not turns:
            self.fail("turns", f"must be a non-empty list of say/answer/teach, not {_show(turns)}")
        if len(turns) > MAX_TURNS:
            self.fail("turns", f"has {len(turns)} turns, over the {MAX_TURNS} a scenario may have; "
                      "split it into several scenarios")
        out: list[Turn] = []
        for i, turn in enumerate(turns):
            here = f"turns[{i}]"
            if not isinstance(turn, Mapping) or len(turn) != 1:
                self.fail(here, f"must be one of `say: TEXT`, `answer: TEXT`, `teach: [STEP, ...]`,"
                          f" not {_show(turn)}")
            ((key, value),) = turn.items()
            if key == "say":
                if not isinstance(value, str) or not value.strip():
                    self.fail(f"{here}.say", f"must be the command as text, not {_show(value)}")
                out.append(Say(value.strip()))
            elif key == "answer":
                out.append(Answer(self._answer(value, f"{here}.answer")))
            elif key == "teach":
                if not isinstance(value, list) or not value:
                    self.fail(f"{here}.teach", f"must be a non-empty list of steps, not {_show(value)}")
                if len(value) > MAX_STEPS:
                    self.fail(f"{here}.teach", f"has {len(value)} steps, over the {MAX_STEPS} one "
                              "demonstration may have; teach a shorter task")
                steps = []
                for j, step in enumerate(value):
                    if not isinstance(step, str) or not step.strip():
                        self.fail(f"{here}.teach[{j}]", f"must be a step in plain words, not {_show(step)}")
                    steps.append(step.strip())
                out.append(Teach(tuple(steps)))
            else:
                self.fail(f"{here}.{key}", f"unknown turn {_show(key)}; use say, answer or teach")
        if not any(isinstance(t, Say) for t in out):
            self.fail("turns", "has no `say:` turn; a scenario starts with a command")
        return tuple(out)

    def _answer(self, value: Any, here: str) -> str:
        if isinstance(value, bool):  # YAML 1.1 reads unquoted yes/no/on/off as booleans
            return "yes" if value else "no"
        if isinstance(value, int | float):
            return str(value)
        if not isinstance(value, str) or not value.strip():
            self.fail(here, f"must be the user's reply as text, not {_show(value)}")
        return value.strip()

    def expect(self, expect: Any) -> Mapping[str, Any]:
        if expect is None:
            return {}
        if not isinstance(expect, Mapping):
            self.fail("expect", f"must be a mapping (outcome, asks, retained), not {_kind(expect)}")
        self.keys(expect, "expect", _EXPECT_KEYS)
        if "outcome" in expect and expect["outcome"] not in OUTCOMES:
            self.fail("expect.outcome", f"{_show(expect['outcome'])} is not one of {', '.join(OUTCOMES)}")
        asks = expect.get("asks", 0)
        if isinstance(asks, bool) or not isinstance(asks, int) or asks < 0:
            self.fail("expect.asks", f"must be a whole number of questions, not {_show(asks)}")
        if "retained" in expect and not isinstance(expect["retained"], bool):
            self.fail("expect.retained", f"must be true or false, not {_show(expect['retained'])}")
        return dict(expect)


# ---- helpers ------------------------------------------------------------------------------


def _safe_load(text: str, where: str) -> Any:
    """YAML with bounded aliases and no key given twice (engine/yamlfile.py)."""
    return load_yaml(text, where, what="the scenario", max_nodes=MAX_NODES)


def _with_line(exc: IdroError, text: str, where: str) -> IdroError:
    """Re-issue a validation error with the YAML line of its field path, when found."""
    message = str(exc)
    body = message[len(where) + 2:] if message.startswith(where + ": ") else message
    path = body.split(":", 1)[0] if ":" in body else ""
    line = _line_of(text, path)
    return IdroError(body, where=f"{where}:{line}" if line else where)


_PATH_PART = re.compile(r"([^.\[\]]+)|\[(\d+)\]")


def _line_of(text: str, path: str) -> int | None:
    if not path or " " in path:
        return None
    try:
        node = yaml.compose(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    except (yaml.YAMLError, RecursionError):
        return None
    line = None
    for key, index in _PATH_PART.findall(path):
        if node is None:
            break
        line = node.start_mark.line + 1
        if key and isinstance(node, yaml.MappingNode):
            node = next((v for k, v in node.value if getattr(k, "value", None) == key), None)
            if node is None:  # an unknown key: point at the key itself
                return line
        elif index and isinstance(node, yaml.SequenceNode) and int(index) < len(node.value):
            node = node.value[int(index)]
        else:
            break
    if node is not None:
        line = node.start_mark.line + 1
    return line


_ACTIONS: frozenset[str] | None = None


def _taxonomy_actions() -> frozenset[str]:
    """The atomic-action names a fault may name (rules/taxonomy.yaml)."""
    global _ACTIONS
    if _ACTIONS is None:
        try:
            from engine.rtdl.taxonomy import Taxonomy  # type: ignore[import-not-found]

            _ACTIONS = frozenset(Taxonomy.load().actions)
        except ImportError:  # taxonomy module not built yet: read the YAML directly
            data = yaml.safe_load((rules_dir() / "taxonomy.yaml").read_text(encoding="utf-8"))
            _ACTIONS = frozenset(data.get("actions", {}))
    return _ACTIONS


def _closest(word: str, choices: frozenset[str]) -> str | None:
    from rapidfuzz import process

    best = process.extractOne(word, sorted(choices)) if choices and word else None
    return best[0] if best and best[1] >= 70 else None


def _kind(value: Any) -> str:
    return {dict: "a mapping", list: "a list", str: "text", bool: "true/false", int: "a number",
            float: "a number", type(None): "nothing"}.get(type(value), type(value).__name__)


def _show(value: Any) -> str:
    """A bounded prefix of the value's repr (a whole one could be gigabytes: aliases)."""
    return bounded(value, 40)
