"""Claiming an output folder: one writer at a time, writable, and never two runs' files.

A command that writes into a folder (``cosim run``, ``cosim sweep``) first claims it with
:func:`claim_folder`:

1. the folder is created;
2. an exclusive lock is taken on its ``.cosim.lock`` file (``fcntl.flock``: the system releases
   it when the holder exits, however it exits, even killed); the file holds the holder's pid,
   host and command, so a second command into the folder is refused with one line naming it;
3. a real write probe: a small file is written, flushed to disk and removed, so a read-only or
   full folder is refused before the first step;
4. the files of an earlier run named in ``replaces`` are removed, ``summary.json`` first (see
   :mod:`cosim.engine.output`): a folder whose summary is present holds the results of the
   run that wrote it, and of no other.

Examples
--------
>>> import tempfile
>>> with tempfile.TemporaryDirectory() as folder:
...     with claim_folder(folder):
...         try:
...             claim_folder(folder)
...         except ScenarioError as err:
...             print(err.message.split(" by ")[0].endswith("is in use"))
True
"""

from __future__ import annotations

import contextlib
import fcntl
import json
import os
import re
import socket
import sys
from pathlib import Path

from .errors import ScenarioError, output_folder

PLAIN_NAME = re.compile(r"^[^./\\\x00-\x1f][^/\\\x00-\x1f]{0,199}$")
"""A name that may be used as one folder: no ``/`` or ``\\``, no control character, not
starting with a dot (so neither ``..`` nor a hidden folder), at most 200 characters."""

LOCK_NAME = ".cosim.lock"
"""The lock file of a claimed folder (left in place: it is only a lock while held)."""


class Claim:
    """A held output folder; :meth:`release` (or leaving the ``with`` block) gives it up."""

    def __init__(self, folder: Path, handle: int):
        self.folder = folder
        self._handle = handle

    def release(self) -> None:
        """Give the folder up (safe to call twice)."""
        if self._handle is not None:
            os.close(self._handle)  # closing the last descriptor releases the flock
            self._handle = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.release()


def plain_name(name: str) -> str:
    """``name`` when it may be a folder name (the default ``results/<name>``), else ValueError."""
    if not PLAIN_NAME.match(name):
        raise ValueError(f"{name!r} must be a plain name (no / or \\, not starting with a dot): "
                         "it names the default output folder results/<name>")
    return name


def _refuse(folder: Path, what: str) -> ScenarioError:
    """The one-line refusal of an unusable ``--out``."""
    return ScenarioError("--out", f"{folder}: {what}", "command line")


def _holder(handle: int) -> str:
    """The holder written in a lock file: ``pid N on HOST (COMMAND)``."""
    try:
        data = json.loads(os.pread(handle, 4096, 0).decode("utf-8", "replace") or "{}")
        return f"pid {data['pid']} on {data['host']} ({data['command']})"
    except (OSError, ValueError, KeyError, TypeError):
        return "another process (which has not yet written its name)"


def _lock(folder: Path) -> int:
    """The descriptor of the folder's lock file, exclusively locked, with our name written."""
    path = folder / LOCK_NAME
    try:
        handle = os.open(path, os.O_RDWR | os.O_CREAT | getattr(os, "O_CLOEXEC", 0), 0o644)
    except OSError as err:
        raise _refuse(folder, f"cannot write into the folder: {err.strerror or err}") from None
    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        holder = _holder(handle)
        os.close(handle)
        raise _refuse(folder, f"is in use by {holder}: wait for it, or choose another --out") from None
    me = {"pid": os.getpid(), "host": socket.gethostname(), "command": " ".join(sys.argv)[:300]}
    try:
        os.ftruncate(handle, 0)
        os.pwrite(handle, json.dumps(me).encode(), 0)
    except OSError as err:
        os.close(handle)
        raise _refuse(folder, f"cannot write into the folder: {err.strerror or err}") from None
    return handle


def probe(folder: Path, size: int = 4096) -> None:
    """Write ``size`` bytes into a file of ``folder``, flush them to disk, remove the file."""
    path = folder / f".cosim-probe-{os.getpid()}"
    try:
        with open(path, "wb") as stream:
            stream.write(b"\0" * size)
            stream.flush()
            os.fsync(stream.fileno())
    except OSError as err:
        raise _refuse(folder, f"cannot write into the folder: {err.strerror or err}") from None
    finally:
        with contextlib.suppress(OSError):
            os.unlink(path)


def _clear(folder: Path, replaces) -> None:
    """Remove an earlier run's files (in the order given) and any temporary file left by a
    writer that was killed."""
    leftovers = [p for name in replaces for p in folder.glob(f".{name}.*.tmp")]
    for path in [folder / name for name in replaces] + leftovers:
        try:
            path.unlink()
        except FileNotFoundError:
            pass
        except OSError as err:
            raise _refuse(folder, f"cannot replace {path.name}: {err.strerror or err}") from None


def claim_folder(folder, replaces=()) -> Claim:
    """Create, lock, probe and clear an output folder (see the module docstring).

    Parameters
    ----------
    folder : str or Path
        The output folder.
    replaces : sequence of str
        File names of an earlier run to remove once the folder is held, in that order.

    Raises
    ------
    ScenarioError
        ``--out``: the folder cannot be created or written, or another command holds it.
    """
    folder = output_folder(folder)
    claim = Claim(folder, _lock(folder))
    try:
        probe(folder)
        _clear(folder, replaces)
    except BaseException:
        claim.release()
        raise
    return claim
