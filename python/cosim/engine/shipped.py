"""What the installed package ships: FMUs and example scenarios, found by name.

A wheel carries its FMUs in ``cosim/data/fmus/`` and its scenarios and campaigns in
``cosim/data/scenarios/``. In a source checkout without that folder, the same names find the
FMUs ``make fmus`` builds (``fmus/dist/``), else those ``make run`` builds for this machine
only (``fmus/build/host/``), and the checkout's ``scenarios/``. The folders listed in the
environment variable ``COSIM_FMU_PATH`` (separated as ``PATH`` is) are searched first.

An FMU's name is its path in the FMU folder without ``.fmu``: ``TwoLinkArm`` (FMI 2.0),
``fmi3/TwoLinkArm`` (FMI 3.0). A scenario's ``fmu:`` that does not end in ``.fmu`` is such a
name (:func:`fmu_file`), so a scenario naming shipped FMUs runs from any folder. A scenario's
name is its path in the scenario folder without ``.yaml``: ``section5``, ``section5/pd``.

This module uses the standard library only: the wheel's build (``setup.py``) imports it to
write the shipped scenarios (:func:`name_fmus`).

Examples
--------
>>> fmu_name("fmi3/TwoLinkArm.fmu")
'fmi3/TwoLinkArm'
>>> is_fmu_name("../fmus/dist/TwoLinkArm.fmu"), is_fmu_name("TwoLinkArm")
(False, True)
"""

from __future__ import annotations

import os
import re
from pathlib import Path

from .errors import ScenarioError

PACKAGE = Path(__file__).resolve().parents[1]
"""The installed ``cosim`` package folder.

:meta hide-value:
"""

DATA = PACKAGE / "data"
"""The shipped files' folder inside the package (present in a wheel's install).

:meta hide-value:
"""

CHECKOUT = {"fmus": PACKAGE.parents[1] / "fmus" / "dist", "scenarios": PACKAGE.parents[1] / "scenarios"}
"""The same folders in a source checkout (``python/cosim`` two levels below its root).

:meta hide-value:
"""

CHECKOUT_HOST = PACKAGE.parents[1] / "fmus" / "build" / "host"
"""A checkout's FMUs with this machine's binary only (``make run``), after ``fmus/dist``.

:meta hide-value:
"""

FMU_PATH_VARIABLE = "COSIM_FMU_PATH"
"""The environment variable of folders searched first for a named FMU."""

FMU_PATH = re.compile(r"""(?<![\w./-])([\w./-]+\.fmu)(?![\w.])""")
"""An FMU path in a scenario's text: a run of path characters ending in ``.fmu``."""


def folder(kind: str) -> Path | None:
    """The folder of the shipped ``"fmus"`` or ``"scenarios"``, or None if there is none."""
    for candidate in (DATA / kind, CHECKOUT[kind]):
        if candidate.is_dir():
            return candidate
    return None


def fmu_folders() -> list[Path]:
    """The folders a named FMU is looked up in, in order: ``COSIM_FMU_PATH``'s, the package's,
    the checkout's (those that exist)."""
    listed = [Path(p) for p in os.environ.get(FMU_PATH_VARIABLE, "").split(os.pathsep) if p]
    return [f for f in (*listed, DATA / "fmus", CHECKOUT["fmus"], CHECKOUT_HOST) if f.is_dir()]


def fmu_name(relative: str | Path) -> str:
    """The name of an FMU from its path in the FMU folder (``/`` separated, no ``.fmu``)."""
    return Path(relative).with_suffix("").as_posix()


def is_fmu_name(text: str) -> bool:
    """Whether a scenario's ``fmu:`` names a shipped FMU (it does not end in ``.fmu``)."""
    return not str(text).lower().endswith(".fmu")


def _names(tops: list[Path], suffix: str) -> list[str]:
    """The names of the files of one kind in any of the folders ``tops``, sorted."""
    return sorted({fmu_name(p.relative_to(top)) for top in tops for p in top.rglob(f"*{suffix}")})


def fmu_names() -> list[str]:
    """The names of every shipped FMU, e.g. ``['ActuatorFault', ..., 'fmi3/TwoLinkArm']``."""
    return _names(fmu_folders(), ".fmu")


def scenario_names() -> list[str]:
    """The names of every shipped scenario and campaign, e.g. ``['campaigns/robustness', ...]``."""
    top = folder("scenarios")
    return _names([top] if top is not None else [], ".yaml")


def fmu_file(name: str, where: str = "fmu") -> Path:
    """The file of a shipped FMU.

    Raises
    ------
    ScenarioError
        ``where``: no such FMU, with the names there are.
    """
    inside = not Path(name).is_absolute() and ".." not in Path(name).parts
    found = [top / f"{name}.fmu" for top in fmu_folders() if inside and (top / f"{name}.fmu").is_file()]
    if not found:
        raise ScenarioError(where, f"no FMU named '{name}' is installed ({_choices(fmu_names())}); "
                                   "a path to an FMU file ends in .fmu")
    return found[0]


def scenario_file(text: str | Path) -> Path:
    """A scenario file: ``text`` itself if it is a file, else the shipped scenario of that name.

    A name that is no shipped scenario comes back unchanged, so the reader reports the
    missing file.
    """
    path = Path(text)
    top = folder("scenarios")
    if path.is_file() or path.suffix or top is None or ".." in path.parts:
        return path
    shipped = top / f"{path.as_posix()}.yaml"
    return shipped if shipped.is_file() else path


def _choices(names: list[str]) -> str:
    """A short list of names for an error message."""
    if not names:
        return "none is"
    shown = ", ".join(names[:6])
    return f"installed: {shown}{', ...' if len(names) > 6 else ''}; `cosim fmu` lists them"


def name_fmus(text: str, scenario_folder: Path, fmus: Path) -> str:
    """A scenario's text with every path to an FMU under ``fmus`` replaced by its name.

    Comments and layout are kept; other paths are left alone.

    Parameters
    ----------
    text : str
        The scenario (or campaign) file's text.
    scenario_folder : Path
        The folder its relative paths resolve against.
    fmus : Path
        The FMU folder whose files become names.

    Examples
    --------
    >>> from pathlib import Path
    >>> name_fmus("fmu: ../fmus/dist/fmi3/Plant.fmu  # the plant", Path("/r/scenarios"),
    ...           Path("/r/fmus/dist"))
    'fmu: fmi3/Plant  # the plant'
    """
    top = fmus.resolve()

    def replace(match: re.Match) -> str:
        path = (scenario_folder / match.group(1)).resolve()
        if not path.is_relative_to(top):
            return match.group(0)
        return fmu_name(path.relative_to(top))

    return FMU_PATH.sub(replace, text)
