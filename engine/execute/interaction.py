"""The seam through which the engine talks with a person (app, script, or test)."""
from __future__ import annotations

from typing import Protocol

from engine.events import Question


class Interaction(Protocol):
    def ask(self, question: Question) -> str | None:
        """Block until the user answers; None means no answer will come (the run ends)."""

    def demonstrate(self, prompt: str) -> list[str] | None:
        """Block until the user gives a text demonstration: one plain-words step per item."""
