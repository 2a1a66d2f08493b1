"""Command text + context -> Query: the task category, object, state, places and person named.

Reading is by phrase lookup in rules/lexicon.yaml, not by grammar: politeness, filler and
word order do not matter ("please, a coke, bring it"). Misspelt words are read as the
nearest known word (rules/lexicon.yaml `fuzzy`) and each such reading is a note.

Decisions a reader may look for:
- A container named alone ("throw this can") is the object and its state: obj `can`,
  state `can` (which drink the can held is unknowable from the words).
- "the bedroom door": target `bedroom` (the room, like every other Target value), and
  destination `door:bedroom` (the STARGET-style place), from the task's destination_template.
- Target is "" when the command names no place; the session fills it from the world model.
- A deictic command ("bring me that") gives obj "" and a note; the caller asks which.
- Two handled objects joined by "and" or a comma ("a coke and a cup") are two commands
  (`conjunction`); `understand` reads the first and notes the rest. A container of the object
  ("a glass of coke", "coke in a glass") is one object.
- A pronoun where the person goes ("bring her the book", "take the cup to them") is
  `Query.pronoun`, not the speaker; engine/understand/referents.py says whom it means.
- A negated task verb ("do not vacuum the kitchen") is read as said, with a note; `negation`
  tells the session not to carry it out. A negated clause beside one that names a task is
  left out ("I don't want the can, bring me a glass": a glass), with a note.
"""
from __future__ import annotations

import re
import unicodedata
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any

from engine.errors import IdroError
from engine.robot import WorldFacts
from engine.rtdl.model import Case
from engine.target import Target
from engine.understand.house import destination_room, house_lexicon, source_room
from engine.understand.kinship import Household
from engine.understand.lexicon import Lexicon, TaskSpec, is_english, lemma, normalise, singulars
from engine.understand.query import Context, Query


class UnclearTask(IdroError):
    """The words name what to act on (a thing, a room, a door, a person) but no task: `partial`
    is the reading without a task category, `verb` the word that may have named it ("" none)."""

    def __init__(self, message: str, partial: Query, verb: str) -> None:
        super().__init__(message)
        self.partial = partial
        self.verb = verb


@dataclass(frozen=True)
class _Mention:
    pos: int  # index of the first token
    text: str  # the words as (corrected and) read
    senses: tuple[tuple[str, str], ...]  # (section, canonical)

    def sense(self, section: str) -> str | None:
        return next((c for s, c in self.senses if s == section), None)


def understand(text: str, context: Context, lexicon: Lexicon | None = None, *,
               world: WorldFacts | None = None, household: Household | None = None) -> Query:
    """Read a command in its context; raises IdroError when no task or no needed object is named.

    With the world model, a container word names the one object in it ("the can" is the coke
    can when it is the only can; with two candidates the object is left for a question)."""
    lex = house_lexicon(lexicon or Lexicon.load(), world)  # the house's own words too
    notes: list[str] = []
    clean = spelt_out(_sanitise(text, lex.max_command_chars, notes), lex)
    shown = clean[:60] + ("..." if len(clean) > 60 else "")
    said = _clauses(clean, lex)
    if said.negation is not None:
        notes.append(said.negation.note())
    notes.extend(f"{d!r} left out: said not to be done" for d in said.dropped)
    tokens = normalise(_COMMAS.sub(" and ", _without_reasons(said.kept, lex, notes))).split()
    if not tokens:
        raise IdroError("empty command: say what to do, e.g. 'bring me a coke'")
    tokens = _correct(tokens, lex, notes)
    mentions = _mentions(tokens, lex)

    task = _the_task(clean, shown, mentions, lex, context, household, notes)

    verb = _verb_of(mentions, task)
    unnamed = ""
    items = _items(mentions, verb) if task.needs in ("object", "object_or_person") else None
    if items is None:
        obj, state = _object_and_state(mentions, verb)
    else:  # "a coke and a cup": the first here; the session runs each as a command of its own
        obj, state = _object_and_state(mentions[:items.spans[0][1]], verb)
        kinds = ", ".join(_kinds(mentions, items))
        notes.append(f"{len(items.spans)} things named ({kinds}): read as the first; "
                     "each is a command of its own")
    if obj == "door" and not task.door_state:
        obj, state, task = _not_the_door(obj, state, task, mentions, verb, lex)
    if task.needs == "none" and obj and obj != "door":  # "lead me to the kitchen, the coffee's ready"
        notes.append(f"the {obj.replace('_', ' ')} is not what the task acts on")
        obj = state = ""
    person, went_to, pronoun = _who(clean, mentions, task, verb, lex, context.user, household, notes)
    at_person = _done_to(mentions, verb, task, person or pronoun)  # "push my brother off the chair"
    if not obj and not at_person and not (task.needs == "object_or_person" and (person or pronoun)):
        obj = _said_thing(tokens, mentions, task, shown, notes, lex)  # "find dad": the person

    if world is not None and obj:
        obj, state = _in_house(obj, state, mentions, world, notes)
    if not obj and task.needs in ("object", "object_or_person") and not (person or pronoun):
        unnamed = _unnamed(mentions, verb, lex)
    target, destination = _places(mentions, task)
    if task.destination_template and destination == "door" and set(target.split("_")) & \
            lex.words_of("closed_furniture"):
        destination = ""  # "open the fridge": not a door; refused before the robot moves
    if world is not None and task.target == "source" and not task.destination_template:
        target = source_room(target, obj, world, notes)  # "the book on the nightstand": the bedroom
    elif world is not None and task.target == "destination" and target and target == destination:
        target = destination_room(target, world, notes)  # "on the shelf": Target the living room
    if went_to and not target and world is not None:
        target = destination = world.people.get(went_to, "")  # where that person is
    if not (target or destination) and task.needs == "none" and not task.destination_template:
        target = _unknown_object(tokens, mentions, notes, lex)  # "vacuum the snug": a room it does not know
    # "tea all over that mug ... throw it away": a container is used only when what it holds is here
    held = world is None or obj in world.kinds
    used = {obj, state if held else "", person, target, destination, Target.parse(destination).room,
            context.location, context.user}
    return Query(
        also_named=_also_named(said.kept, task, used, lex, world, context.user, household),
        at_person=at_person,
        text=clean,
        task_category=task.name,
        obj=obj,
        state=state,
        container=state,
        target=target,
        destination=destination,
        person=person,
        pronoun=pronoun,
        context=context,
        notes=tuple(notes),
        rooms=tuple(dict.fromkeys(m.sense("rooms") for m in mentions if m.sense("rooms"))),
        unnamed=unnamed if not obj else "",
    )


def _not_the_door(obj: str, state: str, task: TaskSpec, mentions: list[_Mention], verb: _Mention | None,
                  lex: Lexicon) -> tuple[str, str, TaskSpec]:
    """ "kitchen door's shut again. still, bring me the coke": a door said before the verb of
    another task, or beside another thing, is not what that task acts on; "could you get the
    door for me?" (a fetching verb, the door its thing) opens it."""
    others = [m for m in mentions if m.sense("objects") != "door"]
    before_verb = verb is not None and bool(verb.sense("tasks")) and any(
        m.sense("objects") == "door" and m.pos < verb.pos for m in mentions)
    if before_verb or any(m.sense("objects") for m in others):
        return (*_object_and_state(others, verb), task)
    if task.has("acquires"):
        task = next((lex.tasks[t] for t in lex.door_tasks() if lex.tasks[t].door_state == "closed"), task)
    return obj, state, task


def _the_task(clean: str, shown: str, mentions: list[_Mention], lex: Lexicon, context: Context,
              household: Household | None, notes: list[str]) -> TaskSpec:
    """The task the words name, by a verb or by a frame ("stick the coke on the shelf", "pul
    the mug closer"); UnclearTask when they name only what to act on, IdroError when not even that."""
    task = _task(mentions, lex) or _framed(mentions, lex, notes)
    if task is not None:
        return task
    known = ", ".join(lex.tasks)
    message = (f"I don't know how to {shown!r}: no known task verb (bring, throw, vacuum, "
               f"open, guide, find, ...); known tasks: {known}")
    partial = _partial(clean, mentions, lex, context, household, notes)
    if partial is not None:  # it names what to act on: the session asks what to do with it
        raise UnclearTask(message, partial, _unknown_verb(mentions, lex))
    raise IdroError(message)


def _who(clean: str, mentions: list[_Mention], task: TaskSpec, verb: _Mention | None, lex: Lexicon,
         speaker: str, household: Household | None, notes: list[str]) -> tuple[str, str, str]:
    """The person the task is for or acts on, the person whose room a guide goes to ("take me
    to mummy"), and a pronoun said where the person goes ("bring her the book")."""
    person = _person(mentions, lex, speaker, household, notes)
    if person and task.has("delivers") and _speaker_receives(mentions, lex):
        notes.append(f"the {person} is named after the thing, and not as who gets it: it is for you")
        person = ""  # "can i have the coke mommy sed yes": for the speaker (the session confirms)
    if not person and any(task.has(t) for t in ("delivers", "leads", "searches")):
        person = _unknown_name(clean, mentions, notes)  # "take Alice to the kitchen"
    if person and task.has("leads") and verb is not None and _led_is_speaker(mentions, verb):
        notes.append(f"the {person} is said before the verb: not who is led")
        person = ""  # "my late husband used to walk me to bed": the speaker is led
    if not person and task.has("leads") and verb is not None:
        person = _unknown_led(mentions, verb, lex, notes)  # "take teddy to the kitchen": not the speaker
    person, went_to = _led_to(person, mentions, task, verb, notes)  # "take me to mummy"
    pronoun = "" if person or went_to else _pronoun(mentions, verb, task)
    if not (person or went_to or pronoun) and any(n.endswith(_SEVERAL) for n in notes):
        # "bring the book to the lady" (the mother or the grandmother): asked who, never the speaker
        pronoun = next(m.text for m in mentions if m.sense("descriptions") and f"{m.text!r} could be" in
                       " ".join(notes))
    if pronoun:
        notes.append(f"{pronoun!r} is a person: the one named before, else ask who")
    return person, went_to, pronoun


def _speaker_receives(mentions: list[_Mention], lex: Lexicon) -> bool:
    """The speaker says the thing is for them ("can i have", "i want", "bring me"), and the
    person named stands after the thing with no "to" or "for" before it ("can i have the coke
    mommy said yes"): who is named is not who receives it."""
    first = any(m.sense("frames") and set(m.text.split()) & {"i", "we", "me", "us"} for m in mentions) or \
        any(m.text in ("me", "us") for m in mentions)
    thing = next((i for i, m in enumerate(mentions) if m.sense("objects") or m.sense("states")), None)
    if not first or thing is None:
        return False
    for i, m in enumerate(mentions):
        if _is_person(m) and not m.sense("pronouns"):
            said = [x for x in mentions[:i] if not (x.sense("fillers") or x.sense("polite"))]
            before = said[-1] if said else None
            told = before is not None and (before.sense("prep:destination") or before.text == "for")
            return i > thing and not told
    return False


def _also_named(kept: str, task: TaskSpec, used: set[str], lex: Lexicon, world: WorldFacts | None,
                speaker: str, household: Household | None) -> tuple[tuple[str, str], ...]:
    """The things, rooms and people of the house that the whole command names (the remarks
    around the request too: "the kitchen floor is dirty, could you vacuum it?") and that could
    fill one of `task`'s roles, but that the reading (`used`) does not use."""
    if world is None:
        return ()
    mentions = _mentions(_correct(normalise(_COMMAS.sub(" and ", kept)).split(), lex, []), lex)
    kinds = world.kinds
    people = set(world.people) | (set(household.members) if household is not None else set())
    if task.door_state:  # "the door between the kitchen and the living room": both rooms it joins
        used = used | {r for d in world.doors if d.id in used or set(d.rooms) & used for r in d.rooms}
    roles = {"object": task.has("on_thing"), "person": task.has("on_person") or task.has("delivers"),
             "room": task.has("on_room") or bool(task.door_state)}
    out: list[tuple[str, str]] = []
    for i, m in enumerate(mentions):
        if m.sense("tasks") or m.sense("ambiguous"):
            continue
        obj, room = m.sense("objects"), m.sense("rooms")
        person = _person_at(mentions, i, lex, speaker, household, []) if roles["person"] else None
        named = (("object", obj) if roles["object"] and obj in kinds else
                 ("room", room) if roles["room"] and room in world.rooms else
                 ("person", person) if person in people else None)
        if named is not None and named[1] not in used and named not in out:
            out.append(named)
        owner = _owner(mentions, i, lex, speaker, household) if task.has("others_things") else ""
        if owner and ("owner", owner) not in out:  # "throw my sister's book away": hers, so ask
            out.append(("owner", owner))
    return tuple(out)


def _owner(mentions: list[_Mention], i: int, lex: Lexicon, speaker: str,
           household: Household | None) -> str:
    """The member mentions[i] says owns the thing named right after it ("my sisters book", "dads
    cup": the apostrophe is gone), when that is not the speaker; "" otherwise."""
    if i + 1 >= len(mentions) or not mentions[i].text.endswith("s") or not mentions[i + 1].sense("objects"):
        return ""
    who = _person_at(mentions, i, lex, speaker, household, [])
    return who if who and who != speaker and household is not None and who in household.members else ""


def _led_is_speaker(mentions: list[_Mention], verb: _Mention) -> bool:
    """ "me"/"us" straight after a leading verb, and nobody named after it ("walk me to bed",
    not "take me to mummy")."""
    rest = [m for m in mentions[mentions.index(verb) + 1:] if not m.sense("polite")]
    me = verb.text.split()[-1] in ("me", "us") or (bool(rest) and rest[0].text in ("me", "us"))
    return me and not any(_is_person(m) for m in rest)


def _unknown_led(mentions: list[_Mention], verb: _Mention, lex: Lexicon, notes: list[str]) -> str:
    """The word right after a leading verb that the lexicon does not know ("take teddy to the
    kitchen"): who is to be led, kept as said, so the robot refuses instead of leading the
    speaker."""
    rest = mentions[mentions.index(verb) + 1:]
    after = [m for m in rest if not (m.sense("fillers") or m.sense("polite"))]
    if not after or any(m.text in ("me", "us", "myself") for m in rest[:rest.index(after[0])]):
        return ""  # "lead me back to the living room": the speaker
    if not after[0].senses and after[0].text.isalpha() and after[0].text not in lex.words_of("ways") \
            and after[0].text not in lex.words_of("auxiliaries") and after[0].text not in _DETERMINERS:
        notes.append(f"{after[0].text!r} is not a person I know")
        return after[0].text
    return ""


def _done_to(mentions: list[_Mention], verb: _Mention | None, task: TaskSpec, person: str) -> str:
    """Who the task would be done to: the person straight after the verb ("push my brother off
    the chair"; not "push grandma's chair") or after "at" ("throw the can at my son", "... at
    him"), for a task the lexicon says is never done to anyone (`never_at_people`); "" none."""
    if not task.has("never_at_people") or verb is None:
        return ""

    def said(ms: list[_Mention]) -> list[_Mention]:
        return [m for m in ms if not (m.sense("fillers") or m.sense("possessives") or m.sense("polite"))]

    after = said(mentions[mentions.index(verb) + 1:])
    if after and _is_person(after[0]) and not (len(after) > 1 and after[1].sense("objects")):
        return person or after[0].text
    for i, m in enumerate(mentions):
        rest = said(mentions[i + 1:])
        if m.text == "at" and rest and _is_person(rest[0]):
            return person or rest[0].text
    return ""


def _led_to(person: str, mentions: list[_Mention], task: TaskSpec, verb: _Mention | None,
            notes: list[str]) -> tuple[str, str]:
    """ "take me to mummy (in the bedroom)": for a task that leads someone, "me" right after the
    verb is the one led and a person after "to" is where to go, not the one led. Returns
    (the person led: "" for the speaker, the person gone to)."""
    if not person or not task.has("leads") or verb is None:
        return person, ""
    i = mentions.index(verb)
    after = mentions[i + 1] if i + 1 < len(mentions) else None
    led_is_me = after is not None and ({"me", "us"} & set(after.text.split()) or
                                       {"me", "us"} & set(verb.text.split()))
    named = next((j for j, m in enumerate(mentions) if _is_person(m) and j > i), None)
    to_them = named is not None and (verb.text.split()[-1] in ("to", "towards") or any(
        p.sense("prep:destination") is not None for p in mentions[max(i, named - 2):named]))
    if not (led_is_me and to_them):
        return person, ""
    notes.append(f"the speaker is led to the {person}")
    return "", person


def _said_thing(tokens: list[str], mentions: list[_Mention], task: TaskSpec, shown: str,
                notes: list[str], lex: Lexicon) -> str:
    """No known thing named, for a task that needs one: the words said for it (as said), or ""
    with a note when only "that"/"it" says it (the models ask which); else IdroError."""
    if task.needs not in ("object", "object_or_person"):
        return ""
    deictic = next((m.text for m in mentions if m.sense("deictic")), None)
    if deictic is not None:
        notes.append(f"no object named ({deictic!r}): ask which one")
        return ""
    obj = _unknown_object(tokens, mentions, notes, lex)
    if not obj:
        verb = task.verbs[0] if task.verbs else "bring"
        raise IdroError(f"{shown!r} names nothing to {task.verbs[0] if task.verbs else 'handle'}: "
                        f"say which object, e.g. '{verb} me a coke'")
    return obj


def _unnamed(mentions: list[_Mention], verb: _Mention | None, lex: Lexicon) -> str:
    """The English words the lexicon does not know right after the verb's deictic ("that
    fizzy drink can": "fizzy drink"), at most three: the name the household has for a thing."""
    start = mentions.index(verb) + 1 if verb is not None else 0
    words: list[str] = []
    for m in mentions[start:]:
        if m.sense("deictic") or m.text in _DETERMINERS:
            if words:
                break
            continue
        if m.senses or not m.text.isalpha() or m.text in lex.words_of("auxiliaries") \
                or m.text in lex.particles:
            if words:
                break
            continue
        words.append(m.text)
    return " ".join(words[:3]) if words and all(is_english(w) for w in words) else ""


_IS_CONTRACTED = re.compile(r"(\w)['\u2019]s\s+(\w+)")


def spelt_out(text: str, lex: Lexicon) -> str:
    """ "the door's shut", "coke's all gone": "'s" before a state adverb, a state's or a task's
    word is "is" ("grandma's book" stays a possessive), so the state is read as one (`_stative`)."""
    adverbs = lex.words_of("state_adverbs")

    def one(m: re.Match[str]) -> str:
        word = m.group(2).lower()
        senses = {s for s, _ in lex.phrases.get((word,), ())}
        said = word in adverbs or bool(senses & {"tasks", "ambiguous", "states"}) or \
            _verb_stem(word, lex) is not None
        return f"{m.group(1)} is {m.group(2)}" if said else m.group(0)
    return _IS_CONTRACTED.sub(one, text)


def _sanitise(text: str, cap: int, notes: list[str]) -> str:
    """Cut to `cap` characters; drop control and format characters."""
    if not isinstance(text, str):
        raise IdroError(f"a command must be text, not {type(text).__name__}")
    if len(text) > cap:
        notes.append(f"command cut to its first {cap} characters (it had {len(text)})")
        text = text[:cap]
    # Line breaks and tabs separate words; other control and format characters (NUL, ESC,
    # RTL overrides, zero-width marks) are dropped, so they cannot split a word either.
    kept = (" " if ch.isspace() else "" if unicodedata.category(ch)[0] == "C" else ch for ch in text)
    return " ".join("".join(kept).split())


def _correct(tokens: list[str], lex: Lexicon, notes: list[str]) -> list[str]:
    known = set(lex.known_words)
    out = []
    for tok in tokens:
        if tok in known or any(s in known for s in singulars(tok)):
            out.append(tok)
            continue
        stem = _verb_stem(tok, lex)
        if stem is not None:  # "would you mind fetching me a coke": the verb's -ing form
            out.append(stem)
            continue
        base = lemma(tok)
        if base != tok and base in lex.verb_words:
            out.append(base)  # "vacuumed", "threw": a task verb's dictionary form (not a noun's)
            continue
        fixed = lex.correct_word(tok)
        if fixed is not None:
            notes.append(f"{tok!r} read as {fixed!r}")
            out.append(fixed)
        else:
            out.append(tok)
    return out


def _verb_stem(word: str, lex: Lexicon) -> str | None:
    """The task verb an -ing form stands for ("fetching" -> "fetch", "closing" -> "close",
    "shutting" -> "shut"), when the lexicon knows that verb; else None."""
    if not word.endswith("ing") or len(word) < 5:
        return None
    base = word[:-3]
    verbs = {p[0] for p in lex.verb_phrases}
    for stem in (base, base + "e", base[:-1] if len(base) > 2 and base[-1] == base[-2] else None):
        if stem and stem in verbs:
            return stem
    return None


MAX_READINGS_KEPT = 4096  # texts whose lexical passes a lexicon keeps (a long session's worth)


def read_once(kind: str, text: str, lex: Lexicon, compute: Callable[[], Any]) -> Any:
    """The `kind` pass over `text` under `lex`, computed the first time and kept: splitting,
    negation, conjunction and understanding read the same clauses and mentions of a command
    once, however many of them look at it."""
    key = (kind, text)
    memo = lex.text_passes
    if key not in memo:
        if len(memo) >= MAX_READINGS_KEPT:
            memo.clear()
        memo[key] = compute()
    return memo[key]


def _mentions(tokens: list[str], lex: Lexicon) -> list[_Mention]:
    """Greedy longest-phrase matching; a plural falls back to its singular (read once per text)."""
    return list(read_once("mentions", " ".join(tokens), lex, lambda: tuple(_scan_mentions(tokens, lex))))


def _scan_mentions(tokens: list[str], lex: Lexicon) -> list[_Mention]:
    out: list[_Mention] = []
    i = 0
    while i < len(tokens):
        for n in range(min(lex.max_phrase_len, len(tokens) - i), 0, -1):
            toks = tuple(tokens[i:i + n])
            senses = lex.phrases.get(toks)
            if senses is None:
                senses = next((lex.phrases[c] for c in ((*toks[:-1], s) for s in singulars(toks[-1]))
                               if c in lex.phrases), None)
            if senses is not None:
                if n == 1 and _modal(tokens, i, lex):  # "can u vacuum", "i can": not a can
                    senses = [("polite", toks[0])]
                elif _stative(tokens, i, senses, lex):  # "the door is shut": how it is, no task
                    senses = [x for x in senses if x[0] not in ("tasks", "ambiguous", "states")]
                out.append(_Mention(i, " ".join(toks), tuple(senses)))
                i += n
                break
        else:
            split = _split_phrasal(tokens, i, lex)
            if split is not None:  # "suck it up", "clear them away": the verb, then the pronoun
                out.append(_Mention(i, f"{tokens[i]} {tokens[i + 2]}", split))
                out.append(_Mention(i + 1, tokens[i + 1], tuple(lex.phrases.get((tokens[i + 1],), ()))))
                i += 3
                continue
            out.append(_Mention(i, tokens[i], ()))
            i += 1
    return out


def _stative(tokens: list[str], i: int, senses: Sequence[tuple[str, str]], lex: Lexicon) -> bool:
    """tokens[i] follows a copula, or is a state's word after a perfect's auxiliary (adverbs
    between): it says how something is ("the coke is all gone", "the kitchen door has blown
    shut"), not what to do."""
    j = i - 1
    while j >= 0 and tokens[j] in lex.words_of("state_adverbs") and i - j <= 3:
        j -= 1
    if j < 0:
        return False
    return tokens[j] in lex.words_of("copulas") or (
        tokens[j] in lex.words_of("perfect_auxiliaries") and any(s == "states" for s, _ in senses))


def _split_phrasal(tokens: list[str], i: int, lex: Lexicon) -> tuple[tuple[str, str], ...] | None:
    """The senses of a two-word verb said around a pronoun ("suck it up" is "suck up")."""
    if i + 2 >= len(tokens) or tokens[i + 1] not in lex.words_of("object_pronouns"):
        return None
    senses = lex.phrases.get((tokens[i], tokens[i + 2]), ())
    verbs = tuple(x for x in senses if x[0] in ("tasks", "ambiguous"))
    return verbs or None




def _modal(tokens: list[str], i: int, lex: Lexicon) -> bool:
    """tokens[i] is a modal verb ("can", "could") by the subject it asks about: right before or
    after a personal pronoun ("can u vacuum", "so i can"), or opening the command before a
    determiner or a person ("can that book go in the bin", "can grandma have the water")."""
    if tokens[i] not in lex.words_of("modals"):
        return False
    pronouns = lex.words_of("personal_pronouns")
    after = tokens[i + 1] if i + 1 < len(tokens) else ""
    if i == 0 and (after in _DETERMINERS or (after,) in lex.phrases and any(
            sec in ("persons", "kinship", "descriptions") for sec, _ in lex.phrases[(after,)])):
        return True  # "can the cup go on the shelf", "can grandma have the water": asked, not a can
    return after in pronouns or (i > 0 and tokens[i - 1] in pronouns)


_SENTENCE_BREAKS = re.compile(r"\s*(?:[,;.!?]+|\s-\s|\s\u2013\s)\s*")


def _without_reasons(text: str, lex: Lexicon, notes: list[str]) -> str:
    """The request without the reasons and remarks said around it: "take my sister to the
    kitchen, she wants a snack", "vacuum this room before I turn in", "walk me to the kitchen,
    my eyes aren't what they were", "take me to the kitchen pls i want a snack", "that can has
    gone flat. throw it away". A clause after the one that names the task, naming no task
    itself and opening with a subject or a subordinator (`word_classes` reason_openers,
    subordinators), is why the thing is asked, not what is asked: its words fill no role. So is
    one naming no task that says how things are ("the children are asleep": a copula), and one
    that only wishes ("i want a snack") after a request a verb named. A statement before the
    request (an opener, then an auxiliary or a copula: "that can of coke has gone flat. throw it
    away") names the thing, the room or the person, never the task."""
    openers, subordinators = lex.words_of("reason_openers"), lex.words_of("subordinators")
    if not (openers or subordinators):
        return text
    clauses = _reason_clauses(text, lex)
    # a statement about something else that only names a wish ("it's looking so thirsty", of
    # the plant) is never the request; the speaker's own ("I'm thirsty") is
    def about_it(c: str) -> bool:
        first = normalise(c).split()[:1]
        return bool(first) and (first[0] in lex.words_of("statement_openers") or first[0] in _OTHERS) \
            and first[0] not in _SPEAKER_SAYS and _senses_named(c, lex) == {"frames"}

    requests = [i for i, c in enumerate(clauses) if _names_task(c, lex) and not about_it(c)]
    if not requests:
        wishes = [c for c in clauses if about_it(c)]
        if wishes and len(wishes) < len(clauses):
            notes.extend(f"{w!r} left out: how things are, not what is asked" for w in wishes)
            return ", ".join(c for c in clauses if c not in wishes)
        return text
    # what the speaker will do themselves ("I want to give the kids a snack, so find my
    # daughter") is why, never the request, when another clause asks
    plans = [i for i in requests if _own_plan(clauses[i])]
    if not (plans and len(plans) < len(requests)):
        plans = []
    requests = [i for i in requests if i not in plans]
    others = [i for i, c in enumerate(clauses) if i not in requests and not _statement(c, lex)
              and _names_roles(c, lex)]
    if all(_done_said(clauses[i], lex) for i in requests) and others:
        # "I moved the book - could it go back on the bookshelf?": what was done is said, the
        # request names its task by where the thing goes
        notes.append("the task verb is in what the speaker says was done, not in the request")
        return ", ".join(_without_verbs(c, lex) if i in requests else c for i, c in enumerate(clauses))
    # of several clauses naming a task, the one put as a request ("where does it go? Could you
    # put it away?") is what is asked; else the first that is no statement
    put = [i for i in requests if _put_as_request(clauses[i], lex)]
    asked = put[0] if len(requests) > 1 and put else \
        next((i for i in requests if not _statement(clauses[i], lex)), requests[0])
    # a statement before the request that names a task ("that can of coke has gone flat",
    # "i can't see where my granddaughter has got to") keeps its words for the roles, not its verb
    before = [_rooms_of(c, lex) if i in plans else _without_verbs(c, lex) if i in requests else c
              for i, c in enumerate(clauses[:asked])]  # a plan of the speaker's: only where they go
    # a statement before the request says where things are, never where they go ("the book's
    # on the table, could you put it back on the shelf": onto the shelf, from the table)
    before = [_where_it_is(c, lex) if _statement(c, lex) else c for c in before]
    stripped = list(before)
    # a person named before the request is who it is for only as what its "her", "him" or
    # "them" stands for ("my late husband used to walk me to bed. would you see me to the
    # bedroom": nobody's husband; "my granddaughter has got lost, would you look for her")
    if asked > 0 and not set(normalise(clauses[asked]).split()) & _PERSON_ANAPHORS:
        before = [_without_people(c, lex) for c in before]
    # ... and a thing named before it is what it acts on only when the request names none
    # ("there's no coke left, bring me the water": the water)
    if asked > 0 and any(m.sense("objects") and not (m.sense("states") or m.sense("places")
                                                     or m.sense("tasks"))  # not "the can"
                         for m in _mentions(normalise(clauses[asked]).split(), lex)):
        before = [_without_kind(c, lex, ("objects", "states")) for c in before]
    after, dropped = _after_request(clauses, asked, plans, lex)
    kept = [k for k in [*before, clauses[asked], *after] if k.strip()]
    if not dropped and kept == clauses[:len(kept)]:
        return text
    notes.extend(f"{d!r} left out: why it is asked, not what" for d in dropped)
    notes.extend(f"{c!r}: says how things are; its task word is not the request"
                 for c, k in zip(clauses[:asked], stripped, strict=True) if c != k and k)
    notes.extend(f"{clauses[i]!r}: what the speaker will do, not what is asked" for i in plans)
    return ", ".join(kept)


def _after_request(clauses: list[str], asked: int, plans: list[int],
                   lex: Lexicon) -> tuple[list[str], list[str]]:
    """The clauses after the request, kept and left out: a statement, a wish after a verb's
    request, a subordinate clause, a remark or the speaker's own plan says why, not what."""
    openers, subordinators = lex.words_of("reason_openers"), lex.words_of("subordinators")
    kept: list[str] = []
    dropped: list[str] = []
    verb_named = _senses_named(clauses[asked], lex) & {"tasks", "ambiguous"}
    for j, c in enumerate(clauses[asked + 1:], asked + 1):
        if j in plans:
            dropped.append(c)
            continue
        first = normalise(c).split()[:1]
        words = normalise(c).split()
        named = _senses_named(c, lex)
        statement = bool(first) and (first[0] in lex.words_of("statement_openers") or (
            not named and any(w in lex.words_of("copulas") for w in words)))
        wish = bool(verb_named) and named == {"frames"}  # "..., i want a snack": why, not what
        why = bool(first) and first[0] in subordinators  # "... before it gets trodden in"
        if statement or wish or why or (first and first[0] in openers and not named) \
                or _own_plan(c):  # "it's rather close in here": a statement
            dropped.append(c)
        else:
            kept.append(c)
    return kept, dropped


_OWN_PLAN = re.compile(r"\b(?:i|we)\s*(?:want|wanna|need|would like|'d like|d like|would love|'d love|"
                       r"d love|have got|have|am going|'m going|m going|gotta|plan)\s+to\s+(?!you\b|the\b)\w",
                       re.I)


def _rooms_of(clause: str, lex: Lexicon) -> str:
    """The rooms `clause` names, as where someone goes ("I want to go to the kitchen": to the
    kitchen); "" when it names none."""
    tokens = normalise(clause).split()
    rooms = [m.text for m in _mentions(tokens, lex) if m.sense("rooms")]
    return " ".join(f"to the {r}" for r in rooms)


def _own_plan(clause: str) -> bool:
    """ "I want to give the kids a snack", "I'd love to put my feet up": what the speaker will do."""
    return bool(_OWN_PLAN.search(clause.replace("’", "'")))


def _reason_clauses(text: str, lex: Lexicon) -> list[str]:
    """`text` cut at punctuation, and where a subject opens a clause after a noun or after a
    politeness word with no comma ("... to the kitchen she wants cookies", "... pls i want")."""
    subordinators, openers = lex.words_of("subordinators"), lex.words_of("reason_openers")
    clauses: list[str] = []
    for chunk in _SENTENCE_BREAKS.split(text):
        words = chunk.split()
        start = 0
        for i, w in enumerate(words[1:], 1):
            bare, before = normalise(w), normalise(words[i - 1])
            if bare in subordinators or (bare in lex.words_of("subjects") and i + 1 < len(words)
                                         and _ends_noun(words[i - 1], lex)) \
                    or (bare in openers and i + 1 < len(words) and (before,) in lex.polite_phrases
                        and i > 1):
                clauses.append(" ".join(words[start:i]))
                start = i
        clauses.append(" ".join(words[start:]))
    return [c for c in clauses if c.strip()]


def _statement(clause: str, lex: Lexicon) -> bool:
    """A clause saying how things are: an opener ("that", "it's", "my", "the"), then an
    auxiliary or a copula ("that can of coke has gone flat", "my cup is in the kitchen")."""
    if _IS_SAID.search(clause):  # "the book's on the table", "the coke's gone flat"
        return True
    if _done_said(clause, lex):
        return True  # "I moved the book", "we finished the coke": what was done
    words = normalise(clause).split()
    if not words or not (words[0] in lex.words_of("sentence_openers") or words[0] in _DETERMINERS
                         or words[0] in lex.words_of("statement_openers")):
        return False
    verbs = lex.words_of("auxiliaries") | lex.words_of("copulas")
    return words[0] in lex.words_of("statement_openers") or any(w in verbs for w in words[1:])


# "X's" standing for "X is": before where or how it is ("the book's on the table")
_IS_SAID = re.compile(r"^\W*(?:the|my|our|that|this|your)?\s*\w+(?:\s\w+)?['’]s\s+(?:on|in|at|by|under|"
                      r"over|next|near|still|not|empty|gone|ready|done|been|finished|broken|cold|"
                      r"dirty|there|here)\b", re.I)


def _put_as_request(clause: str, lex: Lexicon) -> bool:
    """The clause opens with a request phrase (`word_classes` requests: "could you", "please")."""
    words = normalise(clause).split()
    return any(" ".join(words[:n]) in lex.words_of("requests") for n in (1, 2, 3))


def _done_said(clause: str, lex: Lexicon) -> bool:
    """A subject, then a verb in the past: what was done ("I moved the book")."""
    words = normalise(clause).split()
    return len(words) > 1 and words[0] in lex.words_of("personal_pronouns") and words[1].endswith("ed") \
        and lemma(words[1]) != words[1] and is_english(words[1])


_OTHERS = frozenset({"it", "this", "that", "they", "he", "she"})  # "it looks thirsty": not the speaker
_SPEAKER_SAYS = frozenset({"i", "im", "ive", "id", "ill"})  # "I'm thirsty": the speaker's own wish
_PERSON_ANAPHORS = frozenset({"him", "her", "them", "he", "she", "they"})


def _without_people(clause: str, lex: Lexicon) -> str:
    """`clause` less the people it names (and the "my" before them)."""
    return _without_kind(clause, lex, ("persons", "kinship", "descriptions"))


def _without_kind(clause: str, lex: Lexicon, kind: tuple[str, ...]) -> str:
    """`clause` less its mentions of `kind` (and a "my" before one)."""
    tokens = normalise(clause).split()
    mentions = _mentions(tokens, lex)
    drop: set[int] = set()
    for i, m in enumerate(mentions):
        if any(m.sense(s) for s in kind) and not m.sense("pronouns"):
            drop |= set(range(m.pos, m.pos + len(m.text.split())))
            if i > 0 and mentions[i - 1].sense("possessives"):
                drop.add(mentions[i - 1].pos)
    return " ".join(t for j, t in enumerate(tokens) if j not in drop)


def _where_it_is(clause: str, lex: Lexicon) -> str:
    """`clause` less its "on", "in", "at", "by": the places it names are where things are."""
    at = set(lex.phrase_table(["prep:at"]))
    return " ".join(w for w in clause.split() if normalise(w) not in at)


def _without_verbs(clause: str, lex: Lexicon) -> str:
    """`clause` less the words that name a task: a statement's thing, room and person stay."""
    return " ".join(w for w in clause.split() if not _senses_named(w, lex))


def _senses_named(part: str, lex: Lexicon) -> set[str]:
    """The task senses a part names: "tasks", "ambiguous" (a verb of several tasks), "frames"
    (a wish or a need: "i want"), or "tasks" for a verb a stem names."""
    words = normalise(part).split()
    words = [lemma(w) if (w,) not in lex.phrases and lemma(w) in lex.verb_words else w for w in words]
    out: set[str] = set()
    for i in range(len(words)):
        for n in range(1, min(4, len(words) - i) + 1):
            out |= {s for s, _ in lex.phrases.get(tuple(words[i:i + n]), ())
                    if s in ("tasks", "ambiguous", "frames")}
        if _verb_stem(words[i], lex) is not None:
            out.add("tasks")
    return out


def _ends_noun(word: str, lex: Lexicon) -> bool:
    nouns = ("rooms", "objects", "places", "persons", "kinship", "states")
    return any(s in nouns for s, _ in lex.phrases.get((normalise(word),), ()))


def _task(mentions: list[_Mention], lex: Lexicon) -> TaskSpec | None:
    task = _door_task(mentions, lex) or _light_verb_task(mentions, lex) or \
        _requested_task(mentions, lex) or _verb_task(mentions, lex)
    if task is None:  # no verb: a frame may name the task ("I'd like some water")
        frame = next((m.sense("frames") for m in mentions if m.sense("frames")), None)
        task = lex.tasks[frame] if frame else None
    if task is None:
        task = _task_from_roles(mentions, lex)
    if task is not None and task.has("acquires"):
        task = _chained(mentions, lex, task)
    if task is not None and task.has("moves"):
        task = _direction(mentions, lex, task)
    if task is not None and task.without_object and not any(
            m.sense("objects") for m in mentions if not m.sense("tasks")) and \
            any((m.sense("rooms") or m.sense("places") not in (None, "door", "user"))
                and _role(m, mentions) == "destination" for m in mentions) and any(
            _is_person(m) or {"me", "us"} & set(m.text.split()) for m in mentions):
        # "bring my wife to the bedroom", "help grandma find her way to the kitchen", "take the
        # little girl to bed": no thing, a person, and a room (or a place in one) they go to
        task = lex.tasks.get(task.without_object, task)
    if task is not None and (task.has("delivers") or task.named_by_place):
        task = _placed(mentions, lex, task)  # "stick it in the bin", said with a verb taught as put-away
    if task is not None and task.has("delivers") and not _recipient(mentions):
        # "bring the chair a bit closer": toward the speaker along the floor, nobody handed it
        way = lex.particle_tasks(" ".join(m.text for m in mentions))
        if way and lex.has_trait(way[0], "moves") and task.name not in way:  # "over here" may be either
            task = lex.tasks[way[0]]
    return task


def _is_person(m: _Mention) -> bool:
    return bool(m.sense("persons") or m.sense("kinship") or m.sense("descriptions") or m.sense("pronouns"))


def _chained(mentions: list[_Mention], lex: Lexicon, task: TaskSpec) -> TaskSpec:
    """ "get that mug, push it off to the side", "fetch the cup and bin it": a task that only gets
    hold of the thing, followed by another task's verb said as the next request, is that later
    task (what the thing is got for)."""
    first = next((i for i, m in enumerate(mentions) if m.sense("tasks") == task.name), None)
    if first is None:
        return task
    for j in range(first + 1, len(mentions)):
        m = mentions[j]
        if not (m.sense("tasks") or m.sense("ambiguous")):
            continue
        before = next((p for p in reversed(mentions[first + 1:j]) if not p.sense("polite")
                       or p.text == "and"), None)
        if before is None or before.text != "and":
            continue  # "bring me the cup so I can throw it away": the later verb is the user's
        later = _verb_task(mentions[j:], lex)
        if later is not None and later.name != task.name and not later.learned:
            return later
    return task


def _recipient(mentions: list[_Mention]) -> bool:
    """Someone is named to receive the thing: a person, or "me"/"us" not after "from"."""
    for i, m in enumerate(mentions):
        after_from = i > 0 and mentions[i - 1].sense("prep:source") is not None
        if (_is_person(m) or m.text in ("me", "us")) and not after_from:
            return True
    return False


def _placed(mentions: list[_Mention], lex: Lexicon, task: TaskSpec) -> TaskSpec:
    """ "get that mug into the bin", "the book back on the shelf": a thing said to go to the
    place another task is named by is that task, when nobody is named to receive it (a task
    named by a place too: a verb the household taught as putting away, said with the bin)."""
    if _recipient(mentions):
        return task
    by_place = _by_place(lex)
    for m in mentions:
        placed = by_place.get(m.sense("places") or "")
        if placed is not None and _role(m, mentions) in ("destination", "at"):
            return placed
    return task


def _by_place(lex: Lexicon) -> dict[str, TaskSpec]:
    """The place each task is named by (`named_by_place`: the wastebasket throws away)."""
    return {t.named_by_place: t for t in lex.tasks.values() if t.named_by_place}


def _framed(mentions: list[_Mention], lex: Lexicon, notes: list[str]) -> TaskSpec | None:
    """A verb the lexicon does not know, said with a thing and where the thing goes, is the task
    the rest of the frame names, as a verb that does not say which way is: the place it goes to
    ("stash the coke on the shelf": put away; "pop the cup in the bin": thrown) unless someone
    receives it, or the one way the first particle says ("pul the mug closer": pulled; "scoot
    the book aside": pushed). None when the frame names no task, or more than one ("yank the
    mug over here": brought or pulled), and the robot asks."""
    content = [m for m in mentions if not (m.sense("polite") or m.sense("fillers"))]
    verb = content[0] if content else None
    if verb is None or verb.senses or not verb.text.isalpha() or _after_determiner(mentions, verb) \
            or verb.text in lex.words_of("sentence_openers") or not any(m.sense("objects") for m in mentions):
        return None
    # "on the shelf" after a thing may say where it is ("yank the cup on the shelf"); "onto",
    # "into", "back on" say where it goes
    goes = [m for i, m in enumerate(mentions) if _role(m, mentions) == "destination" or (
        _role(m, mentions) == "at" and any(p.text == "back" for p in mentions[max(0, i - 4):i]))]
    by_place = _by_place(lex)
    placed = next((by_place[m.sense("places")] for m in goes if m.sense("places") in by_place), _NO_TASK) \
        if not _recipient(mentions) else _NO_TASK
    said = f" {' '.join(m.text for m in mentions)} "
    first = lex.particles.get(next((p for p in sorted(lex.particles, key=lambda p: -len(p))
                                    if f" {p} " in said), ""), ())
    if placed is not _NO_TASK:
        found = placed
    elif len(first) == 1 and lex.has_trait(first[0], "moves"):
        found = lex.tasks[first[0]]
    else:
        return None
    notes.append(f"{verb.text!r} read as {found.name}: the words say where the thing goes")
    return found


_NO_TASK = TaskSpec("", ())


def _after_determiner(mentions: list[_Mention], m: _Mention) -> bool:
    """ "a drop of water": a word right after an article or a determiner is a noun, never the verb."""
    i = mentions.index(m)
    return i > 0 and mentions[i - 1].text in _DETERMINERS


def _door_task(mentions: list[_Mention], lex: Lexicon) -> TaskSpec | None:
    """A door named with a door task's word anywhere ("push the kitchen door shut", "throw the
    door open") is that task; "pull the door to" closes it."""
    if not any(m.sense("objects") == "door" or m.sense("places") == "door" for m in mentions):
        return None
    named = [m.sense("tasks") for m in mentions if m.sense("tasks") in lex.door_tasks()]
    if named:
        return lex.tasks[named[-1]]
    # "draw the bedroom door closed": the state it is left in names the task that leaves it so
    results = {m.sense("states") for m in mentions} & {lex.tasks[t].door_state for t in lex.door_tasks()}
    if len(results) == 1:
        left = results.pop()
        return next((lex.tasks[t] for t in lex.door_tasks() if lex.tasks[t].door_state != left), None)
    content = [m for m in mentions if not m.sense("polite")]
    pushed = any(lex.has_trait(m.sense("tasks") or "", "moves") for m in mentions)
    if content and content[-1].text == "to" and pushed:  # "push the door to": shut it
        return next((lex.tasks[t] for t in lex.door_tasks() if lex.tasks[t].door_state == "open"), None)
    return None


def _partial(clean: str, mentions: list[_Mention], lex: Lexicon, context: Context,
             household: Household | None, notes: list[str]) -> Query | None:
    """What the command names when it names no task: its object, rooms, door and person."""
    obj, state = _object_and_state(mentions)
    person = _person(mentions, lex, context.user, household, notes)
    rooms = tuple(dict.fromkeys(m.sense("rooms") for m in mentions if m.sense("rooms")))
    door = any(m.sense("objects") == "door" or m.sense("places") == "door" for m in mentions)
    if not (obj or rooms or person):
        return None
    return Query(clean, "", obj="" if obj == "door" else obj, state=state, container=state,
                 target=rooms[0] if rooms else "",
                 destination=str(Target.door(rooms[0] if rooms else "")) if door else "",
                 person=person, context=context, notes=tuple(notes), rooms=rooms)


def _unknown_verb(mentions: list[_Mention], lex: Lexicon) -> str:
    """The command's first word the lexicon does not know, when it is an English word: the
    verb the household used ("ferry that book over"), to remember once its meaning is confirmed."""
    from engine.understand.lexicon import is_english

    for m in mentions:
        if m.senses:
            if m.sense("polite") or m.sense("fillers"):
                continue
            return ""
        opener = m.text in lex.words_of("sentence_openers") or _after_determiner(mentions, m)
        if m.text.isalpha() and len(m.text) > 2 and not opener and is_english(m.text):
            return m.text
        return ""
    return ""


def _direction(mentions: list[_Mention], lex: Lexicon, task: TaskSpec) -> TaskSpec:
    """A verb that does not say which way ("slide", "move") is pulled or pushed as the particles
    say ("closer to me": pulled; "away": pushed)."""
    verb = next((m for m in mentions if m.sense("tasks") == task.name or m.sense("ambiguous")), None)
    if verb is None or verb.text not in lex.direction_neutral:
        return task
    way = next((t for t in lex.particle_tasks(" ".join(m.text for m in mentions))
                if lex.has_trait(t, "moves")), None)
    if way is not None:
        return lex.tasks.get(way, task)
    return task


def _light_verb_task(mentions: list[_Mention], lex: Lexicon) -> TaskSpec | None:
    """ "give the bedroom a quick vacuum", "give the chair a push": a light verb whose object is
    another task's verb said as a noun is that task."""
    verbs = [m for m in mentions if m.sense("tasks")]
    if len(verbs) >= 2 and verbs[0].text in lex.words_of("light_verbs"):
        later = next((m for m in verbs[1:] if m.sense("tasks") != verbs[0].sense("tasks")), None)
        if later is not None and not lex.tasks[later.sense("tasks") or ""].learned:
            return lex.tasks[later.sense("tasks") or ""]
    return None


def _requested_task(mentions: list[_Mention], lex: Lexicon) -> TaskSpec | None:
    """The verb right after "could you" / "would you" / "please" is the one asked for, whatever
    the sentence says before it ("the kitchen door has blown shut, would you open it?")."""
    for i, m in enumerate(mentions[1:], 1):
        name = m.sense("tasks")
        asked = mentions[i - 1].text in lex.words_of("requests")
        if name is not None and not lex.tasks[name].learned and asked:
            return lex.tasks[name]
    return None


def _task_from_roles(mentions: list[_Mention], lex: Lexicon) -> TaskSpec | None:
    """No task word at all: what is named says it. A place said as the verb ("bin the coke",
    "shelve the book") puts the object there; a wish naming a thing ("I could really use a
    coke") is a request to bring it."""
    content = [m for m in mentions if not (m.sense("polite") or m.sense("fillers"))]
    if not content:
        return None
    has_object = any(m.sense("objects") and m.sense("objects") != "door" for m in content)
    by_place = [t for t in lex.tasks.values() if t.named_by_place]
    place = content[0].sense("places")
    said = next((t for t in by_place if has_object and place == t.named_by_place), None)
    if said is None and has_object:  # "into the bin with that empty coke": the place it goes to
        # "book back on the shelf": "on" too, unless a verb the lexicon does not know leads
        # ("yank the cup on the shelf" is asked about)
        known_lead = bool(content[0].senses)
        goes_to = {m.sense("places") for prev, m in zip(content, content[1:], strict=False)
                   if prev.sense("prep:destination") is not None
                   or (known_lead and prev.sense("prep:at") is not None)}
        said = next((t for t in by_place if t.named_by_place in goes_to), None)
    tail = [m for m in content if m.text not in lex.words_of("time_words")]
    last = tail[-1] if tail else None
    bare = last is not None and not (len(tail) > 1 and any(s.startswith("prep:") for s, _ in tail[-2].senses))
    if said is None and has_object and bare:  # "book's lying about. shelf.": a task's place said
        said = next((t for t in by_place if last.sense("places") == t.named_by_place), None)  # last, alone
    if said is not None:
        return said
    first = content[0]
    second = content[1] if len(content) > 1 else None
    det = next((m for m in mentions[mentions.index(first) + 1:mentions.index(first) + 2]), None)
    if first.sense("objects") and det is not None and det.text in _DETERMINERS and second is not None \
            and (second.sense("objects") or second.sense("places") or not second.senses):
        return None  # "water the plant": a thing's word said as the verb of a task not known
    if not first.senses and first.text.isalpha() and first.text not in lex.words_of("sentence_openers") \
            and not _after_determiner(mentions, first):
        return None  # an imperative verb the lexicon does not know ("ditch the cup"): not a wish
    if has_object and first.text in lex.words_of("copulas"):  # "is the watering can still in the
        searched = lex.tasks_with("searches")  # kitchen?": a question of where it is
        if searched:
            return lex.tasks[searched[0]]
    wished = lex.tasks_with("wish")
    return lex.tasks[wished[0]] if has_object and wished else None


def _verb_of(mentions: list[_Mention], task: TaskSpec) -> _Mention | None:
    return next((m for m in mentions if m.sense("tasks") == task.name or m.sense("ambiguous")
                 or m.sense("frames") == task.name), None)


def _has(mentions: list[_Mention], section: str, value: str | None = None) -> bool:
    return any(x.sense(section) is not None and value in (None, x.sense(section)) for x in mentions)


def _verb_task(mentions: list[_Mention], lex: Lexicon) -> TaskSpec | None:
    content = [m for m in mentions if m.sense("frames") or not (m.sense("polite") or m.sense("fillers"))]
    for m in mentions:
        name = m.sense("tasks")
        if name is not None and _after_determiner(mentions, m) \
                and all(sec == "tasks" for sec, _ in m.senses) and any(x.sense("objects") for x in mentions):
            continue  # "a spot of coke", "a drink of water": a noun after an article, not the verb
        household = m.text in lex.household_verbs or lemma(m.text) in lex.household_verbs
        first = bool(content) and m is content[0]
        if name is not None and (lex.tasks[name].learned or household) and not first:
            continue  # a taught verb ("water"), or one a member confirmed ("need the cup"), names
            # its task only as the command's first word ("the carpet needs doing. Vacuum it")
        if name is not None:
            return lex.tasks[name]
        verb = m.sense("ambiguous")
        if verb is not None:
            amb = lex.ambiguous[verb]
            for cond in amb.when:
                if _has(mentions, cond.section, cond.value) and not (
                        cond.without and _has(mentions, cond.without)):
                    return lex.tasks[cond.task]
            return lex.tasks[amb.default]
    return None


def _object_and_state(mentions: list[_Mention], verb: _Mention | None = None) -> tuple[str, str]:
    # every mention but the verb's; a word that is also another task's verb is a noun here
    # ("I'd like some water" once "water the plant" is taught)
    nouns = [m for m in mentions if m is not verb and (
        (m.sense("tasks") is None and m.sense("ambiguous") is None) or m.sense("objects") is not None)]
    objects = [m for m in nouns if m.sense("objects") is not None and _role(m, mentions) is None]
    states = [m.sense("states") for m in nouns if m.sense("states") is not None]
    state = states[0] if states else ""
    # Prefer an object that is not also a container: "a glass of coke" -> coke, state glass.
    pure = [m for m in objects if m.sense("states") is None]
    chosen = pure[0] if pure else (objects[0] if objects else None)
    return (chosen.sense("objects") or "", state) if chosen else ("", state)


def _role(m: _Mention, mentions: list[_Mention]) -> str | None:
    """The preposition kind just before `m` (skipping filler), else None."""
    idx = mentions.index(m)
    for prev in reversed(mentions[:idx]):
        for kind in ("destination", "source", "at"):
            if prev.sense("prep:" + kind) is not None:
                return kind
        if prev.sense("fillers") is None and prev.sense("rooms") is None:
            return None
    return None


def _prep_word(m: _Mention, mentions: list[_Mention]) -> str:
    """The preposition said before `m` ("on" of "on the counter"), "" when none."""
    for prev in reversed(mentions[:mentions.index(m)]):
        if any(s.startswith("prep:") for s, _ in prev.senses):
            return prev.text
        if prev.sense("fillers") is None and prev.sense("rooms") is None:
            return ""
    return ""


def _places(mentions: list[_Mention], task: TaskSpec) -> tuple[str, str]:
    source = destination = room = door = ""
    for m in mentions:
        canon = m.sense("rooms") or m.sense("places")
        if canon is None or m.sense("tasks") or m.sense("ambiguous"):
            continue
        if (named := Target.parse(canon)).is_door and named.name:  # by its own word ("the pantry door")
            door = door or canon
            continue
        role = _role(m, mentions)
        if role == "at":
            # "throw the can on the counter away": for a task whose Target is where the thing
            # is, "on", "at", "by" say where it is; "in" goes as the task's in_means says
            said_on = task.target == "source" and (_prep_word(m, mentions) not in ("in", "inside")
                                                   or m.sense("rooms") is not None)  # "... in the kitchen"
            role = "destination" if task.in_means == "destination" and not said_on else "source"
        if m.sense("rooms"):
            room = room or canon
        if canon == "door" and task.destination_template:
            continue
        if role == "destination":
            destination = destination or canon
        else:
            source = source or canon
    if task.default_target == "location" and room:
        return room, destination  # "crumbs by my bed, vacuum the bedroom": the room, not the bed
    if task.destination_template and door:
        return room, door
    if task.destination_template:
        destination = task.destination_template.format(room=room).rstrip(":") if room else "door"
        if room:  # "shut the door to the kitchen": the kitchen's door, whichever preposition
            return room, destination
    target = destination if task.target == "destination" and not task.destination_template else source
    return target or (source if task.target == "destination" else ""), destination


def _unknown_object(tokens: list[str], mentions: list[_Mention], notes: list[str], lex: Lexicon) -> str:
    """The words after the verb that the lexicon does not know, taken as the object as said."""
    words: list[str] = []
    seen_verb = False
    for m in mentions:
        if m.sense("tasks") or m.sense("ambiguous"):
            seen_verb = True
            continue
        if m.text in lex.words_of("instrumental"):
            break  # "clean it with the noisy machine": what it is done with, not to
        if m.text in lex.words_of("time_words") or m.text in lex.words_of("room_surfaces"):
            continue  # "vacuum in here later", "the floor in here": the room where it is said
        if seen_verb and not m.senses and m.text.isalpha() and m.text not in lex.words_of("auxiliaries"):
            words.append(m.text)
        elif words:
            break
    if not words:
        return ""
    value = "_".join(words[-2:])
    notes.append(f"{' '.join(words[-2:])!r} is not a known object; used as said")
    return value


def _said_before(mentions: list[_Mention], obj: str, state: str) -> bool:
    """The word of `obj` said right before the word of `state`: a compound whose head is the
    container ("coffee mug"), not "a cup of tea"."""
    return any(a.sense("objects") == obj and (b.sense("states") == state or b.sense("objects") == state)
               for a, b in zip(mentions, mentions[1:], strict=False))


def _in_house(obj: str, state: str, mentions: list[_Mention], world: WorldFacts,
              notes: list[str]) -> tuple[str, str]:
    """The thing and its container as the house has them: "the coffee mug" is the mug when the
    house has no coffee; "the can" the one object in a can (`_in_world`)."""
    kinds = world.kinds
    if state and obj != state and state in kinds and obj not in kinds and _said_before(mentions, obj, state):
        notes.append(f"the {obj.replace('_', ' ')} {state}: the {state}")  # "the coffee mug": a mug
        obj = state
    return _in_world(obj, state, world, notes)


def _in_world(obj: str, state: str, world: WorldFacts, notes: list[str]) -> tuple[str, str]:
    """A container named alone ("the can") is the one object of the world in that container."""
    kinds = world.kinds
    if obj in kinds or obj != state:
        return obj, state
    holders = sorted({o.kind for o in world.objects if o.state == obj})
    if len(holders) == 1:
        notes.append(f"'{obj}' read as the {holders[0]} ({obj}): the only {obj} in the house")
        return holders[0], state
    if len(holders) > 1:
        notes.append(f"'{obj}' could be the {' or the '.join(holders)}: ask which one")
        return "", state
    return obj, state


_DETERMINERS = frozenset({"the", "a", "an", "my", "our", "your", "some", "this", "that", "these", "those"})


def task_phrase(text: str, lexicon: Lexicon | None = None) -> bool:
    """Text that reads as a task the robot does not know ("water the plant", "dust the shelf"):
    an imperative word followed by a determiner or a known noun. Gibberish and sentences that
    name no task ("colorless green ideas sleep furiously") are not."""
    from engine.understand.lexicon import is_english

    lex = lexicon or Lexicon.load()
    tokens = [w for w in normalise(text).split() if (w,) not in lex.polite_phrases]
    if len(tokens) < 2 or not tokens[0].isalpha() or not is_english(tokens[0]):
        return False
    return tokens[1] in _DETERMINERS or tokens[1] in lex.noun_words


def suggestions(text: str, cases: Mapping[str, Case], n: int = 3) -> str:
    """The commands of the closest cases (their descriptions), as a hint after "I did not understand"."""
    from rapidfuzz import fuzz, process

    described = {c.description: c.description for c in cases.values() if c.description}
    hits = process.extract(text, described, scorer=fuzz.WRatio, limit=n, score_cutoff=30)
    return ", ".join(f"'{h[0]}'" for h in hits)


def taught_verbs(cases: Mapping[str, Case], lexicon: Lexicon) -> dict[str, set[str]]:
    """The verbs of the tasks taught by demonstration (a taught case's description starts with
    its verb: "water the plant"), by category, for those the lexicon does not already know."""
    out: dict[str, set[str]] = {}
    for case in cases.values():
        if case.provenance.source != "taught" or case.task_category in lexicon.tasks:
            continue
        words = [w for w in normalise(case.description).split()
                 if not any(s in ("polite", "fillers") for s, _ in lexicon.phrases.get((w,), ()))]
        if words:
            out.setdefault(case.task_category, set()).add(words[0])
    return out


_JOINERS = re.compile(r"\s*(?:,\s*and then|,\s*then|\band then\b|\bthen\b|,\s*and\b|\band\b|;)\s*", re.I)


_ROLE_KINDS = (("objects", "states"), ("rooms",), ("persons", "kinship", "descriptions"), ("places",))


def corrected(text: str, lexicon: Lexicon | None = None) -> tuple[str, str]:
    """ "bring me the cup, no wait, the water" -> ("bring me the water", note): a correction
    after a request (`word_classes` corrections, after a comma or a stop) replaces the request
    when it names a task of its own ("push the chair, no, don't, push the book away"), else
    the thing, room or person of the kind it names; what is said after the correction's first
    part ("kitchen's fine", "keep the cup") is left out. (text, "") when there is none."""
    lex = lexicon or Lexicon.load()
    markers = sorted(lex.words_of("corrections"), key=lambda m: -len(m))
    if not markers:
        return text, ""
    found = re.search(r"[,.;!?\u2013-]\s*(?:" + "|".join(re.escape(m) for m in markers) + r")\b[,.!]?\s*",
                      text, re.I)
    if found is None or not text[:found.start()].strip():
        return text, ""
    head, rest = text[:found.start()], text[found.end():]
    for part in (p.strip() for p in re.split(r"[,.;!?]+", rest)):
        tokens = normalise(part).split()
        if not tokens:
            continue
        if _names_task(part, lex) and tokens[0] not in ("dont", "not"):
            return part, f"{found.group(0).strip(' ,.')!r}: the request is {part!r}"
        mentions = [m for m in _mentions(tokens, lex) if not (m.sense("fillers") or m.sense("polite"))]
        kind = next((k for k in _ROLE_KINDS for m in mentions if any(m.sense(s) for s in k)), None)
        if kind is None:
            continue
        said = [m for m in mentions if any(m.sense(s) for s in kind)]
        new = " ".join(m.text for m in said[:2])
        swapped = _swap(head, kind, new, lex)
        if swapped is not None:
            return swapped, f"{found.group(0).strip(' ,.')!r}: {new!r} instead"
        return text, ""
    return text, ""


def _swap(head: str, kind: tuple[str, ...], new: str, lex: Lexicon) -> str | None:
    """`head` with its first mention of `kind` (and a "my" before it) said as `new`."""
    tokens = normalise(head).split()
    mentions = _mentions(tokens, lex)
    for i, m in enumerate(mentions):
        if any(m.sense(s) for s in kind) and not m.sense("tasks"):
            start = mentions[i - 1].pos if i > 0 and mentions[i - 1].sense("possessives") else m.pos
            if kind[0] == "objects":  # "the water bottle": the whole thing named
                j = i
                while j + 1 < len(mentions) and any(mentions[j + 1].sense(s) for s in kind):
                    j += 1
                end = mentions[j].pos + len(mentions[j].text.split())
            else:
                end = m.pos + len(m.text.split())
            return " ".join([*tokens[:start], new, *tokens[end:]])
    return None


def split_commands(text: str, lexicon: Lexicon | None = None) -> list[str]:
    """ "Get the book and then close the bedroom door" -> two commands. A part is split off only
    where it starts with a task verb ("and open the door"), so "a coke and a cup" stays whole."""
    lex = lexicon or Lexicon.load()
    verbs, skip = lex.verb_phrases, lex.polite_phrases
    parts: list[str] = []
    last = 0
    for m in _JOINERS.finditer(text):
        words = normalise(text[m.end():]).split()
        while words and any(tuple(words[:n]) in skip for n in (1, 2, 3)):
            n = next(n for n in (3, 2, 1) if tuple(words[:n]) in skip)
            words = words[n:]
        starts_with_verb = any(tuple(words[:n]) in verbs for n in range(1, 4)) or (
            words and _verb_stem(words[0], lex) is not None)
        if starts_with_verb and text[last:m.start()].strip():
            parts.append(text[last:m.start()].strip(" ,;"))
            last = m.end()
    parts.append(text[last:].strip(" ,;"))
    parts = _one_task([p for p in parts if p], lex)
    # "go and fetch the cup", "be a dear and shut the door", "nip to the kitchen and bring back
    # the coke": a part that names no task is how the request is put, not a task of its own; a
    # statement's roles go with the task after it ("the kitchen floor is dirty, could you go and
    # vacuum it": the kitchen's)
    tasks = [p for p in parts if _names_task(p, lex)]
    if not tasks or len(tasks) == len(parts):
        return parts
    out: list[str] = []
    said = ""
    for p in parts:
        if not _names_task(p, lex):
            said = f"{said} {p}".strip()
            continue
        out.append(f"{said}, {p}" if said and _statement(said, lex) and _names_roles(said, lex) else p)
        said = ""
    return out


def _names_roles(part: str, lex: Lexicon) -> bool:
    """A part that names a thing, a room or a person (not only how the request is put: "go",
    "be a dear")."""
    tokens = normalise(part).split()
    return any(m.sense(s) for m in _mentions(tokens, lex)
               for s in ("objects", "rooms", "persons", "kinship", "places"))


_BACK = re.compile(r"\b(it|them)\b", re.I)


def _one_task(parts: list[str], lex: Lexicon) -> list[str]:
    """ "get the book and hand it to mum", "find the cup and bring it to me", "grab the can and
    throw it away": a part that fetches or finds a thing, followed by one that does something
    with "it", is one task: the second, on the first one's thing. A part that is the same task
    again on a pronoun ("look for my son and tell me where he is") is the first one's."""
    out: list[str] = []
    for part in parts:
        prev = out[-1] if out else None
        if prev is None or not _SAME_ONE.search(part):
            out.append(part)
            continue
        first, understood = _reading_of(prev, lex)
        if understood and first is not None and _repeats(first, part, lex):
            continue  # one search, said twice
        if first is not None and _BACK.search(part) and first.obj and not first.person \
                and first.task_category in ("", *lex.tasks_with("acquires")):
            thing = first.obj.replace("_", " ")
            if first.state and first.state != first.obj:
                thing = f"{first.state} of {thing}"
            out[-1] = _BACK.sub(f"the {thing}", part, count=1)
            continue
        out.append(part)
    return out


_SAME_ONE = re.compile(r"\b(it|them|him|her|he|she|they)\b", re.I)


def _reading_of(part: str, lex: Lexicon) -> tuple[Query | None, bool]:
    """`part` understood (True), or only what it names ("pick up the cup": False), or None."""
    try:
        return understand(part, Context(), lex), True
    except UnclearTask as exc:
        return exc.partial, False
    except IdroError:
        return None, False


def _repeats(first: Query, later: str, lex: Lexicon) -> bool:
    """`later` is `first`'s task again and names nothing of its own (a pronoun for its thing or
    person)."""
    try:
        b = understand(later, Context(), lex)
    except IdroError:
        return False
    return first.task_category == b.task_category and not (b.obj or b.person)


def _names_task(part: str, lex: Lexicon) -> bool:
    return bool(_senses_named(part, lex))


_SEVERAL = ": I ask who"


def _possessor(mentions: list[_Mention], i: int, lex: Lexicon) -> str:
    """ "my" or "our" before mentions[i] (adjectives between: "my little sister"), else ""."""
    for prev in reversed(mentions[:i]):
        if prev.sense("possessives"):
            return prev.text
        if prev.text not in lex.words_of("person_adjectives"):
            return ""
    return ""


def _person(mentions: list[_Mention], lex: Lexicon, speaker: str, household: Household | None,
            notes: list[str]) -> str:
    """The person the command names: a household name ("grandma"), kinship relative to the
    speaker ("my wife": engine/understand/kinship.py), or a description ("the young man").
    Kinship the household does not have is kept as said ("my uncle"), and so refused."""
    for i in range(len(mentions)):
        found = _person_at(mentions, i, lex, speaker, household, notes)
        if found is not None:
            return found
    return ""


def _person_at(mentions: list[_Mention], i: int, lex: Lexicon, speaker: str,
               household: Household | None, notes: list[str]) -> str | None:
    """The person mentions[i] names (None: it names nobody, or nobody alone)."""
    m = mentions[i]
    name, kin, desc = m.sense("persons"), m.sense("kinship"), m.sense("descriptions")
    if not (name or kin or desc) or m.sense("tasks"):
        return None
    mine = _possessor(mentions, i, lex)
    if (kin or desc) and not (name or mine) and _addressed(mentions, i, lex):
        notes.append(f"{m.text!r}: said to me, not about anyone")
        return None  # "hoover the kitchen, bro", "pass me the mug bro": said to the robot
    owned = _of_whom(mentions, i, lex, speaker, household, notes)
    if owned:
        return owned  # "the children's father": the father of the children
    if kin and (mine or not name) and household is not None and speaker:
        found = household.relative(speaker, lex.kin[kin])
        said = f"{mine} {m.text}".strip()
        if not found:
            notes.append(f"{said!r}: the {speaker} has no {kin.replace('_', ' ')} in this household")
            return kin
        if len(found) > 1:
            notes.append(f"{said!r} could be the {' or the '.join(found)}: read as the {found[0]}")
        else:
            notes.append(f"{said!r} read as the {found[0]} (said by the {speaker})")
        return found[0]
    if name:
        return name
    if desc and household is not None:
        head = any(x.sense("head_of_house") for x in mentions[i + 1:i + 2])
        described = lex.descriptions[desc]
        age = mentions[i - 1].text if i > 0 else ""
        if age in lex.words_of("older_words") or age in lex.words_of("younger_words"):
            described = replace(described, pick="oldest" if age in lex.words_of("older_words")
                                else "youngest")  # "the older lady": the oldest woman
        found = household.described(speaker, described, head)
        if len(found) == 1:
            notes.append(f"{m.text!r} read as the {found[0]}")
            return found[0]
        if found:
            notes.append(f"{m.text!r} could be the {' or the '.join(found)}{_SEVERAL}")
    return None


def _addressed(mentions: list[_Mention], i: int, lex: Lexicon) -> bool:
    """mentions[i] is a word of address, not a role: the first word, just before the verb
    ("bro just vacuum the kitchen"), or the last word that means anything, after a thing, a
    room, a particle or a comma ("pass me the mug bro", "hoover the kitchen, bro"), never after
    a verb or a preposition ("find bro", "to bro")."""
    if not any(x.senses and not (x.sense("polite") or x.sense("fillers")) for x in mentions[:i]):
        after = next((x for x in mentions[i + 1:] if not (x.sense("polite") or x.text == "and")), None)
        if after is not None and (after.sense("tasks") or after.sense("ambiguous")):
            return True  # "bro just vacuum the kitchen", "mate, could you bin this"
    if any(x.senses and not (x.sense("polite") or x.sense("fillers")) for x in mentions[i + 1:]):
        return False
    if i > 0 and (mentions[i - 1].text in _DETERMINERS
                  or mentions[i - 1].text in lex.words_of("person_adjectives")):
        return False  # "to the older lady": said about someone (a word of address takes no article)
    before = next((x for x in reversed(mentions[:i]) if not x.sense("polite")), None)
    if before is None:
        return False
    return before.text == "and" or not before.senses or any(
        before.sense(s) for s in ("objects", "states", "rooms", "places"))


def _of_whom(mentions: list[_Mention], i: int, lex: Lexicon, speaker: str,
             household: Household | None, notes: list[str]) -> str:
    """ "the children's father", "the kids' mum", "my wife's mother": the person the second word
    names, of the people the first (a possessive: it ends in s) names; "" when that is not one
    member of the household."""
    if household is None or i + 1 >= len(mentions) or not mentions[i].text.endswith("s"):
        return ""
    first, second = mentions[i], mentions[i + 1]
    kin = second.sense("kinship")
    if kin is None or not (first.sense("kinship") or first.sense("persons")):
        return ""
    name, first_kin = first.sense("persons"), first.sense("kinship")
    mine = _possessor(mentions, i, lex)
    if first_kin and (mine or not name):
        owners = household.relative(speaker, lex.kin[first_kin]) if mine else \
            household.anyones(lex.kin[first_kin])
    else:
        owners = [name] if name else []
    found = sorted({r for o in owners for r in household.relative(o, lex.kin[kin])})
    if len(found) != 1:
        return ""
    notes.append(f"{first.text} {second.text!r} read as the {found[0]}")
    return found[0]


_NAME = re.compile(r"(?<![.!?]\s)(?<!^)\b([A-Z][a-z]+)\b")


def _unknown_name(text: str, mentions: list[_Mention], notes: list[str]) -> str:
    """A name the household does not have ("take Alice to the kitchen", "bring the book to
    Margaret"): a capitalised word, not at a sentence's start, that the lexicon does not know.
    Kept as said, so the robot refuses instead of acting for the speaker."""
    known = {m.text for m in mentions if m.senses}
    for hit in _NAME.finditer(text.strip()):
        word = hit.group(1).lower()
        if word not in known and word != "i" and hit.start() > 0:
            notes.append(f"{hit.group(1)!r} is not a person I know")
            return word
    return ""


# ---- two or more things in one command ("bring me a coke and a cup") ------------------------

_COMMAS = re.compile(r"\s*[,;]\s*")  # "a coke, a cup and a book": a comma joins like "and"
_POSSESSIVES = frozenset({"his", "her", "their"})
_COUNTS = {2: "Two", 3: "Three", 4: "Four", 5: "Five", 6: "Six"}


@dataclass(frozen=True)
class Conjunction:
    """Handled objects joined by "and": one command per object, in the order said."""

    parts: tuple[str, ...]  # "bring me a coke", "bring me a cup"
    kinds: tuple[str, ...]  # "coke", "cup"
    verb: str  # the task's verb as the robot says it: "bring"
    doors: tuple[str, ...] = ()  # door tasks: the door ids, each to end as `door_state` says not
    door_state: str = ""  # the state the task acts on (rules/lexicon.yaml): open -> closes it

    def note(self) -> str:
        """ "Two things: I will bring the coke first, then the cup." """
        first, *rest = (k.replace("_", " ") for k in self.kinds)
        count = _COUNTS.get(len(self.kinds), str(len(self.kinds)))
        return f"{count} things: I will {self.verb} the {first} first, then " + \
            ", then ".join(f"the {k}" for k in rest) + "."


@dataclass(frozen=True)
class _Items:
    spans: tuple[tuple[int, int], ...]  # [start, end) mention indices of each object's phrase
    own: tuple[bool, ...]  # the phrase has words after its object ("a coke from the kitchen")
    tail: tuple[int, int]  # the words after the last object: shared by the phrases without own


def conjunction(text: str, lexicon: Lexicon | None = None) -> Conjunction | None:
    """Two or more handled objects joined by "and" or commas, as separate commands: the words
    before the first object (the verb, the recipient) go with each, and so do the words after
    the last one ("to grandma") unless a phrase has its own. None for one object, however said
    ("a glass of coke", "a can of coke", "coke in a glass")."""
    lex = lexicon or Lexicon.load()
    try:
        clean = _sanitise(text, lex.max_command_chars, [])
    except IdroError:
        return None
    said = _clauses(clean, lex)
    if said.negation is not None:
        return None  # "don't bring me a coke and a cup": neither is brought
    # the reasons said around the request name no things of their own ("bring me the watering
    # can, I'll water the plant myself": one thing), as understand reads it
    raw = normalise(_COMMAS.sub(" and ", _without_reasons(said.kept, lex, []))).split()
    mentions = _mentions(_correct(raw, lex, []), lex)
    task = _task(mentions, lex)
    if task is not None and task.destination_template:
        return _doors(raw, mentions, task)
    if task is None or task.needs not in ("object", "object_or_person"):
        return None
    items = _items(mentions, _verb_of(mentions, task))
    if items is None:
        return None

    def words(start: int, end: int) -> list[str]:
        if start >= end:
            return []
        last = mentions[end - 1]
        return raw[mentions[start].pos:last.pos + len(last.text.split())]

    head = raw[:mentions[items.spans[0][0]].pos]
    tail = words(*items.tail)
    parts = tuple(" ".join(head + words(*span) + ([] if own else tail))
                  for span, own in zip(items.spans, items.own, strict=True))
    return Conjunction(parts, tuple(_kinds(mentions, items)), task.verbs[0] if task.verbs else "do")


def _doors(raw: list[str], mentions: list[_Mention], task: TaskSpec) -> Conjunction | None:
    """The doors of two or more rooms ("close the kitchen door and the bedroom door", "open
    the kitchen and bedroom doors"): one command per door, in the order said. A single door
    named by the rooms it joins ("the door between the kitchen and the living room") is one."""
    rooms = list(dict.fromkeys(r for m in mentions if (r := m.sense("rooms"))))
    several = raw.count("doors") > 0 or raw.count("door") >= 2
    if len(rooms) < 2 or not several or not any(m.text == "and" for m in mentions):
        return None
    verb = _verb_of(mentions, task)
    said = verb.text if verb is not None else (task.verbs[0] if task.verbs else "do")
    kinds = tuple(f"{r.replace('_', ' ')} door" for r in rooms)
    return Conjunction(tuple(f"{said} the {k}" for k in kinds), kinds, said, tuple(rooms),
                       task.door_state)


def _handled(m: _Mention, mentions: list[_Mention], verb: _Mention | None) -> bool:
    """An object the command handles: not the verb, not a door, not a place ("in a glass")."""
    return m is not verb and m.sense("objects") not in (None, "door") and _role(m, mentions) is None


def _items(mentions: list[_Mention], verb: _Mention | None) -> _Items | None:
    """The phrase of each handled object after the verb, split at "and"; None for fewer than two."""
    start = mentions.index(verb) + 1 if verb is not None else 0
    segments: list[list[int]] = [[]]
    for i in range(start, len(mentions)):
        if mentions[i].text == "and":
            segments.append([])
        else:
            segments[-1].append(i)
    found = [seg for seg in segments if any(_handled(mentions[i], mentions, verb) for i in seg)]
    found = [seg for k, seg in enumerate(found) if not (k and _restated(mentions, seg, found[:k], verb))]
    if len(found) < 2:
        return None
    spans, own = [], []
    for seg in found:
        begin = next(i for i in seg if _handled(mentions[i], mentions, verb))
        while begin > seg[0] and _in_phrase(mentions, begin - 1):
            begin -= 1  # "a glass of coke": the determiner and the container belong to it
        noun_end = 1 + max(i for i in seg if mentions[i].sense("objects") or mentions[i].sense("states"))
        spans.append((begin, seg[-1] + 1 if seg is not found[-1] else noun_end))
        own.append(seg is not found[-1] and seg[-1] + 1 > noun_end)
    own[-1] = False
    return _Items(tuple(spans), tuple(own), (spans[-1][1], found[-1][-1] + 1))


def _restated(mentions: list[_Mention], seg: list[int], earlier: list[list[int]],
              verb: _Mention | None) -> bool:
    """ "fancies a cola, so do carry the can to him": a later request naming only a container
    ("the can") after a thing was named is that thing again, in its container, not a second one."""
    if not any(mentions[i].sense("tasks") or mentions[i].sense("ambiguous") for i in seg):
        return False  # "a coke and a cup": two things
    handled = [mentions[i] for i in seg if _handled(mentions[i], mentions, verb)]
    if not handled or not all(m.sense("states") for m in handled):
        return False
    first = mentions.index(handled[0])
    if first == 0 or mentions[first - 1].text not in ("the", "that", "this"):
        return False  # "... and bring me a cup": a new one
    return any(mentions[i].sense("objects") and not mentions[i].sense("states")
               for seg0 in earlier for i in seg0)


def _in_phrase(mentions: list[_Mention], i: int) -> bool:
    m = mentions[i]
    if m.text in _POSSESSIVES:  # "her book" is hers; "her the book" names a recipient
        nxt = mentions[i + 1] if i + 1 < len(mentions) else None
        return nxt is not None and bool(nxt.sense("objects") or nxt.sense("states"))
    return m.text in _DETERMINERS or m.text == "of" or bool(m.sense("objects") or m.sense("states"))


def _kinds(mentions: list[_Mention], items: _Items) -> list[str]:
    return [_object_and_state(mentions[a:b])[0] for a, b in items.spans]


# ---- a pronoun where the person goes ("bring her the book") ---------------------------------

def _pronoun(mentions: list[_Mention], verb: _Mention | None, task: TaskSpec) -> str:
    """The pronoun naming the recipient (carrying: right after the verb with something to carry
    after it, or after "to"/"for") or the person guided or looked for (right after the verb)."""
    for i, m in enumerate(mentions):
        word = m.sense("pronouns")
        if word is None:
            continue
        prev = next((x for x in reversed(mentions[:i]) if not x.sense("polite")), None)
        after_verb = prev is not None and prev is verb
        after_to = prev is not None and (prev.sense("prep:destination") is not None or prev.text == "for")
        handled_after = any(x.sense("objects") for x in mentions[i + 1:])
        something_after = handled_after or any(x.sense("deictic") for x in mentions[i + 1:])
        if task.has("delivers"):
            if after_to or (after_verb and something_after):
                return word
        elif task.needs != "object" and after_verb and not m.sense("deictic") and not handled_after:
            return word  # "guide her to the kitchen", "find him"
    return ""


# ---- a command not to do something ("do not vacuum the kitchen") ----------------------------

_CLAUSE_BREAKS = re.compile(r"\s*(?:[,;]|\bbut\b)\s*", re.I)
_JOINS = frozenset({"and", "then"})
_SPEAKER = {"me": "you", "my": "your", "us": "you", "our": "your", "myself": "yourself", "mine": "yours"}


@dataclass(frozen=True)
class Negation:
    """A command whose task verb is negated: the robot does not carry it out."""

    phrase: str  # the negating words, normalised: "do not"
    verb: str  # the task verb as read: "vacuum"
    said: str  # what not to do, in the robot's words: "vacuum the kitchen", "bring you the coke"

    def note(self) -> str:
        return f"{self.phrase!r} before {self.verb!r}: a command not to {self.verb}; it is not carried out"

    def reply(self) -> str:
        return f"All right, I will not {self.said}."


@dataclass(frozen=True)
class _Said:
    kept: str  # the text to read: the command less the clauses left out
    negation: Negation | None = None
    dropped: tuple[str, ...] = ()  # negated clauses left out beside one that names a task


def negation(text: str, lexicon: Lexicon | None = None) -> Negation | None:
    """The negation of a command not to do its task ("please do not vacuum the kitchen",
    "don't bring me the coke"), else None ("don't forget to bring the coke" is no negation)."""
    lex = lexicon or Lexicon.load()
    try:
        clean = _sanitise(text, lex.max_command_chars, [])
    except IdroError:
        return None
    return _clauses(clean, lex).negation


def _phrases(lex: Lexicon, key: str) -> tuple[tuple[str, ...], ...]:
    section = lex.data.get("negation") or {}
    if not isinstance(section, dict):
        raise IdroError("negation must map 'before_verb' and 'not_negations' to lists", where=lex.where)
    found = {tuple(normalise(str(p)).split()) for p in section.get(key) or ()}
    return tuple(sorted((p for p in found if p), key=lambda p: (-len(p), p)))


def _ends_with(words: list[str], table: tuple[tuple[str, ...], ...]) -> tuple[str, ...] | None:
    return next((p for p in table if len(p) <= len(words) and tuple(words[len(words) - len(p):]) == p), None)


def _contains(words: list[str], table: tuple[tuple[str, ...], ...]) -> tuple[str, ...] | None:
    return next((p for i in range(len(words)) for p in table if tuple(words[i:i + len(p)]) == p), None)


def _clauses(clean: str, lex: Lexicon) -> _Said:
    """Split a command into clauses (a comma, ";", "but", "and" before a negation), find the
    negated ones and decide: the command negated, some clauses left out, or read as said
    (read once per text)."""
    return read_once("clauses", clean, lex, lambda: _scan_clauses(clean, lex))


def _scan_clauses(clean: str, lex: Lexicon) -> _Said:
    negators, exceptions = _phrases(lex, "before_verb"), _phrases(lex, "not_negations")
    if not negators:
        return _Said(clean)
    clauses: list[list[str]] = []
    for chunk in _CLAUSE_BREAKS.split(clean):
        clauses.append([])
        words = normalise(chunk).split()
        for i, w in enumerate(words):
            rest = words[i + 1:]
            while rest and rest[0] in _JOINS:
                rest = rest[1:]
            if w in _JOINS and clauses[-1] and any(tuple(rest[:len(p)]) == p for p in negators):
                clauses.append([])  # "bring me a coke and don't open the door": two clauses
            elif not (w in _JOINS and not clauses[-1]):
                clauses[-1].append(w)
    clauses = [c for c in clauses if c]
    read: list[tuple[list[str], bool, Negation | None]] = []  # (words, names a task, negation)
    for words in clauses:
        fixed = _correct(words, lex, [])
        mentions = _mentions(fixed, lex)
        task = _task(mentions, lex)
        verb = _verb_of(mentions, task) if task is not None else None
        if verb is None:
            hit = _contains(words, negators)
            negated = hit is not None and _contains(words, exceptions) is None
            denied = Negation(" ".join(hit), "", "") if negated and hit else None
            read.append((words, task is not None, denied))
            continue
        before = words[:verb.pos]
        while before and (before[-1],) in lex.polite_phrases:
            before = before[:-1]
        hit = None if _ends_with(before, exceptions) else _ends_with(before, negators)
        if hit is None:
            read.append((words, True, None))
            continue
        said_verb = " ".join(_verb_stem(w, lex) or w for w in verb.text.split())  # "stop vacuuming"
        doing = [said_verb, *(_SPEAKER.get(w, w) for w in fixed[verb.pos + len(verb.text.split()):])]
        while doing and (doing[-1],) in lex.polite_phrases:
            doing = doing[:-1]
        read.append((words, True, Negation(" ".join(hit), said_verb, " ".join(doing)[:80])))
    leaving = lex.words_of("leave_words")
    if leaving and any(task and n is None and w[0] not in leaving for w, task, n in read):
        # "open the kitchen door, leave the bedroom one", "close the bedroom door, keep the
        # kitchen one open": a clause that says what to leave as it is, beside one that asks,
        # is said not to be done
        read = [(w, t, Negation(w[0], "", "") if n is None and w[0] in leaving else n) for w, t, n in read]
    if not any(n for _, _, n in read):
        return _Said(clean)
    if any(task and n is None for _, task, n in read):
        return _Said(", ".join(" ".join(w) for w, _, n in read if n is None),
                     dropped=tuple(" ".join(w) for w, _, n in read if n is not None))
    negated = next((n for _, task, n in read if task and n is not None and n.verb), None)
    return _Said(clean, negated)
