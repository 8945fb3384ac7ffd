"""ruff keeps the Python code clean and clang-format the C++ formatted; the suite runs both so that CI does too
(.pre-commit-config.yaml runs them on commit)."""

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


def _cpp_files():
    listed = subprocess.run(["git", "ls-files", "*.hpp", "*.cpp"], cwd=ROOT, capture_output=True, text=True)
    if listed.returncode == 0 and listed.stdout.strip():
        return sorted(listed.stdout.split())
    # not a git checkout (an unpacked source archive): every C++ file of the project's folders
    return sorted(str(p.relative_to(ROOT)) for d in ("cpp", "python", "examples") for p in (ROOT / d).rglob("*.[ch]pp"))


@pytest.mark.skipif(shutil.which("clang-format") is None, reason="clang-format is not installed (it is in the test extras)")
def test_cpp_is_clang_formatted():
    """Every C++ file is as .clang-format formats it: `clang-format -i $(git ls-files '*.hpp' '*.cpp')` fixes it."""
    version = subprocess.run(["clang-format", "--version"], capture_output=True, text=True).stdout
    assert "version 19.1.7" in version, f"the check's reference is clang-format 19.1.7 (the test extras), not {version}"
    files = _cpp_files()
    assert len(files) > 50, files
    result = subprocess.run(["clang-format", "--dry-run", "-Werror", *files], cwd=ROOT, capture_output=True, text=True)
    assert result.returncode == 0, result.stderr[-4000:]
