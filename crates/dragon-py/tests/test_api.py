"""The public names of interface.md, their docstrings, and the type stub."""

import ast
import inspect
import pathlib

import bench_dragon as bd

PACKAGE = pathlib.Path(bd.__file__).parent
CONTRACT = ["coil_table", "turn_table", "collide", "min_pitch", "turn", "max_speed"]


def test_the_contract_names_exist_and_take_config():
    for name in CONTRACT:
        function = getattr(bd, name)
        assert "config" in inspect.signature(function).parameters, name
        assert inspect.signature(function).parameters["config"].default is None


def test_every_public_function_has_a_docstring():
    for name in bd.__all__:
        if name.startswith("__"):
            continue
        doc = getattr(bd, name).__doc__
        assert doc and len(doc) > 40, name


def test_the_stub_declares_every_function_and_ships_with_py_typed():
    assert (PACKAGE / "py.typed").exists()
    stub = ast.parse((PACKAGE / "_native.pyi").read_text(encoding="utf-8"))
    declared = {node.name for node in stub.body if isinstance(node, ast.FunctionDef)}
    public = {name for name in bd.__all__ if not name.startswith("__")}
    assert public <= declared, public - declared
    native = {name for name in dir(bd._native) if not name.startswith("__")}
    assert declared == native, declared ^ native


def test_the_stub_matches_the_module():
    """mypy's stubtest: every name and signature of the stub against the compiled module."""
    import subprocess
    import sys

    import pytest

    pytest.importorskip("mypy.stubtest")
    done = subprocess.run(
        [sys.executable, "-m", "mypy.stubtest", "bench_dragon._native"],
        capture_output=True, text=True, timeout=300,
    )
    assert done.returncode == 0, done.stdout + done.stderr
