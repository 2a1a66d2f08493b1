"""Time of day, the one parser: the Time feature, the rules' minutes, case files, scenarios, the CLI.

Files and the CLI write 24-hour "HH:MM" (`is_hhmm`, `hhmm`); retrieval also reads what people
write ("1:00 AM", "12 am", "noon") through `parse_time`. Minutes count from midnight.
"""
from __future__ import annotations

import re
from datetime import UTC, datetime
from functools import lru_cache

DAY_MINUTES = 1440
_HHMM = re.compile(r"([01]?\d|2[0-3]):[0-5]\d")
_LOOSE = re.compile(r"^\s*(\d{1,2})(?::(\d{2}))?(?::\d{2}(?:\.\d+)?)?\s*([ap]\.?m\.?)?\s*$", re.I)
_NAMED = {"midnight": 0, "noon": 720, "midday": 720}


def is_hhmm(text: str, *, two_digit_hour: bool = False) -> bool:
    """A 24-hour "HH:MM" (case files require the two-digit hour; scenarios and the CLI allow "7:30")."""
    if not isinstance(text, str) or not _HHMM.fullmatch(text):
        return False
    return not two_digit_hour or len(text) == 5


def hhmm(text: str) -> str:
    """ "7:30" -> "07:30"; anything that is not a 24-hour time is returned unchanged."""
    return "0" + text if is_hhmm(text) and len(text) == 4 else text


@lru_cache(maxsize=4096)
def parse_time(raw: str) -> int | None:
    """Minutes after midnight for "HH:MM", "H:MM AM/PM", "12 am", "noon"; None if unreadable."""
    text = (raw or "").strip().lower()
    if text in _NAMED:
        return _NAMED[text]
    m = _LOOSE.match(text)
    if not m:
        return None
    hour, minute = int(m.group(1)), int(m.group(2) or 0)
    ampm = (m.group(3) or "").replace(".", "")
    if ampm:
        if not 1 <= hour <= 12:
            return None
        hour = hour % 12 + (12 if ampm == "pm" else 0)
    if hour > 23 or minute > 59:
        return None
    return hour * 60 + minute


def minutes_of(text: str) -> int:
    """Minutes after midnight, or -1 when unknown (the rules' convention)."""
    minutes = parse_time(text)
    return -1 if minutes is None else minutes


def time_distance(a: int, b: int, range_minutes: float) -> float:
    """Cyclic time-of-day distance: 23:30 vs 00:30 is one hour; / range, clipped to 1."""
    diff = abs(a - b) % DAY_MINUTES
    return min(min(diff, DAY_MINUTES - diff) / range_minutes, 1.0)


def now_hhmm() -> str:
    return datetime.now().strftime("%H:%M")


def now_iso() -> str:
    """The moment, for provenance (case uses, learned preferences): ISO 8601, UTC, seconds."""
    return datetime.now(UTC).isoformat(timespec="seconds")
