"""One extraction and one loaded binary per FMU file and process (cosim.engine.fmu_archive.Library):
instances that share it are independent, a changed file is loaded again, an FMU that may be
instantiated only once per process gets its own, and nothing is left behind at exit."""

from __future__ import annotations

import os
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np

from conftest import ROOT
from cosim.engine.fmu import open_fmu
from cosim.engine.fmu_archive import Library
from cosim.engine.master import Master

ARM = ROOT / "fmus" / "dist" / "TwoLinkArm.fmu"


def arm(name: str, path: Path, q0: float):
    component = open_fmu(name, path)
    component.add_setting(f"components.{name}.parameters", "disturbance", True, "parameters")
    component.add_setting(f"components.{name}.start", "q", [q0, 1.0], "start")
    return component


def run(components, stop=2.0):
    master = Master(components, [], 0.0, stop, 1e-3)
    recording = master.run()
    assert recording.error is None, recording.error
    return recording


def test_two_instances_of_one_file_share_its_library_and_not_their_states():
    together = run([arm("a", ARM, 1.0), arm("b", ARM, -0.5)])
    alone_a, alone_b = run([arm("a", ARM, 1.0)]), run([arm("b", ARM, -0.5)])
    assert np.array_equal(together.column("a.q[1]"), alone_a.column("a.q[1]"))
    assert np.array_equal(together.column("b.q[1]"), alone_b.column("b.q[1]"))
    a, b = arm("a", ARM, 1.0), arm("b", ARM, 1.0)
    a.instantiate(0.0)
    b.instantiate(0.0)
    try:
        assert a.library is b.library and a.comp != b.comp
    finally:
        a.close()
        b.close()
    assert Path(Library.of(a).unzipdir).is_dir()  # shared: kept for the next run


def test_a_rewritten_file_is_loaded_again(tmp_path):
    copy = tmp_path / "TwoLinkArm.fmu"
    copy.write_bytes(ARM.read_bytes())
    first = open_fmu("a", copy)
    first.instantiate(0.0)
    library = first.library
    first.close()
    os.utime(copy, ns=(1, 1))  # another version of the file
    second = open_fmu("a", copy)
    second.instantiate(0.0)
    try:
        assert second.library is not library
    finally:
        second.close()


def test_an_fmu_instantiated_once_per_process_gets_a_library_of_its_own(tmp_path):
    once = tmp_path / "Once.fmu"
    with zipfile.ZipFile(ARM) as source, zipfile.ZipFile(once, "w") as target:
        for item in source.infolist():
            data = source.read(item)
            if item.filename == "modelDescription.xml":
                data = data.replace(b"<CoSimulation", b'<CoSimulation canBeInstantiatedOnlyOncePerProcess="true"', 1)
            target.writestr(item, data)
    a, b = arm("a", once, 1.0), arm("b", once, 1.0)
    a.instantiate(0.0)
    b.instantiate(0.0)
    folders = [Path(a.unzipdir), Path(b.unzipdir)]
    assert a.library is not b.library and folders[0] != folders[1]
    a.close()
    b.close()
    assert not any(folder.exists() for folder in folders)


def test_the_shared_folders_are_removed_when_the_process_ends(tmp_path):
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    code = ("from cosim.engine.run import run; import sys; "
            "[run(sys.argv[1], ['time.stop=0.05']) for _ in range(3)]; "
            "import os; print(len(os.listdir(os.environ['TMPDIR'])))")
    done = subprocess.run([sys.executable, "-c", code, str(ROOT / "scenarios" / "section5_fmu" / "aftc_ism.yaml")],
                          env={**os.environ, "TMPDIR": str(tmp)}, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split()[-1] == "4"   # one folder per FMU file while running, for 3 runs
    assert list(tmp.iterdir()) == []


def test_functions_typed_once_a_process_are_typed_as_fmpy_types_them(tmp_path):
    """Every binary after the first takes its FMI functions' types from the table the first
    load read (once_typed); they are those fmpy's own slave classes give each load."""
    from fmpy import extract
    from fmpy.fmi2 import FMU2Slave
    from fmpy.fmi3 import FMU3Slave

    from cosim.engine.fmu_archive import once_typed

    for slave_class, fmu in ((FMU2Slave, ARM), (FMU3Slave, ROOT / "fmus" / "dist" / "fmi3" / "TwoLinkArm.fmu")):
        folder = extract(str(fmu), str(tmp_path / slave_class.__name__))
        arguments = dict(guid="", unzipDirectory=folder, modelIdentifier="TwoLinkArm")
        theirs = slave_class(**arguments)
        ours = [once_typed(slave_class)(**arguments) for _ in range(2)]
        assert once_typed(slave_class).table is not None
        assert type(ours[0]).__name__ == slave_class.__name__
        for slave in ours:
            assert slave._functions.keys() == theirs._functions.keys()
            for name, function in slave._functions.items():
                expected = theirs._functions[name]
                assert (function.argtypes, function.restype) == (expected.argtypes, expected.restype), name
