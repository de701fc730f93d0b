"""The prose of ``reports/paper/README.md``: every sentence built from the study's results.

:func:`readme` is the report; :mod:`cosim.aftc.paper` computes what it says, and
:mod:`cosim.aftc.render` writes the starts and window studies' part.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from cosim.engine.signals import window_mask
from cosim.engine.tables import records_markdown

from . import paper_tables, render, spread_report
from .indexes import TRANSIENT
from .paper_data import PAPER_CONTROLLERS, PUBLISHED


def ism_gain_note(kappa=0.01, r=0.5, alpha=(30.0, 10.0), period=0.002) -> str:
    """The velocity-loop gain that (25) imposes near e = 0 with Table 3's gains, against the
    sampling period: alpha g(0) with g(0) = K1 = (2 - r) kappa^(r - 1) of (16)-(17)."""
    k1 = (2.0 - r) * kappa ** (r - 1.0)
    gains = [a * k1 for a in alpha]
    return (f"For scale: near e = 0 the term alpha H(e) edot of (25) is a velocity feedback of gain "
            f"alpha g(0) = alpha (2 - r) kappa^(r-1) = {gains[0]:.0f} / {gains[1]:.0f} 1/s (kappa = {kappa:g}, "
            f"r = {r:g}), {gains[0] * period:.2f} / {gains[1] * period:.2f} per {period * 1e3:g} ms sample; "
            "the ablation does not separate it from the switching terms tau1, tau2.")


def index_sentences(runs, table: str) -> list[str]:
    """Index by index, how ours compare with the published value."""
    lines = []
    for label in PAPER_CONTROLLERS:
        run = next((r for r in runs if r.label == label), None)
        if run is None:
            continue
        parts = []
        for key, paper in PUBLISHED[table][label].items():
            ours = run.indexes.get(key)
            if paper is None or ours is None or not math.isfinite(ours):
                continue
            ratio = ours / paper
            word = "lower" if ratio < 1 else "higher"
            factor = 1 / ratio if ratio < 1 else ratio
            parts.append(f"{key} {ours:.3g} vs {paper:.3g} ({factor:.3g}x {word})")
        status = "" if run.tracks else " (lost tracking: the indexes measure a divergent run)"
        lines.append(f"- **{label}**{status}: " + "; ".join(parts) + ".")
    return lines


def _section6_controller_verdicts(runs) -> list[str]:
    """One line per Section 6 run: tracks or not, with the late peak error."""
    lines = []
    for r in runs:
        late = window_mask(r.t, TRANSIENT)
        peak = float(np.max(np.abs(r.e[late]))) if late.any() else math.nan
        lines.append(f"- {r.label}: {'tracks' if r.tracks else 'loses tracking'} "
                     f"(max |e_i| for t > 3 s = {peak:.3g} rad).")
    return lines




def _by_label(runs, label):
    return next((r for r in runs if r.label == label), None)


def _does(tracks: bool) -> str:
    return "tracks" if tracks else "does not track"


def findings(results: dict) -> list[str]:
    """The report's conclusions, each sentence built from the measured numbers."""
    return (["## Findings", ""] + results["ensemble_sentences"] + findings_section5(results)
            + findings_section6(results) + [""])


def findings_section5(results: dict) -> list[str]:
    """Section 5: tracking, Table 2's ranking, where the torque goes, the fault."""
    s5 = results["section5"]
    lines = []
    tracking5 = [r.label for r in s5 if r.tracks]
    lines.append(f"- Section 5: {len(tracking5)} of {len(s5)} controllers track "
                 f"({', '.join(tracking5)}); no divergence, torques finite." if len(tracking5) == len(s5) else
                 f"- Section 5: only {', '.join(tracking5) or 'none'} track; "
                 f"{', '.join(r.label for r in s5 if not r.tracks)} lose tracking.")
    lines.append("- Table 2's ranking (AFTC-ISM best among the paper's three): "
                 + ", ".join(f"{r.index}: {'holds' if r.aftc_best else 'does not hold'}" for r in results["rank2"])
                 + ".")
    aftc, split = _by_label(s5, "AFTC-ISM"), {r.law: r for r in results["split5"]}
    sweep = {r.variant: r.sample for r in results["sweep5"]}
    if aftc is not None and "AFTC-ISM" in split:
        own = split["AFTC-ISM"]
        others = [lab for lab in ("FIBC", "ANFTSMC") if lab in split]
        smooth = [split[lab].etau_smooth for lab in ["AFTC-ISM"] + others]
        same = max(smooth) <= 1.05 * min(smooth)
        lines.append(
            f"- Torque: AFTC-ISM's Etau is {own.etau:.3g} N.m against "
            + ", ".join(f"{lab} {split[lab].etau:.3g}" for lab in others)
            + f". Averaged over 10 ms the torques are {own.etau_smooth:.3g} (AFTC-ISM), "
            + ", ".join(f"{split[lab].etau_smooth:.3g} ({lab})" for lab in others) + " N.m"
            + (": within 5 % of each other, so the slow torque the task needs is the same and "
               if same else ": they differ by more than 5 %; ")
            + f"the sample-rate switching of b(S) is {own.switching_share:.0f} % "
            f"of AFTC-ISM's Etau^2, carried by tau1 (RMS {own.parts['tau1']:.3g} N.m) and "
            f"tau2 (RMS {own.parts['tau2']:.3g} N.m).")
        g1 = sweep.get("gamma0=1 (no tau2)")
        open_keys = ("Table 1 as specified", "coupling=delayed", "vartheta=0.1", "vartheta=10")
        open_choices = [sweep[k] for k in open_keys if k in sweep]
        lo = min(r.low("Etau") for r in open_choices)
        hi = max(r.high("Etau") for r in open_choices)
        inside = lo <= PUBLISHED["table2"]["AFTC-ISM"]["Etau"] <= hi
        if g1 is not None:
            lines.append(
                f"- The sweep measures where that torque comes from: without tau2 (gamma0 = 1, i.e. no "
                f"fault margin, an ablation) Etau falls to {g1.center('Etau'):.3g} N.m. Over the choices the paper "
                f"leaves open (vartheta in 0.1..10, solved or delayed coupling; every ensemble member) Etau spans "
                f"{lo:.3g}..{hi:.3g} N.m, so the published 19.78 N.m is "
                + ("inside that range." if inside else "outside that range: no open choice alone explains it."))
        ep = results["study5"].samples[Path(aftc.file).stem].center("Ep")   # the median of Table 2
        ep_ratio = ep / PUBLISHED["table2"]["AFTC-ISM"]["Ep"]
        t5 = sweep.get("T=5 ms")
        if "Coriolis (53) as printed" in sweep:
            lines.append(spread_report.coriolis_sentence(results["study5"].samples))
        lines.append(spread_report.sweep_effects_sentence(results["sweep5"]))
        lines.append(
            f"- Position error: our AFTC-ISM Ep ({ep:.3g} rad, median) is "
            + (f"{1 / ep_ratio:.3g} times smaller than" if ep_ratio < 1 else f"{ep_ratio:.3g} times")
            + " the published 1.7e-3 rad"
            + ((f"; sampling at 5 ms still gives only {t5.center('Ep'):.2g} rad, so the sampling period does "
                "not explain the published value" if t5.center("Ep") < PUBLISHED["table2"]["AFTC-ISM"]["Ep"] else
                f"; sampling at 5 ms gives {t5.center('Ep'):.2g} rad") if t5 is not None else "")
            + ". The paper's own text (steady-state errors of about 5e-3 and 10e-3 rad per joint) is "
            "larger again than its Table 2 Ep; we do not reproduce either magnitude.")
    if aftc is not None and aftc.S is not None:
        late = window_mask(aftc.t, TRANSIENT)
        peak = np.max(np.abs(aftc.S[late]), axis=0)
        lines.append(f"- AFTC-ISM's sliding variable (21) starts at 0 and stays within {peak[0]:.2g} / {peak[1]:.2g} rad/s "
                     "(joints 1 / 2, t > 3 s); the paper states about 1e-3 and 4e-3.")
    lines.append(spread_report.fault_step_sentence(results["fault_step5"]))
    if aftc is not None:
        count = int(np.count_nonzero(window_mask(aftc.t, *aftc.window)))
        lines.append(f"- The index window: the {count} samples with {aftc.window[0]:g} s < t <= {aftc.window[1]:g} s "
                     "(t = 3 s excluded, t = 20 s included), the one rule `cosim.engine.signals.window_mask` "
                     "that (66)-(67) use as docs/equations.md (R17) reads them.")
    for label in ("AFTC-ISM", "FIBC", "ANFTSMC", "RFTC-ISM", "PD (computed torque)"):
        joints = [f for f in results["fault5"] if f.law == label]
        if len(joints) == 2:
            lines.append(f"- Fault at 8 s, {label}: RMS error after / before = "
                         f"{joints[0].ratio:.3g} (joint 1), {joints[1].ratio:.3g} "
                         f"(joint 2); peak after {joints[0].peak_after:.2g} / {joints[1].peak_after:.2g} rad.")
    return lines


def findings_section6(results: dict) -> list[str]:
    """Section 6: tracking with the drive limits, the ablation, saturation, Table 4's units."""
    s6 = results["section6"]
    lines = []
    tracking6 = [r.label for r in s6 if r.tracks]
    lost6 = [r.label for r in s6 if not r.tracks]
    lines.append(f"- Section 6 (drive limits active): {', '.join(tracking6) or 'none'} track"
                 + (f"; {', '.join(lost6)} lose tracking." if lost6 else "."))
    ab = {r.variant: r for r in results["ablation6"]}
    if "as specified" in ab and not ab["as specified"].tracks:
        fixes = [k for k, r in ab.items() if r.tracks]
        spec = ab["as specified"]
        lines.append(
            "- The ablation locates AFTC-ISM's Section 6 failure. It tracks in these variants: "
            + ("; ".join(fixes) if fixes else "none") + ". As specified (q(0) = 0, so e(0) = [pi/4, -pi/4]) "
            f"its request is over the limits on {spec.saturated[0]:.3g} / {spec.saturated[1]:.3g} % "
            "of the samples, S cannot be held at 0 and the adaptive law (47) winds up "
            f"(k0_hat at 20 s: {spec.k0_hat:.3g} N.m).")
        nl2, nl1 = ab.get("no torque limits"), ab.get("1 ms sampling, no torque limits")
        if nl2 and nl1:
            verdict = {True: "track", False: "do not track"}
            lines.append(f"- Without torque limits the Table 3 gains {verdict[nl2.tracks]} at 2 ms sampling "
                         f"and {verdict[nl1.tracks]} at 1 ms.")
            fine = ab.get("no torque limits, fine encoder (1e12 counts/rev)")
            smooth = ab.get("no torque limits, no friction")
            if fine and smooth:
                lines.append(
                    f"- Without limits, with a 1e12-count encoder AFTC-ISM {_does(fine.tracks)} at 2 ms, "
                    f"and with a drive without friction it {_does(smooth.tracks)}: at 2 ms the encoder and "
                    "friction do not decide it, the sampling period does. " + ism_gain_note())
            on_ref = ab.get("no torque limits, e(0) = 0")
            layer = ab.get("no torque limits, e(0) = 0, boundary layer R27 (phi = 1 rad/s)")
            if on_ref and layer:
                lines.append(f"- Without limits and started on the reference (e(0) = 0), AFTC-ISM at 2 ms "
                             f"{_does(on_ref.tracks)}; with the boundary layer R27 it {_does(layer.tracks)}: "
                             "a separate mechanism of the sampled switching, which the limits hide.")
    lines.append("- Where Section 6 works (`section6_map.*`, campaign `scenarios/campaigns/section6_map.yaml`: "
                 "sampling period x joint-side inertia across the band (12) allows x torque limits x "
                 "initial error; tracks = Ep < 1e-2 rad over 3 s < t <= 20 s and |e_i| < 0.5 rad after 3 s):")
    lines += results["map_sentences"]
    sat = results["saturation6"]
    if sat:
        lines.append("- Saturation (share of samples with the request over the limit, joint 1 / joint 2): "
                     + "; ".join(f"{a.law} {a.all_samples:.3g} / {b.all_samples:.3g} %"
                                 for a, b in zip(sat[::2], sat[1::2])) + ".")
    an = _by_label(s6, "ANFTSMC")
    if an is not None:
        lines.append(
            f"- Table 4's Etau of 1-3 (units not stated) is hard to reconcile with a joint torque: our "
            f"ANFTSMC requests Etau = {an.indexes.get('Etau', math.nan):.3g} N.m, its switching gain "
            "eta = 50 acting through M0(q), whose size the paper's own bounds gb1, gb2 fix at several "
            "kg.m2.")
    return lines


def readme(results: dict, wall: float) -> str:
    """The text of ``reports/paper/README.md``."""
    s5, s6 = results["section5"], results["section6"]
    tables = paper_tables.display(results)
    lines = ["# The AFTC-ISM paper, rerun", "",
             f"Produced by `python -m cosim.aftc.paper` (`make paper`) in {wall:.0f} s "
             f"({results['timing']['campaign runs']} campaign runs on Dask in "
             f"{results['timing']['campaigns on Dask (s)']:.0f} s, alongside the runs with recorded signals "
             f"and the figures, {results['timing']['runs with signals, here (s)']:.0f} s). Every number below "
             "is computed by that run; the CSV files hold them at full precision.", ""]
    lines += findings(results)
    lines += [render.assumptions_section(), "## Rounding-level spread", "",
              "The largest relative change of each index under a 1e-12 rad change of q(0), and the laws "
              "that therefore ran as ensembles (`ensembles.*`):", "", records_markdown(tables["ensembles"]),
              "## Section 5: simulation study (Table 2)", "",
              "Our indexes next to the published Table 2 (`table2.csv`, `table2.md`); for an ensemble the "
              "index is the median and min / max the range, otherwise the run as specified and the range "
              "it spans with the 1e-12 rad perturbed run:", "",
             records_markdown(tables["table2"]), "Index by index:", ""]
    lines += index_sentences(s5, "table2")
    lines += ["", "The paper's ranking among its three controllers:", "", records_markdown(tables["rank2"])]
    lines += ["Why the torque index differs: Etau split into its slow part (the torque averaged over "
              "10 ms) and the sample-rate switching of b(S), and the ISM parts (24) "
              "(`section5_torque_split.*`):", "", records_markdown(tables["split5"]),
              "AFTC-ISM in Section 5 with one option the paper leaves open changed at a time, Table 1 "
              "gains unchanged (`section5_sweep.*`); `difference` is the change of the median against "
              "Table 1 as specified, an effect when it exceeds the larger min-max range:", "",
              records_markdown(tables["sweep5"]),
              "The fault's gain held over the 1 ms step against a 0.1 ms communication step for the fault "
              "and the arm (`section5_fault_step.*`):", "", records_markdown(tables["fault_step5"]),
              "## Response to the fault at 8 s", "",
              "Position error before (3 s < t <= 8 s) and after (8 s < t <= 20 s) the fault, per joint "
              "(`section5_fault.*`):", "", records_markdown(tables["fault5"]),
              "## Section 6: simulated SCARA experiment (Table 4)", "",
              "Our indexes next to the published Table 4 (`table4.csv`, `table4.md`):", "",
              records_markdown(tables["table4"])]
    lines += _section6_controller_verdicts(s6)
    lines += ["", "Index by index:", ""] + index_sentences(s6, "table4")
    lines += ["", "The paper's ranking:", "", records_markdown(tables["rank4"]),
              "How often each controller's request exceeded the drive limits "
              "(`section6_saturation.*`; the drive's `saturated` flag, i.e. the request after the "
              "fault's gain over the limit; `peak request` is the controller's own):", "",
              records_markdown(tables["saturation6"]),
              "AFTC-ISM in Section 6 with one assumption of the simulated experiment changed at a "
              "time (`section6_ablation.*`):", "", records_markdown(tables["ablation6"]),
              "Position error before and after the fault (`section6_fault.*`):", "",
              records_markdown(tables["fault6"]),
              ] + results["starts_section"] + [
              "## Where Section 6 works: the map", "",
              "`section6_map.png` and `section6_map.csv`, from the campaign "
              "`scenarios/campaigns/section6_map.yaml` run on Dask:", ""] + results["map_sentences"] + [
              "", records_markdown(tables["map6"]),
              "## Figures", "",
              "- `section5_positions.png` (Fig. 1), `section5_sliding.png` (Fig. 2), "
              "`section5_position_errors.png` (Fig. 3), `section5_velocity_errors.png` (Fig. 4), "
              "`section5_torques.png` (Fig. 5): the paper's three controllers; the same with "
              "RFTC-ISM and PD added: `section5_all_*.png`.",
              "- `section6_positions.png` (Fig. 7), `section6_position_errors.png` (Fig. 8), "
              "`section6_torques.png` (Fig. 9), with `section6_sliding.png` and "
              "`section6_velocity_errors.png`; all controllers in `section6_all_*.png`.",
              "- `section6_windup.png`: S, mu and the requested against the applied torque, AFTC-ISM as "
              "printed, the first 0.5 s; `section5_window.png`: Ep and Ev against the window's start.", ""]
    return "\n".join(lines)
