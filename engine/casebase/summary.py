"""What listing, statistics and retrieval read of a case, without its sub-tasks: a
`CaseSummary`, and the JSON form the index stores it (and the whole case) in.

A summary is what `idro cases list`, `idro cases stats` and the Retriever need (id, task,
object, context, provenance, the number of sub-tasks and the CASEREFs the checks between
files follow); the full case, with its sub-tasks and actions, is read when it is run or shown.
The JSON is positional (a dataclass is the list of its fields' values, in order): compact, and
read back by the dataclasses' own field types, so no name in the file decides what is built.
"""

from __future__ import annotations

import dataclasses
import json
import types
import typing
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from typing import Any, NamedTuple

from engine.rtdl.model import AtomicAction, Case, ContextFeature, Provenance, Recovery, SubTask


class CaseSummary(NamedTuple):
    """A case but for its sub-tasks' steps: `subtasks` counts them, `refs` keeps those that
    stand for another case (CASEREF) as sub-tasks without actions. A NamedTuple, not a frozen
    dataclass: 50k of them are built in a third of the time."""

    id: str
    task_category: str
    obj: str = ""
    object_state: str = ""
    container: str = ""
    context: tuple[ContextFeature, ...] = ()
    description: str = ""
    subtasks: int = 0
    refs: tuple[SubTask, ...] = ()
    provenance: Provenance = Provenance()

    def feature(self, name: str) -> str | None:
        """A context feature's value by (case-insensitive) name, as Case.feature."""
        return Case.feature(self, name)  # type: ignore[arg-type]  # reads only .context


def summarise(case: Case) -> CaseSummary:
    refs = tuple(SubTask(st.id, "", case_ref=st.case_ref) for st in case.subtasks if st.case_ref)
    return CaseSummary(case.id, case.task_category, case.obj, case.object_state, case.container,
                       case.context, case.description, len(case.subtasks), refs, case.provenance)


@dataclass(frozen=True)
class RefView:
    """A summary as validate_casebase reads a case: its id and the sub-tasks with a CASEREF."""

    id: str
    subtasks: tuple[SubTask, ...]


def ref_view(summary: CaseSummary | Case) -> RefView | Case:
    return RefView(summary.id, summary.refs) if isinstance(summary, CaseSummary) else summary


# ---- JSON ------------------------------------------------------------------------------------
def to_plain(value: Any) -> Any:
    """A dataclass tree as nested lists (positional), for json.dumps."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return [to_plain(getattr(value, f.name)) for f in dataclasses.fields(value)]
    if isinstance(value, CaseSummary):
        return [to_plain(v) for v in value]
    if isinstance(value, tuple):
        return [to_plain(v) for v in value]
    if value is None or isinstance(value, (str, int, float)):
        return value
    raise TypeError(f"{type(value).__name__} is not a case value")


def dumps(value: Any) -> str:
    return json.dumps(to_plain(value), ensure_ascii=False, separators=(",", ":"))


def dumps_case(case: Case) -> str:
    """A whole case, each sub-task as a JSON text of its own: a reader builds each distinct
    sub-task once (50k cases of a house share a few hundred)."""
    plain = to_plain(case)
    at = [f.name for f in dataclasses.fields(Case)].index("subtasks")
    plain[at] = [dumps(st) for st in case.subtasks]
    return json.dumps(plain, ensure_ascii=False, separators=(",", ":"))


def loads_case(text: str | bytes, decoder: Decoder) -> Case:
    return decoder.case(json.loads(text))


class Decoder:
    """Builds values of one dataclass from their plain form, by a builder compiled once per
    type (a walk that asked each value's type took 1 ms a case); equal strings, context
    features, actions and sub-tasks are built once and shared (memory, as the parser's cases
    share nothing: a 50k-case base holds a few hundred distinct ones)."""

    SHARED = frozenset({ContextFeature, SubTask, Recovery, AtomicAction})

    def __init__(self) -> None:
        self._shared: dict[Any, Any] = {}
        self._builders: dict[Any, Callable[[Any], Any]] = {}
        self._subtask_texts: dict[str, SubTask] = {}

    def build(self, cls: Any, plain: Any) -> Any:
        return self._builder(cls)(plain)

    def case(self, plain: Any) -> Case:
        """A case from dumps_case's form."""
        return self._builder(_CaseText)(plain)

    def _subtasks(self, texts: Any) -> tuple[SubTask, ...]:
        if type(texts) is not list:
            raise ValueError("sub-tasks are stored as a list")
        memo, build = self._subtask_texts, self._builder(SubTask)
        out = []
        for text in texts:
            st = memo.get(text)
            if st is None:
                if type(text) is not str:
                    raise ValueError("a sub-task is stored as a JSON text")
                st = memo[text] = build(json.loads(text))
            out.append(st)
        return tuple(out)

    def _builder(self, tp: Any) -> Callable[[Any], Any]:
        built = self._builders.get(tp)
        if built is None:
            built = self._builders[tp] = self._compile(tp)
        return built

    def _compile(self, tp: Any) -> Callable[[Any], Any]:
        shared = self._shared
        origin = typing.get_origin(tp)
        if origin in (typing.Union, types.UnionType):
            (inner,) = [a for a in typing.get_args(tp) if a is not type(None)]
            some = self._builder(inner)
            return lambda p: None if p is None else some(p)
        if origin is tuple:
            item = self._builder(typing.get_args(tp)[0])

            def many(p: Any) -> tuple[Any, ...]:
                if type(p) is not list:
                    raise ValueError("a tuple is stored as a list")
                return tuple(map(item, p))
            return many
        if tp is _CaseText:
            tp = Case
            names = [f.name for f in dataclasses.fields(Case)]
            parts = [self._subtasks if name == "subtasks" else self._builder(t)
                     for name, t in zip(names, _hints(Case), strict=True)]
        elif dataclasses.is_dataclass(tp):
            parts = [self._builder(t) for t in _hints(tp)]
        if dataclasses.is_dataclass(tp):
            n = len(parts)
            share = tp in self.SHARED

            flat: dict[tuple[Any, ...], Any] = {}  # a shared value of texts alone, by them
            texts_only = share and all(t is str for t in _hints(tp))

            def one(p: Any) -> Any:
                if type(p) is not list or len(p) != n:
                    raise ValueError(f"{tp.__name__} has {n} fields")
                if texts_only and all(type(v) is str for v in p):
                    key = tuple(p)
                    value = flat.get(key)
                    if value is None:
                        value = flat[key] = shared.setdefault(made := tp(*map(str, p)), made)
                    return value
                value = tp(*[b(v) for b, v in zip(parts, p)])  # noqa: B905 - lengths checked
                return shared.setdefault(value, value) if share else value
            return one
        if tp is str:
            def text(p: Any) -> str:
                if type(p) is not str:
                    raise ValueError(f"{p!r} is not a text")
                return shared.setdefault(p, p)
            return text
        if tp is int or tp is float:
            def number(p: Any) -> Any:
                if type(p) is not int and not (tp is float and type(p) is float):
                    raise ValueError(f"{p!r} is not a number")
                return p
            return number
        raise TypeError(f"{tp!r} is not a case value type")


class _CaseText:
    """The builder key of a case in dumps_case's form."""


@cache
def _hints(cls: type) -> tuple[Any, ...]:
    hints = typing.get_type_hints(cls)
    return tuple(hints[f.name] for f in dataclasses.fields(cls))


# ---- columns: how the index stores every summary at once ------------------------------------
def to_columns(summaries: list[CaseSummary | None]) -> dict[str, Any]:
    """The summaries (None: an invalid file) as columns of small integers into tables of the
    distinct texts, features and provenances: one json.loads of a few flat lists reads 50k
    of them back (a list per summary took five times as long)."""
    texts: dict[str, int] = {}
    features: dict[ContextFeature, int] = {}
    provenances: dict[str, int] = {}
    cols: dict[str, list[Any]] = {k: [] for k in ("id", "task_category", "obj", "object_state",
                                                   "container", "description", "subtasks", "context",
                                                   "provenance")}
    at = [0]
    refs: dict[str, Any] = {}
    text = lambda v: texts.setdefault(v, len(texts))  # noqa: E731
    for row, s in enumerate(summaries):
        if s is None:
            cols["id"].append(None)
            at.append(at[-1])
            continue
        cols["id"].append(s.id)
        for name in ("task_category", "obj", "object_state", "container", "description"):
            cols[name].append(text(getattr(s, name)))
        cols["subtasks"].append(s.subtasks)
        cols["context"].extend(features.setdefault(f, len(features)) for f in s.context)
        at.append(len(cols["context"]))
        cols["provenance"].append(provenances.setdefault(dumps(s.provenance), len(provenances)))
        if s.refs:
            refs[str(row)] = to_plain(s.refs)
    return cols | {"context_at": at, "texts": list(texts), "features": to_plain(tuple(features)),
                   "provenances": [json.loads(p) for p in provenances], "refs": refs}


def from_columns(doc: dict[str, Any], decoder: Decoder | None = None) -> list[CaseSummary | None]:
    """to_columns' summaries back; ValueError (or an IndexError, KeyError) when the columns
    do not fit together."""
    decoder = decoder or Decoder()
    texts = doc["texts"]
    if not all(type(t) is str for t in texts):
        raise ValueError("the text table holds only texts")
    features = decoder.build(tuple[ContextFeature, ...], doc["features"])
    provenances = [decoder.build(Provenance, p) for p in doc["provenances"]]
    refs = {int(row): decoder.build(tuple[SubTask, ...], plain) for row, plain in doc["refs"].items()}
    ids, at, context = doc["id"], doc["context_at"], doc["context"]
    valid = sum(cid is not None for cid in ids)
    columns = [doc[k] for k in ("task_category", "obj", "object_state", "container", "description",
                                "subtasks", "provenance")]
    if len(at) != len(ids) + 1 or any(len(c) != valid for c in columns) or at[-1] != len(context):
        raise ValueError("the columns differ in length")
    cats, objs, states, conts, descs, subs, provs = columns
    rows = [row for row, cid in enumerate(ids) if cid is not None]
    valid_ids = [ids[row] for row in rows]
    if not all(type(cid) is str for cid in valid_ids) or not all(type(n) is int for n in subs):
        raise ValueError("a case id is a text, a sub-task count a number")
    # Column by column, and the rows made by map(_make, zip(...)): a loop over 50k rows that
    # indexed every column took four times as long.
    contexts = [tuple(map(features.__getitem__, context[at[row]:at[row + 1]])) for row in rows]
    made = map(CaseSummary._make, zip(
        valid_ids, *([texts[i] for i in col] for col in (cats, objs, states, conts)), contexts,
        [texts[i] for i in descs], subs, [refs.get(row, ()) for row in rows],
        [provenances[i] for i in provs], strict=True))
    if len(rows) == len(ids):
        return list(made)
    out: list[CaseSummary | None] = [None] * len(ids)
    for row, summary in zip(rows, made, strict=True):
        out[row] = summary
    return out
