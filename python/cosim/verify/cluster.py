"""The one way the package starts or reaches a Dask cluster.

A local cluster (:func:`local_cluster`) runs its scheduler in this process and one worker
process per core, one thread each, all listening on 127.0.0.1 only. No HTTP server listens
but the scheduler's when the dashboard is asked for (then on 127.0.0.1, port chosen by the
system): Dask starts one on every node, :class:`NoHttpServer` stops it on each worker
(restarted ones too) and :func:`local_cluster` on the scheduler. Dask's own log lines (a peer that closed, bytes that are
not Dask's protocol sent to a port) are silenced below ``CRITICAL``, so junk on a port never
fills the terminal; the command reports what went wrong in one line.

A SIGINT or SIGTERM while the cluster starts is held until it has started (a cluster cut short
while starting prints tracebacks of its own), then the cluster is closed and
:class:`KeyboardInterrupt` raised.
"""

from __future__ import annotations

import contextlib
import logging
import os
import signal

from distributed import WorkerPlugin

from cosim.engine.interrupts import Terminated, held_signals

QUIET = logging.CRITICAL
"""The level of Dask's loggers while a cluster is in use."""

LOGGERS = ("distributed", "tornado", "bokeh", "asyncio")

KEEP_RESTARTING = "3650 days"
"""Dask's ``distributed.deploy.lost-worker-timeout`` in this process: by default a local
cluster gives a worker up for good (closes its nanny) when it has not come back 15 s after it
died, which leaves a campaign whose runs kill their workers with no worker at all. The nanny
restarts a dead worker by itself; the campaign bounds the tries of each run."""


class ClusterError(Exception):
    """The Dask scheduler cannot be reached or was lost (``str()``: one line)."""


class NoHttpServer(WorkerPlugin):
    """A worker plugin that stops the worker's HTTP server (and so its dashboard port)."""

    idempotent = True
    name = "cosim-no-http-server"

    def setup(self, worker) -> None:
        """Stop the worker's HTTP server as the plugin is registered or the worker starts."""
        server = getattr(worker, "http_server", None)
        if server is not None:
            server.stop()


@contextlib.contextmanager
def quiet_logs():
    """Within the block, Dask's loggers (and their children, which Dask gives levels of their
    own) print nothing below CRITICAL (no tracebacks)."""
    names = [n for n in list(logging.root.manager.loggerDict) if n.split(".")[0] in LOGGERS]
    loggers = [logging.getLogger(name) for name in set(names) | set(LOGGERS)]
    levels = [lg.level for lg in loggers]
    for lg in loggers:
        lg.setLevel(QUIET)
    try:
        yield
    finally:
        for lg, level in zip(loggers, levels):
            lg.setLevel(level)


def local_cluster(workers: int | None = None, dashboard: bool = False, allowed_failures: int | None = None):
    """A new LocalCluster on 127.0.0.1 and its client: ``(client, cluster)``.

    Parameters
    ----------
    workers : int, optional
        Worker processes (default: the number of cores), one thread each.
    dashboard : bool
        Serve the dashboard on 127.0.0.1 (its address is ``cluster.dashboard_link``); without
        it no HTTP server listens.
    allowed_failures : int, optional
        Dask's ``distributed.scheduler.allowed-failures`` for this cluster: the times a task may
        be on a worker that dies before Dask gives it up (``KilledWorker``).

    Raises
    ------
    KeyboardInterrupt
        SIGINT or SIGTERM came while the cluster started (the cluster is closed again).
    """
    import dask
    from distributed import Client, LocalCluster

    dask.config.set({"distributed.deploy.lost-worker-timeout": KEEP_RESTARTING})
    config = {} if allowed_failures is None else {"distributed.scheduler.allowed-failures": allowed_failures}
    with held_signals() as received, dask.config.set(config):
        cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1,
                               processes=True, host="127.0.0.1", silence_logs=QUIET,
                               dashboard_address="127.0.0.1:0", worker_dashboard_address="127.0.0.1:0")
        client = Client(cluster)
        client.register_plugin(NoHttpServer())  # the dashboard is the scheduler's
        if not dashboard:
            cluster.scheduler.http_server.stop()
    if received:
        close(client, cluster)
        raise Terminated("by SIGTERM") if received[-1] == signal.SIGTERM else KeyboardInterrupt()
    return client, cluster


def connect(scheduler: str, timeout: str = "10s"):
    """A client of an existing scheduler (``tcp://HOST:PORT``).

    Raises
    ------
    ClusterError
        The scheduler cannot be reached.
    """
    from distributed import Client

    try:
        with held_signals() as received:
            client = Client(scheduler, timeout=timeout)
    except (OSError, ValueError, TimeoutError) as err:
        raise ClusterError(f"cannot reach {scheduler}: {err}") from None
    if received:
        close(client, None)
        raise KeyboardInterrupt()
    return client


def close(client, cluster) -> None:
    """Close a client and its cluster, ignoring a peer already gone, signals held meanwhile."""
    with held_signals(), quiet_logs():
        for closing in (client, cluster):
            if closing is not None:
                with contextlib.suppress(Exception):
                    closing.close()
