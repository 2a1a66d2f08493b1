"""The command palette's IDRO entries (Ctrl+P): show case, replay, switch user, reset, snapshot,
camera, learned preferences, stop. They are the main screen's, opened from it (Screen.COMMANDS)."""
from __future__ import annotations

from collections.abc import Callable, Iterable
from functools import partial
from typing import Protocol, cast

from textual.command import DiscoveryHit, Hit, Hits, Provider

Command = tuple[str, Callable[[], object], str]  # name, callback, help
# Entries there is one of per case or per user: found by typing, not listed before.
_SEARCH_ONLY = ("Show case", "Switch user")


class PaletteHost(Protocol):
    """What the palette drives: the main screen's actions (no import of the screen itself)."""

    def action_replay(self) -> None: ...
    def action_reset_world(self) -> None: ...
    def action_load_world_file(self) -> None: ...
    def action_focus_context(self) -> None: ...
    def action_show_world(self) -> None: ...
    def action_snapshot(self) -> None: ...
    def action_switch_camera(self) -> None: ...
    def action_show_preferences(self) -> None: ...
    def action_stop(self) -> None: ...
    def action_help(self) -> None: ...
    def show_case(self, case_id: str) -> None: ...
    def switch_user(self, user: str) -> None: ...
    def case_ids(self) -> Iterable[str]: ...
    def user_ids(self) -> Iterable[str]: ...


class IdroCommands(Provider):
    def _commands(self) -> list[Command]:
        host = cast(PaletteHost, self.screen)
        out: list[Command] = [
            ("Replay last run", host.action_replay, "show the last run's events again in the trace"),
            ("Reset the world", host.action_reset_world, "put the house back as the world file says"),
            ("Load a world file", host.action_load_world_file,
             "run in another house: a world file's path (docs/houses.md) or a shipped name"),
            ("Context: user, location, time, noise", host.action_focus_context,
             "F2: change who speaks, where, when, how noisy"),
            ("Show the world", host.action_show_world, "F3: who is where, what is held, the doors"),
            ("Take snapshot", host.action_snapshot, "render the simulation now"),
            ("Switch camera: overview / robot's view", host.action_switch_camera,
             "F4: the snapshot pane shows the house from above or what the robot's head camera sees"),
            ("What I know about you: learned preferences", host.action_show_preferences,
             "F5: the speaker's preferences, where each came from; forget one or all"),
            ("Stop the run", host.action_stop, "cancel; the robot stops, puts down, stows its arm"),
            ("Help", host.action_help, "what the panes show, the keys"),
        ]
        for cid in host.case_ids():
            out.append((f"Show case {cid}", partial(host.show_case, cid), "open it in the case browser"))
        for uid in host.user_ids():
            out.append((f"Switch user to {uid}", partial(host.switch_user, uid), "the user speaking now"))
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
