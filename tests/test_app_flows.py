"""Pilot tests of the app's panes, driven by the real engine, CLIPS and MuJoCo."""
from __future__ import annotations

import os

os.environ["IDRO_IMAGE"] = "halfcell"  # pinned: terminal probing under pytest picks text

import asyncio  # noqa: E402
from pathlib import Path  # noqa: E402

import pytest  # noqa: E402
import yaml  # noqa: E402
from textual import events  # noqa: E402
from textual.geometry import Size  # noqa: E402
from textual.widgets import Input, Select  # noqa: E402

from engine.paths import rules_dir  # noqa: E402
from idro_tui.app import IdroApp  # noqa: E402
from idro_tui.interaction_ui import Asked, DemonstrationWanted  # noqa: E402
from idro_tui.session_api import AppSession  # noqa: E402
from idro_tui.widgets.case_browser import CaseBrowser  # noqa: E402
from idro_tui.widgets.help import HelpScreen  # noqa: E402
from idro_tui.widgets.retrieval import RetrievalPane  # noqa: E402
from idro_tui.widgets.snapshot import SnapshotPane  # noqa: E402
from idro_tui.widgets.world import WorldPane  # noqa: E402
from tests.appsteps import started, until  # noqa: E402

pytestmark = pytest.mark.sim
SIZE = (160, 48)
WATERING = ["find the watering can", "grasp it", "go to the plant", "pour water", "put the can back"]


@pytest.fixture
def make_app(case_dir: Path):
    return lambda: IdroApp(cases_dir=case_dir, clock=lambda: "12:00")




async def say(pilot, text: str) -> None:
    """Set the chat Input's value, submit it, and let the app handle the submission."""
    pilot.app.main.chat.input.value = text
    await pilot.app.main.chat.input.action_submit()
    await pilot.pause()


async def asked(pilot) -> None:
    await until(pilot, lambda: isinstance(pilot.app.main.interaction.pending, Asked))


async def finished(pilot) -> None:
    await until(pilot, lambda: not pilot.app.main.running)
    await pilot.app.workers.wait_for_complete()
    await pilot.pause()


async def test_typed_command_shows_the_robots_question(make_app) -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await pilot.click("#chat-input")
        await pilot.press(*"Bring me a coke", "enter")  # the one test that types real keys
        await asked(pilot)
        await pilot.pause()
        assert app.main.chat.texts("user") == ["Bring me a coke"]
        questions = app.main.chat.texts("question")
        assert len(questions) == 1 and "can of coke" in questions[0]
        assert app.main.chat.input.has_class("-waiting")
        assert "can / glass" in app.main.chat.input.placeholder
        app.main.interaction.abort()
        await finished(pilot)


async def test_answering_continues_the_run_to_success_and_retains_the_new_case(make_app) -> None:
    """Fig. 7 through the app with the real engine and sim: the can/glass question, success."""
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await say(pilot, "Bring me a coke")
        await asked(pilot)
        question = app.main.chat.texts("question")[-1].lower()
        assert "can" in question and "glass" in question
        await say(pilot, "A can of coke is also O.K.")
        await finished(pilot)
        actions = [r for r in app.main.trace.rows() if not r[0].startswith("⚙")]
        assert len(actions) >= 10 and all(r[0] == "✓ done" for r in actions)
        assert any(r[2] == "HandOver" for r in actions)
        assert app.main.chat.texts("answer") == ["A can of coke is also O.K."]
        assert app.main.chat.texts("user") == ["Bring me a coke"]  # the answer started no command
        assert "Done." in app.main.chat.texts("robot")
        assert not app.main.chat.input.has_class("-waiting")
        # the can accepted for the glass is a new case of the speaker's (the paper's step 20)
        assert app.main.cases.marks == {"bring-glass-of-coke": "in-use",
                                        "bring-can-of-coke-to-father": "retained"}
        assert any("I keep this as a new case, bring-can-of-coke-to-father" in t
                   for t in app.main.chat.texts("note"))


async def test_trace_rows_change_status_through_a_recovery(make_app) -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        app.main.session.reset_world("default", faults=({"action": "PreshapeGripper", "times": 1},))
        await say(pilot, "Bring me a coke")
        await asked(pilot)
        assert list(app.main.trace.statuses.values())[-1] == "completed"  # vision saw the can: asks
        await say(pilot, "can is fine")
        await finished(pilot)
        rows = app.main.trace.rows()
        statuses = list(app.main.trace.statuses.values())
        assert "running" not in statuses and "retried" not in statuses
        failed = [r for r in rows if r[0].startswith("✗")]
        assert [r[2] for r in failed] == ["PreshapeGripper"]
        assert any(r[0].startswith("↩") and r[3] == "→ 3.2" for r in rows)
        again = [r for r in rows if r[2] == "PreshapeGripper" and r[4] == "2"]
        assert again and again[0][0].startswith("✓")
        assert any(r[0].startswith("⚙") and r[6] == "needs·typed-grasp-for-two-grippers" for r in rows)
        assert str(app.query_one("#trace-subtask").render()).startswith("success")


async def test_retrieval_explains_the_chosen_case_per_feature(make_app) -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await say(pilot, "Bring me a coke")
        await asked(pilot)
        pane = app.query_one(RetrievalPane)
        assert pane.case_id == "bring-glass-of-coke"
        rows = {r[0]: r for r in pane.rows()}
        assert rows["Object"][2:4] == ("coke", "coke") and rows["Location"][2:4] == ("bedroom", "bedroom")
        assert rows["Time"][2:4] == ("12:00", "01:00")
        assert app.main.cases.marks.get("bring-glass-of-coke") == "in-use"
        app.main.interaction.abort()
        await finished(pilot)


async def test_selecting_a_case_shows_its_tree_and_details(make_app) -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        browser = app.query_one(CaseBrowser)
        node = [n for n in browser.tree.root.children if n.data == "bring-glass-of-coke"][0]
        browser.tree.select_node(node)
        browser.tree.action_select_cursor()
        await pilot.pause()
        assert node.is_expanded and len(node.children) == 6
        grasp = node.children[2]
        assert grasp.is_expanded
        labels = [str(leaf.label) for leaf in grasp.children]
        assert "3.4 PreshapeGripper  ↩ 3.2 ×2" in labels
        detail = str(browser.query_one("#case-detail").render())
        assert "Location=bedroom" in detail and "hand-written" in detail


async def test_case_filter_keeps_matching_cases_only(make_app) -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        total = len(app.main.cases.cases)
        app.query_one("#case-filter").value = "vacuum"
        await pilot.pause()
        shown = [n.data for n in app.main.cases.tree.root.children]
        assert shown and all(cid.startswith("vacuum") for cid in shown)
        app.query_one("#case-filter").value = "coke glass"
        await pilot.pause()
        assert [n.data for n in app.main.cases.tree.root.children] == ["bring-glass-of-coke"]
        app.query_one("#case-filter").value = ""
        await pilot.pause()
        assert len(app.main.cases.tree.root.children) == total


async def test_bad_case_files_are_listed_by_name_and_line(case_dir: Path) -> None:
    (case_dir / "broken.xml").write_text("<CASE>\n  <NUMST>x</NUMST>\n", encoding="utf-8")
    app = IdroApp(cases_dir=case_dir, clock=lambda: "12:00")
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        problems = str(app.query_one("#case-problems").render())
        assert "broken.xml:" in problems and app.query_one("#case-problems").display


async def test_teach_flow_collects_steps_until_done_and_marks_the_taught_case(make_app) -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await say(pilot, "teach: water the plant")
        await until(pilot, lambda: isinstance(app.main.interaction.pending, DemonstrationWanted))
        assert "teach me" in app.main.chat.texts("question")[0]
        assert len(app.main.chat.texts("question")) == 1  # the Question event and the request: once
        for step in WATERING:
            await say(pilot, step)
            assert isinstance(app.main.interaction.pending, DemonstrationWanted)
        assert "step 6" in app.main.chat.input.placeholder
        await say(pilot, "done")
        await asked(pilot)
        confirm = app.main.chat.texts("question")[-1]
        assert "Shall I do it this way?" in confirm and "Pour" in confirm
        # "put the can back": where it was taken from (the kitchen), not the can itself
        assert "Place_object  obj=watering_can  target=kitchen" in confirm, confirm
        await say(pilot, "yes")
        await finished(pilot)
        assert "Done." in app.main.chat.texts("robot")
        taught = [cid for cid, m in app.main.cases.marks.items() if m == "taught"]
        assert len(taught) == 1
        assert any(str(n.label).startswith(f"✎ taught {taught[0]}")
                   for n in app.main.cases.tree.root.children)
        assert app.main.chat.texts("user") == ["teach: water the plant"]


async def test_escape_stops_the_run_and_the_robot_ends_safe(make_app) -> None:
    import threading

    from engine import events as ev

    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        # the run waits, can in hand, until Escape is pressed: the sim's sleeping islands end
        # the rest of it faster than the pilot polls, so a timed press raced the run's end
        grasped, pressed = threading.Event(), threading.Event()

        def hold(e: ev.Event) -> None:  # on the session's thread, between two actions
            if isinstance(e, ev.ActionEvent) and e.action == "GraspCylinder" and e.status == "completed":
                grasped.set()
                pressed.wait(10)

        app.main.session.subscribe(hold)
        await say(pilot, "Bring me a coke")
        await asked(pilot)
        await say(pilot, "a can is fine")
        await until(pilot, grasped.is_set)
        assert app.main.running
        await pilot.press("escape")
        pressed.set()
        await finished(pilot)
        done = [t for t in app.main.chat.texts("error") if t.startswith("Stopped:")]
        assert done and app.main.last_done.outcome == "aborted"
        status = app.main.session.robot.status()
        assert status.holding is None and status.arm_stowed


async def test_escape_while_a_question_waits_releases_the_worker(make_app) -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await say(pilot, "Bring me a coke")
        await asked(pilot)
        await pilot.press("escape")
        await asyncio.wait_for(app.workers.wait_for_complete(), 10)
        await finished(pilot)
        assert app.main.interaction.pending is None
        assert any(t.startswith("Stopped:") for t in app.main.chat.texts("error"))


async def test_snapshot_key_shows_the_rendered_frame(make_app) -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await pilot.press("ctrl+t")
        pane = app.query_one(SnapshotPane)
        await until(pilot, lambda: pane.count >= 1)
        assert pane.label == "on demand"


def household() -> list[tuple[str, str]]:
    """Every member of rules/users.yaml: (id, name)."""
    data = yaml.safe_load((rules_dir() / "users.yaml").read_text(encoding="utf-8"))
    return [(u["id"], u.get("name") or u["id"]) for u in data["users"]]


async def switch_user(pilot, user: str, via: str) -> None:
    app = pilot.app
    if via == "dropdown":
        app.query_one("#ctx-user", Select).value = user
    else:
        await pilot.press("ctrl+p")
        await pilot.pause()
        await pilot.press(*[ch if ch != " " else "space" for ch in f"Switch user to {user}"])
        await pilot.pause(0.3)
        await pilot.press("enter")
    await until(pilot, lambda: app.main.context.user == user)
    await app.workers.wait_for_complete()  # the worker asking the sim where they are
    await pilot.pause()


async def test_the_real_session_has_every_member_the_app_uses(make_app) -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        assert isinstance(app.main.session, AppSession)


@pytest.mark.parametrize("via", ["dropdown", "palette"])
async def test_each_household_member_speaks_from_their_room_or_the_bars(case_dir: Path, via: str) -> None:
    """Switching user says who speaks and where; the location follows them when the world
    places them (father, son), else stays as the context bar has it (the living room). Picking
    a location in the bar moves the one speaking there (issue 28: the context is where they are)."""
    app = IdroApp(cases_dir=case_dir, clock=lambda: "12:00", user="guest")  # every switch changes
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        assert not [t for t in app.main.chat.texts("note") if "is speaking" in t]  # no switch yet
        people = app.main.session.robot.world_facts().people
        assert people.get("son") == "bedroom" and "grandmother" not in people  # both kinds
        location = app.query_one("#ctx-location", Select)
        for user, name in household():
            location.value = "living_room"  # as a user picks it in the bar
            await until(pilot, lambda: app.main.session.context.location == "living_room")
            people = app.main.session.robot.world_facts().people  # a speaker the bar moved is there now
            await switch_user(pilot, user, via)
            room = people.get(user, "living_room")
            assert app.main.session.context.user == user and app.query_one("#ctx-user", Select).value == user
            assert location.value == room and app.main.session.context.location == room
            said = app.main.chat.texts("note")[-1]
            assert said.startswith(f"{name} is speaking from the {room.replace('_', ' ')}"), said
            assert ("not in the house yet" in said) is (user not in people), said


async def test_replay_last_run_refills_the_trace(make_app) -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await say(pilot, "Bring me a coke")
        await asked(pilot)
        await say(pilot, "yes")
        await finished(pilot)
        before = [r[:5] for r in app.main.trace.rows()]  # all but the wall times
        app.main.trace.clear()
        await pilot.press("ctrl+r")
        await pilot.pause()
        assert [r[:5] for r in app.main.trace.rows()] == before


# ---- context and focus ------------------------------------------------------------------------


async def test_f2_takes_the_focus_to_the_context_bar_and_help_and_palette_say_so(make_app) -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        assert "f2" in app.active_bindings and app.active_bindings["f2"].binding.description == "Context"
        await pilot.press("f2")
        assert app.focused is app.query_one("#ctx-user", Select)
        await pilot.press("tab", "tab")
        assert app.focused is app.query_one("#ctx-time", Input)
        await pilot.press("ctrl+l")
        await pilot.press("ctrl+p")
        await pilot.pause()
        await pilot.press(*"context")
        await pilot.pause(0.3)
        await pilot.press("enter")
        await pilot.pause()
        assert app.focused is app.query_one("#ctx-user", Select)
        await pilot.press("f1")
        await pilot.pause()
        assert isinstance(app.screen, HelpScreen)
        shown = " ".join(str(w.render()) for w in app.screen.query("Static"))
        assert "Context (the bar at the top, F2)" in shown


async def test_a_time_that_is_not_one_is_refused_with_the_reason(make_app) -> None:
    """The time field reads what `idro retrieve --time` reads: "q" is refused, "1 pm" is 13:00."""
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        field = app.query_one("#ctx-time", Input)
        field.focus()
        field.value = "q"
        await field.action_submit()
        await pilot.pause()
        assert field.has_class("-invalid")
        assert app.main.chat.texts("error")[-1].startswith("time 'q' is not a time of day; type HH:MM")
        await say(pilot, "Bring me a coke")
        assert not app.main.running and "not a time of day" in app.main.chat.texts("error")[-1]
        field.value = "1 pm"
        await field.action_submit()
        await pilot.pause()
        assert field.value == "13:00" and not field.has_class("-invalid")
        await say(pilot, "Bring me a coke")
        await asked(pilot)
        rows = {r[0]: r for r in app.query_one(RetrievalPane).rows()}
        assert rows["Time"][2] == "13:00"
        app.main.interaction.abort()
        await finished(pilot)


async def test_text_typed_while_the_case_tree_has_the_focus_goes_to_the_chat(make_app) -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await pilot.press("ctrl+p")
        await pilot.pause()
        await pilot.press(*[c if c != " " else "space" for c in "Show case bring-glass"])
        await pilot.pause(0.3)
        await pilot.press("enter")
        await pilot.pause()
        app.main.cases.tree.focus()  # as a click on the case would
        await pilot.pause()
        await pilot.press(*[c if c != " " else "space" for c in "Bring me"])
        await pilot.pause()
        assert app.focused is app.main.chat.input and app.main.chat.input.value == "Bring me"


async def test_question_mark_on_an_empty_chat_line_opens_help_and_types_later(make_app) -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await pilot.press("question_mark")
        await pilot.pause()
        assert isinstance(app.screen, HelpScreen)
        await pilot.press("escape")
        await pilot.pause()
        await pilot.press("w", "h", "y", "question_mark")
        assert app.main.chat.input.value == "why?"


# ---- the world between commands ------------------------------------------------------------


async def test_a_second_coke_says_where_the_first_went_and_ctrl_w_brings_it_back(make_app) -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        world = app.query_one(WorldPane)
        assert "can of coke" in world.text() and "kitchen" in world.text()
        await say(pilot, "Bring me a coke")
        await asked(pilot)
        await say(pilot, "a can is fine")
        await finished(pilot)
        await until(pilot, lambda: "the father's" in world.text())
        assert "can of coke: the father's, given at 12:00, in the father's hand" in world.text()
        assert not [ln for ln in world.text().splitlines() if ln.startswith("kitchen") and "coke" in ln]
        await say(pilot, "Bring me a coke")
        await finished(pilot)
        assert ("I gave you the only can of coke at 12:00; it is yours, in your hand. "
                "There is no other coke in the house.") in app.main.chat.texts("error")[-1]
        assert app.focused is app.main.chat.input  # ctrl+w is the Input's "delete a word" too
        await pilot.press("ctrl+w")
        await finished(pilot)
        await until(pilot, lambda: "given" not in world.text())
        kitchen = [ln for ln in world.text().splitlines() if ln.startswith("kitchen")]
        assert kitchen and "can of coke" in kitchen[0]


# ---- teaching --------------------------------------------------------------------------------


async def teaching(pilot) -> IdroApp:
    app = pilot.app
    await say(pilot, "teach: water the plant")
    await until(pilot, lambda: isinstance(app.main.interaction.pending, DemonstrationWanted))
    return app


async def test_escape_cancels_a_demonstration_and_says_so(make_app) -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await teaching(pilot)
        assert "Escape cancels" in app.main.chat.texts("question")[-1]
        for step in WATERING[:2]:
            await say(pilot, step)
        await pilot.press("escape")
        await finished(pilot)
        assert "teaching cancelled: the 2 steps typed are dropped" in app.main.chat.texts("note")[-1]
        done = app.main.chat.texts("error")[-1]
        assert "was cancelled before 'done'" in done and "got no steps" not in done


async def test_a_step_that_reads_like_a_command_asks_whether_to_stop_teaching(make_app) -> None:
    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        await teaching(pilot)
        await say(pilot, "find the watering can")
        await say(pilot, "Bring me a coke")
        assert "reads like a new command" in app.main.chat.texts("question")[-1]
        assert app.main.interaction.steps == ["find the watering can"]
        await say(pilot, "no")
        assert app.main.interaction.steps == ["find the watering can", "Bring me a coke"]  # a step
        await say(pilot, "where did I leave my book")
        assert "reads like a new command" in app.main.chat.texts("question")[-1]
        await say(pilot, "yes")
        await until(pilot, lambda: app.main.chat.texts("user")[-1:] == ["where did I leave my book"])
        await finished(pilot)
        assert any("was cancelled" in t for t in app.main.chat.texts("error"))
        assert app.main.session.last_events[0].text == "where did I leave my book"


# ---- small screens ---------------------------------------------------------------------------


async def test_80x24_shows_one_pane_at_a_time_and_a_question_brings_the_chat_back(make_app) -> None:
    app = make_app()
    async with app.run_test(size=(80, 24)) as pilot:
        await started(pilot)
        assert app.main.compact and app.main.pane == "chat"
        assert app.query_one("#chat").region.height >= 16  # the chat has the screen
        assert not app.query_one("#trace").display or app.query_one("#trace").region.height == 0
        status = app.query_one("#ctx-status")
        assert status.region.right <= 80 and "ready" in str(status.render())
        for n in range(20):
            app.main.chat.add("note", f"line {n}")
        await pilot.press("f6")
        assert app.main.pane == "trace" and app.query_one("#trace").region.height >= 16
        await say(pilot, "Bring me a coke")
        await asked(pilot)
        await pilot.pause()
        assert app.main.pane == "chat" and app.focused is app.main.chat.input
        log = app.query_one("#chat-log")
        assert log.scroll_y == log.max_scroll_y > 0  # scrolled to the question
        app.main.interaction.abort()
        await finished(pilot)


async def test_resizing_between_the_layouts_settles_on_the_last_size_shown_whole(make_app) -> None:
    """Wide -> compact -> wide, and two switches in quick succession: the screen ends laid out
    for the size the terminal has last, every pane of the wide layout shown, the footer's keys
    in the layout's style (the switch is laid out and painted a turn of the loop later)."""
    from textual.widgets._footer import FooterKey

    app = make_app()
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        main = app.main
        panes = ("#cases", "#chat", "#trace", "#snapshot", "#world", "#retrieval")

        def laid_out(compact: bool) -> bool:
            keys = [k for k in app.query(FooterKey) if not k.has_class("-command-palette")]
            shown = [p for p in panes if app.query_one(p).region.height > 0]
            return (main.compact is compact and bool(keys)
                    and all(k.has_class("-compact") is compact for k in keys)
                    and (shown == ["#chat"] if compact else shown == list(panes)))

        await pilot.resize_terminal(80, 24)
        await until(pilot, lambda: laid_out(True), 10)
        await pilot.resize_terminal(*SIZE)
        await until(pilot, lambda: laid_out(False), 10)
        assert app.query_one("#chat").region.right <= SIZE[0] and app.screen.size == SIZE
        # two switches before the first is laid out (the terminal is at SIZE): the last wins
        main.post_message(events.Resize(Size(80, 24), Size(80, 24)))
        main.post_message(events.Resize(Size(*SIZE), Size(*SIZE)))
        await until(pilot, lambda: app.screen.size == SIZE and laid_out(False), 10)
