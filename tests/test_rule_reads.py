"""RuleReads: the case's and the world's facts no rule can match are left out of CLIPS, and
leaving them out changes no decision."""
from __future__ import annotations

from pathlib import Path

import pytest
from test_adapt import REPO, coke_query, default_world, fig2_case, run_fig7

from engine.reuse.models import CognitiveModels
from engine.reuse.reads import ALL, RuleReads, parse
from engine.reuse.users import UserStore
from engine.robot import DoorFact, ObjectFact

TEMPLATES = """
(deftemplate action (slot name) (slot value (default "")))
(deftemplate door (slot id) (slot open))
(deftemplate note (slot text))
(deftemplate tag (slot name))
"""


def reads(rules: str) -> RuleReads:
    return RuleReads([TEMPLATES + rules])


def test_a_pattern_with_string_constants_reads_only_facts_that_agree() -> None:
    r = reads('(defrule push (action (name "Push") (value ?v)) => (printout t ?v))')
    assert r.tests("action") == [{"name": "Push"}]
    slots = ("name", "value")
    assert r.matched("action", slots, [("Push", "1"), ("Navigation", "2")]) == [("Push", "1")]


def test_a_pattern_testing_no_constant_reads_every_fact() -> None:
    r = reads('(defrule any (action (name ?n&~"Push")) => (printout t ?n))\n'
              '(defrule push (action (name "Push")) => (printout t x))')
    assert r.tests("action") is ALL


def test_a_template_no_rule_names_is_never_read_and_a_query_reads_in_full() -> None:
    r = reads('(defrule q (door (id ?d)) (test (any-factp ((?t tag)) (eq ?t:name ?d))) => (printout t ?d))')
    assert r.tests("note") == [] and r.matched("note", ("text",), [("hi",)]) == []
    assert r.tests("tag") is ALL and r.tests("door") is ALL


def test_a_function_only_python_calls_reads_nothing() -> None:
    r = reads("(deffunction forget () (do-for-all-facts ((?n note)) TRUE (retract ?n)))\n"
              "(deffunction dump () (progn$ (?f (get-fact-list)) (printout t ?f)))\n"
              '(defrule w (door (id "a")) => (printout t x))')
    assert r.tests("note") == [] and r.tests("door") == [{"id": "a"}]


def test_a_rule_walking_every_fact_reads_every_template() -> None:
    r = reads("(deffunction walk () (progn$ (?f (get-fact-list)) (printout t ?f)))\n"
              '(defrule w (door (id "a")) => (walk))')
    assert all(r.tests(t) is ALL for t in ("action", "door", "note", "tag"))


def test_strings_and_comments_do_not_confuse_the_reader() -> None:
    forms = parse('(defrule r ; (action (name "X"))\n (note (text "a ) ; \\"b")) => )')
    assert forms[0][2][1][1].text == 'a ) ; "b'


def test_the_shipped_rules_read_actions_only_by_the_arm_moves() -> None:
    models = CognitiveModels()
    names = {t.get("name") for t in models._reads.tests("action")}
    assert names == {"PushWithArm", "PullWithArm"}
    assert models._reads.tests("subtask") is ALL and models._reads.tests("thing") is ALL


class _ReadsAll(RuleReads):
    def matched(self, template, slots, rows):
        return rows


@pytest.mark.parametrize("user", ["son", "father", "grandmother", "guest"])
@pytest.mark.parametrize("closed", [False, True])
def test_leaving_out_the_unread_facts_changes_no_decision(tmp_path: Path, user: str, closed: bool) -> None:
    doors = (DoorFact("bedroom_door", ("bedroom", "living_room"), True),
             DoorFact("kitchen_door", ("kitchen", "living_room"), not closed))
    world = default_world(ObjectFact("coke_can", "coke", "can", "cylinder", "kitchen", 0.35), doors=doors)
    runs = []
    for full in (False, True):
        models = CognitiveModels(users=UserStore(REPO / "rules" / "users.yaml", tmp_path / f"{full}.yaml"))
        if full:
            models._reads = _ReadsAll([])
        start = models.start(coke_query(user), fig2_case(), world)
        runs.append((start, models.rules_fired, run_fig7(models, user), models.rules_fired))
    assert runs[0] == runs[1]
