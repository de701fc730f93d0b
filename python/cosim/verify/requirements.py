"""Requirements: named checks on a run's recorded signals and on the figures its sections
computed.

A scenario lists its requirements under ``requirements:``; each entry has a ``kind``:

================  ==========================================================  ===========
kind              value measured (over the window ``t_from < t <= t_to``)      passes when
================  ==========================================================  ===========
``bound``         max over the signals and samples of ``|x|``                 value <= max
``rms``           ``sqrt(mean_n sum_i x_i(n)^2)``                             value <= max
``settling``      time after ``event`` from which every ``|x_i| <= band``     value <= max_time
``signal_bound``  max over signals of ``measure(x_i) / max_i`` (fraction)     value <= 1
``saturation``    fraction of samples with some ``|x_i| > threshold``         value <= max_fraction
``metric``        a figure of a section (:func:`figures`), e.g. ``Ep``        min <= value <= max
================  ==========================================================  ===========

``signal_bound``'s ``measure`` is ``max_abs`` (``max |x_i|``, the default) or ``range``
(``max x_i - min x_i``), and ``max`` is one bound per signal or one for all.

Every check returns an :class:`Evaluation`: the measured value, the limit, the margin (positive
or zero when the check passes: a bound met exactly passes) and the verdict ``"pass"``,
``"fail"`` or ``"error"``. A NaN in the window fails the check; an empty window, a signal that
was not recorded or a metric that was not computed give ``"error"`` (the check could not be
judged, which is not a pass).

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

import math
from dataclasses import asdict, dataclass
from typing import Annotated, Literal, Union

import numpy as np
from pydantic import (
    AfterValidator, BaseModel, ConfigDict, Field, TypeAdapter, ValidationError, field_validator,
    model_validator,
)

from cosim.engine.yamlfile import validate
from cosim.engine.errors import ScenarioError
from cosim.engine.keypaths import PathError, get_path, split_path
from cosim.engine.outfolder import plain_name
from cosim.engine.signals import rms_of_norms, window_mask, window_text

@dataclass(frozen=True)
class Evaluation:
    """The outcome of one requirement on one run.

    Attributes
    ----------
    name, kind : str
        The requirement's name and kind.
    value : float
        The measured value (NaN when it could not be measured).
    limit : float
        The bound it is compared to (for a two-sided metric bound, the nearer one).
    margin : float
        How far inside the bound the value is, in the value's unit; >= 0 when it passes.
    verdict : str
        ``"pass"``, ``"fail"`` or ``"error"``.
    note : str
        Why the verdict is ``"error"`` or what made it fail (a NaN's time), else empty.
    """

    name: str
    kind: str
    value: float
    limit: float
    margin: float
    verdict: str
    note: str = ""

    @property
    def passed(self) -> bool:
        """True when the verdict is ``"pass"``."""
        return self.verdict == "pass"

    def as_dict(self) -> dict:
        """Plain dict, for JSON and tables."""
        return asdict(self)


def _finite(value: float, what: str) -> float:
    """Refuse NaN and infinities in a requirement's own numbers."""
    if not math.isfinite(value):
        raise ValueError(f"{what} must be finite, got {value}")
    return value


class _Check(BaseModel):
    """Fields every requirement has: a name and a time window."""

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)

    name: str = Field(min_length=1)
    description: str = ""
    t_from: float | None = None
    t_to: float | None = None

    @field_validator("name")
    @classmethod
    def _plain_name(cls, name):
        """The name is a file name: the report's ``requirement_<name>.png``."""
        return plain_name(name, "the report's figure requirement_<name>.png")

    @model_validator(mode="after")
    def _window_is_ordered(self):
        for label in ("t_from", "t_to"):
            value = getattr(self, label)
            if value is not None:
                _finite(value, label)
        if self.t_from is not None and self.t_to is not None and self.t_to < self.t_from:
            raise ValueError(f"t_to ({self.t_to}) is before t_from ({self.t_from})")
        return self

    def bind(self, scenario: dict) -> "_Check":
        """This check with any scenario reference resolved (only ``settling`` has one)."""
        return self

    def window(self, time: np.ndarray, start: float | None = None) -> np.ndarray:
        """Boolean mask of the samples with ``t_from < t <= t_to`` (and ``t >= start``): the
        window rule of the project, :func:`cosim.engine.signals.window_mask`."""
        mask = window_mask(time, self.t_from, self.t_to)
        if start is not None:
            mask &= np.asarray(time) >= start
        return mask

    def window_text(self) -> str:
        """The window as the report shows it, e.g. ``t > 3 s``."""
        return window_text(self.t_from, self.t_to)

    def window_label(self) -> str:
        """The window as tables show it."""
        return self.window_text()

    def _result(self, value: float, limit: float, margin: float, note: str = "") -> Evaluation:
        """An evaluation whose verdict follows from the margin (>= 0 passes)."""
        verdict = "pass" if margin >= 0.0 else "fail"
        return Evaluation(self.name, self.kind, float(value), float(limit), float(margin), verdict, note)

    def _error(self, limit: float, note: str) -> Evaluation:
        """An evaluation that could not be judged."""
        return Evaluation(self.name, self.kind, math.nan, float(limit), math.nan, "error", note)

    def _nan_failure(self, limit: float, note: str) -> Evaluation:
        """An evaluation failed by a NaN in its signals."""
        return Evaluation(self.name, self.kind, math.nan, float(limit), math.nan, "fail", note)


class _SignalCheck(_Check):
    """A check over one or several recorded signals (``signal:`` or ``signals:``)."""

    signals: list[str] = Field(min_length=1)

    @model_validator(mode="before")
    @classmethod
    def _one_signal(cls, data):
        if isinstance(data, dict) and "signal" in data:
            data = dict(data)
            if "signals" in data:
                raise ValueError("give either 'signal' or 'signals', not both")
            signal = data.pop("signal")
            data["signals"] = [signal] if isinstance(signal, str) else signal
        return data

    def samples(self, recorded: dict, time: np.ndarray, start: float | None = None):
        """The window's samples, one row per signal, or the reason they cannot be had.

        ``start`` narrows the window to ``t >= start`` (the settling check's event).

        Returns
        -------
        (ndarray, mask, str)
            Samples (signals x window), the window mask, and an error note ("" when fine).
        """
        time = np.asarray(time, dtype=float)
        missing = [s for s in self.signals if s not in recorded]
        if missing:
            known = ", ".join(sorted(recorded)) or "none"
            return None, None, f"not recorded: {', '.join(missing)} (recorded: {known})"
        mask = self.window(time, start)
        rows = []
        for name in self.signals:
            values = np.asarray(recorded[name], dtype=float)
            if values.shape != time.shape:
                raise ValueError(f"requirement '{self.name}': {name} has {values.size} samples, "
                                 f"time has {time.size}")
            rows.append(values[mask])
        if not mask.any():
            extra = f" after t = {start:g} s" if start is not None else ""
            return None, mask, f"no sample in the window {self.window_text()}{extra}"
        return np.vstack(rows), mask, ""

    def judged_samples(self, recorded: dict, time: np.ndarray, limit: float, start: float | None = None):
        """The window's samples, or the evaluation that ends the check before it measures
        anything: ``error`` for a missing signal or an empty window, ``fail`` for a NaN.

        Returns
        -------
        (ndarray, mask, Evaluation or None)
        """
        x, mask, note = self.samples(recorded, time, start)
        if note:
            return x, mask, self._error(limit, note)
        nan = self.nan_note(x, time, mask)
        if nan:
            return x, mask, self._nan_failure(limit, nan)
        return x, mask, None

    def nan_note(self, x: np.ndarray, time: np.ndarray, mask: np.ndarray) -> str:
        """Where the first NaN of the window is, or "" when there is none."""
        bad = np.isnan(x)
        if not bad.any():
            return ""
        row, col = np.argwhere(bad)[np.argmin(np.argwhere(bad)[:, 1])]
        return f"{self.signals[row]} is NaN at t = {np.asarray(time)[mask][col]:.6g} s"


class _MaxCheck(_SignalCheck):
    """A measure of the window's samples that must not exceed ``max``."""

    max: float = Field(ge=0.0)

    def measure(self, x: np.ndarray) -> float:
        """The measured value of the samples (signals x window)."""
        raise NotImplementedError

    def evaluate(self, recorded: dict, time: np.ndarray, metrics: dict) -> Evaluation:
        """The measure over the window against ``max``."""
        x, mask, verdict = self.judged_samples(recorded, time, self.max)
        if verdict is not None:
            return verdict
        value = self.measure(x)
        return self._result(value, self.max, self.max - value)


class BoundCheck(_MaxCheck):
    """``|x_i(t)| <= max`` for every signal and every sample of the window."""

    kind: Literal["bound"] = "bound"

    def measure(self, x: np.ndarray) -> float:
        """Peak of ``|x|``."""
        return float(np.max(np.abs(x)))


class RmsCheck(_MaxCheck):
    """``sqrt(1/N sum_n ||x(n)||^2) <= max``: the root mean square of the norms over the window."""

    kind: Literal["rms"] = "rms"

    def measure(self, x: np.ndarray) -> float:
        """RMS of the Euclidean norm of the signals, :func:`cosim.engine.signals.rms_of_norms`."""
        return rms_of_norms(x.T)


class SettlingCheck(_SignalCheck):
    """After ``event``, every ``|x_i|`` is back within ``band`` no later than ``max_time``.

    The settling time is measured from ``event`` to the first sample after the last one
    outside the band (0 when no sample after the event is outside; infinite when the last one
    is). ``event`` is a time in s, or the dotted path of a scenario value (e.g. the fault onset
    ``components.fault.parameters.tOnset``; a list there gives its earliest entry), resolved by
    :meth:`bind` before the check runs; ``event_default`` is used when the scenario does not
    set that value (the component's own default, e.g. 8 s for the fault FMU).
    """

    kind: Literal["settling"] = "settling"
    event: float | str
    event_default: float | None = None
    band: float = Field(gt=0.0)
    max_time: float = Field(ge=0.0)

    @field_validator("event")
    @classmethod
    def _event_finite(cls, value):
        if isinstance(value, str):
            try:
                split_path(value)
            except PathError as err:
                raise ValueError(f"'{value}' is not a dotted path: {err}") from None
            return value
        return _finite(value, "event") if isinstance(value, float) else value

    def bind(self, scenario: dict) -> "SettlingCheck":
        """Resolve a path ``event`` against the scenario's values."""
        if not isinstance(self.event, str):
            return self
        try:
            value = get_path(scenario, self.event)
        except PathError as err:
            if self.event_default is not None:
                return self.model_copy(update={"event": self.event_default})
            raise ScenarioError(f"requirements.{self.name}.event", f"{self.event}: {err}") from None
        values = value if isinstance(value, list) else [value]
        try:
            onset = min(float(v) for v in values)
        except (TypeError, ValueError):
            raise ScenarioError(f"requirements.{self.name}.event",
                                f"{self.event} is not a time: {value!r}") from None
        return self.model_copy(update={"event": onset})

    def window_label(self) -> str:
        """``after <event>`` (and the window's end, if any)."""
        event = self.event if isinstance(self.event, str) else f"{self.event:g} s"
        return f"after {event}" + (f", t <= {self.t_to:g} s" if self.t_to is not None else "")

    def evaluate(self, recorded: dict, time: np.ndarray, metrics: dict) -> Evaluation:
        """Settling time after the event against ``max_time``."""
        if isinstance(self.event, str):
            return self._error(self.max_time, f"event '{self.event}' was not resolved (bind the "
                                              "requirement to its scenario first)")
        t = np.asarray(time, dtype=float)
        x, mask, verdict = self.judged_samples(recorded, t, self.max_time, start=self.event)
        if verdict is not None:
            return verdict
        outside = np.flatnonzero(np.any(np.abs(x) > self.band, axis=0))
        t_window = t[mask]
        if outside.size == 0:
            settle = 0.0
        elif outside[-1] == t_window.size - 1:
            return self._result(math.inf, self.max_time, -math.inf,
                                f"still outside +-{self.band:g} at the last sample, t = {t_window[-1]:.6g} s")
        else:
            settle = float(t_window[outside[-1] + 1] - self.event)
        return self._result(settle, self.max_time, self.max_time - settle)


MEASURES = {"max_abs": lambda x: np.max(np.abs(x), axis=1),
            "range": lambda x: np.max(x, axis=1) - np.min(x, axis=1)}
"""What ``signal_bound`` measures of each signal over the window."""


class SignalBoundCheck(_SignalCheck):
    """``measure(x_i) <= max_i`` for each signal: the value is the largest measure as a
    fraction of its signal's bound (1 is the bound itself)."""

    kind: Literal["signal_bound"] = "signal_bound"
    measure: Literal["max_abs", "range"] = "max_abs"
    max: list[float] = Field(min_length=1)

    @model_validator(mode="after")
    def _bounds_match(self):
        if len(self.max) == 1 and len(self.signals) > 1:
            object.__setattr__(self, "max", self.max * len(self.signals))
        if len(self.max) != len(self.signals):
            raise ValueError(f"{len(self.signals)} signals but {len(self.max)} bounds in max")
        if any(not (math.isfinite(v) and v > 0.0) for v in self.max):
            raise ValueError(f"max must be finite and > 0, got {self.max}")
        return self

    @model_validator(mode="before")
    @classmethod
    def _one_bound(cls, data):
        if isinstance(data, dict) and isinstance(data.get("max"), (int, float)):
            data = {**data, "max": [data["max"]]}
        return data

    def evaluate(self, recorded: dict, time: np.ndarray, metrics: dict) -> Evaluation:
        """Largest ``measure(x_i) / max_i`` against 1."""
        x, mask, verdict = self.judged_samples(recorded, time, 1.0)
        if verdict is not None:
            return verdict
        usage = float(np.max(MEASURES[self.measure](x) / np.asarray(self.max)))
        return self._result(usage, 1.0, 1.0 - usage)


class SaturationCheck(_SignalCheck):
    """The fraction of the window's samples with some ``|x_i| > threshold`` is <= ``max_fraction``.

    With the drive's ``saturated[i]`` flags (0 or 1) the default threshold 0.5 counts the
    samples where a drive is saturated; on uniformly spaced samples it is the time fraction.
    """

    kind: Literal["saturation"] = "saturation"
    threshold: float = 0.5
    max_fraction: float = Field(ge=0.0, le=1.0)

    def evaluate(self, recorded: dict, time: np.ndarray, metrics: dict) -> Evaluation:
        """Saturated fraction of the window against ``max_fraction``."""
        x, mask, verdict = self.judged_samples(recorded, time, self.max_fraction)
        if verdict is not None:
            return verdict
        fraction = float(np.mean(np.any(np.abs(x) > self.threshold, axis=0)))
        return self._result(fraction, self.max_fraction, self.max_fraction - fraction)


class MetricCheck(_Check):
    """A bound on a figure a section of the run computed (:func:`figures`, e.g. ``Ep``):
    ``min <= value <= max``."""

    kind: Literal["metric"] = "metric"
    metric: str = Field(min_length=1)
    max: float | None = None
    min: float | None = None

    @model_validator(mode="after")
    def _has_a_bound(self):
        if self.max is None and self.min is None:
            raise ValueError("give 'max', 'min' or both")
        if self.max is not None and self.min is not None and self.max < self.min:
            raise ValueError(f"max ({self.max}) is below min ({self.min})")
        return self

    def window_label(self) -> str:
        """A figure has the window of the section that computed it."""
        return "metrics window"

    def evaluate(self, recorded: dict, time: np.ndarray, metrics: dict) -> Evaluation:
        """The figure against its bound(s); the margin is the distance to the nearer bound."""
        limit = self.max if self.max is not None else self.min
        if self.metric not in metrics:
            known = ", ".join(sorted(metrics)) or "none"
            return self._error(limit, f"metric '{self.metric}' was not computed (metrics: {known})")
        value = float(metrics[self.metric])
        if math.isnan(value):
            return self._nan_failure(limit, f"metric '{self.metric}' is NaN")
        margins = []
        if self.max is not None:
            margins.append((self.max - value, self.max))
        if self.min is not None:
            margins.append((value - self.min, self.min))
        margin, limit = min(margins)
        return self._result(value, limit, margin)


def _unique_names(requirements: list) -> list:
    """Refuse two requirements with the same name (tables and reports are keyed by it)."""
    seen = set()
    for requirement in requirements:
        if requirement.name in seen:
            raise ValueError(f"requirement name '{requirement.name}' is used twice")
        seen.add(requirement.name)
    return requirements


Requirement = Annotated[
    Union[BoundCheck, RmsCheck, SettlingCheck, SignalBoundCheck, SaturationCheck, MetricCheck],
    Field(discriminator="kind"),
]
"""One requirement: the union of the kinds, chosen by the ``kind`` field."""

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


KINDS = ("bound", "rms", "settling", "signal_bound", "saturation", "metric")
"""The ``kind`` values of the requirement union."""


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
        The figures of the run's sections (:func:`figures`).
    scenario : dict, optional
        The scenario the run used, to resolve path references (``settling.event``).
    """
    time = np.asarray(time, dtype=float)
    bound = [r.bind(scenario or {}) for r in requirements]
    return [r.evaluate(recorded, time, metrics) for r in bound]


def figures(fields: dict) -> dict:
    """The named figures of a run: every summary field of its sections that maps names to
    numbers (or None, a figure without a sample), merged, by name.

    Examples
    --------
    >>> figures({"metrics": {"Ep": 0.01, "Etau": None}, "metrics_window": [3.0, 20.0]})
    {'Ep': 0.01, 'Etau': None}
    """
    out = {}
    for value in fields.values():
        if isinstance(value, dict) and all(
                v is None or (isinstance(v, (int, float)) and not isinstance(v, bool)) for v in value.values()):
            out.update(value)
    return out


def run_passed(row: dict) -> bool:
    """The one pass rule: a run passes when it completed and every requirement passed
    (``row``: a campaign row, with ``status`` and the ``requirements`` evaluations as dicts)."""
    return row["status"] == "ok" and all(r["verdict"] == "pass" for r in row["requirements"])
