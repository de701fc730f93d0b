"""Units of model.toml: a Modelica unit string as exponents of the SI base units, and the
display units the generator knows."""

from __future__ import annotations

import re


class TableError(Exception):
    """A malformed model table: the message names the file, the variable and the field."""


BASE_UNITS = ("kg", "m", "s", "A", "K", "mol", "cd", "rad")
# Derived SI units as exponents of BASE_UNITS.
DERIVED_UNITS = {
    "N": {"kg": 1, "m": 1, "s": -2},
    "J": {"kg": 1, "m": 2, "s": -2},
    "W": {"kg": 1, "m": 2, "s": -3},
    "V": {"kg": 1, "m": 2, "s": -3, "A": -1},
    "Hz": {"s": -1},
}
# Display units: (unit, displayUnit) -> factor, value in displayUnit = factor * value in unit.
DEG_PER_RAD = 57.29577951308232
DISPLAY_UNITS = {("rad", "deg"): DEG_PER_RAD, ("rad/s", "deg/s"): DEG_PER_RAD,
                 ("rad/s2", "deg/s2"): DEG_PER_RAD}


def base_units(unit: str, where: str = "unit") -> dict[str, int]:
    """Exponents of the SI base units of a Modelica unit string ("N.m.s/rad", "m/s2", "1")."""
    numerator, _, denominator = unit.partition("/")
    exponents: dict[str, int] = {}
    for part, sign in ((numerator, 1), (denominator, -1)):
        if part in ("", "1"):
            if part == "" and sign == 1:
                raise TableError(f"{where}: {unit!r} has no numerator")
            continue
        for factor in part.split("."):
            match = re.fullmatch(r"([A-Za-z]+)(-?\d+)?", factor)
            symbol = match.group(1) if match else None
            if symbol not in BASE_UNITS and symbol not in DERIVED_UNITS:
                raise TableError(f"{where}: {unit!r}: unknown unit factor {factor!r}")
            power = sign * int(match.group(2) or 1)
            for base, e in DERIVED_UNITS.get(symbol, {symbol: 1}).items():
                exponents[base] = exponents.get(base, 0) + power * e
    return {b: exponents[b] for b in BASE_UNITS if exponents.get(b)}


def number(x: float) -> str:
    """The shortest text that reads back as the same double."""
    return repr(float(x))
