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
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from typing import dataclass_transform
else:
    def dataclass_transform(**_options):  # type checkers only: nothing to do at run time
        return lambda function: function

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


@dataclass_transform(frozen_default=True, field_specifiers=(field,))
def frozen(cls: Any = None, *, eq: bool = True) -> Any:
    """Make ``cls`` a frozen value class (see the module docstring)."""

    def wrap(cls):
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
        count = len(names)
        specs = tuple((n, defaults.get(n)) for n in names)

        def __init__(self, *args, **kwargs):
            given = len(args)
            if given > count:
                raise TypeError(f"{cls.__name__}() takes {count} arguments but "
                                f"{given} were given")
            d = self.__dict__
            d.update(zip(names, args))
            if given == count:
                if kwargs:  # every field was given positionally: the rest are unexpected
                    raise TypeError(f"{cls.__name__}() got unexpected arguments "
                                    f"{', '.join(sorted(kwargs))}")
                return
            for n, spec in specs[given:]:
                if n in kwargs:
                    d[n] = kwargs.pop(n)
                else:
                    if spec is None:
                        raise TypeError(f"{cls.__name__}() missing argument '{n}'")
                    d[n] = spec[1]() if spec[0] else spec[1]
            if kwargs:
                raise TypeError(f"{cls.__name__}() got unexpected arguments "
                                f"{', '.join(sorted(kwargs))}")

        def __repr__(self):
            inner = ", ".join(f"{n}={self.__dict__[n]!r}" for n in shown)
            return f"{cls.__name__}({inner})"

        key_names = tuple(compare)

        # the compared fields as a tuple, read in C (``itemgetter`` of one name gives no tuple)
        if len(key_names) >= 2:
            getter = itemgetter(*key_names)
        else:
            getter = (lambda d: (d[key_names[0]],)) if key_names else (lambda d: ())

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
