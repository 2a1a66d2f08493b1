"""Which facts the rules can match, read from the rules' own text (rules/*.clp).

A fact no rule pattern or fact-set query can see changes no decision, and asserting it costs
a Python->C crossing per slot and a trip through the Rete network: `RuleReads` lets the fact
writer leave it out. A template is read in full when some pattern of it tests no slot
against a string constant, or when a fact-set query (any-factp, find-fact, do-for-all-facts
...) in a rule or a function a rule calls names it; otherwise only facts that agree with one
of its patterns' string constants can match (rules/needs.clp reads `action` facts only as
PushWithArm or PullWithArm). A template no rule names at all (case-feature, kept for the
explanation of a case) is never asserted. Conservative by construction: whatever the reader
cannot place reads everything.
"""
from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

_TOKEN = re.compile(r'"(?:[^"\\]|\\.)*"|[()]|[^\s()"]+')
_QUERIES = frozenset({"any-factp", "find-fact", "find-all-facts", "do-for-fact", "do-for-all-facts",
                      "delayed-do-for-all-facts"})
_GROUPS = frozenset({"not", "and", "or", "exists", "forall", "logical"})
ALL = None  # a template every fact of which a rule may read
_UNCOMPILED = object()


@dataclass(frozen=True)
class Str:
    """A string literal of the rule text (kept apart from symbols)."""
    text: str


Form = str | Str | list


def parse(text: str) -> list[Form]:
    """CLIPS text -> nested lists of symbols, Str literals and lists (comments dropped)."""
    code = "\n".join(_uncommented(line) for line in text.splitlines())
    stack: list[list[Form]] = [[]]
    for tok in _TOKEN.findall(code):
        if tok == "(":
            stack.append([])
        elif tok == ")":
            if len(stack) > 1:
                done = stack.pop()
                stack[-1].append(done)
        elif tok.startswith('"'):
            stack[-1].append(Str(re.sub(r"\\(.)", r"\1", tok[1:-1])))
        else:
            stack[-1].append(tok)
    return stack[0]


def _uncommented(line: str) -> str:
    """The line up to a `;` that is not inside a string."""
    quoted = False
    for i, c in enumerate(line):
        if c == '"' and (i == 0 or line[i - 1] != "\\"):
            quoted = not quoted
        elif c == ";" and not quoted:
            return line[:i]
    return line


class RuleReads:
    """Per template, the string-constant tests of each pattern that names it (ALL: read in full)."""

    def __init__(self, texts: Iterable[str]) -> None:
        forms = [f for text in texts for f in parse(text)]
        self.templates = {f[1] for f in forms if isinstance(f, list) and f[:1] == ["deftemplate"]}
        self._patterns: dict[str, list[dict[str, str]]] = {}
        self._whole: set[str] = set()
        self._compiled: dict[tuple[str, tuple[str, ...]], list | None] = {}
        rules = [f for f in forms if isinstance(f, list) and f[:1] == ["defrule"]]
        called = _called(rules, forms)
        for rule in rules:
            lhs, rhs = _sides(rule)
            for ce in lhs:
                self._ce(ce)
            self._queries(rhs)
        for function in called:
            self._queries(function)
        if any(_mentions(f, {"get-fact-list"}) for f in rules + called):
            self._whole.update(self.templates)  # facts reached without naming their template

    def tests(self, template: str) -> list[dict[str, str]] | None:
        """The constant tests of the patterns of `template`: [] when nothing reads it, ALL
        when some reader takes every fact."""
        if template in self._whole or template not in self.templates:
            return ALL  # not a deftemplate of these files (an implied fact): say nothing
        patterns = self._patterns.get(template, [])
        return ALL if any(not p for p in patterns) else patterns

    def matched(self, template: str, slots: tuple[str, ...], rows: Iterable[Sequence[object]]):
        """The rows (values in the order of `slots`) a rule pattern of `template` can match."""
        conditions = self._compiled.get((template, slots), _UNCOMPILED)
        if conditions is _UNCOMPILED:
            conditions = self._compiled[(template, slots)] = self._compile(template, slots)
        if conditions is ALL:
            return rows
        return [row for row in rows if _agrees(row, conditions)]

    def _compile(self, template: str, slots: tuple[str, ...]) -> list[tuple[tuple[int, str], ...]] | None:
        """Per pattern, (slot position, constant) pairs; a tested slot the rows do not give
        holds its default, which may match: it is not tested here."""
        tests = self.tests(template)
        if tests is ALL:
            return ALL
        where = {s: i for i, s in enumerate(slots)}
        return [tuple((where[s], v) for s, v in p.items() if s in where) for p in tests]

    def _ce(self, ce: Form) -> None:
        if not isinstance(ce, list) or not ce:
            return
        head = ce[0]
        if isinstance(head, str) and head in _GROUPS:
            for sub in ce[1:]:
                self._ce(sub)
        elif isinstance(head, str) and head == "test":
            self._queries(ce)
        elif isinstance(head, str) and head in self.templates:
            self._patterns.setdefault(head, []).append(_constants(ce[1:]))
        else:
            self._queries(ce)

    def _queries(self, form: Form) -> None:
        """Templates a fact-set query names anywhere in `form` are read in full."""
        if not isinstance(form, list):
            return
        if form and isinstance(form[0], str) and form[0] in _QUERIES and isinstance(form[1:2], list) \
                and len(form) > 1 and isinstance(form[1], list):
            for binding in form[1]:
                names = binding[1:] if isinstance(binding, list) else []
                if any(not isinstance(n, str) or n.startswith("?") for n in names):
                    self._whole.update(self.templates)  # a template named by a variable
                self._whole.update(n for n in names if isinstance(n, str))
        for sub in form:
            self._queries(sub)


def _agrees(row: Sequence[object], conditions: list[tuple[tuple[int, str], ...]]) -> bool:
    """Whether the row has every (position, constant) of some pattern."""
    for each in conditions:
        for i, v in each:
            if row[i] != v:
                break
        else:
            return True
    return False


def _called(rules: list[list], forms: list[Form]) -> list[list]:
    """The deffunctions a rule calls, directly or through another: only what rules run can see
    facts (forget-run and fact-rows, which only Python calls, do not count)."""
    functions = {f[1]: f for f in forms if isinstance(f, list) and f[:1] == ["deffunction"]}
    called: dict[str, list] = {}
    todo = list(rules)
    while todo:
        form = todo.pop()
        for name, function in functions.items():
            if name not in called and _mentions(form, {name}):
                called[name] = function
                todo.append(function)
    return list(called.values())


def _mentions(form: Form, names: set[str]) -> bool:
    if isinstance(form, list):
        return any(_mentions(f, names) for f in form)
    return isinstance(form, str) and form in names


def _sides(rule: list) -> tuple[list, list]:
    """(the LHS conditional elements, the RHS actions) of a defrule form; `?f <- (pattern)`
    gives its pattern."""
    body = rule[2:]
    arrow = body.index("=>") if "=>" in body else len(body)
    lhs = [ce for ce in body[:arrow] if isinstance(ce, list) and ce[:1] != ["declare"]]
    return lhs, body[arrow + 1:]


def _constants(slots: Sequence[Form]) -> dict[str, str]:
    """slot -> string constant, for the slots a pattern tests against one string literal."""
    out = {}
    for slot in slots:
        if isinstance(slot, list) and len(slot) == 2 and isinstance(slot[0], str) \
                and isinstance(slot[1], Str):
            out[slot[0]] = slot[1].text
    return out
