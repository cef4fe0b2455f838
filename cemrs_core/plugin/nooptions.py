"""The options model of a plugin that takes none (imported only when options are used)."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict


class NoOptions(BaseModel):
    """For a plugin that takes no options."""

    model_config = ConfigDict(extra="forbid")
