"""Scoring of story answers: the benchmarks' answer normalisation and accuracy breakdowns.

Both benchmark READMEs compare answers after lower-casing, trimming, dropping a final ``.``
and a leading ``the ``, and turning spaces and hyphens into ``_``; :func:`normalize` does
exactly that. :func:`accuracy_by` counts correct answers per value of one label.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

__all__ = ["accuracy_by", "format_breakdown", "is_correct", "normalize"]


def normalize(answer: str) -> str:
    """The scorers' normal form of an answer.

    >>> normalize(" The Green-Bucket. ")
    'green_bucket'
    """
    text = answer.strip().lower()
    if text.endswith("."):
        text = text[:-1].rstrip()
    if text.startswith("the "):
        text = text[4:].lstrip()
    return text.replace(" ", "_").replace("-", "_")


def is_correct(predicted: str | None, gold: str) -> bool:
    """Whether a prediction equals the gold answer after normalisation (no answer: wrong)."""
    return predicted is not None and normalize(predicted) == normalize(gold)


def accuracy_by(rows: Iterable[tuple[Mapping[str, str], bool]], key: str
                ) -> dict[str, tuple[int, int]]:
    """``{label value: (correct, total)}`` over rows of ``(labels, correct)``, sorted by value.

    >>> accuracy_by([({"order": "1"}, True), ({"order": "1"}, False)], "order")
    {'1': (1, 2)}
    """
    counts: dict[str, list[int]] = {}
    for labels, correct in rows:
        cell = counts.setdefault(labels.get(key, "?"), [0, 0])
        cell[0] += int(correct)
        cell[1] += 1
    return {value: (c[0], c[1]) for value, c in sorted(counts.items())}


def format_breakdown(title: str, table: Mapping[str, tuple[int, int]]) -> list[str]:
    """Lines ``  <value>  <correct>/<total>  <percent>`` under a title line.

    >>> format_breakdown("order", {"1": (1, 2)})
    ['by order:', '  1                            1/2      50.00 %']
    """
    lines = [f"by {title}:"]
    for value, (correct, total) in table.items():
        share = 100.0 * correct / total if total else 0.0
        lines.append(f"  {value:<24} {correct:>5}/{total:<5} {share:6.2f} %")
    return lines
