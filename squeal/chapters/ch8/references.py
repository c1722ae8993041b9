"""The thesis's references of the Chapter 8 modes and figures: letters, onsets, boxes, largest real parts.
"""

from __future__ import annotations

from squeal.chapters.ch8.rows import matches, published8
from squeal.validation.published import published_values, unstable_range

__all__ = ["ch7_mid_frequency", "abutment_boxes", "thesis_max_real_parts", "mu_references", "study_references",
           "LABELLED_CASES", "episode_names"]


def ch7_mid_frequency(letter: str) -> float:
    """Mid-point (Hz) of thesis mode ``letter``'s Table 7.1 frequency range.

    The reference frequency of the lettered modes C-F of §8.4-8.5 (the Chapter 8
    figures are lost; the letters refer to the Chapter 7 modes).

    Parameters
    ----------
    letter : str
        A Table 7.1 mode, ``'A'`` ... ``'F'``.

    Examples
    --------
    >>> ch7_mid_frequency("C")
    8027.0
    """
    _, _, lo, hi = unstable_range(7, f"{letter}_")
    return 0.5 * (lo + hi)


def abutment_boxes() -> dict:
    """§8.4: the thesis's band of mode F from its stated onset, per abutment case (Fig 8.5).

    Returns
    -------
    dict
        ``{case: {"F": (kc_lo, kc_hi, f_lo, f_hi)}}`` (MN/m, Hz): the onset of F at
        the baseline (also shown for the softest abutment, for which the thesis
        states none) and at 2400 MN/m per end, to the end of the sweeps
        (``kc_max``), over the stated 10.1-10.6 kHz.

    Examples
    --------
    >>> abutment_boxes()["abutment_high"]
    {'F': (300.0, 600.0, 10100.0, 10600.0)}
    """
    base, high, kc_max, f_lo, f_hi = published_values(
        8, ["ka_base_F_kc_lo", "ka_high_F_kc_lo", "kc_max", "ka_F_f_lo", "ka_F_f_hi"])
    return {"abutment_low": {"F": (base, kc_max, f_lo, f_hi)}, "baseline": {"F": (base, kc_max, f_lo, f_hi)},
            "abutment_high": {"F": (high, kc_max, f_lo, f_hi)}}


def thesis_max_real_parts() -> dict:
    """The thesis's largest printed real part (sigma/2pi, 1/s) of each Chapter 8 case that gives one.

    Returns
    -------
    dict
        ``{case: value}``: baseline (leading-edge biased), uniform, trailing,
        rigid pads (its first mode) and rigid disc (the largest of its three bands).

    Examples
    --------
    >>> thesis_max_real_parts()
    {'baseline': 107.0, 'uniform': 175.0, 'trailing': 70.0, 'rigid_pads': 42.0, 'rigid_disc': 245.0}
    """
    lead, uni, trl, rp, *rd = published_values(
        8, ["lead_re_max", "uni_re_max", "trl_re_max", "rp_R1_re_max", "rd1_re_max", "rd2_re_max", "rd3_re_max"])
    return {"baseline": lead, "uniform": uni, "trailing": trl, "rigid_pads": rp, "rigid_disc": max(rd)}


# ----------------------------------------------------------------------------- 8.3 mu
def mu_references() -> dict:
    """The §8.3 friction study's thesis modes A-C as references for :func:`matches`.

    The thesis reuses the letters A-C in §8.3 for the modes that coalesce as mu
    grows at K_c = 300 MN/m; each is referred to by its stated coalescence
    frequency and its onset mu (mode A: the mid-point of "between 0.4 and 0.5"),
    compared at the episode's first unstable point (``at='first'``), all from
    ``data/ch8_published.csv``.

    Returns
    -------
    dict
        ``{letter: dict(f=Hz, p=mu, at='first')}``, a new dict on every call.

    Examples
    --------
    >>> mu_references()["A"]
    {'f': 5975.0, 'p': 0.45, 'at': 'first'}
    """
    onset = {"A": 0.5 * (published8("muA_onset_lo")[0] + published8("muA_onset_hi")[0]),
             "B": published8("muB_onset")[0], "C": published8("muC_onset")[0]}
    return {m: dict(f=published8(f"mu{m}_f_coal")[0], p=onset[m], at="first") for m in "ABC"}


# ----------------------------------------------------------------------------- one matching per case
#: The cases whose episodes the Chapter 8 tables match to thesis labels (:func:`study_references`).
LABELLED_CASES = ("mu_kc300", "abutment_low", "baseline", "abutment_high", "uniform", "trailing", "rigid_pads",
                  "almmc", "rigid_disc")


def study_references(name: str) -> tuple:
    """The thesis references one Chapter 8 case's episodes are matched to, as its table matches them.

    One definition for the tables (:mod:`squeal.chapters.ch8.pads`, :mod:`~squeal.chapters.ch8.discs`,
    :mod:`~squeal.chapters.ch8.friction`) and the figures (:func:`episode_names`):
    §8.3 ``mu_kc300``: A-C (:func:`mu_references`, onsets); §8.4 abutment cases and the
    baseline: F, the mid-point of the stated 10.1-10.6 kHz; §8.5 ``uniform`` C, F, D and
    ``trailing`` D, E, C, F (Table 7.1 mid-frequencies, the K_c ranges §8.5 states);
    §8.6 ``rigid_pads``: the modes at 4227 Hz (R1) and 6253-6387 Hz (R2); §8.7
    ``almmc``: its onset (X), ``rigid_disc``: its three bands (RD1-RD3).

    Parameters
    ----------
    name : str
        One of :data:`LABELLED_CASES`.

    Returns
    -------
    tuple
        ``(refs, kwargs)``: ``{label: dict(f=Hz, p=K_c or mu or None[, at='first'])}`` and the
        keyword arguments of :func:`squeal.chapters.ch8.rows.matches`.

    Examples
    --------
    >>> refs, kw = study_references("trailing")
    >>> sorted(refs), kw
    (['C', 'D', 'E', 'F'], {})
    """
    if name == "mu_kc300":
        return mu_references(), dict(kc_span=0.6, use_onset=True)
    if name in ("abutment_low", "baseline", "abutment_high"):
        return {"F": dict(f=0.5 * (published8("ka_F_f_lo")[0] + published8("ka_F_f_hi")[0]), p=None)}, {}
    if name == "uniform":
        return {"C": dict(f=ch7_mid_frequency("C"), p=325e6), "F": dict(f=ch7_mid_frequency("F"), p=375e6),
                "D": dict(f=ch7_mid_frequency("D"), p=None)}, {}
    if name == "trailing":
        return {"D": dict(f=ch7_mid_frequency("D"), p=400e6), "E": dict(f=ch7_mid_frequency("E"), p=550e6),
                "C": dict(f=ch7_mid_frequency("C"), p=575e6), "F": dict(f=ch7_mid_frequency("F"), p=None)}, {}
    if name == "rigid_pads":
        return {"R1": dict(f=published8("rp_R1_f")[0], p=None),
                "R2": dict(f=0.5 * (published8("rp_R2_f_lo")[0] + published8("rp_R2_f_hi")[0]), p=None)}, {}
    if name == "almmc":
        return {"X": dict(f=published8("mmc_f_lo")[0], p=published8("mmc_kc_lo")[0] * 1e6, at="first")}, {}
    if name == "rigid_disc":
        return {f"RD{i}": dict(f=0.5 * (published8(f"rd{i}_f_lo")[0] + published8(f"rd{i}_f_hi")[0]), p=None)
                for i in (1, 2, 3)}, {}
    raise ValueError(f"study_references: name must be one of {', '.join(LABELLED_CASES)}; got {name!r}")


def episode_names(res: dict, name: str) -> dict:
    """``{episode: label}`` of one case: the tables' matching (:func:`study_references`), for the figures.

    A case the tables do not match (not in :data:`LABELLED_CASES`, e.g. the rotation
    loci or ``mu_kc250``) has no labels: ``{}``.

    Parameters
    ----------
    res : dict
        :func:`squeal.chapters.ch8.studies.run_cases` results.
    name : str
        The case.
    """
    if name not in LABELLED_CASES:
        return {}
    refs, kw = study_references(name)
    return {int(e["episode"]): label for label, e in matches(res, name, refs, **kw).items() if e is not None}
