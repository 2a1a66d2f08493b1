"""`idro`: the Textual app. The App holds the settings, the command palette and the screens;
the working UI (the panes, the session they show, the input mode) is `MainScreen`
(idro_tui/main_screen/), as posting splits `Posting(App)` from its `MainScreen`.
"""
from __future__ import annotations

import argparse
import time
from collections.abc import Callable
from pathlib import Path

from textual import on
from textual.app import App
from textual.binding import Binding

from engine.paths import is_world_path
from idro_tui.main_screen import MainScreen, SessionFactory
from idro_tui.widgets.help import HelpScreen
from idro_tui.widgets.preferences import PreferencesScreen


def wall_clock() -> str:
    return time.strftime("%H:%M")


class IdroApp(App[int]):
    CSS_PATH = "app.tcss"
    TITLE = "IDRO"
    SUB_TITLE = "home-service robot · case-based task planning"
    BINDINGS = [
        Binding("f1", "help", "Help"),
        Binding("question_mark", "help", "Help", show=False),  # outside a text field
        Binding("ctrl+q", "quit", "Quit"),
    ]

    def __init__(self, *, cases_dir: Path | None = None, user: str = "father",
                 world: str = "default", location: str = "bedroom", noise: str = "calm",
                 clock: Callable[[], str] = wall_clock,
                 session_factory: SessionFactory | None = None) -> None:
        super().__init__()
        self.main = MainScreen(cases_dir=cases_dir, user=user, world=world, location=location,
                               noise=noise, clock=clock, session_factory=session_factory)

    def get_default_screen(self) -> MainScreen:
        return self.main

    def action_help(self) -> None:
        if isinstance(self.screen, HelpScreen):
            self.screen.dismiss()
        else:
            self.push_screen(HelpScreen())

    @on(PreferencesScreen.Forget)
    def _forget(self, msg: PreferencesScreen.Forget) -> None:
        self.main.forget(msg.user, msg.key)

    def on_unmount(self) -> None:
        self.main.release()


def check_start_options(user: str, world: str) -> None:
    """An unknown user or world raises IdroError (one line, exit 2) before the UI starts."""
    from engine.reuse.users import UserStore

    UserStore().get(user)
    if world != "default":  # the default is shipped; another is read (this imports MuJoCo)
        from sim.worldcheck import load_checked

        load_checked(world)


def run_app(args: argparse.Namespace) -> int:
    """Run the app; called by idro_tui.cli with args.cases, args.user and args.world."""
    user, world = args.user or "father", args.world or "default"
    if is_world_path(world):  # a world file: the app's reset reads it again, from anywhere
        world = str(Path(world).expanduser().resolve())
    check_start_options(user, world)
    app = IdroApp(cases_dir=Path(args.cases) if args.cases else None, user=user, world=world)
    app.run()
    return app.return_code or 0
