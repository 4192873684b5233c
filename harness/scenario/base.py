"""Base of every scenario model: strict (unknown keys rejected), frozen; shared enums."""

import types
import typing
from enum import StrEnum
from typing import Any

from pydantic import BaseModel, ConfigDict, ValidationInfo, field_validator


class StrictModel(BaseModel):
    """A frozen pydantic model that rejects unknown keys, NaN and infinities (``.nan``,
    ``.inf``, ``1e309``), and booleans where a number is expected (``duration_s: true``)."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=False, allow_inf_nan=False)

    @field_validator("*", mode="before")
    @classmethod
    def _no_boolean_numbers(cls, value: Any, info: ValidationInfo) -> Any:
        if isinstance(value, bool) and info.field_name is not None:
            field = cls.model_fields.get(info.field_name)
            if field is not None and _numeric(field.annotation):
                raise ValueError("expected a number, not a boolean")
        return value


def _numeric(annotation: Any) -> bool:
    """Whether a field's type is a number (or a number or None) and not also a boolean."""
    if annotation in (int, float):
        return True
    origin = typing.get_origin(annotation)
    if origin in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(annotation) if a is not type(None)]
        return bool(args) and all(_numeric(a) for a in args) and bool not in args
    if origin is typing.Annotated:
        return _numeric(typing.get_args(annotation)[0])
    return False


class TurnDirection(StrEnum):
    """Which way a commanded turn goes."""

    SHORTEST = "shortest"
    LEFT = "left"
    RIGHT = "right"
