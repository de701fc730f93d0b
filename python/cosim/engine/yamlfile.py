"""Reading YAML documents (scenarios, campaigns, ``--set`` values) and naming their errors.

One reader for every file the project reads: PyYAML's safe loader, with a duplicate key, an
integer too long to convert, an alias expansion beyond :data:`MAX_NODES` nodes and a nesting
deeper than :data:`MAX_DEPTH` refused as a :class:`~cosim.engine.errors.ScenarioError` that
names the file and the line. One mapping from pydantic's errors to dotted field paths
(:func:`first_error`) serves every schema.

Examples
--------
>>> parse_yaml("a: 1\\nb: [2, 3]\\n", "example.yaml")
{'a': 1, 'b': [2, 3]}
>>> try:
...     parse_yaml("a: 1\\na: 2\\n", "example.yaml")
... except ScenarioError as err:
...     print(err)
example.yaml: line 2: key 'a' is given twice (first on line 1)
"""

from __future__ import annotations

from pathlib import Path

import yaml
from pydantic import BaseModel, ValidationError

from .errors import ScenarioError
from .keypaths import PathError, set_path

MAX_NODES = 1_000_000
"""Most values (mapping entries, list items, scalars) a document may expand to."""
MAX_DEPTH = 100
"""Deepest nesting of mappings and lists a document may have."""

_BASE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class _Loader(_BASE_LOADER):
    """The safe loader, refusing a key given twice in one mapping."""

    def construct_mapping(self, node, deep=False):
        seen = {}
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            try:
                first = seen.get(key)
            except TypeError:  # an unhashable key: the base loader names it
                continue
            if first is not None:
                raise yaml.constructor.ConstructorError(
                    None, None, f"key {key!r} is given twice (first on line {first + 1})",
                    key_node.start_mark)
            seen[key] = key_node.start_mark.line
        return super().construct_mapping(node, deep=deep)


def _count_nodes(document, where: str) -> None:
    """Refuse a document that expands to more than MAX_NODES values or nests deeper than
    MAX_DEPTH (an alias bomb, a pathological ``--set`` value)."""
    stack, count = [(document, 0)], 0
    while stack:
        node, depth = stack.pop()
        count += 1
        if count > MAX_NODES:
            raise ScenarioError("", f"too large: it expands to more than {MAX_NODES} values (aliases?)", where)
        if depth > MAX_DEPTH:
            raise ScenarioError("", f"too deep: nested deeper than {MAX_DEPTH} levels", where)
        if isinstance(node, dict):
            stack.extend((v, depth + 1) for v in node.values())
        elif isinstance(node, list):
            stack.extend((v, depth + 1) for v in node)


def parse_yaml(text: str, where: str):
    """The document of a YAML text, or a :class:`ScenarioError` naming ``where`` and the line."""
    try:
        document = yaml.load(text, Loader=_Loader)
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        line = f"line {mark.line + 1}" if mark else ""
        problem = getattr(err, "problem", None) or str(err)
        prefix = "" if "given twice" in problem else "not valid YAML: "
        raise ScenarioError(line, prefix + problem, where) from None
    except (ValueError, RecursionError) as err:  # e.g. an integer of 5000 digits
        raise ScenarioError("", f"not a usable YAML value: {str(err).splitlines()[0]}", where) from None
    _count_nodes(document, where)
    return document


MAX_FILE_BYTES = 16 * 2**20
"""Largest YAML file read (a scenario or campaign is a few kB; ``/dev/zero`` never ends)."""


def read_yaml(path: str | Path):
    """The YAML document of a file, or a :class:`ScenarioError` naming the file."""
    path = Path(path)
    try:
        with open(path, "rb") as stream:
            data = stream.read(MAX_FILE_BYTES + 1)
        if len(data) > MAX_FILE_BYTES:
            raise ScenarioError("", f"larger than {MAX_FILE_BYTES // 2**20} MiB: not a scenario or "
                                    "campaign file", str(path))
        text = data.decode("utf-8")
    except OSError as err:
        raise ScenarioError("", f"cannot read: {err.strerror or err}", str(path)) from None
    except UnicodeDecodeError as err:
        raise ScenarioError("", f"cannot read: not UTF-8 text (byte {err.start})", str(path)) from None
    return parse_yaml(text, str(path))


def read_mapping(path: str | Path) -> dict:
    """A file's YAML document, which must be a mapping."""
    document = read_yaml(path)
    if not isinstance(document, dict):
        raise ScenarioError("", "the file must be a YAML mapping", str(path))
    return document


def apply_override(document: dict, assignment: str) -> None:
    """Apply one ``--set PATH=VALUE`` (VALUE parsed as YAML) to a raw document.

    PATH follows the rules of :mod:`cosim.engine.keypaths` (dotted keys, list elements by index).
    """
    path, eq, text = assignment.partition("=")
    where = f"--set {assignment if len(assignment) < 80 else assignment[:77] + '...'}"
    if not eq or not path.strip():
        raise ScenarioError("", f"{where}: expected PATH=VALUE", "command line")
    try:
        value = parse_yaml(text, "command line")
    except ScenarioError as err:
        raise ScenarioError("", f"{where}: VALUE is {err.message}", "command line") from None
    try:
        set_path(document, path, value)
    except PathError as err:
        raise ScenarioError("", f"{where}: {err}", "command line") from None


def field_path(loc, tags=()) -> str:
    """pydantic's error location as a dotted path (``components.plant.parameters.mass``); the
    names in ``tags`` (a discriminated union's members) are left out."""
    parts = []
    for item in loc:
        if isinstance(item, int):
            parts.append(f"[{item}]")
        elif item in tags:
            continue
        else:
            parts.append(("." if parts else "") + str(item))
    return "".join(parts)


def _walk(document, loc) -> list:
    """The leading part of ``loc`` that exists in the document (the rest names union members)."""
    node, path = document, []
    for item in loc:
        if isinstance(node, dict) and item in node:
            node = node[item]
        elif isinstance(node, list) and isinstance(item, int) and item < len(node):
            node = node[item]
        else:
            break
        path.append(item)
    return path


def first_error(document, errors, tags=()) -> tuple[str, str]:
    """(field path, message) of pydantic's first error, union alternatives merged."""
    first = errors[0]
    if first["type"] == "missing":
        return field_path(first["loc"], tags), first["msg"]
    if first["type"] == "extra_forbidden":
        return field_path(first["loc"], tags), "unknown field"
    if first["type"] == "union_tag_invalid":
        ctx = first.get("ctx", {})
        return field_path(first["loc"], tags), (f"unknown {ctx.get('discriminator', '').strip(chr(39))}"
                                                 f" {ctx.get('tag', '')!r}; use one of "
                                                 f"{ctx.get('expected_tags', '')}")
    path = _walk(document, first["loc"])
    if len(path) < len(first["loc"]) and not tags:
        alternatives = [str(e["loc"][len(path)]) for e in errors
                        if len(e["loc"]) > len(path) and _walk(document, e["loc"]) == path]
        return field_path(path), "must be one of: " + ", ".join(dict.fromkeys(alternatives))
    return field_path(first["loc"], tags), first["msg"].removeprefix("Value error, ")


def validate(model, document, file: str, prefix: str = "", tags=()):
    """``model.model_validate(document)`` (a pydantic model or TypeAdapter), its first error
    raised as a :class:`ScenarioError` whose field path starts with ``prefix``."""
    try:
        if isinstance(model, type) and issubclass(model, BaseModel):
            return model.model_validate(document)
        return model.validate_python(document)
    except ValidationError as err:
        field, message = first_error(document, err.errors(), tags)
        joined = prefix + ("" if not field or field.startswith("[") or not prefix else ".") + field
        raise ScenarioError(joined, message, file) from None
