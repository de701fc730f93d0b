"""Signal sources: the references (57), (68) against their closed forms written out here and the
paper's stated values, and every source's derivative outputs against central differences of its
own position output."""

from __future__ import annotations

import math

import pytest

from cosim.aftc.references import Reference57, Reference68
from cosim.engine.plugins import sources
from cosim.engine.sources import Ramp, Sines, Step


def outputs_at(source, t):
    """The source's outputs at ``t`` by name."""
    source.start(0.0, 1e-3)
    return dict(zip(source.outputs, source.step(t, ())))


def central_difference(source, name, t, h=1e-5):
    """d/dt of output ``name`` by a central difference."""
    return (outputs_at(source, t + h)[name] - outputs_at(source, t - h)[name]) / (2.0 * h)


def test_reference57_initial_values_are_the_papers():
    """(57): q_ref(0) = [0.2, 2.0], dq_ref(0) = 0, so e(0) = [0.8, -1.0] from q(0) = [1, 1]."""
    y = outputs_at(Reference57(), 0.0)
    assert y["qRef[1]"] == pytest.approx(0.2, abs=1e-15)
    assert y["qRef[2]"] == pytest.approx(2.0, abs=1e-15)
    assert y["dqRef[1]"] == pytest.approx(0.0, abs=1e-15)
    assert y["dqRef[2]"] == pytest.approx(0.0, abs=1e-15)


def test_reference57_tends_to_1_25():
    """(57): both joints converge to 1.25 rad (the exponentials vanish)."""
    y = outputs_at(Reference57(), 40.0)
    assert y["qRef[1]"] == pytest.approx(1.25, abs=1e-12)
    assert y["qRef[2]"] == pytest.approx(1.25, abs=1e-12)


def reference57_closed_form(t):
    """(57) and its first two derivatives, written out from the paper's (57)."""
    a, b = math.exp(-t), math.exp(-4.0 * t)
    return {
        "qRef[1]": 1.25 - 7.0 / 5.0 * a + 7.0 / 20.0 * b,
        "qRef[2]": 1.25 + a - 1.0 / 4.0 * b,
        "dqRef[1]": 7.0 / 5.0 * a - 4.0 * 7.0 / 20.0 * b,
        "dqRef[2]": -a + 4.0 / 4.0 * b,
        "ddqRef[1]": -7.0 / 5.0 * a + 16.0 * 7.0 / 20.0 * b,
        "ddqRef[2]": a - 16.0 / 4.0 * b,
    }


def reference68_closed_form(t):
    """(68) [reading] and its first two derivatives: q_ref = [-(pi/4), (pi/4)] sin(0.5 t + pi/2)."""
    s, c = math.sin(0.5 * t + math.pi / 2.0), math.cos(0.5 * t + math.pi / 2.0)
    k = math.pi / 4.0
    return {
        "qRef[1]": -k * s, "qRef[2]": k * s,
        "dqRef[1]": -0.5 * k * c, "dqRef[2]": 0.5 * k * c,
        "ddqRef[1]": 0.25 * k * s, "ddqRef[2]": -0.25 * k * s,
    }


TIMES = [0.0, 1e-3, 0.05, 0.25, 0.5, 0.8, 1.0, 1.7, 2.5, 3.0, 4.4, 6.0, 8.0, 9.999, 12.3, 15.0, 20.0, 40.0]


@pytest.mark.parametrize("source, closed_form", [(Reference57, reference57_closed_form),
                                                 (Reference68, reference68_closed_form)], ids=["57", "68"])
def test_reference_outputs_equal_the_closed_form(source, closed_form):
    """Reference57/68().step(t): qRef, dqRef, ddqRef equal (57)/(68) and their derivatives,
    written out above, at many times across the transient and the steady state."""
    for t in TIMES:
        y = outputs_at(source(), t)
        assert set(y) == {f"{v}Ref[{i}]" for v in ("q", "dq", "ddq") for i in (1, 2)}
        for name, value in closed_form(t).items():
            assert y[name] == pytest.approx(value, rel=1e-13, abs=1e-14), (t, name)


def test_reference68_is_pi_over_4_cosine():
    """(68) [reading]: -(pi/4) sin(0.5 t + pi/2) = -(pi/4) cos(0.5 t)."""
    for t in (0.0, 1.3, 7.0):
        y = outputs_at(Reference68(), t)
        assert y["qRef[1]"] == pytest.approx(-math.pi / 4.0 * math.cos(0.5 * t), abs=1e-14)
        assert y["qRef[2]"] == pytest.approx(math.pi / 4.0 * math.cos(0.5 * t), abs=1e-14)


@pytest.mark.parametrize("source", [Reference57(), Reference68()], ids=["57", "68"])
@pytest.mark.parametrize("t", [0.3, 2.0, 9.5])
def test_reference_derivatives_match_central_differences(source, t):
    """dqRef = d/dt qRef and ddqRef = d/dt dqRef, to the differencing error."""
    y = outputs_at(source, t)
    for i in (1, 2):
        assert y[f"dqRef[{i}]"] == pytest.approx(central_difference(source, f"qRef[{i}]", t), abs=1e-8)
        assert y[f"ddqRef[{i}]"] == pytest.approx(central_difference(source, f"dqRef[{i}]", t), abs=1e-8)


def test_sines_derivatives_match_central_differences():
    """Sum of sinusoids: dy and ddy are the derivatives of y."""
    source = Sines(amplitude=[1.0, 0.3], omega=[2.0, 7.0], phase=[0.1, -1.0], offset=0.5)
    for t in (0.0, 0.7, 3.1):
        y = outputs_at(source, t)
        assert y["y"] == pytest.approx(0.5 + math.sin(2 * t + 0.1) + 0.3 * math.sin(7 * t - 1.0), abs=1e-14)
        assert y["dy"] == pytest.approx(central_difference(source, "y", t), abs=1e-8)
        assert y["ddy"] == pytest.approx(central_difference(source, "dy", t), abs=1e-7)


def test_step_switches_at_its_time_per_channel():
    """Step: before[i] until time[i], after[i] from then on."""
    source = Step(time=[1.0, 2.0], before=0.0, after=[3.0, -1.0])
    assert outputs_at(source, 0.999) == {"y[1]": 0.0, "y[2]": 0.0}
    assert outputs_at(source, 1.0) == {"y[1]": 3.0, "y[2]": 0.0}
    assert outputs_at(source, 2.5) == {"y[1]": 3.0, "y[2]": -1.0}


def test_ramp_value_and_slope():
    """Ramp: offset until start, then offset + slope (t - start); dy is the slope."""
    source = Ramp(start=1.0, slope=2.0, offset=0.5)
    assert outputs_at(source, 0.5) == {"y[1]": 0.5, "dy[1]": 0.0}
    y = outputs_at(source, 3.0)
    assert y["y[1]"] == pytest.approx(4.5)
    assert y["dy[1]"] == pytest.approx(central_difference(source, "y[1]", 3.0), abs=1e-8)


def test_sources_are_not_feedthrough_and_have_no_inputs():
    """The master evaluates sources first: no inputs, no direct feedthrough."""
    for cls in sources().values():
        assert cls.inputs == ()
        assert cls.direct_feedthrough is False


@pytest.mark.parametrize("make", [lambda: Step(after=float("nan")), lambda: Sines(omega="fast"),
                                  lambda: Reference68(amplitude=[1.0])])
def test_bad_source_parameters_are_refused_by_name(make):
    """A NaN, a string or a wrong length is a ValueError naming the parameter."""
    with pytest.raises(ValueError, match=r"^(after|omega|amplitude): "):
        make()
