"""The RTCD on disk: a directory of `<id>.xml` RTDL cases.

Writes are atomic (temp file, fsync, rename, fsync the directory) and serialised between
processes by an exclusive flock on `<dir>/.lock`; invalid files are reported and skipped, and
so is anything in the directory that is not a regular file (a symbolic link, a FIFO, a
device): only regular files inside the case base are read. A write the disk refuses is one
StorageError line, and nothing is half-stored.
A large case base keeps an index in `<dir>/.index/` (engine.casebase.cache): each file's
CaseSummary, what listing, statistics and retrieval read, and the case itself, so a command
starts without parsing every file again. A case that is run or shown (`get`) is parsed from
its file and validated against the schema, whatever the index holds.
"""

from __future__ import annotations

import bisect
import contextlib
import gc
import hashlib
import os
import re
import secrets
import shutil
import stat
import time
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import replace
from pathlib import Path
from types import MappingProxyType
from typing import Any

from engine.casebase.cache import (
    Cached,
    Entry,
    Index,
    Stamp,
    decode_case,
    encode_case,
    fingerprint,
    is_case_temp,
    read_cache,
    remove_stale_temps,
    stamp_of,
    write_atomically,
    write_cache,
)
from engine.casebase.summary import CaseSummary, Decoder, ref_view, summarise
from engine.errors import IdroError, StorageError
from engine.files import fsync_dir, kind_of, locked, read_regular, storage_error
from engine.paths import default_user_cases_dir, shipped_cases_dir
from engine.rtdl.io import write_case
from engine.rtdl.model import Case
from engine.rtdl.taxonomy import Taxonomy
from engine.rtdl.validate import Problem, check_file, validate_case, validate_casebase

_SLUG = re.compile(r"[^a-z0-9]+")
#: From this many case files on, the case base is indexed (below it parsing takes < 0.5 s).
CACHE_MIN_FILES = 500
#: Files parsed since the index was written before it is rewritten (or 1% of the files).
REWRITE_AFTER = 200


class StoredMeanwhile(IdroError):  # noqa: N818 - not an error of the user's: a verdict
    """The case was not stored: another process stored the same case (all but its id and
    creation time) while this one was deciding to; `case_id` names the stored one."""

    def __init__(self, case_id: str, path: Path) -> None:
        super().__init__(f"the same case was stored meanwhile as {case_id!r}", where=str(path))
        self.case_id = case_id
        self.path = path


class CaseBase:
    """The valid cases of one directory, by id; `.problems` lists the files skipped.

    `cache`: keep the index in `<dir>/.index/` (True), never (False), or from CACHE_MIN_FILES
    files on (None). The cases are always those of the files as last scanned: a file that
    changed is parsed again, whatever the index says. `.summaries` gives every case's
    CaseSummary at once; `.cases` the cases themselves, each built when first asked for (from
    the index, without parsing, when it holds it); `get` parses and validates the file.
    """

    def __init__(
        self, directory: Path, taxonomy: Taxonomy | None = None, *, cache: bool | None = None
    ) -> None:
        self.directory = Path(directory)
        self.taxonomy = taxonomy or Taxonomy.load()
        self.problems: list[Problem] = []
        self.cache = cache
        self._cases: dict[str, CaseSummary] = {}  # in id order
        self._names: dict[str, str] = {}  # case id -> its file's name
        self._full: dict[str, tuple[Stamp | None, Case, bool]] = {}  # id -> (stamp, case, parsed now)
        self._bodies: dict[str, bytes] = {}  # file name -> its case encoded, not in the index yet
        self._index: Index | None = None
        self._decoder = Decoder()
        self._key = ""
        self._stats_rows: dict[str, tuple[str, Any]] = {}  # task category -> statistics to index
        self._subscribers: list[Callable[[Case], None]] = []
        self._entries: dict[str, Entry] = {}  # file name -> as last read
        self._stamps: dict[str, Stamp] = {}  # file name -> stamp, to see at once that nothing changed
        self._between: list[Problem] | None = None  # problems between files (ids, CASEREFs); None: unknown
        self._scanned = False
        self._generation: int | None = None  # the lock file's write count when we last scanned
        self._temps: list[str] = []  # temp files seen by the last scan, to remove under the lock
        self._special: dict[str, str] = {}  # file name -> what it is, for *.xml that are not regular files
        #: The last write the disk refused (None: every write landed); the CLI reports it.
        self.write_error: StorageError | None = None
        if not self.directory.is_dir():
            raise IdroError(
                "the case base directory does not exist; create it or pass an existing --cases DIR",
                where=str(self.directory),
            )
        generation = _read_generation(self.directory)  # before the scan: a later write shows as a change
        self._load(locked=False)
        self._generation = generation

    # ---- reading -------------------------------------------------------------------------
    def _scan(self) -> tuple[dict[str, Stamp], list[str], dict[str, str]]:
        """The stamp of every case file by name, the temp files a writer left, and the *.xml
        names that are not regular files (never followed nor read: what they are)."""
        stamps: dict[str, Stamp] = {}
        temps: list[str] = []
        special: dict[str, str] = {}
        fd = os.open(self.directory, os.O_RDONLY | os.O_DIRECTORY)
        try:
            with os.scandir(self.directory) as entries:
                names = [e.name for e in entries]
            for name in names:
                if name.startswith("."):
                    if is_case_temp(name):
                        temps.append(name)
                    continue
                if not name.endswith(".xml"):
                    continue
                try:
                    # Before reading it (a later change shows as a new stamp); the entry itself,
                    # not what a link points to.
                    st = os.stat(name, dir_fd=fd, follow_symlinks=False)
                except FileNotFoundError:
                    continue
                if stat.S_ISREG(st.st_mode):
                    stamps[name] = stamp_of(st)
                else:
                    special[name] = kind_of(st.st_mode)
        finally:
            os.close(fd)
        return stamps, temps, special

    def _special_problems(self) -> list[Problem]:
        out = []
        for name, kind in sorted(self._special.items()):
            fix = ("the case base reads only regular files inside it: replace the link by a copy "
                   "of the case" if kind == "a symbolic link" else "move it out of the case base")
            out.append(Problem(str(self.directory / name), 1, f"is {kind}, not a case file; skipped: {fix}"))
        if (self.directory / SEEDING).exists():
            out.append(Problem(str(self.directory / SEEDING), 1,
                               "seeding from the shipped cases was interrupted; run `idro cases list "
                               "--cases DIR` (or any idro command on it) to finish it"))
        return out

    def _caching(self, files: int) -> bool:
        return self.cache if self.cache is not None else files >= CACHE_MIN_FILES

    def _load(self, *, locked: bool) -> list[str]:
        """(Re)read the directory; returns the ids of the cases that were not loaded before."""
        with _gc_paused():
            stamps, temps, special = self._scan()
            if locked and temps:
                remove_stale_temps(self.directory, temps)  # under the lock no writer is mid-write
                temps = []
            self._temps = temps
            if self._scanned and stamps == self._stamps and special == self._special:
                return []
            self._special = special
            return self._reread(stamps, locked)

    def _reread(self, stamps: dict[str, Stamp], locked: bool) -> list[str]:
        caching = self._caching(len(stamps))
        key = self._key = fingerprint(self.taxonomy) if caching else ""
        previous, between = self._entries, self._between
        if not self._scanned:
            cached = read_cache(self.directory, key) if caching else None
            previous, between = (cached.entries, cached.between) if cached else ({}, None)
            self._index = cached.index if cached else None
        entries: dict[str, Entry] = {}
        fresh: list[str] = []  # files parsed now: new or changed
        parsed: dict[str, Case] = {}
        for name in sorted(stamps):
            entry = previous.get(name)
            if entry is None or entry[0] != stamps[name]:
                case, found = check_file(self.directory / name, self.taxonomy, follow=False)
                entry = (stamps[name], None if case is None else summarise(case), tuple(found))
                fresh.append(name)
                self._bodies.pop(name, None)
                if case is not None:
                    if caching:  # encoded, not kept whole: 50k parsed cases would take 500 MB
                        self._bodies[name] = encode_case(case)
                    else:
                        parsed[name] = case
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
                (ref_view(s), prefix + name) for name, (_, s, _) in entries.items() if s is not None
            )
        self._entries, self._stamps, self._between = entries, stamps, between
        # A few new files are cheaper to parse again next time than the whole index to rewrite.
        many = len(fresh) >= min(REWRITE_AFTER, len(entries) / 100 + 1)
        if caching and (removed or many or self._index is None):
            self._write_cache(locked)

        bad = {p.file for p in between}
        valid = [
            (s, name)
            for name, (_, s, _) in entries.items()
            if s is not None and (not bad or prefix + name not in bad)
        ]
        before = set(self._cases)
        self._replace({s.id: s for s, _ in valid})
        self._names = {s.id: name for s, name in valid}
        full = {cid: v for cid, v in self._full.items()
                if cid in self._names and v[0] == stamps[self._names[cid]]}
        full.update((s.id, (stamps[name], parsed[name], True)) for s, name in valid if name in parsed)
        self._full = full
        self._scanned = True
        self.problems = sorted([p for _, _, found in entries.values() for p in found] + between
                               + self._special_problems())
        return [cid for cid in self._cases if cid not in before]

    def _between_new(self, entries: dict[str, Entry], fresh: list[str], prefix: str) -> list[Problem] | None:
        """The problems between files when only `fresh` ones were added to files with none
        between them; None when that takes the full check (a new case reuses an old id)."""
        new = set(fresh)
        old = {s.id: s for name, (_, s, _) in entries.items() if s is not None and name not in new}
        pairs = [(entries[name][1], prefix + name) for name in fresh if entries[name][1] is not None]
        if any(s.id in old for s, _ in pairs):
            return None  # which file keeps the id depends on the order of all files
        return validate_casebase([(ref_view(s), path) for s, path in pairs],
                                 also_known=_referred(old, [s for s, _ in pairs]))

    def _write_cache(self, locked: bool) -> None:
        """Write the index of the entries as last read (under the lock; skipped, as the index
        is only a help, when the lock cannot be had)."""
        if locked:
            self._write_index()
            return
        with contextlib.suppress(OSError, StorageError), self._locked():
            self._write_index()

    def _write_index(self) -> None:
        index = write_cache(self.directory, self._key, Cached(self._entries, self._between, self._index),
                            self._bodies, self._stats_rows)
        self._stats_rows = {}
        if index is not None:
            self._index = index
            self._bodies = {}

    # ---- the cases themselves -----------------------------------------------------------------
    def _case(self, case_id: str) -> Case:
        """The case `case_id` names, as its file was last scanned: built once, from what this
        process parsed, the index or, failing both, the file itself."""
        held = self._full.get(case_id)
        if held is not None:
            return held[1]
        name = self._names[case_id]
        stamp = self._entries[name][0]
        body = self._bodies.get(name)
        case = decode_case(body, self._decoder) if body is not None else None
        if case is None and self._index is not None:
            case = self._index.case(name, stamp)
        if case is None or case.id != case_id:
            return self._parse(case_id)
        self._full[case_id] = (stamp, case, False)
        return case

    def _parse(self, case_id: str) -> Case:
        """Parse and validate the case's file now; IdroError naming the file and the fix when
        it no longer holds a valid case of that id (it changed since the last scan)."""
        name = self._names[case_id]
        path = self.directory / name
        try:
            stamp: Stamp | None = stamp_of(os.stat(path, follow_symlinks=False))
        except OSError:
            stamp = None
        case, found = check_file(path, self.taxonomy, follow=False)
        if case is None or case.id != case_id:
            why = (f"{found[0].message} (line {found[0].line})" if found
                   else f"it now holds the case {case.id!r}" if case is not None else "it cannot be read")
            raise IdroError(f"the case {case_id!r} changed since the case base was read and is no "
                            f"longer valid: {why}; fix the file (`idro cases validate`) or restore it",
                            where=str(path))
        self._full[case_id] = (stamp, case, True)
        return case

    def _replace(self, cases: dict[str, Case]) -> None:
        # In place and in id order, so a `.cases` view handed out earlier stays current.
        ordered = sorted(cases.items())
        self._cases.clear()
        self._cases.update(ordered)

    def _insert(self, case: Case) -> None:
        """Add one case keeping id order: appended when it sorts last, else the dict is rebuilt
        around it (linear, no sort)."""
        ids = list(self._cases)
        summary = summarise(case)
        if not ids or case.id > ids[-1]:
            self._cases[case.id] = summary
            return
        at = bisect.bisect(ids, case.id)
        with _gc_paused():  # 100k new tuples would set off a full collection
            items = list(self._cases.items())
            self._cases.clear()
            self._cases.update(items[:at])
            self._cases[case.id] = summary
            self._cases.update(items[at:])

    def reload(self) -> list[Case]:
        """Re-read the directory (e.g. after another process added cases); returns the new ones.
        A case base this process cannot lock (read-only) is re-read without the lock."""
        try:
            with self._locked() as lock:
                generation = _generation(lock)
                new = self._load(locked=True)
                self._generation = generation
        except StorageError:
            new = self._load(locked=False)
        cases = [self._case(cid) for cid in new]
        self._notify(cases)
        return cases

    @property
    def cases(self) -> Mapping[str, Case]:
        """Every valid case by id, in id order; a view that stays current. A case is built
        when first asked for: walk `.summaries` when its summary is all that is needed."""
        return _Cases(self)

    @property
    def summaries(self) -> Mapping[str, CaseSummary]:
        """Every valid case's summary by id, in id order (what listing and retrieval read)."""
        return MappingProxyType(self._cases)

    def get(self, case_id: str) -> Case:
        """The case, parsed from its file and validated now unless this process did so since
        the file last changed: what is run or shown. IdroError when there is no such case, or
        its file no longer holds it."""
        if case_id not in self._cases:
            raise IdroError(f"no case with id {case_id!r}; see `idro cases list` for the ids")
        held = self._full.get(case_id)
        if held is not None and held[2]:
            try:
                now = stamp_of(os.stat(self.directory / self._names[case_id], follow_symlinks=False))
            except OSError:
                now = None
            if now == held[0]:
                return held[1]
        return self._parse(case_id)

    def stats_memo(self, setting: str) -> _StatsMemo | None:
        """Where `idro cases stats` keeps each task category's rows (engine.casebase.stats.Memo):
        the index, for the category's cases as read from these very files; None when the case
        base has no index. `save_stats` writes what was kept."""
        return _StatsMemo(self, setting) if self._key else None

    def save_stats(self) -> None:
        """Write the statistics kept since the last write into the index (skipped when the
        lock cannot be had: they are computed again next time)."""
        if self._key and self._stats_rows:
            self._write_cache(locked=False)

    def path_of(self, case_id: str) -> Path:
        if case_id not in self._cases:
            self.get(case_id)  # raises: no such case
        return self.directory / self._names[case_id]

    def __len__(self) -> int:
        return len(self._cases)

    def __iter__(self) -> Iterator[Case]:
        return (self._case(cid) for cid in list(self._cases))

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

    def add(self, case: Case, *, retained: bool = False) -> Path:
        """Validate and store a new case atomically; returns its file. A write the disk
        refuses is a StorageError, with nothing stored.

        `retained`: the case is a run's, being retained, and its id CaseBase.new_id's proposal.
        Decided under the lock, against every case stored so far: an id another process took
        since this one last looked is replaced by the next free one (the returned file names
        it), and a case the same as one another process stored meanwhile (all but its id and
        creation time) is not stored again: StoredMeanwhile names that one."""
        problems = validate_case(case, taxonomy=self.taxonomy)
        if problems:
            raise IdroError(f"case {case.id!r} is not valid: " + "; ".join(str(p) for p in problems))
        error: IdroError | None = None
        committed = False
        new: list[Case] = []
        try:
            with self._locked() as lock:
                generation = _generation(lock)
                if generation != self._generation:  # another process added cases since we loaded
                    seen = set(self._stamps)
                    new = [self._case(cid) for cid in self._load(locked=True)]
                    self._generation = generation
                    if retained:
                        same = next((c for c in new if _essence(c) == _essence(case)), None)
                        name = f"{case.id}.xml"
                        if same is not None:
                            error = StoredMeanwhile(same.id, self.path_of(same.id))
                        elif case.id in {c.id for c in new} or (name in self._stamps and name not in seen):
                            case = replace(case, id=self.new_id(case.id))  # raced for the id: the next
                elif self._temps:  # left by a writer killed before we loaded; stale, since we hold the lock
                    remove_stale_temps(self.directory, self._temps)
                    self._temps = []
                if error is None:
                    committed = self._add_locked(case, lock, generation)
                    if not committed:
                        error = self._add_refusal(case)
        except StorageError as exc:
            raise self._refused(_doing(exc, f"cannot store the case {case.id!r}")) from None
        except OSError as exc:
            if committed:
                raise
            raise self._refused(storage_error(self.directory, exc, f"store the case {case.id!r}")) from None
        if error is not None:
            self._notify(new)
            raise error
        self._notify([*new, case])
        return self.directory / f"{case.id}.xml"

    def _refused(self, exc: StorageError) -> StorageError:
        self.write_error = exc
        return exc

    def _add_refusal(self, case: Case) -> IdroError:
        path = self.directory / f"{case.id}.xml"
        if case.id in self._cases or os.path.lexists(path):
            where = self.path_of(case.id) if case.id in self._cases else path
            return IdroError(
                f"a case with id {case.id!r} already exists ({where}); choose another id (CaseBase.new_id)"
            )
        found = validate_casebase([(case, path)], also_known=_referred(self._cases, [case]))
        return IdroError(f"case {case.id!r} is not valid: " + "; ".join(str(p) for p in found))

    def _add_locked(self, case: Case, lock: int, generation: int) -> bool:
        """Write a new case holding the lock; False (nothing written) when its id is taken or it
        does not fit the case base (see _add_refusal). The rename commits it: nothing after
        the rename may fail the add (a full disk must not hide a stored case)."""
        name = f"{case.id}.xml"
        path = self.directory / name
        found = validate_casebase([(case, path)], also_known=_referred(self._cases, [case]))
        if case.id in self._cases or os.path.lexists(path) or found:
            return False
        write_atomically(path, write_case(case))
        self._committed(case, name, lock, generation)
        if self._between:  # the new case may mend a skipped file's CASEREF: check all next time
            self._between, self._stamps = None, {}
        self._insert(case)
        self._names[case.id] = name
        return True

    def _committed(self, case: Case, name: str, lock: int, generation: int) -> None:
        """Book a case file just renamed into place: the lock's count, the stamp it has."""
        try:
            # After the rename: a process that read the count before it scanned sees a change.
            # The lock file is kept 8 bytes long (engine.files.locked): this needs no new block.
            self._generation = _bump_generation(lock, generation)
        except OSError:
            self._generation = None  # unknown: the next add re-scans
        try:
            stamp = stamp_of(os.stat(self.directory / name, follow_symlinks=False))
        except OSError:
            self._stamps = {}  # the next scan reads the directory again
            return
        # What a reload would read back (the writer's output parses to an equal case).
        self._entries[name] = (stamp, summarise(case), ())
        self._stamps[name] = stamp
        self._full[case.id] = (stamp, case, True)
        if self._key:  # indexed: the next write of the index holds it
            self._bodies[name] = encode_case(case)

    def update(self, case: Case) -> Path:
        """Replace a stored case by a new version of itself (same id), atomically, under the lock:
        the paper's Task Case Update (a reuse recorded in its provenance)."""
        problems = validate_case(case, taxonomy=self.taxonomy)
        if problems:
            raise IdroError(f"case {case.id!r} is not valid: " + "; ".join(str(p) for p in problems))
        try:
            with self._locked() as lock:
                generation = _generation(lock)
                if generation != self._generation:
                    new = [self._case(cid) for cid in self._load(locked=True)]
                    self._generation = generation
                    self._notify(new)
                if case.id not in self._cases:
                    raise IdroError(f"no case {case.id!r} to update; add it instead (CaseBase.add)")
                path = self.path_of(case.id)
                try:
                    write_atomically(path, write_case(case))
                except OSError as exc:
                    raise storage_error(self.directory, exc, f"update the case {case.id!r}") from None
                self._committed(case, path.name, lock, generation)
                self._cases[case.id] = summarise(case)  # the id is there: its place in the order stays
        except StorageError as exc:
            raise self._refused(_doing(exc, f"cannot update the case {case.id!r}")) from None
        self._notify([case])
        return path

    @contextlib.contextmanager
    def _locked(self) -> Iterator[int]:
        """Hold the case base's lock (never through a symbolic link); yields its descriptor.
        StorageError when it cannot be opened (read-only, full, a planted link)."""
        with locked(self.directory / LOCK_FILE) as fd:
            yield fd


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
        fd = os.open(directory / LOCK_FILE, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK | os.O_CLOEXEC)
    except FileNotFoundError:
        return 0
    except OSError:
        return None
    try:
        return _generation(fd) if stat.S_ISREG(os.fstat(fd).st_mode) else None
    finally:
        os.close(fd)


def _doing(exc: StorageError, doing: str) -> StorageError:
    """`exc` said as what could not be done: "cannot store the case 'x': <why>"."""
    body = str(exc).removeprefix(f"{exc.where}: ")
    if body.startswith(doing):
        return exc
    return StorageError(f"{doing}: {body}", where=exc.where)


#: What a case's provenance says about its life since it was made, not about what it is.
_HISTORY = {"created": None, "uses": (), "use_count": 0}


def _essence(case: Case) -> Case:
    """A case but for what two runs of the same task differ in: its id, when it was made and
    the uses recorded since (another run may have recorded its own already)."""
    history = {k: v for k, v in _HISTORY.items() if hasattr(case.provenance, k)}
    return replace(case, id="", provenance=replace(case.provenance, **history))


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


def _referred(cases: Mapping[str, CaseSummary], new: list[Case] | list[CaseSummary]) -> dict[str, Any]:
    """The cases that `new` cases refer to, as validate_casebase reads them (ids and CASEREFs).
    A CASEREF cycle through a new case needs an old case referring to a new id, and no valid
    old case does, so these are all the checks need."""
    refs = {st.case_ref for case in new
            for st in (case.refs if isinstance(case, CaseSummary) else case.subtasks) if st.case_ref}
    return {ref: ref_view(cases[ref]) for ref in refs if ref in cases}


class _StatsMemo:
    """A task category's statistics in the index, keyed by a digest of the setting and of each
    of its cases' id, file and stamp: any change to one of its files misses."""

    def __init__(self, casebase: CaseBase, setting: str) -> None:
        self._cb = casebase
        self._setting = setting

    def _digest(self, ids: Sequence[str]) -> str:
        cb = self._cb
        h = hashlib.sha256(f"{cb._key}\n{self._setting}\n".encode())
        for cid in ids:
            name = cb._names[cid]
            h.update(f"{cid}\0{name}\0{cb._entries[name][0]}\n".encode())
        return h.hexdigest()

    def recall(self, category: str, ids: Sequence[str]) -> Any | None:
        index = self._cb._index
        return None if index is None else index.stats(category, self._digest(ids))

    def keep(self, category: str, ids: Sequence[str], rows: Any) -> None:
        self._cb._stats_rows[category] = (self._digest(ids), rows)


class _Cases(Mapping[str, Case]):
    """CaseBase.cases: the ids as the case base holds them; each case built when asked for."""

    def __init__(self, casebase: CaseBase) -> None:
        self._cb = casebase

    def __getitem__(self, case_id: str) -> Case:
        if case_id not in self._cb._cases:
            raise KeyError(case_id)
        return self._cb._case(case_id)

    def __iter__(self) -> Iterator[str]:
        return iter(self._cb._cases)

    def __len__(self) -> int:
        return len(self._cb._cases)

    def __contains__(self, case_id: object) -> bool:
        return case_id in self._cb._cases


def _seed_files(source: Path) -> list[Path]:
    # Only the cases: the shipped feature model stays the default until the user puts a
    # features.yaml of their own beside their cases (a copy would freeze it at seeding time).
    return sorted(p for p in source.glob("*.xml") if not p.name.startswith("."))


#: Present in a case base while the shipped cases are copied into it: an interrupted seeding
#: (killed, out of space) is seen, reported by validation, and finished by the next open.
SEEDING = ".seeding"
#: A temp directory a killed seeder of a missing case base left beside it, older than this, goes.
ORPHAN_AGE_S = 600.0


def open_user_casebase(directory: Path | None = None, taxonomy: Taxonomy | None = None) -> CaseBase:
    """The user's own case base, seeded from the shipped library when missing or empty, and
    the seeding finished when an earlier one was interrupted. All or nothing: a missing case
    base appears whole (built aside, renamed into place); an existing empty one is filled
    under its lock behind a SEEDING marker, so a seeding cut short is resumed."""
    directory = Path(directory) if directory is not None else default_user_cases_dir()
    shipped = shipped_cases_dir()
    if directory.resolve() != shipped.resolve() and needs_seeding(directory):
        try:
            _seed(directory, shipped)
        except OSError as exc:
            raise storage_error(directory, exc, "seed the case base from the shipped cases") from None
    return CaseBase(directory, taxonomy)


def needs_seeding(directory: Path) -> bool:
    """Missing, holding no case file, or seeded only in part."""
    return not (directory.is_dir() and _holds_a_case(directory)) or os.path.lexists(directory / SEEDING)


def _holds_a_case(directory: Path) -> bool:
    """Any case file at all: the first one found ends the look (50k files sorted took seconds)."""
    with os.scandir(directory) as entries:
        return any(e.name.endswith(".xml") and not e.name.startswith(".") for e in entries)


def _seed(directory: Path, shipped: Path) -> None:
    files = _seed_files(shipped)
    if not directory.exists():
        _seed_aside(directory, files)
        return
    # An existing directory (empty, perhaps holding only a lock, or seeded in part): under the
    # lock, behind the marker, copy what is missing; the marker goes last.
    with locked(directory / LOCK_FILE) as lock:
        marker = directory / SEEDING
        resuming = os.path.lexists(marker)
        if _holds_a_case(directory) and not resuming:
            return  # another process seeded it meanwhile
        if not resuming:
            write_atomically(marker, b"seeding from the shipped cases; an idro command finishes it\n")
        for f in files:
            if not os.path.lexists(directory / f.name):  # each file lands whole or not at all
                write_atomically(directory / f.name, read_regular(f, limit=1 << 20, what="a shipped case"))
        os.unlink(marker)
        fsync_dir(directory)
        _bump_generation(lock, _generation(lock))


def _seed_aside(directory: Path, files: list[Path]) -> None:
    """Build the case base in a temp directory beside it, then rename it into place."""
    parent = directory.parent
    parent.mkdir(parents=True, exist_ok=True)
    _remove_orphan_seeds(directory)
    tmp = parent / f".{directory.name}.seed-{os.getpid()}-{secrets.token_hex(4)}"
    os.mkdir(tmp, 0o755)
    try:
        for f in files:
            shutil.copy2(f, tmp / f.name)
        fsync_dir(tmp)
        try:
            os.rename(tmp, directory)  # atomic: the case base appears whole or not at all
        except OSError:
            if not directory.is_dir():
                raise
            shutil.rmtree(tmp)  # another process seeded it first
        else:
            fsync_dir(parent)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def _remove_orphan_seeds(directory: Path) -> None:
    """Temp directories of seeders that died: their process is gone (or, unnamed, they are old)."""
    prefix = f".{directory.name}.seed-"
    orphans: list[os.DirEntry[str]] = []
    with contextlib.suppress(OSError), os.scandir(directory.parent) as entries:
        orphans = [e for e in entries if e.name.startswith(prefix) and e.is_dir(follow_symlinks=False)]
    for entry in orphans:
        pid, dash, _ = entry.name[len(prefix):].partition("-")
        if pid.isdigit() and dash:  # named by its seeder's pid
            if _alive(int(pid)):
                continue
        else:
            with contextlib.suppress(OSError):
                if time.time() - entry.stat(follow_symlinks=False).st_mtime < ORPHAN_AGE_S:
                    continue
        shutil.rmtree(entry.path, ignore_errors=True)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True
