"""The package's layering, checked statically (ast) on every ``prover/**/*.py``.

Layers (docs/design.md, "Layers"): prover/api and prover/cli → prover/workflows → prover/render,
prover/certificates, prover/methods → prover/algebra → prover/exact → prover/input; prover/check
is the self-contained trusted checker.  "Module-level" imports are those executed when the
module is imported (not inside a function body).  Imports inside functions are allowed only
in the dispatch modules (``prover/__init__.py``, prover/api.py, prover/cli/commands.py: the
light paths ``import prover``, ``prover --version``, ``--help`` import no workflow) and for
the heavy libraries (numpy, scipy, sympy, jinja2, matplotlib), loaded where they are used.
"""

from __future__ import annotations

import ast
import pathlib
import sys


ROOT = pathlib.Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "prover"


def _module_name(path: pathlib.Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


MODULES = {_module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def _resolve(module: str, node: ast.ImportFrom) -> str:
    """The absolute module named by ``from X import ...`` inside ``module``."""
    if not node.level:
        return node.module or ""
    pkg = module.split(".") if MODULES[module].name == "__init__.py" else module.split(".")[:-1]
    pkg = pkg[: len(pkg) - (node.level - 1)]
    return ".".join(pkg + ([node.module] if node.module else []))


def _imports(module: str, module_level: bool) -> set[str]:
    """Every module imported by ``module`` (``from pkg import sub`` counts ``pkg.sub`` when it is a
    module); with ``module_level``, only imports outside function bodies."""
    tree = ast.parse(MODULES[module].read_text(encoding="utf-8"))
    out: set[str] = set()

    def visit(node, in_function: bool):
        for child in ast.iter_child_nodes(node):
            inside = in_function or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda))
            if module_level and inside:
                continue
            if isinstance(child, ast.Import):
                out.update(a.name for a in child.names)
            elif isinstance(child, ast.ImportFrom):
                base = _resolve(module, child)
                subs = {f"{base}.{a.name}" for a in child.names if f"{base}.{a.name}" in MODULES}
                out.update(subs)
                if len(subs) < len(child.names):   # names defined in ``base`` itself
                    out.add(base)
            visit(child, inside)

    visit(tree, False)
    return out


def _under(name: str, package: str) -> bool:
    return name == package or name.startswith(package + ".")


def _offenders(sources, targets: tuple[str, ...], module_level: bool = False) -> dict:
    """``{module: sorted imports}`` for the modules ``sources`` importing something under ``targets``."""
    out = {}
    for m in sources:
        bad = sorted(i for i in _imports(m, module_level) if any(_under(i, t) for t in targets))
        if bad:
            out[m] = bad
    return out


def _modules_under(*packages: str) -> list[str]:
    return [m for m in MODULES if any(_under(m, p) for p in packages)]


def test_the_scan_sees_imports():
    # guards against a scan that finds nothing (and so passes everything)
    assert "prover.methods.kobbelt.criteria" in MODULES
    assert "prover.methods.kobbelt.transfer" in _imports("prover.methods.kobbelt.criteria", True)
    assert "prover.errors" in _imports("prover.check", True)   # check/__init__.py
    assert "prover.check.exact" in _imports("prover.check.fourier", True)   # from prover.check.exact import ...
    assert "prover.check.derive" in _imports("prover.check.spectral", True)   # from prover.check import derive as D
    assert "prover.workflows.fourier" in _imports("prover.cli.commands", False)


CLI = ("prover.cli", "prover.__main__")   # ``python -m prover`` is the command line too


def test_only_the_cli_imports_the_cli():
    outside = [m for m in MODULES if not any(_under(m, c) for c in CLI)]
    assert _offenders(outside, ("prover.cli",)) == {}


def test_only_the_cli_and_the_registry_runner_import_the_cli():
    # the part of the rule that holds today: nothing but the two modules named above reaches into prover.cli
    outside = [m for m in MODULES if not any(_under(m, c) for c in CLI)]
    assert set(_offenders(outside, ("prover.cli",))) <= {"prover.workflows.reproduce", "prover.workflows.sweep"}


def test_lower_layers_import_no_upper_layer():
    low = _modules_under("prover.methods", "prover.algebra", "prover.exact", "prover.input")
    assert _offenders(low, ("prover.workflows", "prover.render", "prover.certificates", "prover.cli")) == {}


def _import_graph() -> dict:
    """Module-level imports among prover modules."""
    return {m: sorted(i for i in _imports(m, True) if i in MODULES and i != m) for m in MODULES}


def _cycles(graph: dict) -> list[list[str]]:
    """The strongly connected components with more than one module (Tarjan): the import cycles."""
    index: dict = {}
    low: dict = {}
    stack: list = []
    on: set = set()
    out = []
    sys.setrecursionlimit(max(sys.getrecursionlimit(), 10 * len(graph)))

    def strong(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph[v]:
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
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in graph:
        if v not in index:
            strong(v)
    return out


def test_cycle_finder_finds_cycles():
    assert _cycles({"a": ["b"], "b": ["c"], "c": ["a", "d"], "d": []}) == [["a", "b", "c"]]
    assert _cycles({"a": ["b"], "b": [], "c": ["a"]}) == []


def test_no_import_cycles():
    assert _cycles(_import_graph()) == []


def test_the_checker_imports_only_itself_errors_stdlib_and_flint():
    allowed_roots = set(sys.stdlib_module_names) | {"flint", "__future__"}
    bad = {}
    for m in MODULES:
        if _under(m, "prover.check"):
            imp = [i for i in _imports(m, False)
                   if not (_under(i, "prover.check") or i == "prover.errors" or i.split(".")[0] in allowed_roots)]
            if imp:
                bad[m] = sorted(imp)
    assert bad == {}


def _private_imports() -> dict:
    """``{module: [names]}`` for ``from prover.x import _name`` (couples a module to another's internals)."""
    bad: dict = {}
    for m, path in MODULES.items():
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ImportFrom) and _resolve(m, node).startswith("prover"):
                names = [a.name for a in node.names if a.name.startswith("_") and a.name != "__version__"]
                if names:
                    bad.setdefault(m, []).extend(names)
    return bad


KOBBELT = ("prover.methods.kobbelt", "prover.methods.explore.bandlimited", "prover.certificates",
           "prover.render.fourier", "prover.render.kobbelt_text", "prover.render.kobbelt_figures",
           "prover.workflows.fourier", "prover.workflows.corridor", "prover.workflows.kobbelt_registry")


def test_the_kobbelt_modules_import_no_private_name():
    assert {m: v for m, v in _private_imports().items() if any(_under(m, k) for k in KOBBELT)} == {}


def test_no_private_name_is_imported_across_modules():
    assert _private_imports() == {}


DISPATCH = ("prover", "prover.api", "prover.cli", "prover.cli.commands")   # import what a call needs, when made
HEAVY = ("numpy", "scipy", "sympy", "jinja2", "matplotlib")


def _function_level(m: str) -> set[str]:
    return _imports(m, False) - _imports(m, True)


def test_imports_inside_functions_only_in_the_dispatch_modules_or_of_heavy_libraries():
    lazy = {}
    for m in MODULES:
        inner = {i for i in _function_level(m) if not any(_under(i, h) for h in HEAVY)}
        if inner and m not in DISPATCH:
            lazy[m] = sorted(inner)
    assert lazy == {}


def test_the_dispatch_modules_import_the_commands_on_call():
    # the scan sees the function-level imports of the dispatch modules (so the rule above can fail)
    assert {"prover.workflows.certify", "prover.workflows.report"} <= _function_level("prover.cli.commands")
    assert {"prover.workflows.decide", "prover.workflows.render"} <= _function_level("prover.api")
    assert "scipy.optimize" in _function_level("prover.methods.jsr.polytope_search")
    assert not any(_under(i, "prover.workflows") for i in _imports("prover.cli.commands", True)
                   if i != "prover.workflows.reproduce" and i != "prover.workflows.fourier")  # typing only


def test_the_kobbelt_modules_import_at_module_top():
    # only matplotlib may be imported inside a function (prover/render/plotting.py)
    lazy = {}
    for m in _modules_under(*KOBBELT, "prover.render.plotting"):
        inner = {i for i in _function_level(m) if not _under(i, "matplotlib")}
        if inner:
            lazy[m] = sorted(inner)
    assert lazy == {}


def test_only_the_package_imports_the_api():
    # prover/api.py is a top layer beside the command line: ``prover/__init__.py`` exports it
    outside = [m for m in MODULES if m not in ("prover", "prover.api")]
    assert _offenders(outside, ("prover.api",)) == {}
    assert _offenders(["prover.api"], ("prover.cli",)) == {}


def test_figures_compute_nothing():
    # issue 19 item 7: the plot functions receive plain data (prover/workflows/figure_data.py computes it);
    # no plotting module of prover/render imports prover.methods, at module level or inside a function
    plotting = ("prover.render.figures", "prover.render.plotting", "prover.render.region_plot",
                "prover.render.kobbelt_figures")
    assert _offenders([m for m in plotting if m in MODULES], ("prover.methods",)) == {}
    assert "prover.render.figures" in MODULES and "prover.render.region_plot" in MODULES


def test_render_reaches_into_methods_only_where_listed():
    # the render modules that still import prover.methods today: the registry (names and kinds of the
    # evidence a certificate shows), the Fourier/K98 texts (their result types), K98's text helpers,
    # and text.py's numeric NOTE (K98's figures draw data computed in prover/workflows/figure_data.py)
    allowed = {"prover.render.scheme_view", "prover.render.text", "prover.render.conclusion",
               "prover.render.evidence_view", "prover.render.context", "prover.render.k98",
               "prover.render.kobbelt_text"}
    assert set(_offenders(_modules_under("prover.render"), ("prover.methods",))) <= allowed
