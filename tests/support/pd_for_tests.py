"""A minimal computed-torque PD law on the nominal arm model, for the master's tests.

tau = M0(q) (ddq_ref - Kd edot - Kp e) + C0(q, dq) dq + G0(q), with e = q - q_ref.
"""

from __future__ import annotations

from cosim.aftc.arm import NOMINAL, ArmModel
from cosim.engine.component import StepFunction


def pd_torque(model: ArmModel, kp: float, kd: float, q, dq, q_ref, dq_ref, ddq_ref):
    """The computed-torque PD law, returning (tau, e, edot)."""
    e = (q[0] - q_ref[0], q[1] - q_ref[1])
    de = (dq[0] - dq_ref[0], dq[1] - dq_ref[1])
    v = (ddq_ref[0] - kd * de[0] - kp * e[0], ddq_ref[1] - kd * de[1] - kp * e[1])
    (a, b), (c, d) = model.M(q)
    h = model.h(q, dq)
    return (a * v[0] + b * v[1] + h[0], c * v[0] + d * v[1] + h[1]), e, de


class SimplePD(StepFunction):
    """Computed-torque PD; inputs q, dq, qRef, dqRef, ddqRef; outputs tau, e, de."""

    inputs = ("q[1]", "q[2]", "dq[1]", "dq[2]", "qRef[1]", "qRef[2]", "dqRef[1]", "dqRef[2]",
              "ddqRef[1]", "ddqRef[2]")
    outputs = ("tau[1]", "tau[2]", "e[1]", "e[2]", "de[1]", "de[2]")
    units = {"q[1]": "rad", "q[2]": "rad", "dq[1]": "rad/s", "dq[2]": "rad/s",
             "tau[1]": "N.m", "tau[2]": "N.m"}

    def __init__(self, kp=100.0, kd=20.0):
        self.kp = float(kp)
        self.kd = float(kd)
        self.model = ArmModel(**NOMINAL)

    def step(self, t, u):
        tau, e, de = pd_torque(self.model, self.kp, self.kd, u[0:2], u[2:4], u[4:6], u[6:8], u[8:10])
        return tau + e + de


def write_scenario(folder, text: str, name: str = "scenario.yaml"):
    """Write a scenario file into ``folder`` and return its path."""
    path = folder / name
    path.write_text(text)
    return path


class Held(StepFunction):
    """``controller`` evaluated every ``every`` calls, its outputs held in between (a controller
    sampled ``every`` times slower than the loop calling it)."""

    def __init__(self, controller, every=1):
        self.controller, self.every = controller, int(every)
        self.inputs, self.outputs = controller.inputs, controller.outputs

    def start(self, t0, period):
        self.controller.start(t0, period * self.every)
        self.calls, self.held = 0, None

    def step(self, t, u):
        if self.calls % self.every == 0:
            self.held = tuple(self.controller.step(t, u))
        self.calls += 1
        return self.held


def sampled_loop_scipy(stop, step, controller_every=1, kp=100.0, kd=20.0, q0=(1.0, 1.0),
                       disturbance=True):
    """The monolithic sampled-data loop of tests/support/closed_loop.py: the Section 5 arm (1)
    integrated by scipy at rtol 1e-11 between samples, the disturbance (56) inside the
    integrator, no fault, the reference (57) in closed form (closed_loop.reference57), the PD
    torque computed every ``controller_every`` samples and held in between.

    Returns
    -------
    times, q : lists
        q(t_k) at every base step t_k = k step, k = 0 .. stop/step.
    """
    import math
    from support.closed_loop import reference57, simulate
    from support.reference_laws import disturbance56

    r = simulate(Held(SimplePD(kp, kd), controller_every), stop, period=step, reference=reference57,
                 q0=q0, disturbance=disturbance56 if disturbance else None, fault=None,
                 rtol=1e-11, atol=1e-12)
    assert not r["diverged"] and all(math.isfinite(v) for v in r["q"][-1])
    return list(r["t"]), [tuple(q) for q in r["q"]]


class Gain(StepFunction):
    """y[i] = k u[i], direct feedthrough."""

    inputs = ("u[1]", "u[2]")
    outputs = ("y[1]", "y[2]")

    def __init__(self, k=1.0):
        self.k = float(k)

    def step(self, t, u):
        return (self.k * u[0], self.k * u[1])


class ChainInOne(StepFunction):
    """PD, then the fault (58) with onset ``onset``, then the drive's saturation and friction,
    all in one Python function: the torque the arm receives from the
    controller -> ActuatorFault -> HarmonicDrive chain."""

    inputs = SimplePD.inputs
    outputs = ("tau[1]", "tau[2]")

    def __init__(self, kp=100.0, kd=20.0, onset=8.0, tau_max=(51.2, 16.0), fv=(0.0, 0.0),
                 fc=(0.0, 0.0), dq_smooth=0.01):
        self.pd = SimplePD(kp, kd)
        self.onset, self.tau_max, self.fv, self.fc = onset, tau_max, fv, fc
        self.dq_smooth = dq_smooth

    def step(self, t, u):
        import math
        from support.reference_laws import fault58
        tau = self.pd.step(t, u)[:2]
        gamma = fault58(t, self.onset)
        dq = u[2:4]
        out = []
        for i in range(2):
            requested = gamma[i] * tau[i]
            clamped = max(-self.tau_max[i], min(self.tau_max[i], requested))
            out.append(clamped - self.fv[i] * dq[i] - self.fc[i] * math.tanh(dq[i] / self.dq_smooth))
        return tuple(out)


class Faulty(StepFunction):
    """Outputs a constant torque, then misbehaves from ``at`` seconds on.

    ``mode``: "nan" or "inf" (a non-finite output), "raise" (an exception), "wrong" (three
    values for two outputs), "start" (an exception in start), "huge" (a finite torque of
    1e300 that the arm's integrator cannot take).
    """

    outputs = ("y[1]", "y[2]")

    def __init__(self, mode="nan", at=0.5):
        self.mode, self.at = mode, float(at)

    def start(self, t0, period):
        if self.mode == "start":
            raise RuntimeError("cannot start")

    def step(self, t, u):
        if t < self.at - 1e-12:
            return (1.0, 0.5)
        if self.mode == "nan":
            return (float("nan"), 0.5)
        if self.mode == "inf":
            return (1.0, float("inf"))
        if self.mode == "raise":
            raise ZeroDivisionError("division by zero in the law")
        if self.mode == "wrong":
            return (1.0, 0.5, 0.0)
        return (1e300, 0.5)
