"""The user model's profiles: the shipped household (rules/users.yaml) plus learned preferences.

Learned preferences persist in the user's state directory (preferences.yaml beside their case
base, engine.paths.default_state_dir()) and overlay the shipped ones; writes are atomic.
"""
from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import yaml

from engine.errors import IdroError, StorageError
from engine.files import locked_directory, storage_error
from engine.paths import default_state_dir, rules_dir
from engine.yamlfile import bounded, read_yaml_file

MANNERS = ("normally", "politely", "carefully")


@dataclass(frozen=True)
class UserProfile:
    id: str
    name: str
    age: int | None
    relation: str
    preferences: Mapping[str, str] = field(default_factory=dict)
    manner: str | None = None  # overrides the user model's hand-over manner
    sex: str = ""  # m | f | "" (unknown)
    spouse: str = ""  # the household graph (engine/understand/kinship.py reads it)
    parents: tuple[str, ...] = ()


def _read_yaml(path: Path, what: str) -> object:
    """A regular UTF-8 file, bounded aliases, no key twice (engine/yamlfile.py)."""
    return read_yaml_file(path, what=what)


def _profile(raw: object, where: str) -> UserProfile:
    if not isinstance(raw, dict) or not isinstance(raw.get("id"), str) or not raw["id"]:
        raise IdroError("each user needs an 'id' (e.g. {id: son, age: 20, ...})", where=where)
    uid = raw["id"]
    age = raw.get("age")
    if age is not None and (isinstance(age, bool) or not isinstance(age, int) or age < 0):
        raise IdroError(f"user {uid!r}: age must be a whole number of years or null", where=where)
    prefs = raw.get("preferences") or {}
    if not isinstance(prefs, dict):
        raise IdroError(f"user {uid!r}: preferences must map a key to a value", where=where)
    manner = raw.get("manner")
    if manner is not None and manner not in MANNERS:
        raise IdroError(f"user {uid!r}: manner must be one of {', '.join(MANNERS)}", where=where)
    sex = str(raw.get("sex") or "")
    if sex not in ("", "m", "f"):
        raise IdroError(f"user {uid!r}: sex must be m or f (or left out)", where=where)
    parents = raw.get("parents") or ()
    if not isinstance(parents, list | tuple) or not all(isinstance(x, str) for x in parents):
        raise IdroError(f"user {uid!r}: parents must be a list of user ids", where=where)
    return UserProfile(
        sex=sex,
        spouse=str(raw.get("spouse") or ""),
        parents=tuple(parents),
        id=uid,
        name=str(raw.get("name") or uid),
        age=age,
        relation=str(raw.get("relation") or ""),
        preferences={str(k): str(v) for k, v in prefs.items()},
        manner=manner,
    )


def read_profiles(path: Path | None = None) -> dict[str, UserProfile]:
    """The household's profiles by id, as rules/users.yaml (or `path`) writes them."""
    path = Path(path) if path else rules_dir() / "users.yaml"
    data = _read_yaml(path, "the user profiles")
    users = data.get("users") if isinstance(data, dict) else None
    if not isinstance(users, list):
        raise IdroError("expected 'users:' with a list of profiles", where=str(path))
    profiles: dict[str, UserProfile] = {}
    for raw in users:
        p = _profile(raw, str(path))
        if p.id in profiles:
            raise IdroError(f"user {p.id!r} is listed twice; keep one", where=str(path))
        profiles[p.id] = p
    return profiles


class UserStore:
    """Profiles by id; `set_preference` persists what the user model learns."""

    def __init__(self, path_shipped: Path | None = None, learned_path: Path | None = None) -> None:
        self.path_shipped = Path(path_shipped) if path_shipped else rules_dir() / "users.yaml"
        self.learned_path = (
            Path(learned_path) if learned_path else default_state_dir() / "preferences.yaml"
        )
        self._profiles = read_profiles(self.path_shipped)
        self._sources: dict[str, dict[str, str]] = {}  # user -> key -> where it was learned
        self._learned = self._read_learned()
        #: The last write of the learned preferences the disk refused (None: all landed).
        self.write_error: StorageError | None = None

    def _read_learned(self) -> dict[str, dict[str, str]]:
        learned, self._sources = self._read_file()
        return learned

    def _read_file(self) -> tuple[dict[str, dict[str, str]], dict[str, dict[str, str]]]:
        """(preferences, sources) as preferences.yaml holds them now."""
        if not os.path.lexists(self.learned_path):
            return {}, {}
        # Kept beside the case base, so found there, not named by the user: a link is refused.
        data = read_yaml_file(self.learned_path, what="the learned preferences", follow=False)
        if data is None:
            return {}, {}
        where = str(self.learned_path)
        if not isinstance(data, dict) or set(data) - {"preferences", "sources"}:
            raise IdroError("expected 'preferences: {USER: {KEY: VALUE}}' (and 'sources:'); fix or "
                            "delete the file", where=where)
        return _by_user(data.get("preferences"), "preferences", where), \
            _by_user(data.get("sources"), "sources", where)

    def _update(self, change: Callable[[dict[str, dict[str, str]], dict[str, dict[str, str]]], None],
                *, doing: str = "") -> None:
        """Apply `change` to the learned preferences on disk, read-modify-written under a lock
        on its directory (another process's preference learned meanwhile is kept), and here.

        A write the disk refuses is one StorageError line naming the file. With `doing` (a
        forget the user asked for) it is raised and nothing changes, here or on disk;
        without it (a preference learned in a run) the change is kept for this session and
        the error in `write_error`, which the front ends report at the end."""
        if not doing:
            change(self._learned, self._sources)
        path = self.learned_path
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            with locked_directory(path.parent):
                learned, sources = self._read_file()
                change(learned, sources)
                _remove_stale_temps(path.parent)
                self._write_learned(learned, sources)
                self._learned, self._sources = learned, sources
            return
        except StorageError as exc:
            cause = str(exc).removeprefix(f"{exc.where}: ")
        except OSError as exc:
            cause = str(storage_error(path, exc, "save the learned preferences")).removeprefix(f"{path}: ")
        error = StorageError(f"{doing}: {cause}" if doing else cause, where=str(path))
        if doing:
            raise error
        self.write_error = error

    def ids(self) -> list[str]:
        return list(self._profiles)

    def get(self, user_id: str) -> UserProfile:
        base = self._profiles.get(user_id)
        if base is None:
            raise IdroError(f"unknown user {user_id!r}; known users: {', '.join(self._profiles)} "
                            f"(profiles are in {self.path_shipped})")
        learned = self._learned.get(user_id)
        if not learned:
            return base
        return replace(base, preferences={**base.preferences, **learned})

    def set_preference(self, user: str, key: str, value: str, source: str = "") -> None:
        """Learn (and persist) a preference; `source` says where it came from (rule, when, command)."""
        self.get(user)  # an unknown user is an error, not a new profile

        def change(learned: dict[str, dict[str, str]], sources: dict[str, dict[str, str]]) -> None:
            learned.setdefault(user, {})[key] = value
            if source:
                sources.setdefault(user, {})[key] = source
        self._update(change)

    def learned(self, user: str) -> list[tuple[str, str, str]]:
        """What the user model learned about `user`: (key, value, where it came from), by key."""
        self.get(user)
        sources = self._sources.get(user, {})
        return [(k, v, sources.get(k, "")) for k, v in sorted(self._learned.get(user, {}).items())]

    def forget(self, user: str, key: str | None = None) -> list[str]:
        """Forget one learned preference (or all of `user`'s); returns the keys forgotten. A
        preference written in the users file is not learned and cannot be forgotten here."""
        profile = self.get(user)
        mine = self._learned.get(user, {})
        if key is not None and key not in mine:
            shipped = (" (it is written in the users file; edit it there)"
                       if key in profile.preferences else "")
            known = ", ".join(sorted(mine)) or "none"
            raise IdroError(f"{user} has no learned preference {key!r}{shipped}; learned: {known}")
        keys = [key] if key is not None else sorted(mine)

        def change(learned: dict[str, dict[str, str]], sources: dict[str, dict[str, str]]) -> None:
            for k in keys:
                learned.get(user, {}).pop(k, None)
                sources.get(user, {}).pop(k, None)
            if not learned.get(user):
                learned.pop(user, None)
                sources.pop(user, None)
        if keys:
            self._update(change, doing=f"cannot forget {', '.join(keys)} for {user}")
        return keys

    def _write_learned(self, learned: dict[str, dict[str, str]], sources: dict[str, dict[str, str]]) -> None:
        path = self.learned_path
        data: dict[str, Any] = {"preferences": learned}
        if sources:
            data["sources"] = sources
        text = yaml.safe_dump(data, sort_keys=True, allow_unicode=True)
        fd, tmp = tempfile.mkstemp(prefix=".preferences.", suffix=".tmp", dir=path.parent)
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as out:
                out.write(text)
                out.flush()
                os.fsync(out.fileno())
            os.replace(tmp, path)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
        try:  # make the rename itself durable
            dir_fd = os.open(path.parent, os.O_RDONLY)
        except OSError:
            return
        try:
            os.fsync(dir_fd)
        finally:
            os.close(dir_fd)


def _by_user(section: object, name: str, where: str) -> dict[str, dict[str, str]]:
    """`{USER: {KEY: VALUE}}`, every user and key text, every value a plain scalar."""
    if section is None:
        return {}

    def bad(field: str, problem: str) -> IdroError:
        return IdroError(f"{field}: {problem}; fix or delete the file", where=where)

    if not isinstance(section, dict):
        raise bad(name, f"must map a user to {{KEY: VALUE}}, not {bounded(section)}")
    out: dict[str, dict[str, str]] = {}
    for user, learned in section.items():
        if not isinstance(user, str) or not user:
            raise bad(name, f"user {bounded(user)} must be a profile id")
        if not isinstance(learned, dict):
            raise bad(f"{name}.{_part(user)}", f"must map a key to a value, not {bounded(learned)}")
        for key, value in learned.items():
            if not isinstance(key, str) or not key:
                raise bad(f"{name}.{_part(user)}", f"key {bounded(key)} must be text")
            field = f"{name}.{_part(user)}.{_part(key)}"
            if isinstance(value, dict | list) or value is None:
                raise bad(field, f"must be a plain value, not {bounded(value)}")
            if not isinstance(value, str):  # the product writes text: YAML read `true`, `.nan`
                raise bad(field, f"must be text, not {bounded(value)} (YAML reads it as a "
                          f"{type(value).__name__}); put it in quotes")
        out[user] = dict(learned)
    return out


def _part(value: object) -> str:
    """A field path's part: as written when plain, else a bounded repr (no raw line breaks)."""
    text = str(value)
    return text if len(text) <= 40 and text.isprintable() and " " not in text else bounded(value)


def _remove_stale_temps(directory: Path) -> None:
    """Temp files of preference writers that died (the lock is held: none is mid-write)."""
    with os.scandir(directory) as entries:
        stale = [e.name for e in entries if e.name.startswith(".preferences.") and e.name.endswith(".tmp")]
    for name in stale:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(directory / name)
