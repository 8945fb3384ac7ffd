"""The thesis's conventions and published cases (Dendamrongvit 2002), for comparisons.

Thesis angles Q (degrees from the horizontal, as printed in Appendix D) map to the engine's absolute
angles (counter-clockwise from +x, proximal → distal, the worker facing +x) as: shanks and thighs
θ = Q − 180° (the thesis measures them from the ankle and knee upwards), torso, arms and neck θ = Q.
The thesis's +Fx pushes the hands toward the body (notes in docs/validation.md), so the engine's load is
(−Fx, Fy).
"""

from __future__ import annotations

import math
from importlib import resources

import numpy as np

from ..worker import SEGMENTS
from .predict import Task

__all__ = ["APPENDIX_D_COLUMNS", "appendix_d", "appendix_d_tasks", "from_thesis_angles", "to_thesis_angles"]

#: Appendix D column → engine segment (Left = Q2 ankle, Q3 knee, Q7 elbow, Q8 shoulder; Right = Q1, Q4,
#: Q6, Q9), with the offset added to the thesis angle (degrees).
APPENDIX_D_COLUMNS = {
    "ankle_right_deg": ("shank_r", -180.0),
    "ankle_left_deg": ("shank_l", -180.0),
    "knee_right_deg": ("thigh_r", -180.0),
    "knee_left_deg": ("thigh_l", -180.0),
    "hip_deg": ("torso", 0.0),
    "shoulder_right_deg": ("upper_arm_r", 0.0),
    "shoulder_left_deg": ("upper_arm_l", 0.0),
    "elbow_right_deg": ("forearm_r", 0.0),
    "elbow_left_deg": ("forearm_l", 0.0),
    "neck_deg": ("neck_head", 0.0),
}
_OFFSET = {seg: off for seg, off in APPENDIX_D_COLUMNS.values()}


def from_thesis_angles(angles_deg) -> np.ndarray:
    """Engine angles θ (10,), rad, from the thesis's: a mapping of Appendix D column names (or engine
    segment names) to degrees."""
    theta = np.zeros(10)
    seen = set()
    for key, v in dict(angles_deg).items():
        seg = APPENDIX_D_COLUMNS[key][0] if key in APPENDIX_D_COLUMNS else key
        if seg not in SEGMENTS:
            raise ValueError(f"unknown angle {key!r}; use Appendix D column names or {list(SEGMENTS)}")
        theta[SEGMENTS.index(seg)] = math.radians(float(v) + _OFFSET[seg])
        seen.add(seg)
    missing = [s for s in SEGMENTS if s not in seen]
    if missing:
        raise ValueError(f"angles for {missing} are missing")
    return theta


def to_thesis_angles(theta) -> dict:
    """The thesis's angles (degrees, Appendix D column names) of engine angles θ (10,), rad."""
    theta = np.asarray(theta, dtype=float)
    out = {}
    for col, (seg, off) in APPENDIX_D_COLUMNS.items():
        out[col] = math.degrees(theta[SEGMENTS.index(seg)]) - off
    return out


def appendix_d():
    """The 24 published cases (pandas DataFrame, the CSV's columns as printed)."""
    import pandas as pd

    path = resources.files("manikin") / "data" / "posture" / "thesis_appendix_d.csv"
    with resources.as_file(path) as p:
        return pd.read_csv(p)


def appendix_d_tasks() -> list:
    """The 24 cases as engine :class:`Task` s (loads converted to x forward: (−Fx, Fy))."""
    df = appendix_d()
    return [
        Task(
            float(r.y_right_m),
            ((-float(r.fx_right_N), float(r.fy_right_N)), (-float(r.fx_left_N), float(r.fy_left_N))),
            left_hand=(float(r.x_left_m - r.x_right_m), float(r.y_left_m)),
        )
        for r in df.itertuples()
    ]
