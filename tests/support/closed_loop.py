"""A sampled-data closed loop independent of the co-simulation master.

The plant is :class:`cosim.aftc.arm.ArmModel` (default the Section 5 arm), the disturbance (56) and
the actuator health (58) are evaluated at every stage of the plant's integrator, the controller
runs at its sampling period, and its torque is held between samples (zero-order hold). The plant
is integrated between samples by ``scipy.integrate.solve_ivp`` at tight tolerance, or by a
fixed-step classical Runge-Kutta with ``substeps`` steps per sample (``method="rk4"``) when a
long run must be quick.

Optionally a drive stage (saturation and friction, as the HarmonicDrive FMU states them) sits
after the fault, and a sensor component (a :class:`cosim.engine.component.StepFunction` taking q and
returning measured q and dq) sits between the plant and the controller.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.integrate import solve_ivp

from cosim.aftc.arm import SECTION5, ArmModel
from support.reference_laws import disturbance56, fault58


def reference57(t: float):
    """Desired trajectory (57) and its first two derivatives (Section 5)."""
    a, b = math.exp(-t), math.exp(-4.0 * t)
    q = (1.25 - 1.4 * a + 0.35 * b, 1.25 + a - 0.25 * b)
    dq = (1.4 * a - 1.4 * b, -a + b)
    ddq = (-1.4 * a + 5.6 * b, a - 4.0 * b)
    return q, dq, ddq


def reference68(t: float):
    """Desired trajectory (68) [reading] and its derivatives (Section 6)."""
    s, c = math.sin(0.5 * t + math.pi / 2.0), math.cos(0.5 * t + math.pi / 2.0)
    k = math.pi / 4.0
    return (-k * s, k * s), (-0.5 * k * c, 0.5 * k * c), (0.25 * k * s, -0.25 * k * s)


def drive_torque(tau, dq, tau_max, fv=(0.0, 0.0), fc=(0.0, 0.0), dq_smooth=0.01):
    """Saturation then friction: clamp(tau, +-tau_max) - fv dq - fc tanh(dq/dq_smooth)."""
    return tuple(
        max(-tau_max[i], min(tau_max[i], tau[i])) - fv[i] * dq[i] - fc[i] * math.tanh(dq[i] / dq_smooth)
        for i in range(2)
    )


class _Plant:
    """Right-hand side of the plant with the torque held over one sample."""

    def __init__(self, arm, disturbance, fault, drive):
        self.arm, self.disturbance, self.fault, self.drive = arm, disturbance, fault, drive
        self.tau = (0.0, 0.0)

    def applied(self, t, dq):
        """Torque reaching the joints at time t: health (58), then the drive."""
        gam = self.fault(t) if self.fault else (1.0, 1.0)
        tau = (gam[0] * self.tau[0], gam[1] * self.tau[1])
        if self.drive:
            tau = drive_torque(tau, dq, **self.drive)
        return tau

    def saturated(self, t) -> tuple[float, float]:
        """1 where the request after the health (58) exceeds the drive's limit, else 0."""
        if not self.drive:
            return (0.0, 0.0)
        gam = self.fault(t) if self.fault else (1.0, 1.0)
        limit = self.drive["tau_max"]
        limit = limit if isinstance(limit, (list, tuple)) else (limit, limit)
        return tuple(float(abs(gam[i] * self.tau[i]) > limit[i]) for i in range(2))

    def rhs(self, t, x):
        """[dq, ddq] of (1) with the disturbance evaluated at t."""
        dq = (x[2], x[3])
        tau = self.applied(t, dq)
        if self.disturbance:
            d = self.disturbance(t)
            tau = (tau[0] + d[0], tau[1] + d[1])
        ddq = self.arm.ddq((x[0], x[1]), dq, tau)
        return [x[2], x[3], ddq[0], ddq[1]]


def _rk4(rhs, t, x, h, n):
    """n classical Runge-Kutta steps of size h/n."""
    dt = h / n
    for _ in range(n):
        k1 = rhs(t, x)
        k2 = rhs(t + dt / 2, [x[i] + dt / 2 * k1[i] for i in range(4)])
        k3 = rhs(t + dt / 2, [x[i] + dt / 2 * k2[i] for i in range(4)])
        k4 = rhs(t + dt, [x[i] + dt * k3[i] for i in range(4)])
        x = [x[i] + dt / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]) for i in range(4)]
        t += dt
    return x


def simulate(controller, t_end, period=1e-3, plant=None, reference=reference57, q0=(1.0, 1.0),
             dq0=(0.0, 0.0), disturbance=disturbance56, fault=fault58, drive=None, sensor=None,
             method="solve_ivp", rtol=1e-9, atol=1e-11, substeps=4, divergence=1e3):
    """Run ``controller`` against the plant from 0 to ``t_end``.

    Parameters
    ----------
    controller : cosim.engine.component.StepFunction
        A tracking controller (inputs q, dq, qRef, dqRef, ddqRef; first outputs tau[1], tau[2]).
    t_end, period : float
        Final time and sampling period, s.
    plant : cosim.aftc.arm.ArmModel or None
        The plant; None is the Section 5 arm.
    reference : callable
        t -> (q_ref, dq_ref, ddq_ref).
    disturbance, fault : callable or None
        (56) and (58) by default; None switches them off.
    drive : dict or None
        ``drive_torque`` keyword arguments (tau_max, fv, fc, dq_smooth), or None for an ideal drive.
    sensor : StepFunction or None
        Inputs q[1], q[2]; outputs measured q[1], q[2], dq[1], dq[2].
    method : {"solve_ivp", "rk4"}
        Plant integration between samples.
    divergence : float
        Stop (and flag ``diverged``) when |q| or |tau| exceeds this many times its scale.

    Returns
    -------
    dict
        ``t`` (N+1 samples), ``q`` and ``dq`` (true, N+1 x 2), ``tau_applied`` at the sample
        (N+1 x 2), every controller output by name (arrays), ``diverged`` (bool).
    """
    arm = plant if plant is not None else ArmModel(**SECTION5)
    rhs = _Plant(arm, disturbance, fault, drive)
    n = int(round(t_end / period))
    controller.start(0.0, period)
    if sensor is not None:
        sensor.start(0.0, period)
    x = [q0[0], q0[1], dq0[0], dq0[1]]
    ts, xs, ys, applied = [], [], [], []
    diverged = False
    for k in range(n + 1):
        t = k * period
        q, dq = (x[0], x[1]), (x[2], x[3])
        if sensor is not None:
            meas = sensor.step(t, [q[0], q[1]])
            q_c, dq_c = (meas[0], meas[1]), (meas[2], meas[3])
        else:
            q_c, dq_c = q, dq
        qr, dqr, ddqr = reference(t)
        u = [q_c[0], q_c[1], dq_c[0], dq_c[1], qr[0], qr[1], dqr[0], dqr[1], ddqr[0], ddqr[1]]
        if len(controller.inputs) > len(u):   # the ISM laws: the drive as read at the sample (R25, R26)
            u += list(held) if k else [0.0] * 4
        y = controller.step(t, u)
        rhs.tau = (y[0], y[1])
        held = rhs.applied(t, dq) + rhs.saturated(t)
        ts.append(t)
        xs.append(list(x))
        ys.append(y)
        applied.append(rhs.applied(t, dq))
        if not all(math.isfinite(v) and abs(v) < divergence * 100 for v in (y[0], y[1])) or \
                not all(math.isfinite(v) and abs(v) < divergence for v in x):
            diverged = True
            break
        if k == n:
            break
        if method == "rk4":
            x = _rk4(rhs.rhs, t, x, period, substeps)
        else:
            sol = solve_ivp(rhs.rhs, (t, t + period), x, method="DOP853", rtol=rtol, atol=atol)
            x = list(sol.y[:, -1])
    xs, ys = np.asarray(xs), np.asarray(ys)
    out = {"t": np.asarray(ts), "q": xs[:, :2], "dq": xs[:, 2:], "tau_applied": np.asarray(applied),
           "diverged": diverged}
    for j, name in enumerate(controller.outputs):
        out[name] = ys[:, j]
    return out
