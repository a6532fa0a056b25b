"""Which sources a build of the compiled core was made from: ``SOURCES`` and their sha256, ``source_digest``.

setup.py compiles the digest into the build (``_core.DIGEST``), and ``rhes_gym.native`` compares it with the
sources beside it before it uses a build. setup.py loads this file by its path, before the package can be
imported, so it needs nothing but the standard library.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

SOURCES = ("rhes_core.c", "constants.h")  # what the digest covers, in this order


def source_digest(folder: Path | None = None) -> str:
    """The sha256 of the core's sources (``SOURCES``) in ``folder`` (default: this file's)."""
    folder = Path(__file__).resolve().parent if folder is None else Path(folder)
    h = hashlib.sha256()
    for name in SOURCES:
        h.update((folder / name).read_bytes())
    return h.hexdigest()
