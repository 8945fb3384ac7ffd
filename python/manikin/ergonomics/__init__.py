"""Ergonomic assessment of a worker's posture (docs/ergonomics.md: a page per model, its sources and limits):

- the low back's load at L5/S1 against the NIOSH limits (:func:`low_back`; ``ergonomics/low_back.hpp``);
- the share of a population strong enough at each joint (:class:`Strength`, :func:`strength_capability`;
  ``strength.hpp``), Anderson et al.'s (2007) curves and the user's tables;
- the assessment every predicted posture carries, with a verdict (:class:`AssessmentOptions`, :func:`assess`;
  ``assessment.hpp``);
- the largest hand force and the force polygon of a held posture (:func:`largest_hand_force`,
  :func:`force_polygon`; Kerk 1992); the largest acceptable load of a task, which re-predicts the posture, is
  :func:`manikin.posture.max_acceptable_load` (the posture room stands on this one);
- the revised NIOSH lifting equation (:func:`lifting_task`, :func:`lifting_equation`,
  :func:`composite_lifting_index`, :func:`lifting_task_from_posture`; ``lifting_equation.hpp``).

:func:`low_back` cuts the two-sided worker's upper body at L5/S1 and balances the moment there by a single
equivalent muscle 5 cm from the disc (the convention; :class:`LowBack` sets another arm). The disc carries
that muscle's pull and the upper body's force: compression along the trunk, shear across it. Where L5/S1 is
and what lies below it come from cited sources, scaled to the body (docs/validation.md, "The low back"):

- the iliac crest above the hip joint from ANSUR II (iliocristale − trochanterion height, as a ratio to
  stature; :func:`manikin.anthropometry.length_ratios`), and L5/S1 3.66 cm below the crest (Snyder et al.
  1972, as Jung & Lim place it; seed 002);
- the torso's mass below L5/S1 and its centre as Dempster's pelvis in Winter's Table 4.1 (0.142 of the body's
  mass against the trunk's 0.497; its centre 0.105 of its length below its top), taken from L5/S1 down.

Frame: the worker's (x forward, y up, m, N); a positive moment on the upper body is an extensor moment.
"""

# One module per C++ header (low_back, strength, assessment, lifting_equation) and the hand forces; the package
# exports their public names (so ``manikin.ergonomics.low_back`` and ``.lifting_equation`` are the functions).
from .assessment import AssessmentOptions, assess, strength_capability
from .hand_force import ForcePolygon, HandForce, force_polygon, largest_hand_force
from .lifting_equation import (
    composite_lifting_index,
    lifting_equation,
    lifting_task,
    lifting_task_from_posture,
)
from .low_back import (
    L5S1_BELOW_ILIAC_CREST,
    NIOSH_ACTION_LIMIT,
    NIOSH_MAXIMUM_PERMISSIBLE_LIMIT,
    LowBack,
    low_back,
    niosh_zone,
)
from .strength import Strength, strength_table

__all__ = [
    "AssessmentOptions",
    "L5S1_BELOW_ILIAC_CREST",
    "NIOSH_ACTION_LIMIT",
    "NIOSH_MAXIMUM_PERMISSIBLE_LIMIT",
    "LowBack",
    "ForcePolygon",
    "HandForce",
    "Strength",
    "assess",
    "composite_lifting_index",
    "force_polygon",
    "largest_hand_force",
    "lifting_equation",
    "lifting_task",
    "lifting_task_from_posture",
    "low_back",
    "niosh_zone",
    "strength_capability",
    "strength_table",
]


def __getattr__(name):  # the old names, kept for a release with a warning (CHANGELOG: the migration line)
    if name == "Assessment":
        import warnings

        warnings.warn("manikin.ergonomics.Assessment is now AssessmentOptions (the options of an assessment; "
                      "its result is manikin._core.PostureAssessment, as in C++)", DeprecationWarning, stacklevel=2)
        return AssessmentOptions
    raise AttributeError(f"module 'manikin.ergonomics' has no attribute {name!r}")
