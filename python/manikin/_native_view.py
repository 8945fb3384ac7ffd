"""The Python side of a native result: an immutable view whose attributes are the native fields."""

from __future__ import annotations

import operator

import numpy as np


def _same(a, b) -> bool:
    """Two slot values are the same: arrays equal in shape and entries (NaN equal to NaN), sequences item by
    item, anything else by ==."""
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        a, b = np.asarray(a), np.asarray(b)
        if a.shape != b.shape:
            return False
        return bool(np.array_equal(a, b, equal_nan=a.dtype.kind in "fc" and b.dtype.kind in "fc"))
    if isinstance(a, (tuple, list)) and isinstance(b, (tuple, list)):
        return type(a) is type(b) and len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    return bool(a == b)


def _rebuild(cls, state):
    """The view of ``cls`` whose slots hold ``state`` (unpickling: the native object unpickles itself)."""
    view = cls.__new__(cls)
    for name, value in state.items():
        object.__setattr__(view, name, value)
    return view


class ValueResult:
    """Base of the Python results that are frozen dataclasses holding arrays (declare them with
    ``@dataclass(frozen=True, eq=False)``): equal when every field is the same (arrays in shape and entries,
    NaN equal to NaN), so that ``pickle.loads(pickle.dumps(r)) == r``; not hashable (they hold arrays)."""

    __slots__ = ()
    __hash__ = None

    def __eq__(self, other):
        if type(other) is not type(self):
            return NotImplemented
        return all(_same(getattr(self, f), getattr(other, f)) for f in self.__dataclass_fields__)


class NativeView:
    """Base of the Python results that wrap a native one (posture results, reach results, the worker's
    statics): every native field (declared once, in C++) named in the class's ``_native_fields`` is an
    attribute read through to the native object; the fields a subclass presents otherwise (by name, in
    degrees, mirrored) are left out of that set and defined on the subclass. The view is immutable.

    A view pickles (and copies) as its slots (the native object pickles its fields, declared once in C++)
    and compares equal to a view of the same class whose slots are the same (the native objects field by
    field, NaN equal to NaN), so that ``pickle.loads(pickle.dumps(r)) == r``; it is not hashable.

    A subclass keeps the native object in the slot ``_native``, names the native class in ``_native_type`` and
    the fields it reads through in ``_native_fields`` (a frozenset): each becomes a read-only property with the
    field's meaning and units as its doc (from ``_native_type.fields``, the list declared once in C++), so that
    ``help()`` and ``dir()`` show them; the class body declares their types (a block that
    ``scripts/generate_result_annotations.py`` writes from the same list) for editors and type checkers."""

    __slots__ = ()
    _native_fields: frozenset = frozenset()
    _native_type = None
    __hash__ = None

    def __init_subclass__(cls, **kwargs):
        super().__init_subclass__(**kwargs)
        native = cls.__dict__.get("_native_type")
        if native is None:
            return
        docs = {f[0]: f[3] for f in native.fields}
        unknown = sorted(set(cls._native_fields) - set(docs))
        if unknown:
            raise TypeError(f"{cls.__name__} reads the fields {unknown}, which {native.__name__} does not declare")
        for name in sorted(cls._native_fields):
            if name not in cls.__dict__:
                setattr(cls, name, property(operator.attrgetter(f"_native.{name}"), doc=docs[name]))

    def __getattr__(self, name):  # only reached for names the class does not define
        raise AttributeError(f"{type(self).__name__} has no attribute {name!r}")

    def __setattr__(self, name, value):
        raise AttributeError(f"{type(self).__name__} is immutable")

    @classmethod
    def _slots(cls) -> tuple:
        return tuple(s for klass in cls.__mro__ for s in getattr(klass, "__slots__", ()))

    def __reduce__(self):
        return _rebuild, (type(self), {s: getattr(self, s) for s in self._slots()})

    def __eq__(self, other):
        if type(other) is not type(self):
            return NotImplemented
        return all(_same(getattr(self, s), getattr(other, s)) for s in self._slots())
