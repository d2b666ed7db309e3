"""Grounding through an OpenAI-compatible chat-completions endpoint, off unless configured.

The request is POST {base_url}/chat/completions with {"model", "messages", "temperature": 0,
"response_format": {"type": "json_object"}} and, where an API key is set, "Authorization: Bearer KEY". The user
message lists the instruction and the objects (name, description, attributes); the model is asked for TiPToP's
JSON: {"objects": [{"label": name, "box_2d": [ymin, xmin, ymax, xmax]}, ...], "predicates": [{"name": "on",
"args": [obj, support]}, ...]} (boxes are optional here: the objects are already named). The answer is checked
(JSON, schema, every argument a known object or "table", no On(a, a), one support per object) and returned as the
rule-based grounder's Grounding, source "llm".

Configuration: LLMConfig, or the environment: TIPTOP_LLM_BASE_URL (e.g. http://127.0.0.1:8000/v1),
TIPTOP_LLM_MODEL, TIPTOP_LLM_API_KEY (optional), TIPTOP_LLM_TIMEOUT [s] (optional, default 30). Without a base URL
and a model, `llm_grounder_from_env()` is None and callers use grounder.ground. Standard library only.
"""

from __future__ import annotations

import dataclasses
import http.client
import json
import os
import urllib.error
import urllib.request
from collections.abc import Mapping

from tiptop_warp.perception.grounding.grounder import TABLE, Grounding, GroundingError
from tiptop_warp.perception.types import Attributes
from tiptop_warp.types import GoalAtom


class LLMResponseError(GroundingError):
    """The endpoint answered, but not with a usable goal: the message quotes the problem."""


class LLMUnavailableError(GroundingError):
    """The endpoint could not be reached, failed (HTTP error) or did not answer within the timeout."""


SYSTEM_PROMPT = (
    "You turn a robot instruction into a goal over the objects on a table. Answer with one JSON object only: "
    '{"objects": [{"label": NAME, "box_2d": [ymin, xmin, ymax, xmax]}], "predicates": [{"name": "on", '
    '"args": [OBJECT, SUPPORT]}]}. Labels and args must be object names exactly as listed, or "table". '
    "box_2d is optional. One predicate per object that must move; objects not named stay where they are. "
    "Never put an object on itself."
)


@dataclasses.dataclass(frozen=True)
class LLMConfig:
    """base_url: up to the API root ("http://host:port/v1"); model: the model name; api_key: "" for none;
    timeout_s: the whole request's socket timeout [s]."""

    base_url: str
    model: str
    api_key: str = ""
    timeout_s: float = 30.0

    def __post_init__(self):
        if not self.base_url.startswith(("http://", "https://")):
            raise GroundingError(f"LLM base_url must start with http:// or https://, got {self.base_url!r}")
        if not self.model:
            raise GroundingError("LLM model name is empty")
        if not self.timeout_s > 0:
            raise GroundingError(f"LLM timeout_s must be > 0, got {self.timeout_s!r}")

    @property
    def url(self) -> str:
        return self.base_url.rstrip("/") + "/chat/completions"


def _object_entry(name: str, a: Attributes) -> dict:
    return {"name": name, "description": a.describe(), "colour": a.colour, "shape": a.shape,
            "container": a.container, "category": a.category, "extents_m": [round(float(e), 4) for e in a.extents],
            "height_m": round(float(a.height), 4), "volume_m3": float(f"{a.volume:.4g}")}


def _quote(text: str, n: int = 200) -> str:
    return repr(text if len(text) <= n else text[: n - 3] + "...")


class LLMGrounder:
    """ground(instruction, objects) through the configured endpoint; same contract as grounder.ground."""

    def __init__(self, config: LLMConfig):
        self.config = config

    def request_body(self, instruction: str, objects: Mapping[str, Attributes]) -> dict:
        user = json.dumps({"instruction": instruction,
                           "objects": [_object_entry(n, objects[n]) for n in sorted(objects)]})
        return {"model": self.config.model, "temperature": 0, "response_format": {"type": "json_object"},
                "messages": [{"role": "system", "content": SYSTEM_PROMPT}, {"role": "user", "content": user}]}

    def _post(self, body: dict) -> bytes:
        url = self.config.url
        headers = {"Content-Type": "application/json"}
        if self.config.api_key:
            headers["Authorization"] = f"Bearer {self.config.api_key}"
        req = urllib.request.Request(url, data=json.dumps(body).encode(), headers=headers, method="POST")
        try:
            with urllib.request.urlopen(req, timeout=self.config.timeout_s) as resp:
                return resp.read()
        except urllib.error.HTTPError as e:
            raise LLMUnavailableError(f"LLM endpoint {url} answered HTTP {e.code} {e.reason}") from e
        except TimeoutError as e:
            raise LLMUnavailableError(f"LLM endpoint {url} did not answer within {self.config.timeout_s:g} s") from e
        except (urllib.error.URLError, http.client.HTTPException, OSError) as e:
            reason = getattr(e, "reason", e)
            if isinstance(reason, TimeoutError):
                raise LLMUnavailableError(
                    f"LLM endpoint {url} did not answer within {self.config.timeout_s:g} s") from e
            raise LLMUnavailableError(f"LLM endpoint {url} is unreachable: {reason}") from e

    def ground(self, instruction: str, objects: Mapping[str, Attributes]) -> Grounding:
        if not objects:
            raise GroundingError(f"cannot ground {instruction!r}: there are no objects")
        raw = self._post(self.request_body(instruction, objects))
        return parse_response(raw, objects)


def _content(raw: bytes) -> str:
    try:
        envelope = json.loads(raw)
        content = envelope["choices"][0]["message"]["content"]
    except (ValueError, KeyError, IndexError, TypeError) as e:
        raise LLMResponseError(f"LLM answer is not a chat completion (choices[0].message.content): "
                               f"{_quote(raw.decode(errors='replace'))}") from e
    if not isinstance(content, str):
        raise LLMResponseError(f"LLM message content is not a string: {_quote(repr(content))}")
    text = content.strip()
    if text.startswith("```"):  # a fenced block despite response_format
        text = text.strip("`").removeprefix("json").strip()
    return text


def parse_response(raw: bytes, objects: Mapping[str, Attributes]) -> Grounding:
    """Validate a chat-completion answer (bytes of the HTTP body) and turn it into a Grounding."""
    text = _content(raw)
    try:
        answer = json.loads(text)
    except ValueError as e:
        raise LLMResponseError(f"LLM answer is not valid JSON ({e}): {_quote(text)}") from e
    if not isinstance(answer, dict) or not isinstance(answer.get("predicates"), list):
        raise LLMResponseError(f"LLM answer has no list 'predicates': {_quote(text)}")
    labels = answer.get("objects", [])
    if not isinstance(labels, list):
        raise LLMResponseError(f"LLM answer's 'objects' is not a list: {_quote(text)}")
    for entry in labels:
        label = entry.get("label") if isinstance(entry, dict) else None
        if label not in objects and label != TABLE:
            raise LLMResponseError(f"LLM answer names an unknown object {label!r} in 'objects'; known: "
                                   f"{', '.join(sorted(objects))}")
        box = entry.get("box_2d")
        if box is not None and not (isinstance(box, list) and len(box) == 4
                                    and all(isinstance(v, (int, float)) for v in box)):
            raise LLMResponseError(f"LLM answer's box_2d of {label!r} is not [ymin, xmin, ymax, xmax]: {box!r}")
    goal: dict[str, str] = {}
    for p in answer["predicates"]:
        if not isinstance(p, dict) or not isinstance(p.get("name"), str) or not isinstance(p.get("args"), list):
            raise LLMResponseError(f"LLM predicate is not {{'name': str, 'args': [...]}}: {_quote(repr(p))}")
        if p["name"].lower() != "on":
            raise LLMResponseError(f"LLM predicate {p['name']!r} is not supported (only 'on')")
        if len(p["args"]) != 2 or not all(isinstance(a, str) for a in p["args"]):
            raise LLMResponseError(f"LLM predicate on needs 2 names, got {p['args']!r}")
        obj, sup = p["args"]
        for a in (obj, sup):
            if a not in objects and a != TABLE:
                raise LLMResponseError(f"LLM predicate on({obj}, {sup}) names an unknown object {a!r}; known: "
                                       f"{', '.join(sorted(objects))} and {TABLE!r}")
        if obj == TABLE:
            raise LLMResponseError(f"LLM predicate on({obj}, {sup}) moves the table")
        if obj == sup:
            raise LLMResponseError(f"LLM predicate on({obj}, {sup}) puts an object on itself")
        if goal.get(obj, sup) != sup:
            raise LLMResponseError(f"LLM answer puts {obj} on both {goal[obj]} and {sup}")
        goal[obj] = sup
    if not goal:
        raise LLMResponseError(f"LLM answer has no predicates: {_quote(text)}")
    atoms = tuple(GoalAtom(o, s) for o, s in goal.items())
    keep = tuple(n for n in sorted(objects) if n not in goal)
    return Grounding(atoms, keep, tuple(f"llm: {a}" for a in atoms), source="llm")


def llm_grounder_from_env(environ: Mapping[str, str] | None = None) -> LLMGrounder | None:
    """An LLMGrounder from TIPTOP_LLM_BASE_URL / _MODEL / _API_KEY / _TIMEOUT, or None when the base URL or the
    model is unset (the rule-based grounder is then the one to use)."""
    env = os.environ if environ is None else environ
    base, model = env.get("TIPTOP_LLM_BASE_URL", "").strip(), env.get("TIPTOP_LLM_MODEL", "").strip()
    if not base or not model:
        return None
    timeout = env.get("TIPTOP_LLM_TIMEOUT", "").strip()
    try:
        timeout_s = float(timeout) if timeout else 30.0
    except ValueError:
        raise GroundingError(f"TIPTOP_LLM_TIMEOUT must be a number of seconds, got {timeout!r}") from None
    return LLMGrounder(LLMConfig(base, model, env.get("TIPTOP_LLM_API_KEY", ""), timeout_s))
