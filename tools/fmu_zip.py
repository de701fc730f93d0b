"""Zip a folder into an FMU whose bytes depend on the files' contents alone: `make fmus`.

    python tools/fmu_zip.py ARCHIVE FOLDER [--date YYYY-MM-DDTHH:MM:SSZ]

Every file and folder under FOLDER becomes an entry named by its path relative to FOLDER, in
sorted order, with the same time (the date given, else 1980-01-01 00:00:00, the first time a
zip entry can hold), the permissions 0644 (files) and 0755 (folders), and deflate at level 9.
Two builds of the same sources, in any folder on any machine and at any time, give archives
with the same sha256. The archive is written to a temporary file and renamed, so it is whole
or absent. Exit code 2 with a one-line message when FOLDER is not a folder or the date is not
of that form.
"""

from __future__ import annotations

import os
import sys
import tempfile
import time
import zipfile
from pathlib import Path

EARLIEST = (1980, 1, 1, 0, 0, 0)
FILE_MODE, FOLDER_MODE = 0o100644, 0o040755


def entry_time(date: str | None) -> tuple:
    """The zip date-time tuple of an ISO date ``YYYY-MM-DDTHH:MM:SSZ``, or 1980-01-01."""
    if not date:
        return EARLIEST
    parsed = time.strptime(date, "%Y-%m-%dT%H:%M:%SZ")
    return max(EARLIEST, tuple(parsed)[:6])


def entries(folder: Path) -> list[tuple[str, Path]]:
    """(name in the archive, path) of every file and folder under ``folder``, sorted by name."""
    found = []
    for path in folder.rglob("*"):
        name = path.relative_to(folder).as_posix()
        found.append((name + "/" if path.is_dir() else name, path))
    return sorted(found)


def write(archive: Path, folder: Path, date: str | None = None) -> None:
    """Zip ``folder`` into ``archive`` (whole or not at all)."""
    stamp = entry_time(date)
    handle, temporary = tempfile.mkstemp(dir=archive.parent, prefix=f".{archive.name}.")
    os.close(handle)
    os.chmod(temporary, 0o644)
    try:
        with zipfile.ZipFile(temporary, "w") as out:
            for name, path in entries(folder):
                info = zipfile.ZipInfo(name, stamp)
                info.create_system = 3  # Unix, so that the permissions below are read
                if name.endswith("/"):
                    info.external_attr = FOLDER_MODE << 16
                    out.writestr(info, b"")
                else:
                    info.external_attr = FILE_MODE << 16
                    info.compress_type = zipfile.ZIP_DEFLATED
                    out.writestr(info, path.read_bytes(), compresslevel=9)
        os.replace(temporary, archive)
    except BaseException:
        os.unlink(temporary)
        raise


def main(argv: list[str]) -> int:
    args = list(argv)
    date = None
    if "--date" in args:
        at = args.index("--date")
        date = args[at + 1] if at + 1 < len(args) else ""
        del args[at:at + 2]
    if len(args) != 2:
        print("usage: fmu_zip.py ARCHIVE FOLDER [--date YYYY-MM-DDTHH:MM:SSZ]", file=sys.stderr)
        return 2
    archive, folder = Path(args[0]), Path(args[1])
    if not folder.is_dir():
        print(f"fmu_zip.py: {folder}: not a folder", file=sys.stderr)
        return 2
    try:
        entry_time(date)
    except ValueError:
        print(f"fmu_zip.py: --date {date!r}: expected YYYY-MM-DDTHH:MM:SSZ", file=sys.stderr)
        return 2
    write(archive, folder, date)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
