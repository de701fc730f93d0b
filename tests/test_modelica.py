"""The Modelica package modelica/AFTC: structure, documentation, units, and behaviour.

rumoca checks and simulates every class; each bench of AFTC.Examples is compared with an
independent statement of its equations: scipy's solve_ivp on cosim.aftc.arm for the arm, closed-form
solutions for the drive and the fault, and the physical power balance for the SCARA.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest
import rumoca

from support.reference_laws import disturbance56, fault58
from support.modelica_helpers import (
    BENCHES,
    MODELICA,
    PACKAGE,
    RUMOCA_TOLERANCES,
    ROOT,
    clipped_sine_lag,
    integrate_arm,
    integrate_scara_chain,
    simulate_example,
)

MODELS = {
    "AFTC.Robots.TwoLinkArm": PACKAGE / "Robots" / "TwoLinkArm.mo",
    "AFTC.Actuators.HarmonicDrive": PACKAGE / "Actuators" / "HarmonicDrive.mo",
    "AFTC.Faults.ActuatorFault": PACKAGE / "Faults" / "ActuatorFault.mo",
}
EXAMPLES = tuple(BENCHES)


# --- package structure ------------------------------------------------------------------------


def package_classes(folder: Path = PACKAGE, prefix: str = "AFTC") -> dict[str, Path]:
    """Every class of the package, by full name, with the file that declares it: the classes
    listed in each package.order, and the types and constants of single-file packages."""
    classes = {prefix: folder / "package.mo"}
    for entry in (folder / "package.order").read_text().split():
        name = f"{prefix}.{entry}"
        if (folder / entry).is_dir():
            classes.update(package_classes(folder / entry, name))
        else:
            path = folder / f"{entry}.mo"
            classes[name] = path
            for inner in re.findall(r"^\s*(?:type|model|block|function|record)\s+(\w+)",
                                    path.read_text(), flags=re.M):
                if inner != entry:
                    classes[f"{name}.{inner}"] = path
    return classes


def test_every_level_has_package_mo_and_a_complete_package_order():
    """Modelica Standard Library layout: each folder has package.mo and a package.order that
    lists exactly its .mo files and subpackages."""
    for folder in [PACKAGE, *[p for p in PACKAGE.rglob("*") if p.is_dir()]]:
        assert (folder / "package.mo").is_file(), f"{folder} has no package.mo"
        order = (folder / "package.order").read_text().split()
        present = {p.stem for p in folder.glob("*.mo") if p.name != "package.mo"}
        present |= {p.name for p in folder.iterdir() if p.is_dir()}
        assert sorted(order) == sorted(present), f"{folder}/package.order: {order} vs {present}"
        assert len(order) == len(set(order)), f"{folder}/package.order repeats an entry"


def test_every_file_declares_its_place_with_within():
    """Each file starts with the `within` clause of its folder."""
    for path in PACKAGE.rglob("*.mo"):
        parent = path.parent.relative_to(MODELICA).as_posix().replace("/", ".")
        expected = parent.rpartition(".")[0] if path.name == "package.mo" else parent
        first = path.read_text().lstrip().splitlines()[0]
        assert first == f"within {expected};".replace("within ;", "within;"), f"{path}: {first}"


@pytest.mark.parametrize("cls", sorted(package_classes()))
def test_rumoca_validate_reports_nothing(cls):
    """rumoca.validate reports no diagnostic (error, warning, note or help) for any class."""
    path = package_classes()[cls]
    diagnostics = rumoca.validate(str(path), model=cls)
    assert diagnostics == [], "\n".join(str(d) for d in diagnostics)


def test_every_class_has_a_documentation_info_string():
    """A Documentation(info = ...) annotation for every class, types included."""
    for cls, path in package_classes().items():
        text = path.read_text()
        short = cls.rpartition(".")[2]
        if path.stem == short or path.name == "package.mo" and path.parent.name == short:
            body = text
        else:
            start = re.search(rf"^\s*type\s+{short}\b", text, flags=re.M).start()
            body = text[start:].split(";\n", 1)[0]
        assert "Documentation(info" in body, f"{cls} has no Documentation info string"


def test_the_package_stands_alone():
    """No reference to the Modelica Standard Library (it is not installed)."""
    for path in PACKAGE.rglob("*.mo"):
        text = re.sub(r'"[^"]*"', '""', path.read_text())  # strings (documentation) aside
        assert not re.search(r"\bModelica\.", text), f"{path} refers to the Modelica Standard Library"


@pytest.mark.parametrize("name", [*MODELS, *[f"AFTC.Examples.{e}" for e in EXAMPLES]])
def test_every_model_compiles_balanced_with_a_unit_on_every_real(name):
    """Each model compiles in rumoca to a balanced, matched system, and every Real variable and
    parameter carries a unit."""
    path = MODELS.get(name) or PACKAGE / "Examples" / f"{name.rpartition('.')[2]}.mo"
    model = rumoca.Session(roots=[str(MODELICA)]).load(str(path), model=name)
    structure = model.structure()
    assert structure.is_balanced and structure.is_matched, structure
    variables = [*model.states, *model.algebraics, *model.inputs, *model.outputs, *model.parameters]
    booleans = {"coriolisAsPrinted", "disturbance", "stuck", "captureAtOnset"}
    missing = [v.name for v in variables if not v.unit and v.name.rpartition(".")[2] not in booleans]
    assert not missing, f"{name}: variables without a unit: {missing}"


# --- names, units and defaults of docs/models.md ------------------------------------------------


def models_md_rows(section: str) -> list[tuple[str, str, str, str]]:
    """(name, causality, unit, default) of each scalar of a model's table in docs/models.md."""
    text = (ROOT / "docs" / "models.md").read_text()
    block = text.split(f"## {section}", 1)[1].split("\n## ", 1)[0]
    rows = []
    for line in block.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) < 5 or not cells[0][:1].isdigit():
            continue
        names = [n.strip() for n in cells[1].split(",")]
        defaults = re.findall(r"-?\d+(?:\.\d+)?(?:e-?\d+)?", cells[4].split("(")[0])
        for k, name in enumerate(names):
            default = defaults[k] if k < len(defaults) else (defaults[0] if defaults else "")
            rows.append((name, cells[2], cells[3], default))
    return rows


SECTIONS = {
    "AFTC.Robots.TwoLinkArm": ("AFTC.Robots.TwoLinkArm", "tau = zeros(2)"),
    "AFTC.Actuators.HarmonicDrive": ("AFTC.Actuators.HarmonicDrive", "tauRef = zeros(2)"),
    "AFTC.Faults.ActuatorFault": ("AFTC.Faults.ActuatorFault", "tauIn = zeros(2)"),
}
CO_SIMULATION_ONLY = {"rtol", "atol"}


@pytest.mark.parametrize("cls", sorted(MODELS))
def test_names_units_and_causality_follow_models_md(cls):
    """Every variable of the docs/models.md table exists in the Modelica class with the same
    unit and causality."""
    model = rumoca.Session(roots=[str(MODELICA)]).load(str(MODELS[cls]), model=cls)
    kinds = {
        "parameter": {v.name: v.unit for v in model.parameters},
        "input": {v.name: v.unit for v in model.inputs},
        "output": {v.name: v.unit for v in [*model.outputs, *model.states]},
    }
    for name, causality, unit, _ in models_md_rows(SECTIONS[cls][0]):
        base = name.split("[")[0]
        if base in CO_SIMULATION_ONLY or causality.startswith("local"):
            continue
        table = kinds[causality.split()[0]]
        assert base in table, f"{cls}: {name} is not a {causality}"
        assert table[base] == unit, f"{cls}.{name}: unit {table[base]!r}, models.md says {unit!r}"


@pytest.mark.parametrize("cls", sorted(MODELS))
def test_parameter_defaults_follow_models_md(cls):
    """The default of every numeric parameter in docs/models.md, read back from a rumoca run."""
    rows = [r for r in models_md_rows(SECTIONS[cls][0])
            if r[1] == "parameter" and r[0] not in CO_SIMULATION_ONLY]
    probes = "\n".join(f"  Real p{k} = c.{name};" for k, (name, *_) in enumerate(rows))
    source = f"model Probe\n  {cls} c({SECTIONS[cls][1]});\n{probes}\nend Probe;\n"
    result = rumoca.Session(roots=[str(MODELICA)]).loads(source, model="Probe").simulate(
        t=(0.0, 0.01), dt=0.01)
    for k, (name, _, _, default) in enumerate(rows):
        assert result[f"p{k}"][0] == pytest.approx(float(default), rel=1e-15), f"{cls}.{name}"


def test_boolean_parameters_default_to_false():
    """coriolisAsPrinted, disturbance and stuck default to false (docs/models.md)."""
    source = """model Probe
  AFTC.Robots.TwoLinkArm arm(tau = zeros(2));
  AFTC.Faults.ActuatorFault fault(tauIn = zeros(2));
  Real flags[4] = {if arm.coriolisAsPrinted then 1 else 0, if arm.disturbance then 1 else 0,
                   if fault.stuck[1] then 1 else 0, if fault.stuck[2] then 1 else 0};
end Probe;
"""
    result = rumoca.Session(roots=[str(MODELICA)]).loads(source, model="Probe").simulate(
        t=(0.0, 0.01), dt=0.01)
    assert [result[f"flags[{i}]"][0] for i in range(1, 5)] == [0, 0, 0, 0]


# --- the arm against scipy ---------------------------------------------------------------------

ARM_BENCHES = ("ArmBench", "ArmPrintedCoriolisBench", "ScaraBench")


@pytest.mark.parametrize("bench", ARM_BENCHES)
def test_arm_bench_agrees_with_scipy_on_cosim_arm(bench):
    """q, dq (to 1e-7) and ddq, Ekin, dGen of the bench agree with solve_ivp (DOP853, rtol
    1e-11) of cosim.aftc.arm.ArmModel with disturbance56 (tests/support/reference_laws.py): the same equations (1), (52)-(56) stated
    in Python."""
    instance = BENCHES[bench].instances[0]
    run = simulate_example(bench)
    reference = integrate_arm(instance, BENCHES[bench].grid)
    for name, tol in (("q", 1e-7), ("dq", 1e-7), ("ddq", 1e-6), ("dGen", 1e-9)):
        for i in (1, 2):
            got, want = run[f"arm.{name}[{i}]"], reference[f"{name}[{i}]"]
            assert np.max(np.abs(got - want)) < tol, f"{bench}: {name}[{i}] off by {np.max(np.abs(got - want)):.3g}"
    assert np.max(np.abs(run["arm.Ekin"] - reference["Ekin"])) < 1e-6


def test_arm_disturbance_is_56_and_off_by_default():
    """dGen is (56) in ArmBench (disturbance = true) and 0 in the others (default false)."""
    grid = BENCHES["ArmBench"].grid
    expected = np.array([disturbance56(t) for t in grid])
    run = simulate_example("ArmBench")
    assert np.max(np.abs(run["arm.dGen[1]"] - expected[:, 0])) < 1e-12
    assert np.max(np.abs(run["arm.dGen[2]"] - expected[:, 1])) < 1e-12
    for bench in ("ArmPrintedCoriolisBench", "ScaraBench"):
        run = simulate_example(bench)
        assert not np.any(run["arm.dGen[1]"]) and not np.any(run["arm.dGen[2]"])


def test_scara_power_balance():
    """g = 0, consistent Coriolis matrix, no disturbance: the kinetic energy changes by the work
    of the joint torques, Ekin(t) - Ekin(0) = int dq' tau dt (a physical law, not a reference
    run)."""
    run = simulate_example("ScaraBench")
    gained = run["arm.Ekin"] - run["arm.Ekin"][0]
    assert np.max(np.abs(run["arm.Ekin"])) > 1.0  # the torques do move the arm
    assert np.max(np.abs(gained - run["work"])) < 1e-7


def test_printed_coriolis_breaks_the_power_balance():
    """(53) as printed does not satisfy passivity (der(M) - 2C is not skew-symmetric): on the
    ScaraBench motion with coriolisAsPrinted = true, Ekin(t) - Ekin(0) departs from the work of
    the torques, where the consistent form keeps it to 1e-7 (test above)."""
    source = """model PrintedScara
  AFTC.Robots.TwoLinkArm arm(tau = {4*sin(time), -2*cos(1.5*time)}, g = 0,
    coriolisAsPrinted = true);
  Real work(start = 0, fixed = true, unit = "J");
equation
  der(work) = arm.dq*arm.tau;
end PrintedScara;
"""
    result = rumoca.Session(roots=[str(MODELICA)]).loads(source, model="PrintedScara").simulate(
        t=(0.0, 20.0), dt=0.01, config=rumoca.SimConfig(**RUMOCA_TOLERANCES))
    ekin = np.asarray(result["arm.Ekin"])
    assert np.max(np.abs(ekin - ekin[0] - np.asarray(result["work"]))) > 1e-2


def test_scara_chain_bench_agrees_with_scipy():
    """Drives, fault (58) from 4 s and SCARA in series: q, dq (to 1e-7) and the lag states
    agree with solve_ivp on the same chain stated in Python (cosim.aftc.arm, reference_laws.fault58)."""
    run = simulate_example("ScaraChainBench")
    reference = integrate_scara_chain(BENCHES["ScaraChainBench"])
    for name, want in reference.items():
        gap = np.max(np.abs(run[name] - want))
        assert gap < 1e-7, f"ScaraChainBench: {name} off by {gap:.3g}"
    assert np.max(run["drive.saturated[1]"]) == 1.0 and np.min(run["fault.gamma[2]"]) == 0.65


# --- the drive against its closed form -----------------------------------------------------------


def test_drive_bench_agrees_with_the_closed_form():
    """Joint 1: the exact response of the lag to the clipped sine (piecewise closed form);
    joint 2 (no lag): the clamp itself; friction, gear ratio and the saturation flag from their
    formulas of docs/models.md."""
    bench = BENCHES["DriveBench"]
    grid, p = bench.grid, bench.instances[0].parameters
    run = simulate_example("DriveBench")
    u = [bench.instances[0].inputs(t) for t in grid]
    lagged = [clipped_sine_lag(grid, 80.0, 2.0, 51.2, p["Tlag[1]"]),
              np.clip([v["tauRef[2]"] for v in u], -16.0, 16.0)]
    for i, (limit, ratio) in enumerate(((51.2, 80.0), (16.0, 50.0)), start=1):
        dq = np.array([v[f"dq[{i}]"] for v in u])
        ref = np.array([v[f"tauRef[{i}]"] for v in u])
        friction = p[f"fv[{i}]"] * dq + p[f"fc[{i}]"] * np.tanh(dq / 0.01)
        assert np.max(np.abs(run[f"drive.tau[{i}]"] - (lagged[i - 1] - friction))) < 1e-7
        assert np.max(np.abs(run[f"drive.tauMotor[{i}]"] - lagged[i - 1] / ratio)) < 1e-9
        assert np.array_equal(run[f"drive.saturated[{i}]"], (np.abs(ref) > limit).astype(float))
        assert run[f"drive.saturated[{i}]"].any() and not run[f"drive.saturated[{i}]"].all()


def test_drive_lag_starts_in_steady_state():
    """tauLag(0) = tauSat(0) (initial equation) for a lagged joint whose request starts
    nonzero: a bench built here starts at tauRef = 30 N.m on a 0.1 s lag."""
    source = """model LagStart
  AFTC.Actuators.HarmonicDrive drive(tauRef = {30, 100}, Tlag = {0.1, 0.2});
end LagStart;
"""
    result = rumoca.Session(roots=[str(MODELICA)]).loads(source, model="LagStart").simulate(
        t=(0.0, 1.0), dt=0.1, config=rumoca.SimConfig(**RUMOCA_TOLERANCES))
    assert np.allclose(result["drive.tauLag[1]"], 30.0, atol=1e-9)
    assert np.allclose(result["drive.tauLag[2]"], 16.0, atol=1e-9)


# --- the fault against its closed form -----------------------------------------------------------


def test_fault_bench_58_is_58():
    """With the default parameters, gamma(t) is fault58(t) of tests/support/reference_laws.py and tauOut = gamma tauIn."""
    bench = BENCHES["FaultBench58"]
    run = simulate_example("FaultBench58")
    for k, t in enumerate(bench.grid):
        gamma = fault58(t)
        u = bench.instances[0].inputs(t)
        for i in (1, 2):
            assert run[f"fault.gamma[{i}]"][k] == pytest.approx(gamma[i - 1], abs=1e-14), t
            assert run[f"fault.tauOut[{i}]"][k] == pytest.approx(gamma[i - 1] * u[f"tauIn[{i}]"], abs=1e-12)


def fault_closed_form(instance, t):
    """(gamma, tauOut) per joint of docs/models.md's ActuatorFault at time t (right limit)."""
    p = {"effectiveness[1]": 0.7, "effectiveness[2]": 0.65, "rippleAmplitude[1]": 0.01,
         "rippleAmplitude[2]": 0.0, "rippleOmega[1]": 10.0, "rippleOmega[2]": 0.0,
         "bias[1]": 0.0, "bias[2]": 0.0, "tOnset[1]": 8.0, "tOnset[2]": 8.0,
         "stuck[1]": False, "stuck[2]": False, **instance.parameters}
    out = []
    for i in (1, 2):
        onset = p[f"tOnset[{i}]"]
        u = instance.inputs(t)[f"tauIn[{i}]"]
        if t < onset:
            out.append((1.0, u))
        elif p[f"stuck[{i}]"]:
            out.append((0.0, instance.inputs(onset)[f"tauIn[{i}]"]))
        else:
            gamma = p[f"effectiveness[{i}]"] + p[f"rippleAmplitude[{i}]"] * math.sin(p[f"rippleOmega[{i}]"] * t)
            out.append((gamma, gamma * u + p[f"bias[{i}]"]))
    return out


def test_fault_kinds_bench_agrees_with_the_closed_form():
    """Stuck (the input at the onset is held), bias, rippled effectiveness, total failure from
    the start time and from 6 s: gamma and tauOut at every sample."""
    bench = BENCHES["FaultKindsBench"]
    run = simulate_example("FaultKindsBench")
    for instance in bench.instances:
        for k, t in enumerate(bench.grid):
            for i, (gamma, tau) in enumerate(fault_closed_form(instance, t), start=1):
                assert run[f"{instance.name}.gamma[{i}]"][k] == pytest.approx(gamma, abs=1e-14)
                assert run[f"{instance.name}.tauOut[{i}]"][k] == pytest.approx(tau, abs=1e-12), (instance.name, i, t)


def test_stuck_value_is_the_input_at_the_onset_not_a_sample_before():
    """An onset between output samples (1.2345 s) captures tauIn(1.2345 s)."""
    source = """model StuckBetween
  AFTC.Faults.ActuatorFault fault(tauIn = {10*sin(time) + 3, 0}, stuck = {true, false},
    tOnset = {1.2345, 100});
end StuckBetween;
"""
    result = rumoca.Session(roots=[str(MODELICA)]).loads(source, model="StuckBetween").simulate(
        t=(0.0, 2.0), dt=0.1, config=rumoca.SimConfig(**RUMOCA_TOLERANCES))
    assert result["fault.tauOut[1]"][-1] == pytest.approx(10 * math.sin(1.2345) + 3, abs=1e-12)


# --- bad parameters ---------------------------------------------------------------------------


@pytest.mark.parametrize("modification, message", [
    ("AFTC.Faults.ActuatorFault c(tauIn = {1, 2}, effectiveness = {1.2, 0.5})", "ActuatorFault: effectiveness"),
    ("AFTC.Faults.ActuatorFault c(tauIn = {1, 2}, rippleAmplitude = {0.5, 0})", "ActuatorFault: effectiveness"),
    ("AFTC.Actuators.HarmonicDrive c(tauRef = {1, 2}, Tlag = {-0.1, 0})", "HarmonicDrive: Tlag"),
    ("AFTC.Actuators.HarmonicDrive c(tauRef = {1, 2}, tauMax = {0, 16})", "HarmonicDrive: tauMax"),
    ("AFTC.Actuators.HarmonicDrive c(tauRef = {1, 2}, dqSmooth = 0)", "HarmonicDrive: dqSmooth"),
    ("AFTC.Robots.TwoLinkArm c(tau = {1, 2}, m2 = -1)", "TwoLinkArm: m1, m2"),
    ("AFTC.Robots.TwoLinkArm c(tau = {1, 2}, l1 = 0)", "TwoLinkArm: l1, l2"),
])
def test_invalid_parameters_stop_with_a_message_naming_them(modification, message):
    """An invalid parameter is an assert with a one-line message naming the model and the
    parameter, raised when the simulation starts."""
    model = rumoca.Session(roots=[str(MODELICA)]).loads(f"model Bad\n  {modification};\nend Bad;\n", model="Bad")
    with pytest.raises(rumoca.SimulationError, match=message) as failure:
        model.simulate(t=(0.0, 0.1), dt=0.1)
    assert "\n" not in str(failure.value).strip()
