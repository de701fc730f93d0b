"""The DOP853 tableau the FMUs compile (fmus/common/dop853_tableau.h).

The committed header must be what tools/dop853_tableau.py writes from scipy's coefficients,
and the numbers as printed in it must form an 8(5,3) method: stepped in numpy with fixed
steps on y' = y cos t, whose solution exp(sin t) is known, the eighth-order solution's global
error falls as h^8; on y' = y, one step's fifth- and third-order error estimates fall as h^6
and h^4. The C integrator
around the tableau (dop853.c) is checked through the arm FMU against scipy in
tests/test_fmu_arm.py.
"""

from __future__ import annotations

import re
import subprocess
import sys

import numpy as np

from conftest import ROOT

HEADER = ROOT / "fmus" / "common" / "dop853_tableau.h"
TOOL = ROOT / "tools" / "dop853_tableau.py"


def array(text: str, name: str) -> np.ndarray:
    """The numbers of the initializer of ``DOP853_<name>`` in the header's text, as written."""
    match = re.search(rf"DOP853_{name}\[[^=]*=\s*(\{{.*?\}});", text, re.S)
    assert match, f"DOP853_{name} is not in {HEADER}"
    rows = re.findall(r"\{([^{}]*)\}", match.group(1))
    values = [[float(v) for v in row.split(",")] for row in rows]
    if len(values) == 1:
        return np.array(values[0])
    table = np.zeros((len(values), len(values)))
    for s, row in enumerate(values):
        table[s, :len(row)] = row
    return table


def tableau() -> dict[str, np.ndarray]:
    """C, A, B, E5 and E3 of the committed header."""
    text = HEADER.read_text(encoding="utf-8")
    return {name: array(text, name) for name in ("C", "A", "B", "E5", "E3")}


def step(tab: dict, f, t: float, y: float, h: float) -> tuple[float, float, float]:
    """One step of the tableau on y' = f(t, y): (eighth-order y(t + h), h E5.k, h E3.k)."""
    A, C = tab["A"], tab["C"]
    k = np.zeros(len(C))
    for s in range(len(C)):
        k[s] = f(t + C[s] * h, y + h * (A[s, :s] @ k[:s]))
    return y + h * (tab["B"] @ k), h * (tab["E5"] @ k), h * (tab["E3"] @ k)


def observed_order(errors: list[float]) -> np.ndarray:
    """log2 of the ratios of errors at halved step sizes."""
    return np.log2(np.array(errors[:-1]) / np.array(errors[1:]))


def test_committed_header_is_what_the_generator_writes(tmp_path):
    """tools/dop853_tableau.py, run as a process, writes the committed header byte for byte."""
    written = tmp_path / "dop853_tableau.h"
    subprocess.run([sys.executable, str(TOOL), str(written)], check=True, cwd=tmp_path)
    assert written.read_bytes() == HEADER.read_bytes(), \
        "fmus/common/dop853_tableau.h is stale: run python tools/dop853_tableau.py"


def test_generator_refuses_a_missing_folder(tmp_path):
    """A header path in no folder: exit code 2, a one-line message, nothing written."""
    missing = tmp_path / "nowhere" / "dop853_tableau.h"
    run = subprocess.run([sys.executable, str(TOOL), str(missing)], capture_output=True, text=True)
    assert run.returncode == 2
    assert str(missing.parent) in run.stderr and len(run.stderr.splitlines()) == 1
    assert not missing.parent.exists()


def test_printed_tableau_is_consistent():
    """Row sums of A are the nodes, the weights sum to 1, E5 and E3 weigh constants as 0."""
    tab = tableau()
    assert tab["A"].shape == (12, 12) and np.all(np.triu(tab["A"]) == 0)
    assert np.allclose(tab["A"].sum(axis=1), tab["C"], rtol=0, atol=1e-14)
    assert abs(tab["B"].sum() - 1.0) < 1e-14
    assert abs(tab["E5"].sum()) < 1e-14 and abs(tab["E3"].sum()) < 1e-14


def test_eighth_order_solution_and_its_fifth_and_third_order_estimates():
    """Global error of fixed steps over [0, 4] ~ h^8; one step's two estimates ~ h^6 and h^4."""
    tab = tableau()
    global_errors = []
    for n in (4, 8, 16, 32):
        h, y = 4.0 / n, 1.0
        for i in range(n):
            y = step(tab, lambda t, y: y * np.cos(t), i * h, y, h)[0]
        global_errors.append(abs(y - np.exp(np.sin(4.0))))
    local = [step(tab, lambda t, y: y, 0.0, 1.0, h) for h in (0.8, 0.4, 0.2, 0.1)]
    order = observed_order(global_errors)
    order5 = observed_order([abs(e5) for _, e5, _ in local])
    order3 = observed_order([abs(e3) for _, _, e3 in local])
    print(f"global errors {global_errors}: orders {order}; estimates: {order5}, {order3}")
    assert np.all((order > 7.6) & (order < 8.8)), order
    assert np.all((order5 > 5.8) & (order5 < 6.2)), order5
    assert np.all((order3 > 3.8) & (order3 < 4.4)), order3
