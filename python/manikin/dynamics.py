"""Planar inverse dynamics: one Newton–Euler pass over a tree (statics is the case ω = α = 0).

Frame and conventions as in :mod:`manikin.kinematics`. At each segment's proximal joint the result gives
the force (N) that the parent, or the base, exerts on the segment, and the moment (N·m, counter-clockwise
positive) exerted on it: the force and moment "on the distal segment". Gravity acts along −y.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Union

import numpy as np
import pandas as pd

from . import _core
from ._validation import check_finite, float_array, frames, frames_like, real_number
from .kinematics import PlanarTree

__all__ = ["ExternalForce", "InverseDynamicsResult", "inverse_dynamics", "statics"]


@dataclass(frozen=True)
class ExternalForce:
    """A load on a segment, in the global frame.

    Attributes:
        segment: the segment's name or index.
        point: where the force acts, m: (2,) or (T, 2) (for a foot on a force plate, the centre of pressure).
        force: the force on the segment, N: (2,) or (T, 2).
        moment: a pure moment on the segment, N·m, counter-clockwise positive: scalar or (T,).
    """

    segment: Union[str, int]
    point: object
    force: object
    moment: object = 0.0


@dataclass(frozen=True)
class InverseDynamicsResult:
    """Joint forces and moments (leading T axis absent for a single posture).

    Attributes:
        names: segment names; joint i is segment i's proximal joint.
        force: (T, N, 2) force on segment i at its proximal joint from its parent (or the base), N.
        moment: (T, N) moment on segment i at its proximal joint, N·m, counter-clockwise positive.
        com: (T, 2) whole-tree centre of mass, m.
    """

    names: tuple
    force: np.ndarray
    moment: np.ndarray
    com: np.ndarray

    @property
    def force_magnitude(self) -> np.ndarray:
        """|F| at each joint, N."""
        return np.linalg.norm(self.force, axis=-1)

    @property
    def force_direction_deg(self) -> np.ndarray:
        """Direction of F, degrees counter-clockwise from +x, in (−180, 180]."""
        return np.rad2deg(np.arctan2(self.force[..., 1], self.force[..., 0]))

    def to_dataframe(self) -> pd.DataFrame:
        """One row per frame and joint: frame, joint, fx, fy, f, direction_deg, moment (N, deg, N·m), and
        the whole-tree COM (com_x, com_y, m)."""
        force = self.force.reshape(-1, len(self.names), 2)
        moment = self.moment.reshape(-1, len(self.names))
        com = self.com.reshape(-1, 2)
        t, n = moment.shape
        return pd.DataFrame(
            {
                "frame": np.repeat(np.arange(t), n),
                "joint": np.tile(np.array(self.names, dtype=object), t),
                "fx": force[..., 0].ravel(),
                "fy": force[..., 1].ravel(),
                "f": np.linalg.norm(force, axis=-1).ravel(),
                "direction_deg": np.rad2deg(np.arctan2(force[..., 1], force[..., 0])).ravel(),
                "moment": moment.ravel(),
                "com_x": np.repeat(com[:, 0], n),
                "com_y": np.repeat(com[:, 1], n),
            }
        )


def _per_frame(value, name, t, width):
    """(width,) or (T, width) → (T, width); scalars for width 0 mean a (T,) series."""
    a = float_array(value, name)
    if width == 0:
        if a.ndim == 0:
            a = np.full(t, float(a))
        if a.shape != (t,):
            raise ValueError(f"{name} has shape {a.shape}; expected a scalar or ({t},)")
    else:
        if a.ndim == 1:
            a = np.repeat(a[np.newaxis, :], t, axis=0)
        if a.shape != (t, width):
            raise ValueError(f"{name} has shape {np.shape(value)}; expected ({width},) or ({t}, {width})")
    check_finite(a, name)
    return np.ascontiguousarray(a)


def inverse_dynamics(
    tree: PlanarTree,
    theta,
    omega,
    alpha,
    *,
    external: Sequence[ExternalForce] = (),
    gravity: float = 9.81,
    base_acceleration=None,
) -> InverseDynamicsResult:
    """Joint forces and moments of a planar tree (absolute-motion Newton–Euler pass).

    Args:
        tree: a :class:`manikin.PlanarTree` or :class:`manikin.PlanarChain`.
        theta, omega, alpha: absolute segment angles (rad), angular velocities (rad/s) and accelerations
            (rad/s²), each (N,) or (T, N).
        external: loads on segments (:class:`ExternalForce`).
        gravity: m/s², acting along −y (≥ 0).
        base_acceleration: acceleration of the base point, m/s², (2,) or (T, 2); default 0.
    """
    if not isinstance(tree, PlanarTree):
        raise TypeError(f"tree must be a manikin.PlanarTree, not {type(tree).__name__}")
    n = len(tree)
    q, batched = frames(theta, "theta", n)
    t = q.shape[0]

    w, a = frames_like(omega, "omega", q, batched, theta), frames_like(alpha, "alpha", q, batched, theta)
    ba = (
        np.empty((0, 2))
        if base_acceleration is None
        else _per_frame(base_acceleration, "base_acceleration", t, 2)
    )
    loads = []
    if isinstance(external, ExternalForce):
        external = [external]
    for k, e in enumerate(external):
        if not isinstance(e, ExternalForce):
            raise TypeError(f"external[{k}] must be a manikin.ExternalForce, not {type(e).__name__}")
        loads.append(
            _core.TrajectoryLoad(
                tree.index(e.segment),
                _per_frame(e.point, f"external[{k}].point", t, 2),
                _per_frame(e.force, f"external[{k}].force", t, 2),
                _per_frame(e.moment, f"external[{k}].moment", t, 0),
            )
        )
    raw = _core.trajectory_inverse_dynamics(tree._native, q, w, a, real_number(gravity, "gravity"), ba, loads)
    force = raw["force"].reshape(t, n, 2)
    moment, com = raw["moment"], raw["com_total"]
    if not batched:
        force, moment, com = force[0], moment[0], com[0]
    return InverseDynamicsResult(tuple(tree.names), force, moment, com)


def statics(tree: PlanarTree, theta, *, external: Sequence[ExternalForce] = (), gravity: float = 9.81):
    """Joint forces and moments of a still posture: :func:`inverse_dynamics` with ω = α = 0."""
    q = float_array(theta, "theta")
    zero = np.zeros_like(q)
    return inverse_dynamics(tree, q, zero, zero, external=external, gravity=gravity)
