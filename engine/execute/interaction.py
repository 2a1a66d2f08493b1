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


class Conversation:
    """The one road of a question: the Robot Task Manager, the session's clarifications and
    teaching all ask through it. It emits the question once, takes the answer from the
    Interaction, and records who said it (the speaker of the command, not "user")."""

    def __init__(self, interaction: Interaction, emit: Callable[[Event], None],
                 speaker: Callable[[], str]) -> None:
        self.interaction = interaction
        self.emit = emit
        self.speaker = speaker

    def ask(self, question: Question) -> str | None:
        """One question, one answer (None: no answer will come)."""
        self.emit(question)
        said = self.interaction.ask(question)
        if said is not None:
            self.emit(Said(said, user=self.speaker()))
        return said

    def ask_until_clear(self, question: Question, read: Callable[[str], T | None],
                        tries: int) -> tuple[str, T | None] | None:
        """Put `question` and read the answer with `read`; while it reads nothing (None: "not
        sure", "what?"), ask again ("Sorry, I did not understand. ..."), `tries` times in all.
        Returns (the last answer, its reading, None when none was clear), or None when no
        answer came (the conversation ends)."""
        answer = ""
        for attempt in range(1, tries + 1):
            q = question if attempt == 1 else replace(
                question, id=f"{question.id}#{attempt}", text=ASK_AGAIN + question.text)
            said = self.ask(q)
            if said is None:
                return None
            answer = said
            value = read(answer)
            if value is not None:
                return answer, value
        return answer, None

    def demonstrate(self, prompt: str) -> list[str] | None:
        return self.interaction.demonstrate(prompt)
