"""VDMCheck2's two checkers on many FMI 2.0 model descriptions, with one JVM per step.

``java -cp vdmcheck2.jar VDMCheck X`` starts three JVMs per description (itself, xsd2vdm, then
VDMJ, which parses and type-checks the whole FMI 2.0 model again); so does ``VDMCheckPlus``.
This module runs the same steps once for all descriptions:

1. xsd2vdm's own ``main`` with VDMCheck's arguments, once per description, in one JVM
   (``Xsd2VdmEach.java``), each description's value under its own name;
2. per checker, one VDMJ with VDMCheck's or VDMCheckPlus's class path, options and model files
   (``fmi2-static-model``; ``fmi2-rule-model`` and its ``Rules/*.adoc``) and every value, whose
   interpreter evaluates the checker's expression on each value in turn (a ``script`` of
   ``print`` commands, fed after the first prompt: VDMJ reads keys typed while it evaluates);
3. the wrappers' own rewriting of VDMJ's answer: ``true`` is "No errors found.", ``false`` is
   "Errors found.", and VDMCheckPlus's ``<FMI2_STANDARD>`` is the standard's address.

tests/test_fmu_vdmcheck.py checks that a description with a breach gets the very lines that
the checkers themselves print for it.
"""

from __future__ import annotations

import os
import re
import subprocess
from pathlib import Path

from support.java import JAVA

STANDARD = "https://fmi-standard.org/docs/3.0/"
"""What VDMCheckPlus writes for <FMI2_STANDARD> and <FMI3_STANDARD> (its -h default)."""

CONVERTER = Path(__file__).with_name("Xsd2VdmEach.java")


def _rules(folder: Path) -> list[str]:
    return sorted(f"fmi2-rule-model/Rules/{p.name}" for p in (folder / "fmi2-rule-model" / "Rules").glob("*.adoc"))


CHECKERS = {
    "VDMCheck": {"classpath": ["vdmj.jar", "annotations.jar"], "options": [],
                 "models": lambda folder: ["fmi2-static-model"],
                 "call": "isValidFMIConfiguration({})"},
    "VDMCheckPlus": {"classpath": ["vdmj.jar", "annotations.jar", "xsd2vdm.jar", "fmuReader.jar"],
                     "options": ["-Dvdmj.parser.merge_comments=true"],
                     "models": lambda folder: ["fmi2-rule-model", *_rules(folder)],
                     "call": "isValidFMIConfigurations({}, nil, nil)"},
}
"""Each checker's VDMJ command and expression, as the checker itself runs them."""


def convert(folder: Path, xml_files: dict[str, Path], out: Path) -> dict[str, Path]:
    """Each description (by value name) as a VDM-SL file, and the converter's messages checked:
    none is expected, the first one fails with its file."""
    arguments = []
    for name, xml in xml_files.items():
        arguments += [str(xml), str(out / f"{name}.vdmsl"), name]
    run = subprocess.run([*JAVA, "-cp", "xsd2vdm.jar", str(CONVERTER), str(folder / "fmi2schema" / "fmi2.xsd"),
                          *arguments], cwd=folder, capture_output=True, text=True, timeout=300)
    said = [line for line in (run.stdout + run.stderr).splitlines() if not line.startswith("converting ")]
    if run.returncode != 0 or said:
        raise AssertionError(f"xsd2vdm failed (exit {run.returncode}):\n{run.stdout}{run.stderr}")
    return {name: out / f"{name}.vdmsl" for name in xml_files}


def _until_prompt(process: subprocess.Popen, timeout: float) -> str:
    """What VDMJ prints up to its first prompt (after parsing, type checking, initialization)."""
    seen = b""
    fd = process.stdout.fileno()
    os.set_blocking(fd, True)
    while not seen.endswith(b"> "):
        chunk = os.read(fd, 65536)
        if not chunk:
            process.wait(timeout=timeout)
            raise AssertionError(f"VDMJ ended before its prompt (exit {process.returncode}):\n{seen.decode()}")
        seen += chunk
    return seen.decode()


def evaluate(folder: Path, checker: str, values: dict[str, Path], out: Path,
             timeout: float = 600.0) -> dict[str, list[str]]:
    """The checker's report on each value, as the checker prints it: its messages, then
    "No errors found." or "Errors found."."""
    spec = CHECKERS[checker]
    calls = {name: spec["call"].format(name) for name in values}
    script = out / f"{checker}.script"
    script.write_text("".join(f"print {call}\n" for call in calls.values()) + "quit\n")
    command = [*JAVA, "-Xmx1g", *spec["options"], "-cp", ":".join(spec["classpath"]),
               "com.fujitsu.vdmj.VDMJ", "-vdmsl", "-q", "-annotations", "-i",
               *spec["models"](folder), *map(str, values.values())]
    process = subprocess.Popen(command, cwd=folder, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT)
    try:
        before = _until_prompt(process, timeout)
        process.stdin.write(f"script {script}\n".encode())
        rest, _ = process.communicate(timeout=timeout)
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()
    return _reports(before + rest.decode(), calls, checker)


def _reports(text: str, calls: dict[str, str], checker: str) -> dict[str, list[str]]:
    """Split the interpreter's transcript at each ``print``: the lines up to its ``= true`` or
    ``= false``, rewritten as the checker rewrites them."""
    by_call = {call: name for name, call in calls.items()}
    reports, current = {}, None
    for line in text.splitlines():
        command = re.search(r"> print (.*)$", line)
        if command and command.group(1) in by_call:
            current = by_call[command.group(1)]
            reports[current] = []
        elif current is not None and line.startswith("Executed in "):
            current = None
        elif current is not None:
            line = re.sub(r"^= (true|false)$", lambda m: {"true": "No errors found.",
                                                           "false": "Errors found."}[m.group(1)], line)
            if checker == "VDMCheckPlus":
                line = line.replace("<FMI2_STANDARD>", STANDARD).replace("<FMI3_STANDARD>", STANDARD)
            if line.strip():
                reports[current].append(line)
    missing = set(calls) - set(reports)
    if missing:
        raise AssertionError(f"{checker}: no answer for {sorted(missing)}:\n{text}")
    return reports
