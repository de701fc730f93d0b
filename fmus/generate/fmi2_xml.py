"""modelDescription.xml: the FMI 2.0 model description."""

from __future__ import annotations

from .markup import GENERATION_TOOL, attrs, described, unit_definitions
from .model import Model, Scalar, expand
from .units import number


def dependencies(model: Model, s: Scalar) -> str | None:
    """Indexes this output or derivative depends on; a state depends on itself."""
    if s.state:
        return str(s.index)
    if s.depends is None:
        return None
    indexes = sorted({d.index for ref in s.depends for d in expand(model, ref)})
    return " ".join(map(str, indexes))



def scalar_variable_2(model: Model, s: Scalar) -> list[str]:
    head = attrs(name=s.name, valueReference=s.vr, description=described(s),
                 causality=s.causality, variability=s.variability, initial=s.initial)
    if s.type == "Boolean":
        body = f"<Boolean{attrs(start=None if s.start is None else str(s.start).lower())}/>"
    else:
        body = "<Real" + attrs(
            unit=s.unit, displayUnit=s.display_unit,
            derivative=model.scalar(s.der).index if s.der else None,
            min=None if s.min is None else number(s.min),
            max=None if s.max is None else number(s.max),
            start=None if s.start is None else number(s.start)) + "/>"
    return [f"    <!-- {s.index} --><ScalarVariable{head}>", f"      {body}", "    </ScalarVariable>"]


def model_structure_2(model: Model) -> list[str]:
    outputs = [s for s in model.scalars if s.causality == "output"]
    derivatives = [model.derivative_of(s) for s in model.states()]
    initial = sorted({s.index for s in [*outputs, *model.states(), *derivatives]
                      if s.initial in ("approx", "calculated")})

    def unknown(s: Scalar) -> str:
        return f"      <Unknown{attrs(index=s.index, dependencies=dependencies(model, s))}/>"

    lines = ["  <ModelStructure>"]
    if outputs:
        lines += ["    <Outputs>", *map(unknown, outputs), "    </Outputs>"]
    if derivatives:
        lines += ["    <Derivatives>", *map(unknown, derivatives), "    </Derivatives>"]
    if initial:
        lines += ["    <InitialUnknowns>", *(f"      <Unknown index=\"{i}\"/>" for i in initial),
                  "    </InitialUnknowns>"]
    return lines + ["  </ModelStructure>"]


SOURCE_FILES = ("fmu2.c",)  # includes variables.c, model.c, dop853.c, fmi2_glue.c


def model_description_2(model: Model, date: str | None) -> str:
    capabilities = attrs(canNotUseMemoryManagementFunctions="false", canGetAndSetFMUstate="true",
                         canSerializeFMUstate="true", providesDirectionalDerivative="false")
    sources = "<SourceFiles>" + "".join(f"<File name=\"{f}\"/>" for f in SOURCE_FILES) + "</SourceFiles>"
    experiment = {k: number(v) for k, v in model.experiment.items()}
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        "<fmiModelDescription" + attrs(
            fmiVersion="2.0", modelName=model.model_name, guid=model.guid,
            description=model.description, author=model.metadata["author"],
            version=model.metadata["version"], copyright=model.metadata["copyright"],
            license=model.metadata["license"], generationTool=GENERATION_TOOL,
            generationDateAndTime=date, variableNamingConvention="structured",
            numberOfEventIndicators=model.event_indicators) + ">",
        *([f"  <ModelExchange{attrs(modelIdentifier=model.identifier, completedIntegratorStepNotNeeded='true')}"
           f"{capabilities}>", f"    {sources}", "  </ModelExchange>"]
          if "ModelExchange" in model.interfaces else []),
        *(["  <CoSimulation" + attrs(
            modelIdentifier=model.identifier, canHandleVariableCommunicationStepSize="true",
            canInterpolateInputs="false", maxOutputDerivativeOrder="0",
            canRunAsynchronuously="false") + f"{capabilities}>", f"    {sources}", "  </CoSimulation>"]
          if "CoSimulation" in model.interfaces else []),
        *unit_definitions(model),
        "  <LogCategories>",
        '    <Category name="logStatusError" description="Errors: the call, the variable and the value"/>',
        "  </LogCategories>",
        f"  <DefaultExperiment{attrs(**experiment)}/>",
        "  <ModelVariables>",
        *(line for s in model.scalars for line in scalar_variable_2(model, s)),
        "  </ModelVariables>",
        *model_structure_2(model),
        "</fmiModelDescription>", "",
    ]
    return "\n".join(lines)

