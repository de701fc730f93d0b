"""Drive FMI 2.0 and FMI 3.0 FMUs by scalar name, so that exported and hand-written FMUs run the
same cases: ``Instance(path, kind)`` with ``set``/``get`` by scalar names (``q[1]``; an FMI 3.0
array variable ``q`` is addressed element by element), ``initialize``, ``do_step`` and the Model
Exchange calls.

The exported FMUs are built by ``make exported`` into ``fmus/dist/exported/<Model>.fmu`` (FMI
2.0) and ``fmus/dist/exported/fmi3/<Model>.fmu`` (FMI 3.0).
"""

from __future__ import annotations

import atexit
import ctypes
import shutil
import tempfile
from pathlib import Path
from typing import Callable, Mapping, Sequence

import numpy as np
import pytest
from cosim.engine.settings import start_parameter
from fmpy import extract, read_model_description

from conftest import DIST

EXPORTED_DIST = DIST / "exported"
FMI_VERSIONS = ("fmi2", "fmi3")
_WORK = Path(tempfile.mkdtemp(prefix="aftc-exported-tests-"))
atexit.register(shutil.rmtree, _WORK, ignore_errors=True)
_UNZIPPED: dict[Path, Path] = {}


def exported_file(name: str, fmi: str) -> Path:
    """Path of an exported FMU (``make exported`` builds it)."""
    path = EXPORTED_DIST / (f"{name}.fmu" if fmi == "fmi2" else f"fmi3/{name}.fmu")
    if not path.exists():
        pytest.fail(f"{path} is missing: run `make exported`")
    return path


def unzipped(path: Path) -> Path:
    if path not in _UNZIPPED:
        _UNZIPPED[path] = Path(extract(str(path), unzipdir=str(_WORK / f"{len(_UNZIPPED)}")))
    return _UNZIPPED[path]


def scalar_names(md) -> dict[str, tuple[object, int, int]]:
    """Scalar name -> (variable, element index, element count) of a model description."""
    names = {}
    for v in md.modelVariables:
        shape = [int(d.start) for d in getattr(v, "dimensions", []) or []]
        if not shape:
            names[v.name] = (v, 0, 1)
            continue
        count = int(np.prod(shape))
        for k in range(count):
            index = np.unravel_index(k, shape)
            names[f"{v.name}[{','.join(str(i + 1) for i in index)}]"] = (v, k, count)
    return names


class Instance:
    """One instantiated FMU (FMI 2.0 or 3.0), Co-Simulation (``CS``) or Model Exchange (``ME``)."""

    def __init__(self, path: Path, kind: str = "CS"):
        self.md = read_model_description(str(path))
        self.fmi3 = self.md.fmiVersion.startswith("3")
        self.kind = kind
        self.scalars = scalar_names(self.md)
        self.messages: list[str] = []
        self.time = 0.0
        interface = self.md.coSimulation if kind == "CS" else self.md.modelExchange
        directory = str(unzipped(path))
        if self.fmi3:
            from fmpy.fmi3 import FMU3Model, FMU3Slave
            cls = FMU3Slave if kind == "CS" else FMU3Model
        else:
            from fmpy.fmi2 import FMU2Model, FMU2Slave
            cls = FMU2Slave if kind == "CS" else FMU2Model
        self.fmu = cls(guid=self.md.guid, unzipDirectory=directory,
                       modelIdentifier=interface.modelIdentifier, instanceName="exported")
        # FMI 3.0 arrays are set whole: the values last set, from the start values on.
        self.arrays: dict[int, list[float]] = {}
        if self.fmi3:
            self.fmu.instantiate(logMessage=self._log3)
        else:
            self.fmu.instantiate(callbacks=self._callbacks2())

    def _log3(self, _env, _status, _category, message) -> None:
        self.messages.append((message or b"").decode("utf-8", "replace"))

    def _callbacks2(self):
        """FMI 2.0 callbacks whose logger (formatted by fmpy's proxy) keeps the messages."""
        from fmpy import calloc, free
        from fmpy.fmi2 import (fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                               fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
        from fmpy.logging import addLoggerProxy

        def log(_env, _instance, _status, _category, message):
            self.messages.append((message or b"").decode("utf-8", "replace"))

        callbacks = fmi2CallbackFunctions()
        callbacks.logger = fmi2CallbackLoggerTYPE(log)
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(ctypes.byref(callbacks))
        self._keep = callbacks
        return callbacks

    # -- values -----------------------------------------------------------------------------

    def _array(self, variable, count: int) -> list[float]:
        vr = variable.valueReference
        if vr not in self.arrays:
            start = str(variable.start or "").split()
            kind = variable.type
            convert = (lambda s: s.lower() in ("true", "1")) if kind == "Boolean" else float
            self.arrays[vr] = [convert(s) for s in start] if len(start) == count else [0] * count
        return self.arrays[vr]

    def set(self, values: Mapping[str, float | bool]) -> None:
        """Set Real/Float64 and Boolean scalars by name; a start value of the calculated state
        q goes to the parameter q0 (as the master does: cosim.engine.settings.start_parameter)."""
        variables = {name: entry[0] for name, entry in self.scalars.items()}
        values = {start_parameter(n, variables): v for n, v in values.items()}
        if not self.fmi3:
            self._set2(values)
            return
        touched = {}
        for name, value in values.items():
            variable, k, count = self.scalars[name]
            array = self._array(variable, count)
            array[k] = bool(value) if variable.type == "Boolean" else float(value)
            touched[variable.valueReference] = variable
        for vr, variable in touched.items():
            if variable.type == "Boolean":
                self.fmu.setBoolean([vr], [bool(x) for x in self.arrays[vr]])
            else:
                self.fmu.setFloat64([vr], self.arrays[vr])

    def _set2(self, values: Mapping[str, float | bool]) -> None:
        reals = [(self.scalars[n][0].valueReference, float(v)) for n, v in values.items()
                 if self.scalars[n][0].type == "Real"]
        bools = [(self.scalars[n][0].valueReference, bool(v)) for n, v in values.items()
                 if self.scalars[n][0].type == "Boolean"]
        if reals:
            self.fmu.setReal([r for r, _ in reals], [v for _, v in reals])
        if bools:
            self.fmu.setBoolean([r for r, _ in bools], [v for _, v in bools])

    def get(self, names: Sequence[str]) -> list[float]:
        """Real/Float64 scalars by name."""
        if not self.fmi3:
            return self.fmu.getReal([self.scalars[n][0].valueReference for n in names])
        cache: dict[int, list[float]] = {}
        out = []
        for name in names:
            variable, k, count = self.scalars[name]
            vr = variable.valueReference
            if vr not in cache:
                cache[vr] = self.fmu.getFloat64([vr], nValues=count)
            out.append(cache[vr][k])
        return out

    # -- life cycle -------------------------------------------------------------------------

    def initialize(self, values: Mapping[str, float | bool] | None = None,
                   tolerance: float | None = None, start_time: float = 0.0) -> None:
        """Set ``values`` (parameters, start values, inputs) and initialize at ``start_time``."""
        if not self.fmi3:
            self.fmu.setupExperiment(tolerance=tolerance, startTime=start_time)
        if values:
            self.set(values)
        if self.fmi3:
            self.fmu.enterInitializationMode(tolerance=tolerance, startTime=start_time)
        else:
            self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        if self.kind == "ME":
            if self.fmi3:
                self.fmu.updateDiscreteStates()
            else:
                self.fmu.newDiscreteStates()
            self.fmu.enterContinuousTimeMode()
        self.time = start_time

    def do_step(self, t: float, h: float) -> None:
        self.fmu.doStep(t, h)

    def free(self) -> None:
        """Terminate (when the instance allows it) and free."""
        try:
            self.fmu.terminate()
        except Exception:  # an instance in the error state refuses fmi*Terminate
            pass
        self.fmu.freeInstance()

    def __enter__(self) -> "Instance":
        return self

    def __exit__(self, *exc) -> None:
        self.free()

    # -- Model Exchange ---------------------------------------------------------------------

    def state_names(self) -> list[str]:
        """Scalar names of the continuous states, in the order of the state vector."""
        names = []
        for unknown in self.md.derivatives:
            state = unknown.variable.derivative
            names.extend(n for n, (v, _, _) in self.scalars.items() if v is state)
        return names

    def derivatives(self, t: float, x: Sequence[float]) -> list[float]:
        """Set time and continuous states, return the state derivatives."""
        n = len(x)
        self.fmu.setTime(t)
        self.fmu.setContinuousStates((ctypes.c_double * n)(*x), n)
        dx = (ctypes.c_double * n)()
        if self.fmi3:
            self.fmu.getContinuousStateDerivatives(dx, n)
        else:
            self.fmu.getDerivatives(dx, n)
        return list(dx)


def run_cs(fmu: Instance, t_end: float, h: float, outputs: Sequence[str],
           inputs: Callable[[float, list[float]], Mapping[str, float]] | None = None,
           after_step: list | None = None) -> np.ndarray:
    """As ``fmu_helpers.run_cs``: inputs set at t_k from the outputs y_k, outputs after each step.

    Returns rows (t, outputs...) at every communication point t_k = k h, t_0 included, read
    after the inputs of t_k were set. ``after_step``, if given, receives the rows read before
    the inputs are set: at t_0 after initialization, then right after each step.
    """
    n_steps = int(round(t_end / h))
    rows = np.empty((n_steps + 1, 1 + len(outputs)))
    y = fmu.get(outputs)
    for k in range(n_steps + 1):
        t = k * h
        if after_step is not None:
            after_step.append([t, *y])
        if inputs is not None:
            fmu.set(inputs(t, y))
            y = fmu.get(outputs)
        rows[k, 0] = t
        rows[k, 1:] = y
        if k == n_steps:
            break
        fmu.do_step(t, h)
        y = fmu.get(outputs)
    return rows
