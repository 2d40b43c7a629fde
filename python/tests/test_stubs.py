"""The stubs: `cablerank/_native.pyi` declares every public name of the native module (and
so everything `cablerank` exports), every public method and property of its classes, and
nothing else."""

from __future__ import annotations

import ast
import inspect
from pathlib import Path

import cablerank
import cablerank._native as native

STUB = Path(cablerank.__file__).with_name("_native.pyi")


def stub_tree() -> ast.Module:
    return ast.parse(STUB.read_text())


def public(names):
    return {n for n in names if not n.startswith("_")}


def stub_top_level() -> dict:
    out = {}
    for node in stub_tree().body:
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)):
            out[node.name] = node
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            out[node.target.id] = node
        elif isinstance(node, ast.Assign):
            for t in node.targets:
                if isinstance(t, ast.Name):
                    out[t.id] = node
    return out


def test_package_files_ship() -> None:
    assert STUB.is_file()
    assert STUB.with_name("py.typed").is_file()


#: Exported names written in pure Python (typed inline, not in the native stub).
PURE_PYTHON = {"map", "Grid", "MapResult", "workspace", "WorkspaceResult", "CELL_STATUS_NAMES"}


def test_every_exported_name_is_in_the_stub() -> None:
    declared = stub_top_level()
    missing = [n for n in cablerank.__all__ if n not in declared and n not in PURE_PYTHON]
    assert not missing, f"exported by cablerank but not in {STUB.name}: {missing}"


def test_stub_and_native_module_agree() -> None:
    declared = public(stub_top_level())
    runtime = public(dir(native))
    assert declared == runtime, (sorted(declared - runtime), sorted(runtime - declared))
    # Everything public in the native module but the CLI entry point is re-exported.
    assert set(cablerank.__all__) - {"__version__"} - PURE_PYTHON == runtime - {"main"}


def test_class_members_agree() -> None:
    for name, node in stub_top_level().items():
        if not isinstance(node, ast.ClassDef) or issubclass(getattr(native, name), BaseException):
            continue
        cls = getattr(native, name)
        declared = public(n.name for n in node.body if isinstance(n, ast.FunctionDef))
        runtime = public(n for n, _ in inspect.getmembers(cls) if n in vars(cls))
        assert declared == runtime, (name, sorted(declared - runtime), sorted(runtime - declared))


def test_every_public_stub_item_has_a_docstring() -> None:
    for node in ast.walk(stub_tree()):
        if isinstance(node, (ast.ClassDef, ast.FunctionDef)) and not node.name.startswith("_"):
            assert ast.get_docstring(node), f"{node.name} has no docstring in {STUB.name}"


def test_runtime_docstrings() -> None:
    for name in cablerank.__all__:
        obj = getattr(cablerank, name)
        if callable(obj):
            assert obj.__doc__, name
