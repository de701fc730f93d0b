"""The documentation site builds without a warning (``sphinx-build -W``, as ``make docs``), and
has a page for every module of the package, found on disk, so a new module appears in the API
reference without being listed anywhere."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "python" / "cosim"

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def site(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("html")
    done = subprocess.run([sys.executable, "-m", "sphinx", "-q", "-W", "--keep-going", "-b", "html",
                           str(ROOT / "docs"), str(out)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-4000:]
    assert done.stderr.strip() == ""
    return out


def modules() -> list[str]:
    """Every module of the package, by its dotted name, from the files."""
    names = []
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
        names.append(".".join(parts[:-1] if parts[-1] == "__init__" else parts))
    return names


def test_every_module_has_its_page_in_the_api_reference(site):
    missing = [m for m in modules() if not (site / "api" / "generated" / f"{m}.html").is_file()]
    assert missing == [] and len(modules()) > 40


def test_the_guide_every_page_and_the_reference_pages_are_built(site):
    guide = sorted(p.stem for p in (ROOT / "docs" / "guide").glob("*.md"))
    assert {"install", "first-run", "scenarios", "cli", "output", "campaigns", "fmus-elsewhere",
            "controllers", "security"} <= set(guide)
    for page in [f"guide/{g}" for g in guide] + ["architecture", "equations", "models", "api/index"]:
        assert (site / f"{page}.html").is_file(), page
    index = (site / "index.html").read_text()
    assert all(f'href="guide/{g}.html"' in index for g in guide)


def test_a_docstring_reaches_its_page(site):
    page = (site / "api" / "generated" / "cosim.engine.shipped.html").read_text()
    assert "fmu_file" in page and "What the installed package ships" in page


def test_no_page_shows_the_checkouts_own_paths(site):
    shown = [p.name for p in site.rglob("*.html") if str(ROOT) in p.read_text()]
    assert shown == []
