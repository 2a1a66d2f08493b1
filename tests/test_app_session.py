"""Issue 28's household session, replayed in one app through the pilot: several members, three
rooms and two times, with the real engine, CLIPS and MuJoCo. Each step checks what a household
member would: what the chat says, where the World pane has things and people, the context bar,
and where the keys go. After every step the World pane never shows a thing both in a room and
given to someone, nor one thing given twice."""
from __future__ import annotations

import os

os.environ["IDRO_IMAGE"] = "halfcell"  # pinned: terminal probing under pytest picks text

from pathlib import Path  # noqa: E402

import pytest  # noqa: E402
from textual import events  # noqa: E402
from textual.widgets import Input, Select  # noqa: E402

from idro_tui.app import IdroApp  # noqa: E402
from idro_tui.interaction_ui import Asked, DemonstrationWanted  # noqa: E402
from idro_tui.widgets.snapshot import SnapshotPane  # noqa: E402
from idro_tui.widgets.world import WorldPane  # noqa: E402
from tests.appsteps import started, until  # noqa: E402

pytestmark = pytest.mark.sim


def keys(text: str) -> list[str]:
    return [{" ": "space", ":": "colon"}.get(c, c) for c in text]


class Household:
    """The session's steps, as a household member takes them, and what each must leave true."""

    def __init__(self, pilot) -> None:
        self.pilot = pilot
        self.app: IdroApp = pilot.app
        self.main = pilot.app.main
        self.world = pilot.app.query_one(WorldPane)

    async def type_keys(self, text: str) -> str:
        """Type `text` as keys, wherever the focus is; what the chat's input got (cleared)."""
        for key, char in zip(keys(text), text, strict=True):
            self.app.post_message(events.Key(key, char))
        await self.pilot.pause(0.1)
        got, self.main.chat.input.value = self.main.chat.input.value, ""
        return got

    async def command(self, text: str, answer: str = "yes") -> str:
        """Send `text`, answer any question with `answer`; the run's last line in the chat."""
        main = self.main
        seen = len(main.chat.lines)
        before = main.last_done
        main.chat.input.value = text
        await main.chat.input.action_submit()
        await until(self.pilot, lambda: main.running or main.last_done is not before, 30)
        while main.running:
            self.busy_shown = True
            pending = main.interaction.pending
            if isinstance(pending, Asked):
                main.chat.input.value = answer
                await main.chat.input.action_submit()
            elif isinstance(pending, DemonstrationWanted):
                main.action_stop()
            await self.pilot.pause(0.05)
        self.status_at_end = str(self.app.query_one("#ctx-status").render())
        await until(self.pilot, lambda: not any(w.is_running for w in self.app.workers), 30)
        await self.pilot.pause()
        self.world_is_true()
        said = [ln.text for ln in main.chat.lines[seen:]]
        return "\n".join(said)

    async def speak_as(self, user: str) -> None:
        """Pick `user` in the context bar's drop-down with the keys (F2, Enter, arrows, Enter)."""
        select = self.app.query_one("#ctx-user", Select)
        await self.pilot.press("f2", "enter")
        await self.pilot.pause()
        options = [value for _, value in select._options]
        step = options.index(user) - options.index(select.value)
        await self.pilot.press(*(["down"] * step if step > 0 else ["up"] * -step), "enter")
        await until(self.pilot, lambda: self.main.context.user == user)
        await until(self.pilot, lambda: self.app.focused is self.main.chat.input)
        await until(self.pilot, lambda: not any(w.is_running for w in self.app.workers), 30)

    async def stand_in(self, room: str) -> None:
        """Say in the bar's location drop-down where the speaker is (the robot moves them)."""
        self.app.query_one("#ctx-location", Select).value = room
        await until(self.pilot, lambda: self.main.context.location == room)
        await until(self.pilot, lambda: not any(w.is_running for w in self.app.workers), 30)
        await self.pilot.pause()

    def world_lines(self) -> list[str]:
        return self.world.text().splitlines()

    def world_is_true(self) -> None:
        """No object both in a room and given to someone; none given twice; one room a person."""
        lines = self.world_lines()
        given = [ln.split(":", 1)[0].removeprefix("given ") for ln in lines if ln.startswith("given ")]
        assert len(given) == len(set(given)), lines
        rooms = {r.replace("_", " ") for r in self.main.session.robot.world_facts().rooms}
        for line in lines:
            label = next((r for r in rooms if line.startswith(f"{r} ")), None)
            if label is not None:
                here = line[len(label) + 1:]
                assert not [g for g in given if g in here], (line, given)

    def person_in(self, user: str) -> str:
        return self.main.session.robot.world_facts().people.get(user, "")

    def door_open(self, door: str) -> bool:
        return {d.id: d.open for d in self.main.session.robot.world_facts().doors}[door]


async def test_a_long_household_session_keeps_the_world_true_and_the_keys_in_the_chat(
        case_dir: Path) -> None:
    app = IdroApp(cases_dir=case_dir, clock=lambda: "12:00", user="mother", location="living_room")
    async with app.run_test(size=(160, 48)) as pilot:
        await started(pilot)
        h = Household(pilot)
        main = h.main

        # -- the mother, in the living room, at noon: a coke, the book, then a coke again ----
        await h.stand_in("living_room")
        said = await h.command("bring me a coke", answer="a can is fine")
        assert main.last_done.outcome == "success", said
        assert any("can of coke: the mother's, given at 12:00" in ln for ln in h.world_lines())
        said = await h.command("bring me the book")
        assert main.last_done.outcome == "success", said
        assert any(ln.startswith("given book: the mother's") for ln in h.world_lines()), h.world_lines()
        said = await h.command("bring me a coke")
        assert main.last_done.outcome != "success"
        assert "I gave you the only can of coke at 12:00; it is yours" in said, said
        assert "running" in h.status_at_end  # a refusal takes 50 ms: the busy sign stays a moment
        await until(pilot, lambda: "ready" in str(app.query_one("#ctx-status").render()))

        # -- the father, picked with the keys in the drop-down: his keys reach the chat -------
        await h.speak_as("father")
        assert main.context.location == "bedroom" == h.person_in("father")  # where the house has him
        assert await h.type_keys("Bring me the book") == "Bring me the book"
        said = await h.command("bring me a coke")
        assert main.last_done.outcome != "success"
        assert "the mother's" in said and "I do not take back what I gave" in said, said

        # -- a second time, typed in the time field: Enter takes it and typing goes on in the chat
        time_field = app.query_one("#ctx-time", Input)
        time_field.focus()
        await pilot.pause()
        await pilot.press(*keys("23:30"), "enter")
        await until(pilot, lambda: app.focused is main.chat.input)
        assert main.bar.time == "23:30"
        assert await h.type_keys("close the bedroom door") == "close the bedroom door"
        time_field.focus()
        await pilot.pause()
        await pilot.press("escape")  # Escape leaves the field, as it is
        await until(pilot, lambda: app.focused is main.chat.input)
        assert main.bar.time == "23:30" and not main.running

        # -- a door the user had closed stays closed behind the robot, or it says why ---------
        said = await h.command("close the bedroom door")
        assert main.last_done.outcome == "success" and not h.door_open("bedroom"), said
        said = await h.command("bring me the cup")
        assert main.last_done.outcome == "success", said
        assert not h.door_open("bedroom") or "I could not close the bedroom door" in said, said

        # -- the daughter: a room the user picks moves her there, and the chat says so --------
        await h.speak_as("daughter")
        await h.stand_in("kitchen")
        assert h.person_in("daughter") == "kitchen"
        assert main.chat.texts("note")[-1].startswith("You are in the kitchen now"), main.chat.texts("note")
        # a guide moves the context bar's location with her
        said = await h.command("take me to the living room")
        assert main.last_done.outcome == "success", said
        assert h.person_in("daughter") == "living_room"
        await until(pilot, lambda: app.query_one("#ctx-location", Select).value == "living_room")
        assert main.context.location == "living_room" == main.session.context.location
        # her next command neither puts her back in the kitchen nor brings it there
        said = await h.command("bring me the water bottle")
        assert h.person_in("daughter") == "living_room", said
        assert main.last_done.outcome == "success", said
        lines = h.world_lines()
        assert any("bottle of water: the daughter's" in ln for ln in lines), "\n".join(lines)

        # -- Ctrl+W: the house as the world file has it, in the World pane and the snapshot ----
        shown = app.query_one(SnapshotPane).count
        await pilot.press("ctrl+w")
        await until(pilot, lambda: not main.running)
        await until(pilot, lambda: not [ln for ln in h.world_lines() if ln.startswith("given")])
        await until(pilot, lambda: app.query_one(SnapshotPane).count > shown)
        assert app.query_one(SnapshotPane).label == "the world reset"
        assert h.person_in("daughter") == "" or main.context.location == h.person_in("daughter")
