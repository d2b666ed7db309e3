"""The instruction -> goal atoms over the perceived objects: attributes, a rule-based grounder, an LLM adapter."""

from __future__ import annotations

from collections.abc import Mapping

from tiptop_warp.perception.grounding.attributes import colour_name, describe
from tiptop_warp.perception.grounding.grounder import (
    AmbiguousReferenceError,
    Grounding,
    GroundingError,
    NotEnoughObjectsError,
    UnknownReferenceError,
    ground,
)
from tiptop_warp.perception.grounding.llm import (
    LLMConfig,
    LLMGrounder,
    LLMResponseError,
    LLMUnavailableError,
    llm_grounder_from_env,
)
from tiptop_warp.perception.types import Attributes

__all__ = ["AmbiguousReferenceError", "Grounding", "GroundingError", "LLMConfig", "LLMGrounder", "LLMResponseError",
           "LLMUnavailableError", "NotEnoughObjectsError", "UnknownReferenceError", "colour_name", "describe",
           "ground", "ground_instruction", "llm_grounder_from_env"]


def ground_instruction(instruction: str, objects: Mapping[str, Attributes], llm: LLMGrounder | None = None,
                       ) -> Grounding:
    """Ground with `llm` if given, else with the environment's LLM (llm_grounder_from_env) if configured, else
    with the rule-based grounder. An LLM's errors propagate (no silent fallback: the caller chose the LLM)."""
    grounder = llm or llm_grounder_from_env()
    return grounder.ground(instruction, objects) if grounder is not None else ground(instruction, objects)
