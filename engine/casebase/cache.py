"""A cache of parsed case files, `<casebase>/.index/cases.pickle`, so that a session over a
large case base starts without parsing and validating every file again.

Each entry is keyed by its file's (mtime_ns, size, inode, ctime_ns): a file that changed is
parsed again, even when an in-place edit kept its size and put its mtime back (the ctime
cannot be put back). The cache as a whole carries a fingerprint of what decides how a file parses (the
value classes, the reader, the validator, the schema, the taxonomy's names) and the case
base's directory; a cache with another fingerprint, or one that does not unpickle, is
ignored and rebuilt. Unpickling admits only the case value classes, so a planted cache
cannot run code. `.index` is used only when it is a real directory: a symbolic link there
is never followed (the cache would otherwise write, and clean temp files, where it points).
"""

from __future__ import annotations

import contextlib
import errno
import hashlib
import io
import os
import pickle
import secrets
import stat
from array import array
from collections.abc import Callable
from dataclasses import fields, is_dataclass, replace
from pathlib import Path
from typing import Any, NamedTuple

from engine.files import fsync_dir, open_directory
from engine.rtdl import io as rtdl
from engine.rtdl import model, validate
from engine.rtdl.model import Case
from engine.rtdl.taxonomy import Taxonomy
from engine.rtdl.validate import Problem

CACHE_DIR = ".index"
CACHE_FILE = "cases.pickle"
#: Bumped when the cache's layout changes.
FORMAT = 2

Stamp = tuple[int, int, int, int]  # st_mtime_ns, st_size, st_ino, st_ctime_ns
STAMP_LEN = 4

__all__ = ["fsync_dir", "stamp_of", "write_atomically", "remove_stale_temps"]


def stamp_of(st: os.stat_result) -> Stamp:
    """What tells that a file changed since it was read."""
    return (st.st_mtime_ns, st.st_size, st.st_ino, st.st_ctime_ns)


#: One case file as last read: its stamp, its case (None when invalid) and its problems.
#: A plain tuple, not a class: 100k of them unpickle several times faster.
Entry = tuple[Stamp, "Case | None", tuple[Problem, ...]]


class Cached(NamedTuple):
    """What the cache holds: every file's entry, and the problems found between the files."""

    entries: dict[str, Entry]
    between: list[Problem]


_ALLOWED = {
    (cls.__module__, cls.__name__)
    for cls in (
        model.ContextFeature,
        model.Recovery,
        model.AtomicAction,
        model.SubTask,
        model.AdaptationRecord,
        model.Provenance,
        *([model.Use] if hasattr(model, "Use") else []),
        model.Case,
        Problem,
    )
}


class _Unpickler(pickle.Unpickler):
    def find_class(self, module: str, name: str) -> Any:
        if (module, name) not in _ALLOWED:
            raise pickle.UnpicklingError(f"{module}.{name} is not a case value class")
        return super().find_class(module, name)


def fingerprint(taxonomy: Taxonomy) -> str:
    """What a cached entry depends on besides its file: change any of it and the cache is rebuilt."""
    h = hashlib.sha256(f"format {FORMAT}\n".encode())
    for module in (model, rtdl, validate):
        h.update(Path(module.__file__ or "").read_bytes())
    h.update(validate.SCHEMA_PATH.read_bytes())
    h.update("\n".join(sorted(taxonomy.actions)).encode())
    h.update(b"\0")
    h.update("\n".join(sorted(taxonomy.subtasks)).encode())
    return h.hexdigest()


def cache_path(directory: Path) -> Path:
    return Path(directory) / CACHE_DIR / CACHE_FILE


def _open_index(directory: Path, *, create: bool) -> int | None:
    """A descriptor of `<directory>/.index`, never through a symbolic link; None when missing
    (or when it is anything but a real directory)."""
    base = open_directory(directory)
    try:
        if create:
            with contextlib.suppress(FileExistsError):
                os.mkdir(CACHE_DIR, 0o755, dir_fd=base)
        try:
            return open_directory(CACHE_DIR, follow=False, dir_fd=base)
        except OSError as exc:
            if exc.errno in (errno.ENOENT, errno.ELOOP, errno.ENOTDIR):
                return None
            raise
    finally:
        os.close(base)


def _read_index_file(directory: Path) -> bytes | None:
    folder = _open_index(directory, create=False)
    if folder is None:
        return None
    try:
        fd = os.open(CACHE_FILE, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK | os.O_CLOEXEC,
                     dir_fd=folder)
    finally:
        os.close(folder)
    with os.fdopen(fd, "rb") as f:
        if not stat.S_ISREG(os.fstat(f.fileno()).st_mode):
            return None
        return f.read()


def read_cache(directory: Path, key: str) -> Cached | None:
    """The cached entries by file name, or None when the cache is missing, corrupt or stale."""
    try:
        data = _read_index_file(directory)
        if data is None:
            return None
        header, names, stamps, cases, problems, between = _Unpickler(io.BytesIO(data)).load()
        if header != (FORMAT, key, str(directory)):
            return None
        flat = array("q")
        flat.frombytes(stamps)
        n = STAMP_LEN
        quads = zip(*(flat[i::n] for i in range(n)), strict=True)
        none: tuple[Problem, ...] = ()
        entries = {
            name: (stamp, case, problems.get(name, none))
            for name, stamp, case in zip(names, quads, cases, strict=True)
        }
        return Cached(entries, list(between))
    except Exception:  # missing, truncated, foreign or planted: start afresh
        return None


def write_cache(directory: Path, key: str, cached: Cached, fresh: set[str] | None = None) -> bool:
    """Replace the cache atomically; False (and no cache) when the directory is not writable.

    `fresh` names the entries parsed since the cache was read (None: all of them); only
    those are interned. Call it holding the case base's lock: a temp file seen under the
    lock is then stale. A `.index` that is not a real directory (a planted symbolic link) is
    left alone: no cache is written."""
    shared: dict[Any, Any] = {}
    names = list(cached.entries)
    flat = array("q", (n for stamp, _, _ in cached.entries.values() for n in stamp))
    # Equal sub-trees (sub-tasks, actions, features) are stored once: a far smaller file that
    # unpickles several times faster, and the loaded cases share them in memory too.
    cases = [
        _intern(case, shared) if fresh is None or name in fresh else case
        for name, (_, case, _) in cached.entries.items()
    ]
    problems = {name: found for name, (_, _, found) in cached.entries.items() if found}
    body = ((FORMAT, key, str(directory)), names, flat.tobytes(), cases, problems, tuple(cached.between))
    try:
        folder = _open_index(Path(directory), create=True)
    except OSError:
        return False
    if folder is None:
        return False
    try:
        remove_stale_temps(folder, owned=is_cache_temp)
        write_atomically(Path(directory) / CACHE_DIR / CACHE_FILE,
                         pickle.dumps(body, protocol=pickle.HIGHEST_PROTOCOL), dir_fd=folder)
    except OSError:
        return False
    finally:
        os.close(folder)
    return True


def _intern(value: Any, shared: dict[Any, Any]) -> Any:
    if isinstance(value, tuple):
        value = tuple(_intern(v, shared) for v in value)
    elif is_dataclass(value) and not isinstance(value, type):
        changes = {}
        for f in fields(value):
            old = getattr(value, f.name)
            new = _intern(old, shared)
            if new is not old:
                changes[f.name] = new
        if changes:
            value = replace(value, **changes)
        if isinstance(value, Case):
            return value  # ids are unique: nothing to share
    elif not isinstance(value, str):
        return value
    return shared.setdefault(value, value)


# ---- atomic files ---------------------------------------------------------------------------
TEMP_SUFFIX = ".tmp"


def write_atomically(path: Path, data: bytes, *, dir_fd: int | None = None) -> None:
    """Write `data` to `path` so a reader sees the old file or the whole new one, never a part,
    and the new one survives a crash once this returns. The temp file is dot-prefixed
    (never loaded as a case), ends in TEMP_SUFFIX (removed by `remove_stale_temps`) and is
    created anew (O_EXCL: never through a planted link). With `dir_fd`, `path.name` is
    written in that directory, whatever its path now leads to."""
    own = dir_fd is None
    folder = open_directory(path.parent) if own else dir_fd
    assert folder is not None
    try:
        for _ in range(100):
            tmp = f".{path.name}.{os.getpid()}.{secrets.token_hex(4)}{TEMP_SUFFIX}"
            try:
                fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW | os.O_CLOEXEC,
                             0o644, dir_fd=folder)
                break
            except FileExistsError:
                continue
        else:  # pragma: no cover - 100 random names taken
            raise FileExistsError(errno.EEXIST, "no free temp file name", str(path.parent))
        try:
            with os.fdopen(fd, "wb") as f:
                f.write(data)
                f.flush()
                os.fsync(f.fileno())
            os.replace(tmp, path.name, src_dir_fd=folder, dst_dir_fd=folder)
        except BaseException:
            with contextlib.suppress(OSError):
                os.unlink(tmp, dir_fd=folder)
            raise
        # The rename is the commit: a failed directory fsync after it must not undo the write
        # in the caller's eyes (the file is there for every reader).
        with contextlib.suppress(OSError):
            os.fsync(folder)
    finally:
        if own:
            os.close(folder)


def is_case_temp(name: str) -> bool:
    """A temp file of a case file (`.NAME.xml.*.tmp`): only written under the case base's lock."""
    return name.startswith(".") and name.endswith(TEMP_SUFFIX) and ".xml." in name


def is_cache_temp(name: str) -> bool:
    return name.startswith(f".{CACHE_FILE}.") and name.endswith(TEMP_SUFFIX)


def remove_stale_temps(directory: Path | int, names: list[str] | None = None,
                       owned: Callable[[str], bool] = is_case_temp) -> int:
    """Remove the temp files a killed writer left; call it holding the lock they are written
    under. Only names `owned` says that lock covers go: another file's temp (the learned
    preferences' has its own lock) may belong to a live writer."""
    if names is None:
        with os.scandir(directory) as entries:
            names = [e.name for e in entries]
    removed = 0
    for name in names:
        if not owned(name):
            continue
        with contextlib.suppress(FileNotFoundError):
            if isinstance(directory, int):
                os.unlink(name, dir_fd=directory)
            else:
                os.unlink(Path(directory) / name)
            removed += 1
    return removed
