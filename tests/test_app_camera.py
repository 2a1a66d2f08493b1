"""The snapshot pane's two views (F4): the overview and the robot's head camera."""
from __future__ import annotations

import os

os.environ["IDRO_IMAGE"] = "halfcell"  # pinned: terminal probing under pytest picks text

from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import pytest  # noqa: E402

from engine import events as ev  # noqa: E402
from idro_tui.app import IdroApp  # noqa: E402
from idro_tui.widgets.snapshot import SnapshotPane  # noqa: E402
from tests.appsteps import started, until  # noqa: E402

pytestmark = pytest.mark.sim
SIZE = (160, 48)




def frames(app: IdroApp) -> list[ev.Snapshot]:
    return [e for e in app.main.session.last_events if isinstance(e, ev.Snapshot)]


async def test_f4_switches_the_snapshot_pane_to_the_robots_view_and_back(case_dir: Path) -> None:
    app = IdroApp(cases_dir=case_dir, clock=lambda: "12:00")
    shown: list[ev.Snapshot] = []
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        app.main.session.subscribe(lambda e: shown.append(e) if isinstance(e, ev.Snapshot) else None)
        pane = app.query_one(SnapshotPane)
        assert pane.border_title == "Snapshot · overview"

        await pilot.press("f4")
        await until(pilot, lambda: pane.count >= 1)
        assert app.main.camera == app.main.session.camera == "robot"
        assert pane.camera == "robot" and pane.border_title == "Snapshot · robot's view"
        assert shown[-1].camera == "robot"
        assert any("robot's view" in t for t in app.main.chat.texts("note"))

        await pilot.press("ctrl+t")  # an on-demand snapshot keeps to the view chosen
        await until(pilot, lambda: pane.count >= 2)
        assert shown[-1].camera == "robot"

        await pilot.press("f4")
        await until(pilot, lambda: pane.count >= 3)
        assert pane.border_title == "Snapshot · overview" and shown[-1].camera == "overview"
        assert np.abs(shown[-1].frame.astype(int) - shown[-2].frame).mean() > 20
        f4 = app.active_bindings["f4"].binding
        assert f4.show and f4.description == "Camera"  # the footer teaches it


async def test_the_palette_switches_the_camera_too(case_dir: Path) -> None:
    app = IdroApp(cases_dir=case_dir, clock=lambda: "12:00")
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await pilot.press("ctrl+p")
        await pilot.pause()
        await pilot.press(*"Switch camera")
        await pilot.pause(0.3)
        await pilot.press("enter")
        pane = app.query_one(SnapshotPane)
        await until(pilot, lambda: pane.count >= 1)
        assert app.main.camera == "robot" and pane.border_title == "Snapshot · robot's view"
