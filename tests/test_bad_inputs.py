"""Every bad input tried on the public entry points, and the error it must give (issue 12, item 5).

One row per input: the entry point, the kind of mistake, the call, the exception
type and a regex that the message must match (it names the parameter and the
valid range, or what was probably meant).  Each call must fail before any real
work: a per-case time guard (``_quick``) fails a case that takes longer than
``LIMIT_S``.  ``test_counts`` prints the count by entry point and by kind.
"""

import collections
import dataclasses
import functools
import re
import shutil
import tempfile
import time
from pathlib import Path

import numpy as np
import pytest
import scipy.sparse as sp
from click.testing import CliRunner

import squeal
import squeal.brake.build
import squeal.brake.hat
import squeal.brake.modelfile
import squeal.brake.parts
import squeal.brake.solid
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
add("coupled_model", "choice", lambda: c(form="partial"), ValueError, r"form must be one of \['reduced', 'full'\]")
add("coupled_model", "none", lambda: c(form=None), TypeError, r"form must be one of .*\(a string\)")
add("coupled_model", "option", lambda: c(disc_inplane=True), ValueError, r"disc_inplane=True needs form='full'")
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
add("hat_disc_mesh", "huge mesh", lambda: squeal.brake.hat.hat_disc_mesh(0.0006, 2), MemoryError,
    r"size_m, n_thick: the hat disc \(\d+ DOFs, thin_solid mesh\) would need about .* GB at its peak .*"
    r"choose a larger size_m or a smaller n_thick")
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


# ----------------------------------------------------------------------------- own brake (issue 20)
@functools.lru_cache(maxsize=1)
def _own_dir():
    return Path(tempfile.mkdtemp(prefix="squeal-bad-"))


def _pad_box(side="outboard", nx=2):
    from squeal.fe.mesh import box_brick_mesh
    z0 = 0.0055 if side == "outboard" else -0.0055 - 0.015
    return box_brick_mesh(0.04, 0.05, 0.015, nx, 2, 1, E=10e9, nu=0.3, rho=2500.0,
                          origin=(0.08, -0.025, z0), first_id=1)


def _pad_file(name, edit=None, side="outboard"):
    """A small pad .inp (FRICTION_FACE on the disc surface), optionally edited: name -> path."""
    from squeal.brake.parts import write_pad_inp
    box = _pad_box(side)
    face = box.node_ids[np.isclose(box.coords[:, 2], 0.0055 if side == "outboard" else -0.0055)]
    path = _own_dir() / f"{name}.inp"
    write_pad_inp(path, box, {"FRICTION_FACE": face, "SUPPORTS": face, "ABUTMENTS": face[:2]})
    if edit:
        path.write_text(edit(path.read_text()))
    return path


def _truncate_in_keyword(text):
    return text[:text.index("*ELEMENT") + len("*ELEMENT, TY")] + "\n"


def _truncate_in_type(text):                  # meshio: ReadError, then sys.exit(1)
    return text[:text.index("*ELEMENT") + len("*ELEMENT, TYPE=C3")] + "\n"


def _truncate_in_node(text):
    lines = text.splitlines()
    k = next(i for i, ln in enumerate(lines) if ln.startswith("*NODE")) + 3
    return "\n".join(lines[:k] + [lines[k][:12]]) + "\n"


def _duplicate_node(text):
    lines = text.splitlines()
    k = next(i for i, ln in enumerate(lines) if ln.startswith("*NODE")) + 2
    return "\n".join(lines[:k + 1] + [lines[k]] + lines[k + 1:]) + "\n"


def _bow_tie(text):                         # the first brick with two nodes swapped
    lines = text.splitlines()
    k = next(i for i, ln in enumerate(lines) if ln.startswith("*ELEMENT")) + 1
    f = lines[k].split(", ")
    f[3], f[4] = f[4], f[3]
    lines[k] = ", ".join(f)
    return "\n".join(lines) + "\n"


def _tetra_vtu():
    import meshio
    path = _own_dir() / "tetra.vtu"
    meshio.write_points_cells(path, np.eye(4, 3), [("tetra", np.array([[0, 1, 2, 3]]))])
    return path


def _unmerged_pad():
    box = _pad_box()
    import meshio
    pts, hexes = box.coords, box.index_of(box.blocks[0].conn)
    pts = np.vstack([pts, pts[hexes[1]]])                       # second brick on its own nodes
    hexes[1] = len(box.coords) + np.arange(8)
    path = _own_dir() / "unmerged.vtu"
    meshio.write_points_cells(path, pts, [("hexahedron", hexes)])
    return path


def _flat_quad_vtu():
    import meshio
    path = _own_dir() / "flatquad.vtu"
    pts = np.array([[0.07, 0, 0], [0.08, 0, 0], [0.08, 0.01, 0], [0.07, 0.01, 0], [0.075, 0.02, 0]])
    meshio.write_points_cells(path, pts, [("quad", np.array([[0, 1, 2, 3], [0, 1, 1, 0]]))])
    return path


@functools.lru_cache(maxsize=1)
def _own():
    """A small disc and two pads on its surfaces (node ids 1xxxxx / 2xxxxx)."""
    from squeal.brake.parts import PadPart
    from squeal.fe.mesh import Mesh
    disc = squeal.disc_from_geometry(0.066, 0.13, 0.011, n_radial=3, n_segments=24, E_pa=110e9,
                                     nu=0.28, rho=7200.0)
    pads = []
    for i, side in enumerate(("inboard", "outboard")):
        box, off = _pad_box(side), 100000 * (i + 1)
        m = Mesh(box.node_ids + off, box.coords)
        b = box.blocks[0]
        m.add_block(b.kind, b.conn + off, ids=b.ids, name=b.name, **b.props)
        face = m.node_ids[np.isclose(m.coords[:, 2], -0.0055 if side == "inboard" else 0.0055)]
        pads.append(PadPart(m, side, face, face, face[:2]))
    return disc, pads


def _bm(**kw):
    disc, pads = _own()
    return squeal.brake_model(disc, pads, **kw)


@functools.lru_cache(maxsize=1)
def _own_model():
    return _bm()


add("brake_model", "string", lambda: _bm(kc="3e8"), TypeError, r"kc must be a real number.*got str")
add("brake_model", "unit", lambda: _bm(kc=300.0), ValueError, r"kc = 300 N/m is below the plausible 1e\+06 N/m: probably MN/m")
add("brake_model", "type", lambda: _bm(kc=True), TypeError, r"kc must be a real number.*got bool")
add("brake_model", "negative", lambda: _bm(kc=-1e8), ValueError, r"kc must be >= 0")
add("brake_model", "nan/inf", lambda: _bm(kc=np.inf), ValueError, r"kc must be finite")
add("brake_model", "string", lambda: _bm(mu="0.4"), TypeError, r"mu must be a real number.*got str")
add("brake_model", "range", lambda: _bm(mu=5.0), ValueError, r"mu must lie in \[0, 1\)")
add("brake_model", "unit", lambda: _bm(ks=24.0), ValueError, r"ks = 24 N/m is below the plausible")
add("brake_model", "unit", lambda: _bm(abutment_stiffness=1.2), ValueError, r"abutment_stiffness = 1.2 N/m")
add("brake_model", "unit", lambda: _bm(contact_load_n=0.5), ValueError, r"contact_load_n = 0.5 N is below")
add("brake_model", "choice", lambda: _bm(distribution="even"), ValueError, r"distribution must be one of \['uniform', 'contact'\]")
add("brake_model", "type", lambda: _bm(distribution=3), TypeError, r"distribution must be one of")
add("brake_model", "range", lambda: _bm(rotation_axis=(1.0, 0.0, 0.0)), ValueError, r"rotation_axis must be \(0, 0, \+1\) or \(0, 0, -1\)")
add("brake_model", "string", lambda: _bm(rotation_axis="z"), TypeError, r"rotation_axis must be a real number or an array")
add("brake_model", "range", lambda: _bm(friction_direction=(0.0, 0.0, 1.0)), ValueError, r"friction_direction must be 'sliding' or a non-zero 3-vector perpendicular")
add("brake_model", "choice", lambda: _bm(friction_direction="radial"), ValueError, r"friction_direction must be one of \['sliding'\]")
add("brake_model", "range", lambda: _bm(gap_tolerance_mm=-1.0), ValueError, r"gap_tolerance_mm must lie in \[0, 10\] mm, got -1")
add("brake_model", "type", lambda: squeal.brake_model("disc", _own()[1]), TypeError, r"disc must be a DiscPart")
add("brake_model", "type", lambda: squeal.brake_model(_own()[0], []), TypeError, r"pads must be one or more PadPart")
add("brake_model", "geometry", lambda: squeal.brake_model(_own()[0], [squeal.brake.parts.transformed(
    _own()[1][1], shift_m=(0.0, 0.0, 0.005))]), ValueError,
    r"pad 0: friction-face node \d+ is \+5\.000 mm from the disc surface .*gap_tolerance_mm = 0\.1 mm")
add("brake_model", "geometry", lambda: squeal.brake_model(_own()[0], [dataclasses.replace(_own()[1][1], side="inboard")]),
    ValueError, r"pad 0: labelled side='inboard' but it lies on the \+z side of the disc, the outboard side \(friction-face node \d+")
add("brake_model", "geometry", lambda: squeal.brake_model(_own()[0], [squeal.brake.parts.transformed(
    _own()[1][1], shift_m=(0.04, 0.0, 0.0))]), ValueError, r"pad 0: friction-face node \d+ at r = .* has no disc point beneath it")
add("brake_model", "option", lambda: _own_model().with_(colour="red"), ValueError, r"with_: unknown options \['colour'\]")
add("own family", "unit", lambda: squeal.sweep(_own_model().family("kc"), [350.0]), ValueError, r"kc = 350 N/m is below the plausible 1e\+06 N/m: probably MN/m")
add("own family", "negative", lambda: squeal.sweep(_own_model().family("kc"), [1e8, -1e8]), ValueError, r"kc must be >= 0")
add("own family", "range", lambda: squeal.sweep(_own_model().family("mu"), [0.2, 5.0]), ValueError, r"mu must lie in \[0, 1\)")
add("own family", "range", lambda: _own_model().family("mu")(5.0), ValueError, r"mu must lie in \[0, 1\)")
add("own family", "string", lambda: _own_model().family("kc")("3e8"), TypeError, r"kc must be a real number")
add("pad_contact_forces", "range", lambda: squeal.brake.build.pad_contact_forces(_own()[1][0], mu=1.5), ValueError, r"mu must lie in \[0, 1\)")
add("pad_contact_forces", "type", lambda: squeal.brake.build.pad_contact_forces("pad"), TypeError, r"pad must be a PadPart")

g = squeal.disc_from_geometry
G = dict(E_pa=110e9, nu=0.28, rho=7200.0)
add("disc_from_geometry", "unit", lambda: g(66, 130, 11, **G), ValueError, r"inner_radius_m = 66 m is above the plausible 1 m: probably mm given as m")
add("disc_from_geometry", "unit", lambda: g(0.066, 0.13, 11.0, **G), ValueError, r"thickness_m = 11 m .*probably mm given as m")
add("disc_from_geometry", "string", lambda: g(0.066, 0.13, 0.011, E_pa="110e9", nu=0.28, rho=7200.0), TypeError, r"E_pa must be a real number .*got str")
add("disc_from_geometry", "choice", lambda: g(0.066, 0.13, 0.011, shell="thick", **G), ValueError, r"shell must be one of \['kirchhoff', 'mindlin'\]")
add("disc_from_geometry", "unit", lambda: g(0.066, 0.13, 0.011, E_pa=110, nu=0.28, rho=7200.0), ValueError, r"E_pa = 110 Pa is below the plausible 1e\+08 Pa")
add("disc_from_geometry", "unit", lambda: g(0.066, 0.13, 0.011, E_pa=110e9, nu=0.28, rho=7.2), ValueError, r"rho = 7.2 kg/m\^3 .*probably g/cm\^3")
add("disc_from_geometry", "range", lambda: g(0.066, 0.13, 0.011, E_pa=110e9, nu=0.5, rho=7200.0), ValueError, r"nu must lie in \(-1, 0.5\)")
add("disc_from_geometry", "type", lambda: g(0.066, 0.13, 0.011, n_segments=36.0, **G), TypeError, r"n_segments must be an integer, got float")
add("disc_from_geometry", "choice", lambda: g(0.066, 0.13, 0.011, inner_edge="glued", **G), ValueError, r"inner_edge must be one of \['clamped', 'free', 'pinned'\]")
add("disc_from_geometry", "type", lambda: g(0.066, 0.13, 0.011, first_id=1.5, **G), TypeError, r"first_id must be an integer, got float")
add("disc_from_geometry", "range", lambda: g(0.066, 0.13, 0.011, radii_m=[0.066, 0.1, 0.09, 0.13], **G), ValueError, r"radii_m must hold at least two increasing stations")
add("disc_from_geometry", "range", lambda: g(0.066, 0.13, [0.011, 0.01], n_radial=3, **G), ValueError, r"thickness_m must be one value or one per ring \(3\)")
d_mf = squeal.brake.parts.disc_from_mesh_file
add("disc_from_mesh_file", "string", lambda: d_mf(_flat_quad_vtu(), 0.011, E_pa="1", nu=0.3, rho=7200.0), TypeError, r"E_pa must be a real number")
add("disc_from_mesh_file", "degenerate", lambda: d_mf(_flat_quad_vtu(), 0.011, **G), ValueError, r"flatquad\.vtu.*: quad cell 1 .* has zero area: degenerate element")
add("disc_from_mesh_file", "missing file", lambda: d_mf(_own_dir() / "nope.vtu", 0.011, **G), ValueError, r"nope\.vtu' does not exist")

pf = squeal.pad_from_mesh_file
M = (10e9, 0.3, 2500.0)
add("pad_from_mesh_file", "unit", lambda: pf(_pad_file("ok"), "outboard", material=(10, 0.3, 2.5)), ValueError, r"material: E_pa = 10 Pa is below the plausible")
add("pad_from_mesh_file", "unit", lambda: pf(_pad_file("ok"), "outboard", material=(10e9, 0.3, 2.5)), ValueError, r"material: rho = 2.5 kg/m\^3 .*probably g/cm\^3")
add("pad_from_mesh_file", "type", lambda: pf(_pad_file("ok"), "outboard", material=10e9), TypeError, r"material must be a tuple \(E_pa, nu, rho\)")
add("pad_from_mesh_file", "type", lambda: pf(_pad_file("ok"), "outboard", material=M, first_id=1.5), TypeError, r"first_id must be an integer, got float")
add("pad_from_mesh_file", "choice", lambda: pf(_pad_file("ok"), "middle", material=M), ValueError, r"side must be one of \['inboard', 'outboard'\]")
add("pad_from_mesh_file", "type", lambda: pf(_pad_file("ok"), "outboard", material=M, supports=3), TypeError, r"supports must be a node-set name")
add("pad_from_mesh_file", "type", lambda: pf(3.0, "outboard", material=M), TypeError, r"path must be a file path")
add("pad_from_mesh_file", "truncated file", lambda: pf(_pad_file("trunc_kw", _truncate_in_keyword), "outboard", material=M),
    ValueError, r"trunc_kw\.inp': meshio cannot read it .*truncated or not a mesh file")
add("pad_from_mesh_file", "truncated file", lambda: pf(_pad_file("trunc_type", _truncate_in_type), "outboard", material=M),
    ValueError, r"trunc_type\.inp': meshio cannot read it \(Element type not available: C3\); truncated or not a mesh file")
add("pad_from_mesh_file", "truncated file", lambda: pf(_pad_file("trunc_node", _truncate_in_node), "outboard", material=M),
    ValueError, r"trunc_node\.inp': line 6: node 3 has 1 coordinates \(truncated file\?\)")
add("pad_from_mesh_file", "duplicated node", lambda: pf(_pad_file("dup", _duplicate_node), "outboard", material=M),
    ValueError, r"dup\.inp': line 6: node id 2 given twice \(first at line 5\): duplicated node ids")
add("pad_from_mesh_file", "missing nodes", lambda: pf(_pad_file("miss", lambda t: t + "*NSET, NSET=EARS\n1, 2, 999\n"), "outboard",
                                                      material=M, abutments="EARS"),
    ValueError, r"miss\.inp': line \d+: node set 'EARS' names 1 ids that are no nodes \(e\.g\. \[999\]\)")
add("pad_from_mesh_file", "non-hex", lambda: pf(_tetra_vtu(), "outboard", material=M), ValueError,
    r"tetra\.vtu': cells \{'tetra': 1\} are not pad bricks")
add("pad_from_mesh_file", "degenerate", lambda: pf(_pad_file("bowtie", _bow_tie), "outboard", material=M), ValueError,
    r"bowtie\.inp': brick cell 0 \(0-based, in file order; 1 in all\) is degenerate")
add("pad_from_mesh_file", "duplicated node", lambda: pf(_unmerged_pad(), "outboard", friction_face=None, material=M), ValueError,
    r"friction_face must name the node set")
add("pad_from_mesh_file", "duplicated node", lambda: pf(_unmerged_pad(), "outboard", material=M), ValueError,
    r"unmerged\.vtu': nodes \[\d+, \d+\] \(1-based, in file order\) coincide at .*duplicated nodes; merge them")


# ----------------------------------------------------------------------------- model files, solid discs (issue 20)
@functools.lru_cache(maxsize=1)
def _example():
    from squeal.brake.example import write_example_brake
    return Path(write_example_brake(_own_dir() / "example"))


def _toml(name, edit):
    """The example's model file with ``edit(text)`` applied, written beside its meshes: path."""
    path = _example().parent / f"{name}.toml"
    path.write_text(edit(_example().read_text()))
    return path


rmf = squeal.brake.modelfile.read_model_file
add("read_model_file", "unknown key", lambda: rmf(_toml("kc", lambda t: t.replace("kc_mn_per_m", "kc"))), ValueError,
    r"kc\.toml: contact\.kc: unknown key \(valid in \[contact\]: .*kc_mn_per_m.*units are part of the key\)")
add("read_model_file", "unknown key", lambda: rmf(_toml("top", lambda t: "colour = 1\n" + t)), ValueError,
    r"top\.toml: colour: unknown key")
add("read_model_file", "missing file", lambda: rmf(_toml("nomesh", lambda t: t.replace("pad_inboard.inp", "pad_x.inp"))), ValueError,
    r"nomesh\.toml: pads\[1\]\.mesh: file 'pad_x\.inp' does not exist \(paths are relative to the model file's directory")
add("read_model_file", "missing file", lambda: rmf(_own_dir() / "none.toml"), ValueError, r"model file .*none\.toml' does not exist")
add("read_model_file", "unit", lambda: rmf(_toml("unit", lambda t: t.replace("kc_mn_per_m = 300.0", "kc_mn_per_m = 3e8"))), ValueError,
    r"unit\.toml: contact\.kc_mn_per_m: = 300000000\.0: .* is above the plausible 1e\+11 N/m")
add("read_model_file", "unit", lambda: rmf(_toml("mm", lambda t: t.replace("outer_radius_mm = 130.0", "outer_radius_mm = 0.13"))), ValueError,
    r"mm\.toml: disc\.outer_radius_mm: = 0\.13: .*below the plausible")
add("read_model_file", "unit", lambda: rmf(_toml("gpa", lambda t: t.replace("E_gpa = 110.0", "E_gpa = 110e9"))), ValueError,
    r"gpa\.toml: disc\.E_gpa: = 110000000000\.0: .*above the plausible 1e\+12 Pa")
add("read_model_file", "string", lambda: rmf(_toml("str", lambda t: t.replace("mu = 0.4", 'mu = "0.4"'))), TypeError,
    r"str\.toml: contact\.mu: must be a number \(unit in the key\), got '0\.4'")
add("read_model_file", "syntax", lambda: rmf(_toml("syntax", lambda t: t + "[contact\n")), ValueError, r"syntax\.toml: not valid TOML")
add("read_model_file", "choice", lambda: rmf(_toml("rot", lambda t: t.replace('rotation = "+z"', 'rotation = "cw"'))), ValueError,
    r"rot\.toml: contact\.rotation: must be '\+z' or '-z'")
add("read_model_file", "missing key", lambda: rmf(_toml("nodisc", lambda t: t.replace("[disc]", "[discs]"))), ValueError,
    r"nodisc\.toml: discs: unknown key")
add("read_model_file", "geometry", lambda: rmf(_toml("both", lambda t: t.replace("[disc]", '[disc]\nsolid = "pad_inboard.inp"'))), ValueError,
    r"both\.toml: disc: give one of: .*got \['solid', 'geometry'\]")
add("read_model_file", "missing key", lambda: rmf(_toml("nomat", lambda t: t.replace("E_gpa = 110.0\n", ""))), ValueError,
    r"nomat\.toml: disc: missing E_gpa")


@functools.lru_cache(maxsize=1)
def _solid_file(quadratic=False):
    from squeal.brake.solid import solid_disc_mesh, write_solid_disc_inp
    return write_solid_disc_inp(_own_dir() / "solid.inp", *solid_disc_mesh(0.066, 0.13, 0.011, 2, 16, 1,
                                                                           quadratic=quadratic))


sdf = squeal.brake.solid.disc_from_solid_mesh_file
add("disc_from_solid_mesh_file", "unit", lambda: sdf(_solid_file(), E_pa=110, nu=0.28, rho=7200.0), ValueError, r"E_pa = 110 Pa is below the plausible")
add("disc_from_solid_mesh_file", "choice", lambda: sdf(_solid_file(), formulation="C3D8", **G), ValueError, r"formulation must be one of \['plain', 'quadratic', 'taylor'\]")
add("disc_from_solid_mesh_file", "choice", lambda: sdf(_solid_file(quadratic=True), formulation="plain", **G), ValueError, r"formulation='plain' does not fit the hexahedron20 cells")
add("disc_from_solid_mesh_file", "missing set", lambda: sdf(_solid_file(), mount="BOLTS", **G), ValueError, r"solid\.inp' has no node set 'BOLTS'")
add("disc_from_solid_mesh_file", "type", lambda: sdf(_solid_file(), mount=3, **G), TypeError, r"mount must be a node-set name")
add("disc_from_solid_mesh_file", "non-hex", lambda: sdf(_tetra_vtu(), **G), ValueError, r"tetra\.vtu': cells \{'tetra': 1\} are not 8- or 20-node bricks")
add("disc_from_solid_mesh_file", "missing file", lambda: sdf(_own_dir() / "nope.inp", **G), ValueError, r"nope\.inp' does not exist")
add("solid_disc_mesh", "unit", lambda: squeal.brake.solid.solid_disc_mesh(66, 130, 11, 2, 16, 1), ValueError, r"inner_radius_m = 66 m is above the plausible 1 m")
add("solid_disc_mesh", "range", lambda: squeal.brake.solid.solid_disc_mesh(0.066, 0.13, 0.011, 2, 16, 1, hat_height_m=0.002), ValueError,
    r"hat_height_m = 0\.002 m must exceed the hat wall")


# ----------------------------------------------------------------------------- the tests
@pytest.fixture
def data_copy(tmp_path, monkeypatch):
    d = tmp_path / "data"
    shutil.copytree(Path(__file__).resolve().parents[1] / "data", d,
                    ignore=shutil.ignore_patterns("__pycache__", "*.py", data.MANIFEST_NAME))
    monkeypatch.setenv(data.ENV_DATA_DIR, str(d))
    monkeypatch.delenv(data.ENV_ALLOW_MODIFIED, raising=False)
    data.clear_caches()
    previous = data.allow_modified_data(None)
    yield d
    data.allow_modified_data(previous)
    data.clear_caches()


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
