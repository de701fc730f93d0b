"""Windows and root mean squares of recorded signals: the one window rule of the project.

A window ``(t_from, t_to)`` holds the samples with ``t_from < t <= t_to``; ``None`` leaves a
side open ("t > 3 s" up to the stop time included); every requirement and every figure a
section computes over a window uses it.

Examples
--------
>>> import numpy as np
>>> t = np.array([0.0, 3.0, 4.0, 5.0])
>>> window_mask(t, 3.0, 5.0).tolist()
[False, False, True, True]
>>> rms_of_norms(np.array([[3.0, 4.0], [0.0, 5.0]]))
5.0
>>> rms_of_columns([np.array([3.0, 0.0]), np.array([4.0, 5.0])])
5.0
>>> windowed_rms(t, np.array([[9.0, 9.0], [9.0, 9.0], [3.0, 4.0], [0.0, 5.0]]), 3.0, 5.0)
5.0
"""

from __future__ import annotations

import math

import numpy as np


def window_mask(time, t_from: float | None = None, t_to: float | None = None) -> np.ndarray:
    """Boolean mask of the samples with ``t_from < t <= t_to`` (None: that side open)."""
    time = np.asarray(time, dtype=float)
    mask = np.ones(time.shape, dtype=bool)
    if t_from is not None:
        mask &= time > t_from
    if t_to is not None:
        mask &= time <= t_to
    return mask


def window_text(t_from: float | None, t_to: float | None) -> str:
    """The window as tables show it: ``all t``, ``t > 3 s``, ``3 < t <= 4 s``."""
    if t_from is None and t_to is None:
        return "all t"
    if t_to is None:
        return f"t > {t_from:g} s"
    if t_from is None:
        return f"t <= {t_to:g} s"
    return f"{t_from:g} < t <= {t_to:g} s"


def rms_of_norms(vectors) -> float:
    """sqrt(1/N sum_n ||v(n)||^2) over N vectors, one per row; NaN when there is none."""
    vectors = np.asarray(vectors, dtype=float)
    if vectors.shape[0] == 0:
        return math.nan
    return float(np.sqrt(np.mean(np.sum(vectors * vectors, axis=1))))


def rms_of_columns(columns) -> float:
    """:func:`rms_of_norms` of the vectors whose components are ``columns`` (one array per
    component, one entry per vector), without stacking them: the same number, bit for bit."""
    squares = None
    for column in columns:
        column = np.asarray(column, dtype=float)
        squares = column * column if squares is None else squares + column * column
    if squares is None or len(squares) == 0:
        return math.nan
    return float(np.sqrt(np.mean(squares)))


def windowed_rms(time, vectors, t_from: float | None, t_to: float | None) -> float:
    """:func:`rms_of_norms` of the rows of ``vectors`` (one per sample) inside the window."""
    return rms_of_norms(np.asarray(vectors, dtype=float)[window_mask(time, t_from, t_to)])
