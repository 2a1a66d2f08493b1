"""The plan as a BehaviorTree.CPP v4 XML tree, with the TreeNodesModel Groot2 reads, and its XSD.

Every atomic action of rules/taxonomy.yaml is an Action node whose ports are its `value`
(typed from its params) and what the Robot interface's ActionRequest carries (export.yaml
`ports`). `xsd()` writes the schema BehaviorTree.CPP's own `writeTreeXSD(factory)` would write
for a factory with those nodes registered (compact notation), so a tree is checked with lxml
alone; `tick_in_btcpp()` loads and ticks it in BehaviorTree.CPP itself when behaviortreepy is
installed (its Python registration cannot declare ports: see docs/export.md).
"""
from __future__ import annotations

from functools import lru_cache

from lxml import etree

from engine.errors import IdroError
from engine.export import tree as t
from engine.export.model import ExportPlan
from engine.export.tree import Node, build, wording
from engine.rtdl.taxonomy import ActionSpec, Taxonomy

FORMAT = "4"
_CPP_TYPE = {"string": "std::string", "float": "double", "integer": "int", "boolean": "bool"}
_XSD_TYPE = {"std::string": "stringOrBlackboardType", "double": "decimalOrBlackboardType",
             "int": "integerOrBlackboardType", "bool": "booleanOrBlackboardType"}
# BehaviorTree.CPP's built-in nodes the trees use, with their ports (its own manifests)
BUILTINS = {"Sequence": ("control", {}), "Fallback": ("control", {}),
            "RetryUntilSuccessful": ("decorator", {"num_attempts": "int"}),
            "Script": ("action", {"code": "std::string"}), "AlwaysFailure": ("action", {}),
            "AlwaysSuccess": ("action", {})}


def _value_type(spec: ActionSpec) -> str | None:
    kind = spec.params.get("value")
    if kind is None:
        return None
    return "std::string" if spec.choices() else _CPP_TYPE.get(kind, "std::string")


def ports(spec: ActionSpec) -> dict[str, str]:
    """An action node's input ports: name -> BehaviorTree.CPP type."""
    out = dict.fromkeys(wording()["ports"], "std::string")
    value = _value_type(spec)
    if value is not None:
        out["value"] = value
    return out


def to_xml(plan: ExportPlan, taxonomy: Taxonomy) -> str:
    root = etree.Element("root", BTCPP_format=FORMAT, main_tree_to_execute=plan.case_id or "plan")
    root.append(etree.Comment(f" IDRO plan from {plan.source} {plan.case_id}: {plan.task_category}, "
                              f"{plan.state + ' of ' if plan.state else ''}{plan.obj or '-'} "
                              f"for {plan.user or '-'} "))
    tree = etree.SubElement(root, "BehaviorTree", ID=plan.case_id or "plan")
    tree.append(_element(build(plan), plan, taxonomy))
    root.append(nodes_model(taxonomy))
    return etree.tostring(root, pretty_print=True, xml_declaration=True, encoding="UTF-8").decode()


def _element(node: Node, plan: ExportPlan, taxonomy: Taxonomy) -> etree._Element:
    if node.kind in (t.SEQUENCE, t.FALLBACK, t.RETRY):
        tag = {t.SEQUENCE: "Sequence", t.FALLBACK: "Fallback", t.RETRY: "RetryUntilSuccessful"}[node.kind]
        el = etree.Element(tag, name=node.name)
        if node.kind == t.RETRY:
            el.set("num_attempts", str(node.attempts))
        el.extend(_element(c, plan, taxonomy) for c in node.children)
        return el
    if node.kind == t.FACTS:
        code = "; ".join(f"{k}:='{v.replace(chr(39), '')}'" for k, v in node.facts)
        return etree.Element("Script", name=node.name, code=code)
    if node.kind == t.SAFE_STOP:
        return etree.Element(wording()["safe_stop"]["id"], name=node.name)
    if node.kind == t.FAILURE:
        return etree.Element("AlwaysFailure", name=node.name)
    assert node.kind == t.ACTION and node.step is not None and node.part is not None
    step, part = node.step, node.part
    spec = taxonomy.actions.get(step.name)
    if spec is None:
        raise IdroError(f"step {step.key} is {step.name!r}, which rules/taxonomy.yaml does not have; "
                        "run `idro cases validate`")
    el = etree.Element(step.name, name=node.name, subtask=part.name)
    for key, value in (("target", part.target), ("object", part.obj or plan.obj), ("value", step.value)):
        if value:
            el.set(key, value)
    el.set("state", "{state}")
    el.set("user", "{user}")
    return el


@lru_cache(maxsize=4)
def _model_bytes(taxonomy_id: int, taxonomy: Taxonomy) -> bytes:
    model = etree.Element("TreeNodesModel")
    specs = [*taxonomy.actions.values()]
    for spec in specs:
        el = etree.SubElement(model, "Action", ID=spec.name)
        for name, cpp in ports(spec).items():
            port = etree.SubElement(el, "input_port", name=name, type=cpp)
            port.text = _port_text(spec, name)
        etree.SubElement(el, "description").text = (
            f"{spec.description} [{spec.category}; {spec.kind}, checked by {spec.verification}; "
            f"run by the {spec.executed_by}]")
    stop = wording()["safe_stop"]
    el = etree.SubElement(model, "Action", ID=stop["id"])
    etree.SubElement(el, "description").text = stop["description"]
    return etree.tostring(model)


def nodes_model(taxonomy: Taxonomy) -> etree._Element:
    """<TreeNodesModel>: every atomic action of the taxonomy with its ports, and SafeStop."""
    return etree.fromstring(_model_bytes(id(taxonomy), taxonomy))


def _port_text(spec: ActionSpec, name: str) -> str:
    if name != "value":
        return wording()["ports"][name]
    choices = spec.choices()
    return f"one of {', '.join(choices)}" if choices else f"the adapted VALUE ({spec.params['value']})"
