"""``cosim report DIR``: a campaign's report.

It reads a campaign's table (``DIR/campaign.sqlite``) and writes into DIR: ``report.md`` (pass
rate per requirement and controller variant against the campaign's ``pass_rate_goal``, run
failures, the worst runs with the sampled values that produced them), ``metric_<name>.png``
and ``requirement_<name>.png`` (box plots per variant), ``runs.csv`` (one line per run),
``summary.json``, ``junit.xml`` (one test case per variant and requirement: it fails when
the pass rate is below the goal) and ``report.html`` (all of it in one self-contained file,
with the worst runs' traces when the campaign kept them: :mod:`cosim.verify.report_html`).
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import math
from pathlib import Path

from cosim.engine import plugins
from cosim.engine.errors import ScenarioError, exit_code
from cosim.engine.outfolder import claim_folder, folder_argument
from cosim.engine.output import write_atomic, write_figure
from cosim.engine.tables import markdown_table

from .campaign import CampaignError
from .check import figure
from .junit import junit_xml
from .report_html import write_html
from .requirements import run_passed
from .store import CampaignTable

WORST_PER_REQUIREMENT = 3
"""How many worst runs the campaign report lists per variant and requirement."""


def table_path(folder: Path) -> Path:
    """``folder``'s campaign table, or CampaignError when there is none."""
    path = folder / "campaign.sqlite"
    if folder.exists() and not folder.is_dir():
        raise CampaignError("", "not a folder (give the campaign's --out folder)", str(folder))
    if not path.is_file():
        raise CampaignError("", f"no campaign table here (expected {path}; run cosim sweep first)", str(folder))
    return path


def load_table(folder: Path) -> tuple[list[dict], dict]:
    """The campaign rows and the campaign definition stored in ``folder`` (with ``fmus``, the
    FMU digests, and ``planned``, the number of runs the sweep planned, None when unknown)."""
    path = table_path(folder)
    store = CampaignTable(path)
    try:
        text = store.meta("campaign") or "{}"
        try:
            campaign = json.loads(text)
        except ValueError:
            campaign = None
        if not isinstance(campaign, dict):
            raise CampaignError("", "cannot read the campaign table: its stored campaign is not "
                                    "a campaign definition", str(path))
        try:
            campaign["fmus"] = json.loads(store.meta("fmus") or "{}")
        except ValueError:
            raise CampaignError("", "cannot read the campaign table: its stored FMU digests are "
                                    "not JSON", str(path)) from None
        planned = store.meta("planned")
        campaign["planned"] = int(planned) if planned and planned.isdecimal() else None
        return store.rows(), campaign
    finally:
        store.close()


def by_variant(rows: list[dict]) -> dict[str, list[dict]]:
    """Rows grouped by variant, in first-seen order."""
    groups: dict[str, list[dict]] = {}
    for row in rows:
        groups.setdefault(row["variant"], []).append(row)
    return groups


def requirement_names(rows: list[dict]) -> list[str]:
    """Every requirement name in the table, in first-seen order."""
    names: list[str] = []
    for row in rows:
        for r in row["requirements"]:
            if r["name"] not in names:
                names.append(r["name"])
    return names


def pass_rates(rows: list[dict]) -> dict[str, dict[str, float]]:
    """Per variant: the pass rate of each requirement, and ``all`` (every requirement and the run).

    A failed run passes none of its requirements: it counts in the denominator of each.
    """
    names = requirement_names(rows)
    rates = {}
    for variant, group in by_variant(rows).items():
        n = len(group)
        rate = {}
        for name in names:
            passes = sum(1 for row in group if row["status"] == "ok" and
                         any(r["name"] == name and r["verdict"] == "pass" for r in row["requirements"]))
            rate[name] = passes / n
        rate["all"] = sum(run_passed(row) for row in group) / n
        rates[variant] = rate
    return rates


def worst_runs(rows: list[dict], name: str, count: int = WORST_PER_REQUIREMENT) -> list[tuple[dict, dict | None]]:
    """The ``count`` runs of smallest margin on requirement ``name`` (failed runs and NaN first)."""
    def key(item):
        row, evaluation = item
        if row["status"] != "ok" or evaluation is None:
            return (0, 0.0)
        margin = evaluation["margin"]
        return (1, -math.inf) if margin is None or math.isnan(margin) else (2, margin)

    items = [(row, next((r for r in row["requirements"] if r["name"] == name), None)) for row in rows]
    return sorted(items, key=key)[:count]


def _values_text(values: dict) -> str:
    """Sampled values as ``--set`` assignments."""
    return " ".join(f"{path}={v!r}" for path, v in values.items())


def box_plot(path: Path, title: str, unit_label: str, groups: dict[str, list[float]], limit=None) -> None:
    """A PNG box plot of one quantity per variant (finite values only)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = list(groups)
    data = [[v for v in groups[n] if v is not None and math.isfinite(v)] for n in names]
    fig, ax = plt.subplots(figsize=(1.6 + 1.3 * len(names), 3.6))
    ax.boxplot([d if d else [math.nan] for d in data], showfliers=True)
    ax.set_xticks(range(1, len(names) + 1), names)
    if limit is not None:
        ax.axhline(limit, color="tab:red", linestyle="--", linewidth=1, label="limit")
        ax.legend(loc="best")
    positive = [v for d in data for v in d if v > 0]
    if positive and len(positive) == sum(len(d) for d in data) and max(positive) / min(positive) > 100:
        ax.set_yscale("log")
    ax.set_title(title)
    ax.set_ylabel(unit_label)
    ax.grid(True, axis="y", alpha=0.3)
    fig.tight_layout()
    write_figure(fig, path)
    plt.close(fig)


def _write_csv(path: Path, rows: list[dict]) -> None:
    """One line per run: ids, status, sampled values, metrics, each requirement's value and verdict."""
    value_keys = sorted({k for r in rows for k in r["values"]})
    metric_keys = sorted({k for r in rows for k in r["metrics"]})
    names = requirement_names(rows)
    header = (["run_id", "variant", "index", "seed", "status", "passed", "reason"] + value_keys
              + metric_keys + [f"{n}.value" for n in names] + [f"{n}.verdict" for n in names])
    handle = io.StringIO()
    writer = csv.writer(handle)
    writer.writerow(header)
    for r in rows:
        evaluations = {e["name"]: e for e in r["requirements"]}
        writer.writerow([r["run_id"], r["variant"], r["index"], r["seed"], r["status"], int(r["passed"]),
                         r["reason"]] + [r["values"].get(k, "") for k in value_keys]
                        + [r["metrics"].get(k, "") for k in metric_keys]
                        + [evaluations.get(n, {}).get("value", "") for n in names]
                        + [evaluations.get(n, {}).get("verdict", "") for n in names])
    write_atomic(path, handle.getvalue().encode())


def write_campaign_report(folder: Path) -> Path:
    """Write the campaign report files into ``folder``, holding its lock (a sweep still
    running into it is waited for by refusing); returns the Markdown file. Each file is written
    whole or not at all.

    Raises
    ------
    CampaignError
        No readable table in ``folder``, no runs in it, the folder in use or of another kind,
        or a file that cannot be written.
    """
    folder = Path(folder)
    table_path(folder)
    try:
        claim = claim_folder(folder, kind="campaign")
    except ScenarioError as err:
        raise CampaignError("", err.message, "command line") from None
    with claim:
        rows, campaign = load_table(folder)
        if not rows:
            raise CampaignError("", "the campaign table has no runs yet", str(folder))
        try:
            return _write_report_files(folder, rows, campaign)
        except OSError as err:
            raise CampaignError("", f"cannot write {err.filename or 'the report'}: {err.strerror or err}",
                                str(folder)) from None


def _write_report_files(folder: Path, rows: list[dict], campaign: dict) -> Path:
    """report.md, runs.csv, summary.json, junit.xml and the figures of a campaign's rows."""
    goal = float(campaign.get("pass_rate_goal", 1.0))
    groups = by_variant(rows)
    names = requirement_names(rows)
    rates = pass_rates(rows)
    limits = {}
    for row in rows:
        for e in row["requirements"]:
            limits.setdefault(e["name"], e["limit"])
    lines = [f"# Campaign report: {campaign.get('name', folder.name)}", ""]
    if campaign.get("description"):
        lines += [campaign["description"].strip(), ""]
    lines += _unfinished(rows, campaign.get("planned"))
    overview = (f"{len(rows)} runs over {len(groups)} variant(s); seed {campaign.get('seed')}; "
                f"sign-off goal: pass rate >= {goal:.0%} on every requirement.")
    lines += [overview, "", "## Pass rate per requirement", ""]
    header = ["requirement"] + list(groups)
    table = [[n] + [_rate_cell(rates[v][n], goal, _errors(groups[v], n)) for v in groups] for n in names]
    table.append(["all requirements"] + [f"{rates[v]['all']:.1%}" for v in groups])
    table.append(["runs failed"] + [str(sum(r["status"] != "ok" for r in groups[v])) for v in groups])
    lines += [markdown_table(header, table), ""]
    signed = [v for v in groups if all(rates[v][n] >= goal for n in names)]
    lines += [f"Variants meeting the goal on every requirement: {', '.join(signed) or 'none'}.", ""]
    lines += _worst_case_section(groups)
    lines += _metric_section(folder, rows, groups)
    lines += _requirement_plots(folder, groups, names, limits)
    lines += _worst_section(groups, names)
    lines += _warnings_section(groups)
    lines += _fmu_section(campaign.get("fmus") or {})
    failures = [r for r in rows if r["status"] != "ok"]
    if failures:
        lines += ["## Failed runs", "", markdown_table(
            ["run", "reason", "values"], [[r["run_id"], r["reason"], _values_text(r["values"])] for r in failures[:50]]), ""]
    report = folder / "report.md"
    write_atomic(report, "\n".join(lines).encode())
    _write_csv(folder / "runs.csv", rows)
    planned = campaign.get("planned")
    write_atomic(folder / "summary.json", (json.dumps({
        "runs": len(rows), "runs_planned": planned, "unfinished": bool(planned and len(rows) < planned),
        "pass_rate_goal": goal, "pass_rates": rates, "fmus": campaign.get("fmus") or {}}, indent=2) + "\n").encode())
    suites = [(f"campaign.{v}", [(n, "pass" if rates[v][n] >= goal else "fail",
                                  f"pass rate {rates[v][n]:.1%} below the goal {goal:.0%}") for n in names])
              for v in groups]
    write_atomic(folder / "junit.xml", junit_xml(suites))
    figures = [f"metric_{m}.png" for m in sorted({k for r in rows for k in r["metrics"]})]
    write_html(folder / "report.html", lines[0][2:], overview, rates, names, goal, rows,
               figures + [f"requirement_{n}.png" for n in names], worst_named(groups, names))
    return report


def worst_named(groups: dict, names: list[str]) -> list[dict]:
    """The runs the report names as worst: each variant's worst case, then the worst runs of
    each requirement, once each."""
    named: dict[str, dict] = {}
    for group in groups.values():
        named.setdefault(worst_case(group)[0]["run_id"], worst_case(group)[0])
        for name in names:
            for row, _ in worst_runs(group, name):
                named.setdefault(row["run_id"], row)
    return list(named.values())


def _unfinished(rows: list[dict], planned) -> list[str]:
    """The mark of a campaign with runs not yet stored (none when complete or unknown)."""
    if not planned or len(rows) >= planned:
        return []
    return [f"**Unfinished campaign: {len(rows)} of {planned} runs stored.** `cosim sweep ... --resume` "
            "into this folder runs the rest; the rates below are of the stored runs only.", ""]


def _fmu_section(fmus: dict) -> list[str]:
    """The FMUs the runs used: variant, file, sha256 (as stored by cosim sweep)."""
    cells = [[variant, name, sha] for variant, files in fmus.items() for name, sha in sorted(files.items())]
    if not cells:
        return []
    return ["## FMUs", "", markdown_table(["variant", "FMU", "sha256"], cells), ""]


def _errors(group: list[dict], name: str) -> int:
    """How many runs of a group could not evaluate requirement ``name`` (verdict error)."""
    return sum(1 for row in group for e in row["requirements"] if e["name"] == name and e["verdict"] == "error")


def _rate_cell(rate: float, goal: float, errors: int) -> str:
    """A pass-rate cell: the rate, whether it is below the goal, and the runs not evaluable."""
    cell = f"{rate:.1%}" + ("" if rate >= goal else " (below goal)")
    return cell + (f", {errors} not evaluable" if errors else "")


def _figures_title() -> str:
    """What the installed sections call their figures (their ``title``), else ``Metrics``."""
    titles = [getattr(section, "title", "") for section in plugins.sections().values()]
    return ", ".join(title for title in titles if title) or "Metrics"


def _metric_section(folder: Path, rows, groups) -> list[str]:
    """Box plots and median/max table of each metric per variant."""
    metrics = sorted({k for r in rows for k in r["metrics"]})
    if not metrics:
        return []
    lines = [f"## {_figures_title()} per variant", ""]
    table = []
    for metric in metrics:
        values = {v: [r["metrics"].get(metric) for r in g if r["status"] == "ok"] for v, g in groups.items()}
        box_plot(folder / f"metric_{metric}.png", f"{metric} per variant", metric, values)
        for v, vals in values.items():
            finite = sorted(x for x in vals if x is not None and math.isfinite(x))
            if finite:
                table.append([metric, v, figure(finite[len(finite) // 2]), figure(finite[-1]), str(len(finite))])
        lines.append(f"![{metric}](metric_{metric}.png)")
    lines += ["", markdown_table(["metric", "variant", "median", "max", "runs"], table), ""]
    return lines


def _requirement_plots(folder: Path, groups, names, limits) -> list[str]:
    """A box plot of each requirement's measured value per variant, with its limit."""
    lines = ["## Measured values per requirement", ""]
    for name in names:
        values = {v: [e["value"] for r in g for e in r["requirements"] if e["name"] == name] for v, g in groups.items()}
        box_plot(folder / f"requirement_{name}.png", name, "measured value", values, limits.get(name))
        lines.append(f"![{name}](requirement_{name}.png)")
    return lines + [""]


def relative_margin(evaluation: dict) -> float:
    """Margin as a fraction of the limit (comparable across requirements); -inf when unknown."""
    margin, limit = evaluation["margin"], evaluation["limit"]
    if margin is None or math.isnan(margin):
        return -math.inf
    return margin / abs(limit) if limit else margin


def worst_case(group: list[dict]) -> tuple[dict, dict | None]:
    """The worst run of a variant and the requirement it is furthest outside (or least inside).

    A failed run comes first; then the run failing the most requirements, and among those the
    one with the smallest finite margin relative to its limit (an infinite settling time ties).
    """
    failed = [row for row in group if row["status"] != "ok"]
    if failed:
        return failed[0], None

    def finite_worst(row):
        finite = [e for e in row["requirements"] if math.isfinite(relative_margin(e))]
        return min(finite, key=relative_margin) if finite else row["requirements"][0]

    def key(row):
        failing = sum(e["verdict"] != "pass" for e in row["requirements"])
        return (-failing, relative_margin(finite_worst(row)))

    row = min(group, key=key)
    return row, finite_worst(row)


def _worst_case_section(groups) -> list[str]:
    """One line per variant: its worst case, the requirement and the sampled values."""
    table = []
    for v, group in groups.items():
        row, e = worst_case(group)
        if e is None:
            table.append([v, row["run_id"], "run failed", "", "", "", row["reason"], _values_text(row["values"])])
        else:
            failing = [x["name"] for x in row["requirements"] if x["verdict"] != "pass"]
            table.append([v, row["run_id"], ", ".join(failing) or "none", e["name"], figure(e["value"]), figure(e["limit"]),
                          f"{relative_margin(e):+.1%}", _values_text(row["values"])])
    return ["## Worst case per variant", "", markdown_table(
        ["variant", "run", "failing", "requirement", "value", "limit", "margin / limit", "values"], table), ""]


def _worst_section(groups, names) -> list[str]:
    """The worst runs per variant and requirement, with the values that produced them."""
    lines = ["## Worst runs", ""]
    table = []
    for v, group in groups.items():
        for name in names:
            for row, e in worst_runs(group, name):
                if row["status"] != "ok" or e is None:
                    table.append([v, name, row["run_id"], "", "", "run failed", _values_text(row["values"])])
                else:
                    table.append([v, name, row["run_id"], figure(e["value"]), figure(e["margin"]),
                                  e["verdict"], _values_text(row["values"])])
    return lines + [markdown_table(["variant", "requirement", "run", "value", "margin", "verdict",
                                    "values (cosim run ... --set)"], table), ""]


def _warnings_section(groups) -> list[str]:
    """The warnings the runs raised (e.g. a gain condition not met), with how many runs each."""
    table = []
    for v, group in groups.items():
        counts: dict[str, int] = {}
        for row in group:
            for message in row.get("warnings", []):
                counts[message] = counts.get(message, 0) + 1
        table += [[v, message, str(n)] for message, n in sorted(counts.items())]
    if not table:
        return []
    return ["## Warnings raised by the runs", "", markdown_table(["variant", "warning", "runs"], table), ""]


def report_parser() -> argparse.ArgumentParser:
    """Arguments of ``cosim report``."""
    p = argparse.ArgumentParser(prog="cosim report", description="Write a campaign's report.")
    p.add_argument("folder", type=folder_argument, metavar="DIR", help="the campaign's --out folder")
    return p


def main_report(argv=None) -> int:
    """``cosim report``: 0 when written, 2 on bad input."""
    args = report_parser().parse_args(argv)
    try:
        report = write_campaign_report(args.folder)
    except ScenarioError as err:
        return exit_code(err)
    print(f"report written: {report}")
    return 0
