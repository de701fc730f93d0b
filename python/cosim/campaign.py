"""Verification campaigns: grids and seeded Monte Carlo over scenario values, run on Dask.

A campaign file names a base scenario, the controller variants, what varies and how, and
the requirements every run is checked against::

    name: robustness
    base: ../section5/aftc_ism.yaml      # relative to the campaign file
    seed: 2026
    runs: 200                            # Monte Carlo samples per variant (and grid point)
    variants:                            # default: one variant, the base itself
      - {name: aftc_ism, base: ../section5/aftc_ism.yaml}
      - {name: pd, base: ../section5/pd.yaml, set: {time.stop: 20}}
    grid:                                # every combination, for every variant
      components.arm.parameters.dAmpHF: [0.0, 0.5]
    monte_carlo:
      components.arm.parameters.m1: {relative: 0.2}          # uniform, nominal +-20 %
      components.fault.parameters.tOnset: {distribution: uniform, low: 4, high: 12}
      components.arm.parameters.J1: {distribution: normal, mean: 5.0, std: 0.1}
      components.controller.parameters.alpha: {distribution: choice, values: [2, 3, 4]}
    requirements: [...]                  # added to the base scenario's own
    pass_rate_goal: 0.95                 # the sign-off threshold the report applies

Paths are those of ``cosim run --set PATH=VALUE`` (:mod:`cosim.paths`): dotted mapping keys,
list elements by 0-based index (``...effectiveness.1``). A path varies in one section only
(not in both ``grid`` and ``monte_carlo``, nor inside another varied path), and grid values
are finite.

Run ``k`` of a variant uses Monte Carlo sample ``k mod runs`` of grid point ``k div runs``;
sample ``j`` is drawn from a generator seeded with ``(seed, j)`` alone, so every variant sees
the same plants and faults (paired comparison) and nothing depends on the number of workers
or on the order runs finish in.

Execution: a :class:`distributed.LocalCluster` (processes, one thread each) by default, or an
existing cluster (``--scheduler``). The FMU files the scenarios name are read on the client and
shipped to every worker (present and future) by a worker plugin; no shared disk is assumed.
Each finished run is one row of the SQLite table ``runs`` in ``OUT/campaign.sqlite``, written
as it arrives, so an interrupted campaign keeps what finished and ``--resume`` runs only the
rest. A worker that dies has its runs rescheduled by Dask; a run that raises is recorded as
failed with the reason.
"""

from __future__ import annotations

import argparse
import contextlib
import copy
import hashlib
import itertools
import json
import math
import os
import socket
import sqlite3
import sys
import tempfile
import time as wallclock
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Any, Callable, Literal, Union

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from .errors import ScenarioError, exit_code, output_folder
from .paths import PathError, get_path, set_path, split_path
from .requirements import Requirement, evaluate_all, parse_requirements, validation_message

FMU_SCHEME = "cosim-fmu:"
"""Prefix of an FMU path rewritten for shipping: ``cosim-fmu:<sha256>/<file name>``."""

FINISHED = ("ok", "failed")
"""Statuses of a run that ``--resume`` does not run again."""


class CampaignError(ScenarioError):
    """A campaign file, output folder or command line that cannot be used."""


# -- the campaign file -------------------------------------------------------------------------

class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


class Uniform(_Strict):
    """Uniform on [low, high]."""

    distribution: Literal["uniform"]
    low: float
    high: float

    @model_validator(mode="after")
    def _ordered(self):
        if not self.high >= self.low:
            raise ValueError(f"high ({self.high}) is below low ({self.low})")
        return self

    def draw(self, rng: np.random.Generator, nominal) -> float:
        """One sample."""
        return float(rng.uniform(self.low, self.high))


class Normal(_Strict):
    """Normal with ``mean`` and ``std``, optionally clipped to [low, high]."""

    distribution: Literal["normal"]
    mean: float
    std: float = Field(ge=0.0)
    low: float | None = None
    high: float | None = None

    def draw(self, rng: np.random.Generator, nominal) -> float:
        """One sample, clipped when bounds are given."""
        x = float(rng.normal(self.mean, self.std))
        low = -math.inf if self.low is None else self.low
        high = math.inf if self.high is None else self.high
        return min(max(x, low), high)


class Choice(_Strict):
    """One of ``values``, equally likely."""

    distribution: Literal["choice"]
    values: list[Any] = Field(min_length=1)

    def draw(self, rng: np.random.Generator, nominal):
        """One of the values."""
        return self.values[int(rng.integers(len(self.values)))]


class Relative(_Strict):
    """Uniform on ``nominal (1 +- relative)``; ``nominal`` defaults to the base scenario's value."""

    distribution: Literal["relative"] = "relative"
    relative: float = Field(ge=0.0)
    nominal: float | None = None

    def draw(self, rng: np.random.Generator, nominal) -> float:
        """One sample around the given or the base scenario's nominal value."""
        centre = self.nominal if self.nominal is not None else nominal
        return float(centre * (1.0 + rng.uniform(-self.relative, self.relative)))


def _relative_shorthand(data):
    """``{relative: 0.2}`` without a ``distribution`` key means the relative kind."""
    if isinstance(data, dict) and "distribution" not in data and "relative" in data:
        return {**data, "distribution": "relative"}
    return data


Distribution = Annotated[Union[Uniform, Normal, Choice, Relative], Field(discriminator="distribution")]


class Variant(_Strict):
    """One controller variant: a name, an optional base scenario, and fixed overrides."""

    name: str = Field(min_length=1, pattern=r"^[A-Za-z0-9_.-]+$")
    base: str | None = None
    set: dict[str, Any] = Field(default_factory=dict)


class Campaign(_Strict):
    """A campaign file (see the module docstring)."""

    name: str = Field(min_length=1)
    description: str = ""
    base: str | None = None
    seed: int = Field(0, ge=0)
    runs: int = Field(1, ge=1)
    variants: list[Variant] = Field(default_factory=list)
    grid: dict[str, list[Any]] = Field(default_factory=dict)
    monte_carlo: dict[str, Distribution] = Field(default_factory=dict)
    requirements: list[Requirement] = Field(default_factory=list)
    pass_rate_goal: float = Field(1.0, ge=0.0, le=1.0)
    retries: int = Field(2, ge=0)

    @model_validator(mode="before")
    @classmethod
    def _shorthands(cls, data):
        if isinstance(data, dict) and isinstance(data.get("monte_carlo"), dict):
            data = {**data, "monte_carlo": {k: _relative_shorthand(v) for k, v in data["monte_carlo"].items()}}
        return data

    @model_validator(mode="after")
    def _consistent(self):
        if not self.variants and self.base is None:
            raise ValueError("give 'base' or 'variants' with a base each")
        names = [v.name for v in self.variants]
        if len(set(names)) != len(names):
            raise ValueError(f"variant names must be unique, got {names}")
        for i, variant in enumerate(self.variants):
            if variant.base is None and self.base is None:
                raise ValueError(f"variants[{i}] ({variant.name}) has no base and the campaign none")
        for path, values in self.grid.items():
            if not values:
                raise ValueError(f"grid '{path}' has no values")
        return self

    def variant_list(self) -> list[Variant]:
        """The variants, or the base alone as a variant named after the campaign."""
        return self.variants or [Variant(name=self.name)]

    def grid_points(self) -> list[dict[str, Any]]:
        """Every combination of the grid values, in file order (one empty point without a grid)."""
        paths = list(self.grid)
        return [dict(zip(paths, combo)) for combo in itertools.product(*(self.grid[p] for p in paths))]


def _yaml_problem(err: yaml.YAMLError) -> tuple[str, str]:
    """(``line N``, message) of a YAML syntax error."""
    mark = getattr(err, "problem_mark", None)
    return (f"line {mark.line + 1}" if mark else ""), f"not valid YAML: {getattr(err, 'problem', None) or err}"


def load_campaign(path: str | Path) -> tuple[Campaign, Path]:
    """Read and validate a campaign file.

    Returns
    -------
    (Campaign, Path)
        The campaign and the file's resolved path.

    Raises
    ------
    CampaignError
        One line naming the file, the field and the problem.
    """
    path = Path(path)
    try:
        document = yaml.safe_load(path.read_text())
    except OSError as err:
        raise CampaignError("", f"cannot read: {err.strerror}", str(path)) from None
    except yaml.YAMLError as err:
        raise CampaignError(*_yaml_problem(err), str(path)) from None
    if not isinstance(document, dict):
        raise CampaignError("", "the file must be a YAML mapping", str(path))
    try:
        campaign = Campaign.model_validate(document)
    except ValidationError as err:
        field_path, message = validation_message(err, "")
        if err.errors()[0]["type"] == "union_tag_invalid":
            message = "unknown distribution; use uniform, normal, choice or relative"
        raise CampaignError(field_path.lstrip("."), message, str(path)) from None
    problem = _section_problem(campaign)
    if problem:
        raise CampaignError(*problem, str(path))
    return campaign, path.resolve()


def _non_finite(value) -> bool:
    """Whether a value is, or holds, a NaN or infinite number."""
    if isinstance(value, float):
        return not math.isfinite(value)
    if isinstance(value, dict):
        return any(_non_finite(v) for v in value.values())
    if isinstance(value, (list, tuple)):
        return any(_non_finite(v) for v in value)
    return False


def _section_problem(campaign: Campaign) -> tuple[str, str] | None:
    """(field, message) of the first varied path or value the sections cannot run, or None.

    Every path must be a dotted path; no path may vary in both ``grid`` and ``monte_carlo``, or
    inside another varied path (one would silently override the other); grid and choice values
    must be finite.
    """
    varied = []
    for section in ("grid", "monte_carlo"):
        for path in getattr(campaign, section):
            try:
                varied.append((section, path, tuple(split_path(path))))
            except PathError as err:
                return f"{section}.{path}", str(err)
    for i, (section, path, keys) in enumerate(varied):
        for other_section, other, other_keys in varied[i + 1:]:
            if keys[:len(other_keys)] == other_keys or other_keys[:len(keys)] == keys:
                how = (f"varied in {other_section} too" if keys == other_keys
                       else f"overlaps {other_section}.{other}")
                return (f"{section}.{path}",
                        f"{how} ({_shown(campaign, other_section, other)}), so the values "
                        f"{_shown(campaign, section, path)} would be overridden: vary each path "
                        "in one place only")
    checks = [(f"grid.{p}", values) for p, values in campaign.grid.items()]
    checks += [(f"monte_carlo.{p}.values", d.values) for p, d in campaign.monte_carlo.items()
               if isinstance(d, Choice)]
    for where, values in checks:
        for k, value in enumerate(values):
            if _non_finite(value):
                return where, f"value {k} is {value!r}: the values must be finite numbers"
    return None


def _shown(campaign: Campaign, section: str, path: str) -> str:
    """A varied path's values (grid) or distribution (monte_carlo), as the file gives them."""
    if section == "grid":
        return repr(campaign.grid[path])
    return json.dumps(campaign.monte_carlo[path].model_dump(exclude_defaults=True), default=str)


# -- the plan: one spec per run ----------------------------------------------------------------

@dataclass(frozen=True)
class RunSpec:
    """One run of a campaign.

    Attributes
    ----------
    run_id : str
        ``<variant>/<index>``, the row key.
    variant : str
        The variant's name.
    index : int
        Run number within the variant.
    grid_index, sample : int
        Grid point and Monte Carlo sample of the run.
    seed : int
        Seed of the sample's generator, from (campaign seed, sample).
    values : dict
        The scenario values this run sets, by path (grid and Monte Carlo).
    """

    run_id: str
    variant: str
    index: int
    grid_index: int
    sample: int
    seed: int
    values: dict


def sample_seed(campaign_seed: int, sample: int) -> int:
    """The 63-bit seed of Monte Carlo sample ``sample``, from the campaign seed alone."""
    sequence = np.random.SeedSequence(entropy=campaign_seed, spawn_key=(sample,))
    return int(sequence.generate_state(1, dtype=np.uint64)[0] >> np.uint64(1))


def draw_sample(campaign: Campaign, sample: int, base_document: dict) -> dict:
    """The Monte Carlo values of sample ``sample``, drawn in file order from its own generator."""
    rng = np.random.default_rng(sample_seed(campaign.seed, sample))
    values = {}
    for path, distribution in campaign.monte_carlo.items():
        nominal = None
        if isinstance(distribution, Relative) and distribution.nominal is None:
            nominal = _nominal(base_document, path)
        values[path] = distribution.draw(rng, nominal)
    return values


def _nominal(document: dict, path: str) -> float:
    """The base scenario's number at ``path`` (the centre of a relative distribution)."""
    try:
        value = get_path(document, path)
    except PathError as err:
        raise CampaignError(f"monte_carlo.{path}", f"relative needs a nominal value: "
                                                   f"{err} in the base scenario (give 'nominal:')") from None
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise CampaignError(f"monte_carlo.{path}", f"the base value {value!r} is not a number")
    return float(value)


def plan_runs(campaign: Campaign, bases: dict[str, dict]) -> list[RunSpec]:
    """Every run of the campaign, in a fixed order.

    Parameters
    ----------
    campaign : Campaign
        The campaign.
    bases : dict of str to dict
        Each variant's scenario document (base with the variant's overrides applied).
    """
    for variant in campaign.variant_list():
        trial = copy.deepcopy(bases[variant.name])
        for section in ("grid", "monte_carlo"):
            for path in getattr(campaign, section):
                try:
                    set_path(trial, path, 0.0)
                except PathError as err:
                    raise CampaignError(f"{section}.{path}", f"cannot be set in the scenario of "
                                                             f"variant {variant.name}: {err}") from None
    specs = []
    points = campaign.grid_points()
    for variant in campaign.variant_list():
        index = 0
        for g, point in enumerate(points):
            for j in range(campaign.runs):
                values = {**point, **draw_sample(campaign, j, bases[variant.name])}
                specs.append(RunSpec(f"{variant.name}/{index:05d}", variant.name, index, g, j,
                                     sample_seed(campaign.seed, j), values))
                index += 1
    return specs


# -- scenario documents and FMU shipping --------------------------------------------------------

def read_document(path: Path) -> dict:
    """A scenario file's YAML mapping."""
    try:
        document = yaml.safe_load(path.read_text())
    except OSError as err:
        raise CampaignError("", f"cannot read the base scenario: {err.strerror}", str(path)) from None
    except yaml.YAMLError as err:
        raise CampaignError(*_yaml_problem(err), str(path)) from None
    if not isinstance(document, dict):
        raise CampaignError("", "the scenario must be a YAML mapping", str(path))
    return document


@dataclass
class VariantSetup:
    """A variant ready to ship: its document (FMU paths rewritten), file and requirements."""

    name: str
    file: Path
    document: dict
    requirements: list
    fmus: dict[str, tuple[str, bytes]] = field(default_factory=dict)


def _fmu_strings(node, found: list) -> None:
    """Collect the ``.fmu`` path strings of a document, depth first."""
    if isinstance(node, dict):
        for value in node.values():
            _fmu_strings(value, found)
    elif isinstance(node, list):
        for value in node:
            _fmu_strings(value, found)
    elif isinstance(node, str) and node.endswith(".fmu") and not node.startswith(FMU_SCHEME):
        found.append(node)


def _replace_strings(node, mapping: dict):
    """A copy of ``node`` with every string in ``mapping`` replaced."""
    if isinstance(node, dict):
        return {k: _replace_strings(v, mapping) for k, v in node.items()}
    if isinstance(node, list):
        return [_replace_strings(v, mapping) for v in node]
    if isinstance(node, str):
        return mapping.get(node, node)
    return node


def pack_fmus(document: dict, folder: Path, where: str) -> tuple[dict, dict[str, tuple[str, bytes]]]:
    """Read every FMU a document names (relative to ``folder``) and rewrite its path.

    Returns
    -------
    (dict, dict)
        The document with ``cosim-fmu:<sha>/<name>`` paths, and ``{sha: (name, bytes)}``.
    """
    found: list[str] = []
    _fmu_strings(document, found)
    mapping, blobs = {}, {}
    for text in found:
        path = (folder / text).resolve()
        try:
            data = path.read_bytes()
        except OSError as err:
            raise CampaignError(where, f"FMU {text}: {err.strerror} ({path})") from None
        sha = hashlib.sha256(data).hexdigest()
        blobs[sha] = (path.name, data)
        mapping[text] = f"{FMU_SCHEME}{sha}/{path.name}"
    return _replace_strings(document, mapping), blobs


def fmu_cache() -> Path:
    """The local folder where a worker keeps the FMUs shipped to it."""
    return Path(tempfile.gettempdir()) / f"cosim-fmu-cache-{os.getuid()}"


def store_fmu(sha: str, name: str, data: bytes) -> Path:
    """Write a shipped FMU into the local cache (atomically) and return its path."""
    target = fmu_cache() / sha / name
    if target.is_file() and target.stat().st_size == len(data):
        return target
    target.parent.mkdir(parents=True, exist_ok=True)
    partial = target.with_suffix(f".{os.getpid()}.part")
    partial.write_bytes(data)
    os.replace(partial, target)
    return target


def unpack_fmus(document: dict) -> dict:
    """The document with each ``cosim-fmu:`` path replaced by the local cached file."""
    found: list[str] = []

    def collect(node):
        if isinstance(node, dict):
            for value in node.values():
                collect(value)
        elif isinstance(node, list):
            for value in node:
                collect(value)
        elif isinstance(node, str) and node.startswith(FMU_SCHEME):
            found.append(node)

    collect(document)
    mapping = {}
    for text in found:
        local = fmu_cache() / text[len(FMU_SCHEME):]
        if not local.is_file():
            raise RuntimeError(f"FMU {text} was not shipped to this worker ({local} is missing)")
        mapping[text] = str(local)
    return _replace_strings(document, mapping)


try:
    from distributed.diagnostics.plugin import WorkerPlugin
except ImportError:  # distributed is a dependency; this only keeps the module importable
    WorkerPlugin = object


class FmuShipment(WorkerPlugin):
    """Worker plugin writing the campaign's FMUs into each worker's local cache on start-up.

    Registered once per campaign; Dask runs ``setup`` on every worker, including those that
    join or restart later.
    """

    name = "cosim-fmu-shipment"

    def __init__(self, blobs: dict[str, tuple[str, bytes]]):
        self.blobs = blobs

    def setup(self, worker=None):
        """Write every FMU into the cache."""
        for sha, (name, data) in self.blobs.items():
            store_fmu(sha, name, data)


def prepare_variants(campaign: Campaign, campaign_file: Path) -> list[VariantSetup]:
    """Each variant's scenario document, its requirements and its FMUs."""
    setups = []
    for i, variant in enumerate(campaign.variant_list()):
        base = variant.base if variant.base is not None else campaign.base
        file = (campaign_file.parent / base).resolve()
        document = read_document(file)
        for path, value in variant.set.items():
            try:
                set_path(document, path, value)
            except PathError as err:
                raise CampaignError(f"variants[{i}].set", f"{path}: {err}", str(campaign_file)) from None
        own = parse_requirements(document.pop("requirements", None), file=str(file))
        requirements = own + list(campaign.requirements)
        names = [r.name for r in requirements]
        duplicated = sorted({n for n in names if names.count(n) > 1})
        if duplicated:
            raise CampaignError("requirements", f"named both in {file.name} and in the campaign: "
                                                f"{', '.join(duplicated)}", str(campaign_file))
        packed, blobs = pack_fmus(document, file.parent, f"variants[{i}] ({variant.name})")
        setups.append(VariantSetup(variant.name, file, packed, requirements, blobs))
    return setups


# -- one run ----------------------------------------------------------------------------------

@dataclass
class RunOutcome:
    """What a run function returns.

    Attributes
    ----------
    time : ndarray
        Sample times, s.
    signals : dict of str to ndarray
        Recorded signals by name (``controller.e[1]``).
    metrics : dict of str to float
        The run's metrics (the indexes (66)-(67) when the scenario asks for them).
    status : str
        ``"ok"`` or ``"failed"``.
    reason : str
        Why it failed, else empty.
    """

    time: np.ndarray
    signals: dict
    metrics: dict
    status: str = "ok"
    reason: str = ""


RunFunction = Callable[[dict, Path], RunOutcome]
"""``run(document, file) -> RunOutcome``: runs a scenario document read from ``file``."""


def _clean(value):
    """A JSON-friendly copy: numpy scalars to Python, non-finite floats kept as floats."""
    if isinstance(value, dict):
        return {str(k): _clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_clean(v) for v in value]
    if isinstance(value, np.generic):
        return value.item()
    return value


def execute_run(spec: RunSpec, document: dict, file: str, requirements: list, run: RunFunction) -> dict:
    """Run one campaign run where it is scheduled and return its table row.

    Every exception of the run function becomes a failed row with the reason, and its warnings
    (e.g. a controller's gain condition not met) are kept in the row; the recorded signals
    stay on the worker, only the metrics and the requirements' outcomes travel back.
    """
    started, cpu_started = wallclock.perf_counter(), wallclock.process_time()
    row = {"run_id": spec.run_id, "variant": spec.variant, "index": spec.index,
           "grid_index": spec.grid_index, "sample": spec.sample, "seed": spec.seed,
           "values": _clean(spec.values), "metrics": {}, "requirements": [],
           "status": "failed", "reason": "", "warnings": []}
    try:
        scenario = copy.deepcopy(document)
        for path, value in spec.values.items():
            set_path(scenario, path, value)
        scenario = unpack_fmus(scenario)
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            outcome = run(scenario, Path(file))
        row["warnings"] = sorted({str(w.message) for w in caught})
        evaluations = evaluate_all(requirements, outcome.signals, outcome.time, outcome.metrics, scenario)
        row.update(metrics=_clean(outcome.metrics), status=outcome.status, reason=outcome.reason,
                   requirements=[e.as_dict() for e in evaluations])
    except Exception as err:  # a run's failure is data: recorded with its reason, not raised
        row["reason"] = f"{type(err).__name__}: {err}".splitlines()[0]
    row["wall_time"] = wallclock.perf_counter() - started
    row["cpu_time"] = wallclock.process_time() - cpu_started
    row["worker"] = f"{socket.gethostname()}:{os.getpid()}"
    return row


def run_scenario_document(document: dict, file: Path) -> RunOutcome:
    """The project's run function: validate, build and run a scenario document with the master.

    The scenario's ``requirements`` are left to the campaign (they are evaluated where the run
    ran); the metrics are those the scenario's ``metrics:`` section names, (66)-(67).
    """
    from . import metrics as metrics_module
    from .build import build
    from .scenario import parse

    document = {k: v for k, v in document.items() if k != "requirements"}
    scenario = parse(document, str(file))
    built = build(scenario, file)
    result = built.master.run(progress=False)
    indexes = metrics_module.compute(result, built.metrics, built.window) if built.metrics else {}
    signals = {name: result.data[:, i] for i, name in enumerate(result.names)}
    status = "ok" if result.error is None else "failed"
    return RunOutcome(result.time, signals, indexes, status, "" if result.error is None else str(result.error))


# -- the table ----------------------------------------------------------------------------------

SCHEMA = """
CREATE TABLE IF NOT EXISTS runs (
    run_id TEXT PRIMARY KEY,
    variant TEXT NOT NULL,
    idx INTEGER NOT NULL,
    grid_index INTEGER NOT NULL,
    sample INTEGER NOT NULL,
    seed INTEGER NOT NULL,
    status TEXT NOT NULL,
    reason TEXT NOT NULL,
    passed INTEGER NOT NULL,
    values_json TEXT NOT NULL,
    metrics_json TEXT NOT NULL,
    requirements_json TEXT NOT NULL,
    warnings_json TEXT NOT NULL,
    wall_time REAL,
    cpu_time REAL,
    worker TEXT,
    finished_at REAL
);
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
"""

DETERMINISTIC = ("run_id", "variant", "index", "grid_index", "sample", "seed", "status", "reason",
                 "passed", "values", "metrics", "requirements", "warnings")
"""The columns that depend only on the campaign and its seed (not on workers or timing)."""


class ResultStore:
    """The campaign's SQLite table: one row per run, each insert its own transaction.

    Parameters
    ----------
    path : Path
        The database file (created with its folder when missing).
    """

    def __init__(self, path: Path):
        self.path = Path(path)
        self.db = None
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
        except OSError as err:
            raise CampaignError("--out", f"cannot create the folder {self.path.parent}: "
                                         f"{err.strerror or err}", "command line") from None
        with self._errors("open"):
            self.db = sqlite3.connect(self.path, isolation_level=None)
            self.db.execute("PRAGMA journal_mode=WAL")
            self.db.execute("PRAGMA synchronous=NORMAL")
            self.db.executescript(SCHEMA)

    @contextlib.contextmanager
    def _errors(self, doing: str):
        """Turn a database error (a corrupt or foreign file, a full disk) into a CampaignError
        naming the file; a store that cannot be opened is closed."""
        try:
            yield
        except sqlite3.Error as err:
            if doing == "open" and self.db is not None:
                self.db.close()
            raise CampaignError("", f"cannot {doing} the campaign table: {err}", str(self.path)) from None

    def meta(self, key: str) -> str | None:
        """A stored campaign property (``fingerprint``, ``campaign``), or None."""
        with self._errors("read"):
            row = self.db.execute("SELECT value FROM meta WHERE key = ?", (key,)).fetchone()
        return row[0] if row else None

    def set_meta(self, key: str, value: str) -> None:
        """Store a campaign property."""
        with self._errors("write"):
            self.db.execute("INSERT OR REPLACE INTO meta VALUES (?, ?)", (key, value))

    def finished(self) -> set[str]:
        """Run ids already stored as ok or failed."""
        marks = ",".join("?" * len(FINISHED))
        with self._errors("read"):
            return {r[0] for r in self.db.execute(f"SELECT run_id FROM runs WHERE status IN ({marks})", FINISHED)}

    def insert(self, row: dict) -> None:
        """Store one run's row (replacing an older row of the same run)."""
        passed = row["status"] == "ok" and all(r["verdict"] == "pass" for r in row["requirements"])
        with self._errors("write"):
            self.db.execute(
                "INSERT OR REPLACE INTO runs VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?,?)",
                (row["run_id"], row["variant"], row["index"], row["grid_index"], row["sample"], row["seed"],
                 row["status"], row["reason"], int(passed), json.dumps(row["values"]),
                 json.dumps(row["metrics"]), json.dumps(row["requirements"]),
                 json.dumps(row.get("warnings", [])), row.get("wall_time"), row.get("cpu_time"),
                 row.get("worker"), wallclock.time()))

    def rows(self) -> list[dict]:
        """Every stored row as a dict, in run order (variant, then index)."""
        with self._errors("read"):
            cursor = self.db.execute("SELECT * FROM runs ORDER BY variant, idx")
            names = [d[0] for d in cursor.description]
            stored = cursor.fetchall()
        out = []
        for values in stored:
            row = dict(zip(names, values))
            try:
                row["index"] = row.pop("idx")
                for key in ("values", "metrics", "requirements", "warnings"):
                    row[key] = json.loads(row.pop(f"{key}_json"))
                row["passed"] = bool(row["passed"])
            except (KeyError, TypeError, ValueError) as err:
                raise CampaignError("", f"cannot read the campaign table: run {row.get('run_id')!r} "
                                        f"is not a campaign row ({type(err).__name__}: {err})",
                                    str(self.path)) from None
            out.append(row)
        return out

    def count(self) -> int:
        """Number of stored rows."""
        with self._errors("read"):
            return self.db.execute("SELECT COUNT(*) FROM runs").fetchone()[0]

    def close(self) -> None:
        """Close the database."""
        self.db.close()


def deterministic_table(rows: list[dict]) -> list[dict]:
    """The rows restricted to :data:`DETERMINISTIC` columns, for comparing two campaigns."""
    return [{k: row[k] for k in DETERMINISTIC} for row in rows]


# -- running a campaign -------------------------------------------------------------------------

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
    """Hash of what determines the table: campaign, variant documents and the run plan."""
    content = json.dumps({
        "campaign": campaign.model_dump(mode="json"),
        "variants": [[s.name, s.document] for s in setups],
        "runs": [[s.run_id, _clean(s.values)] for s in specs],
    }, sort_keys=True, default=str)
    return hashlib.sha256(content.encode()).hexdigest()


def open_store(out: Path, key: str, campaign: Campaign, resume: bool) -> ResultStore:
    """The output folder's table, checked against the campaign and ``--resume``."""
    store = ResultStore(out / "campaign.sqlite")
    try:
        stored_key = store.meta("fingerprint")
        count = store.count()
        if stored_key is not None and stored_key != key and count:
            raise CampaignError("--out", f"{out} holds {count} runs of a different campaign (or of a "
                                         "changed one): choose another --out")
        if count and not resume:
            raise CampaignError("--out", f"{out} already holds {count} finished runs: pass --resume "
                                         "to continue, or choose another --out")
        store.set_meta("fingerprint", key)
        store.set_meta("campaign", json.dumps(campaign.model_dump(mode="json")))
    except BaseException:
        store.close()
        raise
    return store


def _client(workers: int, scheduler: str | None):
    """A client of the given scheduler, or of a new LocalCluster; returns (client, cluster)."""
    from distributed import Client, LocalCluster

    if scheduler:
        try:
            return Client(scheduler, timeout="10s"), None
        except (OSError, ValueError) as err:
            raise CampaignError("--scheduler", f"cannot reach {scheduler}: {err}") from None
    cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                           dashboard_address=":0")
    return Client(cluster), cluster


def _progress(total: int, initial: int, enabled: bool, label: str):
    """A tqdm bar over the campaign's runs."""
    from tqdm import tqdm

    return tqdm(total=total, initial=initial, unit="run", desc=label, disable=not enabled,
                dynamic_ncols=True, file=sys.stderr)


def run_campaign(campaign_file: str | Path, out: str | Path, run: RunFunction = run_scenario_document,
                 workers: int = 2, scheduler: str | None = None, client=None, resume: bool = False,
                 progress: bool = True, on_row: Callable[[dict, Any], None] | None = None) -> Summary:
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
        out = output_folder(out)
    except ScenarioError as err:
        raise CampaignError(err.field, err.message, err.file) from None
    store = open_store(out, fingerprint(campaign, setups, specs), campaign, resume)
    try:
        done = store.finished()
        pending = [s for s in specs if s.run_id not in done]
        summary = Summary(total=len(specs), skipped=len(specs) - len(pending), out=out)
        if pending:
            _execute(campaign, by_name, pending, store, summary, run, workers, scheduler, client,
                     progress, on_row)
        return summary
    finally:
        store.close()


def _execute(campaign, by_name, pending, store, summary, run, workers, scheduler, client,
             progress, on_row) -> None:
    """Submit the pending runs and store each row as its future completes."""
    from distributed import as_completed

    own_client, cluster = (client, None) if client is not None else _client(workers, scheduler)
    futures = {}
    token = os.urandom(4).hex()
    bar = _progress(summary.total, summary.skipped, progress, campaign.name)
    try:
        blobs = {sha: blob for s in by_name.values() for sha, blob in s.fmus.items()}
        if blobs:
            own_client.register_plugin(FmuShipment(blobs), name=f"cosim-fmus-{_blob_key(blobs)}")
        for spec in pending:
            setup = by_name[spec.variant]
            future = own_client.submit(execute_run, spec, setup.document, str(setup.file),
                                       setup.requirements, run, key=f"cosim-run-{spec.run_id}-{token}",
                                       retries=campaign.retries, pure=False)
            futures[future] = spec
        for future in as_completed(list(futures)):
            if future.status == "cancelled":  # not run: left for --resume, never stored
                continue
            row = _row_of(future, futures[future])
            store.insert(row)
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
            "values": _clean(spec.values), "metrics": {}, "requirements": [],
            "status": "failed", "reason": reason, "warnings": [], "wall_time": None, "worker": None}


# -- command line -------------------------------------------------------------------------------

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
                               resume=args.resume, progress=not args.no_progress and sys.stderr.isatty())
    except ScenarioError as err:
        return exit_code(err)
    except KeyboardInterrupt:
        print(f"interrupted: the finished runs are stored in {out or 'the output folder'}; "
              "run again with --resume", file=sys.stderr)
        return 130
    print(f"{args.campaign}: {summary.total} runs, {summary.skipped} already done, "
          f"{summary.executed} run now ({summary.failed} failed); table {summary.out / 'campaign.sqlite'}")
    return 0
