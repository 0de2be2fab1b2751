"""parafoil_am: a ctypes wrapper over the libparafoil_am shared library.

The wrapper needs only Python's standard library. numpy is optional: when a
matrix argument is a numpy array, matrices come back as numpy arrays; otherwise
they are lists of 6 lists (3 for 3x3) of floats.

The library is looked for in this order:
  1. the path in the environment variable PFAM_LIBRARY;
  2. the build tree: ../../build*/ (libparafoil_am.so, and python/ below it);
  3. the system loader (ctypes.util.find_library("parafoil_am")).

Every function raises PfamError when the library returns a status other than
PFAM_OK, with .status (the integer code), .name ("PFAM_EDOM"), .message (the
text of pfam_strerror) and .field: for a canopy the library refuses, the
member at fault as pfam_canopy_check names it ("span", "chord", ...; "span"
also for a span that does not fit its arc), else None. The message says
which, e.g. "pfam_arched_terms: PFAM_EDOM: span: b = 9 does not fit
2 R sin(Theta) + t = 3.018 within 5% (finite input outside the model's
domain)". It never returns the untouched output of a failed call.

Conventions (docs/conventions.md): body axes x forward, y right, z down;
state order [v; omega]; terms per unit air density; heights a_pc, a_rc above
the confluence point.
"""

import ctypes
import ctypes.util
import glob
import math
import os
from dataclasses import dataclass
from typing import NamedTuple, Sequence, Tuple

try:  # optional
    import numpy as _np
except ImportError:  # pragma: no cover - depends on the environment
    _np = None

__all__ = [
    "PfamError", "Canopy", "Terms", "flat_terms", "arched_terms", "lissaman_brown_terms",
    "matrix", "translate", "centres", "rigid_matrix", "momentum", "nonlinear",
    "accelerations", "ellipsoid_matrix", "version", "library_path",
    "PFAM_OK", "PFAM_EINVAL", "PFAM_ENONFINITE", "PFAM_EDOM", "PFAM_ENOTSPD",
]

PFAM_OK, PFAM_EINVAL, PFAM_ENONFINITE, PFAM_EDOM, PFAM_ENOTSPD = 0, -1, -2, -3, -4
_STATUS_NAMES = {0: "PFAM_OK", -1: "PFAM_EINVAL", -2: "PFAM_ENONFINITE", -3: "PFAM_EDOM",
                 -4: "PFAM_ENOTSPD", -5: "PFAM_ENOMEM", -6: "PFAM_EMESH", -7: "PFAM_EIO",
                 -8: "PFAM_ECONVERGE"}
_SPAN_RTOL = 0.05  # PFAM_SPAN_RTOL, canopy.h
_OMIT_MUNK = 0x1
_HSTAR = {"quarter-theta": 0, "arc": 1}


# ---- finding and loading the library -------------------------------------

def _candidates():
    env = os.environ.get("PFAM_LIBRARY")
    if env:
        yield env
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.normpath(os.path.join(here, "..", ".."))
    for build in sorted(glob.glob(os.path.join(root, "build*"))):
        for sub in ("python", "", "lib"):
            for name in ("libparafoil_am.so", "libparafoil_am.dylib", "parafoil_am.dll"):
                yield os.path.join(build, sub, name)
    found = ctypes.util.find_library("parafoil_am")
    if found:
        yield found
    yield "libparafoil_am.so.0"


def _load():
    tried = []
    for path in _candidates():
        if path in tried:
            continue
        tried.append(path)
        if os.path.sep in path and not os.path.exists(path):
            continue
        try:
            return ctypes.CDLL(path), path
        except OSError:
            continue
    raise OSError("parafoil_am: cannot load the shared library; tried: " + ", ".join(tried) +
                  ". Build it with -DBUILD_SHARED_LIBS=ON or set PFAM_LIBRARY.")


_lib, library_path = _load()


# ---- C types ------------------------------------------------------------------

class _Canopy(ctypes.Structure):
    _fields_ = [("span", ctypes.c_double), ("chord", ctypes.c_double),
                ("thickness", ctypes.c_double), ("arc_radius", ctypes.c_double),
                ("arc_half_angle", ctypes.c_double), ("k_A", ctypes.c_double),
                ("k_B", ctypes.c_double), ("hstar", ctypes.c_int)]


class _Terms(ctypes.Structure):
    _fields_ = [("m", ctypes.c_double * 3), ("I", ctypes.c_double * 3),
                ("a_pc", ctypes.c_double), ("a_rc", ctypes.c_double)]


class _Mat6(ctypes.Structure):
    _fields_ = [("m", (ctypes.c_double * 6) * 6)]


class _Mat3(ctypes.Structure):
    _fields_ = [("m", (ctypes.c_double * 3) * 3)]


_V3 = ctypes.c_double * 3
_P = ctypes.POINTER
_D = ctypes.c_double


def _proto(name, *args):
    f = getattr(_lib, name)
    f.argtypes = list(args)
    f.restype = ctypes.c_int
    return f


_lib.pfam_strerror.argtypes = [ctypes.c_int]
_lib.pfam_strerror.restype = ctypes.c_char_p
_lib.pfam_version.argtypes = []
_lib.pfam_version.restype = ctypes.c_char_p
_canopy_check = _proto("pfam_canopy_check", _P(_Canopy), _P(ctypes.c_char_p))
_flat = _proto("pfam_flat_terms", _P(_Canopy), _P(_Terms))
_arched = _proto("pfam_arched_terms", _P(_Canopy), _P(_Terms))
_lb = _proto("pfam_lissaman_brown_terms", _P(_Canopy), _P(_Terms))
_matrix = _proto("pfam_matrix", _P(_Terms), _D, _V3, _P(_Mat6))
_translate = _proto("pfam_translate", _P(_Mat6), _V3, _P(_Mat6))
_centres = _proto("pfam_centres", _P(_Mat6), _P(_D), _P(_D))
_rigid = _proto("pfam_rigid_matrix", _D, _V3, _P(_Mat3), _P(_Mat6))
_momentum = _proto("pfam_momentum", _P(_Mat6), _V3, _V3, _V3, _V3)
_nonlinear = _proto("pfam_nonlinear", _P(_Mat6), _V3, _V3, ctypes.c_uint, _V3, _V3)
_accel = _proto("pfam_accelerations", _P(_Mat6), _P(_Mat6), _V3, _V3, _V3, _V3, _V3,
                ctypes.c_uint, _V3, _V3)
_ellipsoid = _proto("pfam_ellipsoid_matrix", _V3, _D, _P(_Mat6))


# ---- errors and conversions ------------------------------------------------------

class PfamError(Exception):
    """A library call returned a status other than PFAM_OK.

    .status: the pfam_status code; .name: its name ("PFAM_EDOM"); .message:
    pfam_strerror's text; .function: the C function; .field: the canopy
    member at fault ("span", "chord", "thickness", "arc_radius",
    "arc_half_angle", "k_A", "k_B", "hstar"), or None when the failure is not
    a refused canopy; .detail: what is wrong with it, or None.
    """

    def __init__(self, status: int, function: str, field=None, detail=None):
        self.status = status
        self.name = _STATUS_NAMES.get(status, f"status {status}")
        self.message = _lib.pfam_strerror(status).decode()
        self.function = function
        self.field = field
        self.detail = detail
        if field is None:
            text = f"{function}: {self.name}: {self.message}"
        else:
            text = f"{function}: {self.name}: {field}: {detail or field} ({self.message})"
        super().__init__(text)


def _check(status, name):
    if status != PFAM_OK:
        raise PfamError(status, name)


def _num(v):
    """A number as it round-trips, without a trailing .0: 9, 0.15, nan."""
    text = repr(float(v))
    return text[:-2] if text.endswith(".0") else text


def _what_is_wrong(field, c):
    """The reason a canopy member is refused, in the terms of canopy.h."""
    value = getattr(c, field)
    if field == "hstar":
        return f"hstar = {value} is not one of {', '.join(repr(k) for k in _HSTAR)}"
    if not math.isfinite(value):
        return f"{field} = {_num(value)}"
    if field == "span" and value > 0.0:  # the span rule, b = 2 R sin(Theta) + t
        arc = 2.0 * c.arc_radius * math.sin(c.arc_half_angle) + c.thickness
        fit = f" = {arc:.4g}" if math.isfinite(arc) else ""
        return f"b = {_num(value)} does not fit 2 R sin(Theta) + t{fit} within {_SPAN_RTOL:.0%}"
    if field == "thickness" and value > c.chord > 0.0:
        return f"thickness = {_num(value)} is more than the chord, {_num(c.chord)}"
    if field == "arc_half_angle":
        return f"arc_half_angle = {_num(value)} is not in [0, pi/2]"
    if field == "arc_radius":
        return f"arc_radius = {_num(value)} is not " + (">= 0 for a flat wing"
                                                       if c.arc_half_angle == 0.0 else "> 0")
    return f"{field} = {_num(value)} is not > 0"


def _check_canopy_call(status, name, c):
    """Raises for a failed call on the canopy c (a _Canopy), naming the member
    at fault when pfam_canopy_check refuses it with the same status."""
    if status == PFAM_OK:
        return
    field = ctypes.c_char_p()
    if _canopy_check(ctypes.byref(c), ctypes.byref(field)) == status and field.value:
        name_of = field.value.decode()
        if name_of in dict(_Canopy._fields_):
            raise PfamError(status, name, name_of, _what_is_wrong(name_of, c))
    raise PfamError(status, name)


def _is_np(x):
    return _np is not None and isinstance(x, _np.ndarray)


def _vec3(v, what):
    try:
        vals = [float(x) for x in v]
    except TypeError as e:
        raise TypeError(f"{what} must be a sequence of 3 numbers") from e
    if len(vals) != 3:
        raise ValueError(f"{what} must have 3 components, got {len(vals)}")
    return _V3(*vals)


def _mat(A, n, cls, what):
    rows = A.tolist() if _is_np(A) else A
    if len(rows) != n or any(len(r) != n for r in rows):
        raise ValueError(f"{what} must be {n}x{n}")
    out = cls()
    for i in range(n):
        for j in range(n):
            out.m[i][j] = float(rows[i][j])
    return out


def _out6(M, like_np):
    rows = [[M.m[i][j] for j in range(6)] for i in range(6)]
    return _np.array(rows) if like_np else rows


def _out3(v, like_np):
    vals = [v[0], v[1], v[2]]
    return _np.array(vals) if like_np else tuple(vals)


# ---- the API ------------------------------------------------------------------------

@dataclass
class Canopy:
    """The canopy (pfam_canopy): lengths in any consistent unit, angle in radians."""
    span: float
    chord: float
    thickness: float
    arc_radius: float
    arc_half_angle: float
    k_A: float = 0.85
    k_B: float = 1.0
    hstar: str = "quarter-theta"

    def _c(self):
        if self.hstar not in _HSTAR:
            raise PfamError(PFAM_EINVAL, "Canopy", "hstar",
                            f"hstar = {self.hstar!r} is not one of "
                            f"{', '.join(repr(k) for k in _HSTAR)}")
        return _Canopy(float(self.span), float(self.chord), float(self.thickness),
                       float(self.arc_radius), float(self.arc_half_angle), float(self.k_A),
                       float(self.k_B), _HSTAR[self.hstar])


class Terms(NamedTuple):
    """The eight fundamental parameters, per unit density (pfam_terms)."""
    m: Tuple[float, float, float]
    I: Tuple[float, float, float]  # noqa: E741 - the paper's name
    a_pc: float
    a_rc: float

    def _c(self):
        return _Terms(_V3(*self.m), _V3(*self.I), float(self.a_pc), float(self.a_rc))


def _terms(fn, name, canopy):
    c, out = canopy._c(), _Terms()
    _check_canopy_call(fn(ctypes.byref(c), ctypes.byref(out)), name, c)
    return Terms(tuple(out.m), tuple(out.I), out.a_pc, out.a_rc)


def flat_terms(canopy: Canopy) -> Terms:
    """Flat-wing terms, Eqs. 34-39 (pfam_flat_terms)."""
    return _terms(_flat, "pfam_flat_terms", canopy)


def arched_terms(canopy: Canopy) -> Terms:
    """Arched-wing terms, Eqs. 43-55 (pfam_arched_terms)."""
    return _terms(_arched, "pfam_arched_terms", canopy)


def lissaman_brown_terms(canopy: Canopy) -> Terms:
    """The Lissaman-Brown (1993) terms (pfam_lissaman_brown_terms)."""
    return _terms(_lb, "pfam_lissaman_brown_terms", canopy)


def matrix(terms: Terms, rho: float, o: Sequence[float]):
    """A_o about O = o from the confluence point, times rho, Eqs. 25, 27 (pfam_matrix)."""
    A = _Mat6()
    _check(_matrix(ctypes.byref(terms._c()), float(rho), _vec3(o, "o"), ctypes.byref(A)),
           "pfam_matrix")
    return _out6(A, _is_np(o))


def translate(A, d: Sequence[float]):
    """Move a 6x6 generalized inertia from O to O + d (pfam_translate)."""
    Q = _Mat6()
    _check(_translate(ctypes.byref(_mat(A, 6, _Mat6, "A")), _vec3(d, "d"), ctypes.byref(Q)),
           "pfam_translate")
    return _out6(Q, _is_np(A))


def centres(A_c) -> Tuple[float, float]:
    """(a_pc, a_rc) from a matrix about the confluence point, Eqs. 56, 57 (pfam_centres)."""
    pc, rc = _D(), _D()
    _check(_centres(ctypes.byref(_mat(A_c, 6, _Mat6, "A_c")), ctypes.byref(pc),
                    ctypes.byref(rc)), "pfam_centres")
    return pc.value, rc.value


def rigid_matrix(mass: float, r_cg: Sequence[float], J_cg):
    """The real-mass inertia about O, Eq. 59 (pfam_rigid_matrix)."""
    A = _Mat6()
    _check(_rigid(float(mass), _vec3(r_cg, "r_cg"), ctypes.byref(_mat(J_cg, 3, _Mat3, "J_cg")),
                  ctypes.byref(A)), "pfam_rigid_matrix")
    return _out6(A, _is_np(J_cg))


def momentum(A, v: Sequence[float], w: Sequence[float]):
    """(p, h) = A [v; w], Eq. 26 (pfam_momentum)."""
    p, h = _V3(), _V3()
    _check(_momentum(ctypes.byref(_mat(A, 6, _Mat6, "A")), _vec3(v, "v"), _vec3(w, "w"), p, h),
           "pfam_momentum")
    return _out3(p, _is_np(A)), _out3(h, _is_np(A))


def nonlinear(A, v: Sequence[float], w: Sequence[float], omit_munk: bool = False):
    """Kirchhoff's (f, g) = (-w x p, -v x p - w x h) (pfam_nonlinear)."""
    f, g = _V3(), _V3()
    _check(_nonlinear(ctypes.byref(_mat(A, 6, _Mat6, "A")), _vec3(v, "v"), _vec3(w, "w"),
                      _OMIT_MUNK if omit_munk else 0, f, g), "pfam_nonlinear")
    return _out3(f, _is_np(A)), _out3(g, _is_np(A))


def accelerations(A_real, A_app, v, w, wind, f_ext, g_ext, omit_munk: bool = False):
    """Body-frame (dv/dt, dw/dt), Eq. 69 with wind (pfam_accelerations)."""
    dv, dw = _V3(), _V3()
    _check(_accel(ctypes.byref(_mat(A_real, 6, _Mat6, "A_real")),
                  ctypes.byref(_mat(A_app, 6, _Mat6, "A_app")), _vec3(v, "v"), _vec3(w, "w"),
                  _vec3(wind, "wind"), _vec3(f_ext, "f_ext"), _vec3(g_ext, "g_ext"),
                  _OMIT_MUNK if omit_munk else 0, dv, dw), "pfam_accelerations")
    like = _is_np(A_real) or _is_np(A_app)
    return _out3(dv, like), _out3(dw, like)


def ellipsoid_matrix(semi_axes: Sequence[float], rho: float):
    """The exact apparent mass of an ellipsoid (pfam_ellipsoid_matrix)."""
    A = _Mat6()
    _check(_ellipsoid(_vec3(semi_axes, "semi_axes"), float(rho), ctypes.byref(A)),
           "pfam_ellipsoid_matrix")
    return _out6(A, _is_np(semi_axes))


def version() -> str:
    """The version of the loaded library."""
    return _lib.pfam_version().decode()
