"""The one data file of published values and readings against the documentation it titles.

Every reading of ``python/cosim/aftc/paper_data.yaml`` has its text under the same heading in
``docs/equations.md`` and every reading heading there is in the data file; the published
Tables 2 and 4 have the laws and indexes the paper prints.
"""

from __future__ import annotations

import re

from conftest import ROOT

from cosim.aftc.paper_data import PUBLISHED, RANKINGS, READINGS


def test_every_reading_heading_of_the_equations_page_is_in_the_data_file_and_back():
    text = (ROOT / "docs/equations.md").read_text()
    headings = re.findall(r"^### (R\d+)\. (.+)$", text, flags=re.M)
    assert headings, "docs/equations.md should title its readings '### Rn. title'"
    assert [h[0] for h in headings] == list(READINGS), "the same readings in the same order"
    for rid, title in headings:
        assert READINGS[rid].title == title, rid
    assert [f"R{i}" for i in range(1, len(READINGS) + 1)] == list(READINGS)


def test_published_tables_have_the_papers_laws_and_rankings():
    assert set(PUBLISHED["table2"]) == set(PUBLISHED["table4"]) == {"AFTC-ISM", "ANFTSMC", "FIBC"}
    assert set(PUBLISHED["table4"]["FIBC"]) == {"Ep", "Etau"}
    for table, by_index in RANKINGS.items():
        for index, order in by_index.items():
            values = [PUBLISHED[table][law][index] for law in order]
            assert values == sorted(values), (table, index)   # best first = smallest first


def test_the_reports_assumptions_name_readings_that_exist():
    from cosim.aftc.paper_data import ASSUMPTIONS

    named = {rid for items in ASSUMPTIONS.values() for a in items for rid in a.readings}
    assert named <= set(READINGS), named - set(READINGS)
    assert {"R25", "R26", "R27", "R28"} <= named
