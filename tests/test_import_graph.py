"""The package's import graph, parsed with ``ast``: layers import downward only.

Layers, top to bottom (README, "The package by layer")::

    __main__ -> cli -> chapters -> validation -> thesis -> brake -> solve, physics -> fe -> io

(``squeal/__main__.py`` is ``python -m squeal``: it runs the command line.)
Within a layer any import is allowed as long as the graph has no cycle; the
top-level ``squeal/__init__.py`` (the curated API) may import every layer.
No module imports inside a function, and none defines a module-level
``__getattr__`` (no lazy re-export shims).
"""

import ast
import subprocess
import sys
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parents[1] / "squeal"
#: Rank of each layer: a module may import only from layers of lower or equal rank.
RANK = {"__main__": 8, "cli": 7, "chapters": 6, "validation": 5, "thesis": 4, "brake": 3,
        "solve": 2, "physics": 2, "fe": 1, "io": 0,
        "_data": 0}


def _modules():
    out = {}
    for p in sorted(PKG.rglob("*.py")):
        rel = p.relative_to(PKG.parent).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = p
    return out


MODULES = _modules()


def _package_of(name, path):
    return name if path.name == "__init__.py" else name.rpartition(".")[0]


def _imports(name, path):
    """(target module, line, inside_function) of every squeal import of one module."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    found = []

    def visit(node, in_func):
        for child in ast.iter_child_nodes(node):
            f = in_func or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda))
            if isinstance(child, ast.Import):
                found.extend((a.name, child.lineno, f) for a in child.names)
            elif isinstance(child, ast.ImportFrom):
                if child.level:
                    base = _package_of(name, path).split(".")
                    base = base[: len(base) - child.level + 1]
                    mod = ".".join(base + ([child.module] if child.module else []))
                else:
                    mod = child.module or ""
                for a in child.names:
                    sub = f"{mod}.{a.name}"
                    found.append((sub if sub in MODULES else mod, child.lineno, f))
            visit(child, f)

    visit(tree, False)
    return [(m, line, f) for m, line, f in found if m == "squeal" or m.startswith("squeal.")] , \
        [(m, line) for m, line, f in found if f]


GRAPH = {}
IN_FUNCTION = {}
for _name, _path in MODULES.items():
    _sq, _inf = _imports(_name, _path)
    GRAPH[_name] = sorted({m for m, _, _ in _sq if m in MODULES and m != _name})
    IN_FUNCTION[_name] = _inf


def _layer(name):
    parts = name.split(".")
    return parts[1] if len(parts) > 1 else None


def test_every_module_is_in_a_layer():
    assert {_layer(n) for n in MODULES} - {None} <= set(RANK)


def test_no_cycle():
    state, stack, cycles = {}, [], []

    def dfs(n):
        state[n] = 1
        stack.append(n)
        for m in GRAPH[n]:
            if state.get(m) == 1:
                cycles.append(stack[stack.index(m):] + [m])
            elif m not in state:
                dfs(m)
        stack.pop()
        state[n] = 2

    for n in GRAPH:
        if n not in state:
            dfs(n)
    assert cycles == []


@pytest.mark.parametrize("name", sorted(n for n in MODULES if n != "squeal"))
def test_no_upward_import(name):
    up = [m for m in GRAPH[name] if _layer(m) is not None and RANK[_layer(m)] > RANK[_layer(name)]]
    assert up == [], f"{name} imports from a higher layer: {up}"


def test_only_the_curated_api_imports_from_the_top_package():
    users = [n for n, deps in GRAPH.items() if "squeal" in deps and n != "squeal"]
    assert users == []


@pytest.mark.parametrize("name", sorted(MODULES))
def test_no_import_inside_a_function(name):
    assert IN_FUNCTION[name] == [], f"{name}: imports inside functions at lines {IN_FUNCTION[name]}"


@pytest.mark.parametrize("name", sorted(MODULES))
def test_no_module_level_getattr(name):
    tree = ast.parse(MODULES[name].read_text(encoding="utf-8"))
    names = [n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef))]
    assert "__getattr__" not in names and "__dir__" not in names


def test_no_file_read_at_import_time():
    """Importing every module of the package opens no file (the tables are read on first use)."""
    code = (
        "import builtins, io, importlib, pkgutil\n"
        "opened = []\n"
        "_open = builtins.open\n"
        "def spy(f, *a, **k):\n"
        "    opened.append(str(f))\n"
        "    return _open(f, *a, **k)\n"
        "builtins.open = io.open = spy\n"
        "import squeal\n"
        "for m in pkgutil.walk_packages(squeal.__path__, 'squeal.'):\n"
        "    importlib.import_module(m.name)\n"
        "import squeal.io.data as d\n"
        "builtins.open = io.open = _open\n"
        "print([f for f in opened if f.endswith(('.csv', '.md'))], d.cache_info().currsize)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[] 0"
