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
           "UNLETTERED", "letter_style"]

#: The style file (a package resource; read only when a style is applied).
STYLE = files("squeal.chapters") / "book.mplstyle"
#: Okabe-Ito colours, in the order of the style's colour cycle.
OKABE_ITO = ("#0072B2", "#E69F00", "#009E73", "#D55E00", "#CC79A7", "#56B4E9", "#000000", "#F0E442")
#: Colours of unstable (vermillion) and stable (blue) eigenvalues / branches.
UNSTABLE, STABLE = "#D55E00", "#0072B2"
#: One colour and one marker per thesis mode letter, on every figure of the book.
LETTER_STYLE = {"A": ("#0072B2", "o"), "B": ("#E69F00", "s"), "C": ("#009E73", "^"),
                "D": ("#D55E00", "v"), "E": ("#CC79A7", "D"), "F": ("#000000", "P"),
                "G": ("#56B4E9", "X")}
#: Colours of episodes without a thesis letter (greys), in order.
UNLETTERED = ("#737373", "#999999", "#4d4d4d", "#b3b3b3")


def letter_style(letter, i: int = 0) -> tuple:
    """``(colour, marker)`` of a thesis letter; an unlettered episode (``i``-th) gets a grey and a dot.

    A combined label (``'A/C'``) takes the style of its first letter.
    """
    key = str(letter or "").split("/")[0]
    if key in LETTER_STYLE:
        return LETTER_STYLE[key]
    return UNLETTERED[i % len(UNLETTERED)], "."


def use_book_style() -> None:
    """Apply the book style to every later figure of the session."""
    plt.style.use(str(STYLE))


def book_style():
    """The book style as a context manager (also usable as a decorator)."""
    return plt.style.context(str(STYLE))
