"""parafoil_am: apparent mass of parafoil canopies (Barrows 2002), for numpy.

The C library is compiled into the extension module parafoil_am._core: no
shared library or environment variable is needed at run time.

Every function of the core broadcasts as numpy's ufuncs do. Each argument has
a core shape (a number (), a vector (3,), a 3x3 or a 6x6 matrix) and may carry
leading dimensions; these broadcast together to a shape S, and every result
has shape S followed by its own core shape. A Canopy's numeric members may be
arrays, so arched_terms() of a canopy with span of shape (1000,) gives Terms
whose m and I have shape (1000, 3) and whose a_pc and a_rc have shape (1000,).
Element by element the same C function runs on the same doubles, so a batch
equals the scalar calls bit for bit. Large batches run without the GIL.

Results are numpy float64 arrays (plain floats for scalar results of a single
call). Every function raises PfamError when the library refuses an input:
.status (the integer pfam_status), .name ("PFAM_EDOM"), .message (the
library's text), .function (the C function), .field (for a canopy, the member
at fault as pfam_canopy_check names it: "span", "chord", ...; for
corrected_terms() outside its fitted box, "span" for b/c, "thickness" for t/c
or "arc_half_angle", as pfam_corrected_check names it; else None),
.detail (what is wrong with it, or why a mesh is refused) and .index (the
first bad element of a batch, a tuple, or None). For example
"pfam_arched_terms: PFAM_EDOM: span: b = 9 does not fit 2 R sin(Theta) + t
= 3.018 within 5% (finite input outside the model's domain)". Wrong shapes
raise ValueError and wrong types (strings, complex numbers, float indices)
TypeError.

Conventions (docs/conventions.md): body axes x forward, y right, z down, with
the origin at the confluence point of the suspension lines; state order
[v; omega]; terms per unit air density (masses in length^3, inertias in
length^5); heights a_pc, a_rc above the confluence point.

The panel module: panel_solve() of any closed mesh, given as (vertices,
faces) arrays or the path of an OBJ or STL file (binary or ASCII, told apart
by content); canopy_mesh(), ellipsoid_mesh(), read_mesh() (OBJ or STL),
write_mesh() (OBJ), check_mesh(), mesh_air_matrix().
"""

import math
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as _np  # noqa: F401  (the extension needs numpy loaded)

try:
    from . import _core
except ImportError as e:  # the sources, not an installed package
    raise ImportError(
        "parafoil_am: the extension module parafoil_am._core is not built here "
        f"({__file__}); install the package: python3 -m venv --system-site-packages v && "
        "v/bin/pip install --no-build-isolation ./src/python") from e
from ._core import (accelerations, arched_terms, canopy_mesh, centres, check_mesh,
                    corrected_terms, ellipsoid_matrix, ellipsoid_mesh, enclosed_air_matrix,
                    flat_terms, lissaman_brown_terms, matrix, mesh_air_matrix, momentum,
                    nonlinear, panel_richardson, panel_solve, read_mesh, rigid_matrix, translate,
                    version, write_mesh)

__all__ = [
    "PfamError", "Canopy", "Terms", "PanelResult", "flat_terms", "arched_terms",
    "lissaman_brown_terms", "corrected_terms", "canopy_from_span_angle",
    "canopy_from_span_radius", "matrix", "translate", "centres", "rigid_matrix", "momentum",
    "nonlinear", "accelerations", "ellipsoid_matrix", "enclosed_air_matrix", "panel_solve",
    "panel_richardson", "canopy_mesh", "ellipsoid_mesh", "read_mesh", "write_mesh", "check_mesh",
    "mesh_air_matrix", "version", "PFAM_OK", "PFAM_EINVAL", "PFAM_ENONFINITE", "PFAM_EDOM",
    "PFAM_ENOTSPD", "PFAM_ENOMEM", "PFAM_EMESH", "PFAM_EIO", "PFAM_ECONVERGE",
]

__version__ = _core.version()

PFAM_OK, PFAM_EINVAL, PFAM_ENONFINITE, PFAM_EDOM, PFAM_ENOTSPD = 0, -1, -2, -3, -4
PFAM_ENOMEM, PFAM_EMESH, PFAM_EIO, PFAM_ECONVERGE = -5, -6, -7, -8
_STATUS_NAMES = {0: "PFAM_OK", -1: "PFAM_EINVAL", -2: "PFAM_ENONFINITE", -3: "PFAM_EDOM",
                 -4: "PFAM_ENOTSPD", -5: "PFAM_ENOMEM", -6: "PFAM_EMESH", -7: "PFAM_EIO",
                 -8: "PFAM_ECONVERGE"}
_SPAN_RTOL = 0.05  # PFAM_SPAN_RTOL, canopy.h
_HSTAR = ("quarter-theta", "arc")
_FIELDS = ("span", "chord", "thickness", "arc_radius", "arc_half_angle", "k_A", "k_B", "hstar")


class PfamError(Exception):
    """A library call returned a status other than PFAM_OK.

    .status: the pfam_status code; .name: its name ("PFAM_EDOM"); .message:
    pfam_strerror's text; .function: the C function; .field: the canopy
    member at fault ("span", "chord", "thickness", "arc_radius",
    "arc_half_angle", "k_A", "k_B", "hstar"), or None when the failure is not
    a refused canopy; .detail: what is wrong with it, or the library's reason
    for a refused mesh or file, or None; .index: in a batch, the index (a
    tuple) of the first element refused, else None.
    """

    def __init__(self, status: int, function: str, field=None, detail=None, index=None):
        self.status = status
        self.name = _STATUS_NAMES.get(status, f"status {status}")
        self.message = _core.strerror(status)
        self.function = function
        self.field = field
        self.detail = detail
        self.index = index
        if field is not None:
            text = f"{function}: {self.name}: {field}: {detail or field} ({self.message})"
        elif detail:
            text = f"{function}: {self.name}: {detail} ({self.message})"
        else:
            text = f"{function}: {self.name}: {self.message}"
        if index is not None:
            text += f", at index {index}"
        super().__init__(text)


def _num(v):
    """A number as it round-trips, without a trailing .0: 9, 0.15, nan."""
    text = repr(float(v))
    return text[:-2] if text.endswith(".0") else text


def _what_is_wrong(field, c, function):
    """The reason a canopy member is refused, in the terms of canopy.h; c is
    the element's (span, chord, thickness, arc_radius, arc_half_angle, k_A,
    k_B, hstar)."""
    m = dict(zip(_FIELDS, c))
    value = m[field]
    ctor = function.startswith("pfam_canopy_from")
    if field == "hstar":
        return f"hstar = {value!r} is not one of {', '.join(repr(k) for k in _HSTAR)}"
    if not math.isfinite(value):
        return f"{field} = {_num(value)}"
    if field == "span" and value > 0.0:
        if value <= m["thickness"]:
            return f"b = {_num(value)} is not more than the thickness, {_num(m['thickness'])}"
        if function == "pfam_canopy_from_span_radius" and value - m["thickness"] > 2 * m["arc_radius"]:
            return (f"b - t = {_num(value - m['thickness'])} is more than 2 R = "
                    f"{_num(2 * m['arc_radius'])} (beyond the semicircle)")
        # the span rule, b = 2 R sin(Theta) + t
        arc = 2.0 * m["arc_radius"] * math.sin(m["arc_half_angle"]) + m["thickness"]
        fit = f" = {arc:.4g}" if math.isfinite(arc) else ""
        return f"b = {_num(value)} does not fit 2 R sin(Theta) + t{fit} within {_SPAN_RTOL:.0%}"
    if field == "thickness" and value > m["chord"] > 0.0:
        return f"thickness = {_num(value)} is more than the chord, {_num(m['chord'])}"
    if field == "arc_half_angle":
        return f"arc_half_angle = {_num(value)} is not in {'(0' if ctor else '[0'}, pi/2]"
    if field == "arc_radius":
        return f"arc_radius = {_num(value)} is not " + (
            ">= 0 for a flat wing" if m["arc_half_angle"] == 0.0 and not ctor else "> 0")
    return f"{field} = {_num(value)} is not > 0"


def _make_error(status, function, field, canopy, index, detail):
    """PfamError for the extension: the detail of a canopy's member from the
    element's values."""
    if field is not None and canopy is not None and detail is None:
        detail = _what_is_wrong(field, canopy, function)
    return PfamError(status, function, field, detail, index)


@dataclass
class Canopy:
    """The canopy (pfam_canopy, include/parafoil_am/canopy.h).

    Lengths in any consistent unit (metres for SI results), the angle in
    radians. span b: projected span, tip caps included; chord c; thickness t
    (a length); arc_radius R: from the confluence point to the canopy's arc;
    arc_half_angle Theta in [0, pi/2] (0 is a flat wing); k_A, k_B: the 3-D
    corrections of Eqs. 34, 35 (0.85 and 1.0 are the paper's); hstar: how
    Eq. 43's h* is evaluated, "quarter-theta" (Theta/4, reproduces Table 2)
    or "arc" (the exact arc).

    An arched wing has b = 2 R sin(Theta) + t within 5% (the paper's wing:
    2 x 2.5 sin(0.611) + 0.15 = 3.018): give two of b, R and Theta with
    Canopy.from_span_angle() or Canopy.from_span_radius().

    Any numeric member may be a numpy array: the members broadcast together,
    and the functions taking the canopy return results of that shape.
    """
    span: Any
    chord: Any
    thickness: Any
    arc_radius: Any
    arc_half_angle: Any
    k_A: Any = 0.85
    k_B: Any = 1.0
    hstar: str = "quarter-theta"

    @classmethod
    def from_span_angle(cls, span, chord, thickness, arc_half_angle) -> "Canopy":
        """An arched canopy from its span and half-angle: R = (b - t) / (2 sin
        Theta), with the paper's constants (pfam_canopy_from_span_angle).
        Theta in (0, pi/2] [rad], b > t. Arguments broadcast."""
        R, theta = _core._from_span_angle(span, chord, thickness, arc_half_angle)
        return cls(*[_np.array(x, dtype=float) for x in
                         _np.broadcast_arrays(span, chord, thickness, R, theta)]) \
            if _np.ndim(R) else cls(float(span), float(chord), float(thickness), R, theta)

    @classmethod
    def from_span_radius(cls, span, chord, thickness, arc_radius) -> "Canopy":
        """An arched canopy from its span and arc radius: Theta = asin((b - t) /
        (2 R)), with the paper's constants (pfam_canopy_from_span_radius).
        R > 0 and b - t <= 2 R (at most the semicircle). Arguments broadcast."""
        R, theta = _core._from_span_radius(span, chord, thickness, arc_radius)
        return cls(*[_np.array(x, dtype=float) for x in
                         _np.broadcast_arrays(span, chord, thickness, R, theta)]) \
            if _np.ndim(R) else cls(float(span), float(chord), float(thickness), R, theta)


canopy_from_span_angle = Canopy.from_span_angle
canopy_from_span_radius = Canopy.from_span_radius


class Terms(NamedTuple):
    """The eight fundamental parameters, per unit density (pfam_terms).

    m: (m11, m22, m33), apparent masses along x, y, z [length^3]; I: (I11
    about the roll centre, I22 about the pitch centre, I33) [length^5]; a_pc,
    a_rc: heights of the pitch and roll centres above the confluence point
    [length]. From the functions, m and I are arrays of shape S + (3,) and
    a_pc, a_rc of shape S (floats for one canopy).
    """
    m: Any
    I: Any  # noqa: E741 - the paper's name
    a_pc: Any
    a_rc: Any


class PanelResult(NamedTuple):
    """What panel_solve() returns (pfam_panel_result).

    A: the 6x6 apparent-mass matrix about the reference point, symmetrised;
    asymmetry: max |A_ij - A_ji| / max |A_ij| before symmetrising (an error
    indicator); panels: panels in the mesh; unknowns: size of the largest
    linear system solved; iterations: GMRES iterations over the right-hand
    sides (0 for LU); bytes: peak memory allocated; seconds_assembly,
    seconds_solve, seconds: wall times; size_ratio: the largest panel
    diameter over the median one (above about 8, the mesh is not refined
    everywhere and the error estimate of about 8/N does not hold); method:
    'dense' or 'fast', the method that ran.
    """
    A: Any
    asymmetry: float
    panels: int
    unknowns: int
    iterations: int
    bytes: int
    seconds_assembly: float
    seconds_solve: float
    seconds: float
    size_ratio: float
    method: str


_core._setup(Canopy, Terms, PanelResult, _make_error)
