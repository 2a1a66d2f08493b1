"""The RTCD on disk: a directory of `<id>.xml` RTDL cases.

Writes are atomic (temp file, fsync, rename, fsync the directory) and serialised between
processes by an exclusive flock on `<dir>/.lock`; invalid files are reported and skipped.
A large case base keeps its parsed cases in `<dir>/.index/` (engine.casebase.cache), so a
session starts without parsing every file again.
"""

from __future__ import annotations

import bisect
import contextlib
import fcntl
import gc
import os
import re
import shutil
import stat
import tempfile
from collections.abc import Callable, Iterator, Mapping
from pathlib import Path
from types import MappingProxyType

from engine.casebase.cache import (
    Cached,
    Entry,
    Stamp,
    fingerprint,
    fsync_dir,
    read_cache,
    remove_stale_temps,
    write_atomically,
    write_cache,
)
from engine.errors import IdroError
from engine.paths import default_user_cases_dir, shipped_cases_dir
from engine.rtdl.io import write_case
from engine.rtdl.model import Case
from engine.rtdl.taxonomy import Taxonomy
from engine.rtdl.validate import Problem, check_file, validate_case, validate_casebase

_SLUG = re.compile(r"[^a-z0-9]+")
#: From this many case files on, the parsed cases are cached (below it parsing takes < 0.5 s).
CACHE_MIN_FILES = 500
#: Files parsed since the cache was written before it is rewritten (or 1% of the files).
REWRITE_AFTER = 200


class CaseBase:
    """The valid cases of one directory, by id; `.problems` lists the files skipped.

    `cache`: keep the parsed cases in `<dir>/.index/` (True), never (False), or from
    CACHE_MIN_FILES files on (None). The cases in memory are always those of the files as
    last scanned: a file that changed is parsed again, whatever the cache says.
    """

    def __init__(
        self, directory: Path, taxonomy: Taxonomy | None = None, *, cache: bool | None = None
    ) -> None:
        self.directory = Path(directory)
        self.taxonomy = taxonomy or Taxonomy.load()
        self.problems: list[Problem] = []
        self.cache = cache
        self._cases: dict[str, Case] = {}
        self._names: dict[str, str] = {}  # case id -> its file's name
        self._subscribers: list[Callable[[Case], None]] = []
        self._entries: dict[str, Entry] = {}  # file name -> as last read
        self._stamps: dict[str, Stamp] = {}  # file name -> stamp, to see at once that nothing changed
        self._between: list[Problem] | None = None  # problems between files (ids, CASEREFs); None: unknown
        self._scanned = False
        self._generation: int | None = None  # the lock file's write count when we last scanned
        self._temps: list[str] = []  # temp files seen by the last scan, to remove under the lock
        if not self.directory.is_dir():
            raise IdroError(
                "the case base directory does not exist; create it or pass an existing --cases DIR",
                where=str(self.directory),
            )
        generation = _read_generation(self.directory)  # before the scan: a later write shows as a change
        self._load(locked=False)
        self._generation = generation

    # ---- reading -------------------------------------------------------------------------
    def _scan(self) -> tuple[dict[str, Stamp], list[str]]:
        """The stamp of every case file by name, and the temp files a writer left."""
        stamps: dict[str, Stamp] = {}
        temps: list[str] = []
        fd = os.open(self.directory, os.O_RDONLY | os.O_DIRECTORY)
        try:
            with os.scandir(self.directory) as entries:
                names = [e.name for e in entries]
            for name in names:
                if name.startswith("."):
                    if name.endswith(".tmp"):
                        temps.append(name)
                    continue
                if not name.endswith(".xml"):
                    continue
                try:
                    st = os.stat(name, dir_fd=fd)  # before reading it: a later change shows as a new stamp
                except FileNotFoundError:
                    continue
                if stat.S_ISREG(st.st_mode):
                    stamps[name] = (st.st_mtime_ns, st.st_size, st.st_ino)
        finally:
            os.close(fd)
        return stamps, temps

    def _caching(self, files: int) -> bool:
        return self.cache if self.cache is not None else files >= CACHE_MIN_FILES

    def _load(self, *, locked: bool) -> list[Case]:
        """(Re)read the directory; returns the cases that were not loaded before."""
        with _gc_paused():
            stamps, temps = self._scan()
            if locked and temps:
                remove_stale_temps(self.directory, temps)  # under the lock no writer is mid-write
                temps = []
            self._temps = temps
            if self._scanned and stamps == self._stamps:
                return []
            return self._reread(stamps, locked)

    def _reread(self, stamps: dict[str, Stamp], locked: bool) -> list[Case]:
        caching = self._caching(len(stamps))
        key = fingerprint(self.taxonomy) if caching else ""
        previous, between = self._entries, self._between
        if not self._scanned:
            cached = read_cache(self.directory, key) if caching else None
            previous, between = (cached.entries, cached.between) if cached else ({}, None)
        entries: dict[str, Entry] = {}
        fresh: list[str] = []  # files parsed now: new or changed
        for name in sorted(stamps):
            entry = previous.get(name)
            if entry is None or entry[0] != stamps[name]:
                case, found = check_file(self.directory / name, self.taxonomy)
                entry = (stamps[name], case, tuple(found))
                fresh.append(name)
            entries[name] = entry
        changed = sum(name in previous for name in fresh)
        removed = len(previous) - (len(entries) - len(fresh)) - changed

        prefix = f"{self.directory}{os.sep}"
        if between is None or changed or removed or (fresh and between):
            between = None
        elif fresh:  # only new files, beside files with no problem between them
            between = self._between_new(entries, fresh, prefix)
        if between is None:
            between = validate_casebase(
                (case, prefix + name) for name, (_, case, _) in entries.items() if case is not None
            )
        # A few new files are cheaper to parse again next time than the whole cache to rewrite.
        if caching and (removed or len(fresh) >= min(REWRITE_AFTER, len(entries) / 100 + 1)):
            cached = Cached(entries, between)
            self._write_cache(key, cached, set(fresh) if len(fresh) < len(entries) else None, locked)

        bad = {p.file for p in between}
        valid = [
            (case, name)
            for name, (_, case, _) in entries.items()
            if case is not None and (not bad or prefix + name not in bad)
        ]
        before = set(self._cases)
        self._replace({case.id: case for case, _ in valid})
        self._names = {case.id: name for case, name in valid}
        self._entries, self._stamps, self._between, self._scanned = entries, stamps, between, True
        self.problems = sorted([p for _, _, found in entries.values() for p in found] + between)
        return [c for cid, c in self._cases.items() if cid not in before]

    def _between_new(self, entries: dict[str, Entry], fresh: list[str], prefix: str) -> list[Problem] | None:
        """The problems between files when only `fresh` ones were added to files with none
        between them; None when that takes the full check (a new case reuses an old id)."""
        new = set(fresh)
        old = {c.id: c for name, (_, c, _) in entries.items() if c is not None and name not in new}
        pairs = [(entries[name][1], prefix + name) for name in fresh if entries[name][1] is not None]
        if any(case.id in old for case, _ in pairs):
            return None  # which file keeps the id depends on the order of all files
        return validate_casebase(pairs, also_known=_referred(old, [case for case, _ in pairs]))

    def _write_cache(self, key: str, cached: Cached, fresh: set[str] | None, locked: bool) -> None:
        if locked:
            write_cache(self.directory, key, cached, fresh)
            return
        with contextlib.suppress(OSError), self._locked():
            write_cache(self.directory, key, cached, fresh)

    def _replace(self, cases: dict[str, Case]) -> None:
        # In place and in id order, so a `.cases` view handed out earlier stays current.
        ordered = sorted(cases.items())
        self._cases.clear()
        self._cases.update(ordered)

    def _insert(self, case: Case) -> None:
        """Add one case keeping id order: appended when it sorts last, else the dict is rebuilt
        around it (linear, no sort)."""
        ids = list(self._cases)
        if not ids or case.id > ids[-1]:
            self._cases[case.id] = case
            return
        at = bisect.bisect(ids, case.id)
        with _gc_paused():  # 100k new tuples would set off a full collection
            items = list(self._cases.items())
            self._cases.clear()
            self._cases.update(items[:at])
            self._cases[case.id] = case
            self._cases.update(items[at:])

    def reload(self) -> list[Case]:
        """Re-read the directory (e.g. after another process added cases); returns the new ones."""
        with self._locked() as lock:
            generation = _generation(lock)
            new = self._load(locked=True)
            self._generation = generation
        self._notify(new)
        return new

    @property
    def cases(self) -> Mapping[str, Case]:
        return MappingProxyType(self._cases)

    def get(self, case_id: str) -> Case:
        try:
            return self._cases[case_id]
        except KeyError:
            raise IdroError(f"no case with id {case_id!r}; see `idro cases list` for the ids") from None

    def path_of(self, case_id: str) -> Path:
        self.get(case_id)
        return self.directory / self._names[case_id]

    def __len__(self) -> int:
        return len(self._cases)

    def __iter__(self) -> Iterator[Case]:
        return iter(list(self._cases.values()))

    def __contains__(self, case_id: object) -> bool:
        return case_id in self._cases

    # ---- writing -------------------------------------------------------------------------
    def subscribe(self, callback: Callable[[Case], None]) -> None:
        """Call `callback(case)` for each case added from now on (here, or by another process
        and seen on the next add or reload)."""
        self._subscribers.append(callback)

    def _notify(self, cases: list[Case]) -> None:
        for case in cases:
            for callback in list(self._subscribers):
                callback(case)

    def new_id(self, base: str) -> str:
        """A slug of `base` that no case (and no file) uses yet: base, base-2, base-3, ..."""
        slug = _SLUG.sub("-", base.lower()).strip("-")[:100] or "case"
        candidate, n = slug, 1
        while candidate in self._cases or (self.directory / f"{candidate}.xml").exists():
            n += 1
            candidate = f"{slug}-{n}"
        return candidate

    def add(self, case: Case) -> Path:
        """Validate and store a new case atomically; returns its file."""
        problems = validate_case(case, taxonomy=self.taxonomy)
        if problems:
            raise IdroError(f"case {case.id!r} is not valid: " + "; ".join(str(p) for p in problems))
        error: IdroError | None = None
        with self._locked() as lock:
            generation = _generation(lock)
            new: list[Case] = []
            if generation != self._generation:  # another process added cases since we loaded
                new = self._load(locked=True)
                self._generation = generation
            elif self._temps:  # left by a writer killed before we loaded; stale, since we hold the lock
                remove_stale_temps(self.directory, self._temps)
                self._temps = []
            name = f"{case.id}.xml"
            path = self.directory / name
            found = validate_casebase([(case, path)], also_known=_referred(self._cases, [case]))
            if case.id in self._cases or path.exists():
                where = self.path_of(case.id) if case.id in self._cases else path
                error = IdroError(
                    f"a case with id {case.id!r} already exists ({where}); "
                    "choose another id (CaseBase.new_id)"
                )
            elif found:
                error = IdroError(f"case {case.id!r} is not valid: " + "; ".join(str(p) for p in found))
            else:
                write_atomically(path, write_case(case))
                # After the rename: a process that read the count before it scanned sees a change.
                self._generation = _bump_generation(lock, generation)
                st = os.stat(path)
                stamp = (st.st_mtime_ns, st.st_size, st.st_ino)
                # What a reload would read back (the writer's output parses to an equal case).
                self._entries[name] = (stamp, case, ())
                self._stamps[name] = stamp
                if self._between:  # the new case may mend a skipped file's CASEREF: check all next time
                    self._between, self._stamps = None, {}
                self._insert(case)
                self._names[case.id] = name
        if error is not None:
            self._notify(new)
            raise error
        self._notify([*new, case])
        return path

    @contextlib.contextmanager
    def _locked(self) -> Iterator[int]:
        """Hold the case base's lock; yields the lock file's descriptor."""
        fd = os.open(self.directory / LOCK_FILE, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX)
            try:
                yield fd
            finally:
                fcntl.flock(fd, fcntl.LOCK_UN)
        finally:
            os.close(fd)


# The lock file holds a count of the cases written under it (8 bytes, little-endian), so an
# add skips re-scanning 100k files when no other process has written since its last scan.
LOCK_FILE = ".lock"


def _generation(fd: int) -> int:
    data = os.pread(fd, 8, 0)
    return int.from_bytes(data, "little") if len(data) == 8 else 0


def _bump_generation(fd: int, generation: int) -> int:
    os.pwrite(fd, (generation + 1).to_bytes(8, "little"), 0)
    return generation + 1


def _read_generation(directory: Path) -> int | None:
    try:
        fd = os.open(directory / LOCK_FILE, os.O_RDONLY)
    except FileNotFoundError:
        return 0
    except OSError:
        return None
    try:
        return _generation(fd)
    finally:
        os.close(fd)


@contextlib.contextmanager
def _gc_paused() -> Iterator[None]:
    """No cyclic GC while 100k cases are built: each pass would walk them all, and they live on."""
    was = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was:
            gc.enable()


def _referred(cases: Mapping[str, Case], new: list[Case]) -> dict[str, Case]:
    """The cases that `new` cases refer to. A CASEREF cycle through a new case needs an old
    case referring to a new id, and no valid old case does, so these are all the checks need."""
    refs = {st.case_ref for case in new for st in case.subtasks if st.case_ref}
    return {ref: cases[ref] for ref in refs if ref in cases}


def _seed_files(source: Path) -> list[Path]:
    # Only the cases: the shipped feature model stays the default until the user puts a
    # features.yaml of their own beside their cases (a copy would freeze it at seeding time).
    return sorted(p for p in source.glob("*.xml") if not p.name.startswith("."))


def open_user_casebase(directory: Path | None = None, taxonomy: Taxonomy | None = None) -> CaseBase:
    """The user's own case base, seeded from the shipped library when missing or empty."""
    directory = Path(directory) if directory is not None else default_user_cases_dir()
    shipped = shipped_cases_dir()
    if directory.resolve() != shipped.resolve() and not (directory.is_dir() and _seed_files(directory)):
        _seed(directory, shipped)
    return CaseBase(directory, taxonomy)


def _seed(directory: Path, shipped: Path) -> None:
    files = _seed_files(shipped)
    if not directory.exists():
        directory.parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(dir=directory.parent, prefix=f".{directory.name}.seed-"))
        try:
            for f in files:
                shutil.copy2(f, tmp / f.name)
            os.chmod(tmp, 0o755)
            try:
                os.rename(tmp, directory)  # atomic: the case base appears whole or not at all
            except OSError:
                if not directory.is_dir():
                    raise
                shutil.rmtree(tmp)  # another process seeded it first
            else:
                fsync_dir(directory.parent)
        except BaseException:
            shutil.rmtree(tmp, ignore_errors=True)
            raise
        return
    # An existing, empty directory (perhaps holding only a lock): copy file by file under the lock.
    fd = os.open(directory / LOCK_FILE, os.O_RDWR | os.O_CREAT, 0o644)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)  # released by the close
        if not _seed_files(directory):
            for f in files:
                write_atomically(directory / f.name, f.read_bytes())
            _bump_generation(fd, _generation(fd))
    finally:
        os.close(fd)
