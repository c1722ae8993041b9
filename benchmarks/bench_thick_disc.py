"""Thick discs: thin vs Mindlin shells vs solids, and mesh convergence of ours and CalculiX.

Run: ``.venv/bin/python benchmarks/bench_thick_disc.py [max_level]`` (not part of ``make bench``:
the finest solids take minutes; needs ``ccx`` for the CalculiX columns, skipped without it).

The disc is the issue-20 example: a 70-140 mm x 12 mm cast-iron annulus (E = 110 GPa,
nu = 0.28, rho = 7200 kg/m^3) clamped at its bore (shells: all six DOFs of the inner edge;
solids: the three translations of every bore node).  Modes are matched by their Ch 4 labels
(nodal diameters, nodal circles, in-plane / out-of-plane; CalculiX's from its shapes).

1. ``shells``: out-of-plane (d, 0) frequencies of the thin (Kirchhoff, DKQ) and Mindlin (MITC4)
   shells on the issue's 8 x 72 mesh and on 8 x 144, and CalculiX S4 (a C3D8I brick layer) on
   8 x 72, as deviations from the finest 20-node solid.
2. ``convergence``: solid meshes at level k (2k rings, 24k segments, k layers): ours plain
   8-node (C3D8), ours Taylor incompatible modes, CalculiX C3D8I (levels 1 to 2 * max_level),
   ours 20-node (= CalculiX C3D20 on the same mesh, :mod:`squeal.fe.elements.hex20`; levels
   1 to max_level).
"""

import os
import sys
import tempfile
import time

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import pandas as pd  # noqa: E402

from squeal.brake.modal import part_modes  # noqa: E402
from squeal.brake.parts import disc_from_geometry  # noqa: E402
from squeal.brake.solid import (  # noqa: E402
    disc_from_solid_mesh_file,
    labelled_field_modes,
    solid_disc_mesh,
    write_solid_disc_inp,
)
from squeal.io.export import ccx_available, inp_text, run_calculix  # noqa: E402

A, B, H = 0.070, 0.140, 0.012
MAT = dict(E_pa=110e9, nu=0.28, rho=7200.0)
F_MAX = 25000.0


def _first(table, plane="out-of-plane", circles=0):
    t = table[(table["plane"] == plane) & (table["nodal_circles"] == circles)]
    return t.groupby("nodal_diameters")["f_hz"].min()


def _solid(level, quadratic, formulation=None, tmp=None):
    path = os.path.join(tmp, f"disc_{level}_{int(quadratic)}.inp")
    write_solid_disc_inp(path, *solid_disc_mesh(A, B, H, 2 * level, 24 * level, level,
                                                quadratic=quadratic))
    return disc_from_solid_mesh_file(path, formulation=formulation, **MAT)


def _ccx(disc, n_modes, **kw):
    r = run_calculix(inp_text(disc.mesh, disc.fixed_dofs(), n_modes=n_modes, **kw))
    return labelled_field_modes(r.freq_hz, r.node_ids, r.coords, r.displacements, disc)


def shells(ref_level=3, tmp=None):
    cols = {}
    for shell in ("kirchhoff", "mindlin"):
        for ns in (72, 144):
            d = disc_from_geometry(A, B, H, n_radial=8, n_segments=ns, shell=shell, **MAT)
            cols[f"{shell} 8x{ns}"] = _first(part_modes(d, 1.0, F_MAX).table)
    if ccx_available():
        d = disc_from_geometry(A, B, H, n_radial=8, n_segments=72, shell="mindlin", **MAT)
        cols["ccx S4 8x72"] = _first(_ccx(d, 60, shell_type="S4"))
    ref = _first(part_modes(_solid(ref_level, True, tmp=tmp), 1.0, F_MAX).table)
    dev = pd.DataFrame(cols).div(ref, axis=0).sub(1).mul(100).round(2)
    dev.insert(0, f"solid hex20 L{ref_level} (Hz)", ref.round(1))
    return dev


def convergence(linear=(1, 2, 3, 4, 5, 6), quadratic=(1, 2, 3), tmp=None, f_max=10000.0):
    """Frequencies (Hz) by label, model and level; 8-node ladders go finer than the 20-node one."""
    rows = []

    def add(name, k, tab):
        for plane in ("out-of-plane", "in-plane"):
            for d, f in _first(tab, plane).items():
                rows.append(dict(level=k, model=name, plane=plane, nd=int(d), f_hz=f))

    for k in sorted(set(linear) | set(quadratic)):
        t = time.perf_counter()
        if k in linear:
            add("ours C3D8 (plain)", k, part_modes(_solid(k, False, "plain", tmp), 1.0, f_max).table)
            tay = part_modes(_solid(k, False, "taylor", tmp), 1.0, f_max).table
            add("ours hex8 Taylor", k, tay)
            if ccx_available():
                c = _ccx(_solid(k, False, "taylor", tmp), int((tay["f_hz"] < f_max).sum()) + 4)
                add("ccx C3D8I", k, c[c["f_hz"] < f_max])
        if k in quadratic:
            add("ours hex20 (= C3D20)", k, part_modes(_solid(k, True, tmp=tmp), 1.0, f_max).table)
        print(f"level {k}: {time.perf_counter() - t:.1f} s", file=sys.stderr)
    return pd.DataFrame(rows).pivot_table(index=["plane", "nd"], columns=["model", "level"],
                                          values="f_hz")


if __name__ == "__main__":
    top = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    pd.set_option("display.width", 250)
    pd.set_option("display.max_columns", None)
    with tempfile.TemporaryDirectory() as tmp:
        print("== shells against the 20-node solid: deviation in % (out-of-plane, 0 circles) ==")
        print(shells(top, tmp).to_string())
        print("\n== solid mesh convergence (Hz) ==")
        conv = convergence(tuple(range(1, 2 * top + 1)), tuple(range(1, top + 1)), tmp)
        print(conv.round(1).to_string())
        ref = conv[("ours hex20 (= C3D20)", top)]
        finest = {m: conv[(m, max(lv for mm, lv in conv.columns if mm == m))]
                  for m in dict.fromkeys(m for m, _ in conv.columns)}
        print(f"\n== each model's finest level: deviation from ours hex20 level {top} in % ==")
        print(pd.DataFrame(finest).div(ref, axis=0).sub(1).mul(100).round(3).to_string())
