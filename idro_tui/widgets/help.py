"""The help screen (F1, or ? on an empty chat line): what the panes show, how to drive the robot."""
from __future__ import annotations

from rich.table import Table
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import VerticalScroll
from textual.screen import ModalScreen
from textual.widgets import Static

INTRO = (
    "Type a command in the chat, e.g. [b]Bring me a coke[/b]. The robot retrieves the closest case "
    "from your case base (RTCD), adapts it with its cognitive models and runs it in the simulated "
    "house. When it asks a question (highlighted), what you type next answers it.\n\n"
    "[b]Teach a task[/b]: [cyan]teach: water the plant[/cyan], then one step per line "
    "([cyan]find the watering can[/cyan], [cyan]grasp it[/cyan], ...) and [cyan]done[/cyan]. "
    "The robot shows the tree it understood, asks you to confirm, runs it and stores the taught "
    "case (✎ in the case browser). Escape cancels a demonstration.\n\n"
    "[b]Context[/b] (the bar at the top, [cyan]F2[/cyan]): who is speaking, where they are, the "
    "time ([cyan]HH:MM[/cyan], empty: the clock) and the noise; they are the query's features. "
    "Switching the user moves the location to where the house has them.\n\n"
    "[b]The house keeps its state between commands[/b]: a can handed over is gone, a door opened "
    "stays open. The World pane ([cyan]F3[/cyan]) shows it; [cyan]ctrl+w[/cyan] resets it.\n\n"
    "[b]A narrow terminal[/b] (under 110×32) shows one pane at a time as tabs: "
    "[cyan]F6[/cyan] / [cyan]shift+F6[/cyan] or a click switches them; a question brings the chat back."
)
PANES = (
    ("Cases", "your RTCD: case → sub-tasks → atomic actions (↩ 2.1 ×2: a recovery route); "
              "● in use, ★ new, ✎ taught; the problems of bad case files"),
    ("Chat", "your commands and answers, the robot's replies and questions"),
    ("Trace", "each atomic action as it runs: ⟳ running, ✓ done, ✗ failed, ↻ retry, "
              "↩ a recovery route taken, ⚙ an adaptation (model·rule)"),
    ("Snapshot", "the latest frame of the simulation: the house from above, or the robot's view "
                 "(its head camera, what its vision sees); F4 switches, the title says which"),
    ("World", "the house now: where the robot and the people are, what it holds, the objects per "
              "room, the doors, what was given or thrown away"),
    ("Retrieval", "Fig. 4: per feature its weight, the query's and the case's value, the contribution"),
)
KEYS = (
    ("Escape / ctrl+s", "stop the run (the robot stops, puts down what it holds, stows its arm); "
                        "cancel a demonstration"),
    ("F2", "the context bar: user, then Tab to location, time, noise; a choice made, or Enter "
           "or Escape in the time, brings you back to the chat"),
    ("F3", "the world pane"),
    ("F4", "switch the snapshot pane: overview / robot's view"),
    ("F5", "what the robot knows about the user speaking: learned preferences and where each "
           "came from; d forgets the selected one, A all"),
    ("ctrl+w", "reset the world (whatever has the focus)"),
    ("ctrl+p", "command palette: show case, replay last run, switch user, context, reset the "
               "world, take snapshot, switch camera, what I know about you, stop the run"),
    ("ctrl+t", "take a snapshot"),
    ("ctrl+r", "replay the last run in the trace"),
    ("ctrl+f", "filter the cases"),
    ("ctrl+l", "back to the chat (typing anywhere else goes there too)"),
    ("F6 / shift+F6", "next / previous pane (narrow terminals)"),
    ("Up / Down", "earlier commands in the chat input"),
    ("F1 / ?", "this help (? on an empty chat line or outside a text field; Escape closes it)"),
    ("ctrl+q", "quit"),
)


def _table(title: str, rows: tuple[tuple[str, str], ...]) -> Table:
    table = Table(title=title, title_justify="left", title_style="bold", expand=True,
                  show_header=False, box=None, padding=(0, 1))
    table.add_column(style="bold cyan", no_wrap=True)
    table.add_column(ratio=1)
    for a, b in rows:
        table.add_row(a, b)
    return table


class HelpScreen(ModalScreen[None]):
    BINDINGS = [Binding("escape,f1,q,question_mark", "dismiss", "Close help")]

    def compose(self) -> ComposeResult:
        with VerticalScroll(id="help-box"):
            yield Static("[b]IDRO — help[/b]\n\n" + INTRO + "\n")
            yield Static(_table("Panes", PANES))
            yield Static("")
            yield Static(_table("Keys", KEYS))
