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
from .errors import RunError, ScenarioError
from .recording import Recording
from .scenario import apply_overrides, load_document, parse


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
        What the plug-ins' sections computed for ``summary.json``, by field name: what each
        binding's ``summarize`` returned (``outcome.fields[name]``).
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

    def to_arrow(self):
        """The recording as a :class:`pyarrow.Table`: ``time`` then the recorded variables,
        float64, the units and the scenario's sha256 in its metadata."""
        from .results import arrow_table

        rec = self.recording
        return arrow_table(rec.time, rec.names, rec.data, *table_metadata(self.built, rec.names))

    def to_pandas(self):
        """The recording as a :class:`pandas.DataFrame` (pandas is optional)."""
        from .results import to_pandas

        return to_pandas(self.to_arrow())

    def signals(self) -> dict:
        """The recorded signals by name."""
        rec = self.recording
        return {name: rec.data[:, i] for i, name in enumerate(rec.names)}


def figures(fields: dict) -> dict:
    """The named figures of a run: every summary field of its sections that maps names to
    numbers (or None, a figure without a sample), merged, by name.

    Examples
    --------
    >>> figures({"loads": {"peak": 1.5, "mean": None}, "loads_window": [0.0, 1.0]})
    {'peak': 1.5, 'mean': None}
    """
    out = {}
    for value in fields.values():
        if isinstance(value, dict) and all(
                v is None or (isinstance(v, (int, float)) and not isinstance(v, bool)) for v in value.values()):
            out.update(value)
    return out


def table_metadata(built: Built, names) -> tuple:
    """The units, the scenario's sha256 and its name: the metadata of a run's table."""
    from .fmu_archive import sha256_of
    from .results import units_of

    sha = sha256_of(built.file) if built.file.is_file() else None
    return units_of(built.master.components, names), sha, built.scenario.name


def parquet_stream(built: Built, path: Path):
    """A :class:`~cosim.engine.results.ParquetStream` to ``path`` of the run of ``built``: pass
    its ``rows`` to :func:`execute` as the sink."""
    from .results import ParquetStream

    names = built.master.record_names
    return ParquetStream(path, names, *table_metadata(built, names))


def read(source, overrides=(), file=None) -> tuple[dict, Path]:
    """The raw document of a scenario (a file, or a document read from ``file``) with the
    ``--set`` overrides applied, and the file relative paths resolve against."""
    if isinstance(source, dict):
        return apply_overrides(copy.deepcopy(source), overrides), Path(file or "scenario")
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


def execute(built: Built, progress: bool = False, sink=None) -> Outcome:
    """Run a prepared scenario and let its sections summarize the recording (``sink``: see
    :meth:`cosim.engine.master.Master.run`)."""
    try:
        recording = built.master.run(progress=progress, sink=sink)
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
