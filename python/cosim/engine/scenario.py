"""The scenario schema: the one place that says what a scenario file may contain.

A scenario is a YAML file (read by :mod:`cosim.engine.yamlfile`) validated by
:class:`Scenario`; ``cosim schema`` prints the same definition as JSON Schema. Structural
errors (unknown field, wrong type, missing field) are reported as
:class:`~cosim.engine.errors.ScenarioError` with the field path; what needs the FMUs or the
Python classes (variable names, units, parameter domains) is checked by
:mod:`cosim.engine.build` before anything runs.

The top-level sections that other packages interpret are carried here unread: each is parsed
by its :class:`~cosim.engine.plugins.Section`, found by name among the ``cosim.sections``
entry points, and its schema joins :func:`json_schema`.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Annotated, Any, Literal, Optional, Union

from pydantic import AfterValidator, BaseModel, ConfigDict, Field, PrivateAttr, field_validator, model_validator

from . import plugins
from .outfolder import plain_name
from .yamlfile import apply_override, read_yaml, validate
from .errors import ScenarioError
from .ssp_read import is_ssp, read_document

NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
CONNECTION = re.compile(r"^\s*(\S+)\s*->\s*(\S+)\s*$")


def _arrow(text: str) -> str:
    """A connection must read ``a.out -> b.in``."""
    if not CONNECTION.match(text):
        raise ValueError(f"'{text}' is not of the form 'a.out -> b.in'")
    return text


Connection = Annotated[str, AfterValidator(_arrow)]

Value = Union[bool, int, Annotated[float, Field(allow_inf_nan=True)], str, list[Any], dict[str, Any]]
"""A parameter or start value: a number, a bool, a string, a list (arrays, matrices), or a
mapping (a record: ``body: {mass: 4.8}``).
NaN passes here so that the FMU or the class refuses it by name."""


class Strict(BaseModel):
    """Base: unknown fields are errors, and so are NaN and infinite numbers."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


class TimeSpan(Strict):
    """Simulated time span and the master's base step, s."""

    start: float = Field(0.0, description="Start time, s.")
    stop: float = Field(description="Stop time, s; a multiple of `step` after `start`.")
    step: float = Field(gt=0, description="Base communication step, s.")
    clock: Literal["product", "nanoseconds", "sum"] = Field(
        "product", description="How t_k is computed: product: t0 + k step; nanoseconds: in "
                               "whole nanoseconds (libcosim); sum: t + step at each step (FMPy).")

    @model_validator(mode="after")
    def _stop_after_start(self):
        """time.stop > time.start."""
        if not self.stop > self.start:
            raise ValueError(f"stop ({self.stop}) must be after start ({self.start})")
        return self


class Component(Strict):
    """One component: exactly one of `fmu`, `python` or `source`."""

    fmu: Optional[str] = Field(None, description="Path of an FMI 2.0 or 3.0 Co-Simulation FMU "
                                                 "(ends in .fmu), relative to the scenario "
                                                 "file, or the name of an FMU the installed "
                                                 "package ships (`cosim fmu` lists them).")
    python: Optional[str] = Field(None, description="Entry point `package.module:Class` or "
                                                    "`path/to/file.py:Class` (relative to the "
                                                    "scenario file) of a StepFunction subclass.")
    source: Optional[str] = Field(None, description="A named signal source (`cosim schema` "
                                                    "lists them).")
    period: Optional[float] = Field(None, gt=0, description="Sampling period, s; a multiple "
                                                             "of time.step (default: time.step).")
    parameters: dict[str, Value] = Field(default_factory=dict, description=(
        "FMU: parameter values by variable name (`dAmp: [2, 1]` sets dAmp[1], dAmp[2]; "
        "Booleans as true/false). Python/source: keyword arguments of the class."))
    start: dict[str, Value] = Field(default_factory=dict, description=(
        "FMU only: start values by variable name (`q: [1.0, 1.0]`)."))

    @field_validator("source")
    @classmethod
    def _known_source(cls, name):
        """A source name must be registered."""
        if name is not None and name not in plugins.sources():
            raise ValueError(f"unknown source '{name}'; use one of {', '.join(plugins.sources())}")
        return name

    @model_validator(mode="after")
    def _one_kind(self):
        """Exactly one of fmu, python, source; start values only for FMUs."""
        kinds = [k for k in ("fmu", "python", "source") if getattr(self, k) is not None]
        if len(kinds) != 1:
            raise ValueError("give exactly one of fmu, python, source"
                             + (f" (got {', '.join(kinds)})" if kinds else ""))
        if self.start and not self.fmu:
            raise ValueError("start values are for FMUs; pass a Python component's initial "
                             "state as a parameter")
        return self

    @property
    def kind(self) -> str:
        """``"fmu"``, ``"python"`` or ``"source"``."""
        return "fmu" if self.fmu else ("python" if self.python else "source")


class Record(Strict):
    """What to record and how often."""

    interval: Optional[float] = Field(None, gt=0, description="Recording interval, s; a multiple "
                                                               "of time.step (default: every step).")
    variables: Optional[list[str]] = Field(None, description=(
        "Outputs to record, `component.variable` or a whole array `component.q` "
        "(default: every output of every component)."))
    format: Literal["csv", "parquet"] = Field("csv", description=(
        "The time series' file: timeseries.csv (text, the default) or timeseries.parquet "
        "(the same columns and values, the units in its metadata); `cosim run --format` "
        "overrides it."))


class Scenario(Strict):
    """A co-simulation scenario."""

    name: str = Field(description="Short name, used for the default output folder.")
    description: str = Field("", description="Free text.")
    time: TimeSpan
    algorithm: Literal["gauss-seidel", "jacobi"] = Field(
        "gauss-seidel", description="gauss-seidel: a feedthrough chain passes a value within "
                                    "the step; jacobi: every link adds one step of delay.")
    initialization: Literal["start", "propagate", "zero"] = Field(
        "start", description="What connected inputs hold in the first step: start: their start "
                             "values; propagate: the initial outputs passed through the "
                             "connections (libcosim); zero: 0.0 (FMPy's SSP simulation, jacobi "
                             "only).")
    components: dict[str, Component] = Field(min_length=1)
    connections: list[Connection] = Field(default_factory=list, description=(
        "`src.output -> dst.input`; `src.q -> dst.q` connects whole arrays element by element."))
    record: Record = Field(default_factory=Record)
    _sections: dict = PrivateAttr(default_factory=dict)

    @property
    def sections(self) -> dict[str, Any]:
        """The parsed sections that plug-ins interpret, by name (those the scenario has)."""
        return self._sections

    @field_validator("name")
    @classmethod
    def _plain_name(cls, name):
        """The name is a folder name: results/<name>."""
        return plain_name(name)

    @field_validator("components")
    @classmethod
    def _names(cls, components):
        """Component names are identifiers (they prefix variable names)."""
        for name in components:
            if not NAME.match(name):
                raise ValueError(f"component name '{name}' must be an identifier")
        return components



def json_schema() -> dict:
    """The scenario schema as JSON Schema, the plug-ins' sections and sources included."""
    schema = Scenario.model_json_schema()
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["title"] = "AFTC co-simulation scenario"
    source = schema["$defs"]["Component"]["properties"]["source"]
    source["anyOf"][0]["enum"] = list(plugins.sources())
    for name, section in plugins.sections().items():
        schema["properties"][name] = section.json_schema()
    return schema


def parse(document, file: str = "scenario") -> Scenario:
    """Validate a raw document; the first error becomes a :class:`ScenarioError`.

    The plug-ins' sections are taken out first, the core validated, then each section parsed
    by its interpreter.
    """
    if not isinstance(document, dict):
        raise ScenarioError("", "the file must be a YAML mapping", file)
    known = plugins.sections()
    core = {k: v for k, v in document.items() if k not in known}
    scenario = validate(Scenario, core, file)
    for name, section in known.items():
        if name in document:
            scenario.sections[name] = section.parse(document[name], file)
    return scenario


def load(path: str | Path, overrides=()) -> Scenario:
    """Read, override and validate a scenario file.

    Parameters
    ----------
    path : str or Path
        The YAML file.
    overrides : sequence of str
        ``PATH=VALUE`` assignments applied before validation (``time.stop=5``).

    Raises
    ------
    ScenarioError
        With the file and the field path.
    """
    return parse(load_document(path, overrides), str(path))


def load_document(path: str | Path, overrides=()) -> dict:
    """A scenario file's raw document with the ``--set`` overrides applied (a YAML file, or an
    SSP archive read by :mod:`cosim.engine.ssp_read`)."""
    return apply_overrides(read_document(path) if is_ssp(path) else read_yaml(path), overrides)


def apply_overrides(document, overrides) -> dict:
    """The ``--set PATH=VALUE`` assignments applied in order to a raw document (in place); a
    document that is not a mapping is returned as it is, for :func:`parse` to refuse."""
    if isinstance(document, dict):
        for assignment in overrides:
            apply_override(document, assignment)
    return document
