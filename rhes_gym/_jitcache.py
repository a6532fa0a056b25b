"""Keep numba's on-disk cache consistent across the package's compiled modules.

numba caches each jitted function and invalidates it when *that* file changes, but not when a function it
calls, in another file, changes: the solver compiled against an older model would then run with the old
state layout. So every cache folder of the package's jitted modules (``__pycache__`` beside the sources,
and the folder under ``NUMBA_CACHE_DIR`` when that is set) keeps a digest of all their sources, and is
emptied of numba's files whenever the digest changes.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import tempfile
from pathlib import Path

# layout.py is among them: its index constants are frozen into the kernels when they compile
_JIT_SOURCES = ("model.py", "road.py", "solvers/fast.py", "rewards.py", "layout.py", "engine.py")
_STAMP = "rhes_gym_jit.sha256"


def _cache_dirs(root: Path) -> set[Path]:
    dirs = {(root / rel).parent / "__pycache__" for rel in _JIT_SOURCES}
    try:
        from numba.core import config
        from numba.core.caching import UserProvidedCacheLocator

        if config.CACHE_DIR:
            for rel in _JIT_SOURCES:
                sub = UserProvidedCacheLocator.get_suitable_cache_subpath(str(root / rel))
                dirs.add(Path(config.CACHE_DIR) / sub)
    except Exception:  # an older or newer numba without these internals: the __pycache__ folders still work
        pass
    return dirs


@contextlib.contextmanager
def compile_lock():
    """Hold an exclusive file lock while the cache is checked or the kernels compiled: numba's cache is not
    safe when several processes compile it at once (Ray workers, SubprocVecEnv starting together), so one
    compiles and writes it while the others wait, then load what it wrote."""
    try:
        import fcntl
    except ImportError:  # not POSIX: no lock (numba's own file handling is all there is)
        yield
        return
    root = Path(__file__).resolve().parent
    candidates = sorted(_cache_dirs(root), key=str) + [Path(tempfile.gettempdir())]
    for d in candidates:
        try:
            d.mkdir(parents=True, exist_ok=True)
            fh = open(d / "rhes_gym_compile.lock", "a")
            break
        except OSError:
            continue
    else:
        yield
        return
    with fh:
        fcntl.flock(fh, fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(fh, fcntl.LOCK_UN)


def ensure_consistent_cache() -> None:
    """Remove stale numba cache files of the package's jitted modules (never raises)."""
    with compile_lock():
        _ensure_consistent_cache()


def _ensure_consistent_cache() -> None:
    try:
        root = Path(__file__).resolve().parent
        digest = hashlib.sha256()
        for rel in _JIT_SOURCES:
            digest.update((root / rel).read_bytes())
        digest = digest.hexdigest()
    except OSError:
        return
    for d in _cache_dirs(root):
        try:
            stamp = d / _STAMP
            if stamp.exists() and stamp.read_text().strip() == digest:
                continue
            if d.is_dir():
                for f in d.iterdir():
                    if f.suffix in (".nbi", ".nbc"):
                        f.unlink(missing_ok=True)
            d.mkdir(parents=True, exist_ok=True)
            tmp = d / f"{_STAMP}.{os.getpid()}.tmp"
            tmp.write_text(digest)
            os.replace(tmp, stamp)
        except OSError:  # read-only install: numba then caches elsewhere or not at all
            continue
