"""A scenario of FMUs written as an SSP 1.0 archive (:mod:`cosim.engine.ssp_read` reads it back).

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
from .ssp_read import (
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
        # An input nothing drives is not exposed: it keeps the value of the parameter set
        # (FMPy's SSP simulation would otherwise set it to 0.0 at every step).
        if kind == "input" and (name, variable.name) not in connected:
            continue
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
        parameter = ET.SubElement(parameters, qname(SSV, "Parameter"), {"name": variable})
        kind = fmu.variables[variable].type
        kind = "Integer" if kind == "Enumeration" else kind
        ET.SubElement(parameter, qname(SSV, kind), {"value": xml_value(value)})
    return bindings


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
                if member not in written:
                    archive.write(path, member)
                    written.add(member)
        os.replace(partial, out)
    except OSError as err:
        partial.unlink(missing_ok=True)
        raise ScenarioError("--out", f"cannot write {out}: {err.strerror or err}", "command line") from None
