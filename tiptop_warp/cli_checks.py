"""Checks of `tiptop-warp` arguments that run before any work: output paths writable, numbers in range, the Warp
device known, `--option NAME=VALUE` pairs parsed. Each failure is an InputError naming the option."""

from __future__ import annotations

import errno
import os

from tiptop_warp.errors import InputError, short
from tiptop_warp.planning.motion.options import MAX_MARGIN, MAX_SEED, MAX_TIME_BUDGET, check_int, check_number


def check_writable(path: str, option: str) -> None:
    """InputError unless a file can be written at `path` (missing parent folders are created, as the writers
    would; an existing file is opened for appending and left as it was; a new one is created and removed)."""
    if not isinstance(path, str) or not path:
        raise InputError(f"{option}: an output path is needed, got {short(path)}")
    if os.path.isdir(path):
        raise InputError(f"{option}: {path} is a folder, not a file")
    try:
        parent = os.path.dirname(os.path.abspath(path))
        os.makedirs(parent, exist_ok=True)
        if os.path.exists(path):
            with open(path, "ab"):
                pass
        else:
            with open(path, "xb"):
                pass
            os.remove(path)
    except OSError as e:
        why = e.strerror or errno.errorcode.get(e.errno or 0, type(e).__name__)
        raise InputError(f"{option}: cannot write {path} ({why})") from None


def check_seed(value, option: str = "--seed") -> int:
    """The seed if it is an integer in 0 .. 2**32 - 1 (NumPy and the kernels take no negative seed)."""
    return check_int(option, value, least=0, most=MAX_SEED)


def check_limit(value) -> int | None:
    """--limit N: None (all problems) or an integer >= 1."""
    return None if value is None else check_int("--limit", value, least=1)


def check_time_budget(value) -> float:
    """--time-budget S: a finite number of seconds > 0."""
    return check_number("--time-budget", value, positive=True, most=MAX_TIME_BUDGET, unit="s")


def check_margin(value) -> float:
    """--margin M: a finite clearance >= 0 [m]."""
    return check_number("--margin", value, least=0.0, most=MAX_MARGIN, unit="m")


def check_device(device: str) -> str:
    """The Warp device name if Warp knows it on this machine (e.g. "cpu", "cuda", "cuda:0")."""
    import warp as wp

    try:
        wp.get_device(device)
    except (ValueError, RuntimeError) as e:
        raise InputError(f"--device: {short(device)} is not a Warp device here ({str(e)[:80]})") from None
    return device


def planner_options(pairs: list[str] | None) -> dict:
    """--option NAME=VALUE pairs as a dict (values read as YAML scalars: 0.3, 12, true, retry); InputError for a
    pair without "=", a value that is no YAML scalar, or a name given twice. Values are checked against the
    planner's rules later (options.check_planner_options), before any problem is planned."""
    import yaml

    options = {}
    for pair in pairs or []:
        name, sep, value = pair.partition("=")
        name = name.strip()
        if not sep or not name:
            raise InputError(f"--option wants NAME=VALUE, got {short(pair)}")
        if name in options:
            raise InputError(f"--option {name} is given twice")
        try:
            parsed = yaml.safe_load(value)
        except yaml.YAMLError:
            raise InputError(f"--option {name}: cannot read {short(value)} as a value") from None
        if isinstance(parsed, (dict, list)):
            raise InputError(f"--option {name}: wants a single value, got {short(value)}")
        options[name] = parsed
    return options
