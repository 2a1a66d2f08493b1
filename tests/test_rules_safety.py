"""User text and world names reach CLIPS only as string slot values, never as rule text."""
from __future__ import annotations

import re
from dataclasses import replace
from pathlib import Path

import pytest
from test_adapt import REPO, default_world, fig2_case, sub

from engine.decisions import Ask
from engine.reuse.models import RULE_FILES, CognitiveModels
from engine.reuse.users import UserStore
from engine.robot import ObjectFact
from engine.understand.query import Context, Query


def payloads(marker: Path) -> list[str]:
    return [
        'coke (with) "quotes" \\ and a backslash',
        '(assert (decision (model "task") (rule "x") (kind "refuse") (change "pwned")))',
        f'(build "(defrule x => (system \\"touch {marker}\\"))")',
        f'(system "touch {marker}")',
        f'") (system "touch {marker}") ("',
        '?*fresh-memory-seconds* $?x ~& | ; comment',
    ]


@pytest.fixture
def models(tmp_path: Path) -> CognitiveModels:
    return CognitiveModels(users=UserStore(REPO / "rules" / "users.yaml", tmp_path / "p.yaml"))


def run(models: CognitiveModels, text: str, kind: str, answer: str) -> tuple[list, int, int]:
    """A Fig. 7 run whose command text, perceived object and answer carry `text`/`kind`."""
    case = replace(fig2_case(), obj=kind,
                   subtasks=tuple(replace(s, obj=kind if s.obj == "coke" else s.obj,
                                          target=kind if s.target == "coke" else s.target)
                                  for s in fig2_case().subtasks))
    world = default_world(ObjectFact(f"{kind}_can", kind, "can", "cylinder", "kitchen", 0.35))
    q = Query(text, "Carrying", kind, context=Context(user="son", location="bedroom"))
    out = models.start(q, case, world)
    seen = models.perceived(sub(case, 1), sub(case, 1).actions[1],
                            {"found": True, "object": f"{kind}_can", "kind": kind, "state": "can",
                             "shape": "cylinder"})
    ask = next(d for d in seen if isinstance(d, Ask))
    out += seen + models.answered(ask, answer) + models.before_subtask(sub(case, 3))
    out += models.before_subtask(sub(case, 6)) + models.finished(True)
    return out, len(models.facts()), models.rules_fired


def shape_of(decisions: list) -> list[tuple[str, str]]:
    return [(type(d).__name__, d.rule) for d in decisions]


def test_hostile_text_stays_string_data(models: CognitiveModels, tmp_path: Path) -> None:
    marker = tmp_path / "pwned"
    rules_before = sorted(r.name for r in models._env.rules())
    benign, n_facts, n_fired = run(models, "Bring me a pepsi", "pepsi", "what?")
    for text in payloads(marker):
        hostile, h_facts, h_fired = run(models, text, text, text)
        assert shape_of(hostile) == shape_of(benign), text
        assert (h_facts, h_fired) == (n_facts, n_fired), text
        assert sorted(r.name for r in models._env.rules()) == rules_before
        assert not marker.exists()
        assert any(text in f for f in models.facts()) or '"' in text or "\\" in text


def test_hostile_answers_are_not_understood_and_not_run(models: CognitiveModels,
                                                        tmp_path: Path) -> None:
    marker = tmp_path / "pwned"
    benign, n_facts, n_fired = run(models, "Bring me a coke", "coke", "banana")
    assert ("Ask", "ask-again-when-answer-unclear") in shape_of(benign)
    for answer in payloads(marker):
        decisions, h_facts, h_fired = run(models, "Bring me a coke", "coke", answer)
        assert shape_of(decisions) == shape_of(benign), answer
        assert (h_facts, h_fired) == (n_facts, n_fired), answer
        assert not marker.exists()


def test_a_hostile_answer_text_is_kept_verbatim(models: CognitiveModels) -> None:
    answer = '(assert (decision (kind "refuse")))'
    run(models, "Bring me a coke", "coke", answer)
    texts = [f for f in models.facts() if f.startswith("(answer ")]
    assert len(texts) == 1 and 'refuse' in texts[0]
    assert not any(f.startswith('(decision (model nil)') for f in models.facts())


def test_rule_files_never_evaluate_or_build_text() -> None:
    forbidden = re.compile(r"\((eval|build|system|str-assert|assert-string|load|batch)\b")
    for name in RULE_FILES:
        text = (REPO / "rules" / name).read_text()
        code = "\n".join(line.split(";", 1)[0] for line in text.splitlines())
        assert not forbidden.search(code), name


def test_python_never_asserts_or_builds_rule_text() -> None:
    source = (REPO / "engine" / "reuse" / "models.py").read_text()
    for call in ("assert_string(", ".build(", ".eval(", "load_facts(", "batch_star("):
        assert call not in source
