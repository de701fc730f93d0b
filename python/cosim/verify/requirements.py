"""Requirements: named checks on a run's recorded signals and on the figures its sections
computed, the scenario's ``requirements:`` section and the pass rule of a run.

A scenario lists its requirements under ``requirements:``; each entry has a ``kind``
(:mod:`cosim.verify.requirement_kinds`: ``bound``, ``rms``, ``settling``, ``signal_bound``,
``saturation``, ``metric``) and gives an :class:`~cosim.verify.requirement_base.Evaluation`
with the verdict ``"pass"``, ``"fail"`` or ``"error"`` (:mod:`cosim.verify.requirement_base`).
This module parses the list (:func:`parse_requirements`), evaluates it on a run
(:func:`evaluate_all`) over the figures of its sections (:func:`cosim.engine.run.figures`),
interprets the section (:data:`SECTION`) and says whether a run passed (:func:`run_passed`).

Examples
--------
>>> import numpy as np
>>> [req] = parse_requirements([{"name": "e1", "kind": "bound", "signal": "controller.e[1]",
...                               "max": 5e-3, "t_from": 3.0}])
>>> t = np.linspace(0.0, 10.0, 11)
>>> e = np.where(t < 3.0, 0.5, 1e-3)
>>> r = req.evaluate({"controller.e[1]": e}, t, {})
>>> r.verdict, r.value, round(r.margin, 6)
('pass', 0.001, 0.004)
"""

from __future__ import annotations

from typing import Annotated

import numpy as np
from pydantic import AfterValidator, TypeAdapter

from cosim.engine.yamlfile import validate

from .requirement_base import Evaluation
from .requirement_kinds import KINDS, Requirement

def _unique_names(requirements: list) -> list:
    """Refuse two requirements with the same name (tables and reports are keyed by it)."""
    seen = set()
    for requirement in requirements:
        if requirement.name in seen:
            raise ValueError(f"requirement name '{requirement.name}' is used twice")
        seen.add(requirement.name)
    return requirements


Requirements = Annotated[list[Requirement], AfterValidator(_unique_names)]
"""A scenario's ``requirements:`` list (names unique)."""

_ADAPTER = TypeAdapter(Requirements)


def parse_requirements(items, where: str = "requirements", file: str | None = None) -> list:
    """Validate a ``requirements:`` list from YAML into requirement objects.

    Parameters
    ----------
    items : list of dict or None
        The YAML entries.
    where : str
        Dotted path of the list, for error messages.
    file : str, optional
        The file the list comes from, for error messages.

    Raises
    ------
    ScenarioError
        One line naming the field and what is wrong with it.
    """
    if items is None:
        return []
    return validate(_ADAPTER, items, file, prefix=where, tags=KINDS)


class RequirementsSection:
    """The interpreter of a scenario's ``requirements:`` section (entry point
    ``cosim.sections``): parsed with the scenario, evaluated by ``cosim verify`` and
    ``cosim sweep`` from a run's outcome."""

    def parse(self, value, file: str) -> list:
        """The requirements, checked."""
        return parse_requirements(value, file=file)

    def json_schema(self) -> dict:
        """The section's JSON Schema."""
        schema = _ADAPTER.json_schema()
        schema["description"] = ("Named checks on recorded signals and the sections' figures, evaluated by "
                                 "`cosim verify` and `cosim sweep` (docs/verification.md).")
        return schema

    def bind(self, parsed, scenario, signals):
        """Nothing to do in a plain run."""
        return None


SECTION = RequirementsSection()
"""The ``requirements`` section interpreter."""


def evaluate_all(requirements, recorded: dict, time, metrics: dict, scenario: dict | None = None) -> list[Evaluation]:
    """Evaluate every requirement of a run, binding scenario references first.

    Parameters
    ----------
    requirements : list
        Parsed requirements.
    recorded : dict of str to ndarray
        Recorded signals by name, each with one value per entry of ``time``.
    time : ndarray
        Sample times, s.
    metrics : dict of str to float
        The figures of the run's sections (:func:`cosim.engine.run.figures`).
    scenario : dict, optional
        The scenario the run used, to resolve path references (``settling.event``).
    """
    time = np.asarray(time, dtype=float)
    bound = [r.bind(scenario or {}) for r in requirements]
    return [r.evaluate(recorded, time, metrics) for r in bound]


def run_passed(row: dict) -> bool:
    """The one pass rule: a run passes when it completed and every requirement passed
    (``row``: a campaign row, with ``status`` and the ``requirements`` evaluations as dicts)."""
    return row["status"] == "ok" and all(r["verdict"] == "pass" for r in row["requirements"])
