r"""A brake model file: a small TOML file naming the disc, the pads and the coupled model's data.

The command line (``squeal modal|cea|sweep|export --model brake.toml``) and
:func:`read_model_file` read it with the standard library's :mod:`tomllib`.
Every quantity carries its unit in its key (``thickness_mm``,
``kc_mn_per_m``, ``E_gpa``); values are converted to SI and go through the
checks of :mod:`squeal.io.checks` (types, NaN, ranges and unit-slip
plausibility, ``allow_extreme = true`` to accept an implausible value).  Paths
are relative to the model file's directory.  An unknown key, a missing file,
a value of the wrong type or an implausible one (most often a wrong unit)
raises ``ValueError`` / ``TypeError`` naming the file and the key.

.. code-block:: toml

    allow_extreme = false            # optional

    [disc]                           # one of: geometry | mesh (shells) | solid (bricks)
    inner_radius_mm = 66.0           # geometry: a flat annulus of 4-node shells
    outer_radius_mm = 130.0
    thickness_mm = 11.0              # also for 'mesh'
    n_radial = 6
    n_segments = 72
    inner_edge = "clamped"           # 'clamped' | 'pinned' | 'free' (shell discs)
    # shell = "mindlin"              # shell discs: 'kirchhoff' (default, thin) | 'mindlin' (thick)
    # mesh = "disc_shells.inp"       # a shell mesh file (quad cells, flat)
    # solid = "disc.inp"             # a solid mesh file (hexahedra) ...
    # mount = "MOUNT"                # ... and the node set held fixed (bolt holes, hat flange)
    E_gpa = 110.0
    nu = 0.28
    rho_kg_per_m3 = 7200.0

    [[pads]]                         # one table per pad
    mesh = "pad_inboard.inp"
    side = "inboard"                 # optional: checked against the geometry
    friction_face = "FRICTION_FACE"  # node sets
    supports = "SUPPORTS"
    abutments = "ABUTMENTS"
    first_id = 100000
    materials.BACKPLATE = { E_gpa = 210.0, nu = 0.3, rho_kg_per_m3 = 7800.0 }
    materials.FRICTION = { E_gpa = 8.0, nu = 0.25, rho_kg_per_m3 = 2500.0 }
    # material = { E_gpa = 10.0, nu = 0.3, rho_kg_per_m3 = 2500.0 }   # or one material

    [contact]
    kc_mn_per_m = 300.0              # K_c per pad (eq 3.3)
    mu = 0.4
    ks_mn_per_m = 24.0               # K_s per pad (supports, UZ)
    abutment_mn_per_m = 1.2          # per abutment node and direction (UX, UY)
    distribution = "uniform"         # 'uniform' | 'contact' (Ch 5 analysis)
    contact_load_n = 1734.9          # load of the 'contact' analysis
    rotation = "+z"                  # sense of the disc's angular velocity: '+z' | '-z'
    friction_direction = "sliding"   # or a fixed global direction [0.0, 1.0, 0.0]
    gap_tolerance_mm = 0.1

    [analysis]                       # optional defaults of the commands
    band_hz = [1000.0, 10000.0]

The model is :func:`squeal.brake.build.brake_model` of the parts
(:func:`squeal.brake.parts.disc_from_geometry`, ``disc_from_mesh_file``,
:func:`squeal.brake.solid.disc_from_solid_mesh_file`,
:func:`squeal.brake.parts.pad_from_mesh_file`) with
:math:`K_c`, :math:`\mu`, :math:`K_s` as given, so eq 3.64,
:math:`(s^2 M + K_s + K_c(\hat K_n + \mu \hat K_\mu)) v = 0`, is solved for it.
"""

from __future__ import annotations

import os
import tomllib
from dataclasses import dataclass, field

from squeal.brake.build import OwnBrakeModel, brake_model
from squeal.brake.parts import DiscPart, disc_from_geometry, disc_from_mesh_file, pad_from_mesh_file
from squeal.brake.solid import disc_from_solid_mesh_file
from squeal.io import checks

__all__ = ["ModelFile", "read_model_file", "model_from_file", "MODEL_KEYS"]

#: Keys of each table: key -> (quantity kind of :mod:`squeal.io.checks` or a type, factor to SI).
MODEL_KEYS = {
    "": {"allow_extreme": (bool, None)},
    "disc": {"inner_radius_mm": ("radius", 1e-3), "outer_radius_mm": ("radius", 1e-3),
             "thickness_mm": ("thickness", 1e-3), "n_radial": (int, None),
             "n_segments": (int, None), "inner_edge": (str, None), "z_mm": ("length", 1e-3),
             "mesh": ("path", None), "solid": ("path", None), "mount": (str, None),
             "formulation": (str, None), "first_id": (int, None), "shell": (str, None),
             "E_gpa": ("modulus", 1e9), "nu": ("poisson", 1.0),
             "rho_kg_per_m3": ("density", 1.0)},
    "pads": {"mesh": ("path", None), "side": (str, None), "friction_face": (str, None),
             "supports": (str, None), "abutments": (str, None), "first_id": (int, None),
             "material": (dict, None), "materials": (dict, None), "name": (str, None)},
    "material": {"E_gpa": ("modulus", 1e9), "nu": ("poisson", 1.0),
                 "rho_kg_per_m3": ("density", 1.0)},
    "contact": {"kc_mn_per_m": ("contact_stiffness", 1e6), "mu": ("friction", 1.0),
                "ks_mn_per_m": ("spring_stiffness", 1e6),
                "abutment_mn_per_m": ("spring_stiffness", 1e6), "distribution": (str, None),
                "contact_load_n": ("force", 1.0), "ftot_n": ("force", 1.0),
                "rotation": (str, None), "friction_direction": (object, None),
                "gap_tolerance_mm": ("length", 1.0)},
    "analysis": {"band_hz": (list, None)},
}
_SECTIONS = {"disc": dict, "pads": list, "contact": dict, "analysis": dict}


@dataclass
class ModelFile:
    """A read model file: its parts, the :func:`brake_model` keywords (SI) and command defaults.

    Attributes
    ----------
    path : str
    disc : DiscPart
    pads : list of PadPart
    pad_names : list of str
        ``name`` of each pad table (default ``pad1``, ``pad2``, ...).
    options : dict
        Keywords of :func:`squeal.brake.build.brake_model` given in ``[contact]`` (SI).
    band_hz : (float, float) or None
        ``[analysis] band_hz``.
    """

    path: str
    disc: DiscPart
    pads: list
    pad_names: list
    options: dict = field(default_factory=dict)
    band_hz: tuple | None = None

    def build(self, **overrides) -> OwnBrakeModel:
        """The coupled model, with some :func:`brake_model` keywords (SI) replaced."""
        try:
            return brake_model(self.disc, self.pads, **{**self.options, **overrides})
        except (ValueError, TypeError) as e:
            raise type(e)(f"{self.path}: {e}") from None


class _Reader:
    def __init__(self, path):
        self.path = path
        self.dir = os.path.dirname(os.path.abspath(path))
        self.ext = False

    def fail(self, where, text, kind=ValueError):
        raise kind(f"{self.path}: {where}: {text}")

    def table(self, where, section, data):
        if not isinstance(data, dict):
            self.fail(where, f"must be a table, got {type(data).__name__}", TypeError)
        valid = MODEL_KEYS[section]
        for key in data:
            if key not in valid:
                self.fail(f"{where}.{key}" if where else key,
                          f"unknown key (valid in {'[' + where + ']' if where else 'the top level'}: "
                          f"{', '.join(sorted(valid))}; units are part of the key)")
        return {k: self.value(f"{where}.{k}" if where else k, valid[k], v) for k, v in data.items()}

    def value(self, where, spec, v):
        kind, scale = spec
        if kind is bool:
            if not isinstance(v, bool):
                self.fail(where, f"must be true or false, got {v!r}", TypeError)
            return v
        if kind is int:
            if isinstance(v, bool) or not isinstance(v, int):
                self.fail(where, f"must be an integer, got {v!r}", TypeError)
            return v
        if kind is str:
            if not isinstance(v, str):
                self.fail(where, f"must be a string, got {v!r}", TypeError)
            return v
        if kind in (dict, list, object):
            return v
        if kind == "path":
            if not isinstance(v, str):
                self.fail(where, f"must be a file name (string), got {v!r}", TypeError)
            full = os.path.join(self.dir, v)
            if not os.path.isfile(full):
                self.fail(where, f"file {v!r} does not exist (paths are relative to the model "
                                 f"file's directory {self.dir!r})")
            return full
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            self.fail(where, f"must be a number (unit in the key), got {v!r}", TypeError)
        try:
            if kind == "length":
                return checks.real(where, v) * scale
            return checks.quantity(kind, f"{where} x {scale:g}", v * scale,
                                   allow_extreme=self.ext)
        except (ValueError, TypeError) as e:
            self.fail(where, f"= {v!r}: {e}", type(e))

    def material(self, where, data):
        m = self.table(where, "material", data)
        missing = sorted({"E_gpa", "nu", "rho_kg_per_m3"} - set(m))
        if missing:
            self.fail(where, f"missing {', '.join(missing)}")
        return (m["E_gpa"], m["nu"], m["rho_kg_per_m3"])


def _disc(r: _Reader, d):
    kinds = [k for k in ("mesh", "solid") if k in d] + (["geometry"] if "inner_radius_mm" in d
                                                         or "outer_radius_mm" in d else [])
    if len(kinds) != 1:
        r.fail("disc", "give one of: inner_radius_mm/outer_radius_mm/thickness_mm (geometry), "
                       f"mesh (a shell mesh file) or solid (a solid mesh file); got {kinds or 'none'}")
    missing = sorted({"E_gpa", "nu", "rho_kg_per_m3"} - set(d))
    if missing:
        r.fail("disc", f"missing {', '.join(missing)}")
    mat = dict(E_pa=d["E_gpa"], nu=d["nu"], rho=d["rho_kg_per_m3"], allow_extreme=r.ext)
    allowed = {"geometry": {"inner_radius_mm", "outer_radius_mm", "thickness_mm", "n_radial",
                            "n_segments", "inner_edge", "z_mm", "first_id", "shell"},
               "mesh": {"mesh", "thickness_mm", "inner_edge", "first_id", "shell"},
               "solid": {"solid", "mount", "formulation", "first_id"}}[kinds[0]]
    extra = sorted(set(d) - allowed - {"E_gpa", "nu", "rho_kg_per_m3"})
    if extra:
        r.fail(f"disc.{extra[0]}", f"not a key of a {kinds[0]} disc (its keys: "
                                   f"{', '.join(sorted(allowed))})")
    kw = {k: d[k] for k in ("inner_edge", "first_id", "n_radial", "n_segments", "shell") if k in d}
    try:
        if kinds[0] == "geometry":
            need = [k for k in ("inner_radius_mm", "outer_radius_mm", "thickness_mm") if k not in d]
            if need:
                r.fail("disc", f"missing {', '.join(need)}")
            if "z_mm" in d:
                kw["z_m"] = d["z_mm"]
            return disc_from_geometry(d["inner_radius_mm"], d["outer_radius_mm"],
                                      d["thickness_mm"], **kw, **mat)
        if kinds[0] == "mesh":
            if "thickness_mm" not in d:
                r.fail("disc", "missing thickness_mm (of the shell mesh)")
            return disc_from_mesh_file(d["mesh"], d["thickness_mm"], **kw, **mat)
        if "mount" not in d:
            r.fail("disc", "missing mount (the node set of the solid disc held fixed)")
        if "formulation" in d:
            kw["formulation"] = d["formulation"]
        return disc_from_solid_mesh_file(d["solid"], mount=d["mount"], **kw, **mat)
    except (ValueError, TypeError) as e:
        if str(e).startswith(r.path):
            raise
        r.fail("[disc]", str(e), type(e))


def _pads(r: _Reader, raw):
    if not isinstance(raw, list) or not raw:
        r.fail("pads", "give one or more [[pads]] tables", TypeError)
    pads, names = [], []
    for i, data in enumerate(raw):
        where = f"pads[{i + 1}]"
        p = r.table(where, "pads", data)
        if "mesh" not in p:
            r.fail(where, "missing mesh (the pad's mesh file)")
        if ("material" in p) == ("materials" in p):
            r.fail(where, "give one of material = {E_gpa, nu, rho_kg_per_m3} or materials.<ELSET> "
                          "= {...}")
        kw = {k: p[k] for k in ("friction_face", "supports", "abutments", "first_id") if k in p}
        if "material" in p:
            kw["material"] = r.material(f"{where}.material", p["material"])
        else:
            if not isinstance(p["materials"], dict) or not p["materials"]:
                r.fail(f"{where}.materials", "must be a table of element sets", TypeError)
            kw["materials"] = {k: r.material(f"{where}.materials.{k}", v)
                               for k, v in p["materials"].items()}
        try:
            pads.append(pad_from_mesh_file(p["mesh"], p.get("side"), allow_extreme=r.ext, **kw))
        except (ValueError, TypeError) as e:
            r.fail(where, str(e), type(e))
        names.append(p.get("name", f"pad{i + 1}"))
    if len(set(names)) != len(names):
        r.fail("pads", f"pad names must differ, got {names}")
    return pads, names


_CONTACT = {"kc_mn_per_m": "kc", "mu": "mu", "ks_mn_per_m": "ks",
            "abutment_mn_per_m": "abutment_stiffness", "distribution": "distribution",
            "contact_load_n": "contact_load_n", "ftot_n": "ftot",
            "friction_direction": "friction_direction", "gap_tolerance_mm": "gap_tolerance_mm"}


def read_model_file(path) -> ModelFile:
    """Read a brake model file (module docstring): the parts built and checked, the options in SI.

    Parameters
    ----------
    path : str or path-like
        The TOML file; the mesh files it names are relative to its directory.

    Returns
    -------
    ModelFile

    Raises
    ------
    ValueError, TypeError
        A missing or unreadable file, a TOML syntax error, an unknown key, a
        missing key, a value of the wrong type, out of range or implausible
        (a wrong unit), a mesh file the parts refuse: each naming the file and the key.

    Examples
    --------
    >>> import tempfile
    >>> from squeal.brake.example import write_example_brake
    >>> toml = write_example_brake(tempfile.mkdtemp())
    >>> mf = read_model_file(toml)
    >>> mf.pad_names, round(mf.options["kc"] / 1e6)
    (['inboard', 'outboard'], 300)
    """
    if not isinstance(path, (str, os.PathLike)):
        raise TypeError(f"model file must be a path (str or path-like), got {type(path).__name__}")
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise ValueError(f"model file {path!r} does not exist")
    try:
        with open(path, "rb") as f:
            raw = tomllib.load(f)
    except tomllib.TOMLDecodeError as e:
        raise ValueError(f"{path}: not valid TOML ({e})") from None
    r = _Reader(path)
    top = {k: v for k, v in raw.items() if k not in _SECTIONS}
    r.ext = r.table("", "", top).get("allow_extreme", False)
    for k, typ in _SECTIONS.items():
        if k in raw and not isinstance(raw[k], typ):
            r.fail(k, f"must be {'[[pads]] tables' if typ is list else 'a [' + k + '] table'}",
                   TypeError)
    if "disc" not in raw:
        r.fail("disc", "missing [disc] table")
    disc = _disc(r, r.table("disc", "disc", raw["disc"]))
    pads, names = _pads(r, raw.get("pads"))
    c = r.table("contact", "contact", raw.get("contact", {}))
    opts = {_CONTACT[k]: v for k, v in c.items() if k in _CONTACT}
    if "distribution" in opts:
        opts["distribution"] = r.value("contact.distribution", (str, None), opts["distribution"])
    if "rotation" in c:
        rot = c["rotation"]
        if rot not in ("+z", "-z"):
            r.fail("contact.rotation", f"must be '+z' or '-z' (the sense of the disc's angular "
                                       f"velocity about the disc axis), got {rot!r}")
        opts["rotation_axis"] = (0.0, 0.0, 1.0 if rot == "+z" else -1.0)
    if r.ext:
        opts["allow_extreme"] = True
    a = r.table("analysis", "analysis", raw.get("analysis", {}))
    band = None
    if "band_hz" in a:
        try:
            band = checks.band("analysis.band_hz", tuple(a["band_hz"]) if isinstance(
                a["band_hz"], list) else a["band_hz"], 0.0)
        except (ValueError, TypeError) as e:
            r.fail("analysis.band_hz", str(e), type(e))
    mf = ModelFile(path, disc, pads, names, opts, band)
    return mf


def model_from_file(path, **overrides) -> OwnBrakeModel:
    """The coupled model of a brake model file, some :func:`brake_model` keywords (SI) replaced.

    Examples
    --------
    >>> import tempfile
    >>> from squeal.brake.example import write_example_brake
    >>> m = model_from_file(write_example_brake(tempfile.mkdtemp()), mu=0.0)
    >>> len(m.pads), m.options.mu
    (2, 0.0)
    """
    return read_model_file(path).build(**overrides)
