"""The committed type stubs (python/artis/_artis.pyi) describe the built module.

Regenerate them with python/generate_stubs.sh after changing a binding."""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import artis

STUBS = Path(__file__).resolve().parents[1] / "artis" / "_artis.pyi"


def test_committed_stubs_are_current(tmp_path):
    stubgen = Path(sys.executable).with_name("pybind11-stubgen")
    if not stubgen.exists() and shutil.which("pybind11-stubgen") is None:
        pytest.skip("pybind11-stubgen is not installed (requirements-dev.txt)")
    exe = str(stubgen) if stubgen.exists() else "pybind11-stubgen"
    env = dict(os.environ)
    # The module being tested, wherever this test imported it from.
    env["PYTHONPATH"] = os.pathsep.join(
        [str(Path(artis.__file__).resolve().parents[1]), env.get("PYTHONPATH", "")]
    )
    subprocess.run(
        [exe, "artis._artis", "-o", str(tmp_path), "--ignore-all-errors"],
        check=True,
        env=env,
        capture_output=True,
    )
    fresh = (tmp_path / "artis" / "_artis.pyi").read_text()
    assert fresh == STUBS.read_text(), (
        "python/artis/_artis.pyi is out of date: run python/generate_stubs.sh and commit it"
    )
