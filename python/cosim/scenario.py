"""The scenario schema: the one place that says what a scenario file may contain.

A scenario is a YAML file (read with PyYAML's safe loader) validated by :class:`Scenario`;
``cosim schema`` prints the same definition as JSON Schema. Structural errors (unknown
field, wrong type, missing field) are reported as :class:`~cosim.errors.ScenarioError` with
the field path; what needs the FMUs or the Python classes (variable names, units, parameter
domains) is checked by :mod:`cosim.build` before anything runs.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Annotated, Any, Literal, Optional, Union

import yaml
from pydantic import (
    AfterValidator, BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator,
)

from .errors import ScenarioError
from .requirements import KINDS, Requirements
from .sources import BY_NAME

SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
"""PyYAML's safe loader (its C implementation when available)."""

NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
CONNECTION = re.compile(r"^\s*(\S+)\s*->\s*(\S+)\s*$")


def _arrow(text: str) -> str:
    """A connection must read ``a.out -> b.in``."""
    if not CONNECTION.match(text):
        raise ValueError(f"'{text}' is not of the form 'a.out -> b.in'")
    return text


Connection = Annotated[str, AfterValidator(_arrow)]

Value = Union[bool, int, Annotated[float, Field(allow_inf_nan=True)], str, list[Any]]
"""A parameter or start value: a number, a bool, a string, or a list (arrays, matrices).
NaN passes here so that the FMU or the class refuses it by name."""


class Strict(BaseModel):
    """Base: unknown fields are errors, and so are NaN and infinite numbers."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


class TimeSpan(Strict):
    """Simulated time span and the master's base step, s."""

    start: float = Field(0.0, description="Start time, s.")
    stop: float = Field(description="Stop time, s; a multiple of `step` after `start`.")
    step: float = Field(gt=0, description="Base communication step, s.")

    @model_validator(mode="after")
    def _stop_after_start(self):
        """time.stop > time.start."""
        if not self.stop > self.start:
            raise ValueError(f"stop ({self.stop}) must be after start ({self.start})")
        return self


class Component(Strict):
    """One component: exactly one of `fmu`, `python` or `source`."""

    fmu: Optional[str] = Field(None, description="Path of an FMI 2.0 Co-Simulation FMU, "
                                                 "relative to the scenario file.")
    python: Optional[str] = Field(None, description="Entry point `package.module:Class` or "
                                                    "`path/to/file.py:Class` (relative to the "
                                                    "scenario file) of a StepFunction subclass.")
    source: Optional[Literal[tuple(BY_NAME)]] = Field(
        None, description="A built-in signal source (cosim.sources).")
    period: Optional[float] = Field(None, gt=0, description="Sampling period, s; a multiple "
                                                             "of time.step (default: time.step).")
    parameters: dict[str, Value] = Field(default_factory=dict, description=(
        "FMU: parameter values by variable name (`dAmp: [2, 1]` sets dAmp[1], dAmp[2]; "
        "Booleans as true/false). Python/source: keyword arguments of the class."))
    start: dict[str, Value] = Field(default_factory=dict, description=(
        "FMU only: start values by variable name (`q: [1.0, 1.0]`)."))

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


Signals = Union[str, list[str]]


class Metrics(Strict):
    """Performance indexes (66)-(67): RMS of the norms over the samples in the window."""

    window: Optional[tuple[float, float]] = Field(None, description=(
        "[from, to], s: samples with from < t <= to (default: [3, stop], as in the paper)."))
    e: Optional[Signals] = Field(None, description="Position error e -> Ep, e.g. controller.e.")
    edot: Optional[Signals] = Field(None, description="Velocity error edot -> Ev.")
    S: Optional[Signals] = Field(None, description="Sliding variable S -> Es.")
    tau: Optional[Signals] = Field(None, description="Control torque tau -> Etau.")

    @model_validator(mode="after")
    def _window_order(self):
        """The metrics window ends after it starts."""
        if self.window is not None and not self.window[1] > self.window[0]:
            raise ValueError(f"window end ({self.window[1]}) must be after its start "
                             f"({self.window[0]})")
        return self


class Scenario(Strict):
    """A co-simulation scenario."""

    name: str = Field(description="Short name, used for the default output folder.")
    description: str = Field("", description="Free text.")
    time: TimeSpan
    algorithm: Literal["gauss-seidel", "jacobi"] = Field(
        "gauss-seidel", description="gauss-seidel: a feedthrough chain passes a value within "
                                    "the step; jacobi: every link adds one step of delay.")
    components: dict[str, Component] = Field(min_length=1)
    connections: list[Connection] = Field(default_factory=list, description=(
        "`src.output -> dst.input`; `src.q -> dst.q` connects whole arrays element by element."))
    record: Record = Field(default_factory=Record)
    metrics: Optional[Metrics] = None
    requirements: Requirements = Field(default_factory=list, description=(
        "Named checks on recorded signals and metrics, evaluated by `cosim verify` and "
        "`cosim sweep` (docs/verification.md)."))

    @field_validator("components")
    @classmethod
    def _names(cls, components):
        """Component names are identifiers (they prefix variable names)."""
        for name in components:
            if not NAME.match(name):
                raise ValueError(f"component name '{name}' must be an identifier")
        return components



def json_schema() -> dict:
    """The scenario schema as JSON Schema."""
    schema = Scenario.model_json_schema()
    schema["$schema"] = "https://json-schema.org/draft/2020-12/schema"
    schema["title"] = "AFTC co-simulation scenario"
    return schema


def field_path(loc) -> str:
    """pydantic's error location as a dotted path: ``components.arm.parameters.m1``."""
    parts = []
    for item in loc:
        if isinstance(item, int):
            parts.append(f"[{item}]")
        elif item in KINDS:  # the union's tag: requirements[0].max, not requirements[0].bound.max
            continue
        else:
            parts.append(("." if parts else "") + str(item))
    return "".join(parts)


def read_yaml(path: Path):
    """The YAML document of a scenario file, or a :class:`ScenarioError`."""
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as err:
        raise ScenarioError("", f"cannot read: {err.strerror}", str(path)) from None
    except UnicodeDecodeError as err:
        raise ScenarioError("", f"cannot read: not UTF-8 text (byte {err.start})", str(path)) from None
    try:
        return yaml.load(text, Loader=SAFE_LOADER)
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f"line {mark.line + 1}" if mark else ""
        problem = getattr(err, "problem", None) or str(err)
        raise ScenarioError(where, f"not valid YAML: {problem}", str(path)) from None


def apply_override(document: dict, assignment: str) -> None:
    """Apply one ``--set PATH=VALUE`` (VALUE parsed as YAML) to the raw document.

    PATH follows the rules of :mod:`cosim.paths` (dotted keys, list elements by index).
    """
    from .paths import PathError, set_path

    path, eq, text = assignment.partition("=")
    where = f"--set {assignment}"
    if not eq or not path.strip():
        raise ScenarioError("", f"{where}: expected PATH=VALUE", "command line")
    try:
        value = yaml.safe_load(text)
    except yaml.YAMLError:
        raise ScenarioError("", f"{where}: VALUE is not valid YAML", "command line") from None
    try:
        set_path(document, path, value)
    except PathError as err:
        raise ScenarioError("", f"{where}: {err}", "command line") from None


def parse(document, file: str = "scenario") -> Scenario:
    """Validate a raw document; the first error becomes a :class:`ScenarioError`."""
    if not isinstance(document, dict):
        raise ScenarioError("", "the file must be a YAML mapping", file)
    try:
        return Scenario.model_validate(document)
    except ValidationError as err:
        field, message = first_error(document, err.errors())
        raise ScenarioError(field, message, file) from None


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


def first_error(document, errors) -> tuple[str, str]:
    """(field path, message) of pydantic's first error, union alternatives merged."""
    first = errors[0]
    if first["type"] == "missing":
        return field_path(first["loc"]), first["msg"]
    if first["type"] == "extra_forbidden":
        return field_path(first["loc"]), "unknown field"
    path = _walk(document, first["loc"])
    if len(path) < len(first["loc"]):
        alternatives = [str(e["loc"][len(path)]) for e in errors
                        if len(e["loc"]) > len(path) and _walk(document, e["loc"]) == path]
        return field_path(path), "must be one of: " + ", ".join(dict.fromkeys(alternatives))
    return field_path(first["loc"]), first["msg"].removeprefix("Value error, ")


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
    path = Path(path)
    document = read_yaml(path)
    if isinstance(document, dict):
        for assignment in overrides:
            apply_override(document, assignment)
    return parse(document, str(path))
