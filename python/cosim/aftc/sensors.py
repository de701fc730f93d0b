"""Sensor models between the arm and the controller.

:class:`EncoderSensor` models the joint encoders of the Section 6 SCARA: an incremental encoder
on each motor shaft, read through the harmonic drive, so the joint-side resolution is
``2 pi / (counts_per_rev * ratio)``; joint velocity is not measured but obtained by the
backward difference of two quantized samples, optionally through a first-order low-pass.

Examples
--------
>>> s = EncoderSensor(counts_per_rev=4, ratio=1)       # resolution pi/2 rad
>>> s.start(0.0, 0.5)
>>> s.step(0.0, [1.0, -1.0])                         # floor(1/(pi/2)) = 0, floor(-0.64) = -1
(0.0, -1.5707963267948966, 0.0, 0.0)
>>> s.step(0.5, [1.6, -1.0])
(1.5707963267948966, -1.5707963267948966, 3.141592653589793, 0.0)
"""

from __future__ import annotations

import math

from cosim.engine.component import StepFunction

QUANTIZERS = ("floor", "round")


class SensorError(ValueError):
    """A bad sensor parameter or input; the message is one line naming it."""


def _pair(name, value) -> tuple[float, float]:
    """A per-joint value (scalar or list of 2) as a tuple of finite floats > 0."""
    values = list(value) if isinstance(value, (list, tuple)) else [value, value]
    if len(values) != 2:
        raise SensorError(f"EncoderSensor: parameter '{name}' needs 2 values (one per joint), got {value!r}")
    out = []
    for v in values:
        try:
            x = float(v)
        except (TypeError, ValueError):
            raise SensorError(f"EncoderSensor: parameter '{name}' must be a number, got {v!r}") from None
        if not math.isfinite(x) or x <= 0.0:
            raise SensorError(f"EncoderSensor: parameter '{name}' must be finite and > 0, got {v!r}")
        out.append(x)
    return tuple(out)


class EncoderSensor(StepFunction):
    """Quantized joint positions and velocities by differencing.

    Parameters
    ----------
    counts_per_rev : float or list of 2
        Encoder counts per motor revolution after quadrature (default 10000: a 2500-line encoder).
    ratio : float or list of 2
        Drive reduction ratio, motor to joint (default 80, 50 of Section 6).
    quantizer : {"floor", "round"}
        ``floor``: an incremental counter (error in [0, resolution)); ``round``: to the nearest count.
    cutoff_hz : float
        Cut-off of a first-order low-pass on the differenced velocity, Hz; 0 (default) for none.
    dq0 : float or list of 2
        Velocity output at the first sample, before a difference exists, rad/s (default 0).
    """

    inputs = ("q[1]", "q[2]")
    outputs = ("q[1]", "q[2]", "dq[1]", "dq[2]")
    units = {"q[1]": "rad", "q[2]": "rad", "dq[1]": "rad/s", "dq[2]": "rad/s"}
    direct_feedthrough = True

    def __init__(self, counts_per_rev=10000.0, ratio=(80.0, 50.0), quantizer="floor", cutoff_hz=0.0, dq0=0.0):
        counts = _pair("counts_per_rev", counts_per_rev)
        ratios = _pair("ratio", ratio)
        self.resolution = tuple(2.0 * math.pi / (counts[i] * ratios[i]) for i in range(2))
        if quantizer not in QUANTIZERS:
            raise SensorError(f"EncoderSensor: parameter 'quantizer' must be one of {QUANTIZERS}, got {quantizer!r}")
        self.quantizer = math.floor if quantizer == "floor" else round
        try:
            self.cutoff_hz = float(cutoff_hz)
        except (TypeError, ValueError):
            raise SensorError(f"EncoderSensor: parameter 'cutoff_hz' must be a number, got {cutoff_hz!r}") from None
        if not math.isfinite(self.cutoff_hz) or self.cutoff_hz < 0.0:
            raise SensorError(f"EncoderSensor: parameter 'cutoff_hz' must be finite and >= 0, got {cutoff_hz!r}")
        d = list(dq0) if isinstance(dq0, (list, tuple)) else [dq0, dq0]
        if len(d) != 2 or not all(isinstance(v, (int, float)) and math.isfinite(v) for v in d):
            raise SensorError(f"EncoderSensor: parameter 'dq0' must be a finite number or 2 of them, got {dq0!r}")
        self.dq0 = (float(d[0]), float(d[1]))

    def start(self, t0: float, period: float) -> None:
        """Forget the previous sample; the filter gain follows from ``period``."""
        if not (isinstance(period, (int, float)) and math.isfinite(period) and period > 0.0):
            raise SensorError(f"EncoderSensor: start() needs a sampling period > 0, got {period!r}")
        super().start(t0, period)
        self._previous = None
        self._dq = self.dq0
        tau_f = 1.0 / (2.0 * math.pi * self.cutoff_hz) if self.cutoff_hz > 0.0 else 0.0
        self._gain = period / (period + tau_f)

    def quantize(self, q: float, joint: int) -> float:
        """Position as the encoder reports it: a whole number of counts times the resolution."""
        res = self.resolution[joint]
        return self.quantizer(q / res) * res

    def step(self, t, u):
        """Quantized q and differenced (optionally filtered) dq at sample ``t``."""
        if not hasattr(self, "_gain"):
            raise SensorError("EncoderSensor: step() called before start(t0, period)")
        if not (math.isfinite(u[0]) and math.isfinite(u[1])):
            raise SensorError(f"EncoderSensor: input q is {tuple(u)!r} at t={t!r}")
        qm = (self.quantize(u[0], 0), self.quantize(u[1], 1))
        if self._previous is not None:
            raw = tuple((qm[i] - self._previous[i]) / self.period for i in range(2))
            self._dq = tuple(self._dq[i] + self._gain * (raw[i] - self._dq[i]) for i in range(2))
        self._previous = qm
        return (qm[0], qm[1], self._dq[0], self._dq[1])


class DriveMonitor(StepFunction):
    """The drive as a digital controller reads it at a sample: the torque applied over the
    sampling interval that ends there, and whether the drive limited it (R25, R26).

    Not direct feedthrough: at t_k its outputs are its inputs as held from t_(k-1) (the drive's
    ``tau`` and ``saturated`` of the previous sample), which also breaks the loop controller ->
    drive -> controller. Connect ``drive.tau -> monitor.driveTau``, ``drive.saturated ->
    monitor.driveSaturated``, ``monitor.tauApplied -> controller.tauApplied`` and
    ``monitor.saturated -> controller.saturated``.

    Parameters
    ----------
    limited : bool
        False for an actuator without limits (Section 5): then the only inputs are
        ``driveTau[i]`` and ``saturated[i]`` is 0.
    """

    outputs = ("tauApplied[1]", "tauApplied[2]", "saturated[1]", "saturated[2]")
    units = {"driveTau[1]": "N.m", "driveTau[2]": "N.m", "driveSaturated[1]": "1", "driveSaturated[2]": "1",
             "saturated[1]": "1", "saturated[2]": "1",
             "tauApplied[1]": "N.m", "tauApplied[2]": "N.m"}
    direct_feedthrough = False

    def __init__(self, limited=True):
        if not isinstance(limited, bool):
            raise SensorError(f"DriveMonitor: parameter 'limited' must be true or false, got {limited!r}")
        self.inputs = ("driveTau[1]", "driveTau[2]") + (("driveSaturated[1]", "driveSaturated[2]") if limited else ())

    def step(self, t, u):
        """The held drive values at sample ``t``."""
        flags = (float(u[2]), float(u[3])) if len(self.inputs) == 4 else (0.0, 0.0)
        return (float(u[0]), float(u[1])) + flags
