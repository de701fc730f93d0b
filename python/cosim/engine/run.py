"""The one way to run a scenario: read, override, validate, build, run, summarize.

``cosim run``, ``cosim verify``, ``cosim compare`` and ``cosim sweep`` all go through
:func:`prepare` and :func:`execute` (or :func:`run`, both at once).

Examples
--------
>>> from cosim.engine.run import run
>>> outcome = run({"name": "ramp", "time": {"stop": 1.0, "step": 0.5},
...                "components": {"r": {"source": "ramp"}}}, file="inline.yaml")
>>> outcome.status, outcome.recording.column("r.y[1]").tolist()
('ok', [0.0, 0.5, 1.0])
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field
from pathlib import Path

from .build import Built, build
from .yamlfile import apply_override
from .errors import RunError, ScenarioError
from .recording import Recording
from .scenario import load_document, parse


@dataclass
class Outcome:
    """What one run produced.

    Attributes
    ----------
    built : Built
        The scenario, its components and master.
    recording : Recording
        The samples, complete or up to a failure (``recording.error``).
    fields : dict
        What the plug-ins' sections computed for ``summary.json`` (``metrics``, ...).
    """

    built: Built
    recording: Recording
    fields: dict = field(default_factory=dict)

    @property
    def status(self) -> str:
        """``"ok"`` or ``"failed"``."""
        return self.recording.status

    @property
    def error(self):
        """The :class:`~cosim.engine.errors.RunError` that stopped the run, or None."""
        return self.recording.error

    @property
    def metrics(self) -> dict[str, float]:
        """The named figures the sections computed (the indexes (66)-(67), ...)."""
        return dict(self.fields.get("metrics", {}))

    def signals(self) -> dict:
        """The recorded signals by name."""
        rec = self.recording
        return {name: rec.data[:, i] for i, name in enumerate(rec.names)}


def read(source, overrides=(), file=None) -> tuple[dict, Path]:
    """The raw document of a scenario (a file, or a document read from ``file``) with the
    ``--set`` overrides applied, and the file relative paths resolve against."""
    if isinstance(source, dict):
        document = copy.deepcopy(source)
        for assignment in overrides:
            apply_override(document, assignment)
        return document, Path(file or "scenario")
    return load_document(source, overrides), Path(source)


def prepare(source, overrides=(), file=None) -> Built:
    """Every check before the first step: read, override, validate, build.

    Parameters
    ----------
    source : str, Path or dict
        A scenario file, or a raw scenario document.
    overrides : sequence of str
        ``PATH=VALUE`` assignments (``cosim run --set``).
    file : str or Path, optional
        For a document: the file it stands for (relative paths resolve against its folder).

    Raises
    ------
    ScenarioError
        With the file and the field path of the first problem.
    """
    document, path = read(source, overrides, file)
    built = build(parse(document, str(path)), path)
    built.overrides = tuple(overrides)
    return built


def execute(built: Built, progress: bool = False) -> Outcome:
    """Run a prepared scenario and let its sections summarize the recording."""
    try:
        recording = built.master.run(progress=progress)
    except ScenarioError as err:
        err.file = str(built.file)
        raise
    fields = {}
    for binding in built.bindings.values():
        fields.update(binding.summarize(recording))
    return Outcome(built, recording, fields)


def run(source, overrides=(), file=None, progress: bool = False) -> Outcome:
    """:func:`prepare` then :func:`execute`."""
    return execute(prepare(source, overrides, file), progress)


def check_settings(built) -> None:
    """Instantiate each FMU with its parameters and start values, then release it: the FMU
    itself checks their domains."""
    for component in built.fmus.values():
        try:
            component.instantiate(built.scenario.time.start)
        except RunError as err:
            raise ScenarioError(f"components.{component.name}", err.message, str(built.file)) from None
        except ScenarioError as err:
            err.file = str(built.file)
            raise
        finally:
            component.close()
