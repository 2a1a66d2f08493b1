"""The household: who is speaking and from which room (the context bar, the palette's "Switch
user"), the sim placing or moving them in workers, and what is learned about them (F5).
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import replace
from pathlib import Path

from textual import on, work

from engine.errors import IdroError
from idro_tui import wording
from idro_tui.main_screen.base import ScreenPart
from idro_tui.messages import Forgotten, SpeakerMoved, UserPlaced
from idro_tui.session_api import AppSession
from idro_tui.widgets.context_bar import ContextBar
from idro_tui.widgets.preferences import PreferencesScreen


class Household(ScreenPart):
    """The speaker and their context; calls `_refresh_world` (world_view) and `_to_chat`
    (layout)."""

    def _names(self) -> dict[str, str]:
        """Each household member's id -> the name the house calls them, the speaker as 'you'."""
        names = {}
        if self.session is not None:
            names = {uid: self.session.users.get(uid).name for uid in self.session.users.ids()}
        names[self.context.user] = "you"
        return names

    @on(ContextBar.Changed)
    def _context_changed(self, msg: ContextBar.Changed) -> None:
        if msg.field == "user":
            if msg.value != self.context.user:  # a Select posts its first value on mount too
                self.switch_user(msg.value)
        elif msg.field == "location":
            if msg.value != self.context.location:  # not a Select's first value, nor the bar
                self.move_speaker(msg.value)        # following the speaker
        else:
            self._set_context(msg.field, msg.value)

    @on(ContextBar.Rejected)
    def _context_rejected(self, msg: ContextBar.Rejected) -> None:
        self.chat.add("error", msg.why)

    @on(ContextBar.Left)
    def _context_left(self) -> None:
        """A choice made in the bar (or the time entered, or Escape): typing goes on in the chat."""
        self._to_chat()

    def _set_context(self, field: str, value: str) -> bool:
        """Change the user, time or noise in the app and the session (no sim call: at once);
        False when the session refused. A location moves the speaker: `move_speaker`."""
        if self.session is not None and field != "time":
            try:
                self.session.set_context(**{field: value})
            except IdroError as exc:
                self.chat.add("error", str(exc))
                return False
        self.context = replace(self.context, **{field: value})
        return True

    def move_speaker(self, room: str) -> None:
        """The user said the speaker is in `room`: the session places them there, in a worker
        (the sim does it; on the UI thread it stalled the loop), and the chat says so. A command
        sent meanwhile waits for it (`_session_calls`)."""
        self.context = replace(self.context, location=room)
        if self.session is not None:
            self._moving = (self.context.user, room)
            self._place_speaker(self.session, self.context.user, room)

    @work(thread=True, exit_on_error=False, group="context")
    def _place_speaker(self, session: AppSession, user: str, room: str) -> None:
        with self._session_calls:
            try:
                session.set_context(location=room)
            except IdroError as exc:
                self.post_message(SpeakerMoved(user, room, str(exc)))
                return
        self.post_message(SpeakerMoved(user, room))

    @on(SpeakerMoved)
    def _speaker_moved(self, msg: SpeakerMoved) -> None:
        self._moving = None
        if msg.error:
            self.chat.add("error", msg.error)
            if self.session is not None and msg.room == self.context.location:
                self.follow_speaker(self.session.context.location)  # where the session has them
            return
        self.chat.add("note", wording.moved(self._names().get(msg.user, "you"), msg.room))
        if self.session is not None and not self.running:
            self._refresh_world(self.session)

    def switch_user(self, user: str) -> None:
        """Let `user` speak: the context bar's dropdown and the palette's "Switch user" both
        come here. Where they are is the world's to say (a worker asks the sim)."""
        bar = self.bar
        if not self._set_context("user", user):
            bar.set_user(self.context.user)
            return
        bar.set_user(user)
        if self.session is None:
            self._say_speaker(user, placed=False)
        else:
            self._place_user(self.session, user)

    @work(thread=True, exclusive=True, exit_on_error=False, group="user")
    def _place_user(self, session: AppSession, user: str) -> None:
        """Where the world has the new speaker: the context's location (sim calls: a worker)."""
        room = session.robot.world_facts().people.get(user, "")
        if room and room != session.context.location:
            with self._session_calls:
                session.set_context(location=room)  # they are there: nobody moves
        self.post_message(UserPlaced(user, room))

    @on(UserPlaced)
    def _user_placed(self, msg: UserPlaced) -> None:
        if msg.user != self.context.user:
            return  # switched again meanwhile: the later switch speaks
        if msg.room and msg.room != self.context.location:
            self.context = replace(self.context, location=msg.room)
            self.bar.set_location(msg.room)
        self._say_speaker(msg.user, placed=bool(msg.room) and msg.room == self.context.location)
        if self.session is not None:
            self._refresh_world(self.session)

    def follow_speaker(self, room: str, user: str = "") -> None:
        """The session moved the speaker (guided them to another room, or placed them where the
        user said): the context bar follows them."""
        if user and user != self.context.user:
            return
        if room and room != self.context.location:
            self.context = replace(self.context, location=room)
            self.bar.set_location(room)

    def _say_speaker(self, user: str, placed: bool) -> None:
        name = self.session.users.get(user).name if self.session is not None else user
        where = self.context.location.replace("_", " ")
        if not where:
            self.chat.add("note", f"{name} is speaking; the house does not place them: "
                                  "set the location above")
        elif placed:
            self.chat.add("note", f"{name} is speaking from the {where}")
        else:
            self.chat.add("note", f"{name} is speaking from the {where} (not in the house yet: "
                                  "the robot will find them there)")

    def action_show_preferences(self) -> None:
        if self.session is None:
            self.chat.add("note", "starting the engine…; what I know about you shows once it runs")
            return
        users = self.session.users
        user = self.context.user
        self.app.push_screen(PreferencesScreen(users.get(user), users.learned(user),
                                               _short(users.path_shipped)))

    def forget(self, user: str, key: str | None) -> None:
        """F5's Forget (the screen's message reaches the app, which hands it here)."""
        if self.session is not None:
            self._forget_in_store(self.session, user, key)

    @work(thread=True, exclusive=True, exit_on_error=False, group="prefs")
    def _forget_in_store(self, session: AppSession, user: str, key: str | None) -> None:
        """The store's own forget (as `idro users forget`): it writes preferences.yaml."""
        try:
            keys = session.users.forget(user, key)
        except IdroError as exc:
            self.post_message(Forgotten(user, [], str(exc)))
            return
        self.post_message(Forgotten(user, keys))

    @on(Forgotten)
    def _forgotten(self, msg: Forgotten) -> None:
        if msg.error:
            note = msg.error
            self.chat.add("error", msg.error)
        else:
            note = wording.forgotten(msg.user, msg.keys)
            self.chat.add("note", note)
        screen = self.app.screen
        if isinstance(screen, PreferencesScreen) and self.session is not None:
            users = self.session.users
            screen.show(users.get(msg.user), users.learned(msg.user), note)

    def user_ids(self) -> Iterable[str]:
        return self.session.users.ids() if self.session is not None else [self.context.user]


def _short(path: Path) -> str:
    """A path as the help and the screens say it: relative to the repository when inside it."""
    try:
        return str(Path(path).resolve().relative_to(Path(__file__).resolve().parent.parent))
    except ValueError:
        return str(path)
