# Type stubs of parafoil_am. Shapes: S is the broadcast shape of the leading
# dimensions of the arguments; each function's docstring gives units and frames.
# Body axes: x forward, y right, z down, origin at the confluence point.
import os
from typing import Any, Callable, NamedTuple, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

_Float = Union[float, npt.NDArray[np.float64]]  # a float for one element, else shape S
_ArrayLike = npt.ArrayLike
_Path = Union[str, bytes, "os.PathLike[str]", "os.PathLike[bytes]"]

PFAM_OK: int
PFAM_EINVAL: int
PFAM_ENONFINITE: int
PFAM_EDOM: int
PFAM_ENOTSPD: int
PFAM_ENOMEM: int
PFAM_EMESH: int
PFAM_EIO: int
PFAM_ECONVERGE: int

class PfamError(Exception):
    status: int  # the pfam_status code
    name: str  # "PFAM_EDOM"
    message: str  # pfam_strerror's text
    function: str  # the C function, "pfam_arched_terms"
    field: Optional[str]  # the canopy member at fault, or None
    detail: Optional[str]  # what is wrong with it, or why a mesh or file is refused
    index: Optional[Tuple[int, ...]]  # the first bad element of a batch
    def __init__(self, status: int, function: str, field: Optional[str] = ...,
                 detail: Optional[str] = ..., index: Optional[Tuple[int, ...]] = ...) -> None: ...

class Canopy:
    span: _ArrayLike  # b, projected span with the tip caps [length]
    chord: _ArrayLike  # c [length]
    thickness: _ArrayLike  # t [length]
    arc_radius: _ArrayLike  # R, from the confluence point to the arc [length]
    arc_half_angle: _ArrayLike  # Theta in [0, pi/2] [rad]; 0 is a flat wing
    k_A: _ArrayLike  # 3-D correction of Eq. 34, 0.85
    k_B: _ArrayLike  # 3-D correction of Eq. 35, 1.0
    hstar: str  # "quarter-theta" or "arc"
    def __init__(self, span: _ArrayLike, chord: _ArrayLike, thickness: _ArrayLike,
                 arc_radius: _ArrayLike, arc_half_angle: _ArrayLike, k_A: _ArrayLike = ...,
                 k_B: _ArrayLike = ..., hstar: str = ...) -> None: ...
    @classmethod
    def from_span_angle(cls, span: _ArrayLike, chord: _ArrayLike, thickness: _ArrayLike,
                        arc_half_angle: _ArrayLike) -> "Canopy": ...
    @classmethod
    def from_span_radius(cls, span: _ArrayLike, chord: _ArrayLike, thickness: _ArrayLike,
                         arc_radius: _ArrayLike) -> "Canopy": ...

def canopy_from_span_angle(span: _ArrayLike, chord: _ArrayLike, thickness: _ArrayLike,
                           arc_half_angle: _ArrayLike) -> Canopy: ...
def canopy_from_span_radius(span: _ArrayLike, chord: _ArrayLike, thickness: _ArrayLike,
                            arc_radius: _ArrayLike) -> Canopy: ...

class Terms(NamedTuple):
    m: Any  # (m11, m22, m33) [length^3], shape S + (3,)
    I: Any  # (I11, I22, I33) [length^5], shape S + (3,)
    a_pc: Any  # pitch-centre height above the confluence point [length], shape S
    a_rc: Any  # roll-centre height [length], shape S

class PanelResult(NamedTuple):
    A: npt.NDArray[np.float64]  # (6, 6) about ref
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

def flat_terms(canopy: Canopy) -> Terms: ...
def arched_terms(canopy: Canopy) -> Terms: ...
def lissaman_brown_terms(canopy: Canopy) -> Terms: ...
def corrected_terms(canopy: Canopy) -> Terms: ...
def matrix(terms: Terms, rho: _ArrayLike, o: _ArrayLike) -> npt.NDArray[np.float64]: ...
def translate(A: _ArrayLike, d: _ArrayLike) -> npt.NDArray[np.float64]: ...
def centres(A_c: _ArrayLike) -> Tuple[_Float, _Float]: ...
def rigid_matrix(mass: _ArrayLike, r_cg: _ArrayLike,
                 J_cg: _ArrayLike) -> npt.NDArray[np.float64]: ...
def momentum(A: _ArrayLike, v: _ArrayLike,
             w: _ArrayLike) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
def nonlinear(A: _ArrayLike, v: _ArrayLike, w: _ArrayLike, omit_munk: bool = ...
              ) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
def accelerations(A_real: _ArrayLike, A_app: _ArrayLike, v: _ArrayLike, w: _ArrayLike,
                  wind: _ArrayLike, f_ext: _ArrayLike, g_ext: _ArrayLike,
                  omit_munk: bool = ...
                  ) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
def ellipsoid_matrix(semi_axes: _ArrayLike, rho: _ArrayLike) -> npt.NDArray[np.float64]: ...
def enclosed_air_matrix(canopy: Canopy, rho: _ArrayLike,
                        o: _ArrayLike = ...) -> npt.NDArray[np.float64]: ...

_Mesh = Tuple[npt.NDArray[np.float64], npt.NDArray[np.int_]]

def panel_solve(vertices: Union[_ArrayLike, _Path], faces: Optional[_ArrayLike] = ...,
                ref: _ArrayLike = ..., density: float = ..., symmetry: bool = ...,
                solver: str = ..., exact_diameters: float = ..., tolerance: float = ...,
                max_iterations: int = ...,
                progress: Optional[Callable[[str, float], Any]] = ...,
                method: str = ..., far_tolerance: float = ...,
                threads: int = ...) -> PanelResult: ...
def panel_richardson(A1: _ArrayLike, n1: float, A2: _ArrayLike, n2: float,
                     p: float = ...) -> npt.NDArray[np.float64]: ...
def canopy_mesh(canopy: Canopy, panels: int = ..., n_around: Optional[int] = ...,
                n_span: Optional[int] = ..., n_tip: Optional[int] = ...,
                section: Optional[str] = ..., camber: Optional[float] = ...,
                camber_position: Optional[float] = ...) -> _Mesh: ...
def ellipsoid_mesh(semi_axes: _ArrayLike, polar_axis: int = ..., n_around: int = ...,
                   n_along: int = ...) -> _Mesh: ...
def read_mesh(path: _Path) -> _Mesh: ...  # OBJ or STL, by content
def write_mesh(path: _Path, vertices: _ArrayLike, faces: _ArrayLike) -> None: ...
def check_mesh(vertices: Union[_ArrayLike, _Path], faces: Optional[_ArrayLike] = ...) -> None: ...
def mesh_air_matrix(vertices: Union[_ArrayLike, _Path], faces: Optional[_ArrayLike] = ...,
                    rho: float = ..., o: _ArrayLike = ...) -> npt.NDArray[np.float64]: ...
def version() -> str: ...
