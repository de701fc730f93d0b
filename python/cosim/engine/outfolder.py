"""Claiming an output folder: one writer at a time, writable, one kind of results, and no
file written or removed outside it.

A command that writes into a folder (``cosim run``, ``sweep``, ``report``, ``verify``,
``compare``, a study's report) first claims it with :func:`claim_folder`:

1. the folder is created; an empty ``--out`` (the current folder) and a ``--out`` that is a
   symbolic link are refused: results are written into the folder named, never through a link
   to another place (give the folder the link points to, if that is meant);
2. an exclusive lock is taken on its ``.cosim.lock`` file (``fcntl.flock``: the system releases
   it when the holder exits, however it exits, even killed), opened without following a
   symbolic link; the file holds the holder's pid, host, command and the folder's kind, so a
   second command into the folder is refused with one line naming it;
3. the folder belongs to one kind of command (:data:`KINDS`: ``run``; ``campaign`` for
   ``sweep`` and ``report``; ``verify``; ``compare``; ``study``), the kind the lock file names
   (or, in a folder written before kinds were kept, the one its files show); a command of
   another kind is refused;
4. a real write probe: a small file is created (never through an existing file or link),
   flushed to disk and removed, so a read-only or full folder is refused before the first step;
5. the files of an earlier run named in ``replaces`` are removed, ``summary.json`` first (see
   :mod:`cosim.engine.output`): a folder whose summary is present holds the results of the
   run that wrote it, and of no other. A file of that name that is a symbolic link is refused.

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

import argparse
import contextlib
import fcntl
import glob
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

KINDS = {"run": "cosim run", "campaign": "cosim sweep and cosim report", "verify": "cosim verify",
         "compare": "cosim compare", "study": "a study's report"}
"""The kinds of output folder, and the commands that write each."""

SHOWN_BY = (("campaign.sqlite", "campaign"), ("timeseries.csv", "run"))
"""A file that shows the kind of a folder whose lock file names none."""

NO_FOLLOW = os.O_NOFOLLOW | getattr(os, "O_CLOEXEC", 0)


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


def plain_name(name: str, names: str = "the default output folder results/<name>") -> str:
    """``name`` when it may be a file or folder name (it ``names`` one), else ValueError (the
    name shown cut to 60 characters)."""
    if not PLAIN_NAME.match(name):
        shown = repr(name) if len(name) <= 60 else repr(name[:60]) + "..."
        raise ValueError(f"{shown} must be a plain name (no / or \\, not starting with a dot, at most "
                         f"200 characters): it names {names}")
    return name


def _refuse(folder: Path, what: str) -> ScenarioError:
    """The one-line refusal of an unusable ``--out``."""
    return ScenarioError("--out", f"{folder}: {what}", "command line")


def _holder(handle: int) -> str:
    """The holder written in a lock file: ``pid N on HOST (COMMAND)``; when that process is
    gone on this host (a child it forked keeps the lock), the pid that holds it now."""
    data = _written(handle)
    try:
        said = f"pid {data['pid']} on {data['host']} ({data['command']})"
    except KeyError:
        return "another process (which has not yet written its name)"
    if data["host"] != socket.gethostname() or _alive(data["pid"]):
        return said
    holders = [pid for pid in _flock_holders(handle) if pid != data["pid"]]
    now = f"pid {holders[0]}" if holders else "a process that inherited the lock"
    return f"{now}, which inherited the lock of {said}, a process no longer running"


def _alive(pid) -> bool:
    """Whether a process of that pid runs on this host."""
    try:
        os.kill(int(pid), 0)
    except ProcessLookupError:
        return False
    except (PermissionError, ValueError, TypeError, OverflowError):
        return True
    return True


def _flock_holders(handle: int) -> list[int]:
    """The pids of the processes that have the file of ``handle`` open, from ``/proc`` (Linux;
    empty elsewhere, and for processes of other users)."""
    st = os.fstat(handle)
    found = []
    for entry in glob.glob("/proc/[0-9]*/fd/*"):
        with contextlib.suppress(OSError, ValueError):
            other = os.stat(entry)
            if (other.st_dev, other.st_ino) == (st.st_dev, st.st_ino):
                found.append(int(entry.split("/")[2]))
    return sorted(set(found) - {os.getpid()})


def _written(handle: int) -> dict:
    """What the last holder wrote into the lock file (empty when nothing readable)."""
    try:
        data = json.loads(os.pread(handle, 4096, 0).decode("utf-8", "replace") or "{}")
    except (OSError, ValueError):
        return {}
    return data if isinstance(data, dict) else {}


def _open_lock(folder: Path) -> int:
    """The folder's lock file, opened without following a link."""
    path = folder / LOCK_NAME
    try:
        return os.open(path, os.O_RDWR | os.O_CREAT | NO_FOLLOW, 0o644)
    except OSError as err:
        if path.is_symlink():
            raise _refuse(folder, f"{LOCK_NAME} is a symbolic link: remove it") from None
        raise _refuse(folder, f"cannot write into the folder: {err.strerror or err}") from None


def _lock(folder: Path, kind: str) -> int:
    """The descriptor of the folder's lock file, exclusively locked, with our name written."""
    handle = _open_lock(folder)
    try:
        fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        holder = _holder(handle)
        os.close(handle)
        raise _refuse(folder, f"is in use by {holder}: wait for it, or choose another --out") from None
    try:
        _check_kind(folder, _written(handle).get("kind"), kind)
        me = {"pid": os.getpid(), "host": socket.gethostname(), "command": " ".join(sys.argv)[:300],
              "kind": kind}
        os.ftruncate(handle, 0)
        os.pwrite(handle, json.dumps(me).encode(), 0)
    except OSError as err:
        os.close(handle)
        raise _refuse(folder, f"cannot write into the folder: {err.strerror or err}") from None
    except BaseException:
        os.close(handle)
        raise
    return handle


def _check_kind(folder: Path, written, kind: str) -> None:
    """Refuse a folder of another kind than ``kind`` (the lock file's, or shown by its files)."""
    held = written if written in KINDS else next((k for name, k in SHOWN_BY if (folder / name).exists()), None)
    if held is not None and held != kind:
        raise _refuse(folder, f"holds the results of {KINDS[held]}, not of {KINDS[kind]}: "
                              "choose another --out")


def probe(folder: Path, size: int = 4096) -> None:
    """Write ``size`` bytes into a new file of ``folder`` (refused when the name exists, a link
    included), flush them to disk, remove the file."""
    path = folder / f".cosim-probe-{os.getpid()}"
    try:
        handle = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL | NO_FOLLOW, 0o600)
    except OSError as err:
        raise _refuse(folder, f"cannot write into the folder: {err.strerror or err}") from None
    try:
        with os.fdopen(handle, "wb") as stream:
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
    writer that was killed; a file of those names that is a symbolic link is refused."""
    for name in replaces:
        if (folder / name).is_symlink():
            raise _refuse(folder, f"{name} is a symbolic link: remove it, or choose another --out")
    leftovers = [p for name in replaces for p in folder.glob(f".{name}.*.tmp")]
    for path in [folder / name for name in replaces] + leftovers:
        try:
            path.unlink()
        except FileNotFoundError:
            pass
        except OSError as err:
            raise _refuse(folder, f"cannot replace {path.name}: {err.strerror or err}") from None


def folder_argument(text: str) -> Path:
    """The ``type`` of an ``--out`` argument: a Path, refusing an empty one (``Path("")`` is
    the current folder)."""
    if not text.strip():
        raise argparse.ArgumentTypeError("must name a folder (an empty --out would write into "
                                         "the current folder; give . for that)")
    return Path(text)


def claim_folder(folder, replaces=(), kind: str = "run") -> Claim:
    """Create, lock, check, probe and clear an output folder (see the module docstring).

    Parameters
    ----------
    folder : str or Path
        The output folder.
    replaces : sequence of str
        File names of an earlier run to remove once the folder is held, in that order.
    kind : str
        The kind of results the command writes (a key of :data:`KINDS`).

    Raises
    ------
    ScenarioError
        ``--out``: empty, a symbolic link, of another kind, cannot be created or written, or
        another command holds it.
    """
    if isinstance(folder, str) and not folder.strip():
        raise ScenarioError("--out", "must name a folder (empty: give . for the current folder)",
                            "command line")
    if Path(folder).is_symlink():
        raise _refuse(Path(folder), "is a symbolic link: give the folder it points to")
    folder = output_folder(folder)
    claim = Claim(folder, _lock(folder, kind))
    try:
        probe(folder)
        _clear(folder, replaces)
    except BaseException:
        claim.release()
        raise
    return claim
