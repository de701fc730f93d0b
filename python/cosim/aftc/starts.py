"""Section 6 as a real SCARA would be started: the windup, the saturation readings, the blend.

The study behind ``section6_starts.*``, ``section6_starts_ranking.*``, ``section6_units.*``,
``section6_windup.png`` and ``section5_window.*`` of ``make paper``. It computes typed records;
:mod:`cosim.aftc.render` writes them.

- :func:`mechanism`: why AFTC-ISM diverges as printed: the first sample's request against the
  drive limits, S's growth measured against beta Sig^g2(alpha F(e(0))) (the rate S leaves 0 at
  when the clamped torque cannot move the arm), and the deceleration that staying on mu' = 0
  needs (``alpha^2 r |e|^(2r-1)``) against what the drives give (tauMax_i / M_ii(0)).
- :func:`variants`: every law (the five scenarios of ``scenarios/section6/``) with the
  saturation readings R25-R27 (the ISM laws) and the blended start R28 with Tb in
  :data:`BLEND_TIMES`; they run as one Dask campaign (:func:`cosim.aftc.ensembles.run_study`),
  switching laws as ensembles.
- :func:`start_records`, :func:`rank_records`: the indexes per law and start next to Table 4,
  and which laws rank where under the blended start, judged against the spread.
- :func:`unit_records`: Table 4's magnitudes against our blended-start runs in other units
  (degrees, motor side, summed over the joints, the whole run).
- :func:`window_records`: Section 5's Ep and Ev over (t0, 20] for t0 from 0.5 to 3 s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from cosim.engine.signals import window_mask, windowed_rms

from .arm import ArmModel
from .runs import LABELS, LOST_TRACKING
from .controllers.ism import f_manifold
from .controllers.common import sig
from .ensembles import INDEXES, Variant, compare, ensemble_names, runs_text
from .indexes import TRANSIENT
from .paper_data import PUBLISHED, RANKINGS
from .spread_report import slug

LAWS = ("aftc_ism", "rftc_ism", "anftsmc", "fibc", "pd")
"""The Section 6 scenarios (file stems), the paper's laws first."""
ISM = ("aftc_ism", "rftc_ism")
LABEL = {"aftc_ism": "AFTC-ISM", "rftc_ism": "RFTC-ISM", "anftsmc": "ANFTSMC", "fibc": "FIBC",
         "pd": LABELS["ComputedTorquePd"]}
BLEND_TIMES = (1.0, 1.5, 2.0, 3.0)
"""Tb of the blended start R28, s."""
PHI = 1.0
"""The boundary layer R27 the study tries, rad/s (S reaches hundreds of 1/s as printed)."""
FEASIBLE_TB = 2.0
"""The blend whose runs the unit comparison uses."""
MEMBERS = 8
"""Ensemble size of this study (at most ``--members``): enough for a min-max range, half the
main studies' so that ``make paper`` keeps its time."""
WINDOW_STARTS = tuple(round(0.5 + 0.1 * k, 1) for k in range(26))
"""t0 of the Section 5 window study, s."""

CTRL, REF = "components.controller.parameters.", "components.reference.parameters."
FROM_E0 = "e(0) = (pi/4, -pi/4)"
BLENDED = "blended from q(0) = 0"


@dataclass(frozen=True)
class Start:
    """A way of starting Section 6: the reading it uses, Tb, the values it sets, the laws it fits."""

    id: str
    start: str
    reading: str
    tb: float | None = None
    set: dict = field(default_factory=dict)
    laws: tuple = LAWS


def starts() -> list[Start]:
    """As printed, each saturation reading, the adaptation off (an ablation), each blend."""
    result = [Start("as printed", FROM_E0, "as printed"),
              Start("R25", FROM_E0, "R25", set={CTRL + "antiwindup": True}, laws=ISM),
              Start("R26", FROM_E0, "R26", set={CTRL + "freeze_saturated": True}, laws=ISM),
              Start("R27", FROM_E0, f"R27 (phi = {PHI:g} rad/s)", set={CTRL + "phi": PHI}, laws=ISM),
              Start("R25-R27", FROM_E0, "R25 + R26 + R27",
                    set={CTRL + "antiwindup": True, CTRL + "freeze_saturated": True, CTRL + "phi": PHI}, laws=ISM),
              Start("no adaptation", FROM_E0, "vartheta0 = vartheta1 = 0 (ablation)",
                    set={CTRL + "vartheta0": 0.0, CTRL + "vartheta1": 0.0}, laws=("aftc_ism",))]
    result += [Start(f"blend Tb={tb:g}", BLENDED, "R28", tb, {REF + "blend_from": [0.0, 0.0], REF + "blend_time": tb})
               for tb in BLEND_TIMES]
    return result


def variant_name(law: str, start: Start) -> str:
    """The campaign variant of ``law`` started by ``start`` (as printed: the law's own name)."""
    return law if start.id == "as printed" else f"{law}__{slug(start.id)}"


def variants(files) -> list[Variant]:
    """The campaign's variants: every start but 'as printed' (Section 6's own study) for its laws."""
    by_law = {Path(f).stem: Path(f) for f in files}
    return [Variant(variant_name(law, s), by_law[law], dict(s.set))
            for s in starts() if s.id != "as printed" for law in s.laws if law in by_law]


def lost(sample) -> bool:
    """Both runs of the rounding test far off the reference: no ensemble changes that verdict."""
    values = [r.get("Ep") for r in (sample.nominal, sample.shifted)]
    return all(v is None or not math.isfinite(v) or v > LOST_TRACKING for v in values)


def choose_ensembles(variants, samples) -> set[str]:
    """:func:`~cosim.aftc.ensembles.ensemble_names`, without the variants that are lost anyway."""
    return {name for name in ensemble_names(variants, samples) if not lost(samples[name])}


# -- records ---------------------------------------------------------------------------------

@dataclass(frozen=True)
class StartRecord:
    """One law under one start: the indexes' centres and ranges, and Table 4's values."""

    law: str
    start: str
    tb: float | None
    reading: str
    indexes: dict
    ranges: dict
    tracks: bool
    runs: str
    table4: dict


@dataclass(frozen=True)
class RankRecord:
    """The laws under one blended start, best first for one index, judged against the spread."""

    tb: float
    index: str
    order: str
    paper: str
    aftc_ism: str


@dataclass(frozen=True)
class UnitRecord:
    """One law's Ep and Etau under one normalization, against Table 4."""

    normalization: str
    law: str
    ep: float
    etau: float
    ep_table4: float
    etau_table4: float


@dataclass(frozen=True)
class UnitVerdict:
    """Whether a normalization brings every law to Table 4's magnitudes, by one factor."""

    normalization: str
    ep_ratios: tuple
    etau_ratios: tuple
    within_2x: bool
    uniform: bool


@dataclass(frozen=True)
class Mechanism:
    """Why AFTC-ISM as printed diverges in Section 6 (per joint)."""

    request: tuple
    limit: tuple
    s_rate_measured: tuple
    s_rate_predicted: tuple
    mu_peak: float
    mu_window: float
    deceleration_needed: tuple
    acceleration_available: tuple


@dataclass(frozen=True)
class WindowRecord:
    """Section 5: one law's Ep and Ev over (t0, stop], with Table 2's values."""

    t0: float
    law: str
    ep: float
    ev: float
    ep_table2: float | None
    ev_table2: float | None


def sample_of(law: str, start: Start, study6, study):
    """The sample of ``law`` under ``start``: Section 6's own study for 'as printed'."""
    return study6.samples[law] if start.id == "as printed" else study.samples[variant_name(law, start)]


def start_records(study6, study) -> list[StartRecord]:
    """Every law under every start that fits it."""
    records = []
    for s in starts():
        for law in s.laws:
            sample = sample_of(law, s, study6, study)
            records.append(StartRecord(
                LABEL[law], s.start, s.tb, s.reading, {k: sample.center(k) for k in INDEXES},
                {k: (sample.low(k), sample.high(k)) for k in INDEXES}, sample.tracks, runs_text(sample),
                dict(PUBLISHED["table4"].get(LABEL[law], {}))))
    return records


def _order(samples: dict, index: str) -> str:
    """Labels best first; '<' where the step exceeds the larger spread, '~' where it does not."""
    ranked = sorted(samples, key=lambda label: samples[label].center(index))
    text = ranked[0]
    for a, b in zip(ranked, ranked[1:]):
        text += (" < " if compare(samples[a], samples[b], index)["effect"] else " ~ ") + b
    return text


def _aftc_verdict(samples: dict, index: str) -> str:
    """AFTC-ISM's place among the paper's three laws, against the spread."""
    paper = {k: v for k, v in samples.items() if k in PUBLISHED["table4"]}
    if "AFTC-ISM" not in paper:
        return "lost tracking"
    ranked = sorted(paper, key=lambda label: paper[label].center(index))
    if ranked[0] != "AFTC-ISM":
        beaten = [b for b in ranked[:ranked.index("AFTC-ISM")]
                  if compare(paper["AFTC-ISM"], paper[b], index)["effect"]]
        return "not first, beyond the spread" if beaten else "not first, within the spread"
    effect = compare(paper["AFTC-ISM"], paper[ranked[1]], index)["effect"] if len(ranked) > 1 else True
    return "first, beyond the spread" if effect else f"first, within the spread of {ranked[1]}"


def rank_records(study) -> list[RankRecord]:
    """Per blend and published index: our order of the laws that track, and the paper's."""
    records = []
    for s in (s for s in starts() if s.tb is not None):
        samples = {LABEL[law]: study.samples[variant_name(law, s)] for law in s.laws}
        tracking = {k: v for k, v in samples.items() if v.tracks}
        for index, paper in RANKINGS["table4"].items():
            lost_text = "".join(f"; {k} lost" for k in samples if k not in tracking)
            records.append(RankRecord(s.tb, index, (_order(tracking, index) if tracking else "-") + lost_text,
                                      " < ".join(paper), _aftc_verdict(tracking, index)))
    return records


# -- units -------------------------------------------------------------------------------------

def _rms_sum(t, x, lo):
    """Sum over the joints of each joint's RMS."""
    return sum(windowed_rms(t, x[:, j:j + 1], lo, None) for j in range(x.shape[1]))


NORMALIZATIONS = (
    ("as run: rad, N.m at the joint, norm, 3 s < t <= 20 s",
     lambda r, n: (windowed_rms(r.t, r.e, TRANSIENT, None), windowed_rms(r.t, r.tau, TRANSIENT, None))),
    ("degrees", lambda r, n: (math.degrees(windowed_rms(r.t, r.e, TRANSIENT, None)),
                              windowed_rms(r.t, r.tau, TRANSIENT, None))),
    ("motor side (e x N, tau / N)", lambda r, n: (windowed_rms(r.t, r.e * n, TRANSIENT, None),
                                                  windowed_rms(r.t, r.tau / n, TRANSIENT, None))),
    ("sum of the joints' RMS", lambda r, n: (_rms_sum(r.t, r.e, TRANSIENT), _rms_sum(r.t, r.tau, TRANSIENT))),
    ("whole run, 0 <= t <= 20 s", lambda r, n: (windowed_rms(r.t, r.e, None, None), windowed_rms(r.t, r.tau, None, None))),
)
"""Table 4's possible units: (name, (run, gear ratios) -> (Ep, Etau))."""


def unit_records(runs, ratio) -> tuple[list[UnitRecord], list[UnitVerdict]]:
    """Every normalization of the paper's three laws' runs, and its verdict against Table 4."""
    n = np.asarray(ratio, dtype=float)
    records, verdicts = [], []
    for name, measure in NORMALIZATIONS:
        rows = []
        for run in runs:
            ep, etau = measure(run, n)
            paper = PUBLISHED["table4"][run.label]
            rows.append(UnitRecord(name, run.label, ep, etau, paper["Ep"], paper["Etau"]))
        ep_r = tuple(r.ep_table4 / r.ep for r in rows)
        etau_r = tuple(r.etau_table4 / r.etau for r in rows)
        within = all(0.5 <= x <= 2.0 for x in ep_r + etau_r)
        uniform = max(ep_r) <= 1.5 * min(ep_r) and max(etau_r) <= 1.5 * min(etau_r)
        records += rows
        verdicts.append(UnitVerdict(name, ep_r, etau_r, within, uniform))
    return records, verdicts


# -- the mechanism -----------------------------------------------------------------------------

def mechanism(run, controller: dict, plant: dict, window: float = 0.5) -> Mechanism:
    """The windup's numbers from AFTC-ISM's Section 6 run as printed (see the module docstring).

    ``controller`` and ``plant`` are the scenario's parameters of the controller and the arm.
    """
    alpha, beta = (_pair(controller.get("alpha", 3.0)), _pair(controller.get("beta", 7.0)))
    kappa, r, g1 = controller.get("kappa", 0.1), controller.get("r", 0.5), controller.get("gamma1", 0.5)
    g2 = 2.0 * g1 / (g1 + 1.0)
    e0 = run.e[0]
    dt = float(run.t[1] - run.t[0])
    predicted = tuple(abs(beta[i] * sig(alpha[i] * f_manifold(float(e0[i]), kappa, r), g2)) for i in range(2))
    measured = tuple(abs(float(run.S[1, i] - run.S[0, i])) / dt for i in range(2))
    early = window_mask(run.t, None, window)
    mu = run.extra.get("mu")
    arm = ArmModel(**{k: plant[k] for k in ("m1", "m2", "l1", "l2", "J1", "J2", "g") if k in plant})
    M = arm.M((0.0, 0.0))
    return Mechanism(
        request=tuple(float(x) for x in run.tau[0]), limit=tuple(run.tau_max),
        s_rate_measured=measured, s_rate_predicted=predicted,
        mu_peak=float(np.max(np.abs(mu[early]))) if mu is not None else math.nan, mu_window=window,
        deceleration_needed=tuple(alpha[i] ** 2 * r * abs(float(e0[i])) ** (2.0 * r - 1.0) for i in range(2)),
        acceleration_available=tuple(run.tau_max[i] / M[i][i] for i in range(2)))


def _pair(value) -> tuple[float, float]:
    return tuple(float(v) for v in value) if isinstance(value, (list, tuple)) else (float(value),) * 2


# -- Section 5 window ---------------------------------------------------------------------------

def window_records(runs, starts_=WINDOW_STARTS) -> list[WindowRecord]:
    """Ep and Ev over (t0, stop] for each t0 and each law of Section 5."""
    records = []
    for run in runs:
        paper = PUBLISHED["table2"].get(run.label, {})
        for t0 in starts_:
            records.append(WindowRecord(t0, run.label, windowed_rms(run.t, run.e, t0, None),
                                        windowed_rms(run.t, run.de, t0, None), paper.get("Ep"), paper.get("Ev")))
    return records


def crossing(records, law: str, key: str = "ep") -> float | None:
    """The first t0 at which ``law``'s index over (t0, stop] falls to Table 2's value (linear
    between the t0 of the study), or None."""
    rows = [r for r in records if r.law == law]
    paper = getattr(rows[0], f"{key}_table2") if rows else None
    if paper is None:
        return None
    for a, b in zip(rows, rows[1:]):
        ya, yb = getattr(a, key), getattr(b, key)
        if ya >= paper >= yb:
            return a.t0 + (b.t0 - a.t0) * (ya - paper) / (ya - yb) if ya != yb else a.t0
    return None
