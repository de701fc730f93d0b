"""The model table: fmus/<Model>/model.toml read and checked, with fmus/fmus.toml (author,
copyright, license) and pyproject.toml (version)."""

from __future__ import annotations

import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from .units import DISPLAY_UNITS, TableError, base_units

CAUSALITIES = ("parameter", "input", "output", "local")
TYPES = ("Real", "Boolean")
INITIALS = ("exact", "approx", "calculated")
# FMI 3.0 value references: Float64 as in FMI 2.0, time and the Booleans above every Real.
FMI3_TIME_VR = 999
FMI3_BOOLEAN_VR_BASE = 1000
MODEL_KEYS = {"identifier", "modelName", "guid", "description", "aux", "eventIndicators", "interfaces"}
INTERFACES = ("ModelExchange", "CoSimulation")
VARIABLE_KEYS = {"name", "size", "vr", "type", "causality", "variability", "initial", "unit",
                 "displayUnit", "start", "min", "max", "above", "below", "state", "der", "depends",
                 "description"}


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
    start_parameter: str | None = None  # the parameter whose value is this state's start value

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
    _link_starts(model, where)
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
    link = raw.get("start") if isinstance(raw.get("start"), str) else None
    # start = "q0": the parameter q0 gives the start value (resolved by _link_starts)
    starts = [0.0] * n if link else _per_element(raw.get("start"), n, type_, f"{where}: start")
    for i in range(n):
        element = f"{name}[{i + 1}]" if size else name
        if size and name.startswith("der("):
            element = f"der({name[4:-1]}[{i + 1}])"
        entry.scalars.append(_scalar(raw, element, vr + i, i + 1 if size else None, starts[i],
                                     type_, causality, entry, where))
        if link:
            entry.scalars[-1].start_parameter = f"{link}[{i + 1}]" if size else link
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


def _link_starts(model: Model, where: str) -> None:
    """start = "q0" on a state: its start value is the parameter q0, element by element, as
    Modelica writes q(start = q0, fixed = true). The FMU keeps the two equal (START_LINKS)."""
    for s in model.scalars:
        if s.start_parameter is None:
            continue
        p = next((x for x in model.scalars if x.name == s.start_parameter), None)
        if p is None or p.causality != "parameter" or p.type != s.type or p.unit != s.unit:
            raise TableError(f"{where}: {s.entry.name}: start: {s.start_parameter} is not a "
                             f"parameter of the model with the type and unit of {s.name}")
        if not (s.state and s.initial == "exact"):
            raise TableError(f"{where}: {s.entry.name}: start: only a state with initial exact "
                             f"takes its start value from a parameter")
        s.start = p.start


def expand(model: Model, ref: str) -> list[Scalar]:
    """The scalars a dependency names: one element, or every element of an entry."""
    for entry in model.entries:
        if entry.name == ref:
            return entry.scalars
    return [model.scalar(ref)]

