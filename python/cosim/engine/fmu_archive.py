"""FMU files: their archive checks, their model description, their extraction and binary.

A campaign's worker runs the same FMUs hundreds of times: the model description is read and
the archive checked once per file version, and the extraction and loaded binary are shared by
the instances of one file (:class:`Library`).
"""

from __future__ import annotations

import atexit
import ctypes
import functools
import hashlib
import os
import shutil
import sys
import tempfile
import threading
import zipfile
from pathlib import Path

from fmpy import read_model_description

MAX_INFLATED_DEFAULT = 1 << 30
"""Most bytes the entries of one archive (an FMU, an SSP) may inflate to: 1 GiB, raised with
the environment variable ``COSIM_MAX_INFLATED`` (bytes)."""

EXTRACTED = ("modelDescription.xml", "resources/")
"""What is extracted of an FMU besides its binary folder for this platform (no sources, no
documentation, no other platform's binaries)."""

EXTRACTION_PREFIX = "cosim-fmu-"
"""Extraction folders are ``$TMPDIR/cosim-fmu-<pid>-<name>-<random>``."""


def max_inflated() -> int:
    """The inflation cap in bytes (:data:`MAX_INFLATED_DEFAULT` or ``COSIM_MAX_INFLATED``)."""
    text = os.environ.get("COSIM_MAX_INFLATED", "")
    return int(text) if text.isascii() and text.isdecimal() else MAX_INFLATED_DEFAULT


def inflation_problem(archive: zipfile.ZipFile, names=None) -> str:
    """Why the entries ``names`` (default all) of an archive inflate too much, or ''."""
    total = sum(i.file_size for i in archive.infolist() if names is None or i.filename in names)
    cap = max_inflated()
    if total > cap:
        return (f"inflates to {total / 2**30:.3g} GiB, more than the {cap / 2**30:.3g} GiB allowed "
                "(raise it with the environment variable COSIM_MAX_INFLATED, in bytes)")
    return ""


def used_entries(archive: zipfile.ZipFile, binary: str) -> list[str]:
    """The entries an FMU needs here: its model description, resources and this platform's
    binary folder."""
    folder = binary.rsplit("/", 1)[0] + "/"
    return [n for n in archive.namelist() if not n.endswith("/")
            and (n == EXTRACTED[0] or n.startswith(EXTRACTED[1]) or n.startswith(folder))]


@functools.cache
def remove_dead_extractions() -> None:
    """Remove the extraction folders that processes of this user no longer running left in
    the temporary folder (killed while extracting or running); once a process, before its
    first extraction."""
    root = Path(tempfile.gettempdir())
    for folder in root.glob(f"{EXTRACTION_PREFIX}[0-9]*-*"):
        pid = folder.name[len(EXTRACTION_PREFIX):].split("-", 1)[0]
        try:
            if folder.is_symlink() or not folder.is_dir() or folder.stat().st_uid != os.getuid():
                continue
            os.kill(int(pid), 0)
        except ProcessLookupError:
            shutil.rmtree(folder, ignore_errors=True)
        except (OSError, ValueError):
            continue


@functools.cache
def once_typed(slave_class: type) -> type:
    """fmpy's ``slave_class`` (FMU2Slave, FMU3Slave) with the argument and result types of its
    FMI functions read from its methods' annotations once a process, not once an FMU (fmpy
    inspects some 40 signatures each time it loads a binary: half of an FMU's load)."""
    class Slave(slave_class):
        table = None  # (function name, argument names, argument types, result type)

        def _loadFunctions(self):
            if Slave.table is None:
                super()._loadFunctions()
                Slave.table = [(name, f.argnames, f.argtypes, f.restype) for name, f in self._functions.items()]
                return
            for name, argnames, argtypes, restype in Slave.table:
                function = getattr(self.dll, name)
                function.argnames, function.argtypes, function.restype = argnames, argtypes, restype
                self._functions[name] = function

    Slave.__name__ = Slave.__qualname__ = slave_class.__name__  # fmpy picks fmi2/fmi3 by it
    return Slave


class Library:
    """One FMU file's extraction and loaded binary, shared by its instances in this process
    (a campaign's worker runs the same FMUs hundreds of times). FMI lets one loaded binary
    have several instances unless the FMU says ``canBeInstantiatedOnlyOncePerProcess``; such
    an FMU gets a library of its own per instance. The shared ones are removed at exit."""

    _shared: dict[tuple, "Library"] = {}
    _lock = threading.Lock()

    def __init__(self, component):
        remove_dead_extractions()
        self.unzipdir = tempfile.mkdtemp(prefix=f"{EXTRACTION_PREFIX}{os.getpid()}-{component.path.stem}-")
        try:
            with zipfile.ZipFile(component.path) as archive:
                archive.extractall(self.unzipdir, used_entries(archive, component.binary_entry()))
            self.slave = once_typed(component.slave_class)(
                guid=component.md.guid, unzipDirectory=self.unzipdir,
                modelIdentifier=component.md.coSimulation.modelIdentifier,
                instanceName=component.name)
        except BaseException:
            self.remove()
            raise

    @classmethod
    def of(cls, component) -> "Library":
        """The shared library of a component's FMU file (loaded now if it is not yet), or a new
        one of its own when the FMU may be instantiated only once per process."""
        if component.md.coSimulation.canBeInstantiatedOnlyOncePerProcess:
            return cls(component)
        stat = os.stat(component.path)
        key = (str(component.path.resolve()), stat.st_mtime_ns, stat.st_size, component.fmi_version)
        with cls._lock:
            if key not in cls._shared:
                if not cls._shared:
                    atexit.register(cls.remove_shared)
                cls._shared[key] = cls(component)
            return cls._shared[key]

    @property
    def shared(self) -> bool:
        return any(library is self for library in self._shared.values())

    def remove(self) -> None:
        """Remove the extracted files (the binary stays loaded until the process ends)."""
        shutil.rmtree(self.unzipdir, ignore_errors=True)

    @classmethod
    def remove_shared(cls) -> None:
        with cls._lock:
            for library in cls._shared.values():
                library.remove()
            cls._shared.clear()


def sha256_of(path: str | Path) -> str:
    """Hex sha256 of a file."""
    digest = hashlib.sha256()
    with open(path, "rb") as handle:
        for block in iter(lambda: handle.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def model_description(path: str | Path):
    """fmpy's reading of an FMU's modelDescription.xml, read once per file version in a
    process (a campaign's runs open the same FMUs again and again). Not to be modified."""
    stat = os.stat(path)
    return _read_model_description(str(Path(path).resolve()), stat.st_mtime_ns, stat.st_size)


@functools.lru_cache(maxsize=64)
def _read_model_description(path: str, mtime_ns: int, size: int):
    return read_model_description(path)


@functools.lru_cache(maxsize=64)
def archive_problem(path: str, mtime_ns: int, size: int, binary: str) -> str:
    """What makes an FMU archive unusable here (see FmuComponent.check_binary), or ''."""
    with zipfile.ZipFile(path) as archive:
        names = archive.namelist()
        for entry in names:
            if not _inside(entry):
                return f"has the entry '{entry}', which would extract outside its folder"
        if binary not in names:
            return (f"has no binary for this platform ({binary}); rebuild it from its sources/ "
                    "(see fmus/README.md)")
        header = archive.open(binary).read(64)
        too_much = inflation_problem(archive, set(used_entries(archive, binary)))
    if too_much:
        return too_much
    problem = native_library_problem(header)
    return f"{binary} {problem}" if problem else ""


ELF_CLASS = {4: 1, 8: 2}
"""Pointer size -> the ELF class (EI_CLASS) of a library this process can load."""


def native_library_problem(header: bytes) -> str:
    """Why a shared library (its first bytes) cannot be loaded into this process, or ``""``:
    on Linux an ELF file of this process's word size; other platforms are left to the loader."""
    if not sys.platform.startswith("linux"):
        return ""
    if header[:4] != b"\x7fELF":
        return "is not an ELF shared library"
    bits = ctypes.sizeof(ctypes.c_void_p) * 8
    if header[4] != ELF_CLASS.get(bits // 8):
        return f"is a {64 if header[4] == 2 else 32}-bit library; this process is {bits}-bit"
    return ""


def _inside(entry: str) -> bool:
    """True when a zip entry names a path inside the extraction folder."""
    if "\\" in entry or ":" in entry or entry.startswith("/"):
        return False
    return ".." not in entry.split("/")
