"""How the master computes the communication points t_k (``time.clock``).

Masters agree on t_k = t_0 + k h only up to rounding, and a loop with a switching law (the
sliding-mode controllers) turns a one-ulp difference of t into a visible one. Each clock is
one importer's:

``product`` (default)
    t_k = t_0 + k h, the step h every time (this master, and the Maestro export).
``nanoseconds``
    libcosim's integer time: t_k = (t_0 + k h in whole nanoseconds) / 1e9, the step
    t_(k+p) - t_k.
``sum``
    FMPy's SSP simulation: t_(k+1) = t_k + h, summed in double, the step h every time.

With a clock other than ``product`` every step runs through Python, each fmi2DoStep with its
own step size.
"""

from __future__ import annotations

import numpy as np

from .kernel import OP_FMI3, OP_STEP, Segment

CLOCKS = ("product", "nanoseconds", "sum")


def times(clock: str, t0: float, h: float, count: int) -> np.ndarray:
    """t_0 .. t_(count-1) of ``clock``."""
    k = np.arange(count)
    if clock == "nanoseconds":
        return (round(t0 * 1e9) + k * round(h * 1e9)).astype(np.float64) / 1e9
    if clock == "sum":
        return np.cumsum(np.concatenate([[t0], np.full(count - 1, h)]))  # in order, as a loop adds
    return t0 + k * h


def step_fields(clock: str, advance) -> list[list[tuple]]:
    """Per residue: (op table, index, period) of each doStep op among the advance parts whose
    step size the clock changes (none but for ``nanoseconds``)."""
    if clock != "nanoseconds":
        return [[] for _ in advance]
    return [[(part.table, i, op.component.period) for part in parts if isinstance(part, Segment)
             for i, op in enumerate(part.ops) if op.fields["kind"] in (OP_STEP, OP_STEP + OP_FMI3)]
            for parts in advance]


def set_steps(fields, table: np.ndarray, k: int) -> None:
    """Give each doStep op of step k its step size t_(k+p) - t_k."""
    for ops, i, period in fields:
        ops[i].h = table[k + period] - table[k]
