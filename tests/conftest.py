import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent

# The suite runs whole from a clone: everything it reads is in the repository and everything it needs is in the
# test extras or installed by scripts/install-system-deps.sh. A skipped test is therefore a failure, unless a
# skip was asked for with MANIKIN_ALLOW_SKIPS=1.
SKIPS_ALLOWED = os.environ.get("MANIKIN_ALLOW_SKIPS") == "1"

# Two tiers. `pytest` runs the fast tier: the installed package only, no native build, no wheel, no sanitizer
# build. `pytest --slow` adds the slow tier (tests marked `slow`: the C++ suite in Release, under the
# sanitizers and with the compiled NLopt, the external CMake consumer, the sanitized extension, the wheels, the
# fuzzer, the thesis's full literal reproduction and the longest thread families); CI (.ci/run) runs both.
# Slow tests are deselected, not skipped, in the fast tier, so that a skip still means something is missing.


def pytest_addoption(parser):
    parser.addoption(
        "--slow",
        action="store_true",
        default=False,
        help="also run the slow tier (native builds, sanitizers, wheels, fuzzing, the long families), as CI does",
    )


def pytest_configure(config):
    config.addinivalue_line("markers", "slow: the slow tier, run with --slow (native builds, wheels, long runs)")


def pytest_collection_modifyitems(config, items):
    if config.getoption("--slow"):
        return
    slow = [item for item in items if item.get_closest_marker("slow") is not None]
    if slow:
        config.hook.pytest_deselected(items=slow)
        items[:] = [item for item in items if item.get_closest_marker("slow") is None]
        config._manikin_slow_deselected = len(slow)


def pytest_terminal_summary(terminalreporter, exitstatus, config):
    n = getattr(config, "_manikin_slow_deselected", 0)
    if n:
        terminalreporter.write_line(f"fast tier: {n} slow tests deselected; `pytest --slow` runs them too (as CI does)")


@pytest.fixture(scope="session")
def root() -> pathlib.Path:
    return ROOT


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    report = outcome.get_result()
    if report.skipped and not SKIPS_ALLOWED and not hasattr(report, "wasxfail"):
        reason = report.longrepr[2] if isinstance(report.longrepr, tuple) else str(report.longrepr)
        report.outcome = "failed"
        report.longrepr = (
            f"skipped ({reason}), and this suite allows no skips: install what it needs "
            "(scripts/install-system-deps.sh, pip install '.[test]') or set MANIKIN_ALLOW_SKIPS=1"
        )


@pytest.fixture(autouse=True)
def _close_figures():
    """Each test's matplotlib figures are closed after it (pyplot keeps them open until then)."""
    yield
    import sys

    if "matplotlib.pyplot" in sys.modules:
        sys.modules["matplotlib.pyplot"].close("all")
