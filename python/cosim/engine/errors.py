"""The two kinds of failure a user sees: a wrong scenario, and a run that stops.

Both carry enough to print one line: :class:`ScenarioError` names the file, the field path
and what is wrong; :class:`RunError` names the component, the call and the simulation time.
The command line prints ``str(error)`` and exits with 2 or 1, without a traceback.
"""

from __future__ import annotations

import sys
from pathlib import Path

EXIT_OK, EXIT_RUN_FAILED, EXIT_BAD_INPUT = 0, 1, 2
"""The exit codes of every ``cosim`` command: success, a failed run, a user's wrong input."""


class ScenarioError(Exception):
    """A scenario (or command line) that cannot be run, found before anything runs.

    Parameters
    ----------
    field : str
        Dotted path of the offending field, e.g. ``components.plant.parameters.mass``; empty
        when the problem concerns the whole file.
    message : str
        What is wrong, e.g. ``must be > 0``.
    file : str, optional
        The scenario file; the loader fills it in when the error passes through it.
    """

    def __init__(self, field: str, message: str, file: str | None = None):
        self.field = field
        self.message = message
        self.file = file
        super().__init__(str(self))

    def __str__(self) -> str:
        parts = [one_line(p, MAX_FIELD) for p in (self.file, self.field) if p]
        return ": ".join(parts + [one_line(self.message, MAX_MESSAGE)])


MAX_FIELD, MAX_MESSAGE = 300, 600
"""Most characters of a file or field path, and of a message, in an error line (a 100 kB name
is not echoed whole)."""


def one_line(text: str, limit: int = MAX_MESSAGE) -> str:
    """``text`` on one line (each run of whitespace holding a line break becomes one space), cut
    to ``limit`` characters."""
    text = " ".join(str(text).split()) if "\n" in str(text) or "\r" in str(text) else str(text)
    return text if len(text) <= limit else text[:limit] + f"... ({len(text)} characters)"


def failure_text(err: BaseException) -> str:
    """What an exception of a library says, with its kind where its text alone means little
    (``KeyError: 777``, not ``777``)."""
    text = str(err)
    if not text or isinstance(err, (KeyError, IndexError, LookupError)):
        return f"{type(err).__name__}: {text}" if text else type(err).__name__
    return text


class RunError(Exception):
    """A run that failed part-way: an FMU error or discard, a non-finite signal, an exception.

    Parameters
    ----------
    component : str
        Instance name of the failing component.
    call : str
        The call that failed (``fmi2DoStep``, ``step``, ...).
    time : float
        Simulation time of the call, s.
    message : str
        The reason (the FMU's log message, the exception text, the non-finite variable).
    """

    def __init__(self, component: str, call: str, time: float, message: str):
        self.component = component
        self.call = call
        self.time = time
        self.message = message
        super().__init__(str(self))

    def __str__(self) -> str:
        return f"{self.component}: {self.call} at t = {self.time:.6g} s: {self.message}"


class Interrupted(RunError):
    """A run stopped by Ctrl-C or SIGTERM (not by a failure of its own)."""


def output_folder(out) -> Path:
    """Create the output folder ``out`` (a path) before anything runs, or raise a
    :class:`ScenarioError` naming ``--out`` (an existing file, no permission, ...)."""
    out = Path(out)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise ScenarioError("--out", f"cannot create the folder {out}: {err.strerror or err}",
                            "command line") from None
    return out


def exit_code(err: Exception) -> int:
    """Print a user's error on one line and return the command's exit code: 2 for a wrong
    scenario or command line (:class:`ScenarioError`), 1 for a failed run (:class:`RunError`)."""
    if isinstance(err, RunError):
        print(f"error: run failed: {err}", file=sys.stderr)
        return EXIT_RUN_FAILED
    print(f"error: {err}", file=sys.stderr)
    return EXIT_BAD_INPUT
