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


def imported_modules(path: Path, package_root: Path = PACKAGE) -> list[tuple[int, str]]:
    """(line, absolute module name) of every import in a module of the package."""
    package = ".".join(path.relative_to(package_root.parent).with_suffix("").parts[:-1])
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


def module_name(path: Path, package_root: Path = PACKAGE) -> str:
    """``cosim.engine.build`` of ``python/cosim/engine/build.py`` (a package by its folder)."""
    parts = path.relative_to(package_root.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def import_graph(folder: Path, package_root: Path = PACKAGE) -> dict[str, set[str]]:
    """Module -> the modules of the same folder tree it imports (at the top or in a function).

    ``from .errors import ScenarioError`` is an edge to ``cosim.engine.errors``, ``from . import
    plugins`` one to ``cosim.engine.plugins``: each imported name goes to the longest module
    name it starts with.
    """
    paths = sorted(folder.rglob("*.py"))
    modules = {module_name(path, package_root) for path in paths}
    graph = {}
    for path in paths:
        edges = set()
        for _, name in imported_modules(path, package_root):
            parts = name.split(".")
            target = next((".".join(parts[:n]) for n in range(len(parts), 0, -1)
                           if ".".join(parts[:n]) in modules), None)
            if target is not None and target != module_name(path, package_root):
                edges.add(target)
        graph[module_name(path, package_root)] = edges
    return graph


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Each strongly connected component of more than one module, as one closed path
    ``a -> b -> ... -> a`` through it (Tarjan's algorithm, then a walk inside the component)."""
    index, low, stack, on_stack, components = {}, {}, [], set(), []

    def visit(node):
        index[node] = low[node] = len(index)
        stack.append(node)
        on_stack.add(node)
        for target in sorted(graph.get(node, ())):
            if target not in index:
                visit(target)
                low[node] = min(low[node], low[target])
            elif target in on_stack:
                low[node] = min(low[node], index[target])
        if low[node] == index[node]:
            component = set()
            while True:
                member = stack.pop()
                on_stack.discard(member)
                component.add(member)
                if member == node:
                    break
            if len(component) > 1:
                components.append(component)

    for node in sorted(graph):
        if node not in index:
            visit(node)
    return [_closed_path(component, graph) for component in components]


def _closed_path(component: set[str], graph) -> list[str]:
    """A shortest path from the component's first module back to itself, inside the component."""
    start = min(component)
    paths = {start: [start]}
    frontier = [start]
    while frontier:
        following = []
        for node in frontier:
            for target in sorted(graph[node] & component):
                if target == start:
                    return paths[node] + [start]
                if target not in paths:
                    paths[target] = paths[node] + [target]
                    following.append(target)
        frontier = following
    return sorted(component)


def test_the_cycle_finder_names_a_cycle_through_a_lazy_import(tmp_path):
    """Three modules where the cycle closes only inside a function are reported as one cycle
    naming all three; a module importing itself or a chain without a way back is none."""
    folder = tmp_path / "cosim" / "demo"
    folder.mkdir(parents=True)
    (folder / "__init__.py").write_text("")
    (folder / "a.py").write_text("from .b import f\n")
    (folder / "b.py").write_text("from . import c\n")
    (folder / "c.py").write_text("def g():\n    from .a import h\n")
    (folder / "d.py").write_text("from .a import f\nfrom . import d\n")
    found = cycles(import_graph(folder, tmp_path / "cosim"))
    assert found == [["cosim.demo.a", "cosim.demo.b", "cosim.demo.c", "cosim.demo.a"]]


@pytest.mark.parametrize("layer", ["engine", "aftc", "verify"])
def test_no_import_cycle_inside_a_layer(layer):
    """No module of a layer reaches itself again through the imports of the layer, lazy
    imports inside functions included."""
    found = cycles(import_graph(PACKAGE / layer))
    assert found == [], "import cycles:\n" + "\n".join(" -> ".join(cycle) for cycle in found)


def test_no_import_cycle_across_the_package():
    """The same over the whole package (the layers between them, and cosim.cli)."""
    found = cycles(import_graph(PACKAGE))
    assert found == [], "import cycles:\n" + "\n".join(" -> ".join(cycle) for cycle in found)
