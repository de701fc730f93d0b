"""JUnit XML of verification outcomes, for CI systems (one suite per scenario or variant)."""

from __future__ import annotations

import xml.etree.ElementTree as ET


def junit_xml(suites: list[tuple[str, list[tuple[str, str, str]]]]) -> bytes:
    """JUnit XML for CI servers.

    Parameters
    ----------
    suites : list of (suite name, cases)
        Each case is (name, verdict, message) with verdict ``pass``, ``fail`` or ``error``.
    """
    root = ET.Element("testsuites")
    for suite_name, cases in suites:
        failures = sum(v == "fail" for _, v, _ in cases)
        errors = sum(v == "error" for _, v, _ in cases)
        suite = ET.SubElement(root, "testsuite", name=suite_name, tests=str(len(cases)),
                              failures=str(failures), errors=str(errors))
        for name, verdict, message in cases:
            case = ET.SubElement(suite, "testcase", classname=suite_name, name=name)
            if verdict == "fail":
                ET.SubElement(case, "failure", message=message).text = message
            elif verdict == "error":
                ET.SubElement(case, "error", message=message).text = message
    ET.indent(root)
    return ET.tostring(root, encoding="utf-8", xml_declaration=True)
