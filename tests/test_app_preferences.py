"""What the robot knows about the user speaking (F5): shown with its source, and forgotten."""
from __future__ import annotations

import os

os.environ["IDRO_IMAGE"] = "halfcell"  # pinned: terminal probing under pytest picks text

from pathlib import Path  # noqa: E402

import pytest  # noqa: E402
from textual.widgets import DataTable  # noqa: E402

from engine.reuse.users import UserStore  # noqa: E402
from idro_tui.app import IdroApp  # noqa: E402
from idro_tui.messages import RunFinished  # noqa: E402
from idro_tui.widgets.preferences import PreferencesScreen  # noqa: E402
from tests.appsteps import started, until  # noqa: E402

pytestmark = pytest.mark.sim
SIZE = (160, 48)
KEY = "accept-state:coke:glass"
SOURCE = "rule ask-when-object-state-differs, 12:03, 'Bring me a coke'"




def cells(screen: PreferencesScreen) -> list[list[str]]:
    table = screen.query_one(DataTable)
    return [[str(c) for c in table.get_row_at(i)] for i in range(table.row_count)]


async def test_f5_lists_a_learned_preference_with_its_source_and_forgets_it(case_dir: Path) -> None:
    app = IdroApp(cases_dir=case_dir, clock=lambda: "12:00")
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        app.main.session.users.set_preference("father", KEY, "can", SOURCE)
        await pilot.press("f5")
        await until(pilot, lambda: isinstance(app.screen, PreferencesScreen))
        screen = app.screen
        await pilot.pause()
        assert screen.learned_keys() == [KEY]
        assert ["you accept a can when you ask for a glass of coke", f"learned: {SOURCE}"] in cells(screen)

        await pilot.press("d")  # the cursor is on the learned row, listed first
        await until(pilot, lambda: not screen.learned_keys())
        assert "you accept a can when you ask for a glass of coke" not in [row[0] for row in cells(screen)]
        assert app.main.session.users.learned("father") == []
        on_disk = UserStore(learned_path=case_dir / "preferences.yaml")
        assert on_disk.learned("father") == []  # the store's file, as `idro users show` reads it
        assert any("I forgot 1 thing I had learned about father" in t for t in app.main.chat.texts("note"))

        await pilot.press("escape")
        await until(pilot, lambda: not isinstance(app.screen, PreferencesScreen))


async def test_forget_all_empties_the_speakers_learned_preferences(case_dir: Path) -> None:
    app = IdroApp(cases_dir=case_dir, clock=lambda: "12:00")
    async with app.run_test(size=SIZE) as pilot:
        await started(pilot)
        users = app.main.session.users
        users.set_preference("father", KEY, "can", SOURCE)
        users.set_preference("father", "accept-state:water:glass", "bottle", "")
        users.set_preference("son", KEY, "can", SOURCE)
        app.main.action_show_preferences()
        await until(pilot, lambda: isinstance(app.screen, PreferencesScreen))
        await pilot.pause()
        assert any(row[1] == "learned: no record of where" for row in cells(app.screen))
        await pilot.click("#prefs-forget-all")
        await until(pilot, lambda: not app.screen.learned_keys())
        assert users.learned("father") == [] and [k for k, _, _ in users.learned("son")] == [KEY]
        note = str(app.screen.query_one("#prefs-note").render())
        assert "I forgot 2 things I had learned about father" in note


async def test_a_forget_or_a_preference_the_disk_refuses_is_said_in_one_line_naming_the_file(
        tmp_path: Path) -> None:
    """Issue 27: a refused write is not shown as saved. On a read-only disk, F5's Forget says in
    one line that it could not forget, naming preferences.yaml, and the preference stays; a
    preference learned in a run is remembered for the session and the chat says it was not saved."""
    import shutil

    from tests.test_hardening_support import remount, tmpfs

    with tmpfs(tmp_path / "ro", "8m") as mnt:
        cases = mnt / "cases"
        shutil.copytree(Path(__file__).resolve().parent.parent / "cases", cases)
        file = cases / "preferences.yaml"
        file.write_text(f"preferences:\n  father:\n    {KEY}: can\n", encoding="utf-8")
        app = IdroApp(cases_dir=cases, clock=lambda: "12:00")
        async with app.run_test(size=SIZE) as pilot:
            await started(pilot)
            remount(mnt, "ro")
            await pilot.press("f5")
            await until(pilot, lambda: isinstance(app.screen, PreferencesScreen))
            await pilot.pause()
            await pilot.press("d")
            await until(pilot, lambda: app.main.chat.texts("error"))
            said = app.main.chat.texts("error")[-1]
            assert str(file) in said and "Read-only" in said and f"cannot forget {KEY}" in said, said
            assert "\n" not in said and not any("I forgot" in t for t in app.main.chat.texts("note"))
            assert app.screen.learned_keys() == [KEY]  # still learned, and shown so
            assert app.main.session.users.learned("father")[0][0] == KEY
            await pilot.press("escape")
            await until(pilot, lambda: not isinstance(app.screen, PreferencesScreen))

            users = app.main.session.users
            users.set_preference("father", "accept-state:juice:glass", "bottle", SOURCE)  # as a run does
            app.main.post_message(RunFinished(None))  # and the run ends
            await until(pilot, lambda: len(app.main.chat.texts("error")) == 2)
            said = app.main.chat.texts("error")[-1]
            assert said.startswith("Not saved, only remembered until you quit: ") and str(file) in said
            assert users.get("father").preferences["accept-state:juice:glass"] == "bottle"
        remount(mnt, "rw")
