"""The InitialUnknowns of every FMU's ModelStructure follow the FMI standard's rules.

Read from each archive's modelDescription.xml alone (not from the model tables that wrote it),
for the FMUs of fmus/dist/ and the exported family of fmus/dist/exported/, FMI 2.0 and 3.0.

FMI 3.0, section 2.4.8 (Model Structure), and FMI 2.0, section 2.2.8, say:

- The InitialUnknowns are exactly the outputs with initial approx or calculated, the calculated
  parameters, and the continuous-time states and their derivatives with initial approx or
  calculated; each once (FMI 2.0: in the order of their index).
- An InitialUnknown's dependencies are knowns of Initialization Mode: inputs, the independent
  variable, parameters and constants (which carry a start value), and variables with initial
  exact or approx. Never an unknown of Initialization Mode, so never the variable itself.
  (FMI 2.0: each dependency an existing index, ascending.) No dependencies attribute means
  "depends on every known", which is always allowed.
- dependenciesKind, when present, has one entry per dependency, and in Initialization Mode
  only dependent or constant.
"""

from __future__ import annotations

import zipfile
from dataclasses import dataclass
from pathlib import Path
from xml.etree import ElementTree

import pytest

from conftest import DIST, MODELS, PLANTS

KNOWN_CAUSALITIES = {"input", "independent", "parameter", "structuralParameter"}
INIT_KINDS = {"dependent", "constant"}
# FMI 2.0 and 3.0, Table "initial": the default by causality and variability when omitted.
DEFAULT_INITIAL = {"parameter": "exact", "structuralParameter": "exact",
                   "calculatedParameter": "calculated", "output": "calculated",
                   "local": "calculated"}


@dataclass
class Variable:
    key: int            # FMI 2.0: 1-based index; FMI 3.0: value reference
    name: str
    causality: str
    variability: str
    initial: str | None
    derivative_of: int | None   # the key of the state this variable is the derivative of


def fmus() -> list[Path]:
    """Every FMU archive the build writes (make fmus exported)."""
    return ([DIST / f"{m}.fmu" for m in MODELS] + [DIST / "fmi3" / f"{m}.fmu" for m in MODELS]
            + [DIST / "exported" / f"{m}.fmu" for m in PLANTS]
            + [DIST / "exported" / "fmi3" / f"{m}.fmu" for m in PLANTS])


def description(path: Path) -> ElementTree.Element:
    if not path.exists():
        pytest.fail(f"{path} is missing: run `make fmus`")
    with zipfile.ZipFile(path) as archive:
        return ElementTree.fromstring(archive.read("modelDescription.xml"))


def initial_of(causality: str, variability: str, initial: str | None) -> str | None:
    """The effective initial attribute (inputs and the independent variable have none)."""
    if initial is not None or causality in ("input", "independent"):
        return initial
    if variability == "constant":
        return "exact"
    return DEFAULT_INITIAL.get(causality)


def variables_2(root) -> dict[int, Variable]:
    result = {}
    for index, sv in enumerate(root.find("ModelVariables").findall("ScalarVariable"), start=1):
        causality = sv.get("causality", "local")
        variability = sv.get("variability", "continuous")
        real = sv.find("Real")
        derivative = real.get("derivative") if real is not None else None
        result[index] = Variable(index, sv.get("name"), causality, variability,
                                 initial_of(causality, variability, sv.get("initial")),
                                 int(derivative) if derivative else None)
    return result


def variables_3(root) -> dict[int, Variable]:
    result = {}
    for v in root.find("ModelVariables"):
        causality = v.get("causality", "local")
        variability = v.get("variability", "continuous")
        derivative = v.get("derivative")
        result[int(v.get("valueReference"))] = Variable(
            int(v.get("valueReference")), v.get("name"), causality, variability,
            initial_of(causality, variability, v.get("initial")),
            int(derivative) if derivative else None)
    return result


def unknowns(root, version: str) -> tuple[list, list, list]:
    """(outputs, derivatives, initial unknowns) as (key, dependencies, kinds) triples."""
    structure = root.find("ModelStructure")

    def triple(element, key: str):
        deps, kinds = element.get("dependencies"), element.get("dependenciesKind")
        return (int(element.get(key)), None if deps is None else [int(d) for d in deps.split()],
                None if kinds is None else kinds.split())

    if version == "2.0":
        def listed(tag):
            block = structure.find(tag)
            return [] if block is None else [triple(u, "index") for u in block.findall("Unknown")]
        return listed("Outputs"), listed("Derivatives"), listed("InitialUnknowns")
    return tuple([triple(u, "valueReference") for u in structure.findall(tag)]
                 for tag in ("Output", "ContinuousStateDerivative", "InitialUnknown"))


def initial_unknown_errors(root) -> list[str]:
    """Every breach of the InitialUnknown rules, one line each."""
    version = root.get("fmiVersion")[:3]
    variables = variables_2(root) if version == "2.0" else variables_3(root)
    outputs, derivatives, initial = unknowns(root, version)
    states = {variables[d].derivative_of for d, _, _ in derivatives}
    calculated = {"approx", "calculated"}
    required = ({k for k, v in variables.items() if v.causality == "output" and v.initial in calculated}
                | {k for k, v in variables.items() if v.causality == "calculatedParameter"}
                | {k for k in states | {d for d, _, _ in derivatives} if variables[k].initial in calculated})
    listed = [k for k, _, _ in initial]
    errors = []
    if set(listed) != required or len(listed) != len(set(listed)):
        errors.append(f"InitialUnknowns {sorted(listed)}: the standard requires {sorted(required)}, each once")
    if version == "2.0" and listed != sorted(listed):
        errors.append(f"InitialUnknowns {listed}: not in the order of their index")
    for key, deps, kinds in initial:
        name = variables[key].name if key in variables else key
        for d in deps or []:
            v = variables.get(d)
            if v is None:
                errors.append(f"InitialUnknown {key} ({name}): dependency {d} is no variable")
            elif d == key:
                errors.append(f"InitialUnknown {key} ({name}) depends on itself")
            elif d in required or not (v.causality in KNOWN_CAUSALITIES or v.variability == "constant"
                                       or v.initial in ("exact", "approx")):
                errors.append(f"InitialUnknown {key} ({name}): dependency {d} ({v.name}, "
                              f"{v.causality}, initial {v.initial}) is not known in Initialization Mode")
        if version == "2.0" and deps is not None and deps != sorted(set(deps)):
            errors.append(f"InitialUnknown {key} ({name}): dependencies {deps} not ascending and unique")
        if kinds is not None and (deps is None or len(kinds) != len(deps) or set(kinds) - INIT_KINDS):
            errors.append(f"InitialUnknown {key} ({name}): dependenciesKind {kinds} does not match "
                          f"{deps} or is not dependent/constant")
    return errors


@pytest.mark.parametrize("path", fmus(), ids=lambda p: str(p.relative_to(DIST)))
def test_initial_unknowns_follow_the_standard(path):
    errors = initial_unknown_errors(description(path))
    assert errors == [], f"{path.name}:\n" + "\n".join(errors)


HEAD_3 = """<fmiModelDescription fmiVersion="3.0"><ModelVariables>
  <Float64 name="time" valueReference="0" causality="independent"/>
  <Float64 name="u" valueReference="1" causality="input" start="0"/>
  <Float64 name="k" valueReference="2" causality="parameter" variability="fixed" start="1"/>
  <Float64 name="x" valueReference="3" initial="calculated"/>
  <Float64 name="der(x)" valueReference="4" derivative="3"/>
  <Float64 name="y" valueReference="5" causality="output"/>
</ModelVariables><ModelStructure>
  <Output valueReference="5" dependencies="1 3"/>
  <ContinuousStateDerivative valueReference="4" dependencies="3"/>
"""


@pytest.mark.parametrize("unknowns, expected", [
    ('<InitialUnknown valueReference="3" dependencies="1 2"/><InitialUnknown valueReference="4"/>'
     '<InitialUnknown valueReference="5" dependencies="0 1 2"/>', []),
    ('<InitialUnknown valueReference="3" dependencies="3"/><InitialUnknown valueReference="4"/>'
     '<InitialUnknown valueReference="5"/>', ["depends on itself"]),
    ('<InitialUnknown valueReference="3"/><InitialUnknown valueReference="4"/>'
     '<InitialUnknown valueReference="5" dependencies="1 3"/>', ["dependency 3 (x, local, initial calculated)"]),
    ('<InitialUnknown valueReference="3"/><InitialUnknown valueReference="5"/>', ["the standard requires [3, 4, 5]"]),
    ('<InitialUnknown valueReference="3"/><InitialUnknown valueReference="4"/>'
     '<InitialUnknown valueReference="5" dependencies="1" dependenciesKind="fixed"/>', ["dependenciesKind"]),
])
def test_the_rules_find_each_breach(unknowns, expected):
    """The checker itself, on small descriptions: a valid one, and one breach of each rule."""
    errors = initial_unknown_errors(ElementTree.fromstring(HEAD_3 + unknowns + "</ModelStructure></fmiModelDescription>"))
    assert len(errors) == len(expected) and all(e in line for e, line in zip(expected, errors)), errors
