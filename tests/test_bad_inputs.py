"""Every bad input tried on the public entry points, and the error it must give (issue 12, item 5).

One row per input: the entry point, the kind of mistake, the call, the exception
type and a regex that the message must match (it names the parameter and the
valid range, or what was probably meant).  Each call must fail before any real
work: a per-case time guard (``_quick``) fails a case that takes longer than
``LIMIT_S``.  ``test_counts`` prints the count by entry point and by kind.
"""

import collections
import re
import shutil
import time
from pathlib import Path

import numpy as np
import pytest
import scipy.sparse as sp
from click.testing import CliRunner

import squeal
import squeal.io.data as data
from squeal.cli.app import cli
from squeal.fe.mesh import box_brick_mesh
from squeal.io import checks
from squeal.io.data import MalformedTableError, ModifiedDataError
from squeal.solve.lcp import ContactError
from squeal.thesis import coupled_analysis as ca
from squeal.thesis.coupled import interface_forces

#: Wall-clock limit of one failing call (data tables may be read for the first time), s.
LIMIT_S = 5.0
K2 = np.array([[2.0, 1.5], [-1.0, 2.0]]) * 1e6
SPRING = np.array([[1.0, -1.0], [-1.0, 1.0]]) * 1e6
F_DOWN = np.array([0.0, -100.0])
R = "allow_extreme=True"


def case(entry, kind, call, exc, pattern):
    return pytest.param(entry, kind, call, exc, pattern, id=f"{entry}-{kind}-{len(CASES)}")


CASES = []


def add(entry, kind, call, exc, pattern):
    CASES.append(case(entry, kind, call, exc, pattern))


# ----------------------------------------------------------------------------- disc_model
d = squeal.disc_model
add("disc_model", "string", lambda: d(n_segments="60"), TypeError, r"n_segments must be an integer, got str")
add("disc_model", "type", lambda: d(n_segments=60.0), TypeError, r"n_segments must be an integer, got float")
add("disc_model", "range", lambda: d(n_segments=4), ValueError, r"n_segments must be an integer in \[8, inf\], got 4")
add("disc_model", "huge mesh", lambda: d(n_segments=2000), ValueError,
    r"n_segments=2000 .*aspect ratio 49.* above 20")
if checks.available_memory_bytes() < 73.6e9 / 0.8:   # the project machines (24 GiB): refused for memory
    add("disc_model", "huge mesh", lambda: d(n_segments=100_000), MemoryError,
        r"n_segments: a disc of 100000 x 6 nodes \(3600000 DOFs, shell mesh\) would need about 73.6 GB at its "
        r"peak \(54.9 GB of it the sparse factorisations\), more than 0.8 of the .* GB of memory free")
else:                                                 # a bigger machine: still refused, for its shape
    add("disc_model", "huge mesh", lambda: d(n_segments=100_000), ValueError, r"aspect ratio 2\.46e\+03")
add("disc_model", "huge mesh", lambda: d(n_segments=10**9, allow_extreme=True), MemoryError, r"would need about")
add("disc_model", "string", lambda: d(E_pa="120e9"), TypeError, r"E_pa must be a real number .*got str")
add("disc_model", "nan/inf", lambda: d(E_pa=np.nan), ValueError, r"E_pa must be finite")
add("disc_model", "negative", lambda: d(E_pa=-1.0), ValueError, r"E_pa must be > 0 Pa")
add("disc_model", "unit", lambda: d(E_pa=120.0), ValueError, r"E_pa = 120 Pa is below the plausible 1e\+08 Pa: probably MPa or GPa")
add("disc_model", "unit", lambda: d(rho=7.52), ValueError, r"rho = 7.52 kg/m\^3 .*probably g/cm\^3")
add("disc_model", "zero", lambda: d(rho=0.0), ValueError, r"rho must be > 0")
add("disc_model", "range", lambda: d(nu=0.5), ValueError, r"nu .*must lie in \(-1, 0.5\)")
add("disc_model", "string", lambda: d(nu="0.3"), TypeError, r"nu .*must be a real number")
add("disc_model", "unit", lambda: d(thickness_m=5.0), ValueError, r"thickness_m = 5 m is above the plausible 0.1 m: probably mm given as m")
add("disc_model", "unit", lambda: d(thickness_m=10.2), ValueError, r"thickness_m = 10.2 m .*probably mm given as m")
add("disc_model", "unit", lambda: d(radii_m=[68.0, 78.5, 120.0]), ValueError, r"radii_m = 68 m .*probably mm given as m")
add("disc_model", "size", lambda: d(radii_m=[0.1]), ValueError, r"radii_m must hold at least two")
add("disc_model", "none", lambda: d(radii_m=[0.068, None]), TypeError, r"radii_m must be a real number or an array")
add("disc_model", "choice", lambda: d(inner_edge="free"), ValueError, r"inner_edge must be one of \['clamped', 'pinned'\]")
add("disc_model", "none", lambda: d(inner_edge=None), TypeError, r"inner_edge must be one of .*\(a string\)")
add("disc_model", "type", lambda: d(allow_extreme="yes"), TypeError, r"allow_extreme must be True or False")

# ----------------------------------------------------------------------------- pad_model
p = squeal.pad_model
add("pad_model", "choice", lambda: p("middle"), ValueError, r"side must be one of \['inboard', 'outboard'\]")
add("pad_model", "none", lambda: p(None), TypeError, r"side must be one of .*\(a string\)")
add("pad_model", "unit", lambda: p(E_friction_pa=8.0), ValueError, r"E_friction_pa = 8 Pa is below the plausible")
add("pad_model", "type", lambda: p(E_backplate_pa=True), TypeError, r"E_backplate_pa must be a real number .*bool")
add("pad_model", "string", lambda: p(rho_friction="2500"), TypeError, r"rho_friction must be a real number")
add("pad_model", "type", lambda: p(supports="yes"), TypeError, r"supports must be True or False")
add("pad_model", "choice", lambda: p(node_reading="printed"), ValueError, r"node_reading must be one of \['primary', 'literal', 'mirror'\]")
add("pad_model", "range", lambda: p(nu=-1.5), ValueError, r"nu \(Poisson ratio\) must lie in \(-1, 0.5\)")
add("pad_model", "unit", lambda: p(E_friction_pa=8e15), ValueError, r"above the plausible 1e\+12 Pa")

# ----------------------------------------------------------------------------- coupled_model
c = squeal.coupled_model
add("coupled_model", "unit", lambda: c(kc=350.0), ValueError,
    r"kc \(total contact stiffness, N/m\) = 350 N/m is below the plausible 1e\+06 N/m: probably MN/m given as N/m \(350 MN/m is 3.5e\+08 N/m\)")
add("coupled_model", "string", lambda: c(kc="350e6"), TypeError, r"kc \(total contact stiffness, N/m\) must be a real number \(N/m\), got str '350e6'")
add("coupled_model", "none", lambda: c(kc=None), TypeError, r"kc must be a real number, got NoneType")
add("coupled_model", "nan/inf", lambda: c(kc=np.nan), ValueError, r"kc \(total contact stiffness, N/m\) must be finite")
add("coupled_model", "nan/inf", lambda: c(kc=np.inf), ValueError, r"kc .* must be finite")
add("coupled_model", "negative", lambda: c(kc=-1.0), ValueError, r"kc \(total contact stiffness, N/m\) must be >= 0 N/m")
add("coupled_model", "unit", lambda: c(ks=24.0), ValueError, r"ks \(support stiffness, N/m\) = 24 N/m is below the plausible 1000 N/m")
add("coupled_model", "none", lambda: c(ks=None), TypeError, r"ks must be a real number")
add("coupled_model", "none", lambda: c(mu=None), TypeError, r"mu must be a real number, got NoneType")
add("coupled_model", "range", lambda: c(mu=1.0), ValueError, r"mu \(friction coefficient\) must lie in \[0, 1\), got 1")
add("coupled_model", "range", lambda: c(mu=1.5), ValueError, r"mu \(friction coefficient\) must lie in \[0, 1\)")
add("coupled_model", "negative", lambda: c(mu=-0.1), ValueError, r"mu \(friction coefficient\) must lie in \[0, 1\)")
add("coupled_model", "string", lambda: c(mu="0.4"), TypeError, r"mu \(friction coefficient\) must be a real number, got str")
add("coupled_model", "type", lambda: c(mu=True), TypeError, r"mu \(friction coefficient\) must be a real number, got bool")
add("coupled_model", "negative", lambda: c(abutment_stiffness=-5.0), ValueError, r"abutment_stiffness .* must be >= 0")
add("coupled_model", "unit", lambda: c(abutment_stiffness=1.2), ValueError, r"abutment_stiffness .*= 1.2 N/m is below the plausible")
add("coupled_model", "zero", lambda: c(ftot=0.0), ValueError, r"ftot \(total force of eq 3.3, N\) must be > 0 N")
add("coupled_model", "choice", lambda: c(distribution="leading"), ValueError, r"distribution must be one of \('thesis'")
add("coupled_model", "type", lambda: c(distribution=42), TypeError, r"distribution must be one of .*Series")
add("coupled_model", "node id", lambda: c(distribution=interface_forces("inboard")), ValueError,
    r"distribution Series lacks outboard pad nodes \[14012")
add("coupled_model", "choice", lambda: c(abutments="top"), ValueError, r"abutments must be one of \['both', 'leading', 'trailing', 'none'\]")
add("coupled_model", "choice", lambda: c(support_mode="sum"), ValueError, r"support_mode must be one of \['total', 'per_node'\]")
add("coupled_model", "range", lambda: c(slots=7), ValueError, r"slots must be 0 or a divisor of 60")
add("coupled_model", "type", lambda: c(slots=6.0), TypeError, r"slots must be an integer, got float")
add("coupled_model", "range", lambda: c(slot_rotation_deg=5.0), ValueError, r"slot_rotation_deg must be a multiple of 6")
add("coupled_model", "range", lambda: c(slot_depth_m=0.02), ValueError, r"slot_depth_m must lie in \[0, 0.0102\) m")
add("coupled_model", "range", lambda: c(rigid_pads=0.5), ValueError, r"rigid_pads \(a bool or a modulus factor >= 1\) must be >= 1")
add("coupled_model", "string", lambda: c(rigid_pads="yes"), TypeError, r"rigid_pads .* must be a real number")
add("coupled_model", "option", lambda: c(colour="red"), ValueError, r"unknown option\(s\) \['colour'\]; valid:")
add("coupled_model", "choice", lambda: c(components="partial"), ValueError, r"components must be one of \['full', 'reduced'\]")
add("coupled_model", "none", lambda: c(components=None), TypeError, r"components must be one of .*\(a string\)")
add("coupled_model", "option", lambda: c(disc_inplane=True), ValueError, r"disc_inplane=True needs components='full'")
add("coupled_model", "type", lambda: c(disc_inplane="no"), TypeError, r"disc_inplane must be True or False")
add("coupled_model", "unit", lambda: c(disc_E_pa=120.0), ValueError, r"disc_E_pa = 120 Pa is below the plausible")
add("coupled_model", "unit", lambda: c(disc_rho=7.52), ValueError, r"disc_rho = 7.52 kg/m\^3 .*g/cm\^3")
add("coupled_model", "unit", lambda: c(disc_E_pa=120e12), ValueError, r"disc_E_pa = 1.2e\+14 Pa is above .*" + R)
add("coupled_model", "type", lambda: c(allow_extreme="no"), TypeError, r"allow_extreme must be True or False")
add("CoupledOptions", "unit", lambda: squeal.CoupledOptions(kc=350.0).validate(), ValueError, r"probably MN/m given as N/m")
add("CoupledOptions", "string", lambda: squeal.CoupledOptions(ks="24e6").validate(), TypeError, r"ks \(support stiffness, N/m\) must be a real number")

# ----------------------------------------------------------------------------- complex_modes
cm = squeal.complex_modes
add("complex_modes", "negative", lambda: cm(K2, np.eye(2), fmin_hz=-1.0), ValueError, r"fmin_hz must be >= 0 Hz")
add("complex_modes", "string", lambda: cm(K2, np.eye(2), fmin_hz="0"), TypeError, r"fmin_hz must be a real number")
add("complex_modes", "band", lambda: cm(K2, np.eye(2), None, 2000.0, 1000.0), ValueError,
    r"\(fmin_hz, fmax_hz\) must be \(fmin, fmax\) with fmin < fmax \(Hz\), got \(2000, 1000\): reversed")
add("complex_modes", "band", lambda: cm(K2, np.eye(2), None, 2000.0, 2000.0), ValueError, r"reversed or empty band")
add("complex_modes", "nan/inf", lambda: cm(K2, np.eye(2), None, 0.0, np.nan), ValueError, r"fmax\) must be finite")
add("complex_modes", "choice", lambda: cm(K2, np.eye(2), method="qz"), ValueError, r"method must be one of \['direct', 'projected'\]")
add("complex_modes", "size", lambda: cm(np.ones((2, 3)), np.eye(2)), ValueError, r"K must be a square matrix, got shape \(2, 3\)")
add("complex_modes", "size", lambda: cm(K2, np.eye(3)), ValueError, r"M must have shape \(2, 2\) like K")
add("complex_modes", "huge mesh", lambda: cm(sp.identity(300_000, format="csr"), sp.identity(300_000, format="csr")),
    MemoryError, r"K: the dense eigen-solve would need about 5.76e\+03 GB")
add("complex_modes", "option", lambda: cm(K2, np.eye(2), method="projected"), ValueError, r"needs basis=ModalBasis")

# ----------------------------------------------------------------------------- solve_contact
sc = squeal.solve_contact
add("solve_contact", "none", lambda: sc(SPRING, F_DOWN, [0], mu=None), TypeError, r"mu \(friction coefficient\) must be a real number, got NoneType")
add("solve_contact", "range", lambda: sc(SPRING, F_DOWN, [0], [1], mu=1.0), ValueError, r"mu \(friction coefficient\) must lie in \[0, 1\)")
add("solve_contact", "string", lambda: sc(SPRING, F_DOWN, [0], mu="0.3"), TypeError, r"mu \(friction coefficient\) must be a real number")
add("solve_contact", "physics", lambda: sc(K2, F_DOWN, [0]), ValueError, r"K must be symmetric")
add("solve_contact", "size", lambda: sc(SPRING, np.zeros(3), [0]), ValueError, r"f must have shape \(2,\) to match K")
add("solve_contact", "node id", lambda: sc(SPRING, F_DOWN, [5]), ValueError, r"normal_dofs / tangent_dofs must lie in \[0, 1\]")
add("solve_contact", "zero", lambda: sc(SPRING, F_DOWN, [0], tol=0.0), ValueError, r"tol must lie in \(0, 0.01\)")
add("solve_contact", "zero", lambda: sc(SPRING, F_DOWN, [0], max_iter=0), ValueError, r"max_iter must be an integer in \[1, inf\]")
add("solve_contact", "choice", lambda: sc(SPRING, F_DOWN, [0], method="simplex"), ValueError, r"method must be one of \['active-set', 'lemke'\]")
add("solve_contact", "no contact", lambda: sc(SPRING, np.zeros(2), [0]), ContactError,
    r"no candidate node comes into contact: the load is zero")
add("solve_contact", "no contact", lambda: sc(SPRING, -F_DOWN, [0]), ContactError, r"the load cannot be carried by compressive contact")
add("solve_contact", "nan/inf", lambda: sc(SPRING, F_DOWN, [0], applied_normal_load=np.nan), ValueError, r"applied_normal_load must be finite")
add("solve_contact", "nan/inf", lambda: sc(SPRING, np.array([0.0, np.inf]), [0]), ValueError, r"f \(load vector\) must be finite")

# ----------------------------------------------------------------------------- thesis_pad_contact
tp = squeal.thesis_pad_contact
add("thesis_pad_contact", "string", lambda: tp(pressure_bar="10"), TypeError, r"pressure_bar \(line pressure, bar\) must be a real number \(bar\), got str '10'")
add("thesis_pad_contact", "none", lambda: tp(pressure_bar=None), TypeError, r"pressure_bar .* must be a real number")
add("thesis_pad_contact", "unit", lambda: tp(pressure_bar=1e9), ValueError,
    r"pressure_bar \(line pressure, bar\) = 1e\+09 bar is above the plausible 200 bar: probably Pa or kPa given as bar")
add("thesis_pad_contact", "unit", lambda: tp(pressure_bar=250.0), ValueError, r"above the plausible 200 bar")
add("thesis_pad_contact", "negative", lambda: tp(pressure_bar=-1.0), ValueError, r"pressure_bar .* must be > 0 bar")
add("thesis_pad_contact", "zero", lambda: tp(pressure_bar=0.0), ValueError, r"pressure_bar .* must be > 0 bar")
add("thesis_pad_contact", "nan/inf", lambda: tp(pressure_bar=np.nan), ValueError, r"pressure_bar .* must be finite")
add("thesis_pad_contact", "none", lambda: tp(mu=None), TypeError, r"mu \(friction coefficient\) must be a real number, got NoneType")
add("thesis_pad_contact", "range", lambda: tp(mu=1.0), ValueError, r"mu \(friction coefficient\) must lie in \[0, 1\)")
add("thesis_pad_contact", "type", lambda: tp(mu=[0.4]), TypeError, r"mu .* must be a real number, got list")
add("thesis_pad_contact", "choice", lambda: tp(side="middle"), ValueError, r"side must be one of \['inboard', 'outboard'\]")
add("thesis_pad_contact", "choice", lambda: tp(abutment="none"), ValueError, r"abutment must be one of \['leading', 'trailing', 'both'\]")
add("thesis_pad_contact", "unit", lambda: tp(friction_modulus_pa=8.0), ValueError, r"friction_modulus_pa .* = 8 Pa is below the plausible .*GPa")
add("thesis_pad_contact", "zero", lambda: tp(friction_modulus_pa=0.0), ValueError, r"friction_modulus_pa .* must be > 0 Pa")

# ----------------------------------------------------------------------------- piston_area
add("piston_area", "option", lambda: squeal.piston_area(10.0), TypeError, r"takes 0 positional arguments")

# ----------------------------------------------------------------------------- memory and point guards
add("box_brick_mesh", "huge mesh", lambda: box_brick_mesh(0.3, 0.3, 0.3, 300, 300, 300, E=2e11, nu=0.3,
                                                          rho=7800.0), MemoryError,
    r"nx, ny, nz: a brick mesh of 300 x 300 x 300 elements \(81812703 DOFs, solid mesh\) would need about "
    r"8\.56e\+04 GB at its peak \(.* GB of it the sparse factorisations\)")
add("box_brick_mesh", "huge mesh", lambda: box_brick_mesh(0.3, 0.3, 0.03, 10**4, 10**4, 10, E=2e11, nu=0.3,
                                                          rho=7800.0), MemoryError, r"nx, ny, nz: .*would need about")
add("sweep", "too many points", lambda: squeal.sweep(lambda p: (K2, np.eye(2)), range(1_000_000)), ValueError,
    r"values: 1000000 points, more than the 100000 a sweep or table accepts")
add("checks.points_guard", "too many points", lambda: checks.points_guard("pressure", 10**6), ValueError,
    r"pressure: 1000000 points, more than the 100000")
add("model_memory_guard", "huge model", lambda: checks.model_memory_guard("n", 10**6, "solid", available=24e9),
    MemoryError, r"n: the model \(1000000 DOFs, solid mesh\) would need about 244 GB at its peak")


def test_cli_refuses_a_million_point_table():
    """``squeal stiffness --pressure 1:10:1000000`` ends at once with exit 2, naming the option and the limit."""
    t0 = time.perf_counter()
    r = CliRunner().invoke(cli, ["stiffness", "--pressure", "1:10:1000000"])
    assert time.perf_counter() - t0 < LIMIT_S
    assert r.exit_code == 2, r.output
    assert re.search(r"COUNT = 1000000 points, more than the 100000 a sweep or table accepts", r.output), r.output


# ----------------------------------------------------------------------------- thesis_contact_stiffness
tk = squeal.thesis_contact_stiffness
add("thesis_contact_stiffness", "string", lambda: tk("10"), TypeError, r"pressure_bar must be a real number or an array of them, got str")
add("thesis_contact_stiffness", "none", lambda: tk(None), TypeError, r"pressure_bar must be a real number")
add("thesis_contact_stiffness", "zero", lambda: tk(0.0), ValueError, r"pressure_bar must be > 0 bar")
add("thesis_contact_stiffness", "nan/inf", lambda: tk(np.nan), ValueError, r"pressure_bar must be finite")
add("thesis_contact_stiffness", "physics", lambda: tk(5000.0), ValueError, r"pressure_bar must be < 26\d\d.\d bar \(positive mean-plane separation")
add("thesis_contact_stiffness", "unit", lambda: tk(300.0), ValueError, r"pressure_bar = 300 bar is above the plausible 200 bar")
add("thesis_contact_stiffness", "type", lambda: tk([1.0, "x"]), TypeError, r"pressure_bar must be a real number or an array of real numbers")

# ----------------------------------------------------------------------------- contact_stiffness
ck = squeal.contact_stiffness
add("contact_stiffness", "string", lambda: ck("100", 1e6, 1e-5), TypeError, r"load must be a real number or an array")
add("contact_stiffness", "negative", lambda: ck(-1.0, 1e6, 1e-5), ValueError, r"load must be > 0 N")
add("contact_stiffness", "none", lambda: ck(100.0, None, 1e-5), TypeError, r"c must be a real number \(N\), got NoneType")
add("contact_stiffness", "zero", lambda: ck(100.0, 1e6, 0.0), ValueError, r"rms must be > 0 m")
add("contact_stiffness", "roughness", lambda: ck(100.0, 1e6, 11.384), ValueError, r"rms = 11.384 m is above the plausible 0.001 m: probably um given as m")
add("contact_stiffness", "roughness", lambda: ck(100.0, 1e6, 1e-12), ValueError, r"rms = 1e-12 m is below the plausible 1e-08 m")
add("contact_stiffness", "physics", lambda: ck(5e5, 1e6, 1e-5), ValueError, r"load must be < F_3/2\(0\) c = .* \(positive separation")

# ----------------------------------------------------------------------------- gw_integral
gi = squeal.gw_integral
add("gw_integral", "negative", lambda: gi(-1.0, 0.0), ValueError, r"n must be >= 0")
add("gw_integral", "string", lambda: gi("1.5", 0.0), TypeError, r"n must be a real number or an array")
add("gw_integral", "nan/inf", lambda: gi(1.5, np.nan), ValueError, r"h must be finite")
add("gw_integral", "none", lambda: gi(1.5, None), TypeError, r"h must be a real number")

# ----------------------------------------------------------------------------- sweep
sw = squeal.sweep
system = lambda v: (K2 * v, np.eye(2))  # noqa: E731
add("sweep", "type", lambda: sw(42, [1.0]), TypeError, r"build_system must be callable")
add("sweep", "type", lambda: sw(system, 5.0), TypeError, r"values must be a sequence")
add("sweep", "size", lambda: sw(system, []), ValueError, r"values must not be empty")
add("sweep", "choice", lambda: sw(system, [1.0], kind="modal"), ValueError, r"kind must be one of \['system', 'modes'\]")
add("sweep", "band", lambda: sw(system, [1.0], fmin_hz=2000.0, fmax_hz=1000.0), ValueError, r"reversed or empty band")
add("sweep", "type", lambda: sw(system, [1.0], progress="yes"), TypeError, r"progress must be a bool or a callable")

# ----------------------------------------------------------------------------- sweep_kc / sweep_mu
add("sweep_kc", "band", lambda: ca.sweep_kc(band_hz=(11000.0, 2000.0)), ValueError,
    r"band_hz must be \(fmin, fmax\) with fmin < fmax \(Hz\), got \(11000, 2000\): reversed or empty band")
add("sweep_kc", "band", lambda: ca.sweep_kc(band_hz=(2000.0, 2000.0)), ValueError, r"band_hz .*reversed or empty")
add("sweep_kc", "band", lambda: ca.sweep_kc(band_hz=2000.0), TypeError, r"band_hz must be a pair \(fmin, fmax\)")
add("sweep_kc", "unit", lambda: ca.sweep_kc([50.0, 100.0, 150.0]), ValueError, r"kc_values = 50 N/m is below the plausible 1e\+06 N/m: probably MN/m given as N/m")
add("sweep_kc", "string", lambda: ca.sweep_kc(["50e6"]), TypeError, r"kc_values must be a real number or an array of real numbers")
add("sweep_kc", "size", lambda: ca.sweep_kc([]), ValueError, r"kc_values must not be empty")
add("sweep_kc", "size", lambda: ca.sweep_kc([[1e8, 2e8]]), ValueError, r"kc_values must be a 1-D array")
add("sweep_kc", "negative", lambda: ca.sweep_kc([-1e8, 1e8]), ValueError, r"kc_values must be >= 0 N/m")
add("sweep_kc", "nan/inf", lambda: ca.sweep_kc([1e8, np.nan]), ValueError, r"kc_values must be finite")
add("sweep_kc", "choice", lambda: ca.sweep_kc(method="fast"), ValueError, r"method must be one of \['projected', 'direct'\]")
add("sweep_kc", "type", lambda: ca.sweep_kc(model="m"), TypeError, r"model must be a CoupledModel")
add("sweep_kc", "option", lambda: ca.sweep_kc([1e8], colour="red"), ValueError, r"unknown option\(s\) \['colour'\]")
add("sweep_mu", "range", lambda: ca.sweep_mu([0.5, 1.2]), ValueError, r"mu_values must lie in \[0, 1\), got 1.2")


# ----------------------------------------------------------------------------- load_table / data files
def _edit(name, old, new):
    def setup(d):
        f = d / name
        text = f.read_text()
        assert old in text, old
        f.write_text(text.replace(old, new, 1))
    return setup


def _force_1e6(d):
    f = d / "pad_nodal_forces.csv"
    f.write_text(f.read_text().replace("inboard,202,11.96,", "inboard,202,1e6,", 1))


DATA_CASES = [
    ("edited data", _edit("model_materials.csv", ",120000000000.0,", ",12000000000000.0,"), lambda: squeal.load_table("model_materials"),
     ModifiedDataError, r"data table model_materials.csv .*differs from the shipped data .*allow_modified_data\(True\) or SQUEAL_ALLOW_MODIFIED_DATA=1"),
    ("edited data", _force_1e6, lambda: squeal.load_table("pad_nodal_forces"), ModifiedDataError, r"data table pad_nodal_forces.csv"),
    ("edited data", _force_1e6, lambda: data.read_csv("pad_nodal_forces", dtype=str), ModifiedDataError, r"pad_nodal_forces.csv"),
    ("malformed data", _edit("model_materials.csv", ",120000000000.0,", ",120000000000.0,,"), lambda: squeal.load_table("model_materials"),
     MalformedTableError, r"data table model_materials.csv, line 5: 9 fields, the header \(line 4\) has 8"),
    ("malformed data", _edit("model_materials.csv", "component,E_pa", "component,E"), lambda: squeal.load_table("model_materials"),
     MalformedTableError, r"model_materials.csv, line 4 \(header\): missing column\(s\) \['E_pa'\]"),
    ("malformed data", _edit("model_materials.csv", ",120000000000.0,", ",1.2e11 Pa,"), lambda: squeal.load_table("model_materials"),
     MalformedTableError, r"model_materials.csv, line 5, column 'E_pa': '1.2e11 Pa' is not a number"),
    ("choice", None, lambda: squeal.load_table("disc_nodez"), FileNotFoundError, r"no data table 'disc_nodez' .*available: .*disc_nodes"),
    ("none", None, lambda: squeal.load_table(None), TypeError, r"name \(data table\) must be a string"),
]
for kind, setup, call, exc, pattern in DATA_CASES:
    CASES.append(pytest.param("load_table", kind, (setup, call), exc, pattern, id=f"load_table-{kind}-{len(CASES)}"))

# ----------------------------------------------------------------------------- the rest of the API
add("published", "choice", lambda: squeal.published(9), ValueError, r"chapter must be one of \(4, 5, 6, 7, 8\)")


# ----------------------------------------------------------------------------- the tests
@pytest.fixture
def data_copy(tmp_path, monkeypatch):
    d = tmp_path / "data"
    shutil.copytree(Path(__file__).resolve().parents[1] / "data", d,
                    ignore=shutil.ignore_patterns("__pycache__", "*.py", data.MANIFEST_NAME))
    monkeypatch.setenv(data.ENV_DATA_DIR, str(d))
    monkeypatch.delenv(data.ENV_ALLOW_MODIFIED, raising=False)
    monkeypatch.setattr(data, "_checked", {})
    monkeypatch.setattr(data, "_modified", {})
    monkeypatch.setitem(data._state, "allow", None)
    data._read.cache_clear()
    yield d
    data._read.cache_clear()


def _quick(call):
    """Run ``call``; return (exception, seconds)."""
    t0 = time.perf_counter()
    try:
        call()
    except Exception as e:  # noqa: BLE001 - the test checks its type
        return e, time.perf_counter() - t0
    return None, time.perf_counter() - t0


@pytest.mark.parametrize("entry, kind, call, exc, pattern", CASES)
def test_bad_input(entry, kind, call, exc, pattern, request):
    if isinstance(call, tuple):
        setup, call = call
        d = request.getfixturevalue("data_copy")
        if setup:
            setup(d)
    err, seconds = _quick(call)
    assert err is not None, f"{entry}: the bad input was accepted"
    assert isinstance(err, exc), f"{entry}: {type(err).__name__}: {err}"
    assert re.search(pattern, str(err)), f"{entry}: message {str(err)!r} !~ {pattern!r}"
    assert seconds < LIMIT_S, f"{entry}: took {seconds:.1f} s to fail"


def test_extreme_values_pass_when_allowed():
    """The same implausible values are accepted with allow_extreme=True (no silent refusal of real studies)."""
    squeal.CoupledOptions(kc=350.0, ks=24.0, disc_E_pa=120e12, allow_extreme=True).validate()
    assert squeal.thesis_contact_stiffness(300.0, allow_extreme=True) > squeal.thesis_contact_stiffness(200.0)
    assert squeal.contact_stiffness(100.0, 1e6, 2e-3, allow_extreme=True) > 0


def test_counts(capsys):
    n = len(CASES)
    by_entry = collections.Counter(p.values[0] for p in CASES)
    by_kind = collections.Counter(p.values[1] for p in CASES)
    with capsys.disabled():
        print(f"\n{n} bad inputs; by entry point: {dict(sorted(by_entry.items()))}")
        print(f"by kind: {dict(sorted(by_kind.items()))}")
    assert n >= 80
