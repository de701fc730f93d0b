"""An FMI 2.0 Co-Simulation FMU: the calls of :class:`~cosim.engine.fmu_base.FmuComponent`
that carry FMI 2.0 names and arguments."""

from __future__ import annotations

import ctypes
from pathlib import Path

import fmpy
from fmpy import calloc, free
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)

from .fmu_base import FmuComponent


class Fmu2Component(FmuComponent):
    """One instance of an FMI 2.0 Co-Simulation FMU."""

    fmi_version = 2
    calls = {"get": "fmi2GetReal", "set": "fmi2SetReal", "step": "fmi2DoStep",
             "instantiate": "fmi2Instantiate"}
    REAL = "Real"
    slave_class = FMU2Slave

    @staticmethod
    def platform() -> str:
        """The binaries/ folder of this platform (FMI 2.0: ``linux64``, ...)."""
        return fmpy.platform

    def _new_instance(self):
        self._callbacks = self._make_callbacks()
        return self.slave.fmi2Instantiate(
            self.name.encode(), 1, self.md.guid.encode(),
            Path(self.unzipdir, "resources").as_uri().encode(),
            ctypes.byref(self._callbacks), 0, 0)

    def _setup(self, t0: float) -> None:
        """fmi2SetupExperiment with the model's own DefaultExperiment tolerance, when it
        declares one (the exported FMUs)."""
        declared = self.md.defaultExperiment.tolerance if self.md.defaultExperiment else None
        tolerance = float(declared) if declared else 0.0
        self.check(self.slave.dll.fmi2SetupExperiment(self.comp, int(tolerance > 0), tolerance, t0, 0, 0.0),
                   "fmi2SetupExperiment", t0)

    def _initialization(self, t0: float) -> list[tuple[str, tuple]]:
        return [("fmi2EnterInitializationMode", ()), ("fmi2ExitInitializationMode", ())]

    def _make_callbacks(self) -> fmi2CallbackFunctions:
        """Callbacks whose logger keeps the FMU's messages in ``self.log``."""
        log = self.log

        def logger(env, instance, status, category, message):
            log.append(message.decode("utf-8", "replace"))

        callbacks = fmi2CallbackFunctions()
        callbacks.logger = fmi2CallbackLoggerTYPE(logger)
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        try:
            from fmpy.logging import addLoggerProxy
            addLoggerProxy(ctypes.byref(callbacks))
        except (ImportError, OSError, AttributeError):
            pass
        return callbacks

    def _set(self, variable, value) -> int:
        vr = (ctypes.c_uint * 1)(variable.valueReference)
        dll = self.slave.dll
        if variable.type == "Real":
            return dll.fmi2SetReal(self.comp, vr, 1, (ctypes.c_double * 1)(value))
        if variable.type in ("Integer", "Enumeration"):
            return dll.fmi2SetInteger(self.comp, vr, 1, (ctypes.c_int * 1)(value))
        if variable.type == "Boolean":
            return dll.fmi2SetBoolean(self.comp, vr, 1, (ctypes.c_int * 1)(int(value)))
        return dll.fmi2SetString(self.comp, vr, 1, (ctypes.c_char_p * 1)(value.encode()))
