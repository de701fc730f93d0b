"""Pieces shared by the paper's controllers: parameter checks, input checks, small vector math.

Everything here works on floats and 2-tuples with :mod:`math`; a controller's per-sample path
must not pay numpy's overhead on 2-element vectors.
"""

from __future__ import annotations

import math

from cosim.aftc.arm import NOMINAL, ArmModel
from cosim.engine.component import StepFunction

N_JOINTS = 2

TRACKING_INPUTS = (
    "q[1]", "q[2]", "dq[1]", "dq[2]",
    "qRef[1]", "qRef[2]", "dqRef[1]", "dqRef[2]", "ddqRef[1]", "ddqRef[2]",
)
"""Inputs of every tracking controller: measured state, then the reference and its derivatives."""

TRACKING_UNITS = {
    "q[1]": "rad", "q[2]": "rad", "dq[1]": "rad/s", "dq[2]": "rad/s",
    "qRef[1]": "rad", "qRef[2]": "rad", "dqRef[1]": "rad/s", "dqRef[2]": "rad/s",
    "ddqRef[1]": "rad/s2", "ddqRef[2]": "rad/s2",
    "tau[1]": "N.m", "tau[2]": "N.m", "e[1]": "rad", "e[2]": "rad",
    "de[1]": "rad/s", "de[2]": "rad/s",
}
"""Units of the inputs and of the outputs every controller has."""


class ControllerError(ValueError):
    """A user's mistake with a controller: a bad parameter, a NaN input, a call out of order.

    The message is one line naming the controller, the parameter or input, and the value.
    """


def check_real(owner: str, name: str, value) -> float:
    """Return ``value`` as a finite float, or raise :class:`ControllerError` naming it."""
    try:
        x = float(value)
    except (TypeError, ValueError):
        raise ControllerError(f"{owner}: parameter '{name}' must be a number, got {value!r}") from None
    if not math.isfinite(x):
        raise ControllerError(f"{owner}: parameter '{name}' must be finite, got {value!r}")
    return x


def check_positive(owner: str, name: str, value) -> float:
    """A finite float > 0, or :class:`ControllerError`."""
    x = check_real(owner, name, value)
    if x <= 0.0:
        raise ControllerError(f"{owner}: parameter '{name}' must be > 0, got {value!r}")
    return x


def check_nonnegative(owner: str, name: str, value) -> float:
    """A finite float >= 0, or :class:`ControllerError`."""
    x = check_real(owner, name, value)
    if x < 0.0:
        raise ControllerError(f"{owner}: parameter '{name}' must be >= 0, got {value!r}")
    return x


def check_open_interval(owner: str, name: str, value, low: float, high: float) -> float:
    """A finite float with ``low < value < high``, or :class:`ControllerError`."""
    x = check_real(owner, name, value)
    if not low < x < high:
        raise ControllerError(f"{owner}: parameter '{name}' must satisfy {low} < {name} < {high}, got {value!r}")
    return x


def joint_pair(owner: str, name: str, value, check=check_positive) -> tuple[float, float]:
    """A per-joint gain: a scalar (same on both joints), a list of 2, or a 2x2 diagonal matrix.

    Parameters
    ----------
    owner, name : str
        Controller and parameter names, for the error message.
    value : float, list of 2 floats, or 2x2 nested list (diagonal)
        The gain as written in a scenario: ``3``, ``[30, 10]`` or ``[[30, 0], [0, 10]]``.
    check : callable
        Check applied to each diagonal entry.
    """
    if isinstance(value, (list, tuple)):
        if len(value) == N_JOINTS and all(isinstance(v, (list, tuple)) for v in value):
            if any(len(row) != N_JOINTS for row in value) or value[0][1] != 0 or value[1][0] != 0:
                raise ControllerError(f"{owner}: parameter '{name}' must be a diagonal 2x2 matrix, got {value!r}")
            value = [value[0][0], value[1][1]]
        if len(value) != N_JOINTS:
            raise ControllerError(f"{owner}: parameter '{name}' needs {N_JOINTS} values (one per joint), got {value!r}")
        return (check(owner, f"{name}[1]", value[0]), check(owner, f"{name}[2]", value[1]))
    x = check(owner, name, value)
    return (x, x)


NOMINAL_CHECKS = {"m1": check_positive, "m2": check_positive, "l1": check_positive,
                  "l2": check_positive, "J1": check_nonnegative, "J2": check_nonnegative,
                  "g": check_real}
"""The nominal model's parameters and the check each must pass."""


def nominal_model(owner: str, nominal=None) -> ArmModel:
    """The controller's own nominal arm (52)-(55) from its ``nominal`` parameter; it never
    reads the plant's parameters.

    Parameters
    ----------
    owner : str
        The controller's name, for the error message.
    nominal : mapping or None
        Any of m1, m2, l1, l2 (m, kg), J1, J2 (kg.m2), g (m/s2) and coriolis_as_printed
        (bool: the Coriolis matrix (53) as printed); the others keep :data:`NOMINAL`.

    Examples
    --------
    >>> nominal_model("C", {"m1": 4.8, "g": 0.0}).m1
    4.8
    """
    given = {} if nominal is None else nominal
    if not isinstance(given, dict):
        raise ControllerError(f"{owner}: parameter 'nominal' must be a mapping of "
                              f"{', '.join(NOMINAL_CHECKS)}, coriolis_as_printed; got {given!r}")
    unknown = sorted(set(given) - set(NOMINAL_CHECKS) - {"coriolis_as_printed"})
    if unknown:
        raise ControllerError(f"{owner}: parameter 'nominal' has no '{unknown[0]}' (it takes "
                              f"{', '.join(NOMINAL_CHECKS)}, coriolis_as_printed)")
    values = {name: check(owner, f"nominal.{name}", given.get(name, NOMINAL[name]))
              for name, check in NOMINAL_CHECKS.items()}
    printed = given.get("coriolis_as_printed", False)
    if not isinstance(printed, bool):
        raise ControllerError(f"{owner}: parameter 'nominal.coriolis_as_printed' must be true or "
                              f"false, got {printed!r}")
    return ArmModel(**values, coriolis_as_printed=printed)


def norm2(x: float, y: float) -> float:
    """Euclidean norm of (x, y) as ``sqrt(x*x + y*y)``, the expression of the controller FMUs
    (``norm2`` of fmus/control/nominal.h), so that both round alike; ``math.hypot`` is within an
    ulp of it and its care against overflow is not needed here."""
    return math.sqrt(x * x + y * y)


def norm(x) -> float:
    """Euclidean norm of a 2-vector (:func:`norm2`)."""
    return norm2(x[0], x[1])


def power(x: float, a: float) -> float:
    """``x^a`` for x > 0: a square root for a = 1/2 (Table 1's r and gamma1), correctly rounded
    where ``x ** 0.5`` (the C library's pow) misses the rounding about once in a thousand; the
    controller FMUs compute the same (fmus/control/nominal.h)."""
    return math.sqrt(x) if a == 0.5 else x**a


def sig(x: float, a: float) -> float:
    """sig^a(x) = ``|x|^a sign(x)``, (3)-(4) elementwise."""
    if x > 0.0:
        return power(x, a)
    if x < 0.0:
        return -power(-x, a)
    return 0.0


def sign(x: float) -> float:
    """sign(x) with sign(0) = 0."""
    return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else 0.0)


def unit_vector(S) -> tuple[float, float]:
    """b(S) = S / ||S|| if ||S|| != 0, else 0  (29)."""
    n = norm(S)
    if n == 0.0:
        return (0.0, 0.0)
    return (S[0] / n, S[1] / n)


def mat_vec(A, x) -> tuple[float, float]:
    """A x for a 2x2 matrix given as nested tuples."""
    return (A[0][0] * x[0] + A[0][1] * x[1], A[1][0] * x[0] + A[1][1] * x[1])


class TrackingController(StepFunction):
    """Base of the paper's controllers: input unpacking and checking, start/step order.

    Subclasses implement :meth:`reset` (states at the first sample) and :meth:`control`
    (outputs at a sample, from the unpacked inputs). The internal states are integrated by
    forward Euler at the sampling period given to :meth:`start`, as a digital controller does:
    the outputs at ``t_k`` use the states at ``t_k``; the states then advance to ``t_k + T``.
    """

    name = "controller"

    def start(self, t0: float, period: float) -> None:
        """Reset the states; the next :meth:`step` is the first sample at ``t0``."""
        t0 = check_real(self.name, "t0", t0)
        period = check_positive(self.name, "period", period)
        super().start(t0, period)
        self._first = True
        self._t_last = None
        self.reset()

    def summary(self) -> dict:
        """What a run's summary should record about this controller: its class, the readings it
        used (``readings``, per subclass) and its warnings."""
        return {"class": type(self).__name__, **self.readings(), "warnings": list(getattr(self, "warnings", []))}

    def readings(self) -> dict:
        """The options and readings of the paper this instance uses (subclasses)."""
        return {}

    def reset(self) -> None:
        """Reset the internal states (subclasses)."""

    def step(self, t, u):
        """Outputs at sample ``t`` from the inputs ``u`` (in the order of ``inputs``)."""
        if not hasattr(self, "_first"):
            raise ControllerError(f"{self.name}: step() called before start(t0, period)")
        if self._t_last is not None and not t > self._t_last:
            raise ControllerError(f"{self.name}: step at t={t!r} does not follow the previous sample t={self._t_last!r}")
        total = sum(u)
        if total - total != 0.0:  # a NaN or an infinity among the inputs: find which
            for name, value in zip(self.inputs, u):
                if not math.isfinite(value):
                    raise ControllerError(f"{self.name}: input {name} is {value!r} at t={t!r}")
        self._t_last = t
        q, dq = (u[0], u[1]), (u[2], u[3])
        qr, dqr, ddqr = (u[4], u[5]), (u[6], u[7]), (u[8], u[9])
        out = self.control(t, q, dq, qr, dqr, ddqr)
        self._first = False
        return out

    def control(self, t, q, dq, q_ref, dq_ref, ddq_ref):
        """Outputs at one sample (subclasses)."""
        raise NotImplementedError


__all__ = [
    "ControllerError", "TrackingController", "TRACKING_INPUTS", "TRACKING_UNITS", "NOMINAL",
    "check_real", "check_positive", "check_nonnegative", "check_open_interval",
    "joint_pair", "nominal_model", "norm", "sig", "sign", "unit_vector", "mat_vec",
]
