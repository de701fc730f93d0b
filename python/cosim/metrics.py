"""Performance indexes (66)-(67) of the AFTC-ISM paper.

Over the N samples with t in the window (the paper: t > 3 s),

    Ep = sqrt(1/N sum ||e(n)||^2),   Ev = sqrt(1/N sum ||edot(n)||^2),
    Es = sqrt(1/N sum ||S(n)||^2),   Etau = sqrt(1/N sum ||tau(n)||^2)      (66)-(67)

Examples
--------
>>> import numpy as np
>>> t = np.array([0.0, 4.0, 5.0])
>>> rms_norm(t, np.array([[9.0, 9.0], [3.0, 4.0], [0.0, 5.0]]), (3.0, 5.0))
5.0
"""

from __future__ import annotations

import math

import numpy as np

INDEX_OF = {"e": "Ep", "edot": "Ev", "S": "Es", "tau": "Etau"}
"""Which index (66)-(67) each named signal gives."""


def window_mask(time: np.ndarray, window: tuple[float, float]) -> np.ndarray:
    """Samples with ``window[0] < t <= window[1]``."""
    return (time > window[0]) & (time <= window[1])


def rms_norm(time: np.ndarray, vectors: np.ndarray, window: tuple[float, float]) -> float:
    """sqrt(1/N sum_n ||v(n)||^2) over the N samples in ``window``  (66)-(67).

    Parameters
    ----------
    time : ndarray, shape (n,)
        Sample times, s.
    vectors : ndarray, shape (n, d)
        One vector per sample.
    window : (float, float)
        (from, to), s.

    Returns
    -------
    float
        NaN when the window holds no sample.
    """
    mask = window_mask(np.asarray(time), window)
    if not mask.any():
        return math.nan
    selected = np.asarray(vectors, dtype=float)[mask]
    return float(np.sqrt(np.mean(np.sum(selected * selected, axis=1))))


def compute(result, signals: dict[str, list[str]], window: tuple[float, float]) -> dict[str, float]:
    """The indexes for the signals a scenario names.

    Parameters
    ----------
    result : cosim.master.Result
        The recorded samples.
    signals : dict
        ``{"e": ["controller.e[1]", "controller.e[2]"], "tau": [...], ...}``.
    window : (float, float)
        (from, to), s.

    Returns
    -------
    dict
        ``{"Ep": ..., "Ev": ..., "Es": ..., "Etau": ...}`` for the signals given.
    """
    indexes = {}
    for key, names in signals.items():
        columns = np.column_stack([result.column(name) for name in names])
        indexes[INDEX_OF[key]] = rms_norm(result.time, columns, window)
    return indexes
