"""The kinds of requirement, each a check with its own measure and bound, chosen by ``kind``:

================  ==========================================================  ===========
kind              value measured (over the window ``t_from < t <= t_to``)      passes when
================  ==========================================================  ===========
``bound``         max over the signals and samples of ``|x|``                 value <= max
``rms``           ``sqrt(mean_n sum_i x_i(n)^2)``                             value <= max
``settling``      time after ``event`` from which every ``|x_i| <= band``     value <= max_time
``signal_bound``  max over signals of ``measure(x_i) / max_i`` (fraction)     value <= 1
``saturation``    fraction of samples with some ``|x_i| > threshold``         value <= max_fraction
``metric``        a figure of a section (``figures``), e.g. ``Ep``            min <= value <= max
================  ==========================================================  ===========

``signal_bound``'s ``measure`` is ``max_abs`` (``max |x_i|``, the default) or ``range``
(``max x_i - min x_i``), and ``max`` is one bound per signal or one for all. The verdicts and
the window are those of :mod:`cosim.verify.requirement_base`.
"""

from __future__ import annotations

import math
from typing import Annotated, Literal, Union

import numpy as np
from pydantic import Field, field_validator, model_validator

from cosim.engine.errors import ScenarioError
from cosim.engine.keypaths import PathError, get_path, split_path
from cosim.engine.signals import rms_of_norms

from .requirement_base import Check, Evaluation, SignalCheck, finite

class _MaxCheck(SignalCheck):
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


class SettlingCheck(SignalCheck):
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
        return finite(value, "event") if isinstance(value, float) else value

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


class SignalBoundCheck(SignalCheck):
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


class SaturationCheck(SignalCheck):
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


class MetricCheck(Check):
    """A bound on a figure a section of the run computed
    (:func:`~cosim.verify.requirements.figures`, e.g. ``Ep``): ``min <= value <= max``."""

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


Requirement = Annotated[
    Union[BoundCheck, RmsCheck, SettlingCheck, SignalBoundCheck, SaturationCheck, MetricCheck],
    Field(discriminator="kind"),
]
"""One requirement: the union of the kinds, chosen by the ``kind`` field."""

KINDS = ("bound", "rms", "settling", "signal_bound", "saturation", "metric")
"""The ``kind`` values of the requirement union."""
