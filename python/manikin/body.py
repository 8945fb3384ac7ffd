"""Body segments."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

from . import _core
from ._validation import real_number


@dataclass(frozen=True)
class Segment:
    """A rigid body segment.

    Attributes:
        name: identifier, e.g. ``"thigh"``.
        length: proximal-to-distal length, m (> 0).
        mass: mass, kg (> 0).
        com: centre-of-mass position on the proximal-distal line, fraction of ``length`` from the proximal
            end, in [0, 1].
        gyration: radius of gyration about the centre of mass for rotation in the plane of motion,
            fraction of ``length`` (> 0), or ``None`` where the source gives none.

    Raises ``TypeError`` for non-numeric fields and ``ValueError`` (naming the field) for bad values.
    """

    name: str
    length: float
    mass: float
    com: float
    gyration: Optional[float] = None

    def __post_init__(self):
        if not isinstance(self.name, str):
            raise TypeError(f"Segment name must be a str, not {type(self.name).__name__}")
        for field in ("length", "mass", "com"):
            object.__setattr__(
                self, field, real_number(getattr(self, field), f"segment '{self.name}': {field}")
            )
        if self.gyration is not None:
            object.__setattr__(
                self, "gyration", real_number(self.gyration, f"segment '{self.name}': gyration")
            )
        self._native()  # the native validator is the one source of the rules (and of the messages)

    def _native(self):
        return _core.Segment(self.name, self.length, self.mass, self.com, self.gyration)

    @property
    def com_distance(self) -> float:
        """Distance of the centre of mass from the proximal end, m."""
        return self.com * self.length

    @property
    def inertia(self) -> float:
        """Moment of inertia about the centre of mass, kg·m²; ValueError when ``gyration`` is None."""
        return self._native().inertia()

    @property
    def inertia_proximal(self) -> float:
        """Moment of inertia about the proximal end, kg·m² (parallel-axis theorem)."""
        return self._native().inertia_proximal()

    def scaled(self, *, length: float | None = None, mass: float | None = None) -> Segment:
        """A copy with another length (m) and/or mass (kg); fractions are kept."""
        return Segment(
            self.name,
            self.length if length is None else length,
            self.mass if mass is None else mass,
            self.com,
            self.gyration,
        )

    @classmethod
    def _from_native(cls, s) -> Segment:
        return cls(s.name, s.length, s.mass, s.com, s.gyration)
