"""Retrieval over the case base (RTCD): weighted Euclidean k-NN over compiled columns.

distance(q, c) = sqrt(sum_i w_i d_i^2) / sqrt(sum_i w_i), each local d_i in [0, 1], so the
distance is in [0, 1]. A pair ignored by `missing: ignore` drops its weight from both sums.

The index (why it is shaped so): every string/boolean value is canonicalised to an integer
code once, when its case is added; a time of day is its minute (exact for HH:MM). The
per-feature codes are packed side by side into 16-bit joint codes, several features per
column, so that one query scores all cases with a handful of numpy gathers: for each column,
a small per-query table (w_i d_i^2 summed over its features, indexed by joint code) is built
from the features' distance matrices and gathered by the cases' codes. Top-k takes every case
whose score is at most the k-th smallest of block minima, then sorts those few exactly.
Ties break by case id ascending. Retrieval returns ids, never copies of cases.
"""
from __future__ import annotations

import heapq
import math
from collections.abc import Iterable, Mapping
from typing import TYPE_CHECKING

import numpy as np

from engine.clock import DAY_MINUTES, parse_time, time_distance
from engine.retrieve.features import (
    Canonical,
    FeatureExplanation,
    FeatureModel,
    FeatureSpec,
    Match,
    canonical,
    parse_number,
)
from engine.rtdl.model import Case
from engine.understand.lexicon import Lexicon

if TYPE_CHECKING:
    from engine.casebase.summary import CaseSummary
    from engine.seams import FollowedCases

__all__ = ["Retriever", "Match", "FeatureExplanation", "global_distance"]

_JOINT_BITS = 16
_BLOCK = 1024
_QUERY_CACHE = 4096


class _Coded:
    """A string/boolean/time feature as integer codes; code 0 means missing."""

    def __init__(self, spec: FeatureSpec, lexicon: Lexicon) -> None:
        self.spec = spec
        self.lexicon = lexicon
        self.is_time = spec.type == "time"
        self.values: list[str] = [""]  # code -> canonical value
        self.codes: dict[str, int] = {"": 0}
        self._raw: dict[str, int] = {}  # raw value as written on a case -> code
        self._query: dict[str, Canonical] = {}
        self.dist = np.ones((1, 1), np.float32)  # local distance between codes
        self.size = DAY_MINUTES + 1 if self.is_time else 1

    @property
    def bits(self) -> int:
        return max(1, (self.size - 1).bit_length())

    def encode(self, raw: str) -> int:
        code = self._raw.get(raw)
        if code is not None:
            return code
        if self.is_time:
            minute = parse_time(raw)
            code = 0 if minute is None else minute + 1
        else:
            # A case's value is read against the lexicon and the tables only: matching it to
            # other cases' values would merge distinct unknowns ("thing102" into "thing1").
            value = canonical(self.spec, raw, self.lexicon).value
            code = self.codes.get(value)
            if code is None:
                code = self._new_code(value)
        if len(self._raw) < 1 << 20:
            self._raw[raw] = code
        return code

    def _new_code(self, value: str) -> int:
        code = len(self.values)
        self.values.append(value)
        self.codes[value] = code
        self.size = code + 1
        if code >= self.dist.shape[0]:
            grown = np.ones((2 * code, 2 * code), np.float32)
            grown[: code, : code] = self.dist[: code, : code]
            self.dist = grown
        row = np.array([self.spec.table_distance(value, v) if v else 1.0 for v in self.values], np.float32)
        self.dist[code, : code + 1] = row
        self.dist[: code + 1, code] = row
        return code

    def read_query(self, raw: str) -> Canonical:
        hit = self._query.get(raw)
        if hit is None:
            if self.is_time:
                minute = parse_time(raw)
                if minute is not None or not raw:
                    hit = Canonical("" if minute is None else _hhmm(minute))
                else:
                    note = f"{self.spec.name}: {raw!r} is not a time (HH:MM); treated as missing"
                    hit = Canonical("", False, note)
            else:
                hit = canonical(self.spec, raw, self.lexicon, self.values)
            if len(self._query) >= _QUERY_CACHE:
                self._query.clear()
            self._query[raw] = hit
        return hit

    def distances(self, value: str) -> np.ndarray | None:
        """Local distance from a present query value to every code (index 0: missing); None if missing."""
        if not value:
            return None
        if self.is_time:
            q = parse_time(value)
            minutes = np.arange(-1, DAY_MINUTES, dtype=np.float32)
            diff = np.abs(minutes - q)
            out = np.minimum(np.minimum(diff, DAY_MINUTES - diff) / np.float32(self.spec.range or 720.0), 1.0)
            out[0] = 1.0
            return out.astype(np.float32)
        code = self.codes.get(value)
        if code is not None:
            return self.dist[code, : self.size].copy()
        return np.array([1.0] + [self.spec.table_distance(value, v) for v in self.values[1:]], np.float32)

    def value(self, code: int) -> str:
        return _hhmm(code - 1) if self.is_time and code else ("" if self.is_time else self.values[code])


class _Number:
    """A float/integer feature: a float32 column, NaN for missing."""

    def __init__(self, spec: FeatureSpec) -> None:
        self.spec = spec
        self.column = np.empty(0, np.float32)

    def encode(self, raw: str) -> float:
        value = parse_number(raw, self.spec.type)
        return math.nan if value is None else value


class Retriever:
    """k-NN over a case base; `notes` and `query_values` say how the last query was read."""

    def __init__(self, model: FeatureModel | None = None, lexicon: Lexicon | None = None) -> None:
        self.lexicon = lexicon or Lexicon.load()
        self.model = model or FeatureModel.load(lexicon=self.lexicon)
        self.notes: tuple[str, ...] = ()
        self.query_values: dict[str, str] = {}  # the last query as canonicalised
        self._coded: list[_Coded] = []
        self._numbers: list[_Number] = []
        for spec in self.model.features:
            if spec.type in ("float", "integer"):
                self._numbers.append(_Number(spec))
            else:
                self._coded.append(_Coded(spec, self.lexicon))
        self._ids: list[str] = []
        self._row: dict[str, int] = {}
        self._n = 0
        self._groups: list[list[int]] = []  # joint column -> indices into _coded, high bits first
        self._shifts: list[list[int]] = []
        self._bits: list[int] = []
        self._joint: list[np.ndarray] = []
        self._planned_bits: list[int] = []
        self._missing = [0] * len(self._coded)  # per coded feature: rows with no value
        self._cap = 0  # rows allocated in every column
        # The last query's scores and each `same` feature's column: the cycle retrieves twice
        # per command with one query (of its task, and of any); indexing a case forgets them.
        self._scored: tuple[tuple, np.ndarray, dict[str, str], tuple[str, ...]] | None = None
        self._columns: dict[int, np.ndarray] = {}
        self._plan()

    @classmethod
    def from_cases(cls, cases: Iterable[Case], model: FeatureModel | None = None,
                   lexicon: Lexicon | None = None) -> Retriever:
        r = cls(model, lexicon)
        r.add_many(cases)
        return r

    def attach(self, casebase: FollowedCases) -> Retriever:
        """Index every case of `casebase` and follow it (`casebase.subscribe(self.add)`); its
        `summaries` when it has them (what retrieval reads, without building every case)."""
        summaries = getattr(casebase, "summaries", None)
        self.add_many((summaries if summaries is not None else casebase.cases).values())
        casebase.subscribe(self.add)
        return self

    def add_many(self, cases: Iterable[Case | CaseSummary]) -> None:
        """Index many cases (Case, or anything the feature model reads as one: a CaseSummary)
        as `add` would one by one, with each distinct raw value canonicalised once and the
        columns filled by numpy: 50k cases in a fraction of the time."""
        cases = list(cases)
        self._scored, self._columns = None, {}
        ids = [case.id for case in cases]
        if len(set(ids)) != len(ids) or any(cid in self._row for cid in ids):
            for case in cases:  # re-indexed ids: the one-by-one path keeps its bookkeeping
                self.add(case)
            return
        if not cases:
            return
        rows = [(case.id, self.model.case_values(case)) for case in cases]
        m = len(rows)
        codes: list[np.ndarray] = []
        for col in self._coded:
            seen: dict[str, int] = {}
            name = col.spec.name
            column = np.empty(m, np.int64)
            for r, (_, values) in enumerate(rows):
                raw = values[name]
                code = seen.get(raw)
                if code is None:
                    code = seen[raw] = col.encode(raw)
                column[r] = code
            codes.append(column)
        if any(c.size > 1 << b for c, b in zip(self._coded, self._planned_bits, strict=True)):
            self._plan()  # new values no longer fit their bits: re-pack (existing rows too)
        start = self._n
        self._grow(start + m)
        self._ids.extend(ids)
        self._row.update((cid, start + r) for r, cid in enumerate(ids))
        self._n += m
        for i, column in enumerate(codes):
            self._missing[i] += int(np.count_nonzero(column == 0))
        for g, members in enumerate(self._groups):
            joint = np.zeros(m, np.int64)
            for idx, shift in zip(members, self._shifts[g], strict=True):
                joint |= codes[idx] << shift
            self._joint[g][start: start + m] = joint
        for num in self._numbers:
            name = num.spec.name
            num.column[start: start + m] = [num.encode(values[name]) for _, values in rows]

    def __len__(self) -> int:
        return self._n

    @property
    def ids(self) -> tuple[str, ...]:
        return tuple(self._ids[: self._n])

    @property
    def nbytes(self) -> int:
        """Bytes the index holds per its rows: joint codes, number columns, one id reference each."""
        n = self._n
        per_row = sum(a.itemsize for a in self._joint) + 4 * len(self._numbers) + 8
        return n * per_row

    def add(self, case: Case) -> None:
        """Index (or re-index, same id) one case; its values are canonicalised once, here."""
        self._scored, self._columns = None, {}
        values = self.model.case_values(case)
        codes = [c.encode(values[c.spec.name]) for c in self._coded]
        for c, b in zip(self._coded, self._planned_bits, strict=True):
            if c.size > 1 << b:  # a new value no longer fits its bits: re-pack
                self._plan()
                break
        row = self._row.get(case.id)
        if row is None:
            row = self._n
            self._grow(row + 1)
            self._ids.append(case.id)
            self._row[case.id] = row
            self._n += 1
        else:  # re-indexed: forget the old row's missing values
            for i, old in enumerate(self._codes_at(row)):
                self._missing[i] -= old == 0
        for i, code in enumerate(codes):
            self._missing[i] += code == 0
        for g, members in enumerate(self._groups):
            joint = 0
            for idx, shift in zip(members, self._shifts[g], strict=True):
                joint |= codes[idx] << shift
            self._joint[g][row] = joint
        for num in self._numbers:
            num.column[row] = num.encode(values[num.spec.name])

    def retrieve(self, query: Mapping[str, str], k: int = 5, *, same: Iterable[str] = ()) -> list[Match]:
        """The k cases nearest to `query` (feature name -> value), best first; ties by case id.

        `same` names features a candidate must share with the query when the query has a value
        (the cycle passes TaskCategory: a case of another task is never reused for this one)."""
        n = self._n
        if n == 0 or k <= 0:
            known = {f.name for f in self.model.features}
            self.notes = tuple(self._unknown_notes(query, known))
            return []
        score, q_values, notes = self._scores(query)
        excluded = self._excluded(same, q_values)
        if excluded is not None:
            score = score.copy()
            score[excluded] = np.inf
        best = _top_k(score, k, self._ids)
        if excluded is not None:
            best = [row for row in best if not excluded[row]]
        self.notes = notes
        self.query_values = {f.name: q_values.get(f.name, "") for f in self.model.features}
        return [self._explain(row, q_values) for row in best]

    def _unknown_notes(self, query: Mapping[str, str], known: set[str]) -> list[str]:
        return [f"{name!r} is not a feature of the model ({', '.join(sorted(known))}); ignored"
                for name in query if name not in known]

    def _scores(self, query: Mapping[str, str]) -> tuple[np.ndarray, dict[str, str], tuple[str, ...]]:
        """Every row's weighted distance to `query` (unnormalised squares over the weights),
        the query's canonical values and the notes on it; the last query's are kept (read only)."""
        key = tuple(query.items())
        if self._scored is not None and self._scored[0] == key:
            return self._scored[1:]
        n = self._n
        notes = self._unknown_notes(query, {f.name for f in self.model.features})
        q_values: dict[str, str] = {}
        rows, const_w, varying_w = self._coded_rows(query, q_values, notes)
        score = np.empty(n, np.float32) if self._groups else np.zeros(n, np.float32)
        weight = np.full(n, const_w, np.float32) if varying_w else None
        scratch = np.empty(n, np.float32)
        for g, members in enumerate(self._groups):
            table = _joint_table([rows[i][0] for i in members])
            if g == 0:
                np.take(table, self._joint[g][:n], out=score, mode="clip")
            else:
                np.take(table, self._joint[g][:n], out=scratch, mode="clip")
                score += scratch
            if weight is not None and any(rows[i][1] is not None for i in members):
                wt = _joint_table([rows[i][1] if rows[i][1] is not None else np.zeros_like(rows[i][0])
                                   for i in members])
                np.take(wt, self._joint[g][:n], out=scratch, mode="clip")
                weight += scratch
        weight = self._add_numbers(query, n, score, weight, const_w, q_values, notes)
        if weight is not None:
            np.divide(score, np.maximum(weight, np.float32(1e-30)), out=score)
        score.flags.writeable = False  # shared with the next call on the same query
        self._scored = (key, score, q_values, tuple(notes))
        return score, q_values, tuple(notes)

    def _coded_rows(self, query: Mapping[str, str], q_values: dict[str, str], notes: list[str]
                    ) -> tuple[dict[int, tuple[np.ndarray, np.ndarray | None]], float, bool]:
        """Each coded feature's table of weighted squared local distances by code (and, for a
        feature a case may lack, the weight it adds when present); the weight every case has."""
        const_w = 0.0
        varying_w = False
        rows: dict[int, tuple[np.ndarray, np.ndarray | None]] = {}  # coded idx -> (w d^2, w present)
        for i, col in enumerate(self._coded):
            spec = col.spec
            read = col.read_query(query.get(spec.name, "") or "")
            if read.note:
                notes.append(read.note)
            q_values[spec.name] = read.value
            d = col.distances(read.value)
            width = 1 << self._planned_bits[i]
            contrib = np.zeros(width, np.float32)
            if d is None:  # the query has no value
                if spec.missing == "ignore":
                    rows[i] = (contrib, None)
                    continue
                contrib[: col.size] = spec.weight
                contrib[0] = 0.0  # code 0: the case has no value either, so they are alike
                const_w += spec.weight
                rows[i] = (contrib, None)
                continue
            contrib[: col.size] = spec.weight * d * d
            if spec.missing == "ignore" and self._missing[i]:
                contrib[0] = 0.0
                present = np.full(width, spec.weight, np.float32)
                present[0] = 0.0
                rows[i] = (contrib, present)
                varying_w = True
            else:
                const_w += spec.weight
                rows[i] = (contrib, None)
        return rows, const_w, varying_w

    def _add_numbers(self, query: Mapping[str, str], n: int, score: np.ndarray, weight: np.ndarray | None,
                     const_w: float, q_values: dict[str, str], notes: list[str]) -> np.ndarray | None:
        """The numeric features' weighted squared distances added into `score`; the weights
        per case when a feature some cases lack makes them vary (else None)."""
        for num in self._numbers:
            spec = num.spec
            raw = query.get(spec.name, "") or ""
            qv = parse_number(raw, spec.type)
            q_values[spec.name] = "" if qv is None else f"{qv:g}"
            if qv is None and raw:
                notes.append(f"{spec.name}: {raw!r} is not a number; treated as missing")
            col = num.column[:n]
            if qv is None:
                if spec.missing == "max":  # 1 against every case with a value, 0 if it has none
                    score += np.where(np.isnan(col), np.float32(0.0), np.float32(spec.weight))
                    const_w += spec.weight
                    if weight is not None:
                        weight += spec.weight
                continue
            d = np.minimum(np.abs(col - np.float32(qv)) / np.float32(spec.range or 1.0), 1.0)
            missing = np.isnan(col)
            if spec.missing == "max":
                d[missing] = 1.0
                score += spec.weight * d * d
                const_w += spec.weight
                if weight is not None:
                    weight += spec.weight
            else:
                d[missing] = 0.0
                score += spec.weight * d * d
                if weight is None:
                    weight = np.full(n, const_w, np.float32)
                weight += np.where(missing, 0.0, spec.weight).astype(np.float32)
        return weight

    def _excluded(self, same: Iterable[str], q_values: Mapping[str, str]) -> np.ndarray | None:
        """Rows whose value of a `same` feature differs from the query's, or None for no filter."""
        out: np.ndarray | None = None
        for name in same:
            idx = next((i for i, c in enumerate(self._coded) if c.spec.name == name), None)
            value = q_values.get(name, "")
            if idx is None or not value:
                continue
            code = self._coded[idx].codes.get(value, -1)
            differs = self._column(idx) != code
            out = differs if out is None else (out | differs)
        return out

    def _column(self, idx: int) -> np.ndarray:
        """One coded feature's codes for every row (kept until a case is indexed)."""
        hit = self._columns.get(idx)
        if hit is not None:
            return hit
        g = next(g for g, members in enumerate(self._groups) if idx in members)
        shift = self._shifts[g][self._groups[g].index(idx)]
        joint = self._joint[g][: self._n].astype(np.int64)
        column = self._columns[idx] = (joint >> shift) & ((1 << self._planned_bits[idx]) - 1)
        return column

    def explain(self, case_id: str, query: Mapping[str, str]) -> Match:
        """The match of one indexed case against `query` (raises KeyError for an unknown id)."""
        q_values = {c.spec.name: c.read_query(query.get(c.spec.name, "") or "").value for c in self._coded}
        for num in self._numbers:
            qv = parse_number(query.get(num.spec.name, "") or "", num.spec.type)
            q_values[num.spec.name] = "" if qv is None else f"{qv:g}"
        return self._explain(self._row[case_id], q_values)

    def _explain(self, row: int, q_values: dict[str, str]) -> Match:
        feats: dict[str, FeatureExplanation] = {}
        for g, members in enumerate(self._groups):
            joint = int(self._joint[g][row])
            for idx, shift in zip(members, self._shifts[g], strict=True):
                col = self._coded[idx]
                code = (joint >> shift) & ((1 << self._planned_bits[idx]) - 1)
                qv, cv = q_values[col.spec.name], col.value(code)
                feats[col.spec.name] = _explanation(col.spec, qv, cv, _exact(col.spec, qv, cv))
        for num in self._numbers:
            spec = num.spec
            cv = float(num.column[row])
            qv = q_values[spec.name]
            d = None
            if qv and not math.isnan(cv):
                d = min(abs(cv - float(qv)) / (spec.range or 1.0), 1.0)
            feats[spec.name] = _explanation(spec, qv, "" if math.isnan(cv) else f"{cv:g}", d)
        ordered = {f.name: feats[f.name] for f in self.model.features}
        distance = global_distance((e.weight, e.distance) for e in ordered.values())
        return Match(self._ids[row], distance, ordered)

    def _codes_at(self, row: int) -> list[int]:
        codes = [0] * len(self._coded)
        for g, members in enumerate(self._groups):
            joint = int(self._joint[g][row])
            for idx, shift in zip(members, self._shifts[g], strict=True):
                codes[idx] = (joint >> shift) & ((1 << self._planned_bits[idx]) - 1)
        return codes

    def _plan(self) -> None:
        """(Re)pack the coded features into 16-bit joint columns; re-encode existing rows."""
        old = self._decode_all() if self._n else None
        self._scored, self._columns = None, {}
        # Exact widths keep the per-query tables small; a value that outgrows its width
        # re-packs (O(n), vectorised; log2(vocabulary) times per feature at most).
        bits = [c.bits for c in self._coded]
        groups, used = _pack(bits)
        self._groups = [sorted(g) for g in groups]
        self._planned_bits = bits
        self._shifts = []
        for members in self._groups:
            shifts, acc = [], 0
            for i in reversed(members):
                shifts.append(acc)
                acc += bits[i]
            self._shifts.append(list(reversed(shifts)))
        cap = self._cap = max(len(self._ids), 16, self._cap)
        self._joint = [np.zeros(cap, np.uint16 if u <= 16 else np.uint32) for u in used]
        for num in self._numbers:
            if num.column.shape[0] < cap:
                grown = np.full(cap, np.nan, np.float32)
                grown[: num.column.shape[0]] = num.column
                num.column = grown
        if old is not None:
            for g, members in enumerate(self._groups):
                joint = np.zeros(self._n, np.uint32)
                for idx, shift in zip(members, self._shifts[g], strict=True):
                    joint |= old[idx].astype(np.uint32) << np.uint32(shift)
                self._joint[g][: self._n] = joint

    def _decode_all(self) -> list[np.ndarray]:
        n = self._n
        out: list[np.ndarray] = [np.zeros(n, np.uint32) for _ in self._coded]
        for g, members in enumerate(self._groups):
            joint = self._joint[g][:n].astype(np.uint32)
            for idx, shift in zip(members, self._shifts[g], strict=True):
                out[idx] = (joint >> np.uint32(shift)) & np.uint32((1 << self._planned_bits[idx]) - 1)
        return out

    def _grow(self, rows: int) -> None:
        cap = self._cap
        if rows <= cap:
            return
        new_cap = self._cap = max(16, 2 * cap, rows)
        for g, arr in enumerate(self._joint):
            grown = np.zeros(new_cap, arr.dtype)
            grown[:cap] = arr
            self._joint[g] = grown
        for num in self._numbers:
            grown = np.full(new_cap, np.nan, np.float32)
            grown[: num.column.shape[0]] = num.column
            num.column = grown


def _pack(bits: list[int]) -> tuple[list[list[int]], list[int]]:
    """Features into as few 16-bit columns as first-fit finds (one gather each), then balanced
    (largest first into the emptiest column that fits): a query builds tables of 2**bits per
    column, so 11+2 and 5+3+3 bits cost far less than 11+5 and 3+2."""
    wide = [i for i in range(len(bits)) if bits[i] > _JOINT_BITS]  # a column (uint32) each
    order = sorted((i for i in range(len(bits)) if bits[i] <= _JOINT_BITS), key=lambda i: -bits[i])
    used: list[int] = []
    for i in order:  # first-fit decreasing: how many columns
        g = next((g for g, total in enumerate(used) if total + bits[i] <= _JOINT_BITS), None)
        if g is None:
            used.append(bits[i])
        else:
            used[g] += bits[i]
    count = len(used)
    while True:
        groups: list[list[int]] = [[] for _ in range(count)]
        used = [0] * count
        for i in order:
            fits = [g for g in range(count) if used[g] + bits[i] <= _JOINT_BITS]
            if not fits:
                break
            g = min(fits, key=lambda g: used[g])
            groups[g].append(i)
            used[g] += bits[i]
        else:
            packed = [(g, u) for g, u in zip(groups, used, strict=True) if g]
            packed += [([i], bits[i]) for i in wide]
            return [g for g, _ in packed], [u for _, u in packed]
        count += 1


def global_distance(pairs: Iterable[tuple[float, float]]) -> float:
    """sqrt(sum w d^2) / sqrt(sum w) over (weight, local distance) pairs; 0 when no weight counts."""
    total_w = total = 0.0
    for w, d in pairs:
        total_w += w
        total += w * d * d
    return min(math.sqrt(total / total_w), 1.0) if total_w > 0 else 0.0


def _joint_table(rows: list[np.ndarray]) -> np.ndarray:
    """Sum of per-feature rows over the joint code space (first row in the high bits)."""
    table = rows[0]
    for r in rows[1:]:
        table = (table[:, None] + r[None, :]).ravel()
    return table


def _top_k(score: np.ndarray, k: int, ids: list[str]) -> list[int]:
    """Rows of the k smallest scores; equal scores by case id ascending."""
    n = score.shape[0]
    k = min(k, n)
    full = n // _BLOCK * _BLOCK
    if full >= _BLOCK * k * 4:
        minima = score[:full].reshape(-1, _BLOCK).min(axis=1)
        if full < n:
            minima = np.append(minima, score[full:].min())
        bound = np.partition(minima, k - 1)[k - 1]  # >= the k-th smallest score
    else:
        bound = np.partition(score, k - 1)[k - 1]
    cand = np.flatnonzero(score <= bound)
    cand_scores = score[cand]
    kth = np.partition(cand_scores, k - 1)[k - 1]
    below = cand[cand_scores < kth]
    ties = cand[cand_scores == kth]
    need = k - below.shape[0]
    chosen = sorted(below.tolist(), key=lambda r: (score[r], ids[r]))
    tied = heapq.nsmallest(need, ties.tolist(), key=lambda r: ids[r])
    return chosen + tied


def _explanation(spec: FeatureSpec, q: str, c: str, d: float | None) -> FeatureExplanation:
    if d is None:  # a side missing
        if spec.missing == "ignore":
            return FeatureExplanation(q, c, 0.0, 0.0, 0.0)
        d = 0.0 if not q and not c else 1.0  # both missing are alike
    return FeatureExplanation(q, c, spec.weight, d, spec.weight * d * d)


def _exact(spec: FeatureSpec, q: str, c: str) -> float | None:
    """The local distance in float64 (the index ranks in float32); None if a side is missing."""
    if not q or not c:
        return None
    if spec.type == "time":
        return time_distance(parse_time(q), parse_time(c), spec.range or 720.0)
    return spec.table_distance(q, c)


def _hhmm(minute: int) -> str:
    return f"{minute // 60:02d}:{minute % 60:02d}"
