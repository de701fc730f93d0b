"""What a shared library says about itself, read from its headers: ELF, PE and Mach-O.

Only what tests/test_fmu_platforms.py checks, for 64-bit little-endian files: the machine, the
exported function names, the libraries it needs and, for ELF, the symbol versions it needs
(.gnu.version_r). The formats: the System V gABI and the GNU symbol versioning of the Linux
Standard Base; Microsoft's PE/COFF specification; Apple's <mach-o/loader.h> and <mach-o/fat.h>.
"""

from __future__ import annotations

import re
import struct
from dataclasses import dataclass, field


@dataclass
class Library:
    """The facts of one binary (one slice of a universal Mach-O file)."""

    format: str
    machine: str
    exports: set[str] = field(default_factory=set)
    needed: set[str] = field(default_factory=set)
    versions: set[str] = field(default_factory=set)
    kind: str = ""


def _cstring(data: bytes, offset: int) -> str:
    return data[offset:data.index(b"\0", offset)].decode("ascii")


# --- ELF ------------------------------------------------------------------------------------

ELF_MACHINES = {62: "x86_64", 183: "aarch64"}
SHT_DYNSYM, SHT_DYNAMIC, SHT_VERNEED = 11, 6, 0x6FFFFFFE


def _elf_sections(data: bytes) -> list[tuple]:
    shoff, = struct.unpack_from("<Q", data, 0x28)
    entsize, count = struct.unpack_from("<HH", data, 0x3A)
    return [struct.unpack_from("<IIQQQQIIQQ", data, shoff + i * entsize) for i in range(count)]


def read_elf(data: bytes) -> Library:
    if data[:4] != b"\x7fELF" or data[4] != 2 or data[5] != 1:
        raise ValueError("not a 64-bit little-endian ELF file")
    machine, = struct.unpack_from("<H", data, 18)
    kind = {2: "executable", 3: "shared object"}.get(struct.unpack_from("<H", data, 16)[0], "other")
    lib = Library("ELF", ELF_MACHINES.get(machine, f"machine {machine}"), kind=kind)
    sections = _elf_sections(data)
    for _name, stype, _flags, _addr, offset, size, link, info, _align, entsize in sections:
        strings = sections[link][4] if stype in (SHT_DYNSYM, SHT_DYNAMIC, SHT_VERNEED) else 0
        if stype == SHT_DYNSYM:
            for at in range(offset, offset + size, entsize):
                name, st_info, other, shndx = struct.unpack_from("<IBBH", data, at)
                if shndx != 0 and st_info >> 4 in (1, 2) and other & 3 == 0 and name:
                    lib.exports.add(_cstring(data, strings + name))
        elif stype == SHT_DYNAMIC:
            for at in range(offset, offset + size, 16):
                tag, value = struct.unpack_from("<qQ", data, at)
                if tag == 1:  # DT_NEEDED
                    lib.needed.add(_cstring(data, strings + value))
        elif stype == SHT_VERNEED:
            lib.versions |= _verneed(data, offset, info, strings)
    return lib


def _verneed(data: bytes, offset: int, count: int, strings: int) -> set[str]:
    """``file:version`` of every Elf64_Verneed/Elf64_Vernaux entry, e.g. ``libm.so.6:GLIBC_2.29``."""
    found = set()
    for _ in range(count):
        _version, aux_count, file, aux, following = struct.unpack_from("<HHIII", data, offset)
        at = offset + aux
        for _ in range(aux_count):
            _hash, _flags, _other, name, next_aux = struct.unpack_from("<IHHII", data, at)
            found.add(f"{_cstring(data, strings + file)}:{_cstring(data, strings + name)}")
            at += next_aux
        offset += following
    return found


def glibc_version(versions: set[str]) -> tuple[int, ...]:
    """The highest GLIBC_x.y a binary needs, as a tuple (0,) when it needs none."""
    found = [tuple(map(int, m.group(1).split("."))) for v in versions
             if (m := re.search(r":GLIBC_([0-9.]+)$", v))]
    return max(found, default=(0,))


# --- PE -------------------------------------------------------------------------------------

PE_MACHINES = {0x8664: "x86_64", 0xAA64: "aarch64"}


def _pe_sections(data: bytes, pe: int) -> tuple[int, list[tuple[int, int, int, int]]]:
    count, = struct.unpack_from("<H", data, pe + 6)
    optional_size, = struct.unpack_from("<H", data, pe + 20)
    table = pe + 24 + optional_size
    sections = [struct.unpack_from("<8xIIII", data, table + 40 * i) for i in range(count)]
    return pe + 24, sections


def read_pe(data: bytes) -> Library:
    if data[:2] != b"MZ":
        raise ValueError("not a PE file")
    pe, = struct.unpack_from("<I", data, 0x3C)
    if data[pe:pe + 4] != b"PE\0\0":
        raise ValueError("not a PE file")
    machine, = struct.unpack_from("<H", data, pe + 4)
    characteristics, = struct.unpack_from("<H", data, pe + 22)
    optional, sections = _pe_sections(data, pe)
    if struct.unpack_from("<H", data, optional)[0] != 0x20B:
        raise ValueError("not a PE32+ (64-bit) file")

    def at(rva: int) -> int:
        for virtual_size, address, raw_size, raw in sections:
            if address <= rva < address + max(virtual_size, raw_size):
                return raw + rva - address
        raise ValueError(f"RVA {rva:#x} is in no section")

    directories = [struct.unpack_from("<II", data, optional + 112 + 8 * i) for i in range(14)]
    lib = Library("PE", PE_MACHINES.get(machine, f"machine {machine:#x}"),
                  kind="DLL" if characteristics & 0x2000 else "executable")
    export_rva, _ = directories[0]
    if export_rva:
        count, = struct.unpack_from("<I", data, at(export_rva) + 24)
        names, = struct.unpack_from("<I", data, at(export_rva) + 32)
        for i in range(count):
            lib.exports.add(_cstring(data, at(struct.unpack_from("<I", data, at(names) + 4 * i)[0])))
    for index, size in ((1, 20), (13, 32)):  # the import and the delay-load import tables
        rva, _ = directories[index]
        while rva:
            entry = struct.unpack_from(f"<{size // 4}I", data, at(rva))
            name = entry[3] if index == 1 else entry[1]
            if not any(entry):
                break
            lib.needed.add(_cstring(data, at(name)))
            rva += size
    return lib


# --- Mach-O ---------------------------------------------------------------------------------

MACHO_CPUS = {0x01000007: "x86_64", 0x0100000C: "arm64"}
LC_LOAD_DYLIBS = {0xC, 0x18 | 0x80000000, 0x1F | 0x80000000, 0x20, 0x23 | 0x80000000}
LC_DYLD_INFO_ONLY, LC_DYLD_EXPORTS_TRIE, LC_BUILD_VERSION = 0x80000022, 0x80000033, 0x32


def read_macho(data: bytes) -> list[Library]:
    """One Library per slice: one for a thin file, one per architecture for a universal one."""
    if struct.unpack_from(">I", data)[0] == 0xCAFEBABE:
        count, = struct.unpack_from(">I", data, 4)
        slices = [struct.unpack_from(">iIII", data, 8 + 20 * i) for i in range(count)]
        libs = []
        for cpu, _subtype, offset, size in slices:
            lib = _read_thin(data[offset:offset + size])
            if MACHO_CPUS.get(cpu) != lib.machine:
                raise ValueError(f"the slice at {offset} is {lib.machine}, its entry says {cpu:#x}")
            libs.append(lib)
        return libs
    return [_read_thin(data)]


def _read_thin(data: bytes) -> Library:
    magic, cpu, _subtype, filetype, ncmds = struct.unpack_from("<IiIII", data)
    if magic != 0xFEEDFACF:
        raise ValueError("not a 64-bit little-endian Mach-O file")
    lib = Library("Mach-O", MACHO_CPUS.get(cpu, f"cpu {cpu:#x}"),
                  kind={6: "dylib", 2: "executable"}.get(filetype, f"filetype {filetype}"))
    offset = 32
    for _ in range(ncmds):
        cmd, size = struct.unpack_from("<II", data, offset)
        if cmd in LC_LOAD_DYLIBS:
            lib.needed.add(_cstring(data, offset + struct.unpack_from("<I", data, offset + 8)[0]))
        elif cmd == LC_DYLD_INFO_ONLY:
            trie, trie_size = struct.unpack_from("<II", data, offset + 40)
            lib.exports |= _export_trie(data[trie:trie + trie_size])
        elif cmd == LC_DYLD_EXPORTS_TRIE:
            trie, trie_size = struct.unpack_from("<II", data, offset + 8)
            lib.exports |= _export_trie(data[trie:trie + trie_size])
        elif cmd == LC_BUILD_VERSION:
            minos, = struct.unpack_from("<I", data, offset + 12)
            lib.versions.add(f"macos {minos >> 16}.{minos >> 8 & 0xFF}")
        offset += size
    return lib


def _uleb(data: bytes, at: int) -> tuple[int, int]:
    value = shift = 0
    while True:
        byte = data[at]
        value |= (byte & 0x7F) << shift
        at, shift = at + 1, shift + 7
        if byte < 0x80:
            return value, at


def _export_trie(trie: bytes) -> set[str]:
    """The exported names of dyld's export trie, without the C leading underscore."""
    names, stack = set(), [(0, "")]
    while stack and trie:
        node, prefix = stack.pop()
        terminal, at = _uleb(trie, node)
        if terminal:
            names.add(prefix[1:] if prefix.startswith("_") else prefix)
        at += terminal
        children, at = trie[at], at + 1
        for _ in range(children):
            end = trie.index(b"\0", at)
            edge = trie[at:end].decode("ascii")
            child, at = _uleb(trie, end + 1)
            stack.append((child, prefix + edge))
    return names


def read(data: bytes) -> list[Library]:
    """Every slice of an ELF, PE or Mach-O binary."""
    if data[:4] == b"\x7fELF":
        return [read_elf(data)]
    if data[:2] == b"MZ":
        return [read_pe(data)]
    return read_macho(data)
