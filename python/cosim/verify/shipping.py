"""Shipping a campaign's scenarios and FMUs to Dask workers.

The FMU files the scenarios name are read on the client, their paths rewritten to
``cosim-fmu:<sha256>/<file name>``, and written by a worker plugin into each worker's private
cache (present and future workers); no shared disk is assumed.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from pathlib import Path

from cosim.engine import cache
from cosim.engine.yamlfile import read_mapping
from cosim.engine.keypaths import PathError, set_path
from cosim.engine.ssp_read import is_ssp, read_document

from .campaign import Campaign, CampaignError
from .requirements import parse_requirements

FMU_SCHEME = "cosim-fmu:"
"""Prefix of an FMU path rewritten for shipping: ``cosim-fmu:<sha256>/<file name>``."""


@dataclass
class VariantSetup:
    """A variant ready to ship: its document (FMU paths rewritten), file and requirements."""

    name: str
    file: Path
    document: dict
    requirements: list
    fmus: dict[str, tuple[str, bytes]] = field(default_factory=dict)
    source: dict = field(default_factory=dict)
    """The document as read, FMU paths not rewritten (checked on the client before the runs)."""

    def fmu_digests(self) -> dict[str, str]:
        """Each FMU's file name -> sha256."""
        return {name: sha for sha, (name, _) in self.fmus.items()}


def _fmu_strings(node, found: list) -> None:
    """Collect the ``.fmu`` path strings of a document, depth first."""
    if isinstance(node, dict):
        for value in node.values():
            _fmu_strings(value, found)
    elif isinstance(node, list):
        for value in node:
            _fmu_strings(value, found)
    elif isinstance(node, str) and node.endswith(".fmu") and not node.startswith(FMU_SCHEME):
        found.append(node)


def _replace_strings(node, mapping: dict):
    """A copy of ``node`` with every string in ``mapping`` replaced."""
    if isinstance(node, dict):
        return {k: _replace_strings(v, mapping) for k, v in node.items()}
    if isinstance(node, list):
        return [_replace_strings(v, mapping) for v in node]
    if isinstance(node, str):
        return mapping.get(node, node)
    return node


def pack_fmus(document: dict, folder: Path, where: str) -> tuple[dict, dict[str, tuple[str, bytes]]]:
    """Read every FMU a document names (relative to ``folder``) and rewrite its path.

    Returns
    -------
    (dict, dict)
        The document with ``cosim-fmu:<sha>/<name>`` paths, and ``{sha: (name, bytes)}``.
    """
    found: list[str] = []
    _fmu_strings(document, found)
    mapping, blobs = {}, {}
    for text in found:
        path = (folder / text).resolve()
        try:
            data = path.read_bytes()
        except OSError as err:
            raise CampaignError(where, f"FMU {text}: {err.strerror} ({path})") from None
        sha = hashlib.sha256(data).hexdigest()
        blobs[sha] = (path.name, data)
        mapping[text] = f"{FMU_SCHEME}{sha}/{path.name}"
    return _replace_strings(document, mapping), blobs


def fmu_cache() -> Path:
    """The local folder where a worker keeps the FMUs shipped to it: private to the user, each
    FMU under its content's sha256 (:mod:`cosim.engine.cache`)."""
    return cache.private_folder("cosim-fmu-cache")


def cached_fmu(sha: str, name: str) -> Path | None:
    """The cached FMU whose content has the sha256 ``sha``, or None (missing or different)."""
    return cache.cached(fmu_cache(), sha, name)


def store_fmu(sha: str, name: str, data: bytes) -> Path:
    """Write a shipped FMU into the local cache (atomically) and return its path; a cached
    file is reused only when its content hashes to ``sha``."""
    return cache.keep(fmu_cache(), name, data, sha)


def unpack_fmus(document: dict) -> dict:
    """The document with each ``cosim-fmu:`` path replaced by the local cached file."""
    found: list[str] = []

    def collect(node):
        if isinstance(node, dict):
            for value in node.values():
                collect(value)
        elif isinstance(node, list):
            for value in node:
                collect(value)
        elif isinstance(node, str) and node.startswith(FMU_SCHEME):
            found.append(node)

    collect(document)
    mapping = {}
    for text in found:
        sha, _, name = text[len(FMU_SCHEME):].partition("/")
        local = cached_fmu(sha, name)
        if local is None:
            raise RuntimeError(f"FMU {text} was not shipped to this worker (no file with that "
                               f"sha256 in {fmu_cache()})")
        mapping[text] = str(local)
    return _replace_strings(document, mapping)


try:
    from distributed.diagnostics.plugin import WorkerPlugin
except ImportError:  # distributed is a dependency; this only keeps the module importable
    WorkerPlugin = object


class FmuShipment(WorkerPlugin):
    """Worker plugin writing the campaign's FMUs into each worker's local cache on start-up.

    Registered once per campaign; Dask runs ``setup`` on every worker, including those that
    join or restart later.
    """

    name = "cosim-fmu-shipment"

    def __init__(self, blobs: dict[str, tuple[str, bytes]]):
        self.blobs = blobs

    def setup(self, worker=None):
        """Write every FMU into the cache."""
        for sha, (name, data) in self.blobs.items():
            store_fmu(sha, name, data)


def prepare_variants(campaign: Campaign, campaign_file: Path) -> list[VariantSetup]:
    """Each variant's scenario document, its requirements and its FMUs."""
    setups = []
    for i, variant in enumerate(campaign.variant_list()):
        base = variant.base if variant.base is not None else campaign.base
        file = (campaign_file.parent / base).resolve()
        document = read_document(file) if is_ssp(file) else read_mapping(file)
        for path, value in variant.set.items():
            try:
                set_path(document, path, value)
            except PathError as err:
                raise CampaignError(f"variants[{i}].set", f"{path}: {err}", str(campaign_file)) from None
        own = parse_requirements(document.pop("requirements", None), file=str(file))
        requirements = own + list(campaign.requirements)
        names = [r.name for r in requirements]
        duplicated = sorted({n for n in names if names.count(n) > 1})
        if duplicated:
            raise CampaignError("requirements", f"named both in {file.name} and in the campaign: "
                                                f"{', '.join(duplicated)}", str(campaign_file))
        packed, blobs = pack_fmus(document, file.parent, f"variants[{i}] ({variant.name})")
        setups.append(VariantSetup(variant.name, file, packed, requirements, blobs, document))
    return setups
