"""Every controller tracks in the Section 5 study, in a sampled-data loop independent of the
master: the plant ArmModel(**SECTION5) with the disturbance (56) and the fault (58) at 8 s,
integrated by solve_ivp between samples with the torque held."""

from __future__ import annotations

import numpy as np
import pytest

from closed_loop import simulate
from cosim.controllers import CONTROLLERS

pytestmark = pytest.mark.filterwarnings("ignore:Anftsmc.*violates a > b:UserWarning")

T_END = 12.0   # 4 s of faulty operation


_RUNS = {}


def _run(name):
    """The Section 5 loop for one controller, run once per test session."""
    if name not in _RUNS:
        _RUNS[name] = simulate(CONTROLLERS[name](), T_END)
    return _RUNS[name]


@pytest.fixture(params=sorted(CONTROLLERS))
def run(request):
    return request.param, _run(request.param)


def test_tracks_without_divergence(run):
    """No divergence, finite torques, and |e_i| < 0.05 rad after the transient (t > 3 s),
    before and after the fault."""
    name, r = run
    assert not r["diverged"] and r["t"][-1] == pytest.approx(T_END)
    tau = np.c_[r["tau[1]"], r["tau[2]"]]
    assert np.all(np.isfinite(tau))
    late = r["t"] > 3.0
    e = np.c_[r["e[1]"], r["e[2]"]][late]
    assert np.max(np.abs(e)) < 0.05, name


def test_error_is_q_minus_q_ref(run):
    """e = q - q_ref (5) on the recorded plant state and an independent evaluation of (57)."""
    _, r = run
    t = r["t"]
    q_ref1 = 1.25 - 1.4 * np.exp(-t) + 0.35 * np.exp(-4 * t)
    q_ref2 = 1.25 + np.exp(-t) - 0.25 * np.exp(-4 * t)
    assert np.allclose(r["e[1]"], r["q"][:, 0] - q_ref1, atol=1e-13)
    assert np.allclose(r["e[2]"], r["q"][:, 1] - q_ref2, atol=1e-13)


def test_aftc_ism_meets_the_papers_steady_state_statement():
    """Section 5's text: AFTC-ISM's position errors settle within about 5e-3 and 10e-3 rad
    (joints 1, 2), before and after the fault at 8 s."""
    r = _run("aftc_ism")
    late = r["t"] > 3.0
    assert np.max(np.abs(r["e[1]"][late])) <= 5e-3
    assert np.max(np.abs(r["e[2]"][late])) <= 10e-3
