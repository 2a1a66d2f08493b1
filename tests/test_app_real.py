"""The app with the real engine, CLIPS and MuJoCo: Fig. 7's run and the teach flow."""
from __future__ import annotations

import os

os.environ["IDRO_IMAGE"] = "halfcell"  # pinned: terminal probing under pytest picks text

from pathlib import Path  # noqa: E402

import pytest  # noqa: E402

from idro_tui.app import IdroApp  # noqa: E402
from idro_tui.interaction_ui import Asked, DemonstrationWanted  # noqa: E402

pytestmark = pytest.mark.sim
SIZE = (160, 48)
WATERING = ["find the watering can", "grasp it", "go to the plant", "pour water", "put the can back"]


async def until(pilot, predicate, timeout: float = 90.0) -> None:
    for _ in range(int(timeout / 0.05)):
        if predicate():
            return
        await pilot.pause(0.05)
    raise AssertionError("condition not reached in time")


async def say(app: IdroApp, text: str) -> None:
    app.chat.input.value = text
    await app.chat.input.action_submit()


async def started(pilot) -> IdroApp:
    await pilot.pause()
    app = pilot.app
    await until(pilot, lambda: app.session is not None or bool(app.chat.texts("error")))
    assert not app.chat.texts("error"), app.chat.texts("error")
    return app


async def test_bring_me_a_coke_with_the_real_engine_succeeds_in_chat_and_trace(case_dir: Path) -> None:
    app = IdroApp(cases_dir=case_dir, clock=lambda: "12:00")
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        assert "bring-glass-of-coke" in app.cases.cases
        await say(app, "Bring me a coke")
        await until(pilot, lambda: isinstance(app.interaction.pending, Asked) or not app.running)
        question = app.chat.texts("question")[-1].lower()
        assert "can" in question and "glass" in question
        await say(app, "A can of coke is also O.K.")
        await until(pilot, lambda: not app.running)
        await app.workers.wait_for_complete()
        await pilot.pause()
        assert "Done: success" in app.chat.texts("robot")
        statuses = list(app.trace.statuses.values())
        assert "running" not in statuses and "retried" not in statuses
        actions = [r for r in app.trace.rows() if r[0].startswith(("✓", "✗"))]
        assert len(actions) >= 10 and actions[-1][2] == "HandOver" and actions[-1][0].startswith("✓")
        assert app.query_one("RetrievalPane").case_id == "bring-glass-of-coke"
        assert app.cases.marks.get("bring-glass-of-coke") == "in-use"


async def test_teach_flow_with_the_real_engine_marks_the_taught_case(case_dir: Path) -> None:
    app = IdroApp(cases_dir=case_dir, clock=lambda: "10:00")
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await say(app, "teach: water the plant")
        await until(pilot, lambda: isinstance(app.interaction.pending, DemonstrationWanted))
        for step in WATERING:
            await say(app, step)
            await pilot.pause()
        await say(app, "done")
        await until(pilot, lambda: isinstance(app.interaction.pending, Asked) or not app.running)
        confirm = app.chat.texts("question")[-1]
        assert "Shall I do it this way?" in confirm and "Pour" in confirm
        await say(app, "yes")
        await until(pilot, lambda: not app.running)
        await app.workers.wait_for_complete()
        await pilot.pause()
        assert "Done: success" in app.chat.texts("robot"), app.chat.lines[-5:]
        taught = [cid for cid, mark in app.cases.marks.items() if mark == "taught"]
        assert len(taught) == 1 and taught[0] in app.cases.cases
        assert (case_dir / f"{taught[0]}.xml").is_file()
