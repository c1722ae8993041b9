"""Export meshes to Abaqus/CalculiX ``.inp`` and VTK ``.vtu``; run CalculiX.

The ``.inp`` writer maps our elements to CalculiX types:

========================  ===============================================
ours                      CalculiX
========================  ===============================================
``shell4``                ``S4`` (CalculiX expands it to a C3D8I layer:
                          a Mindlin-type shell, unlike our Kirchhoff DKQ)
``hex8`` (8 unique nodes) ``C3D8I`` (incompatible modes); ``C3D8`` for a
                          block with option ``brick='plain'``
``hex20``                 ``C3D20`` (27-point Gauss, as ours)
``hex8`` prism I,J,K,K,   ``C3D6`` (linear wedge I,J,K,M,N,O: the same
M,N,O,O                   interpolation as the collapsed trilinear brick)
other degenerate ``hex8`` ``C3D8`` with repeated nodes
``spring`` with ``dof``   ``SPRING2`` (``SPRING1`` for ground springs)
``spring`` along line     ``SPRINGA``
========================  ===============================================

Nodal frames (NROTAT) become one ``*TRANSFORM, TYPE=R`` per node; constraints
are written as ``*BOUNDARY`` in those frames.  Materials and sections are
grouped by identical (E, nu, rho) and thickness.  One ``*FREQUENCY`` step.

meshio writes the ``.vtu`` files (nodes and cells; mode shapes as point data).
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import tempfile
from dataclasses import dataclass

import numpy as np

from squeal.io.deck import DOF_NAMES
from squeal.io.deferred import meshio

__all__ = ["write_inp", "inp_text", "write_vtu", "mode_point_data", "ccx_available",
           "run_calculix", "CalculixResult", "parse_dat_frequencies", "parse_frd"]

_DOF_NUM = {d: i + 1 for i, d in enumerate(DOF_NAMES)}


def _dof_list(dofs):
    if isinstance(dofs, str):
        dofs = {"all": DOF_NAMES, "u": DOF_NAMES[:3], "r": DOF_NAMES[3:]}.get(dofs, (dofs,))
    bad = [d for d in dofs if d not in _DOF_NUM]
    if bad:
        raise ValueError(f"fixed: unknown DOF names {bad}")
    return tuple(dofs)


def _is_prism(c):
    return c[2] == c[3] and c[6] == c[7] and np.unique(c).size == 6


def _lines(ids, rows):
    out = []
    for i, r in zip(ids, rows):
        vals = [str(int(i))] + [str(int(v)) for v in r]
        for k in range(0, len(vals), 16):
            out.append(", ".join(vals[k:k + 16]) + ("," if k + 16 < len(vals) else ""))
    return out


def inp_text(mesh, fixed=(), *, frames=None, n_modes=20, band_hz=None,
             title="squeal export", shell_type="S4", brick_type="C3D8I"):
    """Abaqus/CalculiX input deck (string) for a frequency analysis.

    Parameters
    ----------
    mesh : Mesh
    fixed : iterable of (node_ids, dofs)
        As for :func:`squeal.fe.assembly.constrain` (DOFs in the nodal frames).
    frames : dict node id -> 3x3, optional
        Nodal frames (columns = local axes), e.g. from
        :func:`squeal.fe.assembly.cylindrical_frames`.
    n_modes : int
        Number of eigenfrequencies requested.
    band_hz : (f_lo, f_hi), optional
        Frequency range passed to ``*FREQUENCY``.
    shell_type, brick_type : str
        CalculiX element types for shells and 8-unique-node bricks.
    """
    out = ["*HEADING", title, "*NODE, NSET=NALL"]
    for i, (x, y, z) in zip(mesh.node_ids, mesh.coords):
        out.append(f"{int(i)}, {x:.12e}, {y:.12e}, {z:.12e}")
    mats: dict[tuple, str] = {}
    sections = []
    springs = []

    def material(E, nu, rho):
        key = (float(E), float(nu), float(rho))
        if key not in mats:
            mats[key] = f"MAT{len(mats) + 1}"
        return mats[key]

    for bi, b in enumerate(mesh.blocks):
        base = re.sub(r"[^A-Za-z0-9_]", "_", b.name).upper()
        if b.kind == "shell4":
            key = np.stack([b.props["E"], b.props["nu"], b.props["rho"],
                            b.props["thickness"]], 1)
            uniq, inv = np.unique(key, axis=0, return_inverse=True)
            for g, row in enumerate(uniq):
                sel = inv.ravel() == g
                name = f"{base}_S{g + 1}"
                out.append(f"*ELEMENT, TYPE={shell_type}, ELSET={name}")
                out += _lines(b.ids[sel], b.conn[sel])
                sections.append(f"*SHELL SECTION, ELSET={name}, MATERIAL={material(*row[:3])}")
                sections.append(f"{row[3]:.12e}")
        elif b.kind == "hex8":
            key = np.stack([b.props["E"], b.props["nu"], b.props["rho"]], 1)
            uniq, inv = np.unique(key, axis=0, return_inverse=True)
            inv = inv.ravel()
            prism = np.array([_is_prism(c) for c in b.conn])
            full = np.array([np.unique(c).size == 8 for c in b.conn])
            for g, row in enumerate(uniq):
                hex_type = "C3D8" if b.options.get("brick") == "plain" else brick_type
                for tag, sel, etype, cols in (
                        ("H", full, hex_type, slice(None)),
                        ("W", prism, "C3D6", [0, 1, 2, 4, 5, 6]),
                        ("D", ~full & ~prism, "C3D8", slice(None))):
                    s = sel & (inv == g)
                    if not np.any(s):
                        continue
                    name = f"{base}_{tag}{g + 1}"
                    out.append(f"*ELEMENT, TYPE={etype}, ELSET={name}")
                    out += _lines(b.ids[s], b.conn[s][:, cols])
                    sections.append(f"*SOLID SECTION, ELSET={name}, MATERIAL={material(*row)}")
        elif b.kind == "hex20":
            key = np.stack([b.props["E"], b.props["nu"], b.props["rho"]], 1)
            uniq, inv = np.unique(key, axis=0, return_inverse=True)
            for g, row in enumerate(uniq):
                name = f"{base}_Q{g + 1}"
                out.append(f"*ELEMENT, TYPE=C3D20, ELSET={name}")
                out += _lines(b.ids[inv.ravel() == g], b.conn[inv.ravel() == g])
                sections.append(f"*SOLID SECTION, ELSET={name}, MATERIAL={material(*row)}")
        else:
            springs.append((base, b))
    for base, b in springs:
        dof = b.options.get("dof")
        k = b.props["k"]
        if b.kind == "spring_ground" and dof is None:
            d = b.props["direction"]
            ax = np.argmax(np.abs(d), axis=1)
            if not np.allclose(np.abs(d[np.arange(d.shape[0]), ax]), 1.0):
                raise ValueError("direction: only axis-aligned ground springs can be exported")
            if b.conn[:, 0].size and frames and any(int(n) in frames for n in b.conn[:, 0]):
                raise ValueError("direction: ground springs on rotated nodes need a dof")
        for e in range(b.n_el):
            name = f"{base}_{e + 1}"
            if b.kind == "spring":
                if dof is None:
                    if "direction" in b.props:
                        X = mesh.coords_of(b.conn[e])
                        line = (X[1] - X[0]) / np.linalg.norm(X[1] - X[0])
                        if abs(abs(line @ b.props["direction"][e]) - 1) > 1e-9:
                            raise ValueError("direction: SPRINGA acts along the node line; "
                                             "other directions cannot be exported")
                    out.append(f"*ELEMENT, TYPE=SPRINGA, ELSET={name}")
                    out.append(f"{int(b.ids[e])}, {int(b.conn[e, 0])}, {int(b.conn[e, 1])}")
                    sections += [f"*SPRING, ELSET={name}", "", f"{k[e]:.12e}"]
                else:
                    out.append(f"*ELEMENT, TYPE=SPRING2, ELSET={name}")
                    out.append(f"{int(b.ids[e])}, {int(b.conn[e, 0])}, {int(b.conn[e, 1])}")
                    sections += [f"*SPRING, ELSET={name}", f"{_DOF_NUM[dof]}, {_DOF_NUM[dof]}",
                                 f"{k[e]:.12e}"]
            else:
                if dof is None:
                    dof_e = DOF_NAMES[int(np.argmax(np.abs(b.props['direction'][e])))]
                else:
                    dof_e = dof
                out.append(f"*ELEMENT, TYPE=SPRING1, ELSET={name}")
                out.append(f"{int(b.ids[e])}, {int(b.conn[e, 0])}")
                sections += [f"*SPRING, ELSET={name}", f"{_DOF_NUM[dof_e]}", f"{k[e]:.12e}"]
    for (E, nu, rho), name in mats.items():
        out += [f"*MATERIAL, NAME={name}", "*ELASTIC", f"{E:.12e}, {nu:.12e}", "*DENSITY",
                f"{rho:.12e}"]
    out += sections
    if frames:
        for j, (nid, F) in enumerate(sorted(frames.items())):
            F = np.asarray(F, float)
            out += [f"*NSET, NSET=TR{j + 1}", str(int(nid)),
                    f"*TRANSFORM, NSET=TR{j + 1}, TYPE=R",
                    ", ".join(f"{v:.10e}" for v in np.concatenate([F[:, 0], F[:, 1]]))]
    bc = []
    for ids, dofs in fixed:
        nums = sorted(_DOF_NUM[d] for d in _dof_list(dofs))
        for nid in np.atleast_1d(ids):
            for d in nums:
                bc.append(f"{int(nid)}, {d}, {d}")
    out += ["*STEP", "*FREQUENCY"]
    if band_hz is None:
        out.append(f"{int(n_modes)}")
    else:
        out.append(f"{int(n_modes)}, {float(band_hz[0]):.6e}, {float(band_hz[1]):.6e}")
    if bc:
        out.insert(out.index("*STEP"), "*BOUNDARY")
        pos = out.index("*STEP")
        out[pos:pos] = bc
    out += ["*NODE FILE", "U", "*END STEP"]
    return "\n".join(out) + "\n"


def write_inp(path, mesh, fixed=(), **kwargs):
    """Write :func:`inp_text` to ``path``; returns the path."""
    with open(path, "w") as f:
        f.write(inp_text(mesh, fixed, **kwargs))
    return path


def mode_point_data(assembly, shapes, prefix="mode"):
    """Point data {prefix_i: (n_nodes, 3)} of global translations of mode shapes.

    ``shapes`` are global DOF vectors (n_dof, m) of ``assembly`` (use
    ``Constrained.expand`` for constrained solutions).
    """
    f = assembly.nodal_field(np.asarray(shapes).reshape(assembly.dofs.n_dof, -1), "global")
    return {f"{prefix}_{i + 1}": np.nan_to_num(f[:, :3, i]) for i in range(f.shape[2])}


def write_vtu(path, mesh, point_data=None):
    """Write the mesh (and optional point data) as VTK unstructured grid via meshio."""
    cells, eids = [], []
    for b in mesh.blocks:
        pos = mesh.index_of(b.conn)
        if b.kind == "shell4":
            cells.append(("quad", pos))
            eids.append(b.ids)
        elif b.kind == "hex8":
            prism = np.array([_is_prism(c) for c in b.conn], bool)
            if np.any(~prism):
                cells.append(("hexahedron", pos[~prism]))
                eids.append(b.ids[~prism])
            if np.any(prism):
                cells.append(("wedge", pos[prism][:, [0, 1, 2, 4, 5, 6]]))
                eids.append(b.ids[prism])
        elif b.kind == "hex20":
            cells.append(("hexahedron20", pos))
            eids.append(b.ids)
        elif b.kind == "spring":
            cells.append(("line", pos))
            eids.append(b.ids)
        else:
            cells.append(("vertex", pos))
            eids.append(b.ids)
    pdata = {"node_id": mesh.node_ids.astype(np.int64)}
    pdata.update(point_data or {})
    m = meshio().Mesh(mesh.coords, cells, point_data=pdata,
                    cell_data={"element_id": [np.asarray(e, np.int64) for e in eids]})
    m.write(path)
    return path


def ccx_available():
    """Path of the ``ccx`` executable (CalculiX, Debian package ``calculix-ccx``) on ``PATH``, or None.

    Parameters
    ----------
    None

    Returns
    -------
    str or None
        The executable's path, ``None`` when CalculiX is not installed (the cross-checks are then skipped).

    Raises
    ------
    None
        It only looks the name up (:func:`shutil.which`).

    Examples
    --------
    >>> path = ccx_available()
    >>> path is None or path.endswith("ccx")
    True
    """
    return shutil.which("ccx")


@dataclass
class CalculixResult:
    """Frequencies from a CalculiX frequency step.

    Attributes
    ----------
    freq_hz : ndarray
    eigval : ndarray
        omega^2 as printed (rad^2/s^2).
    dat : str
        The ``.dat`` file text.
    node_ids, coords : ndarray
        Nodes of the result file (for shells: CalculiX's expanded 3-D nodes).
    displacements : ndarray (n_modes, n_nodes, 3)
        Mode shapes from the ``.frd`` file (CalculiX normalisation).
    """

    freq_hz: np.ndarray
    eigval: np.ndarray
    dat: str
    node_ids: np.ndarray = None
    coords: np.ndarray = None
    displacements: np.ndarray = None


def parse_dat_frequencies(dat):
    """(eigenvalues, frequencies Hz) from the EIGENVALUE OUTPUT table of a .dat file."""
    lines = dat.splitlines()
    try:
        start = next(i for i, ln in enumerate(lines) if "E I G E N V A L U E   O U T P U T" in ln)
    except StopIteration:
        raise ValueError("dat: no eigenvalue output found") from None
    num = re.compile(r"^\s*(\d+)\s+([-+0-9.Ee]+)\s+([-+0-9.Ee]+)\s+([-+0-9.Ee]+)\s+([-+0-9.Ee]+)")
    lam, freq, seen = [], [], False
    for ln in lines[start + 1:]:
        m = num.match(ln)
        if m:
            seen = True
            lam.append(float(m.group(2)))
            freq.append(float(m.group(4)))
        elif seen and ln.strip():
            break
    return np.array(lam), np.array(freq)


def parse_frd(frd):
    """Nodes (ids, coords) and DISP blocks (n_blocks, n_nodes, 3) of an ASCII .frd file."""
    lines = frd.splitlines()

    def rows(start):
        ids, vals = [], []
        for ln in lines[start:]:
            if ln.startswith(" -1"):
                ids.append(int(ln[3:13]))
                body = ln[13:]
                vals.append([float(body[k:k + 12]) for k in range(0, len(body) - 11, 12)])
            elif ln.startswith(" -3"):
                break
        return np.array(ids, np.int64), np.array(vals, float)

    node_start = next((i for i, ln in enumerate(lines) if ln.startswith("    2C")), None)
    if node_start is None:
        raise ValueError("frd: no node block")
    ids, xyz = rows(node_start + 1)
    pos = {int(i): k for k, i in enumerate(ids)}
    blocks = []
    for i, ln in enumerate(lines):
        if ln.startswith(" -4  DISP"):
            bid, vals = rows(i + 1)
            d = np.zeros((ids.size, 3))
            d[[pos[int(b)] for b in bid]] = vals[:, :3]
            blocks.append(d)
    return ids, xyz[:, :3], np.array(blocks)


def run_calculix(inp, *, timeout=600, keep_dir=None, threads=1):
    """Run ``ccx`` on an input deck in a temporary directory.

    Parameters
    ----------
    inp : str
        Deck text (from :func:`inp_text`) or a path to a ``.inp`` file.
    timeout : float
        Seconds.
    keep_dir : str, optional
        Copy the job files there.
    threads : int
        OMP_NUM_THREADS for ccx.

    Returns
    -------
    CalculixResult
    """
    exe = ccx_available()
    if exe is None:
        raise RuntimeError("ccx (CalculiX) is not on PATH")
    text = open(inp).read() if os.path.exists(str(inp)) and str(inp).endswith(".inp") else inp
    with tempfile.TemporaryDirectory(prefix="squeal_ccx_") as tmp:
        job = os.path.join(tmp, "job")
        with open(job + ".inp", "w") as f:
            f.write(text)
        env = dict(os.environ, OMP_NUM_THREADS=str(threads))
        proc = subprocess.run([exe, "-i", "job"], cwd=tmp, capture_output=True, text=True,
                              timeout=timeout, env=env)
        dat_path = job + ".dat"
        dat = open(dat_path).read() if os.path.exists(dat_path) else ""
        frd_path = job + ".frd"
        frd = open(frd_path).read() if os.path.exists(frd_path) else ""
        if keep_dir:
            os.makedirs(keep_dir, exist_ok=True)
            for fn in os.listdir(tmp):
                shutil.copy(os.path.join(tmp, fn), keep_dir)
        if proc.returncode != 0 or "E I G E N V A L U E" not in dat:
            tail = (proc.stdout or "")[-2000:] + (proc.stderr or "")[-1000:]
            raise RuntimeError(f"ccx failed (return code {proc.returncode}):\n{tail}")
    lam, f = parse_dat_frequencies(dat)
    ids = xyz = disp = None
    if "DISP" in frd:
        ids, xyz, disp = parse_frd(frd)
    return CalculixResult(f, lam, dat, ids, xyz, disp)
