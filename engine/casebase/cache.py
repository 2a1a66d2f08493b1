"""The case base's index, `<casebase>/.index/cases.sqlite`: what listing, statistics and
retrieval read of every case file, so a command over a large case base neither parses nor
validates the files again.

Why SQLite (the standard library's sqlite3), and not a file of our own: the index holds a
small part read whole at every start (each file's stamp, problems and CaseSummary, as
columns in one JSON value) and a large part read a row at a time (each case in full, for a
session that walks every case, and the statistics per task category); SQLite gives the rows
by key without reading the rest (a 50k-case index is 28 MiB, its columns 0.8 MiB). It is
opened read-only and immutable through a descriptor that never follows a link
(/proc/self/fd/N): a writer replaces the file by a rename, so the version opened stays whole.
Nothing in it is unpickled or run: JSON and zlib only.

Each file's entry is keyed by its (mtime_ns, size, inode, ctime_ns): a file that changed is
parsed again, even when an in-place edit kept its size and put its mtime back (the ctime
cannot be put back). The index as a whole carries a fingerprint of what decides how a file
parses (the value classes, the reader, the validator, the schema, the taxonomy's names), the
case base's directory and a SHA-256 of its columns: an index with another fingerprint, a
damaged one or one that is not SQLite at all is ignored and rebuilt. It is written whole
(temp file, fsync, rename) under the case base's lock. `.index` is used only when it is a real
directory: a symbolic link there is never followed.
"""

from __future__ import annotations

import contextlib
import errno
import hashlib
import json
import os
import secrets
import sqlite3
import stat
import zlib
from array import array
from collections.abc import Callable, Iterable, Mapping
from pathlib import Path
from typing import Any, NamedTuple

from engine.casebase.summary import (
    CaseSummary,
    Decoder,
    dumps_case,
    from_columns,
    loads_case,
    to_columns,
    to_plain,
)
from engine.files import fsync_dir, open_directory
from engine.rtdl import io as rtdl
from engine.rtdl import model, validate
from engine.rtdl.model import Case
from engine.rtdl.taxonomy import Taxonomy
from engine.rtdl.validate import Problem

CACHE_DIR = ".index"
CACHE_FILE = "cases.sqlite"
LEGACY_FILE = "cases.pickle"
#: Bumped when the index's layout changes.
FORMAT = 3
#: The largest index read (a 100k-case base's is about 50 MiB).
MAX_INDEX_BYTES = 1 << 30

Stamp = tuple[int, int, int, int]  # st_mtime_ns, st_size, st_ino, st_ctime_ns
STAMP_LEN = 4

__all__ = ["fsync_dir", "stamp_of", "write_atomically", "remove_stale_temps"]


def stamp_of(st: os.stat_result) -> Stamp:
    """What tells that a file changed since it was read."""
    return (st.st_mtime_ns, st.st_size, st.st_ino, st.st_ctime_ns)


#: One case file as last read: its stamp, its summary (None when invalid) and its problems.
Entry = tuple[Stamp, "CaseSummary | None", tuple[Problem, ...]]


class Cached(NamedTuple):
    """What the index holds: every file's entry, the problems found between the files (None:
    not known for these entries), and the index itself for the rows read on demand."""

    entries: dict[str, Entry]
    between: list[Problem] | None
    index: Index | None = None


def fingerprint(taxonomy: Taxonomy) -> str:
    """What a cached entry depends on besides its file: change any of it and the index is rebuilt."""
    h = hashlib.sha256(f"format {FORMAT}\n".encode())
    for module in (model, rtdl, validate):
        h.update(Path(module.__file__ or "").read_bytes())
    h.update(Path(__file__).with_name("summary.py").read_bytes())
    h.update(validate.SCHEMA_PATH.read_bytes())
    h.update("\n".join(sorted(taxonomy.actions)).encode())
    h.update(b"\0")
    h.update("\n".join(sorted(taxonomy.subtasks)).encode())
    return h.hexdigest()


def cache_path(directory: Path) -> Path:
    return Path(directory) / CACHE_DIR / CACHE_FILE


# ---- the body of a case: the whole case, for a session that walks every case ----------------
def encode_case(case: Case) -> bytes:
    return zlib.compress(dumps_case(case).encode("utf-8"), 6)


def decode_case(body: bytes, decoder: Decoder) -> Case:
    return loads_case(zlib.decompress(body, bufsize=1 << 16), decoder)


def _stamp_text(stamp: Stamp) -> str:
    return ",".join(map(str, stamp))


_FDS = "/proc/self/fd"


class Index:
    """An index read into memory: the rows it holds are read by key, each checked against
    the stamp its caller expects (a row of another version of the file is not served)."""

    def __init__(self, db: sqlite3.Connection) -> None:
        self.db = db
        self._decoder = Decoder()

    @classmethod
    def open(cls, directory: Path) -> Index | None:
        """The index of `directory` as it is now, or None when there is none (or it is not a
        regular file inside a real `.index` directory); sqlite3.Error when it is not SQLite."""
        fd = _open_index_file(directory)
        if fd is None:
            return None
        try:  # SQLite opens the file the descriptor holds, not whatever the name leads to
            if os.path.isdir(_FDS):
                db = sqlite3.connect(f"file:{_FDS}/{fd}?mode=ro&immutable=1", uri=True,
                                     check_same_thread=False)
            else:  # no /proc: the whole file read into memory instead
                with os.fdopen(os.dup(fd), "rb") as f:
                    data = f.read()
                db = sqlite3.connect(":memory:", check_same_thread=False)
                db.deserialize(data)
        finally:
            os.close(fd)
        db.execute("PRAGMA trusted_schema = OFF")
        return cls(db)

    def case(self, name: str, stamp: Stamp) -> Case | None:
        """The case of file `name` as of `stamp`, or None when the index does not hold it."""
        try:
            row = self.db.execute("SELECT body FROM bodies WHERE name = ? AND stamp = ?",
                                  (name, _stamp_text(stamp))).fetchone()
            return None if row is None else decode_case(row[0], self._decoder)
        except Exception:  # a damaged row: the caller parses the file
            return None

    def stats(self, category: str, digest: str) -> Any | None:
        """What `cases stats` stored for a task category whose cases give `digest`, or None."""
        try:
            row = self.db.execute("SELECT rows FROM stats WHERE category = ? AND digest = ?",
                                  (category, digest)).fetchone()
            return None if row is None else json.loads(zlib.decompress(row[0]))
        except Exception:
            return None


_SCHEMA = """
CREATE TABLE meta (key TEXT PRIMARY KEY, value BLOB) WITHOUT ROWID;
CREATE TABLE bodies (name TEXT PRIMARY KEY, stamp TEXT NOT NULL, body BLOB NOT NULL) WITHOUT ROWID;
CREATE TABLE stats (category TEXT PRIMARY KEY, digest TEXT NOT NULL, rows BLOB NOT NULL) WITHOUT ROWID;
"""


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


def _open_index_file(directory: Path) -> int | None:
    folder = _open_index(directory, create=False)
    if folder is None:
        return None
    try:
        fd = os.open(CACHE_FILE, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK | os.O_CLOEXEC,
                     dir_fd=folder)
    except FileNotFoundError:
        return None
    finally:
        os.close(folder)
    st = os.fstat(fd)
    if not stat.S_ISREG(st.st_mode) or not 0 < st.st_size <= MAX_INDEX_BYTES:
        os.close(fd)
        return None
    return fd


def _columns_digest(columns: bytes, stamps: bytes, between: bytes) -> str:
    h = hashlib.sha256()
    for part in (columns, stamps, between):
        h.update(len(part).to_bytes(8, "little"))
        h.update(part)
    return h.hexdigest()


def read_cache(directory: Path, key: str) -> Cached | None:
    """The indexed entries by file name, or None when the index is missing, damaged or stale."""
    try:
        index = Index.open(directory)
        if index is None:
            return None
        meta = dict(index.db.execute("SELECT key, value FROM meta"))
        if (meta.get("format"), meta.get("key"), meta.get("directory")) != (str(FORMAT), key, str(directory)):
            return None
        columns, stamps, between = meta["columns"], meta["stamps"], meta["between"]
        if meta.get("digest") != _columns_digest(columns, stamps, between):
            return None
        doc = json.loads(zlib.decompress(columns))
        names, problems = doc["names"], doc["problems"]
        flat = array("q")
        flat.frombytes(stamps)
        n = STAMP_LEN
        quads = list(zip(*(flat[i::n] for i in range(n)), strict=True))
        summaries = from_columns(doc)
        if not (len(names) == len(quads) == len(summaries)) or len(set(names)) != len(names):
            return None
        none: tuple[Problem, ...] = ()
        entries = {
            name: (stamp, summary, tuple(Problem(*p) for p in problems[name]) if name in problems else none)
            for name, stamp, summary in zip(names, quads, summaries, strict=True)
        }
        known = json.loads(between)
        return Cached(entries, None if known is None else [Problem(*p) for p in known], index)
    except Exception:  # missing, truncated, foreign or planted: start afresh
        return None


def write_cache(directory: Path, key: str, cached: Cached, bodies: Mapping[str, bytes],
                stats: Mapping[str, tuple[str, Any]] | None = None) -> Index | None:
    """Replace the index atomically; the new index, or None (and no index) when the directory
    is not writable.

    `bodies`: the encoded cases (encode_case) of the entries the index does not hold yet;
    the rows of the others are taken from `cached.index` when their stamps still match.
    `stats`: the statistics rows to store, by task category: (digest, rows). Call it holding
    the case base's lock: a temp file seen under the lock is then stale. A `.index` that is
    not a real directory (a planted symbolic link) is left alone: no index is written."""
    try:
        data = _index_bytes(directory, key, cached, bodies, stats or {})
    except (sqlite3.Error, MemoryError):
        return None
    try:
        folder = _open_index(Path(directory), create=True)
    except OSError:
        return None
    if folder is None:
        return None
    try:
        remove_stale_temps(folder, owned=is_cache_temp)
        write_atomically(Path(directory) / CACHE_DIR / CACHE_FILE, data, dir_fd=folder)
        with contextlib.suppress(OSError):  # the pickled cache of FORMAT 2, never read again
            os.unlink(LEGACY_FILE, dir_fd=folder)
    except OSError:
        return None
    finally:
        os.close(folder)
    try:
        return Index.open(Path(directory))
    except (OSError, sqlite3.Error):
        return None


def _index_bytes(directory: Path, key: str, cached: Cached, bodies: Mapping[str, bytes],
                 stats: Mapping[str, tuple[str, Any]]) -> bytes:
    names = list(cached.entries)
    flat = array("q", (n for stamp, _, _ in cached.entries.values() for n in stamp))
    doc = to_columns([summary for _, summary, _ in cached.entries.values()])
    doc["names"] = names
    doc["problems"] = {name: to_plain(found) for name, (_, _, found) in cached.entries.items() if found}
    columns = zlib.compress(json.dumps(doc, ensure_ascii=False, separators=(",", ":")).encode(), 1)
    stamps = flat.tobytes()
    between = json.dumps(None if cached.between is None else to_plain(tuple(cached.between))).encode()
    old = cached.index.db if cached.index is not None else None
    db = sqlite3.connect(":memory:")
    try:
        db.executescript(_SCHEMA)
        meta = {"format": str(FORMAT), "key": key, "directory": str(directory), "columns": columns,
                "stamps": stamps, "between": between,
                "digest": _columns_digest(columns, stamps, between)}
        db.executemany("INSERT INTO meta VALUES (?, ?)", meta.items())
        wanted = {name: _stamp_text(stamp) for name, (stamp, summary, _) in cached.entries.items()
                  if summary is not None}
        db.executemany("INSERT INTO bodies VALUES (?, ?, ?)",
                       ((name, wanted[name], body) for name, body in bodies.items() if name in wanted))
        if old is not None:
            kept = ((name, s, body) for name, s, body in _rows(old, "SELECT name, stamp, body FROM bodies")
                    if wanted.get(name) == s and name not in bodies)
            db.executemany("INSERT INTO bodies VALUES (?, ?, ?)", kept)
            db.executemany("INSERT OR IGNORE INTO stats VALUES (?, ?, ?)",
                           _rows(old, "SELECT category, digest, rows FROM stats"))
        db.executemany("INSERT OR REPLACE INTO stats VALUES (?, ?, ?)",
                       ((cat, digest, zlib.compress(json.dumps(rows).encode(), 6))
                        for cat, (digest, rows) in stats.items()))
        db.commit()
        return db.serialize()
    finally:
        db.close()


def _rows(db: sqlite3.Connection, query: str) -> Iterable[tuple[Any, ...]]:
    try:
        yield from db.execute(query)
    except sqlite3.Error:  # a damaged old index: its rows are parsed again
        return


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
