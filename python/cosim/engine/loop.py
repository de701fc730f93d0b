"""The compiled schedule of one run and the stepping loop (see :mod:`cosim.engine.master`).

Everything is resolved before the first step: one slot per signal in a single ctypes array,
FMU value references and buffers, and one closure per component and phase. The per-step path
then only calls closures: no dicts, no numpy on small vectors, no attribute lookups.
"""

from __future__ import annotations

import ctypes
import math
import sys
import time as wallclock
from dataclasses import replace
from operator import itemgetter

import numpy as np

from . import clock
from .errors import Interrupted, RunError
from .interrupts import interruption, is_signal
from .kernel import (
    OP_FMI3, OP_GET, OP_SET, OP_SNAPSHOT, OP_STEP, Op, Segment, WholeSteps, kernel_record,
    record_block, record_end,
)
from .memory import sample_buffer
from .recording import Recording

CHUNK = 1 << 14
"""Most steps per call into ``kernel_steps``: Python sees a Ctrl-C, and a sink takes the samples,
between two calls."""

FIRST_CHUNK = 1 << 16
"""Most steps of a run's first call into ``kernel_steps``. A sink is told that the loop starts
(an empty piece) just before it: what it then starts (the Parquet writer imports pyarrow, about
90 ms of Python) runs while the loop needs no Python, instead of holding the GIL the loop
waits for between two short calls."""


def _gather(indices):
    """A function returning the values at ``indices`` of a sequence, always as a tuple."""
    if not indices:
        return lambda values: ()
    if len(indices) == 1:
        i = indices[0]
        return lambda values: (values[i],)
    return itemgetter(*indices)


class Schedule:
    """The compiled schedule of one run: slots, buffers and closures.

    Parameters
    ----------
    master : cosim.engine.master.Master
        A master whose components are instantiated.
    """

    def __init__(self, master):
        self.master = master
        self.jacobi = master.algorithm == "jacobi"
        self._assign_slots()
        slots = [self.slot[key] for key in master.record]
        self.record_slots = (ctypes.c_long * max(1, len(slots)))(*slots)  # per recorded column
        self.width = len(slots)
        self.values = (ctypes.c_double * max(1, self.n_slots))()
        self.snapshot = (ctypes.c_double * max(1, self.n_slots))() if self.jacobi else None
        self._compile()

    def _needed(self) -> set[tuple[str, str]]:
        """Outputs that are connected or recorded: the only ones read from the FMUs."""
        return set(self.master.links.values()) | set(self.master.record)

    def _assign_slots(self) -> None:
        """One slot per output read; an FMU's early and late outputs are each contiguous.

        An FMU's early outputs are those a component evaluated before it consumes; the others,
        recorded ones too, are read with its late outputs, in one call after its inputs are
        set: an FMU then computes its outputs once a step (fmus/common/instance.c)."""
        master = self.master
        needed = self._needed()
        position = {name: i for i, name in enumerate(master.order)}
        self.slot, self.early, self.late = {}, {}, {}
        for component in master.components.values():
            name = component.name
            outputs = [o for o in component.outputs
                       if component.kind == "python" or (name, o) in needed]
            late = set(master.late_outputs(component))
            if component.kind == "python" or self.jacobi:
                early, rest = outputs, []
            elif name not in position:
                early, rest = outputs, []
            else:  # early: what is consumed before its evaluation; the rest once its inputs are set
                early = [o for o in outputs if o not in late and self._read_before(name, [o], position)]
                rest = [o for o in outputs if o not in early]
            if component.kind == "fmu":  # connected first: one contiguous range to check
                connected = set(master.links.values())
                early.sort(key=lambda o: (name, o) not in connected)
                rest.sort(key=lambda o: (name, o) not in connected)
            self.early[name], self.late[name] = early, rest
            for output in early + rest:
                self.slot[(name, output)] = len(self.slot)
        self.n_slots = len(self.slot)

    def _read_before(self, name: str, outputs, position) -> bool:
        """True when an output of ``name`` is consumed before ``name``'s phase-2 evaluation."""
        for (dst, _), (src, output) in self.master.links.items():
            if src == name and output in outputs and position.get(dst, -1) <= position[name]:
                return True
        return False

    # -- closures ---------------------------------------------------------------------------

    def _address(self, function) -> int:
        """The C address of a ctypes function."""
        return ctypes.cast(function, ctypes.c_void_p).value

    def _call(self, component, action: str) -> tuple[dict, str]:
        """The op fields (kind and function pointer) and the call's name of an FMU's
        ``get``, ``set`` or ``step``, in the FMI version of the FMU."""
        fmi3 = component.fmi_version == 3
        kind, function, fields = {
            "get": (OP_GET, component.get_real, ("getReal", "getFloat64")),
            "set": (OP_SET, component.set_real, ("setReal", "setFloat64")),
            "step": (OP_STEP, component.do_step, ("doStep", "doStep3")),
        }[action]
        return ({"kind": kind + (OP_FMI3 if fmi3 else 0), fields[fmi3]: self._address(function)},
                component.calls[action])

    def _connected_count(self, component, outputs) -> int:
        """How many of ``outputs`` are connected; _assign_slots puts them first."""
        connected = set(self.master.links.values())
        return sum((component.name, o) in connected for o in outputs)

    def _fmu_read(self, component, outputs) -> Op:
        """fmi2GetReal of ``outputs`` straight into their slots; connected ones must be finite."""
        vrs = (ctypes.c_uint * len(outputs))(*[component.vr(o) for o in outputs])
        call, name = self._call(component, "get")
        fields = dict(call, component=component.comp, vr=ctypes.addressof(vrs), n=len(outputs),
                      offset=self.slot[(component.name, outputs[0])],
                      check=self._connected_count(component, outputs))
        return Op(component, name, fields, [vrs])

    def _finite_check(self, component, outputs):
        """Gather of the connected ones among ``outputs`` (None when none is connected)."""
        connected = set(self.master.links.values())
        indices = [self.slot[(component.name, o)] for o in outputs if (component.name, o) in connected]
        if not indices:
            return None
        if indices == list(range(indices[0], indices[0] + len(indices))):
            return itemgetter(slice(indices[0], indices[-1] + 1))  # one C-level slice
        return _gather(indices)

    def _non_finite(self, component, call: str, t: float) -> RunError:
        """The :class:`RunError` naming the first connected output that is not finite."""
        connected = set(self.master.links.values())
        for output in component.outputs:
            key = (component.name, output)
            if key in connected and not math.isfinite(self.values[self.slot[key]]):
                value = self.values[self.slot[key]]
                return RunError(component.name, call, t, f"output {output} is {value}")
        return RunError(component.name, call, t, "an output is not finite")

    def _sources(self, component):
        """Slot indices of the connected inputs of a component, and the input names."""
        names = [i for i in component.inputs if (component.name, i) in self.master.links]
        return [self.slot[self.master.links[(component.name, i)]] for i in names], names

    def _fmu_evaluate(self, component) -> list:
        """Set the connected inputs, then read the late outputs (phase 2)."""
        indices, names = self._sources(component)
        late = self.late[component.name]
        reads = [self._fmu_read(component, late)] if late else []
        if not names:
            return reads
        vrs = (ctypes.c_uint * len(names))(*[component.vr(i) for i in names])
        keep = [vrs]
        call, name = self._call(component, "set")
        fields = dict(call, component=component.comp, vr=ctypes.addressof(vrs), n=len(names),
                      fromSnapshot=int(self.jacobi))
        if indices == list(range(indices[0], indices[0] + len(indices))):
            fields["offset"] = indices[0]  # consecutive sources: fmi2SetReal reads them in place
        else:
            gather = (ctypes.c_long * len(indices))(*indices)
            buffer = (ctypes.c_double * len(indices))()
            keep += [gather, buffer]
            fields.update(offset=-1, gather=ctypes.addressof(gather), buffer=ctypes.addressof(buffer))
        return [Op(component, name, fields, keep)] + reads

    def _python_step(self, component):
        """Closure: ``outputs = step(t, inputs)`` written into the component's slots."""
        indices, _ = self._sources(component)
        jacobi_reader = self.jacobi and component.direct_feedthrough
        source = self.snapshot if jacobi_reader else self.values
        gather = _gather(indices)
        values = self.values
        n_out = len(component.outputs)
        first = self.slot[(component.name, component.outputs[0])] if n_out else 0
        last = first + n_out
        step = component.function.step
        name = component.name
        checked = self._finite_check(component, component.outputs) or (lambda values: ())

        def evaluate(t):
            try:
                values[first:last] = step(t, gather(source))
            except BaseException as err:  # a user's component may raise anything, SystemExit too
                if isinstance(err, KeyboardInterrupt) and is_signal(err):
                    raise   # Ctrl-C or SIGTERM: the loop keeps the samples
                raise _python_failure(name, t, err, n_out) from err
            total = sum(checked(values))
            if total - total != 0.0:
                raise self._non_finite(component, "step", t)
        return evaluate

    def _fmu_advance(self, component) -> Op:
        """fmi2DoStep(t, period) (fmi3DoStep for an FMI 3.0 FMU)."""
        call, name = self._call(component, "step")
        fields = dict(call, component=component.comp, h=component.period * self.master.step)
        return Op(component, name, fields)

    def _compile(self) -> None:
        """Per residue of k modulo the periods' least common multiple: the list of closures
        for steps 1-2, and the list of fmi2DoStep closures for step 4."""
        master = self.master
        components = list(master.components.values())
        phase1, phase2, advance = [], [], []
        for c in components:
            if c.kind == "fmu" and self.early[c.name]:
                phase1.append((c, [self._fmu_read(c, self.early[c.name])]))
        for c in components:
            if c.kind == "python" and not c.direct_feedthrough:
                phase1.append((c, [self._python_step(c)]))
        if self.jacobi:
            phase1.append((None, [self._take_snapshot()]))
        for name in master.order:
            c = master.components[name]
            phase2.append((c, [self._python_step(c)] if c.kind == "python" else self._fmu_evaluate(c)))
        for c in components:
            if c.kind == "fmu":
                advance.append((c, [self._fmu_advance(c)]))
        self.cycle = math.lcm(*[c.period for c in components]) if components else 1
        residues = range(self.cycle)
        items = [self._due(phase1 + phase2, r) for r in residues]
        lead = [self._leading_ops(group) for group in items]
        # The FMU reads that open step k + 1 run in the same kernel call as step k's
        # fmi2DoStep calls; their failures are reported at t_k + h.
        first = self._fuse(lead[0])
        self.evaluate_first = None
        if master.initialization == "zero":  # step 0 without the snapshot: every input reads 0.0
            items0 = [item for item in items[0] if not _is_snapshot(item)]
            lead0 = self._leading_ops(items0)
            first = self._fuse(lead0)
            self.evaluate_first = _closures(self._fuse(items0[len(lead0):]))
        evaluate = [self._fuse(group[len(lead[r]):]) for r, group in enumerate(items)]
        advance = [self._fuse(self._due(advance, r) + [replace(op, time_offset=master.step)
                                                      for op in lead[(r + 1) % self.cycle]])
                   for r in residues]
        self.first = _closures(first)
        self.evaluate = [_closures(parts) for parts in evaluate]
        self.advance = [_closures(parts) for parts in advance]
        self.times = None  # a clock other than t0 + k h: the table of t_k, and the doStep ops
        if master.clock != "product":
            self.times = clock.times(master.clock, master.start, master.step,
                                     master.n_steps + 1 + max(c.period for c in components))
            self.step_fields = clock.step_fields(master.clock, advance)
        self.whole = WholeSteps(_only_segment(first), [_only_segment(p) for p in evaluate],
                                [_only_segment(p) for p in advance], self.values,
                                self.snapshot if self.jacobi else self.values, master.start,
                                master.step, master.n_steps, master.record_every, self.record_slots)

    def _due(self, ops, r):
        """The ops and closures of components due at residue ``r`` (None marks the snapshot)."""
        return [op for c, group in ops if c is None or r % c.period == 0 for op in group]

    @staticmethod
    def _leading_ops(items) -> list:
        """The FMU ops before the first Python closure."""
        lead = []
        for item in items:
            if not isinstance(item, Op):
                break
            lead.append(item)
        return lead

    def _take_snapshot(self) -> Op:
        """Copy the slot array (Jacobi: inputs read the start-of-step values)."""
        return Op(None, "snapshot", dict(kind=OP_SNAPSHOT, offset=self.n_slots))

    def _fuse(self, items) -> list:
        """One residue's parts: each run of consecutive FMU ops becomes one :class:`Segment`
        (one kernel call); Python closures stay as they are."""
        parts, run = [], []
        snapshot = self.snapshot if self.jacobi else self.values
        for item in items + [None]:
            if isinstance(item, Op):
                run.append(item)
                continue
            if run:
                parts.append(Segment(run, self.values, snapshot, self._non_finite))
                run = []
            if item is not None:
                parts.append(item)
        return parts

    # -- the loop ---------------------------------------------------------------------------

    def execute(self, progress: bool, sink=None) -> Recording:
        """Run the loop; a :class:`RunError` ends it with the samples recorded so far.
        ``sink(time, columns)``, if given, takes the samples as they are recorded, in pieces
        (``columns``: one row per recorded variable), between two calls of the C loop and the
        last rows when it ends; an all-FMU loop gives it an empty piece as it starts
        (:data:`FIRST_CHUNK`)."""
        master = self.master
        n, every = master.n_steps, master.record_every
        rows = n // every + 1 + (1 if n % every else 0)
        self.data = sample_buffer(self.width, rows)  # column by column: data[j] is column j
        self.block = record_block(self.width)
        self.whole.plan.rows, self.whole.plan.block = rows, ctypes.addressof(self.block)
        sample_k = np.append(np.arange(0, n + 1, every), [n] if n % every else [])
        self.sample_time = (master.start + sample_k * master.step if self.times is None
                            else self.times[sample_k.astype(int)])
        self.sink, self.sent = sink, 0
        self.row = 0
        self.k = 0
        bar = _progress_bar(n, progress)
        began = wallclock.perf_counter()
        error = None
        try:
            chunk = max(1, n // 200) if bar is not None else n + 1
            for first in range(0, n + 1, chunk):
                self._steps(first, min(first + chunk, n + 1))
                if bar is not None:
                    bar.update(min(first + chunk, n + 1) - first)
        except RunError as err:
            error = err
        except KeyboardInterrupt as err:
            t = master.start + self.k * master.step if self.times is None else self.times[self.k]
            error = Interrupted("master", "run", float(t), interruption(err))
        finally:
            if bar is not None:
                bar.close()
        record_end(self.block, self.width, self.data, self.row)
        if self.sink is not None and self.row > self.sent:  # the last rows, the gathering block's
            self.sink(self.sample_time[self.sent:self.row], self.data[:, self.sent:self.row])
            self.sent = self.row
        wall = wallclock.perf_counter() - began
        rec = self.data[:, : self.row].T  # rows of samples, each column contiguous
        return Recording(self.sample_time[: self.row], master.record_names, rec, error, wall,
                         min(self.k, n))

    def _send(self) -> None:
        """The samples the C loop has put into their columns since the last call, to the sink
        (the last rows wait in the gathering block)."""
        done = self.row - self.row % (len(self.block) // max(1, self.width))
        if self.sink is not None and done > self.sent:
            self.sink(self.sample_time[self.sent:done], self.data[:, self.sent:done])
            self.sent = done

    def _steps(self, first: int, end: int) -> None:
        """Base steps ``first`` .. ``end - 1`` (the last one, k = n, without fmi2DoStep):
        in C where only FMUs are due, one by one in Python otherwise."""
        if self.whole.any and self.times is None:
            self._whole_steps(first, end)
        else:
            self._python_steps(first, end)

    def _whole_steps(self, first: int, end: int) -> None:
        """Stretches of FMU-only steps in ``kernel_steps``, each other step in Python."""
        whole, base, evaluate = self.whole, self.data.ctypes.data, self.whole.segments[1]
        k = first
        if k == 0 and self.evaluate_first is not None:
            self._python_steps(0, 1)
            k = 1
        stretch = CHUNK
        if first == 0 and self.sink is not None:
            self.sink(self.sample_time[:0], self.data[:, :0])
            stretch = FIRST_CHUNK
        while k < end:
            try:
                k, self.row = whole.run(base, k, self.row, min(end, k + stretch))
            except RunError:
                self.k, self.row = whole.at.k, whole.at.row
                raise
            self.k, stretch = k, CHUNK
            self._send()
            if k < end and evaluate[k % self.cycle] is WholeSteps.PYTHON:
                self._python_steps(k, k + 1)  # keeps self.k and self.row, also on a failure
                k += 1
        self.k = k

    def _python_steps(self, first: int, end: int) -> None:
        """Base steps ``first`` .. ``end - 1``, each through the Python closures."""
        master = self.master
        t0, h, n, every = master.start, master.step, master.n_steps, master.record_every
        evaluate, advance, cycle = self.evaluate, self.advance, self.cycle
        values, slots, width = self.values, self.record_slots, ctypes.c_long(self.width)
        data, record = ctypes.c_void_p(self.data.ctypes.data), kernel_record()
        rows, block = ctypes.c_long(self.data.shape[1]), self.block
        row = self.row
        k = first
        try:
            for k in range(first, end):
                t = t0 + k * h if self.times is None else float(self.times[k])
                if k == 0:
                    for op in self.first:
                        op(t)
                for op in (self.evaluate_first if k == 0 and self.evaluate_first is not None
                           else evaluate[k % cycle]):
                    op(t)
                if k % every == 0 or k == n:
                    record(values, slots, width, data, row, rows, block)  # row `row` of each column
                    row += 1
                if k == n:
                    break
                if self.times is not None:
                    clock.set_steps(self.step_fields[k % cycle], self.times, k)
                for op in advance[k % cycle]:
                    op(t)
            else:
                k = end
        finally:
            self.row = row
            self.k = k


def _is_snapshot(item) -> bool:
    """True for the Jacobi snapshot op."""
    return isinstance(item, Op) and item.fields.get("kind") == OP_SNAPSHOT


def _closures(parts) -> list:
    """The per-step closures of a residue's parts."""
    return [part.closure() if isinstance(part, Segment) else part for part in parts]


def _only_segment(parts):
    """The one Segment of FMU-only parts, None for no part, ``WholeSteps.PYTHON`` when a
    Python closure is among them."""
    if not parts:
        return None
    if len(parts) == 1 and isinstance(parts[0], Segment):
        return parts[0]
    return WholeSteps.PYTHON


def _python_failure(name, t, err, n_out) -> RunError:
    """The :class:`RunError` of a Python component's failed step."""
    if isinstance(err, (TypeError, ValueError)) and "same size" in str(err):
        return RunError(name, "step", t, f"returned the wrong number of outputs (expected {n_out})")
    return RunError(name, "step", t, f"{type(err).__name__}: {err}" if str(err) else type(err).__name__)


def _progress_bar(n: int, enabled: bool):
    """A tqdm bar on stderr, or None."""
    if not enabled:
        return None
    from tqdm import tqdm
    return tqdm(total=n + 1, unit="step", leave=False, file=sys.stderr)
