"""A thin fmpy driver for the FMU tests: instantiate with a capturing logger, set and get by name.

The FMUs ``TwoLinkArm``, ``HarmonicDrive`` and ``ActuatorFault`` are driven through fmpy's
low-level ``FMU2Slave`` (Co-Simulation) and ``FMU2Model`` (Model Exchange) classes, so that every
FMI call of a test is explicit. The FMU's log messages are formatted by fmpy's native logger proxy
and kept in :attr:`FmuDriver.messages`.

Examples
--------
>>> with FmuDriver("ActuatorFault") as fmu:            # doctest: +SKIP
...     fmu.initialize({"tOnset[1]": 1.0})
...     fmu.set({"tauIn[1]": 2.0})
...     fmu.get(["tauOut[1]"])
[2.0]
"""

from __future__ import annotations

import atexit
import ctypes
import importlib.util
import shutil
import sys
import tempfile
from pathlib import Path
from typing import Callable, Mapping, Sequence

import numpy as np
from fmpy import extract, read_model_description
from fmpy import calloc, free
from fmpy.fmi1 import FMICallException  # fmpy.fmi2 raises the class defined in fmi1
from fmpy.fmi2 import (
    FMU2Model,
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2Real,
)
from fmpy.logging import addLoggerProxy

from conftest import ROOT, fmu_file

__all__ = ["FMICallException", "FmuDriver", "model_description", "model_table", "run_cs", "unzipped"]

_UNZIPPED: dict[str, Path] = {}
_WORK = Path(tempfile.mkdtemp(prefix="aftc-fmu-tests-"))
atexit.register(shutil.rmtree, _WORK, ignore_errors=True)


def unzipped(name: str) -> Path:
    """Folder holding the extracted ``<name>.fmu``, extracted once per test session."""
    if name not in _UNZIPPED:
        target = _WORK / name
        if target.exists():
            shutil.rmtree(target)
        _UNZIPPED[name] = Path(extract(str(fmu_file(name)), unzipdir=str(target)))
    return _UNZIPPED[name]


def model_table(name: str):
    """The table fmus/<name>/model.toml as fmus/generate.py reads it (generate.Model)."""
    spec = importlib.util.spec_from_file_location("fmus_generate", ROOT / "fmus" / "generate.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules.setdefault("fmus_generate", module)
    spec.loader.exec_module(module)
    return module.load(ROOT / "fmus" / name)


def model_description(name: str):
    """The parsed ``modelDescription.xml`` of ``<name>.fmu``."""
    return read_model_description(str(fmu_file(name)))


class FmuDriver:
    """One instance of an FMU, Co-Simulation (``kind="CS"``) or Model Exchange (``kind="ME"``).

    Parameters
    ----------
    name : str
        Model name: ``TwoLinkArm``, ``HarmonicDrive`` or ``ActuatorFault``.
    kind : {"CS", "ME"}
        FMI interface type to instantiate.
    instance_name : str, optional
        Instance name passed to ``fmi2Instantiate`` (the FMU prefixes its messages with it).
    instantiate : bool
        Call ``fmi2Instantiate`` right away.

    Attributes
    ----------
    messages : list of (int, str, str)
        Every log message received: (status, category, message).
    variables : dict of str to fmpy ScalarVariable
        The model description's variables by name.
    """

    def __init__(self, name: str, kind: str = "CS", instance_name: str | None = None,
                 instantiate: bool = True):
        self.name = name
        self.kind = kind
        self.md = model_description(name)
        self.variables = {v.name: v for v in self.md.modelVariables}
        self.messages: list[tuple[int, str, str]] = []
        interface = self.md.coSimulation if kind == "CS" else self.md.modelExchange
        if interface is None:
            raise ValueError(f"{name}.fmu has no {kind} interface")
        cls = FMU2Slave if kind == "CS" else FMU2Model
        self.fmu = cls(guid=self.md.guid, unzipDirectory=str(unzipped(name)),
                       modelIdentifier=interface.modelIdentifier,
                       instanceName=instance_name or f"{name}_{kind}")
        self._callbacks = self._make_callbacks()
        self._instantiated = False
        self.time = 0.0
        if instantiate:
            self.instantiate()

    # -- life cycle ---------------------------------------------------------------------------

    def _make_callbacks(self) -> fmi2CallbackFunctions:
        """Callbacks whose logger appends to :attr:`messages` (formatted by fmpy's proxy)."""

        def log(_env, _instance, status, category, message):
            self.messages.append((int(status), (category or b"").decode("utf-8", "replace"),
                                  (message or b"").decode("utf-8", "replace")))

        callbacks = fmi2CallbackFunctions()
        callbacks.logger = fmi2CallbackLoggerTYPE(log)
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(ctypes.byref(callbacks))
        return callbacks

    def instantiate(self, logging_on: bool = False) -> None:
        """``fmi2Instantiate`` with the capturing logger."""
        self.fmu.instantiate(callbacks=self._callbacks, loggingOn=logging_on)
        self._instantiated = True

    def initialize(self, values: Mapping[str, float | bool] | None = None,
                   start_time: float = 0.0, tolerance: float | None = None) -> None:
        """Set up the experiment, set ``values`` (parameters, start values, inputs), initialize."""
        self.fmu.setupExperiment(tolerance=tolerance, startTime=start_time)
        if values:
            self.set(values)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.time = start_time

    def free(self) -> None:
        """``fmi2FreeInstance`` (once) and unload the library."""
        if self._instantiated:
            self._instantiated = False
            self.fmu.freeInstance()

    def __enter__(self) -> "FmuDriver":
        return self

    def __exit__(self, *exc) -> None:
        self.free()

    # -- values by name -----------------------------------------------------------------------

    def vr(self, name: str) -> int:
        """Value reference of variable ``name``."""
        return self.variables[name].valueReference

    def set(self, values: Mapping[str, float | bool]) -> None:
        """Set Real and Boolean variables by name (one FMI call per type)."""
        reals = [(self.vr(n), float(v)) for n, v in values.items()
                 if self.variables[n].type == "Real"]
        bools = [(self.vr(n), int(bool(v))) for n, v in values.items()
                 if self.variables[n].type == "Boolean"]
        if reals:
            self.fmu.setReal([r for r, _ in reals], [v for _, v in reals])
        if bools:
            self.fmu.setBoolean([r for r, _ in bools], [v for _, v in bools])

    def get(self, names: Sequence[str]) -> list[float]:
        """Real variables by name, in the order of ``names``."""
        return self.fmu.getReal([self.vr(n) for n in names])

    def get_bool(self, names: Sequence[str]) -> list[bool]:
        """Boolean variables by name."""
        return [bool(v) for v in self.fmu.getBoolean([self.vr(n) for n in names])]

    def step(self, h: float) -> None:
        """``fmi2DoStep(time, h)`` and advance :attr:`time` (Co-Simulation)."""
        self.fmu.doStep(currentCommunicationPoint=self.time, communicationStepSize=h)
        self.time += h

    def text(self) -> str:
        """All log messages joined by newlines (for assertions and failure output)."""
        return "\n".join(m for _, _, m in self.messages)

    # -- Model Exchange -----------------------------------------------------------------------

    def derivatives(self, t: float, x: Sequence[float]) -> list[float]:
        """Set time and continuous states, return ``fmi2GetDerivatives`` (Model Exchange)."""
        n = len(x)
        self.fmu.setTime(t)
        self.fmu.setContinuousStates((fmi2Real * n)(*x), n)
        dx = (fmi2Real * n)()
        self.fmu.getDerivatives(dx, n)
        return list(dx)

    def continuous_states(self, n: int) -> list[float]:
        """``fmi2GetContinuousStates`` (Model Exchange)."""
        x = (fmi2Real * n)()
        self.fmu.getContinuousStates(x, n)
        return list(x)


def run_cs(fmu: FmuDriver, t_end: float, h: float, outputs: Sequence[str],
           inputs: Callable[[float, list[float]], Mapping[str, float]] | None = None) -> np.ndarray:
    """Step an initialized Co-Simulation instance from its time to ``t_end`` with step ``h``.

    At every communication point ``t_k = t0 + k h`` the inputs ``inputs(t_k, y_k)`` are set
    (``y_k`` the outputs read at ``t_k``), held over the step, and the outputs are read after
    each ``doStep``. Communication points are computed as ``t0 + k h``, not accumulated.

    Returns
    -------
    ndarray, shape (n_steps + 1, 1 + len(outputs))
        Time and outputs at every communication point, ``t0`` included (after the inputs of
        ``t0`` were set).
    """
    t0 = fmu.time
    n_steps = int(round((t_end - t0) / h))
    rows = np.empty((n_steps + 1, 1 + len(outputs)))
    vrs = [fmu.vr(n) for n in outputs]
    y = fmu.fmu.getReal(vrs)
    for k in range(n_steps + 1):
        t = t0 + k * h
        if inputs is not None:
            fmu.set(inputs(t, y))
            y = fmu.fmu.getReal(vrs)
        rows[k, 0] = t
        rows[k, 1:] = y
        if k == n_steps:
            break
        fmu.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        fmu.time = t0 + (k + 1) * h
        y = fmu.fmu.getReal(vrs)
    return rows
