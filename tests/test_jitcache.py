"""The numba cache guard: a change to any jitted source empties every cache folder of the package."""

from pathlib import Path

from rhes_gym import _jitcache


def test_stale_cache_files_are_removed_when_a_source_changes(tmp_path, monkeypatch):
    pkg = tmp_path / "pkg"
    (pkg / "solvers").mkdir(parents=True)
    for rel in _jitcache._JIT_SOURCES:
        (pkg / rel).write_text("x = 1\n")
    monkeypatch.setattr(_jitcache, "__file__", str(pkg / "_jitcache.py"))
    monkeypatch.delenv("NUMBA_CACHE_DIR", raising=False)
    _jitcache.ensure_consistent_cache()
    cache = pkg / "solvers" / "__pycache__"
    stale = cache / "fast.advance-1.py311.nbi"
    stale.write_text("compiled against the old model")
    _jitcache.ensure_consistent_cache()
    assert stale.exists()  # nothing changed: the cache is kept
    (pkg / "model.py").write_text("x = 2\n")  # a callee in another file changes
    _jitcache.ensure_consistent_cache()
    assert not stale.exists()
    assert (cache / _jitcache._STAMP).exists() and Path(pkg / "__pycache__" / _jitcache._STAMP).exists()
