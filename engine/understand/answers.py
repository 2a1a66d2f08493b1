"""Answer understanding: a user's plain-words reply to an `Ask` -> polarity and value.

The words are data (rules/answers.yaml); the interaction and task models decide what an
understood answer means for the plan. For a choice question (`Ask.options` holds the offered
value first, then the alternative, e.g. ("can", "glass")), naming a value answers it: the
offered one is a yes, another one a no ("I'd rather have a glass").

An answer is read clause by clause ("no, a can is fine": the last clause that says yes or no
decides), a hedge or a request to repeat anywhere makes it unclear ("can you repeat that",
"not sure"), and a value a negative reaches is refused ("yes, but not the can" is a no).
"""
from __future__ import annotations

import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

import yaml

from engine.decisions import Ask
from engine.errors import IdroError
from engine.paths import rules_dir
from engine.yamlfile import parsed_once

Polarity = Literal["yes", "no", "unknown"]
Mark = Literal["yes", "no", "prefer", "unclear"]
_YES_NO = {"yes", "no"}
_CLAUSE_PUNCT = re.compile(r"[,;:.!?]+")


@dataclass(frozen=True)
class Interpretation:
    polarity: Polarity
    value: str | None = None


@dataclass(frozen=True)
class AnswerWords:
    """rules/answers.yaml, tokenised: phrases are token tuples, each with the mark it makes."""

    yes_phrases: tuple[tuple[str, ...], ...]
    no_phrases: tuple[tuple[str, ...], ...]
    yes_words: frozenset[str]
    no_words: frozenset[str]
    preference_markers: frozenset[str]
    values: Mapping[str, str]
    unclear_phrases: tuple[tuple[str, ...], ...] = ()
    negators: frozenset[str] = frozenset()
    clause_breaks: frozenset[str] = frozenset()
    modal_subjects: frozenset[str] = frozenset()

    def table(self) -> tuple[tuple[tuple[str, ...], Mark], ...]:
        """Every phrase and word with its mark, longest first: the longest match wins."""
        rows: dict[tuple[str, ...], Mark] = {}
        for group, mark in ((((w,) for w in self.no_words), "no"), (((w,) for w in self.yes_words), "yes"),
                            (self.no_phrases, "no"), (self.yes_phrases, "yes"),
                            (((w,) for w in self.preference_markers), "prefer"),
                            (self.unclear_phrases, "unclear")):
            for phrase in group:
                rows[phrase] = mark  # later groups win a tie: a marker over "rather", unclear over all
        return tuple(sorted(rows.items(), key=lambda r: (-len(r[0]), r[0])))


def _normal(text: str) -> str:
    low = text.lower().replace("\u2019", "'")
    return re.sub(r"\bo\s*\.\s*k\b\.?", "ok", low)


def tokens(text: str) -> list[str]:
    """Lower-case word tokens; "o.k." and "O.K" read as "ok"."""
    return re.findall(r"[a-z0-9_']+", _normal(text))


def load_words(path: Path | None = None) -> AnswerWords:
    """rules/answers.yaml (or `path`), parsed once per content (engine.yamlfile); an edit is seen."""
    path = path or rules_dir() / "answers.yaml"
    try:
        raw = path.read_bytes()
        return parsed_once(path, raw, lambda b: _words_of(yaml.safe_load(b.decode("utf-8")) or {}, path),
                           kind="answers")
    except (OSError, yaml.YAMLError) as exc:
        raise IdroError(f"cannot read the answer words ({exc}); restore the file from the "
                        "repository", where=str(path)) from exc


def _words_of(data: Any, path: Path) -> AnswerWords:
    if not isinstance(data, dict):
        raise IdroError("expected a mapping of 'affirmative:', 'negative:' and 'values:'", where=str(path))

    def section(name: str, required: bool = True) -> Mapping[str, list[str]]:
        part = data.get(name)
        if part is None and not required:
            return {}
        if not isinstance(part, dict):
            raise IdroError(f"'{name}:' must map 'phrases' and 'words' to lists", where=str(path))
        return part

    def listed(name: str) -> list[str]:
        part = data.get(name) or []
        if not isinstance(part, list):
            raise IdroError(f"'{name}:' must be a list of words", where=str(path))
        return [str(w) for w in part]

    def phrases(*items: Any) -> tuple[tuple[str, ...], ...]:
        found = {tuple(tokens(str(p))) for p in items}
        return tuple(sorted((p for p in found if p), key=lambda p: (-len(p), p)))

    def words(items: Iterable[Any]) -> frozenset[str]:
        return frozenset(t for w in items for t in tokens(str(w)))

    values = data.get("values") or {}
    if not isinstance(values, dict):
        raise IdroError("'values:' must map a word to its canonical value", where=str(path))
    yes, no = section("affirmative"), section("negative")
    indifferent, unclear = section("indifferent", False), section("unclear", False)
    markers = listed("preference_markers")
    return AnswerWords(
        yes_phrases=phrases(*(yes.get("phrases") or ()), *(indifferent.get("phrases") or ())),
        no_phrases=phrases(*(no.get("phrases") or ())),
        yes_words=words([*(yes.get("words") or ()), *(indifferent.get("words") or ())]),
        no_words=words(no.get("words") or ()),
        preference_markers=frozenset(p[0] if len(p) == 1 else " ".join(p) for p in phrases(*markers)),
        values={str(k).lower(): str(v).lower() for k, v in values.items()},
        unclear_phrases=phrases(*(unclear.get("phrases") or ()), *(unclear.get("words") or ())),
        negators=words(listed("negators")),
        clause_breaks=words(listed("clause_breaks")),
        modal_subjects=words(listed("modal_subjects")),
    )


@dataclass(frozen=True)
class _Clause:
    marks: tuple[tuple[int, Mark], ...]  # (token position, mark), in reading order
    values: tuple[tuple[int, str], ...]  # (token position, canonical value)

    def stance(self, pos: int) -> Mark | None:
        """The mark that reaches the value at `pos`: the nearest before it, else the first after."""
        before = [m for p, m in self.marks if p < pos]
        after = [m for p, m in self.marks if p > pos]
        return before[-1] if before else (after[0] if after else None)

    def polarity(self) -> Mark | None:
        said = [m for _, m in self.marks if m != "unclear"]
        return said[-1] if said else None


def _clauses(answer: str, words: AnswerWords, vocabulary: Mapping[str, str]) -> list[_Clause]:
    table = words.table()
    markers = {tuple(m.split()) for m in words.preference_markers}
    out: list[_Clause] = []
    chunks: list[list[str]] = []
    for piece in _CLAUSE_PUNCT.split(_normal(answer)):
        chunks.append([])
        for tok in re.findall(r"[a-z0-9_']+", piece):
            if tok in words.clause_breaks:
                chunks.append([])
            else:
                chunks[-1].append(tok)
    for toks in (c for c in chunks if c):
        marks: list[tuple[int, Mark]] = []
        values: list[tuple[int, str]] = []
        i = 0
        while i < len(toks):
            hit = next(((p, m) for p, m in table if tuple(toks[i:i + len(p)]) == p), None)
            if hit is None:
                nxt = toks[i + 1] if i + 1 < len(toks) else ""
                if toks[i] in vocabulary and nxt not in words.modal_subjects:
                    values.append((i, vocabulary[toks[i]]))
                i += 1
                continue
            phrase, mark = hit
            mark = "prefer" if phrase in markers else mark
            end = i + len(phrase)
            if mark == "yes" and end < len(toks) and toks[end] in words.negators:
                mark, end = "no", end + 1  # "absolutely not", "of course not"
            elif mark == "no" and len(phrase) == 1 and phrase[0] in words.negators and end < len(toks):
                follow = next((p for p, m in table
                               if m == "yes" and tuple(toks[end:end + len(p)]) == p), None)
                if follow is not None:  # "not ready", "isn't fine": one no
                    end += len(follow)
            marks.append((i, mark))
            i = end
        out.append(_Clause(tuple(marks), tuple(values)))
    return out


def interpret(
    answer: str,
    ask: Ask,
    lexicon_values: Mapping[str, str] | Iterable[str] | None = None,
    *,
    words: AnswerWords | None = None,
) -> Interpretation:
    """Read `answer` to `ask`: "A can of coke is also O.K." -> yes/can; "nope" -> no;
    "not sure" -> unknown (the robot asks again)."""
    words = words or load_words()
    vocabulary = dict(words.values)
    if isinstance(lexicon_values, Mapping):
        vocabulary.update({str(k).lower(): str(v).lower() for k, v in lexicon_values.items()})
    elif lexicon_values is not None:
        vocabulary.update({str(v).lower(): str(v).lower() for v in lexicon_values})
    choices = [o.lower() for o in ask.options if o.lower() not in _YES_NO]
    vocabulary.update({c: c for c in choices})

    clauses = _clauses(answer, words, vocabulary)
    if any(m == "unclear" for c in clauses for _, m in c.marks):
        return Interpretation("unknown", None)
    wanted: list[str] = []  # a yes or a preference reaches it
    neutral: list[str] = []  # named, nothing said of it
    refused: list[str] = []  # a no reaches it
    for clause in clauses:
        for pos, value in clause.values:
            if choices and value not in choices:
                continue  # a choice question: only its options count as values
            stance = clause.stance(pos)
            (refused if stance == "no" else wanted if stance in ("yes", "prefer") else neutral).append(value)
    # A choice question: what the clauses naming no value say (a mark that reaches a value is
    # about that value). Any other question: what the last clause saying yes or no says.
    free = [p for c in clauses if (p := c.polarity()) and not (choices and c.values)]
    said: Polarity | None = None
    if free:
        said = "yes" if free[-1] == "yes" else "no"  # a preference alone ("I'd rather not") is a no

    if not choices:
        value = next((v for v in wanted + neutral if v not in refused), None)
        return Interpretation(said or "unknown", value)
    offered = choices[0]
    others = [v for v in wanted + neutral if v != offered and v not in refused]
    if offered in refused:
        rest = [c for c in choices if c != offered]
        return Interpretation("no", others[0] if others else (rest[0] if len(rest) == 1 else offered))
    chosen = next((v for v in wanted if v not in refused), None)
    if chosen is not None:
        return Interpretation("yes" if chosen == offered else "no", chosen)
    chosen = next((v for v in neutral if v not in refused), None)
    if chosen is not None:
        if chosen != offered:
            return Interpretation("no", chosen)
        return Interpretation("no" if said == "no" else "yes", chosen)
    if refused and len(choices) == 2:  # "not the glass": the other one, the offered
        return Interpretation(said or "yes", offered)
    return Interpretation(said or "unknown", None)
