"""The files the product reads and writes, opened so that a hostile or unlucky directory
cannot turn them against it: input is read only from regular files and only up to a bound
(a FIFO, a device or /dev/zero behind a symlink never blocks nor fills memory); the
product's own lock and temp files are opened without following symbolic links.
"""
from __future__ import annotations

import contextlib
import errno
import fcntl
import os
import stat
from collections.abc import Iterator
from pathlib import Path

from engine.errors import IdroError, StorageError

_KINDS = ((stat.S_ISDIR, "a directory"), (stat.S_ISFIFO, "a FIFO"), (stat.S_ISCHR, "a device"),
          (stat.S_ISBLK, "a device"), (stat.S_ISSOCK, "a socket"), (stat.S_ISLNK, "a symbolic link"))


def kind_of(mode: int) -> str:
    """What a non-regular file is, in words ("a FIFO", "a device", ...)."""
    return next((name for test, name in _KINDS if test(mode)), "not a regular file")


def read_regular(path: Path | str, *, limit: int, what: str, follow: bool = True) -> bytes:
    """The bytes of a regular file of at most `limit` bytes; IdroError otherwise.

    `follow=False` refuses a symbolic link itself (files found inside a directory the
    product reads, whose links may point anywhere); a name the user gave is followed, but
    what it names must still be a regular file."""
    flags = os.O_RDONLY | os.O_NONBLOCK | os.O_CLOEXEC | (0 if follow else os.O_NOFOLLOW)
    try:
        fd = os.open(path, flags)
    except OSError as exc:
        if exc.errno == errno.ELOOP and not follow:
            raise IdroError(f"{what} is a symbolic link; only regular files are read here: "
                            "replace the link by a copy of the file", where=str(path)) from None
        raise IdroError(f"cannot read {what} ({exc.strerror or exc}); check the path",
                        where=str(path)) from None
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise IdroError(f"{what} is {kind_of(st.st_mode)}, not a regular file; "
                            "give a regular file", where=str(path))
        if st.st_size > limit:
            raise IdroError(f"{what} is {st.st_size} bytes, over the {limit}-byte bound",
                            where=str(path))
        chunks, size = [], 0
        while size <= limit:  # the size may grow while we read: never past the bound
            chunk = os.read(fd, min(1 << 20, limit + 1 - size))
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
        if size > limit:
            raise IdroError(f"{what} grew past the {limit}-byte bound while being read",
                            where=str(path))
        return b"".join(chunks)
    except OSError as exc:
        raise IdroError(f"cannot read {what} ({exc.strerror or exc}); check the path",
                        where=str(path)) from None
    finally:
        os.close(fd)


def storage_error(directory: Path | str, exc: OSError, doing: str) -> StorageError:
    """One line for a write the disk refused: the directory, the cause and the fix."""
    cause = exc.strerror or str(exc)
    fix = {errno.ENOSPC: "free some space", errno.EDQUOT: "free some space (disk quota)",
           errno.EROFS: "the file system is read-only: use a writable --cases DIR",
           errno.EACCES: "make it writable or use another --cases DIR",
           errno.EPERM: "make it writable or use another --cases DIR",
           errno.ELOOP: "a symbolic link stands where the product keeps its own file: remove it"}
    hint = fix.get(exc.errno or 0, "check the directory")
    return StorageError(f"cannot {doing} ({cause}); {hint}", where=str(directory))


@contextlib.contextmanager
def locked(path: Path, *, shared: bool = False) -> Iterator[int]:
    """Hold an flock on `path` (created when missing, never through a symlink); yields its fd.

    The lock file is kept at least 8 bytes long (a count the case base keeps there), so a
    later write of it never needs a new block on a full disk."""
    try:
        fd = os.open(path, os.O_RDWR | os.O_CREAT | os.O_NOFOLLOW | os.O_CLOEXEC | os.O_NONBLOCK,
                     0o644)
    except OSError as exc:
        raise storage_error(path.parent, exc, f"open the lock file {path.name}") from None
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise StorageError(f"the lock file {path.name} is {kind_of(st.st_mode)}; remove it",
                               where=str(path.parent))
        fcntl.flock(fd, fcntl.LOCK_SH if shared else fcntl.LOCK_EX)
        try:
            if not shared and os.fstat(fd).st_size < 8:
                try:
                    os.pwrite(fd, os.pread(fd, 8, 0).ljust(8, b"\0"), 0)
                except OSError as exc:
                    raise storage_error(path.parent, exc, f"write the lock file {path.name}") from None
            yield fd
        finally:
            fcntl.flock(fd, fcntl.LOCK_UN)
    finally:
        os.close(fd)


def open_directory(path: Path | str, *, follow: bool = True, dir_fd: int | None = None) -> int:
    """A descriptor of a directory (`follow=False`: never through a symbolic link)."""
    flags = os.O_RDONLY | os.O_DIRECTORY | os.O_CLOEXEC | (0 if follow else os.O_NOFOLLOW)
    return os.open(path, flags, dir_fd=dir_fd)


def fsync_dir(directory: Path | str | int) -> None:
    if isinstance(directory, int):
        os.fsync(directory)
        return
    fd = open_directory(directory)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


@contextlib.contextmanager
def locked_directory(path: Path) -> Iterator[None]:
    """Hold an exclusive flock on a directory itself: a lock that needs no file of its own."""
    try:
        fd = open_directory(path)
    except OSError as exc:
        raise storage_error(path, exc, "lock the directory") from None
    try:
        fcntl.flock(fd, fcntl.LOCK_EX)
        yield
    finally:
        os.close(fd)  # releases the lock
