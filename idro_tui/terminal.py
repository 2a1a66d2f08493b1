"""Text from users and files, made safe to show on a terminal, and a reader that left.

User and file text may hold ESC, OSC or CSI sequences, CR/LF and bidirectional overrides
(a command could print a fake `done: success`, or a clickable link) and Rich markup (`[/]`
stops the printer, `[link=...]` makes a link): `plain` strips the controls, `markup` also
escapes the markup. A closed stdout (`| head -1`) is the reader's choice, not an error:
`reader_left` sends the rest of the output nowhere.
"""
from __future__ import annotations

import contextlib
import os
import re
import sys
from typing import Any

# C0 and C1 controls (DEL too), line and paragraph separators, bidirectional embeddings,
# overrides and isolates.
_CONTROLS = re.compile("[\x00-\x1f\x7f-\x9f\u2028\u2029\u202a-\u202e\u2066-\u2069]")
_SPACES = re.compile("[\t\n\v\f\r\u2028\u2029]")
# A lone surrogate (`"\ud800"` in a YAML or JSON string, as json.dumps writes some emoji) is
# no character: no UTF-8 stream can write it, and a print would raise UnicodeEncodeError.
_SURROGATES = re.compile("[\ud800-\udfff]")


def plain(text: object) -> str:
    """`text` on one line, with no control characters (line breaks and tabs become spaces)
    and a lone surrogate shown as U+FFFD, so any UTF-8 terminal or pipe can take it."""
    return _SURROGATES.sub("\ufffd", _CONTROLS.sub("", _SPACES.sub(" ", str(text))))


def markup(text: object) -> str:
    """`plain(text)` with Rich markup escaped, for a string Rich renders as markup."""
    from rich.markup import escape

    return escape(plain(text))


def reader_left() -> None:
    """stdout's reader is gone: point stdout at /dev/null, so neither later output nor the
    interpreter's flush at exit raises BrokenPipeError again."""
    with contextlib.suppress(OSError, ValueError, AttributeError):
        devnull = os.open(os.devnull, os.O_WRONLY)
        try:
            os.dup2(devnull, sys.stdout.fileno())
        finally:
            os.close(devnull)


_console_class: Any = None


def console(**options: Any) -> Any:
    """A Rich Console whose reader may leave: Rich's own answer to a broken pipe is
    `SystemExit(1)`, which would end a run mid-task (`idro run ... | head -1`); this one goes
    quiet and sends the rest nowhere, and the command goes on to its own exit code."""
    global _console_class
    if _console_class is None:
        from rich.console import Console

        class _Console(Console):
            def on_broken_pipe(self) -> None:
                self.quiet = True
                reader_left()

        _console_class = _Console
    return _console_class(**options)
