"""Chapter 6 replication: the thesis-versus-replication tables.

Each function recomputes one group of published Chapter 6 numbers with
:mod:`squeal.physics.gw` (exact Greenwood–Williamson functions) and
:mod:`squeal.thesis.gw_appendix` (the thesis's digitised-graph program) and returns a
:class:`squeal.validation.table.ComparisonTable` (or a DataFrame of supporting
numbers).  The notebook ``book/ch6_contact_stiffness.ipynb`` prints them and
``tests/test_gw.py`` asserts their statuses.

Tolerances: the kinds of ``data/tolerances.csv`` (:func:`squeal.validation.tolerances`):
``printed_digit`` (one unit of the last printed digit: the thesis's tables
truncate), ``gw_reading`` (exact functions vs the digitised-graph program: the
graph-reading uncertainty, :func:`squeal.thesis.gw_appendix.reading_uncertainty`),
``gw_figure`` (values read off the thesis's figures, 1 %), ``gw_figure_exact``
(both added), ``gw_reading_sum``, ``count`` (trend violations).
"""

from __future__ import annotations

from functools import partial

import numpy as np
import pandas as pd

from squeal.io.data import load_table
from squeal.physics import gw
from squeal.thesis import gw_appendix as ap
from squeal.thesis import interface_stiffness as _interface_stiffness
from squeal.validation.published import printed_unit, published_value, raw_table
from squeal.validation.table import ComparisonTable, Row, compare, row
from squeal.validation.tolerances import round_sig

__all__ = [
    "PROGRAM_PRESSURES_BAR",
    "inputs_table",
    "omega_paths",
    "omega_yield_needed",
    "table_6_2",
    "program_run",
    "linear_fits",
    "load_stiffness_table",
    "table_6_4_interfaces",
    "table_6_4",
    "sensitivity_curves",
    "sensitivity_table",
    "piston_force",
    "nodal_example",
    "all_tables",
]

#: line pressures of the Appendix I load loop (i = 1..11 bar)
PROGRAM_PRESSURES_BAR = np.arange(1, 12, dtype=float)


# --------------------------------------------------------------------------- helpers
_raw = raw_table
_pub = partial(published_value, 6, digit=True)


def _program_load(pressure_bar):
    """Appendix I load: 173.5 N per bar (line 3412)."""
    i = load_table("ch6_interface").iloc[0]
    return np.asarray(pressure_bar, dtype=float) * float(i["force_per_bar_program_n"])


_sig = round_sig


def R(quantity, thesis, ours, kind, source="", reason="", unit="", sig=4, scale=None):
    """A :class:`squeal.validation.table.Row` of ``kind``; ``ours`` and ``scale`` rounded to 9 significant figures."""
    return row(kind, quantity, thesis, ours, source=source, reason=reason, unit=unit, sig=sig,
               scale=None if scale is None else _sig(scale))


def _order_violations(x, y, increasing: bool) -> int:
    """Adjacent pairs, sorted by ``x``, in which ``y`` breaks the claimed trend."""
    o = np.argsort(x)
    d = np.diff(np.asarray(y, dtype=float)[o])
    return int(np.sum(d <= 0) if increasing else np.sum(d >= 0))


# --------------------------------------------------------------------------- inputs
def inputs_table() -> ComparisonTable:
    """Consistency of the stated inputs (Tables 6.1–6.3, §6.4.4, Appendix I)."""
    s = load_table("ch6_surfaces").set_index("surface")
    raw = _raw("ch6_surfaces").set_index("surface")
    t3 = load_table("ch6_table6_3")
    raw3 = _raw("ch6_table6_3").set_index("material")
    rows = []
    for w in ("pad", "disc"):
        rows.append(
            R(
                f"rms {w}: sqrt(program variance)",
                s.loc[w, "rms_um"],
                float(np.sqrt(s.loc[w, "variance_program_um2"])),
                "printed_digit",
                "Table 6.1; Appendix I std1/std2",
                "the program's unused variances confirm Table 6.1",
                "um",
                scale=printed_unit(raw.loc[w, "rms_um"]),
            )
        )
    for w in ("disc", "pad"):
        for col, q, unit in (("rms_um", "rms roughness", "um"), ("decay_per_mm", "autocorrelation decay a", "1/mm")):
            rows.append(
                Row(f"{q} {w} from the profile", s.loc[w, col], None, kind="printed_digit", source="Table 6.1; Figs 6.8-6.11",
                    reason="the thesis does not give the Talysurf profiles these were measured from (only "
                           "their plots, Figs 6.8-6.11); used as inputs", unit=unit,
                    scale=printed_unit(raw.loc[w, col]))
            )
    e = _interface_stiffness.thesis_interface().modulus
    v, u, src = _pub("e_eff")
    rows.append(R("effective modulus E' (eq 6.9)", v, e / 1e9, "printed_digit", src, "1/E' = sum (1-nu^2)/E over pad and disc", "GPa", scale=u))
    v, u, src = _pub("rms_ratio")
    rows.append(
        R("pad rms / disc rms", v, s.loc["pad", "rms_um"] / s.loc["disc", "rms_um"], "printed_digit", src, "'five times smaller' (one significant figure)", "-", scale=u)
    )
    for _, m in t3.iterrows():
        rows.append(
            R(
                f"E/sigma_y, {m['material']}",
                m["e_over_yield"],
                m["modulus_gpa"] * 1e3 / m["yield_mpa"],
                "printed_digit",
                "Table 6.3",
                "printed ratio column against E and sigma_y of the same table",
                "-",
                scale=printed_unit(raw3.loc[m["material"], "e_over_yield"]),
            )
        )
    return compare("Chapter 6 inputs (Tables 6.1-6.3): measured values and internal consistency", rows)


# --------------------------------------------------------------------------- Omega, Table 6.2
def omega_paths() -> pd.DataFrame:
    """Bandwidth, summit radius and density of each surface under the three Omega rules.

    With K at 10 bar for each rule (exact functions, and the program's
    digitised path).  See :func:`omega_yield_needed` for the inverse question.
    """
    out = []
    for rule, label in (
        ("table", "printed Omega (§6.4.4)"),
        ("reconstructed", "m2 = (2/pi) sigma_y/E, own modulus"),
        ("eq6.30", "eq 6.30 as printed: m2 = (2/pi) (sigma_y/E')^2"),
    ):
        itf = _interface_stiffness.thesis_interface(rule)
        k = itf.stiffness(_interface_stiffness.line_force(10.0))
        kp = ap.appendix_stiffness(_program_load(10.0), itf.constant(), itf.disc.rms)
        for w in ("pad", "disc"):
            sf = itf.surface(w)
            out.append(
                {
                    "rule": rule,
                    "description": label,
                    "surface": w,
                    "omega": sf.omega,
                    "beta_mm": sf.summit_radius * 1e3,
                    "eta_per_mm2": sf.summit_density * 1e-6,
                    "c_disc_n": itf.constant("disc"),
                    "k_10bar_exact_mn_per_m": k * 1e-6,
                    "k_10bar_program_mn_per_m": kp * 1e-6,
                }
            )
    return pd.DataFrame(out)


def omega_yield_needed() -> pd.DataFrame:
    """Yield strengths that would give the thesis's printed Omega, under each rule."""
    t2 = load_table("ch6_table6_2").set_index("surface")
    base = _interface_stiffness.thesis_interface("table")
    need = []
    for w in ("pad", "disc"):
        sf = base.surface(w)
        need.append(
            {
                "surface": w,
                "omega_thesis": t2.loc[w, "omega"],
                "yield_needed_eq630_mpa": gw.yield_strength_for_omega(sf.omega, sf.rms, sf.decay, base.modulus) / 1e6,
                "yield_needed_unsquared_own_e_mpa": gw.yield_strength_for_omega(
                    sf.omega, sf.rms, sf.decay, load_table("ch6_surfaces").set_index("surface").loc[w, "modulus_mpa"] * 1e6, squared=False
                )
                / 1e6,
            }
        )
    return pd.DataFrame(need)


def table_6_2() -> ComparisonTable:
    """Table 6.2 (beta, eta) and the Omega values of §6.4.4."""
    t2 = load_table("ch6_table6_2").set_index("surface")
    raw = _raw("ch6_table6_2").set_index("surface")
    tab = _interface_stiffness.thesis_interface("table")
    rec = _interface_stiffness.thesis_interface("reconstructed")
    lit = _interface_stiffness.thesis_interface("eq6.30")
    rows = []
    for w in ("disc", "pad"):
        src = "Table 6.2"
        for rule_label, itf in (("printed Omega", tab), ("Omega reconstructed", rec)):
            s = itf.surface(w)
            rows.append(R(f"beta {w} ({rule_label})", t2.loc[w, "beta_mm"], s.summit_radius * 1e3, "printed_digit", src,
                            "eq 6.27 with the thesis's 1.50", "mm", scale=printed_unit(raw.loc[w, "beta_mm"])))
            rows.append(R(f"eta {w} ({rule_label})", t2.loc[w, "eta_per_mm2"], s.summit_density * 1e-6, "printed_digit", src,
                            "eq 6.25", "1/mm^2", scale=printed_unit(raw.loc[w, "eta_per_mm2"])))
        u = printed_unit(raw.loc[w, "omega"])
        rows.append(R(f"Omega {w}, reconstructed rule", t2.loc[w, "omega"], rec.surface(w).omega, "printed_digit", "§6.4.4",
                        "inferred rule (target: the printed Omega): m2 = (2/pi) sigma_y/E with the surface's own E", "-", sig=6,
                        scale=u))
        rows.append(R(f"Omega {w}, eq 6.30 as printed", t2.loc[w, "omega"], lit.surface(w).omega, "printed_digit", "§6.4.4; eq 6.30; Appendix I",
                        {"differs": "eq 6.30 as printed (squared sigma_y/E') with the stated materials does not give the printed Omega", "*": ""},
                        "-", sig=6, scale=u))
        rows.append(R(f"beta {w}, eq 6.30 as printed", t2.loc[w, "beta_mm"], lit.surface(w).summit_radius * 1e3, "printed_digit", src,
                        {"differs": "follows from the eq 6.30 Omega above", "*": ""}, "mm",
                        scale=printed_unit(raw.loc[w, "beta_mm"])))
    return compare("Table 6.2 and the bandwidths Omega", rows)


# --------------------------------------------------------------------------- Fig 6.12, eq 6.49
def program_run(interface: gw.Interface | None = None) -> pd.DataFrame:
    """The Appendix I load loop (1–11 bar at 173.5 N/bar) with exact values beside it."""
    itf = _interface_stiffness.thesis_interface("table") if interface is None else interface
    df = ap.appendix_run(itf, _program_load(PROGRAM_PRESSURES_BAR))
    df.insert(0, "pressure_bar", PROGRAM_PRESSURES_BAR)
    return df


def linear_fits(pressure_bar, k_n_per_m) -> pd.DataFrame:
    """Straight lines through K(P): least squares through the origin, with intercept, 1–10 bar secant.

    Returns slope (MN/m per bar), intercept (MN/m) and the line's K at 10 bar and 5.7 bar.
    """
    p = np.asarray(pressure_bar, dtype=float)
    k = np.asarray(k_n_per_m, dtype=float) * 1e-6
    s0 = float(np.sum(p * k) / np.sum(p * p))
    s1, i1 = np.polyfit(p, k, 1)
    i10 = int(np.argmin(np.abs(p - 10))), int(np.argmin(np.abs(p - 1)))
    sec = (k[i10[0]] - k[i10[1]]) / (p[i10[0]] - p[i10[1]])
    rows = [
        ("least squares through origin (form of eq 6.49)", s0, 0.0),
        ("least squares with intercept", float(s1), float(i1)),
        ("secant 1 bar to 10 bar", float(sec), float(k[i10[1]] - sec * p[i10[1]])),
    ]
    return pd.DataFrame(
        [{"fit": f, "slope_mn_per_m_per_bar": s, "intercept_mn_per_m": c, "k_10bar_mn_per_m": s * 10 + c, "k_5p7bar_mn_per_m": s * 5.7 + c} for f, s, c in rows]
    )


def load_stiffness_table() -> ComparisonTable:
    """Fig 6.12, eq 6.49, the P/c values and the positive-separation limit (§6.4.4, §6.4.5)."""
    itf = _interface_stiffness.thesis_interface("table")
    run = program_run(itf)
    rows = []
    # load ratios at 1 bar (thesis text: 173 N)
    v, u, src = _pub("load_ratio_pad_1bar")
    rows.append(R("P/c pad at 1 bar", v, float(_program_load(1.0)) / itf.constant("pad"), "printed_digit", src, "eq 6.22 with the pad's eta and rms", "-", scale=u))
    v, u, src = _pub("load_ratio_disc_1bar")
    rows.append(R("P/c disc at 1 bar", v, float(_program_load(1.0)) / itf.constant("disc"), "printed_digit", src, "printed to one significant figure", "-", scale=u))
    v, u, src = _pub("load_ratio_limit")
    rows.append(R("largest P/c with h > 0", v, gw.separation_limit(), "printed_digit", src, "F_3/2(0) = 0.4300; the thesis rounds to 0.4", "-", scale=u))
    v, u, src = _pub("beta_ratio")
    rows.append(R("beta pad / beta disc", v, itf.pad.summit_radius / itf.disc.summit_radius, "printed_digit", src, "'thirty-three times'", "-", scale=u))
    v, u, src = _pub("load_1bar")
    rows.append(R("load at 1 bar", v, _interface_stiffness.line_force(1.0), "printed_digit", src, "thesis force 1734.9 N at 10 bar (declared deviation ch6-piston-force)", "N", scale=u))
    # stiffness at 10 bar
    k10p = float(run.loc[run.pressure_bar == 10, "k_graph_n_per_m"].iloc[0]) * 1e-6
    k10e = _interface_stiffness.thesis_contact_stiffness(10.0) * 1e-6
    du10 = float(run.loc[run.pressure_bar == 10, "reading_uncertainty"].iloc[0])
    v, u, src = _pub("k_10bar_fig612")
    rows.append(R("K at 10 bar, Fig 6.12 (program path)", v, k10p, "gw_figure", src,
                    {"*": "value read from Fig 6.12; our program-path curve at 10 bar is Table 6.4's 481.4"}, "MN/m"))
    rows.append(R("K at 10 bar, Fig 6.12 (exact functions)", v, k10e, "gw_figure_exact", src,
                    {"*": "figure reading plus graph-reading tolerance"}, "MN/m", scale=du10))
    slope, _, src = _pub("eq649_slope")
    rows.append(R("K at 10 bar from eq 6.49 (program path)", slope * 10, k10p, "gw_figure", src,
                    {"*": "eq 6.49 read as 47.221 MN/m per bar (printed unit N/m is N/mm)"}, "MN/m"))
    fits = linear_fits(run.pressure_bar, run.k_graph_n_per_m)
    s0 = float(fits.slope_mn_per_m_per_bar.iloc[0])
    rows.append(R("eq 6.49 slope, least squares through origin (program path, 1-11 bar)", slope, s0, "gw_figure", src,
                    {"*": "K/P falls from 57.6 to 47.8 MN/m per bar over 1-11 bar, so a proportional law fits poorly; "
                          "a line with intercept has slope 46.5"}, "MN/m/bar"))
    fe = linear_fits(run.pressure_bar, run.k_exact_n_per_m)
    rows.append(R("eq 6.49 slope, least squares through origin (exact functions)", slope, float(fe.slope_mn_per_m_per_bar.iloc[0]),
                    "gw_figure_exact", src, "", "MN/m/bar", scale=du10))
    v, u, src = _pub("k_similar_load")
    p57, u57, _ = _pub("p_similar_load")
    k57p = ap.appendix_stiffness(float(_program_load(p57)), itf.constant(), itf.disc.rms) * 1e-6
    rows.append(R("K at 5.7 bar (program path)", v, k57p, "gw_figure", src,
                    {"*": "the thesis cites a 'figure 6.16' that does not exist; a proportional fit through the origin gives 279.3"}, "MN/m"))
    rows.append(R("K at 5.7 bar (exact functions)", v, _interface_stiffness.thesis_contact_stiffness(p57) * 1e-6, "gw_figure_exact", src, "", "MN/m",
                    scale=ap.reading_uncertainty(float(_program_load(p57)) / itf.constant())))
    ls, _, src = _pub("load_sherif")
    rows.append(R("line pressure of a 1 kN load", p57, ls / _interface_stiffness.line_force(1.0), "printed_digit", src, "5.76 bar, printed 5.7 (truncated)", "bar",
                  scale=u57))
    return compare("Fig 6.12 and eq 6.49: total contact stiffness against line pressure", rows)


# --------------------------------------------------------------------------- Table 6.4
def table_6_4_interfaces() -> dict[str, gw.Interface]:
    """The interfaces of Table 6.4's columns (Omega from the reconstructed rule).

    ``'lower decay (printed inputs)'`` uses the printed a = 0.0415 1/mm with the
    measured rms; ``'lower decay (inferred inputs)'`` uses a = 0.0405 1/mm (half
    the measured 0.081) and rms 51.74 um (§6.4.4.4 text), inferred from the
    printed outputs (target: Table 6.4 column 3).
    """
    t4 = load_table("ch6_table6_4").set_index("case")
    out = {}
    for case, r in t4.iterrows():
        out[case if case != "lower decay" else "lower decay (printed inputs)"] = _interface_stiffness.thesis_interface(
            "reconstructed", pad_rms=r["pad_rms_um"] * 1e-6, pad_decay=r["pad_decay_per_mm"] * 1e3
        )
    out["lower decay (inferred inputs)"] = _interface_stiffness.thesis_interface("reconstructed", pad_rms=51.74e-6, pad_decay=0.0405e3)
    return out


def table_6_4() -> ComparisonTable:
    """Table 6.4: three pad surfaces (beta, eta, c, K at 10 bar)."""
    t4 = load_table("ch6_table6_4").set_index("case")
    raw = _raw("ch6_table6_4").set_index("case")
    itfs = table_6_4_interfaces()
    rows = []
    load = float(_program_load(10.0))
    for label, itf in itfs.items():
        case = label.split(" (")[0]
        tr, rr = t4.loc[case], raw.loc[case]
        u = lambda col: printed_unit(rr[col])  # noqa: E731
        src = "Table 6.4, " + case
        inferred = "inferred" in label
        printed = "printed inputs" in label
        note = (
            "inputs inferred from the outputs (a = 0.0405 1/mm, rms 51.74 um)" if inferred
            else {"differs": "printed a = 0.0415 1/mm does not give the printed column", "*": ""} if printed else ""
        )
        vals = [
            ("beta pad", "beta_pad_mm", itf.pad.summit_radius * 1e3, "mm"),
            ("beta effective", "beta_eff_mm", itf.radius * 1e3, "mm"),
            ("eta pad", "eta_pad_per_mm2", itf.pad.summit_density * 1e-6, "1/mm^2"),
            ("c pad", "c_pad_n", itf.constant("pad"), "N"),
            ("c disc", "c_disc_n", itf.constant("disc"), "N"),
        ]
        if case == "measured pad":
            vals = [("beta disc", "beta_disc_mm", itf.disc.summit_radius * 1e3, "mm"), ("eta disc", "eta_disc_per_mm2", itf.disc.summit_density * 1e-6, "1/mm^2")] + vals
        for q, col, ours, unit in vals:
            reason = note
            if case == "measured pad" and col == "eta_pad_per_mm2":
                reason = {"differs": "printed 0.415 here but 0.0415 in Table 6.2 for the same surface (decimal slip); ours agrees with Table 6.2", "*": ""}
            rows.append(R(f"{q}, {label}", tr[col], ours, "printed_digit", src, reason, unit,
                          sig=7 if col.startswith("c_") else 4, scale=u(col)))
        kp = ap.appendix_stiffness(load, itf.constant(), itf.disc.rms) * 1e-6
        ke = itf.stiffness(_interface_stiffness.line_force(10.0)) * 1e-6
        rows.append(R(f"K 10 bar program path, {label}", tr["k_10bar_mn_per_m"], kp, "printed_digit", src, note, "MN/m",
                      scale=u("k_10bar_mn_per_m")))
        rows.append(R(f"K 10 bar exact functions, {label}", tr["k_10bar_mn_per_m"], ke, "gw_reading", src,
                        {"close": "exact F-ratio vs the thesis's graph readings (reading tolerance ~1 %)", "*": ""}, "MN/m",
                        scale=ap.reading_uncertainty(load / itf.constant())))
    return compare("Table 6.4: pad surface parameters and K at 10 bar", rows)


# --------------------------------------------------------------------------- sensitivity, Figs 6.13-6.15
def _study_interface(row, rule: str) -> gw.Interface:
    mats = load_table("ch6_table6_3").set_index("material")
    m = mats.loc[row["disc_material"]]
    return _interface_stiffness.thesis_interface(
        rule,
        pad_modulus=row["pad_modulus_mpa"] * 1e6,
        pad_yield=row["pad_yield_mpa"] * 1e6,
        disc_modulus=m["modulus_gpa"] * 1e9,
        disc_yield=m["yield_mpa"] * 1e6,
        disc_rms=row["disc_rms_um"] * 1e-6,
    )


def sensitivity_curves(rule: str = "reconstructed") -> pd.DataFrame:
    """K(P) for every case of Figs 6.13–6.15 (``data/ch6_sensitivity.csv``), 1–11 bar.

    ``rule`` is the Omega rule of :func:`squeal.thesis.interface_stiffness.thesis_interface`
    (``'reconstructed'``, the one that reproduces the thesis's Omega, or
    ``'eq6.30'``).
    """
    st = load_table("ch6_sensitivity")
    mats = load_table("ch6_table6_3").set_index("material")
    out = []
    for _, r in st.iterrows():
        itf = _study_interface(r, rule)
        ke = itf.stiffness(_interface_stiffness.line_force(PROGRAM_PRESSURES_BAR))
        kp = ap.appendix_stiffness(_program_load(PROGRAM_PRESSURES_BAR), itf.constant(), itf.disc.rms)
        for p, a, b in zip(PROGRAM_PRESSURES_BAR, ke, kp):
            out.append(
                {
                    "study": r["study"],
                    "label": r["label"],
                    "pad_modulus_mpa": r["pad_modulus_mpa"],
                    "disc_e_over_yield": mats.loc[r["disc_material"], "modulus_gpa"] * 1e3 / mats.loc[r["disc_material"], "yield_mpa"],
                    "disc_rms_um": r["disc_rms_um"],
                    "beta_pad_mm": itf.pad.summit_radius * 1e3,
                    "beta_disc_mm": itf.disc.summit_radius * 1e3,
                    "eta_disc_per_mm2": itf.disc.summit_density * 1e-6,
                    "pressure_bar": p,
                    "k_exact_mn_per_m": a * 1e-6,
                    "k_program_mn_per_m": b * 1e-6,
                }
            )
    return pd.DataFrame(out)


def sensitivity_table(rule: str = "reconstructed") -> ComparisonTable:
    """The numbers and trends stated for Figs 6.13–6.15 (§6.4.4.1–6.4.4.3)."""
    cur = sensitivity_curves(rule)
    at10 = cur[cur.pressure_bar == 10]
    m = at10[at10.study == "fig6.13"].set_index("pad_modulus_mpa")
    rows = []
    v, u, src = _pub("fig613_e_over_yield")
    s = load_table("ch6_surfaces").set_index("surface")
    rows.append(R("baseline pad E/sigma_y", v, s.loc["pad", "modulus_mpa"] / s.loc["pad", "yield_mpa"], "printed_digit", src,
                    {"differs": "the text's 40 contradicts its own baseline 8000/20 = 400; with 40 the pad beta would be 0.49 mm, not 14.33", "*": ""},
                    "-", scale=u))
    v, u, src = _pub("fig613_beta_pad")
    for e in (10000.0, 2000.0):
        rows.append(R(f"beta pad at E = {e:.0f} MPa", v, float(m.loc[e, "beta_pad_mm"]), "printed_digit", src,
                        "at constant E/sigma_y the pad Omega is unchanged, so beta equals the baseline 14.356 (Table 6.2 prints 14.35)",
                        "mm", scale=u))
    v, u, src = _pub("fig613_k_diff")
    dk = float(m.loc[10000.0, "k_program_mn_per_m"] - m.loc[1000.0, "k_program_mn_per_m"])
    rows.append(R("K(E=10000) - K(E=1000) at 10 bar, program path", v, dk, "printed_digit", src,
                    {"*": "only E' changes (9846 vs 1058 MPa) at constant E/sigma_y"}, "MN/m", scale=u))
    dke = float(m.loc[10000.0, "k_exact_mn_per_m"] - m.loc[1000.0, "k_exact_mn_per_m"])
    # graph-reading tolerance of each of the two program values, added (worst case)
    itf_hi = _study_interface(load_table("ch6_sensitivity").query("study == 'fig6.13' and pad_modulus_mpa == 10000").iloc[0], rule)
    itf_lo = _study_interface(load_table("ch6_sensitivity").query("study == 'fig6.13' and pad_modulus_mpa == 1000").iloc[0], rule)
    load = float(_program_load(10.0))
    tol = sum(ap.reading_uncertainty(load / it.constant()) * float(m.loc[e, "k_program_mn_per_m"])
              for it, e in ((itf_hi, 10000.0), (itf_lo, 1000.0)))
    rows.append(R("K(E=10000) - K(E=1000) at 10 bar, exact functions", v, dke, "gw_reading_sum", src,
                  "tolerance: graph-reading uncertainty of both program values", "MN/m", scale=tol))
    v, u, src = _pub("fig613_k_change")
    rows.append(R("relative change of K, E 10000 -> 1000 MPa", v, 100 * dk / float(m.loc[10000.0, "k_program_mn_per_m"]), "printed_digit", src, "'about 20 %'", "%", scale=u))
    rows.append(R("Fig 6.13: K rises with pad modulus (violations)", 0, _order_violations(m.index, m.k_exact_mn_per_m, True), "count", "§6.4.4.1", "", "count"))
    d = at10[at10.study == "fig6.14"]
    rows.append(R("Fig 6.14: lower disc E/sigma_y, higher K (violations)", 0, _order_violations(d.disc_e_over_yield, d.k_exact_mn_per_m, False), "count",
                    "§6.4.4.2", "", "count"))
    r = at10[at10.study == "fig6.15"]
    rows.append(R("Fig 6.15: lower disc rms, higher K (violations)", 0, _order_violations(r.disc_rms_um, r.k_exact_mn_per_m, False), "count",
                    "§6.4.4.3", "", "count"))
    rows.append(R("Fig 6.15: disc beta rises with rms (violations)", 0, _order_violations(r.disc_rms_um, r.beta_disc_mm, True), "count",
                    "§6.4.4.3", "", "count"))
    title = "Figs 6.13-6.15: sensitivity of K" + ("" if rule == "reconstructed" else f" (Omega rule {rule})")
    return compare(title, rows)


# --------------------------------------------------------------------------- force and nodal example
def piston_force() -> pd.DataFrame:
    """The total force at 10 bar: stated diameter vs the thesis's force, and K for each."""
    i = load_table("ch6_interface").iloc[0]
    d = float(i["piston_diameter_mm"])
    f_d = np.pi / 4 * d**2 * 1.0  # 1 MPa = 1 N/mm^2
    f_t = float(i["total_force_10bar_n"])
    itf = _interface_stiffness.thesis_interface("table")
    rows = [
        ("pi d^2/4 x 1 MPa, d = 46.84 mm (§6.4.5)", d, f_d),
        ("Appendix I: 10 x 173.5 N", np.sqrt(4 * 1735.0 / np.pi), 10 * float(i["force_per_bar_program_n"])),
        ("Ch 7 deck FTOT (used here)", np.sqrt(4 * f_t / np.pi), f_t),
    ]
    return pd.DataFrame(
        [{"source": s, "piston_diameter_mm": dd, "force_10bar_n": f, "k_10bar_exact_mn_per_m": itf.stiffness(f) * 1e-6} for s, dd, f in rows]
    )


def nodal_example() -> ComparisonTable:
    """§6.4.5: nodal stiffness of the most loaded node (eq 3.3)."""
    fi, _, src_f = _pub("nodal_force")
    ft, uft, src_t = _pub("total_force_example")
    kt, _, _ = _pub("k_10bar_fig612")
    kn, u, src = _pub("nodal_stiffness")
    i = load_table("ch6_interface").iloc[0]
    d = float(i["piston_diameter_mm"])
    rows = [
        R("total force, pi/4 x 46.84^2 x 1 MPa", ft, np.pi / 4 * d**2, "printed_digit", src_t,
            {"differs": "the stated arithmetic gives 1723.2 N; 1735 N is pi/4 x 47.0^2 (declared deviation ch6-piston-force)", "*": ""}, "N",
            scale=uft),
        R("total force used (Ch 7 deck FTOT)", ft, _interface_stiffness.line_force(10.0), "printed_digit", src_t, "", "N", scale=uft),
        R("nodal stiffness, thesis inputs (109.5 N, 1735 N, 496 MN/m)", kn, float(gw.nodal_stiffness([fi], kt * 1e6, ft)[0]) * 1e-6, "printed_digit", src,
            "eq 3.3 arithmetic", "MN/m", scale=u),
        R("nodal stiffness, our K (exact functions)", kn,
            float(gw.nodal_stiffness([fi], _interface_stiffness.thesis_contact_stiffness(10.0), _interface_stiffness.line_force(10.0))[0]) * 1e-6,
            "gw_figure_exact", src,
            {"*": "follows the total K: ours 487.2 MN/m vs the 496 read from Fig 6.12"}, "MN/m",
            scale=ap.reading_uncertainty(_interface_stiffness.line_force(10.0) / _interface_stiffness.thesis_interface().constant())),
        R("nodal stiffness, our K (program path)", kn,
            float(gw.nodal_stiffness([fi], ap.appendix_stiffness(float(_program_load(10.0)), _interface_stiffness.thesis_interface().constant(),
                                                                 _interface_stiffness.thesis_interface().disc.rms), ft)[0]) * 1e-6,
            "gw_figure", src, {"*": "follows the total K: 481.4 MN/m (Table 6.4) vs 496"}, "MN/m"),
    ]
    return compare("§6.4.5: nodal contact stiffness example", rows)


def all_tables() -> dict[str, ComparisonTable]:
    """Every Chapter 6 comparison table, by name (for the summary and the tests)."""
    return {
        "inputs": inputs_table(),
        "table_6_2": table_6_2(),
        "load_stiffness": load_stiffness_table(),
        "table_6_4": table_6_4(),
        "sensitivity": sensitivity_table(),
        "nodal": nodal_example(),
    }
