"""§9.1 (v), the support-stiffness claim: on the as-run model and on what it rests on (form, pairing, node 838).
"""

from __future__ import annotations

import pandas as pd

from squeal.chapters.beyond import convergence
from squeal.chapters.caching import cached_copy
from squeal.thesis import coupled_analysis as ca
from squeal.thesis import matching
from squeal.thesis.matching import mode_matches
from squeal.validation import claims
from squeal.validation.tolerances import round_sig

__all__ = ["SUPPORT_MODELS", "support_by_model", "support_sentence", "mesh_verdict_table",
           "clear_caches"]


#: The models on which §9.1 (v) is stated: (label, coupled-model options).
SUPPORT_MODELS = (("as run (reduced, deck pairs)", dict(form="reduced", disc_points="deck")),
                  ("reduced, disc points beneath", dict(form="reduced", disc_points="beneath")),
                  ("full, deck pairs", dict(form="full", disc_points="deck")),
                  ("full, disc points beneath", dict(form="full", disc_points="beneath")),
                  ("as run, node 838 at its printed 60 deg", dict(form="reduced", disc_points="deck",
                                                                 pad_nodes="literal")))


@cached_copy(maxsize=4)
def _support_by_model() -> pd.DataFrame:
    rows = []
    for label, kw in SUPPORT_MODELS:
        mx = {}
        for ks in (24.0, 240.0):
            ep = ca.unstable_episodes(ca.sweep_kc(ca.THESIS_KC_N_PER_M, ks=ks * 1e6, **kw))
            mx[ks] = round_sig(float(ep["max_sigma_ansys"].max()) if len(ep) else 0.0, 6)
        rows.append({"model": label, "max sigma/2pi at Ks 24 (1/s)": round(mx[24.0], 1),
                     "max sigma/2pi at Ks 240 (1/s)": round(mx[240.0], 1),
                     "stiffer support": claims.trend(mx[24.0], mx[240.0])})
    return pd.DataFrame(rows)


def support_by_model() -> pd.DataFrame:
    """§9.1 (v) on the as-run model, the other combinations of form and pairing rule, and node 838.

    One row per :data:`SUPPORT_MODELS` entry: the largest sigma/2pi over the
    thesis's K_c grid at K_s = 24 and 240 MN/m and the trend
    (:func:`squeal.validation.claims.trend`: a difference within the real-part
    tolerance is no trend).  A copy of a cached table.

    Returns
    -------
    DataFrame
    """
    return _support_by_model().copy()


def support_sentence() -> str:
    """The §9.1 (v) statement, the same words on every page: as run, then what it rests on."""
    t = support_by_model().set_index("model")
    a = t.iloc[0]
    head = claims.support_statement(a.iloc[0], a.iloc[1], "the as-run model (reduced, the deck's pairs)")
    others = "; ".join(f"{m}: {r.iloc[0]:.1f} against {r.iloc[1]:.1f} 1/s, {r.iloc[2]}"
                       for m, r in t.iloc[1:].iterrows())
    return (f"{head} The trend rests on the model form, the pairing rule and the reading of pad "
            f"node 838 ({others}); the Readings page varies every reading, the Convergence page "
            "the mesh.")


def mesh_verdict_table(ks_mn: float = 24.0) -> pd.DataFrame:
    """Each thesis letter with our episode (as-run model) and its mesh verdict from the Convergence page.

    Columns ``mode``, ``ours (as run)`` (frequency at max sigma, K_c range, or
    "no counterpart"), ``mesh verdict``, ``rests on`` and ``finest mesh``
    (:func:`squeal.chapters.beyond.convergence.mesh_verdicts`; a letter the
    refinement does not reach says so).

    Parameters
    ----------
    ks_mn : float
        Support stiffness per pad, MN/m.

    Returns
    -------
    DataFrame
        Indexed by mode letter.
    """
    mv = convergence.mesh_verdicts(ks_mn).set_index("letter")
    mm = mode_matches(ks_mn, form="reduced")
    rows = []
    for m, e in mm.items():
        ours = ("no counterpart" if e is None else
                f"{e['f_at_max_hz']:.0f} Hz, {e['kc_first']:g}-{e['kc_last']:g} MN/m"
                + (" (cut at an ambiguous link)" if e["ambiguous_start"] or e["ambiguous_end"] else ""))
        v = mv.loc[m] if m in mv.index else None
        rows.append({"mode": m, "ours (as run)": ours,
                     "mesh verdict": "-" if v is None else v["verdict"],
                     "rests on": "-" if v is None else v["rests_on"],
                     "finest mesh": "-" if v is None else v["finest"]})
    return pd.DataFrame(rows).set_index("mode")


def clear_caches() -> None:
    """Empty the caches of this module and of the matching it uses (:mod:`squeal.thesis.matching`)."""
    _support_by_model.cache_clear()
    matching.clear_caches()
