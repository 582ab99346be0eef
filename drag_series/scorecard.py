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

__all__ = ["claim", "collect", "bound", "Claim", "VERDICTS", "METHODS", "ERRATA", "ERRATA_KINDS",
           "errata_counts", "errata_summary"]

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


def claim(label: str, verdict: str, how: str, text: str, checked: bool) -> None:
    """Record that the claim ``label`` was checked, with ``verdict``.

    ``checked`` must be the (already asserted) outcome of the check that
    supports the verdict; a ``False`` raises ``AssertionError``, so a claim can
    never be recorded for a check that failed.  Prints one line of the form
    ``CLAIM [label] verdict (how): text``, and returns nothing (so that a
    notebook cell ending in a claim shows only that line).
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


def bound(x) -> str:
    """``"<= 1e-13"``: the next power of ten at or above ``|x|`` (``x`` a number
    or array; its largest magnitude is used).

    For printing errors that sit at rounding level: their last digits may
    differ between machines (vectorized ``exp``/``sin`` differ in the last
    ulp), while the decade they fall in does not, so a stored notebook output
    stays reproducible under strict nbval.
    """
    import numpy as np
    m = float(np.max(np.abs(np.asarray(x, dtype=float))))
    if not np.isfinite(m):
        raise ValueError(f"x must be finite, got {x!r}")
    if m == 0:
        return "= 0"
    return f"<= {10.0 ** np.ceil(np.log10(m)):.0e}"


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


#: Every numbered result, figure and named unnumbered formula of the paper,
#: with the chapter expected to check it.  The scorecard page lists each with
#: the claims recorded for it, so an item nobody checked is visible as such.
PAPER_ITEMS = [
    ("eq:abstractodesimple", "triangular system dX/dt + P X = Q", "reduction_principle"),
    ("eq:abstractodesimplesol", "variation of parameters for known P, Q", "reduction_principle"),
    ("eq:abstractodetoughcomp1", "formal solution of the first component", "reduction_principle"),
    ("eq:abstractodedefphi", "resolvent phi = exp(int P)", "reduction_principle"),
    ("eq:abstractodeconstruction", "the maps f_i", "reduction_principle"),
    ("eq:abstractodetoughsol", "X = f(phi)", "reduction_principle"),
    ("eq:abstractodefinal", "the resolvent equation", "reduction_principle"),
    ("eq:basicproblemodevec", "equations of motion, quadratic drag", "quadratic_drag"),
    ("eq:basicproblemreducew", "Parker's resolvent equation for w", "parker_dominici"),
    ("eq:basicproblemreducephi", "resolvent equation for Phi", "quadratic_drag"),
    ("eq:basicproblempowerseriesphi", "recursion for the coefficients a_j", "quadratic_drag"),
    ("eq:Phiterms", "printed a_0..a_4", "quadratic_drag"),
    ("eq:u_x-terms, eq:u_y-terms", "velocity as a ratio of series", "quadratic_drag"),
    ("Parker remark", "w = (g Phi - uy0)/ux0", "parker_dominici"),
    ("eq:parkermess", "Parker's first integral and implicit solution", "parker_dominici"),
    ("Dominici", "nested-derivative series for Phi", "parker_dominici"),
    ("eq:bernoullimesspre1", "tan theta = (uy0 - g Phi)/ux0", "hodograph"),
    ("eq:bernoullimesspre2", "speed in terms of Phi, phi", "hodograph"),
    ("eq:phasetransform", "Phi'' = phi dphi/dPhi", "hodograph"),
    ("Bernoulli equation", "du/dtheta = u tan theta + alpha u^3/(g cos theta)", "hodograph"),
    ("eq:Energy_mass", "integral of motion", "integral_of_motion"),
    ("eq:didion1860", "Didion's form of the integral", "integral_of_motion"),
    ("Hamiltonian", "q = Phi, p = mu_p phi, Hamilton's equations", "integral_of_motion"),
    ("eq:Parker", "flat-trajectory velocity", "limiting_cases"),
    ("Parker footnote", "validity conditions of the flat solution", "limiting_cases"),
    ("eq:quasi-horizontal", "flat trajectory y(x)", "limiting_cases"),
    ("eq:tsuboiux", "Tsuboi's weak-drag u_x", "limiting_cases"),
    ("eq:tsuboiuy", "Tsuboi's weak-drag u_y", "limiting_cases"),
    ("fig:ProjMQuadDrag2", "Figure 1", "quadratic_drag"),
    ("fig:ProjMQuadDrag60Grad", "Figure 2", "quadratic_drag"),
    ("fig:ProjMQuadDrag60GradPhi", "Figure 3", "quadratic_drag"),
    ("sec:num_illustr", "no problems of convergence; higher orders more accurate", "convergence"),
    ("eq:gendrag", "power-law plus linear drag", "power_linear_drag"),
    ("eq:gendragsolformx, eq:gendragsolformy", "velocity from the resolvent", "power_linear_drag"),
    ("eq:gendragpowerseriessol", "recursion and printed b_0..b_3", "power_linear_drag"),
    ("pure and mixed terms", "mixed terms appear from the third order on", "power_linear_drag"),
    ("non-superposition", "the solution is not the sum of the single-law solutions", "power_linear_drag"),
    ("Stokes limit", "alpha = 0 gives the closed-form Stokes solution", "power_linear_drag"),
    ("Schiller-Naumann", "the sphere's correlation as a special case", "power_linear_drag"),
    ("eq:velprofuxcomp, eq:velprofuycomp", "relative-velocity system in shear flow", "shear_flow"),
    ("eq:defpsi", "Psi and its initial conditions", "shear_flow"),
    ("eq:velprofred", "resolvent equation for Psi and printed c_0..c_4", "shear_flow"),
    ("eq:chareq", "characteristic equation and its roots", "shear_flow"),
    ("fig:ProjMVelProfPhasePlot1", "phase plot of Psi", "shear_flow"),
    ("fig:ProjMVelProfExample", "trajectories in shear flow", "shear_flow"),
    ("convergence radius", "left open by the paper", "convergence"),
    ("particular solutions", "Psi = C exp(lambda t) with C 'an arbitrary constant'", "errata"),
    ("Conclusions", "exact explicit solution; good behaviour demonstrated by partial sums", "errata"),
    ("shear torque remark", "extension of the body negligible compared to the velocity gradient", "errata"),
    ("weak drag: alpha small", "alpha may be taken to be small", "errata"),
]

#: The sections of the errata page, in order: (kind, heading, (singular, plural)
#: of the noun the pages count the items of that kind with).
ERRATA_KINDS = (
    ("formula", "Misprinted formulas", ("misprinted formula", "misprinted formulas")),
    ("statement", "Statements that do not hold as made",
     ("statement that does not hold as made", "statements that do not hold as made")),
    ("caption", "Figure captions", ("figure caption", "figure captions")),
    ("dimension", "Dimensional statements",
     ("dimensionally inconsistent statement", "dimensionally inconsistent statements")),
    ("minor", "Minor points", ("minor point", "minor points")),
)

#: Every item of the errata page (book/errata.ipynb), in its order: (kind, title).
#: The page's numbered headings, the scorecard page and the landing page
#: (book/index.md) count these; tests/test_errata.py checks that all three agree.
ERRATA = [
    ("formula", "Parker's first integral and `eq:parkermess`: a sign"),
    ("formula", "Didion's integral of motion `eq:didion1860`: sign and factors"),
    ("formula", "Weak drag `eq:tsuboiux`: a factor 1/2"),
    ("formula", "Validity of the flat-trajectory solution (footnote in \"Flat trajectories\")"),
    ("formula", "The Schiller-Naumann footnote to `eq:gendrag`: the fluid density"),
    ("statement", "\"No problems of convergence were encountered\""),
    ("statement", "The roots of the characteristic equation `eq:chareq`"),
    ("statement", "\"Three roots corresponding to three separate solutions\""),
    ("statement", "The explanation of the phase plot (`fig:ProjMVelProfPhasePlot1`)"),
    ("statement", "\"C is an arbitrary constant\""),
    ("statement", "The Conclusions: an exact solution whose good behaviour was demonstrated"),
    ("caption", "The caption of Figure 3 (`fig:ProjMQuadDrag60GradPhi`) describes Figure 2"),
    ("dimension", "\"The extension of the body ... negligible compared to the velocity gradient\""),
    ("dimension", "\"α may be taken to be small\""),
    ("minor", "`eq:velprofred` from the u_y equation alone"),
    ("minor", "\"Mixed terms appear from the third order on\""),
    ("minor", "`eq:abstractodefinal` when f_1 = 0"),
    ("minor", "Notation: sin θ in b_3, n and j in the recursion for a_j"),
    ("minor", "The maps f: \"positive integrable\" to \"differentiable\" functions"),
    ("minor", "Terms of art: \"principle value\", \"triagonal\""),
]


def errata_counts() -> dict:
    """``{kind: number of errata items}`` in the order of :data:`ERRATA_KINDS`."""
    return {k: sum(kind == k for kind, _ in ERRATA) for k, _, _ in ERRATA_KINDS}


def errata_summary() -> str:
    """``"20 items: 5 misprinted formulas, ..., and 6 minor points"``, the sentence
    the scorecard and landing pages count the errata with."""
    nouns = {k: n for k, _, n in ERRATA_KINDS}
    parts = [f"{c} {nouns[k][c != 1]}" for k, c in errata_counts().items()]
    return f"{len(ERRATA)} items: " + ", ".join(parts[:-1]) + " and " + parts[-1]
