"""The Python side of a native result: an immutable view whose attributes are the native fields."""

from __future__ import annotations


class NativeView:
    """Base of the Python results that wrap a native one (posture results, reach results, the worker's
    statics): every native field (declared once, in C++) named in the class's ``_native_fields`` is an
    attribute read through to the native object; the fields a subclass presents otherwise (by name, in
    degrees, mirrored) are left out of that set and defined on the subclass. The view is immutable.

    A subclass keeps the native object in the slot ``_native`` and sets ``_native_fields`` (a frozenset)."""

    __slots__ = ()
    _native_fields: frozenset = frozenset()

    def __getattr__(self, name):  # only reached for names the class does not define
        if name in self._native_fields:
            return getattr(self._native, name)
        raise AttributeError(f"{type(self).__name__} has no attribute {name!r}")

    def __setattr__(self, name, value):
        raise AttributeError(f"{type(self).__name__} is immutable")

    def __dir__(self):
        return sorted(set(super().__dir__()) | self._native_fields)
