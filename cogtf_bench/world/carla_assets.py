"""CARLA's road networks and the leaderboard's route files: a user's data folder, checked against
the committed provenance manifest.

The upstream files themselves are not in the repository (the workplace keeps fetched data out of
commits; docs/carla_towns.md, "Getting the data"). A user clones each source repository of
``envs/carla/provenance.json`` at its recorded commit into ``<DIR>/<source>/`` (e.g.
``DIR/scenic`` = BerkeleyLearnVerify/Scenic), so a file lives at ``<DIR>/<source>/<upstream
path>``, and names DIR with ``--carla-data DIR`` or the environment variable ``COGTF_CARLA_DATA``
(:func:`carla_data_dir`). Nothing is downloaded at run time.

The manifest (our metadata, committed) gives per file its source (repository, commit, licence),
upstream path, git blob id, size and SHA-256. :func:`verify_asset` checks the SHA-256 and that the
content is the upstream git blob (``git cat-file -p <blob>`` in a clone gives the same bytes). A
missing folder or file or a mismatch raises :class:`AssetError`: one line naming it and how to get
it.
"""

from __future__ import annotations

import hashlib
import json
import os
from dataclasses import dataclass
from pathlib import Path

from cogtf_bench.resources import data_root

MANIFEST = Path("envs") / "carla" / "provenance.json"
MANIFEST_FORMAT = "cogtf-carla-assets/2"
DATA_ENV = "COGTF_CARLA_DATA"
HOW_TO_GET = "docs/carla_towns.md, 'Getting the data'"


class AssetError(ValueError):
    """The CARLA data folder or one of its files is missing or fails its recorded checksum."""


@dataclass(frozen=True)
class Asset:
    """One upstream file: ``<data folder>/<source>/<upstream_path>``."""

    source: str  # key of the manifest's sources (a repository at a commit)
    upstream_path: str
    upstream_blob: str  # git blob id (SHA-1) of the content
    bytes: int
    sha256: str

    @property
    def path(self) -> str:
        """Where the file lies in the data folder (relative, POSIX)."""
        return f"{self.source}/{self.upstream_path}"


def default_manifest() -> Path:
    """The committed manifest, ``envs/carla/provenance.json`` of the data root."""
    return data_root() / MANIFEST


def git_blob_id(content: bytes) -> str:
    """The id git gives ``content`` as a blob: SHA-1 of ``blob <size>\\0<content>``."""
    return hashlib.sha1(b"blob %d\0" % len(content) + content).hexdigest()


def carla_data_dir(folder: str | os.PathLike | None = None) -> Path:
    """The CARLA data folder: ``folder`` (``--carla-data``) or else ``$COGTF_CARLA_DATA``.

    There is no default; AssetError (one line) when neither names an existing folder.
    """
    named = folder if folder is not None else os.environ.get(DATA_ENV) or None
    if named is None:
        raise AssetError(
            f"no CARLA data folder: set {DATA_ENV}=DIR (check-assets and convert-carla-* also "
            f"take --carla-data DIR; what to put there: {HOW_TO_GET})"
        )
    path = Path(named)
    if not path.is_dir():
        raise AssetError(
            f"CARLA data folder {path} does not exist (what to put there: {HOW_TO_GET})"
        )
    return path


def load_manifest(manifest: str | os.PathLike | None = None) -> tuple[dict, list[Asset]]:
    """The sources and assets of the manifest (default: the committed one)."""
    path = Path(manifest) if manifest is not None else default_manifest()
    try:
        payload = json.loads(path.read_text(encoding="utf-8"))
    except OSError as error:
        raise AssetError(
            f"{path}: cannot read the CARLA asset manifest ({error.strerror})"
        ) from None
    except json.JSONDecodeError as error:
        raise AssetError(f"{path}: not valid JSON ({error})") from None
    if payload.get("format") != MANIFEST_FORMAT:
        raise AssetError(
            f"{path}: format is {payload.get('format')!r}, expected {MANIFEST_FORMAT!r}"
        )
    try:
        assets = [Asset(**entry) for entry in payload["files"]]
    except (KeyError, TypeError) as error:
        raise AssetError(f"{path}: malformed file entry ({error})") from None
    for asset in assets:
        if asset.source not in payload["sources"]:
            raise AssetError(f"{path}: entry {asset.path} names an unknown source")
    return payload["sources"], assets


def _how_to_get(asset: Asset, sources: dict) -> str:
    source = sources[asset.source]
    return (
        f"get it with `git clone {source['repository']} {asset.source} && git -C {asset.source} "
        f"checkout {source['commit']}` inside the data folder ({HOW_TO_GET})"
    )


def verify_asset(asset: Asset, folder: Path, sources: dict) -> Path:
    """Check one file's SHA-256 and blob id; its path, or AssetError (one line, with the fix)."""
    path = folder / asset.path
    if not path.is_file():
        raise AssetError(f"{path} is missing; {_how_to_get(asset, sources)}")
    data = path.read_bytes()
    digest = hashlib.sha256(data).hexdigest()
    if digest != asset.sha256 or git_blob_id(data) != asset.upstream_blob:
        raise AssetError(
            f"{path} fails its checksum (sha256 {digest[:12]}…, expected {asset.sha256[:12]}…, "
            f"upstream blob {asset.upstream_blob[:12]}…); {_how_to_get(asset, sources)}"
        )
    return path


def verify_assets(
    folder: str | os.PathLike | None = None, manifest: str | os.PathLike | None = None
) -> list[Asset]:
    """Verify every file of the manifest in the data folder (AssetError at the first bad one)."""
    root = carla_data_dir(folder)
    sources, assets = load_manifest(manifest)
    for asset in assets:
        verify_asset(asset, root, sources)
    return assets


def carla_net_path(
    town: str, folder: str | os.PathLike | None = None, manifest: str | os.PathLike | None = None
) -> Path:
    """The verified SUMO network of CARLA town ``town`` (``Town05``, ``Town10HD``)."""
    root = carla_data_dir(folder)
    sources, assets = load_manifest(manifest)
    nets = [a for a in assets if a.upstream_path.endswith(".net.xml")]
    for asset in nets:
        if Path(asset.upstream_path).name == f"{town}.net.xml":
            return verify_asset(asset, root, sources)
    towns = sorted(Path(a.upstream_path).name.removesuffix(".net.xml") for a in nets)
    raise AssetError(f"no net of town {town} in {MANIFEST} (CARLA towns: {', '.join(towns)})")
