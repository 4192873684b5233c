"""Frozen dataclasses built every control tick, with a faster ``__init__``.

A frozen dataclass's generated ``__init__`` stores each field through
``object.__setattr__`` (its own ``__setattr__`` refuses): about 150 ns a field, four times a
plain store. The per-tick values (a state, a measurement, the controller's terms and outputs,
the monitor's sample: some twenty objects a control tick) pay it thousands of times a
simulated minute. :func:`fast_init` keeps the class as it is — frozen, its ``__eq__``,
``__hash__``, ``__repr__``, ``dataclasses.replace`` — and replaces only its ``__init__`` by one
that stores into the instance's ``__dict__`` (or, with ``slots=True``, through each slot's
descriptor), with the same signature, defaults and ``__post_init__`` call. The generated
``__init__`` stays on the class as ``__dataclass_init__``, the reference the tests hold the
fast one to.

:func:`compiled_layout` gives a compiled step what it needs to make such an instance itself,
as the fast ``__init__`` does (``new_instance`` in ``harness/_compiled.h``).
"""

import dataclasses
from typing import Any, TypeVar

T = TypeVar("T")

_MISSING = dataclasses.MISSING


def fast_init(cls: type[T]) -> type[T]:
    """Give a frozen dataclass a faster ``__init__`` with the same behaviour (decorator, put
    above ``@dataclass(frozen=True)``).

    Raises
    ------
    TypeError
        ``cls`` is not a frozen dataclass, or has an ``InitVar`` or keyword-only field (not
        supported here).
    """
    params = getattr(cls, "__dataclass_params__", None)
    if params is None or not params.frozen:
        raise TypeError(f"{cls.__qualname__}: fast_init is for frozen dataclasses")
    hints = getattr(cls, "__annotations__", {})
    if any(isinstance(h, dataclasses.InitVar) for h in hints.values()):
        raise TypeError(f"{cls.__qualname__}: InitVar fields are not supported")
    fields = dataclasses.fields(cls)  # type: ignore[arg-type]
    if any(f.kw_only for f in fields):
        raise TypeError(f"{cls.__qualname__}: keyword-only fields are not supported")
    slots = "__slots__" in cls.__dict__
    namespace: dict[str, Any] = {"_MISSING": _MISSING}
    args, body = ["self"], []
    if not slots:
        body.append("    d = self.__dict__")
    for n, f in enumerate(fields):
        if f.init:
            if f.default is not _MISSING:
                namespace[f"_default_{n}"] = f.default
                args.append(f"{f.name}=_default_{n}")
            elif f.default_factory is not _MISSING:
                namespace[f"_factory_{n}"] = f.default_factory
                args.append(f"{f.name}=_MISSING")
            else:
                args.append(f.name)
            value = (
                f"_factory_{n}() if {f.name} is _MISSING else {f.name}"
                if f.default_factory is not _MISSING
                else f.name
            )
        elif f.default is not _MISSING:
            namespace[f"_default_{n}"] = f.default
            value = f"_default_{n}"
        elif f.default_factory is not _MISSING:
            namespace[f"_factory_{n}"] = f.default_factory
            value = f"_factory_{n}()"
        else:
            continue  # set by __post_init__, as the generated __init__ leaves it
        if slots:
            namespace[f"_set_{n}"] = cls.__dict__[f.name].__set__
            body.append(f"    _set_{n}(self, {value})")
        else:
            body.append(f"    d[{f.name!r}] = {value}")
    if hasattr(cls, "__post_init__"):
        body.append("    self.__post_init__()")
    body.append("    return None")
    source = f"def __init__({', '.join(args)}):\n" + "\n".join(body)
    exec(source, namespace)
    init = namespace["__init__"]
    init.__qualname__ = f"{cls.__qualname__}.__init__"
    init.__module__ = cls.__module__
    init.__doc__ = cls.__init__.__doc__
    target: Any = cls
    target.__dataclass_init__ = target.__init__
    target.__init__ = init
    return cls


def compiled_layout(cls: type, names: tuple[str, ...]) -> tuple[type, tuple[Any, ...]]:
    """(``cls``, its fields' slot descriptors or, without slots, their names) for a compiled
    step that makes instances of the frozen dataclass ``cls`` with its fields in the order
    ``names`` (``new_instance`` in ``harness/_compiled.h``).

    Raises
    ------
    RuntimeError
        ``names`` are not the class's fields in order, or the class does more at
        construction than store its fields (not a frozen dataclass, a ``__post_init__``, a
        ``__new__`` of its own, a field not in ``__init__``).
    """
    params = getattr(cls, "__dataclass_params__", None)
    fields = dataclasses.fields(cls) if params is not None else ()
    if (
        params is None
        or not params.frozen
        or tuple(names) != tuple(f.name for f in fields)
        or not all(f.init for f in fields)
        or hasattr(cls, "__post_init__")
        or cls.__new__ is not object.__new__
    ):
        raise RuntimeError(f"a compiled step cannot make a {cls.__qualname__}")
    if "__slots__" in cls.__dict__:
        return cls, tuple(cls.__dict__[n] for n in names)
    return cls, tuple(names)
