"""Reading problem files: YAML with line numbers and duplicate-key checks, and typed field readers whose errors
name the file and the field path ("stack_3.yaml: objects[2].size: ...").

PyYAML reads YAML 1.1, in which `1e-3` (no dot) is a string; the loader here also reads it as a number, as
YAML 1.2 does (YAML 1.2 spec, section 10.2.1.4 "Floating Point").
"""

from __future__ import annotations

import difflib
import re

import numpy as np
import yaml

from tiptop_warp.errors import TiptopError, short

VERSION = 1  # the problem-file format version this reader reads and writes


class ProblemFileError(TiptopError, ValueError):
    """A problem file (or dict) is malformed: the message names the file and the field path."""


class _Loader(yaml.SafeLoader):
    """SafeLoader that rejects a key given twice in one mapping and reads 1e-3 as a float."""

    def construct_mapping(self, node, deep=False):
        seen = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            try:
                duplicate = key in seen
            except TypeError:  # an unhashable key: SafeLoader names it below
                break
            if duplicate:
                raise yaml.constructor.ConstructorError(None, None, f"key {short(key)} appears twice in one mapping",
                                                        key_node.start_mark)
            seen.add(key)
        return super().construct_mapping(node, deep)


_Loader.yaml_implicit_resolvers = {k: list(v) for k, v in yaml.SafeLoader.yaml_implicit_resolvers.items()}
_EXPONENT_FLOAT = re.compile(r"^[-+]?([0-9]+(\.[0-9]*)?|\.[0-9]+)[eE][-+]?[0-9]+$")
_Loader.add_implicit_resolver("tag:yaml.org,2002:float", _EXPONENT_FLOAT, list("-+0123456789."))


def parse_yaml(text: str, where: str):
    """The YAML document in `text`; ProblemFileError with the line and column of a syntax error."""
    try:
        return yaml.load(text, Loader=_Loader)  # noqa: S506 - _Loader is a SafeLoader
    except yaml.MarkedYAMLError as e:
        mark = e.problem_mark or e.context_mark
        at = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        raise ProblemFileError(f"{where}: not valid YAML{at}: {e.problem or e.context}") from None
    except yaml.YAMLError as e:
        raise ProblemFileError(f"{where}: not valid YAML ({str(e)[:200]})") from None
    except RecursionError:
        raise ProblemFileError(f"{where}: nested too deeply") from None


def mapping(value, where: str, *, required: tuple[str, ...], optional: tuple[str, ...]) -> dict:
    """`value`, checked to be a mapping with every `required` key and no key outside required + optional."""
    if not isinstance(value, dict):
        raise ProblemFileError(f"{where}: expected a mapping, got {type(value).__name__} {short(value)}")
    known = (*required, *optional)
    for key in value:
        if not isinstance(key, str) or key not in known:
            close = difflib.get_close_matches(str(key), known, n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            raise ProblemFileError(f"{where}: unknown key {short(key)}{hint}; known keys: {', '.join(known)}")
    missing = [k for k in required if k not in value]
    if missing:
        raise ProblemFileError(f"{where}: missing key{'s' if len(missing) > 1 else ''} {', '.join(missing)}; "
                               f"required keys: {', '.join(required)}")
    return value


def number(value, where: str) -> float:
    """A finite number (not a bool or a string)."""
    ok = isinstance(value, (int, float)) and not isinstance(value, bool)
    try:
        x = float(value) if ok else float("nan")
    except OverflowError:  # an int beyond float range
        x, ok = float("inf"), True
    if not ok:
        raise ProblemFileError(f"{where}: expected a number, got {type(value).__name__} {short(value)}")
    if not np.isfinite(x):
        raise ProblemFileError(f"{where}: expected a finite number, got {short(value)}")
    return x


def numbers(value, n: int, where: str, what: str = "") -> tuple[float, ...]:
    """A list of exactly `n` finite numbers; `what` describes them in the error ("[x, y, z] in metres")."""
    what = f" {what}" if what else ""
    if not isinstance(value, (list, tuple)):
        raise ProblemFileError(f"{where}: expected a list of {n} numbers{what}, got {type(value).__name__} "
                               f"{short(value)}")
    if len(value) != n:
        raise ProblemFileError(f"{where}: expected {n} numbers{what}, got {len(value)}")
    return tuple(number(v, f"{where}[{i}]") for i, v in enumerate(value))


def string(value, where: str, *, optional: bool = False) -> str | None:
    """A non-empty string (None allowed when `optional`)."""
    if value is None and optional:
        return None
    if not isinstance(value, str) or not value:
        hint = (" (quote names like yes, no, on, off, null: YAML reads them as other types)"
                if value is None or isinstance(value, bool) else "")
        raise ProblemFileError(f"{where}: expected a non-empty string, got {type(value).__name__} "
                               f"{short(value)}{hint}")
    return value


def boolean(value, where: str) -> bool:
    """true or false."""
    if not isinstance(value, bool):
        raise ProblemFileError(f"{where}: expected true or false, got {type(value).__name__} {short(value)}")
    return value
