"""Base of every scenario model: strict (unknown keys rejected), frozen; shared enums."""

from enum import StrEnum

from pydantic import BaseModel, ConfigDict


class StrictModel(BaseModel):
    """A frozen pydantic model that rejects unknown keys."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=False)


class TurnDirection(StrEnum):
    """Which way a commanded turn goes."""

    SHORTEST = "shortest"
    LEFT = "left"
    RIGHT = "right"
