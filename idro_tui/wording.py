"""How the app words what it shows people: numbers rounded as a person would say them."""
from __future__ import annotations

import re

_LONG_NUMBER = re.compile(r"(?<![\w.])(\d+)\.(\d{4,})(?![\d.])")


def _round(m: re.Match[str]) -> str:
    value = float(m.group(0))
    if value >= 10:
        return str(round(value))
    return f"{value:.2f}".rstrip("0").rstrip(".")


def for_people(text: str) -> str:
    """'vision saw it 66.52000000000255 s ago' -> 'vision saw it 67 s ago'. Three decimals or
    fewer are kept (a Fig. 4 distance reads 0.129)."""
    return _LONG_NUMBER.sub(_round, text)
