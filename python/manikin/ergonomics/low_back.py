"""The low back's load at L5/S1 against the NIOSH limits (``cpp/include/manikin/ergonomics/low_back.hpp``;
the model and its sources: :mod:`manikin.ergonomics`)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from .. import _core, anthropometry
from .._validation import choice, real_number
from ..worker import statics_of

#: NIOSH (1981) limits of L5/S1 disc compression, N (Work Practices Guide for Manual Lifting, DHHS (NIOSH)
#: Pub. 81-122): the action limit and the maximum permissible limit.
NIOSH_ACTION_LIMIT = _core.niosh_action_limit
NIOSH_MAXIMUM_PERMISSIBLE_LIMIT = _core.niosh_maximum_permissible_limit
#: m: L5/S1 below the iliac crest (which lies at the L4/L5 disc): Snyder et al. (1972), as seed 002 uses it.
L5S1_BELOW_ILIAC_CREST = 0.0366
# Dempster's pelvis (L4/L5 to the greater trochanter) in Winter (2009) Table 4.1: mass fraction of the body,
# the trunk's (greater trochanter to the shoulder joint), the centre's fraction of its length from its top.
_PELVIS_MASS, _TRUNK_MASS, _PELVIS_COM = 0.142, 0.497, 0.105


@dataclass(frozen=True)
class LowBack:
    """Where the low back is on the worker's torso: ``sex`` and ``statistic`` of the ANSUR II iliac-crest
    height (as :class:`manikin.posture.BodyShape`), ``muscle_arm`` (m) of the single equivalent muscle."""

    sex: str = "male"
    statistic: str = "p50"
    muscle_arm: float = 0.05

    def __post_init__(self):
        choice(self.sex, "LowBack.sex", ("male", "female"))
        choice(self.statistic, "LowBack.statistic", ("mean", "p5", "p50", "p95"))
        arm = real_number(self.muscle_arm, "LowBack.muscle_arm")
        if not (math.isfinite(arm) and 0 < arm < 0.5):
            raise ValueError(f"LowBack.muscle_arm is {arm} m; expected a moment arm in (0, 0.5) m")

    def model(self, body) -> _core.LowBackModel:
        """The native model for a :class:`manikin.posture.WorkerBody`: L5/S1, the pelvis's mass and centre
        on its torso (m from the hip joint, kg), the muscle's arm."""
        crest = anthropometry.length("iliac_crest_above_hip", self.sex, body.standing_height,
                                     statistic=self.statistic)
        l5s1 = crest - L5S1_BELOW_ILIAC_CREST
        if not 0 < l5s1 < body.torso.length:
            raise ValueError(f"L5/S1 is {l5s1:.3g} m above the hip, outside the torso ({body.torso.length:.3g} m); "
                             "the body's proportions do not fit the survey's")
        m = _core.LowBackModel()
        m.l5s1 = l5s1
        m.pelvis_mass = body.torso.mass * _PELVIS_MASS / _TRUNK_MASS
        m.pelvis_com = (1.0 - _PELVIS_COM) * l5s1
        m.muscle_arm = float(self.muscle_arm)
        return m


def niosh_zone(compression: float) -> str:
    """``"below the action limit"``, ``"above the action limit"`` or ``"above the maximum permissible
    limit"`` for a compression in N (NIOSH 1981)."""
    c = real_number(compression, "compression")
    if not math.isfinite(c):
        raise ValueError(f"compression is {c}; it must be finite")
    if c > NIOSH_MAXIMUM_PERMISSIBLE_LIMIT:
        return "above the maximum permissible limit"
    return "above the action limit" if c > NIOSH_ACTION_LIMIT else "below the action limit"


def low_back(body, posture, *, model: LowBack = LowBack()):
    """The low back's load (:class:`manikin._core.LowBackLoad`: ``l5s1`` (2,) m, ``force`` (2,) N on the upper
    body from below, ``moment`` N·m, ``muscle_force``, ``compression``, ``shear`` N) of ``posture``: a
    :class:`manikin.posture.PostureResult` or :class:`manikin.posture.WorkerStatics` of ``body``."""
    if not isinstance(model, LowBack):
        raise TypeError(f"model must be a manikin.ergonomics.LowBack, not {type(model).__name__}")
    s = statics_of(body, posture)  # checks the body and the posture first
    return _core.low_back_load(body._native(), s._native, model.model(body))

