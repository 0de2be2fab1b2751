/*
 * pfam-panel: the potential-flow apparent-mass matrix of a closed body by
 * the panel method of libparafoil_am_panel (the paper's VSAERO column).
 *
 *   pfam-panel --mesh FILE [--mesh-unit m|cm|mm|in|ft] [--mesh-axes frd|flu]
 *              [--ref X,Y,Z] [--density RHO] [--format text|json|csv|sdf]
 *     (FILE: Wavefront OBJ or STL, binary or ASCII, told apart by content;
 *     sdf needs --density, and with --mesh also --mesh-unit and --mesh-axes)
 *   pfam-panel --canopy [geometry flags of pfam-print] [--section S] [--camber F]
 *              [--camber-position P] --panels N [--write-mesh FILE]
 *   the engine: --engine auto|dense-gmres|dense-lu|fast, or the same choice
 *   as --method dense|fast|auto and --solver gmres|lu.
 *
 * A value or a mesh the library refuses is reported in its own words
 * (pfamp_fail: the diag's line), the mesh's faces and vertices numbered
 * from 1 as the files number them.
 *
 * Exit status: 0 success, 1 a bad mesh, a value the library rejects or an
 * output error, 2 a usage error.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <parafoil_am/panel.h>
#include <parafoil_am/parafoil_am.h>

#include "cli.h"
#include "failure.h"
#include "output.h"
#include "report.h"

#define PROG "pfam-panel"

/* The engines by the names --engine and the json's "engine" give them,
 * indexed by pfam_panel_engine. */
static const char *const engine_names[] = {"auto", "dense-gmres", "dense-lu", "fast"};

/* --method and --solver, the engine's choice in two words */
enum { METHOD_AUTO, METHOD_DENSE, METHOD_FAST };
enum { SOLVER_GMRES, SOLVER_LU };

typedef struct options {
  const char *mesh, *coarse, *write_mesh;
  int canopy, richardson, have_ref;
  size_t panels;
  pfamp_cli_format format;
  int mesh_axes;         /* 0: not given; 1: frd; 2: flu */
  const char *mesh_unit; /* --mesh-unit's name, or NULL: the file's own unit */
  double metres;         /* the unit's length in metres (pfam_length_unit), 1 without */
  char canopy_flag[64];  /* the first geometry flag given, or "" */
  int have_panels, have_density, have_tolerance, have_iterations, have_far, have_threads;
  int engine, method, solver; /* as given (pfam_panel_engine, METHOD_, SOLVER_), or -1 */
  pfamp_cli_canopy cc;        /* the flags; c below once the geometry rule is applied */
  pfam_canopy c;
  const char *section_spec;       /* --section, or NULL */
  double camber, camber_position; /* --camber, --camber-position */
  int have_camber, have_position; /* given */
  pfam_section section;           /* the section meshed, once resolved */
  double ref[3], density;
  pfam_panel_options po;
} options;

/* The air the mesh encloses (pfam_mesh_air_matrix): real mass, shown
 * beside the apparent mass at the same density. */
typedef struct air {
  pfam_status status;  /* PFAM_OK, or why there is none (the rest unset) */
  double volume, mass; /* length^3, mass */
  double G[3];         /* the centroid, mesh coordinates */
} air;

/* The body's bounding box, in the mesh's coordinates. */
typedef struct box {
  double lo[3], hi[3];
} box;

/* progress on stderr, once the run has taken more than a second */
typedef struct progress {
  double t0, last;
} progress;

/* A run: the options, the meshes and results, and what the reports show. */
typedef struct run {
  options o;
  pfam_mesh m, mc;               /* the mesh solved; the coarse one of --richardson */
  pfam_panel_result res, coarse; /* their results */
  pfam_mat6 Rx;                  /* the extrapolation of --richardson */
  const pfam_mat6 *A;            /* the matrix reported: res.A or Rx */
  int have_centres, have_param, unused_fast;
  double a_pc, a_rc; /* the centres, when have_centres */
  pfam_mat6 Ap;      /* the parametric model's matrix, when have_param */
  air e;
  box bb;
  progress prog;
} run;

/* ---- help ----------------------------------------------------------------- */

static const char help_input[] =
    "usage: " PROG " --mesh FILE [options]\n"
    "       " PROG " --canopy [geometry] [section] --panels N [--write-mesh FILE]\n"
    "                  [options]\n"
    "The potential-flow apparent-mass matrix of a closed body (panel method).\n"
    "\n"
    "input (one of):\n"
    "  --mesh FILE         a closed, outward-wound surface: Wavefront OBJ, or\n"
    "                      STL (binary or ASCII; its repeated vertices\n"
    "                      welded), told apart by content; - reads\n"
    "                      standard input\n"
    "  --mesh-unit U       m, cm, mm, in or ft: the unit of the file's\n"
    "                      coordinates (and of --ref), turned into metres\n"
    "                      as they are read: every length, mass and inertia\n"
    "                      printed is then SI. Without it they are in the\n"
    "                      file's own unit, which the reports say; sdf\n"
    "                      needs it with --mesh\n"
    "  --mesh-axes frd|flu the axes of the file's coordinates: frd (x\n"
    "                      forward, y right, z down, the library's body\n"
    "                      axes) or flu (x forward, y left, z up, Gazebo's\n"
    "                      link frame; z-up CAD is flu). The matrix, --ref\n"
    "                      and the air stay in the file's axes; the centres\n"
    "                      are heights with z down, and sdf turns frd into\n"
    "                      the link frame. Without it the centres take frd;\n"
    "                      sdf needs it with --mesh\n"
    "  --canopy            the canopy of Barrows (2002), Figs. 3-5, with:\n"
    "geometry (any consistent length unit):\n";

static const char help_canopy[] =
    "  An arched canopy is meshed on the arc its span and half-angle give,\n"
    "  R = (b - t)/(2 sin Theta): a --radius more than rounding from it is\n"
    "  replaced, with a warning, and every report shows the canopy solved.\n"
    "  --panels N          about N panels (the paper used 1920)   [1920]\n"
    "  --write-mesh FILE   also write the generated mesh: binary STL for a\n"
    "                      FILE ending in .stl, else OBJ\n"
    "section (with --canopy):\n"
    "  --section S         ellipse: the paper's; naca4:MPXX: NACA 4-digit, camber\n"
    "                      M% of the chord at P0%, XX% thick; clarky: the\n"
    "                      Clark Y, its own mean line, 11.7% thick  [ellipse]\n"
    "                      t is the section's maximum thickness: without\n"
    "                      --thickness, naca4's XX% or clarky's 11.7% of the\n"
    "                      chord; with it, --thickness, and naca4 digits more\n"
    "                      than 0.5% of the chord from it are refused\n"
    "  --camber F          the mean line's maximum over the chord, 0 to 0.2 (0:\n"
    "                      none): ellipse and naca4 the NACA mean line,\n"
    "                      clarky its own scaled        [the section's; 0]\n"
    "  --camber-position P where the NACA mean line's maximum is, over the\n"
    "                      chord, above 0.05 and below 0.95 (ellipse, naca4)\n"
    "                      [the section's; 0.5]\n"
    "reference point and density:\n"
    "  --ref X,Y,Z         reference point, in the mesh file's coordinates and\n"
    "                      unit (reports give it converted, in metres, with\n"
    "                      --mesh-unit); for --canopy the confluence point\n"
    "                      is the origin                         [0,0,0]\n"
    "  --density RHO       fluid density; sdf needs it given (in kg/m^3;\n"
    "                      sea-level air is 1.225)                [1]\n";

static const char help_method[] =
    "method:\n"
    "  --symmetry          use the plane y = 0 (mirror-symmetric meshes)\n"
    "  --engine E          how the system is formed and solved:\n"
    "                      dense-gmres: the N x N matrix, GMRES; dense-lu:\n"
    "                      the N x N matrix, LU; fast: a tree code with\n"
    "                      multipole expansions, O(N) memory, GMRES; auto:\n"
    "                      fast from 2000 unknowns, else dense-gmres [auto]\n"
    "  --method dense|fast|auto  --solver gmres|lu\n"
    "                      the same choice in two words, either or both (not\n"
    "                      with --engine): dense is dense-gmres, or dense-lu\n"
    "                      with --solver lu; fast is fast (GMRES only); auto\n"
    "                      is auto, or dense-lu with --solver lu\n"
    "                                                     [auto, gmres]\n"
    "  --exact-diameters D exact panel integrals out to D diameters, >= 7 [10]\n"
    "  --tolerance TOL     GMRES relative residual                [1e-10]\n"
    "  --max-iterations N  GMRES iterations before giving up      [600]\n"
    "                      (both refused with LU, which does not iterate:\n"
    "                      --engine dense-lu, --solver lu)\n"
    "  --far-tolerance E   fast: the far field's error in A, relative to\n"
    "                      its largest entry, 1e-7 to 1e-2         [1e-5]\n"
    "  --threads N         fast: threads, 0 for one per processor [0]\n"
    "                      (both refused with a dense engine: --engine\n"
    "                      dense-gmres or dense-lu, --method dense, --solver\n"
    "                      lu; with auto, a warning when dense runs)\n"
    "  --richardson        also solve a mesh of half the resolution and\n"
    "                      extrapolate (--canopy; with --mesh give --coarse)\n"
    "  --coarse FILE       the coarser mesh for --richardson with --mesh\n";

static const char help_output[] =
    "output:\n"
    "  --format text|json|csv|sdf                                 [text]\n"
    "                      text: a report; json: one object (its method is\n"
    "                      dense or fast, its engine the one that ran);\n"
    "                      csv: a header line and one data line, the\n"
    "                      columns source (canopy or mesh), panels,\n"
    "                      richardson (1 if A is extrapolated), density,\n"
    "                      ref_x, ref_y, ref_z, a_pc, a_rc (Eqs. 56-57,\n"
    "                      heights above the origin with z down; empty\n"
    "                      unless --ref is the origin, and when a centre\n"
    "                      is below it, which stderr explains; meaningful\n"
    "                      for a body with the canopy's symmetry), A11,\n"
    "                      A12, ..., A66 (row by row, 1-based), the\n"
    "                      enclosed air's air_volume, air_mass, air_x,\n"
    "                      air_y, air_z (its centroid), then length_unit\n"
    "                      (m; file: the mesh file's own; given: the\n"
    "                      geometry flags'), mesh_axes (frd, flu, or empty:\n"
    "                      not given), the body's bounding box box_min_x,\n"
    "                      box_min_y, box_min_z, box_max_x, box_max_y,\n"
    "                      box_max_z, and the canopy solved: span, chord,\n"
    "                      thickness, arc_radius, arc_half_angle (empty\n"
    "                      for --mesh); text and json show the air, the\n"
    "                      box and the canopy too (the air is real mass,\n"
    "                      at --density), and json lists the warnings;\n"
    "                      sdf: SDFormat's <fluid_added_mass> (1.10 and\n"
    "                      later) for a Gazebo link whose origin is --ref,\n"
    "                      in the link frame x forward, y left, z up, SI;\n"
    "                      a comment before it gives the density, the\n"
    "                      body's box and its enclosed air\n"
    "  --help\n"
    "\n"
    "Numbers in json, csv and sdf have 17 significant digits; docs/simulators.md\n"
    "shows how to use them. Progress goes to stderr for runs longer than a\n"
    "second. A value or mesh the library refuses is reported in its words, the\n"
    "faces and vertices of a mesh numbered from 1.\n"
    "Exit status: 0 success, 1 a bad mesh, a value the library rejects or an\n"
    "output error (the --write-mesh file is replaced only when written whole),\n"
    "2 a usage error.\n";

static void usage(FILE *f)
{
  fputs(help_input, f);
  fputs(pfamp_cli_canopy_help, f);
  fputs(help_canopy, f);
  fputs(help_method, f);
  fputs(help_output, f);
}

/* ---- messages ------------------------------------------------------------- */

static int usage_error(const char *fmt, const char *arg)
{
  return pfamp_cli_usage_line(PROG, fmt, arg);
}

/* A value of option opt that the library refused (pfam_length_unit,
 * pfam_section_parse): its line after "pfam-panel: OPT: ", then "; see
 * --help". Returns 2: a word that is none of the option's is a usage
 * error. */
static int usage_refused(const char *opt, const pfam_diag *d)
{
  char where[96];
  (void)snprintf(where, sizeof where, PROG ": %s", opt);
  (void)pfamp_fail(where, d, "see --help");
  return 2;
}

/* A refusal of the library about an input: "pfam-panel: NAME: " and its
 * line ("-" is standard input). Returns 1. */
static int refused_in(const char *name, const pfam_diag *d)
{
  char where[4200];
  (void)snprintf(where, sizeof where, PROG ": %s",
                 strcmp(name, "-") == 0 ? "standard input" : name);
  return pfamp_fail(where, d, NULL);
}

/* What the run said on stderr beside its progress (warnings and notes),
 * kept for json's "warnings". */
#define SAID_LEN (PFAM_DIAG_FIELD_LEN + 2 * PFAM_DIAG_MESSAGE_LEN)
static struct {
  char text[8][SAID_LEN];
  int n;
} said;

/* Prints "pfam-panel: " and the message on stderr, and keeps it. */
static void say(const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;
static void say(const char *fmt, ...)
{
  char msg[SAID_LEN];
  va_list ap;
  va_start(ap, fmt);
  /* clang-analyzer 14 misreads va_list (an array type on x86-64) as
   * uninitialised after va_start: a known false positive */
  (void)vsnprintf(msg, sizeof msg, fmt, ap); /* NOLINT(clang-analyzer-valist.Uninitialized) */
  va_end(ap);
  fprintf(stderr, PROG ": %s\n", msg);
  if (said.n < (int)(sizeof said.text / sizeof said.text[0]))
    memcpy(said.text[said.n++], msg, sizeof msg);
}

/* A failure the run goes on after, in the library's words as pfamp_warn
 * gives them ("what: FIELD: MESSAGE"), said and kept. */
static void say_refused(const char *what, const pfam_diag *d)
{
  if (d->field[0] != '\0')
    say("%s: %s: %s", what, d->field, d->message);
  else
    say("%s: %s", what, d->message);
}

/* ---- the command line ----------------------------------------------------- */

/* The value of option name that is one of n words: its index in names,
 * or -1 after the usage error ("NAME wants WANTS, got 'VAL'"). */
static int choice(const char *name, const char *val, const char *const *names, int n,
                  const char *wants)
{
  int k;
  for (k = 0; k < n; ++k)
    if (strcmp(val, names[k]) == 0)
      return k;
  {
    char fmt[160];
    (void)snprintf(fmt, sizeof fmt, "%s wants %s, got '%%s'", name, wants);
    (void)usage_error(fmt, val);
  }
  return -1;
}

/* A whole number from lo to hi (range, in words) for option name, into
 * *out; 0, or the usage error's status. */
static int whole(const char *name, const char *val, double lo, double hi, const char *range,
                 double *out)
{
  double x;
  if (!pfamp_cli_double(val, &x) || !(x >= lo && x <= hi) || x != floor(x)) {
    char fmt[160];
    (void)snprintf(fmt, sizeof fmt, "%s wants a whole number from %s, got '%%s'", name, range);
    return usage_error(fmt, val);
  }
  *out = x;
  return 0;
}

/* The options of the engine and its solver. Returns -1 if name is none of
 * them, else 0 or the exit status. */
static int method_flag(options *o, const char *name, const char *val)
{
  static const char *const methods[] = {"auto", "dense", "fast"};
  static const char *const solvers[] = {"gmres", "lu"};
  double x = 0.0;
  int rc = 0;
  if (strcmp(name, "--engine") == 0)
    rc =
        (o->engine = choice(name, val, engine_names, 4, "auto, dense-gmres, dense-lu or fast")) < 0;
  else if (strcmp(name, "--method") == 0)
    rc = (o->method = choice(name, val, methods, 3, "dense, fast or auto")) < 0;
  else if (strcmp(name, "--solver") == 0)
    rc = (o->solver = choice(name, val, solvers, 2, "gmres or lu")) < 0;
  else if (strcmp(name, "--exact-diameters") == 0) {
    if (!pfamp_cli_double(val, &o->po.exact_diameters))
      return pfamp_cli_bad_value(PROG, name, val);
  } else if (strcmp(name, "--max-iterations") == 0) {
    if ((rc = whole(name, val, 1, 1e6, "1 to 1e6", &x)) == 0)
      o->po.max_iterations = (int)x;
    o->have_iterations = 1;
  } else if (strcmp(name, "--far-tolerance") == 0) {
    if (!pfamp_cli_double(val, &o->po.far_tolerance))
      return pfamp_cli_bad_value(PROG, name, val);
    o->have_far = 1;
  } else if (strcmp(name, "--threads") == 0) {
    if ((rc = whole(name, val, 0, 1024, "0 to 1024", &x)) == 0)
      o->po.threads = (int)x;
    o->have_threads = 1;
  } else if (strcmp(name, "--tolerance") == 0) {
    if (!pfamp_cli_double(val, &o->po.tolerance))
      return pfamp_cli_bad_value(PROG, name, val);
    o->have_tolerance = 1;
  } else
    return -1;
  return rc != 0 ? 2 : 0;
}

/* The options of the input, the reference point, the density and the
 * output. Returns -1 if name is none of them, else 0 or the exit status. */
static int input_flag(options *o, const char *name, const char *val)
{
  double x = 0.0;
  if ((strcmp(name, "--mesh") == 0 || strcmp(name, "--coarse") == 0 ||
       strcmp(name, "--write-mesh") == 0) &&
      val[0] == '\0') /* else "pfam-panel: : PFAM_EIO: ..." */
    return pfamp_cli_usage_line(PROG,
                                strcmp(name, "--write-mesh") == 0
                                    ? "%s wants a file name"
                                    : "%s wants a file name, or - for standard input",
                                name);
  if (strcmp(name, "--mesh") == 0)
    o->mesh = val;
  else if (strcmp(name, "--coarse") == 0)
    o->coarse = val;
  else if (strcmp(name, "--write-mesh") == 0)
    o->write_mesh = val;
  else if (strcmp(name, "--section") == 0)
    o->section_spec = val;
  else if (strcmp(name, "--camber") == 0 || strcmp(name, "--camber-position") == 0) {
    if (!pfamp_cli_double(val, name[8] == '\0' ? &o->camber : &o->camber_position))
      return pfamp_cli_bad_value(PROG, name, val);
    *(name[8] == '\0' ? &o->have_camber : &o->have_position) = 1;
  } else if (strcmp(name, "--ref") == 0) {
    if (!pfamp_cli_vec3(val, o->ref))
      return usage_error("--ref wants X,Y,Z, got '%s'", val);
    o->have_ref = 1;
  } else if (strcmp(name, "--density") == 0) {
    if (!pfamp_cli_double(val, &o->density))
      return pfamp_cli_bad_value(PROG, name, val);
    o->have_density = 1;
  } else if (strcmp(name, "--panels") == 0) {
    if (whole(name, val, 16, 2e6, "16 to 2e6", &x) != 0)
      return 2;
    o->panels = (size_t)x;
    o->have_panels = 1;
  } else if (strcmp(name, "--format") == 0) {
    if (!pfamp_cli_format_parse(val, &o->format))
      return usage_error("--format wants text, json, csv or sdf, got '%s'", val);
  } else if (strcmp(name, "--mesh-axes") == 0) {
    static const char *const axes[] = {"frd", "flu"};
    const int k = choice(name, val, axes, 2, "frd or flu");
    if (k < 0)
      return 2;
    o->mesh_axes = k + 1;
  } else if (strcmp(name, "--mesh-unit") == 0) {
    pfam_diag d = {0};
    if (pfam_length_unit(val, &o->metres, &d) != PFAM_OK)
      return usage_refused(name, &d);
    o->mesh_unit = val;
  } else
    return -1;
  return 0;
}

/* The option of argument it: a switch, a geometry flag or one with a value.
 * Returns 0 or the exit status. */
static int parse_option(options *o, pfamp_cli *it)
{
  const char *val;
  int k;
  if (strcmp(it->name, "--canopy") == 0 || strcmp(it->name, "--symmetry") == 0 ||
      strcmp(it->name, "--richardson") == 0) {
    if (it->eq != NULL)
      return usage_error("option '%s' takes no value", it->name);
    *(it->name[2] == 'c' ? &o->canopy : it->name[2] == 's' ? &o->po.symmetry : &o->richardson) = 1;
    return 0;
  }
  val = pfamp_cli_value(it);
  if (val == NULL)
    return usage_error("option '%s' needs a value (or is unknown)", it->name);
  k = pfamp_cli_canopy_flag(it->name, val, &o->cc);
  if (k < 0)
    return pfamp_cli_bad_value(PROG, it->name, val);
  if (k > 0) {
    if (o->canopy_flag[0] == '\0')
      memcpy(o->canopy_flag, it->name, sizeof o->canopy_flag);
    return 0;
  }
  if ((k = input_flag(o, it->name, val)) < 0 && (k = method_flag(o, it->name, val)) < 0)
    return usage_error("unknown option '%s'", it->name);
  return k;
}

/* The inputs given together: one of --mesh and --canopy, and the options
 * that go with the one given. Returns 0 or the usage error's status. */
static int check_inputs(const options *o)
{
  if ((o->mesh != NULL) == (o->canopy != 0))
    return usage_error("%s", "give exactly one of --mesh FILE and --canopy");
  if (o->coarse != NULL && (o->mesh == NULL || !o->richardson))
    return usage_error("%s", "--coarse goes with --mesh and --richardson");
  if (o->mesh != NULL && o->richardson && o->coarse == NULL)
    return usage_error("%s", "--richardson with --mesh needs --coarse FILE");
  if (o->mesh != NULL && o->coarse != NULL && strcmp(o->mesh, "-") == 0 &&
      strcmp(o->coarse, "-") == 0)
    return usage_error("%s", "--mesh and --coarse cannot both read standard input");
  if (o->write_mesh != NULL && !o->canopy)
    return usage_error("%s", "--write-mesh goes with --canopy");
  if ((o->section_spec != NULL || o->have_camber || o->have_position) && !o->canopy)
    return usage_error("%s", "--section, --camber and --camber-position go with --canopy");
  /* options the chosen input would not use */
  if (o->mesh != NULL && o->canopy_flag[0] != '\0')
    return usage_error("%s goes with --canopy: a --mesh is solved as its file has it",
                       o->canopy_flag);
  if (o->mesh != NULL && o->have_panels)
    return usage_error("%s", "--panels goes with --canopy: a --mesh is solved as its file has it");
  if (o->mesh_axes != 0 && o->mesh == NULL)
    return usage_error("%s", "--mesh-axes goes with --mesh (a --canopy mesh is in the library's "
                             "body axes, x forward, y right, z down)");
  if (o->mesh_unit != NULL && o->mesh == NULL)
    return usage_error("%s", "--mesh-unit goes with --mesh (a --canopy's lengths are those of "
                             "its geometry flags)");
  return 0;
}

/* SDFormat is SI, in the link frame: a mesh file says neither its unit nor
 * which way is up, and no density is assumed. Returns 0 or the usage
 * error's status. */
static int check_sdf(const options *o)
{
  if (o->format == PFAMP_FORMAT_SDF && !o->have_density)
    return usage_error("%s", pfamp_report_density_needed);
  if (o->format == PFAMP_FORMAT_SDF && o->mesh != NULL && o->mesh_unit == NULL)
    return usage_error("%s", "--format sdf with --mesh needs --mesh-unit m|cm|mm|in|ft: "
                             "SDFormat is in metres, and a mesh file does not say its unit");
  if (o->format == PFAMP_FORMAT_SDF && o->mesh != NULL && o->mesh_axes == 0)
    return usage_error("%s", "--format sdf with --mesh needs --mesh-axes frd|flu: which way is "
                             "up in the file decides the signs in the link frame (z-up CAD is "
                             "flu)");
  return 0;
}

/* The engine, from --engine or from --method and --solver: auto and
 * gmres (the defaults) is auto; auto or dense with lu is dense-lu; dense
 * is dense-gmres; fast is fast, and refused with lu. Then the options the
 * engine would not use: GMRES's with LU, the fast engine's with a dense
 * one. Returns 0 or the usage error's status. */
static int resolve_engine(options *o)
{
  const int by_engine = o->engine >= 0;
  if (by_engine && (o->method >= 0 || o->solver >= 0))
    return usage_error("%s and --engine are one choice: give --engine, or --method and --solver",
                       o->method >= 0 ? "--method" : "--solver");
  if (o->method == METHOD_FAST && o->solver == SOLVER_LU)
    return usage_error("%s", "--solver lu goes with --method dense or auto: the fast method "
                             "solves with GMRES, and has no matrix to factor");
  if (by_engine)
    o->po.engine = (pfam_panel_engine)o->engine;
  else if (o->method == METHOD_FAST)
    o->po.engine = PFAM_ENGINE_FAST;
  else if (o->solver == SOLVER_LU)
    o->po.engine = PFAM_ENGINE_DENSE_LU;
  else
    o->po.engine = o->method == METHOD_DENSE ? PFAM_ENGINE_DENSE_GMRES : PFAM_ENGINE_AUTO;
  if (o->po.engine == PFAM_ENGINE_DENSE_LU && (o->have_tolerance || o->have_iterations))
    return usage_error(by_engine ? "%s goes with --engine auto, dense-gmres or fast: LU does not "
                                   "iterate"
                                 : "%s goes with --solver gmres: LU does not iterate",
                       o->have_tolerance ? "--tolerance" : "--max-iterations");
  if ((o->po.engine == PFAM_ENGINE_DENSE_LU || o->po.engine == PFAM_ENGINE_DENSE_GMRES) &&
      (o->have_far || o->have_threads))
    return usage_error(by_engine ? "%s goes with --engine fast or auto: the dense engines have "
                                   "no far field and run on one thread"
                                 : "%s goes with --method fast or auto: the dense method (the "
                                   "only one with --solver lu) has no far field and runs on one "
                                   "thread",
                       o->have_far ? "--far-tolerance" : "--threads");
  return 0;
}

/* Returns 0 to go on, or the exit status. */
static int parse_args(int argc, char **argv, options *o)
{
  pfamp_cli it;
  int r, rc;
  pfamp_cli_init(&it, argc, argv);
  while ((r = pfamp_cli_next(&it)) != 0) {
    if (r < 0)
      return pfamp_cli_bad_argument(PROG, &it);
    if (strcmp(it.name, "--help") == 0) {
      usage(stdout);
      exit(pfamp_output_stdout(PROG));
    }
    if ((rc = parse_option(o, &it)) != 0)
      return rc;
  }
  if ((rc = check_inputs(o)) != 0 || (rc = resolve_engine(o)) != 0)
    return rc;
  return check_sdf(o);
}

/* ---- the canopy ------------------------------------------------------------ */

/* The radius of the arc pfam_mesh_canopy() meshes: the one that makes the
 * mesh b wide (R itself when the span fits the arc exactly); R for a flat
 * wing, whose centroid it places. */
static double mesh_arc_radius(const pfam_canopy *c)
{
  return c->arc_half_angle > 0.0 ? (0.5 * c->span - 0.5 * c->thickness) / sin(c->arc_half_angle)
                                 : c->arc_radius;
}

static const char *section_name(pfam_section_kind k)
{
  return k == PFAM_SECTION_NACA4 ? "naca4" : k == PFAM_SECTION_CLARKY ? "clarky" : "ellipse";
}

/* The section from --section, --camber and --camber-position, and the
 * thickness rule: a section's thickness ratio (naca4's digits, clarky's
 * 0.117) is t/c when --thickness is not given; when it is, --thickness
 * stands and naca4 digits more than 0.005 from t/c are a usage error.
 * Before the span rule, which t enters. Returns 0 or the exit status. */
static int resolve_section(options *o)
{
  pfam_section s = pfam_section_ellipse();
  double tr = 0.0;
  if (o->section_spec != NULL) {
    pfam_diag d = {0};
    if (pfam_section_parse(o->section_spec, &s, &tr, &d) != PFAM_OK)
      return usage_refused("--section", &d);
  }
  if (o->have_position && s.kind == PFAM_SECTION_CLARKY)
    return usage_error("%s", "--camber-position goes with the NACA mean line (the ellipse and "
                             "naca4 sections): the Clark Y has its own");
  if (o->have_camber)
    s.camber = o->camber;
  if (o->have_position)
    s.camber_position = o->camber_position;
  if (tr > 0.0) {
    pfam_canopy *c = &o->cc.c;
    if (!o->cc.thickness) {
      c->thickness = tr * c->chord;
    } else if (s.kind == PFAM_SECTION_NACA4 &&
               fabs(tr - c->thickness / c->chord) > 0.005 + 1e-12) { /* as wide either side */
      char msg[512];
      (void)snprintf(msg, sizeof msg,
                     "--section %s is %g%% thick, but --thickness %g on --chord %g is %g%%: give "
                     "digits that match, or leave --thickness out to take the digits'",
                     o->section_spec, 100.0 * tr, c->thickness, c->chord,
                     100.0 * c->thickness / c->chord);
      return usage_error("%s", msg);
    }
  }
  o->section = s;
  return 0;
}

/* The canopy solved. pfam_mesh_canopy() meshes an arched canopy on the
 * arc that spans b with its half-angle, R = (b - t)/(2 sin Theta): when
 * the flags gave another R (all three of --span, --radius and
 * --half-angle, which may be 5% apart), that is the canopy every report
 * echoes and the parametric model is compared on, and stderr says so. R
 * derived from two of them is that one to rounding (1e-9), and stays. */
static void solved_canopy(options *o)
{
  const double R = o->c.arc_radius, Rm = mesh_arc_radius(&o->c);
  int digits = 4;
  char a[32], g[32];
  if (!(o->c.arc_half_angle > 0.0) || !isfinite(Rm) || !(Rm > 0.0) || !isfinite(R) ||
      fabs(Rm - R) <= 1e-9 * fabs(R))
    return; /* a flat wing, equal to rounding, or a canopy the library refuses */
  do {      /* as few digits as tell them apart */
    (void)snprintf(a, sizeof a, "%.*g", digits, Rm);
    (void)snprintf(g, sizeof g, "%.*g", digits, R);
  } while (strcmp(a, g) == 0 && ++digits < 17);
  say("warning: R = %s from b and Theta (%s given): the canopy is meshed on the arc that spans "
      "b, and every report shows that one",
      a, g);
  o->c.arc_radius = Rm;
}

/* The options from the command line, the section and the canopy resolved,
 * --ref in metres with --mesh-unit. Returns 0 to go on, or the exit
 * status. */
static int setup(int argc, char **argv, options *o)
{
  pfam_diag d = {0};
  int rc, i;
  memset(o, 0, sizeof *o);
  if (pfam_panel_options_init(&o->po, sizeof o->po, &d) != PFAM_OK)
    return pfamp_fail(PROG, &d, NULL);
  pfamp_cli_canopy_init(&o->cc);
  o->density = 1.0;
  o->panels = 1920;
  o->metres = 1.0;
  o->engine = o->method = o->solver = -1;
  if ((rc = parse_args(argc, argv, o)) != 0 || (rc = resolve_section(o)) != 0 ||
      (rc = pfamp_cli_canopy_finish(PROG, &o->cc)) != 0)
    return rc;
  o->c = o->cc.c;
  if (o->canopy)
    solved_canopy(o);
  for (i = 0; i < 3; ++i) /* --ref is in the file's unit, as its coordinates */
    o->ref[i] *= o->metres;
  return 0;
}

/* ---- the meshes ------------------------------------------------------------ */

/* The canopy's coarse mesh for --richardson: half the resolution of the
 * fine mesh m each way. m was made from options.panels, so its counts are
 * read off it (mesh_shapes.h): n_span = n_around, the apex of each cap a
 * fan of n_around triangles, and n_around (n_span + 2 n_tip) faces in all.
 * The halves are rounded up to even, the rings to at least 1, within the
 * generator's limits. Returns 0 or the exit status. */
static int coarse_canopy(const options *o, const pfam_mesh *m, pfam_canopy_mesh_options *mo,
                         pfam_mesh *mc)
{
  pfam_diag d = {0};
  size_t i, tri = 0, na, nt, ca;
  for (i = 0; i < m->nf; ++i)
    tri += m->f[i][3] < 0;
  na = tri / 2;
  nt = na > 0 ? (m->nf / na - na) / 2 : 0;
  ca = na / 2 + (na / 2) % 2;
  if (ca < 8)
    return usage_error("%s", "--richardson needs --panels of about 300 or more (a coarser "
                             "mesh of half the resolution)");
  mo->panels = 0;
  mo->n_around = mo->n_span = ca;
  mo->n_tip = nt / 2 > 0 ? nt / 2 : 1;
  d.index_base = 1;
  if (pfam_mesh_canopy(&o->c, mo, mc, &d) != PFAM_OK)
    return refused_in("coarse canopy mesh", &d);
  return 0;
}

/* The canopy's mesh of about --panels panels in its section, the coarse one
 * of --richardson, and the --write-mesh file (written to a temporary and
 * renamed by the library: a failure leaves no partial file, and an older
 * one intact). Returns 0 or the exit status. */
static int canopy_meshes(const options *o, pfam_mesh *m, pfam_mesh *mc)
{
  pfam_canopy_mesh_options mo;
  pfam_diag d = {0};
  int rc;
  d.index_base = 1;
  if (pfam_canopy_mesh_options_init(&mo, sizeof mo, &d) != PFAM_OK)
    return pfamp_fail(PROG, &d, NULL);
  mo.section = o->section;
  mo.panels = o->panels;
  if (pfam_mesh_canopy(&o->c, &mo, m, &d) != PFAM_OK)
    return pfamp_fail(PROG, &d, NULL);
  if (o->richardson && (rc = coarse_canopy(o, m, &mo, mc)) != 0)
    return rc;
  if (o->write_mesh != NULL &&
      pfam_mesh_write_file(m, o->write_mesh, PFAM_MESH_AUTO, &d) != PFAM_OK)
    return pfamp_fail(PROG, &d, NULL);
  return 0;
}

/* A mesh from a file, or from standard input for "-", OBJ or STL by its
 * content, in metres with --mesh-unit (the reader's scale); the reader's
 * note (the STL triangles it dropped) said. Returns 0 or the exit status. */
static int read_mesh(const options *o, const char *path, pfam_mesh *m)
{
  pfam_mesh_read_options ro;
  pfam_mesh_read_info info;
  pfam_diag d = {0};
  const int in = strcmp(path, "-") == 0;
  pfam_status s;
  d.index_base = 1;
  if (pfam_mesh_read_options_init(&ro, sizeof ro, &d) != PFAM_OK)
    return pfamp_fail(PROG, &d, NULL);
  ro.scale = o->metres;
  memset(&info, 0, sizeof info);
  info.size = sizeof info;
  s = in ? pfam_mesh_read_stream(stdin, "standard input", &ro, m, &info, &d)
         : pfam_mesh_read_file(path, &ro, m, &info, &d);
  if (s != PFAM_OK)
    return refused_in(path, &d);
  if (info.note[0] != '\0')
    say("note: %s: %s", in ? "standard input" : path, info.note);
  return 0;
}

/* ---- the solves ------------------------------------------------------------- */

static double now(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void on_progress(void *ctx, const char *stage, double f)
{
  progress *p = (progress *)ctx;
  const double t = now();
  if (t - p->t0 > 1.0 && t - p->last > 0.5) {
    fprintf(stderr, PROG ": %s %3.0f%% (%.1f s)\n", stage, 100.0 * f, t - p->t0);
    p->last = t;
  }
}

/* One mesh solved, its failure reported with the name of its input.
 * Returns 0 or the exit status. */
static int solve_mesh(const options *o, const pfam_mesh *m, const char *name,
                      pfam_panel_result *res)
{
  pfam_diag d = {0};
  d.index_base = 1;
  if (pfam_panel_result_init(res, sizeof *res, &d) != PFAM_OK)
    return pfamp_fail(PROG, &d, NULL);
  if (pfam_panel_solve(m, o->ref, o->density, &o->po, res, &d) != PFAM_OK)
    return refused_in(name, &d);
  return 0;
}

/* The mesh solved, and with --richardson the coarse one and the
 * extrapolation (error O(1/N)). Returns 0 or the exit status. */
static int solve_meshes(run *r)
{
  const options *o = &r->o;
  pfam_diag d = {0};
  int rc;
  if ((rc = solve_mesh(o, &r->m, o->mesh != NULL ? o->mesh : "canopy", &r->res)) != 0)
    return rc;
  r->A = &r->res.A;
  if (!o->richardson)
    return 0;
  if ((rc = solve_mesh(o, &r->mc, o->coarse != NULL ? o->coarse : "coarse canopy", &r->coarse)) !=
      0)
    return rc;
  if (pfam_panel_richardson(&r->coarse.A, (double)r->coarse.panels, &r->res.A,
                            (double)r->res.panels, 1.0, &r->Rx, &d) != PFAM_OK)
    return pfamp_fail(PROG ": Richardson extrapolation", &d, NULL);
  r->A = &r->Rx;
  return 0;
}

static box mesh_box(const pfam_mesh *m)
{
  box b;
  size_t i;
  int j;
  for (j = 0; j < 3; ++j)
    b.lo[j] = b.hi[j] = m->nv > 0 ? m->v[0][j] : 0.0;
  for (i = 1; i < m->nv; ++i)
    for (j = 0; j < 3; ++j) {
      b.lo[j] = fmin(b.lo[j], m->v[i][j]);
      b.hi[j] = fmax(b.hi[j], m->v[i][j]);
    }
  return b;
}

/* The centres of Eqs. 56-57, heights above the origin with z down, from
 * the matrix turned into the library's axes (frd) when the mesh's are flu
 * (pfamp_report_link_frame's turn is its own inverse). Only about the
 * origin. A canopy's centres are above its confluence point: a centre
 * below the origin (by more than 1e-6 of the body's size, beyond rounding)
 * says the body is upside down in the axes read (the paper's wing in 240
 * panels, z up, read as frd: a_pc = -2.36), and is left out with a
 * warning. Returns 1 with a_pc and a_rc set when they are printed. */
static int centres(const options *o, const pfam_mat6 *A, const box *b, double *a_pc, double *a_rc)
{
  pfam_mat6 F;
  double pc, rc, size = 0.0;
  int j;
  if (o->ref[0] != 0.0 || o->ref[1] != 0.0 || o->ref[2] != 0.0)
    return 0;
  if (o->mesh_axes == 2)
    pfamp_report_link_frame(A, &F);
  else
    F = *A;
  if (pfam_centres(&F, &pc, &rc, NULL) != PFAM_OK)
    return 0; /* none for this matrix: left out, as about another point */
  for (j = 0; j < 3; ++j)
    size = fmax(size, b->hi[j] - b->lo[j]);
  if (pc < -1e-6 * size || rc < -1e-6 * size) {
    say("warning: no centres: a_pc = %.6g and a_rc = %.6g would be below the origin (heights "
        "with z down), where a canopy's are above its confluence point: %s",
        pc, rc,
        o->canopy           ? "this body is not the canopy's shape"
        : o->mesh_axes == 0 ? "the mesh is upside down as frd; a z-up mesh wants --mesh-axes flu"
                            : "check --mesh-axes, and that the origin is the confluence point");
    return 0;
  }
  *a_pc = pc + 0.0; /* no "-0" printed */
  *a_rc = rc + 0.0;
  return 1;
}

/* The mesh's enclosed air at the density of the apparent mass; the volume
 * and centroid from the air of unit density, so that no density
 * underflows them. Returns the status, with d filled on failure. */
static pfam_status mesh_air(const pfam_mesh *m, double rho, air *e, pfam_diag *d)
{
  static const double c[3] = {0.0, 0.0, 0.0};
  pfam_mat6 A;
  const pfam_status s = pfam_mesh_air_matrix(m, 1.0, c, &A, d);
  if (s != PFAM_OK)
    return s;
  e->volume = A.m[0][0];
  e->mass = rho * e->volume;
  e->G[0] = A.m[1][5] / e->volume + 0.0; /* A = [V I, -V G^x; V G^x, J] (panel.h) */
  e->G[1] = -A.m[0][5] / e->volume + 0.0;
  e->G[2] = A.m[0][4] / e->volume + 0.0;
  if (!isfinite(e->mass))
    return pfam_diag_fail(d, PFAM_EDOM, "density",
                          "the enclosed air's mass, density %g x volume %g, overflows", rho,
                          e->volume);
  return PFAM_OK;
}

/* What the reports show beside the matrix, and the warnings: a mesh coarse
 * somewhere, the fast engine's options unused, the centres, the parametric
 * model (--canopy) and the enclosed air, each left out with the reason
 * said when the library refuses it (the matrix stands). */
static void derive(run *r)
{
  const options *o = &r->o;
  pfam_diag d = {0};
  /* the matrix is right for the mesh, but the mesh is coarse somewhere */
  if (r->res.size_ratio > 8.0)
    say("warning: the largest panel is %.3g times the median one; the error is that of the "
        "largest panels, not about 8/N: refine the mesh where they are",
        r->res.size_ratio);
  /* auto chose dense: the fast engine's options went unused */
  r->unused_fast = r->res.engine != PFAM_ENGINE_FAST && (o->have_far || o->have_threads);
  if (r->unused_fast)
    say("warning: %s not used: %s for %zu unknowns (the fast one runs from %d)",
        o->have_far && o->have_threads ? "--far-tolerance and --threads"
        : o->have_far                  ? "--far-tolerance"
                                       : "--threads",
        o->engine >= 0 ? "--engine auto chose the dense-gmres engine"
                       : "--method auto chose the dense method",
        r->res.unknowns, PFAM_PANEL_FAST_FROM);
  r->bb = mesh_box(&r->m);
  r->have_centres = centres(o, r->A, &r->bb, &r->a_pc, &r->a_rc);
  if (o->canopy) {
    pfam_terms param;
    r->have_param = pfam_arched_terms(&o->c, &param, &d) == PFAM_OK &&
                    pfam_matrix(&param, o->density, o->ref, &r->Ap, &d) == PFAM_OK;
    if (!r->have_param) /* say why the comparison is missing */
      say_refused("no parametric comparison", &d);
  }
  d.index_base = 1;
  r->e.status = mesh_air(&r->m, o->density, &r->e, &d);
  if (r->e.status != PFAM_OK) /* the matrix stands; say why the air is missing */
    say_refused("no enclosed air", &d);
}

/* ---- the reports ------------------------------------------------------------ */

/* The unit of every length printed: "m" (a --mesh with --mesh-unit),
 * "file" (a --mesh without: the file's own) or "given" (the --canopy
 * flags'). */
static const char *length_unit(const options *o)
{
  return o->canopy ? "given" : o->mesh_unit != NULL ? "m" : "file";
}

static const char *axes_name(int axes)
{
  return axes == 2 ? "flu" : axes == 1 ? "frd" : "";
}

/* the unit of the lengths, for the text report */
static const char *unit_text(const options *o)
{
  static char buf[96];
  if (o->canopy)
    return "in the unit of the geometry flags";
  if (o->mesh_unit == NULL)
    return "in the mesh file's own unit (--mesh-unit turns them into metres)";
  (void)snprintf(buf, sizeof buf, "in m (the file's %s, turned into metres)", o->mesh_unit);
  return buf;
}

static void print_matrix_text(const char *title, const pfam_mat6 *A)
{
  printf("%s\n", title);
  pfamp_report_matrix_text(A);
}

/* One header line and one data line (the columns are listed in --help). */
static void print_csv(const run *r)
{
  const options *o = &r->o;
  const double v[] = {o->density, o->ref[0], o->ref[1], o->ref[2]};
  const double x[] = {r->e.volume, r->e.mass, r->e.G[0], r->e.G[1], r->e.G[2]};
  const double k[] = {o->c.span, o->c.chord, o->c.thickness, o->c.arc_radius, o->c.arc_half_angle};
  size_t i;
  printf("source,panels,richardson,density,ref_x,ref_y,ref_z,a_pc,a_rc");
  pfamp_report_matrix_csv_header();
  printf(",air_volume,air_mass,air_x,air_y,air_z");
  printf(",length_unit,mesh_axes,box_min_x,box_min_y,box_min_z,box_max_x,box_max_y,box_max_z,"
         "span,chord,thickness,arc_radius,arc_half_angle");
  printf("\n%s,%zu,%d", o->canopy ? "canopy" : "mesh", r->res.panels, o->richardson ? 1 : 0);
  for (i = 0; i < sizeof v / sizeof v[0]; ++i) {
    printf(",");
    pfamp_report_number(v[i]);
  }
  printf(",");
  if (r->have_centres) {
    pfamp_report_number(r->a_pc);
    printf(",");
    pfamp_report_number(r->a_rc);
  } else {
    printf(",");
  }
  pfamp_report_matrix_csv(r->A);
  for (i = 0; i < sizeof x / sizeof x[0]; ++i) {
    printf(",");
    if (r->e.status == PFAM_OK) /* empty fields when there is none */
      pfamp_report_number(x[i]);
  }
  printf(",%s,%s", length_unit(o), o->canopy ? "frd" : axes_name(o->mesh_axes));
  for (i = 0; i < 6; ++i) {
    printf(",");
    pfamp_report_number(i < 3 ? r->bb.lo[i] : r->bb.hi[i - 3]);
  }
  for (i = 0; i < sizeof k / sizeof k[0]; ++i) {
    printf(",");
    if (o->canopy)
      pfamp_report_number(k[i]);
  }
  printf("\n");
}

/* SDFormat's <fluid_added_mass>, after a comment that says what it is (no
 * "--" inside it, which XML forbids in a comment, so no flag is named);
 * the mesh's path is left out of the comment for that reason. Lengths are
 * metres: the sdf format needs --mesh-unit with --mesh, and takes the
 * --canopy flags as metres. */
static void print_sdf(const run *r)
{
  const options *o = &r->o;
  const box *b = &r->bb;
  const air *e = &r->e;
  pfam_mat6 L;
  const int flu = o->mesh_axes == 2;
  const double s = flu ? 1.0 : -1.0; /* y and z into the link frame */
  double lo[3], hi[3];
  int j;
  if (flu)
    L = *r->A;
  else
    pfamp_report_link_frame(r->A, &L);
  for (j = 0; j < 3; ++j) { /* the box from the link origin, in the link frame */
    const double a = b->lo[j] - o->ref[j], z = b->hi[j] - o->ref[j];
    lo[j] = (j == 0 || s > 0.0 ? a : -z) + 0.0;
    hi[j] = (j == 0 || s > 0.0 ? z : -a) + 0.0;
  }
  printf("<!-- parafoil_am %s, pfam-panel: panel method, %s, %zu panels%s,\n", pfam_version(),
         o->canopy ? "the canopy of Barrows (2002)" : "a mesh", r->res.panels,
         o->richardson ? " (Richardson-extrapolated)" : "");
  printf("     density %.9g kg/m^3. About (%.9g, %.9g, %.9g) m in %s\n", o->density,
         o->ref[0] + 0.0, o->ref[1] + 0.0, o->ref[2] + 0.0,
         o->canopy ? "body axes from the confluence point" : "the mesh's coordinates");
  printf("     (%s): the link origin must be there.\n",
         flu ? "x forward, y left, z up" : "x forward, y right, z down");
  printf("     Entries in the link frame: x forward, y left, z up.\n");
  if (o->canopy)
    pfamp_report_sdf_canopy(&o->c);
  else
    printf("     The mesh's coordinates were in %s, turned into metres.\n", o->mesh_unit);
  printf("     The body spans x %.9g to %.9g, y %.9g to %.9g, z %.9g to %.9g m\n", lo[0], hi[0],
         lo[1], hi[1], lo[2], hi[2]);
  printf("     from the link origin in the link frame.\n");
  if (e->status == PFAM_OK) {
    /* the centroid from the link origin, in the link frame */
    const double c[3] = {e->G[0] - o->ref[0], e->G[1] - o->ref[1], e->G[2] - o->ref[2]};
    printf("     The enclosed air is real mass, for <mass> and <inertia>, not here:\n");
    printf("     mass %.9g, volume %.9g, centroid (%.9g, %.9g, %.9g)\n", e->mass, e->volume,
           c[0] + 0.0, (flu ? c[1] : -c[1]) + 0.0, (flu ? c[2] : -c[2]) + 0.0);
    printf("     from the link origin in the link frame.\n");
  }
  printf("     -->\n");
  pfamp_report_sdf_element(&L);
}

/* json: the canopy meshed, the radius of the arc meshed and its section */
static void print_json_canopy(const options *o)
{
  printf("\"canopy\":");
  pfamp_report_canopy_json(&o->c);
  printf(",\"mesh_arc_radius\":%.17g,", mesh_arc_radius(&o->c));
  printf("\"section\":{\"kind\":\"%s\",\"camber\":%.17g,\"camber_position\":%.17g,"
         "\"thickness_ratio\":%.17g},",
         section_name(o->section.kind), o->section.camber, o->section.camber_position,
         o->c.thickness / o->c.chord);
}

/* json: the engine that ran and the cost of the solve */
static void print_json_solve(const pfam_panel_result *res)
{
  const int e = (int)res->engine; /* the one that ran: never auto */
  printf(",\"method\":\"%s\",\"engine\":\"%s\",\"far_order\":%d,\"opening_angle\":%.17g",
         res->engine == PFAM_ENGINE_FAST ? "fast" : "dense",
         e > 0 && e < 4 ? engine_names[e] : "unknown", res->far_order, res->opening_angle);
  printf(",\"panels\":%zu,\"unknowns\":%zu,\"asymmetry\":%.17g,\"iterations\":%d,"
         "\"bytes\":%zu,\"seconds\":%.17g,\"seconds_assembly\":%.17g,\"seconds_solve\":%.17g,"
         "\"size_ratio\":%.17g,",
         res->panels, res->unknowns, res->asymmetry, res->iterations, res->bytes, res->seconds,
         res->seconds_assembly, res->seconds_solve, res->size_ratio);
}

static void print_json(const run *r)
{
  const options *o = &r->o;
  const box *b = &r->bb;
  int i;
  printf("{\"source\":\"%s\",", o->canopy ? "canopy" : "mesh");
  if (o->canopy)
    print_json_canopy(o);
  printf("\"A\":");
  pfamp_report_matrix_json(r->A);
  if (o->richardson) {
    printf(",\"A_fine\":");
    pfamp_report_matrix_json(&r->res.A);
    printf(",\"A_coarse\":");
    pfamp_report_matrix_json(&r->coarse.A);
    printf(",\"panels_coarse\":%zu", r->coarse.panels);
  }
  print_json_solve(&r->res);
  printf("\"density\":%.17g,\"reference_point\":[%.17g,%.17g,%.17g]", o->density, o->ref[0],
         o->ref[1], o->ref[2]);
  if (r->have_centres)
    printf(",\"a_pc\":%.17g,\"a_rc\":%.17g", r->a_pc, r->a_rc);
  if (r->have_param) {
    printf(",\"parametric\":");
    pfamp_report_matrix_json(&r->Ap);
  }
  if (r->e.status == PFAM_OK)
    printf(",\"enclosed_air\":{\"volume\":%.17g,\"mass\":%.17g,\"centroid\":[%.17g,%.17g,"
           "%.17g]}",
           r->e.volume, r->e.mass, r->e.G[0], r->e.G[1], r->e.G[2]);
  printf(",\"length_unit\":\"%s\"", length_unit(o));
  if (o->mesh_unit != NULL)
    printf(",\"mesh_unit\":\"%s\"", o->mesh_unit);
  if (o->canopy || o->mesh_axes != 0)
    printf(",\"mesh_axes\":\"%s\"", o->canopy ? "frd" : axes_name(o->mesh_axes));
  else
    printf(",\"mesh_axes\":null");
  printf(",\"bounding_box\":{\"min\":[%.17g,%.17g,%.17g],\"max\":[%.17g,%.17g,%.17g]}",
         b->lo[0] + 0.0, b->lo[1] + 0.0, b->lo[2] + 0.0, b->hi[0] + 0.0, b->hi[1] + 0.0,
         b->hi[2] + 0.0);
  printf(",\"warnings\":[");
  for (i = 0; i < said.n; ++i) {
    printf("%s", i ? "," : "");
    pfamp_report_json_string(said.text[i]);
  }
  printf("]}\n");
}

/* text: the input, the canopy and its section */
static void print_text_input(const options *o)
{
  printf("parafoil_am %s: panel method, %s\n\n", pfam_version(),
         o->canopy ? "canopy of Barrows (2002), Figs. 3-5" : o->mesh);
  if (!o->canopy)
    return;
  pfamp_report_canopy_text(&o->c);
  printf("  meshed: %.6g wide, on an arc of radius %.6g\n", o->c.span, mesh_arc_radius(&o->c));
  printf("  section: %s, %.4g thick over the chord, ", section_name(o->section.kind),
         o->c.thickness / o->c.chord);
  if (o->section.camber > 0.0 && o->section.kind != PFAM_SECTION_CLARKY)
    printf("camber %.4g at %.4g of the chord\n\n", o->section.camber, o->section.camber_position);
  else
    printf("camber %.4g\n\n", o->section.camber);
}

/* text: the solve's diagnostics, and the warnings and notes */
static void print_text_solve(const run *r)
{
  const pfam_panel_result *res = &r->res;
  int i;
  printf("\ndiagnostics: %zu panels (%zu unknowns per system), asymmetry %.2e, "
         "%d GMRES iterations,\n  %.3f s (assembly %.3f s, solve %.3f s), %.1f MB, "
         "largest panel %.3g times the median\n",
         res->panels, res->unknowns, res->asymmetry, res->iterations, res->seconds,
         res->seconds_assembly, res->seconds_solve, (double)res->bytes / 1e6, res->size_ratio);
  if (res->engine == PFAM_ENGINE_FAST)
    printf("  fast method: expansions of order %d, opening angle %.2f\n", res->far_order,
           res->opening_angle);
  else
    printf("  dense method%s\n", r->unused_fast ? " (auto's choice: the fast method's options "
                                                  "are not used)"
                                                : "");
  if (r->o.richardson)
    printf("  Richardson from %zu and %zu panels (error taken as O(1/N))\n", r->coarse.panels,
           res->panels);
  for (i = 0; i < said.n; ++i)
    printf("%s%s\n", i ? "  " : "\nwarnings and notes (also on stderr):\n  ", said.text[i]);
}

static void print_text(const run *r)
{
  const options *o = &r->o;
  const box *b = &r->bb;
  print_text_input(o);
  print_matrix_text(o->richardson ? "A, Richardson-extrapolated (rows and columns u v w p q r):"
                                  : "A (rows and columns u v w p q r):",
                    r->A);
  printf("\nabout (%g, %g, %g), density %g\n", o->ref[0], o->ref[1], o->ref[2], o->density);
  printf("body (its bounding box): x %g to %g, y %g to %g, z %g to %g\n", b->lo[0] + 0.0,
         b->hi[0] + 0.0, b->lo[1] + 0.0, b->hi[1] + 0.0, b->lo[2] + 0.0, b->hi[2] + 0.0);
  printf("lengths %s\n", unit_text(o));
  if (!o->canopy)
    printf("mesh axes: %s\n",
           o->mesh_axes == 2   ? "flu (x forward, y left, z up); the centres from the matrix "
                                 "turned into frd"
           : o->mesh_axes == 1 ? "frd (x forward, y right, z down)"
                               : "not given; the centres take frd (x forward, y right, z down)");
  if (r->have_centres)
    printf("centres (Eqs. 56-57): a_pc = %.6g, a_rc = %.6g (heights above the origin)\n", r->a_pc,
           r->a_rc);
  if (r->e.status == PFAM_OK)
    printf("enclosed air (real mass, not in A): volume %.6g, mass %.6g, centroid (%g, %g, %g)\n",
           r->e.volume, r->e.mass, r->e.G[0], r->e.G[1], r->e.G[2]);
  if (r->have_param) {
    printf("\n");
    print_matrix_text("for comparison, the parametric model (Barrows arched, pfam_matrix; "
                      "elliptic sections):",
                      &r->Ap);
  }
  print_text_solve(r);
}

/* ---- main ------------------------------------------------------------------- */

/* The meshes made or read, solved, and what the reports show beside the
 * matrix. Returns 0 or the exit status. */
static int compute(run *r)
{
  options *o = &r->o;
  int rc;
  r->prog.t0 = now();
  r->prog.last = 0.0;
  o->po.progress = on_progress;
  o->po.progress_ctx = &r->prog;
  if (o->canopy)
    rc = canopy_meshes(o, &r->m, &r->mc);
  else if ((rc = read_mesh(o, o->mesh, &r->m)) == 0 && o->coarse != NULL)
    rc = read_mesh(o, o->coarse, &r->mc);
  if (rc == 0 && (rc = solve_meshes(r)) == 0)
    derive(r);
  return rc;
}

int main(int argc, char **argv)
{
  static run r; /* zeroed: the meshes empty */
  int rc;
  pfamp_output_init();
  if ((rc = setup(argc, argv, &r.o)) != 0)
    return rc;
  if ((rc = compute(&r)) == 0) {
    if (r.o.format == PFAMP_FORMAT_CSV)
      print_csv(&r);
    else if (r.o.format == PFAMP_FORMAT_SDF)
      print_sdf(&r);
    else if (r.o.format == PFAMP_FORMAT_JSON)
      print_json(&r);
    else
      print_text(&r);
  }
  pfam_mesh_free(&r.m);
  pfam_mesh_free(&r.mc);
  return pfamp_output_exit(PROG, rc);
}
