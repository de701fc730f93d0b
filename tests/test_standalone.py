"""The repository stands alone: no tracked file refers to a path outside it."""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
OUTSIDE = re.compile(r"\.\./shared|shared/design|shared/paper|(?<![\w/])(?:equations|fmi-tools)\.md")


def tracked_files() -> list[Path]:
    try:
        listing = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True)
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("not a git checkout: the tracked files are unknown")
    return [ROOT / name for name in listing.stdout.splitlines()]


def test_no_tracked_file_cites_a_path_outside_the_repository():
    offences = []
    for path in tracked_files():
        if not path.is_file() or path.suffix in {".png", ".fmu", ".so", ".dll"}:
            continue
        try:
            text = path.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue
        for number, line in enumerate(text.splitlines(), 1):
            if OUTSIDE.search(line) and path.name != "test_standalone.py":
                offences.append(f"{path.relative_to(ROOT)}:{number}: {line.strip()[:100]}")
    assert offences == [], "\n".join(offences)


def test_the_project_has_its_own_equations():
    text = (ROOT / "docs" / "equations.md").read_text()
    assert "(66)" in text and "(26)" in text
