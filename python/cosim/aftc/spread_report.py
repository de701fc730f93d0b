"""The report's numbers with their rounding-level spread: which laws ran as ensembles, Tables 2
and 4 as median and min-max range, the Section 5 sweep and the fault's communication step as
differences against the spread (:mod:`cosim.aftc.ensembles`), and the sentences that say so.

Runs go to Dask in campaigns (:func:`cosim.aftc.ensembles.run_study`); the variants are the
study's scenario files, the sweep's options (:data:`cosim.aftc.paper.SWEEP5`) and the fault
evaluated at a 0.1 ms communication step (:data:`FAULT_STEP`).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from cosim.engine.yamlfile import parse_yaml

from .compare import PUBLISHED, TABLE_INDEXES
from .runs import LABELS
from .ensembles import (INDEXES, SHIFT, THRESHOLD, Variant, compare, effect_word, max_change, needs_ensemble,
                        runs_text)

FAULT_STEP = {"time.step": 0.0001, "components.reference.period": 0.001, "record.interval": 0.001}
"""The fault (58) and the arm it drives communicate every 0.1 ms, so that the arm's integrator
sees Gamma(t) nearly continuously; the controller keeps its 1 ms sample and hold (its period is
the scenario's), and the indexes use the same 1 ms samples."""

FAULT_SUFFIX = "_fault_0.1ms"
SWEEP_PREFIX = "sweep_"
AS_SPECIFIED = "Table 1 as specified"


def slug(text: str) -> str:
    """A campaign variant name for a sweep option."""
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", text).strip("_")


def overrides_to_set(overrides) -> dict:
    """``PATH=VALUE`` strings (VALUE in YAML) as a campaign variant's ``set`` mapping."""
    result = {}
    for assignment in overrides:
        path, _, text = assignment.partition("=")
        result[path] = parse_yaml(text, "sweep")
    return result


def section5_variants(files, sweep) -> list[Variant]:
    """Every Section 5 law, the AFTC-ISM sweep options, and every law with the 0.1 ms fault step."""
    variants = [Variant(f.stem, f) for f in files]
    aftc = next(f for f in files if f.stem == "aftc_ism")
    variants += [Variant(SWEEP_PREFIX + slug(name), aftc, overrides_to_set(ov)) for name, ov in sweep]
    variants += [Variant(f.stem + FAULT_SUFFIX, f, dict(FAULT_STEP)) for f in files]
    return variants


def sweep_sample(samples: dict, variant: str):
    """The sample of a sweep row (``Table 1 as specified`` is the law itself)."""
    return samples["aftc_ism"] if variant == AS_SPECIFIED else samples[SWEEP_PREFIX + slug(variant)]


def table_rows(runs, samples: dict, table: str) -> list[dict]:
    """``index_rows`` with each index as median (or the run as specified), min and max, and how many runs."""
    published = PUBLISHED.get(table, {})
    keys_published = {k for values in published.values() for k in values}
    result = []
    for run in runs:
        sample = samples[Path(run.file).stem]
        new = {"controller": run.label, "scenario": run.name,
               "tracks": "yes" if run.tracks and sample.tracks else "no", "runs": runs_text(sample)}
        for key in TABLE_INDEXES.get(table, INDEXES):
            centre = sample.center(key)
            new.update({key: centre, f"{key} min": sample.low(key), f"{key} max": sample.high(key)})
            if key in keys_published:
                paper = published.get(run.label, {}).get(key)
                new[f"{key} paper"] = paper
                new[f"{key} ratio"] = centre / paper if centre is not None and paper else None
        result.append(new)
    return result


@dataclass(frozen=True)
class SweepOption:
    """One option of the Section 5 sweep against Table 1 as specified (:func:`sweep`).

    ``versus`` holds, per index, :func:`cosim.aftc.ensembles.compare` of the option's sample
    against the law's (empty for Table 1 as specified itself).
    """

    variant: str
    sample: object
    versus: dict

    def effects(self) -> list[str]:
        """The indexes the option changes by more than the spread."""
        return [k for k in INDEXES if self.versus and self.versus[k]["effect"]]


def sweep(samples: dict, options) -> list[SweepOption]:
    """Table 1 as specified, then one record per sweep option."""
    reference = samples["aftc_ism"]
    records = []
    for name in [AS_SPECIFIED] + [n for n, _ in options]:
        sample = sweep_sample(samples, name)
        versus = {} if name == AS_SPECIFIED else {k: compare(reference, sample, k) for k in INDEXES}
        records.append(SweepOption(name, sample, versus))
    return records


def sweep_rows(records) -> list[dict]:
    """``section5_sweep``: median, range, the difference to Table 1 as specified and its verdict."""
    rows = []
    for r in records:
        row = {"variant": r.variant, "runs": runs_text(r.sample), "tracks": "yes" if r.sample.tracks else "no"}
        for key in INDEXES:
            result = r.versus.get(key)
            row.update({key: r.sample.center(key), f"{key} min": r.sample.low(key),
                        f"{key} max": r.sample.high(key)})
            row.update({f"{key} difference": result["difference"] if result else None,
                        f"{key} vs spread": effect_word(result) if result else None})
        rows.append(row)
    return rows


@dataclass(frozen=True)
class FaultStep:
    """One law's index with the fault held over 1 ms (``held``) and at a 0.1 ms step (``fine``)."""

    law: str
    index: str
    held: object
    fine: object
    result: dict

    @property
    def relative(self) -> float | None:
        """The difference relative to the held value."""
        centre = self.held.center(self.index)
        return self.result["difference"] / centre if self.result["difference"] is not None and centre else None


def fault_step(samples: dict, files) -> list[FaultStep]:
    """Per law and index: the fault held over 1 ms against 0.1 ms, compared with the spread."""
    records = []
    for f in files:
        held, fine = samples[f.stem], samples[f.stem + FAULT_SUFFIX]
        records += [FaultStep(law_label(f), key, held, fine, compare(held, fine, key))
                    for key in INDEXES if held.center(key) is not None]
    return records


def fault_step_rows(records) -> list[dict]:
    """``section5_fault_step``: one row per :class:`FaultStep`."""
    return [{"controller": r.law, "index": r.index, "held 1 ms": r.held.center(r.index),
             "held min": r.held.low(r.index), "held max": r.held.high(r.index),
             "0.1 ms": r.fine.center(r.index), "0.1 ms min": r.fine.low(r.index),
             "0.1 ms max": r.fine.high(r.index), "difference": r.result["difference"],
             "relative difference": r.relative, "spread": r.result["spread"],
             "verdict": effect_word(r.result)} for r in records]


def law_label(file) -> str:
    """The law's row label from its scenario file (the controller class named in it)."""
    text = Path(file).read_text()
    match = re.search(r"python:\s*\"?cosim\.aftc\.controllers[.\w]*:(\w+)", text)
    return LABELS.get(match.group(1), match.group(1)) if match else Path(file).stem


def sensitivity_rows(section: str, study, files) -> list[dict]:
    """Per variant: the largest relative change of an index under SHIFT, and the decision."""
    labels = {f.stem: law_label(f) for f in files}
    rows = []
    for name, s in study.samples.items():
        row = {"section": section, "variant": labels.get(name, name),
               "max relative change under 1e-12 rad": max_change(s.nominal, s.shifted)}
        for key in INDEXES:
            present = s.nominal.get(key) is not None
            row[f"{key} change"] = max_change({key: s.nominal[key]}, {key: s.shifted.get(key)}) if present else None
        own = needs_ensemble(s.nominal, s.shifted)
        row["ensemble"] = (f"yes, {len(s.members)} members" + ("" if own else ", as its law's scenario")
                           if s.ensemble else "no")
        rows.append(row)
    return rows


def ensemble_sentence(section: str, study, files) -> str:
    """Which laws ran as ensembles, measured."""
    labels = {f.stem: law_label(f) for f in files}
    laws = [study.samples[f.stem] for f in files]
    chosen = [s for s in laws if s.ensemble]
    others = [s for s in laws if not s.ensemble]
    text = f"- {section}: under a {SHIFT:g} rad change of q(0) "
    if chosen:
        text += (", ".join(f"{labels[s.name]} ({100 * max_change(s.nominal, s.shifted):.2g} %)" for s in chosen)
                 + f" move by more than {100 * THRESHOLD:g} %: they ran as ensembles of "
                 f"{len(chosen[0].members)} members (q(0) moved by a few spacings of doubles, seed "
                 f"{study.seed}, `ensemble_members_*.csv`) and their indexes are medians with the min-max range")
    else:
        text += f"no law's index moves by more than {100 * THRESHOLD:g} %: no ensemble"
    if others:
        worst = max(max_change(s.nominal, s.shifted) for s in others)
        moved = f"move by at most {worst:.2g} (relative)" if worst else "do not move at all"
        text += (f"; {', '.join(labels[s.name] for s in others)} {moved} and ran once (their range is the "
                 "run as specified and the perturbed run)")
    return text + "."


def coriolis_sentence(samples: dict, sweep_name: str = "Coriolis (53) as printed") -> str:
    """The Coriolis finding with its verdict against the spread."""
    base, printed = samples["aftc_ism"], sweep_sample(samples, sweep_name)
    result = compare(base, printed, "Ep")
    verdict = ("larger than the spread: an effect" if result["effect"] else
               "within the rounding-level spread: not an effect")
    return (f"- With the Coriolis matrix (53) as printed (plant and nominal model) AFTC-ISM's Ep is "
            f"{printed.center('Ep'):.3g} rad (range {printed.low('Ep'):.3g}..{printed.high('Ep'):.3g}) against "
            f"{base.center('Ep'):.3g} ({base.low('Ep'):.3g}..{base.high('Ep'):.3g}) with the consistent form: "
            f"the difference {result['difference']:.2g} rad is {verdict} ({result['spread']:.2g} rad).")


def sweep_effects_sentence(records) -> str:
    """Which sweep options change which index by more than the spread."""
    parts = [f"{r.variant}: {', '.join(r.effects()) or 'no index'}" for r in records[1:]]
    return ("- Sweep, each option against Table 1 as specified (an effect: the difference of the medians "
            "exceeds the larger min-max range): " + "; ".join(parts) + ".")


def fault_step_sentence(records) -> str:
    """The fault gain's communication step: the changes larger than the spread, and whether the hold stays."""
    def relative(r):
        return abs(r.relative) if r.relative is not None else 0.0

    effects = [r for r in records if r.result["effect"]]
    head = ("- The fault's gain Gamma(t) of (58) held over each 1 ms step against a 0.1 ms communication "
            "step for the fault and the arm (the controller still at 1 ms, `section5_fault_step.*`): ")
    if not effects:
        return head + "no index of any law changes by more than its spread, so the hold is kept."
    largest = max(effects, key=relative)
    within = sorted({r.law for r in records} - {r.law for r in effects})
    text = (head + "larger than the spread for " + ", ".join(f"{r.law} {r.index} ({100 * relative(r):.2g} %)"
                                                              for r in effects)
            + (f"; within the spread for every index of {', '.join(within)}" if within else "")
            + f". The largest change is {100 * relative(largest):.2g} % ({largest.law} {largest.index})")
    if relative(largest) < THRESHOLD:
        return text + f", below {100 * THRESHOLD:g} % of the index: the hold is kept."
    return text + f": the hold changes the result by more than {100 * THRESHOLD:g} %."
