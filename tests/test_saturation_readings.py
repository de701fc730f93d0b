"""The saturation readings R25-R27 and the blended start R28, against the equations they restate.

- R28: the reference's derivatives against central differences of its own position, the blend
  joining (68) with value, velocity and acceleration at Tb, and the command of
  ``docs/guide/section6-start.md`` run as a real process.
- The drive as the controller reads it: ``DriveMonitor`` at t_k holds the drive's values of
  t_(k-1), as recorded in the same run.
- R25: with the applied-torque correction, S stays near 0 while the drive saturates, where as
  printed it grows at beta Sig^g2(alpha F(e(0))) (the mechanism's rate, measured here too).
- R27: the solved coupling with b inside the boundary layer still satisfies (26)-(27), (30).
"""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from conftest import ROOT

from cosim.aftc.controllers import RftcIsm
from cosim.aftc.controllers.ism import boundary_vector
from cosim.aftc.references import Reference57, Reference68
from cosim.engine.build import build
from cosim.engine.scenario import load

SECTION6 = ROOT / "scenarios" / "section6" / "aftc_ism.yaml"


@pytest.mark.parametrize("source", [Reference68(blend_from=[0.0, 0.0], blend_time=2.0),
                                    Reference57(blend_from=[0.3, -0.2], blend_time=1.5)])
def test_blend_derivatives_are_those_of_its_position(source):
    """dq_ref and ddq_ref against central differences of q_ref and dq_ref (h = 1e-5 s)."""
    source.start(0.0, 1e-3)
    h = 1e-5
    for t in np.linspace(0.05, source.blend_time - 0.05, 23):
        y = np.array(source.step(t, ()))
        up, down = np.array(source.step(t + h, ())), np.array(source.step(t - h, ()))
        assert np.allclose((up[:2] - down[:2]) / (2 * h), y[2:4], rtol=1e-6, atol=1e-7)
        assert np.allclose((up[2:4] - down[2:4]) / (2 * h), y[4:], rtol=1e-5, atol=1e-6)


def test_blend_starts_at_rest_at_q0_and_joins_the_reference_smoothly():
    blended, plain = Reference68(blend_from=[0.1, -0.3], blend_time=2.0), Reference68()
    for ref in (blended, plain):
        ref.start(0.0, 1e-3)
    assert blended.step(0.0, ()) == (0.1, -0.3, 0.0, 0.0, 0.0, 0.0)
    before = np.array(blended.step(2.0 - 1e-9, ()))
    assert np.allclose(before, plain.step(2.0 - 1e-9, ()), atol=1e-7)
    assert blended.step(2.5, ()) == plain.step(2.5, ())


def test_the_blended_section6_command_runs_and_tracks(tmp_path):
    """The command as a user types it, in a real process: AFTC-ISM tracks from the blended start."""
    cosim = [str(Path(sys.executable).with_name("cosim"))]
    done = subprocess.run(cosim + ["run", str(SECTION6), "--set", "components.reference.parameters.blend_from=[0,0]",
                                   "--set", "components.reference.parameters.blend_time=2", "--out",
                                   str(tmp_path / "run")], capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    ep = float(next(line for line in done.stdout.splitlines() if line.strip().startswith("Ep")).split("=")[1])
    assert ep < 1e-2


def run6(*overrides):
    """The Section 6 AFTC-ISM scenario with ``overrides``, every output recorded."""
    built = build(load(SECTION6, list(overrides)), SECTION6)
    result = built.master.run()
    assert result.error is None, result.error
    return result


def test_drive_monitor_holds_the_drives_values_of_the_previous_sample():
    result = run6("time.stop=0.2")
    for name, source in (("tauApplied", "tau"), ("saturated", "saturated")):
        for i in (1, 2):
            held = result.column(f"monitor.{name}[{i}]")
            drive = result.column(f"drive.{source}[{i}]")
            assert np.array_equal(held[1:], drive[:-1]), (name, i)
    assert result.column("drive.saturated[1]")[:50].all(), "the first samples saturate"


def test_applied_torque_correction_keeps_S_near_zero_while_saturated():
    """As printed S grows at beta Sig^g2(alpha F(e0)) over the saturated start (0.3 s); with R25,
    the drive still saturated, |S| stays below a tenth of that (the rest is the nominal model's
    mismatch with the plant)."""
    printed = run6("time.stop=0.3")
    corrected = run6("time.stop=0.3", "components.controller.parameters.antiwindup=true")
    alpha, beta, r, g2 = (30.0, 10.0), (70.0, 40.0), 0.5, 2.0 * 0.5 / 1.5
    e0 = math.pi / 4
    rate = [beta[i] * (alpha[i] * e0 ** r) ** g2 for i in range(2)]
    dt = printed.time[1] - printed.time[0]
    for i in (1, 2):
        s_printed = printed.column(f"controller.S[{i}]")
        s_corrected = corrected.column(f"controller.S[{i}]")
        assert abs(s_printed[1]) / dt == pytest.approx(rate[i - 1], rel=0.02)
        assert corrected.column(f"drive.saturated[{i}]").mean() > 0.8
        assert np.max(np.abs(s_corrected)) < 0.1 * np.max(np.abs(s_printed))


def test_boundary_layer_coupling_still_solves_26_27_30():
    """Inside the layer (||S|| < phi) b is S/phi, and w, tau1, tau2 satisfy (26), (27), (30)."""
    law = RftcIsm(phi=50.0)
    law.start(0.0, 1e-3)
    u = [1.0, 1.0, 0.1, -0.2, 0.9, 1.1, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    for k in range(30):
        y = dict(zip(law.outputs, law.step(k * 1e-3, u)))
    S = (y["S[1]"], y["S[2]"])
    b, bb = boundary_vector(S, 50.0)
    assert 0.0 < math.hypot(*S) < 50.0 and bb == pytest.approx(math.hypot(*S) ** 2 / 2500.0)
    tau0, tau1, tau2 = [np.array([y[f"{p}[1]"], y[f"{p}[2]"]]) for p in ("tau0", "tau1", "tau2")]
    assert np.allclose(tau1, -np.array(b) * y["w"], rtol=1e-14)                              # (26)
    assert np.allclose(tau2, -law.c * np.array(b) * np.linalg.norm(tau0 + tau1), rtol=1e-12)  # (27)
    k = law.k0 + law.k1 * (0.1 ** 2 + 0.2 ** 2)
    w30 = (k + law.sigma * np.linalg.norm(tau0 + tau2)) / (1.0 - law.sigma)                   # (30)
    assert y["w"] == pytest.approx(w30, rel=1e-12)
