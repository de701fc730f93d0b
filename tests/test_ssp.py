"""SSP archives: ``cosim export-ssp`` and ``cosim run FILE.ssp``, checked against the SSP schema
and against two other SSP masters.

- The exported SystemStructure.ssd validates against the SSP 1.0 schema FMPy ships.
- ``cosim run`` of the archive gives the same samples as ``cosim run`` of the YAML (1e-12; the
  FMU calls are the same, so they are equal).
- libcosim (libcosimpy ``CosimExecution.from_ssp_file``) runs the archive itself; its fixed-step
  master is a Jacobi scheme, so ``--set algorithm=jacobi`` on our side must agree to 1e-9.
  libcosim's SSP loader drops the start values of outputs (the arm's q, dq) with the warning
  "Non-input causality for variable arm:q[1]": the child process applies them through
  libcosim's own API (``real_initial_value``). libcosim can take the process down on misuse,
  so its part runs in a child Python process (this file run as a script).
- FMPy's ``simulate_ssp`` runs the archive too. It does not apply the ssd's parameter bindings
  (it takes one parameter set as an argument: the archive's bindings are passed that way), it
  starts every connection at 0.0 in the first step instead of the outputs at t = 0, and its
  sample at t holds the values after the step from t. The comparison accounts for the last
  point and uses a variant of the chain whose connected signals are 0 at t = 0 (command 0, the
  fault's bias from 0.5 s): then the first step is the same in both.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from conftest import MODELS, ROOT, fmu_file  # noqa: E402

CHAIN = ROOT / "scenarios" / "chain_fmu.yaml"
COSIM = ROOT / ".venv" / "bin" / "cosim"
STOP = 5.0
STEPS = 5000
AGREEMENT = 1e-9
ZERO_START = ["components.fault.start.tauIn=[0.0, 0.0]", "components.drive.start.tauRef=[0.0, 0.0]",
              "components.fault.parameters.bias=[2.0, 1.0]", "components.fault.parameters.tOnset=[0.5, 0.5]"]
"""The chain with every connected signal 0 at t = 0 (for FMPy's zero start of connections)."""


def cosim(*args) -> subprocess.CompletedProcess:
    """The ``cosim`` command in a child process (its exit code and one-line errors)."""
    return subprocess.run([str(COSIM), *map(str, args)], capture_output=True, text=True,
                          timeout=600, cwd=ROOT)


def export(tmp_path: Path, *overrides, name="chain.ssp") -> Path:
    """The chain exported with ``cosim export-ssp``."""
    for model in MODELS:
        fmu_file(model)
    out = tmp_path / name
    sets = [a for o in overrides for a in ("--set", o)]
    result = cosim("export-ssp", CHAIN, "--out", out, *sets)
    assert result.returncode == 0, result.stderr
    return out


def signals(source, overrides=()) -> dict:
    """The recorded signals of a run through the one run path."""
    from cosim.engine.run import run
    outcome = run(source, list(overrides))
    assert outcome.status == "ok", outcome.error
    return {"time": outcome.recording.time, **outcome.signals()}


def read_csv(path: Path) -> tuple[list[str], np.ndarray]:
    """Header and values of a timeseries.csv."""
    with open(path) as handle:
        header = handle.readline().strip().split(",")
    return header, np.loadtxt(path, delimiter=",", skiprows=1)


# -- the archive --------------------------------------------------------------------------------


def test_exported_ssd_validates_against_the_ssp_schema(tmp_path):
    """SystemStructure.ssd is valid SSP 1.0 (FMPy's copy of the schema), names every FMU under
    resources/, and declares a unit for every connector the FMU gives one."""
    import fmpy.ssp
    from lxml import etree
    ssp = export(tmp_path)
    schema = etree.XMLSchema(file=str(Path(fmpy.ssp.__file__).parent / "schema" / "SystemStructureDescription.xsd"))
    with zipfile.ZipFile(ssp) as archive:
        root = etree.fromstring(archive.read("SystemStructure.ssd"))
        members = set(archive.namelist())
    assert schema.validate(root), schema.error_log
    assert {"resources/ActuatorFault.fmu", "resources/HarmonicDrive.fmu", "resources/TwoLinkArm.fmu"} <= members
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
          "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon"}
    units = {u.get("name") for u in root.findall("ssd:Units/ssc:Unit", ns)}
    q1 = root.find("ssd:System/ssd:Elements/ssd:Component[@name='arm']/ssd:Connectors/"
                   "ssd:Connector[@name='q[1]']/ssc:Real", ns)
    assert q1.get("unit") == "rad" and "rad" in units
    used = {r.get("unit") for r in root.iterfind(".//ssd:Connector/ssc:Real", ns) if r.get("unit")}
    assert used <= units
    experiment = root.find("ssd:DefaultExperiment", ns)
    assert (float(experiment.get("startTime")), float(experiment.get("stopTime"))) == (0.0, 10.0)
    assert len(root.findall("ssd:System/ssd:Connections/ssd:Connection", ns)) == 6


def test_running_the_archive_equals_running_the_yaml(tmp_path):
    """``cosim run chain.ssp`` and ``cosim run chain_fmu.yaml``: the same columns and samples."""
    ssp = export(tmp_path)
    for source, out in ((ssp, "from_ssp"), (CHAIN, "from_yaml")):
        result = cosim("run", source, "--out", tmp_path / out, "--set", f"time.stop={STOP}")
        assert result.returncode == 0, result.stderr
    header_ssp, data_ssp = read_csv(tmp_path / "from_ssp" / "timeseries.csv")
    header_yaml, data_yaml = read_csv(tmp_path / "from_yaml" / "timeseries.csv")
    assert header_ssp == header_yaml and data_ssp.shape == data_yaml.shape == (STEPS + 1, len(header_yaml))
    assert np.ptp(data_yaml[:, header_yaml.index("arm.q[1]")]) > 0.5
    difference = np.abs(data_ssp - data_yaml).max()
    print(f"|ssp - yaml| = {difference:.1e}")
    assert difference <= 1e-12
    summary = json.loads((tmp_path / "from_ssp" / "summary.json").read_text())
    assert summary["status"] == "ok"


def test_the_document_read_back_is_the_document_written(tmp_path):
    """Every field survives the archive: values, arrays, periods, algorithm, record, sections."""
    from cosim.engine.run import read
    from cosim.engine.ssp_read import read_document
    extra = ["algorithm=jacobi", "record.interval=0.002", "record.variables=[arm.q, drive.tau]",
             "components.drive.period=0.002", "components.arm.parameters.dAmp[2]=0.5",
             "requirements=[{name: q1, kind: bound, signal: 'arm.q[1]', max: 3.0}]"]
    ssp = export(tmp_path, *extra)
    written, _ = read(CHAIN, extra)
    back = read_document(ssp)
    for name, component in back["components"].items():
        assert Path(component.pop("fmu")).read_bytes() == (CHAIN.parent / written["components"][name].pop("fmu")).read_bytes()
    assert back == written


def test_a_bare_ssd_with_its_fmus_beside_it_runs(tmp_path):
    """An unpacked archive (SystemStructure.ssd and resources/) runs like the archive."""
    ssp = export(tmp_path)
    folder = tmp_path / "unpacked"
    with zipfile.ZipFile(ssp) as archive:
        archive.extractall(folder)
    packed, unpacked = signals(ssp, [f"time.stop={STOP}"]), signals(folder / "SystemStructure.ssd", [f"time.stop={STOP}"])
    assert packed.keys() == unpacked.keys()
    assert all(np.array_equal(packed[n], unpacked[n]) for n in packed)


# -- refusals -----------------------------------------------------------------------------------


def test_export_refuses_a_scenario_with_a_python_component(tmp_path):
    result = cosim("export-ssp", ROOT / "scenarios" / "section5.yaml", "--out", tmp_path / "x.ssp")
    assert result.returncode == 2 and not (tmp_path / "x.ssp").exists()
    assert result.stderr.strip().splitlines() == [
        f"error: {ROOT / 'scenarios' / 'section5.yaml'}: components.reference: is a source "
        "component, not an FMU: an SSP archive holds FMUs only"]


def test_export_refuses_an_out_that_is_not_an_ssp(tmp_path):
    result = cosim("export-ssp", CHAIN, "--out", tmp_path / "chain.zip")
    assert result.returncode == 2 and len(result.stderr.strip().splitlines()) == 1
    assert "--out" in result.stderr and ".ssp" in result.stderr


def rewritten(ssp: Path, tmp_path: Path, edit) -> Path:
    """A copy of the archive with its SystemStructure.ssd text edited."""
    out = tmp_path / f"edited_{len(list(tmp_path.iterdir()))}.ssp"
    with zipfile.ZipFile(ssp) as source, zipfile.ZipFile(out, "w") as target:
        for item in source.infolist():
            data = source.read(item)
            if item.filename == "SystemStructure.ssd":
                text = data.decode()
                changed = edit(text)
                assert changed != text, "the edit must change the file"
                data = changed.encode()
            target.writestr(item, data)
    return out


CONNECTION = ('<ssd:Connection startElement="fault" startConnector="tauOut[1]" '
              'endElement="drive" endConnector="tauRef[1]" />')
REFUSED = {
    "subsystem": (lambda t: t.replace("</ssd:Elements>", '<ssd:System name="inner" /></ssd:Elements>'),
                  "ssd:System 'inner': a subsystem: not supported"),
    "transformation": (lambda t: t.replace(CONNECTION, CONNECTION[:-3] + '><ssc:LinearTransformation '
                                           'factor="2.0" /></ssd:Connection>'),
                       "ssd:Connection fault.tauOut[1] -> drive.tauRef[1]: ssc:LinearTransformation is not supported"),
    "system connector": (lambda t: t.replace(CONNECTION, CONNECTION.replace('endElement="drive" ', '')),
                         "ssd:Connection fault.tauOut[1] -> (system).tauRef[1]: connections to the "
                         "system's own connectors are not supported"),
    "model exchange": (lambda t: t.replace('implementation="CoSimulation"', 'implementation="ModelExchange"', 1),
                       "ssd:Component 'fault': implementation 'ModelExchange': only Co-Simulation is supported"),
    "outside the archive": (lambda t: t.replace('source="resources/TwoLinkArm.fmu"', 'source="../TwoLinkArm.fmu"'),
                            "ssd:Component 'arm' source='../TwoLinkArm.fmu': only files inside the archive"),
    "parameter mapping": (lambda t: t.replace("</ssd:ParameterValues>", "</ssd:ParameterValues>"
                                              '<ssd:ParameterMapping source="m.ssm" />', 1),
                          "ssd:ParameterMapping: parameter mappings are not supported"),
    "SSP 2.0": (lambda t: t.replace('version="1.0" name="chain_fmu"', 'version="2.0" name="chain_fmu"'),
                "ssd:SystemStructureDescription 'chain_fmu': version '2.0': only SSP 1.0 is supported"),
    "signal dictionary": (lambda t: t.replace("</ssd:Connections>", "</ssd:Connections><ssd:SignalDictionaries>"
                                              '<ssd:SignalDictionary name="d" source="d.ssb" />'
                                              "</ssd:SignalDictionaries>"),
                          "ssd:SignalDictionaries: signal dictionaries are not supported"),
}


@pytest.mark.parametrize("feature", REFUSED)
def test_unsupported_ssp_features_are_refused_in_one_line(tmp_path, feature):
    """``cosim validate`` of an archive using a feature the master cannot run: exit 2, one line
    naming the element."""
    edit, message = REFUSED[feature]
    ssp = rewritten(export(tmp_path), tmp_path, edit)
    result = cosim("validate", ssp)
    lines = result.stderr.strip().splitlines()
    assert result.returncode == 2 and len(lines) == 1, result.stderr
    assert lines[0].startswith(f"error: {ssp}: {message}"), lines[0]


def test_a_bad_parameter_in_an_archive_names_the_component(tmp_path):
    """The FMU's refusal of a value from the archive reaches the user as for a YAML file."""
    ssp = rewritten(export(tmp_path), tmp_path,
                    lambda t: t.replace('<ssv:Parameter name="Tlag[1]">\n                    <ssv:Real value="0.02" />',
                                        '<ssv:Parameter name="Tlag[1]">\n                    <ssv:Real value="-1.0" />'))
    result = cosim("validate", ssp)
    assert result.returncode == 2 and len(result.stderr.strip().splitlines()) == 1
    assert f"{ssp}: components.drive" in result.stderr and "Tlag[1]" in result.stderr


# -- another tool's archive ----------------------------------------------------------------------


HAND_WRITTEN = """<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="handmade"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    xmlns:osp="http://opensimulationplatform.com/SSP/OSPAnnotations">
  <ssd:System name="handmade">
    <ssd:Elements>
      <ssd:Component name="arm" source="resources/TwoLinkArm.fmu">
        <ssd:Connectors>
          <ssd:Connector name="tau[1]" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="tau[2]" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="q[1]" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding source="resources/arm.ssv"/>
        </ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="drive" source="resources/HarmonicDrive.fmu">
        <ssd:Annotations>
          <ssc:Annotation type="com.opensimulationplatform"><osp:StepSizeHint value="0.002"/></ssc:Annotation>
        </ssd:Annotations>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="drive" startConnector="tau[1]" endElement="arm" endConnector="tau[1]"/>
      <ssd:Connection startElement="drive" startConnector="tau[2]" endElement="arm" endConnector="tau[2]"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="2"/>
</ssd:SystemStructureDescription>
"""
SSV = """<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet version="1.0" name="arm" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssv:Parameters>
    <ssv:Parameter name="m1"><ssv:Real value="0.6"/></ssv:Parameter>
    <ssv:Parameter name="disturbance"><ssv:Boolean value="false"/></ssv:Parameter>
    <ssv:Parameter name="q[1]"><ssv:Real value="-1.2"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>
"""
HAND_YAML = {
    "name": "handmade", "time": {"start": 0.0, "stop": 2.0, "step": 0.001},
    "components": {"arm": {"fmu": str(ROOT / "fmus/dist/TwoLinkArm.fmu"),
                           "parameters": {"m1": 0.6, "disturbance": False}, "start": {"q[1]": -1.2}},
                   "drive": {"fmu": str(ROOT / "fmus/dist/HarmonicDrive.fmu"), "period": 0.002}},
    "connections": ["drive.tau -> arm.tau"],
}


def test_an_archive_in_another_tools_style_runs(tmp_path):
    """No project annotation, default component type and implementation, parameters in an .ssv
    file, a period as libcosim's StepSizeHint, no base step (given with --set): the run equals
    the same scenario written as a document."""
    for model in ("TwoLinkArm", "HarmonicDrive"):
        fmu_file(model)
    ssp = tmp_path / "handmade.ssp"
    with zipfile.ZipFile(ssp, "w") as archive:
        archive.writestr("SystemStructure.ssd", HAND_WRITTEN)
        archive.writestr("resources/arm.ssv", SSV)
        archive.write(ROOT / "fmus/dist/TwoLinkArm.fmu", "resources/TwoLinkArm.fmu")
        archive.write(ROOT / "fmus/dist/HarmonicDrive.fmu", "resources/HarmonicDrive.fmu")
    missing = cosim("validate", ssp)
    assert missing.returncode == 2 and "time.step" in missing.stderr
    ours, reference = signals(ssp, ["time.step=0.001"]), signals(HAND_YAML)
    assert ours.keys() == reference.keys()
    assert all(np.array_equal(ours[n], reference[n]) for n in ours)
    assert ours["arm.q[1]"][0] == -1.2


# -- campaigns ----------------------------------------------------------------------------------


def test_an_archive_is_a_campaign_base(tmp_path):
    """A two-point grid over the drive's friction with chain.ssp as the base: each row's
    requirement value is what a direct run of the YAML with that value gives."""
    import yaml
    from distributed import Client, LocalCluster
    from cosim.verify.store import CampaignTable
    from cosim.verify.sweep import run_campaign
    ssp = export(tmp_path, "time.stop=1.0")
    campaign = {"name": "from_ssp", "base": str(ssp), "runs": 1,
                "grid": {"components.drive.parameters.fv": [[0.4, 0.2], [2.0, 1.0]]},
                "requirements": [{"name": "dq1", "kind": "bound", "signal": "arm.dq[1]", "max": 10.0}]}
    path = tmp_path / "campaign.yaml"
    path.write_text(yaml.safe_dump(campaign, sort_keys=False))
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=":0") as cluster, \
            Client(cluster) as client:
        summary = run_campaign(path, tmp_path / "out", client=client, progress=False)
    assert summary.executed == 2 and summary.failed == 0
    values = set()
    for row in CampaignTable(tmp_path / "out" / "campaign.sqlite").rows():
        assert row["status"] == "ok", row["reason"]
        fv = row["values"]["components.drive.parameters.fv"]
        direct = signals(CHAIN, ["time.stop=1.0", f"components.drive.parameters.fv={fv!r}"])
        [check] = row["requirements"]
        assert check["value"] == pytest.approx(float(np.max(np.abs(direct["arm.dq[1]"]))), rel=1e-12)
        values.add(check["value"])
    assert len(values) == 2


# -- other SSP masters --------------------------------------------------------------------------


def dropped_start_values(ssp: Path) -> dict[str, tuple[int, float]]:
    """``component.variable`` -> (vr, value) of the archive's start values of outputs, which
    libcosim's SSP loader does not apply."""
    from fmpy import read_model_description
    from cosim.engine.settings import expand_array
    from cosim.engine.ssp_read import read_document
    dropped = {}
    for name, spec in read_document(ssp)["components"].items():
        variables = {v.name: v for v in read_model_description(spec["fmu"]).modelVariables}
        for key, value in spec.get("start", {}).items():
            for scalar, item in expand_array(key, value, variables):
                if variables[scalar].causality not in ("parameter", "input"):
                    dropped[f"{name}.{scalar}"] = (variables[scalar].valueReference, item)
    return dropped


def run_libcosim(arguments: dict) -> dict:
    """Child-process side: the archive in libcosim, the watched outputs after every step."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    execution = CosimExecution.from_ssp_file(arguments["ssp"])  # base step from the archive
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    index = {info.name.decode(): info.index for info in execution.slave_infos()}
    for name, (vr, value) in arguments["starts"].items():
        assert execution.real_initial_value(index[name.split(".")[0]], vr, value), name
    vrs = {(c, v.name.decode()): v.reference for c, i in index.items() for v in execution.slave_variables(i)}
    watched = [name.split(".", 1) for name in arguments["names"]]
    rows = []
    for k in range(arguments["steps"]):
        assert execution.step(), f"libcosim step {k} failed"
        rows.append([observer.last_real_values(index[c], [vrs[(c, v)]])[0] for c, v in watched])
    return {"rows": rows, "time_ns": execution.status().current_time}


def libcosim_rows(ssp: Path, names: list[str], steps: int) -> np.ndarray:
    """The libcosim run of an archive, in a child process."""
    arguments = {"ssp": str(ssp), "starts": dropped_start_values(ssp), "names": names, "steps": steps}
    child = subprocess.run([sys.executable, __file__, json.dumps(arguments)], capture_output=True,
                           text=True, timeout=600, env={**os.environ, "PYTHONPATH": str(ROOT / "tests")})
    assert child.returncode == 0, f"libcosim run failed ({child.returncode}):\n{child.stderr[-3000:]}"
    result = json.loads(child.stdout.strip().splitlines()[-1])
    assert result["time_ns"] == steps * 1_000_000
    return np.array(result["rows"])


def compare(name: str, theirs: np.ndarray, ours: dict, names: list[str]) -> float:
    """The largest difference over every watched signal; prints it per signal."""
    mine = np.array([ours[n] for n in names]).T
    assert theirs.shape == mine.shape
    worst = np.abs(theirs - mine).max(axis=0)
    print(f"|{name} - cosim jacobi|:", {n: float(f"{w:.1e}") for n, w in zip(names, worst)})
    assert np.ptp(mine[:, names.index("arm.q[1]")]) > 0.5, "the arm should swing"
    return float(worst.max())


def test_libcosim_runs_the_archive_like_our_jacobi_master(tmp_path):
    """libcosim's sample after step k (t_(k+1)) against our sample at t_(k+1): 1e-9."""
    ssp = export(tmp_path, f"time.stop={STOP}")
    ours = signals(ssp, ["algorithm=jacobi"])
    names = [n for n in ours if n != "time"]
    rows = libcosim_rows(ssp, names, STEPS)
    assert compare("libcosim", rows, {n: ours[n][1:] for n in names}, names) < AGREEMENT


def fmpy_parameter_set(ssp: Path):
    """The archive's parameter bindings as the one parameter set FMPy's simulate_ssp takes
    (``component.variable`` names; Python values, as its Boolean conversion needs)."""
    from fmpy.ssp.ssd import Parameter, ParameterSet
    from cosim.engine.settings import expand_array
    from cosim.engine.ssp_read import read_document
    from fmpy import read_model_description
    parameters = ParameterSet(name="bindings")
    for name, spec in read_document(ssp)["components"].items():
        variables = {v.name for v in read_model_description(spec["fmu"]).modelVariables}
        for kind in ("parameters", "start"):
            for key, value in spec.get(kind, {}).items():
                for scalar, item in expand_array(key, value, variables):
                    parameters.parameters.append(Parameter(name=f"{name}.{scalar}", value=item))
    return parameters


def test_fmpy_runs_the_archive_like_our_jacobi_master(tmp_path):
    """FMPy's row at t_k (the values after the step from t_k) against our sample at t_(k+1),
    on the chain whose connected signals start at 0: 1e-9."""
    from fmpy.ssp.simulation import simulate_ssp
    ssp = export(tmp_path, f"time.stop={STOP}", *ZERO_START)
    ours = signals(ssp, ["algorithm=jacobi"])
    result = simulate_ssp(str(ssp), stop_time=STOP, step_size=0.001, parameter_set=fmpy_parameter_set(ssp))
    names = [n for n in ours if n != "time"]
    assert set(names) <= set(result.dtype.names)
    # its loop `while time < stop` over a summed time takes one step more than STOP / step
    assert len(result) in (STEPS, STEPS + 1)
    theirs = np.array([result[n] for n in names]).T[:STEPS]
    assert compare("fmpy", theirs, {n: ours[n][1:] for n in names}, names) < AGREEMENT



# -- the Section 5 loop with every component an FMU -----------------------------------------------

SECTION5_FMU = ROOT / "scenarios" / "section5_fmu" / "aftc_ism.yaml"
WATCHED = ["arm.q[1]", "arm.q[2]", "arm.dq[1]", "arm.dq[2]", "fault.tauOut[1]", "fault.tauOut[2]"]


def consistent_starts(scenario: Path) -> list[str]:
    """``--set`` assignments giving each connected input the value its source has at t = 0.

    A Gauss-Seidel step 0 passes the initial values through the whole chain (reference and arm
    -> controller -> fault -> arm), as libcosim's initialization does; the values each input
    then receives become its start value.
    """
    from cosim.engine.run import prepare, execute
    built = prepare(scenario, ["time.stop=0.001"])
    first = {n: float(v[0]) for n, v in execute(built).signals().items()}
    return [f"components.{dst}.start.{variable}={first[f'{src}.{output}']!r}"
            for (dst, variable), (src, output) in built.master.links.items()]


@pytest.mark.filterwarnings("ignore:metrics.window starts at 3 s")
def test_section5_loop_in_libcosim_is_within_the_loops_own_rounding_spread(tmp_path):
    """The all-FMU AFTC-ISM loop of Section 5, exported and run in libcosim, against cosim's
    Jacobi master.

    As written, the scenario leaves the controller's and the fault's inputs at their start values
    (0) until the first step: libcosim passes the initial outputs through the connections during
    its initialization, cosim's Jacobi master does not, so their first torques differ (libcosim's
    is the controller's output for the arm at q(0), ours the output for the inputs' start
    values). With each connected input started at its source's value (``consistent_starts``) the
    two masters make the same calls: equal to 1e-11 over the first steps, to 1e-9 in q over 2 s.
    Over 20 s the switching law b(S) amplifies the last-bit difference of libcosim's integer
    nanosecond time (1e-12 in the 100 Hz disturbance term): the difference grows to the size of
    the loop's own response to a change of one unit in the last place of q1(0) in our master,
    and no more.
    """
    for model in ("TwoLinkArm", "ActuatorFault", "Reference57", "AftcIsm"):
        fmu_file(model)
    as_written = tmp_path / "as_written.ssp"
    assert cosim("export-ssp", SECTION5_FMU, "--out", as_written, "--set", "time.stop=0.002").returncode == 0
    ours = signals(as_written, ["algorithm=jacobi"])
    theirs = libcosim_rows(as_written, WATCHED, 2)
    gauss_seidel = signals(SECTION5_FMU, ["time.stop=0.001"])
    first = WATCHED.index("fault.tauOut[1]")
    assert theirs[0, first] == gauss_seidel["controller.tau[1]"][0]
    assert abs(theirs[0, first] - ours["fault.tauOut[1]"][1]) > 1.0

    starts = consistent_starts(SECTION5_FMU)
    ssp = export_scenario(SECTION5_FMU, tmp_path / "consistent.ssp", starts)
    ours = signals(ssp, ["algorithm=jacobi"])
    steps = len(ours["arm.q[1]"]) - 1
    theirs = libcosim_rows(ssp, WATCHED, steps)
    mine = np.array([ours[n][1:] for n in WATCHED]).T
    difference = np.abs(theirs - mine)
    spread = signals(ssp, ["algorithm=jacobi", "components.arm.start.q=[1.0000000000000002, 1.0]"])
    ulp = np.array([np.abs(spread[n][1:] - ours[n][1:]) for n in WATCHED]).T
    q = [WATCHED.index("arm.q[1]"), WATCHED.index("arm.q[2]")]
    print(f"libcosim - cosim jacobi: first 20 steps {difference[:20].max():.1e}, q over 2 s "
          f"{difference[:2000, q].max():.1e}, q over {steps} steps {difference[:, q].max():.1e}; "
          f"one-ulp spread of q1(0): q {ulp[:, q].max():.1e}")
    assert difference[:20].max() <= 1e-11
    assert difference[:2000, q].max() < AGREEMENT
    assert difference[:, q].max() <= 2.0 * ulp[:, q].max()
    assert ulp[:, q].max() > 1e-7  # the loop does amplify a last-bit change


def export_scenario(scenario: Path, out: Path, overrides) -> Path:
    """``cosim export-ssp SCENARIO --out OUT --set ...``."""
    sets = [a for o in overrides for a in ("--set", o)]
    result = cosim("export-ssp", scenario, "--out", out, *sets)
    assert result.returncode == 0, result.stderr
    return out


if __name__ == "__main__":
    print(json.dumps(run_libcosim(json.loads(sys.argv[1]))))
