"""Every key reaches the chat when no other input wants it (issue 28 item 3), typed as real keys."""
from __future__ import annotations

import os

os.environ["IDRO_IMAGE"] = "halfcell"  # pinned: terminal probing under pytest picks text

from pathlib import Path  # noqa: E402

import pytest  # noqa: E402
from textual import events  # noqa: E402
from textual.widgets import Input, Select, Tabs  # noqa: E402

from idro_tui.app import IdroApp  # noqa: E402
from idro_tui.modes import InputMode  # noqa: E402
from tests.appsteps import started, until  # noqa: E402

pytestmark = pytest.mark.sim


def keys(text: str) -> list[str]:
    return [{" ": "space", ":": "colon"}.get(c, c) for c in text]


async def typed_in_chat(pilot, text: str) -> str:
    """Type `text` as one burst of keys wherever the focus is, as a terminal delivers a fast
    typist's (or a paste-like driver's) keys: all before the app handles the first. What the
    chat's input then holds (cleared)."""
    main = pilot.app.main
    for key, char in zip(keys(text), text, strict=True):
        pilot.app.post_message(events.Key(key, char))
    await pilot.pause(0.1)
    got = main.chat.input.value
    main.chat.input.value = ""
    return got


async def test_keys_typed_outside_a_text_field_arrive_in_the_chat_whole(case_dir: Path) -> None:
    app = IdroApp(cases_dir=case_dir, clock=lambda: "12:00")
    async with app.run_test(size=(160, 48)) as pilot:
        main = (await started(pilot)).main
        # the case tree: its Space (toggle a node) once ate the words' gaps ("vacuumth")
        main.cases.tree.focus()
        await pilot.pause()
        assert await typed_in_chat(pilot, "vacuum the bedroom") == "vacuum the bedroom"
        assert app.focused is main.chat.input

        # a drop-down, opened and chosen with keys, gives the focus back ("Bringmethebook")
        await pilot.press("f2", "enter")
        await pilot.pause()
        await pilot.press("down", "enter")
        await until(pilot, lambda: app.focused is main.chat.input)
        assert app.query_one("#ctx-user", Select).value != "father"
        assert await typed_in_chat(pilot, "Bring me the book") == "Bring me the book"

        # the time field: Enter takes the time and leaves, Escape leaves it as it is
        time_field = app.query_one("#ctx-time", Input)
        time_field.focus()
        await pilot.pause()
        await pilot.press(*keys("23:30"), "enter")
        await until(pilot, lambda: app.focused is main.chat.input)
        assert time_field.value == "23:30" and main.bar.time == "23:30"
        assert await typed_in_chat(pilot, "vac") == "vac"
        time_field.focus()
        await pilot.pause()
        await pilot.press("escape")
        await until(pilot, lambda: app.focused is main.chat.input)
        assert main.mode is InputMode.COMMAND  # Escape there left the field, it stopped nothing

        # the world pane (F3) has no text: typing is a command
        await pilot.press("f3")
        await pilot.pause()
        assert app.focused is not main.chat.input
        assert await typed_in_chat(pilot, "find the book") == "find the book"

        # the compact layout: two panes shown in quick succession settle on the last, for good
        await pilot.resize_terminal(80, 24)
        await pilot.pause()
        tabs = app.query_one("#panes", Tabs)
        flips: list[str] = []
        main.watch(tabs, "active", lambda active: flips.append(active), init=False)
        main.show_pane("world")
        main.show_pane("retrieval")
        await pilot.pause(0.3)
        assert flips == ["tab-world", "tab-retrieval"]  # the stale activation flipped them for ever
        assert main.pane == "retrieval" and tabs.active == "tab-retrieval"


async def test_a_command_typed_while_the_app_starts_is_kept_whole_never_glued(case_dir: Path) -> None:
    """Typed before the engine is ready, a line is queued as the command: Enter with no widget
    focused sends it, and so does the newline a terminal's line buffer ends it with (ctrl+j);
    the next words typed start a new line (issue 28: "Bring me a cokeyes")."""
    import threading

    gate = threading.Event()

    def slow_start(interaction, context):  # noqa: ANN001, ANN202 - the factory's signature
        gate.wait(60)
        return app.main._default_session()

    app = IdroApp(cases_dir=case_dir, clock=lambda: "12:00", session_factory=slow_start)
    async with app.run_test(size=(160, 48)) as pilot:
        await pilot.pause()
        main = app.main
        assert main.mode is InputMode.STARTING
        for key, char in zip(keys("Bring me a coke"), "Bring me a coke", strict=True):
            app.post_message(events.Key(key, char))
        app.post_message(events.Key("ctrl+j", "\n"))
        await until(pilot, lambda: main._queued, 10)  # the keys handled (no timed wait: a busy box lost it)
        assert main.chat.input.value == "" and main._queued == ["Bring me a coke"]
        main.set_focus(None)  # keys before the chat has the focus: Enter sends them too
        await pilot.pause()
        for key, char in zip(keys("find the book"), "find the book", strict=True):
            app.post_message(events.Key(key, char))
        app.post_message(events.Key("enter", "\r"))
        await until(pilot, lambda: len(main._queued) > 1, 10)
        assert main._queued == ["Bring me a coke", "find the book"] and main.chat.input.value == ""
        assert main.chat.texts("user") == ["Bring me a coke", "find the book"]
        main.interaction.abort()
        main._queued.clear()  # not run: the robot would fetch the coke for a minute
        gate.set()
        await until(pilot, lambda: main.session is not None)
        assert await typed_in_chat(pilot, "yes") == "yes"  # nothing left in the field to glue to
