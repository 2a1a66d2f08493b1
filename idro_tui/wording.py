"""The event -> text road: how the app and `idro run` say what happens, in sentences a household
member follows. Templates that are domain knowledge (a task said back, a preference in words, what
to do after a failure) are data in rules/wording.yaml; this module fills them in."""
from __future__ import annotations

import re
from datetime import datetime
from functools import lru_cache
from typing import Any

import yaml

from engine import events
from engine.paths import rules_dir

_LONG_NUMBER = re.compile(r"(?<![\w.])(\d+)\.(\d{4,})(?![\d.])")
_OPTIONAL = re.compile(r"\[([^\]]*)\]")
_ROLE = re.compile(r"\{(\w+)\}")
_ISO = re.compile(r"\b(\d{4}-\d{2}-\d{2})[T ](\d{2}:\d{2})(?::\d{2}(?:\.\d+)?)?(?:Z|[+-]\d{2}:?\d{2})?")
_DISTANCE = re.compile(r",? ?\(?distance \d+(?:\.\d+)?\)?")


def _round(m: re.Match[str]) -> str:
    value = float(m.group(0))
    if value >= 10:
        return str(round(value))
    return f"{value:.2f}".rstrip("0").rstrip(".")


def for_people(text: str) -> str:
    """Numbers and times as a person says them: 'vision saw it 66.52000000000255 s ago' -> '67 s
    ago'; an ISO timestamp -> '19 Dec at 12:03'. Three decimals or fewer are kept (0.129)."""
    return _ISO.sub(lambda m: when(m.group(0)), _LONG_NUMBER.sub(_round, text))


def when(stamp: str, now: datetime | None = None) -> str:
    """An ISO timestamp as people say it: 'today at 12:03', 'yesterday at 09:10', '3 May at 18:00'."""
    try:
        at = datetime.fromisoformat(stamp.replace("Z", "+00:00"))
    except ValueError:
        return stamp
    now = now or datetime.now(at.tzinfo)
    days = (now.date() - at.date()).days
    year = "" if at.year == now.year else f" {at.year}"
    day = {0: "today", 1: "yesterday"}.get(days, f"{at.day} {at:%b}{year}")
    return f"{day} at {at:%H:%M}"


@lru_cache(maxsize=1)
def _data() -> dict[str, Any]:
    return yaml.safe_load((rules_dir() / "wording.yaml").read_text(encoding="utf-8"))


def fill(template: str, roles: dict[str, str]) -> str:
    """`template` with its {roles}; a [part] whose roles are not all given is left out."""
    def part(m: re.Match[str]) -> str:
        needed = _ROLE.findall(m.group(1))
        return m.group(1) if all(roles.get(r) for r in needed) else ""

    text = _OPTIONAL.sub(part, template)
    return _ROLE.sub(lambda m: roles.get(m.group(1), ""), text)


def _words(value: Any) -> str:
    return str(value or "").replace("_", " ")


def thing(obj: str, state: str) -> str:
    """'the cup', 'the can of coke', 'the can' (a state with no object), 'it'."""
    obj, state = _words(obj), _words(state)
    if not obj:
        return f"the {state}" if state else "it"
    if not state or state == obj or state in obj.split():
        return f"the {obj}"
    return f"the {state} of {obj}"


def understood(ev: events.Understood, names: dict[str, str]) -> str:
    """The command said back: 'I will bring you the cup from the kitchen.' `names`: each
    household id -> how to name them (the speaker: 'you')."""
    q = ev.query
    speaker = str(q.get("Identity", ""))
    person = str(q.get("Person") or speaker)
    task = str(q.get("TaskCategory", ""))
    roles = {"object": thing(q.get("Object", ""), q.get("State", "")),
             "person": names.get(person, _words(person) or "you"),
             "place": _words(q.get("Target")), "destination": _words(q.get("Destination")),
             "task": _words(task).lower()}
    templates = _data()["tasks"]
    text = fill(templates.get(task, templates["default"]), roles) if task else "I understood"
    return text + "." + "".join(f" ({n})" for n in ev.notes)


def retrieved(ev: events.Retrieved) -> str:
    return (f"The closest case I know is {ev.case_id} (its distance from your command: "
            f"{ev.distance:.3f}).")


def replanned(ev: events.Replanned) -> str:
    return f"Change of plan: {ev.change}, because {ev.reason}."


def stored(ev: events.Retained | events.Taught) -> str:
    """What retain did, in words; its own distance (novelty) is not a second 'distance'."""
    if isinstance(ev, events.Taught):
        return f"✎ I learned the task you taught me as the case {ev.case_id} ({len(ev.steps)} steps)."
    reason = _DISTANCE.sub("", ev.reason or "").strip(" ;,")
    if not ev.path and reason.startswith("not stored"):
        return f"The case {ev.case_id} is not retained: {reason}."
    if ev.novel and ev.path:
        return f"★ I keep this as a new case, {ev.case_id}" + (f": it {reason}." if reason else ".")
    if ev.path:
        return f"↻ I did it as the case {ev.case_id} says; I noted that it was used again."
    return "I keep nothing new from this run" + (f": {reason}." if reason else ".")


def hint(outcome: str, reason: str) -> str:
    """What the user can do after a run that did not succeed ('' when nothing helps)."""
    for entry in _data()["hints"]:
        if entry.get("outcome") not in (None, outcome):
            continue
        if "when" not in entry or re.search(entry["when"], reason, re.IGNORECASE):
            return entry["say"]
    return ""


def _sentence(text: str) -> str:
    text = text.strip()
    return text if not text or text[-1] in ".!?" else text + "."


def done(ev: events.Done) -> str:
    """How a run ended: 'Done.', 'I did not do it: ... .', with what the user can do."""
    reason = _sentence(for_people(ev.reason))
    if ev.outcome == "success":
        return f"Done: {reason}" if reason else "Done."
    lead = {"refused": "I did not do it", "aborted": "Stopped",
            "failed": "I could not do it"}.get(ev.outcome, ev.outcome)
    text = f"{lead}: {reason}" if reason else f"{lead}."
    tip = hint(ev.outcome, ev.reason)
    return f"{text} {tip}" if tip else text


def preference(key: str, value: str) -> str:
    """A preference in words: 'accept-state:coke:glass' = can -> 'you accept a can when you ask for
    a glass of coke'. An unknown kind is said as it is written."""
    kind, *parts = key.split(":")
    template = _data()["preferences"].get(kind)
    if template is None:
        return f"{_words(key)}: {_words(value)}"
    roles = {str(i): _words(p) for i, p in enumerate(parts, 1)} | {"value": _words(value)}
    return fill(template, roles)


def forgotten(user: str, keys: list[str]) -> str:
    if not keys:
        return f"I had learned nothing about {user}."
    things = f"{len(keys)} thing{'s' if len(keys) != 1 else ''}"
    return f"I forgot {things} I had learned about {user}: I will ask again next time."


def hello(name: str, location: str) -> str:
    where = f" You are in the {_words(location)}." if location else ""
    return f"Hello {name}.{where} What can I do for you?"


def moved(name: str, room: str) -> str:
    who = "You are" if name == "you" else f"{name} is"
    return f"{who} in the {_words(room)} now: I will look for {'you' if name == 'you' else 'them'} there."
