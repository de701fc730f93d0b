"""The loop's sample buffer (cosim.engine.memory): its pages are mapped by a thread of their own
while the loop writes, and that thread never changes what the loop wrote. Residency is asked
of the kernel (mincore), not of the module."""

from __future__ import annotations

import ctypes
import mmap
import sys
import threading

import numpy as np
import pytest

from cosim.engine import memory

linux_only = pytest.mark.skipif(sys.platform != "linux" or not memory._can_populate_later(),
                                reason="MADV_POPULATE_WRITE is Linux 5.14 and later")


def resident_pages(data: np.ndarray) -> int:
    """Pages of ``data``'s memory the kernel holds (mincore(2))."""
    libc = ctypes.CDLL(None, use_errno=True)
    libc.mincore.argtypes = (ctypes.c_void_p, ctypes.c_size_t, ctypes.c_char_p)
    page = mmap.PAGESIZE
    start = data.ctypes.data - data.ctypes.data % page
    length = data.ctypes.data + data.nbytes - start
    flags = ctypes.create_string_buffer((length + page - 1) // page)
    assert libc.mincore(start, length, flags) == 0, ctypes.get_errno()
    return sum(byte & 1 for byte in flags.raw)


def mapping_threads() -> list[threading.Thread]:
    return [t for t in threading.enumerate() if t.name == "map sample pages"]


def wait_for_mapping(timeout: float = 10.0) -> None:
    for thread in mapping_threads():
        thread.join(timeout)
        assert not thread.is_alive()


@linux_only
def test_a_large_buffer_is_resident_before_anything_is_written():
    data = memory.sample_buffer(39, 200_001)
    wait_for_mapping()
    pages = -(-data.nbytes // mmap.PAGESIZE)
    assert resident_pages(data) >= pages - 1
    assert not data.any()  # mapped, not written


@linux_only
def test_the_mapping_thread_never_changes_what_the_loop_wrote():
    width, rows = 8, 1 << 20
    data = memory.sample_buffer(width, rows)
    assert mapping_threads(), "no mapping thread for a 64 MB buffer"
    expected = np.arange(rows, dtype=np.float64) + 0.5
    for first in range(0, rows, 4096):  # as the loop writes: a block of rows into every column
        data[:, first:first + 4096] = expected[first:first + 4096]
    wait_for_mapping()
    assert all(np.array_equal(data[j], expected) for j in range(width))


def test_a_small_buffer_is_a_plain_array_and_starts_no_thread():
    before = len(mapping_threads())
    data = memory.sample_buffer(3, 1000)
    assert data.shape == (3, 1000) and data.flags.writeable
    assert isinstance(data.base, (type(None), np.ndarray)) and len(mapping_threads()) == before
