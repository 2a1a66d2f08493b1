"""The panes on their own, in a bare host App, fed typed values and events."""
from __future__ import annotations

import os

os.environ["IDRO_IMAGE"] = "halfcell"  # pinned: terminal probing under pytest picks text

from textual.app import App, ComposeResult  # noqa: E402
from textual.widget import Widget  # noqa: E402

from engine import events as ev  # noqa: E402
from engine.rtdl.model import AtomicAction, Case, ContextFeature, Provenance, Recovery, SubTask  # noqa: E402
from idro_tui.widgets.case_browser import CaseBrowser  # noqa: E402
from idro_tui.widgets.chat import HistoryInput  # noqa: E402
from idro_tui.widgets.help import HelpScreen  # noqa: E402
from idro_tui.widgets.trace import TracePane  # noqa: E402


class Host(App[None]):
    def __init__(self, widget: Widget) -> None:
        super().__init__()
        self.widget = widget

    def compose(self) -> ComposeResult:
        yield self.widget


def grasp_case(case_id: str = "grasp", source: str = "hand-written") -> Case:
    acts = (AtomicAction(1, "CalculateGraspType", "cylinder"),
            AtomicAction(2, "InvokeArmMotionPlanner"),
            AtomicAction(3, "PreshapeGripper", "cylinder", Recovery("3.2", 2)))
    return Case(case_id, "Carrying", "coke", "can", "can",
                (ContextFeature("Location", "string", "kitchen"),),
                (SubTask(3, "Grasp_object", obj="coke", actions=acts),), Provenance(source))


async def test_trace_row_goes_running_failed_then_retried_and_done() -> None:
    pane = TracePane()
    async with Host(pane).run_test(size=(120, 30)) as pilot:
        await pilot.pause()
        pane.handle(ev.SubtaskEvent(3, "Grasp_object", "started", total=6))
        pane.handle(ev.ActionEvent(3, "PreshapeGripper", "started", 1, 3, "cylinder"))
        assert list(pane.statuses.values()) == ["running"]
        pane.handle(ev.ActionEvent(3, "PreshapeGripper", "failed", 1, 3, "cylinder", "no contact", 0.4))
        pane.handle(ev.RecoveryEvent(3, "PreshapeGripper", "3.2", 2, "no contact"))
        pane.handle(ev.ActionEvent(3, "PreshapeGripper", "started", 2, 3, "cylinder"))
        assert list(pane.statuses.values()) == ["failed", "recovery", "retried"]
        pane.handle(ev.ActionEvent(3, "PreshapeGripper", "completed", 2, 3, "cylinder", elapsed=0.3))
        pane.handle(ev.Adapted("needs", "typed-grasp-for-two-grippers", "Grasp -> GraspCylinder"))
        await pilot.pause()
        rows = pane.rows()
        assert rows[0] == ("✗ failed", "3.3", "PreshapeGripper", "cylinder", "1", "0.4s", "no contact")
        assert rows[1][0] == "↩ back" and rows[1][3] == "→ 3.2"
        assert rows[2][0] == "✓ done" and rows[2][4] == "2"
        assert rows[3][0] == "⚙ adapt" and rows[3][6] == "needs·typed-grasp-for-two-grippers"
        assert str(pane.query_one("#trace-subtask").render()) == "3/6 Grasp_object"


async def test_case_tree_shows_values_recovery_routes_and_marks() -> None:
    browser = CaseBrowser()
    async with Host(browser).run_test(size=(120, 30)) as pilot:
        await pilot.pause()
        bad = "bad.xml:4: unknown atomic action 'Fly'; see rules/taxonomy.yaml"
        browser.load({"grasp": grasp_case()}, [bad])
        browser.add_case(grasp_case("taught-grasp", "taught"))
        browser.mark("taught-grasp", "taught")
        browser.mark("taught-grasp", "retained")  # a taught case stays marked taught
        browser.mark("grasp", "in-use")
        await pilot.pause()
        labels = [str(n.label) for n in browser.tree.root.children]
        assert labels[0].startswith("● grasp  Carrying coke can  [kitchen]")
        assert labels[1].startswith("✎ taught taught-grasp")
        leaves = [str(leaf.label) for leaf in browser.tree.root.children[0].children[0].children]
        assert leaves == ["3.1 CalculateGraspType = cylinder", "3.2 InvokeArmMotionPlanner",
                          "3.3 PreshapeGripper = cylinder  ↩ 3.2 ×2"]
        assert "bad.xml:4" in str(browser.query_one("#case-problems").render())


async def test_history_input_recalls_earlier_entries() -> None:
    inp = HistoryInput()
    async with Host(inp).run_test(size=(80, 10)) as pilot:
        await pilot.pause()
        inp.focus()
        inp.remember("teach: water the plant")
        inp.remember("go to the kitchen")
        await pilot.press("up")
        assert inp.value == "go to the kitchen"
        await pilot.press("up", "up")
        assert inp.value == "teach: water the plant"
        await pilot.press("down", "down")
        assert inp.value == ""


async def test_help_screen_opens_and_closes_on_escape() -> None:
    host = Host(Widget())
    async with host.run_test(size=(120, 40)) as pilot:
        await pilot.pause()
        host.push_screen(HelpScreen())
        await pilot.pause()
        assert isinstance(host.screen, HelpScreen)
        await pilot.press("escape")
        await pilot.pause()
        assert not isinstance(host.screen, HelpScreen)


async def test_pasting_several_lines_enters_each_as_its_own_step() -> None:
    from textual import events, on
    from textual.widgets import Input

    got: list[str] = []

    class PasteHost(Host):
        @on(Input.Submitted)
        def _got(self, event: Input.Submitted) -> None:
            got.append(event.value)

    inp = HistoryInput()
    async with PasteHost(inp).run_test(size=(80, 10)) as pilot:
        await pilot.pause()
        inp.focus()
        inp.post_message(events.Paste("find the watering can\ngrasp it\n\ngo to the plant\n"))
        await pilot.pause()
        assert got == ["find the watering can", "grasp it", "go to the plant"]
        inp.post_message(events.Paste("one line only"))
        await pilot.pause()
        assert inp.value == "one line only" and len(got) == 3


async def test_trace_shows_the_highlighted_row_whole_with_why() -> None:
    """At 160 columns the note column cuts `user·handover-normally-for-youn`: the row under the
    cursor is shown whole below the table, with the rule's reason."""
    pane = TracePane()
    async with Host(pane).run_test(size=(100, 20)) as pilot:
        await pilot.pause()
        pane.handle(ev.Adapted("user", "handover-normally-for-adult", "6.1 HandOver := normally",
                               why="father is 45 years old: no polite manner needed"))
        pane.handle(ev.Adapted("task", "prefer-fresh-sighting", "skip 1 Find_object",
                               why="vision saw the coke in the kitchen 66.52000000000255 s ago"))
        await pilot.pause()
        assert pane.detail().startswith("⚙ adapt task·prefer-fresh-sighting  skip 1 Find_object")
        assert pane.detail().endswith("in the kitchen 67 s ago")
        pane.table.move_cursor(row=0)
        await pilot.pause()
        assert "user·handover-normally-for-adult" in pane.detail()
        assert "father is 45 years old" in pane.detail()


async def test_a_filter_that_matches_no_case_says_so() -> None:
    browser = CaseBrowser()
    async with Host(browser).run_test(size=(80, 20)) as pilot:
        await pilot.pause()
        browser.load({"grasp": grasp_case(), "other": grasp_case("other")})
        empty = browser.query_one("#case-empty")
        assert not empty.display
        browser.query_one("#case-filter").value = "xyzzy"
        await pilot.pause()
        assert empty.display
        assert str(empty.render()) == "no case matches 'xyzzy'; clear the filter to see all 2"
        browser.query_one("#case-filter").value = "grasp"
        await pilot.pause()
        assert not empty.display


async def test_chat_rounds_long_numbers_for_people() -> None:
    from idro_tui.widgets.chat import ChatPane

    chat = ChatPane()
    async with Host(chat).run_test(size=(80, 20)) as pilot:
        await pilot.pause()
        chat.add("robot", "vision saw the coke in the kitchen 66.52000000000255 s ago")
        chat.add("note", "closest case bring-glass-of-coke (distance 0.129)")
        assert chat.texts() == ["vision saw the coke in the kitchen 67 s ago",
                                "closest case bring-glass-of-coke (distance 0.129)"]


async def test_trace_shows_a_repair_with_its_rule_why_and_the_plans_diff() -> None:
    pane = TracePane()
    async with Host(pane).run_test(size=(120, 20)) as pilot:
        await pilot.pause()
        pane.handle(ev.Replanned("search-nearest-unsearched-room", "the coke is not where the world "
                                 "model has it", "search the bedroom for the coke", "1.2",
                                 rebound=("1 Find_object target kitchen -> bedroom",)))
        await pilot.pause()
        row = pane.rows()[0]
        assert row[0] == "⟳ repair" and row[1] == "1.2" and row[6] == "task·search-nearest-unsearched-room"
        assert "search the bedroom for the coke" in pane.detail()
        assert "1 Find_object target kitchen -> bedroom" in pane.detail()


def _texts(strips) -> list[str]:  # noqa: ANN001 - textual Strips
    return ["".join(seg.text for seg in strip).rstrip() for strip in strips]


async def test_chat_log_rewrapped_after_a_resize_is_whole_and_in_order() -> None:
    """A resize wraps the newest lines at once and the older ones between frames: once done,
    the log is what wrapping every message at the new width gives, lines written meanwhile
    included, the oldest dropped past its limit, and the view still at the end."""
    from idro_tui.widgets.chat import SHOWN, ChatPane

    pane = ChatPane()
    async with Host(pane).run_test(size=(120, 30)) as pilot:
        await pilot.pause()
        for n in range(SHOWN - 20):
            pane.add("note" if n % 3 else "robot", f"message {n} " + "word " * (n % 17))
        await pilot.pause()
        log = pane.log_view
        await pilot.resize_terminal(70, 30)
        await pilot.pause()
        assert log.lines and log.scroll_y == log.max_scroll_y
        for n in range(SHOWN - 20, SHOWN + 30):  # written while the older lines are wrapped
            pane.add("note", f"message {n} " + "word " * (n % 17))
        for _ in range(200):
            if not log._pending:
                break
            await pilot.pause(0.02)
        assert not log._pending
        whole = [strip for item in log._items for strip in log._render(item)]
        assert _texts(log.lines) == _texts(whole)
        assert len(log._items) == SHOWN and "message 30 " in _texts(log.lines)[0]
        await pilot.pause()  # the scroll to the end is done after the next refresh
        assert log.scroll_y == log.max_scroll_y
