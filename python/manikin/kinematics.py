"""Planar kinematics: trees and chains of rigid segments in the sagittal plane.

Frame: x forward, y up (m). Angles are absolute, counter-clockwise from +x, of the vector from a segment's
proximal to its distal joint, in radians (the ``*_deg`` methods take degrees). Arrays: angles are (N,) for
one posture or (T, N) for T frames; points come back as (..., K, 2) arrays of (x, y).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Optional, Union

import numpy as np

from . import _core
from ._validation import check_finite, float_array, frames, frames_like, real_number
from .body import Segment

__all__ = ["Kinematics", "PlanarChain", "PlanarTree"]

SegmentsLike = Union[Sequence[Segment], Mapping[str, Segment]]


@dataclass(frozen=True)
class Kinematics:
    """Kinematics of a tree for one posture (arrays without the leading T axis) or for T frames.

    Positions in m, velocities in m/s, accelerations in m/s²; ``*_velocity`` fields are None unless
    angular velocities were given, ``*_acceleration`` fields unless accelerations were too.

    Attributes:
        proximal, distal, com: (T, N, 2) proximal joint, distal joint and COM of each segment.
        com_total: (T, 2) whole-tree centre of mass.
    """

    proximal: np.ndarray
    distal: np.ndarray
    com: np.ndarray
    com_total: np.ndarray
    proximal_velocity: Optional[np.ndarray] = None
    distal_velocity: Optional[np.ndarray] = None
    com_velocity: Optional[np.ndarray] = None
    com_total_velocity: Optional[np.ndarray] = None
    proximal_acceleration: Optional[np.ndarray] = None
    distal_acceleration: Optional[np.ndarray] = None
    com_acceleration: Optional[np.ndarray] = None
    com_total_acceleration: Optional[np.ndarray] = None


def _as_segments(segments: SegmentsLike) -> tuple[Segment, ...]:
    if isinstance(segments, Mapping):
        segments = list(segments.values())
    if isinstance(segments, (str, bytes)) or not isinstance(segments, Sequence):
        raise TypeError(
            f"segments must be a sequence (or dict) of manikin.Segment, not {type(segments).__name__}"
        )
    out = tuple(segments)
    for i, s in enumerate(out):
        if not isinstance(s, Segment):
            raise TypeError(f"segments[{i}] must be a manikin.Segment, not {type(s).__name__}")
    return out


def _point(value, name: str) -> tuple[float, float]:
    array = float_array(value, name)
    if array.shape != (2,):
        raise ValueError(f"{name} has shape {array.shape}; expected (2,) for (x, y)")
    check_finite(array, name)
    return float(array[0]), float(array[1])


class PlanarTree:
    """A planar tree of rigid segments, rooted at a base point.

    Args:
        segments: the segments (``manikin.Segment``), or the dict returned by
            :func:`manikin.anthropometry.segments`; names must be unique.
        parents: for each segment, the index (or name) of its parent, or -1 / None for a segment whose
            proximal joint is the base. Parents must come before their children.
        base: the base point (x, y), m.
        attach: for each segment, the fraction of its parent's length at which its proximal joint sits
            (1: the parent's distal joint, the default); ignored for segments on the base.
    """

    def __init__(
        self,
        segments: SegmentsLike,
        parents: Sequence[Union[int, str, None]],
        *,
        base=(0.0, 0.0),
        attach: Optional[Sequence[float]] = None,
    ):
        self._segments = _as_segments(segments)
        names = [s.name for s in self._segments]
        if isinstance(parents, (str, bytes)) or not isinstance(parents, Sequence):
            raise TypeError(f"parents must be a sequence, not {type(parents).__name__}")
        resolved = []
        for i, p in enumerate(parents):
            if p is None:
                resolved.append(-1)
            elif isinstance(p, str):
                if p not in names:
                    raise ValueError(f"parents[{i}] is {p!r}, which is not a segment name; names are {names}")
                resolved.append(names.index(p))
            elif isinstance(p, (int, np.integer)) and not isinstance(p, bool):
                resolved.append(int(p))
            else:
                raise TypeError(
                    f"parents[{i}] must be an int, a segment name or None, not {type(p).__name__}"
                )
        self._base = _point(base, "base")
        if attach is None:
            attach_list = []
        else:
            attach_list = [real_number(a, f"attach[{i}]") for i, a in enumerate(attach)]
        self._native = _core.PlanarTree(
            [s._native() for s in self._segments], resolved, self._base, attach_list
        )
        self._parents = tuple(resolved)
        self._attach = tuple(attach_list) if attach_list else (1.0,) * len(self._segments)

    # ---- the model -------------------------------------------------------------------------------------
    @property
    def segments(self) -> tuple[Segment, ...]:
        return self._segments

    @property
    def names(self) -> list[str]:
        return [s.name for s in self._segments]

    @property
    def parents(self) -> tuple[int, ...]:
        return self._parents

    @property
    def attach(self) -> tuple[float, ...]:
        return self._attach

    @property
    def base(self) -> tuple[float, float]:
        """Base point (x, y), m."""
        return self._base

    @property
    def n_segments(self) -> int:
        return len(self._segments)

    def __len__(self) -> int:
        return len(self._segments)

    @property
    def lengths(self) -> np.ndarray:
        """Segment lengths, m."""
        return np.array([s.length for s in self._segments])

    @property
    def masses(self) -> np.ndarray:
        """Segment masses, kg."""
        return np.array([s.mass for s in self._segments])

    @property
    def total_mass(self) -> float:
        """Sum of the segment masses, kg."""
        return self._native.total_mass

    def index(self, segment: Union[int, str]) -> int:
        """Index of a segment given by name (or index, checked)."""
        if isinstance(segment, str):
            return self._native.index(segment)
        if isinstance(segment, (int, np.integer)) and not isinstance(segment, bool):
            if not 0 <= int(segment) < len(self):
                raise ValueError(f"segment index {segment} is out of range [0, {len(self)})")
            return int(segment)
        raise TypeError(f"segment must be a name or an index, not {type(segment).__name__}")

    def path(self, segment: Union[int, str]) -> list[int]:
        """Indices of the segments from the root down to ``segment``, included."""
        return list(self._native.path(self.index(segment)))

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.names}, base={self._base})"

    # ---- kinematics ------------------------------------------------------------------------------------
    def kinematics(
        self, theta, omega=None, alpha=None, *, base_velocity=None, base_acceleration=None
    ) -> Kinematics:
        """Positions (and velocities when ``omega`` is given, accelerations when ``alpha`` is too).

        Args:
            theta: absolute segment angles, rad, (N,) or (T, N).
            omega: angular velocities, rad/s, same shape.
            alpha: angular accelerations, rad/s², same shape (needs ``omega``).
            base_velocity, base_acceleration: motion of the base point, m/s and m/s², (2,) or (T, 2);
                default: a fixed base.
        """
        n = len(self)
        q, batched = frames(theta, "theta", n)
        t = q.shape[0]
        empty_n, empty_2 = np.empty((0, n)), np.empty((0, 2))

        def base_motion(value, name):
            if value is None:
                return empty_2
            a, b = frames(value, name, 2, "coordinates (x, y)")
            if b and a.shape[0] != t:
                raise ValueError(f"{name} has {a.shape[0]} frames; theta has {t}")
            return a if b else np.repeat(a, t, axis=0)

        if alpha is not None and omega is None:
            raise ValueError("alpha needs omega: accelerations depend on the angular velocities")
        level = 0 if omega is None else (1 if alpha is None else 2)
        w = frames_like(omega, "omega", q, batched, theta) if level >= 1 else empty_n
        a = frames_like(alpha, "alpha", q, batched, theta) if level == 2 else empty_n
        bv = base_motion(base_velocity, "base_velocity") if level >= 1 else empty_2
        ba = base_motion(base_acceleration, "base_acceleration") if level == 2 else empty_2
        raw = _core.trajectory_kinematics(self._native, q, w, a, bv, ba, level)

        def shaped(key):
            if key not in raw:
                return None
            array = raw[key]
            if not key.startswith("com_total"):
                array = array.reshape(t, n, 2)
            return array if batched else array[0]

        return Kinematics(**{k: shaped(k) for k in Kinematics.__dataclass_fields__})

    def kinematics_deg(self, theta_deg, omega_deg=None, alpha_deg=None, **base) -> Kinematics:
        """:meth:`kinematics` with angles in degrees, deg/s and deg/s² (results in m, m/s, m/s²)."""

        def rad(x):
            return None if x is None else np.deg2rad(float_array(x, "angles"))

        return self.kinematics(rad(theta_deg), rad(omega_deg), rad(alpha_deg), **base)

    def com_positions(self, theta) -> np.ndarray:
        """Segment centres of mass, (…, N, 2), m."""
        return self.kinematics(theta).com

    def com(self, theta) -> np.ndarray:
        """Whole-tree centre of mass, (…, 2), m."""
        return self.kinematics(theta).com_total

    def jacobian(self, theta, segment: Union[int, str], fraction: float = 1.0) -> np.ndarray:
        """Jacobian ∂p/∂θ (m/rad) of the point at ``fraction`` of ``segment``'s length from its proximal
        joint (1: distal joint; ``segment.com``: its COM): (2, N) for one posture, (T, 2, N) for T."""
        n = len(self)
        q, batched = frames(theta, "theta", n)
        j = _core.trajectory_point_jacobian(
            self._native, q, self.index(segment), real_number(fraction, "fraction")
        )
        j = j.reshape(q.shape[0], 2, n)
        return j if batched else j[0]

    def com_jacobian(self, theta) -> np.ndarray:
        """Jacobian of the whole-tree COM with respect to the angles, m/rad: (2, N) or (T, 2, N)."""
        n = len(self)
        q, batched = frames(theta, "theta", n)
        j = _core.trajectory_com_jacobian(self._native, q).reshape(q.shape[0], 2, n)
        return j if batched else j[0]


class PlanarChain(PlanarTree):
    """A serial chain: segment 0's proximal joint at ``base``, segment i on segment i-1's distal joint.

    Its N + 1 joints are the base and the distal joints of the segments, in order.
    """

    def __init__(self, segments: SegmentsLike, base=(0.0, 0.0)):
        segs = _as_segments(segments)
        super().__init__(segs, list(range(-1, len(segs) - 1)), base=base)

    @staticmethod
    def _joints(proximal, distal):
        return None if proximal is None else np.concatenate([proximal[..., :1, :], distal], axis=-2)

    def joint_positions(self, theta) -> np.ndarray:
        """Joint positions, (…, N + 1, 2), m: the base, then each segment's distal joint."""
        k = self.kinematics(theta)
        return self._joints(k.proximal, k.distal)

    def joint_positions_deg(self, theta_deg) -> np.ndarray:
        """:meth:`joint_positions` with the angles in degrees."""
        return self.joint_positions(np.deg2rad(float_array(theta_deg, "theta_deg")))

    def joint_velocities(self, theta, omega, *, base_velocity=None) -> np.ndarray:
        """Joint velocities, (…, N + 1, 2), m/s."""
        k = self.kinematics(theta, omega, base_velocity=base_velocity)
        return self._joints(k.proximal_velocity, k.distal_velocity)

    def joint_accelerations(
        self, theta, omega, alpha, *, base_velocity=None, base_acceleration=None
    ) -> np.ndarray:
        """Joint accelerations, (…, N + 1, 2), m/s²."""
        k = self.kinematics(
            theta, omega, alpha, base_velocity=base_velocity, base_acceleration=base_acceleration
        )
        return self._joints(k.proximal_acceleration, k.distal_acceleration)
