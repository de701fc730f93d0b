"""The result of one run: the recorded samples, and the failure that ended it early, if any."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import RunError


@dataclass
class Recording:
    """What a run produced, complete or up to a failure.

    Attributes
    ----------
    time : ndarray
        Sample times, s.
    names : list of str
        Recorded variables, ``component.variable``.
    data : ndarray
        One row per sample, one column per name.
    error : RunError or None
        The failure that stopped the run, if any.
    wall_time : float
        Wall-clock seconds of the stepping loop.
    steps : int
        Base steps completed.
    """

    time: np.ndarray
    names: list[str]
    data: np.ndarray
    error: RunError | None = None
    wall_time: float = 0.0
    steps: int = 0

    @property
    def status(self) -> str:
        """``"ok"`` or ``"failed"``."""
        return "ok" if self.error is None else "failed"

    def column(self, name: str) -> np.ndarray:
        """The samples of one recorded variable."""
        try:
            return self.data[:, self.names.index(name)]
        except ValueError:
            raise KeyError(f"'{name}' is not recorded") from None
