"""Injected faults: parsed once per world load, consumed by the actions they affect."""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from engine.errors import IdroError
from engine.scenario import _FAULT_NEEDS as FAULT_NEEDS
from engine.scenario import FAULT_KINDS

# the scenario format's kinds and the field each needs (one list: engine/scenario.py), plus
# the `{action: NAME, times: N}` form
KINDS = ("action", *FAULT_KINDS)
_FIELDS = {"object": "obj", "door": "door"}  # a scenario's field -> Fault's attribute


@dataclass
class Fault:
    kind: str
    times: int = 1
    used: int = 0
    action: str = ""
    value: str = ""
    room: str = ""
    at: tuple[float, float] | None = None
    obj: str = ""
    to: Any = None
    after: str = ""
    door: str = ""

    @property
    def left(self) -> int:
        return self.times - self.used


@dataclass
class Faults:
    items: list[Fault] = field(default_factory=list)

    def of(self, kind: str) -> list[Fault]:
        return [f for f in self.items if f.kind == kind]

    def injected_failure(self, action: str, value: str) -> str | None:
        """The reason an `{action: NAME, times: N}` fault fails this attempt, or None."""
        for f in self.of("action"):
            if f.action == action and (not f.value or f.value == value) and f.left > 0:
                f.used += 1
                return f"injected fault ({f.used}/{f.times})"
        return None

    def take(self, kind: str) -> Fault | None:
        """Consume one use of the first live fault of `kind`."""
        for f in self.of(kind):
            if f.left > 0:
                f.used += 1
                return f
        return None


def parse(raw: Sequence[Mapping[str, Any]]) -> Faults:
    out = []
    for i, entry in enumerate(raw or ()):
        where = f"faults[{i}]"
        if not isinstance(entry, Mapping):
            raise IdroError(f"{where}: a fault is a mapping like {{action: NAME, times: N}}")
        kind = str(entry.get("kind", "action" if "action" in entry else ""))
        if kind not in KINDS:
            raise IdroError(f"{where}: unknown fault kind {kind!r}; known kinds: "
                            f"{', '.join(FAULT_KINDS)} (or {{action: NAME, times: N}})")
        try:
            times = int(entry.get("times", 1))
        except (TypeError, ValueError):
            raise IdroError(f"{where}.times: expected a whole number, got {entry.get('times')!r}") from None
        at = entry.get("at")
        f = Fault(kind=kind, times=times, action=str(entry.get("action", "")),
                  value=str(entry.get("value", "")), room=str(entry.get("room", "")),
                  at=None if at is None else (float(at[0]), float(at[1])),
                  obj=str(entry.get("object", "")), to=entry.get("to"),
                  after=str(entry.get("after", "")), door=str(entry.get("door", "")))
        if kind == "action" and not f.action:
            raise IdroError(f"{where}: an action fault needs `action: NAME`")
        need = FAULT_NEEDS.get(kind)
        if need and not getattr(f, _FIELDS[need[0]]):
            raise IdroError(f"{where}: a {kind} fault needs `{need[0]}: {need[1]}`")
        if kind in ("missing_object", "stuck_door") and "times" not in entry:
            f.times = 1 << 30
        out.append(f)
    return Faults(out)
