"""What the master does between the FMUs' initialization and the first step (``initialization:``).

Co-simulation masters differ in what a connected input holds when the first step is taken;
a scenario reproduces each with its top-level ``initialization`` field:

``start`` (default)
    Nothing: each input keeps its start value until the first step sets it (Gauss-Seidel:
    from the output evaluated within the step; Jacobi: from the outputs read at t_0, which the
    FMUs computed with their inputs at the start values).
``propagate``
    The initial outputs are passed through the connections in initialization mode: as many
    passes as there are FMUs, each reading every output and then setting every connected
    input, then every FMU leaves initialization mode (libcosim's initialization). For
    connections without a cycle the inputs then hold the values their sources settle to.
``zero``
    Every connected input is 0.0 in the first step (FMPy's SSP simulation; algorithm jacobi
    only); from the second step on, the inputs are the outputs read at the start of the step.

The passes involve FMUs only: a Python component's outputs exist once it has stepped.
``cosim export-maestro`` writes the scenario's initialization into Maestro's specification;
docs/guide/importers.md says what each importer does.
"""

from __future__ import annotations

from .errors import RunError, ScenarioError

MODES = ("start", "propagate", "zero")


def check(mode: str, algorithm: str) -> None:
    """Refuse an unknown mode and ``zero`` with Gauss-Seidel."""
    if mode not in MODES:
        raise ScenarioError("initialization", f"must be one of {', '.join(MODES)}, got '{mode}'")
    if mode == "zero" and algorithm != "jacobi":
        raise ScenarioError("initialization", "zero needs algorithm: jacobi (the first step's "
                                              "inputs are 0.0, not outputs read within the step)")


def propagate(master) -> None:
    """The passes of ``initialization: propagate`` at t_0, the FMUs in initialization mode.

    Raises
    ------
    RunError
        An FMU call failed.
    """
    fmus = [c for c in master.components.values() if c.kind == "fmu"]
    for _ in fmus:
        values = {}
        for component in fmus:
            values.update(_read(component, master.start))
        for component in fmus:
            _write(component, master, values)


def _read(component, t0: float) -> dict[tuple[str, str], float]:
    """Every output of an FMU at t_0."""
    vrs = [component.vr(o) for o in component.outputs]
    if not vrs:
        return {}
    slave = component.slave
    try:
        got = slave.getReal(vrs) if component.fmi_version == 2 else slave.getFloat64(vrs)
    except Exception as err:  # fmpy raises its own exception class on an FMI error status
        raise RunError(component.name, component.calls["get"], t0, component.last_log() or str(err)) from None
    return {(component.name, o): float(v) for o, v in zip(component.outputs, got)}


def _write(component, master, values) -> None:
    """Set the connected inputs of an FMU from ``values`` (outputs not read keep the input)."""
    pairs = [(i, values[master.links[(component.name, i)]]) for i in component.inputs
             if (component.name, i) in master.links and master.links[(component.name, i)] in values]
    if not pairs:
        return
    vrs = [component.vr(i) for i, _ in pairs]
    numbers = [v for _, v in pairs]
    slave = component.slave
    try:
        if component.fmi_version == 2:
            slave.setReal(vrs, numbers)
        else:
            slave.setFloat64(vrs, numbers)
    except Exception as err:  # fmpy raises its own exception class on an FMI error status
        raise RunError(component.name, component.calls["set"], master.start,
                       component.last_log() or str(err)) from None
