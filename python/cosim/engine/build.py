"""From a validated :class:`~cosim.engine.scenario.Scenario` to a ready
:class:`~cosim.engine.master.Master`.

Everything that needs the FMUs or the Python classes is checked here, before anything runs:
files exist, entry points import, parameter names match the class's ``__init__`` or the FMU's
variables, periods are multiples of the base step, connections name existing variables.
Each problem is a :class:`~cosim.engine.errors.ScenarioError` with the field path. The
plug-ins' sections (:mod:`cosim.engine.plugins`) are bound here, and the signals they read
are recorded.
"""

from __future__ import annotations

import importlib
import importlib.util
import inspect
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path

from .component import StepFunction
from .errors import ScenarioError, failure_text
from . import shipped
from .fmu import FmuComponent, open_fmu
from .master import MAX_STEPS, Master, variables_named, whole_steps
from . import plugins
from .python_component import PythonComponent
from .scenario import CONNECTION, Scenario


@dataclass
class Built:
    """A scenario turned into components and a master.

    Attributes
    ----------
    scenario : Scenario
        The validated scenario.
    file : Path
        The scenario file.
    master : Master
        Ready to run.
    bindings : dict of str to Binding
        The plug-ins' sections bound to this scenario, by section name.
    overrides : tuple of str
        The ``--set PATH=VALUE`` assignments applied to the file.
    """

    scenario: Scenario
    file: Path
    master: Master
    bindings: dict = field(default_factory=dict)
    overrides: tuple = ()

    @property
    def fmus(self) -> dict[str, FmuComponent]:
        """The FMU components by name."""
        return {n: c for n, c in self.master.components.items() if c.kind == "fmu"}


def multiple_of_step(field_name: str, value: float, step: float) -> int:
    """``value / step`` as an integer >= 1, or a :class:`ScenarioError`."""
    if not value / step <= MAX_STEPS:  # also an infinite ratio (1e308 / 1e-3)
        raise ScenarioError(field_name, f"{value} s is more than {MAX_STEPS:.0e} base steps of {step} s")
    m = whole_steps(value, step)
    if m is None or m < 1:
        raise ScenarioError(field_name, f"{value} s is not a multiple of the base step {step} s")
    return m


def build(scenario: Scenario, file: str | Path) -> Built:
    """Create the components and the master of ``scenario`` (read from ``file``).

    Raises
    ------
    ScenarioError
        With ``file`` and the field path of the first problem found.
    """
    file = Path(file)
    try:
        return _build(scenario, file)
    except ScenarioError as err:
        err.file = err.file or str(file)
        raise


def _build(scenario: Scenario, file: Path) -> Built:
    """Components, scalar connections, the sections' bindings and the recording, then the master."""
    step = scenario.time.step
    components = []
    for name, spec in scenario.components.items():
        where = f"components.{name}"
        period = 1 if spec.period is None else multiple_of_step(f"{where}.period", spec.period, step)
        if spec.kind == "fmu":
            components.append(_fmu(where, name, spec, file.parent, period))
        else:
            components.append(_python(where, name, spec, file.parent, period))
    by_name = {c.name: c for c in components}
    connections = _connections(scenario.connections, by_name)
    bindings = _bindings(scenario, by_name)
    record = _record(scenario, by_name, bindings)
    every = 1
    if scenario.record.interval is not None:
        every = multiple_of_step("record.interval", scenario.record.interval, step)
    master = Master(components, connections, scenario.time.start, scenario.time.stop, step,
                    scenario.algorithm, record, every, scenario.initialization,
                    scenario.time.clock)
    return Built(scenario, file, master, bindings)


def _fmu(where: str, name: str, spec, folder: Path, period: int) -> FmuComponent:
    """An FMU component with its parameters and start values checked."""
    if shipped.is_fmu_name(spec.fmu):
        path = shipped.fmu_file(spec.fmu, f"{where}.fmu")
    else:
        path = (folder / spec.fmu).resolve()
    if not path.is_file():
        raise ScenarioError(f"{where}.fmu", f"no such file: {path}")
    try:
        component = open_fmu(name, path, period)
    except Exception as err:  # fmpy raises plain exceptions on a malformed FMU
        raise ScenarioError(f"{where}.fmu", f"{path.name} is not a usable FMU: {failure_text(err)}") from None
    for kind in ("parameters", "start"):
        for variable, value in getattr(spec, kind).items():
            component.add_setting(f"{where}.{kind}", variable, value, kind)
    return component


def load_entry_point(where: str, entry: str, folder: Path) -> type:
    """The class named by ``module:Class`` or ``file.py:Class``."""
    target, colon, class_name = entry.rpartition(":")
    if not colon or not target or not class_name:
        raise ScenarioError(where, f"'{entry}' must be 'package.module:Class' or 'file.py:Class'")
    if target.endswith(".py"):
        path = (folder / target).resolve()
        if not path.is_file():
            raise ScenarioError(where, f"no such file: {path}")
        if not _defines(path, class_name):  # checked before the file runs
            raise ScenarioError(where, f"{target} defines no class '{class_name}' (nothing of it was run)")
        module_name = f"cosim_scenario_{path.stem}_{abs(hash(str(path)))}"
        spec = importlib.util.spec_from_file_location(module_name, path)
        module = importlib.util.module_from_spec(spec)
        sys.modules[module_name] = module
        try:
            spec.loader.exec_module(module)
        except Exception as err:
            raise ScenarioError(where, f"cannot load {path.name}: {type(err).__name__}: {err}") from None
    else:
        try:
            module = importlib.import_module(target)
        except Exception as err:
            raise ScenarioError(where, f"cannot import {target}: {type(err).__name__}: {err}") from None
    cls = getattr(module, class_name, None)
    if not (inspect.isclass(cls) and issubclass(cls, StepFunction)):
        raise ScenarioError(where, f"{target} has no StepFunction subclass '{class_name}'")
    return cls


def _defines(path: Path, name: str) -> bool:
    """Whether a Python file defines (or imports, or assigns) ``name`` at its top level, read
    without running it; a file that does not parse is left to the import to report."""
    import ast
    try:
        tree = ast.parse(path.read_bytes(), filename=str(path))
    except (SyntaxError, ValueError, OSError):
        return True
    for node in tree.body:
        if isinstance(node, ast.ClassDef) and node.name == name:
            return True
        if isinstance(node, (ast.Import, ast.ImportFrom)) and any(
                (a.asname or a.name.split(".")[0]) == name for a in node.names):
            return True
        if isinstance(node, (ast.Assign, ast.AnnAssign)):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            if any(isinstance(t, ast.Name) and t.id == name for t in targets):
                return True
    return not all(isinstance(n, (ast.ClassDef, ast.FunctionDef, ast.Import, ast.ImportFrom,
                                  ast.Assign, ast.AnnAssign, ast.Expr)) for n in tree.body)


def check_keywords(where: str, cls: type, parameters: dict) -> None:
    """Refuse parameter names that ``cls.__init__`` does not accept."""
    signature = inspect.signature(cls.__init__)
    accepted = [p.name for p in list(signature.parameters.values())[1:]
                if p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY)]
    if any(p.kind == p.VAR_KEYWORD for p in signature.parameters.values()):
        return
    for name in parameters:
        if name not in accepted:
            raise ScenarioError(f"{where}.{name}", f"unknown parameter of {cls.__name__} "
                                                   f"(accepted: {', '.join(accepted) or 'none'})")


def _python(where: str, name: str, spec, folder: Path, period: int) -> PythonComponent:
    """A Python or source component, instantiated with its parameters."""
    if spec.kind == "source":
        cls, field_name = plugins.sources()[spec.source], f"{where}.source"
    else:
        cls, field_name = load_entry_point(f"{where}.python", spec.python, folder), f"{where}.python"
    check_keywords(f"{where}.parameters", cls, spec.parameters)
    try:
        instance = cls(**spec.parameters)
    except Exception as err:  # the class validates its own parameters
        text = str(err) if str(err).startswith(cls.__name__) else f"{cls.__name__}: {err}"
        named = re.search(r"parameter '(\w+)'", text)
        field_name = f"{where}.parameters" + (f".{named.group(1)}" if named and
                                               named.group(1) in spec.parameters else "")
        raise ScenarioError(field_name, text) from None
    try:
        return PythonComponent(name, instance, period)
    except ValueError as err:
        raise ScenarioError(field_name, str(err)) from None


def expand(text: str, components: dict, side: str, where: str) -> list[str]:
    """``plant.q`` -> ``["plant.q[1]", "plant.q[2]"]`` when q is an array; scalars unchanged."""
    name, found = variables_named(components, text, side, where)
    return [f"{name}.{variable}" for variable in found]


def _connections(texts, components) -> list[tuple[str, str, str]]:
    """Scalar (source, destination, field) links from the scenario's connection strings."""
    pairs = []
    for i, text in enumerate(texts):
        where = f"connections[{i}]"
        src, dst = CONNECTION.match(text).groups()
        sources = expand(src, components, "outputs", where)
        targets = expand(dst, components, "inputs", where)
        if len(sources) != len(targets):
            raise ScenarioError(where, f"{src} has {len(sources)} elements, {dst} has {len(targets)}")
        pairs.extend((a, b, where) for a, b in zip(sources, targets))
    return pairs


def _signals(where: str, value, components) -> list[str]:
    """A signal or list of signals, arrays expanded."""
    items = [value] if isinstance(value, str) else list(value)
    return [s for item in items for s in expand(item, components, "outputs", where)]


def _bindings(scenario: Scenario, components) -> dict:
    """Each installed plug-in section bound to the components, with its parsed value (None
    for a section the scenario does not have); None bindings are left out."""
    def signals(where, value):
        return _signals(where, value, components)
    out = {}
    for name, section in plugins.sections().items():
        binding = section.bind(scenario.sections.get(name), scenario, signals)
        if binding is not None:
            out[name] = binding
    return out


def _record(scenario: Scenario, components, bindings) -> list[str] | None:
    """The recorded signals: the scenario's list (or None for all) plus the sections' signals."""
    if scenario.record.variables is None:
        return None
    record = []
    for i, text in enumerate(scenario.record.variables):
        record.extend(expand(text, components, "outputs", f"record.variables[{i}]"))
    for binding in bindings.values():
        record.extend(s for s in binding.record if s not in record)
    return record
