"""The thesis's program as printed (examples/python/thesis_reproduction.py), all 24 Appendix D cases:
the published postures' literal objective is recomputed, ours is no worse wherever the published posture
is feasible, and where the published posture is the literal program's best we find it (0.5° per angle)."""

import csv
import subprocess
import sys

import pytest
from conftest import ROOT

import manikin.posture as mp

SCRIPT = ROOT / "examples" / "python" / "thesis_reproduction.py"
STARTS = 40  # the full study (docs/validation.md) uses 200

# The slow tier (`pytest --slow`): 24 cases x 2 variants x 40 starts, about 80 s.
pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def rows(tmp_path_factory):
    out = tmp_path_factory.mktemp("repro") / "repro.csv"
    result = subprocess.run(
        [sys.executable, str(SCRIPT), "--starts", str(STARTS), "--csv", str(out)],
        capture_output=True,
        text=True,
        timeout=1200,
    )
    assert result.returncode == 0, result.stderr
    with open(out) as fh:
        return list(csv.DictReader(fh))


def test_every_case_and_variant_is_written(rows):
    assert sorted({(int(r["case"]), r["variant"]) for r in rows}) == [
        (c, v) for c in range(1, 25) for v in ("corrected", "literal")
    ]
    assert {
        "published_objective",
        "published_violation",
        "best_objective",
        "best_violation",
        "neck_deg",
    } <= set(rows[0])


def test_published_case_2_objective_is_recomputed(rows):
    r = next(r for r in rows if r["case"] == "2" and r["variant"] == "literal")
    assert float(r["published_objective"]) == pytest.approx(8907.91, abs=0.01)


def test_literal_best_is_no_worse_than_published_where_that_is_feasible(rows):
    literal = [r for r in rows if r["variant"] == "literal"]
    feasible = [r for r in literal if float(r["published_violation"]) <= 1e-2]
    infeasible = {int(r["case"]) for r in literal if float(r["published_violation"]) > 1e-2}
    assert infeasible == {5, 13}  # they tip backwards (docs/validation.md)
    for r in feasible:
        assert float(r["best_violation"]) <= 1e-6, r["case"]
        assert float(r["best_objective"]) <= float(r["published_objective"]) * (1 + 1e-4), r["case"]


def test_where_the_published_posture_is_the_best_we_find_it(rows):
    published = {int(r.case): r for r in mp.thesis.appendix_d().itertuples()}
    matched = 0
    for r in rows:
        if r["variant"] != "literal" or float(r["published_violation"]) > 1e-2:
            continue
        if float(r["best_objective"]) >= float(r["published_objective"]) * (1 - 1e-4):
            matched += 1
            p = published[int(r["case"])]
            for col in mp.thesis.APPENDIX_D_COLUMNS:
                assert abs(float(r[col]) - getattr(p, col)) <= 0.5, (r["case"], col)
    assert matched >= 1


def test_corrected_model_moves_far_from_the_published_optima(rows):
    corrected = [r for r in rows if r["variant"] == "corrected"]
    assert all(float(r["best_violation"]) <= 1e-6 for r in corrected)
    assert all(float(r["best_objective"]) < float(r["published_objective"]) for r in corrected)
