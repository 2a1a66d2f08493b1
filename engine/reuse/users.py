"""The user model's profiles: the shipped household (rules/users.yaml) plus learned preferences.

Learned preferences persist in the user's state directory (preferences.yaml beside their case
base, engine.paths.default_state_dir()) and overlay the shipped ones; writes are atomic.
"""
from __future__ import annotations

import os
import tempfile
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from engine.errors import IdroError
from engine.paths import default_state_dir, rules_dir

MANNERS = ("normally", "politely", "carefully")


@dataclass(frozen=True)
class UserProfile:
    id: str
    name: str
    age: int | None
    relation: str
    preferences: Mapping[str, str] = field(default_factory=dict)
    manner: str | None = None  # overrides the user model's hand-over manner


def _read_yaml(path: Path, what: str) -> object:
    try:
        return yaml.safe_load(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise IdroError(f"cannot read {what} ({exc.strerror})", where=str(path)) from exc
    except yaml.YAMLError as exc:
        line = getattr(getattr(exc, "problem_mark", None), "line", None)
        where = f"{path}:{line + 1}" if line is not None else str(path)
        raise IdroError(f"{what} is not valid YAML; fix the syntax", where=where) from exc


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
    return UserProfile(
        id=uid,
        name=str(raw.get("name") or uid),
        age=age,
        relation=str(raw.get("relation") or ""),
        preferences={str(k): str(v) for k, v in prefs.items()},
        manner=manner,
    )


class UserStore:
    """Profiles by id; `set_preference` persists what the user model learns."""

    def __init__(self, path_shipped: Path | None = None, learned_path: Path | None = None) -> None:
        self.path_shipped = Path(path_shipped) if path_shipped else rules_dir() / "users.yaml"
        self.learned_path = (
            Path(learned_path) if learned_path else default_state_dir() / "preferences.yaml"
        )
        data = _read_yaml(self.path_shipped, "the user profiles")
        users = data.get("users") if isinstance(data, dict) else None
        if not isinstance(users, list):
            raise IdroError("expected 'users:' with a list of profiles", where=str(self.path_shipped))
        self._profiles: dict[str, UserProfile] = {}
        for raw in users:
            p = _profile(raw, str(self.path_shipped))
            if p.id in self._profiles:
                raise IdroError(f"user {p.id!r} is listed twice; keep one", where=str(self.path_shipped))
            self._profiles[p.id] = p
        self._learned = self._read_learned()

    def _read_learned(self) -> dict[str, dict[str, str]]:
        if not self.learned_path.exists():
            return {}
        data = _read_yaml(self.learned_path, "the learned preferences")
        prefs = data.get("preferences") if isinstance(data, dict) else None
        if data is None:
            return {}
        if not isinstance(prefs, dict) or not all(isinstance(v, dict) for v in prefs.values()):
            raise IdroError("expected 'preferences: {USER: {KEY: VALUE}}'; fix or delete the file",
                            where=str(self.learned_path))
        return {str(u): {str(k): str(v) for k, v in m.items()} for u, m in prefs.items()}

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
        return UserProfile(base.id, base.name, base.age, base.relation,
                           {**base.preferences, **learned}, base.manner)

    def set_preference(self, user: str, key: str, value: str) -> None:
        self.get(user)  # an unknown user is an error, not a new profile
        self._learned.setdefault(user, {})[key] = value
        self._write_learned()

    def _write_learned(self) -> None:
        path = self.learned_path
        path.parent.mkdir(parents=True, exist_ok=True)
        text = yaml.safe_dump({"preferences": self._learned}, sort_keys=True, allow_unicode=True)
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
