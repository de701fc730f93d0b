"""The Section 6 map's campaign: its inertias span the band (12) allows, its other values are the
Section 6 scenario's, and the text says what a constructed map shows."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

from cosim.aftc import section6_map
from conftest import ROOT

pytestmark = pytest.mark.slow


CAMPAIGN = ROOT / "scenarios" / "campaigns" / "section6_map.yaml"
SCENARIO = ROOT / "scenarios" / "section6" / "aftc_ism.yaml"


def smallest_eigenvalue(J, m1, m2, l1, l2, q2):
    """lambda_min of M(q) (52) written out: [[W1 + 2 W2 c2, W3 + W2 c2], [W3 + W2 c2, W3 + J2]]."""
    W1 = (m1 + m2) * l1**2 + m2 * l2**2 + J
    W2, W3 = m2 * l1 * l2, m2 * l2**2
    a, b, d = W1 + 2 * W2 * np.cos(q2), W3 + W2 * np.cos(q2), W3 + J
    return (a + d) / 2 - np.sqrt(((a - d) / 2) ** 2 + b**2)


def test_inertias_span_the_band_that_12_allows():
    """With gb1 = 0.09, gb2 = 0.2, (12) asks 1/gb2 = 5 <= lambda_min(M(q)) <= 1/gb1 = 11.1 kg.m2."""
    campaign = yaml.safe_load(CAMPAIGN.read_text())
    arm = yaml.safe_load(SCENARIO.read_text())["components"]["arm"]["parameters"]
    links = {k: arm[k] for k in ("m1", "m2", "l1", "l2")}
    q2 = np.linspace(0.0, 2.0 * np.pi, 4001)
    inertias = sorted({v["set"]["components.arm.parameters.J1"] for v in campaign["variants"]})
    for v in campaign["variants"]:
        J = v["set"]["components.arm.parameters.J1"]
        assert v["set"]["components.arm.parameters.J2"] == J
        assert v["set"]["components.controller.parameters.nominal.J1"] == J
        assert v["set"]["components.controller.parameters.nominal.J2"] == J
    for J in inertias:
        lam = smallest_eigenvalue(J, q2=q2, **links)
        assert lam.min() >= 5.0 - 1e-9 and lam.max() <= 11.0 + 1e-9, J
    # the ends of the grid are within 0.05 kg.m2 of the ends of the band
    low, high = section6_map.inertia_band(**links)
    assert smallest_eigenvalue(low, q2=q2, **links).min() == pytest.approx(5.0, abs=1e-6)
    assert smallest_eigenvalue(high, q2=q2, **links).max() == pytest.approx(11.0, abs=1e-6)
    assert inertias[0] - low < 0.05 and high - inertias[-1] < 0.05 and len(inertias) >= 3


def test_grid_values_are_the_section6_scenario_ones():
    campaign = yaml.safe_load(CAMPAIGN.read_text())
    scenario = yaml.safe_load(SCENARIO.read_text())
    grid = campaign["grid"]
    assert grid["time.step"] == [0.0005, 0.001, 0.0015, 0.002]
    assert scenario["components"]["drive"]["parameters"]["tauMax"] in grid["components.drive.parameters.tauMax"]
    starts = grid["components.arm.start.q"]
    assert scenario["components"]["arm"]["start"]["q"] in starts
    # the other start is the reference (68) at t = 0: [-(pi/4) sin(pi/2), (pi/4) sin(pi/2)]
    assert [-math.pi / 4, math.pi / 4] in starts
    for T in grid["time.step"]:   # every period divides the stop time
        assert abs(grid["time.stop"][0] / T - round(grid["time.stop"][0] / T)) < 1e-9


def _row(T, J, limits, start, tracks, ep=1e-3):
    return section6_map.MapPoint("AFTC-ISM", T, J, limits, start, Ep=ep, tracks=tracks)


def test_sentences_say_where_a_constructed_map_tracks(tmp_path):
    table = []
    for T in (1.0, 2.0):
        for J in (5.0, 10.0):
            for limits, start in section6_map.CONDITIONS:
                tracks = limits == "off" and (T == 1.0 or J == 10.0)
                table.append(_row(T, J, limits, start, tracks))
    lines = section6_map.map_sentences(table)
    assert lines[0] == "- AFTC-ISM tracks at 6 of 16 points of the map."
    assert "torque limits on, e(0) = ±pi/4: loses tracking at every inertia for T = 1, 2 ms." in lines[1]
    assert ("torque limits off, e(0) = ±pi/4: tracks at every inertia of the band for T = 1 ms; "
            "at T = 2 ms only for J = 10 kg.m2.") in lines[3]
    assert lines[-1].endswith("tracks at no inertia of the band.")
    summary = section6_map.map_summary(table)
    assert "limits off, e(0) = ±pi/4: 3 of 4" in summary[0] and "limits on, on the reference: 0 of 4" in summary[0]
    assert summary[2] == "- With the torque limits off, the initial error changes the verdict at 0 of 4 points."
    assert summary[3].endswith("AFTC-ISM J = 5: 1 ms, J = 10: 2 ms.")
    assert section6_map.map_figure(table, tmp_path / "map.png").stat().st_size > 0
