"""The one exception type for errors a user can cause."""
from __future__ import annotations


class IdroError(Exception):
    """Bad input a user can fix: the message names what was wrong and how to fix it.

    The CLI prints it on one line and exits 2; bugs raise anything else.
    """

    def __init__(self, message: str, *, where: str | None = None) -> None:
        self.where = where
        super().__init__(f"{where}: {message}" if where else message)


class StorageError(IdroError):
    """The disk refused a write (full, read-only, not ours to write): nothing was stored."""
