"""What typing into the chat does now: the main screen's one input mode, and how each is shown."""
from __future__ import annotations

from dataclasses import dataclass
from enum import StrEnum


class InputMode(StrEnum):
    STARTING = "starting"  # the engine and the sim are being built: a command waits for them
    COMMAND = "command"  # ready: the text is a command
    RUNNING = "running"  # a command, a reset or a snapshot runs: text is refused with a note
    ANSWER = "answer"  # the robot asked: the text answers it
    TEACH = "teach"  # a demonstration: the text is one step, 'done' ends it
    STOP_TEACHING = "stop-teaching"  # a step read like a command: yes stops teaching, no keeps it
    FAILED = "failed"  # the engine did not start


@dataclass(frozen=True)
class ModeLook:
    placeholder: str  # the chat input's, "{options}" / "{step}" filled in
    status: str  # the context bar's sign
    kind: str  # its colour class: ready | busy | waiting | error
    waiting: bool  # the robot waits for the user: the input is highlighted
    short: str = ""  # the placeholder where the whole one does not fit (the chat at 120 columns)


COMMAND_HINT = "Tell IDRO what to do, e.g. Bring me a coke"
LOOKS = {
    InputMode.STARTING: ModeLook(COMMAND_HINT, "starting…", "busy", False, "Tell IDRO what to do"),
    InputMode.COMMAND: ModeLook(COMMAND_HINT, "● ready", "ready", False, "Tell IDRO what to do"),
    InputMode.RUNNING: ModeLook("Busy: wait, or Escape stops the robot", "⟳ running", "busy", False,
                                "Busy: Escape stops it"),
    InputMode.ANSWER: ModeLook("Your answer{options}", "? your answer", "waiting", True),
    InputMode.TEACH: ModeLook("step {step} in plain words, or done (Escape cancels)", "✎ teaching",
                              "waiting", True, "step {step}, or done"),
    InputMode.STOP_TEACHING: ModeLook("yes: stop teaching and do it · no: it is a step",
                                      "? stop teaching", "waiting", True, "yes: do it · no: a step"),
    InputMode.FAILED: ModeLook("The engine did not start: ctrl+q quits", "✗ engine failed", "error",
                               False, "ctrl+q quits"),
}
BUSY = frozenset({InputMode.RUNNING, InputMode.ANSWER, InputMode.TEACH, InputMode.STOP_TEACHING})
