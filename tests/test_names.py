"""One name per quantity, listed once: every public name a user reads — the native results' fields, the Python
results' attributes and the keywords of the main calls — is in docs/names.md (the list), and the renamed
spellings are gone from the public surface."""

import inspect
import re

from conftest import ROOT

import manikin
import manikin.ergonomics as me
import manikin.posture as mp
import manikin.reach as mr
import manikin.worker as mw
from manikin import _core


def _listed() -> set:
    text = (ROOT / "docs" / "names.md").read_text()
    return set(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", " ".join(re.findall(r"`([^`]*)`", text))))


def _public_names() -> dict:
    names = {}
    for cls in (_core.PostureResult, _core.WorkerStatics, _core.PostureAssessment, _core.LowBackLoad,
                _core.LiftingResult, _core.CompositeLifting, _core.ReachResult):
        names[f"_core.{cls.__name__}.fields"] = [f[0] for f in cls.fields]
    for cls in (mp.PostureResult, mw.WorkerStatics, mr.ReachResult):
        names[cls.__qualname__] = [n for n in dir(cls) if not n.startswith("_")]
    for f in (mp.predict, mp.Solver, mp.Run, mp.statics, mp.evaluate, mr.predict, me.assess, me.lifting_task,
              mp.max_acceptable_load,
              me.force_polygon, me.largest_hand_force, mp.Task, mw.WorkerBody.from_anthropometry):
        names[f.__qualname__] = [n for n in inspect.signature(f).parameters
                                 if n not in ("self", "predict_options", "solver_and_run")]
    return names


def test_every_public_name_is_in_the_list():
    listed = _listed()
    missing = {where: [n for n in ns if n not in listed] for where, ns in _public_names().items()}
    missing = {k: v for k, v in missing.items() if v}
    assert not missing, f"not in docs/names.md: {missing}"


def test_the_check_sees_a_name_that_is_not_listed():
    listed = _listed()
    assert "l5s1_compression" in listed and "heel_moment_r" in listed
    assert "heel_ball" not in listed and "moments_dx" not in listed  # the old spellings are not the list's


def test_the_old_spellings_are_gone():
    """heel_ball (PostureResult) is heel_moment_r, ball_moment_r, heel_moment_l, ball_moment_l as on WorkerStatics;
    a Python term's state says moment, heel_moment, ball_moment; the lifting equation's object is a mass (kg),
    not a load (a force in N everywhere else); 9.81 is manikin.GRAVITY."""
    fields = {f[0] for f in _core.PostureResult.fields}
    assert "heel_ball" not in fields and {"heel_moment_r", "ball_moment_r", "heel_moment_l", "ball_moment_l"} <= fields
    assert fields & {f[0] for f in _core.WorkerStatics.fields} >= {"heel_moment_r", "moment", "cop", "com"}
    assert "moments" not in mp.PostureState.__dataclass_fields__ and "moment" in mp.PostureState.__dataclass_fields__
    assert "mass" in inspect.signature(me.lifting_task).parameters and "mass" in {f[0] for f in _core.LiftingTask.fields}
    assert manikin.GRAVITY == 9.81
    sources = [p for p in (ROOT / "python" / "manikin").rglob("*.py") if p.name != "constants.py"]
    literal = [str(p.relative_to(ROOT)) for p in sources if re.search(r"(?<![\d.])9\.81(?!\d)", p.read_text())]
    assert not literal, f"9.81 written out (use manikin.GRAVITY): {literal}"


def test_keyword_defaults_are_the_native_structs():
    """The solver and reach keywords' defaults are read from the native options (declared once, in C++), not
    written again in Python: a planted change of the native default would show here."""
    solver, reach = _core.SolverOptions(), _core.ReachOptions()
    posture_kw = inspect.signature(mp.Solver).parameters
    for name in ("max_evaluations", "max_time", "project_starts", "tie_arms", "defer_ranges", "closure_steps"):
        assert posture_kw[name].default == getattr(solver, name), name
    prepare_kw = inspect.signature(mp.predict.__globals__["_prepare"]).parameters
    for name in ("max_evaluations", "max_time", "project_starts", "tie_arms", "defer_ranges", "closure_steps"):
        assert prepare_kw[name].default == getattr(solver, name), name
    reach_kw = inspect.signature(mr.predict).parameters
    for name in ("steps", "tolerance", "reach_tolerance", "max_iterations", "nullspace_gain", "max_step",
                 "trunk_relations"):
        assert reach_kw[name].default == getattr(reach, name), name
    source = (ROOT / "python" / "manikin" / "reach.py").read_text()
    assert "_options(steps, 1e-4" not in source  # the envelope's positional copy of the defaults is gone
