"""What typing into the chat does, by the input mode: a command, an answer to the robot's
question, a step of a demonstration, or whether a step that reads like a command stops teaching.
"""

from __future__ import annotations

from textual import on

from engine import events
from engine.decisions import Ask
from engine.understand.answers import interpret
from idro_tui.interaction_ui import AppInteraction, Asked, DemonstrationWanted
from idro_tui.main_screen.base import ScreenPart
from idro_tui.messages import InteractionRequest
from idro_tui.modes import BUSY, InputMode
from idro_tui.widgets.chat import ChatPane


class Conversation(ScreenPart):
    """The chat's side of the one conversation (`AppInteraction` holds what the engine waits for);
    calls `_start` (runs) for a command and `_to_chat` (layout)."""

    @on(ChatPane.Submitted)
    def _submitted(self, msg: ChatPane.Submitted) -> None:
        self.submit(msg.text)

    def submit(self, text: str) -> None:
        """What typing `text` into the chat does now: the mode says."""
        mode = self.mode
        if mode is InputMode.STOP_TEACHING:
            self._echo("answer", text)
            self._stop_teaching_answer(self._command_in_teach or "", text)
        elif mode is InputMode.TEACH:
            self._echo("answer", text)
            self._step(text)
        elif mode is InputMode.ANSWER and isinstance(self.interaction.pending, Asked):
            self._echo("answer", text)
            self._open_question = None
            self.interaction.answer(text)
            self.mode = InputMode.RUNNING
        elif mode in BUSY:
            self.chat.add("note", "I am busy with the current task: wait, or press Escape to stop it.")
        elif mode is InputMode.FAILED:
            self._echo("user", text)
            self.chat.add("error", "The engine did not start (see above): fix that and start "
                                   "idro again; ctrl+q quits.")
        elif self.session is None:
            self._echo("user", text)
            self._queued.append(text)
            self.chat.add("note", "I am still starting the engine and the simulation; I will do it then.")
        else:
            self._echo("user", text)
            self._start(self.session, text)

    def _step(self, text: str) -> None:
        """One line of a demonstration, unless it reads like a new command (then: ask)."""
        if self._reads_like_a_command(text):
            self._command_in_teach = text
            self.chat.add("question", f"{text!r} reads like a new command, not a step. Stop "
                                      "teaching and do it instead?  [yes / no]")
            self.mode = InputMode.STOP_TEACHING
            return
        if self.interaction.add_step(text):
            self.chat.add("note", f"{len(self.interaction.steps)} steps taken; mapping them…")
            self.mode = InputMode.RUNNING
        else:
            self.mode = InputMode.TEACH

    def _reads_like_a_command(self, text: str) -> bool:
        if self._steps is None or self.session is None or text.strip().lower() in AppInteraction.DONE_WORDS:
            return False
        from engine.retain.teach import TEACH_PREFIX, reads_like_a_command

        if text.strip().lower().startswith(TEACH_PREFIX):
            return True
        return reads_like_a_command(text, self.interaction.steps, self._steps,
                                    self.session.lexicon, self.context)

    def _stop_teaching_answer(self, command: str, text: str) -> None:
        """yes: the demonstration is cancelled and `command` runs next; no: it is a step."""
        reading = interpret(text, Ask("interaction", "", "stop-teaching", text, "yes-no"))
        if reading.polarity is None:
            self.chat.add("question", "yes (stop teaching and do it) or no (it is a step)?")
            return
        self._command_in_teach = None
        if reading.polarity == "yes":
            self._after_run = command
            n = len(self.interaction.steps)
            self.chat.add("note", f"teaching stopped: the {n} step{'s' if n != 1 else ''} typed "
                                  f"{'are' if n != 1 else 'is'} dropped; then {command!r}")
            self.mode = InputMode.RUNNING
            self.interaction.abort()
        else:
            self.interaction.add_step(command)
            self.chat.add("note", f"kept as step {len(self.interaction.steps)}")
            self.mode = InputMode.TEACH

    def _echo(self, kind: str, text: str) -> None:
        self._echoed.append(text)
        self.chat.add(kind, text)

    @on(InteractionRequest)
    def _request(self, msg: InteractionRequest) -> None:
        req = msg.request
        if self.interaction.pending != req:
            return  # answered or aborted meanwhile
        if isinstance(req, Asked):
            self._show_question(req.question)
            self.mode = InputMode.ANSWER
        elif isinstance(req, DemonstrationWanted):
            if req.prompt not in self.chat.texts("question")[-1:]:
                self.chat.add("question", req.prompt)
            self.chat.add("note", "type the steps one per line; 'done' ends the demonstration, "
                                  "Escape cancels it")
            self.mode = InputMode.TEACH
        self._to_chat()

    def _show_question(self, q: events.Question) -> None:
        if self._open_question == (q.id, q.text):
            return  # the Question event and the Interaction's request: shown once
        self._open_question = (q.id, q.text)
        opts = f"  [{' / '.join(q.options)}]" if q.options else ""
        self.chat.add("question", q.text + opts)
        self._to_chat()  # a question is answered in the chat: the chat is on screen
