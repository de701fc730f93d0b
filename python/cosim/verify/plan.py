"""The plan of a campaign: one :class:`RunSpec` per run, seeded and in a fixed order.

Run ``k`` of a variant uses Monte Carlo sample ``k mod runs`` of grid point ``k div runs``;
sample ``j`` is drawn from a generator seeded with ``(seed, j)`` alone, so every variant sees
the same plants and faults (paired comparison) and nothing depends on the number of workers
or on the order runs finish in.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass

import numpy as np

from cosim.engine.keypaths import PathError, get_path, set_path

from .campaign import Campaign, CampaignError, Relative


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


MAX_RUNS = 1_000_000
"""Most runs in one campaign (each is a row of the plan in memory and of the table)."""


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
    total = math.prod(len(v) for v in campaign.grid.values()) * campaign.runs * len(campaign.variant_list())
    if total > MAX_RUNS:
        raise CampaignError("runs", f"the campaign has {total:.3g} runs (variants x grid points x runs); "
                                    f"at most {MAX_RUNS:,} are planned at once: split it")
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
