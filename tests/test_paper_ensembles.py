"""The ensembles of `make paper`: perturbations of a few ulp, the measured need for an ensemble,
the spread rule on constructed cases, and the index window of (66)-(67)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cosim.aftc import ensembles, paper
from cosim.aftc.runs import run_scenario
from cosim.aftc.ensembles import Sample, compare, perturbations
from conftest import ROOT

pytestmark = pytest.mark.slow


def steps_between(a: float, b: float) -> int:
    """How many representable doubles separate a and b, counted with nextafter."""
    count, x = 0, a
    while x != b:
        x = math.nextafter(x, b)
        count += 1
        assert count <= 64, "more than 64 doubles apart"
    return count


@pytest.mark.parametrize("nominal", [(1.0, 1.0), (0.0, 0.0), (-0.7853981633974483, 0.7853981633974483)])
def test_perturbations_differ_by_a_few_ulp_and_are_distinct(nominal):
    moves = perturbations(nominal, 16, seed=7)
    assert len({p.q0 for p in moves}) == 16
    for p in moves:
        for x, q, k in zip(nominal, p.q0, p.ulps):
            assert 1 <= abs(k) <= ensembles.MAX_ULP
            assert q != x and (q > x) == (k > 0)
            if x != 0.0:
                # a few ulp: at most 2 MAX_ULP doubles apart (the spacing halves below a power of 2)
                assert 1 <= steps_between(x, q) <= 2 * ensembles.MAX_ULP
            # recorded exactly: the move is k spacings of doubles at max(|x|, 1 rad)
            assert q - x == k * math.ulp(max(abs(x), 1.0))


def test_perturbations_are_seeded():
    assert perturbations((1.0, 1.0), 8, seed=3) == perturbations((1.0, 1.0), 8, seed=3)
    assert perturbations((1.0, 1.0), 8, seed=3) != perturbations((1.0, 1.0), 8, seed=4)


def test_too_many_members_is_refused_in_one_line(capsys):
    with pytest.raises(ValueError, match="outside 1..64"):
        perturbations((1.0, 1.0), 65)
    assert paper.main(["--members", "0", "--out", "unused"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: --members:") and err.count("\n") == 1 and "Traceback" not in err


def _sample(values, name="x"):
    return Sample(name, {"Ep": values[0]}, {"Ep": values[0]}, [{"Ep": v} for v in values])


def _single(value, shifted=None):
    return Sample("s", {"Ep": value}, {"Ep": value if shifted is None else shifted}, [])


def test_spread_rule_on_constructed_cases():
    reference = _sample([0.9, 1.0, 1.1, 1.05])          # median 1.025, range 0.2
    assert reference.center("Ep") == pytest.approx(1.025) and reference.spread("Ep") == pytest.approx(0.2)
    inside = compare(reference, _single(1.2), "Ep")      # 0.175 < 0.2
    assert inside["effect"] is False and inside["difference"] == pytest.approx(0.175)
    outside = compare(reference, _single(1.25), "Ep")    # 0.225 > 0.2
    assert outside["effect"] is True
    # the larger of the two ranges decides: a wide variant swallows the same difference
    wide = compare(reference, _sample([0.9, 1.25, 1.5]), "Ep")
    assert wide["spread"] == pytest.approx(0.6) and wide["effect"] is False
    # a law that needs no ensemble: its spread is what the 1e-12 rad perturbation changed
    assert compare(_single(1.0, 1.0 + 1e-14), _single(1.0 + 1e-12), "Ep")["effect"] is True
    assert compare(_single(1.0, 1.0 + 1e-12), _single(1.0 + 1e-13), "Ep")["effect"] is False
    assert compare(reference, Sample("none", {}, {}, []), "Ep")["effect"] is None


def test_the_need_for_an_ensemble_is_measured_by_a_direct_run():
    """AFTC-ISM's b(S) switching amplifies a 1e-12 rad change of q(0) beyond 1 %; FIBC's does not."""
    def change(name):
        file = ROOT / "scenarios" / "section5" / f"{name}.yaml"
        a = run_scenario(file)
        b = run_scenario(file, [f"components.arm.start.q=[{1.0 + 1e-12:.16e}, {1.0 + 1e-12:.16e}]"])
        return ensembles.max_change(a.indexes, b.indexes)

    assert change("aftc_ism") > ensembles.THRESHOLD
    assert change("fibc") < 1e-9


def test_index_window_is_3_s_excluded_to_20_s_included():
    """(66)-(67) as docs/equations.md reads them (R17): the N samples with 3 s < t <= 20 s."""
    run = run_scenario(ROOT / "scenarios" / "section5" / "fibc.yaml")
    inside = (run.t > 3.0 + 1e-9) & (run.t < 20.0 + 1e-9)
    assert inside.sum() == 17000 and run.t[inside][-1] == pytest.approx(20.0)
    for key, x in (("Ep", run.e), ("Ev", run.de), ("Etau", run.tau)):
        expected = math.sqrt(float(np.mean(np.sum(x[inside] ** 2, axis=1))))
        assert run.indexes[key] == pytest.approx(expected, rel=1e-12), key


def test_variants_of_a_switching_law_follow_its_decision():
    law = ensembles.Variant("rftc_ism", ROOT / "rftc_ism.yaml")
    fine = ensembles.Variant("rftc_ism_fault_0.1ms", ROOT / "rftc_ism.yaml", {"time.step": 1e-4})
    smooth = ensembles.Variant("fibc", ROOT / "fibc.yaml")
    samples = {"rftc_ism": _single(1.0, 1.05), "rftc_ism_fault_0.1ms": _single(1.0, 1.005),
               "fibc": _single(1.0, 1.0 + 1e-13)}
    assert ensembles.ensemble_names([law, fine, smooth], samples) == {"rftc_ism", "rftc_ism_fault_0.1ms"}
