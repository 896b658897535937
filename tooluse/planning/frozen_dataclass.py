"""``@frozen``: immutable value classes without :mod:`dataclasses`.

The planner is started once per task by scripts and benchmarks, so its import
time counts: :mod:`dataclasses` costs a third of it (it imports :mod:`inspect`
and compiles code for every class). ``@frozen`` gives the same frozen, typed
values with generic methods: fields come from the class annotations, in order,
with defaults or :func:`field` (``default``, ``default_factory``, ``compare``,
``repr``); ``eq=False`` keeps identity equality. :func:`replace` copies a value
with some fields changed.
"""

from __future__ import annotations

from operator import itemgetter
from typing import Any, dataclass_transform

__all__ = ["frozen", "field", "replace", "FrozenInstanceError"]

_MISSING = object()


class FrozenInstanceError(AttributeError):
    """Assigning to a field of a frozen value."""


class _Field:
    __slots__ = ("default", "factory", "compare", "repr")

    def __init__(self, default, factory, compare, show) -> None:
        self.default, self.factory, self.compare, self.repr = default, factory, compare, show


def field(*, default: Any = _MISSING, default_factory: Any = None, compare: bool = True,
          repr: bool = True) -> Any:  # noqa: A002 - the dataclasses spelling
    """A field with options, as :func:`dataclasses.field`."""
    return _Field(default, default_factory, compare, repr)


def _setattr(self, name, value):
    raise FrozenInstanceError(f"cannot assign to field '{name}' of a frozen "
                              f"{type(self).__name__}")


def _read_fields(cls):
    """The class's fields in order, their defaults (``(is a factory, value)``), and the
    fields compared and shown; :func:`field` markers are removed from the class."""
    names = tuple(cls.__dict__.get("__annotations__", {}))
    defaults: dict[str, tuple[bool, object]] = {}
    compare, shown = [], []
    for n in names:
        v = cls.__dict__.get(n, _MISSING)
        if isinstance(v, _Field):
            if v.default is not _MISSING:
                defaults[n] = (False, v.default)
            elif v.factory is not None:
                defaults[n] = (True, v.factory)
            if v.compare:
                compare.append(n)
            if v.repr:
                shown.append(n)
            delattr(cls, n)
        else:
            if v is not _MISSING:
                defaults[n] = (False, v)
            compare.append(n)
            shown.append(n)
    return names, defaults, compare, shown


def _make_init(cls_name, names, specs):
    """The ``__init__`` of a frozen class: positional, then keyword fields, then defaults."""
    count = len(names)

    def __init__(self, *args, **kwargs):
        given = len(args)
        if given > count:
            raise TypeError(f"{cls_name}() takes {count} arguments but "
                            f"{given} were given")
        d = self.__dict__
        d.update(zip(names, args))
        if given == count:
            if kwargs:  # every field was given positionally: the rest are unexpected
                raise TypeError(f"{cls_name}() got unexpected arguments "
                                f"{', '.join(sorted(kwargs))}")
            return
        for n, spec in specs[given:]:
            if n in kwargs:
                d[n] = kwargs.pop(n)
            else:
                if spec is None:
                    raise TypeError(f"{cls_name}() missing argument '{n}'")
                d[n] = spec[1]() if spec[0] else spec[1]
        if kwargs:
            raise TypeError(f"{cls_name}() got unexpected arguments "
                            f"{', '.join(sorted(kwargs))}")

    return __init__


def _key_getter(key_names):
    """The compared fields as a tuple, read in C (``itemgetter`` of one name gives no tuple)."""
    if len(key_names) >= 2:
        return itemgetter(*key_names)
    return (lambda d: (d[key_names[0]],)) if key_names else (lambda d: ())


@dataclass_transform(frozen_default=True, field_specifiers=(field,))
def frozen(cls: Any = None, *, eq: bool = True) -> Any:
    """Make ``cls`` a frozen value class (see the module docstring); type checkers see it
    as a frozen dataclass."""

    def wrap(cls):
        names, defaults, compare, shown = _read_fields(cls)
        __init__ = _make_init(cls.__name__, names, tuple((n, defaults.get(n)) for n in names))

        def __repr__(self):
            inner = ", ".join(f"{n}={self.__dict__[n]!r}" for n in shown)
            return f"{cls.__name__}({inner})"

        getter = _key_getter(tuple(compare))
        cls.__init__ = __init__
        cls.__setattr__ = _setattr
        cls.__delattr__ = _setattr
        if "__repr__" not in cls.__dict__:
            cls.__repr__ = __repr__
        cls._fields = names
        if eq:
            def __eq__(self, other):
                if other.__class__ is not self.__class__:
                    return NotImplemented
                return getter(self.__dict__) == getter(other.__dict__)

            def __hash__(self):
                return hash(getter(self.__dict__))

            cls.__eq__ = __eq__
            cls.__hash__ = __hash__
        return cls

    return wrap if cls is None else wrap(cls)


def replace(obj, **changes):
    """A copy of the frozen value ``obj`` with ``changes`` applied."""
    d = obj.__dict__
    values = {n: changes.pop(n) if n in changes else d[n] for n in type(obj)._fields}
    if changes:
        raise TypeError(f"{type(obj).__name__} has no fields {', '.join(sorted(changes))}")
    return type(obj)(**values)
