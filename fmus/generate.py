"""Everything an FMU says about its variables, written from the one table of its model.

Each model folder fmus/<Model>/ holds model.toml (the table: names, value references, units,
start values, bounds, dependencies) and model.c (the equations). From model.toml this script
writes, into a build folder:

- config.h: the GUID, the sizes and one enum constant per value reference (VR_q1, VB_stuck1);
- variables.c: the C variable table that the FMI glue checks every call against;
- modelDescription.xml: the FMI 2.0 model description;
- fmi3/modelDescription.xml and fmi3/buildDescription.xml: those of the FMI 3.0 twin;

and the variable tables of docs/models.md (between the markers it finds there).

    python fmus/generate.py build fmus/TwoLinkArm fmus/build/TwoLinkArm/gen 2026-12-15T02:57:13Z
    python fmus/generate.py docs docs/models.md fmus/TwoLinkArm fmus/HarmonicDrive ...
    python fmus/generate.py docs --check docs/models.md fmus/TwoLinkArm ...

GENERATION_DATE (generationDateAndTime) is the date of the last commit that changed fmus/, the
Makefile or pyproject.toml (the Makefile's FMU_INPUTS), so that a rebuild writes the same files
until one of those changes; fmus/fmus.toml gives author, copyright and license, pyproject.toml
the version. The format of model.toml is described in fmus/README.md. A malformed table stops with one
line naming the file, the variable and the field, and exit code 2.
"""

from __future__ import annotations

import re
import sys
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from xml.sax.saxutils import quoteattr

CAUSALITIES = ("parameter", "input", "output", "local")
TYPES = ("Real", "Boolean")
INITIALS = ("exact", "approx", "calculated")
BASE_UNITS = ("kg", "m", "s", "A", "K", "mol", "cd", "rad")
# Derived SI units as exponents of BASE_UNITS.
DERIVED_UNITS = {
    "N": {"kg": 1, "m": 1, "s": -2},
    "J": {"kg": 1, "m": 2, "s": -2},
    "W": {"kg": 1, "m": 2, "s": -3},
    "V": {"kg": 1, "m": 2, "s": -3, "A": -1},
    "Hz": {"s": -1},
}
GENERATION_TOOL = "AFTC co-simulation fmus/generate.py"
# FMI 3.0 value references: Float64 as in FMI 2.0, time and the Booleans above every Real.
FMI3_TIME_VR = 999
FMI3_BOOLEAN_VR_BASE = 1000
MODEL_KEYS = {"identifier", "modelName", "guid", "description", "aux", "eventIndicators", "interfaces"}
INTERFACES = ("ModelExchange", "CoSimulation")
VARIABLE_KEYS = {"name", "size", "vr", "type", "causality", "variability", "initial", "unit",
                 "displayUnit", "start", "min", "max", "above", "below", "state", "der", "depends",
                 "description"}
# Display units: (unit, displayUnit) -> factor, value in displayUnit = factor * value in unit.
DEG_PER_RAD = 57.29577951308232
DISPLAY_UNITS = {("rad", "deg"): DEG_PER_RAD, ("rad/s", "deg/s"): DEG_PER_RAD,
                 ("rad/s2", "deg/s2"): DEG_PER_RAD}


class TableError(Exception):
    """A malformed model table: the message names the file, the variable and the field."""


# --- the table --------------------------------------------------------------------------------


@dataclass
class Scalar:
    """One scalar variable of the FMU: an element of an array entry, or a scalar entry."""

    name: str
    vr: int
    type: str
    causality: str
    variability: str
    initial: str | None
    unit: str | None
    display_unit: str | None
    start: float | bool | None
    min: float | None
    max: float | None
    above: float | None
    below: float | None
    state: bool
    der: str | None       # name of the scalar this one is the time derivative of
    depends: list[str] | None
    description: str
    entry: "Entry"
    index: int = 0        # 1-based position in ModelVariables

    @property
    def c_name(self) -> str:
        """The enum constant's suffix: q[1] -> q1, der(tauLag[2]) -> derTauLag2,
        nominal.m1 -> nominal_m1."""
        inner = re.fullmatch(r"der\((.*)\)", self.name)
        base = self.name if not inner else "der" + inner.group(1)[0].upper() + inner.group(1)[1:]
        return re.sub(r"\[(\d+)\]", r"\1", base).replace(".", "_")


@dataclass
class Entry:
    """One [[variable]] of model.toml: a scalar or an array of `size` scalars."""

    name: str
    size: int | None
    description: str
    scalars: list[Scalar] = field(default_factory=list)


@dataclass
class Model:
    folder: Path
    identifier: str
    model_name: str
    guid: str
    description: str
    aux: int
    event_indicators: int
    interfaces: tuple
    experiment: dict
    entries: list[Entry]
    scalars: list[Scalar]
    metadata: dict = field(default_factory=dict)  # author, copyright, license, version

    def by_type(self, type_: str) -> list[Scalar]:
        return [s for s in self.scalars if s.type == type_]

    def states(self) -> list[Scalar]:
        return [s for s in self.scalars if s.state]

    def discrete_states(self) -> list[Scalar]:
        """The local Reals of discrete variability: a sampled model's states."""
        return [s for s in self.by_type("Real")
                if s.causality == "local" and s.variability == "discrete"]

    def derivative_of(self, state: Scalar) -> Scalar:
        return next(s for s in self.scalars if s.der == state.name)

    def scalar(self, name: str) -> Scalar:
        return next(s for s in self.scalars if s.name == name)


def load(folder: Path) -> Model:
    """The model table of fmus/<Model>/model.toml, checked."""
    path = folder / "model.toml"
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as exc:
        raise TableError(f"{path}: {exc}") from None
    where = str(path)
    head = data.get("model")
    if not isinstance(head, dict):
        raise TableError(f"{where}: [model] is missing")
    for key in head:
        if key not in MODEL_KEYS:
            raise TableError(f"{where}: model.{key}: unknown field")
    for key in ("identifier", "modelName", "guid", "description"):
        if not isinstance(head.get(key), str) or not head[key]:
            raise TableError(f"{where}: model.{key}: a non-empty string is required")
    if head["identifier"] != folder.name:
        raise TableError(f"{where}: model.identifier: {head['identifier']!r} differs from the "
                         f"folder name {folder.name!r}")
    entries, scalars = [], []
    for k, raw in enumerate(data.get("variable", [])):
        entry = _entry(raw, f"{where}: variable {k + 1}")
        entries.append(entry)
        scalars.extend(entry.scalars)
    for i, s in enumerate(scalars):
        s.index = i + 1
    model = Model(folder, head["identifier"], head["modelName"], head["guid"], head["description"],
                  _count(head, "aux", where), _count(head, "eventIndicators", where),
                  _interfaces(head, where),
                  _experiment(data.get("experiment", {}), where), entries, scalars)
    _check_model(model, where)
    model.metadata = project_metadata(folder.parent)
    return model


def project_metadata(fmus: Path) -> dict:
    """author, copyright and license of fmus/fmus.toml; version of pyproject.toml."""
    try:
        metadata = tomllib.loads((fmus / "fmus.toml").read_text(encoding="utf-8"))
        project = tomllib.loads((fmus.parent / "pyproject.toml").read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as exc:
        raise TableError(f"{exc}") from None
    for key in ("author", "copyright", "license"):
        if not isinstance(metadata.get(key), str):
            raise TableError(f"{fmus / 'fmus.toml'}: {key}: a string is required")
    return {**metadata, "version": project["project"]["version"]}


def _count(head: dict, key: str, where: str) -> int:
    value = head.get(key, 0)
    if not isinstance(value, int) or isinstance(value, bool) or value < 0:
        raise TableError(f"{where}: model.{key}: a non-negative integer is required")
    return value


def _interfaces(head: dict, where: str) -> tuple:
    """model.interfaces: the FMI interfaces the FMU declares (default both)."""
    value = head.get("interfaces", list(INTERFACES))
    if not (isinstance(value, list) and value and all(v in INTERFACES for v in value)):
        raise TableError(f"{where}: model.interfaces: a non-empty list of {', '.join(INTERFACES)} is required")
    return tuple(value)


def _experiment(raw: dict, where: str) -> dict:
    known = ("startTime", "stopTime", "stepSize", "tolerance")
    for key, value in raw.items():
        if key not in known:
            raise TableError(f"{where}: experiment.{key}: unknown field")
        if not isinstance(value, (int, float)) or isinstance(value, bool):
            raise TableError(f"{where}: experiment.{key}: a number is required")
    return raw


def _entry(raw: dict, where: str) -> Entry:
    for key in raw:
        if key not in VARIABLE_KEYS:
            raise TableError(f"{where}: {key}: unknown field")
    name = raw.get("name")
    if not isinstance(name, str) or not re.fullmatch(r"(der\()?[A-Za-z_]\w*(\.[A-Za-z_]\w*)*\)?", name):
        raise TableError(f"{where}: name: {name!r} is not an identifier (dotted for a record member) or der(identifier)")
    where = f"{where.rsplit(': ', 1)[0]}: {name}"
    size = raw.get("size")
    if size is not None and (not isinstance(size, int) or isinstance(size, bool) or size < 1):
        raise TableError(f"{where}: size: a positive integer is required")
    type_ = raw.get("type", "Real")
    causality = raw.get("causality")
    if type_ not in TYPES:
        raise TableError(f"{where}: type: {type_!r} is not one of {', '.join(TYPES)}")
    if causality not in CAUSALITIES:
        raise TableError(f"{where}: causality: {causality!r} is not one of {', '.join(CAUSALITIES)}")
    vr = raw.get("vr")
    if not isinstance(vr, int) or isinstance(vr, bool) or vr < 0:
        raise TableError(f"{where}: vr: a non-negative integer is required")
    description = raw.get("description")
    if not isinstance(description, str) or not description:
        raise TableError(f"{where}: description: a non-empty string is required")
    entry = Entry(name, size, description)
    n = size or 1
    starts = _per_element(raw.get("start"), n, type_, f"{where}: start")
    for i in range(n):
        element = f"{name}[{i + 1}]" if size else name
        if size and name.startswith("der("):
            element = f"der({name[4:-1]}[{i + 1}])"
        entry.scalars.append(_scalar(raw, element, vr + i, i + 1 if size else None, starts[i],
                                     type_, causality, entry, where))
    return entry


def _per_element(value, n: int, type_: str, where: str) -> list:
    values = value if isinstance(value, list) else [value] * n
    if len(values) != n:
        raise TableError(f"{where}: {len(values)} values for {n} elements")
    for v in values:
        ok = v is None or (isinstance(v, bool) if type_ == "Boolean"
                           else isinstance(v, (int, float)) and not isinstance(v, bool))
        if not ok:
            raise TableError(f"{where}: {v!r} is not a {type_}")
    return [float(v) if type_ == "Real" and v is not None else v for v in values]


def _number(raw: dict, key: str, where: str) -> float | None:
    value = raw.get(key)
    if value is None:
        return None
    if not isinstance(value, (int, float)) or isinstance(value, bool):
        raise TableError(f"{where}: {key}: a number is required")
    return float(value)


def _scalar(raw, name, vr, element, start, type_, causality, entry, where) -> Scalar:
    state = raw.get("state", False)
    default_variability = "fixed" if causality == "parameter" else "continuous"
    default_initial = {"parameter": "exact", "input": None}.get(
        causality, "exact" if state else "calculated")
    initial = raw.get("initial", default_initial)
    if initial is not None and initial not in INITIALS:
        raise TableError(f"{where}: initial: {initial!r} is not one of {', '.join(INITIALS)}")
    needs_start = causality in ("parameter", "input") or initial in ("exact", "approx")
    if needs_start and start is None:
        raise TableError(f"{where}: start: required for a {causality} with initial {initial}")
    if not needs_start and start is not None:
        raise TableError(f"{where}: start: a calculated variable takes no start value")
    der = raw.get("der")
    depends = raw.get("depends")
    if depends is not None and not (isinstance(depends, list) and all(isinstance(d, str) for d in depends)):
        raise TableError(f"{where}: depends: a list of variable names is required")

    def element_name(ref: str) -> str:
        return ref.replace("[i]", f"[{element}]") if element else ref

    unit = raw.get("unit")
    if type_ == "Real" and unit is None:
        raise TableError(f"{where}: unit: required for a Real (\"1\" if dimensionless)")
    if unit is not None:
        base_units(unit, f"{where}: unit")
    display_unit = raw.get("displayUnit")
    if display_unit is not None and (unit, display_unit) not in DISPLAY_UNITS:
        known = ", ".join(f"{d} for {u}" for u, d in DISPLAY_UNITS)
        raise TableError(f"{where}: displayUnit: {display_unit!r} for {unit!r}: known are {known}")
    description = entry.description.replace("{i}", str(element)) if element else entry.description
    return Scalar(
        name=name, vr=vr, type=type_, causality=causality,
        variability=raw.get("variability", default_variability), initial=initial, unit=unit,
        display_unit=display_unit,
        start=start, min=_number(raw, "min", where), max=_number(raw, "max", where),
        above=_number(raw, "above", where), below=_number(raw, "below", where),
        state=bool(state), der=(f"{der}[{element}]" if element else der) if der else None,
        depends=None if depends is None else [element_name(d) for d in depends],
        description=description, entry=entry)


def _check_model(model: Model, where: str) -> None:
    for s in model.by_type("Real"):
        if s.vr >= FMI3_TIME_VR:
            raise TableError(f"{where}: {s.name}: vr {s.vr}: Real value references must be below "
                             f"{FMI3_TIME_VR}, where FMI 3.0's time and Booleans begin")
    names = set()
    for s in model.scalars:
        if s.name in names:
            raise TableError(f"{where}: {s.name}: declared twice")
        names.add(s.name)
    for type_ in TYPES:
        seen: dict[int, str] = {}
        for s in model.by_type(type_):
            if s.vr in seen:
                raise TableError(f"{where}: {s.name}: {type_} value reference {s.vr} is also "
                                 f"{seen[s.vr]}'s")
            seen[s.vr] = s.name
    for s in model.scalars:
        refs = [*(s.depends or []), *([s.der] if s.der else [])]
        for ref in refs:
            if ref not in names and ref not in {e.name for e in model.entries}:
                raise TableError(f"{where}: {s.entry.name}: {ref} is not a variable of the model")
        if s.der and not model.scalar(s.der).state:
            raise TableError(f"{where}: {s.entry.name}: der: {s.der} is not a state")
    for s in model.states():
        if not any(d.der == s.name for d in model.scalars):
            raise TableError(f"{where}: {s.name}: a state needs a variable with der = "
                             f"\"{s.entry.name}\"")


def expand(model: Model, ref: str) -> list[Scalar]:
    """The scalars a dependency names: one element, or every element of an entry."""
    for entry in model.entries:
        if entry.name == ref:
            return entry.scalars
    return [model.scalar(ref)]


def base_units(unit: str, where: str = "unit") -> dict[str, int]:
    """Exponents of the SI base units of a Modelica unit string ("N.m.s/rad", "m/s2", "1")."""
    numerator, _, denominator = unit.partition("/")
    exponents: dict[str, int] = {}
    for part, sign in ((numerator, 1), (denominator, -1)):
        if part in ("", "1"):
            if part == "" and sign == 1:
                raise TableError(f"{where}: {unit!r} has no numerator")
            continue
        for factor in part.split("."):
            match = re.fullmatch(r"([A-Za-z]+)(-?\d+)?", factor)
            symbol = match.group(1) if match else None
            if symbol not in BASE_UNITS and symbol not in DERIVED_UNITS:
                raise TableError(f"{where}: {unit!r}: unknown unit factor {factor!r}")
            power = sign * int(match.group(2) or 1)
            for base, e in DERIVED_UNITS.get(symbol, {symbol: 1}).items():
                exponents[base] = exponents.get(base, 0) + power * e
    return {b: exponents[b] for b in BASE_UNITS if exponents.get(b)}


def number(x: float) -> str:
    """The shortest text that reads back as the same double."""
    return repr(float(x))


# --- C ----------------------------------------------------------------------------------------

C_KINDS = {"parameter": "VAR_PARAMETER", "input": "VAR_INPUT", "output": "VAR_OUTPUT",
           "local": "VAR_LOCAL"}


def c_kind(s: Scalar) -> str:
    """A state whose start value the user sets is VAR_STATE; a calculated one is read only."""
    if s.state and s.initial == "exact":
        return "VAR_STATE"
    return C_KINDS[s.causality]


def c_double(x: float | None, default: str) -> str:
    return default if x is None else number(x)


def config_h(model: Model) -> str:
    reals, booleans = model.by_type("Real"), model.by_type("Boolean")
    lines = [
        f"/* {model.identifier}: GUID, sizes and value references. Generated by fmus/generate.py",
        f" * from fmus/{model.identifier}/model.toml: edit that file, not this one. */",
        "#ifndef AFTC_CONFIG_H", "#define AFTC_CONFIG_H", "",
        f"#define MODEL_GUID \"{model.guid}\"", "",
        f"#define N_REALS {max((s.vr for s in reals), default=-1) + 1}",
        f"#define N_BOOLEANS {max((s.vr for s in booleans), default=-1) + 1}",
        f"#define N_STATES {len(model.states())}",
        f"#define N_DISCRETE {len(model.discrete_states())}",
        "/* the discrete states' value references, as an initializer (fmus/control/sampled.h) */",
        f"#define DISCRETE_VRS {{{', '.join(f'VR_{s.c_name}' for s in model.discrete_states()) or '0'}}}",
        f"#define N_EVENT_INDICATORS {model.event_indicators}",
        f"#define N_AUX {model.aux}", "",
        "/* FMI 3.0: value references are unique across types, so the Booleans and the independent",
        " * variable time take their own (the Float64 ones are the FMI 2.0 Real ones). */",
        f"#define VR3_TIME {FMI3_TIME_VR}",
        f"#define VR3_BOOLEAN_BASE {FMI3_BOOLEAN_VR_BASE}", "",
    ]
    for prefix, group in (("VR", reals), ("VB", booleans)):
        if group:
            lines.append("enum {")
            lines.extend(f"    {prefix}_{s.c_name} = {s.vr}," for s in group)
            lines.append("};")
    lines += ["", "#endif", ""]
    return "\n".join(lines)


def variables_c(model: Model) -> str:
    def real(s: Scalar) -> str:
        lo = s.min if s.min is not None else s.above
        hi = s.max if s.max is not None else s.below
        start = 0.0 if s.start is None else s.start
        return (f"    [VR_{s.c_name}] = {{\"{s.name}\", {c_kind(s)}, {number(start)}, "
                f"{c_double(lo, '-INFINITY')}, {c_double(hi, 'INFINITY')}, "
                f"{'true' if s.above is not None else 'false'}, "
                f"{'true' if s.below is not None else 'false'}}},")

    def boolean(s: Scalar) -> str:
        return f"    [VB_{s.c_name}] = {{\"{s.name}\", {c_kind(s)}, {'true' if s.start else 'false'}}},"

    states = model.states()
    reals, booleans = model.by_type("Real"), model.by_type("Boolean")
    state_vrs = ", ".join(f"VR_{s.c_name}" for s in states) or "0"
    der_vrs = ", ".join(f"VR_{model.derivative_of(s).c_name}" for s in states) or "0"
    return "\n".join([
        f"/* {model.identifier}: the variable table. Generated by fmus/generate.py from",
        f" * fmus/{model.identifier}/model.toml: edit that file, not this one. */",
        "#include <math.h>", "", "#include \"model.h\"", "",
        "static const RealVar REAL_VARS[N_REALS] = {", *map(real, reals), "};", "",
        "static const BoolVar BOOL_VARS[DIM(N_BOOLEANS)] = {",
        *(map(boolean, booleans) if booleans else ["    {0, VAR_UNUSED, false},"]), "};", "",
        f"static const unsigned STATE_VRS[DIM(N_STATES)] = {{{state_vrs}}};",
        f"static const unsigned DERIVATIVE_VRS[DIM(N_STATES)] = {{{der_vrs}}};", "",
    ])


# --- FMI 2.0 model description ----------------------------------------------------------------


def attrs(**values) -> str:
    return "".join(f" {k}={quoteattr(str(v))}" for k, v in values.items() if v is not None)


def unit_definitions(model: Model, extra: tuple[str, ...] = ()) -> list[str]:
    units = sorted({s.unit for s in model.scalars if s.unit} | set(extra))
    lines = ["  <UnitDefinitions>"]
    for unit in units:
        exps = base_units(unit)
        displays = sorted({s.display_unit for s in model.scalars if s.unit == unit and s.display_unit})
        shown = "".join(f"<DisplayUnit{attrs(name=d, factor=number(DISPLAY_UNITS[unit, d]))}/>"
                        for d in displays)
        lines.append(f"    <Unit name={quoteattr(unit)}><BaseUnit{attrs(**exps)}/>{shown}</Unit>")
    lines.append("  </UnitDefinitions>")
    return lines


def dependencies(model: Model, s: Scalar) -> str | None:
    """Indexes this output or derivative depends on; a state depends on itself."""
    if s.state:
        return str(s.index)
    if s.depends is None:
        return None
    indexes = sorted({d.index for ref in s.depends for d in expand(model, ref)})
    return " ".join(map(str, indexes))


def described(s: Scalar) -> str:
    """The description, with an excluded bound, which FMI's min and max (inclusive) cannot say."""
    if s.above is None and s.below is None:
        return s.description
    return f"{s.description} (valid: {valid_interval(s)})"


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


SOURCE_FILES = ("fmu2.c",)  # includes variables.c, model.c, dp54.c, fmi2_glue.c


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


# --- FMI 3.0 model description and build description ---------------------------------------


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
    lines += [f"    <InitialUnknown{attrs(valueReference=fmi3_vr(s), dependencies=dependencies_3(model, s))}/>"
              for s in initial]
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


# --- docs/models.md ---------------------------------------------------------------------------


def docs_value(x) -> str:
    if isinstance(x, bool):
        return str(x).lower()
    short = f"{x:g}"
    return short if float(short) == x else number(x)


def valid_interval(s: Scalar) -> str:
    """The values the FMU accepts, as the glue checks them: "> 0", "[0, 1]", "(0, 1)"."""
    lo, hi = (s.min if s.min is not None else s.above), (s.max if s.max is not None else s.below)
    if s.causality not in ("parameter", "input") and not (s.state and s.initial == "exact"):
        return ""
    if lo is None and hi is None:
        return "finite"
    if hi is None:
        return f"{'>' if s.above is not None else '>='} {docs_value(lo)}"
    if lo is None:
        return f"{'<' if s.below is not None else '<='} {docs_value(hi)}"
    return (f"{'(' if s.above is not None else '['}{docs_value(lo)}, {docs_value(hi)}"
            f"{')' if s.below is not None else ']'}")


def docs_table(model: Model) -> str:
    """The variable table of one model as docs/models.md shows it (one row per entry)."""
    rows = ["| vr | name | causality | unit | default | valid | meaning |",
            "|---|---|---|---|---|---|---|"]
    bools = ["| vr | Boolean parameter | default | meaning |", "|---|---|---|---|"]
    for entry in model.entries:
        first = entry.scalars[0]
        vrs = ", ".join(str(s.vr) for s in entry.scalars)
        names = ", ".join(s.name for s in entry.scalars)
        default = ", ".join(docs_value(s.start) for s in entry.scalars if s.start is not None)
        meaning = entry.description.replace("{i}", "i").replace("|", "\\|")
        if first.type == "Boolean":
            bools.append(f"| {vrs} | {names} | {default} | {meaning} |")
            continue
        causality = first.causality + (" (state)" if first.state else
                                       " (discrete)" if first.variability == "discrete" else "")
        rows.append(f"| {vrs} | {names} | {causality} | {first.unit} | {default} | "
                    f"{valid_interval(first)} | {meaning} |")
    tables = "\n".join(rows)
    if len(bools) > 2:
        tables += "\n\n" + "\n".join(bools)
    return tables


def begin_marker(model: Model) -> str:
    return (f"<!-- {model.identifier}: generated by fmus/generate.py from "
            f"fmus/{model.identifier}/model.toml -->")


def end_marker(model: Model) -> str:
    return f"<!-- end of {model.identifier} -->"


def rewrite_docs(text: str, models: list[Model], where: str) -> str:
    for model in models:
        begin, end = begin_marker(model), end_marker(model)
        if text.count(begin) != 1 or text.count(end) != 1:
            raise TableError(f"{where}: needs the lines {begin!r} and {end!r} once each")
        head, rest = text.split(begin, 1)
        _, tail = rest.split(end, 1)
        text = f"{head}{begin}\n{docs_table(model)}\n{end}{tail}"
    return text


# --- command line -----------------------------------------------------------------------------


def write_if_changed(path: Path, text: str) -> None:
    """Leaves an unchanged file alone, so that make does not rebuild what depends on it."""
    if not path.exists() or path.read_text(encoding="utf-8") != text:
        path.write_text(text, encoding="utf-8")


def build(folder: Path, out: Path, date: str | None) -> None:
    if date is not None and not re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ", date):
        raise TableError(f"generation date {date!r}: expected YYYY-MM-DDThh:mm:ssZ")
    model = load(folder)
    out.mkdir(parents=True, exist_ok=True)
    write_if_changed(out / "config.h", config_h(model))
    write_if_changed(out / "variables.c", variables_c(model))
    write_if_changed(out / "modelDescription.xml", model_description_2(model, date))
    (out / "fmi3").mkdir(exist_ok=True)
    write_if_changed(out / "fmi3" / "modelDescription.xml", model_description_3(model, date))
    write_if_changed(out / "fmi3" / "buildDescription.xml", build_description_3(model))


def docs(path: Path, folders: list[Path], check: bool) -> int:
    models = [load(f) for f in folders]
    text = path.read_text(encoding="utf-8")
    new = rewrite_docs(text, models, str(path))
    if check:
        if new != text:
            print(f"error: {path}: the variable tables differ from fmus/*/model.toml: "
                  f"run `make docs`", file=sys.stderr)
            return 1
        return 0
    write_if_changed(path, new)
    return 0


USAGE = ("usage: generate.py build MODEL_FOLDER OUT_FOLDER [GENERATION_DATE]\n"
         "       generate.py docs [--check] DOCS_FILE MODEL_FOLDER...")


def main(argv: list[str]) -> int:
    try:
        if len(argv) in (3, 4) and argv[0] == "build":
            build(Path(argv[1]), Path(argv[2]), argv[3] if len(argv) == 4 else None)
            return 0
        if len(argv) >= 3 and argv[0] == "docs":
            check = argv[1] == "--check"
            rest = argv[2:] if check else argv[1:]
            return docs(Path(rest[0]), [Path(f) for f in rest[1:]], check)
    except TableError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(USAGE, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
