"""The controller FMUs against the Python classes they restate.

- Open-loop replay: the inputs a controller (or the encoder) received in a 20 s run of a Python
  scenario of ``scenarios/section5`` (Table 1 gains) or ``scenarios/section6`` (Table 3 gains)
  are fed again, sample by sample, to a fresh Python instance and to the C FMU; every output
  agrees to 1e-12 relative at every sample. The references are compared at every communication
  point with ``cosim.aftc.references``.
- Closed loop: ``scenarios/section{5,6}_fmu/<law>.yaml`` (every component an FMU) against the
  Python scenarios: the smooth laws' metrics to 1e-3 relative; the switching laws AFTC-ISM and
  RFTC-ISM within the spread that a few ulp of q(0) produce in the Python loop itself.
- Sampling: a communication step over several samples equals the samples one by one with the
  inputs held, and between samples the outputs hold (fmus/README.md).
- The PD's closed-form LQR gains against ``control.lqr``; every parameter default against the
  Python class's; bad parameters refused with a message naming the variable and the value.
"""

from __future__ import annotations

import functools
import inspect
import math
from pathlib import Path

import numpy as np
import pytest

from conftest import ROOT
from support.fmu_helpers import FMICallException, FmuDriver, model_description

from cosim.engine.build import build
from cosim.aftc.controllers import CONTROLLERS
from cosim.aftc.controllers.pd import design_gains
from cosim.aftc.arm import NOMINAL
from cosim.engine.settings import expand_setting
from cosim.aftc.indexes import compute
from cosim.engine.scenario import load
from cosim.aftc.sensors import EncoderSensor
from cosim.aftc.references import Reference57, Reference68

pytestmark = pytest.mark.filterwarnings("ignore:Anftsmc.*violates a > b:UserWarning")

SCENARIOS = ROOT / "scenarios"
LAWS = ("pd", "anftsmc", "fibc", "rftc_ism", "aftc_ism")
SMOOTH = ("pd", "anftsmc", "fibc")
SECTIONS = ("section5", "section6")
FMU_OF = {"aftc_ism": "AftcIsm", "rftc_ism": "RftcIsm", "anftsmc": "Anftsmc", "fibc": "Fibc",
          "pd": "ComputedTorquePd"}
REPLAY = 1e-12
SMOOTH_METRICS = 1e-3

# The Python classes' string options are Boolean parameters of the FMUs.
OPTIONS = {"coupling": ("coupling_delayed", {"solve": False, "delayed": True}),
           "dphi1_form": ("dphi1_printed", {"reading": False, "printed": True}),
           "quantizer": ("quantizer_round", {"floor": False, "round": True})}


def scenario_file(section: str, law: str):
    return SCENARIOS / section / f"{law}.yaml"


@functools.lru_cache(maxsize=None)
def python_run(section: str, law: str, overrides: tuple = ()):
    """A run of a scenario with every output recorded: (built, result, columns by name)."""
    path = scenario_file(section, law)
    built = build(load(path, list(overrides)), path)
    result = built.master.run()
    assert result.error is None, result.error
    columns = {name: result.data[:, i] for i, name in enumerate(result.names)}
    return built, result, columns


def received_inputs(built, columns, component: str, inputs) -> np.ndarray:
    """What ``component`` read at every recorded sample: the columns of its connected outputs."""
    links = built.master.links
    return np.column_stack([columns["{}.{}".format(*links[(component, name)])] for name in inputs])


def fresh_python(built, component: str):
    """A new instance of a Python component's class with the scenario's parameters."""
    function = built.master.components[component].function
    return type(function)(**built.scenario.components[component].parameters)


def fmu_settings(section: str, law: str, component: str) -> dict:
    """The scalar parameters of ``component`` in the all-FMU scenario, arrays expanded."""
    spec = load(scenario_file(f"{section}_fmu", law)).components[component]
    known = {v.name for v in model_description(Path(spec.fmu).stem).modelVariables}
    return dict(pair for name, value in spec.parameters.items() for pair in expand_setting(name, value, known))


def fmu_replay(model: str, settings: dict, t, period: float, input_names, u, output_names) -> np.ndarray:
    """Set the inputs of each sample, read the outputs, step one sampling period."""
    with FmuDriver(model) as fmu:
        fmu.initialize(settings)
        vin, vout = [fmu.vr(n) for n in input_names], [fmu.vr(n) for n in output_names]
        rows = np.empty((len(t), len(output_names)))
        for k, tk in enumerate(t):
            fmu.fmu.setReal(vin, list(u[k]))
            rows[k] = fmu.fmu.getReal(vout)
            if k + 1 < len(t):
                fmu.fmu.doStep(currentCommunicationPoint=tk, communicationStepSize=period)
    return rows


def python_replay(instance, t, period: float, u) -> np.ndarray:
    instance.start(t[0], period)
    return np.array([instance.step(tk, list(uk)) for tk, uk in zip(t, u)])


def relative_errors(fmu: np.ndarray, python: np.ndarray, names) -> dict[str, float]:
    """Per output, max over the samples of |fmu - python| / max(|python|, rms): pointwise
    relative, with the output's RMS over the run as the floor where it crosses zero
    (coupling_residual, a rounding residual of w, is measured against w's RMS)."""
    rms = np.sqrt(np.mean(python**2, axis=0))
    if "coupling_residual" in names:
        rms[list(names).index("coupling_residual")] = rms[list(names).index("w")]
    scale = np.maximum(np.abs(python), np.where(rms > 0, rms, 1.0))
    worst = (np.abs(fmu - python) / scale).max(axis=0)
    return dict(zip(names, worst.tolist()))


def sample_rows(built, component: str, result) -> tuple[np.ndarray, float]:
    """The recorded rows at the component's samples, and its period in seconds."""
    every = built.master.components[component].period
    return np.arange(0, len(result.time), every), every * built.master.step


@pytest.mark.parametrize("section", SECTIONS)
@pytest.mark.parametrize("law", LAWS)
def test_controller_replay_agrees_with_the_python_class(section, law):
    """Every output of the FMU equals the class's at every sample of 20 s, to 1e-12 relative."""
    built, result, columns = python_run(section, law)
    python = fresh_python(built, "controller")
    rows, period = sample_rows(built, "controller", result)
    t = result.time[rows]
    u = received_inputs(built, columns, "controller", python.inputs)[rows]
    expected = python_replay(python, t, period, u)
    got = fmu_replay(FMU_OF[law], fmu_settings(section, law, "controller"), t, period,
                     python.inputs, u, python.outputs)
    errors = relative_errors(got, expected, python.outputs)
    worst = max(errors, key=errors.get)
    print(f"{section}/{law}: {len(t)} samples, worst relative difference {errors[worst]:.1e} ({worst})")
    assert np.ptp(expected[:, 0]) > 1.0, "the torque should move"
    assert errors[worst] <= REPLAY, errors


def test_encoder_replay_agrees_with_the_python_class():
    """The encoder FMU fed the arm's q of the Section 6 AFTC-ISM run: q and dq as the class's."""
    built, result, columns = python_run("section6", "aftc_ism")
    python = fresh_python(built, "sensor")
    rows, period = sample_rows(built, "sensor", result)
    t = result.time[rows]
    u = received_inputs(built, columns, "sensor", python.inputs)[rows]
    expected = python_replay(python, t, period, u)
    got = fmu_replay("EncoderSensor", fmu_settings("section6", "aftc_ism", "sensor"), t, period,
                     ("qIn[1]", "qIn[2]"), u, python.outputs)
    errors = relative_errors(got, expected, python.outputs)
    print("encoder: worst relative difference", errors)
    assert np.count_nonzero(np.diff(expected[:, 0])) > 100, "the counts should move"
    assert max(errors.values()) <= REPLAY, errors


READINGS = {"R25": {"antiwindup": True}, "R26": {"freeze_saturated": True}, "R27": {"phi": 5.0},
            "R25-R27": {"antiwindup": True, "freeze_saturated": True, "phi": 5.0}}
"""The saturation readings of docs/equations.md, each as the class's parameters."""


@pytest.mark.parametrize("reading", sorted(READINGS))
@pytest.mark.parametrize("law", ("aftc_ism", "rftc_ism"))
def test_saturation_readings_replay_agrees_with_the_python_class(law, reading):
    """Section 6 with a saturation reading on: the drive saturates, the reading changes the run,
    and every output of the FMU equals the class's at every sample, to 1e-12 relative."""
    params = READINGS[reading]
    overrides = tuple(f"components.controller.parameters.{k}={str(v).lower()}" for k, v in params.items())
    built, result, columns = python_run("section6", law, overrides)
    _, _, printed = python_run("section6", law)
    python = fresh_python(built, "controller")
    rows, period = sample_rows(built, "controller", result)
    t = result.time[rows]
    u = received_inputs(built, columns, "controller", python.inputs)[rows]
    assert u[:, -2:].any(), "the drive should saturate"
    assert not np.allclose(columns["controller.tau[1]"], printed["controller.tau[1]"]), "the reading should act"
    expected = python_replay(python, t, period, u)
    settings = dict(fmu_settings("section6", law, "controller"), **params)
    got = fmu_replay(FMU_OF[law], settings, t, period, python.inputs, u, python.outputs)
    errors = relative_errors(got, expected, python.outputs)
    worst = max(errors, key=errors.get)
    print(f"section6/{law} {reading}: worst relative difference {errors[worst]:.1e} ({worst})")
    assert errors[worst] <= REPLAY, errors


@pytest.mark.parametrize("round_", [False, True])
def test_encoder_quantizers_and_filter_agree_with_the_python_class(round_):
    """Both quantizers and the low-pass, on a sine through counts of a coarse encoder."""
    t = np.arange(0, 2001) * 1e-3
    u = np.column_stack([0.3 * np.sin(3.0 * t) + 0.01, -0.2 * np.cos(2.0 * t)])
    params = dict(counts_per_rev=[400.0, 1000.0], ratio=[5.0, 3.0], cutoff_hz=20.0, dq0=[0.1, -0.2])
    python = EncoderSensor(**params, quantizer="round" if round_ else "floor")
    settings = {"counts_per_rev[1]": 400.0, "counts_per_rev[2]": 1000.0, "ratio[1]": 5.0, "ratio[2]": 3.0,
                "cutoff_hz": 20.0, "dq0[1]": 0.1, "dq0[2]": -0.2, "quantizer_round": round_,
                "samplingPeriod": 1e-3}
    expected = python_replay(python, t, 1e-3, u)
    got = fmu_replay("EncoderSensor", settings, t, 1e-3, ("qIn[1]", "qIn[2]"), u, python.outputs)
    assert np.array_equal(got[:, :2], expected[:, :2])
    assert max(relative_errors(got, expected, python.outputs).values()) <= REPLAY


@pytest.mark.parametrize("model, source", [
    ("Reference57", Reference57()), ("Reference68", Reference68()),
    ("Reference68", Reference68(amplitude=[-math.pi / 2, math.pi / 2], omega=0.7, phase=math.pi / 4)),
    ("Reference57", Reference57(blend_from=[0.3, -0.2], blend_time=1.5)),
    ("Reference68", Reference68(blend_from=[0.0, 0.0], blend_time=2.0))])
def test_references_agree_with_the_python_sources(model, source):
    """At every communication point of 20 s (1 ms) the FMU's outputs are the source's at t_k,
    with the start blend R28 too."""
    settings = {"blend_from[1]": source.blend_from[0], "blend_from[2]": source.blend_from[1],
                "blend_time": source.blend_time}
    if isinstance(source, Reference68):
        settings.update({"amplitude[1]": source.amplitude[0], "amplitude[2]": source.amplitude[1],
                         "omega": source.omega, "phase": source.phase})
    t = np.arange(0, 20001) * 1e-3
    expected = np.array([source.step(tk, ()) for tk in t])
    got = fmu_replay(model, settings, t, 1e-3, (), np.zeros((len(t), 0)), source.outputs)
    errors = relative_errors(got, expected, source.outputs)
    print(model, errors)
    assert max(errors.values()) <= REPLAY, errors


# -- closed loop --------------------------------------------------------------------------------

def metrics_of(section: str, law: str, overrides: tuple = ()) -> dict[str, float]:
    built, result, _ = python_run(section, law, overrides)
    binding = built.bindings["metrics"]
    return compute(result, binding.signals, binding.window)


def ulp_runs(section: str, law: str, steps=(-8, -4, -2, -1, 1, 2, 4, 8)) -> list[dict[str, float]]:
    """The Python scenario with q(0) moved by a few ulp: the loop's own rounding spread."""
    built, _, _ = python_run(section, law)
    q0 = [float(v) for v in built.scenario.components["arm"].start["q"]]
    runs = []
    for n in steps:
        q = [q0[0] + n * math.ulp(q0[0] or 1.0), q0[1]]
        runs.append(metrics_of(section, law, (f"components.arm.start.q=[{q[0]!r},{q[1]!r}]",)))
    return runs


@pytest.mark.slow
@pytest.mark.parametrize("section", SECTIONS)
@pytest.mark.parametrize("law", LAWS)
def test_all_fmu_scenario_metrics_match_the_python_scenario(section, law):
    """Smooth laws: the metrics to 1e-3. AFTC-ISM, RFTC-ISM: within twice the largest deviation
    from the Python run that moving q(0)[1] by 1, 2, 4 or 8 ulp either way causes in the Python
    loop itself (the FMU loop's first differences are of that size: its clock is t + h, the
    Python sources' t0 + k h)."""
    python = metrics_of(section, law)
    fmu = metrics_of(f"{section}_fmu", law)
    assert set(fmu) == set(python)
    difference = {k: abs(fmu[k] - python[k]) / abs(python[k]) for k in python}
    print(f"{section}/{law}: python {python}\n  fmu {fmu}\n  relative difference {difference}")
    if law in SMOOTH:
        assert max(difference.values()) <= SMOOTH_METRICS, difference
        return
    runs = ulp_runs(section, law)
    spread = {k: max(abs(r[k] - python[k]) for r in runs) / abs(python[k]) for k in python}
    print(f"  rounding spread (q(0)[1] moved by ±1, 2, 4, 8 ulp): {spread}")
    for k in python:
        assert difference[k] <= max(2.0 * spread[k], 1e-9), (k, difference[k], spread[k])


# -- sampling ------------------------------------------------------------------------------------

AFTC_INPUTS = CONTROLLERS["aftc_ism"].inputs


def aftc_inputs(k: int, law: str = "fibc") -> list[float]:
    """Plausible inputs of sample k, different at each sample; for the ISM laws the drive's
    applied torque and saturation flags after them."""
    s = 1e-3 * k
    tracking = [1.0 + 0.1 * math.sin(3 * s), 1.0 - 0.05 * s, 0.3 * math.cos(2 * s), -0.1, 0.2 + s, 2.0 - s,
                0.5, -0.4, 1.0, -0.2]
    if len(CONTROLLERS[law].inputs) == len(tracking):
        return tracking
    return tracking + [5.0 * math.sin(7 * s), -3.0 + s, float(k % 3 == 0), float(k % 5 == 1)]


def test_a_step_over_several_samples_takes_each_with_the_inputs_held():
    """doStep(0, 5 ms) from held inputs = five 1 ms samples of the class with the same inputs."""
    outputs = CONTROLLERS["aftc_ism"].outputs
    python = CONTROLLERS["aftc_ism"]()
    python.start(0.0, 1e-3)
    u0 = aftc_inputs(0, "aftc_ism")
    expected = [python.step(k * 1e-3, u0) for k in range(6)]
    with FmuDriver("AftcIsm") as fmu:
        fmu.initialize({"samplingPeriod": 1e-3})
        fmu.set(dict(zip(python.inputs, u0)))
        first = fmu.get(outputs)
        fmu.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=5e-3)
        after = fmu.get(outputs)
    assert np.allclose(first, expected[0], rtol=REPLAY, atol=0)
    assert np.allclose(after, expected[5], rtol=REPLAY, atol=1e-300)
    assert not np.allclose(after, expected[4], rtol=1e-6)


def test_outputs_hold_between_samples():
    """Communication every 0.25 ms with a 1 ms controller: samples at the 1 ms instants only."""
    outputs = CONTROLLERS["aftc_ism"].outputs
    python = CONTROLLERS["aftc_ism"]()
    python.start(0.0, 1e-3)
    with FmuDriver("AftcIsm") as fmu:
        fmu.initialize({"samplingPeriod": 1e-3})
        for j in range(41):
            t = j * 2.5e-4
            fmu.set(dict(zip(python.inputs, aftc_inputs(j, "aftc_ism"))))
            got = fmu.get(outputs)
            if j % 4 == 0:
                expected = python.step(t, aftc_inputs(j, "aftc_ism"))
                assert np.allclose(got, expected, rtol=REPLAY, atol=1e-300), j
            else:
                assert got == held, f"output changed between samples at j = {j}"
            held = got
            fmu.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=2.5e-4)


@pytest.mark.parametrize("model, law", [("AftcIsm", "aftc_ism"), ("Fibc", "fibc"),
                                        ("Anftsmc", "anftsmc")])
def test_inputs_set_after_the_outputs_were_read_are_the_samples_inputs(model, law):
    """Each sample computed once (fmus/control/sampled.h): the outputs read at a sample carry
    the next states along; inputs set again before fmi2DoStep replace them. Against the class
    fed with the inputs set last, every other sample read twice with different inputs."""
    outputs = CONTROLLERS[law].outputs
    python = CONTROLLERS[law]()
    python.start(0.0, 1e-3)
    with FmuDriver(model) as fmu:
        fmu.initialize({"samplingPeriod": 1e-3})
        for k in range(40):
            if k % 2:
                fmu.set(dict(zip(python.inputs, aftc_inputs(k + 1000, law))))
                fmu.get(outputs)   # evaluated with inputs that are then replaced
            fmu.set(dict(zip(python.inputs, aftc_inputs(k, law))))
            got = fmu.get(outputs)
            expected = python.step(k * 1e-3, aftc_inputs(k, law))
            assert np.allclose(got, expected, rtol=REPLAY, atol=1e-300), k
            fmu.fmu.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)


def test_state_round_trip_repeats_the_samples():
    """fmi2GetFMUstate before 50 samples, restore, the same 50 samples: bit for bit."""
    outputs = CONTROLLERS["aftc_ism"].outputs
    with FmuDriver("AftcIsm") as fmu:
        fmu.initialize({"samplingPeriod": 1e-3})
        for k in range(10):
            fmu.set(dict(zip(AFTC_INPUTS, aftc_inputs(k, "aftc_ism"))))
            fmu.fmu.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
        state = fmu.fmu.getFMUstate()
        runs = []
        for _ in range(2):
            fmu.fmu.setFMUstate(state)
            rows = []
            for k in range(10, 60):
                fmu.set(dict(zip(AFTC_INPUTS, aftc_inputs(k, "aftc_ism"))))
                rows.append(fmu.get(outputs))
                fmu.fmu.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
            runs.append(rows)
        fmu.fmu.freeFMUstate(state)
    assert runs[0] == runs[1]


# -- the PD's gains, defaults, errors ------------------------------------------------------------

@pytest.mark.parametrize("q_e, q_de, r_u", [(1.0e4, 0.0, 1.0), (2.5e3, 40.0, 0.5), (1.0, 3.0, 7.0),
                                            (9.0e6, 1.0e3, 2.0)])
def test_pd_gains_are_the_lqr_gains_of_python_control(q_e, q_de, r_u):
    """Kp, Kd of the closed form in C against control.lqr on the double integrator."""
    Kp, Kd = design_gains(q_e, q_de, r_u)
    with FmuDriver("ComputedTorquePd") as fmu:
        fmu.initialize({"q_e[2]": q_e, "q_de[2]": q_de, "r_u[2]": r_u})
        got = fmu.get(["Kp[2]", "Kd[2]", "Kp[1]", "Kd[1]"])
    assert got[0] == pytest.approx(Kp, rel=1e-10) and got[1] == pytest.approx(Kd, rel=1e-10)
    assert got[2:] == pytest.approx([100.0, math.sqrt(200.0)], rel=1e-15)


PYTHON_CLASS = {**{FMU_OF[law]: CONTROLLERS[law] for law in LAWS}, "EncoderSensor": EncoderSensor,
                "Reference68": Reference68}


@pytest.mark.parametrize("model", sorted(PYTHON_CLASS))
def test_parameters_and_defaults_are_the_python_classes(model):
    """Each FMU parameter is a keyword of the class (name[i] for per-joint values, options as
    Booleans, plus samplingPeriod) with the class's default; each keyword is a parameter."""
    signature = inspect.signature(PYTHON_CLASS[model].__init__).parameters
    defaults = {name: p.default for name, p in signature.items() if name not in ("self", "ism")}
    if model in ("AftcIsm", "RftcIsm"):
        ism = inspect.signature(CONTROLLERS["rftc_ism"].__mro__[1].__init__).parameters
        defaults.update({name: p.default for name, p in ism.items() if name != "self"})
    if model == "Fibc":
        defaults["Delta"] = defaults["varsigma"]  # None means varsigma
    defaults.pop("poles", None)  # the PD's pole placement is not offered by the FMU
    md = model_description(model)
    parameters = {v.name: v for v in md.modelVariables if v.causality == "parameter"}
    seen = set()
    for name, variable in parameters.items():
        if name == "samplingPeriod":
            continue
        base = name.split("[")[0]
        option = next((o for o, (flag, _) in OPTIONS.items() if flag == name), None)
        key = option or base.split(".")[0]
        assert key in defaults, f"{model}: {name} is not a parameter of the class"
        seen.add(key)
        default = defaults[key]
        if key == "nominal":  # the record nominal.m1 ... of the class's `nominal` mapping
            default = dict(NOMINAL, coriolis_as_printed=False)[base.split(".")[1]]
        if option:
            assert variable.start in ("false", "true")
            assert OPTIONS[option][1][default] == (variable.start == "true"), name
            continue
        if isinstance(default, bool):
            assert (variable.start == "true") == default, name
            continue
        if isinstance(default, (list, tuple)):
            default = default[int(name[-2]) - 1]
        assert float(variable.start) == pytest.approx(float(default), rel=1e-15), name
    assert seen == set(defaults), f"{model}: not in the FMU: {set(defaults) - seen}"


BAD = [
    ("AftcIsm", {"alpha[2]": -1.0}, "alpha[2] = -1: must be > 0"),
    ("AftcIsm", {"kappa": 1.0}, "kappa = 1: must be in (0, 1)"),
    ("AftcIsm", {"gamma0": 0.0}, "gamma0 = 0: must be in (0, 1]"),
    ("AftcIsm", {"vartheta0": -0.5}, "vartheta0 = -0.5: must be >= 0"),
    ("AftcIsm", {"samplingPeriod": 0.0}, "samplingPeriod = 0: must be > 0"),
    ("RftcIsm", {"k1": -1.0}, "k1 = -1: must be >= 0"),
    ("RftcIsm", {"nominal.m2": float("nan")}, "nominal.m2 = nan: must be > 0"),
    ("Anftsmc", {"b": 2.0}, "b = 2: must be in (1, 2)"),
    ("Anftsmc", {"a": 0.5}, "a = 0.5: must be >= 1"),
    ("Fibc", {"a": 1.0}, "a = 1: must be in (0, 1)"),
    ("Fibc", {"Delta[1]": 0.0}, "Delta[1] = 0: must be > 0"),
    ("ComputedTorquePd", {"r_u[1]": 0.0}, "r_u[1] = 0: must be > 0"),
    ("EncoderSensor", {"counts_per_rev[2]": -4.0}, "counts_per_rev[2] = -4: must be > 0"),
    ("Reference68", {"omega": float("inf")}, "omega = inf: must be finite"),
]


@pytest.mark.parametrize("model, values, message", BAD)
def test_bad_parameter_is_refused_with_its_name_and_value(model, values, message):
    with FmuDriver(model) as fmu:
        fmu.fmu.setupExperiment(startTime=0.0)
        with pytest.raises(FMICallException):
            fmu.set(values)
        assert message in fmu.text(), fmu.text()


@pytest.mark.parametrize("model, values, message", [
    ("AftcIsm", {"gb1": 0.3}, "gb1 = 0.3, gb2 = 0.2: the bounds (12) must satisfy gb1 < gb2"),
    ("RftcIsm", {"gamma0": 0.3}, "coupling_delayed = false (coupling: solve) needs sigma c/(1 - sigma) < 1"),
])
def test_inconsistent_parameters_are_refused_at_initialization(model, values, message):
    with FmuDriver(model) as fmu:
        with pytest.raises(FMICallException):
            fmu.initialize(values)
        assert message in fmu.text(), fmu.text()


def test_delayed_coupling_accepts_what_the_solved_one_refuses():
    """gamma0 = 0.3 makes the fixed point expand; coupling_delayed = true runs it, as the class."""
    python = CONTROLLERS["rftc_ism"](gamma0=0.3, coupling="delayed")
    python.start(0.0, 1e-3)
    with FmuDriver("RftcIsm") as fmu:
        fmu.initialize({"gamma0": 0.3, "coupling_delayed": True})
        for k in range(20):
            fmu.set(dict(zip(AFTC_INPUTS, aftc_inputs(k, "rftc_ism"))))
            got = fmu.get(python.outputs)
            expected = python.step(k * 1e-3, aftc_inputs(k, "rftc_ism"))
            assert np.allclose(got, expected, rtol=REPLAY, atol=1e-300), k
            fmu.fmu.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)


@pytest.mark.parametrize("override, message", [
    ("components.controller.parameters.kappa=1.5",
     "components.controller.parameters.kappa: refused by the FMU: fmi2SetReal: kappa = 1.5: must be in (0, 1)"),
    ("components.controller.parameters.gb2=0.05",
     "components.controller: fmi2ExitInitializationMode refused the parameters or start values: "
     "fmi2ExitInitializationMode: gb1 = 0.09, gb2 = 0.05: the bounds (12) must satisfy gb1 < gb2"),
])
def test_cosim_validate_names_the_refused_parameter_in_one_line(override, message):
    """A scenario with a bad controller parameter: exit 2, one line, no traceback."""
    import subprocess

    run = subprocess.run([str(ROOT / ".venv" / "bin" / "cosim"), "validate",
                          str(scenario_file("section5_fmu", "aftc_ism")), "--set", override],
                         capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert run.returncode == 2, run.stderr
    lines = run.stderr.strip().splitlines()
    assert len(lines) == 1 and message in lines[0], run.stderr
