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
from dataclasses import dataclass
from functools import cache
from typing import Any, NamedTuple

from engine.rtdl.model import Case, ContextFeature, Provenance, SubTask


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


class Decoder:
    """Builds values of one dataclass from their plain form; equal sub-values are built once
    and shared (a 50k-case base holds a few hundred distinct context features)."""

    def __init__(self) -> None:
        self._shared: dict[Any, Any] = {}

    def build(self, cls: type, plain: Any) -> Any:
        return self._value(cls, plain)

    def _value(self, tp: Any, plain: Any) -> Any:
        if plain is None:
            return None
        origin = typing.get_origin(tp)
        if origin in (typing.Union, types.UnionType):
            inner = [a for a in typing.get_args(tp) if a is not type(None)]
            return self._value(inner[0], plain)
        if origin is tuple:
            (item, _) = typing.get_args(tp)
            if not isinstance(plain, list):
                raise ValueError("a tuple is stored as a list")
            return tuple(self._value(item, v) for v in plain)
        if dataclasses.is_dataclass(tp):
            hints = _hints(tp)
            if not isinstance(plain, list) or len(plain) != len(hints):
                raise ValueError(f"{tp.__name__} has {len(hints)} fields")
            built = tp(*(self._value(t, v) for t, v in zip(hints, plain, strict=True)))
            return self._shared.setdefault(built, built) if tp is not Case else built
        if tp in (str, int, float) and type(plain) is tp or (tp is float and type(plain) is int):
            return plain if tp is not str else self._shared.setdefault(plain, plain)
        raise ValueError(f"{plain!r} is not a {getattr(tp, '__name__', tp)}")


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
