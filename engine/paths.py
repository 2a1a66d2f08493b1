"""Where the shipped knowledge lives, in a checkout and in an installed wheel."""
from __future__ import annotations

import os
from pathlib import Path

_HERE = Path(__file__).resolve().parent
# In a wheel, cases/, rules/ and scenarios/ are installed as idro_data/ beside engine/;
# in a checkout they sit at the repository's root.
_DATA = _HERE.parent / "idro_data"
DATA_ROOT = _DATA if _DATA.is_dir() else _HERE.parent


def shipped_cases_dir() -> Path:
    return DATA_ROOT / "cases"


def rules_dir() -> Path:
    return DATA_ROOT / "rules"


def scenarios_dir() -> Path:
    return DATA_ROOT / "scenarios"


def default_user_cases_dir() -> Path:
    """The user's own case base: $IDRO_CASES, else ~/.local/share/idro/cases."""
    env = os.environ.get("IDRO_CASES")
    if env:
        return Path(env).expanduser()
    base = os.environ.get("XDG_DATA_HOME") or str(Path.home() / ".local" / "share")
    return Path(base) / "idro" / "cases"


def default_state_dir() -> Path:
    """Per-user learned state (preferences): beside the user's case base."""
    return default_user_cases_dir().parent


def is_world_path(ref: object) -> bool:
    """A world reference that is a file's path (`./flat.yaml`), not a shipped world's name."""
    text = str(ref)
    return isinstance(ref, Path) or "/" in text or "\\" in text or text.endswith((".yaml", ".yml"))
