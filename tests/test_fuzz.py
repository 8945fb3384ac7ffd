"""The anthropometric-table parser under libFuzzer with ASan+UBSan (issue 7): zero findings.

Runs for MANIKIN_FUZZ_SECONDS (default 30) from the shipped tables as the seed corpus. Needs clang++
(scripts/install-system-deps.sh installs it); It is in the slow tier (`pytest --slow`) with the other C++ builds.
"""

import os
import re
import shutil
import subprocess

import pytest
from conftest import ROOT

pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif(shutil.which("clang++") is None, reason="clang++ (libFuzzer) is not installed"),
]


def test_fuzz_anthropometry_csv_parser(tmp_path):
    for cmd in (
        ["cmake", "--preset", "fuzz"],
        ["cmake", "--build", "--preset", "fuzz", "-j", str(os.cpu_count() or 2)],
    ):
        result = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
        assert result.returncode == 0, result.stdout[-4000:] + result.stderr[-4000:]
    corpus = tmp_path / "corpus"
    shutil.copytree(ROOT / "python" / "manikin" / "data" / "anthropometry", corpus)
    seconds = os.environ.get("MANIKIN_FUZZ_SECONDS", "30")
    fuzzer = ROOT / "build" / "fuzz" / "cpp" / "fuzz" / "fuzz_anthropometry_csv"
    result = subprocess.run(
        [
            str(fuzzer),
            f"-max_total_time={seconds}",
            "-max_len=4096",
            "-timeout=10",
            f"-artifact_prefix={tmp_path}/",
            str(corpus),
        ],
        capture_output=True,
        text=True,
        timeout=int(seconds) + 300,
    )
    log = result.stdout + result.stderr
    assert result.returncode == 0, log[-6000:]
    runs = re.findall(r"Done (\d+) runs", log)
    assert runs, log[-2000:]
    print(f"libFuzzer: {runs[-1]} inputs, no findings")
