"""``cosim sweep``: run (or resume) a campaign on Dask and store each run's row.

Execution: a local cluster (:mod:`cosim.verify.cluster`) by default, or an existing cluster
(``--scheduler``). A row is stored only as its run returned it (its result, or the failure it
raised); a run whose worker died is run again (:class:`Runs`), and one that was running each
time its worker died, ``retries + 1`` times, is stored as failed with that cause.
"""

from __future__ import annotations

import argparse
import contextlib
import hashlib
import json
import os
import sys
import time as wallclock
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

from cosim.engine.outfolder import claim_folder, folder_argument
from cosim.engine.errors import EXIT_RUN_FAILED, ScenarioError, exit_code
from cosim.engine.output import json_safe

from .cluster import ClusterError, close, connect, local_cluster, quiet_logs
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
    unstored : list of (str, str)
        Runs left without a row (run id, why): ``--resume`` runs them.
    """

    total: int
    skipped: int
    executed: int = 0
    failed: int = 0
    out: Path = Path(".")
    unstored: list = field(default_factory=list)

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


def open_store(out: Path, key: str, campaign: Campaign, resume: bool, fmus: dict | None = None,
               planned: int = 0) -> CampaignTable:
    """The output folder's table, checked against the campaign and ``--resume``; ``fmus``
    (variant -> FMU file name -> sha256) and ``planned`` (the number of runs) are stored with it."""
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
        store.set_meta("planned", str(planned))
    except BaseException:
        store.close()
        raise
    return store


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
        claim = claim_folder(out, kind="campaign")
    except ScenarioError as err:
        raise CampaignError(err.field, err.message, err.file) from None
    with claim:
        out = claim.folder
        fmus = {s.name: s.fmu_digests() for s in setups}
        store = open_store(out, fingerprint(campaign, setups, specs), campaign, resume, fmus, len(specs))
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
    as its run returns it (see :class:`Runs`)."""
    with quiet_logs():
        own_client, cluster = (client, None) if client is not None else _client(
            workers, scheduler, dashboard, campaign.retries)
        bar = None
        try:
            if cluster is not None and dashboard:
                print(f"Dask dashboard: {cluster.dashboard_link}", file=sys.stderr)
            for setup in by_name.values() if check is not None else ():
                check(setup.source, setup.file)
            blobs = {sha: blob for s in by_name.values() for sha, blob in s.fmus.items()}
            if blobs:
                own_client.register_plugin(FmuShipment(blobs), name=f"cosim-fmus-{_blob_key(blobs)}")
            bar = _progress(summary.total, summary.skipped, progress, campaign.name)
            keep = None if campaign.keep_timeseries == "none" else str(summary.out)
            runs = Runs(own_client, by_name, run, campaign.retries, keep=keep,
                        idle_limit=IDLE_LIMIT if cluster is not None else None)
            try:
                for row in runs.rows(pending):
                    store.insert(row)
                    summary.executed += 1
                    summary.failed += row["status"] != "ok"
                    bar.update(1)
                    bar.set_postfix(done=summary.skipped + summary.executed, failed=summary.failed,
                                    left=summary.left)
                    if on_row is not None:
                        on_row(row, own_client)
            finally:
                summary.unstored = runs.unstored
                runs.cancel()
        finally:
            if bar is not None:
                bar.close()
            if client is None:
                close(own_client, cluster)


def _client(workers: int, scheduler: str | None, dashboard: bool, retries: int):
    """``(client, cluster)``: of the given scheduler (cluster None), or of a new local cluster
    where a task may be on a dying worker ``retries + 1`` times."""
    if scheduler:
        try:
            return connect(scheduler), None
        except ClusterError as err:
            raise CampaignError("--scheduler", str(err)) from None
    return local_cluster(workers, dashboard, allowed_failures=retries)


class Runs:
    """The runs of one invocation on Dask, yielded as table rows.

    A row is always the one the run returned (:func:`~cosim.verify.runs.execute_run`: its
    result, or its own failure). A future that errs (``KilledWorker``) or is lost is not a
    run's failure: the run is submitted again, unless it was running each time its worker
    died (the worker's start and end events tell), ``retries + 1`` times: then its row is
    failed with the cause, "the worker process died while running it". A run that still has no
    row after :data:`MAX_SUBMITS` submissions is left unstored (``--resume`` runs it) and
    counted in :attr:`unstored`.
    """

    def __init__(self, client, by_name: dict, run, retries: int, keep: str | None = None,
                 idle_limit: float | None = None):
        self.client, self.by_name, self.run, self.retries, self.keep = client, by_name, run, retries, keep
        self.idle_limit, self.idle_since, self.looked = idle_limit, None, 0.0
        self.token = os.urandom(4).hex()
        self.address = client.scheduler.address
        self.topic = f"cosim-runs-{self.token}"
        self.submits: dict[str, int] = {}
        self.deaths: dict[str, list[str]] = {}   # run id -> workers it was running on when they died
        self.running: dict[str, str] = {}        # run id -> the worker it started on
        self.futures: dict = {}
        self.unstored: list[tuple[str, str]] = []  # (run id, why)
        client.subscribe_topic(self.topic, self._event)

    def _event(self, event) -> None:
        """A worker's ``start``/``end`` event of a run (in the client's event loop)."""
        message = event[1]
        run_id, where = message["run"], message["process"]
        if message["event"] == "start":
            previous = self.running.pop(run_id, None)
            if previous is not None:   # it started again: the last start never ended
                self.deaths.setdefault(run_id, []).append(previous)
            self.running[run_id] = where
        elif self.running.get(run_id) == where:
            del self.running[run_id]

    def submit(self, spec: RunSpec):
        """Submit one run (a new key each time)."""
        setup = self.by_name[spec.variant]
        count = self.submits[spec.run_id] = self.submits.get(spec.run_id, 0) + 1
        future = self.client.submit(execute_run, spec, setup.document, str(setup.file), setup.requirements,
                                    self.run, self.topic, self.keep,
                                    key=f"cosim-run-{spec.run_id}-{self.token}-{count}",
                                    pure=False)
        self.futures[future] = spec
        return future

    def rows(self, pending: list[RunSpec]):
        """Submit ``pending`` and yield each run's row as it arrives.

        Raises
        ------
        ClusterError
            The scheduler was lost, or (``idle_limit``) no worker was up for that long.
        """
        from distributed import as_completed

        completed = as_completed([self.submit(spec) for spec in pending])
        while not completed.is_empty():
            batch = completed.next_batch(block=False)
            if not batch:
                self._watch()
                wallclock.sleep(POLL)
                continue
            for future in batch:
                spec = self.futures.pop(future)
                row = self._row(future, spec)
                future.release()  # released once stored: a lost worker recomputes only the rest
                if row is not None:
                    yield row
                elif self.submits[spec.run_id] < MAX_SUBMITS:
                    completed.add(self.submit(spec))

    def _watch(self) -> None:
        """Raise ClusterError when the scheduler is gone, or no worker was up for ``idle_limit`` s."""
        now = wallclock.monotonic()
        if self.idle_limit is None or now - self.looked < 1.0:
            return
        self.looked = now
        try:
            workers = len(self.client.nthreads())
        except Exception:  # the scheduler is gone (OSError, CommClosedError, a closed client)
            self._check_connected()
            raise ClusterError(f"lost the connection to the Dask scheduler {self.address}") from None
        self.idle_since = None if workers else (self.idle_since or now)
        if self.idle_since is not None and now - self.idle_since > self.idle_limit:
            raise ClusterError(f"no Dask worker has been up for {self.idle_limit:.0f} s")

    def _row(self, future, spec: RunSpec) -> dict | None:
        """The run's row, a row of the run that killed its worker, or None (submit again)."""
        from distributed import CancelledError

        try:
            return future.result()
        except CancelledError:
            self._check_connected()
            self.unstored.append((spec.run_id, "cancelled"))
            self.submits[spec.run_id] = MAX_SUBMITS
            return None
        except Exception as err:  # KilledWorker, a lost future: not the run's failure
            self._check_connected()
            why = f"{type(err).__name__}: {err}".splitlines()[0]
        deaths = self.deaths.get(spec.run_id, []) + [w for r, w in self.running.items() if r == spec.run_id]
        self.running.pop(spec.run_id, None)
        self.deaths[spec.run_id] = deaths
        if len(deaths) > self.retries:
            return worker_died_row(spec, deaths)
        if self.submits[spec.run_id] >= MAX_SUBMITS:
            self.unstored.append((spec.run_id, why))
        return None

    def _check_connected(self) -> None:
        """Raise ClusterError when the client has lost its scheduler."""
        if self.client.status != "running":   # "connecting": its futures are cancelled
            raise ClusterError(f"lost the connection to the Dask scheduler {self.address}")

    def cancel(self) -> None:
        """Cancel the runs not yet stored (they are left for ``--resume``)."""
        waiting = [f for f in self.futures if not f.done()]
        if waiting:
            with contextlib.suppress(Exception):
                self.client.cancel(waiting)
        with contextlib.suppress(Exception):
            self.client.unsubscribe_topic(self.topic)


POLL = 0.05
"""Seconds between two looks at the finished futures when none is ready."""

IDLE_LIMIT = 300.0
"""Seconds a local cluster may have no worker up (each keeps failing to start) before the sweep
ends with an error (the stored rows kept)."""

MAX_SUBMITS = 20
"""Submissions of one run whose future keeps erring without its worker dying while it runs
(e.g. queued on workers that others kill): then it is left for ``--resume``."""


def worker_died_row(spec: RunSpec, workers: list[str]) -> dict:
    """The failed row of a run that was running each time its worker died (``workers``)."""
    return {"run_id": spec.run_id, "variant": spec.variant, "index": spec.index,
            "grid_index": spec.grid_index, "sample": spec.sample, "seed": spec.seed,
            "values": json_safe(spec.values), "metrics": {}, "requirements": [], "status": "failed",
            "reason": "the worker process died while running it",
            "warnings": [], "wall_time": None, "worker": workers[-1]}


def keep_worst(out: Path, rows: list[dict]) -> None:
    """Of the kept time series, remove all but those of the runs the report names as worst."""
    names = requirement_names(rows)
    worst = worst_named(by_variant(rows), names)
    prune(out, {(row["variant"], row["run_id"]) for row in worst})


def _blob_key(blobs: dict) -> str:
    """A short key naming a set of shipped FMUs."""
    return hashlib.sha256("".join(sorted(blobs)).encode()).hexdigest()[:12]


def sweep_parser() -> argparse.ArgumentParser:
    """Arguments of ``cosim sweep``."""
    p = argparse.ArgumentParser(prog="cosim sweep", description="Run a verification campaign "
                                "(grid and Monte Carlo over scenario values) on Dask.")
    p.add_argument("campaign", type=Path, help="campaign YAML file")
    p.add_argument("--out", type=folder_argument, default=None, help="output folder (default: results/<campaign name>)")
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
    """``cosim sweep``: exit 0 when every run is stored, 1 when some could not be (a lost
    scheduler), 2 on bad input, 130 when interrupted."""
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
    except ClusterError as err:
        print(f"error: {err}; the finished runs are stored in {out}: run again with --resume",
              file=sys.stderr)
        return EXIT_RUN_FAILED
    except KeyboardInterrupt:
        print(f"interrupted: the finished runs are stored in {out or 'the output folder'}; "
              "run again with --resume", file=sys.stderr)
        return 130
    print(f"{args.campaign}: {summary.total} runs, {summary.skipped} already done, "
          f"{summary.executed} run now ({summary.failed} failed); table {summary.out / 'campaign.sqlite'}")
    if summary.unstored:
        run_id, why = summary.unstored[0]
        print(f"error: {len(summary.unstored)} run(s) not stored (e.g. {run_id}: {why}): run again with "
              "--resume", file=sys.stderr)
        return EXIT_RUN_FAILED
    return 0
