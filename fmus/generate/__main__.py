"""The command line of fmus/generate: the build files of one model, or docs/models.md."""

from __future__ import annotations

import re
import sys
from pathlib import Path

from .config_h import config_h
from .docs_md import rewrite_docs
from .fmi2_xml import model_description_2
from .fmi3_xml import build_description_3, model_description_3
from .model import load
from .units import TableError
from .variables_c import variables_c


def write_if_changed(path: Path, text: str) -> None:
    """Leaves an unchanged file alone, so that make does not rebuild what depends on it."""
    if not path.exists() or path.read_text(encoding="utf-8") != text:
        path.write_text(text, encoding="utf-8")


def build(folder: Path, out: Path, date: str | None) -> None:
    if date is not None and not re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ", date):
        raise TableError(f"generation date {date!r}: expected YYYY-MM-DDThh:mm:ssZ")
    model = load(folder)
    out.mkdir(parents=True, exist_ok=True)
    write_if_changed(out / "config.h", config_h(model))
    write_if_changed(out / "variables.c", variables_c(model))
    write_if_changed(out / "modelDescription.xml", model_description_2(model, date))
    (out / "fmi3").mkdir(exist_ok=True)
    write_if_changed(out / "fmi3" / "modelDescription.xml", model_description_3(model, date))
    write_if_changed(out / "fmi3" / "buildDescription.xml", build_description_3(model))


def docs(path: Path, folders: list[Path], check: bool) -> int:
    models = [load(f) for f in folders]
    text = path.read_text(encoding="utf-8")
    new = rewrite_docs(text, models, str(path))
    if check:
        if new != text:
            print(f"error: {path}: the variable tables differ from fmus/*/model.toml: "
                  f"run `make docs`", file=sys.stderr)
            return 1
        return 0
    write_if_changed(path, new)
    return 0


USAGE = ("usage: python -m fmus.generate build MODEL_FOLDER OUT_FOLDER [GENERATION_DATE]\n"
         "       python -m fmus.generate docs [--check] DOCS_FILE MODEL_FOLDER...")


def main(argv: list[str]) -> int:
    try:
        if len(argv) in (3, 4) and argv[0] == "build":
            build(Path(argv[1]), Path(argv[2]), argv[3] if len(argv) == 4 else None)
            return 0
        if len(argv) >= 3 and argv[0] == "docs":
            check = argv[1] == "--check"
            rest = argv[2:] if check else argv[1:]
            return docs(Path(rest[0]), [Path(f) for f in rest[1:]], check)
    except TableError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(USAGE, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
