"""The package's layering rules (docs/architecture.md), read from the source with ``ast``.

* no import cycle among symmoor's modules (runtime imports, at module level or inside a
  function; ``if TYPE_CHECKING:`` blocks are annotations only and do not count);
* no import inside a function, except of an optional dependency (:data:`OPTIONAL`);
* no ``matplotlib.use`` and no pyplot: figures are drawn on their own Agg canvas;
* every module opens with a docstring naming its job;
* ``mypy`` (configured in pyproject.toml, ``[tool.mypy]``) reports no error on the whole
  package.
"""

from __future__ import annotations

import ast
import os
import tomllib
from pathlib import Path

from mypy import api as mypy_api

PACKAGE = Path(__file__).resolve().parents[1] / "symmoor"

#: third-party packages symmoor works without (imported where they are used)
OPTIONAL = ("moorpy", "moordyn", "dask", "distributed")

#: function-level imports tolerated for now, each with its reason; keep this empty
PENDING: dict[tuple[str, str], str] = {}


def _module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _is_type_checking(node: ast.AST) -> bool:
    t = getattr(node, "test", None)
    return isinstance(node, ast.If) and (getattr(t, "id", None) == "TYPE_CHECKING"
                                         or getattr(t, "attr", None) == "TYPE_CHECKING")


def _imports(path: Path, modules: set[str]):
    """``(target, line, inside_function)`` for every runtime import of the module at ``path``."""
    name = _module_name(path)
    package = name.split(".") if path.name == "__init__.py" else name.split(".")[:-1]
    out = []

    def visit(node: ast.AST, in_function: bool) -> None:
        for child in ast.iter_child_nodes(node):
            if _is_type_checking(child):
                continue
            if isinstance(child, ast.Import):
                out.extend((a.name, child.lineno, in_function) for a in child.names)
            elif isinstance(child, ast.ImportFrom):
                if child.level:
                    base = package[:len(package) - child.level + 1]
                    target = ".".join(base + ([child.module] if child.module else []))
                else:
                    target = child.module or ""
                subs = [f"{target}.{a.name}" for a in child.names if f"{target}.{a.name}" in modules]
                if len(subs) < len(child.names):      # a name from the module itself
                    out.append((target, child.lineno, in_function))
                out.extend((m, child.lineno, in_function) for m in subs)
            visit(child, in_function or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef,
                                                             ast.Lambda)))

    visit(ast.parse(path.read_text()), False)
    return out


def _package():
    paths = sorted(PACKAGE.rglob("*.py"))
    modules = {_module_name(p) for p in paths}
    return paths, modules


def _cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components with more than one module (Tarjan), or a self-import."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    found: list[list[str]] = []

    def strong(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                strong(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1 or v in graph[v]:
                found.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            strong(v)
    return found


def test_cycle_finder_sees_a_cycle():
    # the checker itself: a planted two-module cycle and a three-module one are found
    g = {"a": {"b"}, "b": {"a"}, "c": {"d"}, "d": {"e"}, "e": {"c"}, "f": {"a"}}
    assert _cycles(g) == [["a", "b"], ["c", "d", "e"]]
    assert _cycles({"a": {"b"}, "b": set()}) == []


def test_no_import_cycle():
    # a module importing the package itself (``from . import x``) counts: the package's
    # __init__ imports its modules, so that closes a cycle through it
    paths, modules = _package()
    graph = {m: set() for m in modules}
    for p in paths:
        me = _module_name(p)
        graph[me] |= {t for t, _, _ in _imports(p, modules) if t in modules and t != me}
    assert _cycles(graph) == []


def test_no_import_inside_a_function_except_optional_dependencies():
    paths, modules = _package()
    bad = []
    for p in paths:
        me = _module_name(p)
        for target, line, inside in _imports(p, modules):
            if inside and target.split(".")[0] not in OPTIONAL and (me, target) not in PENDING:
                bad.append(f"{p.relative_to(PACKAGE.parent)}:{line} imports {target}")
    assert bad == []


def test_figures_use_their_own_canvas():
    bad = []
    for p in sorted(PACKAGE.rglob("*.py")):
        text = p.read_text()
        for needle in ("matplotlib.use(", "import matplotlib.pyplot", "from matplotlib import pyplot"):
            if needle in text:
                bad.append(f"{p.relative_to(PACKAGE.parent)}: {needle}")
    assert bad == []


def test_every_module_names_its_job():
    missing = [str(p.relative_to(PACKAGE.parent)) for p in sorted(PACKAGE.rglob("*.py"))
               if p.name != "__main__.py" and not (ast.get_docstring(ast.parse(p.read_text())) or "").strip()]
    assert missing == []


def _mypy(*args: str) -> tuple[str, int]:
    """``mypy`` run from the repository root with its pyproject configuration: (report, status)."""
    here = os.getcwd()
    os.chdir(PACKAGE.parent)
    try:
        out, err, status = mypy_api.run(["--config-file", "pyproject.toml", *args])
    finally:
        os.chdir(here)
    return out + err, status


def test_mypy_sees_a_planted_annotation_error(tmp_path):
    # the configuration itself: annotation errors under it are reported, not silenced
    planted = tmp_path / "planted.py"
    planted.write_text("import numpy as np\n\nx: int = np.zeros(3)\ny: str = 1\n")
    report, status = _mypy(str(planted))
    assert status == 1 and "Found 2 errors" in report, report


def test_the_whole_package_passes_mypy():
    config = tomllib.loads((PACKAGE.parent / "pyproject.toml").read_text())["tool"]["mypy"]
    assert config["files"] == ["symmoor"]            # every module, not a chosen list
    report, status = _mypy()
    n_modules = len(list(PACKAGE.rglob("*.py")))
    assert status == 0 and f"Success: no issues found in {n_modules} source files" in report, report
