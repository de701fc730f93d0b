"""``cosim verify SCENARIO...``: run each scenario and check its requirements.

It prints a pass/fail table (measured value, limit, margin), and writes ``junit.xml`` and
``report.md`` into ``--out``; it exits 1 when a check does not pass or a run fails, 2 on bad
input.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path

from cosim.engine.outfolder import claim_folder, folder_argument
from cosim.engine.errors import RunError, ScenarioError, exit_code
from cosim.engine.output import write_atomic
from cosim.engine.scenario import load_document
from cosim.engine.tables import cell, markdown_table, text_table

from .junit import junit_xml
from .requirement_base import Evaluation
from .requirements import evaluate_all, parse_requirements
from .runs import run_scenario_document


def figure(value) -> str:
    """A number as the verification tables show it (blank for None)."""
    return cell(value, missing="")


@dataclass
class Verified:
    """One verified scenario: its file, run status and the evaluations."""

    file: Path
    name: str
    status: str
    reason: str
    evaluations: list[Evaluation]
    requirements: list


def read_verified(path: Path, overrides=()) -> tuple[dict, list]:
    """A scenario's document (overrides applied) and its requirements, before anything runs.

    Raises
    ------
    ScenarioError
        The scenario or an override is wrong, or it has no requirements.
    """
    document = load_document(path, overrides)
    if not isinstance(document, dict):
        raise ScenarioError("", "the file must be a YAML mapping", str(path))
    requirements = parse_requirements(document.get("requirements"), file=str(path))
    if not requirements:
        raise ScenarioError("requirements", "none given: nothing to verify", str(path))
    return document, requirements


def verify_scenario(path: Path, overrides=(), run=None, read=None) -> Verified:
    """Run one scenario and evaluate its requirements.

    ``read`` is the scenario's :func:`read_verified` result when the caller has it already.

    Raises
    ------
    ScenarioError
        The scenario or an override is wrong, or it has no requirements.
    """
    document, requirements = read if read is not None else read_verified(path, overrides)
    try:
        outcome = (run or run_scenario_document)(document, path)
    except RunError as err:  # failed before its first sample: a failed run, the others still run
        return Verified(path, str(document.get("name", path.stem)), "failed", f"run failed: {err}",
                        [], requirements)
    if getattr(outcome, "interrupted", False):   # cut short: no verdict on what it did not run
        return Verified(path, str(document.get("name", path.stem)), "interrupted", outcome.reason, [],
                        requirements)
    evaluations = evaluate_all(requirements, outcome.signals, outcome.time, outcome.metrics, document)
    return Verified(path, str(document.get("name", path.stem)), outcome.status, outcome.reason,
                    evaluations, requirements)


def verify_rows(results: list[Verified]) -> list[list[str]]:
    """The rows of the verify table."""
    rows = []
    for result in results:
        by_name = {r.name: r for r in result.requirements}
        for e in result.evaluations:
            rows.append([result.name, e.name, e.kind, by_name[e.name].window_label(), figure(e.value),
                         figure(e.limit), figure(e.margin), e.verdict.upper(), e.note])
        if result.status != "ok":
            verdict = "INTERRUPTED" if result.status == "interrupted" else "FAIL"
            rows.append([result.name, "(run)", "", "", "", "", "", verdict, result.reason])
    return rows


VERIFY_HEADER = ["scenario", "requirement", "kind", "window", "value", "limit", "margin", "verdict", "note"]


def write_verify_outputs(out: Path, results: list[Verified]) -> None:
    """``junit.xml`` and ``report.md`` of a verify invocation."""
    out.mkdir(parents=True, exist_ok=True)
    suites = []
    for r in results:
        cases = [(e.name, e.verdict, f"value {figure(e.value)}, limit {figure(e.limit)}, "
                                     f"margin {figure(e.margin)}" + (f": {e.note}" if e.note else ""))
                 for e in r.evaluations]
        cases.append(("run completed", "pass" if r.status == "ok" else "fail", r.reason))
        suites.append((r.name, cases))
    write_atomic(out / "junit.xml", junit_xml(suites))
    passed = sum(e.passed for r in results for e in r.evaluations)
    total = sum(len(r.evaluations) for r in results)
    lines = ["# Verification report", "",
             f"{passed} of {total} checks pass over {len(results)} scenario(s).", "",
             markdown_table(VERIFY_HEADER, verify_rows(results)), ""]
    write_atomic(out / "report.md", "\n".join(lines).encode())


def verify_parser() -> argparse.ArgumentParser:
    """Arguments of ``cosim verify``."""
    p = argparse.ArgumentParser(prog="cosim verify", description="Run scenarios and check "
                                "their requirements.")
    p.add_argument("scenarios", type=Path, nargs="+", metavar="SCENARIO")
    p.add_argument("--out", type=folder_argument, default=Path("results") / "verify",
                   help="folder for junit.xml and report.md (default: results/verify)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="PATH=VALUE",
                   help="override a field of every scenario (VALUE is YAML)")
    return p


def main_verify(argv=None, run=None) -> int:
    """``cosim verify``: 0 all checks pass, 1 a check or a run fails, 2 bad input."""
    args = verify_parser().parse_args(argv)
    try:
        read = [read_verified(path, args.overrides) for path in args.scenarios]  # every file first
        claim = claim_folder(args.out, kind="verify")  # then the folder, before anything runs
    except ScenarioError as err:
        return exit_code(err)
    with claim:
        return _verify(args, read, claim.folder, run)


def _verify(args, read, out: Path, run) -> int:
    """Run the read scenarios, print and write the verdicts, in the claimed folder ``out``."""
    results = []
    try:
        for path, known in zip(args.scenarios, read):
            results.append(verify_scenario(path, args.overrides, run, read=known))
            if results[-1].status == "interrupted":   # stop at once, as cosim run does
                break
    except ScenarioError as err:
        if results:  # the scenarios verified before the wrong one are not lost
            print(text_table(VERIFY_HEADER, verify_rows(results)))
        return exit_code(err)
    print(text_table(VERIFY_HEADER, verify_rows(results)))
    try:
        write_verify_outputs(out, results)
    except OSError as err:  # the table above is printed: nothing computed is lost
        return exit_code(ScenarioError("--out", f"cannot write {err.filename or out}: "
                                                f"{err.strerror or err}", "command line"))
    if results[-1].status == "interrupted":
        left = len(args.scenarios) - len(results)
        print(f"error: {results[-1].name}: {results[-1].reason}; {left} scenario(s) not run; "
              f"junit.xml and report.md in {args.out}", file=sys.stderr)
        return 1
    ok = all(r.status == "ok" and all(e.passed for e in r.evaluations) for r in results)
    failing = sum(not e.passed for r in results for e in r.evaluations)
    print(f"{'PASS' if ok else 'FAIL'}: {failing} check(s) not passing; junit.xml and report.md in {args.out}")
    return 0 if ok else 1
