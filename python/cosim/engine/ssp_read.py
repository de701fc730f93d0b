"""SSP 1.0 (System Structure and Parameterization) archives read as scenario documents.

:func:`read_document` turns an ``.ssp`` archive (or a bare ``.ssd`` with its FMUs beside it)
into the raw scenario document a YAML file gives, so that the one run path
(:mod:`cosim.engine.run`) runs it: ``cosim run``, ``cosim validate`` and campaigns take an
``.ssp`` wherever they take a scenario. SSP files written by other tools are read as far as
the master can run them; anything it cannot (subsystems, signal dictionaries, connection
transformations, parameter mappings, connections to the system's own connectors, ...) is
refused with one line naming the element.

The names and namespaces of the format are defined once in :mod:`cosim.engine.ssp_names`;
:mod:`cosim.engine.ssp_export` writes archives this module reads back.
"""

from __future__ import annotations

import json
import re
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path, PurePosixPath

from . import cache
from .errors import ScenarioError
from .fmu_archive import inflation_problem
from .settings import INDEXED, is_whole_array, join_arrays
from .ssp_names import (
    COSIM, COSIM_TYPE, FMU_TYPE, OSP, OSP_TYPE, PARAMETER_SET_TYPE, PREFIXES, SSC, SSD, SSD_NAME, SSV,
    SUFFIXES, qname,
)


def is_ssp(path) -> bool:
    """True for a file the SSP reader takes (``.ssp`` archive or ``.ssd``)."""
    return Path(path).suffix.lower() in SUFFIXES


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
            too_much = inflation_problem(self.archive, {SSD_NAME})
            if too_much:
                raise ScenarioError("", f"{SSD_NAME} {too_much}", str(self.path))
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
            too_much = inflation_problem(self.archive, {str(relative)})
            if too_much:
                raise ScenarioError("", f"{where} source='{source}' {too_much}", str(self.path))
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
    """An element named as in the file: ``ssd:Component 'plant'``."""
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
        self.bound = {}

    def refuse(self, element, what: str):
        """Raise the one-line error of an unsupported feature."""
        raise ScenarioError("", f"{_label(element)}: {what}", str(self.path))

    def document(self, root) -> dict:
        """name, description, time, components, connections, and the annotation's fields."""
        if root.tag != qname(SSD, "SystemStructureDescription"):
            raise ScenarioError("", f"not an SSP 1.0 system structure description (root element "
                                    f"{_tag(root)})", str(self.path))
        if root.get("version") != "1.0":
            self.refuse(root, f"version '{root.get('version')}': only SSP 1.0 is supported")
        system = root.find(qname(SSD, "System"))
        if system is None:
            self.refuse(root, "has no ssd:System")
        document = {"name": root.get("name") or system.get("name") or self.path.stem}
        if system.get("description"):
            document["description"] = system.get("description")
        document.update(self.experiment(root.find(qname(SSD, "DefaultExperiment"))))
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
        for annotation in element.findall(f"{qname(SSD, 'Annotations')}/{qname(SSC, 'Annotation')}"):
            if annotation.get("type") == OSP_TYPE:
                time.update(self.osp_algorithm(annotation))
            elif annotation.get("type") == COSIM_TYPE:
                fields = self.cosim_fields(annotation)
        return {"time": time, **fields}

    def osp_algorithm(self, annotation) -> dict:
        """The base step of libcosim's fixed-step algorithm annotation."""
        algorithm = annotation.find(qname(OSP, "Algorithm"))
        if algorithm is None:
            return {}
        for child in algorithm:
            if child.tag != qname(OSP, "FixedStepAlgorithm"):
                self.refuse(child, "only osp:FixedStepAlgorithm is supported")
            if child.get("baseStepSize") is not None:
                return {"step": self.real(child, "baseStepSize")}
        return {}

    def cosim_fields(self, annotation) -> dict:
        """The scenario fields SSP has no element for (JSON)."""
        fields = annotation.find(qname(COSIM, "Fields"))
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
        """What the master cannot run: subsystems, signal dictionaries."""
        elements = system.find(qname(SSD, "Elements"))
        for child in ([] if elements is None else list(elements)):
            if child.tag == qname(SSD, "System"):
                self.refuse(child, "a subsystem: not supported (flatten it into one system)")
            if child.tag != qname(SSD, "Component"):
                self.refuse(child, "not supported (only ssd:Component elements)")
        if system.find(qname(SSD, "SignalDictionaries")) is not None:
            self.refuse(system.find(qname(SSD, "SignalDictionaries")), "signal dictionaries are not supported")

    def components(self, system) -> dict:
        """Instance name -> {fmu, period, parameters, start}."""
        elements = system.findall(f"{qname(SSD, 'Elements')}/{qname(SSD, 'Component')}")
        names = set()
        for element in elements:
            name = element.get("name")
            if not name:
                self.refuse(element, "has no name (the attribute name is required)")
            if name in names:
                self.refuse(element, "is given twice")
            names.add(name)
        self.bound = self.system_values(system, names)
        out = {element.get("name"): self.component(element) for element in elements}
        if not out:
            self.refuse(system, "has no components")
        return out

    def system_values(self, system, names) -> dict[str, list[tuple[str, object]]]:
        """Component -> (variable, value) of the system's bindings, whose parameters are named
        ``component.variable``."""
        out = {}
        for name, value in self.parameter_values(system):
            component, dot, variable = name.partition(".")
            if not dot or component not in names:
                self.refuse(system, f"parameter '{name}' of the system's bindings names no "
                                    "component (write component.variable)")
            out.setdefault(component, []).append((variable, value))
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
        values = self.merged(element, self.bound.get(element.get("name"), []),
                             self.parameter_values(element))
        if values:
            parameters, start = _split_settings(values, variables)
            if parameters:
                component["parameters"] = parameters
            if start:
                component["start"] = start
        return component

    def step_size_hint(self, element):
        """libcosim's osp:StepSizeHint of a component (its period), or None."""
        for annotation in element.findall(f"{qname(SSD, 'Annotations')}/{qname(SSC, 'Annotation')}"):
            if annotation.get("type") == OSP_TYPE:
                hint = annotation.find(qname(OSP, "StepSizeHint"))
                if hint is not None:
                    return self.real(hint, "value")
        return None

    def merged(self, element, outer, inner) -> list[tuple[str, object]]:
        """A component's values from the system's bindings and its own; a variable bound in
        both must have one value."""
        own = dict(inner)
        for variable, value in outer:
            if variable in own and own[variable] != value:
                self.refuse(element, f"'{variable}' is bound to {own[variable]!r} and, by the "
                                     f"system, to {value!r}")
        return [(v, x) for v, x in outer if v not in own] + list(inner)

    def parameter_values(self, element) -> list[tuple[str, object]]:
        """(variable, value) of the component's parameter bindings, in order."""
        values = []
        for binding in element.findall(f"{qname(SSD, 'ParameterBindings')}/{qname(SSD, 'ParameterBinding')}"):
            if binding.get("prefix"):
                self.refuse(binding, f"prefix '{binding.get('prefix')}' is not supported")
            if binding.find(qname(SSD, "ParameterMapping")) is not None:
                self.refuse(binding.find(qname(SSD, "ParameterMapping")), "parameter mappings are not supported")
            if binding.get("type", PARAMETER_SET_TYPE) != PARAMETER_SET_TYPE:
                self.refuse(binding, f"type '{binding.get('type')}': only SSV parameter sets are supported")
            for parameter_set in self.parameter_sets(element, binding):
                values.extend(self.parameters(parameter_set))
        return values

    def parameter_sets(self, component, binding) -> list:
        """The ssv:ParameterSet of a binding: inline, or the .ssv file it names."""
        if binding.get("source") is None:
            return binding.findall(f"{qname(SSD, 'ParameterValues')}/{qname(SSV, 'ParameterSet')}")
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
        if root.tag != qname(SSV, "ParameterSet"):
            self.refuse(binding, f"source='{source}' is not an ssv:ParameterSet")
        return [root]

    def parameters(self, parameter_set) -> list[tuple[str, object]]:
        """(name, value) of each ssv:Parameter."""
        out = []
        for parameter in parameter_set.findall(f"{qname(SSV, 'Parameters')}/{qname(SSV, 'Parameter')}"):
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
        for element in system.findall(f"{qname(SSD, 'Connections')}/{qname(SSD, 'Connection')}"):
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
    ``body.mass`` -> ``{"body": {"mass": ...}}``, as a scenario file writes them."""
    joined = join_arrays(pairs, variables)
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
        if (n > 1 and is_whole_array(a.group(1), n, variables.get(src, {}))
                and is_whole_array(b.group(1), n, variables.get(dst, {}))):
            out.append(f"{src}.{a.group(1)} -> {dst}.{b.group(1)}")
            i += n
        else:
            out.append(f"{src}.{src_var} -> {dst}.{dst_var}")
            i += 1
    return out
