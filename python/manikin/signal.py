"""Signal processing of sampled data (C++ ``signal/filter.hpp``): zero-lag low-pass filtering and numerical
differentiation along the time axis, for marker trajectories before inverse dynamics. Units: ``dt`` in s,
frequencies in Hz; the data's own units are kept (its derivative is per s)."""

from __future__ import annotations

import numpy as np

from . import _core
from ._validation import check_finite, float_array, real_number

__all__ = ["derivative", "lowpass"]


def _samples(x):
    """``x`` as a float array with a time axis, and its finite (T, K) C-contiguous view for the core."""
    arr = float_array(x, "x")
    if arr.ndim == 0:
        raise ValueError("x must have a time axis")
    if arr.size == 0:  # reshape(T, -1) of an empty array is ambiguous
        raise ValueError(f"x has shape {arr.shape}; it holds no samples")
    flat = np.ascontiguousarray(arr.reshape(arr.shape[0], -1))
    check_finite(flat, "x")
    return arr, flat


def lowpass(x, dt: float, cutoff_hz: float, *, order: int = 4) -> np.ndarray:
    """Zero-lag low-pass Butterworth filter along axis 0 (time) of ``x`` (T,) or (T, ...), sampled every
    ``dt`` s, in second-order sections: the same design and edge handling as
    ``scipy.signal.sosfiltfilt(butter(order, cutoff_hz / (0.5 / dt), output="sos"), x, axis=0)`` (odd
    extension of 3·(order + 1) samples at each end, steady-state initial conditions). ``order`` is that of
    the design; the forward-backward pass doubles it. The cutoff must be at least
    ``_core.min_normalized_cutoff`` (1e-4) of the Nyquist frequency: below it the filter's gain at 0 Hz
    drifts from 1 by more than 1e-6 (sample at a lower rate first)."""
    if isinstance(order, bool) or not isinstance(order, (int, np.integer)):
        raise TypeError(f"order must be an int, not {type(order).__name__}")
    dt = real_number(dt, "dt")
    if not dt > 0 or not np.isfinite(dt):
        raise ValueError(f"dt is {dt}; it must be > 0")
    sections = _core.butterworth_lowpass_sections(int(order), real_number(cutoff_hz, "cutoff_hz"), 1.0 / dt)
    arr, flat = _samples(x)
    return _core.sosfiltfilt(sections, flat).reshape(arr.shape)


def derivative(x, dt: float, *, order: int = 1) -> np.ndarray:
    """First (``order=1``) or second (2) time derivative along axis 0 of ``x`` (T,) or (T, ...), sampled
    every ``dt`` s: central differences inside, second-order one-sided ones at the ends (for order 1, equal
    to ``numpy.gradient(x, dt, axis=0, edge_order=2)``)."""
    arr, flat = _samples(x)
    if isinstance(order, bool) or not isinstance(order, (int, np.integer)):
        raise TypeError(f"order must be an int, not {type(order).__name__}")
    return _core.differentiate(flat, real_number(dt, "dt"), int(order)).reshape(arr.shape)
