"""YAML a user can edit (scenarios, features.yaml, preferences.yaml), read safely.

The document is composed to nodes first, which costs no more than the text's size, and
checked before any value is built: aliases may add at most MAX_ALIAS_NODES nodes in all (an
800-byte "billion laughs" would otherwise build gigabytes), a recursive alias is refused, and
so is a key given twice in one mapping (YAML leaves it to the loader, and PyYAML silently keeps
the last). Every problem is one IdroError line with the file and line.

Each shipped data file is parsed once per process (`parsed_once`): a run of a sweep builds a
fresh Session, and parsing the same YAML again was most of its fixed cost. The parse is
remembered with a digest of the bytes it read, not the file's mtime, so an edit is always
seen, even one in the same clock tick and of the same size, or a restore that keeps the old mtime.
"""
from __future__ import annotations

import hashlib
import threading
from collections import OrderedDict
from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar

import yaml

from engine.errors import IdroError
from engine.files import read_regular

#: Nodes that aliases may add to a document, all uses together (the shipped features.yaml
#: adds 15 with its one *rooms).
MAX_ALIAS_NODES = 10_000
_MERGE = "tag:yaml.org,2002:merge"
#: Parses remembered (the shipped data files and a case base's own are a few dozen).
MAX_PARSED = 128

#: libyaml's loader when PyYAML has it: ten times faster, so an 800 kB file with 60k keys is
#: refused in a second, not ten (the checks below read the same nodes either way).
_LOADER: Any = getattr(yaml, "CSafeLoader", yaml.SafeLoader)

T = TypeVar("T")
_parsed: OrderedDict[tuple[str, str], tuple[bytes, Any]] = OrderedDict()
# The same path as given and the same bytes as last time: the parse, without resolving the
# path and hashing the bytes again (a data file is loaded on every command; 0.2 ms a time).
_last_given: dict[tuple[str, str], tuple[bytes, Any]] = {}
_parsed_lock = threading.Lock()


def parsed_once(path: Path | str, raw: bytes, parse: Callable[[bytes], T], *, kind: str) -> T:
    """`parse(raw)`, remembered per (`kind`, resolved path) with a digest of `raw`: the bytes a
    file holds now are parsed once per process, and other bytes (an edit) are parsed again.

    The result is shared by every caller: return values nobody mutates (frozen objects), or
    hand out `plain_copy` of it. A parse that raises is not remembered."""
    given = (kind, str(path))
    last = _last_given.get(given)
    if last is not None and last[0] == raw:
        return last[1]
    key = (kind, str(Path(path).resolve()))
    digest = hashlib.blake2b(raw, digest_size=16).digest()
    with _parsed_lock:
        hit = _parsed.get(key)
        if hit is not None and hit[0] == digest:
            _parsed.move_to_end(key)
    if hit is not None and hit[0] == digest:
        _remember_given(given, raw, hit[1])
        return hit[1]
    value = parse(raw)  # outside the lock: a slow parse does not hold up other files
    with _parsed_lock:
        _parsed[key] = (digest, value)
        _parsed.move_to_end(key)
        while len(_parsed) > MAX_PARSED:
            _parsed.popitem(last=False)
    _remember_given(given, raw, value)
    return value


def _remember_given(given: tuple[str, str], raw: bytes, value: object) -> None:
    with _parsed_lock:
        if given not in _last_given and len(_last_given) >= MAX_PARSED:
            _last_given.pop(next(iter(_last_given)))
        _last_given[given] = (raw, value)


def plain_copy(value: T) -> T:
    """A deep copy of YAML data (dicts, lists, sets and immutable scalars); a node an alias
    shares stays shared in the copy, as in a fresh parse. Several times faster than deepcopy."""
    memo: dict[int, Any] = {}

    def copy(v: Any) -> Any:
        if isinstance(v, dict | list | set):
            done = memo.get(id(v))
            if done is not None:
                return done
            out: Any
            if isinstance(v, dict):
                out = memo[id(v)] = {}
                for k, x in v.items():
                    out[k] = copy(x)
            elif isinstance(v, list):
                out = memo[id(v)] = []
                out.extend(copy(x) for x in v)
            else:
                out = memo[id(v)] = set(v)  # members are hashable, hence immutable
            return out
        return v  # str, int, float, bool, None, bytes, dates: immutable

    return copy(value)


def read_yaml_file(path: Path, *, what: str, limit: int = 1 << 20, follow: bool = True,
                   max_nodes: int | None = None) -> Any:
    """Read, decode and load a YAML file: a regular file of at most `limit` bytes, UTF-8.
    `follow=False`: a symbolic link is refused (a file the product finds inside a directory).

    Parsed once per content (`parsed_once`); every call gets its own copy of the values."""
    raw = read_regular(path, limit=limit, what=what, follow=follow)

    def parse(data: bytes) -> Any:
        try:
            text = data.decode("utf-8")
        except UnicodeDecodeError as exc:
            raise IdroError(f"{what} is not UTF-8 text (byte {exc.start}); save it as UTF-8",
                            where=str(path)) from None
        return load_yaml(text, str(path), what=what, max_nodes=max_nodes)

    return plain_copy(parsed_once(path, raw, parse, kind=f"yaml:{max_nodes}"))


def safe_load_file(path: Path, *, kind: str = "safe_load") -> Any:
    """`yaml.safe_load` of a UTF-8 file, parsed once per content, a fresh copy per call. Raises
    what `path.read_text` and `yaml.safe_load` raise (OSError, UnicodeDecodeError, YAMLError)."""
    raw = Path(path).read_bytes()
    return plain_copy(parsed_once(path, raw, lambda b: _safe_load(b.decode("utf-8")), kind=kind))


def _safe_load(text: str) -> Any:
    """`yaml.safe_load`, through libyaml when PyYAML has it (the shipped world and rules files
    took over a second in pure Python); PyYAML decides what libyaml refuses."""
    try:
        return yaml.load(text, Loader=_LOADER)  # noqa: S506 - a safe loader
    except yaml.YAMLError:
        if _LOADER is yaml.SafeLoader:
            raise
        return yaml.safe_load(text)


def load_yaml(text: str, where: str, *, what: str = "the file", max_nodes: int | None = None) -> Any:
    """The values of one YAML document, checked as the module says; None for an empty one.
    `max_nodes`: a document of more nodes (keys, values, items) is refused before any value
    is built (a 60k-key map under a misspelt key costs memory and time for nothing)."""
    try:
        try:
            return _load(text, where, what, max_nodes, _LOADER)
        except yaml.YAMLError:
            if _LOADER is yaml.SafeLoader:
                raise
            # libyaml refuses a little that PyYAML reads (a "\ud800" escape): PyYAML decides,
            # and says what is wrong in its own words.
            return _load(text, where, what, max_nodes, yaml.SafeLoader)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = f":{mark.line + 1}" if mark else ""
        problem = " ".join(str(exc.problem or exc.context or "syntax error").split())
        raise IdroError(f"YAML syntax error ({problem}): {what} is not valid YAML; fix its "
                        "indentation or quoting", where=f"{where}{line}") from None
    except yaml.YAMLError as exc:
        reason = " ".join(str(exc).split())[:200]
        raise IdroError(f"{what} is not valid YAML ({reason}); fix the file", where=where) from None
    except RecursionError:
        raise IdroError(f"{what} is nested too deeply; flatten it", where=where) from None


def _load(text: str, where: str, what: str, max_nodes: int | None, loader_class: Any) -> Any:
    if max_nodes is not None:
        _count_nodes(text, where, what, max_nodes, loader_class)
    loader = loader_class(text)
    try:
        node = loader.get_single_node()
        if node is None:
            return None
        _check(node, where)
        return loader.construct_document(node)
    finally:
        loader.dispose()


_NODE_EVENTS = (yaml.ScalarEvent, yaml.MappingStartEvent, yaml.SequenceStartEvent, yaml.AliasEvent)


def _count_nodes(text: str, where: str, what: str, max_nodes: int, loader_class: Any) -> None:
    """Refuse a document of over `max_nodes` nodes from the parser's events, before anything
    is composed: a 60k-entry map is refused in a fraction of a second."""
    count = 0
    for event in yaml.parse(text, Loader=loader_class):
        if isinstance(event, _NODE_EVENTS):
            count += 1
            if count > max_nodes:
                raise IdroError(f"{what} has over {max_nodes} entries, far more than it needs; "
                                "remove what it does not use", where=f"{where}:{event.start_mark.line + 1}")


def _check(root: yaml.Node, where: str) -> None:
    """Bound what aliases add, refuse recursion through them and keys given twice."""
    sizes: dict[int, int] = {}  # id(node) -> nodes in its expanded subtree
    on_path: set[int] = set()
    added = 0

    def size(node: yaml.Node) -> int:
        nonlocal added
        key = id(node)
        if key in on_path:
            raise IdroError("an alias refers to the node that contains it (a recursive alias); "
                            "remove it", where=f"{where}:{node.start_mark.line + 1}")
        if key in sizes:  # a second use of a node: an alias, whose whole subtree is copied in
            added += sizes[key]
            if added > MAX_ALIAS_NODES:
                raise IdroError(f"aliases expand to over {MAX_ALIAS_NODES} nodes (nested anchors, "
                                "a 'billion laughs'); write the values out or use fewer aliases",
                                where=f"{where}:{node.start_mark.line + 1}")
            return sizes[key]
        on_path.add(key)
        total = 1
        if isinstance(node, yaml.MappingNode):
            _no_duplicate_keys(node, where)
            for k, v in node.value:
                total += size(k) + size(v)
        elif isinstance(node, yaml.SequenceNode):
            for item in node.value:
                total += size(item)
        on_path.discard(key)
        sizes[key] = total
        return total

    size(root)


def _no_duplicate_keys(node: yaml.MappingNode, where: str) -> None:
    seen: dict[tuple[str, str], int] = {}
    for k, _ in node.value:
        if not isinstance(k, yaml.ScalarNode) or k.tag == _MERGE:
            continue
        line = k.start_mark.line + 1
        if (k.tag, k.value) in seen:
            raise IdroError(f"key {bounded(k.value)} is given twice in one mapping (also on line "
                            f"{seen[k.tag, k.value]}); keep one", where=f"{where}:{line}")
        seen[k.tag, k.value] = line


def bounded(value: Any, limit: int = 40) -> str:
    """repr() of a user's value, cut to `limit` characters without building the whole repr."""
    import reprlib

    r = reprlib.Repr()
    r.maxstring = r.maxother = limit
    r.maxlist = r.maxdict = r.maxtuple = r.maxset = 4
    r.maxlevel = 3
    shown = r.repr(value)
    return shown if len(shown) <= limit else shown[: limit - 3] + "..."
