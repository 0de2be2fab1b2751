/*
 * The docstrings of parafoil_am._core's functions, as help() shows them. The
 * first line and "--" give the signature to inspect.signature(); the text
 * follows the contracts of the headers in include/parafoil_am.
 */
#ifndef PFAM_PY_DOCS_H
#define PFAM_PY_DOCS_H

#define DOC_FRAME                                                                                 \
  "Frame: body axes, x forward, y right, z down, origin at the confluence point\n"               \
  "of the suspension lines; state order [v; omega] (docs/conventions.md).\n"
#define DOC_BCAST                                                                                 \
  "Broadcasting: every argument may carry leading dimensions before its core\n"                  \
  "shape; they broadcast as numpy's do, and each result has the broadcast shape S\n"             \
  "followed by its own core shape. Each element is one call of the C function, so\n"             \
  "a batch equals the scalar calls bit for bit. An element the library refuses\n"               \
  "raises PfamError with its .index.\n"
#define DOC_TERMS_COMMON                                                                          \
  "canopy: a Canopy; its numeric members may be arrays of one broadcast shape S.\n"              \
  "Returns Terms(m, I, a_pc, a_rc), per unit air density: m (S + (3,)) = m11, m22,\n"            \
  "m33 [length^3]; I (S + (3,)) = I11 about the roll centre, I22 about the pitch\n"             \
  "centre, I33 [length^5]; a_pc, a_rc (S; floats for one canopy) = heights of the\n"             \
  "pitch and roll centres above the confluence point [length] (the centres are\n"               \
  "the points (0, 0, -a_pc) and (0, 0, -a_rc)).\n"                                              \
  "Raises PfamError naming the canopy member at fault (.field) and, in a batch,\n"              \
  "the first bad element (.index).\n"

#define DOC_FLAT_TERMS                                                                            \
  "flat_terms(canopy)\n--\n\n"                                                                   \
  "Flat-wing terms, Barrows (2002) Eqs. 34-39 (pfam_flat_terms).\n\n"                           \
  "m11 = k_A pi t^2 b/4, m22 = k_B pi t^2 c/4, m33 = AR/(1+AR) pi c^2 b/4,\n"                  \
  "I11 = 0.055 AR/(1+AR) b S^2, I22 = 0.0308 AR/(1+AR) c^3 S, I33 = 0.055 b^3 t^2;\n"          \
  "one centre at height R: a_pc = a_rc = arc_radius.\n\n" DOC_TERMS_COMMON

#define DOC_ARCHED_TERMS                                                                          \
  "arched_terms(canopy)\n--\n\n"                                                                 \
  "Arched-wing terms, Barrows (2002) Eqs. 43-55 (pfam_arched_terms).\n\n"                       \
  "a_pc = R sin(Theta)/Theta (Eq. 44), a_rc from Eq. 50, m11 .. I33 from Eqs. 51-55,\n"         \
  "built on the flat terms of the same canopy; Theta = 0 gives flat_terms exactly.\n"           \
  "Calibrated by the paper at AR = 3, t/c = 0.15, R/c = 2.5, Theta = 35 deg.\n\n"               \
  DOC_TERMS_COMMON "\nExample: arched_terms(Canopy(3.0, 1.0, 0.15, 2.5, 0.611)).\n"

#define DOC_LISSAMAN_BROWN_TERMS                                                                  \
  "lissaman_brown_terms(canopy)\n--\n\n"                                                         \
  "The Lissaman-Brown (1993) ellipsoid-based terms, for comparison\n"                           \
  "(pfam_lissaman_brown_terms); a single centre at the arc centroid.\n\n" DOC_TERMS_COMMON

#define DOC_CORRECTED_TERMS                                                                       \
  "corrected_terms(canopy)\n--\n\n"                                                              \
  "The corrected model (pfam_corrected_terms): Barrows' arched-wing terms (Eqs.\n"             \
  "43-55, with k_A = 0.85, k_B = 1 and h* = Theta/4) times factors fitted to\n"               \
  "the panel method over b/c in [2, 6], t/c in [0.08, 0.25] and Theta in [0, 60 deg];\n"      \
  "within that box every term is within 3% of the panel method and both centres\n"            \
  "within 1% of R on canopies left out of the fit (docs/accuracy.md). The\n"                  \
  "canopy's k_A, k_B and hstar are checked but not used.\n\n" DOC_TERMS_COMMON                 \
  "A canopy outside the box is refused, never extrapolated: PfamError PFAM_EDOM\n"            \
  "with .field 'span' (b/c), 'thickness' (t/c) or 'arc_half_angle' (Theta) and a\n"           \
  ".detail that gives the box.\n\n"                                                            \
  "Example: corrected_terms(Canopy(3.0, 1.0, 0.15, 2.5, 0.611)).\n"

#define DOC_MATRIX                                                                                \
  "matrix(terms, rho, o)\n--\n\n"                                                                \
  "The 6x6 apparent-mass matrix about the point O, Barrows (2002) Eqs. 25, 27\n"               \
  "(pfam_matrix).\n\n"                                                                           \
  "terms: Terms from arched_terms() and the like (m, I of core shape (3,); a_pc,\n"             \
  "  a_rc scalars), per unit density.\n"                                                        \
  "rho: air density, > 0 [mass/length^3] (kg/m^3 with lengths in m gives kg,\n"                 \
  "  kg m, kg m^2).\n"                                                                          \
  "o: O relative to the confluence point, body axes [length], core shape (3,).\n"              \
  "Returns A_o, shape S + (6, 6), rho times the matrix, exactly symmetric; rows\n"             \
  "and columns [u, v, w, p, q, r].\n"                                                           \
  "PfamError: PFAM_ENONFINITE for a NaN or infinite input, PFAM_EDOM for rho <= 0,\n"          \
  "m <= 0, I < 0 or an overflow.\n\n" DOC_FRAME DOC_BCAST

#define DOC_TRANSLATE                                                                             \
  "translate(A, d)\n--\n\n"                                                                      \
  "Move a 6x6 generalized inertia from the point O to Q = O + d (pfam_translate):\n"            \
  "A_q = T^T A_o T with T = [I, d^x; 0, I], for any matrix (apparent, rigid, panel).\n\n"       \
  "A: the matrix about O, core shape (6, 6). d: Q - O, body axes [length], (3,).\n"            \
  "Returns A_q, shape S + (6, 6).\n\n" DOC_FRAME DOC_BCAST

#define DOC_CENTRES                                                                               \
  "centres(A_c)\n--\n\n"                                                                         \
  "Heights of the pitch and roll centres above the confluence point from a matrix\n"           \
  "about it, Eqs. 56, 57: a_pc = -A15/A11, a_rc = A24/A22 (pfam_centres).\n\n"                  \
  "A_c: core shape (6, 6). Returns (a_pc, a_rc) [length], each of shape S (floats\n"          \
  "for one matrix). PFAM_EDOM when A11 <= 0 or A22 <= 0.\n\n" DOC_BCAST

#define DOC_RIGID_MATRIX                                                                          \
  "rigid_matrix(mass, r_cg, J_cg)\n--\n\n"                                                       \
  "The real-mass generalized inertia about O, Eq. 59 (pfam_rigid_matrix):\n"                    \
  "[m I, -m r^x; m r^x, J_cg - m r^x r^x].\n\n"                                                 \
  "mass: m > 0 [mass]. r_cg: the centre of mass relative to O, body axes [length],\n"          \
  "(3,). J_cg: the inertia about the centre of mass [mass length^2], (3, 3),\n"                \
  "symmetric (to 1e-12) and positive definite (PFAM_ENOTSPD otherwise).\n"                      \
  "Returns shape S + (6, 6).\n\n" DOC_FRAME DOC_BCAST

#define DOC_MOMENTUM                                                                              \
  "momentum(A, v, w)\n--\n\n"                                                                    \
  "Linear and angular momentum about O, Eq. 26: [p; h] = A [v; w] (pfam_momentum).\n\n"         \
  "A: (6, 6). v: velocity of O [length/time], (3,). w: angular velocity\n"                      \
  "[rad/time], (3,). Returns (p, h), each S + (3,).\n\n" DOC_FRAME DOC_BCAST

#define DOC_NONLINEAR                                                                             \
  "nonlinear(A, v, w, omit_munk=False)\n--\n\n"                                                  \
  "Kirchhoff's velocity-product force and moment, Eqs. 60-61 and 63-68 corrected\n"            \
  "(pfam_nonlinear): with [p; h] = A [v; w], f = -w x p and g = -v x p - w x h.\n\n"           \
  "A: (6, 6). v: velocity of O relative to the fluid the momenta belong to\n"                  \
  "[length/time], (3,). w: angular velocity [rad/time], (3,). omit_munk: true to add\n"        \
  "v x (A11 v) to g, removing the steady Munk moment (PFAM_OMIT_MUNK).\n"                       \
  "Returns (f, g), each S + (3,) [force], [force length].\n\n" DOC_FRAME DOC_BCAST

#define DOC_ACCELERATIONS                                                                         \
  "accelerations(A_real, A_app, v, w, wind, f_ext, g_ext, omit_munk=False)\n--\n\n"              \
  "Body-frame accelerations with real and apparent mass in a steady wind, Eq. 69\n"            \
  "corrected and generalized (pfam_accelerations): solves\n"                                    \
  "(A_real + A_app) [dv; dw] = [f_ext; g_ext] + nl(A_real; v, w)\n"                             \
  "    + nl(A_app; v - wind, w) - A_app [w x wind; 0]\n"                                        \
  "by a 6x6 L D L^T factorization (nl is nonlinear()).\n\n"                                     \
  "A_real: real-mass inertia about O (rigid_matrix() plus the enclosed air), (6, 6).\n"        \
  "A_app: apparent-mass inertia about O times density (matrix()), (6, 6).\n"                   \
  "v: inertial velocity of O [length/time]; w: angular velocity [rad/time];\n"                  \
  "wind: the air's velocity [length/time] (zeros for still air); f_ext: every other\n"         \
  "force [force]; g_ext: every other moment about O [force length]; each (3,), body\n"         \
  "axes at this instant. omit_munk applies to the apparent-mass terms only.\n"                  \
  "Returns (dv, dw), each S + (3,), as seen in the body frame [length/time^2],\n"              \
  "[rad/time^2]. PFAM_ENOTSPD when a matrix is not symmetric or the sum is not\n"              \
  "positive definite.\n\n" DOC_FRAME DOC_BCAST

#define DOC_ELLIPSOID_MATRIX                                                                      \
  "ellipsoid_matrix(semi_axes, rho)\n--\n\n"                                                     \
  "The exact apparent mass of an ellipsoid about its centre, Lamb sec. 373\n"                   \
  "(pfam_ellipsoid_matrix): rho diag(m11, m22, m33, Ix, Iy, Iz).\n\n"                           \
  "semi_axes: a, b, c > 0 along x, y, z [length], (3,). rho: density > 0.\n"                   \
  "Returns S + (6, 6).\n\n" DOC_BCAST

#define DOC_ENCLOSED_AIR_MATRIX                                                                   \
  "enclosed_air_matrix(canopy, rho, o=(0, 0, 0))\n\n"                                        \
  "The 6x6 rigid-body inertia about O of the air that fills the canopy's body\n"               \
  "(pfam_enclosed_air_matrix, parafoil_am/air.h): real mass, to add to\n"                       \
  "rigid_matrix()'s and give to accelerations() as A_real, never to the apparent\n"            \
  "mass. The body is the torus segment of elliptic sections (semi-axes c/2, t/2)\n"            \
  "along the arc, with half-ellipsoid caps; its mass is A[0, 0], its volume the\n"             \
  "mass over rho.\n\n"                                                                          \
  "canopy: a Canopy (members may be arrays). rho: density of the enclosed air > 0\n"           \
  "[mass/length^3]. o: O relative to the confluence point [length], (3,).\n"                   \
  "Returns S + (6, 6). PFAM_EDOM also when b <= t or the arc is tighter than t/2.\n\n"         \
  DOC_FRAME DOC_BCAST

#define DOC_MESH_ARGS                                                                             \
  "The mesh: vertices, float array (V, 3) [length], and faces, integer array (F, 3)\n"         \
  "or (F, 4) of 0-based vertex indices (a negative 4th index makes a triangle),\n"             \
  "wound counter-clockwise seen from outside; or, with faces omitted, the path of\n"           \
  "a mesh file, Wavefront OBJ or STL (read as read_mesh() does).\n"

#define DOC_PANEL_SOLVE                                                                           \
  "panel_solve(vertices, faces=None, ref=(0, 0, 0), density=1.0, symmetry=False,\n"             \
  "            solver='gmres', exact_diameters=10.0, tolerance=1e-10,\n"                        \
  "            max_iterations=600, progress=None, method='auto',\n"                            \
  "            far_tolerance=1e-5, threads=0)\n\n"                                              \
  "The potential-flow apparent-mass matrix of one or more closed bodies about the\n"           \
  "point ref, by the panel method (pfam_panel_solve, docs/panel.md).\n\n" DOC_MESH_ARGS        \
  "ref: the reference point in the mesh's frame [length]. density: fluid density\n"            \
  "> 0. symmetry: solve on half the mesh with the plane y = 0 (the mesh must be its\n"         \
  "own mirror image). solver: 'gmres' or 'lu'. exact_diameters: exact integrals out\n"         \
  "to this many panel diameters (>= 7, inf for all). tolerance: GMRES relative\n"              \
  "residual in (0, 1e-3]. max_iterations: 1 to 10^6. progress: optional callable\n"            \
  "progress(stage, fraction), called with the GIL held. method: 'dense' (the N x N\n"         \
  "matrix), 'fast' (a tree code, O(N) memory, GMRES only) or 'auto' (fast from\n"             \
  "2000 unknowns). far_tolerance: the fast method's far-field error in A relative\n"          \
  "to its largest entry, in [1e-7, 1e-2]. threads: the fast method's threads, 0 for\n"       \
  "one per processor.\n"                                                                        \
  "Returns PanelResult(A, asymmetry, panels, unknowns, iterations, bytes,\n"                    \
  "seconds_assembly, seconds_solve, seconds, size_ratio, method): A (6, 6)\n"                  \
  "symmetrised; method 'dense' or 'fast', the one that ran;\n"                                 \
  "asymmetry = max |A_ij - A_ji| / max |A_ij| before; bytes = peak memory.\n"                   \
  "The GIL is released while it solves. A mesh the checks refuse raises PfamError\n"           \
  "PFAM_EMESH whose .detail says why (the face, edge or component at fault).\n"

#define DOC_PANEL_RICHARDSON                                                                      \
  "panel_richardson(A1, n1, A2, n2, p=1.0)\n--\n\n"                                              \
  "Richardson extrapolation of two panel results to N -> infinity\n"                            \
  "(pfam_panel_richardson): (n2^p A2 - n1^p A1) / (n2^p - n1^p), with n1 <= 2 n2 / 3.\n"

#define DOC_MESH_AIR_MATRIX                                                                       \
  "mesh_air_matrix(vertices, faces=None, rho=1.0, o=(0, 0, 0))\n\n"                             \
  "The volume and 6x6 rigid-body inertia about o of a uniform material (the\n"                 \
  "enclosed air) filling a closed mesh (pfam_mesh_air_matrix), Eq. 59's form:\n"               \
  "with rho = 1, A[0, 0] is the volume. Real mass: never add it to the apparent\n"             \
  "mass.\n\n" DOC_MESH_ARGS "rho: density > 0 [mass/length^3]. o: the point O [length].\n"

#define DOC_READ_MESH                                                                             \
  "read_mesh(path)\n--\n\n"                                                                      \
  "Read a mesh file, told apart by its content, not its name (pfam_mesh_read):\n"              \
  "Wavefront OBJ ('v' and 'f' lines, faces of more than four vertices split into\n"            \
  "triangles) or STL, binary or ASCII, whose repeated vertices are welded (those\n"            \
  "within 2^-23 of the bounding box's largest side merge, triangles that collapse\n"          \
  "are dropped) and which must then be watertight. Numbers in the C locale.\n"                \
  "Returns (vertices (V, 3) float64, faces (F, 3) or (F, 4) int64, -1 in the 4th\n"           \
  "column of a triangle). The mesh is not checked further (check_mesh()).\n"                  \
  "PfamError with PFAM_EIO, PFAM_EMESH or PFAM_ENONFINITE and the line, triangle\n"          \
  "or open edge at fault in .detail.\n"

#define DOC_WRITE_MESH                                                                            \
  "write_mesh(path, vertices, faces)\n--\n\n"                                                    \
  "Write a mesh as Wavefront OBJ with 17 significant digits, atomically\n"                      \
  "(pfam_mesh_write_obj): read_mesh() gives the same doubles back.\n"

#define DOC_CHECK_MESH                                                                            \
  "check_mesh(vertices, faces=None)\n--\n\n"                                                     \
  "Check that a mesh bounds bodies that panel_solve() can solve (pfam_mesh_check):\n"          \
  "closed, manifold, consistently wound outward, no self-intersection, no body\n"              \
  "inside another. Returns None, or raises PfamError whose .detail says why.\n"

#define DOC_CANOPY_MESH                                                                           \
  "canopy_mesh(canopy, panels=1920, n_around=None, n_span=None, n_tip=None,\n"                    \
  "            section=None, camber=None, camber_position=None)\n--\n\n"                          \
  "The mesh of the canopy of Barrows (2002), Figs. 3-5 (pfam_mesh_canopy_section):\n"             \
  "its sections along the arc of radius (b - t)/(2 sin Theta), tip caps.\n"                       \
  "About `panels` panels as pfam-panel chooses them (n_around = n_span = 10 n_tip,\n"             \
  "1920 = 40 x 40 + 2 x 160, the paper's); n_around, n_span, n_tip override.\n"                   \
  "section: 'ellipse' (the paper's, the default), 'naca4:MPXX' or 'clarky', as\n"                 \
  "pfam-panel --section; t is the canopy's thickness, and a naca4 name's XX digits\n"             \
  "must be its t/c within 0.005. camber, camber_position: the mean line's maximum\n"              \
  "over the chord (0 to 0.2) and where it is (0.05 to 0.95, NACA mean line only),\n"              \
  "over the section's own.\n"                                                                     \
  "Coordinates: body axes from the confluence point [length]. Returns (vertices\n"                \
  "(V, 3), faces (F, 4) with -1 for the triangles at the cap apexes).\n"

#define DOC_ELLIPSOID_MESH                                                                        \
  "ellipsoid_mesh(semi_axes, polar_axis=0, n_around=32, n_along=16)\n--\n\n"                    \
  "The mesh of an ellipsoid centred at 0 (pfam_mesh_ellipsoid), about the polar\n"              \
  "axis 0 (x), 1 (y) or 2 (z). Returns (vertices, faces) as canopy_mesh().\n"

#define DOC_VERSION                                                                               \
  "version()\n--\n\nThe version of the compiled-in C library, \"MAJOR.MINOR.PATCH\".\n"

#endif /* PFAM_PY_DOCS_H */
