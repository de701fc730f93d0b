"""``cosim sweep``: run (or resume) a campaign on Dask and store each run's row.

Execution: a :class:`distributed.LocalCluster` (processes, one thread each) by default, or an
existing cluster (``--scheduler``). A worker that dies has its runs rescheduled by Dask; a run
that raises is recorded as failed with the reason.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

from cosim.engine.claim import claim_folder
from cosim.engine.errors import ScenarioError, exit_code
from cosim.engine.output import json_safe

from .campaign import Campaign, CampaignError, load_campaign
from .plan import RunSpec, plan_runs
from .report import by_variant, requirement_names, worst_named
from .runs import RunFunction, check_scenario_document, execute_run, run_scenario_document
from .shipping import FmuShipment, VariantSetup, prepare_variants
from .store import CampaignTable
from .timeseries import prune


@dataclass
class Summary:
    """How a campaign invocation went.

    Attributes
    ----------
    total : int
        Runs in the campaign.
    skipped : int
        Runs already finished before this invocation (``--resume``).
    executed : int
        Runs stored by this invocation.
    failed : int
        Of those, the failed ones.
    out : Path
        The output folder.
    """

    total: int
    skipped: int
    executed: int = 0
    failed: int = 0
    out: Path = Path(".")

    @property
    def left(self) -> int:
        """Runs neither stored before nor by this invocation."""
        return self.total - self.skipped - self.executed


def fingerprint(campaign: Campaign, setups: list[VariantSetup], specs: list[RunSpec]) -> str:
    """Hash of what determines the table: campaign (but which time series it keeps), variant
    documents and the run plan."""
    content = json.dumps({
        "campaign": campaign.model_dump(mode="json", exclude={"keep_timeseries"}),
        "variants": [[s.name, s.document] for s in setups],
        "runs": [[s.run_id, json_safe(s.values)] for s in specs],
    }, sort_keys=True, default=str)
    return hashlib.sha256(content.encode()).hexdigest()


def open_store(out: Path, key: str, campaign: Campaign, resume: bool, fmus: dict | None = None) -> CampaignTable:
    """The output folder's table, checked against the campaign and ``--resume``; ``fmus``
    (variant -> FMU file name -> sha256) is stored with it."""
    store = CampaignTable(out / "campaign.sqlite")
    try:
        stored_key = store.meta("fingerprint")
        count = store.count()
        if stored_key is None and count:
            raise CampaignError("--out", f"{out} holds {count} runs without a campaign fingerprint "
                                         "(not written by cosim sweep): choose another --out")
        if stored_key is not None and stored_key != key and count:
            raise CampaignError("--out", f"{out} holds {count} runs of a different campaign (or of a "
                                         "changed one): choose another --out")
        if count and not resume:
            raise CampaignError("--out", f"{out} already holds {count} finished runs: pass --resume "
                                         "to continue, or choose another --out")
        store.rows()  # every stored row must read back (no bad JSON) before it is relied on
        store.set_meta("fingerprint", key)
        store.set_meta("campaign", json.dumps(campaign.model_dump(mode="json")))
        store.set_meta("fmus", json.dumps(fmus or {}))
    except BaseException:
        store.close()
        raise
    return store


def _client(workers: int, scheduler: str | None, dashboard: bool = False):
    """A client of the given scheduler, or of a new LocalCluster on 127.0.0.1 (its dashboard
    only when asked for, on 127.0.0.1 too); returns (client, cluster)."""
    from distributed import Client, LocalCluster

    if scheduler:
        try:
            return Client(scheduler, timeout="10s"), None
        except (OSError, ValueError) as err:
            raise CampaignError("--scheduler", f"cannot reach {scheduler}: {err}") from None
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                           host="127.0.0.1", dashboard_address="127.0.0.1:0" if dashboard else None)
    return Client(cluster), cluster


def _progress(total: int, initial: int, enabled: bool, label: str):
    """A tqdm bar over the campaign's runs."""
    from tqdm import tqdm

    return tqdm(total=total, initial=initial, unit="run", desc=label, disable=not enabled,
                dynamic_ncols=True, file=sys.stderr)


def run_campaign(campaign_file: str | Path, out: str | Path, run: RunFunction = run_scenario_document,
                 workers: int = 2, scheduler: str | None = None, client=None, resume: bool = False,
                 progress: bool = True, on_row: Callable[[dict, Any], None] | None = None,
                 check: Callable[[dict, Path], None] | None = None, dashboard: bool = False) -> Summary:
    """Run (or resume) a campaign and store each run's row as it finishes.

    Parameters
    ----------
    campaign_file : str or Path
        The campaign YAML.
    out : str or Path
        Output folder; the table is ``out/campaign.sqlite``.
    run : callable
        The run function (:data:`RunFunction`), picklable; default the co-simulation master.
    workers : int
        Workers of the LocalCluster started when neither ``scheduler`` nor ``client`` is given.
    scheduler : str, optional
        Address of an existing Dask scheduler.
    client : distributed.Client, optional
        An existing client to use (and leave open).
    resume : bool
        Skip the runs already stored; without it, an output folder with runs is refused.
    progress : bool
        Show the progress bar (done, failed, left).
    on_row : callable, optional
        Called as ``on_row(row, client)`` after each row is stored.
    check : callable, optional
        Called as ``check(document, file)`` on each variant's scenario before any run (``cosim
        sweep``: :func:`~cosim.verify.runs.check_scenario_document`, which loads its FMUs).
    dashboard : bool
        Serve the LocalCluster's Dask dashboard on 127.0.0.1 (its address is printed).

    Raises
    ------
    CampaignError
        A campaign, scenario or option that cannot be used (before anything runs).
    """
    campaign, campaign_file = load_campaign(campaign_file)
    if workers < 1:
        raise CampaignError("--workers", f"must be >= 1, got {workers}")
    setups = prepare_variants(campaign, campaign_file)
    by_name = {s.name: s for s in setups}
    try:
        specs = plan_runs(campaign, {s.name: s.document for s in setups})
    except CampaignError as err:
        err.file = err.file or str(campaign_file)
        raise
    try:
        claim = claim_folder(out)
    except ScenarioError as err:
        raise CampaignError(err.field, err.message, err.file) from None
    with claim:
        out = claim.folder
        fmus = {s.name: s.fmu_digests() for s in setups}
        store = open_store(out, fingerprint(campaign, setups, specs), campaign, resume, fmus)
        try:
            done = store.finished()
            pending = [s for s in specs if s.run_id not in done]
            summary = Summary(total=len(specs), skipped=len(specs) - len(pending), out=out)
            if pending:
                _execute(campaign, by_name, pending, store, summary, run, workers, scheduler, client,
                         progress, on_row, dashboard, check)
            if campaign.keep_timeseries == "worst":
                keep_worst(out, store.rows())
            return summary
        finally:
            store.close()


def _execute(campaign, by_name, pending, store, summary, run, workers, scheduler, client,
             progress, on_row, dashboard=False, check=None) -> None:
    """Check each variant's scenario (``check``), submit the pending runs and store each row
    as its future completes."""
    from distributed import as_completed

    own_client, cluster = (client, None) if client is not None else _client(workers, scheduler, dashboard)
    if cluster is not None and dashboard:
        print(f"Dask dashboard: {cluster.dashboard_link}", file=sys.stderr)
    futures = {}
    token = os.urandom(4).hex()
    keep = None if campaign.keep_timeseries == "none" else str(summary.out)
    bar = _progress(summary.total, summary.skipped, progress, campaign.name)
    try:
        for setup in by_name.values() if check is not None else ():
            check(setup.source, setup.file)
        blobs = {sha: blob for s in by_name.values() for sha, blob in s.fmus.items()}
        if blobs:
            own_client.register_plugin(FmuShipment(blobs), name=f"cosim-fmus-{_blob_key(blobs)}")
        for spec in pending:
            setup = by_name[spec.variant]
            future = own_client.submit(execute_run, spec, setup.document, str(setup.file),
                                       setup.requirements, run, keep, key=f"cosim-run-{spec.run_id}-{token}",
                                       retries=campaign.retries, pure=False)
            futures[future] = spec
        completed = as_completed(list(futures))
        for future in completed:
            spec = futures.pop(future)  # released once stored: a lost worker recomputes only the rest
            if future.status == "cancelled":  # not run: left for --resume, never stored
                continue
            row = _row_of(future, spec)
            store.insert(row)
            future.release()
            del future
            summary.executed += 1
            summary.failed += row["status"] != "ok"
            bar.update(1)
            bar.set_postfix(done=summary.skipped + summary.executed, failed=summary.failed, left=summary.left)
            if on_row is not None:
                on_row(row, own_client)
    finally:
        bar.close()
        pending_futures = [f for f in futures if not f.done()]
        if pending_futures:
            own_client.cancel(pending_futures)
        if client is None:
            own_client.close()
            if cluster is not None:
                cluster.close()


def keep_worst(out: Path, rows: list[dict]) -> None:
    """Of the kept time series, remove all but those of the runs the report names as worst."""
    names = requirement_names(rows)
    worst = worst_named(by_variant(rows), names)
    prune(out, {(row["variant"], row["run_id"]) for row in worst})


def _blob_key(blobs: dict) -> str:
    """A short key naming a set of shipped FMUs."""
    return hashlib.sha256("".join(sorted(blobs)).encode()).hexdigest()[:12]


def _row_of(future, spec: RunSpec) -> dict:
    """The row of a completed future; a future that errored (a worker lost too often) is a failed row."""
    if future.status == "finished":
        return future.result()
    try:
        error = future.exception()
        reason = f"{type(error).__name__}: {error}".splitlines()[0]
    except Exception as err:  # cancelled or lost: still recorded, never dropped
        reason = f"{type(err).__name__}: {err}".splitlines()[0]
    return {"run_id": spec.run_id, "variant": spec.variant, "index": spec.index,
            "grid_index": spec.grid_index, "sample": spec.sample, "seed": spec.seed,
            "values": json_safe(spec.values), "metrics": {}, "requirements": [],
            "status": "failed", "reason": reason, "warnings": [], "wall_time": None, "worker": None}


def sweep_parser() -> argparse.ArgumentParser:
    """Arguments of ``cosim sweep``."""
    p = argparse.ArgumentParser(prog="cosim sweep", description="Run a verification campaign "
                                "(grid and Monte Carlo over scenario values) on Dask.")
    p.add_argument("campaign", type=Path, help="campaign YAML file")
    p.add_argument("--out", type=Path, default=None, help="output folder (default: results/<campaign name>)")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                   help="workers of the local Dask cluster (default: the number of cores)")
    p.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="use an existing Dask scheduler, e.g. tcp://10.0.0.5:8786")
    p.add_argument("--resume", action="store_true", help="skip the runs already stored in --out")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--dashboard", action="store_true",
                   help="serve the local cluster's Dask dashboard on 127.0.0.1 (default: none)")
    return p


def main_sweep(argv=None) -> int:
    """``cosim sweep``: exit 0 when every run is stored, 2 on bad input, 130 when interrupted."""
    args = sweep_parser().parse_args(argv)
    out = args.out
    try:
        if out is None:
            campaign, _ = load_campaign(args.campaign)
            out = Path("results") / campaign.name
        summary = run_campaign(args.campaign, out, workers=args.workers, scheduler=args.scheduler,
                               resume=args.resume, progress=not args.no_progress and sys.stderr.isatty(),
                               check=check_scenario_document, dashboard=args.dashboard)
    except ScenarioError as err:
        return exit_code(err)
    except KeyboardInterrupt:
        print(f"interrupted: the finished runs are stored in {out or 'the output folder'}; "
              "run again with --resume", file=sys.stderr)
        return 130
    print(f"{args.campaign}: {summary.total} runs, {summary.skipped} already done, "
          f"{summary.executed} run now ({summary.failed} failed); table {summary.out / 'campaign.sqlite'}")
    return 0
