"""What every chapter page shares: the note that a section runs at the thesis's parameters.

Each chapter notebook opens with one ``parameters`` cell (papermill convention);
its sections that compare with the thesis always run at the thesis's
parameters.  :class:`ParametersNote` is the one line a page prints under such a
section when the reader has changed the parameters cell (and nothing otherwise).
"""

from __future__ import annotations

from dataclasses import dataclass, field

__all__ = ["ParametersNote"]


@dataclass(frozen=True)
class ParametersNote:
    """The page's note: printed when the page's parameters differ from the thesis's.

    Parameters
    ----------
    thesis : dict
        The thesis's value of each page parameter.
    page : dict
        The page's value of each (the notebook's ``parameters`` cell), same keys.
    described : str
        The thesis's parameters in words, e.g. ``"10 bar"``.

    Examples
    --------
    >>> note = ParametersNote(dict(pressure_bar=10.0), dict(pressure_bar=20.0), "10 bar")
    >>> note.changed
    {'pressure_bar': 20.0}
    >>> note()
    Comparison with the thesis: this section runs at the thesis's parameters (10 bar), not at the page's (pressure_bar = 20.0).
    >>> ParametersNote(dict(mu=0.4), dict(mu=0.4), "mu = 0.4")()
    """

    thesis: dict
    page: dict
    described: str
    changed: dict = field(init=False)

    def __post_init__(self):
        unknown = sorted(set(self.page) - set(self.thesis))
        if unknown:
            raise ValueError(f"page: parameters without a thesis value: {unknown}")
        object.__setattr__(self, "changed", {k: v for k, v in self.page.items() if v != self.thesis[k]})

    def text(self) -> str:
        """The note, or ``''`` when the page runs at the thesis's parameters."""
        if not self.changed:
            return ""
        return (f"Comparison with the thesis: this section runs at the thesis's parameters ({self.described}), "
                "not at the page's (" + ", ".join(f"{k} = {v}" for k, v in self.changed.items()) + ").")

    def __call__(self) -> None:
        """Print the note (nothing when the page runs at the thesis's parameters)."""
        if self.changed:
            print(self.text())
