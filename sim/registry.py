"""Sim action handlers by atomic-action name: each registers itself with `@handler(NAME)`.

The names are rules/taxonomy.yaml's; tests/test_action_registry.py fails when a robot action
has neither a handler nor an `unsupported:` reason, or a handler's name is not in the taxonomy.
"""
from __future__ import annotations

import importlib
from collections.abc import Callable, Mapping
from types import MappingProxyType
from typing import TYPE_CHECKING, Any

from sim.core import ActionFailed

if TYPE_CHECKING:
    from engine.robot import ActionRequest
    from sim.core import Sim

Handler = Callable[["Sim", "ActionRequest"], dict[str, Any]]
# the modules whose handlers register on import (a new module of actions is added here)
ACTION_MODULES = ("sim.act_move", "sim.perception", "sim.act_manip", "sim.act_household")

_handlers: dict[str, Handler] = {}


def handler(*names: str) -> Callable[[Handler], Handler]:
    """Register the decorated function as the handler of each atomic action in `names`."""
    def register(fn: Handler) -> Handler:
        for name in names:
            if name in _handlers and _handlers[name] is not fn:
                raise RuntimeError(f"two sim handlers for {name}: "
                                   f"{_handlers[name].__qualname__} and {fn.__qualname__}")
            _handlers[name] = fn
        return fn
    return register


def handlers() -> Mapping[str, Handler]:
    """Every registered handler by action name (importing the action modules registers them)."""
    for module in ACTION_MODULES:
        importlib.import_module(module)
    return MappingProxyType(_handlers)


def number(value: str, default: float) -> float:
    """A handler's numeric VALUE (blank: `default`)."""
    try:
        return float(value) if value.strip() else default
    except ValueError:
        raise ActionFailed(f"expected a number, got {value!r}") from None
