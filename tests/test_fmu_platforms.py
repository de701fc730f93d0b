"""Every FMU carries a binary for every desktop platform, each loadable where it is meant to be.

Read from the binaries' own headers (tests/support/binary_headers.py) and cross-checked with `file`:

- each FMU (the C family and the exported family, FMI 2.0 and 3.0) holds exactly the platform
  folders of fmus/README.md, "Platforms": FMI 2.0 linux64, win64, darwin64; FMI 3.0
  x86_64-linux, aarch64-linux, x86_64-windows, x86_64-darwin, aarch64-darwin;
- each binary is a shared library of its folder's architecture(s) (darwin64: one universal file
  with x86_64 and arm64), exports the FMI functions of its version and nothing else, and needs
  only the platform's C library: libc and libm on Linux, the Universal CRT and KERNEL32 on
  Windows, libSystem on macOS;
- no ELF binary needs a symbol version above glibc 2.17 (.gnu.version_r), so that the FMUs
  load on RHEL 7 and every later Linux; the macOS ones need macOS 11;
- the .gnu.version_r reader agrees with binutils' readelf, and the universal darwin64 file
  (tools/lipo.py) with LLVM's lipo, whose slices are the thin libraries unchanged.

The macOS binaries cannot run here; the Linux and Windows ones run in tests/test_fmu_aarch64.py
and tests/test_fmu_windows.py.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest

from support.binary_headers import glibc_version, read
from conftest import DIST, MODELS, PLANTS, ROOT
from test_fmu_fmi3 import fmi3_function_names
from test_fmu_symbols import fmi2_function_names

GLIBC_BASELINE = (2, 17)
FOLDERS = {
    "fmi2": {"linux64": ["x86_64"], "win64": ["x86_64"], "darwin64": ["x86_64", "arm64"]},
    "fmi3": {"x86_64-linux": ["x86_64"], "aarch64-linux": ["aarch64"],
             "x86_64-windows": ["x86_64"], "x86_64-darwin": ["x86_64"],
             "aarch64-darwin": ["arm64"]},
}
FORMATS = {"linux": ("ELF", "shared object"), "windows": ("PE", "DLL"), "darwin": ("Mach-O", "dylib")}
C_LIBRARIES = {
    "ELF": re.compile(r"libc\.so\.6|libm\.so\.6"),
    "PE": re.compile(r"(?i)kernel32\.dll|api-ms-win-crt-[a-z]+-l1-1-0\.dll|ucrtbase\.dll|msvcrt\.dll"),
    "Mach-O": re.compile(r"/usr/lib/libSystem\.B\.dylib"),
}
# zig's Mach-O linker exports the two symbols every image has (Apple's ld keeps them private):
# data, with names reserved to the implementation, that no FMI importer looks up.
MACHO_LINKER_SYMBOLS = {"__dso_handle", "_mh_dylib_header"}
# What `file` says of each architecture.
FILE_WORDS = {"x86_64": ("x86-64", "x86_64"), "aarch64": ("aarch64",), "arm64": ("arm64",)}

FMUS = ([("fmi2", DIST / f"{m}.fmu") for m in MODELS] + [("fmi3", DIST / "fmi3" / f"{m}.fmu") for m in MODELS]
        + [("fmi2", DIST / "exported" / f"{m}.fmu") for m in PLANTS]
        + [("fmi3", DIST / "exported" / "fmi3" / f"{m}.fmu") for m in PLANTS])


def binaries(fmu: Path) -> dict[str, tuple[str, bytes]]:
    """binaries/ folder -> (file name, bytes) of the one binary in it."""
    if not fmu.exists():
        pytest.fail(f"{fmu} is missing: run `make fmus`")
    found = {}
    with zipfile.ZipFile(fmu) as archive:
        for name in archive.namelist():
            parts = name.split("/")
            if parts[0] == "binaries" and len(parts) == 3 and parts[2]:
                assert parts[1] not in found, f"{fmu.name}: two binaries in {parts[1]}"
                found[parts[1]] = (parts[2], archive.read(name))
    return found


def fmu_id(case) -> str:
    version, path = case
    return f"{path.parent.name}/{path.stem}" if path.parent != DIST else f"{version}/{path.stem}"


@pytest.mark.parametrize("case", FMUS, ids=[fmu_id(c) for c in FMUS])
def test_every_platform_folder_holds_a_library_of_its_architectures(case, tmp_path):
    version, fmu = case
    found = binaries(fmu)
    assert sorted(found) == sorted(FOLDERS[version]), f"{fmu.name}: {sorted(found)}"
    for folder, (name, data) in found.items():
        system = next(s for s in FORMATS if s in folder) if version == "fmi3" else \
            {"linux64": "linux", "win64": "windows", "darwin64": "darwin"}[folder]
        fmt, kind = FORMATS[system]
        libs = read(data)
        assert [(lib.format, lib.kind) for lib in libs] == [(fmt, kind)] * len(libs), folder
        assert [lib.machine for lib in libs] == FOLDERS[version][folder], folder
        assert name.endswith({"ELF": ".so", "PE": ".dll", "Mach-O": ".dylib"}[fmt]), name
        (tmp_path / name).write_bytes(data)
        said = subprocess.run(["file", "-b", str(tmp_path / name)], capture_output=True, text=True,
                              check=True).stdout
        for arch in FOLDERS[version][folder]:
            assert any(word in said for word in FILE_WORDS[arch]), f"{folder}: file says {said}"
        print(f"{fmu_id(case)} {folder}/{name}: {said.strip()[:90]}")


@pytest.mark.parametrize("case", FMUS, ids=[fmu_id(c) for c in FMUS])
def test_libraries_export_fmi_only_and_need_only_the_c_library(case):
    version, fmu = case
    expected = fmi2_function_names() if version == "fmi2" else fmi3_function_names()
    exports = {}
    for folder, (_name, data) in binaries(fmu).items():
        for lib in read(data):
            extra = MACHO_LINKER_SYMBOLS if lib.format == "Mach-O" else set()
            assert lib.exports - extra <= expected, f"{folder}: {sorted(lib.exports - extra - expected)}"
            exports[folder, lib.machine] = lib.exports - extra
            others = {n for n in lib.needed if not C_LIBRARIES[lib.format].fullmatch(n)}
            assert lib.needed and not others, f"{folder}: needs {sorted(others)}"
    # The C family exports every function of its version; each family the same on every platform.
    if fmu.parent.name != "exported" and fmu.parent.parent.name != "exported":
        assert all(e == expected for e in exports.values()), sorted(exports)
    assert len({frozenset(e) for e in exports.values()}) == 1, exports.keys()


@pytest.mark.parametrize("case", FMUS, ids=[fmu_id(c) for c in FMUS])
def test_linux_libraries_need_at_most_glibc_2_17_and_macos_ones_macos_11(case):
    version, fmu = case
    for folder, (_name, data) in binaries(fmu).items():
        for lib in read(data):
            if lib.format == "ELF":
                needed = glibc_version(lib.versions)
                print(f"{fmu_id(case)} {folder}: GLIBC_{'.'.join(map(str, needed))}")
                assert needed <= GLIBC_BASELINE, f"{folder}: needs {sorted(lib.versions)}"
                assert needed > (0,), f"{folder}: no glibc version read"
            if lib.format == "Mach-O":
                assert lib.versions == {"macos 11.0"}, f"{folder} {lib.machine}: {lib.versions}"


def test_version_needs_read_as_readelf_reads_them(tmp_path):
    """The .gnu.version_r reader against binutils' readelf, on one binary per architecture."""
    for folder in ("x86_64-linux", "aarch64-linux"):
        name, data = binaries(DIST / "fmi3" / "TwoLinkArm.fmu")[folder]
        (tmp_path / name).write_bytes(data)
        out = subprocess.run(["readelf", "-V", "-W", str(tmp_path / name)], capture_output=True,
                             text=True, check=True).stdout
        needs = out.split("Version needs section", 1)[1]
        files = re.findall(r"File: (\S+)\s+Cnt: (\d+)", needs)
        names = re.findall(r"Name: (\S+)\s+Flags", needs)
        expected, at = set(), 0
        for file, count in files:
            expected |= {f"{file}:{n}" for n in names[at:at + int(count)]}
            at += int(count)
        assert read(data)[0].versions == expected, folder


def test_universal_library_reads_as_llvm_lipo_reads_it(tmp_path):
    """tools/lipo.py's darwin64 file against LLVM's lipo: the architectures, and each slice
    extracted unchanged from the thin library it was merged from."""
    lipo = shutil.which("llvm-lipo") or shutil.which("llvm-lipo-14")
    if lipo is None:
        pytest.skip("llvm-lipo is not installed (Debian package llvm)")
    name, data = binaries(DIST / "TwoLinkArm.fmu")["darwin64"]
    (tmp_path / name).write_bytes(data)
    info = subprocess.run([lipo, "-archs", str(tmp_path / name)], capture_output=True, text=True,
                          check=True).stdout.split()
    assert info == ["x86_64", "arm64"]
    for arch, folder in (("x86_64", "x86_64-darwin"), ("arm64", "aarch64-darwin")):
        thin = tmp_path / f"{arch}.dylib"
        subprocess.run([lipo, str(tmp_path / name), "-thin", arch, "-output", str(thin)], check=True)
        built = ROOT / "fmus" / "build" / "bin" / "fmi2" / folder / name
        assert thin.read_bytes() == built.read_bytes(), arch
