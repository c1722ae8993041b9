"""The book's matplotlib style (``squeal/chapters/book.mplstyle``, shipped as package data).

:func:`use_book_style` applies it for the rest of a session (the chapter pages call it
once); :func:`book_style` is the same as a context manager / decorator, which the chapter
plot modules put around every function that makes a figure, so a figure looks the same
made on a page or from a script.  The file sets 100 dpi, 9-11 pt text, the Okabe-Ito
colour-blind-safe palette and constrained layout.
"""

from __future__ import annotations

from importlib.resources import files

import matplotlib.pyplot as plt

__all__ = ["STYLE", "use_book_style", "book_style", "UNSTABLE", "STABLE", "OKABE_ITO", "LETTER_STYLE",
           "UNLETTERED", "UNLETTERED_MARKERS", "UNLABELLED_CYCLE", "COMPONENT_COLOURS",
           "letter_style"]

#: The style file (a package resource; read only when a style is applied).
STYLE = files("squeal.chapters") / "book.mplstyle"
#: Okabe-Ito colours, in the order of the style's colour cycle.
OKABE_ITO = ("#0072B2", "#E69F00", "#009E73", "#D55E00", "#CC79A7", "#56B4E9", "#000000", "#F0E442")
#: Colours of unstable (vermillion) and stable (blue) eigenvalues / branches.
UNSTABLE, STABLE = "#D55E00", "#0072B2"
#: One colour and one marker per thesis mode letter, on every figure of the book: A-G (Table 7.1,
#: §7.3; §8.3 reuses A-C) in the Okabe-Ito colours, M-P (the slotted-disc modes of §8.8, never on
#: a figure with A-G) in four of Paul Tol's colour-blind-safe "muted" colours; no two letters share one.
LETTER_STYLE = {"A": ("#0072B2", "o"), "B": ("#E69F00", "s"), "C": ("#009E73", "^"),
                "D": ("#D55E00", "v"), "E": ("#CC79A7", "D"), "F": ("#000000", "P"),
                "G": ("#56B4E9", "X"),
                "M": ("#117733", "o"), "N": ("#CC6677", "s"), "O": ("#88CCEE", "^"), "P": ("#AA4499", "D")}
#: Colours of episodes without a thesis letter (greys), in order; never a letter's colour.
UNLETTERED = ("#737373", "#999999", "#4d4d4d", "#b3b3b3")
#: One colour per brake component on the mode-shape, animation and participation figures:
#: disc dark grey, inboard pad sky blue, outboard pad orange (distinct also in grey-scale).
COMPONENT_COLOURS = {"disc": "#4d4d4d", "inboard": "#56B4E9", "outboard": "#E69F00"}
#: Colours of unlettered episodes on figures with many of them (the Ch 8 loci), where greys would
#: not tell them apart: none is a letter's colour, and none reads as black, blue, green or
#: vermillion or orange (A, B, C, D, F).  Wine, indigo, olive, brown, teal, grey, sand.
UNLABELLED_CYCLE = ("#882255", "#332288", "#999933", "#8C564B", "#44AA99", "#AAAAAA", "#DDCC77")
#: Markers of episodes without a thesis letter, in order (with the greys: told apart by shape).
UNLETTERED_MARKERS = (".", "x", "+", "1", "2", "3")


def letter_style(letter, i: int = 0) -> tuple:
    """``(colour, marker)`` of a thesis letter; the ``i``-th unlettered episode gets a grey and a plain marker.

    A combined label (``'A/C'``) takes the style of its first letter; a label that is
    not a thesis letter (``None``, ``'R1'``, ``'9.3 kHz'``) is unlettered.

    Parameters
    ----------
    letter : str or None
        The label.
    i : int
        The episode's position among the unlettered ones of its figure (>= 0).

    Examples
    --------
    >>> letter_style("F")
    ('#000000', 'P')
    >>> letter_style(None, 1)
    ('#999999', 'x')
    """
    key = str(letter or "").split("/")[0]
    if key in LETTER_STYLE:
        return LETTER_STYLE[key]
    return UNLETTERED[i % len(UNLETTERED)], UNLETTERED_MARKERS[i % len(UNLETTERED_MARKERS)]


def use_book_style() -> None:
    """Apply the book style to every later figure of the session."""
    plt.style.use(str(STYLE))


def book_style():
    """The book style as a context manager (also usable as a decorator)."""
    return plt.style.context(str(STYLE))
