"""Keep numba's on-disk cache consistent across the package's compiled modules.

numba caches each jitted function next to its source and invalidates it when *that* file changes, but not
when a function it calls, in another file, changes: the solver compiled against an older model would then
run with the old layout. So the cache of all the package's jitted modules is dropped together whenever any
of their sources changes (a digest of their text is kept beside the cache).
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

_JIT_SOURCES = ("model.py", "road.py", "solvers/fast.py", "env.py")
_STAMP = "rhes_gym_jit.sha256"


def ensure_consistent_cache() -> None:
    """Remove stale numba cache files of the package's jitted modules (never raises)."""
    try:
        root = Path(__file__).resolve().parent
        digest = hashlib.sha256()
        for rel in _JIT_SOURCES:
            digest.update((root / rel).read_bytes())
        digest = digest.hexdigest()
        dirs = {(root / rel).parent / "__pycache__" for rel in _JIT_SOURCES}
        stamp = root / "__pycache__" / _STAMP
        if stamp.exists() and stamp.read_text().strip() == digest:
            return
        for d in dirs:
            if d.is_dir():
                for f in d.iterdir():
                    if f.suffix in (".nbi", ".nbc"):
                        f.unlink(missing_ok=True)
        stamp.parent.mkdir(exist_ok=True)
        tmp = stamp.with_suffix(f".{os.getpid()}.tmp")
        tmp.write_text(digest)
        os.replace(tmp, stamp)
    except OSError:  # read-only install: numba then caches elsewhere or not at all
        pass
