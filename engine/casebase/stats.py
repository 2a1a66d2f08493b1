"""What the case base holds and how it grew (`idro cases stats`, issue 13): cases per task
category and provenance, cases added per day, each case's distance to its nearest other case of
the same task, and uses per case.

The distance is the retrieval's own (engine/retrieve/): the caller hands in the retriever, so
this module, earlier in the road than retrieve/, does not import it. The rows of a task
category can be kept (a `Memo`: the case base's index) and given back while none of its cases
changed: a 20k-case base's neighbours take 20k retrievals, its statistics from the index none.
"""
from __future__ import annotations

import dataclasses
import hashlib
import statistics
from collections import Counter
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

from engine.rtdl.model import Case

# Provenance as a user reads it: the RTDL's source, named for how the case got there.
ORIGINS = {"hand-written": "hand-written", "derived": "retained", "taught": "taught"}
BIN = 0.1  # width of the nearest-neighbour histogram's bins
CLOSEST = 5  # the closest pairs listed: the near-duplicates, if any
NEIGHBOURS = 6  # the nearest cases of its task each case is compared with for near-copies


class _Match(Protocol):
    case_id: str
    distance: float


class Retrieval(Protocol):
    """The retrieval seam: engine.retrieve.similarity.Retriever over the same cases."""

    def retrieve(self, query: Mapping[str, str], k: int = 5, *,
                 same: Iterable[str] = ()) -> Sequence[_Match]: ...


class CaseValues(Protocol):
    """engine.retrieve.features.FeatureModel: a case's values as a query."""

    def case_values(self, case: Case) -> dict[str, str]: ...


class Memo(Protocol):
    """Where the rows of each task category are kept (CaseBase.stats_memo): given back while
    the category holds the same cases, read from the same files."""

    def recall(self, category: str, ids: Sequence[str]) -> Any | None: ...

    def keep(self, category: str, ids: Sequence[str], rows: Any) -> None: ...


def setting(values: Any, near_copy: float, sources: Iterable[str | Path]) -> str:
    """What a category's rows depend on besides its cases: the feature model as read, the
    near-copy distance and the code and files that compute them (`sources`)."""
    h = hashlib.sha256(repr(_canonical((getattr(values, "features", values), near_copy))).encode())
    for path in (__file__, *sources):
        h.update(Path(path).read_bytes())
    return h.hexdigest()


def _canonical(value: Any) -> Any:
    """`value` with its sets and mappings in a fixed order: a frozenset's repr follows the
    process's string hashing, which differs from one process to the next."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        fields = dataclasses.fields(value)
        return (type(value).__name__, *(_canonical(getattr(value, f.name)) for f in fields))
    if isinstance(value, Mapping):
        return sorted((repr(_canonical(k)), _canonical(v)) for k, v in value.items())
    if isinstance(value, (set, frozenset)):
        return sorted(repr(_canonical(v)) for v in value)
    if isinstance(value, (list, tuple)):
        return tuple(_canonical(v) for v in value)
    return value


@dataclass(frozen=True)
class CaseStat:
    id: str
    category: str
    origin: str  # hand-written | retained | taught (another source as it is written)
    created: str  # ISO 8601, "" when not recorded (the shipped cases)
    uses: int  # the provenance's use count: runs that updated the case
    nearest: str | None  # the nearest other case of the same task category (None: it is alone)
    distance: float | None  # the retrieval's distance to it

    @property
    def updated(self) -> bool:
        return self.uses > 0


@dataclass(frozen=True)
class Day:
    date: str  # YYYY-MM-DD, or YYYY-MM-DD HH:00 when everything happened on one day
    retained: int
    taught: int
    uses: int  # uses recorded that day (those a case still lists)
    total: int  # cases after that day


@dataclass(frozen=True)
class NearCopy:
    """Two cases of one task that retrieval hardly tells apart (rules/retain.yaml near_copy)."""
    a: str
    b: str
    distance: float


@dataclass(frozen=True)
class Stats:
    cases: tuple[CaseStat, ...]  # by id
    growth: tuple[Day, ...]  # the days cases were added or used, oldest first
    dated: int  # cases with a creation date (the rest were there from the start)
    near_copies: tuple[NearCopy, ...] = ()  # nearest first
    near_copy: float = 0.0  # the distance below which two cases of a task are near-copies

    def by_category(self) -> dict[str, Counter[str]]:
        """Per task category: its cases per origin, plus `updated` and `uses`."""
        out: dict[str, Counter[str]] = {}
        for c in self.cases:
            row = out.setdefault(c.category, Counter())
            row["cases"] += 1
            row[c.origin] += 1
            row["updated"] += c.updated
            row["uses"] += c.uses
        return dict(sorted(out.items()))

    def by_origin(self) -> dict[str, int]:
        """Cases per origin and how many of them were updated by a use (of any origin)."""
        counts = Counter(c.origin for c in self.cases)
        out = {o: counts.get(o, 0) for o in ORIGINS.values()}
        out |= {o: n for o, n in sorted(counts.items()) if o not in out}
        out["updated"] = sum(c.updated for c in self.cases)
        return out

    def distances(self) -> list[float]:
        return sorted(c.distance for c in self.cases if c.distance is not None)

    def distance_summary(self) -> dict[str, float] | None:
        """min, quartiles, median, mean and max of the nearest-neighbour distances."""
        d = self.distances()
        if not d:
            return None
        q = statistics.quantiles(d, n=4, method="inclusive") if len(d) > 1 else [d[0]] * 3
        return {"min": d[0], "q1": q[0], "median": q[1], "q3": q[2], "max": d[-1],
                "mean": statistics.fmean(d)}

    def histogram(self, width: float = BIN) -> list[tuple[float, float, int]]:
        """(from, to, cases) over [0, 1]; the last bin includes 1."""
        bins = max(1, round(1 / width))
        counts = [0] * bins
        for d in self.distances():
            counts[min(bins - 1, int(d / width + 1e-9))] += 1
        return [(round(i * width, 6), round((i + 1) * width, 6), n) for i, n in enumerate(counts)]

    def closest(self, n: int = CLOSEST) -> list[CaseStat]:
        """The cases nearest to another of their task (each pair once), nearest first."""
        seen: set[frozenset[str]] = set()
        out = []
        for c in sorted((c for c in self.cases if c.distance is not None),
                        key=lambda c: (c.distance, c.id)):
            pair = frozenset((c.id, c.nearest or ""))
            if pair not in seen:
                seen.add(pair)
                out.append(c)
        return out[:n]

    def alone(self) -> list[str]:
        """Cases with no other case of their task category."""
        return [c.id for c in self.cases if c.nearest is None]

    def most_used(self, n: int = 10) -> list[CaseStat]:
        return sorted((c for c in self.cases if c.uses), key=lambda c: (-c.uses, c.id))[:n]

    def uses_histogram(self) -> dict[str, int]:
        """Cases by how often they were used: 0, 1, 2-4, 5-9, 10+."""
        bands = (("0", 0, 0), ("1", 1, 1), ("2-4", 2, 4), ("5-9", 5, 9), ("10+", 10, None))
        return {label: sum(lo <= c.uses and (hi is None or c.uses <= hi) for c in self.cases)
                for label, lo, hi in bands}

    def to_json(self) -> dict[str, Any]:
        return {
            "cases": len(self.cases),
            "by_category": {k: dict(v) for k, v in self.by_category().items()},
            "by_provenance": self.by_origin(),
            "growth": [vars(d) for d in self.growth],
            "nearest_distance": {"summary": self.distance_summary(),
                                 "histogram": [{"from": a, "to": b, "cases": n}
                                               for a, b, n in self.histogram()],
                                 "alone": self.alone()},
            "near_copies": {"below": self.near_copy, "count": len(self.near_copies),
                            "pairs": [vars(p) for p in self.near_copies]},
            "uses": {"total": sum(c.uses for c in self.cases), "histogram": self.uses_histogram()},
            "per_case": [vars(c) | {"updated": c.updated} for c in self.cases],
        }


def case_stats(cases: Mapping[str, Case], retriever: Retrieval | Callable[[list[Case]], Retrieval],
               values: CaseValues, near_copy: float = 0.0, memo: Memo | None = None) -> Stats:
    """The statistics of `cases`; `retriever` indexes the same cases (Retriever.from_cases), or
    builds an index of the cases it is given: then each task category gets its own, and a
    case's neighbours are looked for among its category's cases only (the same ranks and
    distances: retrieval compares a case only with cases of its own task), so a 20k-case base
    costs the sum of the categories' squares, not the square of the whole.
    `near_copy`: the distance below which two cases of a task are near-copies (the callers pass
    rules/retain.yaml's, engine.retain.ids.retain_rules, a later phase; 0 looks for none).
    `memo` (with a builder only): each category's rows are taken from it when it has them,
    and kept there when computed."""
    rows: list[CaseStat] = []
    pairs: dict[frozenset[str], NearCopy] = {}
    groups: dict[str, list[str]] = {}
    for cid in sorted(cases):
        groups.setdefault(cases[cid].task_category, []).append(cid)
    one = retriever if hasattr(retriever, "retrieve") else None
    for category, ids in groups.items():
        known = memo.recall(category, ids) if memo is not None and one is None else None
        if known is not None:
            try:
                found = [CaseStat(*r) for r in known["rows"]], [NearCopy(*p) for p in known["pairs"]]
            except (TypeError, KeyError):
                known = None
        if known is None:
            index = one or retriever([cases[cid] for cid in ids])  # type: ignore[operator]
            found = _category_stats(ids, cases, index, values, near_copy)
            if memo is not None and one is None:
                memo.keep(category, ids, {"rows": [list(vars(r).values()) for r in found[0]],
                                          "pairs": [list(vars(p).values()) for p in found[1]]})
        rows += found[0]
        for p in found[1]:
            key = frozenset((p.a, p.b))
            if key not in pairs or p.distance < pairs[key].distance:
                pairs[key] = p
    rows.sort(key=lambda r: r.id)
    copies = tuple(sorted(pairs.values(), key=lambda p: (p.distance, p.a, p.b)))
    return Stats(tuple(rows), _growth(cases.values()), sum(bool(r.created) for r in rows),
                 copies, near_copy)


def _category_stats(ids: list[str], cases: Mapping[str, Case], index: Retrieval, values: CaseValues,
                    near_copy: float) -> tuple[list[CaseStat], list[NearCopy]]:
    """The rows of one task category's cases, and its near-copy pairs."""
    rows = []
    pairs: dict[frozenset[str], NearCopy] = {}
    for cid in ids:
        case = cases[cid]
        prov = case.provenance
        near = _neighbours(case, index, values, cases)
        nearest, distance = near[0] if near else (None, None)
        rows.append(CaseStat(cid, case.task_category, ORIGINS.get(prov.source, prov.source),
                             prov.created or "", prov.use_count, nearest, distance))
        for other, d in near:
            key = frozenset((cid, other))
            if d < near_copy and (key not in pairs or d < pairs[key].distance):
                a, b = sorted(key)
                pairs[key] = NearCopy(a, b, d)
    return rows, list(pairs.values())


def _neighbours(case: Case, retriever: Retrieval, values: CaseValues,
                cases: Mapping[str, Case]) -> list[tuple[str, float]]:
    """The nearest other cases of the case's task category, nearest first, as retrieval would
    rank them for a command with the case's own features (itself, at distance 0, is passed over)."""
    query = {k: str(v) for k, v in values.case_values(case).items()}
    return [(m.case_id, float(m.distance))
            for m in retriever.retrieve(query, k=min(len(cases), NEIGHBOURS + 1), same=("TaskCategory",))
            if m.case_id != case.id and m.case_id in cases]


def _growth(cases: Iterable[Case]) -> tuple[Day, ...]:
    """Cases added and uses recorded per day; per hour when all of it fell on one day (a session,
    a benchmark run)."""
    cases = list(cases)
    stamps = [(c.provenance.created, ORIGINS.get(c.provenance.source, c.provenance.source))
              for c in cases if c.provenance.created]
    stamps += [(u.when, "uses") for c in cases for u in c.provenance.uses if u.when]
    one_day = len({when[:10] for when, _ in stamps}) == 1
    added: dict[str, Counter[str]] = {}
    for when, what in stamps:
        period = f"{when[:10]} {when[11:13]}:00" if one_day and len(when) >= 13 else when[:10]
        added.setdefault(period, Counter())[what] += 1
    total = sum(not c.provenance.created for c in cases)
    out = []
    for day in sorted(added):
        n = added[day]
        total += sum(v for k, v in n.items() if k != "uses")
        out.append(Day(day, n["retained"], n["taught"], n["uses"], total))
    return tuple(out)
