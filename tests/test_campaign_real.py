"""A campaign of real co-simulations on Dask workers, checked against direct runs.

Each stored row must equal what a user gets by rerunning that case on its own with
``cosim run SCENARIO --set PATH=VALUE ...`` (the scenario loader, the builder and the master in
this process, on the FMUs of ``fmus/dist``): the FMUs shipped to the workers, the overrides
and the requirement evaluation change nothing. Short runs (6 s of simulated time) keep it quick.
"""

from __future__ import annotations

import warnings
from pathlib import Path

import numpy as np
import pytest
import yaml

from conftest import ROOT, fmu_file
from cosim.verify.store import CampaignTable
from cosim.verify.sweep import run_campaign

pytestmark = pytest.mark.slow


STOP = 6.0


def direct_run(scenario: Path, assignments: list[str]):
    """The ``cosim run --set`` path: load with overrides, build, run, compute (66)-(67)."""
    from cosim.engine.build import build
    from cosim.engine.scenario import load
    from cosim.aftc import indexes

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        built = build(load(scenario, assignments), scenario)
        result = built.master.run()
    binding = built.bindings["metrics"]
    return result, indexes.compute(result, binding.signals, binding.window)


def check_sampled_values_reach_the_fmus(result, values):
    """The row's sampled values are what the FMUs ran with, from their own outputs: the fault's
    gamma[2] is 1 before the sampled onset and the sampled effectiveness[2] after it (no ripple on
    joint 2), gamma[1] is (58)'s 0.7 + 0.01 sin(10 t) after it; the arm's kinetic energy output is
    0.5 dq' M(q) dq with M of (52), (55) for the sampled m1 (m2 = 1.5, l1 = 1, l2 = 0.8, J = 5)."""
    m1 = values["components.arm.parameters.m1"]
    onset = values["components.fault.parameters.tOnset"]
    eff2 = values["components.fault.parameters.effectiveness[2]"]
    assert 0.5 * 0.8 <= m1 <= 0.5 * 1.2 and 4.0 <= onset <= 5.0 and 0.5 <= eff2 <= 0.9
    t = result.time
    before, after = t < onset - 1e-6, t >= onset + 1e-6
    assert before.sum() >= 3900 and after.sum() >= 900
    gamma1, gamma2 = result.column("fault.gamma[1]"), result.column("fault.gamma[2]")
    assert np.all(gamma1[before] == 1.0) and np.all(gamma2[before] == 1.0)
    np.testing.assert_allclose(gamma2[after], eff2, rtol=0, atol=1e-15)
    np.testing.assert_allclose(gamma1[after], 0.7 + 0.01 * np.sin(10.0 * t[after]), rtol=0, atol=1e-12)
    m2, l1, l2, J1, J2 = 1.5, 1.0, 0.8, 5.0, 5.0
    W1, W2, W3 = (m1 + m2) * l1**2 + m2 * l2**2 + J1, m2 * l1 * l2, m2 * l2**2
    W4 = W3 + J2
    q2 = result.column("arm.q[2]")
    dq1, dq2 = result.column("arm.dq[1]"), result.column("arm.dq[2]")
    M11, M12 = W1 + 2 * W2 * np.cos(q2), W3 + W2 * np.cos(q2)
    ekin = 0.5 * (M11 * dq1**2 + 2 * M12 * dq1 * dq2 + W4 * dq2**2)
    moving = ekin > 1e-6
    assert moving.sum() > 1000
    np.testing.assert_allclose(result.column("arm.Ekin")[moving], ekin[moving], rtol=1e-9)


def test_campaign_rows_equal_direct_runs_with_the_same_values(tmp_path, dask_client):
    for name in ("TwoLinkArm", "ActuatorFault"):
        fmu_file(name)
    section5 = ROOT / "scenarios" / "section5"
    campaign = {
        "name": "real", "seed": 5, "runs": 2,
        "variants": [{"name": "pd", "base": str(section5 / "pd.yaml"), "set": {"time.stop": STOP}},
                     {"name": "aftc_ism", "base": str(section5 / "aftc_ism.yaml"), "set": {"time.stop": STOP}}],
        "monte_carlo": {
            "components.arm.parameters.m1": {"relative": 0.2},
            "components.fault.parameters.tOnset": {"distribution": "uniform", "low": 4.0, "high": 5.0},
            "components.fault.parameters.effectiveness[2]": {"distribution": "uniform", "low": 0.5, "high": 0.9},
        },
        "requirements": [{"name": "e2_after_3s", "kind": "bound", "signal": "controller.e[2]",
                          "max": 1e-2, "t_from": 3.0}],
    }
    path = tmp_path / "campaign.yaml"
    path.write_text(yaml.safe_dump(campaign, sort_keys=False))
    summary = run_campaign(path, tmp_path / "out", client=dask_client, progress=False)
    assert summary.executed == 4 and summary.failed == 0
    rows = CampaignTable(tmp_path / "out" / "campaign.sqlite").rows()
    eps = {}
    for row in rows:
        assert row["status"] == "ok", row["reason"]
        assignments = [f"time.stop={STOP}"] + [f"{p}={v!r}" for p, v in row["values"].items()]
        result, indexes = direct_run(section5 / f"{row['variant']}.yaml", assignments)
        assert row["metrics"] == pytest.approx(indexes, rel=1e-12)
        e2 = result.column("controller.e[2]")[result.time >= 3.0]
        [check] = row["requirements"]
        assert check["value"] == pytest.approx(float(np.max(np.abs(e2))), rel=1e-12)
        eps[row["run_id"]] = row["metrics"]["Ep"]
        check_sampled_values_reach_the_fmus(result, row["values"])
    assert eps["pd/00000"] != eps["pd/00001"]  # the sampled plant and fault reach the FMUs
