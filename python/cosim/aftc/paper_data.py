"""The published values of the AFTC-ISM paper and this project's readings, from one data file.

``paper_data.yaml`` (next to this module) holds Tables 2 and 4, their rankings and the readings'
identifiers and titles; ``docs/equations.md`` holds each reading's text under the same heading.
Both the report and the documentation check read it through this module.

Examples
--------
>>> PUBLISHED["table4"]["AFTC-ISM"]["Ep"]
0.1599
>>> READINGS["R28"].title
'The reference blended in from where the arm starts'
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import yaml

DATA_FILE = Path(__file__).with_name("paper_data.yaml")
"""``paper_data.yaml`` beside this module: the published values and the readings.

:meta hide-value:
"""


@dataclass(frozen=True)
class Reading:
    """One reading of the paper: its identifier (``R1``...), title and the parameters setting it."""

    id: str
    title: str
    parameters: str = ""

    @property
    def heading(self) -> str:
        """The heading of its text in docs/equations.md."""
        return f"### {self.id}. {self.title}"


@dataclass(frozen=True)
class Assumption:
    """One statement of the report's readings and assumptions, with the readings it rests on."""

    readings: tuple
    text: str


def load(path: Path | None = None) -> tuple[dict, dict, dict, dict]:
    """(published values by table and law, rankings by table and index, readings by id,
    the report's assumptions by group), from ``path`` (default :data:`DATA_FILE`)."""
    document = yaml.safe_load((path or DATA_FILE).read_text())
    readings = {r["id"]: Reading(r["id"], r["title"], r.get("parameters", "")) for r in document["readings"]}
    rankings = {table: {index: tuple(order) for index, order in by_index.items()}
                for table, by_index in document["rankings"].items()}
    assumptions = {g["group"]: [Assumption(tuple(i["readings"]), i["text"]) for i in g["items"]]
                   for g in document["assumptions"]}
    return document["published"], rankings, readings, assumptions


PUBLISHED, RANKINGS, READINGS, ASSUMPTIONS = load()
PAPER_CONTROLLERS = tuple(PUBLISHED["table2"])
"""The paper's three laws, in the order of its tables."""
