"""Shipping a system to workers that do not share a file system with the client.

`bundle` turns the system into the bytes of one self-contained file: an `.ssp` or `.fmu` is
sent as it is; an `.ssd` is packed into an `.ssp` (SSP 1.0 section 7: `SystemStructure.ssd`
at the archive root) with every file it references through a `source="..."` attribute (the
FMUs, `.ssv` parameter sets, `.ssm` mappings) under `resources/`, and the attributes rewritten
to point there. `materialize` writes those bytes once per worker into its temp directory,
in a folder named by their sha256, and returns the path for `arcc run`.
"""
from __future__ import annotations

import hashlib
import io
import os
import pathlib
import re
import tempfile
import urllib.parse
import zipfile

from .cases import StudyError

SOURCE_ATTR = re.compile(r'(\bsource=")([^"]*)(")')


def _local_path(base: pathlib.Path, source: str) -> pathlib.Path:
    """The file a `source` attribute names, relative to the `.ssd`'s directory."""
    if source.startswith("file:"):
        return pathlib.Path(urllib.parse.unquote(urllib.parse.urlparse(source).path))
    return base / source


def referenced_files(ssd: pathlib.Path) -> tuple[str, dict[str, pathlib.Path]]:
    """The `.ssd`'s text with its `source="..."` attributes pointing into `resources/`, and
    {archive name: local file} of every file they referenced."""
    text = ssd.read_text(encoding="utf-8")
    members: dict[str, pathlib.Path] = {}
    renamed: dict[str, str] = {}

    def rewrite(m: re.Match) -> str:
        source = m.group(2)
        if source.startswith("#") or not source:
            return m.group(0)  # a reference inside the document
        if source not in renamed:
            local = _local_path(ssd.parent, source)
            if not local.is_file():
                raise StudyError(f"{ssd}: source {source!r} is not a file ({local})")
            name = f"resources/{len(renamed)}_{local.name}"
            renamed[source] = name
            members[name] = local
        return m.group(1) + renamed[source] + m.group(3)

    return SOURCE_ATTR.sub(rewrite, text), members


def bundle(system: str | os.PathLike) -> bytes:
    """The system as the bytes of one `.ssp` or `.fmu` file that `arcc run` can read alone."""
    path = pathlib.Path(system)
    if path.suffix in (".ssp", ".fmu"):
        return path.read_bytes()
    if path.suffix != ".ssd":
        raise StudyError(f"{path}: cannot ship a system that is not .ssd, .ssp or .fmu")
    packed, members = referenced_files(path)
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", zipfile.ZIP_STORED) as z:
        z.writestr("SystemStructure.ssd", packed)
        for name, local in members.items():
            z.write(local, name)
    return out.getvalue()


def fingerprint(system: str | os.PathLike) -> str | None:
    """The sha256 of the system's contents: the file itself and, for an `.ssd`, every file its
    `source` attributes reference (FMUs, `.ssv`, `.ssm`), not their paths. None when the
    system is not readable here (it may exist on the workers only)."""
    path = pathlib.Path(system)
    digest = hashlib.sha256()
    try:
        digest.update(path.read_bytes())
        if path.suffix == ".ssd":
            for name, local in referenced_files(path)[1].items():
                digest.update(name.encode() + b"\0" + local.read_bytes())
    except (OSError, StudyError):
        return None
    return digest.hexdigest()


def materialize(blob: bytes, system: str) -> str:
    """Writes shipped system bytes once into this machine's temp directory; returns the path.

    The file is named by its sha256, so every task of a study reuses it and two studies with
    different systems never collide; it is written beside itself and renamed into place, so a
    concurrent task never reads half a file.
    """
    name = pathlib.Path(system).name
    if name.endswith(".ssd"):
        name = name[:-4] + ".ssp"
    digest = hashlib.sha256(blob).hexdigest()[:32]
    # The original file name is kept: a lone .fmu's component is named by its stem.
    folder = pathlib.Path(tempfile.gettempdir()) / f"arcc-cosim-shipped-{digest}"
    target = folder / name
    if not target.is_file() or target.stat().st_size != len(blob):
        folder.mkdir(mode=0o700, exist_ok=True)
        fd, partial = tempfile.mkstemp(dir=folder, prefix=f".{name}.")
        with os.fdopen(fd, "wb") as f:
            f.write(blob)
        os.replace(partial, target)
    return str(target)
