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
from distributed import Client, LocalCluster

from conftest import ROOT, fmu_file
from cosim.campaign import ResultStore, run_campaign

STOP = 6.0


def direct_run(scenario: Path, assignments: list[str]):
    """The ``cosim run --set`` path: load with overrides, build, run, compute (66)-(67)."""
    from cosim import metrics
    from cosim.build import build
    from cosim.scenario import load

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        built = build(load(scenario, assignments), scenario)
        result = built.master.run()
    return result, metrics.compute(result, built.metrics, built.window)


def test_campaign_rows_equal_direct_runs_with_the_same_values(tmp_path):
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
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0") as cluster, \
            Client(cluster) as client:
        summary = run_campaign(path, tmp_path / "out", client=client, progress=False)
    assert summary.executed == 4 and summary.failed == 0
    rows = ResultStore(tmp_path / "out" / "campaign.sqlite").rows()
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
    assert eps["pd/00000"] != eps["pd/00001"]  # the sampled plant and fault reach the FMUs
