"""Dotted paths into a scenario document: the one set of rules of ``--set``, campaigns and
requirements.

A path is dotted keys, ``components.plant.parameters.mass``; a key under a list is its 0-based
index (``components.plant.parameters.gains.1``). Empty keys (``a..b``, ``a.``) are
refused. :func:`get_path` needs every key to exist; :func:`set_path` creates the missing
mappings on its way (never list elements) and replaces the last key's value.

Both raise :class:`PathError`, whose message names the key at fault but not the path, so each
caller says where the path came from (``--set PATH=VALUE``, a campaign field, a requirement)::

    PATH has an empty key
    'stop' is not a mapping
    '3' is not an index of the list
    no 'm9' there
"""

from __future__ import annotations

from typing import Any


class PathError(KeyError):
    """A dotted path that cannot be followed; ``str()`` is the one-line reason."""

    def __init__(self, message: str):
        self.message = message
        super().__init__(message)

    def __str__(self) -> str:
        return self.message


def split_path(path: str) -> list[str]:
    """The keys of a dotted path (each stripped of surrounding blanks).

    Raises
    ------
    PathError
        ``PATH has an empty key`` for an empty path or an empty key.
    """
    keys = [key.strip() for key in str(path).strip().split(".")]
    if not all(keys):
        raise PathError("PATH has an empty key")
    return keys


def _index(node: list, key: str) -> int:
    """``key`` as an index of the list ``node``, else :class:`PathError`."""
    if key.isascii() and key.isdecimal() and int(key) < len(node):  # not '²', which isdigit()
        return int(key)
    raise PathError(f"'{key}' is not an index of the list")


def get_path(document: Any, path: str) -> Any:
    """The value at a dotted path of a document.

    Raises
    ------
    PathError
        A missing key, a key under a value that is neither mapping nor list, or a bad index.
    """
    keys = split_path(path)
    node = document
    for i, key in enumerate(keys):
        if isinstance(node, list):
            node = node[_index(node, key)]
        elif isinstance(node, dict):
            if key not in node:
                raise PathError(f"no '{key}' there")
            node = node[key]
        else:
            raise PathError(f"'{keys[i - 1]}' is not a mapping")
    return node


def set_path(document: Any, path: str, value: Any) -> None:
    """Set the value at a dotted path, creating the missing mappings on the way.

    Raises
    ------
    PathError
        An empty key, a key under a value that is neither mapping nor list, or an index
        outside its list (lists are never extended).
    """
    keys = split_path(path)
    if not isinstance(document, (dict, list)):
        raise PathError("the document is not a mapping")
    node = document
    for i, key in enumerate(keys):
        if not isinstance(node, (dict, list)):
            raise PathError(f"'{keys[i - 1]}' is not a mapping")
        last = i == len(keys) - 1
        if isinstance(node, list):
            index = _index(node, key)
            if last:
                node[index] = value
            else:
                node = node[index]
        elif last:
            node[key] = value
        else:
            node = node.setdefault(key, {})
