"""The compiled part of the engine (the extension ``cosim.engine._kernel``, built with the
package by its build backend; see ``setup.py``): the inner loop of FMU calls (``kernel.c``) and
the time series' text (``text.c``, :func:`csv_rows`).

:mod:`cosim.engine.loop` describes every FMU call of a step as an :class:`Op`; each run of
consecutive ops between two Python components becomes one :class:`Segment`, one call into C.
"""

from __future__ import annotations

import ctypes
import importlib.machinery
from collections import deque
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

from .errors import RunError

HERE = Path(__file__).parent

OP_GET, OP_SET, OP_STEP, OP_SNAPSHOT = 0, 1, 2, 3
OP_FMI3 = 4
"""Added to OP_GET, OP_SET or OP_STEP: the FMI 3.0 call (fmi3GetFloat64, ...)."""
KERNEL_STATUS, KERNEL_NON_FINITE, KERNEL_TERMINATE = 1, 2, 3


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
        ("getFloat64", ctypes.c_void_p),
        ("setFloat64", ctypes.c_void_p),
        ("doStep3", ctypes.c_void_p),
    ]


@dataclass
class Op:
    """One FMU call of a step: what to call, on which slots, and how to name a failure.

    Attributes
    ----------
    component : cosim.engine.fmu_base.FmuComponent or None
        The FMU (None for the Jacobi snapshot).
    call : str
        ``fmi2GetReal``, ``fmi2SetReal``, ``fmi2DoStep`` (or their FMI 3.0 twins
        ``fmi3GetFloat64``, ``fmi3SetFloat64``, ``fmi3DoStep``) or ``snapshot``.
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


_functions = {}


def _function(name: str):
    """A C function of the kernel, loaded once; its arguments are passed as ready ctypes
    objects (no conversion per call)."""
    if name not in _functions:
        function = getattr(ctypes.CDLL(str(library())), name)
        function.restype = ctypes.c_int
        function.argtypes = None
        _functions[name] = function
    return _functions[name]


def csv_rows(time, data, rows: int = 2048, threads: int = 2):
    """CSV text of ``time`` and the rows of ``data`` (C-contiguous float64 arrays), ``rows``
    rows at a time, as bytes: each number as ``"%.17g"`` writes it (``text.c``). ``threads``
    format pieces side by side (the C function runs without the GIL); they come in order.

    Examples
    --------
    >>> import numpy as np
    >>> b"".join(csv_rows(np.array([0.0, 0.001]), np.array([[1.0, 1e-05], [-0.1, float("nan")]])))
    b'0,1,1.0000000000000001e-05\\n0.001,-0.10000000000000001,nan\\n'
    """
    function = _function("text_csv_rows")
    function.restype = ctypes.c_size_t
    n, columns = data.shape
    _function("text_init")()
    longest = _function("text_max")()  # the longest text of one number, bytes
    buffers = [ctypes.create_string_buffer(max(1, rows * (columns + 1) * (longest + 1)))
               for _ in range(2 * threads)]

    def piece(index: int) -> bytes:
        first, buffer = index * rows, buffers[index % len(buffers)]
        size = function(ctypes.c_void_p(time.ctypes.data + 8 * first),
                        ctypes.c_void_p(data.ctypes.data + 8 * columns * first),
                        ctypes.c_long(min(rows, n - first)), ctypes.c_long(columns), buffer)
        return ctypes.string_at(buffer, size)

    pieces = range(-(-n // rows))
    if threads < 2 or len(pieces) < 2:
        yield from map(piece, pieces)
        return
    with ThreadPoolExecutor(threads) as pool:  # at most len(buffers) pieces in flight
        pending = deque(pool.submit(piece, i) for i in pieces[:len(buffers)])
        for index in pieces[len(buffers):]:
            done = pending.popleft().result()
            pending.append(pool.submit(piece, index))  # reuses the buffer of the piece done
            yield done
        while pending:
            yield pending.popleft().result()


def kernel_record():
    """The C function ``kernel_record(values, slots, width, data, row)``: one sample, the
    recorded slots gathered into row ``row`` (a Python int) of ``data``; the other arguments
    as ctypes objects."""
    return _function("kernel_record")


def kernel_run():
    """The C function ``kernel_run``: one run of ops."""
    return _function("kernel_run")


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

    def failure(self, code: int, t: float, failed: int | None = None, status: int | None = None):
        """The :class:`~cosim.engine.errors.RunError` of the op that failed at time t (by
        default the op and status the last ``kernel_run`` of this segment reported)."""
        op = self.ops[self.failed.value if failed is None else failed]
        status = self.status.value if status is None else status
        t = t + op.time_offset
        if code == KERNEL_STATUS:
            return op.component.fail(status, op.call, t)
        if code == KERNEL_TERMINATE:
            return RunError(op.component.name, op.call, t, "the FMU asked to terminate the "
                            f"simulation{': ' + op.component.last_log() if op.component.last_log() else ''}")
        return self.non_finite(op.component, op.call, t)


class TableStruct(ctypes.Structure):
    """The C ``Table`` of kernel.c: a segment's ops (count -1: the step is Python's)."""

    _fields_ = [("ops", ctypes.c_void_p), ("count", ctypes.c_int)]


class PlanStruct(ctypes.Structure):
    """The C ``Plan`` of kernel.c, field for field."""

    _fields_ = [
        ("cycle", ctypes.c_long),
        ("evaluate", ctypes.c_void_p),
        ("advance", ctypes.c_void_p),
        ("first", TableStruct),
        ("t0", ctypes.c_double),
        ("h", ctypes.c_double),
        ("n", ctypes.c_long),
        ("every", ctypes.c_long),
        ("values", ctypes.c_void_p),
        ("snapshot", ctypes.c_void_p),
        ("data", ctypes.c_void_p),
        ("width", ctypes.c_long),
        ("record", ctypes.c_void_p),
    ]


class ProgressStruct(ctypes.Structure):
    """The C ``Progress`` of kernel.c."""

    _fields_ = [("k", ctypes.c_long), ("row", ctypes.c_long), ("phase", ctypes.c_int),
                ("failed", ctypes.c_int), ("status", ctypes.c_int)]


def _table(segment) -> TableStruct:
    """The table of one Segment (None: no op)."""
    if segment is None:
        return TableStruct(None, 0)
    return TableStruct(ctypes.addressof(segment.table), len(segment.ops))


PYTHON_STEP = TableStruct(None, -1)


class WholeSteps:
    """Whole steps in C (``kernel_steps``): every step at which no Python component is due.

    Parameters
    ----------
    first : Segment or None
        The reads that open step 0.
    evaluate : list
        Per residue of k modulo the cycle: the one Segment of steps 1-2 (None: no op), or
        ``PYTHON`` when a Python component is due (the step then runs in Python).
    advance : list of Segment or None
        Per residue: step 4 and the next step's leading reads.
    values, snapshot : ctypes arrays of double
    t0, h : float
    n, every : int
        The last step; the recording interval in steps.
    record : ctypes array of long
        The slot of each recorded value, in the recording's order.
    """

    PYTHON = object()

    def __init__(self, first, evaluate, advance, values, snapshot, t0, h, n, every, record):
        self.segments = (first, evaluate, advance)
        cycle = len(evaluate)
        self.evaluate = (TableStruct * cycle)(*[PYTHON_STEP if s is self.PYTHON else _table(s)
                                                for s in evaluate])
        self.advance = (TableStruct * cycle)(*[_table(s) for s in advance])
        self.plan = PlanStruct(cycle=cycle, evaluate=ctypes.addressof(self.evaluate),
                               advance=ctypes.addressof(self.advance), first=_table(first),
                               t0=t0, h=h, n=n, every=every, values=ctypes.addressof(values),
                               snapshot=ctypes.addressof(snapshot), width=len(record),
                               record=ctypes.addressof(record))
        self.record = record
        self.at = ProgressStruct()
        self.t0, self.h = t0, h
        self.steps = _function("kernel_steps")
        self.any = any(s is not self.PYTHON for s in evaluate)

    def run(self, data: int, k: int, row: int, end: int) -> tuple[int, int]:
        """Steps from ``k`` up to ``end`` (excluded) or the first Python step, samples written
        from ``row`` into the array at address ``data``; returns (next step, rows written).

        Raises
        ------
        RunError
            An FMU call failed or a connected output is not finite; ``self.at`` then holds the
            failing step and the rows written before it.
        """
        self.plan.data = data
        self.at.k, self.at.row = k, row
        code = self.steps(ctypes.byref(self.plan), ctypes.c_long(end), ctypes.byref(self.at))
        if code:
            raise self._failure(code)
        return self.at.k, self.at.row

    def _failure(self, code: int):
        """The RunError of the op that failed at step ``self.at.k``."""
        at = self.at
        first, evaluate, advance = self.segments
        cycle = len(evaluate)
        segment = (first, evaluate[at.k % cycle], advance[at.k % cycle])[at.phase]
        return segment.failure(code, self.t0 + at.k * self.h, at.failed, at.status)
