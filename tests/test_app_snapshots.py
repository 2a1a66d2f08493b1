"""SVG snapshots of the main screen (pytest-textual-snapshot); fixed clock, fixed frame."""
from __future__ import annotations

import os

os.environ["IDRO_IMAGE"] = "halfcell"  # pinned: terminal probing under pytest picks text

from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import pytest  # noqa: E402

from engine import events as ev  # noqa: E402
from idro_tui.app import IdroApp  # noqa: E402

pytestmark = pytest.mark.sim


@pytest.fixture
def make_app(case_dir: Path):
    """The real session on a copy of cases/; the run itself is scripted events (fixed timings)."""
    return lambda: IdroApp(cases_dir=case_dir, clock=lambda: "12:00")


def fig7_midrun_events() -> list[ev.Event]:
    """Fig. 7's run up to navigating to the coke, with fixed timings and a fixed frame."""
    feats = {"Location": ("bedroom", "bedroom", 3, 0.0), "Identity": ("father", "father", 3, 0.0),
             "Time": ("12:00", "01:00", 3, 0.04), "TaskCategory": ("Carrying", "Carrying", 5, 0.0),
             "Target": ("kitchen", "kitchen", 3, 0.0), "Object": ("coke", "coke", 5, 0.0),
             "State": ("", "glass", 3, 0.5), "Noise": ("calm", "calm", 2, 0.0)}
    frame = np.zeros((120, 160, 3), dtype=np.uint8)
    frame[:60] = (150, 190, 230)  # a wall
    frame[60:] = (120, 90, 60)  # the floor
    frame[40:90, 70:90] = (200, 20, 30)  # the can
    out: list[ev.Event] = [
        ev.Said("Bring me a coke", "father"),
        ev.Understood({"TaskCategory": "Carrying", "Object": "coke", "State": "", "Target": "kitchen"}),
        ev.Retrieved("bring-glass-of-coke", 0.1291, {
            n: {"query": q, "case": c, "weight": w, "distance": d, "contribution": round(w * d * d, 3)}
            for n, (q, c, w, d) in feats.items()}, (("bring-can-of-coke-to-guest", 0.2113),)),
        ev.Adapted("needs", "grippers-substitute-typed-grasp", "3.5 Grasp → GraspCylinder"),
        ev.Adapted("user", "no-polite-manner-for-adults", "6.1 HandOver := normally"),
        ev.SubtaskEvent(1, "Find_object", "started", total=6),
        ev.ActionEvent(1, "FindLocationFromVision", "started", 1, 1, "far-field"),
        ev.ActionEvent(1, "FindLocationFromVision", "completed", 1, 1, "far-field", elapsed=0.4),
        ev.Question("object-state", "I found a can of coke, not a glass. Is a can O.K.?",
                    options=("can", "glass")),
        ev.Said("A can of coke is also O.K.", "father"),
        ev.Adapted("interaction", "ask-when-object-state-differs", "coke/glass → coke/can"),
        ev.SubtaskEvent(1, "Find_object", "completed", total=6),
        ev.SubtaskEvent(2, "Move_to_location", "started", total=6),
        ev.ActionEvent(2, "InvokePathPlanner", "started", 1, 1, "shortest"),
        ev.ActionEvent(2, "InvokePathPlanner", "completed", 1, 1, "shortest", elapsed=0.1),
        ev.ActionEvent(2, "Navigation", "started", 1, 2),
        ev.ActionEvent(2, "Navigation", "failed", 1, 2, reason="blocked", elapsed=2.1),
        ev.RecoveryEvent(2, "Navigation", "2.1", 2, "blocked"),
        ev.ActionEvent(2, "InvokePathPlanner", "started", 2, 1, "shortest"),
        ev.ActionEvent(2, "InvokePathPlanner", "completed", 2, 1, "shortest", elapsed=0.1),
        ev.ActionEvent(2, "Navigation", "started", 2, 2),
        ev.Snapshot("navigating to the coke", None, frame),
    ]
    return out


async def _ready(pilot) -> None:
    await pilot.pause()
    while pilot.app.main.session is None:
        await pilot.pause(0.02)
    pilot.app.main.chat.input.cursor_blink = False  # a blinking cursor makes the SVG flaky
    await pilot.pause()


async def _midrun(pilot) -> None:
    await _ready(pilot)
    app = pilot.app
    app.main.chat.input.value = ""
    for event in fig7_midrun_events():
        app.main.show_event(event)
    app.main.cases.show_case("bring-glass-of-coke")
    await pilot.pause(0.2)


def test_main_screen_mid_run_160x48(snap_compare, make_app) -> None:
    assert snap_compare(make_app(), terminal_size=(160, 48), run_before=_midrun)


def test_main_screen_mid_run_120x40(snap_compare, make_app) -> None:
    assert snap_compare(make_app(), terminal_size=(120, 40), run_before=_midrun)


def test_help_screen(snap_compare, make_app) -> None:
    async def run_before(pilot) -> None:
        await _ready(pilot)
        await pilot.press("f1")
        await pilot.pause(0.2)

    assert snap_compare(make_app(), terminal_size=(120, 40), run_before=run_before)


def test_main_screen_mid_run_80x24_is_compact(snap_compare, make_app) -> None:
    """80x24: the chat has the screen, the other panes are tabs, the context bar fits."""
    async def run_before(pilot) -> None:
        await _ready(pilot)
        for event in fig7_midrun_events():
            pilot.app.main.show_event(event)
        await pilot.pause(0.2)

    assert snap_compare(make_app(), terminal_size=(80, 24), run_before=run_before)


def test_f2_focus_on_the_context_bar_is_plain_to_see(snap_compare, make_app) -> None:
    async def run_before(pilot) -> None:
        await _ready(pilot)
        await pilot.press("f2")
        await pilot.pause(0.2)

    assert snap_compare(make_app(), terminal_size=(120, 40), run_before=run_before)


def test_robots_view_in_the_snapshot_pane(snap_compare, make_app) -> None:
    """F4: the pane's title says the robot's view; the frame is the head camera's (fixed here)."""
    async def run_before(pilot) -> None:
        await _midrun(pilot)
        frame = np.zeros((120, 160, 3), dtype=np.uint8)
        frame[:50] = (210, 210, 200)  # the far wall
        frame[50:] = (150, 190, 230)  # the kitchen floor
        frame[35:70, 30:130] = (110, 75, 45)  # the counter
        frame[25:35, 100:106] = (200, 20, 30)  # the can on it
        pilot.app.query_one("SnapshotPane").set_camera("robot")
        pilot.app.main.show_event(ev.Snapshot("on demand", None, frame, "robot"))
        await pilot.pause(0.2)

    assert snap_compare(make_app(), terminal_size=(160, 48), run_before=run_before)


def test_what_i_know_about_the_user_screen(snap_compare, make_app) -> None:
    """F5: the speaker's learned preferences with their source, and the written ones."""
    async def run_before(pilot) -> None:
        await _ready(pilot)
        pilot.app.main.session.users.set_preference(
            "father", "accept-state:coke:glass", "can",
            "rule ask-when-object-state-differs, 12:03, 'Bring me a coke'")
        await pilot.press("f5")
        await pilot.pause(0.3)

    assert snap_compare(make_app(), terminal_size=(120, 40), run_before=run_before)
