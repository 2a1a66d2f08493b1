"""The atomic-action and sub-task taxonomy (rules/taxonomy.yaml), parsed once per content."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Any

import yaml

from engine.errors import IdroError
from engine.paths import rules_dir
from engine.yamlfile import parsed_once

CATEGORIES = frozenset(
    {"movement", "grasping", "user-interaction", "vision", "sound", "force-tactile", "cleaning"}
)
VERIFICATIONS = frozenset({"vision", "sound", "force-tactile", "internal"})
KINDS = frozenset({"effector", "perception", "hybrid", "dialogue"})
EXECUTORS = frozenset({"robot", "manager"})
_ALLOWED = {"category": CATEGORIES, "verification": VERIFICATIONS, "kind": KINDS, "executed_by": EXECUTORS}


@dataclass(frozen=True)
class ActionSpec:
    name: str
    category: str
    verification: str
    kind: str
    executed_by: str
    params: Mapping[str, str] = field(default_factory=dict)  # name -> type, e.g. {"value": "enum(a|b)"}
    description: str = ""
    takes_target: bool = False  # its VALUE is the sub-task's target
    planner: bool = False  # a planning step (a granted retry restarts at the last one)
    unsupported: str = ""  # why the robot cannot run it; "" when it can

    @property
    def on_robot(self) -> bool:
        return self.executed_by == "robot"

    @property
    def dialogue(self) -> bool:
        return self.executed_by == "manager"

    def choices(self) -> tuple[str, ...]:
        """The allowed VALUEs when the value parameter is an enum, else ()."""
        kind = self.params.get("value", "")
        if kind.startswith("enum(") and kind.endswith(")"):
            return tuple(kind[5:-1].split("|"))
        return ()


@dataclass(frozen=True)
class SubtaskSpec:
    name: str
    description: str = ""
    usual: tuple[str, ...] = ()  # the atomic actions it usually consists of


class Taxonomy:
    """Atomic actions (`.actions`) and sub-task types (`.subtasks`) by name."""

    def __init__(
        self, actions: Mapping[str, ActionSpec], subtasks: Mapping[str, SubtaskSpec], path: Path | None = None
    ):
        self.actions: Mapping[str, ActionSpec] = MappingProxyType(dict(actions))
        self.subtasks: Mapping[str, SubtaskSpec] = MappingProxyType(dict(subtasks))
        self.path = path

    def is_action(self, name: str) -> bool:
        return name in self.actions

    def is_subtask(self, name: str) -> bool:
        return name in self.subtasks

    @classmethod
    def load(cls, path: Path | None = None) -> Taxonomy:
        """The taxonomy in `path` (default rules/taxonomy.yaml); parsed once per content
        (engine.yamlfile: an edited file is parsed again), shared, and read-only."""
        path = (path or rules_dir() / "taxonomy.yaml").resolve()
        try:
            raw = path.read_bytes()
        except OSError as exc:
            raise IdroError(f"cannot read the taxonomy ({exc.strerror})", where=str(path)) from exc
        return parsed_once(path, raw, lambda data: _load(path, data.decode("utf-8")), kind="taxonomy")


def _lines(text: str, section: str) -> dict[str, int]:
    """Line of each key under a top-level section, for messages a domain expert can act on."""
    try:
        node = yaml.compose(text)
    except yaml.YAMLError:
        return {}
    out: dict[str, int] = {}
    for key, value in getattr(node, "value", ()):
        if getattr(key, "value", None) == section and isinstance(value, yaml.MappingNode):
            for k, _ in value.value:
                out[str(k.value)] = k.start_mark.line + 1
    return out


def _load(path: Path, text: str) -> Taxonomy:
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        line = mark.line + 1 if mark else 1
        raise IdroError(
            f"not valid YAML ({getattr(exc, 'problem', exc)}); fix the syntax", where=f"{path}:{line}"
        ) from exc
    if (
        not isinstance(data, dict)
        or not isinstance(data.get("actions"), dict)
        or not isinstance(data.get("subtasks"), dict)
    ):
        raise IdroError("needs two mappings, `actions:` and `subtasks:`", where=f"{path}:1")
    action_lines, subtask_lines = _lines(text, "actions"), _lines(text, "subtasks")

    actions: dict[str, ActionSpec] = {}
    for name, spec in data["actions"].items():
        where = f"{path}:{action_lines.get(str(name), 1)}"
        if not isinstance(spec, dict):
            raise IdroError(f"action {name!r} must be a mapping of its properties", where=where)
        for key, allowed in _ALLOWED.items():
            if spec.get(key) not in allowed:
                raise IdroError(
                    f"action {name!r}: {key} is {spec.get(key)!r}; use one of {', '.join(sorted(allowed))}",
                    where=where,
                )
        params: Any = spec.get("params") or {}
        if not isinstance(params, dict):
            raise IdroError(f"action {name!r}: params must be a mapping name -> type", where=where)
        actions[str(name)] = ActionSpec(
            name=str(name),
            category=spec["category"],
            verification=spec["verification"],
            kind=spec["kind"],
            executed_by=spec["executed_by"],
            params=MappingProxyType({str(k): str(v) for k, v in params.items()}),
            description=str(spec.get("description") or ""),
            takes_target=bool(spec.get("takes_target", False)),
            planner=bool(spec.get("planner", False)),
            unsupported=str(spec.get("unsupported") or ""),
        )

    subtasks: dict[str, SubtaskSpec] = {}
    for name, spec in data["subtasks"].items():
        where = f"{path}:{subtask_lines.get(str(name), 1)}"
        spec = spec or {}
        usual = tuple(str(a) for a in spec.get("usual") or ())
        unknown = [a for a in usual if a not in actions]
        if unknown:
            raise IdroError(
                f"sub-task {name!r} lists unknown actions {unknown}; add them under actions:", where=where
            )
        subtasks[str(name)] = SubtaskSpec(
            name=str(name), description=str(spec.get("description") or ""), usual=usual
        )
    return Taxonomy(actions, subtasks, path)
