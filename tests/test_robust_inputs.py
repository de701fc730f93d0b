"""Every bad input is exit 2 and one line, and nothing runs.

Broken FMUs are real archives made from a built FMU: an entry that would extract outside its
folder, a real shared library that exports no fmi2 function (the master's own compiled
kernel), and a library of the wrong word size (a 32-bit ELF header). Each is refused by
`cosim run`, `cosim compare` and `cosim sweep`, naming the component and the file.
"""

from __future__ import annotations

import glob
import zipfile

import pytest

from conftest import ROOT, fmu_file
from support.robust_helpers import cosim, environment, gated_scenario, leftovers, one_line

from cosim import cli
from cosim.verify.campaign import CampaignError, load_campaign

SECTION5 = ROOT / "scenarios" / "section5.yaml"
PD = ROOT / "scenarios" / "section5" / "pd.yaml"


def broken_fmu(folder, kind):
    """A copy of TwoLinkArm.fmu broken in one way; returns its path."""
    source = fmu_file("TwoLinkArm")
    target = folder / f"Broken_{kind}.fmu"
    binary = "binaries/linux64/TwoLinkArm.so"
    with zipfile.ZipFile(source) as old, zipfile.ZipFile(target, "w") as new:
        for item in old.infolist():
            data = old.read(item)
            if item.filename == binary and kind == "no_fmi2":
                data = open(glob.glob(str(ROOT / "python" / "cosim" / "engine" / "_kernel*.so"))[0], "rb").read()
            if item.filename == binary and kind == "elf32":
                data = b"\x7fELF\x01\x01\x01" + bytes(57) + data[64:]
            new.writestr(item, data)
        if kind == "absolute":
            new.writestr("/tmp/cosim-outside.txt", "outside")
    return target


BROKEN = {
    "absolute": "is not a usable FMU: has the entry '/tmp/cosim-outside.txt', which would extract outside its folder",
    "no_fmi2": "is not a usable FMU: it does not load: binaries/linux64/TwoLinkArm.so: undefined symbol: fmi2",
    "elf32": "is not a usable FMU: binaries/linux64/TwoLinkArm.so is a 32-bit library; this process is 64-bit",
}


@pytest.mark.parametrize("kind", sorted(BROKEN))
def test_a_broken_fmu_is_refused_by_run_naming_component_and_file(tmp_path, kind):
    fmu = broken_fmu(tmp_path, kind)
    tmp = tmp_path / "tmp"
    done = cosim("run", SECTION5, "--set", f"components.arm.fmu={fmu}", "--set", "time.stop=0.1",
                 "--out", tmp_path / "out", env=environment(tmp))
    assert done.returncode == 2
    line = one_line(done.stderr)
    assert line.startswith(f"error: {SECTION5}: components.arm.fmu: {fmu.name} ")
    assert BROKEN[kind] in line
    assert not (tmp_path / "out" / "summary.json").exists() and leftovers(tmp) == []
    assert not (ROOT / "tmp" / "cosim-outside.txt").exists()


@pytest.mark.parametrize("kind", sorted(BROKEN))
def test_a_broken_fmu_is_refused_by_compare(tmp_path, kind, capsys):
    fmu = broken_fmu(tmp_path, kind)
    code = cli.main(["compare", str(PD), "--set", f"components.arm.fmu={fmu}", "--set", "time.stop=0.1",
                     "--out", str(tmp_path / "cmp"), "--published", "none"])
    err = capsys.readouterr().err
    assert code == 2
    line = one_line(err)
    assert f"components.arm.fmu: {fmu.name} " in line and BROKEN[kind] in line


@pytest.mark.parametrize("kind", ["no_fmi2"])
def test_a_broken_fmu_is_refused_by_sweep_before_any_run(tmp_path, kind):
    """The binary that loads but exports nothing can only be found by loading it: the sweep
    loads each variant's FMUs on the client before submitting a run."""
    fmu = broken_fmu(tmp_path, kind)
    campaign = tmp_path / "campaign.yaml"
    campaign.write_text(f"name: broken\nbase: {PD}\nruns: 2\nvariants:\n"
                        f"  - {{name: pd, set: {{components.arm.fmu: {fmu}, time.stop: 0.1}}}}\n")
    done = cosim("sweep", campaign, "--out", tmp_path / "out", "--workers", "1", "--no-progress",
                 env=environment(tmp_path / "tmp"))
    assert done.returncode == 2
    line = one_line(done.stderr)
    assert f"components.arm.fmu: {fmu.name} {BROKEN[kind]}" in line
    assert (tmp_path / "out" / "campaign.sqlite").exists()
    from cosim.verify.store import CampaignTable
    assert CampaignTable(tmp_path / "out" / "campaign.sqlite").count() == 0


# -- 9. overflow and extremes -----------------------------------------------------------------------

EXTREMES = {
    "time.stop=1e308": "time.step: 0.001 s gives inf steps from 0 to 1e+308 s, more than 1e+09",
    "time.step=5.0e-324": "more than 1e+09 base steps of 5e-324 s",
    "record.interval=1e308": "record.interval: 1e+308 s is more than 1e+09 base steps of 0.001 s",
    "components.controller.period=1e308": "components.controller.period: 1e+308 s is more than 1e+09 base steps",
    "time.start=1.0e+15": "time.step: 0.001 s is too small for times near 1e+15 s, where a double resolves 0.125 s",
    "time.stop=" + "1" * 5000: "VALUE is not a usable YAML value: Exceeds the limit (4300 digits)",
    "time.stop=" + "[" * 2000 + "]" * 2000: "VALUE is not valid YAML: exceeded maximum nesting depth",
    "time.stop=" + "[" * 150 + "]" * 150: "VALUE is too deep: nested deeper than 100 levels",
}


@pytest.mark.parametrize("assignment", list(EXTREMES), ids=lambda a: a[:30])
def test_extremes_are_refused_before_the_run(tmp_path, capsys, assignment):
    extra = ["--set", "time.stop=1000000000000001"] if assignment.startswith("time.start") else []
    out = tmp_path / "out"
    code = cli.main(["run", str(SECTION5), "--set", assignment, *extra, "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 2
    assert EXTREMES[assignment] in one_line(err)
    assert not out.exists()   # refused before the output folder is made


def test_a_5000_digit_integer_in_a_file_is_refused(tmp_path, capsys):
    path = tmp_path / "big.yaml"
    path.write_text(SECTION5.read_text().replace("stop: 20.0", "stop: " + "9" * 5000))
    assert cli.main(["validate", str(path)]) == 2
    assert one_line(capsys.readouterr().err).startswith(f"error: {path}: not a usable YAML value: Exceeds the limit")


# -- 10. duplicate keys -----------------------------------------------------------------------------

def test_a_key_given_twice_is_refused_naming_key_and_line(tmp_path, capsys):
    path = tmp_path / "twice.yaml"
    text = SECTION5.read_text().replace("time: {start: 0.0, stop: 20.0, step: 0.001}",
                                        "time: {start: 0.0, stop: 20.0, step: 0.001, stop: 2.0}")
    assert text != SECTION5.read_text()
    path.write_text(text)
    line_no = 1 + text.splitlines().index(next(l for l in text.splitlines() if l.startswith("time:")))
    assert cli.main(["run", str(path), "--out", str(tmp_path / "o")]) == 2
    assert one_line(capsys.readouterr().err) == (f"error: {path}: line {line_no}: key 'stop' is given "
                                                 f"twice (first on line {line_no})")


# -- 11. alias bombs --------------------------------------------------------------------------------

BOMB = "\n".join(["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"] +
                 [f"a{i}: &a{i} [*a{i - 1}, *a{i - 1}, *a{i - 1}, *a{i - 1}, *a{i - 1}, *a{i - 1}, "
                  f"*a{i - 1}, *a{i - 1}, *a{i - 1}, *a{i - 1}]" for i in range(1, 9)])
"""9 levels of 10 aliases: 1e9 values once expanded."""


def test_an_alias_bomb_in_a_campaign_variant_is_refused(tmp_path):
    lines = [f"      {line}" for line in BOMB.splitlines()]
    campaign = tmp_path / "campaign.yaml"
    campaign.write_text(f"name: bomb\nbase: {PD}\nvariants:\n  - name: pd\n    set:\n"
                        + "\n".join(lines) + "\n      description: *a8\n")
    done = cosim("sweep", campaign, "--out", tmp_path / "out", "--no-progress", timeout=120)  # a hang fails here
    assert done.returncode == 2
    assert one_line(done.stderr) == f"error: {campaign}: too large: it expands to more than 1000000 values (aliases?)"
    assert not (tmp_path / "out").exists()


def test_an_alias_bomb_in_set_is_refused(capsys):
    bomb = "{" + BOMB.replace("\n", ", ") + ", z: *a8}"
    assert cli.main(["validate", str(SECTION5), "--set", f"description={bomb}"]) == 2
    line = one_line(capsys.readouterr().err)
    assert line.startswith("error: command line: --set description={a0: &a0 [x")
    assert line.endswith("VALUE is too large: it expands to more than 1000000 values (aliases?)")


# -- 12. names used as folders --------------------------------------------------------------------

@pytest.mark.parametrize("name", ["../../x", "/abs", ".hidden", "a/b", "a\\\\b", ""])
def test_a_scenario_name_must_be_a_plain_name(tmp_path, capsys, name):
    assert cli.main(["run", str(SECTION5), "--set", f"name='{name}'", "--set", "time.stop=0.01"]) == 2
    line = one_line(capsys.readouterr().err)
    assert line.startswith(f"error: {SECTION5}: name: ") and "must be a plain name" in line


def test_a_name_with_blanks_and_dots_inside_is_plain(capsys):
    """An SSP system's name ("Arm loop 1.2") stays usable."""
    assert cli.main(["validate", str(SECTION5), "--set", "name='Arm loop 1.2'"]) == 0


@pytest.mark.parametrize("name", ["../../x", "/abs"])
def test_a_campaign_name_must_be_a_plain_name(tmp_path, name):
    path = tmp_path / "campaign.yaml"
    path.write_text(f"name: '{name}'\nbase: {PD}\n")
    with pytest.raises(CampaignError, match="name: .* must be a plain name"):
        load_campaign(path)


# -- 17. the StepFunction check before the file runs --------------------------------------------

def test_a_python_file_without_the_class_is_refused_before_it_runs(tmp_path, capsys):
    marker = tmp_path / "ran"
    (tmp_path / "other.py").write_text(f"open({str(marker)!r}, 'w').close()\n\nclass Other:\n    pass\n")
    scenario = gated_scenario(tmp_path / "s")
    text = scenario.read_text().replace("python: gate.py:Gate", f"python: {tmp_path / 'other.py'}:Gate")
    scenario.write_text(text)
    assert cli.main(["validate", str(scenario)]) == 2
    line = one_line(capsys.readouterr().err)
    assert line.endswith("components.gate.python: " + str(tmp_path / "other.py") +
                         " defines no class 'Gate' (nothing of it was run)")
    assert not marker.exists()
