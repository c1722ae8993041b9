"""The package's import graph, parsed with ``ast``: layers import downward only.

Layers, top to bottom (README, "The package by layer")::

    __main__ -> cli -> chapters -> validation -> thesis -> brake -> solve, physics -> fe -> io

(``squeal/__main__.py`` is ``python -m squeal``: it runs the command line.)
Within a layer any import is allowed as long as the graph has no cycle; the
top-level ``squeal/__init__.py`` (the curated API) may import every layer.
No module imports inside a function -- except the declared deferred
third-party imports of ``squeal.io.deferred`` (its ``DEFERRED`` list), the one
module allowed to, and only of those -- and none defines a module-level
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


#: The one module that imports modules by name at run time: the command line's lazy
#: subcommand table (``squeal.cli.app.COMMANDS``: name -> (module, help)); its modules are
#: counted as imports of ``squeal.cli.app``, so layers and cycles are checked for them too.
LAZY_IMPORTER = "squeal.cli.app"


def _lazy_modules(path):
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in tree.body:
        if (isinstance(node, ast.Assign) and any(getattr(t, "id", None) == "COMMANDS" for t in node.targets)
                and isinstance(node.value, ast.Dict)):
            return [v.elts[0].value for v in node.value.values]
    return []


LAZY = _lazy_modules(MODULES[LAZY_IMPORTER])
GRAPH[LAZY_IMPORTER] = sorted(set(GRAPH[LAZY_IMPORTER]) | set(LAZY))


def test_the_lazy_command_table_names_modules_of_the_cli():
    assert LAZY and all(m in MODULES and _layer(m) == "cli" for m in LAZY)


@pytest.mark.parametrize("name", sorted(MODULES))
def test_modules_are_imported_by_name_only_in_the_lazy_command_table(name):
    """``importlib.import_module`` / ``__import__`` (an import the graph cannot see) only there."""
    tree = ast.parse(MODULES[name].read_text(encoding="utf-8"))
    calls = [n.lineno for n in ast.walk(tree) if isinstance(n, ast.Call)
             and ((isinstance(n.func, ast.Attribute) and n.func.attr == "import_module")
                  or (isinstance(n.func, ast.Name) and n.func.id in ("__import__", "import_module")))]
    assert calls == [] or name == LAZY_IMPORTER, f"{name} imports by name at lines {calls}"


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


#: The one module that imports inside functions: the declared third-party modules imported on
#: first use (``squeal.io.deferred.DEFERRED``, read here with ``ast``); every other module imports
#: them through it, at module level, so the graph still sees every squeal import.
DEFERRED_IMPORTER = "squeal.io.deferred"


def _declared_deferred(path):
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in tree.body:
        target = node.target if isinstance(node, ast.AnnAssign) else (
            node.targets[0] if isinstance(node, ast.Assign) and len(node.targets) == 1 else None)
        if getattr(target, "id", None) == "DEFERRED" and isinstance(node.value, (ast.Tuple, ast.List)):
            return [e.value for e in node.value.elts]
    return []


DEFERRED = _declared_deferred(MODULES[DEFERRED_IMPORTER])


def _is_deferred(module):
    return any(module == d or module.startswith(d + ".") for d in DEFERRED)


@pytest.mark.parametrize("name", sorted(MODULES))
def test_no_import_inside_a_function(name):
    """Only the deferred importer imports inside functions, and only modules it declares."""
    allowed = name == DEFERRED_IMPORTER
    bad = [(m, line) for m, line in IN_FUNCTION[name] if not (allowed and _is_deferred(m))]
    assert bad == [], f"{name}: imports inside functions at lines {bad}"


def test_the_deferred_list_is_declared_third_party_and_current():
    """``DEFERRED`` names third-party modules only, each imported inside a function there."""
    inside = {m for m, _ in IN_FUNCTION[DEFERRED_IMPORTER]}
    assert DEFERRED and len(set(DEFERRED)) == len(DEFERRED)
    assert not any(d == "squeal" or d.startswith("squeal.") for d in DEFERRED)
    assert {d for d in DEFERRED if not any(m == d or m.startswith(d + ".") for m in inside)} == set()


def _module_level_imports(path):
    """Every module imported at module level by one file (squeal or third-party, absolute names)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    out = []
    for node in tree.body:
        if isinstance(node, ast.Import):
            out.extend((a.name, node.lineno) for a in node.names)
        elif isinstance(node, ast.ImportFrom) and not node.level and node.module:
            out.extend((f"{node.module}.{a.name}" if node.module == "scipy" else node.module, node.lineno)
                       for a in node.names)
    return out


@pytest.mark.parametrize("name", sorted(MODULES))
def test_deferred_modules_are_imported_only_through_the_deferred_importer(name):
    """No module imports a ``DEFERRED`` module at module level (``from scipy import optimize`` too)."""
    found = [(m, line) for m, line in _module_level_imports(MODULES[name]) if _is_deferred(m)]
    assert found == [], f"{name} imports deferred modules at module level: {found}"


def test_the_function_import_check_sees_deferred_and_squeal_imports(tmp_path):
    src = tmp_path / "mod.py"
    src.write_text("import numpy\n"
                   "from scipy import special\n"
                   "def f():\n"
                   "    import meshio\n"
                   "    from squeal.io import checks\n"
                   "    return lambda: __import__('x')\n", encoding="utf-8")
    sq, inside = _imports("squeal.io.mod", src)
    assert [m for m, _, f in sq if f] == ["squeal.io.checks"]
    assert [m for m, _ in inside] == ["meshio", "squeal.io.checks"]
    assert [m for m, _ in _module_level_imports(src) if _is_deferred(m)] == ["scipy.special"]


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


# ----------------------------------------------------------------------------- private names
ROOT = PKG.parent
#: Where a private name of a squeal module must not be used from another module.
SOURCE_DIRS = ("squeal", "book/src", "benchmarks", "tests", "tools")
#: Cross-module private names still used on this branch that belong to the modules of the two
#: other branches of issue 18 (io, fe, physics, solve, validation except published, thesis
#: except letters / matching, brake), which are removing them at the same time.  TEMPORARY:
#: this list must end empty; it is emptied when the branches are integrated.
ALLOWED_PRIVATE: dict = {}


def _is_private(name):
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def _module_name(path):
    if not path.is_relative_to(PKG):
        return None
    rel = path.relative_to(ROOT).with_suffix("")
    parts = list(rel.parts)
    if parts[0] != "squeal":
        return None
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def _private_module_ok(user, target):
    """A private module (``pkg._x``) may be used by the modules of its own package."""
    pkg = target.rpartition(".")[0]
    return user is not None and (user == pkg or user.startswith(pkg + "."))


def _private_uses(path):
    """``(line, 'module.name')`` of every private name of another squeal module that ``path`` uses."""
    user = _module_name(path)
    tree = ast.parse(path.read_text(encoding="utf-8"))
    alias, found = {}, []

    def absolute(node):
        if not node.level:
            return node.module or ""
        base = (user if path.name == "__init__.py" else user.rpartition(".")[0]).split(".")
        base = base[: len(base) - node.level + 1]
        return ".".join(base + ([node.module] if node.module else []))

    def check_module(line, mod):
        parts = mod.split(".")
        for i, part in enumerate(parts[1:], 1):
            target = ".".join(parts[: i + 1])
            if _is_private(part) and target in MODULES and not _private_module_ok(user, target):
                found.append((line, target))

    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                if a.name == "squeal" or a.name.startswith("squeal."):
                    check_module(node.lineno, a.name)
                    if a.asname:
                        alias[a.asname] = a.name
                    else:
                        alias["squeal"] = "squeal"
        elif isinstance(node, ast.ImportFrom):
            mod = absolute(node)
            if not (mod == "squeal" or mod.startswith("squeal.")):
                continue
            check_module(node.lineno, mod)
            for a in node.names:
                sub = f"{mod}.{a.name}"
                if sub in MODULES:
                    check_module(node.lineno, sub)
                    alias[a.asname or a.name] = sub
                elif _is_private(a.name) and mod != user:
                    found.append((node.lineno, sub))

    def resolve(node):
        """The squeal module an expression names (``alias.sub.sub``), or None."""
        if isinstance(node, ast.Name):
            return alias.get(node.id)
        if isinstance(node, ast.Attribute):
            base = resolve(node.value)
            if base is not None and f"{base}.{node.attr}" in MODULES:
                return f"{base}.{node.attr}"
        return None

    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and _is_private(node.attr):
            mod = resolve(node.value)
            if mod is not None and mod != user and f"{mod}.{node.attr}" not in MODULES:
                found.append((node.lineno, f"{mod}.{node.attr}"))
        elif isinstance(node, ast.Call) and len(node.args) >= 2:   # setattr / monkeypatch.setattr(mod, "_x")
            f = node.func
            fname = f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", "")
            name = node.args[1]
            if fname in ("setattr", "getattr", "delattr") and isinstance(name, ast.Constant) \
                    and isinstance(name.value, str) and _is_private(name.value):
                mod = resolve(node.args[0])
                if mod is not None and mod != user:
                    found.append((node.lineno, f"{mod}.{name.value}"))
    return sorted(set(found))


SOURCES = sorted(p for d in SOURCE_DIRS for p in (ROOT / d).rglob("*.py"))


@pytest.mark.parametrize("path", SOURCES, ids=[str(p.relative_to(ROOT)) for p in SOURCES])
def test_no_private_name_crosses_a_module_boundary(path):
    """No module uses another squeal module's ``_private`` name (import, attribute, setattr)."""
    rel = str(path.relative_to(ROOT))
    uses = [f"{line}: {name}" for line, name in _private_uses(path) if name not in ALLOWED_PRIVATE.get(rel, ())]
    assert uses == [], f"{rel} uses private names of other modules: {uses}"


def test_the_private_name_allow_list_is_current():
    """Every allowed name is still used where it is listed (the list only shrinks)."""
    stale = {rel: sorted(set(names) - {n for _, n in _private_uses(ROOT / rel)})
             for rel, names in ALLOWED_PRIVATE.items()}
    assert {k: v for k, v in stale.items() if v} == {}


def test_the_private_name_check_sees_imports_attributes_and_setattr(tmp_path):
    src = tmp_path / "user.py"
    src.write_text("import squeal.solve.modal\n"
                   "from squeal.solve import modal as m\n"
                   "from squeal.io.data import _read, load_table\n"
                   "m._dense(1)\n"
                   "squeal.solve.modal._ritz\n"
                   "monkeypatch.setattr(m, '_Shift', None)\n"
                   "m.solve_modes, m.__name__\n", encoding="utf-8")
    assert [n for _, n in _private_uses(src)] == ["squeal.io.data._read", "squeal.solve.modal._dense",
                                                   "squeal.solve.modal._ritz", "squeal.solve.modal._Shift"]
