"""Ensembles of rounding-level perturbations of q(0), and the spread rule of the paper's report.

The switching of b(S) in the ISM laws turns a 1e-12 rad change of q(0) into a visible change of
the indexes (66)-(67). Whether a law needs an ensemble is measured: every law (and every variant
of the report's sweep) runs once as specified and once with q(0) + 1e-12 rad; when some index
moves by more than :data:`THRESHOLD` (relative), it runs again as an ensemble of N members, each
with q(0) moved by a few units of the spacing of doubles (:func:`perturbations`, seeded and
recorded). Every run goes through the campaign machinery on Dask
(:func:`cosim.verify.sweep.run_campaign`).

A law's runs give, per index, a centre and a spread (:class:`Sample`): the ensemble's median and
its min-max range, or, for a law that needs no ensemble, the run as specified and the change the
1e-12 perturbation made. A difference between two laws or variants is an *effect* only when it
is larger than the larger of their two spreads (:func:`compare`).

Examples
--------
>>> a = Sample("a", {"Ep": 1.0}, {"Ep": 1.0}, [{"Ep": v} for v in (0.9, 1.0, 1.1)])
>>> b = Sample("b", {"Ep": 1.5}, {"Ep": 1.5}, [])
>>> compare(a, b, "Ep")["effect"], round(compare(a, b, "Ep")["spread"], 12)
(True, 0.2)
"""

from __future__ import annotations

import math
import os
import statistics
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from .runs import LOST_TRACKING
from .indexes import TRANSIENT

THRESHOLD = 0.01
"""Relative change of an index under the :data:`SHIFT` perturbation above which a law runs as an ensemble."""

SHIFT = 1e-12
"""rad: the perturbation of q(0) that decides whether a law needs an ensemble."""

MEMBERS = 16
"""Default ensemble size."""

MAX_ULP = 4
"""Each member moves each q_i(0) by 1..MAX_ULP spacings of doubles, either sign."""

START = "components.arm.start.q"
"""The scenario path of q(0)."""

INDEXES = ("Ep", "Ev", "Es", "Etau")


@dataclass(frozen=True)
class Perturbation:
    """One ensemble member's q(0): ``q0[i] = nominal[i] + ulps[i] * spacing(max(|nominal[i]|, 1))``."""

    member: int
    ulps: tuple[int, ...]
    q0: tuple[float, ...]


def spacing(x: float) -> float:
    """The spacing of doubles that a perturbation of ``x`` counts in: at max(|x|, 1 rad)."""
    return float(np.spacing(max(abs(x), 1.0)))


def perturbations(nominal, members: int = MEMBERS, seed: int = 0) -> list[Perturbation]:
    """``members`` distinct q(0), each joint moved by 1..MAX_ULP spacings up or down.

    The steps are drawn without replacement from the (2 MAX_ULP)^n combinations by a generator
    seeded with ``seed`` alone, so the same seed gives the same ensemble.
    """
    steps = [k for k in range(-MAX_ULP, MAX_ULP + 1) if k != 0]
    n = len(nominal)
    combos = len(steps) ** n
    if not 1 <= members <= combos:
        raise ValueError(f"ensemble members: {members} is outside 1..{combos} "
                         f"(distinct moves of up to {MAX_ULP} spacings)")
    chosen = np.random.default_rng(seed).choice(combos, size=members, replace=False)
    result = []
    for member, code in enumerate(chosen):
        ulps = tuple(steps[(int(code) // len(steps) ** i) % len(steps)] for i in range(n))
        q0 = tuple(float(x) + k * spacing(float(x)) for x, k in zip(nominal, ulps))
        result.append(Perturbation(member, ulps, q0))
    return result


def needs_ensemble(nominal: dict, shifted: dict) -> bool:
    """Whether some index moved by more than THRESHOLD (relative) under the SHIFT perturbation."""
    return max_change(nominal, shifted) > THRESHOLD


def max_change(nominal: dict, shifted: dict) -> float:
    """The largest relative change of an index between two runs (inf when one is not finite)."""
    changes = []
    for key, a in nominal.items():
        b = shifted.get(key)
        if a is None or b is None:
            continue
        if not (math.isfinite(a) and math.isfinite(b)):
            changes.append(0.0 if a == b else math.inf)
            continue
        changes.append(abs(b - a) / abs(a) if a else (0.0 if b == a else math.inf))
    return max(changes, default=0.0)


@dataclass
class Sample:
    """What one law (or variant) gave: the run as specified, the SHIFT run, the ensemble.

    Attributes
    ----------
    name : str
        The variant's name.
    nominal, shifted : dict
        Indexes of the run as specified and of the run with q(0) + SHIFT.
    members : list of dict
        Indexes of each ensemble member (empty when no ensemble was needed).
    tracks : bool
        Every run completed and kept |e_i| below LOST_TRACKING after the transient.
    """

    name: str
    nominal: dict
    shifted: dict
    members: list = field(default_factory=list)
    tracks: bool = True

    @property
    def ensemble(self) -> bool:
        """Whether the law ran as an ensemble."""
        return bool(self.members)

    @property
    def runs(self) -> int:
        """Runs the statistics rest on."""
        return len(self.members) if self.members else 2

    def values(self, key: str) -> list[float]:
        """The index over the ensemble, or the run as specified and the SHIFT run."""
        rows = self.members if self.members else [self.nominal, self.shifted]
        return [r[key] for r in rows if r.get(key) is not None]

    def center(self, key: str) -> float | None:
        """The ensemble's median, or the run as specified."""
        if not self.members:
            return self.nominal.get(key)
        values = self.values(key)
        return statistics.median(values) if values else None

    def low(self, key: str) -> float | None:
        values = self.values(key)
        return min(values) if values else None

    def high(self, key: str) -> float | None:
        values = self.values(key)
        return max(values) if values else None

    def spread(self, key: str) -> float | None:
        """max - min over :meth:`values`."""
        values = self.values(key)
        return max(values) - min(values) if values else None


def compare(reference: Sample, variant: Sample, key: str) -> dict:
    """The difference of the centres, the larger spread, and whether the difference exceeds it."""
    a, b = reference.center(key), variant.center(key)
    spreads = [s for s in (reference.spread(key), variant.spread(key)) if s is not None]
    if a is None or b is None or not spreads:
        return {"difference": None, "spread": None, "effect": None}
    difference, spread = b - a, max(spreads)
    effect = bool(math.isfinite(difference) and abs(difference) > spread)
    return {"difference": difference, "spread": spread, "effect": effect}


def effect_word(result: dict) -> str:
    """``effect`` / ``within the spread`` / ``-``, as the tables say it."""
    if result["effect"] is None:
        return "-"
    return "effect" if result["effect"] else "within the spread"


# -- campaigns -------------------------------------------------------------------------------

def tracking_requirement() -> dict:
    """The campaign requirement that decides ``tracks``: |e_i| < LOST_TRACKING for t > 3 s."""
    return {"name": "tracks", "kind": "bound", "signals": ["controller.e[1]", "controller.e[2]"],
            "max": LOST_TRACKING, "t_from": TRANSIENT,
            "description": f"|e_i| <= {LOST_TRACKING:g} rad for t > {TRANSIENT:g} s"}


@dataclass(frozen=True)
class Variant:
    """A scenario file and the values set on it: one law or sweep variant."""

    name: str
    file: Path
    set: dict = field(default_factory=dict)


def write_campaign(path: Path, name: str, description: str, variants, starts) -> Path:
    """A campaign file running every variant from every q(0) in ``starts``."""
    path.parent.mkdir(parents=True, exist_ok=True)
    document = {
        "name": name, "description": description, "retries": 0,
        "variants": [{"name": v.name, "base": os.path.relpath(Path(v.file).resolve(), path.parent.resolve()),
                      "set": dict(v.set)} for v in variants],
        "grid": {START: [list(q) for q in starts]},
        "requirements": [tracking_requirement()],
    }
    path.write_text(yaml.safe_dump(document, sort_keys=False, width=100))
    return path


def run_rows(campaign_file: Path, out: Path, client) -> list[dict]:
    """Every row of a campaign run on ``client``, in plan order (a fresh ``out`` each time)."""
    import shutil

    from cosim.verify.sweep import run_campaign

    if out.exists():
        shutil.rmtree(out)
    rows = []
    run_campaign(campaign_file, out, client=client, progress=False, on_row=lambda row, _: rows.append(row))
    return sorted(rows, key=lambda r: r["run_id"])


def row_tracks(row: dict) -> bool:
    """The campaign's pass rule on a row: completed, every requirement passed."""
    from cosim.verify.requirements import run_passed

    return run_passed(row)


@dataclass
class EnsembleStudy:
    """Samples of several variants from one nominal q(0), with the perturbations used."""

    samples: dict
    perturbations: list
    seed: int
    shift_rows: list
    member_rows: list

    def member_table(self) -> list[dict]:
        """One row per ensemble member: its seed, its moves in spacings and its exact q(0)."""
        return [{"member": p.member, "seed": self.seed,
                 **{f"ulps q{i + 1}": k for i, k in enumerate(p.ulps)},
                 **{f"q{i + 1}(0) (rad)": repr(x) for i, x in enumerate(p.q0)},
                 **{f"q{i + 1}(0) hex": float.hex(x) for i, x in enumerate(p.q0)}}
                for p in self.perturbations]


def ensemble_names(variants, samples: dict) -> set[str]:
    """The variants to run as ensembles: those that moved by more than THRESHOLD, and every variant
    of a law (a scenario file) that did, since one SHIFT run is a noisy measure of a switching law."""
    moved = {v.name for v in variants if needs_ensemble(samples[v.name].nominal, samples[v.name].shifted)}
    laws = {Path(v.file).stem for v in variants if v.name in moved}
    return moved | {v.name for v in variants if Path(v.file).stem in laws}


def run_study(variants, nominal_q0, folder: Path, name: str, client, members: int = MEMBERS,
              seed: int = 0, choose=ensemble_names) -> EnsembleStudy:
    """Measure which variants need an ensemble, run those as ensembles, return their samples.

    Two campaigns on ``client``: every variant from q(0) and from q(0) + SHIFT, then the
    variants that ``choose(variants, samples)`` (default :func:`ensemble_names`) names from each
    of ``members`` perturbed q(0).
    """
    nominal_q0 = tuple(float(x) for x in nominal_q0)
    shifted_q0 = tuple(x + SHIFT for x in nominal_q0)
    first = write_campaign(folder / f"{name}_shift.yaml", f"{name}_shift",
                           f"every variant from q(0) = {list(nominal_q0)} and from q(0) + {SHIFT:g} rad",
                           variants, [nominal_q0, shifted_q0])
    shift_rows = run_rows(first, folder / f"{name}_shift", client)
    by_variant = {v.name: [r for r in shift_rows if r["variant"] == v.name] for v in variants}
    samples = {}
    for v in variants:
        rows = sorted(by_variant[v.name], key=lambda r: r["grid_index"])
        samples[v.name] = Sample(v.name, rows[0]["metrics"], rows[1]["metrics"], [],
                                 all(row_tracks(r) for r in rows))
    chosen = [v for v in variants if v.name in choose(variants, samples)]
    moves = perturbations(nominal_q0, members, seed)
    member_rows = []
    if chosen:
        second = write_campaign(folder / f"{name}_ensemble.yaml", f"{name}_ensemble",
                                f"{members} members, q(0) = {list(nominal_q0)} moved by a few spacings "
                                f"of doubles (seed {seed}, at most {MAX_ULP} per joint)",
                                chosen, [p.q0 for p in moves])
        member_rows = run_rows(second, folder / f"{name}_ensemble", client)
        for v in chosen:
            rows = sorted((r for r in member_rows if r["variant"] == v.name), key=lambda r: r["grid_index"])
            sample = samples[v.name]
            sample.members = [r["metrics"] for r in rows]
            sample.tracks = sample.tracks and all(row_tracks(r) for r in rows)
    return EnsembleStudy(samples, moves, seed, shift_rows, member_rows)


def runs_text(sample: Sample) -> str:
    """How a row's statistics were obtained, for the tables."""
    if sample.ensemble:
        return f"ensemble of {len(sample.members)}"
    return "1 (+1e-12 run)"
