"""Instants of a run worth marking on its plots (``marks`` of ``summary.json``).

The fault onset is read off the recording, not the scenario: the first sample at which a
recorded effectiveness ``gamma[i]`` of the fault model (58) leaves its value at the start.
"""

from __future__ import annotations

import re

import numpy as np

EFFECTIVENESS = re.compile(r"\.gamma\[\d+\]$")
"""Recorded names of the fault's effectiveness (58), ``fault.gamma[1]``."""


def fault_onset(recording) -> float | None:
    """The first sample time at which a recorded effectiveness differs from its start value,
    or None (nothing recorded, or no fault within the run)."""
    onsets = []
    for i, name in enumerate(recording.names):
        column = recording.data[:, i]
        if EFFECTIVENESS.search(name) and len(column):
            changed = np.flatnonzero(column != column[0])
            if changed.size:
                onsets.append(float(recording.time[changed[0]]))
    return min(onsets) if onsets else None


def marks(recording) -> dict:
    """``{"marks": [{"label": "fault onset", "time": t}]}`` when the recording shows the
    fault, else {}. A list of instants, not a mapping of names to numbers: marks are not a
    run's figures (:func:`cosim.verify.requirements.figures`)."""
    onset = fault_onset(recording)
    return {} if onset is None else {"marks": [{"label": "fault onset", "time": onset}]}
