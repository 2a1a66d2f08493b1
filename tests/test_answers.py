"""Answer understanding: plain words -> polarity and value (rules/answers.yaml)."""
from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from engine.decisions import Ask
from engine.understand.answers import Interpretation, interpret, load_words, tokens

STATE = Ask("interaction", "ask-when-object-state-differs", "object-state:coke:glass:can",
            "I found a can of coke, not a glass. Is a can of coke O.K.?", "object-state",
            options=("can", "glass"))
YES_NO = Ask("interaction", "ask-to-retry-when-recovery-exhausted", "retry:5:Navigation:1",
             "I could not complete Navigation; try again?", "retry", options=("yes", "no"))


@pytest.mark.parametrize(("answer", "polarity", "value"), [
    ("A can of coke is also O.K.", "yes", "can"),
    ("no, a glass please", "no", "glass"),
    ("I'd rather have a glass", "no", "glass"),
    ("I\u2019d rather have a glass", "no", "glass"),
    ("I'd rather have the can", "yes", "can"),
    ("a tin is fine", "yes", "can"),
    ("a can is not ok", "no", "can"),
    ("yes", "yes", None),
    ("no", "no", None),
    ("what?", "unknown", None),
])
def test_object_state_answers(answer: str, polarity: str, value: str | None) -> None:
    assert interpret(answer, STATE) == Interpretation(polarity, value)


@pytest.mark.parametrize("answer", ["yes", "Sure", "ok", "OK!", "fine", "o.k.", "No problem",
                                    "yes, please try again", "go ahead"])
def test_yes_words(answer: str) -> None:
    assert interpret(answer, YES_NO).polarity == "yes"


@pytest.mark.parametrize("answer", ["no", "Nope", "not ok", "no thanks", "don't", "stop"])
def test_no_words(answer: str) -> None:
    assert interpret(answer, YES_NO).polarity == "no"


def test_a_choice_question_counts_only_its_options_as_values() -> None:
    which = Ask("interaction", "ask-which-state-when-ambiguous", "which-state:coke",
                "There is a can and a glass of coke. Which one?", "which-state",
                options=("can", "glass"))
    assert interpret("the bottle", which) == Interpretation("unknown", None)
    assert interpret("the glass one", which).value == "glass"


def test_lexicon_values_name_objects() -> None:
    what = Ask("interaction", "ask-which-object-for-deictic-command", "which-object",
               "What should I bring you?", "which-object")
    assert interpret("the book please", what, ["book", "coke"]) == Interpretation("yes", "book")
    assert interpret("a cola", what, {"cola": "coke"}).value == "coke"


def test_o_k_spellings_are_one_word() -> None:
    assert tokens("O.K. o.k O. K.") == ["ok", "ok", "ok"]


def test_the_words_are_data(tmp_path: Path) -> None:
    words = tmp_path / "answers.yaml"
    words.write_text("affirmative: {phrases: [], words: [ja]}\n"
                     "negative: {phrases: [], words: [nein]}\n"
                     "preference_markers: []\nvalues: {dose: can}\n")
    loaded = load_words(words)
    assert interpret("ja", YES_NO, words=loaded).polarity == "yes"
    assert interpret("nein", YES_NO, words=loaded).polarity == "no"
    assert interpret("yes", YES_NO, words=loaded).polarity == "unknown"
    assert interpret("eine Dose", STATE, words=loaded) == Interpretation("yes", "can")


@given(st.text(max_size=80))
def test_any_text_reads_as_yes_no_or_unknown(text: str) -> None:
    reading = interpret(text, STATE)
    assert reading.polarity in {"yes", "no", "unknown"}
    assert reading.value in {None, "can", "glass"}
