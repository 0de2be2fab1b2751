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
call). Every function raises PfamError when the library refuses an input, from
the pfam_diag the library filled: its text is pfam_diag_format's line, with
", at index (i, j)" for an element of a batch, e.g. "pfam_arched_terms:
PFAM_EDOM: span: b = 9 does not fit 2 R sin(Theta) + t = 3.018 within 5%
(finite input outside the model's domain)"; .status (the integer
pfam_status), .name ("PFAM_EDOM"), .message (pfam_strerror's text),
.function (the C function), .field (the diag's field: the member or argument
at fault, "span", "rho", "mesh", ...; None when empty), .detail (the diag's
message, what is wrong) and .index (the first bad element of a batch, a
tuple, or None). Faces and vertices are numbered from 0 in the messages, as
the arrays index them. Wrong shapes raise ValueError and wrong types
(strings, complex numbers, float indices) TypeError.

Conventions (docs/conventions.md): body axes x forward, y right, z down, with
the origin at the confluence point of the suspension lines; state order
[v; omega]; terms per unit air density (masses in length^3, inertias in
length^5); heights a_pc, a_rc above the confluence point.

The panel module: panel_solve() of any closed mesh, given as (vertices,
faces) arrays or the path of an OBJ or STL file (binary or ASCII, told apart
by content); canopy_mesh(), ellipsoid_mesh(), read_mesh() (OBJ or STL, with
unit= for a file in mm, cm, in or ft), write_mesh() (OBJ, or STL for a path
ending in .stl), check_mesh(), mesh_air_matrix(), panel_richardson().

The functions are generated from src/bindings/api.py and the headers'
contracts (src/bindings/generate.py): help() shows the C function's.
"""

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
__all__ = ["PfamError", "Canopy", "Terms", "PanelResult", "version"]
# the functions of api.py (generated), then status.h's codes
for _name in _core._PUBLIC:
    globals()[_name] = getattr(_core, _name)
    __all__.append(_name)
_STATUSES = [k for k in dir(_core) if k.startswith("PFAM_") and k != "PFAM_PY_NOGIL"]
for _name in sorted(_STATUSES, key=lambda k: -getattr(_core, k)):
    globals()[_name] = getattr(_core, _name)
    __all__.append(_name)
del _name
version = _core.version

__version__ = _core.version()


class PfamError(Exception):
    """A library call returned a status other than PFAM_OK.

    Its text is pfam_diag_format's line for the diag of the call (plus ", at
    index (i, j)" for an element of a batch). .status: the pfam_status code;
    .name: pfam_status_name's ("PFAM_EDOM"); .message: pfam_strerror's text;
    .function: the C function; .field: the diag's field, the member or
    argument at fault ("span", "rho", "mesh", "options.tolerance"), or None;
    .detail: the diag's message, what is wrong, or None; .index: in a batch,
    the index (a tuple) of the first element refused, else None.
    """

    def __init__(self, status: int, function: str, field=None, detail=None, index=None):
        self.status = status
        self.name = _core.status_name(status)
        self.message = _core.strerror(status)
        self.function = function
        self.field = field
        self.detail = detail
        self.index = index
        text = _core._diag_format(status, function, field, detail)
        if index is not None:
            text += f", at index {index}"
        super().__init__(text)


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
    Canopy.from_span_angle() or Canopy.from_span_radius() (the library's
    constructors, which check the canopy).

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

    # the constructors, checked by the library (generated from canopy.h)
    from_span_angle = staticmethod(_core.canopy_from_span_angle)
    from_span_radius = staticmethod(_core.canopy_from_span_radius)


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
    'dense' or 'fast', and engine: 'dense-gmres', 'dense-lu' or 'fast'
    (pfam_panel_engine), the engine that ran.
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
    engine: str = "dense-gmres"


_core._setup(Canopy, Terms, PanelResult, PfamError)
