"""The Python package's shape (issue #26): no import cycles between its modules (counting the
imports inside functions too), no `sys.path` changes in the package, the tests or the scripts, and
no test module importing another test module or conftest.py (the shared helpers are in
vdcs_crash.testing.checkout)."""

from __future__ import annotations

import ast
import pathlib

from vdcs_crash.testing.checkout import ROOT

PACKAGE = ROOT / "python" / "vdcs_crash"


def module_name(path: pathlib.Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imports(path: pathlib.Path) -> set[str]:
    """The package's modules that `path` imports, anywhere in it."""
    me = module_name(path)
    package = me if path.name == "__init__.py" else me.rpartition(".")[0]
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join(anchor + ([base] if base else []))
            out.add(base)
            out |= {base + "." + a.name for a in node.names}
    known = {module_name(p) for p in PACKAGE.rglob("*.py")}
    return {m for m in out if m in known and m != me}


def test_the_package_has_no_import_cycle() -> None:
    graph = {module_name(p): imports(p) for p in PACKAGE.rglob("*.py")}
    # the edges between a package and its own submodules (the __init__ re-exporting them, a submodule
    # importing a sibling through its parent) are no cycle of concerns: leave them out
    graph = {m: {d for d in deps if not m.startswith(d + ".") and not d.startswith(m + ".")}
             for m, deps in graph.items()}
    state: dict[str, int] = {}

    def visit(m: str, path: list[str]) -> None:
        state[m] = 1
        for d in sorted(graph.get(m, ())):
            assert state.get(d) != 1, "import cycle: " + " -> ".join(path + [m, d])
            if d not in state:
                visit(d, path + [m])
        state[m] = 2

    for m in sorted(graph):
        if m not in state:
            visit(m, [])
    # the cycle of the old scripts is gone: the sweep does not know the optimizer
    assert not any(d.startswith("vdcs_crash.optimize") for m, deps in graph.items()
                   if m.startswith("vdcs_crash.sweep") for d in deps)


def test_no_sys_path_changes_and_no_test_imports_another() -> None:
    files = list(PACKAGE.rglob("*.py")) + list((ROOT / "tests" / "python").glob("*.py")) \
        + list((ROOT / "scripts").glob("*.py"))
    # conftest.py is pytest's, loaded by it: importing it as a module makes a second copy
    tests = {p.stem for p in (ROOT / "tests" / "python").glob("test_*.py")} | {"conftest"}
    for path in files:
        for node in ast.walk(ast.parse(path.read_text())):
            if (isinstance(node, ast.Attribute) and node.attr in ("insert", "append", "extend")
                    and isinstance(node.value, ast.Attribute) and node.value.attr == "path"
                    and isinstance(node.value.value, ast.Name) and node.value.value.id == "sys"):
                raise AssertionError("%s changes sys.path" % path)
            if isinstance(node, ast.ImportFrom) and node.module in tests:
                raise AssertionError("%s imports the test module %s" % (path, node.module))
            if isinstance(node, ast.Import):
                assert not {a.name for a in node.names} & tests, path
