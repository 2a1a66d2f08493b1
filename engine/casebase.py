"""The RTCD on disk: a directory of `<id>.xml` RTDL cases.

Writes are atomic (temp file, fsync, rename, fsync the directory) and serialised between
processes by an exclusive flock on `<dir>/.lock`; invalid files are reported and skipped.
"""

from __future__ import annotations

import contextlib
import fcntl
import os
import re
import shutil
import tempfile
from collections.abc import Callable, Iterator, Mapping
from pathlib import Path
from types import MappingProxyType

from engine.errors import IdroError
from engine.model import Case
from engine.paths import default_user_cases_dir, shipped_cases_dir
from engine.rtdl import write_case
from engine.taxonomy import Taxonomy
from engine.validate import Problem, check_file, validate_case, validate_casebase

_SLUG = re.compile(r"[^a-z0-9]+")


class CaseBase:
    """The valid cases of one directory, by id; `.problems` lists the files skipped."""

    def __init__(self, directory: Path, taxonomy: Taxonomy | None = None) -> None:
        self.directory = Path(directory)
        self.taxonomy = taxonomy or Taxonomy.load()
        self.problems: list[Problem] = []
        self._cases: dict[str, Case] = {}
        self._paths: dict[str, Path] = {}
        self._subscribers: list[Callable[[Case], None]] = []
        self._seen: dict[Path, tuple[tuple[int, int], Case | None, list[Problem]]] = {}
        if not self.directory.is_dir():
            raise IdroError(
                "the case base directory does not exist; create it or pass an existing --cases DIR",
                where=str(self.directory),
            )
        self._load()

    # ---- reading -------------------------------------------------------------------------
    def _files(self) -> list[Path]:
        return sorted(p for p in self.directory.glob("*.xml") if not p.name.startswith("."))

    def _load(self) -> list[Case]:
        """(Re)read the directory; returns the cases that were not loaded before."""
        loaded: list[tuple[Case, Path]] = []
        problems: list[Problem] = []
        seen: dict[Path, tuple[tuple[int, int], Case | None, list[Problem]]] = {}
        for path in self._files():
            try:
                st = path.stat()
            except FileNotFoundError:
                continue
            stamp = (st.st_mtime_ns, st.st_size)
            cached = self._seen.get(path)
            if cached is not None and cached[0] == stamp:
                _, case, found = cached  # unchanged since the last read: skip parsing it again
            else:
                case, found = check_file(path, self.taxonomy)
            seen[path] = (stamp, case, found)
            problems.extend(found)
            if case is not None:
                loaded.append((case, path))
        found = validate_casebase(loaded)
        problems.extend(found)
        bad = {p.file for p in found}
        loaded = [(c, p) for c, p in loaded if str(p) not in bad]
        self._seen = seen
        before = set(self._cases)
        self._replace({c.id: c for c, _ in loaded})
        self._paths = {c.id: p for c, p in loaded}
        self.problems = sorted(problems)
        return [c for cid, c in self._cases.items() if cid not in before]

    def _replace(self, cases: dict[str, Case]) -> None:
        # In place and in id order, so a `.cases` view handed out earlier stays current.
        ordered = sorted(cases.items())
        self._cases.clear()
        self._cases.update(ordered)

    def reload(self) -> list[Case]:
        """Re-read the directory (e.g. after another process added cases); returns the new ones."""
        with self._locked():
            new = self._load()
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
        return self._paths[case_id]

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
        taken = set(self._cases) | {p.stem for p in self._files()}
        candidate, n = slug, 1
        while candidate in taken:
            n += 1
            candidate = f"{slug}-{n}"
        return candidate

    def add(self, case: Case) -> Path:
        """Validate and store a new case atomically; returns its file."""
        problems = validate_case(case, taxonomy=self.taxonomy)
        if problems:
            raise IdroError(f"case {case.id!r} is not valid: " + "; ".join(str(p) for p in problems))
        error: IdroError | None = None
        with self._locked():
            new = self._load()  # another process may have added cases since we loaded
            path = self.directory / f"{case.id}.xml"
            found = validate_casebase([(case, path)], also_known=self._cases)
            if case.id in self._cases or path.exists():
                error = IdroError(
                    f"a case with id {case.id!r} already exists ({self._paths.get(case.id, path)}); "
                    "choose another id (CaseBase.new_id)"
                )
            elif found:
                error = IdroError(f"case {case.id!r} is not valid: " + "; ".join(str(p) for p in found))
            else:
                _write_atomically(path, write_case(case))
                self._replace({**self._cases, case.id: case})
                self._paths[case.id] = path
        if error is not None:
            self._notify(new)
            raise error
        self._notify([*new, case])
        return path

    @contextlib.contextmanager
    def _locked(self) -> Iterator[None]:
        with open(self.directory / ".lock", "a+b") as lock:
            fcntl.flock(lock.fileno(), fcntl.LOCK_EX)
            try:
                yield
            finally:
                fcntl.flock(lock.fileno(), fcntl.LOCK_UN)


def _fsync_dir(directory: Path) -> None:
    fd = os.open(directory, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def _write_atomically(path: Path, data: bytes) -> None:
    """Write `data` to `path` so a reader sees the old file or the whole new one, never a part."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise
    _fsync_dir(path.parent)


def _seed_files(source: Path) -> list[Path]:
    return sorted(
        p for pattern in ("*.xml", "*.yaml") for p in source.glob(pattern) if not p.name.startswith(".")
    )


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
                _fsync_dir(directory.parent)
        except BaseException:
            shutil.rmtree(tmp, ignore_errors=True)
            raise
        return
    # An existing, empty directory (perhaps holding only a lock): copy file by file under the lock.
    with open(directory / ".lock", "a+b") as lock:
        fcntl.flock(lock.fileno(), fcntl.LOCK_EX)
        if not _seed_files(directory):
            for f in files:
                _write_atomically(directory / f.name, f.read_bytes())
