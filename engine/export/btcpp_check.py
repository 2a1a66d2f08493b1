"""Checking an exported BehaviorTree.CPP tree: against the XSD BehaviorTree.CPP would write for
IDRO's nodes, and, when behaviortreepy is installed, by BehaviorTree.CPP loading and ticking it.

`xsd()` follows BehaviorTree.CPP 4.10's `writeTreeXSD(factory)` (src/xml_parsing.cpp): the
compact notation, a complexType per registered node whose attributes are its ports (a port
may always be a `{blackboard}` reference), a decorator with exactly one child, a control node
with its children. Beyond it, an enum `value` port allows only the taxonomy's choices, and a
control node needs at least one child (BehaviorTree.CPP refuses an empty one when loading).
"""
from __future__ import annotations

from collections.abc import Callable
from functools import lru_cache
from pathlib import Path

from lxml import etree

from engine.errors import IdroError
from engine.export.btcpp import _XSD_TYPE, BUILTINS, ports
from engine.export.tree import wording
from engine.rtdl.taxonomy import Taxonomy

_COMMON = (Path(__file__).parent / "btcpp_common.xsd").read_text(encoding="utf-8")



def _nodes(taxonomy: Taxonomy) -> dict[str, tuple[str, dict[str, str], tuple[str, ...]]]:
    """Every node type a tree may hold: id -> (kind, ports, the enum `value` choices)."""
    out = {name: (kind, dict(p), ()) for name, (kind, p) in BUILTINS.items()}
    for spec in taxonomy.actions.values():
        out[spec.name] = ("action", ports(spec), spec.choices())
    out[wording()["safe_stop"]["id"]] = ("action", {}, ())
    return out


@lru_cache(maxsize=4)
def _schema(taxonomy_id: int, taxonomy: Taxonomy) -> etree.XMLSchema:
    return etree.XMLSchema(etree.fromstring(xsd(taxonomy).encode()))


def xsd(taxonomy: Taxonomy) -> str:
    nodes = _nodes(taxonomy)
    parts = ['<xs:schema xmlns:xs="http://www.w3.org/2001/XMLSchema" elementFormDefault="qualified">',
             _COMMON.split('-->', 1)[1], '<xs:group name="oneNodeGroup"><xs:choice>']
    parts += [f'<xs:element name="{n}" type="{n}Type"/>' for n in sorted(nodes)]
    parts.append("</xs:choice></xs:group>")
    for name in sorted(nodes):
        kind, node_ports, choices = nodes[name]
        body = {"control": '<xs:group ref="oneNodeGroup" minOccurs="1" maxOccurs="unbounded"/>',
                "decorator": '<xs:group ref="oneNodeGroup" minOccurs="1" maxOccurs="1"/>'}.get(kind, "")
        attrs = ['<xs:attributeGroup ref="commonAttributeGroup"/>']
        for port, cpp in node_ports.items():
            typ = f"{name}ValueType" if port == "value" and choices else _XSD_TYPE[cpp]
            use = "required" if (name, port) == ("RetryUntilSuccessful", "num_attempts") else "optional"
            attrs.append(f'<xs:attribute name="{port}" type="{typ}" use="{use}"/>')
        if choices:
            enum = "".join(f'<xs:enumeration value="{c}"/>' for c in choices)
            parts.append(f'<xs:simpleType name="{name}ValueType"><xs:union memberTypes="blackboardType">'
                         f'<xs:simpleType><xs:restriction base="xs:string">{enum}</xs:restriction>'
                         "</xs:simpleType></xs:union></xs:simpleType>")
        parts.append(f'<xs:complexType name="{name}Type">{body}{"".join(attrs)}</xs:complexType>')
    parts.append("</xs:schema>")
    return "\n".join(parts)


def problems(xml_text: str, taxonomy: Taxonomy) -> list[str]:
    """What is wrong with a tree, one `line N: message` each; [] for a valid one."""
    try:
        doc = etree.fromstring(xml_text.encode(), etree.XMLParser(resolve_entities=False, no_network=True))
    except etree.XMLSyntaxError as exc:
        return [f"line {exc.lineno}: not well-formed XML ({exc.msg})"]
    schema = _schema(id(taxonomy), taxonomy)
    out = [] if schema.validate(doc) else [f"line {e.line}: {e.message}" for e in schema.error_log]
    trees = {t.get("ID") for t in doc.findall("BehaviorTree")}
    main = doc.get("main_tree_to_execute")
    if main is not None and main not in trees:
        out.append(f"line {doc.sourceline}: main_tree_to_execute {main!r} names no BehaviorTree")
    declared = {a.get("ID") for a in doc.iterfind("TreeNodesModel/Action")}
    missing = sorted(set(taxonomy.actions) - declared)
    if missing:
        out.append(f"TreeNodesModel lacks the atomic actions {', '.join(missing)}")
    return out


def tick_in_btcpp(xml_text: str, taxonomy: Taxonomy,
                  status: Callable[[str], bool] = lambda name: True) -> tuple[str, list[str]]:
    """Load the tree in BehaviorTree.CPP (behaviortreepy) and tick it: each action node answers
    `status(its name)`; returns the tree's status and the names of the actions ticked, in order.

    behaviortreepy registers a Python action without ports, and BehaviorTree.CPP refuses a
    port the registration did not declare, so the action nodes' ports are taken off first;
    the structure, the control nodes' own ports and the Script are BehaviorTree.CPP's to check.
    """
    try:
        import behaviortreepy as btpy
    except ImportError as exc:
        raise IdroError("BehaviorTree.CPP's Python binding is not installed; "
                        "`pip install behaviortreepy` to check a tree with it") from exc
    nodes = _nodes(taxonomy)
    try:
        doc = etree.fromstring(xml_text.encode())
    except etree.XMLSyntaxError:
        text = xml_text  # not XML: BehaviorTree.CPP's parser says so itself
    else:
        for el in doc.iter():
            if isinstance(el.tag, str) and el.tag not in BUILTINS and el.getparent() is not None \
                    and el.getparent().tag != "TreeNodesModel" and el.tag in nodes:
                for key in [k for k in el.attrib if k != "name"]:
                    del el.attrib[key]
        text = etree.tostring(doc).decode()
    ticked: list[str] = []
    factory = btpy.BehaviorTreeFactory()

    def tick(node) -> object:
        ticked.append(node.name())
        return btpy.NodeStatus.SUCCESS if status(node.name()) else btpy.NodeStatus.FAILURE

    for name in nodes:
        if name not in BUILTINS:
            factory.register_simple_action(name, tick)
    try:
        tree = factory.create_tree_from_text(text)
    except RuntimeError as exc:
        raise IdroError(f"BehaviorTree.CPP refuses the tree: {exc}") from exc
    result = tree.tick_while_running(0)
    return str(result).rsplit(".", 1)[-1], ticked
