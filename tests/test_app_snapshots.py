"""SVG snapshots of the main screen (pytest-textual-snapshot); fixed clock, fixed frame."""
from __future__ import annotations

import os

os.environ["IDRO_IMAGE"] = "halfcell"  # pinned: terminal probing under pytest picks text

from test_app_standin import fig7_midrun_events, standin_factory  # noqa: E402

from idro_tui.app import IdroApp  # noqa: E402


def make_app() -> IdroApp:
    return IdroApp(session_factory=standin_factory(), clock=lambda: "12:00")


async def _ready(pilot) -> None:
    await pilot.pause()
    while pilot.app.session is None:
        await pilot.pause(0.02)
    pilot.app.chat.input.cursor_blink = False  # a blinking cursor makes the SVG flaky
    await pilot.pause()


async def _midrun(pilot) -> None:
    await _ready(pilot)
    app = pilot.app
    app.chat.input.value = ""
    for event in fig7_midrun_events():
        app.show_event(event)
    app.cases.show_case("bring-coke-glass")
    await pilot.pause(0.2)


def test_main_screen_mid_run_160x48(snap_compare) -> None:
    assert snap_compare(make_app(), terminal_size=(160, 48), run_before=_midrun)


def test_main_screen_mid_run_120x40(snap_compare) -> None:
    assert snap_compare(make_app(), terminal_size=(120, 40), run_before=_midrun)


def test_help_screen(snap_compare) -> None:
    async def run_before(pilot) -> None:
        await _ready(pilot)
        await pilot.press("f1")
        await pilot.pause(0.2)

    assert snap_compare(make_app(), terminal_size=(120, 40), run_before=run_before)
