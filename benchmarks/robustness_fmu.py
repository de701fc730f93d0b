"""The robustness campaign on the all-FMU Section 5 scenarios: wall time of ``cosim sweep``.

The campaign is scenarios/campaigns/robustness.yaml (200 sampled plants and faults, four
controllers: 800 runs) with each variant's base moved from scenarios/section5/ to
scenarios/section5_fmu/ (every component an FMU, so every step runs in the master's C kernel).
The figure is the whole ``cosim sweep --workers 2`` command, cluster start-up included; the
table's per-run wall and CPU times show where a run's time goes. ``--python`` also runs the
original campaign (Python controllers) for comparison.

Goal (issue 13): 800 runs in at most 30 s on 2 workers.

Usage: ``python benchmarks/robustness_fmu.py [--workers 2] [--python]``
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

from cosim.verify.store import CampaignTable

ROOT = Path(__file__).resolve().parents[1]
CAMPAIGNS = ROOT / "scenarios" / "campaigns"
COSIM = Path(sys.executable).with_name("cosim")


def variant_file(folder: Path, fmu: bool) -> Path:
    """robustness.yaml with absolute bases, in section5_fmu/ when ``fmu``."""
    campaign = yaml.safe_load((CAMPAIGNS / "robustness.yaml").read_text())
    for variant in campaign["variants"]:
        base = (CAMPAIGNS / variant["base"]).resolve()
        variant["base"] = str(base.parents[1] / "section5_fmu" / base.name if fmu else base)
    campaign["name"] += "_fmu" if fmu else ""
    path = folder / f"{campaign['name']}.yaml"
    path.write_text(yaml.safe_dump(campaign, sort_keys=False))
    return path


def sweep(campaign: Path, out: Path, workers: int) -> float:
    """Wall time of ``cosim sweep``, s."""
    began = time.perf_counter()
    subprocess.run([COSIM, "sweep", campaign, "--out", out, "--workers", str(workers),
                    "--no-progress"], check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - began


def report(label: str, elapsed: float, out: Path) -> None:
    """Print the campaign's time and its runs' medians per variant."""
    table = CampaignTable(out / "campaign.sqlite")
    rows = table.rows()
    table.close()
    failed = sum(r["status"] != "ok" for r in rows)
    print(f"{label}: {len(rows)} runs in {elapsed:.1f} s = {len(rows) / elapsed:.1f} runs/s "
          f"({failed} failed)")
    for variant in sorted({r["variant"] for r in rows}):
        mine = [r for r in rows if r["variant"] == variant]
        wall = statistics.median(r["wall_time"] for r in mine)
        cpu = statistics.median(r["cpu_time"] for r in mine)
        print(f"  {variant:10s} one run: {wall * 1e3:6.0f} ms wall, {cpu * 1e3:6.0f} ms CPU (median)")


def main() -> None:
    """Measure and print."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--python", action="store_true", help="also the Python-controller campaign")
    args = parser.parse_args()
    print(f"load average before: {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    with tempfile.TemporaryDirectory() as folder:
        for fmu in (True, False) if args.python else (True,):
            campaign, out = variant_file(Path(folder), fmu), Path(folder) / f"out{int(fmu)}"
            elapsed = sweep(campaign, out, args.workers)
            report(f"{campaign.stem} on {args.workers} workers (goal for the FMU one: <= 30 s)",
                   elapsed, out)


if __name__ == "__main__":
    main()
