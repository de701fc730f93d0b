"""SSP 1.0 (System Structure and Parameterization): a scenario of FMUs as an archive, and back.

:func:`export` writes a scenario whose components are all FMUs as an ``.ssp`` archive:

- ``SystemStructure.ssd``: one component per FMU (``resources/<file>.fmu``), its connectors
  (outputs, parameters and connected inputs, each with its type and unit), the scalar
  connections, the units the connectors use, and the default experiment (start and stop
  time);
- the parameter and start values, inline as one parameter set per component;
- the base step and the components' periods in the annotations libcosim reads
  (``com.opensimulationplatform``: ``osp:FixedStepAlgorithm baseStepSize``,
  ``osp:StepSizeHint``);
- whatever else the scenario says that SSP has no element for (``algorithm``, ``record``,
  the plug-ins' sections such as ``metrics``), as JSON in an ``org.aftc-cosim.scenario``
  annotation of the default experiment.

:func:`read_document` turns an ``.ssp`` archive (or a bare ``.ssd`` with its FMUs beside it)
back into the raw scenario document a YAML file gives, so that the one run path
(:mod:`cosim.engine.run`) runs it: ``cosim run``, ``cosim validate`` and campaigns take an
``.ssp`` wherever they take a scenario. SSP files written by other tools are read as far as
the master can run them; anything it cannot (subsystems, signal dictionaries, connection
transformations, parameter mappings, connections to the system's own connectors, ...) is
refused with one line naming the element.
"""

from __future__ import annotations

import json
import os
import re
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path, PurePosixPath

from . import cache
from .errors import ScenarioError

SSD = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
OSP = "http://opensimulationplatform.com/SSP/OSPAnnotations"
COSIM = "urn:aftc-cosim:ssp"
PREFIXES = {"ssd": SSD, "ssc": SSC, "ssv": SSV, "osp": OSP, "cosim": COSIM}
"""The namespace prefixes written; libcosim's reader expects exactly ``ssd:``, ``ssc:``,
``ssv:`` and ``osp:``."""

OSP_TYPE = "com.opensimulationplatform"
COSIM_TYPE = "org.aftc-cosim.scenario"
FMU_TYPE = "application/x-fmu-sharedlibrary"
PARAMETER_SET_TYPE = "application/x-ssp-parameter-set"
SSD_NAME = "SystemStructure.ssd"
SUFFIXES = (".ssp", ".ssd")

WRITTEN = ("name", "description", "time", "components", "connections")
"""The scenario fields SSP has elements for; every other field goes into the annotation."""
KINDS = {"input": "input", "output": "output", "parameter": "parameter",
         "calculatedParameter": "calculatedParameter"}
"""FMI causality -> SSP connector kind."""
TYPES = ("Real", "Integer", "Boolean", "String")

for _prefix, _uri in PREFIXES.items():
    ET.register_namespace(_prefix, _uri)


def is_ssp(path) -> bool:
    """True for a file the SSP reader takes (``.ssp`` archive or ``.ssd``)."""
    return Path(path).suffix.lower() in SUFFIXES


def _q(ns: str, tag: str) -> str:
    """An ElementTree qualified name."""
    return f"{{{ns}}}{tag}"


def _number(value) -> str:
    """A value as XML text that reads back to the same Python value (repr of a float)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)


# -- writing ------------------------------------------------------------------------------------


def export(source, out, overrides=(), file=None) -> Path:
    """Write the scenario ``source`` (a file or a raw document) as the SSP archive ``out``.

    Raises
    ------
    ScenarioError
        The scenario is wrong (the checks of ``cosim validate`` before the first FMU call), a
        component is not an FMU, or ``out`` cannot be written.
    """
    from .build import build
    from .run import read
    from .scenario import parse

    document, path = read(source, overrides, file)
    scenario = parse(document, str(path))
    for name, component in scenario.components.items():
        if component.kind != "fmu":
            raise ScenarioError(f"components.{name}", f"is a {component.kind} component, not an "
                                "FMU: an SSP archive holds FMUs only", str(path))
    built = build(scenario, path)
    resources = _resources(built)
    root = _description(document, scenario, built, resources)
    _write_archive(Path(out), root, resources)
    return Path(out)


def _resources(built) -> dict[str, tuple[str, Path]]:
    """Component name -> (archive member, FMU file); one member per distinct FMU file."""
    members, by_file = {}, {}
    for name, component in built.fmus.items():
        path = component.path.resolve()
        if path not in by_file:
            stem, n = path.stem, 1
            member = f"resources/{path.name}"
            while member in by_file.values():
                n += 1
                member = f"resources/{stem}_{n}.fmu"
            by_file[path] = member
        members[name] = (by_file[path], path)
    return members


def _description(document: dict, scenario, built, resources) -> ET.Element:
    """The SystemStructureDescription element of a built scenario."""
    root = ET.Element(_q(SSD, "SystemStructureDescription"),
                      {"version": "1.0", "name": scenario.name, "generationTool": _tool()})
    system = ET.SubElement(root, _q(SSD, "System"), {"name": scenario.name})
    if scenario.description:
        system.set("description", scenario.description.strip())
    elements = ET.SubElement(system, _q(SSD, "Elements"))
    connected = set(built.master.links)
    units = {}
    for name, component in built.fmus.items():
        spec = scenario.components[name]
        elements.append(_component(name, component, spec, resources[name][0], connected, units))
    if built.master.links:
        connections = ET.SubElement(system, _q(SSD, "Connections"))
        for (dst, dst_var), (src, src_var) in built.master.links.items():
            ET.SubElement(connections, _q(SSD, "Connection"), {
                "startElement": src, "startConnector": src_var,
                "endElement": dst, "endConnector": dst_var})
    if units:
        _units(root, units)
    _experiment(root, document, scenario)
    return root


def _tool() -> str:
    """The generationTool attribute."""
    from .. import __version__
    return f"aftc-cosim {__version__}"


def _component(name, fmu, spec, member, connected, units) -> ET.Element:
    """One ssd:Component: connectors, the parameter set, the period."""
    element = ET.Element(_q(SSD, "Component"), {
        "name": name, "type": FMU_TYPE, "source": member, "implementation": "CoSimulation"})
    connectors = ET.SubElement(element, _q(SSD, "Connectors"))
    for variable in fmu.md.modelVariables:
        kind = KINDS.get(variable.causality)
        if kind is None or variable.type not in TYPES:
            continue
        # An input nothing drives is not exposed: it keeps the value of the parameter set
        # (FMPy's SSP simulation would otherwise set it to 0.0 at every step).
        if kind == "input" and (name, variable.name) not in connected:
            continue
        connector = ET.SubElement(connectors, _q(SSD, "Connector"), {"name": variable.name, "kind": kind})
        typed = ET.SubElement(connector, _q(SSC, variable.type))
        unit = fmu.units.get(variable.name)
        if variable.type == "Real" and unit:
            units.setdefault(unit, _unit_definition(fmu, unit))
            typed.set("unit", unit)
    if fmu.settings:
        element.append(_parameter_binding(name, fmu))
    if spec.period is not None:
        annotations = ET.SubElement(element, _q(SSD, "Annotations"))
        annotation = ET.SubElement(annotations, _q(SSC, "Annotation"), {"type": OSP_TYPE})
        ET.SubElement(annotation, _q(OSP, "StepSizeHint"), {"value": _number(spec.period)})
    return element


def _parameter_binding(name, fmu) -> ET.Element:
    """ssd:ParameterBindings with the component's parameters and start values inline."""
    bindings = ET.Element(_q(SSD, "ParameterBindings"))
    binding = ET.SubElement(bindings, _q(SSD, "ParameterBinding"))
    values = ET.SubElement(binding, _q(SSD, "ParameterValues"))
    parameter_set = ET.SubElement(values, _q(SSV, "ParameterSet"), {"version": "1.0", "name": name})
    parameters = ET.SubElement(parameter_set, _q(SSV, "Parameters"))
    for variable, value in fmu.settings:
        parameter = ET.SubElement(parameters, _q(SSV, "Parameter"), {"name": variable})
        kind = fmu.variables[variable].type
        kind = "Integer" if kind == "Enumeration" else kind
        ET.SubElement(parameter, _q(SSV, kind), {"value": _number(value)})
    return bindings


def _unit_definition(fmu, unit: str):
    """The FMU's definition of a unit (None when it has none)."""
    for definition in fmu.md.unitDefinitions:
        if definition.name == unit:
            return definition.baseUnit
    return None


def _units(root: ET.Element, units: dict) -> None:
    """ssd:Units: each unit the connectors use, with the FMU's base-unit exponents."""
    element = ET.SubElement(root, _q(SSD, "Units"))
    for name in sorted(units):
        unit = ET.SubElement(element, _q(SSC, "Unit"), {"name": name})
        base = ET.SubElement(unit, _q(SSC, "BaseUnit"))
        definition = units[name]
        for exponent in ("kg", "m", "s", "A", "K", "mol", "cd", "rad"):
            value = getattr(definition, exponent, 0) if definition is not None else 0
            if value:
                base.set(exponent, str(int(value)))
        for attribute, default in (("factor", 1.0), ("offset", 0.0)):
            value = getattr(definition, attribute, default) if definition is not None else default
            if value is not None and float(value) != default:
                base.set(attribute, _number(float(value)))


def _experiment(root: ET.Element, document: dict, scenario) -> None:
    """ssd:DefaultExperiment with the base step (OSP) and the scenario's other fields."""
    time = scenario.time
    experiment = ET.SubElement(root, _q(SSD, "DefaultExperiment"), {
        "startTime": _number(float(time.start)), "stopTime": _number(float(time.stop))})
    annotations = ET.SubElement(experiment, _q(SSD, "Annotations"))
    osp = ET.SubElement(annotations, _q(SSC, "Annotation"), {"type": OSP_TYPE})
    algorithm = ET.SubElement(osp, _q(OSP, "Algorithm"))
    ET.SubElement(algorithm, _q(OSP, "FixedStepAlgorithm"), {"baseStepSize": _number(float(time.step))})
    rest = {k: v for k, v in document.items() if k not in WRITTEN}
    if rest:
        ours = ET.SubElement(annotations, _q(SSC, "Annotation"), {"type": COSIM_TYPE})
        fields = ET.SubElement(ours, _q(COSIM, "Fields"))
        fields.text = json.dumps(rest, sort_keys=True, allow_nan=False)


def _write_archive(out: Path, root: ET.Element, resources) -> None:
    """The zip archive, written next to ``out`` and renamed into place."""
    if out.suffix.lower() != ".ssp":
        raise ScenarioError("--out", f"{out}: an SSP archive's name ends in .ssp", "command line")
    ET.indent(root, space="  ")
    xml = ET.tostring(root, encoding="UTF-8", xml_declaration=True)
    partial = out.with_name(f".{out.name}.{os.getpid()}.part")
    try:
        with zipfile.ZipFile(partial, "w", zipfile.ZIP_DEFLATED) as archive:
            archive.writestr(SSD_NAME, xml)
            written = set()
            for member, path in resources.values():
                if member not in written:
                    archive.write(path, member)
                    written.add(member)
        os.replace(partial, out)
    except OSError as err:
        partial.unlink(missing_ok=True)
        raise ScenarioError("--out", f"cannot write {out}: {err.strerror or err}", "command line") from None


# -- reading ------------------------------------------------------------------------------------


class _Source:
    """Where an SSD and its resources come from: an .ssp archive or a folder."""

    def __init__(self, path: Path):
        self.path = path
        self.archive = None
        if path.suffix.lower() == ".ssp":
            try:
                self.archive = zipfile.ZipFile(path)
            except (OSError, zipfile.BadZipFile) as err:
                raise ScenarioError("", f"not a readable SSP archive: {err}", str(path)) from None

    def ssd(self) -> bytes:
        """The bytes of the system structure description."""
        if self.archive is None:
            return self.path.read_bytes()
        try:
            return self.archive.read(SSD_NAME)
        except KeyError:
            raise ScenarioError("", f"the archive has no {SSD_NAME}", str(self.path)) from None

    def fmu(self, where: str, source: str) -> Path:
        """A component's FMU as a local file (an archive member is extracted to a cache)."""
        relative = PurePosixPath(source.removeprefix("./"))
        if re.match(r"^[A-Za-z][A-Za-z0-9+.-]*:", source) or relative.is_absolute() or ".." in relative.parts:
            raise ScenarioError("", f"{where} source='{source}': only files inside the archive "
                                "(a relative path such as resources/x.fmu) are supported", str(self.path))
        if relative.suffix.lower() != ".fmu":
            raise ScenarioError("", f"{where} source='{source}': not an .fmu file", str(self.path))
        if self.archive is None:
            return (self.path.parent / relative).resolve()
        try:
            data = self.archive.read(str(relative))
        except KeyError:
            raise ScenarioError("", f"{where} source='{source}': no such file in the archive",
                                str(self.path)) from None
        return cache.keep(cache.private_folder("cosim-ssp"), relative.name, data)


def _tag(element) -> str:
    """``prefix:Name`` of an element, as a user reads it in the file."""
    ns, _, name = element.tag[1:].partition("}") if element.tag.startswith("{") else ("", "", element.tag)
    prefix = next((p for p, uri in PREFIXES.items() if uri == ns), None)
    return f"{prefix}:{name}" if prefix else name


def _label(element) -> str:
    """An element named as in the file: ``ssd:Component 'arm'``."""
    name = element.get("name")
    return f"{_tag(element)} '{name}'" if name is not None else _tag(element)


def read_document(path) -> dict:
    """The raw scenario document of an SSP archive (``.ssp``) or description (``.ssd``).

    FMUs inside an archive are extracted to a cache folder and named by absolute path.

    Raises
    ------
    ScenarioError
        The file is not a readable SSP 1.0 description, or uses a feature the master does
        not support (one line naming the element).
    """
    path = Path(path)
    if not path.is_file():
        raise ScenarioError("", "cannot read: no such file", str(path))
    source = _Source(path)
    try:
        root = ET.fromstring(source.ssd())
    except ET.ParseError as err:
        raise ScenarioError("", f"{SSD_NAME} is not well-formed XML: {err}", str(path)) from None
    reader = _Reader(path, source)
    return reader.document(root)


class _Reader:
    """One SSD turned into a scenario document; each refusal names its element."""

    def __init__(self, path: Path, source: _Source):
        self.path = path
        self.source = source
        self.variables = {}

    def refuse(self, element, what: str):
        """Raise the one-line error of an unsupported feature."""
        raise ScenarioError("", f"{_label(element)}: {what}", str(self.path))

    def document(self, root) -> dict:
        """name, description, time, components, connections, and the annotation's fields."""
        if root.tag != _q(SSD, "SystemStructureDescription"):
            raise ScenarioError("", f"not an SSP 1.0 system structure description (root element "
                                    f"{_tag(root)})", str(self.path))
        if root.get("version") != "1.0":
            self.refuse(root, f"version '{root.get('version')}': only SSP 1.0 is supported")
        system = root.find(_q(SSD, "System"))
        if system is None:
            self.refuse(root, "has no ssd:System")
        document = {"name": root.get("name") or system.get("name") or self.path.stem}
        if system.get("description"):
            document["description"] = system.get("description")
        document.update(self.experiment(root.find(_q(SSD, "DefaultExperiment"))))
        self.refuse_system_features(system)
        document["components"] = self.components(system)
        document["connections"] = self.connections(system)
        return document

    def experiment(self, element) -> dict:
        """time (start, stop, step) and the fields of the project's annotation."""
        if element is None:
            return {"time": {}}
        time = {}
        for attribute, key in (("startTime", "start"), ("stopTime", "stop")):
            if element.get(attribute) is not None:
                time[key] = self.real(element, attribute)
        fields = {}
        for annotation in element.findall(f"{_q(SSD, 'Annotations')}/{_q(SSC, 'Annotation')}"):
            if annotation.get("type") == OSP_TYPE:
                time.update(self.osp_algorithm(annotation))
            elif annotation.get("type") == COSIM_TYPE:
                fields = self.cosim_fields(annotation)
        return {"time": time, **fields}

    def osp_algorithm(self, annotation) -> dict:
        """The base step of libcosim's fixed-step algorithm annotation."""
        algorithm = annotation.find(_q(OSP, "Algorithm"))
        if algorithm is None:
            return {}
        for child in algorithm:
            if child.tag != _q(OSP, "FixedStepAlgorithm"):
                self.refuse(child, "only osp:FixedStepAlgorithm is supported")
            if child.get("baseStepSize") is not None:
                return {"step": self.real(child, "baseStepSize")}
        return {}

    def cosim_fields(self, annotation) -> dict:
        """The scenario fields SSP has no element for (JSON)."""
        fields = annotation.find(_q(COSIM, "Fields"))
        try:
            value = json.loads(fields.text or "{}") if fields is not None else {}
        except ValueError as err:
            self.refuse(annotation, f"cosim:Fields is not valid JSON: {err}")
        if not isinstance(value, dict):
            self.refuse(annotation, "cosim:Fields must be a JSON object")
        return value

    def real(self, element, attribute: str) -> float:
        """A double attribute."""
        text = element.get(attribute)
        try:
            return float(text)
        except (TypeError, ValueError):
            self.refuse(element, f"{attribute}='{text}' is not a number")

    def refuse_system_features(self, system) -> None:
        """What the master cannot run: subsystems, signal dictionaries, system parameters."""
        elements = system.find(_q(SSD, "Elements"))
        for child in ([] if elements is None else list(elements)):
            if child.tag == _q(SSD, "System"):
                self.refuse(child, "a subsystem: not supported (flatten it into one system)")
            if child.tag != _q(SSD, "Component"):
                self.refuse(child, "not supported (only ssd:Component elements)")
        if system.find(_q(SSD, "SignalDictionaries")) is not None:
            self.refuse(system.find(_q(SSD, "SignalDictionaries")), "signal dictionaries are not supported")
        if system.find(_q(SSD, "ParameterBindings")) is not None:
            self.refuse(system.find(_q(SSD, "ParameterBindings")),
                        "parameter bindings of the system are not supported (bind them to the components)")

    def components(self, system) -> dict:
        """Instance name -> {fmu, period, parameters, start}."""
        out = {}
        for element in system.findall(f"{_q(SSD, 'Elements')}/{_q(SSD, 'Component')}"):
            name = element.get("name")
            if name in out:
                self.refuse(element, "is given twice")
            out[name] = self.component(element)
        if not out:
            self.refuse(system, "has no components")
        return out

    def component(self, element) -> dict:
        """One component of the scenario from an ssd:Component."""
        kind = element.get("type", FMU_TYPE)
        if kind != FMU_TYPE:
            self.refuse(element, f"type '{kind}': only FMUs ({FMU_TYPE}) are supported")
        if element.get("implementation", "any") not in ("any", "CoSimulation"):
            self.refuse(element, f"implementation '{element.get('implementation')}': only "
                                 "Co-Simulation is supported")
        if element.get("source") is None:
            self.refuse(element, "has no source")
        fmu = self.source.fmu(_label(element), element.get("source"))
        component = {"fmu": str(fmu)}
        self.variables[element.get("name")] = variables = _variables(fmu)
        period = self.step_size_hint(element)
        if period is not None:
            component["period"] = period
        values = self.parameter_values(element)
        if values:
            parameters, start = _split_settings(values, variables)
            if parameters:
                component["parameters"] = parameters
            if start:
                component["start"] = start
        return component

    def step_size_hint(self, element):
        """libcosim's osp:StepSizeHint of a component (its period), or None."""
        for annotation in element.findall(f"{_q(SSD, 'Annotations')}/{_q(SSC, 'Annotation')}"):
            if annotation.get("type") == OSP_TYPE:
                hint = annotation.find(_q(OSP, "StepSizeHint"))
                if hint is not None:
                    return self.real(hint, "value")
        return None

    def parameter_values(self, element) -> list[tuple[str, object]]:
        """(variable, value) of the component's parameter bindings, in order."""
        values = []
        for binding in element.findall(f"{_q(SSD, 'ParameterBindings')}/{_q(SSD, 'ParameterBinding')}"):
            if binding.get("prefix"):
                self.refuse(binding, f"prefix '{binding.get('prefix')}' is not supported")
            if binding.find(_q(SSD, "ParameterMapping")) is not None:
                self.refuse(binding.find(_q(SSD, "ParameterMapping")), "parameter mappings are not supported")
            if binding.get("type", PARAMETER_SET_TYPE) != PARAMETER_SET_TYPE:
                self.refuse(binding, f"type '{binding.get('type')}': only SSV parameter sets are supported")
            for parameter_set in self.parameter_sets(element, binding):
                values.extend(self.parameters(parameter_set))
        return values

    def parameter_sets(self, component, binding) -> list:
        """The ssv:ParameterSet of a binding: inline, or the .ssv file it names."""
        if binding.get("source") is None:
            return binding.findall(f"{_q(SSD, 'ParameterValues')}/{_q(SSV, 'ParameterSet')}")
        source = binding.get("source")
        relative = PurePosixPath(source.removeprefix("./"))
        if ".." in relative.parts or relative.is_absolute() or ":" in source:
            self.refuse(binding, f"source='{source}': only files inside the archive are supported")
        try:
            text = (self.source.archive.read(str(relative)) if self.source.archive is not None
                    else (self.path.parent / relative).read_bytes())
            root = ET.fromstring(text)
        except (KeyError, OSError):
            self.refuse(binding, f"source='{source}': no such file")
        except ET.ParseError as err:
            self.refuse(binding, f"source='{source}' is not well-formed XML: {err}")
        if root.tag != _q(SSV, "ParameterSet"):
            self.refuse(binding, f"source='{source}' is not an ssv:ParameterSet")
        return [root]

    def parameters(self, parameter_set) -> list[tuple[str, object]]:
        """(name, value) of each ssv:Parameter."""
        out = []
        for parameter in parameter_set.findall(f"{_q(SSV, 'Parameters')}/{_q(SSV, 'Parameter')}"):
            name = parameter.get("name")
            typed = next(iter(parameter), None)
            if typed is None:
                self.refuse(parameter, "has no value")
            out.append((name, self.value(parameter, typed)))
        return out

    def value(self, parameter, typed):
        """A Real, Integer, Boolean or String value."""
        kind = _tag(typed).removeprefix("ssv:")
        text = typed.get("value")
        if text is None:
            self.refuse(parameter, f"{_tag(typed)} has no value")
        if kind == "Real":
            if typed.get("unit"):
                self.refuse(parameter, f"unit '{typed.get('unit')}': values in other units than "
                                       "the FMU's are not supported (give the value without a unit)")
            return self.real(typed, "value")
        if kind == "Integer":
            try:
                return int(text)
            except ValueError:
                self.refuse(parameter, f"value='{text}' is not an integer")
        if kind == "Boolean":
            if text not in ("true", "false", "1", "0"):
                self.refuse(parameter, f"value='{text}' is not a Boolean")
            return text in ("true", "1")
        if kind == "String":
            return text
        self.refuse(parameter, f"{_tag(typed)} values are not supported")

    def connections(self, system) -> list[str]:
        """``src.out -> dst.in`` strings, whole arrays joined where the connections allow."""
        pairs = []
        for element in system.findall(f"{_q(SSD, 'Connections')}/{_q(SSD, 'Connection')}"):
            start, end = element.get("startElement"), element.get("endElement")
            label = (f"ssd:Connection {start or '(system)'}.{element.get('startConnector')} -> "
                     f"{end or '(system)'}.{element.get('endConnector')}")
            if start is None or end is None:
                raise ScenarioError("", f"{label}: connections to the system's own connectors "
                                        "are not supported", str(self.path))
            transformation = next((c for c in element if c.tag.startswith(f"{{{SSC}}}")), None)
            if transformation is not None:
                raise ScenarioError("", f"{label}: {_tag(transformation)} is not supported "
                                        "(connect equal units without a transformation)", str(self.path))
            pairs.append(((start, element.get("startConnector")), (end, element.get("endConnector"))))
        return _joined(pairs, self.variables)


def _variables(fmu: Path) -> dict:
    """The FMU's variables by name (empty when it cannot be read: the build names the problem)."""
    from fmpy import read_model_description
    try:
        return {v.name: v for v in read_model_description(str(fmu)).modelVariables}
    except Exception:  # fmpy raises plain exceptions on a malformed FMU
        return {}


INDEXED = re.compile(r"^(.*)\[(\d+)\]$")


def _split_settings(values, variables) -> tuple[dict, dict]:
    """Parameter values (causality parameter) and start values (the rest), arrays joined."""
    parameters, start = [], []
    for name, value in values:
        variable = variables.get(name)
        is_start = variable is not None and variable.causality != "parameter"
        (start if is_start else parameters).append((name, value))
    return _nested(parameters, variables), _nested(start, variables)


def _nested(pairs, variables) -> dict:
    """``[("q[1]", 1), ("q[2]", 2)]`` -> ``{"q": [1, 2]}`` when the list covers the whole array;
    ``nominal.m1`` -> ``{"nominal": {"m1": ...}}``, as a scenario file writes them."""
    joined = _join_arrays(pairs, variables)
    out = {}
    for name, value in joined:
        *path, leaf = name.split(".") if "[" not in name else [name]
        node = out
        for part in path:
            node = node.setdefault(part, {})
            if not isinstance(node, dict):
                return dict(joined)  # a record and a scalar of one name: keep the names flat
        if leaf in node:
            return dict(joined)
        node[leaf] = value
    return out


def _whole(base: str, n: int, variables) -> bool:
    """True when ``base[1]`` .. ``base[n]`` is the whole array ``base`` of an FMU."""
    return f"{base}[{n}]" in variables and f"{base}[{n + 1}]" not in variables


def _join_arrays(pairs, variables) -> list[tuple[str, object]]:
    """Consecutive ``x[1]`` .. ``x[n]`` covering the whole array x become ``("x", [...])``."""
    out, i = [], 0
    while i < len(pairs):
        name, value = pairs[i]
        match = INDEXED.match(name)
        n = 0
        if match and match.group(2) == "1":
            base = match.group(1)
            while i + n < len(pairs) and pairs[i + n][0] == f"{base}[{n + 1}]":
                n += 1
        if n > 1 and _whole(base, n, variables):
            out.append((base, [v for _, v in pairs[i:i + n]]))
            i += n
        else:
            out.append((name, value))
            i += 1
    return out


def _joined(pairs, variables) -> list[str]:
    """Scalar connections as strings; ``a.x[1..n] -> b.y[1..n]`` written ``a.x -> b.y`` when
    both are whole arrays (``variables``: each component's variables by name)."""
    out, i = [], 0
    while i < len(pairs):
        (src, src_var), (dst, dst_var) = pairs[i]
        a, b = INDEXED.match(src_var), INDEXED.match(dst_var)
        n = 0
        if a and b and a.group(2) == "1" and b.group(2) == "1":
            while i + n < len(pairs) and pairs[i + n] == (
                    (src, f"{a.group(1)}[{n + 1}]"), (dst, f"{b.group(1)}[{n + 1}]")):
                n += 1
        if (n > 1 and _whole(a.group(1), n, variables.get(src, {}))
                and _whole(b.group(1), n, variables.get(dst, {}))):
            out.append(f"{src}.{a.group(1)} -> {dst}.{b.group(1)}")
            i += n
        else:
            out.append(f"{src}.{src_var} -> {dst}.{dst_var}")
            i += 1
    return out
