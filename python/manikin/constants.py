"""Named physical constants (SI), read from the compiled core so that C++ and Python share one value."""

from __future__ import annotations

from . import _core

__all__ = ["GRAVITY"]

#: The gravitational acceleration of every default, m/s², acting along −y: the thesis's 9.81, with which its
#: segment weights were converted to masses (standard gravity is 9.80665). ``core/math.hpp``'s
#: ``default_gravity``.
GRAVITY: float = _core.default_gravity
