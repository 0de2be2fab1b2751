/*
 * pfam-panel: the potential-flow apparent-mass matrix of a closed body by
 * the panel method of libparafoil_am_panel (the paper's VSAERO column).
 *
 *   pfam-panel --mesh FILE [--mesh-unit m|cm|mm|in|ft] [--mesh-axes frd|flu]
 *              [--ref X,Y,Z] [--density RHO] [--format text|json|csv|sdf]
 *     (FILE: Wavefront OBJ or STL, binary or ASCII, told apart by content;
 *     sdf needs --density, and with --mesh also --mesh-unit and --mesh-axes)
 *   pfam-panel --canopy [geometry flags of pfam-print] [--section S] [--camber F]
 *              [--camber-position P] --panels N [--write-mesh OUT.obj]
 *
 * Exit status: 0 success, 1 a bad mesh, a value the library rejects or an
 * output error, 2 a usage error.
 */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <parafoil_am/panel.h>
#include <parafoil_am/parafoil_am.h>

#include "cli.h"
#include "output.h"
#include "report.h"

#define PROG "pfam-panel"

/* The air the mesh encloses (pfam_mesh_air_matrix): real mass, shown
 * beside the apparent mass at the same density. */
typedef struct air {
  pfam_status status;  /* PFAM_OK, or why there is none (the rest unset) */
  double volume, mass; /* length^3, mass */
  double G[3];         /* the centroid, mesh coordinates */
} air;

/* The units --mesh-unit takes, in metres. */
static const struct {
  const char *name;
  double metres;
} units[] = {{"m", 1.0}, {"cm", 0.01}, {"mm", 0.001}, {"in", 0.0254}, {"ft", 0.3048}};

typedef struct options {
  const char *mesh, *coarse, *write_mesh;
  int canopy, panels, richardson, have_ref;
  pfamp_cli_format format;
  int mesh_axes;      /* 0: not given; 1: frd; 2: flu */
  int mesh_unit;      /* 0: not given; else 1 + its index in units[] */
  char canopy_flag[64]; /* the first geometry flag given, or "" */
  int have_panels, have_density, have_tolerance, have_iterations, have_far, have_threads;
  pfamp_cli_canopy cc; /* the flags; c below once the geometry rule is applied */
  pfam_canopy c;
  const char *section_spec;           /* --section, or NULL */
  double camber, camber_position;     /* --camber, --camber-position */
  int have_camber, have_position;     /* given */
  pfam_section section;               /* the section meshed, once resolved */
  double ref[3], density;
  pfam_panel_options po;
} options;

static void usage(FILE *f)
{
  fprintf(f,
          "usage: " PROG " --mesh FILE [options]\n"
          "       " PROG " --canopy [geometry] [section] --panels N [--write-mesh OUT.obj]\n"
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
          "%s"
          "  An arched canopy is meshed on the arc its span and half-angle give,\n"
          "  R = (b - t)/(2 sin Theta): a --radius more than rounding from it is\n"
          "  replaced, with a warning, and every report shows the canopy solved.\n"
          "  --panels N          about N panels (the paper used 1920)   [1920]\n"
          "  --write-mesh FILE   also write the generated mesh as OBJ\n",
          pfamp_cli_canopy_help);
  fprintf(f,
          "section (with --canopy):\n"
          "  --section S         ellipse: the paper's; naca4:MPXX: NACA 4-digit, camber\n"
          "                      M%% of the chord at P0%%, XX%% thick; clarky: the\n"
          "                      Clark Y, its own mean line, 11.7%% thick  [ellipse]\n"
          "                      t is the section's maximum thickness: without\n"
          "                      --thickness, naca4's XX%% or clarky's 11.7%% of the\n"
          "                      chord; with it, --thickness, and naca4 digits more\n"
          "                      than 0.5%% of the chord from it are refused\n"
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
          "                      sea-level air is 1.225)                [1]\n");
  fprintf(f,
          "method:\n"
          "  --symmetry          use the plane y = 0 (mirror-symmetric meshes)\n"
          "  --solver gmres|lu   linear solver                          [gmres]\n"
          "  --exact-diameters D exact panel integrals out to D diameters, >= 7 [10]\n"
          "  --tolerance TOL     GMRES relative residual                [1e-10]\n"
          "  --max-iterations N  GMRES iterations before giving up      [600]\n"
          "                      (both refused with --solver lu, which does not\n"
          "                      iterate)\n"
          "  --method dense|fast|auto\n"
          "                      dense: the N x N matrix; fast: a tree code with\n"
          "                      multipole expansions, O(N) memory (GMRES only);\n"
          "                      auto: fast from 2000 unknowns       [auto]\n"
          "  --far-tolerance E   fast: the far field's error in A, relative to\n"
          "                      its largest entry, 1e-7 to 1e-2         [1e-5]\n"
          "  --threads N         fast: threads, 0 for one per processor [0]\n"
          "                      (both refused with --method dense or --solver\n"
          "                      lu; with auto, a warning when dense runs)\n"
          "  --richardson        also solve a mesh of half the resolution and\n"
          "                      extrapolate (--canopy; with --mesh give --coarse)\n"
          "  --coarse FILE       the coarser mesh for --richardson with --mesh\n");
  fprintf(f,
          "output:\n"
          "  --format text|json|csv|sdf                                 [text]\n"
          "                      text: a report; json: one object;\n"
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
          "second.\n"
          "Exit status: 0 success, 1 a bad mesh, a value the library rejects or an\n"
          "output error (the --write-mesh file is replaced only when written whole),\n"
          "2 a usage error.\n");
}

static int usage_error(const char *fmt, const char *arg)
{
  return pfamp_cli_usage_line(PROG, fmt, arg);
}

static int parse_args(int argc, char **argv, options *o)
{
  pfamp_cli it;
  int r;
  pfamp_cli_init(&it, argc, argv);
  while ((r = pfamp_cli_next(&it)) != 0) {
    const char *val;
    int k;
    double x;
    if (r < 0)
      return pfamp_cli_bad_argument(PROG, &it);
    if (strcmp(it.name, "--help") == 0) {
      usage(stdout);
      exit(pfamp_output_stdout(PROG));
    }
    if (strcmp(it.name, "--canopy") == 0 || strcmp(it.name, "--symmetry") == 0 ||
        strcmp(it.name, "--richardson") == 0) {
      if (it.eq != NULL)
        return usage_error("option '%s' takes no value", it.name);
      if (it.name[2] == 'c')
        o->canopy = 1;
      else if (it.name[2] == 's')
        o->po.symmetry = 1;
      else
        o->richardson = 1;
      continue;
    }
    val = pfamp_cli_value(&it);
    if (val == NULL)
      return usage_error("option '%s' needs a value (or is unknown)", it.name);
    k = pfamp_cli_canopy_flag(it.name, val, &o->cc);
    if (k < 0)
      return pfamp_cli_bad_value(PROG, it.name, val);
    if (k > 0) {
      if (o->canopy_flag[0] == '\0')
        memcpy(o->canopy_flag, it.name, sizeof o->canopy_flag);
      continue;
    }
    if (strcmp(it.name, "--mesh") == 0)
      o->mesh = val;
    else if (strcmp(it.name, "--section") == 0)
      o->section_spec = val;
    else if (strcmp(it.name, "--camber") == 0) {
      if (!pfamp_cli_double(val, &o->camber))
        return pfamp_cli_bad_value(PROG, it.name, val);
      o->have_camber = 1;
    } else if (strcmp(it.name, "--camber-position") == 0) {
      if (!pfamp_cli_double(val, &o->camber_position))
        return pfamp_cli_bad_value(PROG, it.name, val);
      o->have_position = 1;
    }
    else if (strcmp(it.name, "--coarse") == 0)
      o->coarse = val;
    else if (strcmp(it.name, "--write-mesh") == 0)
      o->write_mesh = val;
    else if (strcmp(it.name, "--ref") == 0) {
      if (!pfamp_cli_vec3(val, o->ref))
        return usage_error("--ref wants X,Y,Z, got '%s'", val);
      o->have_ref = 1;
    } else if (strcmp(it.name, "--density") == 0) {
      if (!pfamp_cli_double(val, &o->density))
        return pfamp_cli_bad_value(PROG, it.name, val);
      o->have_density = 1;
    } else if (strcmp(it.name, "--panels") == 0) {
      if (!pfamp_cli_double(val, &x) || !(x >= 16 && x <= 2e6) || x != floor(x))
        return usage_error("--panels wants a whole number from 16 to 2e6, got '%s'", val);
      o->panels = (int)x;
      o->have_panels = 1;
    } else if (strcmp(it.name, "--solver") == 0) {
      if (strcmp(val, "gmres") == 0)
        o->po.solver = PFAM_PANEL_GMRES;
      else if (strcmp(val, "lu") == 0)
        o->po.solver = PFAM_PANEL_LU;
      else
        return usage_error("--solver wants gmres or lu, got '%s'", val);
    } else if (strcmp(it.name, "--exact-diameters") == 0) {
      if (!pfamp_cli_double(val, &o->po.exact_diameters))
        return pfamp_cli_bad_value(PROG, it.name, val);
    } else if (strcmp(it.name, "--max-iterations") == 0) {
      if (!pfamp_cli_double(val, &x) || !(x >= 1 && x <= 1e6) || x != floor(x))
        return usage_error("--max-iterations wants a whole number from 1 to 1e6, got '%s'", val);
      o->po.max_iterations = (int)x;
      o->have_iterations = 1;
    } else if (strcmp(it.name, "--method") == 0) {
      if (strcmp(val, "dense") == 0)
        o->po.method = PFAM_PANEL_DENSE;
      else if (strcmp(val, "fast") == 0)
        o->po.method = PFAM_PANEL_FAST;
      else if (strcmp(val, "auto") == 0)
        o->po.method = PFAM_PANEL_AUTO;
      else
        return usage_error("--method wants dense, fast or auto, got '%s'", val);
    } else if (strcmp(it.name, "--far-tolerance") == 0) {
      if (!pfamp_cli_double(val, &o->po.far_tolerance))
        return pfamp_cli_bad_value(PROG, it.name, val);
      o->have_far = 1;
    } else if (strcmp(it.name, "--threads") == 0) {
      if (!pfamp_cli_double(val, &x) || !(x >= 0 && x <= 1024) || x != floor(x))
        return usage_error("--threads wants a whole number from 0 to 1024, got '%s'", val);
      o->po.threads = (int)x;
      o->have_threads = 1;
    } else if (strcmp(it.name, "--tolerance") == 0) {
      if (!pfamp_cli_double(val, &o->po.tolerance))
        return pfamp_cli_bad_value(PROG, it.name, val);
      o->have_tolerance = 1;
    } else if (strcmp(it.name, "--format") == 0) {
      if (!pfamp_cli_format_parse(val, &o->format))
        return usage_error("--format wants text, json, csv or sdf, got '%s'", val);
    } else if (strcmp(it.name, "--mesh-axes") == 0) {
      if (strcmp(val, "frd") == 0)
        o->mesh_axes = 1;
      else if (strcmp(val, "flu") == 0)
        o->mesh_axes = 2;
      else
        return usage_error("--mesh-axes wants frd or flu, got '%s'", val);
    } else if (strcmp(it.name, "--mesh-unit") == 0) {
      size_t u;
      for (u = 0; u < sizeof units / sizeof units[0] && strcmp(val, units[u].name) != 0; ++u)
        ;
      if (u == sizeof units / sizeof units[0])
        return usage_error("--mesh-unit wants m, cm, mm, in or ft, got '%s'", val);
      o->mesh_unit = (int)u + 1;
    } else
      return usage_error("unknown option '%s'", it.name);
  }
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
  /* options the chosen input or method would not use */
  if (o->mesh != NULL && o->canopy_flag[0] != '\0')
    return usage_error("%s goes with --canopy: a --mesh is solved as its file has it",
                       o->canopy_flag);
  if (o->mesh != NULL && o->have_panels)
    return usage_error("%s", "--panels goes with --canopy: a --mesh is solved as its file has it");
  if (o->mesh_axes != 0 && o->mesh == NULL)
    return usage_error("%s", "--mesh-axes goes with --mesh (a --canopy mesh is in the library's "
                             "body axes, x forward, y right, z down)");
  if (o->mesh_unit != 0 && o->mesh == NULL)
    return usage_error("%s", "--mesh-unit goes with --mesh (a --canopy's lengths are those of "
                             "its geometry flags)");
  if (o->po.solver == PFAM_PANEL_LU && (o->have_tolerance || o->have_iterations))
    return usage_error("%s goes with --solver gmres: LU does not iterate",
                       o->have_tolerance ? "--tolerance" : "--max-iterations");
  if ((o->po.solver == PFAM_PANEL_LU || o->po.method == PFAM_PANEL_DENSE) &&
      (o->have_far || o->have_threads))
    return usage_error("%s goes with --method fast or auto: the dense method (the only one "
                       "with --solver lu) has no far field and runs on one thread",
                       o->have_far ? "--far-tolerance" : "--threads");
  /* SDFormat is SI, in the link frame: a mesh file says neither its unit
   * nor which way is up, and no density is assumed */
  if (o->format == PFAMP_FORMAT_SDF && !o->have_density)
    return usage_error("%s", pfamp_report_density_needed);
  if (o->format == PFAMP_FORMAT_SDF && o->mesh != NULL && o->mesh_unit == 0)
    return usage_error("%s", "--format sdf with --mesh needs --mesh-unit m|cm|mm|in|ft: "
                             "SDFormat is in metres, and a mesh file does not say its unit");
  if (o->format == PFAMP_FORMAT_SDF && o->mesh != NULL && o->mesh_axes == 0)
    return usage_error("%s", "--format sdf with --mesh needs --mesh-axes frd|flu: which way is "
                             "up in the file decides the signs in the link frame (z-up CAD is "
                             "flu)");
  return 0;
}

/* progress on stderr, once the run has taken more than a second */
typedef struct progress {
  double t0, last;
} progress;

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

/* panel counts for about n panels: n_around = n_span = 10 n_tip, so that
 * n = 1.2 n_around^2 (the paper: 1600 + 2 x 160 = 1920) */
static void counts(int n, int *na, int *ns, int *nt)
{
  int a = 2 * (int)floor(0.5 * sqrt(n / 1.2) + 0.5);
  if (a < 8)
    a = 8;
  *na = a;
  *ns = a;
  *nt = a / 10 > 0 ? a / 10 : 1;
}

/* The radius of the arc pfam_mesh_canopy() meshes: the one that makes the
 * mesh b wide (R itself when the span fits the arc exactly); R for a flat
 * wing, whose centroid it places. */
static double mesh_arc_radius(const pfam_canopy *c)
{
  return c->arc_half_angle > 0.0 ? (0.5 * c->span - 0.5 * c->thickness) / sin(c->arc_half_angle)
                                 : c->arc_radius;
}

/* A mesh from a file, or from standard input for "-", OBJ or STL by its
 * content; why holds the reader's note on success (the STL triangles it
 * dropped), or "". */
static pfam_status read_mesh(const char *path, pfam_mesh *m, char *why)
{
  why[0] = '\0';
  if (strcmp(path, "-") == 0)
    return pfam_mesh_read_stream(stdin, "standard input", m, why);
  return pfam_mesh_read(path, m, why);
}

static int fail(const char *what, pfam_status s, const char *why)
{
  fprintf(stderr, PROG ": %s: %s%s%s\n", what, pfam_strerror(s), why[0] ? ": " : "", why);
  return 1;
}

/* What the run said on stderr beside its progress (warnings and notes),
 * kept for json's "warnings". */
static struct {
  char text[8][2 * PFAM_WHY_LEN];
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
  char msg[2 * PFAM_WHY_LEN];
  va_list ap;
  va_start(ap, fmt);
  (void)vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  fprintf(stderr, PROG ": %s\n", msg);
  if (said.n < (int)(sizeof said.text / sizeof said.text[0]))
    memcpy(said.text[said.n++], msg, sizeof msg);
}

/* Multiplies every coordinate by f (metres per unit of the file). */
static void scale_mesh(pfam_mesh *m, double f)
{
  size_t i;
  int j;
  for (i = 0; i < m->nv; ++i)
    for (j = 0; j < 3; ++j)
      m->v[i][j] *= f;
}

/* The body's bounding box, in the mesh's coordinates. */
typedef struct box {
  double lo[3], hi[3];
} box;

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

/* The unit of every length printed: "m" (a --mesh with --mesh-unit),
 * "file" (a --mesh without: the file's own) or "given" (the --canopy
 * flags'). */
static const char *length_unit(const options *o)
{
  return o->canopy ? "given" : o->mesh_unit != 0 ? "m" : "file";
}

static const char *axes_name(int axes)
{
  return axes == 2 ? "flu" : axes == 1 ? "frd" : "";
}

static void print_matrix_text(const char *title, const pfam_mat6 *A)
{
  printf("%s\n", title);
  pfamp_report_matrix_text(A);
}

/* One header line and one data line (the columns are listed in --help). */
static void print_csv(const options *o, const pfam_panel_result *res, const pfam_mat6 *A,
                      int have_centres, double a_pc, double a_rc, const air *e, const box *b)
{
  const double v[] = {o->density, o->ref[0], o->ref[1], o->ref[2]};
  const double x[] = {e->volume, e->mass, e->G[0], e->G[1], e->G[2]};
  const double k[] = {o->c.span, o->c.chord, o->c.thickness, o->c.arc_radius,
                      o->c.arc_half_angle};
  size_t i;
  printf("source,panels,richardson,density,ref_x,ref_y,ref_z,a_pc,a_rc");
  pfamp_report_matrix_csv_header();
  printf(",air_volume,air_mass,air_x,air_y,air_z");
  printf(",length_unit,mesh_axes,box_min_x,box_min_y,box_min_z,box_max_x,box_max_y,box_max_z,"
         "span,chord,thickness,arc_radius,arc_half_angle");
  printf("\n%s,%zu,%d", o->canopy ? "canopy" : "mesh", res->panels, o->richardson ? 1 : 0);
  for (i = 0; i < sizeof v / sizeof v[0]; ++i) {
    printf(",");
    pfamp_report_number(v[i]);
  }
  printf(",");
  if (have_centres) {
    pfamp_report_number(a_pc);
    printf(",");
    pfamp_report_number(a_rc);
  } else {
    printf(",");
  }
  pfamp_report_matrix_csv(A);
  for (i = 0; i < sizeof x / sizeof x[0]; ++i) {
    printf(",");
    if (e->status == PFAM_OK) /* empty fields when there is none */
      pfamp_report_number(x[i]);
  }
  printf(",%s,%s", length_unit(o), o->canopy ? "frd" : axes_name(o->mesh_axes));
  for (i = 0; i < 6; ++i) {
    printf(",");
    pfamp_report_number(i < 3 ? b->lo[i] : b->hi[i - 3]);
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
static void print_sdf(const options *o, const pfam_panel_result *res, const pfam_mat6 *A,
                      const air *e, const box *b)
{
  pfam_mat6 L;
  const int flu = o->mesh_axes == 2;
  const double s = flu ? 1.0 : -1.0; /* y and z into the link frame */
  double lo[3], hi[3];
  int j;
  if (flu)
    L = *A;
  else
    pfamp_report_link_frame(A, &L);
  for (j = 0; j < 3; ++j) { /* the box from the link origin, in the link frame */
    const double a = b->lo[j] - o->ref[j], z = b->hi[j] - o->ref[j];
    lo[j] = (j == 0 || s > 0.0 ? a : -z) + 0.0;
    hi[j] = (j == 0 || s > 0.0 ? z : -a) + 0.0;
  }
  printf("<!-- parafoil_am %s, pfam-panel: panel method, %s, %zu panels%s,\n", pfam_version(),
         o->canopy ? "the canopy of Barrows (2002)" : "a mesh", res->panels,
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
    printf("     The mesh's coordinates were in %s, turned into metres.\n",
           units[o->mesh_unit - 1].name);
  printf("     The body spans x %.9g to %.9g, y %.9g to %.9g, z %.9g to %.9g m\n", lo[0], hi[0],
         lo[1], hi[1], lo[2], hi[2]);
  printf("     from the link origin in the link frame.\n");
  if (e->status == PFAM_OK) {
    /* the centroid from the link origin, in the link frame */
    const double r[3] = {e->G[0] - o->ref[0], e->G[1] - o->ref[1], e->G[2] - o->ref[2]};
    printf("     The enclosed air is real mass, for <mass> and <inertia>, not here:\n");
    printf("     mass %.9g, volume %.9g, centroid (%.9g, %.9g, %.9g)\n", e->mass, e->volume,
           r[0] + 0.0, (flu ? r[1] : -r[1]) + 0.0, (flu ? r[2] : -r[2]) + 0.0);
    printf("     from the link origin in the link frame.\n");
  }
  printf("     -->\n");
  pfamp_report_sdf_element(&L);
}

/* The mesh's enclosed air at the density of the apparent mass; the volume
 * and centroid from the air of unit density, so that no density
 * underflows them. Returns the status of the call, with why filled. */
static pfam_status mesh_air(const pfam_mesh *m, double rho, air *e, char *why)
{
  static const double c[3] = {0.0, 0.0, 0.0};
  pfam_mat6 A;
  const pfam_status s = pfam_mesh_air_matrix(m, 1.0, c, &A, why);
  if (s != PFAM_OK)
    return s;
  e->volume = A.m[0][0];
  e->mass = rho * e->volume;
  e->G[0] = A.m[1][5] / e->volume + 0.0; /* A = [V I, -V G^x; V G^x, J] (panel.h) */
  e->G[1] = -A.m[0][5] / e->volume + 0.0;
  e->G[2] = A.m[0][4] / e->volume + 0.0;
  return isfinite(e->mass) ? PFAM_OK : PFAM_EDOM;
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
    const pfam_status st = pfam_section_parse(o->section_spec, &s, &tr);
    if (st == PFAM_EDOM)
      return usage_error("--section: '%s' is no section (naca4:MPXX wants camber M and its "
                         "position P both 0 or both not, and a thickness XX above 0)",
                         o->section_spec);
    if (st != PFAM_OK)
      return usage_error("--section wants ellipse, naca4:MPXX (four digits) or clarky, got '%s'",
                         o->section_spec);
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

static const char *section_name(pfam_section_kind k)
{
  return k == PFAM_SECTION_NACA4 ? "naca4" : k == PFAM_SECTION_CLARKY ? "clarky" : "ellipse";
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
  do { /* as few digits as tell them apart */
    (void)snprintf(a, sizeof a, "%.*g", digits, Rm);
    (void)snprintf(g, sizeof g, "%.*g", digits, R);
  } while (strcmp(a, g) == 0 && ++digits < 17);
  say("warning: R = %s from b and Theta (%s given): the canopy is meshed on the arc that spans "
      "b, and every report shows that one",
      a, g);
  o->c.arc_radius = Rm;
}

/* The centres of Eqs. 56-57, heights above the origin with z down, from
 * the matrix turned into the library's axes (frd) when the mesh's are flu
 * (pfamp_report_link_frame's turn is its own inverse). Only about the
 * origin. A canopy's centres are above its confluence point: a centre
 * below the origin (by more than 1e-6 of the body's size, beyond rounding)
 * says the body is upside down in the axes read (the paper's wing in 240
 * panels, z up, read as frd: a_pc = -2.36), and is left out with a
 * warning. Returns 1 with a_pc and a_rc set when they are printed. */
static int centres(const options *o, const pfam_mat6 *A, const box *b, double *a_pc,
                   double *a_rc)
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
  if (pfam_centres(&F, &pc, &rc) != PFAM_OK)
    return 0;
  for (j = 0; j < 3; ++j)
    size = fmax(size, b->hi[j] - b->lo[j]);
  if (pc < -1e-6 * size || rc < -1e-6 * size) {
    say("warning: no centres: a_pc = %.6g and a_rc = %.6g would be below the origin (heights "
        "with z down), where a canopy's are above its confluence point: %s",
        pc, rc,
        o->canopy             ? "this body is not the canopy's shape"
        : o->mesh_axes == 0   ? "the mesh is upside down as frd; a z-up mesh wants --mesh-axes flu"
                              : "check --mesh-axes, and that the origin is the confluence point");
    return 0;
  }
  *a_pc = pc + 0.0; /* no "-0" printed */
  *a_rc = rc + 0.0;
  return 1;
}

/* the unit of the lengths, for the text report */
static const char *unit_text(const options *o)
{
  static char buf[96];
  if (o->canopy)
    return "in the unit of the geometry flags";
  if (o->mesh_unit == 0)
    return "in the mesh file's own unit (--mesh-unit turns them into metres)";
  (void)snprintf(buf, sizeof buf, "in m (the file's %s, turned into metres)",
                 units[o->mesh_unit - 1].name);
  return buf;
}

int main(int argc, char **argv)
{
  options o;
  pfam_mesh m = {0, 0, NULL, NULL}, mc = {0, 0, NULL, NULL};
  pfam_panel_result res, coarse;
  pfam_mat6 Rx;
  progress prog;
  char why[PFAM_WHY_LEN] = "";
  pfam_status s;
  int rc, have_centres = 0, have_param = 0, unused_fast = 0, i;
  double a_pc = 0.0, a_rc = 0.0;
  pfam_terms param;
  pfam_mat6 Ap;
  const pfam_mat6 *A;
  air e;
  box bb;

  pfamp_output_init();
  memset(&o, 0, sizeof o);
  memset(&e, 0, sizeof e);
  pfamp_cli_canopy_init(&o.cc);
  o.density = 1.0;
  o.panels = 1920;
  o.po = pfam_panel_defaults();
  if ((rc = parse_args(argc, argv, &o)) != 0)
    return rc;
  if ((rc = resolve_section(&o)) != 0)
    return rc;
  if ((rc = pfamp_cli_canopy_finish(PROG, &o.cc)) != 0)
    return rc;
  o.c = o.cc.c;
  if (o.canopy)
    solved_canopy(&o);
  if (o.mesh_unit != 0) /* --ref is in the file's unit, as its coordinates */
    for (i = 0; i < 3; ++i)
      o.ref[i] *= units[o.mesh_unit - 1].metres;
  prog.t0 = now();
  prog.last = 0.0;
  o.po.progress = on_progress;
  o.po.progress_ctx = &prog;
  rc = 1; /* every early exit below goes through out: */
  if (o.canopy) {
    int na, ns, nt;
    counts(o.panels, &na, &ns, &nt);
    s = pfam_mesh_canopy_section(&o.c, &o.section, na, ns, nt, &m);
    if (s != PFAM_OK) {
      const char *field = "canopy";
      const pfam_status cs = pfam_canopy_check(&o.c, &field);
      const int valid = cs == PFAM_OK;
      const double rad = mesh_arc_radius(&o.c);
      double ym, yt;
      const pfam_status ss = pfam_section_eval(&o.section, 0.1, 0.5, &ym, &yt);
      /* the section's fault when the library's status is its (status.h's
       * order) */
      if (ss != PFAM_OK && (valid || (s == ss && s != cs))) {
        field = "section";
        (void)snprintf(why, sizeof why,
                       "camber %.9g at %.9g of the chord: it wants 0 to %g, and a position in "
                       "(0.05, 0.95) for the NACA mean line",
                       o.section.camber, o.section.camber_position, PFAM_SECTION_MAX_CAMBER);
        fail(field, s, why);
        goto out;
      }
      if (valid && s == PFAM_EDOM && o.c.arc_half_angle > 0.0 && !(rad > 0.5 * o.c.thickness))
        (void)snprintf(why, sizeof why,
                       "the arc's radius (b - t)/(2 sin Theta) = %g is not above t/2 = %g, so "
                       "the sections meet on the axis through the confluence point and the "
                       "surface bounds no body",
                       rad, 0.5 * o.c.thickness);
      fail(valid ? "canopy mesh" : field, s, why);
      goto out;
    }
    if (o.richardson) {
      /* half the resolution each way, within the generator's limits */
      const int ca = na / 2 + (na / 2) % 2, cs = ns / 2 + (ns / 2) % 2;
      if (ca < 8 || cs < 2) {
        rc = usage_error("%s", "--richardson needs --panels of about 300 or more (a coarser "
                               "mesh of half the resolution)");
        goto out;
      }
      s = pfam_mesh_canopy_section(&o.c, &o.section, ca, cs, nt / 2 > 0 ? nt / 2 : 1, &mc);
      if (s != PFAM_OK) {
        fail("coarse canopy mesh", s, "");
        goto out;
      }
    }
    /* the library writes a temporary and renames it: a failure leaves no
     * partial file, and an older one intact */
    errno = 0;
    if (o.write_mesh != NULL && (s = pfam_mesh_write_obj(&m, o.write_mesh)) != PFAM_OK) {
      /* on PFAM_EIO errno is that of the call that failed */
      fprintf(stderr, PROG ": cannot write %s: %s\n", o.write_mesh,
              s == PFAM_EIO && errno != 0 ? strerror(errno) : pfam_strerror(s));
      goto out;
    }
  } else {
    if ((s = read_mesh(o.mesh, &m, why)) != PFAM_OK) {
      fail(o.mesh, s, why);
      goto out;
    }
    if (why[0] != '\0') /* what the reader dropped */
      say("note: %s: %s", strcmp(o.mesh, "-") == 0 ? "standard input" : o.mesh, why);
    if (o.coarse != NULL && (s = read_mesh(o.coarse, &mc, why)) != PFAM_OK) {
      fail(o.coarse, s, why);
      goto out;
    }
    if (o.coarse != NULL && why[0] != '\0')
      say("note: %s: %s", strcmp(o.coarse, "-") == 0 ? "standard input" : o.coarse, why);
    if (o.mesh_unit > 1) { /* into metres; m is 1 */
      scale_mesh(&m, units[o.mesh_unit - 1].metres);
      scale_mesh(&mc, units[o.mesh_unit - 1].metres);
    }
  }

  s = pfam_panel_solve(&m, o.ref, o.density, &o.po, &res, why);
  if (s != PFAM_OK) {
    rc = fail(o.mesh != NULL ? o.mesh : "canopy", s, why);
    goto out;
  }
  if (o.richardson) {
    s = pfam_panel_solve(&mc, o.ref, o.density, &o.po, &coarse, why);
    if (s != PFAM_OK) {
      rc = fail(o.coarse != NULL ? o.coarse : "coarse canopy", s, why);
      goto out;
    }
    s = pfam_panel_richardson(&coarse.A, (double)coarse.panels, &res.A, (double)res.panels, 1.0,
                              &Rx);
    if (s != PFAM_OK) {
      char reason[PFAM_WHY_LEN];
      if (!((double)coarse.panels <= 2.0 / 3.0 * (double)res.panels))
        snprintf(reason, sizeof reason,
                 "the coarse mesh has %zu panels and the fine one %zu: the coarse one must "
                 "have at most 2/3 of the fine one's",
                 coarse.panels, res.panels);
      else if (s == PFAM_EDOM)
        snprintf(reason, sizeof reason,
                 "the two results differ by more than a quarter of the largest mass: not two "
                 "meshes of one body, or too coarse to extrapolate from");
      else
        snprintf(reason, sizeof reason,
                 "the extrapolated matrix is not positive semi-definite: the meshes are too "
                 "coarse, or the error does not fall as 1/N");
      rc = fail("Richardson extrapolation", s, reason);
      goto out;
    }
  }
  if (res.size_ratio > 8.0) /* the matrix is right for the mesh, but the mesh is coarse somewhere */
    say("warning: the largest panel is %.3g times the median one; the error is that of the "
        "largest panels, not about 8/N: refine the mesh where they are",
        res.size_ratio);
  /* --method auto chose dense: the fast method's options went unused */
  unused_fast = res.method == PFAM_PANEL_DENSE && (o.have_far || o.have_threads);
  if (unused_fast)
    say("warning: %s not used: --method auto chose the dense method for %zu unknowns (the fast "
        "one runs from %d)",
        o.have_far && o.have_threads ? "--far-tolerance and --threads"
        : o.have_far                 ? "--far-tolerance"
                                     : "--threads",
        res.unknowns, PFAM_PANEL_FAST_FROM);
  A = o.richardson ? &Rx : &res.A;
  bb = mesh_box(&m);
  have_centres = centres(&o, A, &bb, &a_pc, &a_rc);
  if (o.canopy) {
    if ((s = pfam_arched_terms(&o.c, &param)) == PFAM_OK)
      s = pfam_matrix(&param, o.density, o.ref, &Ap);
    have_param = s == PFAM_OK;
    if (!have_param) /* say why the comparison is missing */
      say("no parametric comparison: %s", pfam_strerror(s));
  }
  why[0] = '\0';
  e.status = mesh_air(&m, o.density, &e, why);
  if (e.status != PFAM_OK) /* the matrix stands; say why the air is missing */
    say("no enclosed air: %s%s%s", pfam_strerror(e.status), why[0] ? ": " : "", why);


  if (o.format == PFAMP_FORMAT_CSV) {
    print_csv(&o, &res, A, have_centres, a_pc, a_rc, &e, &bb);
  } else if (o.format == PFAMP_FORMAT_SDF) {
    print_sdf(&o, &res, A, &e, &bb);
  } else if (o.format == PFAMP_FORMAT_JSON) {
    printf("{\"source\":\"%s\",", o.canopy ? "canopy" : "mesh");
    if (o.canopy) { /* the canopy meshed, and the radius of the arc meshed */
      printf("\"canopy\":");
      pfamp_report_canopy_json(&o.c);
      printf(",\"mesh_arc_radius\":%.17g,", mesh_arc_radius(&o.c));
      printf("\"section\":{\"kind\":\"%s\",\"camber\":%.17g,\"camber_position\":%.17g,"
             "\"thickness_ratio\":%.17g},",
             section_name(o.section.kind), o.section.camber, o.section.camber_position,
             o.c.thickness / o.c.chord);
    }
    printf("\"A\":");
    pfamp_report_matrix_json(A);
    if (o.richardson) {
      printf(",\"A_fine\":");
      pfamp_report_matrix_json(&res.A);
      printf(",\"A_coarse\":");
      pfamp_report_matrix_json(&coarse.A);
      printf(",\"panels_coarse\":%zu", coarse.panels);
    }
    printf(",\"method\":\"%s\",\"far_order\":%d,\"opening_angle\":%.17g",
           res.method == PFAM_PANEL_FAST ? "fast" : "dense", res.far_order, res.opening_angle);
    printf(",\"panels\":%zu,\"unknowns\":%zu,\"asymmetry\":%.17g,\"iterations\":%d,"
           "\"bytes\":%zu,\"seconds\":%.17g,\"seconds_assembly\":%.17g,\"seconds_solve\":%.17g,"
           "\"size_ratio\":%.17g,",
           res.panels, res.unknowns, res.asymmetry, res.iterations, res.bytes, res.seconds,
           res.seconds_assembly, res.seconds_solve, res.size_ratio);
    printf("\"density\":%.17g,\"reference_point\":[%.17g,%.17g,%.17g]", o.density, o.ref[0],
           o.ref[1], o.ref[2]);
    if (have_centres)
      printf(",\"a_pc\":%.17g,\"a_rc\":%.17g", a_pc, a_rc);
    if (have_param) {
      printf(",\"parametric\":");
      pfamp_report_matrix_json(&Ap);
    }
    if (e.status == PFAM_OK)
      printf(",\"enclosed_air\":{\"volume\":%.17g,\"mass\":%.17g,\"centroid\":[%.17g,%.17g,"
             "%.17g]}",
             e.volume, e.mass, e.G[0], e.G[1], e.G[2]);
    printf(",\"length_unit\":\"%s\"", length_unit(&o));
    if (o.mesh_unit != 0)
      printf(",\"mesh_unit\":\"%s\"", units[o.mesh_unit - 1].name);
    if (o.canopy || o.mesh_axes != 0)
      printf(",\"mesh_axes\":\"%s\"", o.canopy ? "frd" : axes_name(o.mesh_axes));
    else
      printf(",\"mesh_axes\":null");
    printf(",\"bounding_box\":{\"min\":[%.17g,%.17g,%.17g],\"max\":[%.17g,%.17g,%.17g]}",
           bb.lo[0] + 0.0, bb.lo[1] + 0.0, bb.lo[2] + 0.0, bb.hi[0] + 0.0, bb.hi[1] + 0.0,
           bb.hi[2] + 0.0);
    printf(",\"warnings\":[");
    for (i = 0; i < said.n; ++i) {
      printf("%s", i ? "," : "");
      pfamp_report_json_string(said.text[i]);
    }
    printf("]}\n");
  } else {
    printf("parafoil_am %s: panel method, %s\n\n", pfam_version(),
           o.canopy ? "canopy of Barrows (2002), Figs. 3-5" : o.mesh);
    if (o.canopy) {
      pfamp_report_canopy_text(&o.c);
      printf("  meshed: %.6g wide, on an arc of radius %.6g\n", o.c.span, mesh_arc_radius(&o.c));
      printf("  section: %s, %.4g thick over the chord, ", section_name(o.section.kind),
             o.c.thickness / o.c.chord);
      if (o.section.camber > 0.0 && o.section.kind != PFAM_SECTION_CLARKY)
        printf("camber %.4g at %.4g of the chord\n\n", o.section.camber,
               o.section.camber_position);
      else
        printf("camber %.4g\n\n", o.section.camber);
    }
    print_matrix_text(o.richardson ? "A, Richardson-extrapolated (rows and columns u v w p q r):"
                                   : "A (rows and columns u v w p q r):",
                      A);
    printf("\nabout (%g, %g, %g), density %g\n", o.ref[0], o.ref[1], o.ref[2], o.density);
    printf("body (its bounding box): x %g to %g, y %g to %g, z %g to %g\n", bb.lo[0] + 0.0,
           bb.hi[0] + 0.0, bb.lo[1] + 0.0, bb.hi[1] + 0.0, bb.lo[2] + 0.0, bb.hi[2] + 0.0);
    printf("lengths %s\n", unit_text(&o));
    if (!o.canopy)
      printf("mesh axes: %s\n",
             o.mesh_axes == 2   ? "flu (x forward, y left, z up); the centres from the matrix "
                                  "turned into frd"
             : o.mesh_axes == 1 ? "frd (x forward, y right, z down)"
                                : "not given; the centres take frd (x forward, y right, z down)");
    if (have_centres)
      printf("centres (Eqs. 56-57): a_pc = %.6g, a_rc = %.6g (heights above the origin)\n", a_pc,
             a_rc);
    if (e.status == PFAM_OK)
      printf("enclosed air (real mass, not in A): volume %.6g, mass %.6g, centroid (%g, %g, %g)\n",
             e.volume, e.mass, e.G[0], e.G[1], e.G[2]);
    if (have_param) {
      printf("\n");
      print_matrix_text("for comparison, the parametric model (Barrows arched, pfam_matrix; "
                        "elliptic sections):",
                        &Ap);
    }
    printf("\ndiagnostics: %zu panels (%zu unknowns per system), asymmetry %.2e, "
           "%d GMRES iterations,\n  %.3f s (assembly %.3f s, solve %.3f s), %.1f MB, "
           "largest panel %.3g times the median\n",
           res.panels, res.unknowns, res.asymmetry, res.iterations, res.seconds,
           res.seconds_assembly, res.seconds_solve, (double)res.bytes / 1e6, res.size_ratio);
    if (res.method == PFAM_PANEL_FAST)
      printf("  fast method: expansions of order %d, opening angle %.2f\n", res.far_order,
             res.opening_angle);
    else
      printf("  dense method%s\n", unused_fast ? " (auto's choice: the fast method's options "
                                                 "are not used)"
                                               : "");
    if (o.richardson)
      printf("  Richardson from %zu and %zu panels (error taken as O(1/N))\n", coarse.panels,
             res.panels);
    for (i = 0; i < said.n; ++i)
      printf("%s%s\n", i ? "  " : "\nwarnings and notes (also on stderr):\n  ", said.text[i]);
  }
  rc = 0;
out:
  pfam_mesh_free(&m);
  pfam_mesh_free(&mc);
  return pfamp_output_exit(PROG, rc);
}
