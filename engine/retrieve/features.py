"""The retrieval feature model (cases/features.yaml) and its local distances, each in [0, 1]."""
from __future__ import annotations

import difflib
import math
import os
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from rapidfuzz import process
from rapidfuzz.distance import OSA

from engine.clock import parse_time, time_distance
from engine.errors import IdroError
from engine.paths import shipped_cases_dir
from engine.rtdl.model import Case
from engine.understand.lexicon import VALUE_SECTIONS, Lexicon, normalise
from engine.understand.query import Query
from engine.yamlfile import bounded, read_yaml_file

TYPES = ("string", "float", "integer", "boolean", "time")
SOURCES = ("context", "task_category", "handling_object", "object_state")
MISSING = ("max", "ignore")
_BOOL_SECTIONS = ("booleans",)


@dataclass(frozen=True)
class FeatureSpec:
    name: str
    type: str
    weight: float
    source: str = "context"
    missing: str = "max"  # max: distance 1 if one side is missing (0 if both); ignore: weight dropped
    range: float | None = None  # numbers: units; time: minutes
    vocabulary: tuple[str, ...] = ()
    similar: Mapping[frozenset[str], float] = field(default_factory=dict)

    @property
    def categorical(self) -> bool:
        return self.type in ("string", "boolean")

    def table_distance(self, a: str, b: str) -> float:
        """Local distance of two canonical, present string values."""
        if a == b:
            return 0.0
        return self.similar.get(frozenset((a, b)), 1.0)


@dataclass(frozen=True)
class Canonical:
    """A raw value read for a feature: `value` ("" = missing), `known`, and how it was read."""

    value: str
    known: bool = True
    note: str | None = None


@dataclass(frozen=True)
class FeatureExplanation:
    """One feature's share of a match; contribution = weight * distance**2 (0 when ignored)."""

    query: str
    case: str
    weight: float
    distance: float
    contribution: float


@dataclass(frozen=True)
class Match:
    case_id: str
    distance: float
    features: dict[str, FeatureExplanation]


class FeatureModel:
    def __init__(self, features: Iterable[FeatureSpec], where: str = "features") -> None:
        self.features: tuple[FeatureSpec, ...] = tuple(features)
        self.where = where
        if not self.features:
            raise IdroError("no features defined; list at least one under `features:`", where=where)

    @classmethod
    def load(cls, path: Path | None = None, lexicon: Lexicon | None = None, *,
             paper: bool = True) -> FeatureModel:
        """Read cases/features.yaml (or `path`, or DIR/features.yaml when `path` is a directory).

        `paper`: the model must define exactly the paper's eight features, the query's, each
        once (what a case base's model is for); False admits any, for queries built by hand."""
        path = Path(path) if path else shipped_cases_dir() / "features.yaml"
        follow = True
        if path.is_dir():
            # A case base's own model, found there: read only when a regular file inside it (a
            # link, a FIFO or a directory there is an error, not a silent fall-back).
            own = path / "features.yaml"
            shipped = shipped_cases_dir() / "features.yaml"
            path, follow = (own, False) if os.path.lexists(own) else (shipped, True)
        data = read_yaml_file(path, what="the feature model", follow=follow, max_nodes=MAX_NODES) or {}
        lex = lexicon or Lexicon.load()
        if not isinstance(data, dict) or not isinstance(data.get("features"), list):
            raise IdroError("expected a top-level `features:` list", where=str(path))
        _known_keys(data, ("features",), "the feature model", str(path))
        specs = [_spec(item, i, str(path), lex) for i, item in enumerate(data["features"])]
        _check_names(specs, str(path), paper=paper)
        return cls(specs, where=str(path))

    def case_values(self, case: Case) -> dict[str, str]:
        """Feature name -> the case's raw value ("" when the case has none)."""
        out = {}
        for f in self.features:
            if f.source == "task_category":
                out[f.name] = case.task_category
            elif f.source == "handling_object":
                out[f.name] = case.obj
            elif f.source == "object_state":
                out[f.name] = case.object_state
            else:
                out[f.name] = case.feature(f.name) or ""
        return out

    @property
    def object_similarity(self) -> Mapping[frozenset[str], float]:
        """The handled object's similarity table: kinds alike enough to offer one for the other."""
        return next((f.similar for f in self.features if f.source == "handling_object"), {})

    @property
    def weights(self) -> dict[str, float]:
        return {f.name: f.weight for f in self.features}


def canonical(spec: FeatureSpec, raw: str, lexicon: Lexicon, known: Iterable[str] = ()) -> Canonical:
    """Canonicalise a string/boolean value: lexicon synonyms and plurals, then a fuzzy match
    (OSA similarity >= lexicon.value_similarity) against the lexicon, the similarity table
    and `known` values; else the value stays as said (normalised) and is reported unknown."""
    text = normalise(raw or "")
    if not text:
        return Canonical("")
    sections = spec.vocabulary or (_BOOL_SECTIONS if spec.type == "boolean" else ())
    hit = lexicon.lookup(text, sections) if sections else None
    if hit is not None:
        return Canonical(hit)
    candidates: dict[str, str] = lexicon.phrase_table(sections) if sections else {}
    for pair in spec.similar:
        for v in pair:
            candidates.setdefault(normalise(v), v)
    for v in known:
        if v:
            candidates.setdefault(normalise(v), v)
    if text in candidates:
        return Canonical(candidates[text])
    if len(text) >= lexicon.min_length and candidates and text.replace(" ", "").isalpha():
        best = process.extractOne(text, list(candidates), scorer=OSA.normalized_similarity,
                                  score_cutoff=lexicon.value_similarity)
        if best is not None:
            value = candidates[best[0]]
            return Canonical(value, True, f"{spec.name}: {raw!r} read as {value!r}")
    value = text.replace(" ", "_")
    return Canonical(value, False, f"{spec.name}: {raw!r} is not a known value; compared as said")






def parse_number(raw: str, type_: str) -> float | None:
    try:
        value = float(raw)
    except (TypeError, ValueError):
        return None
    if math.isnan(value) or math.isinf(value):
        return None
    return float(round(value)) if type_ == "integer" else value


def number_distance(a: float, b: float, range_: float) -> float:
    return min(abs(a - b) / range_, 1.0)


def local_distance(spec: FeatureSpec, a: str, b: str, lexicon: Lexicon) -> float | None:
    """Local distance of two raw values; None when the pair is ignored (missing, `ignore`)."""
    if spec.categorical:
        ca, cb = canonical(spec, a, lexicon).value, canonical(spec, b, lexicon).value
        has_a, has_b = bool(ca), bool(cb)
        pair = spec.table_distance(ca, cb) if has_a and has_b else None
    elif spec.type == "time":
        ta, tb = parse_time(a), parse_time(b)
        has_a, has_b = ta is not None, tb is not None
        pair = time_distance(ta, tb, spec.range or 720.0) if has_a and has_b else None
    else:
        na, nb = parse_number(a, spec.type), parse_number(b, spec.type)
        has_a, has_b = na is not None, nb is not None
        pair = number_distance(na, nb, spec.range or 1.0) if has_a and has_b else None
    if pair is not None:
        return pair
    if spec.missing == "ignore":
        return None
    return 0.0 if not has_a and not has_b else 1.0  # both missing: alike


#: The paper's eight features (Fig. 4): the query's keys (engine/understand/query.py).
PAPER_FEATURES = tuple(Query("", "").features())
#: Weights are relative; a weight this large would overflow the sum of squares.
MAX_WEIGHT = 1000.0
#: A time range longer than a day means nothing: times of day are cyclic.
MAX_TIME_RANGE = 24 * 60


def _check_names(specs: list[FeatureSpec], where: str, *, paper: bool) -> None:
    """Each feature once; with `paper`, every feature the query gives and no other (the query
    would never give its value: its weight would only push cases away)."""
    seen: set[str] = set()
    for spec in specs:
        if paper and spec.name not in PAPER_FEATURES:
            raise IdroError(f"feature {_shown(spec.name)} is not one of the query's features "
                            f"({', '.join(PAPER_FEATURES)}); fix its name", where=where)
        if spec.name in seen:
            raise IdroError(f"feature {spec.name} is defined twice; keep one", where=where)
        seen.add(spec.name)
    missing = [n for n in PAPER_FEATURES if n not in seen] if paper else []
    if missing:
        raise IdroError(f"feature{'s' if len(missing) > 1 else ''} {', '.join(missing)} "
                        f"missing; the model needs all of {', '.join(PAPER_FEATURES)}", where=where)


#: YAML nodes a feature model may have (the shipped one has under 300).
MAX_NODES = 10_000
#: What a feature may say (the comment atop cases/features.yaml explains each).
FEATURE_KEYS = ("name", "type", "weight", "source", "missing", "range", "vocabulary", "similar")


def _known_keys(data: Mapping[Any, Any], known: tuple[str, ...], what: str, where: str) -> None:
    """A key the model does not know is a mistake (`wieght:`), never ignored: name it, with
    the nearest known key."""
    unknown = [k for k in data if k not in known]
    if not unknown:
        return
    first = unknown[0]
    near = difflib.get_close_matches(str(first), known, n=1, cutoff=0.6)
    hint = f"did you mean {near[0]!r}?" if near else f"the keys are {', '.join(known)}"
    more = f" (and {len(unknown) - 1} more unknown keys)" if len(unknown) > 1 else ""
    raise IdroError(f"{what}: unknown key {_shown(first)}{more}; {hint}", where=where)


def _shown(value: Any) -> str:
    return bounded(value, 40)


def _spec(item: Any, i: int, where: str, lex: Lexicon) -> FeatureSpec:
    at = f"{where} (feature {i + 1})"
    if not isinstance(item, dict) or "name" not in item:
        raise IdroError("each feature needs a mapping with at least name, type and weight", where=at)
    if not isinstance(item["name"], str) or not item["name"].strip():
        raise IdroError(f"name must be a feature name, not {_shown(item['name'])}", where=at)
    name = item["name"].strip()
    at = f"{where} (feature {name})"
    type_ = str(item.get("type", "string"))
    if type_ not in TYPES:
        raise IdroError(f"type {_shown(item.get('type'))} is not one of {', '.join(TYPES)}", where=at)
    raw_weight = item.get("weight", 1)
    weight = _number(raw_weight)
    if weight is None or not 0 < weight <= MAX_WEIGHT:
        raise IdroError(f"weight {_shown(raw_weight)} must be a number above 0 and at most "
                        f"{MAX_WEIGHT:g}", where=at)
    source = str(item.get("source", "context"))
    if source not in SOURCES:
        raise IdroError(f"source {_shown(item.get('source'))} is not one of {', '.join(SOURCES)}", where=at)
    missing = str(item.get("missing", "max"))
    if missing not in MISSING:
        raise IdroError(f"missing {_shown(item.get('missing'))} is not one of {', '.join(MISSING)}",
                        where=at)
    range_ = _range(item.get("range"), type_, at)
    raw_vocabulary = item.get("vocabulary") or []
    if not isinstance(raw_vocabulary, list) or not all(isinstance(v, str) for v in raw_vocabulary):
        raise IdroError(f"vocabulary must be a list of lexicon sections ({', '.join(VALUE_SECTIONS)}), "
                        f"not {_shown(raw_vocabulary)}", where=at)
    unknown = [v for v in raw_vocabulary if v not in VALUE_SECTIONS]
    if unknown:
        raise IdroError(f"vocabulary {_shown(unknown[0])} is not a lexicon section; use "
                        f"{', '.join(VALUE_SECTIONS)}", where=at)
    vocabulary = tuple(raw_vocabulary)
    spec = FeatureSpec(name, type_, weight, source, missing, range_, vocabulary)
    rows = item.get("similar") or []
    if not isinstance(rows, list):
        raise IdroError(f"similar must be a list of [a, b, distance] rows, not {_shown(rows)}", where=at)
    similar: dict[frozenset[str], float] = {}
    for row in rows:
        if not (isinstance(row, list) and len(row) == 3
                and all(isinstance(v, str | int | float) and not isinstance(v, bool) for v in row[:2])):
            raise IdroError(f"similar entry {_shown(row)} must be [a, b, distance]", where=at)
        a, b = (canonical(spec, str(v), lex).value for v in row[:2])
        d = _number(row[2])
        if d is None or not 0.0 <= d <= 1.0:
            raise IdroError(f"similar distance {_shown(row[2])} for {_shown(row[0])}~{_shown(row[1])} "
                            "must be in [0, 1]", where=at)
        similar[frozenset((a, b))] = d
    _known_keys(item, FEATURE_KEYS, f"feature {name}", at)  # last: each known key's problem first
    return FeatureSpec(name, type_, weight, source, missing, range_, vocabulary, similar)


def _number(raw: Any) -> float | None:
    """A finite number (YAML's .inf and .nan are not), else None."""
    if isinstance(raw, bool):
        return None
    try:
        value = float(raw)
    except (TypeError, ValueError, OverflowError):
        return None
    return value if math.isfinite(value) else None


def _range(raw: Any, type_: str, at: str) -> float | None:
    if type_ == "time":
        if raw is None:
            return 720.0
        # A bare number is minutes (which is also how YAML 1.1 reads an unquoted 12:00).
        minutes = _number(raw) if isinstance(raw, int | float) else parse_time(str(raw))
        if minutes is None or not 0 < minutes <= MAX_TIME_RANGE:
            raise IdroError(f"time range {_shown(raw)} must be a positive HH:MM duration of at most "
                            "24:00, e.g. '12:00'", where=at)
        return float(minutes)
    if type_ in ("float", "integer"):
        value = _number(raw)
        if value is None or not value > 0:
            raise IdroError(f"a {type_} feature needs a positive, finite `range`, not {_shown(raw)}",
                            where=at)
        return value
    return None
