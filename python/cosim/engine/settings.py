"""A component's settings: the parameter and start values a scenario gives, as scalars.

A scenario writes an array whole (``q0: [0.1, 0.2]``) and a record as a mapping
(``body: {mass: 4.8}``); an FMU knows scalars (``q0[1]``, ``body.mass``).
:func:`expand_setting` goes from the first to the second, :func:`join_arrays` back (the SSP
reader writes a whole array as one list again), and :func:`check_value` converts a value for
the variable's type.
"""

from __future__ import annotations

import math
import re

from .errors import ScenarioError

INDEXED = re.compile(r"^(.*)\[(\d+)\]$")
"""``name[i]``: an array element's scalar name."""


def expand_array(name: str, value, known) -> list[tuple[str, object]]:
    """Split ``q: [1.0, 2.0]`` into ``[("q[1]", 1.0), ("q[2]", 2.0)]`` when ``q[i]`` exist.

    Parameters
    ----------
    name : str
        A scalar name or an array name without index.
    value : object
        A scalar, or a list with one entry per element of the array.
    known : container of str
        The scalar names that exist.

    Raises
    ------
    KeyError
        ``name`` is neither a scalar nor an array in ``known``.
    ValueError
        The list has the wrong length, or a scalar got a list.
    """
    if name in known:
        if isinstance(value, list):
            raise ValueError("is a scalar, got a list")
        return [(name, value)]
    elements = array_elements(name, known)
    if not elements:
        raise KeyError(name)
    if not isinstance(value, list):
        return [(element, value) for element in elements]
    if len(value) != len(elements):
        raise ValueError(f"has {len(elements)} elements, got a list of {len(value)}")
    return list(zip(elements, value))


def start_parameter(scalar: str, variables) -> str:
    """Where a start value of ``scalar`` goes: ``scalar`` itself, or, when the FMU calculates
    it at initialization and has a parameter of its name with ``0`` appended, that parameter
    (``q[1]`` -> ``q0[1]``: Modelica's ``q(start = q0, fixed = true)``, which exporters write
    as a calculated ``q`` and a parameter ``q0``)."""
    variable = variables.get(scalar)
    if variable is None or variable.initial != "calculated" or variable.causality == "parameter":
        return scalar
    alias = re.sub(r"^([^\[]+)", r"\g<1>0", scalar)
    target = variables.get(alias)
    return alias if target is not None and target.causality == "parameter" else scalar


def expand_setting(name: str, value, known) -> list[tuple[str, object]]:
    """:func:`expand_array`, and a mapping as a record: ``body: {mass: 4.8}`` gives
    ``[("body.mass", 4.8)]``.

    Raises
    ------
    KeyError
        A name (the record member's, for a mapping) that is neither a scalar nor an array.
    ValueError
        As :func:`expand_array`.
    """
    if isinstance(value, dict):
        return [pair for key, item in value.items()
                for pair in expand_setting(f"{name}.{key}", item, known)]
    return expand_array(name, value, known)


def array_elements(name: str, known) -> list[str]:
    """The scalar names ``name[1]``, ``name[2]``, ... present in ``known``, in index order."""
    elements = []
    while f"{name}[{len(elements) + 1}]" in known:
        elements.append(f"{name}[{len(elements) + 1}]")
    return elements


def is_whole_array(base: str, n: int, known) -> bool:
    """True when ``base[1]`` .. ``base[n]`` is the whole array ``base`` of ``known``."""
    return f"{base}[{n}]" in known and f"{base}[{n + 1}]" not in known


def join_arrays(pairs, known) -> list[tuple[str, object]]:
    """The inverse of :func:`expand_array`: consecutive ``x[1]`` .. ``x[n]`` covering the whole
    array ``x`` of ``known`` become ``("x", [...])``; other pairs stay as they are."""
    out, i = [], 0
    while i < len(pairs):
        name, value = pairs[i]
        match = INDEXED.match(name)
        n = 0
        if match and match.group(2) == "1":
            base = match.group(1)
            while i + n < len(pairs) and pairs[i + n][0] == f"{base}[{n + 1}]":
                n += 1
        if n > 1 and is_whole_array(base, n, known):
            out.append((base, [v for _, v in pairs[i:i + n]]))
            i += n
        else:
            out.append((name, value))
            i += 1
    return out


def check_value(where: str, variable, value):
    """A YAML value converted for the variable's type, or a :class:`ScenarioError`."""
    kind = variable.type
    if kind == "String":
        if not isinstance(value, str):
            raise ScenarioError(where, f"'{variable.name}' is String: got {value!r}")
        return value
    if kind == "Boolean":
        if not isinstance(value, bool):
            raise ScenarioError(where, f"'{variable.name}' is Boolean: use true or false")
        return value
    if isinstance(value, str) and _is_number(value):
        raise ScenarioError(where, f"'{variable.name}' is {kind}: got the string {value!r} "
                                   "(YAML reads 1.0e6 as text: write 1.0e+6)")
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ScenarioError(where, f"'{variable.name}' is {kind}: got {value!r}")
    if kind in ("Integer", "Enumeration") or kind.startswith(("Int", "UInt")):
        if not float(value).is_integer():
            raise ScenarioError(where, f"'{variable.name}' is Integer: got {value!r}")
        return int(value)
    if not math.isfinite(value):
        raise ScenarioError(where, f"'{variable.name}' must be finite, got {value!r}")
    return float(value)


def _is_number(text: str) -> bool:
    """True when ``text`` reads as a float (a number YAML 1.1 left as a string)."""
    try:
        float(text)
    except ValueError:
        return False
    return True
