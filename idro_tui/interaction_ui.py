"""The app's `Interaction`: the engine's worker thread blocks here until the user types.

`ask()` and `demonstrate()` run on the session's worker thread; they tell the UI what is
wanted through `notify` (which must be thread-safe, e.g. `App.post_message`) and wait on a
queue the UI thread fills with `answer()` or `add_step()`/`finish_steps()`.
"""
from __future__ import annotations

import queue
import threading
from collections.abc import Callable
from dataclasses import dataclass

from engine.events import Question


@dataclass(frozen=True)
class Asked:
    """The engine waits for an answer to `question`."""

    question: Question


@dataclass(frozen=True)
class DemonstrationWanted:
    """The engine waits for a text demonstration: steps one per line, then 'done'."""

    prompt: str


Request = Asked | DemonstrationWanted

_ABORT = object()  # put on the queue to release a blocked worker with "no answer"


class AppInteraction:
    """Bridges the blocking Interaction protocol to an event-driven UI."""

    DONE_WORDS = frozenset({"done", "end", "that's all", "finished"})

    def __init__(self, notify: Callable[[Request], object]) -> None:
        self._notify = notify
        self._answers: queue.Queue[object] = queue.Queue()
        self._lock = threading.Lock()
        self._pending: Request | None = None
        self._steps: list[str] = []

    @property
    def pending(self) -> Request | None:
        """What the engine is waiting for, if anything (read from the UI thread)."""
        with self._lock:
            return self._pending

    # ---- engine side (worker thread) ----------------------------------------------------
    def ask(self, question: Question) -> str | None:
        answer = self._wait(Asked(question))
        return answer if isinstance(answer, str) else None

    def demonstrate(self, prompt: str) -> list[str] | None:
        with self._lock:
            self._steps = []
        steps = self._wait(DemonstrationWanted(prompt))
        return steps if isinstance(steps, list) else None

    def _wait(self, request: Request) -> object:
        self._drain()
        with self._lock:
            self._pending = request
        self._notify(request)
        try:
            got = self._answers.get()
        finally:
            with self._lock:
                self._pending = None
        return None if got is _ABORT else got

    def _drain(self) -> None:
        while True:
            try:
                self._answers.get_nowait()
            except queue.Empty:
                return

    # ---- UI side -------------------------------------------------------------------------
    def answer(self, text: str) -> None:
        """The user's answer to the pending question."""
        with self._lock:
            self._pending = None  # answered now, though the worker wakes a little later
        self._answers.put(text)

    def add_step(self, text: str) -> bool:
        """One line of a demonstration; returns True when it ended it ('done')."""
        if text.strip().lower().rstrip(".!") in self.DONE_WORDS:
            with self._lock:
                steps = list(self._steps)
                self._pending = None
            self._answers.put(steps)
            return True
        with self._lock:
            self._steps.append(text.strip())
        return False

    @property
    def steps(self) -> list[str]:
        with self._lock:
            return list(self._steps)

    def abort(self) -> None:
        """Release a blocked worker with no answer (the run then ends)."""
        with self._lock:
            waiting, self._pending = self._pending is not None, None
        if waiting:
            self._answers.put(_ABORT)
