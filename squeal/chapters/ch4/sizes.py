"""§4.2, §4.5: problem sizes and solve times against the thesis's, and the CalculiX cross-check.
"""

from __future__ import annotations

import statistics
import time

import numpy as np
import pandas as pd

from squeal.chapters.ch4.disc import diametral_frequencies
from squeal.chapters.ch4.models import refined_radii, thesis_disc, thesis_pad
from squeal.chapters.ch4.rows import BAND_HZ, ORDERS, REFINEMENTS, claim_row, published4, published_row
from squeal.fe.assembly import cylindrical_frames
from squeal.io.export import ccx_available, inp_text, run_calculix
from squeal.solve.modal import disc_mode_order
from squeal.solve.tracking import mac_matrix
from squeal.thesis.components import (
    disc_model,
    pad_model,
)
from squeal.validation.table import ComparisonTable, compare

__all__ = ["problem_sizes", "sizes_table", "solve_timings", "calculix_crosscheck"]


# --------------------------------------------------------------------------- sizes and timings
def problem_sizes() -> pd.DataFrame:
    """Sizes of our disc and pad models beside Table 4.1."""
    d = thesis_disc()
    p = thesis_pad()
    rows = [
        dict(model="disc, simplified (shells)", elements=d.mesh.blocks[0].n_el, nodes=d.mesh.n_nodes,
             total_dof=d.assembly.dofs.n_dof, free_dof=d.n_dof,
             masters=int(d.master_index(d.master_dofs()).size)),
        dict(model="pad (bricks)", elements=p.mesh.blocks[0].n_el, nodes=p.mesh.n_nodes,
             total_dof=p.assembly.dofs.n_dof, free_dof=p.n_dof,
             masters=int(p.master_index(p.master_dofs()).size)),
    ]
    return pd.DataFrame(rows).set_index("model")


def sizes_table() -> ComparisonTable:
    """Table 4.1 (problem sizes; timings are printed separately, unchecked)."""
    s = problem_sizes()
    d = s.loc["disc, simplified (shells)"]
    rows = []
    v, src = published4("t41_angle_simple")
    n_seg = np.unique(np.round(thesis_disc().mesh.cylindrical()[1], 9)).size
    rows.append(published_row("simplified disc: angular definition", v, 360 / n_seg, "exact", src, "", "deg",
                     sig=1))
    v, src = published4("t41_elements_simple")
    rows.append(published_row("simplified disc: elements", v, d["elements"], "count", src, "the SUBDISC shells", "-",
                     sig=3))
    v, src = published4("t41_dof_simple")
    rows.append(published_row("simplified disc: total DOFs", v, d["free_dof"], "count", src,
                     {"*": f"ours: {d['total_dof']:.0f} DOFs (360 nodes x 6), {d['free_dof']:.0f} free after "
                           "pinning the 60 inner nodes; 1800 = 300 nodes x 6 (the nodes off the inner edge) "
                           "or 360 x 5 (no drilling DOF): the thesis's count cannot be told apart"},
                     "-"))
    for key, what in (("t41_elements_full", "full disc: elements"), ("t41_dof_full", "full disc: total DOFs")):
        v, src = published4(key)
        rows.append(published_row(what, v, None, "count", src,
                         "the thesis does not give the full model's top-hat geometry (Fig 4.1, lost from the "
                         "text); not rebuilt", "-"))
    v, src = published4("masters_limit")
    for name in s.index:
        rows.append(claim_row(f"{name}: masters within the ~310 limit", s.loc[name, "masters"] <= v, src,
                           f"{s.loc[name, 'masters']:.0f} master DOFs"))
    return compare("Problem sizes (Table 4.1, §4.2.4)", rows)


def _median(fn, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def solve_timings(repeats: int = 3) -> pd.DataFrame:
    """Median wall time (s) of the modal solves of Table 4.1 and the pad (fresh models, no cache)."""
    def disc_solve():
        disc_model().modes(*BAND_HZ)

    def pad_solve():
        pad_model().modes(*BAND_HZ)

    def disc_guyan_solve():
        d = disc_model()
        d.guyan_modes(d.master_dofs(), *BAND_HZ)

    def pad_guyan_solve():
        p = pad_model()
        p.guyan_modes(p.master_dofs(), *BAND_HZ)

    def fine_disc():
        q = REFINEMENTS[-1]
        disc_model(radii_m=refined_radii(q), n_segments=60 * q).modes(1000.0, 11500.0)

    s = problem_sizes()
    q = REFINEMENTS[-1]
    rows = [
        dict(solve="disc, full, 1-14 kHz (build + solve)", dof=s.iloc[0]["free_dof"],
             seconds=_median(disc_solve, repeats), thesis_cpu_s=74.56),
        dict(solve="disc, Guyan onto 300 masters", dof=s.iloc[0]["masters"],
             seconds=_median(disc_guyan_solve, repeats), thesis_cpu_s=74.56),
        dict(solve=f"disc, q = {q} mesh ({60 * q} x {5 * q})", dof=thesis_disc(60 * q, q).n_dof,
             seconds=_median(fine_disc, 1), thesis_cpu_s=np.nan),
        dict(solve="pad, full, 1-14 kHz", dof=s.iloc[1]["free_dof"],
             seconds=_median(pad_solve, repeats), thesis_cpu_s=np.nan),
        dict(solve="pad, Guyan onto 247 masters", dof=s.iloc[1]["masters"],
             seconds=_median(pad_guyan_solve, repeats), thesis_cpu_s=np.nan),
    ]
    return pd.DataFrame(rows).set_index("solve")


# --------------------------------------------------------------------------- CalculiX
def calculix_crosscheck(n_modes_disc: int = 30, n_modes_pad: int = 18) -> dict:
    """Run the thesis disc (S4) and pad (C3D8I / C3D6) through CalculiX, if ``ccx`` is on PATH.

    Returns ``{'disc': DataFrame, 'pad': DataFrame}``: the disc's diametral
    frequencies (CalculiX modes classified by :func:`squeal.solve.modal.disc_mode_order`
    on the mid-surface average of its expanded shell nodes) and the pad's
    modes paired with ours by the largest MAC of the nodal translations.
    Raises ``RuntimeError`` if ccx is missing.
    """
    if ccx_available() is None:
        raise RuntimeError("ccx (CalculiX) is not on PATH")
    d = thesis_disc()
    r, _, _ = d.mesh.cylindrical()
    inner = d.mesh.node_ids[np.isclose(r, r.min())]
    res = run_calculix(inp_text(d.mesh, [(inner, ("ux", "uy", "uz"))], frames=cylindrical_frames(d.mesh),
                                n_modes=n_modes_disc))
    xyz = res.coords
    rr, tt = np.round(np.hypot(xyz[:, 0], xyz[:, 1]), 6), np.round(np.arctan2(xyz[:, 1], xyz[:, 0]), 6)
    key = pd.MultiIndex.from_arrays([rr, tt])
    mid = [pd.DataFrame(res.displacements[:, :, c].T, index=key).groupby(level=[0, 1]).mean()
           for c in range(3)]                          # mid-surface averages of the expanded nodes
    w = mid[2]
    cl = disc_mode_order(w.to_numpy(), w.index.get_level_values(1).to_numpy(),
                         radius=w.index.get_level_values(0).to_numpy(),
                         inplane=np.hypot(mid[0].to_numpy(), mid[1].to_numpy()))
    ours = diametral_frequencies(d, BAND_HZ)
    drow = []
    for n in ORDERS:
        sel = (cl.order == n) & (cl.nodal_circles == 0)
        fc = float(res.freq_hz[sel].min()) if np.any(sel) else np.nan
        drow.append(dict(order=f"{n}D", ours_hz=ours[n], ccx_s4_hz=fc, diff_pct=100 * (fc / ours[n] - 1)))
    p = thesis_pad()
    resp = run_calculix(inp_text(p.mesh, [], n_modes=n_modes_pad))
    feat = p.mode_features(*BAND_HZ)
    m = p.modes(*BAND_HZ)
    order = np.argsort(m.freq_hz, kind="stable")
    pos = p.mesh.index_of(resp.node_ids)
    U = np.zeros((p.assembly.dofs.n_dof, resp.displacements.shape[0]))
    tab = p.assembly.dofs.table[pos][:, :3]
    for k in range(resp.displacements.shape[0]):
        U[tab.ravel(), k] = resp.displacements[k].ravel()
    U = U[p.system.free]
    C = mac_matrix(m.shapes[:, order], U, p.system.M)
    prow = []
    for i in range(len(feat)):
        j = int(np.argmax(C[i]))
        prow.append(dict(label=feat.loc[i, "label"], ours_hz=feat.loc[i, "freq_hz"],
                         ccx_c3d8i_hz=resp.freq_hz[j], mac=C[i, j],
                         diff_pct=100 * (resp.freq_hz[j] / feat.loc[i, "freq_hz"] - 1)))
    return {"disc": pd.DataFrame(drow).set_index("order"), "pad": pd.DataFrame(prow)}
