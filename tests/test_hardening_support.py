"""Support for the hardening tests (issue 16), no tests of its own: the CLI in a child process,
bounded in time and memory (a regression that hangs or fills memory fails the test, not the
machine), and small file systems of their own (full, read-only)."""
from __future__ import annotations

import contextlib
import os
import resource
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
N_SHIPPED = len(list((REPO / "cases").glob("*.xml")))
MEMORY_BOUND = 6 << 30  # address space for a child: far above a run, far below a runaway read


def _bounded() -> None:  # pragma: no cover - runs in the child
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_BOUND, MEMORY_BOUND))


def env(tmp: Path, **extra: str) -> dict[str, str]:
    out = {k: v for k, v in os.environ.items() if k not in ("IDRO_CASES", "FORCE_COLOR", "COLORTERM")}
    out.update(PYTHONPATH=str(REPO), MUJOCO_GL="osmesa", XDG_DATA_HOME=str(tmp / "xdg"), **extra)
    return out


def idro(tmp: Path, *args: str, timeout: float = 120, stdin: bytes | None = None,
         code: str = "", **extra: str) -> subprocess.CompletedProcess[str]:
    """`idro ARGS` in a child (after `code`, e.g. a patch); stdout and stderr as text."""
    script = f"import sys\n{code}\nfrom idro_tui.cli import main\nsys.exit(main(sys.argv[1:]))\n"
    done = subprocess.run([sys.executable, "-c", script, *args], cwd=REPO, env=env(tmp, **extra),
                          capture_output=True, timeout=timeout, input=stdin, preexec_fn=_bounded)
    return subprocess.CompletedProcess(done.args, done.returncode,
                                       done.stdout.decode("utf-8", "replace"),
                                       done.stderr.decode("utf-8", "replace"))


def one_line_error(result: subprocess.CompletedProcess[str]) -> str:
    """The stderr of a refused command: one `idro:` line, no traceback."""
    assert "Traceback" not in result.stderr, result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("idro: "), result.stderr
    return lines[0]


def no_traceback(result: subprocess.CompletedProcess[str]) -> None:
    assert "Traceback" not in result.stderr and "Error:" not in result.stderr.replace(
        "StorageError", ""), result.stderr[-2000:]


@contextlib.contextmanager
def tmpfs(where: Path, size: str) -> Iterator[Path]:
    """A small file system of its own at `where` (needs the right to mount: else the test skips)."""
    import pytest

    where.mkdir(parents=True, exist_ok=True)
    done = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(where)],
                          capture_output=True)
    if done.returncode != 0:
        pytest.skip("cannot mount a tmpfs here (needs privileges)")
    try:
        yield where
    finally:
        subprocess.run(["umount", "-l", str(where)], capture_output=True)


def remount(where: Path, options: str) -> None:
    subprocess.run(["mount", "-o", f"remount,{options}", str(where)], check=True, capture_output=True)
