"""The Ch 8 page's tables of a case's significant unstable episodes (display only).

:func:`episodes` is one case's episodes with the page's column names (K_c in MN/m);
:func:`episode_tables` frames each case's as a table (:func:`squeal.chapters.page.frame`)
whose text form is the one the page's checked cells compare.
"""

from __future__ import annotations

from squeal.chapters.page import frame

__all__ = ["CASE_WORDS", "EPISODE_HEADERS", "EPISODE_DIGITS", "episodes", "episode_tables"]

#: Case name -> the words of its table caption.
CASE_WORDS = {"abutment_low": "abutments 0.0024 MN/m per end", "abutment_high": "abutments 2400 MN/m per end",
              "uniform": "uniform contact", "trailing": "trailing-edge bias", "ch5": "Chapter 5 contact forces",
              "rigid_pads": "rigid pads", "almmc": "Al-MMC disc", "e8000": "disc modulus 8000 GPa",
              "rigid_disc": "rigid disc", "mu_kc300": "friction study, Kc = 300 MN/m"}
#: Column -> header with its unit (the other columns' names are their headers).
EPISODE_HEADERS = {"from": "from (MN/m)", "to": "to (MN/m)", "max sigma/2pi": "max σ/2π (1/s)"}
#: Column -> decimals (or a format) of the HTML table.
EPISODE_DIGITS = {"from": 0, "to": 0, "f from (Hz)": 1, "f to (Hz)": 1, "max sigma/2pi": 1, "disc energy": "{:.2g}"}

_NAMES = {"p_first": "from", "p_last": "to", "p_onset": "onset", "f_onset_hz": "f onset (Hz)",
          "p_at_max": "at max", "f_first_hz": "f from (Hz)", "f_last_hz": "f to (Hz)",
          "max_sigma_ansys": "max sigma/2pi", "disc_mode_order": "disc mode order", "e_disc": "disc energy"}
_COLUMNS = ("p_first", "p_last", "f_first_hz", "f_last_hz", "max_sigma_ansys", "disc_mode_order", "e_disc")


def episodes(res, name, cols=_COLUMNS):
    """Significant episodes of case ``name`` of ``res`` (the page's runs), K_c in MN/m, rounded to 3 decimals.

    Parameters
    ----------
    res : dict
        Case name -> its run (:func:`squeal.chapters.ch8.studies.run_cases`).
    name : str
        The case.
    cols : sequence of str
        Columns of the run's ``significant()`` table, renamed for display.

    Returns
    -------
    pandas.DataFrame
    """
    e = res[name].significant().loc[:, list(cols)].copy()
    if res[name].case.param == "kc":
        for c in ("p_first", "p_last"):
            e[c] = e[c] / 1e6
    return e.rename(columns=_NAMES).round(3)


def episode_tables(res, names, text_of=lambda e: e.to_string(), cols=None, headers=None, digits=None):
    """Each case's significant episodes as a table (episode number first).

    Text form: the case name (when there are several) and ``text_of(e)``.  ``cols``,
    ``headers`` and ``digits`` default to :func:`episodes`' columns, :data:`EPISODE_HEADERS`
    and :data:`EPISODE_DIGITS`.
    """
    out = []
    for n in names:
        e = episodes(res, n) if cols is None else episodes(res, n, cols)
        text = (n + "\n" if len(names) > 1 else "") + text_of(e)
        out.append(frame(e.rename_axis("episode"), index=True, headers=headers or EPISODE_HEADERS,
                         digits=digits or EPISODE_DIGITS,
                         caption=f"{CASE_WORDS.get(n, n)}: significant unstable episodes", text=text))
    return out
