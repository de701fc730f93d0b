"""What every requirement shares: its verdict (:class:`Evaluation`), its time window
(:class:`Check`) and the recorded samples it judges (:class:`SignalCheck`).

Every check returns an :class:`Evaluation`: the measured value, the limit, the margin (positive
or zero when the check passes: a bound met exactly passes) and the verdict ``"pass"``,
``"fail"`` or ``"error"``. A NaN in the window fails the check; an empty window, a signal that
was not recorded or a metric that was not computed give ``"error"`` (the check could not be
judged, which is not a pass). The kinds are in :mod:`cosim.verify.requirement_kinds`.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from cosim.engine.outfolder import plain_name
from cosim.engine.signals import window_mask, window_text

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


def finite(value: float, what: str) -> float:
    """Refuse NaN and infinities in a requirement's own numbers."""
    if not math.isfinite(value):
        raise ValueError(f"{what} must be finite, got {value}")
    return value


class Check(BaseModel):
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
                finite(value, label)
        if self.t_from is not None and self.t_to is not None and self.t_to < self.t_from:
            raise ValueError(f"t_to ({self.t_to}) is before t_from ({self.t_from})")
        return self

    def bind(self, scenario: dict) -> "Check":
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


class SignalCheck(Check):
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

