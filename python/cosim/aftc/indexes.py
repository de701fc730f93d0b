"""Performance indexes (66)-(67) of the AFTC-ISM paper, the interpreter of ``metrics:``.

Over the N samples with t in the window (the paper: t > 3 s, up to the stop time),

    Ep = sqrt(1/N sum ||e(n)||^2),   Ev = sqrt(1/N sum ||edot(n)||^2),
    Es = sqrt(1/N sum ||S(n)||^2),   Etau = sqrt(1/N sum ||tau(n)||^2)      (66)-(67)

A scenario's ``metrics:`` section names the signals; :data:`SECTION` is registered as the
``metrics`` entry point of ``cosim.sections``, so a run writes the indexes into
``summary.json`` (``metrics``, ``metrics_window``). The window rule is the engine's one
(:func:`cosim.engine.signals.window_mask`): ``from < t <= to``.

Examples
--------
>>> import numpy as np
>>> from cosim.engine.signals import windowed_rms
>>> t = np.array([0.0, 4.0, 5.0])
>>> windowed_rms(t, np.array([[9.0, 9.0], [3.0, 4.0], [0.0, 5.0]]), 3.0, 5.0)
5.0
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from typing import Optional, Union

from pydantic import BaseModel, ConfigDict, Field, model_validator

from cosim.engine.yamlfile import validate
from cosim.engine.signals import rms_of_columns, window_mask

from .marks import marks

TRANSIENT = 3.0
"""s: the paper's indexes start after this time, (66)-(67)."""

INDEX_OF = {"e": "Ep", "edot": "Ev", "S": "Es", "tau": "Etau"}
"""Which index (66)-(67) each named signal gives."""

Signals = Union[str, list[str]]


class Metrics(BaseModel):
    """Performance indexes (66)-(67): RMS of the norms over the samples in the window."""

    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, title="Metrics")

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


def compute(recording, signals: dict[str, list[str]], window: tuple[float, float]) -> dict[str, float]:
    """The indexes of the named signals of a recording.

    Parameters
    ----------
    recording : cosim.engine.recording.Recording
        The recorded samples.
    signals : dict
        ``{"e": ["controller.e[1]", "controller.e[2]"], "tau": [...], ...}``.
    window : (float, float)
        (from, to), s.

    Returns
    -------
    dict
        ``{"Ep": ..., "Ev": ..., "Es": ..., "Etau": ...}`` for the signals given; NaN for an
        empty window.
    """
    inside = window_mask(recording.time, *window)
    return {INDEX_OF[key]: rms_of_columns(recording.column(name)[inside] for name in names)
            for key, names in signals.items()}


@dataclass
class IndexBinding:
    """The ``metrics:`` section bound to a built scenario."""

    signals: dict[str, list[str]]
    window: tuple[float, float] | None

    @property
    def record(self) -> list[str]:
        """Every signal the indexes read."""
        return [s for names in self.signals.values() for s in names]

    def summarize(self, recording) -> dict:
        """``metrics`` (the indexes), ``metrics_window`` and the fault onset (``marks``) of
        ``summary.json``; an empty ``metrics`` for a scenario without the section."""
        if self.window is None:
            return {"metrics": {}}
        return {"metrics": compute(recording, self.signals, self.window),
                "metrics_window": list(self.window), **marks(recording)}


class IndexSection:
    """The interpreter of a scenario's ``metrics:`` section."""

    title = "Metrics (66)-(67)"
    """What a campaign report calls the figures of this section."""

    def parse(self, value, file: str) -> Metrics | None:
        """The section's structure checked (errors name ``metrics.FIELD``)."""
        return None if value is None else validate(Metrics, value, file, prefix="metrics")

    def json_schema(self) -> dict:
        """The section's JSON Schema."""
        return {"anyOf": [Metrics.model_json_schema(), {"type": "null"}], "default": None}

    def bind(self, parsed: Metrics | None, scenario, signals) -> IndexBinding:
        """The indexes' signals expanded, and the window (default [3 s, stop]); without the
        section, a binding that records nothing and summarizes to an empty ``metrics``."""
        if parsed is None:
            return IndexBinding({}, None)
        named = {key: signals(f"metrics.{key}", getattr(parsed, key))
                 for key in INDEX_OF if getattr(parsed, key) is not None}
        stop = scenario.time.stop
        window = tuple(parsed.window) if parsed.window is not None else (TRANSIENT, stop)
        if named and window[0] >= stop:
            warnings.warn(f"metrics.window starts at {window[0]:g} s, not before the stop time "
                          f"{stop:g} s: no sample, metrics are null", stacklevel=2)
        return IndexBinding(named, window)


SECTION = IndexSection()
"""The ``metrics`` section interpreter (entry point ``cosim.sections``)."""
