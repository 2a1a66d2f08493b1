"""Facts into CLIPS through the C fact builder, slot value by slot value (what clipspy's
Template.assert_fact does, leaner): values go in as typed values, nothing is parsed, so user
text and world names are only ever string data (tests/test_rules_safety.py).

A planning call asserts some sixty facts; every Python->C crossing counts, so facts of one
template go in one `many` call: the template is set once (the builder keeps it and resets
the slots to their defaults after each assert), the slot names are encoded once, and a value
equal to its slot's static default (rules/templates.clp: most are "") is left to the
default: the fact is the same.
"""
from __future__ import annotations

from collections.abc import Iterable, Sequence

import clips
from clips._clips import ffi, lib
from clips.common import environment_builder
from clips.values import python_value

Value = str | int | float


class FactWriter:
    def __init__(self, env: clips.Environment) -> None:
        self._env = env._env
        self._builder = environment_builder(self._env, "fact")
        self._names: dict[str, bytes] = {}
        self._columns: dict[tuple[str, tuple[str, ...]], list[tuple[bytes, object]]] = {}
        self._val = ffi.new("CLIPSValue *")  # FBPutSlot copies the value: one cell serves all

    def __call__(self, template: str, **slots: Value) -> None:
        """One fact: put("door", id="kitchen", open=TRUE)."""
        self.many(template, tuple(slots), (tuple(slots.values()),))

    def many(self, template: str, slots: tuple[str, ...], rows: Iterable[Sequence[Value]]) -> None:
        """A fact of `template` per row, each row's values in the order of `slots`."""
        env, builder, val = self._env, self._builder, self._val
        put, string, symbol = lib.FBPutSlot, lib.CreateString, lib.CreateSymbol
        columns = self._columns.get((template, slots))
        if columns is None:
            columns = self._columns[(template, slots)] = self._columns_of(template, slots)
        if lib.FBSetDeftemplate(builder, self._name(template)) != lib.FBE_NO_ERROR:
            raise clips.CLIPSError(env)
        for row in rows:
            try:
                for (name, default), value in zip(columns, row, strict=True):
                    kind = type(value)
                    if type(default) is kind and default == value:
                        continue  # the builder holds the default already
                    if kind is str:
                        val.value = string(env, value.encode())
                    elif kind is clips.Symbol:
                        val.value = symbol(env, value.encode())
                    elif kind is int:
                        val.value = lib.CreateInteger(env, value)
                    elif kind is float:
                        val.value = lib.CreateFloat(env, value)
                    else:
                        val.value = _other(env, name, value)
                    if put(builder, name, val) != 0:
                        raise ValueError(f"cannot put {value!r} in slot {name.decode()} of {template}")
            except (TypeError, ValueError):
                lib.FBAbort(builder)  # the next many() sets its template again
                raise
            if lib.FBAssert(builder) == ffi.NULL and lib.FBError(env) != lib.FBE_NO_ERROR:
                raise clips.CLIPSError(env)

    def _columns_of(self, template: str, slots: tuple[str, ...]) -> list[tuple[bytes, object]]:
        """Per slot, its encoded name and its static default (_NONE: none to leave to)."""
        defaults = _static_defaults(self._env, template)
        return [(name, defaults.get(name, _NONE)) for name in map(self._name, slots)]

    def _name(self, name: str) -> bytes:
        encoded = self._names.get(name)
        if encoded is None:
            encoded = self._names[name] = name.encode()
        return encoded


_NONE = object()


def _static_defaults(env: object, template: str) -> dict[bytes, Value]:
    """The slots of `template` with a static default, and the default (a string, symbol or
    integer; floats, multislots and dynamic defaults are left out: their values always go in)."""
    tmpl = lib.FindDeftemplate(env, template.encode())
    if tmpl == ffi.NULL:
        raise clips.CLIPSError(env, f"no deftemplate {template}")
    names, value, out = ffi.new("CLIPSValue *"), ffi.new("CLIPSValue *"), {}
    lib.DeftemplateSlotNames(tmpl, names)
    for slot in python_value(env, names):
        name = str(slot).encode()
        if lib.DeftemplateSlotDefaultP(tmpl, name) != lib.STATIC_DEFAULT or \
                lib.DeftemplateSlotMultiP(tmpl, name):
            continue
        if lib.DeftemplateSlotDefaultValue(tmpl, name, value):
            default = python_value(env, value)
            if type(default) in (str, clips.Symbol, int):  # a float's -0.0 is not its 0.0
                out[name] = default
    return out


def _other(env: object, slot: bytes, value: object) -> object:
    """A subclass of str, int or float (never a bool): the rare value off the fast path."""
    if isinstance(value, clips.Symbol):
        return lib.CreateSymbol(env, value.encode())
    if isinstance(value, str):
        return lib.CreateString(env, value.encode())
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise TypeError(f"slot {slot.decode()}: {value!r} is not a string or a number")
    if isinstance(value, int):
        return lib.CreateInteger(env, value)
    return lib.CreateFloat(env, value)


DECISION_SLOTS = (b"priority", b"model", b"rule", b"kind", b"change", b"why", b"args", b"options")


class DecisionReader:
    """The `decision` facts asserted after a fact index, read slot by slot through the C API:
    no CLIPS function call builds a multifield for them, and no clipspy Fact object is held
    (its retained facts leak CLIPS memory once retracted)."""

    def __init__(self, env: clips.Environment, template: str = "decision") -> None:
        self._env = env._env
        self._template = lib.FindDeftemplate(self._env, template.encode())
        if self._template == ffi.NULL:
            raise clips.CLIPSError(self._env, f"no deftemplate {template}")
        self._val = ffi.new("CLIPSValue *")

    def after(self, index: int) -> list[tuple]:
        """(index, priority, model, rule, kind, change, why, args, options) per decision fact
        of index > `index`, in assertion order; args and options are tuples."""
        env, val, nxt, slot = self._env, self._val, lib.GetNextFactInTemplate, lib.GetFactSlot
        rows = []
        fact = nxt(self._template, ffi.NULL)
        while fact != ffi.NULL:
            n = lib.FactIndex(fact)
            if n > index:
                row: list[object] = [n]
                for name in DECISION_SLOTS:
                    if slot(fact, name, val) != lib.GSE_NO_ERROR:
                        raise clips.CLIPSError(env, f"cannot read slot {name.decode()} of a decision")
                    row.append(python_value(env, val))
                rows.append(tuple(row))
            fact = nxt(self._template, fact)
        return rows
