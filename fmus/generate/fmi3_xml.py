"""fmi3/modelDescription.xml and fmi3/buildDescription.xml: those of the FMI 3.0 twin."""

from __future__ import annotations

from .markup import GENERATION_TOOL, attrs, described, unit_definitions
from .model import FMI3_BOOLEAN_VR_BASE, FMI3_TIME_VR, Model, Scalar, expand
from .units import number


def fmi3_vr(s: Scalar) -> int:
    return s.vr + FMI3_BOOLEAN_VR_BASE if s.type == "Boolean" else s.vr


def dependencies_3(model: Model, s: Scalar) -> str | None:
    """Value references this output or derivative depends on; a state depends on itself."""
    if s.state:
        return str(fmi3_vr(s))
    if s.depends is None:
        return None
    return " ".join(str(fmi3_vr(d)) for d in sorted({d.index: d for ref in s.depends
                                                      for d in expand(model, ref)}.values(),
                                                     key=lambda d: d.index))


def type_name_3(unit: str, display_unit: str | None) -> str:
    """The Float64Type that carries a unit (and display unit) in the FMI 3.0 description."""
    return unit if display_unit is None else f"{unit}:{display_unit}"


def type_definitions_3(model: Model) -> list[str]:
    """One Float64Type per unit and display unit. Variables refer to them by declaredType rather
    than carry unit themselves, as the Reference FMUs do: fmi-sim 0.7.0 refuses a unit on a
    Float64 variable ('unknown field "unit" in element "FmiFloat64"')."""
    kinds = sorted({(s.unit, s.display_unit) for s in model.by_type("Real")} | {("s", None)},
                   key=lambda k: (k[0], k[1] or ""))
    return ["  <TypeDefinitions>",
            *(f"    <Float64Type{attrs(name=type_name_3(u, d), unit=u, displayUnit=d)}/>" for u, d in kinds),
            "  </TypeDefinitions>"]


def variable_3(model: Model, s: Scalar) -> str:
    common = dict(name=s.name, valueReference=fmi3_vr(s), description=described(s),
                  causality=s.causality, variability=s.variability, initial=s.initial)
    if s.type == "Boolean":
        return f"    <Boolean{attrs(**common, start=None if s.start is None else str(s.start).lower())}/>"
    return "    <Float64" + attrs(
        **common, declaredType=type_name_3(s.unit, s.display_unit),
        min=None if s.min is None else number(s.min), max=None if s.max is None else number(s.max),
        start=None if s.start is None else number(s.start),
        derivative=fmi3_vr(model.scalar(s.der)) if s.der else None) + "/>"


def model_structure_3(model: Model) -> list[str]:
    outputs = [s for s in model.scalars if s.causality == "output"]
    derivatives = [model.derivative_of(s) for s in model.states()]
    initial = [s for s in model.scalars if s in (*outputs, *model.states(), *derivatives)
               and s.initial in ("approx", "calculated")]
    lines = ["  <ModelStructure>"]
    lines += [f"    <Output{attrs(valueReference=fmi3_vr(s), dependencies=dependencies_3(model, s))}/>"
              for s in outputs]
    lines += [f"    <ContinuousStateDerivative{attrs(valueReference=fmi3_vr(s), dependencies=dependencies_3(model, s))}/>"
              for s in derivatives]
    # An InitialUnknown lists no dependencies, that is, it depends on every known of
    # Initialization Mode (FMI 3.0, 2.4.8): the runtime lists above name states, which are
    # unknown there when calculated, and leave out the parameters, which are known there.
    lines += [f"    <InitialUnknown{attrs(valueReference=fmi3_vr(s))}/>" for s in initial]
    return lines + ["  </ModelStructure>"]


def model_description_3(model: Model, date: str | None) -> str:
    capabilities = attrs(canGetAndSetFMUState="true", canSerializeFMUState="true")
    experiment = {k: number(v) for k, v in model.experiment.items()}
    units = unit_definitions(model, extra=("s",))
    time = (f"    <Float64{attrs(name='time', valueReference=FMI3_TIME_VR, description='simulation time', causality='independent', variability='continuous', declaredType='s')}/>")
    return "\n".join([
        '<?xml version="1.0" encoding="UTF-8"?>',
        "<fmiModelDescription" + attrs(
            fmiVersion="3.0", modelName=model.model_name, instantiationToken=model.guid,
            description=model.description, author=model.metadata["author"],
            version=model.metadata["version"], copyright=model.metadata["copyright"],
            license=model.metadata["license"], generationTool=GENERATION_TOOL,
            generationDateAndTime=date, variableNamingConvention="structured") + ">",
        *([f"  <ModelExchange{attrs(modelIdentifier=model.identifier, needsCompletedIntegratorStep='false')}"
           f"{capabilities}/>"] if "ModelExchange" in model.interfaces else []),
        *([f"  <CoSimulation{attrs(modelIdentifier=model.identifier, canHandleVariableCommunicationStepSize='true', hasEventMode='false')}"
           f"{capabilities}/>"] if "CoSimulation" in model.interfaces else []),
        *units,
        *type_definitions_3(model),
        "  <LogCategories>",
        '    <Category name="logStatusError" description="Errors: the call, the variable and the value"/>',
        "  </LogCategories>",
        f"  <DefaultExperiment{attrs(**experiment)}/>",
        "  <ModelVariables>", time, *(variable_3(model, s) for s in model.scalars), "  </ModelVariables>",
        *model_structure_3(model),
        "</fmiModelDescription>", "",
    ])


def build_description_3(model: Model) -> str:
    return "\n".join([
        '<?xml version="1.0" encoding="UTF-8"?>',
        '<fmiBuildDescription fmiVersion="3.0">',
        f'  <BuildConfiguration{attrs(modelIdentifier=model.identifier, description="the whole FMU is the one translation unit fmu3.c")}>',
        '    <SourceFileSet language="C99">',
        '      <SourceFile name="fmu3.c"/>',
        "    </SourceFileSet>",
        '    <Library name="m" description="the C math library (POSIX platforms)"/>',
        "  </BuildConfiguration>",
        "</fmiBuildDescription>", "",
    ])

