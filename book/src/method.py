# ---
# jupyter:
#   jupytext:
#     formats: ipynb,src//py:percent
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
# # Method: friction coupling and complex eigenvalues
#
# Every chapter of this book rests on one idea from Chapter 3 of the thesis
# {cite}`thesis1995`: squeal is taken to be a *self-excited* vibration of the pads and the
# disc, and the linearised equations of motion of the brake, with friction coupling the
# parts, tell whether such a vibration can grow. This page follows the method in four steps:
#
# 1. the friction interface element that couples a disc node to a pad node (§3.5.1,
#    eqs 3.4–3.18), derived step by step and checked against the package's element;
# 2. complex eigenvalue analysis (§3.7–3.8): what the real part $\sigma$ and the imaginary
#    part $\omega$ of an eigenvalue mean, and how the thesis printed them;
# 3. the mechanism, *mode coupling*, on the smallest model that shows it — two degrees of
#    freedom — where two frequencies merge as friction grows (the behaviour the thesis
#    describes for its unstable modes in §7.3 and §9.1 iv);
# 4. how this book solves the large problem quickly (a projection on a fixed basis) and how
#    far its eigenvalues are from direct solves of the thesis model.

# %% tags=["remove-cell"]
# %matplotlib inline
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from IPython.display import HTML, display

from squeal.chapters import method as mt
from squeal.chapters.page import frame

pd.set_option("display.precision", 3)
TWO_PI = 2 * np.pi

# %% [markdown]
# ## 1 The friction interface element (§3.5.1)
#
# **Assumptions.** The disc slides past both pads in one direction at constant speed, and
# the brake is held at a steady state: a steady normal force $N$ presses each pad node on the
# disc and a steady friction force $\mu N$ acts along the sliding direction. The thesis's
# element describes only the *perturbation* about that state (§3.5.1, items i–iv):
#
# - the normal force changes in proportion to the change of the gap between the two nodes,
#   through a contact spring of stiffness $k_c$ (the nodal contact stiffness of Chapter 6);
# - the friction force changes with the normal force by Amontons' law applied to the
#   increments, $dF = \mu\, dN$ (eqs 3.10–3.11). The steady parts cancel in the equation of
#   the perturbation, so only the increments enter the element.
#
# **Two nodes, one direction (eqs 3.4–3.9).** Take a disc node 1 and the facing pad node 2,
# with $z$ normal to the friction face and $y$ along the sliding direction. If the nodes move
# normally by $z_1$ and $z_2$, the normal force on the pad changes by
#
# $$
# dN = k_c\,(z_1 - z_2),
# $$
#
# positive (more compression) when the nodes approach and negative when they separate
# (eqs 3.6–3.9 distinguish the two cases; one signed formula covers both). The friction
# increment follows it, $dF = \mu\,dN$ (eq 3.11), and acts along $y$. The disc node receives
# the opposite forces (eq 3.13).
#
# **Matrix form (eqs 3.12–3.16).** Collecting the forces on the four DOFs
# $u = (y_1, z_1, y_2, z_2)$ gives $f = K_r\,u$ with a matrix that has only two non-zero
# columns — the normal displacements — because only the gap change generates forces. For the
# outboard pad (eq 3.17, the disc moving towards $+y$ and $z$ pointing from the disc to the
# outboard pad):
#
# $$
# \begin{bmatrix} F_{y1}\\ F_{z1}\\ F_{y2}\\ F_{z2}\end{bmatrix}
# = \begin{bmatrix}
#   0 & -\mu k_c & 0 & \mu k_c\\
#   0 & -k_c & 0 & k_c\\
#   0 & \mu k_c & 0 & -\mu k_c\\
#   0 & k_c & 0 & -k_c
# \end{bmatrix}
# \begin{bmatrix} y_1\\ z_1\\ y_2\\ z_2\end{bmatrix} = K_r\,u .
# $$
#
# The inboard pad lies on the other side of the disc, so its normal points the other way
# relative to the sliding direction and the sign of the friction rows flips (eq 3.18,
# $K_r'$: $\mu k_c \to -\mu k_c$ in rows 1 and 3). In the simpler two-node sketch of
# eqs 3.12–3.16 the thesis prints the third row of eq 3.14 as $(0, -\mu k_c, 0, -\mu k_c)$;
# eq 3.13 ($F_{x2} = -F_{x1}$) requires $(0, -\mu k_c, 0, +\mu k_c)$, the pattern of
# eq 3.17. We take it as a misprint: eq 3.17 is what the thesis's deck enters.
#
# **Into the equation of motion (eqs 3.62–3.64).** Summed over all pairs, the interface
# forces $K_f u = \sum_e K_r^e u$ appear on the right-hand side of
# $M\ddot u + K u = K_f u$; moved to the left,
#
# $$
# M\ddot u + (K - K_f)\,u = 0 .
# $$
#
# So each element adds $K^e = -K_r$ to the stiffness. It splits into a symmetric part — an
# ordinary spring $k_c$ between $z_1$ and $z_2$ — and an unsymmetric, rank-one friction part:
#
# $$
# K^e = k_c\, n\, n^{\mathsf T} + s\,\mu k_c\, t\, n^{\mathsf T},\qquad
# n = e_{z1} - e_{z2},\quad t = e_{y1} - e_{y2},\quad s = \pm 1,
# $$
#
# with $s = +1$ for the outboard pad and $-1$ for the inboard pad. Friction makes $K$
# unsymmetric — and only friction: with $\mu = 0$ the stiffness is symmetric and every
# eigenvalue is purely imaginary. In the thesis the element is an ANSYS MATRIX27
# stiffness-matrix element {cite}`ansys50`; here it is
# `squeal.fe.elements.interface.interface_stiffness`. Its matrices at $k_c = 1$, $\mu = 0.4$:

# %%
parts = mt.element_matrices(k=1.0, mu=0.4, side="outboard")
display(frame(parts["force"], caption="Force matrix K_r, eq 3.17 (f = K_r u)"),
        frame(parts["normal"] + parts["friction"],
              caption="Stiffness contribution K^e = −K_r = normal part + friction part"))

# %% tags=["nbval-check-output", "remove-input"]
sides, lines = [], []
for side in ("outboard", "inboard"):
    p = mt.element_matrices(k=1.0, mu=0.4, side=side)
    asym = p["stiffness"] - p["stiffness"].T
    rows = p["force"].to_numpy().round(3).tolist()
    same = np.allclose(asym, p["friction"] - p["friction"].T)
    lines.append(f"{side}: K_r rows = {rows}; K^e - K^eT equals the friction part's: {same}")
    sides.append({"pad": side, "K_r rows (k_c = 1, μ = 0.4)": "; ".join(str(r) for r in rows),
                  "K^e − K^eT is the friction part's": same})
frame(pd.DataFrame(sides), text="\n".join(lines))

# %% [markdown]
# Each pair's $k_c$ is its share of the total contact stiffness $K_c$ in proportion to its
# static contact force from Chapter 5, $k_i = (F_i/F_{TOT})\,K_c$ (eq 3.3), so the coupled
# system is linear in $K_c$ and in $\mu$:
#
# $$
# K(K_c, \mu) = K_s + K_c\,\big(\hat K_n + \mu\,\hat K_\mu\big),
# $$
#
# with $K_s$ the structure (disc, pads, support springs) and $\hat K_n$, $\hat K_\mu$ the
# interface parts at unit $K_c$ and $\mu$. This is what lets a whole sweep share one basis
# (Section 4).

# %% [markdown]
# ## 2 Complex eigenvalues and what σ and ω mean (§3.7–3.8)
#
# Solutions of $M\ddot u + C\dot u + K u = 0$ of the form $u = \phi\, e^{st}$ satisfy the
# quadratic eigenproblem (eq 3.29)
#
# $$
# \left(s^2 M + s\,C + K\right)\phi = 0,\qquad s = \sigma \pm j\,\omega .
# $$
#
# The thesis neglects damping ($C = 0$), as does this book. A mode then behaves as
# $\phi\, e^{\sigma t} e^{\pm j\omega t}$ (eq 3.30):
#
# - $\omega$ (rad/s) is its angular frequency, $f = \omega/2\pi$ in Hz;
# - $\sigma$ (1/s) is its growth rate: the amplitude grows by the factor $e$ every $1/\sigma$
#   seconds if $\sigma > 0$ (unstable: a candidate for squeal) and decays if $\sigma < 0$.
#
# Adding the mode and its conjugate gives a real motion
# $2e^{\sigma t}|\phi|\cos(\omega t + \arg\phi)$ at every DOF (§7.2.1, eqs 7.3–7.7): with
# a complex $\phi$ the DOFs do not move in phase, so a complex mode has no fixed nodal lines — the chapter pages animate such modes
# and study the phase between the pads and the disc.
#
# With $K$ symmetric and $M$ positive definite every $s$ is purely imaginary; an unsymmetric
# $K$ allows complex pairs {cite}`wilkinson1965`. Since the matrices are real, eigenvalues
# come in conjugate pairs; the package returns the half plane $\omega \ge 0$.
#
# **Units of the thesis's real parts.** The thesis prints the ANSYS 5.0A output, eigenvalues
# written as "real part + j frequency" with the frequency in Hz. ANSYS prints the whole
# complex number divided by $2\pi$, so the printed real part is most likely $\sigma/2\pi$,
# not $\sigma$. Inside the package $\sigma$ is always in 1/s; the chapter pages show real
# parts as $\sigma/2\pi$ and compare the thesis's numbers both ways. The conversion on one of
# the thesis's printed eigenvalues (7.5 + 8917j, §7.3.1):

# %% tags=["nbval-check-output", "remove-input"]
s = mt.from_ansys(7.5, 8917.0)
print(f"printed 7.5 + 8917j  ->  s = {s.real:.2f} + {s.imag:.1f}j  (sigma in 1/s, omega in rad/s)")
re_hz, f_hz = mt.to_ansys(s)
print(f"back to the printed form: {re_hz:.4g} + {f_hz:.6g}j;  e-folding time 1/sigma = "
      f"{1e3 / s.real:.1f} ms, about {s.imag / TWO_PI / s.real:.0f} cycles")

# %% [markdown]
# ## 3 Mode coupling on two degrees of freedom
#
# Why does friction make a mode unstable? The thesis's answer (§7.3, §9.1 iv) is that two
# modes of the coupled system approach each other in frequency as the contact stiffness
# grows, meet, and then continue as a pair with the same frequency and real parts of
# opposite sign — one growing, one decaying — until they separate again. The same
# mechanism appears in the smallest model that has it: a mass pressed on a moving belt,
# held by two inclined springs, with a normal contact spring $k_3$ and friction
# {cite}`hoffmann2002` (`squeal.physics.lumped.HoffmannModel`; our parameters are
# illustrative). Friction adds $\mu k_3$ to one off-diagonal term only,
#
# $$
# M = m I,\qquad
# K(\mu) = \begin{bmatrix} k_{11} & k_{12} + \mu k_3\\ k_{12} & k_{22} + k_3\end{bmatrix},
# $$
#
# and with $\lambda = -s^2$ the characteristic equation gives
#
# $$
# \lambda = \frac{T \pm \sqrt{D(\mu)}}{2m},\qquad T = k_{11} + k_{22} + k_3,\qquad
# D(\mu) = (k_{11} - k_{22} - k_3)^2 + 4k_{12}(k_{12} + \mu k_3).
# $$
#
# For $k_{12} < 0$, $D$
# falls as $\mu$ grows: the two frequencies approach, coincide where $D = 0$ (at
# $\mu_{crit}$), and beyond it $\lambda$ is a complex pair, i.e. $s = \pm\sigma + j\omega$.
# The figure sweeps $\mu$ with the general complex eigen-solver and the closed form.

# %%
model2 = mt.two_dof_model()
mus = np.linspace(0.0, 0.6, 121)
locus = mt.two_dof_locus(mus, model2)
print(f"closed-form onset mu_crit = {model2.mu_crit:.4f}, coalescence at omega = "
      f"{model2.omega_crit:.4f} rad/s")

# %% tags=["nbval-check-output", "remove-input"]
dev = np.abs(locus[["sigma", "omega"]].to_numpy() - locus[["sigma_closed", "omega_closed"]].to_numpy())
unstable = locus[locus["sigma"] > 1e-9]
print(f"solver vs closed form over {len(mus)} values of mu: max |difference| = {dev.max():.1e}")
print(f"first mu of the sweep with sigma > 0: {unstable['mu'].min():.3f} "
      f"(closed form {model2.mu_crit:.4f})")

# %% mystnb={"figure": {"caption": "Fig M.1 (ours). Mode coupling in the two-degree-of-freedom friction model. Left: the two frequencies approach as the friction coefficient grows and merge at the critical value (dashed line); right: up to it both real parts are zero, beyond it they split into a growing (\u03c3 > 0, unstable) and a decaying mode of equal frequency. Lines: the complex eigen-solver; dots: the closed form (every tenth point).", "name": "fig-method-coupling"}} tags=["hide-input"]
fig, ax = plt.subplots(1, 2, figsize=(8.4, 3.4), sharex=True)
for b, colour in ((0, "#0072B2"), (1, "#D55E00")):
    d = locus[locus["branch"] == b]
    ax[0].plot(d["mu"], d["omega"], color=colour, label=f"mode {b + 1}")
    ax[1].plot(d["mu"], d["sigma"], color=colour, label=f"mode {b + 1}")
    ax[0].plot(d["mu"][::10], d["omega_closed"][::10], "o", color=colour, ms=3)
    ax[1].plot(d["mu"][::10], d["sigma_closed"][::10], "o", color=colour, ms=3)
for a in ax:
    a.axvline(model2.mu_crit, color="0.4", ls="--", lw=1)
    a.set_xlabel(r"friction coefficient $\mu$")
    a.grid(alpha=0.3)
ax[0].set_ylabel(r"frequency $\omega$ (rad/s)")
ax[1].set_ylabel(r"real part $\sigma$ (1/s)")
ax[0].legend(loc="lower right")
ax[1].annotate("onset", (model2.mu_crit, 0.0), xytext=(model2.mu_crit + 0.04, 0.08),
               arrowprops=dict(arrowstyle="->", color="0.3"))
fig.tight_layout()
plt.show()

# %% [markdown]
# In the brake model the parameter that is swept is usually the contact stiffness $K_c$ (the
# line pressure), not $\mu$, but the picture is the same: a pair of modes of the pad–disc
# system meets over a range of $K_c$ and separates again (Chapter 7, root loci). The thesis
# reads the upper end of such a range as the reason squeal favours low pressures (§9.1 vi).

# %% [markdown]
# ## 4 Solving the brake model: projection on a fixed basis
#
# The thesis's coupled model (Chapter 7) has a few hundred master DOFs after Guyan reduction
# {cite}`guyan1965`; the full finite element model has thousands. A direct solve —
# shift-invert Arnoldi iterations covering the band 2–11 kHz — takes a fraction of a second
# here (6–12 hours in 1995, §7.2). For sweeps the package goes faster with a projection: the
# eigenvectors are sought as $u = \Phi q$ in a fixed real basis $\Phi$, and the small dense
# problem
#
# $$
# \left(s^2\,\Phi^{\mathsf T} M \Phi + \Phi^{\mathsf T} K(K_c, \mu)\, \Phi\right) q = 0
# $$
#
# is solved at each sweep point (`squeal.solve.projection`). Because $K$ is linear in $K_c$
# and $\mu$, the projected matrices $\Phi^{\mathsf T} K_s \Phi$, $\Phi^{\mathsf T}\hat K_n\Phi$
# and $\Phi^{\mathsf T}\hat K_\mu\Phi$ are formed once per sweep.
#
# **Why it is accurate.** The basis holds the real modes of the three uncoupled components
# (disc, inboard pad, outboard pad, each on its supports) up to three times the top of the
# band, plus, for every loaded interface pair, the residual-flexibility (static-correction)
# responses to its two force patterns, the normal $n$ and the tangential $t$ of Section 1:
#
# $$
# X = \left(K_s^{-1} - \Phi_m \Lambda_m^{-1}\Phi_m^{\mathsf T}\right) L,\qquad
# L = [\,n_1, t_1, n_2, t_2, \dots],
# $$
#
# M-orthonormalised against the modes. Every force the interface elements can apply is a
# combination of the columns of $L$, so the basis represents the static response to any
# interface force exactly, whatever $K_c$ and $\mu$ are; the retained modes carry the
# dynamics in the band and the truncated ones contribute mainly their static part, which
# $X$ supplies. Component modes alone represent the local deformation at the friction face
# poorly, and the real parts — differences of two nearly equal frequencies in a coalescing
# pair — suffer first.
#
# **Measured error.** Direct against projected eigenvalues of the thesis model (as run:
# Guyan superelements, $K_s$ = 24 MN/m, μ = 0.4) over the thesis's sweep $K_c$ = 50–600 MN/m
# (12 values), every direct eigenvalue in 2–11 kHz paired with its projected one:

# %%
err = mt.projection_error()

# %% tags=["nbval-check-output", "remove-input"]
lines = []
for _, r in err.iterrows():
    kind = "modes only" if r["interface_vectors"] == 0 else "modes + interface vectors"
    lines.append(f"cut-off {r['cutoff_khz']:.1f} kHz, {kind:>25}: basis {int(r['basis_size']):3d}, "
                 f"{int(r['eigenvalues'])} eigenvalues, max |d sigma| = {r['max_dsigma']:.2g} 1/s, "
                 f"max |d f| = {r['max_df_hz']:.2g} Hz")
frame(err, headers={"cutoff_khz": "cut-off (kHz)", "interface_vectors": "interface vectors",
                    "basis_size": "basis", "max_dsigma": "max |Δσ| (1/s)",
                    "max_df_hz": "max |Δf| (Hz)", "max_rel_ds": "max |Δs|/|s|"},
      digits={"cutoff_khz": 1, "max_dsigma": "{:.2g}", "max_df_hz": "{:.2g}", "max_rel_ds": "{:.1e}"},
      text="\n".join(lines))

# %% [markdown]
# With the component modes alone (first row) real parts are off by hundreds of 1/s — as
# large as the real parts the thesis reports — although the frequencies are within a few
# per cent. Both ingredients are needed: with the interface vectors but modes only up to
# the top of the band (second row) the error is still hundreds of 1/s; with modes up to
# 16.5 kHz it falls to about 2 1/s, and with the default basis (33 kHz cut-off, last row) the largest error over the whole sweep is a few hundredths of
# 1/s in $\sigma$ and of a hertz in frequency, three orders of magnitude below the smallest
# real part the book compares (about 5 1/s) and far below the 3 % frequency tolerance. The
# chapter pages therefore sweep with the projection and check single points directly.
