"""Builds and runs the C++ side: the GoogleTest suite in Release and under ASan+UBSan, and an external
CMake project that links an installed copy of the library with find_package(manikin).

The builds live in build/release, build/asan and build/pytest-* (reused between runs; a fresh clone
builds from scratch). Set MANIKIN_SKIP_CPP_TESTS=1 to skip them (for quick Python-only iterations).
"""

import os
import shutil
import subprocess

import pytest

pytestmark = [
    pytest.mark.skipif(os.environ.get("MANIKIN_SKIP_CPP_TESTS") == "1", reason="MANIKIN_SKIP_CPP_TESTS=1"),
    pytest.mark.skipif(shutil.which("cmake") is None, reason="cmake is not installed"),
]

JOBS = str(os.cpu_count() or 2)


def run(cmd, cwd, env=None):
    result = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)
    if result.returncode != 0:
        pytest.fail(
            f"{' '.join(map(str, cmd))} failed ({result.returncode}):\n{result.stdout[-6000:]}\n{result.stderr[-6000:]}"
        )
    return result.stdout


@pytest.mark.parametrize("preset", ["release", "asan"])
def test_cpp_suite(root, preset):
    run(["cmake", "--preset", preset], root)
    run(["cmake", "--build", "--preset", preset, "-j", JOBS], root)
    env = dict(os.environ, ASAN_OPTIONS="detect_leaks=1:abort_on_error=0", UBSAN_OPTIONS="print_stacktrace=1")
    out = run(["ctest", "--preset", preset, "-j", JOBS], root, env)
    assert "100% tests passed" in out, out[-2000:]
    print(out.strip().splitlines()[-3])


def test_external_consumer_links_an_installed_copy(root, tmp_path):
    build, prefix = root / "build" / "release", tmp_path / "prefix"
    run(["cmake", "--preset", "release"], root)
    run(["cmake", "--build", "--preset", "release", "-j", JOBS], root)
    run(["cmake", "--install", str(build), "--prefix", str(prefix)], root)
    assert (prefix / "lib" / "cmake" / "manikin" / "manikinConfig.cmake").is_file() or any(
        prefix.glob("lib*/cmake/manikin/manikinConfig.cmake")
    )
    consumer = tmp_path / "consumer"
    run(
        [
            "cmake",
            "-S",
            str(root / "examples" / "cpp"),
            "-B",
            str(consumer),
            "-G",
            "Ninja",
            f"-DCMAKE_PREFIX_PATH={prefix}",
            "-DCMAKE_BUILD_TYPE=Release",
        ],
        root,
    )
    run(["cmake", "--build", str(consumer)], root)
    out = run([str(consumer / "scaled_arm")], root)
    assert "consistent" in out and "INCONSISTENT" not in out
    assert "upper_arm" in out
