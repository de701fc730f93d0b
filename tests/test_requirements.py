"""Requirements on synthetic signals whose answers are known in closed form.

Each check is given signals built from elementary functions (constants, exponentials, sines
over whole periods) so the expected value, verdict and margin follow from the definitions,
including the edges: a bound met exactly, an empty window, a NaN, a signal never settling.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

from cosim.engine.errors import ScenarioError
from cosim.verify.requirements import evaluate_all, parse_requirements

DT = 1e-3
TIME = np.arange(0, 10001) * DT  # 0 .. 10 s inclusive


def one(spec: dict):
    """The single requirement parsed from ``spec``."""
    [requirement] = parse_requirements([spec])
    return requirement


def test_bound_after_transient_passes_and_peak_sets_margin():
    e = np.where(TIME < 3.0, 0.8, 2e-3 * np.sin(2 * np.pi * TIME))  # peak 2e-3 at t = 3.25 s
    req = one({"name": "e1", "kind": "bound", "signal": "c.e[1]", "max": 5e-3, "t_from": 3.0})
    r = req.evaluate({"c.e[1]": e}, TIME, {})
    assert r.verdict == "pass"
    assert r.value == pytest.approx(2e-3, rel=1e-9)
    assert r.margin == pytest.approx(3e-3, rel=1e-6)
    whole = one({"name": "e1", "kind": "bound", "signal": "c.e[1]", "max": 5e-3})
    r = whole.evaluate({"c.e[1]": e}, TIME, {})
    assert r.verdict == "fail" and r.value == 0.8 and r.margin == pytest.approx(5e-3 - 0.8)


def test_bound_met_exactly_passes_with_zero_margin():
    x = np.full(TIME.shape, -0.25)
    r = one({"name": "b", "kind": "bound", "signal": "x", "max": 0.25}).evaluate({"x": x}, TIME, {})
    assert (r.verdict, r.value, r.margin) == ("pass", 0.25, 0.0)


def test_bound_over_several_signals_takes_the_worst():
    rec = {"a": np.full(TIME.shape, 0.1), "b": -0.3 * np.ones_like(TIME)}
    r = one({"name": "b", "kind": "bound", "signals": ["a", "b"], "max": 0.2}).evaluate(rec, TIME, {})
    assert r.verdict == "fail" and r.value == 0.3 and r.margin == pytest.approx(-0.1)


def test_empty_window_is_an_error_not_a_pass():
    req = one({"name": "late", "kind": "bound", "signal": "x", "max": 1.0, "t_from": 11.0})
    r = req.evaluate({"x": np.zeros_like(TIME)}, TIME, {})
    assert r.verdict == "error" and not r.passed
    assert math.isnan(r.value) and "no sample in the window t > 11 s" in r.note
    r = req.evaluate({"x": np.zeros(0)}, np.zeros(0), {})  # a run that recorded nothing
    assert r.verdict == "error"


def test_nan_in_window_fails_and_says_when_but_nan_outside_is_ignored():
    x = np.zeros_like(TIME)
    x[1000] = np.nan  # t = 1 s
    rec = {"x": x}
    inside = one({"name": "n", "kind": "rms", "signal": "x", "max": 1.0}).evaluate(rec, TIME, {})
    assert inside.verdict == "fail" and "x is NaN at t = 1 s" in inside.note
    outside = one({"name": "n", "kind": "rms", "signal": "x", "max": 1.0, "t_from": 2.0})
    assert outside.evaluate(rec, TIME, {}).verdict == "pass"


def test_missing_signal_is_an_error_naming_what_is_recorded():
    r = one({"name": "m", "kind": "bound", "signal": "c.S[1]", "max": 1.0}).evaluate(
        {"c.e[1]": np.zeros_like(TIME)}, TIME, {})
    assert r.verdict == "error" and "not recorded: c.S[1] (recorded: c.e[1])" in r.note


def test_rms_of_a_sine_over_whole_periods_is_amplitude_over_root_two():
    t = np.arange(0, 4000) * DT  # 4 whole periods of 1 Hz, end point excluded
    x = 0.3 * np.sin(2 * np.pi * t)
    r = one({"name": "r", "kind": "rms", "signal": "x", "max": 0.25}).evaluate({"x": x}, t, {})
    assert r.value == pytest.approx(0.3 / math.sqrt(2), rel=1e-12)
    assert r.verdict == "pass" and r.margin == pytest.approx(0.25 - 0.3 / math.sqrt(2))


def test_rms_is_of_the_euclidean_norm_as_in_66_and_met_exactly():
    rec = {"a": np.full(TIME.shape, 3.0), "b": np.full(TIME.shape, -4.0)}
    r = one({"name": "r", "kind": "rms", "signals": ["a", "b"], "max": 5.0}).evaluate(rec, TIME, {})
    assert (r.verdict, r.value, r.margin) == ("pass", 5.0, 0.0)


def test_settling_time_of_an_exponential_after_the_event():
    event, tc, band = 4.0, 0.5, 0.01
    x = np.where(TIME < event, 0.0, np.exp(-(TIME - event) / tc))
    req = one({"name": "s", "kind": "settling", "signal": "x", "event": event, "band": band,
               "max_time": 3.0})
    r = req.evaluate({"x": x}, TIME, {})
    exact = tc * math.log(1.0 / band)  # 2.303 s
    assert r.verdict == "pass"
    assert exact <= r.value <= exact + DT
    assert r.margin == pytest.approx(3.0 - r.value)
    tight = one({"name": "s", "kind": "settling", "signal": "x", "event": event, "band": band,
                 "max_time": 2.0}).evaluate({"x": x}, TIME, {})
    assert tight.verdict == "fail" and tight.margin < 0


def test_settling_ignores_what_happens_before_the_event():
    x = np.where(TIME < 5.0, 10.0, 0.0)
    r = one({"name": "s", "kind": "settling", "signal": "x", "event": 5.0, "band": 0.1,
             "max_time": 0.0}).evaluate({"x": x}, TIME, {})
    assert (r.verdict, r.value, r.margin) == ("pass", 0.0, 0.0)


def test_never_settling_fails_with_infinite_time():
    x = np.where(TIME < 5.0, 0.0, 1.0)
    r = one({"name": "s", "kind": "settling", "signal": "x", "event": 5.0, "band": 0.1,
             "max_time": 1.0}).evaluate({"x": x}, TIME, {})
    assert r.verdict == "fail" and r.value == math.inf and "last sample" in r.note


def test_settling_event_from_the_scenario_takes_the_earliest_onset():
    x = np.where((TIME >= 6.0) & (TIME < 6.5), 1.0, 0.0)
    scenario = {"components": {"fault": {"parameters": {"tOnset": [6.0, 8.0]}}}}
    req = one({"name": "s", "kind": "settling", "signal": "x", "band": 0.1, "max_time": 1.0,
               "event": "components.fault.parameters.tOnset"})
    [r] = evaluate_all([req], {"x": x}, TIME, {}, scenario)
    assert r.verdict == "pass" and r.value == pytest.approx(0.5, abs=1e-9)
    unbound = req.evaluate({"x": x}, TIME, {})
    assert unbound.verdict == "error" and "not resolved" in unbound.note
    with pytest.raises(ScenarioError, match="requirements.s.event"):
        evaluate_all([req], {"x": x}, TIME, {}, {"components": {}})


def test_torque_limit_is_the_peak_fraction_of_each_joints_limit():
    rec = {"tau[1]": 40.0 * np.sin(TIME), "tau[2]": 16.0 * np.cos(TIME)}  # |tau2| = 16 at t = 0
    req = one({"name": "t", "kind": "torque_limit", "signals": ["tau[1]", "tau[2]"],
               "limits": [51.2, 16.0]})
    r = req.evaluate(rec, TIME, {})
    assert (r.verdict, r.value, r.margin) == ("pass", 1.0, 0.0)
    rec["tau[1]"] = 60.0 * np.sin(TIME)
    r = req.evaluate(rec, TIME, {})
    assert r.verdict == "fail" and r.value == pytest.approx(60.0 / 51.2, rel=1e-6)


def test_saturation_fraction_counts_flagged_samples():
    t = np.arange(0, 1000) * DT
    flag1 = (t < 0.25).astype(float)          # 250 samples
    flag2 = ((t >= 0.2) & (t < 0.3)).astype(float)  # overlaps: union is t < 0.3
    req = one({"name": "sat", "kind": "saturation", "signals": ["s1", "s2"], "max_fraction": 0.3})
    r = req.evaluate({"s1": flag1, "s2": flag2}, t, {})
    assert r.value == pytest.approx(0.3, abs=1e-12) and r.verdict == "pass"
    assert r.margin == pytest.approx(0.0, abs=1e-12)


def test_metric_bounds_two_sided_missing_and_nan():
    req = one({"name": "Ep", "kind": "metric", "metric": "Ep", "max": 2e-3})
    r = req.evaluate({}, TIME, {"Ep": 1.7e-3})
    assert r.verdict == "pass" and r.margin == pytest.approx(3e-4)
    band = one({"name": "Etau", "kind": "metric", "metric": "Etau", "min": 10.0, "max": 30.0})
    r = band.evaluate({}, TIME, {"Etau": 12.0})
    assert r.verdict == "pass" and r.limit == 10.0 and r.margin == pytest.approx(2.0)
    assert band.evaluate({}, TIME, {"Etau": 9.0}).verdict == "fail"
    assert req.evaluate({}, TIME, {}).verdict == "error"
    assert req.evaluate({}, TIME, {"Ep": math.nan}).verdict == "fail"


YAML_EXAMPLE = """
requirements:
  - {name: e1_tracking, kind: bound, signal: "controller.e[1]", max: 5.0e-3, t_from: 3}
  - {name: Ep, kind: metric, metric: Ep, max: 2.0e-3}
  - name: recovery
    kind: settling
    signals: ["controller.e[1]", "controller.e[2]"]
    event: components.fault.parameters.tOnset
    band: 1.0e-2
    max_time: 2.0
  - {name: torque, kind: torque_limit, signals: ["drive.tauRef[1]", "drive.tauRef[2]"], limits: [51.2, 16]}
  - {name: saturated, kind: saturation, signals: ["drive.saturated[1]", "drive.saturated[2]"], max_fraction: 0.01}
  - {name: S_rms, kind: rms, signals: ["controller.S[1]", "controller.S[2]"], max: 1.0e-3, t_from: 3}
"""


def test_yaml_example_parses_into_each_kind():
    items = yaml.safe_load(YAML_EXAMPLE)["requirements"]
    kinds = [r.kind for r in parse_requirements(items)]
    assert kinds == ["bound", "metric", "settling", "torque_limit", "saturation", "rms"]


@pytest.mark.parametrize("spec, where, what", [
    ({"name": "a", "kind": "peak", "signal": "x", "max": 1}, "requirements[0]", "unknown kind"),
    ({"name": "a", "kind": "bound", "signal": "x"}, "requirements[0].max", "Field required"),
    ({"name": "a", "kind": "bound", "signal": "x", "max": float("nan")}, "requirements[0].max", "finite"),
    ({"name": "a", "kind": "bound", "signal": "x", "max": -1}, "requirements[0].max", "greater than or equal to 0"),
    ({"name": "a", "kind": "bound", "signal": "x", "max": 1, "t_from": 5, "t_to": 2}, "requirements[0]", "before t_from"),
    ({"name": "a", "kind": "bound", "signal": "x", "max": 1, "maximum": 2}, "requirements[0].maximum", "unknown field"),
    ({"name": "a", "kind": "metric", "metric": "Ep"}, "requirements[0]", "give 'max', 'min'"),
    ({"name": "a", "kind": "torque_limit", "signals": ["x", "y"], "limits": [1, 2, 3]}, "requirements[0]", "2 signals but 3 limits"),
    ({"name": "a", "kind": "saturation", "signal": "x", "max_fraction": 1.5}, "requirements[0].max_fraction", "less than or equal to 1"),
])
def test_bad_requirement_is_one_line_naming_the_field(spec, where, what):
    with pytest.raises(ScenarioError) as info:
        parse_requirements([spec], file="s.yaml")
    message = str(info.value)
    assert message.startswith(f"s.yaml: {where}: ") and what in message and "\n" not in message


def test_duplicate_names_are_refused():
    spec = {"name": "a", "kind": "bound", "signal": "x", "max": 1}
    with pytest.raises(ScenarioError, match="'a' is used twice"):
        parse_requirements([spec, dict(spec, kind="rms")])


def test_a_requirement_and_an_index_agree_on_the_same_window():
    """One window rule (from < t <= to) and one RMS: the rms requirement over [3, 4] equals the
    index (66) over the same window, including when a sample sits on the window's start."""
    from cosim.aftc.indexes import compute
    from cosim.engine.recording import Recording

    t = np.array([0.0, 3.0, 3.5, 4.0, 4.5])
    e1 = np.array([10.0, 7.0, 3.0, 4.0, 100.0])
    e2 = np.array([10.0, 7.0, 4.0, 3.0, 100.0])
    recording = Recording(t, ["c.e[1]", "c.e[2]"], np.column_stack([e1, e2]))
    index = compute(recording, {"e": ["c.e[1]", "c.e[2]"]}, (3.0, 4.0))["Ep"]
    [req] = parse_requirements([{"name": "r", "kind": "rms", "signals": ["c.e[1]", "c.e[2]"],
                                 "max": 10.0, "t_from": 3.0, "t_to": 4.0}])
    value = req.evaluate({"c.e[1]": e1, "c.e[2]": e2}, t, {}).value
    assert value == index == 5.0  # samples at 3.5 and 4.0: |(3, 4)| = |(4, 3)| = 5
