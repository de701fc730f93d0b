"""The loop's sample buffer, its pages mapped by a thread of their own while the loop runs.

A long run records tens of megabytes (200 s of 1 ms steps, 39 columns: 62 MB). The first write
to each page of fresh memory is a page fault, and on a virtual machine a first touch costs up to
3 ns a byte: as much as the whole loop step of a small model. Mapping every page before the loop
(``MAP_POPULATE``) moves that cost out of the loop but keeps it on the run's path (20 ms for the
62 MB). On Linux 5.14 and later, ``madvise(MADV_POPULATE_WRITE)`` maps pages without writing to
them, so a second thread can map the buffer while the loop fills it: ahead of the loop, from the
first row to the last, on the other core. Elsewhere the pages are mapped before the loop, or
(below :data:`SMALL`, or without ``MAP_POPULATE``) by the loop's own writes.

>>> data = sample_buffer(3, 1 << 18)
>>> data.shape, data.dtype.name
((3, 262144), 'float64')
>>> data[2, -1] = 1.5
>>> float(data[2, -1]), float(data[0, 0])
(1.5, 0.0)
"""

from __future__ import annotations

import ctypes
import mmap
import sys
import threading
from functools import cache

import numpy as np

SMALL = 1 << 22
"""Buffers smaller than this many bytes are plain numpy arrays."""

MADV_POPULATE_WRITE = 23
"""Linux's ``madvise`` advice (5.14 and later; Python 3.11's :mod:`mmap` does not name it)."""

PIECE_ROWS = 1 << 14
"""Rows of every column the mapping thread maps in one call, in the order the loop writes them."""


def sample_buffer(width: int, rows: int) -> np.ndarray:
    """A float64 array of ``width`` columns of ``rows`` samples (``data[j]`` is column ``j``),
    zero until written. Its pages are mapped ahead of the loop where the system can (see the
    module docstring)."""
    size = rows * width * 8
    if size < SMALL or not hasattr(mmap, "MAP_POPULATE"):
        return np.empty((width, rows))
    flags = mmap.MAP_PRIVATE | mmap.MAP_ANONYMOUS
    if not _can_populate_later():
        memory = mmap.mmap(-1, size, flags=flags | mmap.MAP_POPULATE)
        return np.frombuffer(memory, dtype=np.float64).reshape(width, rows)
    data = np.frombuffer(mmap.mmap(-1, size, flags=flags), dtype=np.float64).reshape(width, rows)
    threading.Thread(target=_map_pages, args=(data,), name="map sample pages", daemon=True).start()
    return data


def _madvise():
    """libc's ``madvise`` (a ctypes call releases the GIL), or None."""
    try:
        function = ctypes.CDLL(None, use_errno=True).madvise
    except (OSError, AttributeError):
        return None
    function.argtypes = (ctypes.c_void_p, ctypes.c_size_t, ctypes.c_int)
    function.restype = ctypes.c_int
    return function


MADVISE = _madvise() if sys.platform == "linux" else None


@cache
def _can_populate_later() -> bool:
    """True when this kernel maps pages on ``MADV_POPULATE_WRITE`` (asked once, on one page)."""
    if MADVISE is None:
        return False
    page = mmap.mmap(-1, mmap.PAGESIZE, flags=mmap.MAP_PRIVATE | mmap.MAP_ANONYMOUS)
    try:
        address = ctypes.addressof(ctypes.c_char.from_buffer(page))
        return MADVISE(address, mmap.PAGESIZE, MADV_POPULATE_WRITE) == 0
    finally:
        page.close()


def _map_pages(data: np.ndarray) -> None:
    """Map the pages of every column, :data:`PIECE_ROWS` rows at a time, first rows first (the
    thread holds ``data``, so its memory stays mapped while this runs). Nothing is written: the
    loop may be filling the same pages."""
    width, rows = data.shape
    base, page = data.ctypes.data, mmap.PAGESIZE
    for first in range(0, rows, PIECE_ROWS):
        for column in range(width):
            start = base + 8 * (column * rows + first)
            end = base + 8 * (column * rows + min(rows, first + PIECE_ROWS))
            start -= start % page
            if MADVISE(start, end - start, MADV_POPULATE_WRITE) != 0:
                return  # the loop's own writes map the rest
