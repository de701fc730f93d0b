"""Shared test fixtures: paths to the built FMUs and the project's folders; one BLAS thread."""

from __future__ import annotations

import os
from pathlib import Path

# One BLAS thread in the workers and every process they start (as the cosim command has): with
# a thread per core, OpenBLAS spins on the core the other worker runs on after numpy's import.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402
import pytest

ROOT = Path(__file__).resolve().parents[1]
DIST = ROOT / "fmus" / "dist"


def _listed(kind: str) -> tuple[str, ...]:
    """The models of one kind in fmus/models.txt, the list the Makefile builds."""
    lines = (ROOT / "fmus" / "models.txt").read_text(encoding="utf-8").splitlines()
    return tuple(line.split()[1] for line in lines if line.split()[:1] == [kind])


PLANTS = _listed("plant")
"""The plant FMUs, the ones with a Modelica twin (modelica/AFTC)."""
CONTROLLER_MODELS = _listed("controller")
"""The controllers, references and encoder of the paper as FMUs (tests/test_fmu_controllers.py)."""
MODELS = PLANTS + CONTROLLER_MODELS
"""Every FMU of fmus/: the tests every FMU must pass run on each."""


def fmu_file(name: str) -> Path:
    """Path of a built FMU; the tests need `make fmus` first (make test does it)."""
    path = DIST / f"{name}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run `make fmus`")
    return path


@pytest.fixture(scope="session")
def dask_cluster():
    """The one Dask cluster of the test session: two worker processes, one thread each. A
    test that kills a worker, needs another number of workers or environment of its own
    starts its own."""
    from cosim.verify.cluster import local_cluster
    client, cluster = local_cluster(workers=2)
    client.close()
    yield cluster
    cluster.close()


@pytest.fixture
def dask_client(dask_cluster):
    """A client of the session's cluster, closed after the test."""
    from distributed import Client
    with Client(dask_cluster) as client:
        yield client


@pytest.fixture
def root() -> Path:
    return ROOT


@pytest.fixture(autouse=True)
def _numpy_errors_raise():
    """Guard numpy's global error state: a test must not leave it changed for the next one."""
    saved = np.geterr()
    yield
    np.seterr(**saved)


ONE_WORKER = ("tests/test_paper.py", "tests/test_docs.py", "tests/test_fmu_vdmcheck.py",
              "tests/test_fmu_reproducible.py", "tests/test_install.py", "tests/test_fmu_windows.py",
              "tests/test_campaign_timeseries.py", "tests/test_compare.py", "tests/test_report_html.py",
              "tests/test_fmu_libcosim_loop.py", "tests/test_controllers_closed_loop.py")
"""The modules whose tests share one expensive module fixture (a whole `make paper`, the
Sphinx site, one VDMCheck2 run of every FMU, a wheel, a wineserver, a libcosim run, each
controller's closed loop, ...): with ``pytest -n N`` each runs whole on one worker, so that its
fixture is made once."""


@pytest.hookimpl(optionalhook=True)
def pytest_xdist_make_scheduler(config, log):
    """``-n N`` (pytest-xdist's ``load``): every test on its own, except that each module of
    ONE_WORKER goes whole to one worker, these first (xdist orders work units by size)."""
    if config.getvalue("dist") != "load":
        return None
    from xdist.scheduler import LoadScopeScheduling

    class OneWorkerModules(LoadScopeScheduling):
        def _split_scope(self, nodeid: str) -> str:
            module = nodeid.split("::", 1)[0]
            return module if module in ONE_WORKER else nodeid

    return OneWorkerModules(config, log)
