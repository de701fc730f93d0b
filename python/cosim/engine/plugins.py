"""What other packages add to the engine: named sources and scenario sections.

The engine knows FMI, time and signals. An application adds to it through two entry-point
groups of its distribution's metadata (``pyproject.toml``), found here at first use:

``cosim.sources``
    ``name = "package.module:Class"``: a :class:`~cosim.engine.component.StepFunction` that a
    scenario names as ``source: name`` (the engine's own: ``step``, ``ramp``, ``sines``).
``cosim.sections``
    ``name = "package.module:OBJECT"``: a :class:`Section`, the interpreter of a top-level
    scenario section the engine carries without reading it (``metrics:``, ``requirements:``).

A section is parsed with the scenario (its errors name ``section.field``), bound to the built
components before the run (the signals it needs are then recorded), and summarizes the
recording after the run into fields of ``summary.json``.
"""

from __future__ import annotations

from functools import cache
from importlib.metadata import entry_points
from typing import Any, Callable, Protocol

from .errors import ScenarioError

SOURCE_GROUP = "cosim.sources"
SECTION_GROUP = "cosim.sections"


class Binding(Protocol):
    """A section bound to one built scenario."""

    record: list[str]
    """Signals (``component.variable``) the section needs recorded."""

    def summarize(self, recording) -> dict:
        """Fields of ``summary.json`` computed from the recording (e.g. ``{"metrics": ...}``)."""


class Section(Protocol):
    """The interpreter of one top-level scenario section."""

    def parse(self, value, file: str) -> Any:
        """Check the section's structure; raise a ScenarioError naming ``section.field``."""

    def json_schema(self) -> dict:
        """The section's JSON Schema, for ``cosim schema``."""

    def bind(self, parsed, scenario, signals: Callable[[str, Any], list[str]]) -> Binding | None:
        """Bind to a built scenario; ``signals(field, value)`` expands signal names."""


def _load(group: str) -> dict[str, Any]:
    """The objects an entry-point group names, loaded."""
    found = {}
    for point in entry_points(group=group):
        try:
            found[point.name] = point.load()
        except Exception as err:  # an installed plug-in that does not import
            raise ScenarioError("", f"entry point {point.name} = {point.value} of {group} "
                                    f"cannot be loaded: {type(err).__name__}: {err}") from None
    return found


@cache
def sources() -> dict[str, type]:
    """The source classes by the name a scenario's ``source:`` field gives."""
    from .sources import GENERIC
    return {**GENERIC, **_load(SOURCE_GROUP)}


@cache
def sections() -> dict[str, Section]:
    """The section interpreters by section name."""
    return _load(SECTION_GROUP)
