"""The type stubs ship with the package and describe exactly the extension's public API."""

from __future__ import annotations

import ast
from pathlib import Path

import gyrobeam
from gyrobeam import _gyrobeam

PACKAGE = Path(gyrobeam.__file__).parent


def test_stubs_and_marker_are_installed():
    assert (PACKAGE / "py.typed").exists()
    assert (PACKAGE / "_gyrobeam.pyi").exists()


def test_stubs_match_the_extension():
    tree = ast.parse((PACKAGE / "_gyrobeam.pyi").read_text())
    declared = set()
    # Private stub classes (`_CampbellArrays`, ...) hold the members several results
    # share; they are not runtime classes, their members count for each subclass.
    classes = {n.name: n for n in tree.body if isinstance(n, ast.ClassDef)}

    def members(node: ast.ClassDef) -> list:
        own = [n for n in node.body if isinstance(n, ast.FunctionDef)]
        for base in node.bases:
            assert isinstance(base, ast.Name) and base.id.startswith("_"), node.name
            own += members(classes[base.id])
        return own

    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            # Every public member is documented, with its units where it has any.
            for n in node.body:
                if isinstance(n, ast.FunctionDef) and not n.name.startswith("_"):
                    assert ast.get_docstring(n), (node.name, n.name)
            if node.name.startswith("_"):
                assert not hasattr(_gyrobeam, node.name), node.name
                continue
            declared.add(node.name)
            cls = getattr(_gyrobeam, node.name)
            names = {n.name for n in members(node)}
            public = {n for n in dir(cls) if not n.startswith("_")}
            assert public == names - {"__init__", "__len__"}, node.name
            for n in names:
                assert hasattr(cls, n), (node.name, n)
        elif isinstance(node, ast.FunctionDef):
            declared.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            declared.add(node.target.id)
    runtime = {n for n in dir(_gyrobeam) if not n.startswith("_")}
    assert runtime <= declared
    assert set(gyrobeam.__all__) >= runtime
