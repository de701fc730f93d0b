"""Campaign throughput on 1 and 2 Dask workers: runs per second and the speed-up.

Runs the same Monte Carlo campaign (Section 5, a controller's scenario, plant masses +-20 %,
fault onset in [4, 12] s) on a LocalCluster of 1 worker, then of 2 workers. Cluster start-up
and each worker's first imports are excluded: every worker runs one warm-up scenario first.
The goal on a 2-core machine is a speed-up of at least 1.7.

Usage::

    .venv/bin/python benchmarks/campaign_scaling.py [--runs 16] [--controller aftc_ism] [--stop 20]
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

import yaml
from distributed import Client, LocalCluster

from cosim.verify.runs import run_scenario_document
from cosim.verify.store import CampaignTable
from cosim.verify.sweep import run_campaign

ROOT = Path(__file__).resolve().parents[1]


def write_campaign(folder: Path, controller: str, runs: int, stop: float) -> Path:
    """A Monte Carlo campaign over one Section 5 scenario."""
    campaign = {
        "name": f"scaling_{controller}",
        "base": str(ROOT / "scenarios" / "section5" / f"{controller}.yaml"),
        "seed": 1, "runs": runs,
        "variants": [{"name": controller, "set": {"time.stop": stop}}],
        "monte_carlo": {
            "components.arm.parameters.m1": {"relative": 0.2},
            "components.arm.parameters.m2": {"relative": 0.2},
            "components.fault.parameters.tOnset": {"distribution": "uniform", "low": 4.0, "high": 12.0},
        },
        "requirements": [{"name": "Ep", "kind": "metric", "metric": "Ep", "max": 5e-3}],
    }
    path = folder / "campaign.yaml"
    path.write_text(yaml.safe_dump(campaign, sort_keys=False))
    return path


def warm_up(scenario: str) -> int:
    """Import everything and run the scenario once for a second of simulated time."""
    import warnings

    document = yaml.safe_load(Path(scenario).read_text())
    document["time"]["stop"] = 1.0
    for component in document["components"].values():
        if "fmu" in component:
            component["fmu"] = str((Path(scenario).parent / component["fmu"]).resolve())
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        run_scenario_document(document, Path(scenario))
    return os.getpid()


def measure(workers: int, campaign: Path, out: Path, scenario: str) -> tuple[float, int, float, float]:
    """Wall time of the campaign on ``workers`` workers (after warm-up), its run count, and
    the mean wall and CPU time of one run on its worker (wall above CPU: the cores are contended)."""
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                      dashboard_address=":0") as cluster, Client(cluster) as client:
        client.run(warm_up, scenario)
        started = time.perf_counter()
        summary = run_campaign(campaign, out, client=client, progress=False)
        elapsed = time.perf_counter() - started
    if summary.failed:
        print(f"warning: {summary.failed} runs failed", file=sys.stderr)
    store = CampaignTable(out / "campaign.sqlite")
    rows = store.rows()
    store.close()
    wall = sum(r["wall_time"] for r in rows) / len(rows)
    cpu = sum(r["cpu_time"] for r in rows) / len(rows)
    return elapsed, summary.executed, wall, cpu


def main(argv=None) -> int:
    """Measure 1 and 2 workers and print runs per second and the ratio."""
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", type=int, default=16, help="runs per measurement (default 16)")
    p.add_argument("--controller", default="aftc_ism", help="scenarios/section5/<controller>.yaml")
    p.add_argument("--stop", type=float, default=20.0, help="simulated time per run, s")
    args = p.parse_args(argv)
    scenario = str(ROOT / "scenarios" / "section5" / f"{args.controller}.yaml")
    load_before = os.getloadavg()[0]
    with tempfile.TemporaryDirectory() as tmp:
        campaign = write_campaign(Path(tmp), args.controller, args.runs, args.stop)
        rates = {}
        for workers in (1, 2):
            elapsed, runs, wall, cpu = measure(workers, campaign, Path(tmp) / f"out{workers}", scenario)
            rates[workers] = runs / elapsed
            print(f"{workers} worker(s): {runs} runs in {elapsed:.2f} s = {rates[workers]:.3f} runs/s; "
                  f"one run {wall:.3f} s wall, {cpu:.3f} s CPU; workers busy "
                  f"{runs * wall / elapsed / workers:.0%} of the time, on a core {cpu / wall:.0%} of it")
    ratio = rates[2] / rates[1]
    print(f"speed-up with 2 workers: {ratio:.2f} (goal >= 1.7 on 2 cores; cores here: {os.cpu_count()}; "
          f"load average before: {load_before:.2f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
