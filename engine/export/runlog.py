"""The plan a run carried out, read back from its event stream (`idro run --json` lines).

The stream says what ran: each sub-task's target and object, each action's final name and
value, the confirmations asked, the recoveries and the repairs. The retrieved case, when the
case base still holds it, gives each route's bound; without it a route's bound is the most
attempts the run used.
"""
from __future__ import annotations

import json
import re
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from engine.errors import IdroError
from engine.export.model import CONFIRM, ExportPlan, Part, Repair, Step
from engine.reuse.plan import Plan
from engine.rtdl.model import Case, Recovery

GRANTED = "the user asked to try again"  # a RecoveryEvent the retry question gave, not a route
MAX_BYTES = 64 * 1024 * 1024
RETRY_RULE = "ask-to-retry-when-recovery-exhausted"  # rules/interaction.clp
REBOUND = re.compile(r"^(\d+) \S+ (target|object) .* -> (.*)$")  # engine/execute/manager.py _diff


def read_events(path: Path) -> list[dict[str, Any]]:
    """The JSON objects of a `--json` run, one per line; IdroError naming the line when one is not."""
    try:
        if path.stat().st_size > MAX_BYTES:
            raise IdroError(f"larger than {MAX_BYTES // 2**20} MiB: not one run's events", where=str(path))
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise IdroError(f"cannot read the run ({exc.strerror}); give the file `idro run SCENARIO "
                        "--json > RUN.jsonl` wrote", where=str(path)) from exc
    except UnicodeDecodeError as exc:
        raise IdroError("not UTF-8 text: not a run's JSON lines", where=str(path)) from exc
    out = []
    for n, line in enumerate(text.splitlines(), 1):
        if not line.strip():
            continue
        try:
            obj = json.loads(line)
        except json.JSONDecodeError as exc:
            raise IdroError(f"not a JSON line ({exc.msg}); export reads what `idro run --json` "
                            "writes", where=f"{path}:{n}") from exc
        if not isinstance(obj, dict) or not isinstance(obj.get("event"), str):
            raise IdroError("a line without an \"event\" key; export reads what `idro run --json` "
                            "writes", where=f"{path}:{n}")
        out.append(obj)
    return out


def commands(events: list[dict[str, Any]]) -> list[list[dict[str, Any]]]:
    """The stream cut into commands that ran a case: from a `said` to its `done`."""
    out: list[list[dict[str, Any]]] = []
    current: list[dict[str, Any]] = []
    for e in events:
        current.append(e)
        if e["event"] == "done":
            if any(x["event"] == "retrieved" for x in current):
                out.append(current)
            current = []
    if any(x["event"] == "retrieved" for x in current):
        out.append(current)  # a stream cut short: what ran so far
    return out


@dataclass
class _Reading:
    """What the events of one command say, gathered in order."""

    case_id: str = ""
    category: str = ""
    location: str = ""
    user: str = ""
    obj: str = ""
    state: str = ""
    outcome: str = ""
    parts: dict[int, dict[str, Any]] = field(default_factory=dict)  # id -> name, target, obj, steps
    steps: dict[tuple[int, int], Step] = field(default_factory=dict)
    failed: tuple[int, int] | None = None  # the step that failed last
    current: int | None = None
    questions: int = 0
    asking: tuple[int, int] | None = None  # the confirmation step whose answer comes next

    def part(self, sid: int, name: str = "", target: str = "", obj: str = "") -> dict[str, Any]:
        p = self.parts.setdefault(sid, {"name": name, "target": target, "obj": obj, "order": []})
        if name and not p["name"]:  # as first entered: a repair's changes are the repair's branch
            p.update(name=name, target=target, obj=obj)
        return p

    def step(self, sid: int, aid: int, name: str, value: str) -> None:
        key = (sid, aid)
        if key not in self.steps:
            self.part(sid)["order"].append(key)
            self.steps[key] = Step(sid, aid, name, value)
        else:
            self.steps[key] = replace(self.steps[key], name=name, value=value)


def _on_event(r: _Reading, e: dict[str, Any]) -> None:
    kind = e["event"]
    if kind == "said":
        r.user = r.user or str(e.get("user", ""))
        if r.asking is not None:
            r.steps[r.asking] = replace(r.steps[r.asking], answer=str(e.get("text", "")))
            r.asking = None
    elif kind == "understood":
        q = e.get("query") or {}
        r.obj, r.state = str(q.get("Object", "")), str(q.get("State", ""))
        r.category = str(q.get("TaskCategory", ""))
        r.location = str(q.get("Location", ""))
    elif kind == "retrieved":
        r.case_id = str(e.get("case_id", ""))
    elif kind == "adapted":
        _adapted(r, e)
    elif kind == "subtask" and e.get("status") == "started":
        r.current = int(e["subtask"])
        r.part(r.current, str(e.get("name", "")), str(e.get("target", "")), str(e.get("obj", "")))
    elif kind == "action" and e.get("status") in ("started", "completed", "failed"):
        sid, aid = int(e["subtask"]), int(e.get("action_id", 0))
        r.step(sid, aid, str(e["action"]), str(e.get("value", "")))
        if e["status"] == "failed":
            r.failed = (sid, aid)
    elif kind == "question" and r.case_id and r.current is not None and "#" not in str(e.get("id", "")):
        if str(e.get("id", "")).startswith("action-"):
            return  # the case's own AskUserConfirmation step, already a step
        if e.get("rule") == RETRY_RULE and r.failed:  # the tree's own retry question, as asked
            r.steps[r.failed] = replace(r.steps[r.failed], ask=str(e.get("text", "")))
            return
        r.questions += 1
        key = (r.current, -r.questions)
        r.step(*key, CONFIRM, str(e.get("text", "")))
        r.steps[key] = replace(r.steps[key], asked_by=str(e.get("rule", "")))
        r.asking = key
    elif kind == "recovery" and r.failed and e.get("reason") != GRANTED:
        s = r.steps[r.failed]
        retries = max(int(e.get("attempt", 1)), s.route.retries if s.route else 0)
        r.steps[r.failed] = replace(s, route=Recovery(str(e["to"]), retries))
    elif kind == "replanned" and r.failed:
        s = r.steps[r.failed]
        new = Repair(str(e.get("rule", "")), str(e.get("resume", "")), 1, _changes(e.get("rebound") or ()))
        same = [x for x in s.repairs if replace(x, times=1) == new]
        kept = tuple(x for x in s.repairs if x not in same)
        r.steps[r.failed] = replace(s, repairs=(*kept, replace(new, times=1 + sum(x.times for x in same))))
    elif kind == "done":
        r.outcome = str(e.get("outcome", ""))


def _changes(rebound: list[str] | tuple[str, ...]) -> tuple[tuple[int, str, str], ...]:
    """A `replanned` event's "1 Find_object target kitchen -> bedroom" as (1, "target", "bedroom")."""
    out = []
    for text in rebound:
        m = REBOUND.match(str(text))
        if m:
            value = m.group(3)
            out.append((int(m.group(1)), "target" if m.group(2) == "target" else "obj",
                        "" if value == "-" else value))
    return tuple(out)


def _adapted(r: _Reading, e: dict[str, Any]) -> None:
    """The plan's object and state as the models set them ("coke/glass -> coke/can")."""
    change = str(e.get("change", ""))
    if " -> " not in change:
        return
    new = change.rsplit(" -> ", 1)[1].strip()
    if e.get("kind") == "set-object":
        obj, slash, state = new.partition("/")
        r.obj = obj or r.obj
        r.state = state if slash else r.state
    elif e.get("rule") == "rebind-object":
        r.obj = new
    elif e.get("rule") == "rebind-state":
        r.state = new


def from_run(path: Path, cases: Mapping[str, Case], command: int = 0) -> ExportPlan:
    """The plan the run's `command`-th command (1-based; 0: the last) carried out."""
    found = commands(read_events(path))
    if not found:
        raise IdroError("no command in this run reused a case (no `retrieved` event); nothing to "
                        "export", where=str(path))
    if command > len(found) or command < 0:
        raise IdroError(f"the run has {len(found)} command(s) that ran a plan; give --command 1.."
                        f"{len(found)}", where=str(path))
    r = _Reading()
    for e in found[command - 1 if command else -1]:
        try:
            _on_event(r, e)
        except (KeyError, TypeError, ValueError) as exc:
            raise IdroError(f"an event IDRO did not write ({e['event']!r}, {type(exc).__name__}: {exc}); "
                            "export reads what `idro run --json` writes", where=str(path)) from exc
    case = cases.get(r.case_id)
    routes = _case_routes(case, cases) if case is not None else {}
    parts = []
    for sid, p in r.parts.items():
        steps = []
        for key in p["order"]:
            s = r.steps[key]
            bound = routes.get(key)
            if bound is not None and (s.route is None or s.route.target == bound.target):
                s = replace(s, route=Recovery(bound.target, max(bound.retries, s.route.retries
                                                                if s.route else 0)))
            steps.append(s)
        parts.append(Part(sid, p["name"], p["target"], p["obj"], tuple(steps)))
    return ExportPlan(r.case_id, case.task_category if case else r.category, r.obj, r.state, r.user,
                      tuple(parts), location=r.location, source="run", outcome=r.outcome)


def _case_routes(case: Case, cases: Mapping[str, Case]) -> dict[tuple[int, int], Recovery]:
    plan = Plan.from_case(case, cases)
    return {(st.id, a.id): a.on_failure for st in plan.subtasks for a in st.actions if a.on_failure}
