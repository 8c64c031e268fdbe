"""The one exception hierarchy of beliefkb.

Every user-facing failure is a subclass of :class:`BeliefKBError`. The CLI catches
this base class alone, prints ``str(err)`` as one line on stderr and exits with
status 2; anything else is a bug and keeps its traceback.

A message says *where* (``FILE:LINE``, a field path or a query column), then *what
was found*, then *what was expected or how to fix it*.
"""

from __future__ import annotations

import difflib

__all__ = [
    "BeliefKBError",
    "IdentityResolutionError",
    "InconsistentRulesError",
    "PerceptionInputError",
    "QuerySyntaxError",
    "RuleFileError",
    "ScenarioError",
    "SolveTimeoutError",
    "UnknownEntityError",
    "did_you_mean",
]


class BeliefKBError(Exception):
    """Base class of every error caused by user input (exit status 2)."""


class ScenarioError(BeliefKBError):
    """A scenario, story or KB file is malformed or refers to unknown names."""


class QuerySyntaxError(BeliefKBError):
    """A query does not parse; the message names the column."""


class UnknownEntityError(BeliefKBError):
    """A query or event names an agent, object, place or room that does not exist."""


class RuleFileError(BeliefKBError):
    """A rule file is missing, does not parse, or holds a refused ``#script`` block."""


class InconsistentRulesError(BeliefKBError):
    """The assembled program has no answer set."""


class SolveTimeoutError(BeliefKBError):
    """Grounding or solving did not finish within the configured time limit."""


class IdentityResolutionError(BeliefKBError):
    """The assignment problem of the fusion step has no feasible solution."""


class PerceptionInputError(BeliefKBError):
    """A video, image folder, detection or calibration file is unusable."""


def did_you_mean(name: str, known: list[str] | set[str], kind: str) -> str:
    """Return ``"unknown <kind> 'x'; known <kind>s: a, b (did you mean 'a'?)"``.

    >>> did_you_mean("sallly", ["anne", "sally"], "agent")
    "unknown agent 'sallly'; known agents: anne, sally (did you mean 'sally'?)"
    """
    names = sorted(known)
    shown = ", ".join(names[:20]) + (", ..." if len(names) > 20 else "")
    msg = f"unknown {kind} '{name}'; known {kind}s: {shown or '(none)'}"
    close = difflib.get_close_matches(name, names, n=1)
    if close:
        msg += f" (did you mean '{close[0]}'?)"
    return msg
