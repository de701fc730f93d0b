"""An FMI Co-Simulation FMU as a co-simulation component, over fmpy's low-level API.

:class:`FmuComponent` holds what FMI 2.0 and 3.0 share: the variables, settings, the order of
the calls from instantiation to initialization, failure reports and clean-up. Its subclasses
(:class:`~cosim.engine.fmu2.Fmu2Component`, :class:`~cosim.engine.fmu3.Fmu3Component`) give
the calls whose names or arguments differ between the versions; :func:`cosim.engine.fmu.open_fmu`
picks one from the modelDescription.xml.

Everything the per-step path needs is resolved once here: value references, ctypes buffers,
and the FMU's own get, set and step function pointers from the loaded library (fmpy's
``FMU2Slave.getReal`` and friends build new ctypes arrays at every call; see
``docs/fmi-tools.md``). The master calls those pointers directly and checks the returned
status itself. The FMU's log messages are captured so that an error reported by the FMU (for
instance a parameter out of its domain) reaches the user.
"""

from __future__ import annotations

import ctypes
import os
import re
from collections import deque
from pathlib import Path
from typing import ClassVar

import fmpy

from .errors import RunError, ScenarioError
from .fmu_archive import Library, archive_problem, model_description, sha256_of
from .settings import check_value, expand_setting, start_parameter

STATUS = ("ok", "warning", "discard", "error", "fatal", "pending")
"""Names of the FMI status values (the same codes in FMI 2.0 and 3.0)."""

FMI_WARNING = 1


class FmuComponent:
    """One instance of a Co-Simulation FMU; a subclass gives its FMI version's calls.

    Parameters
    ----------
    name : str
        Instance name in the scenario.
    path : str or Path
        The ``.fmu`` file.
    period : int
        Sampling period as a multiple of the master's base step.
    md : fmpy ModelDescription, optional
        The file's model description, when already read.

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
    fmi_version: ClassVar[int]
    calls: ClassVar[dict[str, str]]
    """The names of the per-step calls (``get``, ``set``, ``step``) and of the instantiation,
    as failures name them."""
    REAL: ClassVar[str]
    """The type of the variables the master connects and records."""
    slave_class: ClassVar[type]
    """fmpy's class that loads the binary."""

    def __init__(self, name: str, path: str | Path, period: int = 1, md=None):
        self.name = name
        self.path = Path(path)
        self.period = period
        self.md = model_description(self.path) if md is None else md
        if not self.md.fmiVersion.startswith(str(self.fmi_version)) or self.md.coSimulation is None:
            raise ValueError(f"is not an FMI {self.fmi_version}.0 Co-Simulation FMU")
        self.check_binary()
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

    # -- what the versions do differently ----------------------------------------------------

    @staticmethod
    def platform() -> str:
        """The binaries/ folder of this platform."""
        raise NotImplementedError

    def _new_instance(self):
        """Call the version's instantiate function; the instance pointer (NULL on failure)."""
        raise NotImplementedError

    def _setup(self, t0: float) -> None:
        """What the version calls before the settings are applied (nothing by default)."""

    def _initialization(self, t0: float) -> list[tuple[str, tuple]]:
        """The calls entering and leaving initialization mode: (name, arguments after the
        instance), in order."""
        raise NotImplementedError

    def _set(self, variable, value) -> int:
        """Set one variable of any type; the returned status."""
        raise NotImplementedError

    # -- shared ------------------------------------------------------------------------------

    def binary_entry(self) -> str:
        """The archive entry of this platform's binary."""
        return (f"binaries/{self.platform()}/{self.md.coSimulation.modelIdentifier}"
                f"{fmpy.sharedLibraryExtension}")

    def check_binary(self) -> None:
        """The FMU must carry a binary for this platform (its sources are not built here), and
        every entry must extract inside its folder (checked once per file version)."""
        binary = self.binary_entry()
        stat = os.stat(self.path)
        problem = archive_problem(str(self.path.resolve()), stat.st_mtime_ns, stat.st_size, binary)
        if problem:
            raise ValueError(problem)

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
            Scenario field path of the mapping (``components.plant.parameters``).
        name : str
            Variable name, or array name with a list value.
        value : object
            YAML value: a number, a bool, a list for an array, or a mapping for a record
            (``body: {mass: 4.8}`` sets ``body.mass``).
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
            kind_of_scalar = kind
            if kind == "start" and start_parameter(scalar, self.variables) != scalar:
                scalar, kind_of_scalar = start_parameter(scalar, self.variables), "parameters"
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
            self.settings.append((scalar, check_value(where, variable, item)))
            self.field_of[scalar] = where

    def instantiate(self, t0: float, leave_initialization: bool = True) -> None:
        """Extract, instantiate, apply parameters and start values, initialize at ``t0``
        (with ``leave_initialization=False`` the FMU stays in initialization mode until
        :meth:`leave_initialization`).

        Raises
        ------
        ScenarioError
            The FMU gave no instance, or refused a parameter or start value (its log message is
            quoted).
        RunError
            Any other FMI call failed.
        """
        self._load()
        self.comp = self._new_instance()
        if not self.comp:  # the FMU cannot be used as given (its token, its resources): a wrong scenario
            raise ScenarioError(f"components.{self.name}", f"{self.calls['instantiate']} returned no "
                                f"instance: {self.last_log() or 'no message'}")
        self.slave.component = self.comp
        self._bind_raw_functions()
        self._setup(t0)
        for name, value in self.settings:
            self._apply(name, value)
        calls = self._initialization(t0)
        for call, arguments in calls if leave_initialization else calls[:1]:
            self._initialization_call(call, arguments)

    def leave_initialization(self, t0: float) -> None:
        """Exit initialization mode (after ``instantiate(t0, leave_initialization=False)``)."""
        call, arguments = self._initialization(t0)[-1]
        self._initialization_call(call, arguments)

    def _initialization_call(self, call: str, arguments: tuple) -> None:
        """Enter or exit initialization mode; a refusal is the scenario's values'."""
        if getattr(self.slave.dll, call)(self.comp, *arguments) > FMI_WARNING:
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
        self.get_real = getattr(raw, self.calls["get"])
        self.set_real = getattr(raw, self.calls["set"])
        self.do_step = getattr(raw, self.calls["step"])
        for function in (self.get_real, self.set_real, self.do_step):
            function.restype = ctypes.c_int

    def _apply(self, name: str, value) -> None:
        """Set one parameter or start value; an FMU refusal is a scenario error."""
        variable = self.variables[name]
        status = self._set(variable, value)
        if status > FMI_WARNING:
            reason = (self.last_log()
                      or f"fmi{self.fmi_version}Set{variable.type} returned {STATUS[status]}")
            raise ScenarioError(self.field_of.get(name, name), f"refused by the FMU: {reason}")

    def last_log(self) -> str:
        """The FMU's most recent log message (or empty)."""
        return self.log[-1] if self.log else ""

    def check(self, status: int, call: str, t: float) -> None:
        """Raise :meth:`fail`'s error for a status worse than warning."""
        if status > FMI_WARNING:
            raise self.fail(status, call, t)

    def fail(self, status: int, call: str, t: float) -> RunError:
        """The :class:`RunError` of a failed call (for the master's closures)."""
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


def _unit(variable) -> str:
    """Declared unit of a variable (its own, or its type's)."""
    if variable.unit:
        return variable.unit
    declared = variable.declaredType
    return getattr(declared, "unit", None) or ""
