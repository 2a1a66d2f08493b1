"""The seam through which the engine talks with a person (app, script, or test)."""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from typing import Protocol, TypeVar

from engine.events import Event, Question, Said

T = TypeVar("T")


class Interaction(Protocol):
    def ask(self, question: Question) -> str | None:
        """Block until the user answers; None means no answer will come (the run ends)."""

    def demonstrate(self, prompt: str) -> list[str] | None:
        """Block until the user gives a text demonstration: one plain-words step per item."""


ASK_AGAIN = "Sorry, I did not understand. "


def ask_until_clear(interaction: Interaction, emit: Callable[[Event], None], question: Question,
                    read: Callable[[str], T | None], tries: int,
                    user: str = "user") -> tuple[str, T | None] | None:
    """Put `question` to the user and read the answer with `read`; while it reads nothing
    (None: "not sure", "what?"), ask again ("Sorry, I did not understand. ..."), `tries` times
    in all. Emits each question and what the user said. Returns (the last answer, its reading,
    None when none was clear), or None when no answer came (the conversation ends)."""
    answer = ""
    for attempt in range(1, tries + 1):
        q = question if attempt == 1 else replace(
            question, id=f"{question.id}#{attempt}", text=ASK_AGAIN + question.text)
        emit(q)
        said = interaction.ask(q)
        if said is None:
            return None
        answer = said
        emit(Said(answer, user=user))
        value = read(answer)
        if value is not None:
            return answer, value
    return answer, None
