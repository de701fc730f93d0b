"""A scenario of FMUs written as an SSP 1.0 archive (:mod:`cosim.engine.ssp_read` reads it back).

:func:`export` writes a scenario whose components are all FMUs as an ``.ssp`` archive:

- ``SystemStructure.ssd``: one component per FMU (``resources/<file>.fmu``), its connectors
  (outputs, parameters and connected inputs, each with its type and unit), the scalar
  connections, the units the connectors use, and the default experiment (start and stop
  time);
- the parameter and start values, inline as one parameter set per component (libcosim reads
  these), and again as one parameter set of the system, ``resources/<name>.ssv``, each named
  ``component.variable`` (the form FMPy's ``simulate_ssp`` takes as its ``parameter_set``);
  every bound variable has a connector (an unconnected input with a value: kind ``parameter``,
  since nothing drives it: FMPy's SSP simulation sets every ``input`` connector from its
  connection at each step, 0.0 when it has none);
- the base step and the components' periods in the annotations libcosim reads
  (``com.opensimulationplatform``: ``osp:FixedStepAlgorithm baseStepSize``,
  ``osp:StepSizeHint``);
- whatever else the scenario says that SSP has no element for (``algorithm``, ``record``,
  the plug-ins' sections), as JSON in an ``org.aftc-cosim.scenario`` annotation of the
  default experiment.
"""

from __future__ import annotations

import json
import os
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

from .. import __version__
from .build import build
from .errors import ScenarioError
from .run import read
from .scenario import parse
from .ssp_names import (
    COSIM, COSIM_TYPE, FMU_TYPE, KINDS, OSP, OSP_TYPE, SSC, SSD, SSD_NAME, SSV, TYPES, WRITTEN,
    qname, xml_value,
)


def export(source, out, overrides=(), file=None) -> Path:
    """Write the scenario ``source`` (a file or a raw document) as the SSP archive ``out``.

    Raises
    ------
    ScenarioError
        The scenario is wrong (the checks of ``cosim validate`` before the first FMU call), a
        component is not an FMU, or ``out`` cannot be written.
    """
    document, path = read(source, overrides, file)
    scenario = parse(document, str(path))
    require_fmus(scenario, path, "an SSP archive holds FMUs only")
    built = build(scenario, path)
    for fmu in built.fmus.values():
        fmu.settings = _as_parameters(fmu)
    resources = fmu_members(built)
    root = _description(document, scenario, built, resources)
    member = f"resources/{scenario.name}.ssv"
    values = _system_parameter_set(scenario.name, built)
    if len(values.find(qname(SSV, "Parameters"))):
        _system_binding(root, member)
        resources = {**resources, "": (member, values)}
    _write_archive(Path(out), root, resources)
    return Path(out)


def require_fmus(scenario, path, why: str) -> None:
    """Refuse a scenario with a component that is not an FMU, saying ``why``."""
    for name, component in scenario.components.items():
        if component.kind != "fmu":
            raise ScenarioError(f"components.{name}", f"is a {component.kind} component, not an "
                                f"FMU: {why}", str(path))


def _as_parameters(fmu) -> list[tuple[str, object]]:
    """The FMU's settings, each start value of an output the FMU keeps as one value with a
    parameter (``x`` and ``x0``, as Modelica's ``x(start = x0)``) given as that parameter:
    libcosim applies no start value of an output.

    The link is what the FMU does: with each such output set to a value of its own before
    initialization, the parameter that then reads that value is its twin (FMI 2.0 FMUs)."""
    starts = [(n, v) for n, v in fmu.settings if fmu.variables[n].causality == "output"
              and fmu.variables[n].type == "Real"]
    if not starts or fmu.fmi_version != 2:
        return list(fmu.settings)
    twins = _twin_parameters(fmu, [n for n, _ in starts])
    return [(twins.get(n, n), v) for n, v in fmu.settings]


def _twin_parameters(fmu, outputs: list[str]) -> dict[str, str]:
    """Output -> the Real parameter that takes its start value, found by setting each output
    to a distinct value in an instance of the FMU and reading the parameters back."""
    import shutil
    import tempfile
    from fmpy import extract, instantiate_fmu
    parameters = [v for v in fmu.md.modelVariables if v.causality == "parameter" and v.type == "Real"]
    marks = {name: 0.1234567891 + 0.0011 * i for i, name in enumerate(outputs)}
    folder = tempfile.mkdtemp(prefix="cosim-twins-")
    slave = None
    try:
        slave = instantiate_fmu(extract(fmu.path, folder), fmu.md, fmi_type="CoSimulation")
        slave.setupExperiment(startTime=0.0)
        slave.setReal([fmu.vr(n) for n in marks], list(marks.values()))
        slave.enterInitializationMode()
        values = slave.getReal([p.valueReference for p in parameters])
    except Exception:  # an FMU that refuses this keeps its start values as they are
        return {}
    finally:
        if slave is not None:
            slave.freeInstance()
        shutil.rmtree(folder, ignore_errors=True)
    twins = {}
    for name, mark in marks.items():
        found = [p.name for p, value in zip(parameters, values) if value == mark]
        if len(found) == 1:
            twins[name] = found[0]
    return twins


def _system_parameter_set(name: str, built) -> ET.Element:
    """ssv:ParameterSet of every component's values, named ``component.variable``. A Boolean
    equal to its FMU's start value is left out: FMPy reads every Boolean text as true."""
    root = ET.Element(qname(SSV, "ParameterSet"), {"version": "1.0", "name": name})
    parameters = ET.SubElement(root, qname(SSV, "Parameters"))
    for component_name, fmu in built.fmus.items():
        for variable, value in fmu.settings:
            model = fmu.variables[variable]
            if model.type == "Boolean" and model.start is not None and bool(value) == (
                    str(model.start).lower() in ("true", "1")):
                continue
            _parameter(parameters, f"{component_name}.{variable}", model.type, value)
    return root


def _system_binding(root: ET.Element, member: str) -> None:
    """The system's ssd:ParameterBindings naming the .ssv file (placed before ssd:Elements)."""
    system = root.find(qname(SSD, "System"))
    bindings = ET.Element(qname(SSD, "ParameterBindings"))
    ET.SubElement(bindings, qname(SSD, "ParameterBinding"), {"source": member})
    system.insert(list(system).index(system.find(qname(SSD, "Elements"))), bindings)


def fmu_members(built) -> dict[str, tuple[str, Path]]:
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
    root = ET.Element(qname(SSD, "SystemStructureDescription"),
                      {"version": "1.0", "name": scenario.name, "generationTool": _tool()})
    system = ET.SubElement(root, qname(SSD, "System"), {"name": scenario.name})
    if scenario.description:
        system.set("description", scenario.description.strip())
    elements = ET.SubElement(system, qname(SSD, "Elements"))
    connected = set(built.master.links)
    units = {}
    for name, component in built.fmus.items():
        spec = scenario.components[name]
        elements.append(_component(name, component, spec, resources[name][0], connected, units))
    if built.master.links:
        connections = ET.SubElement(system, qname(SSD, "Connections"))
        for (dst, dst_var), (src, src_var) in built.master.links.items():
            ET.SubElement(connections, qname(SSD, "Connection"), {
                "startElement": src, "startConnector": src_var,
                "endElement": dst, "endConnector": dst_var})
    if units:
        _units(root, units)
    _experiment(root, document, scenario)
    return root


def _tool() -> str:
    """The generationTool attribute."""
    return f"aftc-cosim {__version__}"


def _component(name, fmu, spec, member, connected, units) -> ET.Element:
    """One ssd:Component: connectors, the parameter set, the period."""
    element = ET.Element(qname(SSD, "Component"), {
        "name": name, "type": FMU_TYPE, "source": member, "implementation": "CoSimulation"})
    connectors = ET.SubElement(element, qname(SSD, "Connectors"))
    for variable in fmu.md.modelVariables:
        kind = KINDS.get(variable.causality)
        if kind is None or variable.type not in TYPES:
            continue
        # An input nothing drives keeps the value bound to it: a connector of kind parameter
        # when it has one, none otherwise (FMPy's SSP simulation sets every input connector
        # from its connection at each step, 0.0 when there is none).
        if kind == "input" and (name, variable.name) not in connected:
            if variable.name not in fmu.field_of:
                continue
            kind = "parameter"
        connector = ET.SubElement(connectors, qname(SSD, "Connector"), {"name": variable.name, "kind": kind})
        typed = ET.SubElement(connector, qname(SSC, variable.type))
        unit = fmu.units.get(variable.name)
        if variable.type == "Real" and unit:
            units.setdefault(unit, _unit_definition(fmu, unit))
            typed.set("unit", unit)
    if fmu.settings:
        element.append(_parameter_binding(name, fmu))
    if spec.period is not None:
        annotations = ET.SubElement(element, qname(SSD, "Annotations"))
        annotation = ET.SubElement(annotations, qname(SSC, "Annotation"), {"type": OSP_TYPE})
        ET.SubElement(annotation, qname(OSP, "StepSizeHint"), {"value": xml_value(spec.period)})
    return element


def _parameter_binding(name, fmu) -> ET.Element:
    """ssd:ParameterBindings with the component's parameters and start values inline."""
    bindings = ET.Element(qname(SSD, "ParameterBindings"))
    binding = ET.SubElement(bindings, qname(SSD, "ParameterBinding"))
    values = ET.SubElement(binding, qname(SSD, "ParameterValues"))
    parameter_set = ET.SubElement(values, qname(SSV, "ParameterSet"), {"version": "1.0", "name": name})
    parameters = ET.SubElement(parameter_set, qname(SSV, "Parameters"))
    for variable, value in fmu.settings:
        _parameter(parameters, variable, fmu.variables[variable].type, value)
    return bindings


def _parameter(parameters: ET.Element, name: str, kind: str, value) -> None:
    """One ssv:Parameter with its typed value."""
    parameter = ET.SubElement(parameters, qname(SSV, "Parameter"), {"name": name})
    kind = "Integer" if kind == "Enumeration" else kind
    ET.SubElement(parameter, qname(SSV, kind), {"value": xml_value(value)})


def _unit_definition(fmu, unit: str):
    """The FMU's definition of a unit (None when it has none)."""
    for definition in fmu.md.unitDefinitions:
        if definition.name == unit:
            return definition.baseUnit
    return None


def _units(root: ET.Element, units: dict) -> None:
    """ssd:Units: each unit the connectors use, with the FMU's base-unit exponents."""
    element = ET.SubElement(root, qname(SSD, "Units"))
    for name in sorted(units):
        unit = ET.SubElement(element, qname(SSC, "Unit"), {"name": name})
        base = ET.SubElement(unit, qname(SSC, "BaseUnit"))
        definition = units[name]
        for exponent in ("kg", "m", "s", "A", "K", "mol", "cd", "rad"):
            value = getattr(definition, exponent, 0) if definition is not None else 0
            if value:
                base.set(exponent, str(int(value)))
        for attribute, default in (("factor", 1.0), ("offset", 0.0)):
            value = getattr(definition, attribute, default) if definition is not None else default
            if value is not None and float(value) != default:
                base.set(attribute, xml_value(float(value)))


def _experiment(root: ET.Element, document: dict, scenario) -> None:
    """ssd:DefaultExperiment with the base step (OSP) and the scenario's other fields."""
    time = scenario.time
    experiment = ET.SubElement(root, qname(SSD, "DefaultExperiment"), {
        "startTime": xml_value(float(time.start)), "stopTime": xml_value(float(time.stop))})
    annotations = ET.SubElement(experiment, qname(SSD, "Annotations"))
    osp = ET.SubElement(annotations, qname(SSC, "Annotation"), {"type": OSP_TYPE})
    algorithm = ET.SubElement(osp, qname(OSP, "Algorithm"))
    ET.SubElement(algorithm, qname(OSP, "FixedStepAlgorithm"), {"baseStepSize": xml_value(float(time.step))})
    rest = {k: v for k, v in document.items() if k not in WRITTEN}
    if rest:
        ours = ET.SubElement(annotations, qname(SSC, "Annotation"), {"type": COSIM_TYPE})
        fields = ET.SubElement(ours, qname(COSIM, "Fields"))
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
                if isinstance(path, ET.Element):  # a parameter set written here
                    ET.indent(path, space="  ")
                    archive.writestr(member, ET.tostring(path, encoding="UTF-8", xml_declaration=True))
                elif member not in written:
                    archive.write(path, member)
                    written.add(member)
        os.replace(partial, out)
    except OSError as err:
        partial.unlink(missing_ok=True)
        raise ScenarioError("--out", f"cannot write {out}: {err.strerror or err}", "command line") from None
