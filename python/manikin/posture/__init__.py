"""The two-sided sagittal worker of Dendamrongvit (2002): statics of a posture, and posture prediction.

- :func:`statics`, :class:`WorkerBody`, :class:`WorkerStatics`: the worker's (:mod:`manikin.worker`, ``worker/worker.hpp``),
  re-exported here.
- :func:`max_acceptable_load`: the largest acceptable load of a task, the posture re-predicted and assessed
  at each load (it moved here from :mod:`manikin.ergonomics`, which the posture room stands on).
- :func:`predict`: the posture a worker takes for a :class:`Task` (hand positions and loads), minimising
  the :mod:`~manikin.posture.criteria` under the :class:`Constraints`, with NLopt (``posture/
  predict_posture.hpp``).
- :mod:`~manikin.posture.thesis`: the thesis's angle convention and its 24 published cases.
- :mod:`~manikin.posture.volume`: the worker's body volume and eyes (:class:`BodyShape`, ANSUR II).
- :mod:`~manikin.posture.ranges`: measured ranges of joint motion (:class:`MeasuredRanges`, the CDC study's
  and the standing ankle's).

Frame: x forward (the direction the worker faces), y up, m; angles absolute, counter-clockwise from +x, of
the vector from each segment's anatomically proximal to its distal joint, rad (degrees where a name says
so). Joint loads act on the anatomically distal segment, counter-clockwise positive.
"""

from ..worker import (  # the worker's, re-exported
    JOINTS,
    SEGMENTS,
    WorkerBody,
    WorkerStatics,
    statics,
    thesis_body,
)
from . import acceptable_load, criteria, ranges, thesis, volume
from .acceptable_load import AcceptableLoad, max_acceptable_load
from .criteria import (
    Balance,
    Criteria,
    PercentStrength,
    PostureState,
    PythonTerm,
    SquaredMoments,
    Term,
    TotalTorque,
    thesis_criteria,
)
from .predict import (
    JOINT_ANGLES,
    Constraints,
    ExtraVariable,
    PostureEvaluation,
    PostureResult,
    PythonConstraint,
    Run,
    Solver,
    Task,
    evaluate,
    predict,
    results_dataframe,
    results_table,
)
from .ranges import JointCoupling, MeasuredRanges, joint_range_table
from .volume import BodyShape

__all__ = [
    "AcceptableLoad",
    "acceptable_load",
    "max_acceptable_load",
    "JOINTS",
    "JointCoupling",
    "MeasuredRanges",
    "JOINT_ANGLES",
    "SEGMENTS",
    "Balance",
    "BodyShape",
    "Constraints",
    "Criteria",
    "ExtraVariable",
    "PercentStrength",
    "PostureEvaluation",
    "PostureResult",
    "PostureState",
    "PythonConstraint",
    "PythonTerm",
    "Run",
    "Solver",
    "SquaredMoments",
    "Task",
    "Term",
    "TotalTorque",
    "WorkerBody",
    "WorkerStatics",
    "criteria",
    "evaluate",
    "joint_range_table",
    "predict",
    "ranges",
    "results_dataframe",
    "results_table",
    "statics",
    "thesis",
    "thesis_body",
    "thesis_criteria",
    "volume",
]
