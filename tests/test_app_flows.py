"""Pilot tests of the app's panes, driven by a stand-in session (test_app_standin.py)."""
from __future__ import annotations

import os

os.environ["IDRO_IMAGE"] = "halfcell"  # pinned: terminal probing under pytest picks text

import asyncio  # noqa: E402

from test_app_standin import standin_factory  # noqa: E402

from idro_tui.app import IdroApp  # noqa: E402
from idro_tui.interaction_ui import Asked, DemonstrationWanted  # noqa: E402
from idro_tui.widgets.case_browser import CaseBrowser  # noqa: E402
from idro_tui.widgets.retrieval import RetrievalPane  # noqa: E402
from idro_tui.widgets.snapshot import SnapshotPane  # noqa: E402

SIZE = (160, 48)


def make_app(hold: bool = False) -> IdroApp:
    return IdroApp(session_factory=standin_factory(hold), clock=lambda: "12:00")


async def until(pilot, predicate, timeout: float = 10.0) -> None:
    """Let the app run until `predicate()` holds (workers post their messages meanwhile)."""
    for _ in range(int(timeout / 0.02)):
        if predicate():
            return
        await pilot.pause(0.02)
    raise AssertionError("condition not reached in time")


async def started(pilot) -> IdroApp:
    await pilot.pause()
    app = pilot.app
    await until(pilot, lambda: app.session is not None)
    return app


async def say(app: IdroApp, text: str) -> None:
    """Set the chat Input's value and submit it, as Enter would."""
    app.chat.input.value = text
    await app.chat.input.action_submit()


async def test_typed_command_shows_the_robots_question() -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await pilot.click("#chat-input")
        await pilot.press(*"Bring me a coke", "enter")  # the one test that types real keys
        await until(pilot, lambda: isinstance(app.interaction.pending, Asked))
        await pilot.pause()
        assert app.chat.texts("user") == ["Bring me a coke"]
        questions = app.chat.texts("question")
        assert len(questions) == 1 and "can of coke" in questions[0]
        assert app.chat.has_class("-waiting")
        app.interaction.abort()
        await app.workers.wait_for_complete()


async def test_answering_continues_the_run_to_success() -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await say(app, "Bring me a coke")
        await until(pilot, lambda: isinstance(app.interaction.pending, Asked))
        await say(app, "A can of coke is also O.K.")
        await app.workers.wait_for_complete()
        await until(pilot, lambda: not app.running)
        assert app.chat.texts("answer") == ["A can of coke is also O.K."]
        assert app.session.commands == ["Bring me a coke"]  # the answer started no command
        assert any(t.startswith("Done: success") for t in app.chat.texts("robot"))
        assert not app.chat.has_class("-waiting")


async def test_trace_rows_change_status_as_actions_run() -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await say(app, "Bring me a coke")
        await until(pilot, lambda: isinstance(app.interaction.pending, Asked))
        await pilot.pause()
        assert list(app.trace.statuses.values())[-1] == "running"  # FindLocationFromVision waits
        await say(app, "can is fine")
        await app.workers.wait_for_complete()
        await until(pilot, lambda: not app.running)
        rows = app.trace.rows()
        statuses = list(app.trace.statuses.values())
        assert "running" not in statuses
        assert statuses.count("failed") == 1 and "recovery" in statuses and "retried" not in statuses
        assert any("GraspCylinder" in r[2] and r[0].startswith("✗") for r in rows)
        assert any("needs·grasp" in r[6] or "needs·grippers" in r[6] for r in rows)  # model·rule
        retry = [r for r in rows if r[2] == "PreshapeGripper" and r[4] == "2"]
        assert retry and retry[0][0].startswith("✓")
        assert str(app.query_one("#trace-subtask").render()).startswith("success")


async def test_retrieval_explains_the_chosen_case_per_feature() -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await say(app, "Bring me a coke")
        await until(pilot, lambda: isinstance(app.interaction.pending, Asked))
        pane = app.query_one(RetrievalPane)
        assert pane.case_id == "bring-coke-glass"
        state = [r for r in pane.rows() if r[0] == "State"][0]
        assert state[1:5] == ("3", "", "glass", "0.750")
        assert app.cases.marks.get("bring-coke-glass") == "in-use"
        app.interaction.abort()
        await app.workers.wait_for_complete()


async def test_selecting_a_case_shows_its_tree_and_details() -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await until(pilot, lambda: "bring-coke-glass" in app.cases.cases)
        browser = app.query_one(CaseBrowser)
        node = [n for n in browser.tree.root.children if n.data == "bring-coke-glass"][0]
        browser.tree.select_node(node)
        browser.tree.action_select_cursor()
        await pilot.pause()
        assert node.is_expanded and len(node.children) == 6
        grasp = node.children[2]
        assert grasp.is_expanded
        labels = [str(leaf.label) for leaf in grasp.children]
        assert "3.3 PreshapeGripper = cylinder  ↩ 3.2 ×2" in labels
        detail = str(browser.query_one("#case-detail").render())
        assert "Location=bedroom" in detail and "hand-written" in detail
        assert "broken.xml:3" in str(browser.query_one("#case-problems").render())


async def test_case_filter_keeps_matching_cases_only() -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await until(pilot, lambda: len(app.cases.cases) == 2)
        app.query_one("#case-filter").value = "wastebasket"
        await pilot.pause()
        assert [n.data for n in app.cases.tree.root.children] == ["throw-can"]
        app.query_one("#case-filter").value = "living_room throw"
        await pilot.pause()
        assert [n.data for n in app.cases.tree.root.children] == ["throw-can"]
        app.query_one("#case-filter").value = ""
        await pilot.pause()
        assert len(app.cases.tree.root.children) == 2


async def test_retained_case_appears_marked_new() -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await say(app, "Bring me a coke")
        await until(pilot, lambda: isinstance(app.interaction.pending, Asked))
        await say(app, "yes")
        await app.workers.wait_for_complete()
        await until(pilot, lambda: "bring-coke-glass-derived" in app.cases.cases)
        assert app.cases.marks["bring-coke-glass-derived"] == "retained"
        labels = [str(n.label) for n in app.cases.tree.root.children]
        assert any(lbl.startswith("★ new bring-coke-glass-derived") for lbl in labels)


async def test_teach_flow_collects_steps_until_done_and_marks_the_taught_case() -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await say(app, "teach: water the plant")
        await until(pilot, lambda: isinstance(app.interaction.pending, DemonstrationWanted))
        assert "teach me" in app.chat.texts("question")[0]
        assert len(app.chat.texts("question")) == 1  # the Question event and the request: once
        for step in ("find the watering can", "grasp it", "go to the plant", "pour the water"):
            await say(app, step)
            await pilot.pause()
            assert isinstance(app.interaction.pending, DemonstrationWanted)
        assert "step 5" in app.chat.input.placeholder
        await say(app, "done")
        await until(pilot, lambda: isinstance(app.interaction.pending, Asked))
        confirm = app.chat.texts("question")[-1]
        assert "3 go to the plant" in confirm and "Shall I do it this way?" in confirm
        await say(app, "yes")
        await app.workers.wait_for_complete()
        await until(pilot, lambda: not app.running)
        assert any(t.startswith("Done: success") for t in app.chat.texts("robot"))
        assert app.cases.marks["water-the-plant"] == "taught"
        assert any(str(n.label).startswith("✎ taught water-the-plant")
                   for n in app.cases.tree.root.children)
        assert app.session.commands == ["teach: water the plant"]


async def test_escape_stops_the_run_and_the_robot_ends_safe() -> None:
    app = make_app(hold=True)
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await say(app, "Bring me a coke")
        await until(pilot, lambda: isinstance(app.interaction.pending, Asked))
        await say(app, "a can is fine")
        await until(pilot, lambda: any(r[2] == "Navigation" for r in app.trace.rows()))
        assert app.running
        await pilot.press("escape")
        await app.workers.wait_for_complete()
        await until(pilot, lambda: not app.running)
        assert app.session.safe
        assert any("aborted" in t for t in app.chat.texts("error"))
        assert "failed" in app.trace.statuses.values()


async def test_escape_while_a_question_waits_releases_the_worker() -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await say(app, "Bring me a coke")
        await until(pilot, lambda: isinstance(app.interaction.pending, Asked))
        await pilot.press("escape")
        await asyncio.wait_for(app.workers.wait_for_complete(), 5)
        await until(pilot, lambda: not app.running)
        assert app.interaction.pending is None


async def test_snapshot_event_shows_the_frame() -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await pilot.press("ctrl+t")
        await app.workers.wait_for_complete()
        pane = app.query_one(SnapshotPane)
        await until(pilot, lambda: pane.count >= 1)
        assert pane.label == "on demand"


async def test_palette_switch_user_changes_the_sessions_context() -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await pilot.press("ctrl+p")
        await pilot.pause()
        for ch in "switch user to son":
            await pilot.press(ch if ch != " " else "space")
        await pilot.pause(0.3)
        await pilot.press("enter")
        await until(pilot, lambda: app.session.context.user == "son")
        assert app.query_one("#ctx-user").value == "son"


async def test_replay_last_run_refills_the_trace() -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await say(app, "Bring me a coke")
        await until(pilot, lambda: isinstance(app.interaction.pending, Asked))
        await say(app, "yes")
        await app.workers.wait_for_complete()
        await until(pilot, lambda: not app.running)
        before = app.trace.rows()
        app.trace.clear()
        await pilot.press("ctrl+r")
        await pilot.pause()
        assert app.trace.rows() == before[: len(app.trace.rows())] and len(app.trace.rows()) == len(before)


async def test_help_screen_opens_on_f1_and_closes_on_escape() -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await pilot.press("f1")
        await pilot.pause()
        assert type(app.screen).__name__ == "HelpScreen"
        await pilot.press("escape")
        await pilot.pause()
        assert type(app.screen).__name__ == "Screen"


async def test_input_history_recalls_earlier_commands() -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await say(app, "teach: water the plant")
        await until(pilot, lambda: isinstance(app.interaction.pending, DemonstrationWanted))
        await say(app, "go to the kitchen")
        await pilot.pause()
        inp = app.chat.input
        inp.focus()
        await pilot.press("up")
        assert inp.value == "go to the kitchen"
        await pilot.press("up")
        assert inp.value == "teach: water the plant"
        await pilot.press("down", "down")
        assert inp.value == ""
        app.interaction.abort()
        await app.workers.wait_for_complete()
