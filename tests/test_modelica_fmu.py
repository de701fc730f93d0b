"""Each AFTC.Examples bench, simulated with rumoca, agrees with the same configuration of the
FMUs to 1e-6 (rad for the arm, N.m and 1 for the drive and the fault).

The bench inputs are continuous functions of time, while a Co-Simulation FMU holds its inputs
over each communication step. The comparison therefore goes through the FMUs' Model Exchange
interface: scipy's solve_ivp (DOP853, rtol 1e-11) integrates the FMU's states, with the exact
inputs u(t) set at every right-hand-side call and the bench's connections propagated, each
sample ending an integration interval, and the FMUs' time events (the fault onsets) handled in
event mode at their instants. Outputs are compared at the bench's sample times, right
limits at events.
"""

from __future__ import annotations

import numpy as np
import pytest

from conftest import fmu_file
from support.modelica_helpers import BENCHES, ModelExchangeRun, simulate_example

TOLERANCE = 1e-6


def run_fmus(bench):
    """The bench's compared outputs on its grid, from the FMUs through Model Exchange."""
    run = ModelExchangeRun(bench, fmu_file)
    try:
        return run.run()
    finally:
        run.close()


@pytest.mark.parametrize("bench", sorted(BENCHES))
def test_example_agrees_with_the_fmus(bench):
    """Every compared output of every instance of the bench, rumoca against the FMU."""
    modelica = simulate_example(bench)
    fmu = run_fmus(BENCHES[bench])
    worst = {name: float(np.max(np.abs(modelica[name] - fmu[name]))) for name in fmu}
    over = {k: v for k, v in worst.items() if not v < TOLERANCE}
    assert not over, f"{bench}: rumoca and the FMU differ by more than {TOLERANCE}: {over}"


def test_the_benches_move():
    """The comparison is not between two idle models: each bench's compared outputs vary."""
    for bench in BENCHES.values():
        modelica = simulate_example(bench.name)
        for instance in bench.instances:
            spans = [np.ptp(modelica[f"{instance.name}.{n}"]) for n in instance.outputs]
            assert max(spans) > 0.1, f"{bench.name}.{instance.name} hardly changes"


def test_the_fault_onset_is_an_event_of_both():
    """FaultKindsBench: the stuck joint's output is tauIn at 2.5 s from that sample on, in rumoca
    and in the FMU (an onset on the sample grid is handled at its instant, not a step later)."""
    bench = BENCHES["FaultKindsBench"]
    instance = bench.instances[0]
    grid = bench.grid
    k = int(np.argmin(np.abs(grid - 2.5)))
    stuck_value = instance.inputs(2.5)["tauIn[1]"]
    modelica = simulate_example(bench.name)["stuckAndBias.tauOut[1]"]
    fmu = run_fmus(bench)["stuckAndBias.tauOut[1]"]
    for series in (modelica, fmu):
        assert series[k - 1] == pytest.approx(instance.inputs(grid[k - 1])["tauIn[1]"], abs=1e-12)
        assert np.allclose(series[k:], stuck_value, atol=1e-12, rtol=0)
