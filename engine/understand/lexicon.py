"""The lexicon (rules/lexicon.yaml): the phrases a user may say and the canonical value each means."""
from __future__ import annotations

import re
import unicodedata
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any

import yaml
from rapidfuzz import process
from rapidfuzz.distance import OSA

from engine.errors import IdroError
from engine.paths import rules_dir
from engine.understand.kinship import description_table, kin_table, phrases_of
from engine.yamlfile import parsed_once

# Sections whose phrases name a canonical value (a feature value or a task category).
VALUE_SECTIONS = ("tasks", "objects", "states", "rooms", "places", "persons", "noise", "booleans")
# Sections of words that carry structure, not a value.
WORD_SECTIONS = ("polite", "fillers", "deictic", "possessives", "head_of_house")
PREPOSITION_KINDS = ("destination", "source", "at")
NEEDS = ("object", "person", "none", "object_or_person")

_PUNCT = re.compile(r"[^\w\s]")
_SPACE = re.compile(r"\s+")


# "she'd", "we'll", "we're" would run together into other words ("shed", "well", "were"): a
# pronoun's contraction is spelt out first ("I'd", "it's" keep their run-together forms)
_CONTRACTED = re.compile(r"\b(she|he|we|they|you)['\u2019](d|ll|re)\b")
_SPELT_OUT = {"d": "would", "ll": "will", "re": "are"}


def normalise(text: str) -> str:
    """Lower case, NFKC, '-' and '_' as spaces, a pronoun's contraction spelt out, other
    apostrophes dropped, other punctuation a space."""
    text = unicodedata.normalize("NFKC", text).lower()
    text = _CONTRACTED.sub(lambda m: f"{m.group(1)} {_SPELT_OUT[m.group(2)]}", text)
    text = text.replace("'", "").replace("\u2019", "").replace("-", " ").replace("_", " ")
    return _SPACE.sub(" ", _PUNCT.sub(" ", text)).strip()


def singulars(word: str) -> list[str]:
    """Candidate singulars of an English plural, most likely first ("glasses" -> "glass")."""
    out = []
    if word.endswith("ies") and len(word) > 4:
        out.append(word[:-3] + "y")
    if word.endswith("es") and len(word) > 3:
        out.append(word[:-2])
    if word.endswith("s") and not word.endswith("ss") and len(word) > 2:
        out.append(word[:-1])
    return out


@lru_cache(maxsize=8192)
def lemma(word: str) -> str:
    """The dictionary form of an English word ("vacuumed" -> "vacuum", "threw" -> "throw"), from
    simplemma's shipped tables (no download); the word itself when it has none."""
    if len(word) < 4 or not word.isalpha():
        return word
    import simplemma

    return str(simplemma.lemmatize(word, lang="en")).lower()


@dataclass(frozen=True)
class TaskSpec:
    """How a task category is read from a command (rules/lexicon.yaml `tasks`)."""

    name: str
    verbs: tuple[str, ...]
    needs: str = "object"
    target: str = "source"  # source | destination: which named place fills Target
    in_means: str = "target"  # target | destination: how "in/on/at PLACE" reads
    destination_template: str = ""
    door_state: str = ""  # open | closed: the doors it acts on ("close the door": an open one)
    frames: tuple[str, ...] = ()  # phrases that name the task when no verb does ("i'd like")
    learned: bool = False  # taught by demonstration: its verb names it only at the command's start
    default_target: str = ""  # "location": no place named means the room the speaker is in
    without_object: str = ""  # the task a command of this one's verbs is when it names no thing but
    # a person and a room ("bring my wife to the bedroom": Guiding)
    asks: str = ""  # how the robot offers the task when the verb was unknown: "bring {person} the {object}"
    traits: tuple[str, ...] = ()  # rules/lexicon.yaml `task_traits`: delivers, leads, searches, ...
    named_by_place: str = ""  # a thing and this place, with no verb, name the task

    def has(self, trait: str) -> bool:
        return trait in self.traits


@dataclass(frozen=True)
class Condition:
    section: str
    value: str | None
    task: str
    without: str | None = None  # ... and no mention of this section ("take me to the kitchen")


@dataclass(frozen=True)
class AmbiguousVerb:
    default: str
    when: tuple[Condition, ...] = ()


class Lexicon:
    """Phrase tables per section, the task specs and the fuzzy-matching thresholds."""

    def __init__(self, data: dict[str, Any], where: str = "lexicon") -> None:
        self.where = where
        # verbs a member confirmed for a task (Session: `word:` preferences): like a taught
        # task's, they name it only as the command's first word ("need the water bottle")
        self.household_verbs = frozenset(normalise(str(v)) for v in data.get("household_verbs", ()) or ())
        self.data = data
        # a command's text is read once under this lexicon: the lexical passes over a text
        # (engine/understand/command.py `read_once`) are kept here, as a Lexicon never changes
        self.text_passes: dict[tuple[str, str], Any] = {}
        fuzzy = _mapping(data.get("fuzzy", {}), "fuzzy", where)
        self.min_similarity = float(fuzzy.get("min_similarity", 0.75))
        self.value_similarity = float(fuzzy.get("value_similarity", self.min_similarity))
        self.min_length = int(fuzzy.get("min_length", 4))
        self.max_command_chars = int(data.get("max_command_chars", 500))
        # normalised phrase (tuple of tokens) -> [(section, canonical)]
        self.phrases: dict[tuple[str, ...], list[tuple[str, str]]] = {}
        self.tasks: dict[str, TaskSpec] = {}
        self.ambiguous: dict[str, AmbiguousVerb] = {}
        self._canonicals: dict[str, list[str]] = {s: [] for s in VALUE_SECTIONS}

        self._read_tasks(data, where)
        self._read_ambiguous(data, where)
        for section in VALUE_SECTIONS[1:]:
            for canon, synonyms in _mapping(data.get(section, {}), section, where).items():
                canon = str(canon)
                self._canonicals[section].append(canon)
                self._add(canon, section, canon)
                for syn in synonyms or ():
                    self._add(str(syn), section, canon)
        for section in WORD_SECTIONS:
            for word in data.get(section, ()) or ():
                self._add(str(word), section, normalise(str(word)))
        # words after an unknown verb that hint at its task (engine/understand/readings.py)
        self.particles = {normalise(str(k)): tuple(str(t) for t in (v if isinstance(v, list) else [v]))
                          for k, v in _mapping(data.get("particles", {}), "particles", where).items()}
        # closed word classes the reader consults (rules/lexicon.yaml word_classes)
        classes = _mapping(data.get("word_classes", {}), "word_classes", where)
        self.word_classes = {str(k): frozenset(normalise(str(w)) for w in v or ())
                             for k, v in classes.items()}
        self.direction_neutral = frozenset(normalise(str(v)) for v in data.get("direction_neutral", ()) or ())
        self._read_people(data, where)
        self.max_phrase_len = max((len(p) for p in self.phrases), default=1)
        self.known_words = sorted({w for p in self.phrases for w in p})

        def having(*sections: str) -> frozenset[tuple[str, ...]]:
            return frozenset(p for p, senses in self.phrases.items() if any(s in sections for s, _ in senses))

        # read once here, used by every command: verb phrases (tasks and ambiguous verbs), polite
        # phrases, and the words of nouns (objects, states, rooms, places, persons)
        self.verb_phrases = having("tasks", "ambiguous")
        self.verb_words = frozenset(p[0] for p in self.verb_phrases)  # a verb phrase's first word
        self.polite_phrases = having("polite")
        self.noun_words = frozenset(w for p in having("objects", "states", "rooms", "places", "persons")
                                    for w in p)

    def _read_tasks(self, data: dict[str, Any], where: str) -> None:
        known_traits = tuple(_mapping(data.get("task_traits", {}), "task_traits", where))
        for name, spec in _mapping(data.get("tasks", {}), "tasks", where).items():
            spec = _mapping(spec, f"tasks.{name}", where)
            task = TaskSpec(
                name=str(name),
                verbs=tuple(str(v) for v in spec.get("verbs", ())),
                needs=str(spec.get("needs", "object")),
                target=str(spec.get("target", "source")),
                in_means=str(spec.get("in_means", "target")),
                destination_template=str(spec.get("destination_template", "")),
                door_state=str(spec.get("door_state", "") or ""),
                frames=tuple(str(v) for v in spec.get("frames", ()) or ()),
                learned=bool(spec.get("learned", False)),
                default_target=str(spec.get("default_target", "") or ""),
                asks=str(spec.get("asks", "") or ""),
                without_object=str(spec.get("without_object", "") or ""),
                traits=tuple(str(t) for t in spec.get("traits", ()) or ()),
                named_by_place=str(spec.get("named_by_place", "") or ""),
            )
            unknown = [t for t in task.traits if t not in known_traits]
            if unknown:
                raise IdroError(f"tasks.{name}.traits has {unknown[0]!r}; use one of "
                                f"{', '.join(known_traits)} (task_traits)", where=where)
            if task.needs not in NEEDS:
                raise IdroError(f"tasks.{name}.needs is {task.needs!r}; use one of {', '.join(NEEDS)}",
                                where=where)
            self.tasks[task.name] = task
            self._canonicals["tasks"].append(task.name)
            self._add(task.name, "tasks", task.name)
            for verb in task.verbs:
                self._add(verb, "tasks", task.name)
            for frame in task.frames:
                self._add(frame, "frames", task.name)

    def _read_ambiguous(self, data: dict[str, Any], where: str) -> None:
        for verb, spec in _mapping(data.get("ambiguous_verbs", {}), "ambiguous_verbs", where).items():
            spec = _mapping(spec, f"ambiguous_verbs.{verb}", where)
            conds = []
            for c in spec.get("when", ()) or ():
                c = _mapping(c, f"ambiguous_verbs.{verb}.when", where)
                conds.append(Condition(str(c["has"]), _opt(c.get("value")), str(c["task"]),
                                       _opt(c.get("without"))))
            amb = AmbiguousVerb(str(spec.get("default", "")), tuple(conds))
            for task in (amb.default, *(c.task for c in amb.when)):
                if task not in self.tasks:
                    raise IdroError(f"ambiguous_verbs.{verb} names unknown task {task!r}; add it to tasks",
                                    where=where)
            self.ambiguous[normalise(str(verb))] = amb
            self._add(str(verb), "ambiguous", normalise(str(verb)))

    def _read_people(self, data: dict[str, Any], where: str) -> None:
        # kinship and descriptions of people (engine/understand/kinship.py reads them on the household)
        try:
            self.kin = kin_table(_mapping(data.get("kinship", {}), "kinship", where))
            described = _mapping(data.get("descriptions", {}), "descriptions", where)
            self.descriptions = description_table(described)
        except ValueError as exc:
            raise IdroError(str(exc), where=where) from None
        for section in ("kinship", "descriptions"):
            for phrase, canon in phrases_of(data.get(section) or {}):
                self._add(phrase, section, canon)
        # pronoun -> the profile ids and relations it agrees with (empty: anyone)
        self.pronouns: dict[str, tuple[str, ...]] = {}
        for word, agrees in _mapping(data.get("pronouns", {}), "pronouns", where).items():
            if agrees is not None and not isinstance(agrees, list):
                raise IdroError(f"pronouns.{word} must be a list of profile ids or relations, "
                                f"not {type(agrees).__name__}", where=where)
            self.pronouns[normalise(str(word))] = tuple(str(a) for a in agrees or ())
            self._add(str(word), "pronouns", normalise(str(word)))
        preps = _mapping(data.get("prepositions", {}), "prepositions", where)
        for kind in PREPOSITION_KINDS:
            for word in preps.get(kind, ()) or ():
                self._add(str(word), "prep:" + kind, kind)

    def with_learned(self, tasks: Mapping[str, Iterable[str]]) -> Lexicon:
        """This lexicon plus tasks taught by demonstration (category -> verbs), read like the
        shipped ones but only from the command's first word ("water the plants")."""
        if not tasks:
            return self
        data = dict(self.data)
        known = dict(data.get("tasks") or {})
        for name, verbs in sorted(tasks.items()):
            if name not in known:
                known[name] = {"verbs": sorted(set(verbs)), "needs": "none", "target": "source",
                               "in_means": "target", "learned": True}
        data["tasks"] = known
        return Lexicon(data, where=self.where)

    def words_of(self, word_class: str) -> frozenset[str]:
        """A closed word class of rules/lexicon.yaml `word_classes` (empty when it has none)."""
        return self.word_classes.get(word_class, frozenset())

    def particle_tasks(self, text: str) -> list[str]:
        """The tasks the particles said in `text` hint at, the longest particle first
        ("closer to me": Pulling)."""
        said = f" {normalise(text)} "
        return [t for particle, tasks in sorted(self.particles.items(), key=lambda kv: -len(kv[0]))
                if f" {particle} " in said for t in tasks]

    def with_words(self, verbs: Mapping[str, str], things: Mapping[str, str] | None = None) -> Lexicon:
        """This lexicon plus the household's own verbs (verb -> a known task), learned when the
        user confirmed what an unknown verb meant ("ditch the cup": throw it away), and its own
        names of things (words -> an object kind: "fizzy drink" is the coke)."""
        fresh = {v: t for v, t in verbs.items() if t in self.tasks and (v,) not in self.verb_phrases}
        named = {w: k for w, k in (things or {}).items()  # a kind of the house's own too ("remote")
                 if _KIND.match(k) and normalise(w) and tuple(normalise(w).split()) not in self.phrases}
        if not (fresh or named):
            return self
        data = dict(self.data)
        tasks = {name: dict(spec) for name, spec in (data.get("tasks") or {}).items()}
        for verb, task in sorted(fresh.items()):
            tasks[task]["verbs"] = [*tasks[task].get("verbs", ()), verb]
        data["tasks"] = tasks
        data["household_verbs"] = sorted({*self.household_verbs, *fresh})
        objects = {k: list(v or ()) for k, v in (data.get("objects") or {}).items()}
        for words, kind in sorted(named.items()):
            objects[kind] = [*objects.get(kind, []), words]
        data["objects"] = objects
        return Lexicon(data, where=self.where)

    def tasks_with(self, trait: str) -> tuple[str, ...]:
        """The task categories with `trait` (rules/lexicon.yaml `task_traits`), in file order."""
        return tuple(name for name, spec in self.tasks.items() if spec.has(trait))

    def door_tasks(self) -> tuple[str, ...]:
        """The tasks that act on a door (those with a `door_state`)."""
        return tuple(name for name, spec in self.tasks.items() if spec.door_state)

    def has_trait(self, task: str, trait: str) -> bool:
        spec = self.tasks.get(task)
        return spec is not None and spec.has(trait)

    @classmethod
    def load(cls, path: Path | None = None) -> Lexicon:
        """Read rules/lexicon.yaml (or `path`); parsed once per content (engine.yamlfile), and
        shared: a Lexicon is never changed after it is built (`with_learned` makes a new one)."""
        path = Path(path) if path else rules_dir() / "lexicon.yaml"
        try:
            raw = path.read_bytes()
        except OSError as exc:
            raise IdroError(f"cannot read the lexicon: {exc.strerror}; restore it", where=str(path)) from None

        def parse(data: bytes) -> Lexicon:
            try:
                loaded = yaml.safe_load(data.decode("utf-8")) or {}
            except yaml.YAMLError as exc:
                mark = getattr(exc, "problem_mark", None)
                line = f":{mark.line + 1}" if mark else ""
                problem = getattr(exc, "problem", exc)
                raise IdroError(f"not valid YAML ({problem}); fix the syntax",
                                where=f"{path}{line}") from None
            return cls(_mapping(loaded, "top level", str(path)), where=str(path))

        return parsed_once(path, raw, parse, kind="lexicon")

    def _add(self, phrase: str, section: str, canonical: str) -> None:
        toks = tuple(normalise(phrase).split())
        if not toks:
            return
        forms = compound_forms(toks) if section in COMPOUND_SECTIONS else (toks,)
        for form in forms:
            entry = self.phrases.setdefault(form, [])
            if (section, canonical) not in entry:
                entry.append((section, canonical))

    def canonicals(self, section: str) -> tuple[str, ...]:
        return tuple(self._canonicals.get(section, ()))

    def lookup(self, value: str, sections: Iterable[str]) -> str | None:
        """The canonical value `value` names in one of `sections` (exact, or as a plural), else None."""
        wanted = tuple(sections)
        toks = normalise(value).split()
        if not toks:
            return None
        candidates = [tuple(toks)] + [(*toks[:-1], s) for s in singulars(toks[-1])]
        for cand in candidates:
            for section, canon in self.phrases.get(cand, ()):
                if section in wanted:
                    return canon
        return None

    def phrase_table(self, sections: Iterable[str]) -> dict[str, str]:
        """Every phrase of `sections`, normalised, -> its canonical value (first section wins)."""
        wanted = tuple(sections)
        out: dict[str, str] = {}
        for toks, entries in self.phrases.items():
            for section, canon in entries:
                if section in wanted:
                    out.setdefault(" ".join(toks), canon)
        return out

    def _in_a_class(self, word: str) -> bool:
        return any(word in words for words in self.word_classes.values())

    def correct_word(self, word: str) -> str | None:
        """The known word a misspelt `word` stands for (OSA similarity >= min_similarity), else None.

        An ordinary English word is never "corrected" ('dear' is not 'near', 'sleep' not 'sweep')."""
        if len(word) < self.min_length or not word.isalpha() or is_english(word) or self._in_a_class(word):
            return None  # nor a word the lexicon's word classes name ("arent" is not "parent")
        hit = process.extractOne(word, self.known_words, scorer=OSA.normalized_similarity,
                                 score_cutoff=self.min_similarity)
        return hit[0] if hit else None


def _mapping(value: Any, name: str, where: str) -> dict:
    if value is None:
        return {}
    if not isinstance(value, dict):
        raise IdroError(f"{name} must be a mapping, not {type(value).__name__}; see the file's header",
                        where=where)
    return value


def _opt(value: Any) -> str | None:
    return None if value is None else str(value)


@lru_cache(maxsize=1)
def _english() -> Any:
    from spellchecker import SpellChecker  # its English word list, loaded once, on first need

    return SpellChecker(language="en", distance=1)


# A noun is written joined, hyphenated or spaced ("wastepaper basket", "waste-paper basket",
# "waste paper basket"; "book shelf", "bookshelf"): each form of these sections' phrases is read.
_KIND = re.compile(r"^[a-z][a-z0-9_]*$")
COMPOUND_SECTIONS = frozenset({"objects", "states", "rooms", "places"})


def compound_forms(toks: tuple[str, ...]) -> tuple[tuple[str, ...], ...]:
    """The phrase, each adjacent pair of its words joined, and each of its words that is two
    common English words (of three letters or more) split."""
    forms = [toks]
    for i in range(len(toks) - 1):
        forms.append(toks[:i] + (toks[i] + toks[i + 1],) + toks[i + 2:])
    for i, word in enumerate(toks):
        for cut in range(3, len(word) - 2):
            head, tail = word[:cut], word[cut:]
            if _common(head) and _common(tail):
                forms.append(toks[:i] + (head, tail) + toks[i + 1:])
    return tuple(dict.fromkeys(forms))


COMMON_WORD = 5000  # pyspellchecker's count of a word at least this: "dust"+"bin", not "garb"+"age"


def _common(word: str) -> bool:
    return int(_english().word_frequency[word] or 0) >= COMMON_WORD


@lru_cache(maxsize=8192)
def is_english(word: str) -> bool:
    """An ordinary English word (pyspellchecker's frequency list), lower case."""
    return word.lower() in _english()
