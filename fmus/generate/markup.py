"""What the XML emitters and docs/models.md share: attributes, unit definitions, valid
intervals."""

from __future__ import annotations

from xml.sax.saxutils import quoteattr

from .model import Model, Scalar
from .units import DISPLAY_UNITS, base_units, number

GENERATION_TOOL = "AFTC co-simulation fmus/generate"


def attrs(**values) -> str:
    return "".join(f" {k}={quoteattr(str(v))}" for k, v in values.items() if v is not None)


def unit_definitions(model: Model, extra: tuple[str, ...] = ()) -> list[str]:
    units = sorted({s.unit for s in model.scalars if s.unit} | set(extra))
    lines = ["  <UnitDefinitions>"]
    for unit in units:
        exps = base_units(unit)
        displays = sorted({s.display_unit for s in model.scalars if s.unit == unit and s.display_unit})
        shown = "".join(f"<DisplayUnit{attrs(name=d, factor=number(DISPLAY_UNITS[unit, d]))}/>"
                        for d in displays)
        lines.append(f"    <Unit name={quoteattr(unit)}><BaseUnit{attrs(**exps)}/>{shown}</Unit>")
    lines.append("  </UnitDefinitions>")
    return lines



def described(s: Scalar) -> str:
    """The description, with an excluded bound, which FMI's min and max (inclusive) cannot say."""
    if s.above is None and s.below is None:
        return s.description
    return f"{s.description} (valid: {valid_interval(s)})"



def docs_value(x) -> str:
    if isinstance(x, bool):
        return str(x).lower()
    short = f"{x:g}"
    return short if float(short) == x else number(x)


def valid_interval(s: Scalar) -> str:
    """The values the FMU accepts, as the glue checks them: "> 0", "[0, 1]", "(0, 1)"."""
    lo, hi = (s.min if s.min is not None else s.above), (s.max if s.max is not None else s.below)
    if s.causality not in ("parameter", "input") and not (s.state and s.initial == "exact"):
        return ""
    if lo is None and hi is None:
        return "finite"
    if hi is None:
        return f"{'>' if s.above is not None else '>='} {docs_value(lo)}"
    if lo is None:
        return f"{'<' if s.below is not None else '<='} {docs_value(hi)}"
    return (f"{'(' if s.above is not None else '['}{docs_value(lo)}, {docs_value(hi)}"
            f"{')' if s.below is not None else ']'}")

