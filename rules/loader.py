"""Load, validate and assemble rule files: the core rule base, scenario rules, user rules.

Rule files are parsed once into clingo ASTs (cached for the core files, which are
package data found through :mod:`importlib.resources`). A syntax error is reported as
``FILE:LINE: message``; a ``#script`` block is refused unless explicitly allowed.
"""

from __future__ import annotations

import functools
import logging
import re
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import clingo
import clingo.ast as cast

from kb.errors import RuleFileError

__all__ = ["CORE_FILES", "RuleFile", "core_rules", "load_rule_file", "parse_rule_text",
           "scenario_rule_path"]

log = logging.getLogger(__name__)

#: The core rule base, in dependency order.
CORE_FILES: tuple[str, ...] = (
    "world.lp", "perception.lp", "communication.lp", "belief.lp", "false_belief.lp", "helping.lp",
)


@dataclass(frozen=True, slots=True)
class RuleFile:
    """A parsed rule file: its name (for messages) and its statements."""

    name: str
    statements: tuple[cast.AST, ...]
    text: str = ""


def _parse(text: str, name: str, allow_scripts: bool) -> RuleFile:
    statements: list[cast.AST] = []
    errors: list[str] = []

    def on_message(_code: clingo.MessageCode, msg: str) -> None:
        errors.append(msg)

    try:
        cast.parse_string(text, statements.append, logger=on_message, message_limit=5)
    except RuntimeError:
        raise RuleFileError(_error_line(name, errors)) from None
    for stm in statements:
        if stm.ast_type == cast.ASTType.Script and not allow_scripts:
            line = stm.location.begin.line
            raise RuleFileError(
                f"{name}:{line}: contains a #script block; refused (pass --allow-scripts to run it)")
    return RuleFile(name=name, statements=tuple(statements), text=text)


def _error_line(name: str, errors: list[str]) -> str:
    for msg in errors:
        m = re.search(r"<string>:(\d+):(\d+)(?:-[\d:]+)?: (?:error: )?(.*)", msg)
        if m:
            return f"{name}:{m.group(1)}: clingo: {m.group(3).strip()}"
    return f"{name}: clingo: {(errors[0] if errors else 'parse error').strip()}"


def load_rule_file(path: str | Path, *, allow_scripts: bool = False) -> RuleFile:
    """Read and parse a user's rule file.

    Raises :class:`RuleFileError` naming the file (and line) when it is missing, not
    text, does not parse, or holds a ``#script`` block without ``allow_scripts``.
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise RuleFileError(f"{path}: no such rule file") from None
    except (OSError, UnicodeDecodeError) as err:
        raise RuleFileError(f"{path}: cannot read rule file ({err})") from err
    return _parse(text, str(path), allow_scripts)


def parse_rule_text(text: str, name: str, *, allow_scripts: bool = False) -> RuleFile:
    """Parse rule text kept elsewhere (e.g. in a saved KB), with the same checks as files."""
    return _parse(text, name, allow_scripts)


@functools.cache
def core_rules() -> tuple[RuleFile, ...]:
    """The parsed core rule base (cached: parsed once per process)."""
    base = resources.files("rules")
    return tuple(_parse(base.joinpath(n).read_text(encoding="utf-8"), f"rules/{n}", False)
                 for n in CORE_FILES)


def scenario_rule_path(name: str) -> Path:
    """Path of a shipped scenario rule file, e.g. ``scenario_rule_path("tomi")``."""
    path = Path(str(resources.files("rules").joinpath("scenarios", f"{name}.lp")))
    if not path.is_file():
        raise RuleFileError(f"rules/scenarios/{name}.lp: no such scenario rule file")
    return path
