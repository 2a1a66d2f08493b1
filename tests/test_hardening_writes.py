"""Issue 27 item 2: every write a user asks for happens, or says it did not on one line, exit
2, naming the file: `idro users forget` on a read-only or full disk (it printed "forgot ..."
and exited 0 while the preference stayed on disk and in use)."""
from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest
from test_hardening_support import REPO, idro, one_line_error, remount, tmpfs

from engine.errors import StorageError
from engine.reuse.users import UserStore

KEY = "accept-state:coke:glass"
LEARNED = f"preferences:\n  son:\n    {KEY}: can\n"


def _base(mnt: Path) -> Path:
    cases = mnt / "cases"
    shutil.copytree(REPO / "cases", cases)
    (cases / "preferences.yaml").write_text(LEARNED, encoding="utf-8")
    return cases


def _fill(mnt: Path) -> None:
    fd = os.open(mnt / "pad", os.O_WRONLY | os.O_CREAT | os.O_APPEND)
    for chunk in (b"x" * 4096, b"x"):
        try:
            while True:
                os.write(fd, chunk)
        except OSError:
            pass
    os.close(fd)


def _forget_refused(tmp_path: Path, cases: Path, cause: str) -> None:
    result = idro(tmp_path, "--cases", str(cases), "users", "forget", "son", KEY)
    line = one_line_error(result)
    assert result.returncode == 2 and result.stdout == ""
    assert str(cases / "preferences.yaml") in line and cause in line and f"cannot forget {KEY}" in line
    assert (cases / "preferences.yaml").read_text(encoding="utf-8") == LEARNED
    shown = idro(tmp_path, "--cases", str(cases), "users", "show", "son")
    assert f"{KEY} = can" in shown.stdout  # still learned, and said so


def test_forget_on_a_read_only_disk_says_it_did_not_forget(tmp_path: Path) -> None:
    with tmpfs(tmp_path / "ro", "4m") as mnt:
        cases = _base(mnt)
        remount(mnt, "ro")
        _forget_refused(tmp_path, cases, "Read-only file system")


def test_forget_on_a_full_disk_says_it_did_not_forget(tmp_path: Path) -> None:
    with tmpfs(tmp_path / "full", "1m") as mnt:
        cases = _base(mnt)
        _fill(mnt)
        _forget_refused(tmp_path, cases, "No space left on device")


def test_a_refused_forget_changes_nothing_in_the_store_either(tmp_path: Path) -> None:
    with tmpfs(tmp_path / "ro", "4m") as mnt:
        cases = _base(mnt)
        remount(mnt, "ro")
        users = UserStore(learned_path=cases / "preferences.yaml")
        with pytest.raises(StorageError, match="Read-only"):
            users.forget("son")
        assert users.get("son").preferences[KEY] == "can"  # the session still uses what is on disk


def test_a_learned_preference_the_disk_refuses_is_kept_for_the_session_and_named(tmp_path: Path) -> None:
    with tmpfs(tmp_path / "ro", "4m") as mnt:
        cases = _base(mnt)
        remount(mnt, "ro")
        users = UserStore(learned_path=cases / "preferences.yaml")
        users.set_preference("father", "accept-state:juice:glass", "bottle")
        assert users.get("father").preferences["accept-state:juice:glass"] == "bottle"
        error = str(users.write_error)
        assert error.startswith(f"{cases / 'preferences.yaml'}: ") and "Read-only" in error
        assert "\n" not in error
