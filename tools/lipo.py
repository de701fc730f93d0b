"""Merge thin 64-bit Mach-O files into one universal ("fat") file, as `lipo -create` does.

    python tools/lipo.py OUTPUT THIN...

`make fmus` uses it for the FMI 2.0 `binaries/darwin64` library, one file holding the x86_64
and the arm64 builds. The universal format: a big-endian header (magic 0xcafebabe, the number
of slices), one entry per slice (CPU type, CPU subtype, offset, size, alignment as a power of
two), then each thin file unchanged at its offset, aligned to a page of its architecture
(16 KiB for arm64, 4 KiB otherwise, as Apple's lipo does). The output is written to a
temporary file and renamed. Exit code 2 with a one-line message when an input is not a thin
64-bit little-endian Mach-O file or two inputs have the same architecture.
"""

from __future__ import annotations

import os
import struct
import sys
import tempfile
from pathlib import Path

FAT_MAGIC = 0xCAFEBABE
MH_MAGIC_64 = 0xFEEDFACF
CPU_TYPE_ARM64 = 0x0100000C


class NotThin(ValueError):
    """An input that is not a thin 64-bit little-endian Mach-O file."""


def architecture(data: bytes, where: str) -> tuple[int, int]:
    """(CPU type, CPU subtype) of a thin 64-bit Mach-O file."""
    if len(data) < 32 or struct.unpack_from("<I", data)[0] != MH_MAGIC_64:
        raise NotThin(f"{where}: not a thin 64-bit little-endian Mach-O file")
    return struct.unpack_from("<iI", data, 4)


def universal(thin: list[bytes], where: list[str]) -> bytes:
    """The universal file holding the thin files in the given order."""
    archs = [architecture(data, name) for data, name in zip(thin, where)]
    if len({cpu for cpu, _ in archs}) != len(archs):
        raise NotThin(f"{', '.join(where)}: two inputs have the same architecture")
    header = struct.pack(">II", FAT_MAGIC, len(thin))
    table, body = b"", b""
    offset = 8 + 20 * len(thin)
    for data, (cpu, subtype) in zip(thin, archs):
        align = 14 if cpu == CPU_TYPE_ARM64 else 12
        start = -(-(offset + len(body)) // (1 << align)) * (1 << align)
        body += b"\0" * (start - offset - len(body)) + data
        table += struct.pack(">iIIII", cpu, subtype, start, len(data), align)
    return header + table + body


def main(argv: list[str]) -> int:
    if len(argv) < 2:
        print("usage: lipo.py OUTPUT THIN...", file=sys.stderr)
        return 2
    output, inputs = Path(argv[0]), argv[1:]
    try:
        data = universal([Path(name).read_bytes() for name in inputs], inputs)
    except (OSError, NotThin) as exc:
        print(f"lipo.py: {exc}", file=sys.stderr)
        return 2
    handle, temporary = tempfile.mkstemp(dir=output.parent, prefix=f".{output.name}.")
    os.chmod(temporary, 0o644)
    with os.fdopen(handle, "wb") as out:
        out.write(data)
    os.replace(temporary, output)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
