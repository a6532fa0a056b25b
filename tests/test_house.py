"""The shape of the house, read from the code's own imports (every ``import`` and ``from`` statement, also those
inside functions): rooms import one way only, and no module is part of an import circle. docs/ARCHITECTURE.md
draws the same layers."""

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
# lower layers first: a module may import its own layer or a lower one, never a higher one
LAYERS = ("rhes_gym", "agents", "studies", "scripts")


def _module_name(path: Path) -> str:
    rel = path.relative_to(ROOT).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def _modules() -> dict:
    out = {}
    for top in ("rhes_gym", "agents", "studies"):
        for path in sorted((ROOT / top).rglob("*.py")):
            out[_module_name(path)] = path
    for script in ("train.py", "evaluate.py"):
        out[script[:-3]] = ROOT / script
    return out


def _imports(name: str, path: Path, known) -> set:
    """The project modules ``name`` imports (resolving relative imports; ``from pkg import mod`` as ``pkg.mod``
    where that is a module)."""
    tree = ast.parse(path.read_text())
    pkg = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                up = pkg.split(".")
                up = up[: len(up) - (node.level - 1)]
                base = ".".join(up + ([base] if base else []))
            targets = [f"{base}.{a.name}" if f"{base}.{a.name}" in known else base for a in node.names]
        else:
            continue
        for t in targets:
            while t and t not in known:
                t = t.rpartition(".")[0]
            if t and t != name:
                found.add(t)
    return found


def _layer(name: str) -> int:
    top = name.split(".")[0]
    return LAYERS.index(top) if top in LAYERS else LAYERS.index("scripts")


@pytest.fixture(scope="module")
def graph():
    mods = _modules()
    return {name: _imports(name, path, mods) for name, path in mods.items()}


def test_no_room_imports_a_higher_one(graph):
    up = [(a, b) for a, deps in graph.items() for b in deps if _layer(b) > _layer(a)]
    assert not up, f"imports that run up the layers {LAYERS}: {up}"


def test_there_is_no_import_circle(graph):
    """Package __init__ files aside (a package's __init__ re-exports its modules' names; that is not a circle
    of work), no module reaches itself through the imports of others."""
    edges = {a: {b for b in deps if not graph.get(b) is None} for a, deps in graph.items()}

    def is_init(m):
        return _modules()[m].name == "__init__.py"

    circles = []
    for start in edges:
        if is_init(start):
            continue
        stack, seen = [(start, [start])], set()
        while stack:
            node, path = stack.pop()
            for nxt in edges.get(node, ()):
                if is_init(nxt):
                    continue
                if nxt == start:
                    circles.append(path + [start])
                elif nxt not in seen:
                    seen.add(nxt)
                    stack.append((nxt, path + [nxt]))
    assert not circles, f"import circles: {circles[:5]}"


def test_a_study_report_imports_nothing_of_its_study(graph):
    for name, deps in graph.items():
        if name.startswith("studies.") and name.endswith(".report"):
            study = name.rpartition(".")[0]
            assert not [d for d in deps if d.startswith(study) and d != name], f"{name} imports its study: {deps}"


def test_the_engine_compiles_itself_without_the_envs(graph):
    """The engine's warm-up drives arrays of its own: it imports neither an env nor simulate."""
    assert not graph["rhes_gym.engine"] & {"rhes_gym.env", "rhes_gym.vector", "rhes_gym.simulate"}
    assert "rhes_gym.engine" not in graph["rhes_gym.layout"]
