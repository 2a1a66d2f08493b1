"""What the app and `idro run` say, as sentences a household member follows (issue 28 item 5)."""
from __future__ import annotations

from datetime import datetime

import pytest

from engine import events as ev
from idro_tui import wording


def said(query: dict[str, str], names: dict[str, str] | None = None) -> str:
    return wording.understood(ev.Understood({"Identity": "father", **query}),
                              names or {"father": "you", "mother": "Mother"})


@pytest.mark.parametrize(("query", "sentence"), [
    ({"TaskCategory": "Carrying", "Object": "cup", "State": "cup", "Target": "kitchen"},
     "I will bring you the cup from the kitchen."),
    ({"TaskCategory": "Carrying", "Object": "coke", "State": "can", "Target": ""},
     "I will bring you the can of coke."),
    ({"TaskCategory": "Vacuuming", "Target": "living_room"}, "I will vacuum the living room."),
    ({"TaskCategory": "OpeningDoor", "Object": "door", "Target": "kitchen"},
     "I will open the kitchen door."),
    ({"TaskCategory": "Guiding", "Target": "kitchen"}, "I will take you to the kitchen."),
    ({"TaskCategory": "Guiding", "Person": "mother", "Target": "bedroom"},
     "I will take Mother to the bedroom."),
    ({"TaskCategory": "Throwing", "State": "can"}, "I will throw the can away."),
    ({"TaskCategory": "Watering", "Object": "plant"}, "I will do the watering task you taught me."),
])
def test_the_command_is_said_back_as_a_sentence(query: dict[str, str], sentence: str) -> None:
    assert said(query) == sentence


def test_a_spelling_note_follows_the_sentence() -> None:
    text = wording.understood(ev.Understood({"TaskCategory": "Carrying", "Object": "coke"},
                                            ("'brnig' read as 'bring'",)), {})
    assert text == "I will bring you the coke. ('brnig' read as 'bring')"


@pytest.mark.parametrize(("key", "value", "words"), [
    ("accept-state:coke:glass", "can", "you accept a can when you ask for a glass of coke"),
    ("consent:late-vacuuming:living_room", "yes", "you agree to late-vacuuming in the living room"),
    ("word:ditch", "Throwing", "by 'ditch' you mean: Throwing"),
    ("confirmed:pull it nearer", "pull the watering can closer",
     "by 'pull it nearer' you mean: pull the watering can closer (you said yes when I asked)"),
    ("odd-key", "x", "odd-key: x"),
])
def test_preferences_are_said_in_words(key: str, value: str, words: str) -> None:
    assert wording.preference(key, value) == words


def test_timestamps_are_said_as_people_say_them() -> None:
    now = datetime(2026, 12, 19, 23, 0)
    assert wording.when("2026-12-19T12:03:44", now) == "today at 12:03"
    assert wording.when("2026-12-18T09:10:00", now) == "yesterday at 09:10"
    assert wording.when("2025-05-03T18:00:00", now) == "3 May 2025 at 18:00"
    assert "T12:03" not in wording.for_people("created 2026-12-19T12:03:44Z by a run")


def test_a_run_that_did_not_succeed_says_why_and_what_to_do() -> None:
    refused = wording.done(ev.Done("refused", "not understood: no task word in 'flibber'"))
    assert refused.startswith("I did not do it: not understood") and "teach: water the plant" in refused
    failed = wording.done(ev.Done("failed", "no path to book: something may be in the way"))
    assert failed.startswith("I could not do it:") and "Clear the way" in failed
    assert wording.done(ev.Done("success")) == "Done."
    assert "—" not in refused and "!" not in refused


def test_retain_says_what_it_kept_without_a_second_distance() -> None:
    new = wording.stored(ev.Retained("bring-can-of-coke-to-son", True, 0.178,
                                     "adds the can to bring-glass-of-coke, the case reused "
                                     "(distance 0.178)", path="/x.xml"))
    assert new.startswith("★ I keep this as a new case, bring-can-of-coke-to-son") and "0.178" not in new
    used = wording.stored(ev.Retained("bring-glass-of-coke", False, 0.0, "same task, roles and steps "
                                      "as bring-glass-of-coke (the case reused, distance 0.000): the "
                                      "use is recorded there", path="/x.xml"))
    assert used == "↻ I did it as the case bring-glass-of-coke says; I noted that it was used again."
    assert wording.retrieved(ev.Retrieved("bring-glass-of-coke", 0.1291)).endswith(
        "(its distance from your command: 0.129).")
