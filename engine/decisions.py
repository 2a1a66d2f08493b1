"""What the cognitive models decide, read back from CLIPS as typed values.

The Robot Task Manager applies `Adaptation`s to its plan, puts `Ask`s to the user and
stops on a `Refuse`. Each carries the model and the rule that made it and why.
"""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field


@dataclass(frozen=True)
class Adaptation:
    """A typed change to the plan.

    kind, with the `args` it uses:
      set-value        subtask, action (name), value     -- e.g. HandOver := "normally"
      replace-action   subtask, action (old name), name  -- e.g. Grasp -> GraspCylinder
      set-object       obj, state                        -- e.g. coke/glass -> coke/can
      insert-subtask   before (subtask id), name, target, obj
      retarget         from, to                          -- a place (and its door) -> another
      rebind           role, from, to                    -- a role of the case bound to the query's
                                                            (already in the case: engine/reuse/roles.py)
      remove-subtask   subtask
      substitute       subtask, actions ("A=v;B=v")      -- a sub-task's actions replaced
      set-preference   user, key, value                  -- user-model learning
      set-target       subtask, target                   -- a sub-task's STARGET (repairs)
      note             (none)                            -- decided, nothing to change: e.g. a standing
                                                            consent the user gave, so no question
      resume           subtask, from                     -- where a repaired run goes on:
                                                            start | next | again | retry | action:NAME
    """

    model: str
    rule: str
    kind: str
    change: str
    why: str = ""
    args: Mapping[str, str] = field(default_factory=dict)


@dataclass(frozen=True)
class Ask:
    """A question for the user; `topic` says what the answer resolves (e.g. object-state)."""

    model: str
    rule: str
    id: str
    text: str
    topic: str
    why: str = ""
    options: tuple[str, ...] = ()


@dataclass(frozen=True)
class Refuse:
    model: str
    rule: str
    reason: str


@dataclass(frozen=True)
class GiveUp:
    """The task cannot go on (nothing left to repair): it ends as failed, saying why."""

    model: str
    rule: str
    reason: str


Decision = Adaptation | Ask | Refuse | GiveUp
