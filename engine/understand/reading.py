"""A command's text read once, into one frozen value: what the session runs, in order.

    read_command("Get the book and then close the bedroom door", lexicon)
      -> Reading(steps=(Step("Get the book"), Step("close the bedroom door")))
    read_command("bring me a coke and a cup", lexicon)
      -> Reading(steps=(Step("bring me a coke", note="Two things: ..."), Step("bring me a cup")))
    read_command("don't vacuum the kitchen", lexicon)
      -> Reading(steps=(Step("don't vacuum the kitchen", negation=Negation(...)),))

The clauses (split_commands), the things joined by "and" (conjunction) and a negated task
(negation) are views of the same lexical passes over the text (engine/understand/command.py
keeps each pass per text and lexicon), taken here once and handed on: the session never reads
the text again, and each step's Query comes from `understand` over the same passes. The lexicon
is the house's (engine/understand/house.py), so splitting and understanding read the same words.
"""
from __future__ import annotations

from dataclasses import dataclass

from engine.understand.command import Negation, conjunction, corrected, negation, spelt_out, split_commands
from engine.understand.lexicon import Lexicon

TEACH_PREFIX = "teach:"


@dataclass(frozen=True)
class Step:
    """One command to run: its text, what to say before it, and whether it is a command not to."""
    text: str
    note: str = ""  # said before it runs: "Two things: I will bring the coke first, then the cup."
    negation: Negation | None = None  # "do not vacuum the kitchen": nothing is done, as asked


@dataclass(frozen=True)
class Reading:
    text: str
    steps: tuple[Step, ...]
    parts: tuple[str, ...] = ()  # the commands said, before things joined by "and" are split
    doors: tuple[tuple[str, str], ...] = ()  # (door, the state the task acts on) of "close both doors"
    teach: str | None = None  # "teach: water the plant" -> "water the plant" ("" when none named)
    correction: str = ""  # how a correction said after the request changed it ("" none)

    @property
    def several(self) -> bool:
        return len(self.parts) > 1


def read_command(text: str, lexicon: Lexicon) -> Reading:
    """Read `text` once under `lexicon` (the house's): its steps, in the order said."""
    stripped = text.strip()
    if stripped.lower().startswith(TEACH_PREFIX):
        task = stripped[len(TEACH_PREFIX):].strip()
        return Reading(text, (Step(stripped),), (stripped,), teach=task)
    said, correction = corrected(spelt_out(text, lexicon), lexicon)  # "bring me the cup, no wait, the water"
    parts = tuple(split_commands(said, lexicon) or [said])
    steps: list[Step] = []
    doors: list[tuple[str, str]] = []
    for part in parts:
        things = conjunction(part, lexicon)
        if things is None:
            steps.append(Step(part, negation=negation(part.strip(), lexicon)))
            continue
        steps += [Step(p, things.note() if j == 0 else "") for j, p in enumerate(things.parts)]
        doors += [(d, things.door_state) for d in things.doors]
    return Reading(text, tuple(steps), parts, tuple(doors), correction=correction)
