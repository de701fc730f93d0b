"""The report's numbers with their rounding-level spread: which laws ran as ensembles, Tables 2
and 4 as median and min-max range, the Section 5 sweep and the fault's communication step as
differences against the spread (:mod:`cosim.aftc.ensembles`), and the sentences that say so.

Runs go to Dask in campaigns (:func:`cosim.aftc.ensembles.run_study`); the variants are the
study's scenario files, the sweep's options (:data:`cosim.aftc.paper.SWEEP5`) and the fault
evaluated at a 0.1 ms communication step (:data:`FAULT_STEP`).
"""

from __future__ import annotations

import re
from pathlib import Path

from cosim.engine.yamlfile import parse_yaml

from .compare import LABELS, PUBLISHED, TABLE_INDEXES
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


def table_rows(rows: list[dict], runs, samples: dict, table: str) -> list[dict]:
    """``index_rows`` with each index as median (or the run as specified), min and max, and how many runs."""
    published = PUBLISHED.get(table, {})
    keys_published = {k for values in published.values() for k in values}
    result = []
    for row, run in zip(rows, runs):
        sample = samples[Path(run.file).stem]
        new = {"controller": row["controller"], "scenario": row["scenario"],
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


def sweep_rows(samples: dict, sweep) -> list[dict]:
    """One row per sweep option: median, range, the difference to Table 1 as specified and its verdict."""
    reference = samples["aftc_ism"]
    rows = []
    for name in [AS_SPECIFIED] + [n for n, _ in sweep]:
        sample = sweep_sample(samples, name)
        row = {"variant": name, "runs": runs_text(sample), "tracks": "yes" if sample.tracks else "no"}
        for key in INDEXES:
            result = compare(reference, sample, key)
            row.update({key: sample.center(key), f"{key} min": sample.low(key), f"{key} max": sample.high(key)})
            same = name == AS_SPECIFIED
            row.update({f"{key} difference": None if same else result["difference"],
                        f"{key} vs spread": None if same else effect_word(result)})
        rows.append(row)
    return rows


def fault_step_rows(samples: dict, files) -> list[dict]:
    """Per law and index: the fault held over 1 ms against 0.1 ms, the difference and the spread."""
    rows = []
    for f in files:
        held, fine = samples[f.stem], samples[f.stem + FAULT_SUFFIX]
        label = law_label(f)
        for key in INDEXES:
            if held.center(key) is None:
                continue
            result = compare(held, fine, key)
            rows.append({"controller": label, "index": key, "held 1 ms": held.center(key),
                         "held min": held.low(key), "held max": held.high(key),
                         "0.1 ms": fine.center(key), "0.1 ms min": fine.low(key), "0.1 ms max": fine.high(key),
                         "difference": result["difference"],
                         "relative difference": (result["difference"] / held.center(key)
                                                 if result["difference"] is not None and held.center(key) else None),
                         "spread": result["spread"],
                         "verdict": effect_word(result)})
    return rows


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


def sweep_effects_sentence(rows: list[dict]) -> str:
    """Which sweep options change which index by more than the spread."""
    parts = []
    for row in rows[1:]:
        effects = [k for k in INDEXES if row.get(f"{k} vs spread") == "effect"]
        parts.append(f"{row['variant']}: {', '.join(effects) if effects else 'no index'}")
    return ("- Sweep, each option against Table 1 as specified (an effect: the difference of the medians "
            "exceeds the larger min-max range): " + "; ".join(parts) + ".")


def fault_step_sentence(rows: list[dict]) -> str:
    """The fault gain's communication step: the changes larger than the spread, and whether the hold stays."""
    def relative(r):
        return abs(r["difference"]) / abs(r["held 1 ms"]) if r["difference"] is not None and r["held 1 ms"] else 0.0

    effects = [r for r in rows if r["verdict"] == "effect"]
    head = ("- The fault's gain Gamma(t) of (58) held over each 1 ms step against a 0.1 ms communication "
            "step for the fault and the arm (the controller still at 1 ms, `section5_fault_step.*`): ")
    if not effects:
        return head + "no index of any law changes by more than its spread, so the hold is kept."
    largest = max(effects, key=relative)
    within = sorted({r["controller"] for r in rows} - {r["controller"] for r in effects})
    text = (head + "larger than the spread for " + ", ".join(f"{r['controller']} {r['index']} "
                                                              f"({100 * relative(r):.2g} %)" for r in effects)
            + (f"; within the spread for every index of {', '.join(within)}" if within else "")
            + f". The largest change is {100 * relative(largest):.2g} % ({largest['controller']} {largest['index']})")
    if relative(largest) < THRESHOLD:
        return text + f", below {100 * THRESHOLD:g} % of the index: the hold is kept."
    return text + f": the hold changes the result by more than {100 * THRESHOLD:g} %."
