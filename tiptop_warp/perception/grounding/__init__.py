"""The instruction -> goal atoms over the perceived objects: attributes, a rule-based grounder, an LLM adapter."""
