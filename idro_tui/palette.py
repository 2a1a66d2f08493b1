"""The command palette's IDRO entries (Ctrl+P): show case, replay, switch user, reset, snapshot,
camera, learned preferences, stop."""
from __future__ import annotations

from collections.abc import Callable
from functools import partial
from typing import TYPE_CHECKING, cast

from textual.command import DiscoveryHit, Hit, Hits, Provider

if TYPE_CHECKING:
    from idro_tui.app import IdroApp

Command = tuple[str, Callable[[], object], str]  # name, callback, help
# Entries there is one of per case or per user: found by typing, not listed before.
_SEARCH_ONLY = ("Show case", "Switch user")


class IdroCommands(Provider):
    def _commands(self) -> list[Command]:
        app = cast("IdroApp", self.app)
        out: list[Command] = [
            ("Replay last run", app.action_replay, "show the last run's events again in the trace"),
            ("Reset the world", app.action_reset_world, "put the house back as the world file says"),
            ("Load a world file", app.action_load_world_file,
             "run in another house: a world file's path (docs/houses.md) or a shipped name"),
            ("Context: user, location, time, noise", app.action_focus_context,
             "F2: change who speaks, where, when, how noisy"),
            ("Show the world", app.action_show_world, "F3: who is where, what is held, the doors"),
            ("Take snapshot", app.action_snapshot, "render the simulation now"),
            ("Switch camera: overview / robot's view", app.action_switch_camera,
             "F4: the snapshot pane shows the house from above or what the robot's head camera sees"),
            ("What I know about you: learned preferences", app.action_show_preferences,
             "F5: the speaker's preferences, where each came from; forget one or all"),
            ("Stop the run", app.action_stop, "cancel; the robot stops, puts down, stows its arm"),
            ("Help", app.action_help, "what the panes show, the keys"),
        ]
        for cid in app.case_ids():
            out.append((f"Show case {cid}", partial(app.show_case, cid), "open it in the case browser"))
        for uid in app.user_ids():
            out.append((f"Switch user to {uid}", partial(app.switch_user, uid), "the user speaking now"))
        return out

    async def discover(self) -> Hits:
        for name, callback, help_text in self._commands():
            if not name.startswith(_SEARCH_ONLY):
                yield DiscoveryHit(name, callback, help=help_text)

    async def search(self, query: str) -> Hits:
        matcher = self.matcher(query)
        for name, callback, help_text in self._commands():
            if (score := matcher.match(name)) > 0:
                yield Hit(score, matcher.highlight(name), callback, help=help_text)
