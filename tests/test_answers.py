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
    ("a can is not ok", "no", "glass"),  # the offered refused: the other option is the one wanted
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


# ---- the grid: phrasings x the question kinds there are -----------------------------------

LATE_NIGHT = Ask("needs", "ask-before-vacuuming-late", "late-night",
                 "It is late (23:30); vacuuming is noisy. Vacuum anyway?", "late-night",
                 options=("yes", "no"))
READY = Ask("interaction", "", "yes-no", "ready?", "yes-no")  # as engine/session.py `yes` asks
RETRY = Ask("interaction", "ask-to-retry-when-recovery-exhausted", "retry:3:GraspCylinder",
            "I could not complete GraspCylinder in GraspObject. Shall I try again?", "retry",
            options=("yes", "no"))
KINDS = {"object-state": STATE, "late-night": LATE_NIGHT, "ready": READY, "retry": RETRY}

# phrasing -> the polarity for every question kind
POLARITY_GRID = {
    "yes": [
        "yes", "sure", "of course", "absolutely", "go ahead", "no problem", "why not",
        # indifference gives leave ("it doesn't matter" is read as yes: leave to go on)
        "I don't mind", "i do not mind", "either is fine", "whatever you like", "doesn't matter",
        "it doesn't matter", "any is fine", "I don't care", "up to you", "no, I don't mind",
        "no, go ahead", "no worries",
    ],
    "no": [
        "no", "nope", "absolutely not", "not really", "of course not", "certainly not",
        "definitely not", "please don't", "I'd rather not", "not now", "no thanks", "no, thank you",
        "ok, stop", "yes, but not now", "never", "no way", "not at all",
    ],
    "unknown": [
        "not sure", "I don't know", "hmm, I am not sure", "no idea", "I'm not certain",
        "I'm not too sure", "can you repeat that", "can you repeat the question?", "say again",
        "say that again?", "pardon", "pardon?", "sorry?", "what?", "maybe", "come again?",
        "I didn't catch that", "what did you say", "dunno", "yes, I'm not sure",
    ],
}


@pytest.mark.parametrize("kind", sorted(KINDS))
@pytest.mark.parametrize(("answer", "polarity"),
                         [(a, p) for p, answers in POLARITY_GRID.items() for a in answers])
def test_answer_grid_reads_the_same_for_every_question_kind(kind: str, answer: str, polarity: str) -> None:
    assert interpret(answer, KINDS[kind]).polarity == polarity


@pytest.mark.parametrize(("answer", "reading"), [
    ("can you repeat that", Interpretation("unknown", None)),  # "can" is the verb here
    ("yes, but not the can", Interpretation("no", "glass")),
    ("sure, but not a can", Interpretation("no", "glass")),
    ("ok but not the can", Interpretation("no", "glass")),
    ("no, a can is fine", Interpretation("yes", "can")),
    ("no, the can is ok", Interpretation("yes", "can")),
    ("no no, a tin is fine", Interpretation("yes", "can")),
    ("I don't mind a can", Interpretation("yes", "can")),
    ("I don't want the can, bring me a glass", Interpretation("no", "glass")),
    ("not the can", Interpretation("no", "glass")),
    ("the can is fine, not the glass", Interpretation("yes", "can")),
    ("not the glass, the can", Interpretation("yes", "can")),
    ("a glass, not the can", Interpretation("no", "glass")),
    ("I don't mind, but I'd rather have a glass", Interpretation("no", "glass")),
    ("can I have a glass instead?", Interpretation("no", "glass")),
    ("not sure, a can maybe", Interpretation("unknown", None)),
])
def test_object_state_answers_that_scope_a_value(answer: str, reading: Interpretation) -> None:
    assert interpret(answer, STATE) == reading


def test_a_which_state_answer_that_refuses_one_names_the_other() -> None:
    which = Ask("interaction", "ask-which-state-when-ambiguous", "which-state:coke",
                "There is a can and a glass of coke. Which one?", "which-state",
                options=("can", "glass"))
    assert interpret("not the can", which).value == "glass"
    assert interpret("not the glass", which).value == "can"
    assert interpret("I don't know", which).value is None  # asked again


@pytest.mark.parametrize(("answer", "decided"), [
    ("absolutely not", "keep-case-state-when-user-declines"),
    ("yes, but not the can", "keep-case-state-when-user-declines"),
    ("no, a can is fine", "accept-perceived-state"),
    ("I don't mind", "accept-perceived-state"),
    ("not sure", "ask-again-when-answer-unclear"),
    ("can you repeat that", "ask-again-when-answer-unclear"),
])
def test_the_object_state_answer_reaches_clips_as_its_decision(tmp_path: Path, answer: str,
                                                               decided: str) -> None:
    """Through the real cognitive models (rules/*.clp): the reading decides the plan."""
    from engine.reuse.models import CognitiveModels
    from engine.reuse.users import UserStore
    from tests.test_adapt import REPO, run_fig7

    models = CognitiveModels(users=UserStore(REPO / "rules" / "users.yaml", tmp_path / "prefs.yaml"))
    rules = {d.rule for d in run_fig7(models, answer=answer)["answered"]}
    assert decided in rules, rules
