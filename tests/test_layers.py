"""The three layers and their direction: the engine imports neither of the others, the
verification layer imports the engine only, the paper's application may use both (its study
runs campaigns), and only the command line knows all three.

Every import statement of every module is read (``ast``), including imports inside functions,
so a lazy import cannot hide an edge.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "python" / "cosim"

FORBIDDEN = {
    "engine": ("cosim.aftc", "cosim.verify", "cosim.cli"),
    "aftc": ("cosim.cli",),
    "verify": ("cosim.aftc", "cosim.cli"),
}
"""What each layer must not import."""


def imported_modules(path: Path) -> list[tuple[int, str]]:
    """(line, absolute module name) of every import in a module of the package."""
    package = ".".join(path.relative_to(PACKAGE.parent).with_suffix("").parts[:-1])
    found = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            found += [(node.lineno, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                parent = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join(parent + ([base] if base else []))
            found += [(node.lineno, f"{base}.{alias.name}" if base else alias.name) for alias in node.names]
    return found


def test_the_import_reader_sees_relative_and_lazy_imports(tmp_path):
    module = PACKAGE / "engine" / "build.py"
    names = [name for _, name in imported_modules(module)]
    assert "cosim.engine.errors.ScenarioError" in names  # from .errors import ScenarioError


@pytest.mark.parametrize("layer", sorted(FORBIDDEN))
def test_layer_imports_only_downwards(layer):
    offences = []
    for path in sorted((PACKAGE / layer).rglob("*.py")):
        for line, name in imported_modules(path):
            if any(name == f or name.startswith(f + ".") for f in FORBIDDEN[layer]):
                offences.append(f"{path.relative_to(PACKAGE)}:{line}: {name}")
    assert offences == [], "\n".join(offences)
