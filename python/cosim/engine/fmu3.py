"""An FMI 3.0 Co-Simulation FMU (step mode, scalar variables): the calls of
:class:`~cosim.engine.fmu_base.FmuComponent` that carry FMI 3.0 names and arguments.

The master treats it as an FMI 2.0 FMU: the same variable names, settings and failure
reports; the kernel calls ``fmi3GetFloat64``, ``fmi3SetFloat64`` and ``fmi3DoStep`` instead of
their FMI 2.0 counterparts (the op kinds of kernel.c). :func:`cosim.engine.fmu.open_fmu`
picks this class when modelDescription.xml says ``fmiVersion="3.0"``: nothing is declared in
the scenario.

Not used: event mode, early return, intermediate update, clocks. Array variables (FMI 3.0
``<Dimension>``) are refused when the FMU is opened.
"""

from __future__ import annotations

import ctypes
from pathlib import Path

import fmpy
from fmpy.fmi3 import FMU3Slave, fmi3IntermediateUpdateCallback, fmi3LogMessageCallback

from .fmu_base import FmuComponent

INTEGERS = {"Int8": ctypes.c_int8, "UInt8": ctypes.c_uint8, "Int16": ctypes.c_int16,
            "UInt16": ctypes.c_uint16, "Int32": ctypes.c_int32, "UInt32": ctypes.c_uint32,
            "Int64": ctypes.c_int64, "UInt64": ctypes.c_uint64, "Enumeration": ctypes.c_int64}
"""ctypes of the FMI 3.0 integer types (an enumeration is set with fmi3SetInt64)."""


class Fmu3Component(FmuComponent):
    """One instance of an FMI 3.0 Co-Simulation FMU (see the module docstring)."""

    fmi_version = 3
    calls = {"get": "fmi3GetFloat64", "set": "fmi3SetFloat64", "step": "fmi3DoStep",
             "instantiate": "fmi3InstantiateCoSimulation"}
    REAL = "Float64"
    slave_class = FMU3Slave

    def __init__(self, name: str, path: str | Path, period: int = 1, md=None):
        super().__init__(name, path, period, md)
        arrays = [v.name for v in self.md.modelVariables if getattr(v, "dimensions", None)]
        if arrays:
            raise ValueError(f"has array variables ({', '.join(arrays[:3])}): the master takes "
                             "FMI 3.0 scalars only")

    @staticmethod
    def platform() -> str:
        """The binaries/ folder of this platform (FMI 3.0: ``x86_64-linux``, ...)."""
        return fmpy.platform_tuple

    def _new_instance(self):
        self._logger = self._make_logger()
        self._no_update = fmi3IntermediateUpdateCallback()
        resources = (str(Path(self.unzipdir, "resources")) + "/").encode()
        return self.slave.dll.fmi3InstantiateCoSimulation(
            self.name.encode(), self.md.guid.encode(), resources, False, False, False, False,
            None, 0, None, self._logger, self._no_update)

    def _initialization(self, t0: float) -> list[tuple[str, tuple]]:
        return [("fmi3EnterInitializationMode", (False, 0.0, t0, False, 0.0)),
                ("fmi3ExitInitializationMode", ())]

    def _make_logger(self):
        """The logMessage callback: the FMU's messages kept in ``self.log``."""
        log = self.log

        def logger(environment, status, category, message):
            log.append(message.decode("utf-8", "replace"))

        return fmi3LogMessageCallback(logger)

    def _set(self, variable, value) -> int:
        vr = (ctypes.c_uint * 1)(variable.valueReference)
        dll, kind = self.slave.dll, variable.type
        if kind == "Float64":
            return dll.fmi3SetFloat64(self.comp, vr, 1, (ctypes.c_double * 1)(value), 1)
        if kind == "Float32":
            return dll.fmi3SetFloat32(self.comp, vr, 1, (ctypes.c_float * 1)(value), 1)
        if kind in INTEGERS:
            setter = "Int64" if kind == "Enumeration" else kind
            return getattr(dll, f"fmi3Set{setter}")(self.comp, vr, 1, (INTEGERS[kind] * 1)(value), 1)
        if kind == "Boolean":
            return dll.fmi3SetBoolean(self.comp, vr, 1, (ctypes.c_bool * 1)(value), 1)
        return dll.fmi3SetString(self.comp, vr, 1, (ctypes.c_char_p * 1)(value.encode()), 1)
