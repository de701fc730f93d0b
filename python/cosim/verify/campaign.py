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
    keep_timeseries: worst               # none (default), worst or all: cosim.verify.timeseries
    retries: 2                           # a run whose worker dies is tried retries + 1 times

Paths are those of ``cosim run --set PATH=VALUE`` (:mod:`cosim.engine.keypaths`): dotted mapping keys,
list elements by 0-based index (``...effectiveness.1``). A path varies in one section only
(not in both ``grid`` and ``monte_carlo``, nor inside another varied path), and grid values
are finite.

Run ``k`` of a variant uses Monte Carlo sample ``k mod runs`` of grid point ``k div runs``;
sample ``j`` is drawn from a generator seeded with ``(seed, j)`` alone, so every variant sees
the same plants and faults (paired comparison) and nothing depends on the number of workers
or on the order runs finish in.

This module is the campaign file's schema; :mod:`cosim.verify.plan` makes its runs,
:mod:`cosim.verify.shipping` sends scenarios and FMUs to the workers, :mod:`cosim.verify.runs`
runs one, :mod:`cosim.verify.store` keeps the table, :mod:`cosim.verify.sweep` drives Dask.
"""

from __future__ import annotations

import itertools
import json
import math
from pathlib import Path
from typing import Annotated, Any, Literal, Union

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from cosim.engine.outfolder import plain_name
from cosim.engine.yamlfile import read_mapping, validate
from cosim.engine.errors import ScenarioError
from cosim.engine.keypaths import PathError, split_path

from .requirement_kinds import KINDS, Requirement

DISTRIBUTIONS = ("uniform", "normal", "choice", "relative")
"""The ``distribution`` values of a Monte Carlo entry."""


class CampaignError(ScenarioError):
    """A campaign file, output folder or command line that cannot be used."""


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

    @model_validator(mode="after")
    def _ordered(self):
        if self.low is not None and self.high is not None and not self.high >= self.low:
            raise ValueError(f"high ({self.high}) is below low ({self.low})")
        return self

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
    keep_timeseries: Literal["none", "worst", "all"] = "none"

    @field_validator("name")
    @classmethod
    def _plain_name(cls, name):
        """The name is a folder name: results/<name>."""
        return plain_name(name)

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
        campaign = validate(Campaign, read_mapping(path), str(path), tags=DISTRIBUTIONS + KINDS)
    except ScenarioError as err:
        raise CampaignError(err.field, err.message, err.file) from None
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


