"""``cosim examples`` and ``cosim fmu``: the scenarios and FMUs the installed package ships.

``cosim examples`` lists the shipped scenarios and campaigns (``cosim run NAME`` runs one);
``cosim examples --copy NAME DIR`` copies one into a folder of the user's, its FMUs named as
shipped FMUs (and a campaign's scenarios by their installed paths) so that it runs from there. ``cosim fmu NAME`` prints the path of a shipped FMU
(``--fmi 3`` for its FMI 3.0 twin), to use it in another tool; without a name it lists them.
"""

from __future__ import annotations

import argparse
import os
import re
import sys
import tempfile
from pathlib import Path, PurePosixPath

from .engine import shipped
from .engine.errors import EXIT_BAD_INPUT, EXIT_OK


def _fail(message: str) -> int:
    """Print a user's mistake on one line; the exit code 2."""
    print(f"error: {message}", file=sys.stderr)
    return EXIT_BAD_INPUT


def _description(path: Path) -> str:
    """The first line of a scenario's ``description:`` (or its ``name:``), for the listing."""
    lines = path.read_text(encoding="utf-8").splitlines()
    for i, line in enumerate(lines):
        if line.startswith("description:"):
            text = line.partition(":")[2].split("#")[0].strip().lstrip(">|").strip()
            return text or (lines[i + 1].strip() if i + 1 < len(lines) else "")
    return ""


def main_examples(argv: list) -> int:
    """``cosim examples [--copy NAME DIR]``."""
    parser = argparse.ArgumentParser(prog="cosim examples",
                                     description="List the scenarios the package ships, or copy one out.")
    parser.add_argument("--copy", nargs=2, metavar=("NAME", "DIR"),
                        help="copy the scenario NAME into the folder DIR (created if missing)")
    args = parser.parse_args(argv)
    top = shipped.folder("scenarios")
    if top is None:
        return _fail("this installation ships no scenarios")
    if args.copy:
        return _copy(top, *args.copy)
    names = shipped.scenario_names()
    width = max(len(name) for name in names)
    for name in names:
        print(f"{name:{width}s}  {_description(top / f'{name}.yaml')}")
    print(f"\n{len(names)} scenarios: cosim run NAME, or cosim examples --copy NAME DIR")
    return EXIT_OK


def _copy(top: Path, name: str, folder: str) -> int:
    """Copy one shipped scenario into ``folder``, written whole or not at all."""
    source = shipped.scenario_file(name)
    if not source.is_relative_to(top) or not source.is_file():
        return _fail(f"--copy: no scenario named '{name}' (cosim examples lists them)")
    fmus = shipped.folder("fmus")
    text = source.read_text(encoding="utf-8")
    if fmus is not None:
        text = shipped.name_fmus(text, source.parent, fmus)
    text = _absolute_scenarios(text, source.parent)
    out = Path(folder)
    target = out / source.name
    try:
        out.mkdir(parents=True, exist_ok=True)
        if target.exists():
            return _fail(f"--copy: {target} exists (nothing written)")
        handle, temporary = tempfile.mkstemp(dir=out, prefix=f".{source.name}.")
        with os.fdopen(handle, "w", encoding="utf-8") as stream:
            stream.write(text)
        os.replace(temporary, target)
    except OSError as err:
        return _fail(f"--copy: cannot write {target}: {err.strerror or err}")
    print(target)
    return EXIT_OK


SCENARIO_PATH = re.compile(r"""(?<![\w./-])([\w./-]+\.yaml)(?![\w.])""")
"""A scenario path in a campaign's text (its ``base:`` entries)."""


def _absolute_scenarios(text: str, folder: Path) -> str:
    """A campaign's text with each relative path to a shipped scenario made absolute, so that
    the copy still finds the scenarios it varies."""

    def replace(match: re.Match) -> str:
        path = (folder / match.group(1)).resolve()
        return str(path) if path.is_file() and not Path(match.group(1)).is_absolute() else match.group(0)

    return SCENARIO_PATH.sub(replace, text)


def main_fmu(argv: list) -> int:
    """``cosim fmu [NAME] [--fmi {2,3}]``."""
    parser = argparse.ArgumentParser(prog="cosim fmu",
                                     description="Print the path of an FMU the package ships.")
    parser.add_argument("name", nargs="?", help="model name, e.g. TwoLinkArm (default: list them)")
    parser.add_argument("--fmi", choices=("2", "3"), default="2", help="FMI version (default: 2)")
    args = parser.parse_args(argv)
    if args.name is None:
        for name in shipped.fmu_names():
            print(name)
        return EXIT_OK
    name = args.name
    if args.fmi == "3":  # the FMI 3.0 twin of a/B is a/fmi3/B
        name = str(PurePosixPath(name).parent / "fmi3" / PurePosixPath(name).name)
    if not shipped.is_fmu_name(name) or name not in shipped.fmu_names():
        return _fail(f"no FMU named '{name}' is installed (cosim fmu lists them)")
    print(shipped.fmu_file(name))
    return EXIT_OK
