"""The wheel is self-contained: built as a user or a release builds it, repaired with auditwheel, installed into
a fresh virtual environment and run there with the system's NLopt hidden (a private mount namespace in which
every libnlopt file of the system reads as empty).

Two builds: with the installed (Debian) NLopt, which auditwheel grafts into the wheel; and with the installed
NLopt and Eigen hidden from CMake, so that the build compiles the NLopt shipped in third_party/ (no network) and
takes Eigen from the cmeel-eigen build requirement, as the manylinux and macOS release builds do. The builds
live in build/pytest-wheel-* (reused between runs). They are in the slow tier (`pytest --slow`) with the other
native builds.
"""

import glob
import json
import os
import subprocess
import sys
import zipfile

import pytest

native_build = pytest.mark.slow

VARIANTS = {
    "installed-nlopt": {},
    # CMAKE_IGNORE_PREFIX_PATH hides /usr (Debian's Eigen and NLopt configs) from every find_* command.
    "compiled-nlopt": {"CMAKE_DISABLE_FIND_PACKAGE_NLopt": "ON", "CMAKE_IGNORE_PREFIX_PATH": "/usr"},
}

# What a manylinux wheel may need from the system (the policy's libraries on this machine's architecture).
SYSTEM_LIBRARIES = {
    "libc.so.6",
    "libm.so.6",
    "libstdc++.so.6",
    "libgcc_s.so.1",
    "libpthread.so.0",
    "libdl.so.2",
    "librt.so.1",
    "ld-linux-x86-64.so.2",
    "ld-linux-aarch64.so.1",
}

SOLVE = """
import json, sys
import manikin, manikin.posture as mp
r = mp.predict(mp.thesis_body(), mp.Task(1.0, (0.0, -50.0)), starts=5, seed=1)
print(json.dumps({"file": manikin.__file__, "success": r.success, "objective": r.objective}))
"""


def run(cmd, cwd=None, env=None, check=True):
    result = subprocess.run([str(c) for c in cmd], cwd=cwd, env=env, capture_output=True, text=True)
    if check and result.returncode != 0:
        pytest.fail(
            f"{' '.join(map(str, cmd))} failed ({result.returncode}):\n{result.stdout[-6000:]}\n{result.stderr[-6000:]}"
        )
    return result


def system_nlopt_files():
    """The system's NLopt libraries (the files the links point to, and the links)."""
    found = set()
    for pattern in ("/usr/lib/*/libnlopt*.so*", "/usr/lib/libnlopt*.so*", "/usr/local/lib*/libnlopt*.so*"):
        for f in glob.glob(pattern):
            found.add(os.path.realpath(f))
    return sorted(found)


def hidden_nlopt(cmd):
    """cmd, run in a private mount namespace where every system NLopt library is /dev/null."""
    files = system_nlopt_files()
    assert files, "no system NLopt to hide: scripts/install-system-deps.sh installs libnlopt-cxx-dev"
    mounts = " && ".join(f"mount --bind /dev/null '{f}'" for f in files)
    script = f"{mounts} && exec \"$@\""
    unshare = ["unshare", "--mount"] if os.geteuid() == 0 else ["unshare", "--map-root-user", "--mount"]
    return [*unshare, "sh", "-c", script, "sh", *map(str, cmd)]


def needed(path):
    out = run(["readelf", "-d", path]).stdout
    return {line.split("[", 1)[1].split("]", 1)[0] for line in out.splitlines() if "(NEEDED)" in line}


def runpath(path):
    out = run(["readelf", "-d", path]).stdout
    return [line.split("[", 1)[1].split("]", 1)[0] for line in out.splitlines() if "RUNPATH" in line or "RPATH" in line]


@pytest.fixture(scope="module")
def reference_solve():
    """The same solve with the manikin under test (built against the system's NLopt)."""
    return json.loads(run([sys.executable, "-c", SOLVE]).stdout)


@native_build
@pytest.mark.parametrize("variant", VARIANTS)
def test_repaired_wheel_runs_without_the_system_nlopt(root, tmp_path, variant, reference_solve):
    dist, repaired = tmp_path / "dist", tmp_path / "repaired"
    defines = [f"-Ccmake.define.{k}={v}" for k, v in VARIANTS[variant].items()]
    build_dir = root / "build" / f"pytest-wheel-{variant}"
    run([sys.executable, "-m", "pip", "wheel", root, "--no-deps", "-w", dist, f"-Cbuild-dir={build_dir}", *defines])
    (wheel,) = dist.glob("manikin-*.whl")
    with zipfile.ZipFile(wheel) as z:
        names = z.namelist()
    for notice in ("LICENSE", "THIRD_PARTY_NOTICES.md", "LICENSES/NLopt-LGPL-2.1", "LICENSES/Eigen-MPL-2.0"):
        assert any(n.endswith(f".dist-info/licenses/{notice}") for n in names), (notice, names)

    unpacked = tmp_path / "unpacked"
    zipfile.ZipFile(wheel).extractall(unpacked)
    (extension,) = unpacked.glob("manikin/_core*.so")
    if variant == "compiled-nlopt":
        # the NLopt compiled from third_party/, in the package beside the extension, found through $ORIGIN
        assert (unpacked / "manikin" / "libnlopt.so.1").is_file(), names
        assert "libnlopt.so.1" in needed(extension) and runpath(extension) == ["$ORIGIN"]
        cache = (build_dir / "CMakeCache.txt").read_text()
        assert "cmeel.prefix" in next(line for line in cache.splitlines() if line.startswith("Eigen3_DIR"))
    else:
        assert "libnlopt_cxx.so.0" in needed(extension)

    # auditwheel runs patchelf (from the test extras, beside this interpreter)
    tools = dict(os.environ, PATH=os.pathsep.join([os.path.dirname(sys.executable), os.environ.get("PATH", "")]))
    run([sys.executable, "-m", "auditwheel", "repair", wheel, "-w", repaired], env=tools)
    (fixed,) = repaired.glob("manikin-*.whl")
    show = run([sys.executable, "-m", "auditwheel", "show", fixed]).stdout
    print(f"auditwheel show ({variant}):\n{show}")
    assert "manylinux_" in fixed.name and "is consistent with the following platform tag" in " ".join(show.split())
    unpacked_fixed = tmp_path / "unpacked-fixed"
    zipfile.ZipFile(fixed).extractall(unpacked_fixed)
    shipped = {os.path.basename(f) for f in glob.glob(str(unpacked_fixed / "**" / "*.so*"), recursive=True)}
    for elf in glob.glob(str(unpacked_fixed / "**" / "*.so*"), recursive=True):
        outside = needed(elf) - SYSTEM_LIBRARIES - shipped
        assert not outside, f"{elf} needs {outside} from outside the wheel and the manylinux policy"

    env_dir = tmp_path / "venv"
    run([sys.executable, "-m", "venv", env_dir])
    python = env_dir / "bin" / "python"
    clean = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    run([python, "-m", "pip", "install", "-q", f"{wheel}[plot]"], env=clean)
    unrepaired = run(hidden_nlopt([python, "-c", SOLVE]), cwd=tmp_path, env=clean, check=False)
    if variant == "installed-nlopt":
        # the control: the hiding works, and a wheel that needs the system's NLopt does not import
        assert unrepaired.returncode != 0 and "libnlopt" in unrepaired.stderr, unrepaired
    else:
        assert unrepaired.returncode == 0, unrepaired.stderr[-3000:]
    run([python, "-m", "pip", "install", "-q", "--force-reinstall", "--no-deps", fixed], env=clean)

    solve = json.loads(run(hidden_nlopt([python, "-c", SOLVE]), cwd=tmp_path, env=clean).stdout)
    assert solve["file"].startswith(str(env_dir)) and solve["success"]
    assert solve["objective"] == pytest.approx(reference_solve["objective"], rel=1e-6)
    out_dir = tmp_path / "demo"
    out_dir.mkdir()
    demo = run(
        hidden_nlopt([env_dir / "bin" / "manikin", "demo", "--heights", "1.0", "--starts", "2", "--output-dir", out_dir]),
        cwd=tmp_path,
        env=clean,
    )
    assert "postures written to" in demo.stdout and (out_dir / "manikin-demo.png").stat().st_size > 10_000


def test_ci_runs_the_readme_commands(root):
    """.ci/run calls exactly the README's second command (a fresh machine runs what a new user runs)."""
    readme = (root / "README.md").read_text()
    blocks = [b.split("```", 1)[0].strip() for b in readme.split("```sh\n")[1:3]]
    assert blocks[0].endswith("manikin demo") and blocks[1].endswith("pytest --slow"), blocks
    assert "python3 -m venv .venv && . .venv/bin/activate" in blocks[0] and blocks[1].startswith(
        "./scripts/install-system-deps.sh"
    )
    ci = [line for line in (root / ".ci" / "run").read_text().splitlines() if not line.startswith(("#", "set ", "cd "))]
    assert blocks[1] in ci, ci


def test_nothing_reads_beside_the_clone(root):
    """Tests, examples, notebooks, docs and scripts read only what the repository holds: nothing names the
    reference-data collection or the specification that sit beside a development clone."""
    outside = ("shared" + "/data", "shared" + "/spec", "shared" + "/vendor")  # split: this file is scanned too
    suffixes = {".py", ".ipynb", ".md", ".toml", ".cmake", ".txt", ".sh", ".json", ".cpp", ".hpp", ".in"}
    places = ["tests", "examples", "notebooks", "docs", "scripts", "python", "cpp", "benchmarks", "cmake"]
    files = [f for place in places for f in (root / place).rglob("*") if f.suffix in suffixes and f.is_file()]
    files += [root / name for name in ("README.md", "DEVELOPERS.md", "CMakeLists.txt", "pyproject.toml")]
    offenders = [str(f.relative_to(root)) for f in files if any(o in f.read_text(errors="replace") for o in outside)]
    assert len(files) > 100 and not offenders, offenders


def test_one_version_source(root):
    """The version is written once, in CMakeLists.txt: the compiled core and the package metadata read it."""
    import importlib.metadata
    import re

    import manikin

    cmake = re.search(r"project\(manikin VERSION ([0-9]+\.[0-9]+\.[0-9]+)", (root / "CMakeLists.txt").read_text())
    assert cmake and manikin.__version__ == cmake.group(1) == importlib.metadata.version("manikin")
    project = (root / "pyproject.toml").read_text().split("[project]", 1)[1].split("\n[", 1)[0]
    assert 'dynamic = ["version"]' in project and not re.search(r"^version\s*=", project, re.M)
    assert not re.search(r"__version__\s*=\s*['\"]", (root / "python" / "manikin" / "__init__.py").read_text())
    # the C++ header is generated from the same line; no other file spells the version out
    assert "@PROJECT_VERSION@" in (root / "cmake" / "version.hpp.in").read_text()
    assert not list((root / "cpp" / "include").rglob("version.hpp"))


def test_type_stubs_of_the_core_are_current(root, tmp_path):
    """python/manikin/_core.pyi is what pybind11-stubgen writes for the built core: a binding changed without
    regenerating it fails here. Regenerate with `pybind11-stubgen manikin._core -o python`."""
    result = run([sys.executable, "-m", "pybind11_stubgen", "manikin._core", "-o", tmp_path])
    generated = (tmp_path / "manikin" / "_core.pyi").read_text()
    shipped = (root / "python" / "manikin" / "_core.pyi").read_text()
    assert generated == shipped, (
        "python/manikin/_core.pyi is stale: run `pybind11-stubgen manikin._core -o python`\n" + result.stderr[-2000:]
    )
