"""The ``cosim`` command line: schema, info, validate, run, exit codes, results files."""

from __future__ import annotations

import csv
import hashlib
import io
import json
import math
import subprocess
import xml.etree.ElementTree as ET
import zipfile

import jsonschema
import numpy as np
import pytest
import yaml

from conftest import ROOT, fmu_file
from support.study_helpers import Terminal

from cosim import __distribution__, __version__, cli

SECTION5 = ROOT / "scenarios" / "section5.yaml"
COSIM = ROOT / ".venv" / "bin" / "cosim"


def run_cli(capsys, *argv):
    code = cli.main(list(argv))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_schema_accepts_section5_and_rejects_an_unknown_field(capsys):
    """The printed JSON Schema, checked by an independent validator (jsonschema)."""
    code, out, _ = run_cli(capsys, "schema")
    assert code == 0
    schema = json.loads(out)
    document = yaml.safe_load(SECTION5.read_text())
    jsonschema.validate(document, schema)
    document["components"]["arm"]["colour"] = "red"
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(document, schema)


def input_dependencies(path):
    """Output name -> the inputs it depends on, read from modelDescription.xml (FMI 2.0: the
    dependencies list inputs and states; only inputs make an output feedthrough)."""
    with zipfile.ZipFile(path) as archive:
        root = ET.fromstring(archive.read("modelDescription.xml"))
    variables = list(root.find("ModelVariables"))
    depends = {}
    for unknown in root.find("ModelStructure").find("Outputs"):
        name = variables[int(unknown.get("index")) - 1].get("name")
        deps = [variables[int(i) - 1] for i in (unknown.get("dependencies") or "").split()]
        depends[name] = sorted(v.get("name") for v in deps if v.get("causality") == "input")
    return depends


@pytest.mark.parametrize("model", ["TwoLinkArm", "HarmonicDrive", "ActuatorFault"])
def test_info_shows_the_model_structure(capsys, model):
    """`cosim info` lists each output with the inputs it depends on, as modelDescription.xml."""
    code, out, _ = run_cli(capsys, "info", str(fmu_file(model)))
    assert code == 0
    for output, deps in input_dependencies(fmu_file(model)).items():
        line = next(l for l in out.splitlines() if l.strip().startswith(output + " "))
        if deps == []:
            assert "not feedthrough" in line
        else:
            assert line.split("<-")[1].strip() == ", ".join(deps)


def test_info_of_a_missing_file_is_exit_2(capsys, tmp_path):
    code, _, err = run_cli(capsys, "info", str(tmp_path / "none.fmu"))
    assert code == 2 and err.strip().endswith("no such file")


def test_validate_section5(capsys):
    code, out, err = run_cli(capsys, "validate", str(SECTION5))
    assert code == 0 and err == ""
    assert "order: controller -> fault -> drive -> arm" in out


def read_csv(path):
    with open(path) as handle:
        rows = list(csv.reader(handle))
    return rows[0], np.array(rows[1:], dtype=float)


def test_run_writes_timeseries_and_summary(capsys, tmp_path):
    """Section 5 shortened to 4 s: CSV columns named as in the scenario, every sample, and a
    summary whose hashes and metrics can be checked independently of the code that wrote them."""
    out = tmp_path / "s5"
    code, stdout, err = run_cli(capsys, "run", str(SECTION5), "--out", str(out), "--set", "time.stop=4")
    assert code == 0, err
    header, table = read_csv(out / "timeseries.csv")
    assert header[:5] == ["time", "arm.q[1]", "arm.q[2]", "arm.dq[1]", "arm.dq[2]"]
    assert "controller.tau[2]" in header and "fault.gamma[1]" in header
    assert table.shape[0] == 4001
    np.testing.assert_allclose(table[:, 0], np.arange(4001) * 1e-3, atol=1e-12)
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "ok"
    assert summary["scenario"]["name"] == "section5"
    assert summary["scenario"]["sha256"] == hashlib.sha256(SECTION5.read_bytes()).hexdigest()
    for name, model in (("arm", "TwoLinkArm"), ("drive", "HarmonicDrive"), ("fault", "ActuatorFault")):
        assert summary["fmus"][name]["sha256"] == hashlib.sha256(fmu_file(model).read_bytes()).hexdigest()
    assert summary["package"]["version"] == __version__
    assert summary["wall_time"] > 0
    # (66)-(67) recomputed from the CSV: e = q - qRef over 3 < t <= 4 s
    t = table[:, 0]
    col = {name: table[:, i] for i, name in enumerate(header)}
    window = (t > 3.0) & (t <= 4.0)
    e1 = col["arm.q[1]"] - col["reference.qRef[1]"]
    e2 = col["arm.q[2]"] - col["reference.qRef[2]"]
    ep = math.sqrt(np.mean(e1[window] ** 2 + e2[window] ** 2))
    etau = math.sqrt(np.mean(col["controller.tau[1]"][window] ** 2 + col["controller.tau[2]"][window] ** 2))
    assert summary["metrics"]["Ep"] == pytest.approx(ep, rel=1e-9)
    assert summary["metrics"]["Etau"] == pytest.approx(etau, rel=1e-12)
    assert "Ep" in stdout and "Etau" in stdout


def test_record_interval_thins_the_samples(capsys, tmp_path):
    out = tmp_path / "thin"
    code, _, err = run_cli(capsys, "run", str(SECTION5), "--out", str(out), "--set", "time.stop=1",
                           "--set", "record.interval=0.01")
    assert code == 0
    _, table = read_csv(out / "timeseries.csv")
    np.testing.assert_allclose(table[:, 0], np.arange(101) * 0.01, atol=1e-12)
    assert err.strip().startswith("warning: ") and "metrics are null" in err
    assert json.loads((out / "summary.json").read_text())["metrics"]["Ep"] is None


def test_progress_bar_only_on_a_terminal_for_long_runs():
    assert cli.show_progress(Terminal(), 200_000, 5)          # about 3 s
    assert not cli.show_progress(Terminal(), 20_000, 5)       # Section 5: about 0.3 s
    assert not cli.show_progress(io.StringIO(), 200_000, 5)
    assert not cli.show_progress(Terminal(), 200_000, 5, disabled=True)


@pytest.mark.slow
def test_console_script_exit_codes_and_no_traceback(tmp_path):
    """The installed `cosim` script: 2 for a bad scenario or command line, one line, no traceback;
    no progress output when stderr is not a terminal."""
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: x\ntime: {stop: 1, step: 0.001}\ncomponents: {a: {source: step}}\nextra: 1\n")
    proc = subprocess.run([str(COSIM), "validate", str(bad)], capture_output=True, text=True)
    assert proc.returncode == 2
    assert proc.stderr.strip() == f"error: {bad}: extra: unknown field"
    proc = subprocess.run([str(COSIM), "frobnicate"], capture_output=True, text=True)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    proc = subprocess.run([str(COSIM), "run", str(SECTION5), "--out", str(tmp_path / "o"),
                           "--set", "time.stop=0.5", "--set", "metrics.window=[0.1, 0.5]"],
                          capture_output=True, text=True)
    assert proc.returncode == 0 and proc.stderr == ""


def test_leave_runs_atexit_and_flushes_before_the_process_ends():
    """cli.leave ends the process with its code after the atexit functions and with the
    buffered output written (stdout to a pipe is block-buffered)."""
    program = ("import atexit, sys\nfrom cosim import cli\n"
               "atexit.register(lambda: print('atexit ran'))\n"
               "print('written', end=' ')\nsys.stderr.write('err')\ncli.leave(3)\nprint('not reached')\n")
    proc = subprocess.run([str(ROOT / ".venv" / "bin" / "python"), "-c", program], capture_output=True, text=True)
    assert (proc.returncode, proc.stdout, proc.stderr) == (3, "written atexit ran\n", "err")


def test_leave_lets_the_interpreter_wait_for_a_thread_that_is_not_a_daemon():
    """With a non-daemon thread running, cli.leave returns: the interpreter's exit joins it."""
    import gc
    import threading
    release = threading.Event()
    worker = threading.Thread(target=release.wait)
    worker.start()
    try:
        assert cli.leave(0) is None
    finally:
        gc.unfreeze()  # leave froze this process's objects for its exit
        release.set()
        worker.join()


def test_progress_bar_is_drawn_on_a_terminal(capsys, tmp_path, monkeypatch):
    """With stderr a terminal and a run expected to be long, tqdm draws on stderr."""
    terminal = Terminal()
    monkeypatch.setattr(cli, "SECONDS_PER_STEP", (1.0, 1.0))   # every run counts as long
    monkeypatch.setattr("sys.stderr", terminal)
    code = cli.main(["run", str(SECTION5), "--out", str(tmp_path / "p"), "--set", "time.stop=0.2",
                     "--set", "metrics.window=[0, 0.2]"])
    assert code == 0
    assert "/201 [" in terminal.getvalue() and "step/s" in terminal.getvalue()


def test_the_guides_annotated_example_is_the_section5_scenario():
    """The annotated example of the scenarios page is scenarios/section5.yaml itself, included
    from the file (the site's build, tests/test_docs.py, fails on a missing file)."""
    page = ROOT / "docs" / "guide" / "scenarios.md"
    included = page.read_text().split("```{literalinclude} ", 1)[1].split("\n", 1)[0]
    assert (page.parent / included).resolve() == SECTION5.resolve()


def test_the_package_names_its_distribution_as_pyproject_and_the_installed_metadata_do():
    """summary.json's package (cosim.__distribution__, __version__) is what pyproject.toml
    declares and what the installed distribution's metadata says."""
    import tomllib
    from importlib import metadata

    from conftest import ROOT

    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert (__distribution__, __version__) == (project["name"], project["version"])
    assert metadata.version(__distribution__) == __version__
