"""The help screen (F1 or ?): what the panes show and how to drive the robot."""
from __future__ import annotations

from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import VerticalScroll
from textual.screen import ModalScreen
from textual.widgets import Markdown

HELP = """\
# IDRO — help

Type a command in the chat, e.g. **Bring me a coke**. The robot retrieves the closest case
from your case base (RTCD), adapts it with its cognitive models and runs it in the simulated
house. When it asks a question (highlighted), what you type next answers it.

**Teach a task**: `teach: water the plant`, then one step per line (`go to the kitchen`,
`grasp the watering can`, ...) and `done`. The robot shows the tree it understood, asks you to
confirm, runs it and stores the taught case (✎ in the case browser).

| pane | shows |
|---|---|
| Cases | your RTCD: case → sub-tasks → atomic actions (`↩ 2.1 ×2`: recovery route) |
| | ▶ in use, ★ new, ✎ taught; the problems of bad case files |
| Chat | your commands and answers, the robot's replies and questions |
| Trace | each atomic action as it runs: ⟳ running, ✓ done, ✗ failed, ↻ retry |
| | ↩ a recovery route taken, ⚙ an adaptation (model·rule) |
| Snapshot | the latest camera frame of the simulation |
| Retrieval | Fig. 4: per feature its weight, the query's and the case's value, the contribution |

| key | does |
|---|---|
| Escape / ctrl+s | stop the run (the robot stops, puts down what it holds, stows its arm) |
| ctrl+p | command palette: show case, replay last run, switch user, reset the world, take snapshot, stop |
| ctrl+t | take a snapshot |
| ctrl+r | replay the last run in the trace |
| Up / Down | earlier commands in the chat input |
| F1 / ? | this help |
| ctrl+q | quit |
"""


class HelpScreen(ModalScreen[None]):
    BINDINGS = [Binding("escape,f1,q,question_mark", "dismiss", "Close help")]

    def compose(self) -> ComposeResult:
        with VerticalScroll(id="help-box"):
            yield Markdown(HELP)
