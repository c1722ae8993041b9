# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
#       format_version: '1.3'
#       jupytext_version: 1.19.7
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Chapter 5: contact pressure between pad and disc
#
# Chapter 5 of the thesis computes how the brake-line load is shared among the 53 nodes of the
# pad's friction face when the pad is pressed against the disc. Those nodal forces are the
# input of everything that follows: Chapter 7 gives each pad–disc coupling spring a stiffness
# proportional to its node's force ($k_i = F_i K / F$, eq 3.3), and the printed forces of the
# Chapter 7 input deck (Appendix II, F(201..253) and F(301..353)) are the thesis's own Chapter 5
# result for $\mu = 0.4$ at 10 bar.

# %% tags=["parameters", "hide-input"]
# The page's parameters (papermill's "parameters" cell). The exploration near the end (the contact solution at
# these parameters) follows them; Sections 2-8 compare with the thesis and always use its
# load cases (they say so when these differ).
mu = 0.4              # friction coefficient (§5.2.3: 0 and 0.4)
pressure_bar = 10.0   # line pressure, bar (§5.4.1: 10)
side = "inboard"      # "inboard" (piston-loaded) or "outboard" (paw-loaded) pad
abutment = "both"     # "both", "leading" or "trailing" abutment held (§5.4.3)

# %% tags=["remove-cell"]
# %matplotlib inline
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from squeal import declared_deviations, piston_area, published
from squeal.chapters.ch5 import ParametersNote, frame
from squeal.chapters.ch5 import overview as ov
from squeal.chapters.ch5 import plots as pc
from squeal.chapters.ch5 import tables as ct5

pd.set_option("display.precision", 3)
pd.set_option("display.max_colwidth", None)
pc.use_book_style()  # the book style: 100 dpi, >= 9 pt, Okabe-Ito colours, constrained layout


THESIS = dict(mu=0.4, pressure_bar=10.0, side="inboard", abutment="both")
PAGE = dict(mu=mu, pressure_bar=pressure_bar, side=side, abutment=abutment)
thesis_parameters_note = ParametersNote(THESIS, PAGE, "mu = 0.4, 10 bar, inboard pad, both abutments")

# %% tags=["nbval-check-output", "remove-input"]
ov.verdict_box()

# %% [markdown]
# This page recomputes the chapter:
#
# 1. the model and what had to be reconstructed;
# 2. the effect of friction on the piston- and paw-loaded pads (§5.4.1, Figs 5.5–5.6), and a
#    node-by-node comparison with the Appendix II forces;
# 3. the displaced shape and the lift of the trailing edge (Fig 5.7);
# 4. the effect of the line pressure (§5.4.2, Fig 5.8) and why it must be exactly linear;
# 5. the abutment arrangement (§5.4.3, Table 5.1, Fig 5.9);
# 6. the friction-material modulus (§5.4.4, Figs 5.10–5.11);
# 7. labelled variants (Poisson's ratio, brick formulation, gap elements, ear constraint);
# 8. the force distribution handed to Chapter 7, and what differs and why.
#
# The thesis used ABAQUS gap elements; we solve the same unilateral frictional contact problem
# exactly (`squeal.solve.lcp.solve_contact`: Schur complement on the face nodes and a linear
# complementarity problem), on the pad built from the transcribed Appendix II deck
# (`squeal.thesis.pad_contact.thesis_pad_contact`). The comparison tables and statistics are built
# in `squeal.chapters.ch5.tables` with the book's declared tolerances (`data/tolerances.csv`):
# contact counts exact, 5 % for forces, standard deviations and the friction shift, 5 % of
# the peak for the node-by-node symmetry of the frictionless case, 1 percentage point for
# differences between abutment cases, exact for the yes/no claims.

# %% [markdown]
# ## 1 The model
#
# **Thesis (§5.2.3).** The Chapter 4 brick model of the pad; backplate $E = 207$ GPa,
# friction material $E = 8$ GPa, $\nu = 0.25$ for both; the disc face rigid and flat; the
# pad held radially and circumferentially at the abutment ears; equal point forces on the
# backplate nodes touching the piston (inboard pad) or the two paw fingers (outboard pad);
# line pressure 0–10 bar; $\mu = 0$ and $0.4$ with the disc sliding continuously.
#
# **Ours.** The 144 bricks of the SUBPAD decks (incompatible modes, like ANSYS STIF45), the
# Chapter 5 materials, and these reconstructions, each a declared deviation:
#
# * Poisson's ratio 0.25 as the Chapter 5 text says, although the Chapter 4 decks ran with
#   ANSYS's default 0.3 (`ch5-poisson`; 0.3 is shown as a variant in section 7);
# * load $P = pA$ with $A = $ FTOT / 10 bar from the Chapter 7 deck (a 47.0 mm piston;
#   `ch5-load-area`), shared equally by the nodes of the decks' support springs — the
#   20-node piston ring and the 30 paw-finger nodes — which model the same piston and paw
#   contacts in Chapter 7 (§7.3.2);
# * the ears held ($u_x = u_y = 0$) at the back-face nodes that the decks keep as
#   abutment masters (`ch5-abutment-nodes`); normal to the disc only the contact holds the
#   pad;
# * exact contact with zero initial gaps instead of gap elements (`ch5-exact-contact`);
# * friction $\mu N$ along $e_\theta$ at every node in contact: the disc moves from the leading
#   edge ($\theta < 6°$) to the trailing edge ($\theta > 54°$) (`ch5-sliding-direction`);
# * the standard deviation of a force distribution is the population one over all 53 nodes
#   (`ch5-std-definition`, section 2).

# %% mystnb={"figure": {"caption": "Fig 5.3 (ours). The reconstructed load and support of the two pads (thesis Fig 5.3, figure lost), in the deck's cylindrical coordinates. Red: load nodes (support-spring nodes of SUBPAD1 / SUBPAD2); squares: ear nodes held in the leading- and trailing-edge abutment cases; circles: the 53 friction-face nodes that may touch the disc.", "name": "fig-ch5-model"}} tags=["hide-input"]
fig, ax = plt.subplots(1, 2, figsize=(8.4, 3.6), sharey=True)
for a, side, load in zip(ax, ("inboard", "outboard"), ("piston", "paw")):
    pc.model_plan(side, ax=a)
    a.set_title(f"{side} pad ({load} load)", fontsize=9)
ax[0].legend(fontsize=9, loc="lower left")
plt.show()

# %%
print(f"piston area A = {1e6 * piston_area():.1f} mm^2 (diameter {2e3 * np.sqrt(piston_area() / np.pi):.2f} mm); "
      f"load at 10 bar = {10e5 * piston_area():.1f} N")
r = ct5.solve("inboard", 0.4)
print(f"baseline solve: {r.result.method}, {r.result.iterations} iterations, {r.result.n_rigid_modes} rigid modes "
      f"held by contact alone, complementarity residual {r.result.complementarity_residual:.0e}")

# %% [markdown]
# ## 2 Friction, piston and paw (§5.4.1)
#
# **Thesis claim (§5.4.1).** At 10 bar the nodal forces are far from uniform, and without
# friction symmetric about the 30° centre line. Friction shifts them towards the leading edge
# for both pads. Under the piston, friction adds contact — every node ahead of the centre
# line, and one more at 48° on the inner radius — and lowers the peak from 114.9 N to
# 109.5 N. Under the paw all but three nodes (across the centre line at the inner radius)
# touch without friction; with friction 38 of 53 do (50 without). The Appendix II forces are
# the $\mu = 0.4$ case of both pads: 39 (piston) and 38 (paw) nodes in contact, peaks
# 109.5 N and 123.0 N.

# %% tags=["remove-input"]
thesis_parameters_note()

# %% mystnb={"figure": {"caption": "Figs 5.5\u20135.6 (ours). Nodal contact forces at 10 bar over the friction face (thesis Figs 5.5 and 5.6, drawn there as 3-D bars; here one tile per node, coloured by its force on one scale). Left and middle: ours without and with friction; right: the thesis's forces from the Appendix II deck (\u03bc = 0.4; its \u03bc = 0 figures are lost). Crosses: nodes out of contact. Top row: inboard pad, piston load; bottom row: outboard pad, paw load. The disc moves towards larger \u03b8.", "name": "fig-ch5-bars"}} tags=["hide-input"]
fig, axs = plt.subplots(2, 3, figsize=(8.4, 5.6), sharex=True, sharey=True)
for row, (side, load) in zip(axs, (("inboard", "piston"), ("outboard", "paw"))):
    panels = [(ct5.solve(side, 0.0), r"ours, $\mu$ = 0"), (ct5.solve(side, 0.4), r"ours, $\mu$ = 0.4"),
              (ct5.thesis_forces(side), r"thesis (App. II), $\mu$ = 0.4")]
    for ax, (f, title) in zip(row, panels):
        pc.force_tiles(f, vmax=125, title=f"{load}: {title}", ax=ax)
        ax.label_outer()
fig.colorbar(axs[0, 0].collections[0], ax=axs, shrink=0.8, label="nodal force (N)")
plt.show()

# %% mystnb={"figure": {"caption": "Fig 5.A (ours). The same forces as a map of the face (N, size and colour), ours at \u03bc = 0.4 beside the thesis's. Under the piston, ours loads the inner and outer edge rows (r = 80.5 and 116.5 mm) much more than the thesis, and the 98.5 and 107.5 mm rows less; under the paw, ours peaks at the trailing finger where the thesis peaks at the leading one.", "name": "fig-ch5-maps"}} tags=["hide-input"]
fig, ax = plt.subplots(2, 2, figsize=(8.4, 6.4), sharex=True, sharey=True)
for i, side in enumerate(("inboard", "outboard")):
    pc.force_map(ct5.solve(side, 0.4), vmax=125, title=f"{side}: ours, $\\mu$ = 0.4", ax=ax[i, 0])
    pc.force_map(ct5.thesis_forces(side), vmax=125, title=f"{side}: thesis (App. II)", ax=ax[i, 1])
fig.colorbar(ax[-1, 0].collections[0], ax=ax, shrink=0.6, label="nodal force (N)")
plt.show()

# %% [markdown]
# Summary statistics of each distribution (`contact_tables.summary`): nodes in contact, peak,
# population standard deviation, total, centre of force $(r, \theta)$, force on the leading-
# and trailing-edge nodes, trailing-edge nodes in contact, and the smallest gap opened at the
# trailing edge.

# %%
sf = ct5.summary_frame()
sf["centre_r_mm"] = 1e3 * sf.pop("centre_r_m")
sf["trailing_lift_um"] = 1e6 * sf.pop("trailing_lift_m")
frame(sf.round(3), digits=3)

# %% [markdown]
# **Which standard deviation?** The thesis does not say. Its Appendix II forces are the
# run of Table 5.1's last line (both abutments; peak 109.5 N), so they should give its
# 33.902 N. The population standard deviation over all 53 nodes comes closest; no definition
# gives all digits, and the rounding of the printed forces cannot move it by more than
# 0.04 N, so the deck's forces are close to, but not exactly, that run.

# %%
frame(ct5.std_definitions().round(3), digits=3, headers={"vs_table_5_1_pct": "against Table 5.1 (%)"})

# %% [markdown]
# **The leading-edge shift is fixed by statics.** The piston or paw load and the abutment
# reactions act in the plane of the back face; the contact and friction forces act on the
# friction face, a height $h = 17.25$ mm above it. Moments about in-plane axes through the
# back face give $P\,(\mathbf c_N - \mathbf c_L) = -h\,\mathbf F_t$: the centre of the contact
# forces $\mathbf c_N$ lies $h F_t / P \approx \mu h$ behind the centre of the load
# $\mathbf c_L$, against the friction resultant $\mathbf F_t$, whatever the mesh or the
# stiffness. Our solution satisfies this to round-off (`tests/test_contact_tables.py`). The
# thesis's forces, read the same way with our load centre, imply a moment arm of about 19 mm
# and a shift that is not parallel to $\mathbf F_t$; with the model's 17.25 mm they imply a
# load centre about 1.2 mm further out (piston) or 1.8 mm further in (paw) than ours and
# half a degree ahead of the centre line. So the thesis's load placement (or its friction
# moment) is not ours: its Fig 5.3 is lost, and our load nodes are a reconstruction.

# %%
rows = []
for side in ("inboard", "outboard"):
    for label, f in (("thesis (App. II)", ct5.thesis_forces(side)), ("ours", ct5.solve(side, 0.4))):
        m = ct5.implied_moment_arm(f, 0.4, side)
        rows.append({"side": side, "forces": label, "implied arm h (mm)": 1e3 * m["h_m"],
                     "shift not along F_t (mm)": 1e3 * m["perpendicular_m"],
                     "our load centre r (mm)": 1e3 * m["load_centre_r_m"],
                     "implied load centre r (mm)": 1e3 * m["inferred_load_centre_r_m"],
                     "implied load centre theta (deg)": m["inferred_load_centre_theta_deg"]})
frame(pd.DataFrame(rows).round(3), digits=3)

# %% tags=["nbval-check-output"]
ct5.friction_table()

# %% [markdown]
# ### Node by node against the Appendix II forces
#
# The thesis's forces for $\mu = 0.4$ and 10 bar are the one complete Chapter 5 result in
# print. The tolerances: an rms difference of 5 % of the thesis's peak, and the correlation
# that such an rms allows. The sums check equilibrium: our contact forces carry $pA$
# exactly (eq 3.2a); the thesis's piston-pad forces add up to 7.9 N less than the FTOT of
# its own deck, more than their printed rounding explains (the paw-pad forces balance).

# %% mystnb={"figure": {"caption": "Fig 5.B (ours). Our nodal forces against the thesis's (Appendix II), \u03bc = 0.4, 10 bar, one point per friction-face node; the line is equality. Piston: the points well above the line are the inner and outer edge rows (r = 80.5 and 116.5 mm), those well below it mostly the 98.5 mm row and the 42\u00b0 line.", "name": "fig-ch5-scatter"}} tags=["hide-input"]
fig, ax = plt.subplots(1, 2, figsize=(8.4, 4))
for a, side, load in zip(ax, ("inboard", "outboard"), ("piston", "paw")):
    st = ct5.nodewise_stats(side)
    pc.scatter_vs_thesis(ct5.solve(side, 0.4), ct5.thesis_forces(side), ax=a)
    a.set_title(f"{side} ({load}): r = {st['correlation']:.3f}, rms {st['rms_diff_n']:.1f} N", fontsize=9)
plt.show()

# %%
nw = ct5.nodewise("inboard")
nw["r_mm"] = (1e3 * nw.pop("r_m")).round(1)
row_means = nw.groupby("r_mm")[["thesis_n", "ours_n"]].mean().round(1)
frame(row_means.rename(columns={"thesis_n": "thesis (N)", "ours_n": "ours (N)"}).T, digits=1,
      caption="Row means of the piston-pad forces, μ = 0.4, by radius (mm)")

# %% tags=["nbval-check-output"]
ct5.nodewise_table()

# %% [markdown]
# ## 3 Displaced shape and trailing-edge lift (Fig 5.7)
#
# **Thesis claim (§5.4.1, Fig 5.7).** Under the piston with friction the trailing edge of the
# pad lifts off the disc. Ours: with $\mu = 0.4$ every node beyond 54° opens a gap of a few
# micrometres, and the whole 48° line except its inner node is open; without friction both
# ends curl away from the disc symmetrically. The pad is held normal to the disc only by the
# contact, so its tilt is free: friction tips it onto the leading edge.

# %% tags=["remove-input"]
thesis_parameters_note()

# %% mystnb={"figure": {"caption": "Fig 5.7 (ours). Displaced shape of the piston-loaded pad (thesis Fig 5.7), side view of the elements at r \u2265 104 mm (the outer band and the ears), displacements \u00d7 500 (grey: undeformed); the disc face is the black line. Left: \u03bc = 0; right: \u03bc = 0.4. Bottom: gap between each friction-face node and the disc, coloured by radius (mm).", "name": "fig-ch5-displaced"}} tags=["hide-input"]
fig = plt.figure(figsize=(8.4, 6))
for i, mu in enumerate((0.0, 0.4)):
    res = ct5.solve("inboard", mu)
    ax = fig.add_subplot(2, 2, i + 1)
    pc.displaced_shape(res, scale=500, r_min_mm=104, ax=ax)
    ax.set_title(f"$\\mu$ = {mu:g}, displacements × 500", fontsize=9)
    ax = fig.add_subplot(2, 2, i + 3)
    pc.gap_profile(res, ax=ax)
    ax.set_ylim(-0.3, 7)
fig.colorbar(ax.collections[-1], ax=fig.axes[-1], label="r (mm)")
plt.show()

# %% [markdown]
# ## 4 Line pressure (§5.4.2, Fig 5.8)
#
# **Thesis claim (§5.4.2).** From 1 to 10 bar the nodal forces grow in proportion to the
# pressure and the contact set does not change, with or without friction. The thesis shows
# this with a *specific reaction force* along the outermost arc: the mean force of two
# neighbouring nodes divided by their distance, so that the area under the curve is the force
# on the arc.
#
# **Why it must be exactly linear.** With zero initial gaps the contact problem is
# $K u = f + B\lambda$, $g = -S u_n \ge 0$, $\lambda \ge 0$, $g\cdot\lambda = 0$, with a load
# $f = p f_1$ and friction entering $B$ linearly ($\mu\lambda$). Every condition is unchanged
# if $(u, \lambda)$ and $p$ are multiplied by the same $c > 0$: the problem is *positively
# homogeneous*. So if $(u, \lambda)$ solves it at $p$, $(c u, c\lambda)$ solves it at $cp$;
# where the solution is unique, the contact set does not depend on $p$, and on a fixed
# contact set the equations are linear, so the forces are proportional to $p$. Linearity is
# thus a property of the problem, not a numerical finding. It survives the thesis's gap
# elements only because their initial gap changes nothing here: nothing but the contact holds
# the pad normal to the disc, so a uniform gap just translates the pad
# (`tests/test_contact_variants.py`). A non-uniform gap (a warped pad or disc), a pre-loaded
# support, or a nonlinear contact stiffness would make the contact patch grow with the load.

# %% tags=["remove-input"]
thesis_parameters_note()

# %% mystnb={"figure": {"caption": "Fig 5.8 (ours). Specific reaction force along the outer arc (nodes at r \u2265 116 mm) for 1, 5 and 10 bar (thesis Fig 5.8). Left: \u03bc = 0 (symmetric); right: \u03bc = 0.4 (shifted to the leading edge). Inset numbers: the trapezoidal area under each curve, N.", "name": "fig-ch5-fig58"}} tags=["hide-input"]
fig, ax = plt.subplots(1, 2, figsize=(8.4, 3.6), sharey=True)
for a, mu in zip(ax, (0.0, 0.4)):
    res = {p: ct5.solve("inboard", mu, p) for p in (1.0, 5.0, 10.0)}
    pc.specific_force_curves(res, ax=a)
    areas = [float((q.specific_n_per_m * q.distance_m).sum())
             for q in (ct5.specific_reaction_force(res[p]) for p in (1.0, 5.0, 10.0))]
    a.set_title(f"$\\mu$ = {mu:g}; areas " + ", ".join(f"{v:.0f}" for v in areas) + " N", fontsize=9)
    a.legend(fontsize=9)
plt.show()

# %%
for mu in (0.0, 0.4):
    sw = ct5.pressure_sweep(mu)
    ratio = sw.div(sw.columns.to_numpy() / 10.0, axis=1).sub(sw[10.0], axis=0).abs().to_numpy().max()
    print(f"mu = {mu:g}: contact counts at 1..10 bar = {sorted(set((sw > 0).sum()))}, "
          f"max |F(p) 10/p - F(10 bar)| / max F = {ratio / sw[10.0].max():.0e}")

# %% tags=["nbval-check-output"]
ct5.pressure_table()

# %% [markdown]
# ## 5 Abutment arrangement (§5.4.3, Table 5.1)
#
# **Thesis claim (§5.4.3).** Holding the pad at the leading ear, the trailing ear or both
# hardly changes the distribution: the same nodes stay in contact, the peaks differ by at most
# 3.4 N (3.1 %) and the standard deviations by 1.307 N (3.9 %), trailing-edge abutment
# highest (Table 5.1).

# %% tags=["remove-input"]
thesis_parameters_note()

# %% mystnb={"figure": {"caption": "Fig 5.9 (ours). Nodal forces (tile colour, one scale; crosses: out of contact) for the three abutment arrangements, piston load, \u03bc = 0.4, 10 bar (thesis Fig 5.9).", "name": "fig-ch5-abutments"}} tags=["hide-input"]
fig, axs = plt.subplots(1, 3, figsize=(8.4, 3.2), sharey=True)
for ax, ab in zip(axs, ("leading", "trailing", "both")):
    pc.force_tiles(ct5.solve("inboard", 0.4, 10.0, ab), vmax=125, title=f"{ab} abutment" + ("s" if ab == "both" else ""), ax=ax)
    ax.label_outer()
fig.colorbar(axs[0].collections[0], ax=axs, shrink=0.9, label="nodal force (N)")
plt.show()

# %% tags=["nbval-check-output"]
ct5.abutment_table()

# %% [markdown]
# Ours follows the thesis's ranking (trailing > both > leading for peak and spread), but it
# is two to three times as sensitive to the arrangement and, with only the trailing ear held,
# the leading corner lifts (33 nodes instead of 39–40). The sensitivity comes from *how* the
# ears are held: our reconstruction holds them at the back-face nodes, so the abutment reaction
# acts 2.4 mm off the backplate mid-plane and bends it. Holding the same ears through the
# backplate thickness (a variant, section 7) brings the differences down to 1.1 % and 2.7 %,
# but it also lets the ears resist the tilt, which shortens the friction shift. The thesis
# does not list its abutment nodes.

# %% [markdown]
# ## 6 Friction-material modulus (§5.4.4, Figs 5.10–5.11)
#
# **Thesis claim (§5.4.4).** With 1500, 4000, 8000 and 10 000 MPa (18.75 %, 50 %, 100 % and
# 125 % of the baseline), the pattern stays the same but a softer friction material brings more
# nodes into contact (43 at 1500 MPa, 39 at 10 000 MPa), lowers the peak and evens out the
# forces: the standard deviation rises with the modulus, though not linearly (Fig 5.11).

# %% tags=["remove-input"]
thesis_parameters_note()

# %% mystnb={"figure": {"caption": "Fig 5.10 (ours). Nodal forces (tile colour, one scale; crosses: out of contact) for the four friction-material moduli, piston load, \u03bc = 0.4, 10 bar, both abutments (thesis Fig 5.10).", "name": "fig-ch5-modulus-bars"}} tags=["hide-input"]
fig, axs = plt.subplots(2, 2, figsize=(8.4, 5.6), sharex=True, sharey=True)
for ax, E in zip(axs.flat, ct5.MODULI_PA):
    pc.force_tiles(ct5.solve("inboard", 0.4, 10.0, "both", E), vmax=125, title=f"E = {E / 1e6:.0f} MPa", ax=ax)
    ax.label_outer()
fig.colorbar(axs[0, 0].collections[0], ax=axs, shrink=0.8, label="nodal force (N)")
plt.show()

# %% mystnb={"figure": {"caption": "Fig 5.11 (ours). Standard deviation of the nodal forces (population, 53 nodes) and nodes in contact against the friction-material modulus (thesis Fig 5.11; the thesis's two printed counts as open squares). The thesis's std at 8000 MPa (Table 5.1, both abutments) is the open circle.", "name": "fig-ch5-fig511"}} tags=["hide-input"]
E = np.array(ct5.MODULI_PA)
sums = [ct5.summary(ct5.solve("inboard", 0.4, 10.0, "both", e)) for e in E]
pub = published(5)["value"]
fig, ax = plt.subplots(1, 2, figsize=(8.4, 3.2))
ax[0].plot(E / 1e6, [s["std_n"] for s in sums], "o-", label="ours")
ax[0].plot([8000], [pub["t51_std_both"]], "o", mfc="none", color="C3", label="thesis, Table 5.1")
ax[0].set(xlabel="friction material modulus (MPa)", ylabel="std of nodal forces (N)")
ax[0].legend()
ax[1].plot(E / 1e6, [s["n_contact"] for s in sums], "o-", label="ours")
ax[1].plot([1500, 10000], [pub["n_modulus_1500"], pub["n_modulus_10000"]], "s", mfc="none", color="C3",
           label="thesis, §5.4.4")
ax[1].set(xlabel="friction material modulus (MPa)", ylabel="nodes in contact")
ax[1].legend()
plt.show()

# %% tags=["nbval-check-output"]
ct5.modulus_table()

# %% [markdown]
# ## 7 Variants (labelled; not the faithful model)
#
# Each variant changes one choice the thesis leaves open (`squeal.thesis.pad_contact_variants`):
# Poisson's ratio 0.3 (the decks' ANSYS default); plain trilinear bricks (like a fully
# integrated ABAQUS C3D8, stiffer in bending than the incompatible-mode brick); ABAQUS-style
# gap elements with a finite stiffness $k$, in multiples of the axial stiffness of the friction
# material under one node, $k_0 = E A_0/(53\,t) = 39$ MN/m (one with a 10 µm initial gap);
# and the ears held through the backplate thickness. None is tuned to a thesis number.

# %% tags=["remove-input"]
thesis_parameters_note()

# %%
vf = ct5.variants_frame()
frame(vf.round(3), digits=3)

# %% [markdown]
# No variant brings the node-by-node pattern close to the thesis's (the correlation stays at
# 0.85–0.93): the rows that differ most — the inner and outer edge rows under the piston —
# sit directly under our load nodes, so the difference is most likely the load placement of
# the lost Fig 5.3, as the statics of section 2 also indicate. Poisson's ratio moves the peak
# by about 3 %; softer gap elements spread the contact; holding the ears through the
# thickness makes the three abutment cases nearly alike.
#
# The gap-element solution converges to the exact one as $k$ grows, with an error of order
# $1/k$:

# %%
frame(ct5.penalty_convergence())

# %% [markdown]
# ## Exploration: the contact solution at the page's parameters
#
# The pad, friction coefficient, line pressure and abutment case of the parameters cell (by
# default the thesis's baseline: inboard pad, μ = 0.4, 10 bar, both abutments). Exploration,
# not comparison: the other sections use the thesis's load cases.

# %% mystnb={"figure": {"caption": "Fig 5.C (ours, at the page's parameters). Nodal contact forces over the friction face (tile colour; crosses: out of contact) for the parameters cell's pad, \u03bc, line pressure and abutment case.", "name": "fig-ch5-page-parameters"}} tags=["hide-input"]
r_page = ct5.solve(side, mu, pressure_bar, abutment)
sm = ct5.summary(r_page)
print(f"{side} pad, mu = {mu:g}, {pressure_bar:g} bar, abutment {abutment}: {sm['n_contact']} nodes in contact, "
      f"largest force {sm['max_n']:.1f} N, total {sm['sum_n']:.1f} N")
fig, ax = plt.subplots(figsize=(5.2, 3.4))
pc.force_tiles(r_page, title=f"{side}, $\\mu$ = {mu:g}, {pressure_bar:g} bar, {abutment}", ax=ax)
fig.colorbar(ax.collections[0], ax=ax, label="nodal force (N)")
plt.show()

# %% [markdown]
# ## The force distribution handed to Chapter 7
#
# `contact_tables.ch5_force_distribution(side, mu=0.4, pressure_bar=10.0)`
# returns our nodal forces indexed like the Appendix II forces (`deck.nodal_forces`), so
# Chapter 7 can run with the thesis's forces (faithful) or with ours (recomputed):

# %%
f7 = pd.DataFrame({side: ct5.ch5_force_distribution(side).to_numpy() for side in ("inboard", "outboard")},
                  index=pd.RangeIndex(1, 54, name="pair"))
print(f"sums: inboard {f7.inboard.sum():.2f} N, outboard {f7.outboard.sum():.2f} N; "
      f"nodes in contact {int((f7.inboard > 0).sum())} / {int((f7.outboard > 0).sum())}")

# %% [markdown]
# ## Declared deviations of this chapter

# %% tags=["remove-input", "hide-output"]
frame(declared_deviations("5").drop(columns=["chapter"]))

# %% [markdown]
# ## 8 What differs, and why
#
# * **Reproduced.** Peak force with friction (piston, −4.8 %), symmetry without friction,
#   the shift towards the leading edge and the lift of the trailing edge, exact linearity in
#   pressure with a fixed contact set, the ranking of the abutment cases and two of the three
#   Table 5.1 lines, the contact count with the leading-edge abutment and at 10 000 MPa, and
#   the trends of the modulus study (Fig 5.11).
# * **Close.** The frictionless piston peak (−9 %), the paw peak with friction (−8 %), the
#   size of the leading-edge shift (−10 to −12 %), the leading-edge line of Table 5.1.
# * **Differs.** Every contact count that is off by one node or more: piston with friction
#   40 against 39, paw 38 / 35 against 50 / 38 without / with friction, trailing-edge
#   abutment 33 against 39, 1500 MPa 41 against 43 (counts are compared exactly; edge nodes
#   carry a few newtons, so one reconstructed detail moves one or two). In the paw case
#   without friction our inner edge lifts over the middle of the pad — the region that the
#   thesis's own $\mu = 0.4$ forces also leave out. The node-by-node pattern (correlation
#   0.86 piston, 0.91 paw), the abutment sensitivity (twice to three times the thesis's), and
#   node 4722, which friction does not bring into contact in ours.
#   The likely causes, with the evidence above: the load nodes (Fig 5.3 is lost; the thesis's
#   forces imply a different load centre by statics), the abutment nodes (not listed; their
#   level through the backplate changes the spread of Table 5.1 by a factor of 4–6), and the
#   thesis's piston-pad forces not balancing its own load (7.9 N short). With node 838 read
#   at 57° (the primary pad reading, see {doc}`readings`) node 4838 has a mirror partner, so
#   the frictionless cases can be checked for symmetry node by node.
#
