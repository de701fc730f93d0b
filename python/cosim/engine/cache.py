"""A private cache of files kept by their content's sha256 (the FMUs shipped to campaign
workers; the FMUs of an SSP archive).

The cache lives in the temporary folder, which every user may write, so its folder is created
with mode 0700 and checked on every use: a symbolic link or a folder of another user is
refused, and a folder of ours that is open to others is closed. A cached file is used only when
its content hashes to the digest it is kept under; otherwise it is rewritten (atomically).
"""

from __future__ import annotations

import hashlib
import os
import shutil
import stat
import tempfile
from pathlib import Path

from .errors import ScenarioError


def sha256_bytes(data: bytes) -> str:
    """Hex sha256 of some bytes."""
    return hashlib.sha256(data).hexdigest()


def private_folder(name: str) -> Path:
    """``$TMPDIR/<name>-<uid>``, created mode 0700, refused unless it is a folder of this user
    closed to others."""
    folder = Path(tempfile.gettempdir()) / f"{name}-{os.getuid()}"
    try:
        folder.mkdir(mode=0o700)
    except FileExistsError:
        pass
    info = os.lstat(folder)
    if stat.S_ISDIR(info.st_mode) and info.st_uid == os.getuid() and info.st_mode & 0o077:
        os.chmod(folder, 0o700)  # ours but open to others (an older version's): close it
        info = os.lstat(folder)
    if not stat.S_ISDIR(info.st_mode) or info.st_uid != os.getuid() or info.st_mode & 0o077:
        raise ScenarioError("", f"the cache {folder} is not a private folder of this user (a link, a "
                                f"file, or owner uid {info.st_uid}, mode {stat.S_IMODE(info.st_mode):o}): "
                                "remove it", "TMPDIR")
    return folder


def cached(folder: Path, sha: str, name: str) -> Path | None:
    """``folder/sha/name`` when its content hashes to ``sha``, else None."""
    path = folder / sha / name
    try:
        return path if sha256_bytes(path.read_bytes()) == sha else None
    except OSError:
        return None


def keep(folder: Path, name: str, data: bytes, sha: str | None = None) -> Path:
    """``data`` kept as ``folder/<sha256>/name`` (reused when already there, whole) and its path;
    ``sha``, when given, must be the data's digest."""
    digest = sha256_bytes(data)
    if sha is not None and sha != digest:
        raise RuntimeError(f"{name}: the bytes do not hash to {sha}")
    found = cached(folder, digest, name)
    if found is not None:
        return found
    target = folder / digest / name
    if target.parent.is_symlink() or target.parent.exists() and not target.parent.is_dir():
        target.parent.unlink()  # in our private folder: a cache entry that is not a folder
    target.parent.mkdir(mode=0o700, exist_ok=True)
    if target.is_dir() and not target.is_symlink():
        shutil.rmtree(target)  # a cached file replaced by a folder, in our private folder
    partial = target.with_name(f".{name}.{os.getpid()}.part")
    partial.write_bytes(data)
    os.replace(partial, target)
    return target
