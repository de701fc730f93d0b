"""A Python :class:`~cosim.engine.component.StepFunction` as a co-simulation component."""

from __future__ import annotations

from .component import StepFunction
from .errors import Interrupted, RunError
from .interrupts import interruption, is_signal


class PythonComponent:
    """Adapter giving a step function the same description as an FMU component.

    Parameters
    ----------
    name : str
        Instance name in the scenario.
    function : StepFunction
        The instance; its ``inputs``, ``outputs``, ``units`` and ``direct_feedthrough``
        are read once here.
    period : int
        Sampling period as a multiple of the master's base step.
    """

    kind = "python"

    def __init__(self, name: str, function: StepFunction, period: int = 1):
        self.name = name
        self.function = function
        self.period = period
        self.inputs = tuple(function.inputs)
        self.outputs = tuple(function.outputs)
        self.units = dict(getattr(function, "units", {}) or {})
        self.direct_feedthrough = bool(function.direct_feedthrough)
        inputs = frozenset(self.inputs) if self.direct_feedthrough else frozenset()
        self.depends = {name: inputs for name in self.outputs}
        for names, what in ((self.inputs, "inputs"), (self.outputs, "outputs")):
            if len(set(names)) != len(names) or not all(isinstance(n, str) for n in names):
                raise ValueError(f"{what} must be distinct strings, got {names!r}")

    def instantiate(self, t0: float, period_seconds: float) -> None:
        """Call ``start(t0, period)``; an exception becomes a :class:`RunError`."""
        try:
            self.function.start(t0, period_seconds)
        except BaseException as err:  # a user's component may raise anything, SystemExit too
            if isinstance(err, KeyboardInterrupt) and is_signal(err):  # Ctrl-C or SIGTERM
                raise Interrupted(self.name, "start", t0, interruption(err)) from err
            raise RunError(self.name, "start", t0, f"{type(err).__name__}: {err}") from err

    def close(self) -> None:
        """Nothing to release."""
