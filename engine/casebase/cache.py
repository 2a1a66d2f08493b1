"""A cache of parsed case files, `<casebase>/.index/cases.pickle`, so that a session over a
large case base starts without parsing and validating every file again.

Each entry is keyed by its file's (mtime_ns, size, inode): a file that changed is parsed
again. The cache as a whole carries a fingerprint of what decides how a file parses (the
value classes, the reader, the validator, the schema, the taxonomy's names) and the case
base's directory; a cache with another fingerprint, or one that does not unpickle, is
ignored and rebuilt. Unpickling admits only the case value classes, so a planted cache
cannot run code.
"""

from __future__ import annotations

import contextlib
import hashlib
import io
import os
import pickle
import tempfile
from array import array
from dataclasses import fields, is_dataclass, replace
from pathlib import Path
from typing import Any, NamedTuple

from engine.rtdl import io as rtdl
from engine.rtdl import model, validate
from engine.rtdl.model import Case
from engine.rtdl.taxonomy import Taxonomy
from engine.rtdl.validate import Problem

CACHE_DIR = ".index"
CACHE_FILE = "cases.pickle"
#: Bumped when the cache's layout changes.
FORMAT = 1

Stamp = tuple[int, int, int]  # st_mtime_ns, st_size, st_ino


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


def read_cache(directory: Path, key: str) -> Cached | None:
    """The cached entries by file name, or None when the cache is missing, corrupt or stale."""
    try:
        data = cache_path(directory).read_bytes()
        header, names, stamps, cases, problems, between = _Unpickler(io.BytesIO(data)).load()
        if header != (FORMAT, key, str(directory)):
            return None
        flat = array("q")
        flat.frombytes(stamps)
        triples = zip(flat[0::3], flat[1::3], flat[2::3], strict=True)
        none: tuple[Problem, ...] = ()
        entries = {
            name: (stamp, case, problems.get(name, none))
            for name, stamp, case in zip(names, triples, cases, strict=True)
        }
        return Cached(entries, list(between))
    except Exception:  # missing, truncated, foreign or planted: start afresh
        return None


def write_cache(directory: Path, key: str, cached: Cached, fresh: set[str] | None = None) -> bool:
    """Replace the cache atomically; False (and no cache) when the directory is not writable.

    `fresh` names the entries parsed since the cache was read (None: all of them); only
    those are interned. Call it holding the case base's lock: a temp file seen under the
    lock is then stale."""
    folder = Path(directory) / CACHE_DIR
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
        folder.mkdir(exist_ok=True)
        remove_stale_temps(folder)
        write_atomically(folder / CACHE_FILE, pickle.dumps(body, protocol=pickle.HIGHEST_PROTOCOL))
    except OSError:
        return False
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


def fsync_dir(directory: Path) -> None:
    fd = os.open(directory, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def write_atomically(path: Path, data: bytes) -> None:
    """Write `data` to `path` so a reader sees the old file or the whole new one, never a part,
    and the new one survives a crash once this returns. The temp file is dot-prefixed
    (never loaded as a case) and ends in TEMP_SUFFIX (removed by `remove_stale_temps`)."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=TEMP_SUFFIX)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.chmod(tmp, 0o644)  # mkstemp makes it 0600; a case file is as readable as any other
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise
    fsync_dir(path.parent)


def remove_stale_temps(directory: Path, names: list[str] | None = None) -> int:
    """Remove the temp files a killed writer left; call it holding the case base's lock."""
    if names is None:
        names = [e.name for e in os.scandir(directory) if _is_temp(e.name)]
    removed = 0
    for name in names:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(Path(directory) / name)
            removed += 1
    return removed


def _is_temp(name: str) -> bool:
    return name.startswith(".") and name.endswith(TEMP_SUFFIX)
