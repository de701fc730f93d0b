"""The names of the SSP 1.0 format as this package writes and reads it: namespaces, annotation
and resource types, the archive's member name, connector kinds and types, and the XML text of
a value. :mod:`cosim.engine.ssp_read` reads archives with them and
:mod:`cosim.engine.ssp_export` writes them.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

SSD = "http://ssp-standard.org/SSP1/SystemStructureDescription"
SSC = "http://ssp-standard.org/SSP1/SystemStructureCommon"
SSV = "http://ssp-standard.org/SSP1/SystemStructureParameterValues"
OSP = "http://opensimulationplatform.com/SSP/OSPAnnotations"
COSIM = "urn:aftc-cosim:ssp"
PREFIXES = {"ssd": SSD, "ssc": SSC, "ssv": SSV, "osp": OSP, "cosim": COSIM}
"""The namespace prefixes written; libcosim's reader expects exactly ``ssd:``, ``ssc:``,
``ssv:`` and ``osp:``."""

OSP_TYPE = "com.opensimulationplatform"
COSIM_TYPE = "org.aftc-cosim.scenario"
FMU_TYPE = "application/x-fmu-sharedlibrary"
PARAMETER_SET_TYPE = "application/x-ssp-parameter-set"
SSD_NAME = "SystemStructure.ssd"
SUFFIXES = (".ssp", ".ssd")

WRITTEN = ("name", "description", "time", "components", "connections")
"""The scenario fields SSP has elements for; every other field goes into the annotation."""
KINDS = {"input": "input", "output": "output", "parameter": "parameter",
         "calculatedParameter": "calculatedParameter"}
"""FMI causality -> SSP connector kind."""
TYPES = ("Real", "Integer", "Boolean", "String")

for _prefix, _uri in PREFIXES.items():
    ET.register_namespace(_prefix, _uri)


def is_ssp(path) -> bool:
    """True for a file the SSP reader takes (``.ssp`` archive or ``.ssd``)."""
    return Path(path).suffix.lower() in SUFFIXES


def qname(ns: str, tag: str) -> str:
    """An ElementTree qualified name."""
    return f"{{{ns}}}{tag}"


def xml_value(value) -> str:
    """A value as XML text that reads back to the same Python value (repr of a float)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)
