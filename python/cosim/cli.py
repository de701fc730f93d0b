"""The ``cosim`` command: the one place that knows all three layers.

``run``, ``validate``, ``info``, ``schema`` and ``plot`` are the engine's (:mod:`cosim.engine`);
``compare`` is the paper's application (:mod:`cosim.aftc`); ``verify``, ``sweep`` and
``report`` are the verification layer's (:mod:`cosim.verify`); ``examples`` and ``fmu`` show
what the installed package ships (:mod:`cosim.examples`). A scenario argument may be the name
of a shipped scenario (``cosim run section5``).

Exit codes: 0 success, 1 the run failed (an interrupted loop included: its samples are
written), 2 the scenario or the command line is wrong, 130 interrupted outside a run's loop.
"""

from __future__ import annotations

import argparse
import atexit
import gc
import importlib
import json
import os
import sys
import threading
import warnings
from pathlib import Path

from .engine import shipped
from .engine.errors import EXIT_OK, EXIT_RUN_FAILED, RunError, ScenarioError, exit_code, failure_text
from .engine.interrupts import held_signals, interruption, terminate_as_interrupt
from .engine.outfolder import folder_argument

EXIT_INTERRUPTED = 130
"""Exit code of a command stopped by Ctrl-C or SIGTERM before (or after) a run's loop."""

SECONDS_PER_STEP = (1e-6, 3e-6)
"""Expected wall time of a base step: fixed part, and part per component (measured by
benchmarks/master_overhead.py); a run expected to take over a second shows a progress bar."""


DELEGATED = {
    "compare": ("cosim.aftc.compare", "main_compare",
                "run several scenarios; the paper's tables and figures"),
    "verify": ("cosim.verify.check", "main_verify", "run scenarios and check their requirements"),
    "sweep": ("cosim.verify.sweep", "main_sweep", "run a verification campaign (grid, Monte Carlo) on Dask"),
    "report": ("cosim.verify.report", "main_report", "write a campaign's report"),
    "examples": ("cosim.examples", "main_examples", "list or copy the scenarios the package ships"),
    "fmu": ("cosim.examples", "main_fmu", "print the path of an FMU the package ships"),
}
"""Subcommands whose own modules parse their arguments (``cosim COMMAND -h``)."""


def parser() -> argparse.ArgumentParser:
    """The argument parser of ``cosim``."""
    top = argparse.ArgumentParser(prog="cosim", description="Co-simulation of FMUs and Python "
                                  "step functions described by a YAML scenario.")
    commands = top.add_subparsers(dest="command", required=True, metavar="COMMAND")
    run = commands.add_parser("run", help="run a scenario and write its results")
    run.add_argument("scenario", type=Path, help="scenario YAML file, SSP archive (.ssp), or the "
                                                 "name of a shipped scenario (cosim examples)")
    run.add_argument("--out", type=folder_argument, default=None,
                     help="output folder (default: results/<scenario name>)")
    run.add_argument("--set", dest="overrides", action="append", default=[], metavar="PATH=VALUE",
                     help="override a scenario field, e.g. --set time.stop=5 or "
                          "--set components.arm.parameters.m1=0.6 (VALUE is YAML)")
    run.add_argument("--no-progress", action="store_true", help="never show a progress bar")
    run.add_argument("--format", choices=("csv", "parquet"), default=None,
                     help="the time series' file: timeseries.csv or timeseries.parquet "
                          "(default: the scenario's record.format, else csv)")
    validate = commands.add_parser("validate", help="check a scenario without running it")
    validate.add_argument("scenario", type=Path)
    validate.add_argument("--set", dest="overrides", action="append", default=[],
                          metavar="PATH=VALUE")
    export = commands.add_parser("export-ssp", help="write an all-FMU scenario as an SSP 1.0 archive")
    export.add_argument("scenario", type=Path)
    export.add_argument("--out", type=Path, required=True, metavar="FILE.ssp")
    export.add_argument("--set", dest="overrides", action="append", default=[],
                        metavar="PATH=VALUE")
    maestro = commands.add_parser("export-maestro", help="write an all-FMU scenario as a folder "
                                  "Maestro 2 runs (spec.mabl and its FMUs)")
    maestro.add_argument("scenario", type=Path)
    maestro.add_argument("--out", type=Path, required=True, metavar="DIR")
    maestro.add_argument("--set", dest="overrides", action="append", default=[],
                         metavar="PATH=VALUE")
    info = commands.add_parser("info", help="describe an FMU's variables and dependencies")
    info.add_argument("fmu", type=Path)
    commands.add_parser("schema", help="print the scenario JSON Schema")
    plot = commands.add_parser("plot", help="plot runs' time series, one panel per signal group")
    plot.add_argument("results", type=Path, nargs="+", metavar="RESULT", help="a run's folder")
    plot.add_argument("--signals", nargs="+", default=None, metavar="PATTERN",
                      help="signals to plot: shell patterns of names, variables or groups "
                           "(arm.q*, tau, 'dq[1]'); default: every recorded signal")
    plot.add_argument("--out", type=Path, default=None, metavar="FILE.png|.svg",
                      help="the figure (default: RESULT/plot.png of the first run)")
    for name, (_, _, text) in DELEGATED.items():
        commands.add_parser(name, help=text + f" (cosim {name} -h)", add_help=False)
    return top


def _one_line_warning(message, category, filename, lineno, file=None, line=None):
    """A user-facing warning (e.g. a controller's parameter condition) on one line."""
    print(f"warning: {message}", file=file or sys.stderr)


def main(argv=None) -> int:
    """The ``cosim`` command with ``argv`` (default: the process's arguments); returns the exit
    code."""
    with warnings.catch_warnings(), terminate_as_interrupt():
        warnings.showwarning = _one_line_warning
        try:
            return _dispatch(sys.argv[1:] if argv is None else list(argv))
        except KeyboardInterrupt as err:  # Ctrl-C or SIGTERM outside a run's loop
            print(f"error: {interruption(err)}", file=sys.stderr)
            return EXIT_INTERRUPTED


def console() -> int:
    """The ``cosim`` console script: :func:`main` with one BLAS thread, then :func:`leave`.

    OpenBLAS (numpy's) otherwise starts a thread per core that spins for a while after numpy's
    import: 60 to 100 ms of the other core in every command, the one the Parquet writer and a
    campaign's other worker run on, for matrices of two by two. ``OPENBLAS_NUM_THREADS`` set
    by the user is kept."""
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    code = main()
    leave(code)
    return code


def leave(code: int) -> None:
    """End the command's process with ``code`` without the interpreter's teardown of every
    module and object (10 to 15 ms of every command; 50 to 100 ms more before the objects were
    frozen out of the collector's passes): the :mod:`atexit` functions run (the FMUs'
    extractions are removed), the standard streams are flushed, then :func:`os._exit`. A run's
    files are written and closed by then. While a thread that is not a daemon still runs (one
    the interpreter would wait for), the objects are frozen (:func:`gc.freeze`) and the
    interpreter exits as usual."""
    if any(not thread.daemon for thread in threading.enumerate() if thread is not threading.main_thread()):
        gc.freeze()
        return
    atexit._run_exitfuncs()
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):  # a reader that left, or a stream already closed
            pass
    os._exit(code)


def _dispatch(argv: list) -> int:
    """Run one subcommand."""
    if argv and argv[0] in DELEGATED:
        module, function, _ = DELEGATED[argv[0]]
        return getattr(importlib.import_module(module), function)(argv[1:])
    args = parser().parse_args(argv)
    if getattr(args, "scenario", None) is not None:
        args.scenario = shipped.scenario_file(args.scenario)
    handlers = {"run": _run, "validate": _validate, "info": _info, "schema": _schema,
                "export-ssp": _export_ssp, "export-maestro": _export_maestro, "plot": _plot}
    try:
        code = handlers[args.command](args)
    except ScenarioError as err:
        code = exit_code(err)
    except BrokenPipeError:  # `cosim schema | head`: the reader left, nothing to report
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        code = EXIT_OK
    return code


def _prepare(args):
    """Load, validate and build a scenario (all checks before anything runs).

    Returns
    -------
    cosim.engine.build.Built
    """
    from .engine.run import prepare
    return prepare(args.scenario, args.overrides)


def _validate(args) -> int:
    """``cosim validate``: every check of ``run``, without stepping."""
    from .engine.run import check_settings
    built = _prepare(args)
    check_settings(built)
    master = built.master
    print(f"{args.scenario}: ok ({len(master.components)} components, {len(master.links)} "
          f"scalar connections, {master.n_steps} steps, order: {' -> '.join(master.order) or '-'})")
    return EXIT_OK


def show_progress(stream, n_steps: int, n_components: int, disabled: bool = False) -> bool:
    """A progress bar only on a terminal, and only for a run expected to take over a second."""
    isatty = getattr(stream, "isatty", None)
    expected = n_steps * (SECONDS_PER_STEP[0] + SECONDS_PER_STEP[1] * n_components)
    return not disabled and bool(isatty and isatty()) and expected > 1.0


def _write(output, out: Path, outcome, format, stream=None) -> None:
    """Write the run's files; a write that fails (a full disk) leaves none of them."""
    try:
        output.write(out, outcome, format, stream)
    except OSError as err:
        raise ScenarioError("--out", f"{out}: cannot write the results: {err.strerror or err} "
                                     "(nothing of this run is kept)", "command line") from None


def _run(args) -> int:
    """``cosim run``: check, claim the output folder, run, write the results, print the
    metrics."""
    from .engine import output
    from .engine.outfolder import claim_folder
    from .engine.results import FORMATS
    from .engine.run import execute, figures, parquet_stream
    built = _prepare(args)
    format = args.format or built.scenario.record.format
    out = Path(args.out or Path("results") / built.scenario.name)
    master = built.master
    progress = show_progress(sys.stderr, master.n_steps, len(master.components), args.no_progress)
    with claim_folder(out, replaces=output.FILES):
        stream = parquet_stream(built, out / FORMATS[format]) if format == "parquet" else None
        try:
            outcome = execute(built, progress, stream and stream.rows)
        except BaseException:
            if stream is not None:
                stream.abort()
            raise
        with held_signals() as received:
            _write(output, out, outcome, format, stream)
    if received:
        print(f"error: interrupted after the run; its results are written to {out}", file=sys.stderr)
        return EXIT_INTERRUPTED
    recording = outcome.recording
    if recording.error is not None:
        print(f"error: run failed: {recording.error}", file=sys.stderr)
        last = recording.time[-1] if len(recording.time) else built.scenario.time.start
        print(f"results up to t = {last:.6g} s written to {out}", file=sys.stderr)
        return EXIT_RUN_FAILED
    print(f"{built.scenario.name}: {recording.steps} steps in {recording.wall_time:.2f} s, results in {out}")
    for name, value in figures(outcome.fields).items():
        print(f"  {name:5s} = {value:.6g}")
    return EXIT_OK


def _export_ssp(args) -> int:
    """``cosim export-ssp``: the scenario's FMUs, connections and values as an SSP archive."""
    from .engine.ssp_export import export
    out = export(args.scenario, args.out, args.overrides)
    print(f"{args.scenario}: written to {out}")
    return EXIT_OK


def _export_maestro(args) -> int:
    """``cosim export-maestro``: the scenario as a MaBL specification and its FMUs."""
    from .engine.maestro import export
    out = export(args.scenario, args.out, args.overrides)
    print(f"{args.scenario}: written to {out} (run: cd {out} && java -jar maestro.jar "
          "interpret spec.mabl -output results)")
    return EXIT_OK


def _info(args) -> int:
    """``cosim info``: an FMU's variables and its outputs' input dependencies."""
    from .engine.fmu import open_fmu
    if not args.fmu.is_file():
        raise ScenarioError("", "no such file", str(args.fmu))
    try:
        fmu = open_fmu(args.fmu.stem, args.fmu)
    except Exception as err:  # fmpy raises plain exceptions on a malformed FMU
        raise ScenarioError("", f"not a usable FMU: {failure_text(err)}", str(args.fmu)) from None
    md = fmu.md
    print(f"{md.modelName} (FMI {md.fmiVersion}, GUID {md.guid})")
    print("  kinds: " + ", ".join(k for k, v in (("co-simulation", md.coSimulation),
                                                 ("model exchange", md.modelExchange)) if v))
    print(f"  sha256: {fmu.sha256}")
    print(f"  {'vr':>4}  {'name':22s} {'type':8s} {'causality':11s} {'unit':10s} start")
    for v in md.modelVariables:
        print(f"  {v.valueReference:>4}  {v.name:22s} {v.type:8s} {v.causality or '':11s} "
              f"{fmu.units.get(v.name, ''):10s} {v.start if v.start is not None else ''}")
    print("  outputs and the inputs they depend on (direct feedthrough):")
    for output in fmu.outputs:
        deps = sorted(fmu.depends[output])
        print(f"    {output:20s} <- {', '.join(deps) if deps else '(none: not feedthrough)'}")
    return EXIT_OK


def _plot(args) -> int:
    """``cosim plot``: the runs' signals, one panel per group, written to a PNG or SVG file."""
    from .engine.plotting import plot_runs
    from .engine.results import read_results
    runs = [read_results(folder) for folder in args.results]
    out = plot_runs(runs, args.out or args.results[0] / "plot.png", args.signals)
    print(f"plot written: {out}")
    return EXIT_OK


def _schema(args) -> int:
    """``cosim schema``: the scenario JSON Schema on stdout."""
    from .engine.scenario import json_schema
    print(json.dumps(json_schema(), indent=2))
    return EXIT_OK
