"""An FMI 2.0 Co-Simulation FMU as a co-simulation component, over fmpy's low-level API.

Everything the per-step path needs is resolved once here: value references, ctypes buffers,
and the FMU's own ``fmi2GetReal``, ``fmi2SetReal`` and ``fmi2DoStep`` function pointers from
the loaded library (fmpy's ``FMU2Slave.getReal`` and friends build new ctypes arrays at every
call; see ``docs/fmi-tools.md``). The master calls those pointers directly and checks
the returned status itself. The FMU's log messages are captured so that an error reported by
the FMU (for instance a parameter out of its domain) reaches the user.
"""

from __future__ import annotations

import atexit
import ctypes
import functools
import hashlib
import math
import os
import re
import shutil
import sys
import tempfile
import threading
import zipfile
from collections import deque
from pathlib import Path

import fmpy
from fmpy import extract, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy import calloc, free

from .errors import RunError, ScenarioError

STATUS = ("ok", "warning", "discard", "error", "fatal", "pending")
"""Names of the fmi2Status values."""

FMI_WARNING = 1


class Library:
    """One FMU file's extraction and loaded binary, shared by its instances in this process
    (a campaign's worker runs the same FMUs hundreds of times). FMI lets one loaded binary
    have several instances unless the FMU says ``canBeInstantiatedOnlyOncePerProcess``; such
    an FMU gets a library of its own per instance. The shared ones are removed at exit."""

    _shared: dict[tuple, "Library"] = {}
    _lock = threading.Lock()

    def __init__(self, component):
        self.unzipdir = tempfile.mkdtemp(prefix=f"cosim-fmu-{component.path.stem}-")
        try:
            extract(str(component.path), unzipdir=self.unzipdir)
            self.slave = component.slave_class(
                guid=component.md.guid, unzipDirectory=self.unzipdir,
                modelIdentifier=component.md.coSimulation.modelIdentifier,
                instanceName=component.name)
        except BaseException:
            self.remove()
            raise

    @classmethod
    def of(cls, component) -> "Library":
        """The shared library of a component's FMU file (loaded now if it is not yet), or a new
        one of its own when the FMU may be instantiated only once per process."""
        if component.md.coSimulation.canBeInstantiatedOnlyOncePerProcess:
            return cls(component)
        stat = os.stat(component.path)
        key = (str(component.path.resolve()), stat.st_mtime_ns, stat.st_size, component.fmi_version)
        with cls._lock:
            if key not in cls._shared:
                if not cls._shared:
                    atexit.register(cls.remove_shared)
                cls._shared[key] = cls(component)
            return cls._shared[key]

    @property
    def shared(self) -> bool:
        return any(library is self for library in self._shared.values())

    def remove(self) -> None:
        """Remove the extracted files (the binary stays loaded until the process ends)."""
        shutil.rmtree(self.unzipdir, ignore_errors=True)

    @classmethod
    def remove_shared(cls) -> None:
        with cls._lock:
            for library in cls._shared.values():
                library.remove()
            cls._shared.clear()


def sha256_of(path: str | Path) -> str:
    """Hex sha256 of a file."""
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for block in iter(lambda: handle.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def expand_array(name: str, value, known) -> list[tuple[str, object]]:
    """Split ``q: [1.0, 2.0]`` into ``[("q[1]", 1.0), ("q[2]", 2.0)]`` when ``q[i]`` exist.

    Parameters
    ----------
    name : str
        A scalar name or an array name without index.
    value : object
        A scalar, or a list with one entry per element of the array.
    known : container of str
        The scalar names that exist.

    Raises
    ------
    KeyError
        ``name`` is neither a scalar nor an array in ``known``.
    ValueError
        The list has the wrong length, or a scalar got a list.
    """
    if name in known:
        if isinstance(value, list):
            raise ValueError("is a scalar, got a list")
        return [(name, value)]
    elements = array_elements(name, known)
    if not elements:
        raise KeyError(name)
    if not isinstance(value, list):
        return [(element, value) for element in elements]
    if len(value) != len(elements):
        raise ValueError(f"has {len(elements)} elements, got a list of {len(value)}")
    return list(zip(elements, value))


def start_parameter(scalar: str, variables) -> str:
    """Where a start value of ``scalar`` goes: ``scalar`` itself, or, when the FMU calculates
    it at initialization and has a parameter of its name with ``0`` appended, that parameter
    (``q[1]`` -> ``q0[1]``: Modelica's ``q(start = q0, fixed = true)``, which exporters write
    as a calculated ``q`` and a parameter ``q0``)."""
    variable = variables.get(scalar)
    if variable is None or variable.initial != "calculated" or variable.causality == "parameter":
        return scalar
    alias = re.sub(r"^([^\[]+)", r"\g<1>0", scalar)
    target = variables.get(alias)
    return alias if target is not None and target.causality == "parameter" else scalar


def expand_setting(name: str, value, known) -> list[tuple[str, object]]:
    """:func:`expand_array`, and a mapping as a record: ``nominal: {m1: 4.8}`` gives
    ``[("nominal.m1", 4.8)]``.

    Raises
    ------
    KeyError
        A name (the record member's, for a mapping) that is neither a scalar nor an array.
    ValueError
        As :func:`expand_array`.
    """
    if isinstance(value, dict):
        return [pair for key, item in value.items()
                for pair in expand_setting(f"{name}.{key}", item, known)]
    return expand_array(name, value, known)


def array_elements(name: str, known) -> list[str]:
    """The scalar names ``name[1]``, ``name[2]``, ... present in ``known``, in index order."""
    elements = []
    while f"{name}[{len(elements) + 1}]" in known:
        elements.append(f"{name}[{len(elements) + 1}]")
    return elements


class FmuComponent:
    """One instance of an FMI 2.0 Co-Simulation FMU.

    Parameters
    ----------
    name : str
        Instance name in the scenario.
    path : str or Path
        The ``.fmu`` file.
    period : int
        Sampling period as a multiple of the master's base step.

    Attributes
    ----------
    inputs, outputs : tuple of str
        Scalar Real inputs and outputs, in model-description order.
    depends : dict of str to frozenset of str
        For each output, the inputs it depends on (ModelStructure; no ``dependencies``
        attribute means all inputs).
    units : dict of str to str
        Declared unit of each variable that has one.
    """

    kind = "fmu"
    fmi_version = 2
    calls = {"get": "fmi2GetReal", "set": "fmi2SetReal", "step": "fmi2DoStep"}
    """The names of the per-step calls, as failures name them."""
    REAL = "Real"
    """The type of the variables the master connects and records."""
    slave_class = FMU2Slave
    """fmpy's class that loads the binary."""

    def __init__(self, name: str, path: str | Path, period: int = 1, md=None):
        self.name = name
        self.path = Path(path)
        self.period = period
        self.md = model_description(self.path) if md is None else md
        if not self.md.fmiVersion.startswith(str(self.fmi_version)) or self.md.coSimulation is None:
            raise ValueError(f"is not an FMI {self.fmi_version}.0 Co-Simulation FMU")
        self._check_binary()
        self.variables = {v.name: v for v in self.md.modelVariables}
        reals = [v for v in self.md.modelVariables if v.type == self.REAL]
        self.inputs = tuple(v.name for v in reals if v.causality == "input")
        self.outputs = tuple(v.name for v in reals if v.causality == "output")
        self.units = {n: u for n, u in ((v.name, _unit(v)) for v in self.md.modelVariables) if u}
        self.depends = self._dependencies()
        self.direct_feedthrough = any(self.depends.values())
        self.settings: list[tuple[str, object]] = []
        self.field_of: dict[str, str] = {}
        self.log: deque[str] = deque(maxlen=20)
        self.slave = None
        self.comp = None
        self.library = None
        self.unzipdir = None

    def _check_binary(self) -> None:
        """The FMU must carry a binary for this platform (its sources are not built here), and
        every entry must extract inside its folder (checked once per file version)."""
        binary = (f"binaries/{self.platform()}/{self.md.coSimulation.modelIdentifier}"
                  f"{fmpy.sharedLibraryExtension}")
        stat = os.stat(self.path)
        problem = _archive_problem(str(self.path.resolve()), stat.st_mtime_ns, stat.st_size, binary)
        if problem:
            raise ValueError(problem)

    @staticmethod
    def platform() -> str:
        """The binaries/ folder of this platform (FMI 2.0: ``linux64``, ...)."""
        return fmpy.platform

    def _dependencies(self) -> dict[str, frozenset[str]]:
        """Output -> inputs it depends on, from ModelStructure."""
        inputs = frozenset(self.inputs)
        depends = {name: inputs for name in self.outputs}
        for unknown in self.md.outputs:
            if unknown.variable.name in depends and unknown.dependencies is not None:
                depends[unknown.variable.name] = frozenset(
                    v.name for v in unknown.dependencies if v.name in inputs)
        return depends

    @property
    def sha256(self) -> str:
        """sha256 of the FMU file."""
        return sha256_of(self.path)

    def vr(self, name: str) -> int:
        """Value reference of a variable."""
        return self.variables[name].valueReference

    def add_setting(self, field: str, name: str, value, kind: str) -> None:
        """Queue a parameter or start value, checked against the model description.

        Parameters
        ----------
        field : str
            Scenario field path of the mapping (``components.arm.parameters``).
        name : str
            Variable name, or array name with a list value.
        value : object
            YAML value: a number, a bool, a list for an array, or a mapping for a record
            (``nominal: {m1: 4.8}`` sets ``nominal.m1``).
        kind : str
            ``"parameters"`` (causality parameter) or ``"start"`` (any other variable).

        Raises
        ------
        ScenarioError
            Unknown variable, wrong kind, or a value of the wrong type.
        """
        where = f"{field}.{name}"
        try:
            pairs = expand_setting(name, value, self.variables)
        except KeyError as err:
            raise ScenarioError(where, f"{self.path.name} has no variable '{err.args[0]}'") from None
        except ValueError as err:
            raise ScenarioError(where, f"'{name}' {err}") from None
        for scalar, item in pairs:
            if kind == "start" and start_parameter(scalar, self.variables) != scalar:
                scalar = start_parameter(scalar, self.variables)
                kind_of_scalar = "parameters"
            else:
                kind_of_scalar = kind
            if scalar in self.field_of:
                raise ScenarioError(where, f"'{scalar}' is already set by {self.field_of[scalar]}: "
                                           "give each variable once")
            variable = self.variables[scalar]
            is_parameter = variable.causality == "parameter"
            if kind_of_scalar == "parameters" and not is_parameter:
                raise ScenarioError(where, f"'{scalar}' is not a parameter (use start:)")
            if kind_of_scalar == "start" and (is_parameter or variable.variability == "constant"):
                raise ScenarioError(where, f"'{scalar}' is a {variable.causality or 'constant'}, "
                                           "not a start value (use parameters:)")
            self.settings.append((scalar, _check_value(where, variable, item)))
            self.field_of[scalar] = where

    def instantiate(self, t0: float) -> None:
        """Extract, instantiate, apply parameters and start values, initialize at ``t0``.

        Raises
        ------
        ScenarioError
            The FMU refused a parameter or start value (its log message is quoted).
        RunError
            Any other FMI call failed.
        """
        self._load()
        self._callbacks = self._make_callbacks()
        dll = self.slave.dll
        self.comp = self.slave.fmi2Instantiate(
            self.name.encode(), 1, self.md.guid.encode(),
            Path(self.unzipdir, "resources").as_uri().encode(),
            ctypes.byref(self._callbacks), 0, 0)
        if not self.comp:
            raise RunError(self.name, "fmi2Instantiate", t0, self.last_log() or "returned NULL")
        self.slave.component = self.comp
        self._bind_raw_functions()
        # The model's own DefaultExperiment tolerance, when it declares one (the exported FMUs).
        declared = self.md.defaultExperiment.tolerance if self.md.defaultExperiment else None
        tolerance = float(declared) if declared else 0.0
        self.check(dll.fmi2SetupExperiment(self.comp, int(tolerance > 0), tolerance, t0, 0, 0.0),
                   "fmi2SetupExperiment", t0)
        for name, value in self.settings:
            self._apply(name, value)
        for call in ("fmi2EnterInitializationMode", "fmi2ExitInitializationMode"):
            if getattr(dll, call)(self.comp) > FMI_WARNING:
                raise ScenarioError(f"components.{self.name}",
                                    f"{call} refused the parameters or start values: "
                                    f"{self.last_log() or 'no message'}")

    def _load(self) -> None:
        """The FMU's :class:`Library` (extracted and loaded once per process); a failure is a
        :class:`ScenarioError` naming the component and the file."""
        try:
            self.library = Library.of(self)
        except Exception as err:  # fmpy and ctypes raise plain exceptions
            text = str(err).splitlines()[0] if str(err) else type(err).__name__
            text = re.sub(r"\S*cosim-fmu-[^/\\]*[/\\]", "", text)  # paths as in the archive
            raise ScenarioError(f"components.{self.name}.fmu",
                                f"{self.path.name} is not a usable FMU: it does not load: {text}") from None
        self.slave, self.unzipdir = self.library.slave, self.library.unzipdir

    def _bind_raw_functions(self) -> None:
        """The per-step functions without ctypes argument conversion (half the call cost).

        A second handle on the already loaded library gives function objects of its own, so
        fmpy's (with argtypes) stay untouched. Every argument must then be passed as a ctypes
        object: the instance as c_void_p, counts as c_size_t, times as c_double.
        """
        dll = self.slave.dll
        raw = ctypes.CDLL(dll._name, handle=dll._handle)
        self.get_real = raw.fmi2GetReal
        self.set_real = raw.fmi2SetReal
        self.do_step = raw.fmi2DoStep
        for function in (self.get_real, self.set_real, self.do_step):
            function.restype = ctypes.c_int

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

    def _apply(self, name: str, value) -> None:
        """Set one parameter or start value; an FMU refusal is a scenario error."""
        variable = self.variables[name]
        vr = (ctypes.c_uint * 1)(variable.valueReference)
        dll = self.slave.dll
        if variable.type == "Real":
            status = dll.fmi2SetReal(self.comp, vr, 1, (ctypes.c_double * 1)(value))
        elif variable.type in ("Integer", "Enumeration"):
            status = dll.fmi2SetInteger(self.comp, vr, 1, (ctypes.c_int * 1)(value))
        elif variable.type == "Boolean":
            status = dll.fmi2SetBoolean(self.comp, vr, 1, (ctypes.c_int * 1)(int(value)))
        else:
            status = dll.fmi2SetString(self.comp, vr, 1, (ctypes.c_char_p * 1)(value.encode()))
        if status > FMI_WARNING:
            reason = self.last_log() or f"fmi2Set{variable.type} returned {STATUS[status]}"
            raise ScenarioError(self.field_of.get(name, name), f"refused by the FMU: {reason}")

    def last_log(self) -> str:
        """The FMU's most recent log message (or empty)."""
        return self.log[-1] if self.log else ""

    def check(self, status: int, call: str, t: float) -> None:
        """Raise :class:`RunError` for a status worse than warning."""
        if status > FMI_WARNING:
            label = STATUS[status] if 0 <= status < len(STATUS) else str(status)
            raise RunError(self.name, call, t, self.last_log() or f"returned {label}")

    def fail(self, status: int, call: str, t: float):
        """The :class:`RunError` of a failed per-step call (for the master's closures)."""
        label = STATUS[status] if 0 <= status < len(STATUS) else str(status)
        return RunError(self.name, call, t, self.last_log() or f"returned {label}")

    def close(self) -> None:
        """Terminate and free the instance, and its library when it is its own (safe to call
        twice)."""
        if self.slave is not None:
            try:
                if self.comp:
                    getattr(self.slave.dll, f"fmi{self.fmi_version}Terminate")(self.comp)
                    getattr(self.slave.dll, f"fmi{self.fmi_version}FreeInstance")(self.comp)
                if not self.library.shared:
                    self.slave.freeLibrary()
            finally:
                self.slave, self.comp = None, None
        if self.library is not None and not self.library.shared:
            self.library.remove()
        self.library, self.unzipdir = None, None


def model_description(path: str | Path):
    """fmpy's reading of an FMU's modelDescription.xml, read once per file version in a
    process (a campaign's runs open the same FMUs again and again). Not to be modified."""
    stat = os.stat(path)
    return _read_model_description(str(Path(path).resolve()), stat.st_mtime_ns, stat.st_size)


@functools.lru_cache(maxsize=64)
def _read_model_description(path: str, mtime_ns: int, size: int):
    return read_model_description(path)


@functools.lru_cache(maxsize=64)
def _archive_problem(path: str, mtime_ns: int, size: int, binary: str) -> str:
    """What makes an FMU archive unusable here (see FmuComponent._check_binary), or ''."""
    with zipfile.ZipFile(path) as archive:
        names = archive.namelist()
        for entry in names:
            if not _inside(entry):
                return f"has the entry '{entry}', which would extract outside its folder"
        if binary not in names:
            return (f"has no binary for this platform ({binary}); rebuild it from its sources/ "
                    "(see fmus/README.md)")
        header = archive.open(binary).read(64)
    problem = native_library_problem(header)
    return f"{binary} {problem}" if problem else ""


def open_fmu(name: str, path: str | Path, period: int = 1):
    """The component of a Co-Simulation FMU, FMI 2.0 or 3.0 as its modelDescription.xml says.

    Raises
    ------
    ValueError
        Not a Co-Simulation FMU of either version, or no binary for this platform.
    """
    md = model_description(path)
    if md.fmiVersion.startswith("3"):
        from .fmu3 import Fmu3Component
        return Fmu3Component(name, path, period, md)
    return FmuComponent(name, path, period, md)


ELF_CLASS = {4: 1, 8: 2}
"""Pointer size -> the ELF class (EI_CLASS) of a library this process can load."""


def native_library_problem(header: bytes) -> str:
    """Why a shared library (its first bytes) cannot be loaded into this process, or ``""``:
    on Linux an ELF file of this process's word size; other platforms are left to the loader."""
    if not sys.platform.startswith("linux"):
        return ""
    if header[:4] != b"\x7fELF":
        return "is not an ELF shared library"
    bits = ctypes.sizeof(ctypes.c_void_p) * 8
    if header[4] != ELF_CLASS.get(bits // 8):
        return f"is a {64 if header[4] == 2 else 32}-bit library; this process is {bits}-bit"
    return ""


def _inside(entry: str) -> bool:
    """True when a zip entry names a path inside the extraction folder."""
    if "\\" in entry or ":" in entry or entry.startswith("/"):
        return False
    return ".." not in entry.split("/")


def _unit(variable) -> str:
    """Declared unit of a variable (its own, or its type's)."""
    if variable.unit:
        return variable.unit
    declared = variable.declaredType
    return getattr(declared, "unit", None) or ""


def _check_value(where: str, variable, value):
    """A YAML value converted for the variable's type, or a :class:`ScenarioError`."""
    kind = variable.type
    if kind == "String":
        if not isinstance(value, str):
            raise ScenarioError(where, f"'{variable.name}' is String: got {value!r}")
        return value
    if kind == "Boolean":
        if not isinstance(value, bool):
            raise ScenarioError(where, f"'{variable.name}' is Boolean: use true or false")
        return value
    if isinstance(value, str) and _is_number(value):
        raise ScenarioError(where, f"'{variable.name}' is {kind}: got the string {value!r} "
                                   "(YAML reads 1.0e6 as text: write 1.0e+6)")
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ScenarioError(where, f"'{variable.name}' is {kind}: got {value!r}")
    if kind in ("Integer", "Enumeration") or kind.startswith(("Int", "UInt")):
        if not float(value).is_integer():
            raise ScenarioError(where, f"'{variable.name}' is Integer: got {value!r}")
        return int(value)
    if not math.isfinite(value):
        raise ScenarioError(where, f"'{variable.name}' must be finite, got {value!r}")
    return float(value)


def _is_number(text: str) -> bool:
    """True when ``text`` reads as a float (a number YAML 1.1 left as a string)."""
    try:
        float(text)
    except ValueError:
        return False
    return True
