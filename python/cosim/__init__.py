"""AFTC co-simulation: plant, fault and drive FMUs, a co-simulation master, the AFTC-ISM
paper's controllers, and verification campaigns.

The public API of the engine, in three calls:

>>> import cosim
>>> outcome = cosim.run({"name": "ramp", "time": {"stop": 1.0, "step": 0.5},
...                      "components": {"r": {"source": "ramp"}}}, time__stop=1.5)
>>> outcome.status, outcome.to_arrow().column("r.y[1]").to_pylist()
('ok', [0.0, 0.5, 1.0, 1.5])

``cosim.run(scenario, **overrides)`` runs a scenario file (or a scenario document) with
overrides by path (``time__stop=5`` or ``**{"components.arm.parameters.m1": 0.6}``) and returns
its :class:`~cosim.engine.run.Outcome`, whose ``to_arrow()`` and ``to_pandas()`` give the
recorded table; ``cosim.read_results(DIR)`` reads a ``cosim run`` folder back, in either format.
"""

from __future__ import annotations

import json

__distribution__, __version__ = "aftc-cosim", "0.1.0"
"""The distribution's name and version, as pyproject.toml gives them."""

__all__ = ["run", "read_results"]


def run(scenario, **overrides):
    """Run a scenario and return its outcome.

    Parameters
    ----------
    scenario : str, Path or dict
        A scenario file (YAML or SSP), or a scenario document.
    **overrides
        Values by path, as ``cosim run --set PATH=VALUE`` takes them; ``__`` stands for a
        dot (``time__stop=5``, ``components__arm__parameters__m1=0.6``).

    Returns
    -------
    cosim.engine.run.Outcome
    """
    from .engine.run import run as run_scenario

    assignments = [f"{path.replace('__', '.')}={json.dumps(value)}" for path, value in overrides.items()]
    return run_scenario(scenario, assignments)


def read_results(folder):
    """A ``cosim run`` folder read back (:func:`cosim.engine.results.read_results`)."""
    from .engine.results import read_results as read

    return read(folder)
