"""The compiled inner loop of FMU calls (``kernel.c``, built with the package by its build
backend as the extension ``cosim.engine._kernel``; see ``setup.py``).

:mod:`cosim.engine.loop` describes every FMU call of a step as an :class:`Op`; each run of
consecutive ops between two Python components becomes one :class:`Segment`, one call into C.
"""

from __future__ import annotations

import ctypes
import importlib.machinery
from dataclasses import dataclass, field
from pathlib import Path

HERE = Path(__file__).parent

OP_GET, OP_SET, OP_STEP, OP_SNAPSHOT = 0, 1, 2, 3
KERNEL_STATUS = 1


class OpStruct(ctypes.Structure):
    """The C ``Op`` of kernel.c, field for field."""

    _fields_ = [
        ("kind", ctypes.c_int),
        ("component", ctypes.c_void_p),
        ("getReal", ctypes.c_void_p),
        ("setReal", ctypes.c_void_p),
        ("doStep", ctypes.c_void_p),
        ("vr", ctypes.c_void_p),
        ("n", ctypes.c_size_t),
        ("offset", ctypes.c_long),
        ("gather", ctypes.c_void_p),
        ("buffer", ctypes.c_void_p),
        ("fromSnapshot", ctypes.c_int),
        ("check", ctypes.c_size_t),
        ("h", ctypes.c_double),
    ]


@dataclass
class Op:
    """One FMU call of a step: what to call, on which slots, and how to name a failure.

    Attributes
    ----------
    component : cosim.engine.fmu.FmuComponent or None
        The FMU (None for the Jacobi snapshot).
    call : str
        ``fmi2GetReal``, ``fmi2SetReal``, ``fmi2DoStep`` or ``snapshot``.
    fields : dict
        Values of the :class:`OpStruct` fields.
    keep : list
        ctypes objects the struct points into, kept alive with it.
    time_offset : float
        Added to the segment's time when a failure is reported (an op run ahead of its step).
    """

    component: object
    call: str
    fields: dict
    keep: list = field(default_factory=list)
    time_offset: float = 0.0


def library() -> Path:
    """The built kernel: ``_kernel`` with this interpreter's extension suffix."""
    for suffix in importlib.machinery.EXTENSION_SUFFIXES:
        path = HERE / f"_kernel{suffix}"
        if path.exists():
            return path
    raise RuntimeError(f"the compiled kernel _kernel is missing from {HERE}: reinstall the "
                       "package (`pip install .`, or `make` in a checkout)")


def _load():
    lib = ctypes.CDLL(str(library()))
    run = lib.kernel_run
    run.restype = ctypes.c_int
    run.argtypes = None  # arguments are passed as ready ctypes objects: no conversion per call
    return run


_run = None


def kernel_run():
    """The C function ``kernel_run``, loaded once."""
    global _run
    if _run is None:
        _run = _load()
    return _run


class Segment:
    """A run of consecutive :class:`Op` executed by one ``kernel_run`` call.

    Parameters
    ----------
    ops : list of Op
    values, snapshot : ctypes arrays of double
        The slot array, and the start-of-step copy (Jacobi; may equal ``values``).
    non_finite : callable
        ``non_finite(component, call, t) -> RunError`` naming the offending output.
    """

    def __init__(self, ops, values, snapshot, non_finite):
        self.ops = ops
        self.table = (OpStruct * len(ops))(*[OpStruct(**op.fields) for op in ops])
        self.values, self.snapshot = values, snapshot
        self.non_finite = non_finite
        self.failed, self.status = ctypes.c_int(0), ctypes.c_int(0)

    def closure(self):
        """``step(t)``: execute the ops at time t; raise :class:`RunError` on a failure."""
        run = kernel_run()
        table, count = self.table, ctypes.c_int(len(self.ops))
        values, snapshot = ctypes.byref(self.values), ctypes.byref(self.snapshot)
        failed, status = ctypes.byref(self.failed), ctypes.byref(self.status)
        now = ctypes.c_double(0.0)

        def step(t):
            now.value = t
            code = run(table, count, now, values, snapshot, failed, status)
            if code:
                raise self.failure(code, t)
        return step

    def failure(self, code: int, t: float):
        """The :class:`~cosim.engine.errors.RunError` of the op that failed at time t."""
        op = self.ops[self.failed.value]
        t = t + op.time_offset
        if code == KERNEL_STATUS:
            return op.component.fail(self.status.value, op.call, t)
        return self.non_finite(op.component, op.call, t)
