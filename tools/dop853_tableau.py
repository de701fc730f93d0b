"""Write fmus/common/dop853_tableau.h, the coefficients of the DOP853 integrator, from scipy.

    python tools/dop853_tableau.py [HEADER]

The Dormand-Prince 8(5,3) tableau of Hairer, Norsett and Wanner (Solving ODEs I, section II.10)
as scipy ships it (``scipy.integrate._ivp.dop853_coefficients``): the nodes C, the stage
coefficients A, the eighth-order weights B (A's row 12), and the weights E5 and E3 of the
fifth- and third-order error estimates, over the method's 12 stages (the 13th, f at the step's
end, weighs nothing in either estimate: the generator checks it). Each constant is printed with
``repr``, the shortest text that reads back as the same double. The header is committed so
that the FMU sources stay standalone C; tests/test_dop853.py checks that it is what this
script writes. The file is written to a temporary file and renamed, whole or not at all.
"""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

import numpy as np
from scipy.integrate._ivp import dop853_coefficients as tableau

HEADER = Path(__file__).resolve().parents[1] / "fmus" / "common" / "dop853_tableau.h"
STAGES = tableau.N_STAGES


def numbers(values) -> str:
    """The C initializer ``{a, b, ...}`` of a row of doubles, each as ``repr`` prints it."""
    return "{" + ", ".join(repr(float(v)) for v in values) + "}"


def header_text() -> str:
    """The text of dop853_tableau.h."""
    A, C, B, E3, E5 = tableau.A, tableau.C, tableau.B, tableau.E3, tableau.E5
    assert E3[STAGES] == 0.0 and E5[STAGES] == 0.0, "f at the step's end enters an error estimate"
    assert np.all(np.triu(A[:STAGES, :STAGES]) == 0.0), "the tableau is not explicit"
    rows = [f"    {numbers(A[s, :s] if s else [0.0])}," for s in range(STAGES)]
    return "\n".join([
        "/* The Dormand-Prince 8(5,3) tableau (Hairer, Norsett, Wanner, Solving ODEs I, II.10) of",
        " * dop853.c, written by tools/dop853_tableau.py from scipy.integrate._ivp.dop853_coefficients:",
        " * do not edit. DOP853_C: the nodes; DOP853_A: the stage coefficients (row s: a[s][0..s-1]);",
        " * DOP853_B: the eighth-order weights; DOP853_E5, DOP853_E3: the eighth-order weights minus",
        " * those of the embedded fifth- and third-order solutions. */",
        "#ifndef AFTC_DOP853_TABLEAU_H",
        "#define AFTC_DOP853_TABLEAU_H",
        "",
        f"enum {{ DOP853_STAGES = {STAGES} }};",
        "",
        f"static const double DOP853_C[DOP853_STAGES] = {numbers(C[:STAGES])};",
        "static const double DOP853_A[DOP853_STAGES][DOP853_STAGES] = {",
        *rows,
        "};",
        f"static const double DOP853_B[DOP853_STAGES] = {numbers(B)};",
        f"static const double DOP853_E5[DOP853_STAGES] = {numbers(E5[:STAGES])};",
        f"static const double DOP853_E3[DOP853_STAGES] = {numbers(E3[:STAGES])};",
        "",
        "#endif",
        "",
    ])


def write(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file beside it, renamed: whole or absent."""
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.")
    try:
        with os.fdopen(handle, "w", encoding="utf-8", newline="\n") as stream:
            stream.write(text)
        os.chmod(temporary, 0o644)
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise


def main(argv: list[str]) -> int:
    """Write the header to ``argv[0]`` (default fmus/common/dop853_tableau.h); 2 on bad usage."""
    if len(argv) > 1:
        print("usage: python tools/dop853_tableau.py [HEADER]", file=sys.stderr)
        return 2
    path = Path(argv[0]) if argv else HEADER
    if not path.parent.is_dir():
        print(f"dop853_tableau: {path.parent}: no such folder", file=sys.stderr)
        return 2
    write(path, header_text())
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
