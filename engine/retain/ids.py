"""Readable, stable case ids: a retained case is named for its roles through its task's
`id_template` (rules/lexicon.yaml), a taught one for the words of its task.

A template is words and `{role}` slots (object, state, person, place, destination); a part in
brackets is left out when a slot in it is empty: "bring [{state} of] {object} [to {person}]"
names bring-can-of-coke-to-son and bring-cup-to-grandmother. A role already said is not said
again (watering_can, state can: bring-watering-can-to-grandmother), and no word comes twice in
a row. When the id is taken, a short suffix says what the new case does differently from the
case holding it (-for-grandmother, -at-night, -from-kitchen, -with-open-door); a counter only
when nothing that differs can be said. rules/retain.yaml holds the suffixes' words.
"""
from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Mapping
from functools import cache
from pathlib import Path
from typing import Any

from engine.errors import IdroError
from engine.paths import rules_dir
from engine.reuse.roles import SPEAKER, case_roles
from engine.rtdl.model import Case
from engine.target import Target
from engine.yamlfile import safe_load_file

_SLOT = re.compile(r"\{(\w+)\}")
_GROUP = re.compile(r"\[([^\[\]]*)\]")
ROLES = ("object", "state", "person", "place", "destination")
MAX_WORDS = 8  # an id is a name, not a description
DOOR_STATES = ("open", "closed")  # a door's state is the task itself (open-kitchen-door)


@cache
def retain_rules(path: Path | None = None) -> dict[str, Any]:
    """rules/retain.yaml: the near-copy distance and the words of the collision suffixes."""
    path = path or rules_dir() / "retain.yaml"
    try:
        data = safe_load_file(path, kind="retain")
        return {"near_copy": float(data["near_copy"]), "periods": dict(data["periods"]),
                "suffixes": dict(data["suffixes"])}
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise IdroError(f"cannot read the retain rules ({exc}); compare with the shipped rules/retain.yaml",
                        where=str(path)) from None


def templates(lexicon_data: Mapping[str, Any]) -> dict[str, str]:
    """Task category -> its id template, from the lexicon's `tasks` entries."""
    tasks = lexicon_data.get("tasks") or {}
    return {str(name): str(spec["id_template"]) for name, spec in tasks.items()
            if isinstance(spec, Mapping) and spec.get("id_template")}


def stop_words(lexicon_data: Mapping[str, Any]) -> tuple[tuple[str, ...], ...]:
    """Phrases an id never holds, longest first: the lexicon's politeness ("could you"),
    fillers and prepositions ("by", "out of")."""
    phrases: set[tuple[str, ...]] = {("to",), ("how",)}
    for section in ("polite", "fillers"):
        phrases.update(tuple(_words(str(p))) for p in lexicon_data.get(section) or ())
    for group in (lexicon_data.get("prepositions") or {}).values():
        phrases.update(tuple(_words(str(p))) for p in group or ())
    return tuple(sorted((p for p in phrases if p), key=lambda p: (-len(p), p)))


def _without(words: list[str], phrases: Iterable[tuple[str, ...]]) -> list[str]:
    """`words` with every occurrence of the phrases taken out, the longest phrase first."""
    out = list(words)
    for phrase in phrases:
        n, i = len(phrase), 0
        while i + n <= len(out):
            if tuple(out[i:i + n]) == phrase:
                del out[i:i + n]
            else:
                i += 1
    return out


def _words(text: str) -> list[str]:
    return "".join(c if c.isalnum() else " " for c in text.lower()).split()


def role_values(case: Case, speaker: str, household: Iterable[str]) -> dict[str, str]:
    """The case's roles as an id says them: the speaker by name, a door by its room, a state
    that the object's name already holds (or a door's open/closed) left out."""
    household = tuple(household)
    roles = case_roles(case, household)
    if roles["person"] == SPEAKER:
        roles["person"] = speaker
    people = set(household) | {speaker}
    obj = roles["object"] if roles["object"] != "door" else ""
    state = roles["state"]
    if state in DOOR_STATES or obj in people or (state and set(_words(state)) <= set(_words(obj))):
        state = ""  # a door's open/closed is the task; a person has no state; watering can, can
    roles |= {"object": obj, "state": state,
              "place": Target.parse(roles["place"]).name,
              "destination": Target.parse(roles["destination"]).name}
    return roles


def render(template: str, roles: Mapping[str, str]) -> str:
    """The template with the roles in; an optional part whose slot is empty, or says a value
    an earlier slot said, is dropped (put-book-away-on-shelf, not ...-on-shelf-in-shelf)."""
    said: set[str] = set()
    seen: dict[str, str] = {}
    for m in _SLOT.finditer(template):  # in the template's order: the first slot keeps a value
        value = roles.get(m.group(1), "")
        seen[m.group(1)] = "" if value in said else value
        said.add(value)
    roles = {**roles, **seen}

    def fill(text: str) -> str:
        return _SLOT.sub(lambda m: roles.get(m.group(1), "").replace("_", " "), text)

    def group(m: re.Match[str]) -> str:
        slots = _SLOT.findall(m.group(1))
        return fill(m.group(1)) if all(roles.get(s) for s in slots) else " "

    return slug(fill(_GROUP.sub(group, template)).split())


def slug(words: Iterable[str], stop: Iterable[tuple[str, ...]] = ()) -> str:
    """Words as an id: lower case, hyphens, stop phrases out, no word twice in a row."""
    out: list[str] = []
    for w in _without([x for word in words for x in _words(word)], stop):
        if not out or out[-1] != w:
            out.append(w)
    return "-".join(out[:MAX_WORDS])


def readable_id(case: Case, speaker: str, household: Iterable[str], lexicon_data: Mapping[str, object],
                verbs: Mapping[str, str] | None = None) -> str:
    """The id a case's roles give it (before any collision suffix)."""
    template = templates(lexicon_data).get(case.task_category)
    if template is None and case.task_category in (verbs or {}):
        template = f"{(verbs or {})[case.task_category]} [{{state}} of] {{object}} [in {{place}}]"
    if template is None:  # a taught task (or derived from one): the words of its task
        return taught_id(case.description or case.task_category, lexicon_data)
    return render(template, role_values(case, speaker, household)) or case.task_category.lower()


def taught_id(task_text: str, lexicon_data: Mapping[str, object]) -> str:
    """A taught task's id from its words, without politeness or fillers: "please water the
    plant by the window" -> water-plant-window."""
    return slug([task_text], stop_words(lexicon_data)) or "taught-task"


# ---- collisions ------------------------------------------------------------------------------


def period(hhmm: str) -> str:
    """The part of the day a time falls in (rules/retain.yaml `periods`): night, morning ..."""
    try:
        h, m = (int(x) for x in hhmm.split(":")[:2])
    except ValueError:
        return ""
    minute = h * 60 + m
    for name, (start, end) in retain_rules()["periods"].items():
        a, b = (int(x[:2]) * 60 + int(x[3:5]) for x in (start, end))
        if (a <= minute < b) if a < b else (minute >= a or minute < b):
            return str(name)
    return ""


def differences(new: Case, old: Case, speaker: str, household: Iterable[str]) -> list[str]:
    """Short suffixes, each saying one way `new` differs from `old`, the most telling first."""
    words = retain_rules()["suffixes"]
    household = tuple(household)
    a, b = role_values(new, speaker, household), case_roles(old, household)
    out: list[str] = []

    def say(kind: str, value: str) -> None:
        if value:
            out.append(slug([str(words[kind]).format(value=value.replace("_", " "))]))

    if a["person"] != (speaker if b["person"] == SPEAKER else b["person"]):
        say("person", a["person"])
    for role in ("destination", "place", "state"):
        if a[role] and a[role] != Target.parse(b[role]).name:
            say(role, a[role])
    if grasp_of(new) and grasp_of(old) and grasp_of(new) != grasp_of(old):
        say("grasp", grasp_of(new))
    added = [st.name for st in new.subtasks if st.name not in {s.name for s in old.subtasks}]
    removed = [st.name for st in old.subtasks if st.name not in {s.name for s in new.subtasks}]
    if added:
        say("added", added[0].replace("_", " ").lower())
    elif removed:
        say("removed", removed[0].replace("_", " ").lower())
    if new.feature("Identity") != old.feature("Identity"):
        say("identity", new.feature("Identity") or "")
    if period(new.feature("Time") or "") != period(old.feature("Time") or ""):
        say("time", period(new.feature("Time") or ""))
    if new.feature("Location") != old.feature("Location"):
        say("location", new.feature("Location") or "")
    if new.feature("Noise") != old.feature("Noise"):
        say("noise", new.feature("Noise") or "")
    return list(dict.fromkeys(s for s in out if s))


def grasp_of(case: Case) -> str:
    """The grasp a case's plan takes: cylinder, box ... ("" when it leaves the grasp open)."""
    for st in case.subtasks:
        for a in st.actions:
            if a.name.startswith("Grasp") and len(a.name) > len("Grasp"):
                return a.name.removeprefix("Grasp").lower()
    return ""


def unique_id(case: Case, base: str, taken: Callable[[str], bool], holder: Callable[[str], Case | None],
              speaker: str, household: Iterable[str]) -> str:
    """`base` when free; else base with a suffix saying what differs from the case that holds
    it (one, then two); a counter only when every such name is taken too."""
    if not taken(base):
        return base
    old = holder(base)
    said = differences(case, old, speaker, household) if old is not None else []
    for suffix in said:
        if not taken(f"{base}-{suffix}"):
            return f"{base}-{suffix}"
    for i, first in enumerate(said):
        for second in said[i + 1:]:
            if not taken(f"{base}-{first}-{second}"):
                return f"{base}-{first}-{second}"
    n = 2
    while taken(f"{base}-{n}"):
        n += 1
    return f"{base}-{n}"
