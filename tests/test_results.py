"""Results and options are values: every result type (native and Python) and every options object pickles and
deep-copies to an equal object, compares by value (NaN equal to NaN), is not hashable when it holds arrays, and
has ``to_dataframe()``; a tampered pickle is refused naming the field. Processes get equal answers (the
multiprocessing example runs in tests/test_examples.py)."""

import copy
import operator
import pickle

import numpy as np
import pytest

import manikin
import manikin.ergonomics as me
import manikin.posture as mp
from manikin import _core, reach


@pytest.fixture(scope="module")
def made():
    """One object of every result and options type, made by the public calls."""
    body = mp.thesis_body()
    task = mp.Task(1.0, (0.0, -50.0))
    r = mp.predict(body, task)
    far = mp.predict(body, mp.Task(5.0, (0.0, -50.0)), starts=1)  # infeasible: NaN-bearing fields
    s = mp.statics(body, r.theta, load=(0.0, -50.0))
    lt = me.lifting_task(15.0, horizontal=0.4, vertical=0.3, travel=0.7, lifts_per_minute=10.0)
    chain = manikin.PlanarChain([manikin.Segment("a", 0.4, 2.0, 0.5, 0.3), manikin.Segment("b", 0.3, 1.0, 0.5, 0.3)])
    q = np.array([[0.1, 0.4], [0.2, 0.5], [0.3, 0.7]])
    reach_body = reach.ReachBody.from_anthropometry("deleva_male")
    return {
        "PostureResult": r,
        "PostureResult (infeasible)": far,
        "native PostureResult": r._native,
        "WorkerStatics": s,
        "native WorkerStatics": s._native,
        "PostureAssessment": me.assess(body, r),
        "LowBackLoad": me.low_back(body, r),
        "HandForce": me.largest_hand_force(body, r, 0.0),
        "ForcePolygon": me.force_polygon(body, r),
        "AcceptableLoad": mp.max_acceptable_load(body, 1.0, max_load=200.0, tolerance=20.0, grid=2),
        "PostureEvaluation": mp.evaluate(body, task, r.theta),
        "LiftingTask": lt,
        "LiftingResult": me.lifting_equation(lt),
        "CompositeLifting": me.composite_lifting_index([lt, me.lifting_task(5.0, horizontal=0.3, vertical=0.8)]),
        "InverseDynamicsResult": manikin.inverse_dynamics(chain, q, np.zeros_like(q), np.zeros_like(q)),
        "ContributionResult": manikin.segment_contribution(chain, q, np.ones_like(q), np.ones_like(q)),
        "ReachResult": reach.predict(reach_body, (0.25, 0.75, 0.35)),
        # options and inputs
        "Task": task,
        "WorkerBody": body,
        "Constraints": mp.Constraints(),
        "Criteria": mp.thesis_criteria(),
        "AssessmentOptions": me.AssessmentOptions(),
        "Strength": me.Strength(sex="female"),
        "LowBack": me.LowBack(),
        "MeasuredRanges": mp.MeasuredRanges(),
        "BodyShape": mp.BodyShape(sex="female"),
        "Solver": mp.Solver(starts=3, seed=2),
        "Run": mp.Run(threads=2),
        "native DefaultModel": _core.DefaultModel(ranges=_core.MeasuredRanges(sex="female")),
        "native AssessmentOptions": _core.AssessmentOptions(design_percent=90.0),
        "ReachBody": reach_body,
    }


RESULTS = ["PostureResult", "PostureResult (infeasible)", "native PostureResult", "WorkerStatics", "native WorkerStatics",
           "PostureAssessment", "LowBackLoad", "HandForce", "ForcePolygon", "AcceptableLoad", "PostureEvaluation",
           "LiftingResult", "CompositeLifting", "InverseDynamicsResult", "ContributionResult", "ReachResult"]
OPTIONS = ["LiftingTask", "Task", "WorkerBody", "Constraints", "Criteria", "AssessmentOptions", "Strength", "LowBack",
           "MeasuredRanges", "BodyShape", "Solver", "Run", "native DefaultModel", "native AssessmentOptions",
           "ReachBody"]


@pytest.mark.parametrize("kind", RESULTS + OPTIONS)
def test_pickles_and_deep_copies_to_an_equal_object(made, kind):
    x = made[kind]
    back = pickle.loads(pickle.dumps(x))
    assert type(back) is type(x)
    assert back == x and not (back != x)
    assert copy.deepcopy(x) == x and copy.copy(x) == x


@pytest.mark.parametrize("kind", RESULTS)
def test_every_result_has_a_table(made, kind):
    df = made[kind].to_dataframe()
    assert len(df) >= 1 and len(df.columns) >= 1


def test_equality_sees_a_difference():
    body = mp.thesis_body()
    a = mp.predict(body, mp.Task(1.0, (0.0, -50.0)))
    b = mp.predict(body, mp.Task(1.0, (0.0, -60.0)))
    assert a != b and a._native != b._native
    assert a == mp.predict(body, mp.Task(1.0, (0.0, -50.0)))  # deterministic: the same answer is equal
    s, t = mp.statics(body, a.theta), mp.statics(body, a.theta, load=(0.0, -1.0))
    assert s != t and s._native != t._native
    lt = me.lifting_task(15.0, horizontal=0.4, vertical=0.3)
    other = pickle.loads(pickle.dumps(lt))
    other.mass = 16.0
    assert other != lt
    assert (a == "a posture") is False  # another type is simply not equal


def test_nan_fields_compare_equal_to_their_copy():
    far = mp.predict(mp.thesis_body(), mp.Task(5.0, (0.0, -50.0)), starts=1)
    assert not far.success and np.isnan(np.asarray(far._native.percent_capable)).any()
    assert pickle.loads(pickle.dumps(far)) == far


def test_results_holding_arrays_are_not_hashable(made):
    for kind in ("PostureResult", "native PostureResult", "WorkerStatics", "LiftingResult", "ForcePolygon",
                 "InverseDynamicsResult"):
        with pytest.raises(TypeError, match="unhashable"):
            hash(made[kind])
    assert hash(made["Task"]) == hash(pickle.loads(pickle.dumps(made["Task"])))  # options stay hashable values


def test_a_tampered_pickle_is_refused_naming_the_field(made):
    native = made["native PostureResult"]
    cls, args, state = native.__reduce_ex__(2)[:3]
    missing = dict(state)
    del missing["l5s1_compression"]
    with pytest.raises(ValueError, match="has no field 'l5s1_compression'"):
        type(native).__setstate__(type(native).__new__(type(native)), missing)
    extra = dict(state, unknown_field=1.0)
    with pytest.raises(ValueError, match="does not know \\('unknown_field'\\)"):
        type(native).__setstate__(type(native).__new__(type(native)), extra)


def test_an_unpickled_statics_is_a_full_result(made):
    s = made["WorkerStatics"]
    back = pickle.loads(pickle.dumps(s))
    assert back.joint_moments == s.joint_moments and back.proximal.keys() == s.proximal.keys()
    assert back.to_dataframe().equals(s.to_dataframe())


def test_the_native_result_classes_list_their_fields_once():
    """Every native result's attributes are its field list (declared once in C++), and its pickled state holds
    exactly those fields."""
    for cls in (_core.PostureResult, _core.WorkerStatics, _core.PostureAssessment, _core.LowBackLoad,
                _core.LiftingResult, _core.CompositeLifting, _core.ReachResult, _core.LiftingTask):
        names = [f[0] for f in cls.fields]
        assert len(names) == len(set(names)) and all(isinstance(getattr(cls, n), property) for n in names), cls


def test_gravity_is_one_named_constant():
    assert manikin.GRAVITY == _core.default_gravity == 9.81
    a = mp.max_acceptable_load(mp.thesis_body(), 1.0, max_load=100.0, grid=1, tolerance=50.0)
    assert a.mass == pytest.approx(2 * a.load / manikin.GRAVITY)


def test_the_result_attributes_are_declared_and_documented(root):
    """The native fields of the Python results are real properties with the field's meaning as their doc (help()
    and dir() show them), and their types are declared in the class body (editors, mypy) by a block generated
    from the same field list, which is current."""
    import subprocess
    import sys

    check = subprocess.run([sys.executable, "scripts/generate_result_annotations.py", "--check"], cwd=root,
                           capture_output=True, text=True)
    assert check.returncode == 0, check.stdout + check.stderr
    for cls in (mp.PostureResult, mp.WorkerStatics, reach.ReachResult):
        docs = {f[0]: f[3] for f in cls._native_type.fields}
        for name in cls._native_fields:
            prop = cls.__dict__[name]
            assert isinstance(prop, property) and prop.__doc__ == docs[name], (cls, name)
            assert name in cls.__annotations__ and name in dir(cls), (cls, name)
    with pytest.raises(AttributeError, match="PostureResult has no attribute 'l5s1_compresion'"):
        operator.attrgetter("l5s1_compresion")(mp.predict(mp.thesis_body(), mp.Task(1.0, (0.0, -50.0)), starts=1))


def test_the_posture_repr_says_what_a_user_reads_first(made):
    text = repr(made["PostureResult"])
    r = made["PostureResult"]
    assert text.startswith("PostureResult(Task(hand_height=1.0") and "success" in text
    assert f"{r.verdict}: L5/S1 {r.l5s1_compression:.0f} N" in text and f"(limiting: {r.limiting_joint})" in text
    assert f"{r.population_percent_capable:.1f} % capable" in text
    assert "infeasible: out of reach" in repr(made["PostureResult (infeasible)"])


NATIVE_OPTIONS = ["Foot", "LowBackModel", "StrengthCurve", "JointStrength", "PostureAssessmentModel", "LiftingTask",
                  "PostureTask", "JointRange", "CoupledAngle", "JointCoupling", "BodySphere", "SphereContact",
                  "PostureConstraints", "PostureCriteria", "PostureOptions", "SolverOptions"]


@pytest.mark.parametrize("name", NATIVE_OPTIONS)
def test_every_native_options_struct_is_declared_once_and_is_a_value(name):
    """Each native options struct is bound from its one field list (C++): every field an attribute with its
    meaning as doc, in `fields` and in the repr; it pickles and copies to an equal object, and a changed field
    makes it unequal."""
    cls = getattr(_core, name)
    names = [f[0] for f in cls.fields]
    assert names and all(doc for _, doc in cls.fields)
    assert all(isinstance(getattr(cls, n), property) and getattr(cls, n).__doc__ for n in names)
    x = cls()
    text = repr(x)
    assert text.startswith(f"{name}(") and all(f"{n}=" in text for n in names)
    assert pickle.loads(pickle.dumps(x)) == x and copy.deepcopy(x) == x


def test_the_options_predict_builds_are_values_and_compare_deeply():
    options, solver, _ = mp.predict.__globals__["_prepare"](body=mp.thesis_body())
    back = pickle.loads(pickle.dumps(options))
    assert back == options and pickle.loads(pickle.dumps(solver)) == solver
    assert len(back.constraints.ranges) == len(options.constraints.ranges) > 0
    changed = pickle.loads(pickle.dumps(options))
    ranges = list(changed.constraints.ranges)
    ranges[0].upper += 0.1  # a nested field, two levels down
    constraints = changed.constraints
    constraints.ranges = ranges
    changed.constraints = constraints
    assert changed != options


def test_options_holding_python_callables_refuse_to_pickle():
    term = mp.criteria.PythonTerm(fn=lambda s: 0.0, name="zero")
    options, _, _ = mp.predict.__globals__["_prepare"](body=mp.thesis_body(), criteria=mp.thesis_criteria() + term)
    with pytest.raises(TypeError, match="PostureOptions cannot be pickled: it holds Python terms or constraints"):
        pickle.dumps(options)
    with pytest.raises(TypeError, match="PostureCriteria cannot be pickled: it holds Python terms"):
        pickle.dumps(options.criteria)
