"""Campaigns that keep their runs' time series (``keep_timeseries``): one Parquet dataset
partitioned by variant, read with pyarrow's own dataset reader, each run's series bit for bit
the one ``cosim.run`` gives with the run's sampled values; ``worst`` keeps the run of largest
error of each variant (found here from the table) and fewer than all; the report shows the
kept traces."""

from __future__ import annotations

import numpy as np
import pyarrow.dataset as ds
import pytest
import yaml
from distributed import Client

from conftest import ROOT, fmu_file

import cosim
from cosim.verify.report import main_report
from cosim.verify.store import CampaignTable
from cosim.verify.sweep import run_campaign

STOP = 2.0
SECTION5 = ROOT / "scenarios" / "section5"
pytestmark = pytest.mark.slow


def campaign_file(folder, keep):
    document = {
        "name": f"keep-{keep}", "seed": 3, "runs": 5, "keep_timeseries": keep,
        "variants": [{"name": "pd", "base": str(SECTION5 / "pd.yaml"), "set": {"time.stop": STOP}},
                     {"name": "aftc_ism", "base": str(SECTION5 / "aftc_ism.yaml"), "set": {"time.stop": STOP}}],
        "monte_carlo": {"components.arm.parameters.m1": {"relative": 0.2}},
        "requirements": [{"name": "e1", "kind": "bound", "signal": "controller.e[1]", "max": 1.0, "t_from": 1.0}],
    }
    path = folder / f"{keep}.yaml"
    path.write_text(yaml.safe_dump(document, sort_keys=False))
    return path


@pytest.fixture(scope="module")
def campaigns(tmp_path_factory, dask_cluster):
    for name in ("TwoLinkArm", "ActuatorFault"):
        fmu_file(name)
    base = tmp_path_factory.mktemp("keep")
    outs = {}
    with Client(dask_cluster) as client:
        for keep in ("all", "worst", "none"):
            outs[keep] = base / keep
            summary = run_campaign(campaign_file(base, keep), outs[keep], client=client, progress=False)
            assert summary.executed == 10 and summary.failed == 0
    return outs


def test_all_keeps_every_run_as_cosim_run_gives_it(campaigns):
    table = ds.dataset(campaigns["all"] / "timeseries", format="parquet", partitioning="hive").to_table()
    rows = CampaignTable(campaigns["all"] / "campaign.sqlite").rows()
    assert sorted(set(table.column("run_id").to_pylist())) == sorted(r["run_id"] for r in rows)
    assert set(table.column("variant").to_pylist()) == {"pd", "aftc_ism"}
    for row in rows[:2] + rows[-1:]:
        direct = cosim.run(SECTION5 / f"{row['variant']}.yaml", time__stop=STOP, **row["values"]).to_arrow()
        mine = table.filter(ds.field("run_id") == row["run_id"])
        assert mine.num_rows == direct.num_rows
        for name in direct.column_names:
            a, b = mine.column(name).to_numpy(), direct.column(name).to_numpy()
            assert np.array_equal(a.view(np.uint64), b.view(np.uint64)), (row["run_id"], name)


def kept(folder) -> set[str]:
    return {p.stem for p in (folder / "timeseries").glob("variant=*/*.parquet")}


def test_worst_keeps_the_largest_error_of_each_variant_and_fewer(campaigns):
    rows = CampaignTable(campaigns["worst"] / "campaign.sqlite").rows()
    files = kept(campaigns["worst"])
    for variant in ("pd", "aftc_ism"):
        group = [r for r in rows if r["variant"] == variant]
        largest = max(group, key=lambda r: r["requirements"][0]["value"])
        assert largest["run_id"].replace("/", "-") in files
    assert 2 <= len(files) < 10
    assert not (campaigns["none"] / "timeseries").exists()


def test_the_report_shows_the_kept_worst_traces(campaigns):
    folder = campaigns["worst"]
    assert main_report([str(folder)]) == 0
    text = (folder / "report.html").read_text()
    shown = {part.split('"')[0] for part in text.split('<div class="trace" data-run-id="')[1:]}
    assert shown and {s.replace("/", "-") for s in shown} <= kept(folder)
    assert "No time series kept" in (main_report([str(campaigns["none"])]) == 0
                                     and (campaigns["none"] / "report.html").read_text())
