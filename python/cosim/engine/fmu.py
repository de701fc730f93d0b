"""Opening an FMU file as a co-simulation component of its FMI version.

The component is :class:`~cosim.engine.fmu_base.FmuComponent` (what the versions share) with
the calls of :class:`~cosim.engine.fmu2.Fmu2Component` or
:class:`~cosim.engine.fmu3.Fmu3Component`; :mod:`cosim.engine.fmu_archive` checks and extracts
the file, :mod:`cosim.engine.settings` expands a scenario's settings to the FMU's scalars.
"""

from __future__ import annotations

from pathlib import Path

from .fmu2 import Fmu2Component
from .fmu3 import Fmu3Component
from .fmu_archive import model_description
from .fmu_base import FmuComponent

__all__ = ["FmuComponent", "Fmu2Component", "Fmu3Component", "open_fmu"]


def open_fmu(name: str, path: str | Path, period: int = 1) -> FmuComponent:
    """The component of a Co-Simulation FMU, FMI 2.0 or 3.0 as its modelDescription.xml says.

    Raises
    ------
    ValueError
        Not a Co-Simulation FMU of either version, or no binary for this platform.
    """
    md = model_description(path)
    if md.fmiVersion.startswith("3"):
        return Fmu3Component(name, path, period, md)
    return Fmu2Component(name, path, period, md)
