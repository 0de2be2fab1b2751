"""The functions the Python package and the MEX functions bind: one table.

generate.py reads it, checks every entry against its declaration in
include/parafoil_am/*.h (names, types and order of the arguments) and writes
the wrappers, docstrings, type stubs and help files from it and from the
headers' Doxygen contracts. Adding a core function that broadcasts is one
entry of CORE here, then `python3 src/bindings/generate.py`.

An entry names the C function and, for each C argument in order but the last
(the pfam_diag), its kind:

  inputs:   scalar (double), vec3 (const double x[3]), mat3 (const pfam_mat3 *),
            mat6 (const pfam_mat6 *), canopy (const pfam_canopy *),
            terms (const pfam_terms *), flags (unsigned: Python's omit_munk=,
            MATLAB's flags number)
  outputs:  out_scalar (double *), out_vec3 (double x[3]), out_mat6
            (pfam_mat6 *), out_terms (pfam_terms *), out_canopy (pfam_canopy *)

Arg(c_name, kind, py=..., default=..., mex_optional=...): py is the Python
keyword when it is not the C name (the MEX functions take the C names);
default is the Python default, as Python source, when the argument may be
left out; mex_optional says the MEX function may be called without it (0).

The panel module's functions are entries of PANEL: their Python wrappers are
written by hand in src/python/ext/pfam_module.c (meshes, options, the GIL),
and the table gives their C function, Python signature and the keywords'
words, so that their docstrings and stubs still come from the headers.
"""

from collections import namedtuple

Arg = namedtuple("Arg", "c_name kind py default mex_optional")
Arg.__new__.__defaults__ = (None, None, False)

Function = namedtuple("Function", "c_name py mex args py_returns py_note mex_note "
                      "mex_example py_example group contents")
Function.__new__.__defaults__ = (None, None, None, None, None, None, None)

FLAGS_PY = "omit_munk"  # Python's name of the flags: a truth value for PFAM_OMIT_MUNK


def fn(c_name, args, py=None, mex=None, **kw):
    """An entry: py and mex default to the C name without pfam_ and to the C
    name; pass py=False or mex=False to leave a binding out."""
    if py is None:
        py = c_name[len("pfam_"):]
    if mex is None:
        mex = c_name
    return Function(c_name, py or None, mex or None, tuple(args), **kw)


A = Arg

# The broadcasting functions of the core, in the order of help(parafoil_am)
# and Contents.m. group: the heading of Contents.m; contents: its one line.
CORE = [
    fn("pfam_canopy_make",
       [A("span", "scalar"), A("chord", "scalar"), A("thickness", "scalar"),
        A("arc_radius", "scalar"), A("arc_half_angle", "scalar"), A("out", "out_canopy")],
       py=False, group="Canopies", contents="a canopy struct with the paper's constants",
       mex_example="c = pfam_canopy_make(3, 1, 0.15, 2.5, 0.611);  % the paper's wing\n"
                   "t = pfam_arched_terms(c)"),
    fn("pfam_canopy_from_span_angle",
       [A("span", "scalar"), A("chord", "scalar"), A("thickness", "scalar"),
        A("arc_half_angle", "scalar"), A("out", "out_canopy")],
       py="canopy_from_span_angle", group="Canopies",
       contents="an arched canopy from b and Theta",
       py_example="Canopy.from_span_angle(3.0, 1.0, 0.15, 0.611)  # R = 2.484",
       mex_example="c = pfam_canopy_from_span_angle(3, 1, 0.15, 0.611)  % R = 2.484"),
    fn("pfam_canopy_from_span_radius",
       [A("span", "scalar"), A("chord", "scalar"), A("thickness", "scalar"),
        A("arc_radius", "scalar"), A("out", "out_canopy")],
       py="canopy_from_span_radius", group="Canopies",
       contents="an arched canopy from b and R"),
    fn("pfam_flat_terms", [A("c", "canopy", py="canopy"), A("out", "out_terms")],
       group="The eight terms (per unit density)", contents="flat wing, Eqs. 34-39"),
    fn("pfam_arched_terms", [A("c", "canopy", py="canopy"), A("out", "out_terms")],
       group="The eight terms (per unit density)", contents="arched wing, Eqs. 43-55",
       py_example="arched_terms(Canopy(3.0, 1.0, 0.15, 2.5, 0.611))  # Table 2",
       mex_example="t = pfam_arched_terms(pfam_canopy_make(3, 1, 0.15, 2.5, 0.611))\n"
                   "% t.m = [0.0479 0.222 1.77], t.I = [0.100 0.0693 0.0396],\n"
                   "% t.a_pc = 2.347, t.a_rc = 0.212 (Table 2)"),
    fn("pfam_lissaman_brown_terms", [A("c", "canopy", py="canopy"), A("out", "out_terms")],
       group="The eight terms (per unit density)", contents="Lissaman and Brown (1993)"),
    fn("pfam_corrected_terms", [A("c", "canopy", py="canopy"), A("out", "out_terms")],
       group="The eight terms (per unit density)",
       contents="arched wing x factors fitted to the panel method",
       py_example="corrected_terms(Canopy(3.0, 1.0, 0.15, 2.5, 0.611))",
       mex_example="t = pfam_corrected_terms(pfam_canopy_from_span_angle(3, 1, 0.15, 0.611))"),
    fn("pfam_matrix",
       [A("t", "terms", py="terms"), A("rho", "scalar"), A("o", "vec3"), A("A_o", "out_mat6")],
       group="6x6 matrices (x forward, y right, z down; state [v; w])",
       contents="apparent mass about any point, Eqs. 25, 27",
       py_example="matrix(arched_terms(Canopy(3.0, 1.0, 0.15, 2.5, 0.611)), 1.225, (0, 0, 0))",
       mex_example="A = pfam_matrix(pfam_arched_terms(pfam_canopy_make(3, 1, 0.15, 2.5, "
                   "0.611)), 1.225, [0 0 0])"),
    fn("pfam_translate", [A("A_o", "mat6", py="A"), A("d", "vec3"), A("A_q", "out_mat6")],
       group="6x6 matrices (x forward, y right, z down; state [v; w])",
       contents="move a 6x6 inertia to another point"),
    fn("pfam_centres",
       [A("A_c", "mat6"), A("a_pc", "out_scalar"), A("a_rc", "out_scalar")],
       group="6x6 matrices (x forward, y right, z down; state [v; w])",
       contents="pitch and roll centres, Eqs. 56, 57"),
    fn("pfam_ellipsoid_matrix",
       [A("semi_axes", "vec3"), A("rho", "scalar"), A("A", "out_mat6")],
       group="6x6 matrices (x forward, y right, z down; state [v; w])",
       contents="exact apparent mass of an ellipsoid"),
    fn("pfam_enclosed_air_matrix",
       [A("c", "canopy", py="canopy"), A("rho", "scalar"),
        A("o", "vec3", default="(0.0, 0.0, 0.0)"), A("A_o", "out_mat6")],
       group="6x6 matrices (x forward, y right, z down; state [v; w])",
       contents="the air inside the canopy (real mass)"),
    fn("pfam_rigid_matrix",
       [A("mass", "scalar"), A("r_cg", "vec3"), A("J_cg", "mat3"), A("A_o", "out_mat6")],
       group="6x6 matrices (x forward, y right, z down; state [v; w])",
       contents="real mass, Eq. 59"),
    fn("pfam_momentum",
       [A("A_o", "mat6", py="A"), A("v", "vec3"), A("w", "vec3"), A("p", "out_vec3"),
        A("h", "out_vec3")],
       group="Dynamics", contents="[p; h] = A [v; w], Eq. 26"),
    fn("pfam_nonlinear",
       [A("A_o", "mat6", py="A"), A("v", "vec3"), A("w", "vec3"),
        A("flags", "flags", py=FLAGS_PY, default="False", mex_optional=True),
        A("f", "out_vec3"), A("g", "out_vec3")],
       group="Dynamics", contents="velocity-product force and moment"),
    fn("pfam_accelerations",
       [A("A_real", "mat6"), A("A_app", "mat6"), A("v", "vec3"), A("w", "vec3"),
        A("wind", "vec3"), A("f_ext", "vec3"), A("g_ext", "vec3"),
        A("flags", "flags", py=FLAGS_PY, default="False", mex_optional=True),
        A("dv", "out_vec3"), A("dw", "out_vec3")],
       group="Dynamics", contents="dv/dt, dw/dt with real and apparent mass, Eq. 69",
       mex_example="A_real = pfam_rigid_matrix(9.24, [0 0 0], diag([8.29 7.49 1.12]));\n"
                   "t = pfam_arched_terms(pfam_canopy_from_span_angle(3, 1, 0.15, 0.611));\n"
                   "A_app = pfam_matrix(t, 1.225, [0 0 -0.0988]);\n"
                   "[dv, dw] = pfam_accelerations(A_real, A_app, [9 0 4], [0 0 0], ...\n"
                   "                              [0 0 0], [0 0 -80], [0 0 0], 1)"),
]

# Python's words for the arguments of the panel functions: their kinds are the
# binding's own (a mesh as arrays or a path, keywords mapped onto the options
# structs), so each Python keyword is described here, and the C function's
# contract (brief, body, statuses) still comes from its header.
MESH_ARGS = ("vertices, faces: the mesh, vertices a float array (V, 3) [length] and faces "
             "an integer array (F, 3) or (F, 4) of 0-based vertex indices (a negative 4th "
             "index makes a triangle), wound counter-clockwise seen from outside; or, with "
             "faces omitted, the path of a mesh file (OBJ or STL, told by content, read as "
             "read_mesh() does).")

Panel = namedtuple("Panel", "c_name py signature params returns note")

PANEL = [
    Panel("pfam_mesh_read_file", "read_mesh", "(path, unit=None, scale=None)",
          ["path: the file, a str, bytes or os.PathLike.",
           "unit: the length of the file's unit, one of 'm', 'cm', 'mm', 'in', 'ft' "
           "(pfam_length_unit), to read it in metres; scale: the same as a number, "
           "every coordinate multiplied by it (default 1). At most one of the two."],
          "(vertices (V, 3) float64, faces (F, 3) or (F, 4) int32, -1 in the 4th column "
          "of a triangle). The mesh is not checked further (check_mesh()).", None),
    Panel("pfam_mesh_write_file", "write_mesh", "(path, vertices, faces)",
          ["path: the file to write: binary STL when it ends in '.stl', else OBJ.",
           "vertices, faces: the mesh, as canopy_mesh() returns it."], "None.", None),
    Panel("pfam_mesh_check", "check_mesh", "(vertices, faces=None)",
          [MESH_ARGS], "None.",
          "Faces, vertices and components are numbered from 0 in the messages, as the "
          "arrays index them."),
    Panel("pfam_mesh_canopy", "canopy_mesh",
          "(canopy, panels=1920, n_around=None, n_span=None, n_tip=None, section=None, "
          "camber=None, camber_position=None)",
          ["canopy: a Canopy of plain numbers.",
           "panels: about this many panels (options.panels); n_around, n_span, n_tip: the "
           "three counts instead, each given one overriding panels' choice of it.",
           "section: 'ellipse' (the paper's, the default), 'naca4:MPXX' or 'clarky' "
           "(pfam_section_parse, as pfam-panel --section); a naca4 name's XX digits must be "
           "the canopy's t/c within 0.005. camber, camber_position: the mean line's maximum "
           "over the chord and where it is, over the section's own."],
          "(vertices (V, 3), faces (F, 4) with -1 for the triangles at the cap apexes), "
          "body axes from the confluence point [length].", None),
    Panel("pfam_mesh_ellipsoid", "ellipsoid_mesh",
          "(semi_axes, polar_axis=0, n_around=32, n_along=16)",
          ["semi_axes: a, b, c [length], one ellipsoid (3,)."],
          "(vertices, faces) as canopy_mesh().", None),
    Panel("pfam_mesh_air_matrix", "mesh_air_matrix",
          "(vertices, faces=None, rho=1.0, o=(0.0, 0.0, 0.0))",
          [MESH_ARGS, "rho: the density [mass/length^3]. o: the point O [length]."],
          "A_o, (6, 6).", None),
    Panel("pfam_panel_solve", "panel_solve",
          "(vertices, faces=None, ref=(0.0, 0.0, 0.0), density=1.0, symmetry=False, "
          "solver=None, exact_diameters=10.0, tolerance=1e-10, max_iterations=600, "
          "progress=None, method=None, far_tolerance=1e-5, threads=0, engine=None)",
          [MESH_ARGS,
           "ref: the reference point [length]. density: rho, > 0 [mass/length^3]. "
           "symmetry: use the plane y = 0 (options.symmetry).",
           "engine: 'auto' (the default), 'dense-gmres', 'dense-lu' or 'fast' "
           "(pfam_panel_engine). method='dense'|'fast'|'auto' and solver='gmres'|'lu' are "
           "the same choice in two words, mapped onto it: method 'dense' with solver "
           "'gmres' (or none) is 'dense-gmres', with 'lu' 'dense-lu'; 'fast' is 'fast' "
           "(with solver 'lu' refused, PFAM_EINVAL); solver alone picks the dense engine "
           "it names; give engine or method and solver, not both.",
           "exact_diameters, tolerance, max_iterations, far_tolerance, threads: the "
           "options of the same names. progress: a callable progress(stage, fraction), "
           "called with the GIL held; its first exception is raised when the solve ends."],
          "PanelResult(A, asymmetry, panels, unknowns, iterations, bytes, "
          "seconds_assembly, seconds_solve, seconds, size_ratio, method, engine): A (6, 6) "
          "about ref, symmetrised; method 'dense' or 'fast' and engine 'dense-gmres', "
          "'dense-lu' or 'fast', the engine that ran.",
          "The GIL is released while it solves; faces and vertices are numbered from 0 in "
          "the messages."),
    Panel("pfam_panel_richardson", "panel_richardson", "(A1, n1, A2, n2, p=1.0)",
          ["A1, n1: the coarse result (6, 6) and its panel count; A2, n2: the fine one; "
           "p: the order."], "the extrapolated (6, 6).", None),
]
