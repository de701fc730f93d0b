"""The co-simulation master: connection graph, evaluation order, and the stepping loop.

The master knows FMI and time, nothing of what the components model. At each base step t_k (Gauss-Seidel):

1. each FMU due at k gives the outputs that do not depend on its inputs, then each Python
   component without direct feedthrough is stepped (it is a source of its outputs at t_k; its
   inputs are the values at that moment: the FMUs' outputs just read, other signals as held
   from t_(k-1));
2. in the topological order of the direct-feedthrough dependencies, each component due at k
   takes its inputs from the connected outputs and gives its feedthrough outputs (an FMU:
   ``fmi2SetReal`` then ``fmi2GetReal`` at the same instant; Python: ``step(t_k, u)``);
3. the sample is recorded;
4. each FMU due at k advances with ``fmi2DoStep(t_k, period)``.

At the final time steps 1-3 are done once more, so the last sample is recorded. Components
not due at k hold their outputs (zero-order hold). With ``algorithm="jacobi"`` every component
reads the outputs as they were at the start of the step (after step 1: the FMUs' outputs as
they are at t_k, and the Python sources' outputs at t_k), so each direct-feedthrough link adds
one step of delay, as in libcosim and Maestro.

Performance: the schedule is compiled before the run. All signal values live in one ctypes
array; every FMU call is described once as an op (value references, slots, function pointer),
and each run of consecutive FMU ops between two Python components is executed by one call
into the compiled kernel (``kernel.c``): per step of a loop of three FMUs around two Python
components, two calls into C and the two Python step functions. The fmi2DoStep calls of step k and the reads that open step k + 1 share
one kernel call. Wherever no Python component is due, whole steps (evaluation, sample, advance)
run in the kernel, many at a time (``kernel_steps``): an all-FMU scenario returns to Python only
at the end, at a failure, and every 65536 steps (so that Ctrl-C is seen). FMI 3.0 FMUs
(:mod:`cosim.engine.fmu3`) are the same ops with the FMI 3.0 calls.
"""

from __future__ import annotations

import math

import numpy as np

from .errors import Interrupted, RunError, ScenarioError
from . import initialization as initial
from .interrupts import interruption
from .loop import Schedule
from .recording import Recording
from .settings import array_elements

__all__ = ["ALGORITHMS", "Master", "count_steps", "split_name", "variables_named", "whole_steps"]

ALGORITHMS = ("gauss-seidel", "jacobi")
MAX_STEPS = 10**9
"""Most base steps in a run (about three hours at 10 us per step)."""
TIME_RESOLUTION = 1e-6
"""Largest spacing of doubles near the run's times, as a share of the base step (so that
t_k = start + k step is exact to a millionth of a step)."""
STEP_TOLERANCE = 1e-9
"""How far a time span may be from a whole number of base steps, relative to the larger of
the span and the step (rounding of decimal times such as 0.1)."""
MAX_RECORD_BYTES = 4 * 2**30
"""Largest sample array a run may keep in memory."""


def split_name(text: str) -> tuple[str, str]:
    """``"plant.q[1]"`` -> ``("plant", "q[1]")``; the component name is up to the first dot."""
    component, dot, variable = text.strip().partition(".")
    if not dot or not component or not variable:
        raise ValueError(f"'{text}' is not of the form component.variable")
    return component, variable


def whole_steps(span: float, step: float) -> int | None:
    """``span / step`` when ``span`` is a whole number of steps, to a relative 1e-9 of the
    larger of the two; None when it is not."""
    n = round(span / step)
    return n if abs(n * step - span) <= STEP_TOLERANCE * max(abs(span), step) else None


def variables_named(components: dict, text: str, side: str, where: str) -> tuple[str, list[str]]:
    """The component and the scalar variables that ``text`` names among its ``side``
    (``"inputs"`` or ``"outputs"``): ``plant.q[1]`` itself, or ``plant.q[1]``, ``plant.q[2]`` for
    the array ``plant.q``.

    Raises
    ------
    ScenarioError
        ``text`` is not ``component.variable``, or names no component or no such variable.
    """
    try:
        name, variable = split_name(text)
    except ValueError as err:
        raise ScenarioError(where, str(err)) from None
    component = components.get(name)
    if component is None:
        raise ScenarioError(where, f"no component '{name}' (in {text})")
    names = getattr(component, side)
    found = [variable] if variable in names else array_elements(variable, names)
    if not found:
        raise ScenarioError(where, f"{name} has no {side[:-1]} '{variable}' "
                                   f"(its {side}: {', '.join(names) or 'none'})")
    return name, found


def count_steps(start: float, stop: float, step: float) -> int:
    """Number of base steps in [start, stop]; ``stop - start`` must be a multiple of ``step``."""
    if not (math.isfinite(start) and math.isfinite(stop) and math.isfinite(step)):
        raise ScenarioError("time", "start, stop and step must be finite")
    if step <= 0:
        raise ScenarioError("time.step", f"must be > 0, got {step}")
    if stop <= start:
        raise ScenarioError("time.stop", f"must be after start ({start}), got {stop}")
    ratio = (stop - start) / step
    if not ratio <= MAX_STEPS:  # also an infinite ratio (stop 1e308, step 5e-324)
        raise ScenarioError("time.step", f"{step:g} s gives {ratio:.3g} steps from {start:g} to "
                                         f"{stop:g} s, more than {MAX_STEPS:.0e}")
    resolution = math.ulp(max(abs(start), abs(stop)))
    if resolution > TIME_RESOLUTION * step:
        raise ScenarioError("time.step", f"{step:g} s is too small for times near {max(abs(start), abs(stop)):g} s, "
                                         f"where a double resolves {resolution:.3g} s (at most "
                                         f"{TIME_RESOLUTION:g} of the step): shift the time span towards 0")
    n = whole_steps(stop - start, step)
    if n is None:
        raise ScenarioError("time.stop", f"stop - start = {stop - start} is not a multiple of "
                                         f"the step {step}")
    return n


class Master:
    """A fixed-step co-simulation of connected components.

    Parameters
    ----------
    components : list
        :class:`~cosim.engine.fmu_base.FmuComponent` and :class:`~cosim.engine.python_component.PythonComponent`
        instances, each with ``period`` as a multiple of ``step``.
    connections : list of (str, str) or (str, str, str)
        Scalar links ``("plant.q[1]", "controller.q[1]")``, source output first; an optional
        third item names the link in error messages (default ``connections[i]``).
    start, stop, step : float
        Time span and base step, s.
    algorithm : {"gauss-seidel", "jacobi"}
        Ordering within a step (see the module docstring).
    record : list of str, optional
        Outputs to record (default: every output of every component).
    record_every : int
        Record every this many base steps (the final sample is always recorded).
    initialization : {"start", "propagate", "zero"}
        What connected inputs hold in the first step (:mod:`cosim.engine.initialization`).
    clock : {"product", "nanoseconds", "sum"}
        How t_k is computed (:mod:`cosim.engine.clock`).

    Raises
    ------
    ScenarioError
        Unknown variables, an input connected twice, an unconnected Python input, a unit
        mismatch, or a cycle of direct-feedthrough dependencies (named variable by variable).
    """

    def __init__(self, components, connections, start, stop, step, algorithm="gauss-seidel",
                 record=None, record_every=1, initialization="start", clock="product"):
        if algorithm not in ALGORITHMS:
            raise ScenarioError("algorithm", f"must be one of {', '.join(ALGORITHMS)}")
        initial.check(initialization, algorithm)
        self.initialization = initialization
        self.clock = clock
        self.components = {}
        for component in components:
            if component.name in self.components:
                raise ScenarioError(f"components.{component.name}", "name used twice")
            if not isinstance(component.period, int) or component.period < 1:
                raise ScenarioError(f"components.{component.name}.period",
                                    "must be a positive multiple of the base step")
            self.components[component.name] = component
        self.start, self.stop, self.step = float(start), float(stop), float(step)
        self.n_steps = count_steps(self.start, self.stop, self.step)
        self.algorithm = algorithm
        if not isinstance(record_every, int) or record_every < 1:
            raise ScenarioError("record.interval", "must be a positive multiple of the base step")
        self.record_every = record_every
        self.links = self._resolve(connections)
        self._check_python_inputs()
        self.record = self._resolve_record(record)
        self._check_record_size()
        self.depends = self._effective_dependencies()
        self._refuse_cycles()
        self.order = self._order()

    def _check_record_size(self) -> None:
        """Refuse a run whose samples would not fit in memory: the loop keeps one column per
        recorded signal (``record.variables``, every output by default)."""
        columns = max(1, len(self.record))
        rows = self.n_steps // self.record_every + 2
        need = 8.0 * rows * columns
        if need > MAX_RECORD_BYTES:
            raise ScenarioError("record.interval", f"{rows:.3g} samples of {columns} signals need "
                                f"{need / 2**30:.3g} GiB (at most {MAX_RECORD_BYTES / 2**30:g}): "
                                "record less often, or use a larger time.step")

    # -- graph -------------------------------------------------------------------------------

    def _resolve(self, connections) -> dict[tuple[str, str], tuple[str, str]]:
        """Input -> connected output, checked for existence, uniqueness and units."""
        links = {}
        for i, connection in enumerate(connections):
            src_text, dst_text = connection[0], connection[1]
            where = connection[2] if len(connection) > 2 else f"connections[{i}]"
            src = self._variable(where, src_text, "outputs")
            dst = self._variable(where, dst_text, "inputs")
            if dst in links:
                raise ScenarioError(where, f"{dst_text} is already connected to "
                                           f"{'.'.join(links[dst])}")
            src_unit = self.components[src[0]].units.get(src[1], "")
            dst_unit = self.components[dst[0]].units.get(dst[1], "")
            if src_unit and dst_unit and src_unit != dst_unit:
                raise ScenarioError(where, f"unit mismatch: {src_text} is in {src_unit}, "
                                           f"{dst_text} in {dst_unit}")
            links[dst] = src
        return links

    def _variable(self, where: str, text: str, side: str) -> tuple[str, str]:
        """Check that ``text`` names one scalar output (or input) of a known component."""
        name, found = variables_named(self.components, text, side, where)
        variable = split_name(text)[1]
        if found != [variable]:
            raise ScenarioError(where, f"{text} is an array: name one element ({name}.{found[0]}, ...)")
        return name, variable

    def _check_python_inputs(self) -> None:
        """Every input of a Python component must be connected (an FMU keeps its start value)."""
        for component in self.components.values():
            if component.kind != "python":
                continue
            missing = [v for v in component.inputs if (component.name, v) not in self.links]
            if missing:
                raise ScenarioError(f"components.{component.name}",
                                    f"input(s) not connected: {', '.join(missing)}")

    def _resolve_record(self, record) -> list[tuple[str, str]]:
        """The outputs to record, as (component, variable)."""
        if record is None:
            return [(c.name, v) for c in self.components.values() for v in c.outputs]
        resolved = []
        for i, text in enumerate(record):
            item = self._variable(f"record.variables[{i}]", text, "outputs")
            if item not in resolved:
                resolved.append(item)
        return resolved

    def _effective_dependencies(self) -> dict[tuple[str, str], list[tuple[str, str]]]:
        """Variable graph: each output -> the connected inputs it depends on; input -> source."""
        graph = {}
        for component in self.components.values():
            for output in component.outputs:
                graph[(component.name, output)] = [
                    (component.name, i) for i in component.inputs
                    if i in component.depends[output] and (component.name, i) in self.links]
        for dst, src in self.links.items():
            graph[dst] = [src]
        return graph

    def _refuse_cycles(self) -> None:
        """Refuse an algebraic loop, naming its variables in the direction of the data flow."""
        state = {}
        for root in self.depends:
            if root in state:
                continue
            stack = [(root, iter(self.depends[root]))]
            state[root] = "open"
            path = [root]
            while stack:
                node, children = stack[-1]
                child = next(children, None)
                if child is None:
                    state[node] = "done"
                    stack.pop()
                    path.pop()
                elif state.get(child) == "open":
                    cycle = path[path.index(child):] + [child]
                    names = " -> ".join(".".join(v) for v in reversed(cycle))
                    raise ScenarioError("connections", f"algebraic loop (every link is direct "
                                                       f"feedthrough): {names}")
                elif child not in state:
                    state[child] = "open"
                    path.append(child)
                    stack.append((child, iter(self.depends.get(child, ()))))

    def late_outputs(self, component) -> list[str]:
        """Outputs that depend on a connected input of the same component."""
        return [o for o in component.outputs if self.depends[(component.name, o)]]

    def _order(self) -> list[str]:
        """Phase-2 components in topological order of feedthrough links (declaration order
        breaks ties)."""
        late = {name: set(c.outputs if c.kind == "python" else self.late_outputs(c))
                for name, c in self.components.items()}
        members = [c.name for c in self.components.values()
                   if (c.kind == "fmu" and any((c.name, i) in self.links for i in c.inputs))
                   or (c.kind == "python" and c.direct_feedthrough)]
        before = {name: set() for name in members}
        for (dst, _), (src, output) in self.links.items():
            if dst in before and src in before and src != dst and output in late[src]:
                before[dst].add(src)
        order = []
        while len(order) < len(members):
            ready = [m for m in members if m not in order and before[m] <= set(order)]
            if not ready:
                stuck = [m for m in members if m not in order]
                raise ScenarioError("connections", "components " + ", ".join(stuck) + " feed "
                                    "each other through different outputs; splitting an FMU's "
                                    "evaluation is not supported")
            order.append(ready[0])
        return order

    # -- run ---------------------------------------------------------------------------------

    def run(self, progress: bool = False, sink=None) -> Recording:
        """Instantiate, step to ``stop`` and return the recorded samples.

        A :class:`RunError` does not propagate: the returned :class:`Recording` holds the samples
        recorded up to the failure and the error.

        Parameters
        ----------
        progress : bool
            Show a tqdm progress bar on stderr.
        sink : callable, optional
            ``sink(time, columns)`` takes the samples while the loop runs
            (:meth:`cosim.engine.loop.Schedule.execute`).
        """
        try:
            passes = self.initialization == "propagate"  # in initialization mode
            for component in self.components.values():
                if component.kind == "fmu":
                    component.instantiate(self.start, leave_initialization=not passes)
                else:
                    component.instantiate(self.start, component.period * self.step)
            if passes:
                initial.propagate(self)
                for component in self.components.values():
                    if component.kind == "fmu":
                        component.leave_initialization(self.start)
            plan = Schedule(self)
        except ScenarioError:
            self.close()
            raise
        except RunError as err:
            self.close()
            return Recording(np.zeros(0), self.record_names, np.zeros((0, len(self.record))), err)
        except KeyboardInterrupt as err:  # Ctrl-C or SIGTERM while the FMUs load
            self.close()
            failure = Interrupted("master", "start", self.start, interruption(err))
            return Recording(np.zeros(0), self.record_names, np.zeros((0, len(self.record))), failure)
        except BaseException:
            self.close()
            raise
        try:
            return plan.execute(progress, sink)
        finally:
            self.close()

    @property
    def record_names(self) -> list[str]:
        """Recorded variables as ``component.variable``."""
        return [f"{c}.{v}" for c, v in self.record]

    def close(self) -> None:
        """Release every component."""
        for component in self.components.values():
            component.close()
