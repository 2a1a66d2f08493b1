"""Answer understanding: a user's plain-words reply to an `Ask` -> polarity and value.

The words are data (rules/answers.yaml); the interaction and task models decide what an
understood answer means for the plan. For a choice question (`Ask.options` holds the offered
value first, then the alternative, e.g. ("can", "glass")), naming a value answers it: the
offered one is a yes, another one a no ("I'd rather have a glass").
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
_YES_NO = {"yes", "no"}


@dataclass(frozen=True)
class Interpretation:
    polarity: Polarity
    value: str | None = None


@dataclass(frozen=True)
class AnswerWords:
    """rules/answers.yaml, tokenised: phrases are token tuples, longest first."""

    yes_phrases: tuple[tuple[str, ...], ...]
    no_phrases: tuple[tuple[str, ...], ...]
    yes_words: frozenset[str]
    no_words: frozenset[str]
    preference_markers: frozenset[str]
    values: Mapping[str, str]


def tokens(text: str) -> list[str]:
    """Lower-case word tokens; "o.k." and "O.K" read as "ok"."""
    low = text.lower().replace("\u2019", "'")
    low = re.sub(r"\bo\s*\.\s*k\b\.?", "ok", low)
    return re.findall(r"[a-z0-9_']+", low)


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

    def section(name: str) -> Mapping[str, list[str]]:
        part = data.get(name)
        if not isinstance(part, dict):
            raise IdroError(f"'{name}:' must map 'phrases' and 'words' to lists", where=str(path))
        return part

    def phrases(name: str) -> tuple[tuple[str, ...], ...]:
        found = {tuple(tokens(str(p))) for p in section(name).get("phrases") or ()}
        return tuple(sorted((p for p in found if p), key=lambda p: (-len(p), p)))

    def words(name: str) -> frozenset[str]:
        return frozenset(t for w in section(name).get("words") or () for t in tokens(str(w)))

    values = data.get("values") or {}
    if not isinstance(values, dict):
        raise IdroError("'values:' must map a word to its canonical value", where=str(path))
    return AnswerWords(
        yes_phrases=phrases("affirmative"),
        no_phrases=phrases("negative"),
        yes_words=words("affirmative"),
        no_words=words("negative"),
        preference_markers=frozenset(str(w).lower() for w in data.get("preference_markers") or ()),
        values={str(k).lower(): str(v).lower() for k, v in values.items()},
    )


def _polarity_marks(toks: list[str], words: AnswerWords) -> list[str]:
    """The yes/no marks in reading order; a matched phrase consumes its tokens."""
    marks: list[str] = []
    i = 0
    while i < len(toks):
        for polarity, table in (("yes", words.yes_phrases), ("no", words.no_phrases)):
            hit = next((p for p in table if tuple(toks[i:i + len(p)]) == p), None)
            if hit:
                marks.append(polarity)
                i += len(hit)
                break
        else:
            if toks[i] in words.no_words:
                marks.append("no")
            elif toks[i] in words.yes_words:
                marks.append("yes")
            i += 1
    return marks


def interpret(
    answer: str,
    ask: Ask,
    lexicon_values: Mapping[str, str] | Iterable[str] | None = None,
    *,
    words: AnswerWords | None = None,
) -> Interpretation:
    """Read `answer` to `ask`: "A can of coke is also O.K." -> yes/can; "nope" -> no."""
    words = words or load_words()
    vocabulary = dict(words.values)
    if isinstance(lexicon_values, Mapping):
        vocabulary.update({str(k).lower(): str(v).lower() for k, v in lexicon_values.items()})
    elif lexicon_values is not None:
        vocabulary.update({str(v).lower(): str(v).lower() for v in lexicon_values})
    choices = [o.lower() for o in ask.options if o.lower() not in _YES_NO]
    vocabulary.update({c: c for c in choices})

    toks = tokens(answer)
    named = [vocabulary[t] for t in toks if t in vocabulary]
    if choices:  # a choice question: only its options count as values
        named = [v for v in named if v in choices]
    value = named[0] if named else None
    marks = _polarity_marks(toks, words)
    said = marks[0] if marks else None

    if value is not None and choices:
        offered = choices[0]
        if any(t in words.preference_markers for t in toks):
            return Interpretation("yes" if value == offered else "no", value)
        if value != offered:
            return Interpretation("no", value)
        return Interpretation("no" if said == "no" else "yes", value)
    return Interpretation(said or "unknown", value)
