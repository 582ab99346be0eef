"""The reproduction scorecard: claims checked by the chapters, collected.

A chapter notebook records each claim of the paper it checks with
:func:`claim`, right after the assertions that check it.  ``claim`` prints one
line in a fixed format; because the notebooks are executed under strict nbval
and at every book build, a stored line can only be there if the check ran and
passed.  :func:`collect` reads those lines back from the notebooks' stored
outputs, so the scorecard page (``book/reproduction.ipynb``) is generated from
what was actually checked and cannot drift from it.
"""
from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path

__all__ = ["claim", "collect", "Claim", "VERDICTS", "METHODS"]

VERDICTS = ("reproduced", "corrected", "refuted", "open")
METHODS = ("symbolic", "numerical", "symbolic+numerical")
_PREFIX = "CLAIM"
_PATTERN = re.compile(r"^CLAIM \[(?P<label>[^\]]+)\] (?P<verdict>\w+) \((?P<how>[\w+]+)\): (?P<text>.*)$")


@dataclass(frozen=True)
class Claim:
    """One row of the scorecard."""

    label: str      # the paper's equation/figure label or a short name
    verdict: str    # reproduced / corrected / refuted / open
    how: str        # symbolic / numerical / symbolic+numerical
    text: str       # the claim, and what was found
    chapter: str = ""   # notebook stem it was recorded in


def claim(label: str, verdict: str, how: str, text: str, checked: bool) -> Claim:
    """Record that the claim ``label`` was checked, with ``verdict``.

    ``checked`` must be the (already asserted) outcome of the check that
    supports the verdict; a ``False`` raises ``AssertionError``, so a claim can
    never be recorded for a check that failed.  Prints one line of the form
    ``CLAIM [label] verdict (how): text``.
    """
    if verdict not in VERDICTS:
        raise ValueError(f"verdict must be one of {VERDICTS}, got {verdict!r}")
    if how not in METHODS:
        raise ValueError(f"how must be one of {METHODS}, got {how!r}")
    if "\n" in text or "]" in label:
        raise ValueError("label must not contain ']' and text must be one line")
    if not checked:
        raise AssertionError(f"the check behind claim {label!r} failed")
    print(f"{_PREFIX} [{label}] {verdict} ({how}): {text}")
    return Claim(label, verdict, how, text)


def collect(book_dir) -> list[Claim]:
    """All claims recorded in the stored outputs of the notebooks in
    ``book_dir``, in file-name order then cell order."""
    rows = []
    for path in sorted(Path(book_dir).glob("*.ipynb")):
        nb = json.loads(path.read_text(encoding="utf-8"))
        for cell in nb.get("cells", []):
            for out in cell.get("outputs", []):
                if out.get("output_type") != "stream":
                    continue
                text = out.get("text", "")
                text = "".join(text) if isinstance(text, list) else text
                for line in text.splitlines():
                    m = _PATTERN.match(line)
                    if m:
                        rows.append(Claim(m["label"], m["verdict"], m["how"], m["text"], path.stem))
    return rows
