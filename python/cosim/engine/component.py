"""The Python side of a co-simulation component: a step function.

A controller, a sensor model or a signal source is a subclass of :class:`StepFunction`.
The master calls :meth:`StepFunction.start` once, then :meth:`StepFunction.step` at every
sample of the component's own period, with the inputs in the order of ``inputs``, and reads
the outputs in the order of ``outputs``. Scalar names follow the FMUs: ``q[1]``, ``u[2]``.

Parameters are the keyword arguments of ``__init__``; a scenario's ``parameters:`` mapping is
passed to it unchanged. Values are floats, or lists for per-channel and matrix gains.

Examples
--------
>>> class Gain(StepFunction):
...     inputs = ("u",)
...     outputs = ("y",)
...     def __init__(self, k=2.0):
...         self.k = float(k)
...     def step(self, t, u):
...         return (self.k * u[0],)
>>> g = Gain(k=3.0)
>>> g.start(0.0, 1e-3)
>>> g.step(0.0, [1.5])
(4.5,)
"""

from __future__ import annotations

from typing import ClassVar, Sequence


class StepFunction:
    """Base class of a Python co-simulation component.

    Attributes
    ----------
    inputs, outputs : tuple of str
        Scalar variable names, in the order of ``step``'s ``u`` and of its return value.
    units : dict of str to str
        Unit of each input or output that has one (``"rad"``, ``"N.m"``); the scenario
        checker refuses a connection between two different declared units.
    direct_feedthrough : bool
        True when the outputs at a sample depend on the inputs at the same sample. The master
        orders feedthrough components after the components they read from (Gauss-Seidel).
        When False, ``step`` at ``t_k`` must return outputs computed from the state only; the
        master may then call it before its inputs at ``t_k`` are up to date.
    """

    inputs: ClassVar[tuple[str, ...]] = ()
    outputs: ClassVar[tuple[str, ...]] = ()
    units: ClassVar[dict[str, str]] = {}
    direct_feedthrough: ClassVar[bool] = True

    def start(self, t0: float, period: float) -> None:
        """Reset internal states before the first sample at ``t0``; ``period`` is the sampling
        period in seconds, for components that integrate states of their own."""
        self.t0 = t0
        self.period = period

    def step(self, t: float, u: Sequence[float]) -> Sequence[float]:
        """Return the outputs at sample time ``t`` given the inputs ``u`` at ``t``."""
        raise NotImplementedError
