"""An FMI 3.0 Co-Simulation FMU as a co-simulation component (step mode, scalar variables).

The master treats it as an FMI 2.0 FMU (:class:`~cosim.engine.fmu.FmuComponent`): the same
variable names, settings and failure reports; the kernel calls ``fmi3GetFloat64``,
``fmi3SetFloat64`` and ``fmi3DoStep`` instead of their FMI 2.0 counterparts (the op kinds of
kernel.c). :func:`cosim.engine.fmu.open_fmu` picks this class when modelDescription.xml says
``fmiVersion="3.0"``: nothing is declared in the scenario.

Not used: event mode, early return, intermediate update, clocks. Array variables (FMI 3.0
``<Dimension>``) are refused when the FMU is opened.
"""

from __future__ import annotations

import ctypes
from pathlib import Path

import fmpy
from fmpy.fmi3 import FMU3Slave, fmi3IntermediateUpdateCallback, fmi3LogMessageCallback

from .errors import RunError, ScenarioError
from .fmu import FMI_WARNING, STATUS, FmuComponent

INTEGERS = {"Int8": ctypes.c_int8, "UInt8": ctypes.c_uint8, "Int16": ctypes.c_int16,
            "UInt16": ctypes.c_uint16, "Int32": ctypes.c_int32, "UInt32": ctypes.c_uint32,
            "Int64": ctypes.c_int64, "UInt64": ctypes.c_uint64, "Enumeration": ctypes.c_int64}
"""ctypes of the FMI 3.0 integer types (an enumeration is set with fmi3SetInt64)."""


class Fmu3Component(FmuComponent):
    """One instance of an FMI 3.0 Co-Simulation FMU (see the module docstring)."""

    fmi_version = 3
    calls = {"get": "fmi3GetFloat64", "set": "fmi3SetFloat64", "step": "fmi3DoStep"}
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

    def instantiate(self, t0: float) -> None:
        """Extract, instantiate, apply parameters and start values, initialize at ``t0``.

        Raises
        ------
        ScenarioError
            The FMU refused a parameter or start value (its log message is quoted).
        RunError
            Instantiation failed.
        """
        self._load()
        dll = self.slave.dll
        self._logger = self._make_logger()
        self._no_update = fmi3IntermediateUpdateCallback()
        resources = (str(Path(self.unzipdir, "resources")) + "/").encode()
        self.comp = dll.fmi3InstantiateCoSimulation(
            self.name.encode(), self.md.guid.encode(), resources, False, False, False, False,
            None, 0, None, self._logger, self._no_update)
        if not self.comp:
            raise RunError(self.name, "fmi3InstantiateCoSimulation", t0,
                           self.last_log() or "returned NULL")
        self.slave.component = self.comp
        self._bind_raw_functions()
        for name, value in self.settings:
            self._apply(name, value)
        for call, arguments in (("fmi3EnterInitializationMode", (False, 0.0, t0, False, 0.0)),
                                ("fmi3ExitInitializationMode", ())):
            if getattr(dll, call)(self.comp, *arguments) > FMI_WARNING:
                raise ScenarioError(f"components.{self.name}",
                                    f"{call} refused the parameters or start values: "
                                    f"{self.last_log() or 'no message'}")

    def _bind_raw_functions(self) -> None:
        """fmi3GetFloat64, fmi3SetFloat64 and fmi3DoStep for the kernel (see the base class)."""
        dll = self.slave.dll
        raw = ctypes.CDLL(dll._name, handle=dll._handle)
        self.get_real = raw.fmi3GetFloat64
        self.set_real = raw.fmi3SetFloat64
        self.do_step = raw.fmi3DoStep
        for function in (self.get_real, self.set_real, self.do_step):
            function.restype = ctypes.c_int
        self.comp_arg = ctypes.c_void_p(self.comp)

    def _make_logger(self):
        """The logMessage callback: the FMU's messages kept in ``self.log``."""
        log = self.log

        def logger(environment, status, category, message):
            log.append(message.decode("utf-8", "replace"))

        return fmi3LogMessageCallback(logger)

    def _apply(self, name: str, value) -> None:
        """Set one parameter or start value; an FMU refusal is a scenario error."""
        variable = self.variables[name]
        vr = (ctypes.c_uint * 1)(variable.valueReference)
        dll, kind = self.slave.dll, variable.type
        if kind == "Float64":
            status = dll.fmi3SetFloat64(self.comp, vr, 1, (ctypes.c_double * 1)(value), 1)
        elif kind == "Float32":
            status = dll.fmi3SetFloat32(self.comp, vr, 1, (ctypes.c_float * 1)(value), 1)
        elif kind in INTEGERS:
            setter = "Int64" if kind == "Enumeration" else kind
            status = getattr(dll, f"fmi3Set{setter}")(self.comp, vr, 1,
                                                      (INTEGERS[kind] * 1)(value), 1)
        elif kind == "Boolean":
            status = dll.fmi3SetBoolean(self.comp, vr, 1, (ctypes.c_bool * 1)(value), 1)
        else:
            status = dll.fmi3SetString(self.comp, vr, 1, (ctypes.c_char_p * 1)(value.encode()), 1)
        if status > FMI_WARNING:
            reason = self.last_log() or f"fmi3Set{kind} returned {STATUS[status]}"
            raise ScenarioError(self.field_of.get(name, name), f"refused by the FMU: {reason}")
