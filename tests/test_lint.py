"""ruff keeps the Python code clean; the suite runs it so that CI does too."""

import shutil
import subprocess

import pytest
from conftest import ROOT


@pytest.mark.skipif(shutil.which("ruff") is None, reason="ruff is not installed (it is in the test extras)")
def test_ruff_check():
    result = subprocess.run(
        ["ruff", "check", "python", "tests", "examples", "scripts", "benchmarks"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert result.returncode == 0, result.stdout + result.stderr
