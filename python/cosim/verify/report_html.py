"""``report.html``: a campaign's report as one self-contained file.

Everything is inline, nothing is fetched: the style, the script, the box plots (PNG as data
URIs) and the worst runs' traces (SVG), when the campaign kept them (``keep_timeseries``).
The file shows the pass rate per requirement and variant against the goal, the box plots,
the traces, and a table of every run that sorts on a click on a column's header (empty cells
last) and filters
on a text (any cell) and on a variant. The runs travel as JSON inside the file; its script
builds the table from them.
"""

from __future__ import annotations

import base64
import html
import json
import math
from pathlib import Path

from cosim.engine.output import write_atomic

from .timeseries import read_run_series, run_file

STYLE = """
body { font: 14px/1.4 system-ui, sans-serif; margin: 1.5em auto; max-width: 78em; color: #222; }
h1 { font-size: 1.5em; } h2 { font-size: 1.2em; margin-top: 1.6em; }
table { border-collapse: collapse; margin: .5em 0; }
th, td { border: 1px solid #ccc; padding: .2em .5em; text-align: right; }
th:first-child, td:first-child { text-align: left; }
th { background: #f2f2f2; } #runs th { cursor: pointer; user-select: none; }
#runs th.asc::after { content: " \\25B2"; } #runs th.desc::after { content: " \\25BC"; }
td.pass { background: #e3f4e3; } td.fail, td.below { background: #fbe3e3; }
td.error, td.failed { background: #fff2cc; }
.figures img { max-width: 48%; margin: .3em; border: 1px solid #eee; }
.trace svg { max-width: 100%; height: auto; }
.controls { margin: .5em 0; } .controls input { width: 20em; }
"""

SCRIPT = """
(function () {
  const runs = JSON.parse(document.getElementById("runs-data").textContent);
  const columns = JSON.parse(document.getElementById("runs-columns").textContent);
  const body = document.querySelector("#runs tbody");
  const text = document.getElementById("filter");
  const variant = document.getElementById("variant-filter");
  const shown = document.getElementById("shown");
  let sortKey = null, sortSign = 1;
  function cell(run, key) { return run[key] === undefined || run[key] === null ? "" : run[key]; }
  function compare(a, b) {
    const x = cell(a, sortKey), y = cell(b, sortKey);
    if (x === "" || y === "") return (x === "") - (y === "");  // empty cells last
    if (typeof x === "number" && typeof y === "number") return sortSign * (x - y);
    return sortSign * String(x).localeCompare(String(y), undefined, {numeric: true});
  }
  function render() {
    const needle = text.value.trim().toLowerCase();
    let list = runs.filter(run => (!variant.value || run.variant === variant.value) &&
      (!needle || columns.some(c => String(cell(run, c.key)).toLowerCase().includes(needle))));
    if (sortKey !== null) list = list.slice().sort(compare);
    body.replaceChildren(...list.map(run => {
      const tr = document.createElement("tr");
      tr.dataset.runId = run.run_id;
      for (const c of columns) {
        const td = document.createElement("td");
        const value = cell(run, c.key);
        td.textContent = typeof value === "number" ? value.toPrecision(6).replace(/\\.?0+$/, "") : value;
        if (c.verdict) td.className = String(cell(run, c.verdict));
        tr.appendChild(td);
      }
      return tr;
    }));
    shown.textContent = list.length + " of " + runs.length + " runs";
  }
  document.querySelectorAll("#runs th").forEach(th => th.addEventListener("click", () => {
    sortSign = sortKey === th.dataset.key ? -sortSign : 1;
    sortKey = th.dataset.key;
    document.querySelectorAll("#runs th").forEach(h => h.classList.remove("asc", "desc"));
    th.classList.add(sortSign > 0 ? "asc" : "desc");
    render();
  }));
  text.addEventListener("input", render);
  variant.addEventListener("change", render);
  render();
})();
"""


def _number(value):
    """A finite float, else None (JSON has no NaN)."""
    return value if isinstance(value, (int, float)) and math.isfinite(value) else None


def table_runs(rows: list[dict], names: list[str]) -> tuple[list[dict], list[dict]]:
    """The runs as flat records for the script, and its columns (key, title, verdict key)."""
    metrics = sorted({k for r in rows for k in r["metrics"]})
    values = sorted({k for r in rows for k in r["values"]})
    columns = [{"key": k, "title": k} for k in ("run_id", "variant", "status", "passed")]
    columns += [{"key": f"req:{n}", "title": n, "verdict": f"verdict:{n}"} for n in names]
    columns += [{"key": f"metric:{m}", "title": m} for m in metrics]
    columns += [{"key": f"value:{v}", "title": v} for v in values]
    columns += [{"key": "reason", "title": "reason"}]
    records = []
    for r in rows:
        record = {"run_id": r["run_id"], "variant": r["variant"], "status": r["status"],
                  "passed": "yes" if r["passed"] else "no", "reason": r["reason"]}
        for e in r["requirements"]:
            record[f"req:{e['name']}"] = _number(e["value"])
            record[f"verdict:{e['name']}"] = e["verdict"]
        record.update({f"metric:{k}": _number(v) for k, v in r["metrics"].items()})
        record.update({f"value:{k}": v if isinstance(v, (str, int, float)) else json.dumps(v)
                       for k, v in r["values"].items()})
        records.append(record)
    return records, columns


def _script_json(element_id: str, value) -> str:
    """A JSON data block that no ``</script>`` inside the data can close."""
    text = json.dumps(value, allow_nan=False).replace("</", "<\\/")
    return f'<script type="application/json" id="{element_id}">{text}</script>'


def rates_table(rates: dict, names: list[str], goal: float) -> str:
    """The pass rates: one row per requirement and ``all``, one column per variant."""
    variants = list(rates)
    head = "".join(f"<th>{html.escape(v)}</th>" for v in variants)
    lines = [f'<table id="pass-rates"><thead><tr><th>requirement</th>{head}</tr></thead><tbody>']
    for name in names + ["all"]:
        cells = "".join(
            f'<td class="{"pass" if rates[v][name] >= goal else "below"}" data-variant="{html.escape(v)}" '
            f'data-requirement="{html.escape(name)}" data-rate="{rates[v][name]!r}">{rates[v][name]:.1%}</td>'
            for v in variants)
        title = "all requirements" if name == "all" else html.escape(name)
        lines.append(f"<tr><td>{title}</td>{cells}</tr>")
    return "\n".join(lines + ["</tbody></table>"])


def figures_html(folder: Path, figures: list[str]) -> str:
    """The box plots, each PNG inline as a data URI."""
    images = []
    for name in figures:
        data = base64.b64encode((folder / name).read_bytes()).decode()
        images.append(f'<img alt="{html.escape(name)}" src="data:image/png;base64,{data}">')
    return f'<div class="figures">{"".join(images)}</div>'


def traces_html(folder: Path, worst: list[dict]) -> str:
    """The kept time series of the worst runs, one inline SVG figure per run."""
    import tempfile

    from cosim.engine.plotting import plot_runs

    parts = []
    for row in worst:
        if not run_file(folder, row["variant"], row["run_id"]).is_file():
            continue
        results = read_run_series(folder, row["variant"], row["run_id"])
        with tempfile.TemporaryDirectory() as scratch:
            svg = plot_runs([results], Path(scratch) / "trace.svg").read_text()
        svg = svg[svg.index("<svg"):]
        parts.append(f'<div class="trace" data-run-id="{html.escape(row["run_id"])}">'
                     f"<h3>{html.escape(row['run_id'])} ({html.escape(row['variant'])})</h3>{svg}</div>")
    return "\n".join(parts) or "<p>No time series kept (campaign's <code>keep_timeseries</code>).</p>"


def write_html(path: Path, title: str, intro: str, rates: dict, names: list[str], goal: float,
               rows: list[dict], figures: list[str], worst: list[dict]) -> Path:
    """Write ``report.html`` (see the module docstring) and return its path."""
    folder = path.parent
    records, columns = table_runs(rows, names)
    variants = "".join(f"<option>{html.escape(v)}</option>" for v in rates)
    head = "".join(f'<th data-key="{html.escape(c["key"])}">{html.escape(c["title"])}</th>' for c in columns)
    document = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>{html.escape(title)}</title>
<style>{STYLE}</style></head><body>
<h1>{html.escape(title)}</h1>
<p>{html.escape(intro)}</p>
<h2>Pass rate per requirement and variant</h2>
{rates_table(rates, names, goal)}
<h2>Box plots per variant</h2>
{figures_html(folder, figures)}
<h2>Worst runs' traces</h2>
{traces_html(folder, worst)}
<h2>Runs</h2>
<div class="controls"><input id="filter" type="search" placeholder="filter: any text of a row">
<select id="variant-filter"><option value="">every variant</option>{variants}</select>
<span id="shown"></span></div>
<table id="runs"><thead><tr>{head}</tr></thead><tbody></tbody></table>
{_script_json("runs-data", records)}
{_script_json("runs-columns", columns)}
<script>{SCRIPT}</script>
</body></html>
"""
    write_atomic(path, document.encode())
    return path
