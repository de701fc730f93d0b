"""``make paper``: both of the AFTC-ISM paper's studies, end to end, into ``reports/paper/``.

``python -m cosim.aftc.paper [--out reports/paper] [--members 16] [--map CAMPAIGN]`` runs every
scenario of ``scenarios/section5/`` and ``scenarios/section6/`` with the co-simulation master,
then the measurements the comparison with the paper rests on (a torque decomposition, a sweep of
the AFTC-ISM options the paper leaves open, a Section 6 ablation). On a local Dask cluster, in
campaigns written to ``reports/paper/campaigns/``, it measures which laws move by more than 1 %
under a 1e-12 rad change of q(0) and runs those as ensembles (:mod:`cosim.aftc.ensembles`), with
the sweep and the fault's 0.1 ms communication step (:mod:`cosim.aftc.spread_report`), and the
Section 6 map (:mod:`cosim.aftc.section6_map`). It writes:

- ``table2.csv`` / ``table2.md`` and ``table4.csv`` / ``table4.md`` (our indexes, as median and
  min-max range where a law ran as an ensemble, next to the published ones),
  ``ensembles.*``, ``ensemble_members_*.csv``, ``section5_fault.*``, ``section6_fault.*``,
  ``section6_saturation.*``, ``section5_torque_split.*``, ``section5_sweep.*``,
  ``section5_fault_step.*``, ``section6_ablation.*``, ``section6_map.*``, and the starts and
  window studies of :mod:`cosim.aftc.starts` (``section6_starts*``, ``section6_units*``,
  ``section5_window.*``, one more campaign);
- the figures ``section5_*.png`` (Figs. 1-5), ``section6_*.png`` (Figs. 7-9),
  ``section6_map.png``, ``section6_windup.png`` and ``section5_window.png``;
- ``README.md`` (:mod:`cosim.aftc.report_text`, :mod:`cosim.aftc.render`): every reading and
  assumption the numbers rest on, and the comparison.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cosim.engine.outfolder import claim_folder, folder_argument
from cosim.engine.errors import RunError, ScenarioError, exit_code
from cosim.engine.output import write_atomic
from cosim.engine.signals import window_mask, windowed_rms
from cosim.engine.tables import write_table
from cosim.verify.cluster import close, local_cluster

from . import paper_tables, render, spread_report, starts
from .compare import saturation_records, write_study
from .runs import run_scenario
from .ensembles import MEMBERS, perturbations
from .indexes import TRANSIENT
from .paper_data import PAPER_CONTROLLERS, RANKINGS
from .report_text import _by_label, readme

DRAW_ORDER = ("PD (computed torque)", "RFTC-ISM", "ANFTSMC", "FIBC", "AFTC-ISM")
"""Figures draw AFTC-ISM last, on top."""

PAPER_ORDER = RANKINGS
"""The rankings (best first) that Tables 2 and 4 publish."""

SWEEP5 = (
    ("coupling=delayed", ["components.controller.parameters.coupling=delayed"]),
    ("vartheta=0.1", ["components.controller.parameters.vartheta=0.1"]),
    ("vartheta=10", ["components.controller.parameters.vartheta=10"]),
    ("gamma0=0.8", ["components.controller.parameters.gamma0=0.8"]),
    ("gamma0=1 (no tau2)", ["components.controller.parameters.gamma0=1.0"]),
    ("Coriolis (53) as printed", ["components.arm.parameters.coriolisAsPrinted=true",
                                  "components.controller.parameters.nominal.coriolis_as_printed=true"]),
    ("T=2 ms", ["time.step=0.002", "components.controller.period=0.002"]),
    ("T=5 ms", ["time.step=0.005", "components.controller.period=0.005"]),
)
"""AFTC-ISM in Section 5 with one option the paper leaves open changed at a time (not a retune:
the Table 1 gains stay)."""

Q_REF0 = "[-0.7853981633974483, 0.7853981633974483]"
NO_LIMITS = "components.drive.parameters.tauMax=[1.0e+6, 1.0e+6]"
MS1 = ["time.step=0.001", "components.controller.period=0.001", "components.sensor.period=0.001"]
FINE_ENCODER = "components.sensor.parameters.counts_per_rev=1.0e+12"
ABLATION6 = (
    ("as specified", []),
    ("arm starts on the reference, e(0) = 0", [f"components.arm.start.q={Q_REF0}"]),
    ("no torque limits", [NO_LIMITS]),
    ("no torque limits, fine encoder (1e12 counts/rev)", [NO_LIMITS, FINE_ENCODER]),
    ("no torque limits, no friction", [NO_LIMITS, "components.drive.parameters.fv=[0.0, 0.0]",
                                       "components.drive.parameters.fc=[0.0, 0.0]"]),
    ("1 ms sampling", MS1),
    ("1 ms sampling, no torque limits", MS1 + [NO_LIMITS]),
    ("1 ms sampling, e(0) = 0", MS1 + [f"components.arm.start.q={Q_REF0}"]),
    ("no torque limits, e(0) = 0", [NO_LIMITS, f"components.arm.start.q={Q_REF0}"]),
    ("no torque limits, e(0) = 0, boundary layer R27 (phi = 1 rad/s)",
     [NO_LIMITS, f"components.arm.start.q={Q_REF0}", "components.controller.parameters.phi=1.0"]),
)
"""Section 6 AFTC-ISM with one assumption of the simulated experiment changed at a time."""


def scenario_files(folder: Path) -> list[Path]:
    """The study's scenario files, sorted."""
    files = sorted(folder.glob("*.yaml"))
    if not files:
        raise ScenarioError("", "no scenario files (*.yaml)", str(folder))
    return files


def ordered(runs):
    """Runs in drawing order (AFTC-ISM last)."""
    rank = {label: i for i, label in enumerate(DRAW_ORDER)}
    return sorted(runs, key=lambda r: rank.get(r.label, -1))


def variants(base: Path, table, label_of=lambda name: name):
    """Runs of ``base`` with each ``(name, overrides)`` of ``table``."""
    runs = []
    for name, overrides in table:
        run = run_scenario(base, overrides, name=f"{base.stem}: {label_of(name)}")
        run.extra["variant"] = name
        runs.append(run)
    return runs


def moving_average(x: np.ndarray, n: int) -> np.ndarray:
    """Centred moving average over n samples (each column; fewer samples at the ends)."""
    if n <= 1:
        return x
    kernel = np.ones(n)
    count = np.convolve(np.ones(len(x)), kernel, mode="same")
    return np.column_stack([np.convolve(x[:, j], kernel, mode="same") / count for j in range(x.shape[1])])


def rms(t, x, lo=TRANSIENT) -> float:
    """sqrt(mean ||x||^2) over t > lo, as (66)-(67) (the engine's one window rule)."""
    return windowed_rms(t, x, lo, None)


@dataclass(frozen=True)
class TorqueSplit:
    """Where one law's Section 5 torque goes (:func:`torque_split`).

    Attributes
    ----------
    law : str
        The law's label.
    etau, etau_smooth : float
        Etau of the torque and of its moving average over ``smoothing`` s, N.m.
    smoothing : float
        The averaging time, s.
    parts : dict
        RMS of the ISM parts tau0, tau1, tau2 (24), N.m (None when not recorded).
    """

    law: str
    etau: float
    etau_smooth: float
    smoothing: float
    parts: dict

    @property
    def switching_share(self) -> float | None:
        """Share of Etau^2 carried by the sample-rate switching, %."""
        return 100.0 * (1.0 - (self.etau_smooth / self.etau) ** 2) if self.etau else None


def torque_split(runs, smoothing: float = 0.01) -> list[TorqueSplit]:
    """Etau, the Etau of the torque averaged over ``smoothing`` s (what remains without the
    sample-rate switching), and for the ISM laws the RMS of tau0, tau1, tau2 (24)."""
    records = []
    for run in runs:
        dt = float(np.median(np.diff(run.t)))
        n = max(1, int(round(smoothing / dt)))
        parts = {p: rms(run.t, run.extra[p]) if run.extra.get(p) is not None else None
                 for p in ("tau0", "tau1", "tau2")}
        records.append(TorqueSplit(run.label, rms(run.t, run.tau), rms(run.t, moving_average(run.tau, n)),
                                   smoothing, parts))
    return records


@dataclass(frozen=True)
class Ablation:
    """One Section 6 variant of :data:`ABLATION6` (:func:`ablation`).

    Attributes
    ----------
    variant : str
        The variant's name.
    tracks : bool
        The run tracks (:attr:`cosim.aftc.runs.Run.tracks`).
    late_peak : float or None
        max |e_i| for t > 3 s, rad.
    Ep, Etau : float or None
        The indexes (66)-(67).
    saturated : tuple or None
        Share of saturated samples per joint, %.
    k0_hat : float or None
        The adaptive estimate (47) at the stop time, N.m.
    """

    variant: str
    tracks: bool
    late_peak: float | None
    Ep: float | None
    Etau: float | None
    saturated: tuple | None
    k0_hat: float | None


def ablation(runs) -> list[Ablation]:
    """Section 6 variants: tracking, late peak error, indexes, share of saturated samples."""
    records = []
    for r in runs:
        late = window_mask(r.t, TRANSIENT)
        sat = saturation_records([r])
        records.append(Ablation(
            r.extra.get("variant", r.name), r.tracks, float(np.max(np.abs(r.e[late]))) if late.any() else None,
            r.indexes.get("Ep"), r.indexes.get("Etau"), tuple(s.all_samples for s in sat) if sat else None,
            float(r.extra["k0_hat"][-1]) if r.extra.get("k0_hat") is not None else None))
    return records


@dataclass(frozen=True)
class Ranking:
    """One published index's ranking (:func:`ranking`): the paper's order and ours, best first.

    ``ours`` is None when a law's index is missing or not finite.
    """

    index: str
    paper: tuple
    ours: tuple | None

    @property
    def aftc_best(self) -> bool | None:
        """AFTC-ISM is best in our order (None: no data)."""
        return None if self.ours is None else self.ours[0] == "AFTC-ISM"


def ranking(runs, table: str) -> list[Ranking]:
    """For each published index: the paper's order and ours among the paper's controllers."""
    by_label = {r.label: r for r in runs if r.label in PAPER_CONTROLLERS}
    records = []
    for index, paper_order in PAPER_ORDER[table].items():
        values = {label: by_label[label].indexes.get(index) for label in paper_order if label in by_label}
        finite = values and all(v is not None and math.isfinite(v) for v in values.values())
        records.append(Ranking(index, tuple(paper_order), tuple(sorted(values, key=values.get)) if finite else None))
    return records


def run_campaigns(scenarios: Path, out: Path, client, members: int, map_campaign: Path, seed: int = 2026):
    """On Dask: the ensembles of both studies (Section 5 with the sweep and the fault step) and the map."""
    from cosim.verify.campaign import load_campaign

    from .ensembles import run_rows, run_study
    from .section6_map import map_points

    from concurrent.futures import ThreadPoolExecutor

    started = time.perf_counter()
    folder = out / "campaigns"
    files5, files6 = scenario_files(scenarios / "section5"), scenario_files(scenarios / "section6")
    campaign, _ = load_campaign(map_campaign)
    with ThreadPoolExecutor(1) as pool:   # the map's runs fill the workers between the ensembles' campaigns
        map_runs = pool.submit(run_rows, map_campaign, folder / "section6_map", client)
        study5 = run_study(spread_report.section5_variants(files5, SWEEP5), START5, folder, "section5", client,
                           members, seed)
        study6 = run_study([spread_report.Variant(f.stem, f) for f in files6], START6, folder, "section6",
                           client, members, seed)
        starts6 = run_study(starts.variants(files6), START6, folder, "section6_starts", client,
                            min(members, starts.MEMBERS), seed, choose=starts.choose_ensembles)
        table = map_points(map_runs.result(), campaign)
    return {"study5": study5, "study6": study6, "starts6": starts6, "map6": table, "files5": files5,
            "files6": files6, "wall": time.perf_counter() - started}


START5, START6 = (1.0, 1.0), (0.0, 0.0)
"""q(0) of the Section 5 and Section 6 scenarios, rad: the ensembles perturb these."""


def build_report(out: Path, scenarios: Path = Path("scenarios"), members: int = MEMBERS,
                 map_campaign: Path | None = None) -> dict:
    """Everything ``make paper`` produces from the studies in ``scenarios`` (``section5/``,
    ``section6/``, ``campaigns/section6_map.yaml``); returns the tables by name.

    The runs with recorded signals (tables, figures, ablation) run here while the campaigns
    (ensembles, sweep, fault step, map) run on a local Dask cluster.
    """
    from concurrent.futures import ThreadPoolExecutor

    from .figures import study_figures
    from .section6_map import CAMPAIGN, map_figure, map_sentences, map_summary

    out.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    client, cluster = local_cluster()
    try:
        with ThreadPoolExecutor(1) as pool:
            campaigns = pool.submit(run_campaigns, scenarios, out, client, members,
                                    map_campaign or scenarios / CAMPAIGN)
            s5 = ordered([run_scenario(p) for p in scenario_files(scenarios / "section5")])
            s6 = ordered([run_scenario(p) for p in scenario_files(scenarios / "section6")])
            t5 = write_study(s5, out, "table2", prefix="section5_", figure_prefix="section5_all_")
            t6 = write_study(s6, out, "table4", prefix="section6_", figure_prefix="section6_all_")
            for runs, prefix in ((s5, "section5_"), (s6, "section6_")):
                study_figures([r for r in runs if r.label in PAPER_CONTROLLERS], out, prefix)
            ablation6 = variants(scenarios / "section6" / "aftc_ism.yaml", ABLATION6)
            feasible = feasible_runs(scenarios / "section6")
            local = time.perf_counter() - started
            done = campaigns.result()
    finally:
        close(client, cluster)
    samples5, samples6 = done["study5"].samples, done["study6"].samples
    results = {
        "section5": s5, "section6": s6, "study5": done["study5"], "study6": done["study6"],
        "table2": spread_report.table_rows(s5, samples5, "table2"),
        "table4": spread_report.table_rows(s6, samples6, "table4"),
        "fault5": t5["fault"], "fault6": t6["fault"], "saturation6": t6["saturation"],
        "split5": torque_split(s5), "sweep5": spread_report.sweep(samples5, SWEEP5),
        "ablation6": ablation(ablation6),
        "fault_step5": spread_report.fault_step(samples5, done["files5"]),
        "ensembles": (spread_report.sensitivity_rows("5", done["study5"], done["files5"])
                      + spread_report.sensitivity_rows("6", done["study6"], done["files6"])),
        "ensemble_sentences": [spread_report.ensemble_sentence("Section 5", done["study5"], done["files5"]),
                               spread_report.ensemble_sentence("Section 6", done["study6"], done["files6"])],
        "map6": done["map6"], "map_sentences": map_sentences(done["map6"]) + map_summary(done["map6"]),
        "timing": {"runs with signals, here (s)": local, "campaigns on Dask (s)": done["wall"],
                   "campaign runs": sum(len(st.shift_rows) + len(st.member_rows)
                                        for st in (done["study5"], done["study6"], done["starts6"]))
                                    + len(done["map6"])},
    }
    results.update(starts_results(out, scenarios / "section6", s5, s6, feasible, done))
    results["rank2"] = ranking(_with_centres(s5, samples5), "table2")
    results["rank4"] = ranking(_with_centres(s6, samples6), "table4")
    tables = paper_tables.display(results)
    for stem, key in paper_tables.STEMS:
        write_table(tables[key], out, stem)
    for section, study in (("section5", done["study5"]), ("section6", done["study6"])):
        write_table(study.member_table(), out, f"ensemble_members_{section}")
    map_figure(done["map6"], out / "section6_map.png")
    return results


def feasible_runs(folder: Path) -> list:
    """The paper's three laws in Section 6 from the blended start Tb = FEASIBLE_TB, with signals."""
    tb = starts.FEASIBLE_TB
    return [run_scenario(folder / f"{law}.yaml", [f"{starts.REF}blend_from=[0.0, 0.0]", f"{starts.REF}blend_time={tb}"],
                         name=f"{law}: blend Tb={tb:g}") for law in ("aftc_ism", "anftsmc", "fibc")]


def starts_results(out: Path, folder: Path, s5, s6, feasible, done) -> dict:
    """The starts study's records (:mod:`cosim.aftc.starts`), written by :mod:`cosim.aftc.render`."""
    from cosim.engine.scenario import load

    printed = _by_label(s6, "AFTC-ISM")
    spec = load(folder / "aftc_ism.yaml").components
    drive = spec["drive"].parameters
    mechanism = starts.mechanism(printed, spec["controller"].parameters, spec["arm"].parameters)
    records = starts.start_records(done["study6"], done["starts6"])
    ranks = starts.rank_records(done["starts6"])
    units, verdicts = starts.unit_records(feasible, drive.get("ratio", [80.0, 50.0]))
    window = starts.window_records(s5)
    render.write_tables(out, records, ranks, units, verdicts, window)
    render.figures(out, printed, window)
    return {"starts_section": render.report_section(mechanism, records, ranks, verdicts, window)}


def _with_centres(runs, samples):
    """Copies of the runs whose indexes are the centres of their samples (ensemble medians)."""
    import copy

    result = []
    for run in runs:
        sample = samples[Path(run.file).stem]
        twin = copy.copy(run)
        twin.indexes = {k: sample.center(k) for k in run.indexes}
        result.append(twin)
    return result


def main(argv=None) -> int:
    """Entry point: ``python -m cosim.aftc.paper --out reports/paper``."""
    p = argparse.ArgumentParser(prog="python -m cosim.aftc.paper", description="Rerun both studies of the "
                                "AFTC-ISM paper and write the report.")
    p.add_argument("--out", type=folder_argument, default=Path("reports/paper"), help="output folder (default reports/paper)")
    p.add_argument("--scenarios", type=Path, default=Path("scenarios"),
                   help="folder holding section5/, section6/ and campaigns/ (default: scenarios)")
    p.add_argument("--members", type=int, default=MEMBERS,
                   help=f"members of each ensemble (default {MEMBERS})")
    p.add_argument("--map", type=Path, default=None, metavar="CAMPAIGN",
                   help="the Section 6 map's campaign (default: SCENARIOS/campaigns/section6_map.yaml)")
    args = p.parse_args(argv)
    start = time.perf_counter()
    try:
        perturbations(START5, args.members)
    except ValueError as err:
        print(f"error: --members: {err}", file=sys.stderr)
        return 2
    try:
        claim = claim_folder(args.out, kind="study")
    except ScenarioError as err:
        return exit_code(err)
    with claim:
        try:
            results = build_report(args.out, args.scenarios, args.members, args.map)
        except (ScenarioError, RunError) as err:
            return exit_code(err)
        wall = time.perf_counter() - start
        write_atomic(args.out / "README.md", readme(results, wall).encode())
    print(f"report in {args.out} ({wall:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
