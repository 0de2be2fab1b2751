/*
 * pfam-print: print the apparent-mass matrix A_o of a parafoil canopy.
 *
 * Models: Barrows' arched (default) and flat wings, Lissaman-Brown (1993), and the
 * corrected model (Barrows' terms times factors fitted to the panel method), which
 * refuses a canopy outside the box it was fitted over.
 * Default: the arched wing of Barrows (2002), b = 3, c = 1, t = 0.15,
 * Theta = 0.611 rad, R = (b - t)/(2 sin Theta) = 2.484; about the confluence point, rho = 1.
 *
 * Formats: text, json, csv (a header line and one data line) and sdf
 * (SDFormat's <fluid_added_mass>, in Gazebo's link frame; docs/simulators.md),
 * which needs --density: no density is assumed for SI output. An option
 * the chosen model does not use is a usage error.
 *
 * Exit status: 0 success, 1 a value the library rejects or an output error,
 * 2 a usage error.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <parafoil_am/parafoil_am.h>

#include "cli.h"
#include "failure.h"
#include "output.h"
#include "report.h"

#define PROG "pfam-print"

enum model { MODEL_ARCHED, MODEL_FLAT, MODEL_LB, MODEL_CORRECTED };

/* The air enclosed by the canopy (pfam_enclosed_air_matrix): real mass,
 * shown beside the apparent mass at the same density. */
typedef struct air {
  double volume, mass;             /* length^3, mass */
  double G[3];                     /* the centroid from the confluence point, body axes */
  pfam_mat3 J;                     /* the inertia about G, body axes */
  pfam_mat6 A;                     /* the 6x6 about O */
  pfam_status status;              /* PFAM_OK, or why there is none (the rest unset) */
  int of_canopy;                   /* with a status: the canopy is at fault, not the density or O */
  char why[PFAM_DIAG_MESSAGE_LEN]; /* with a status: the diag's message */
} air;

typedef struct options {
  pfamp_cli_canopy cc; /* the flags; canopy below once the geometry rule is applied */
  int have_kA, have_kB, have_hstar, have_density; /* given */
  pfam_canopy canopy;
  enum model model;
  double ref[3];
  double density;
  pfamp_cli_format format;
} options;

static void usage(FILE *f)
{
  fprintf(f,
          "usage: " PROG " [options]\n"
          "Print the 6x6 apparent-mass matrix A_o of a parafoil canopy (Barrows 2002).\n"
          "\n"
          "geometry (any consistent length unit):\n"
          "%s"
          "model:\n"
          "  --model barrows|flat|lissaman-brown|corrected   [barrows]\n"
          "                      barrows: Barrows' arched wing (Eqs. 43-55; arched\n"
          "                      is another name for it);\n"
          "                      flat: Barrows' flat wing (Eqs. 34-39), Theta set to 0;\n"
          "                      lissaman-brown: the 1993 ellipsoid-based model;\n"
          "                      corrected: Barrows' terms times factors fitted to\n"
          "                      the panel method (docs/accuracy.md), for b/c in\n"
          "                      [2, 6], t/c in [0.08, 0.25] and Theta in [0, 60 deg]\n"
          "                      only: a canopy outside is refused (exit status 1)\n"
          "  --flat              the same as --model flat\n"
          "  An option the model does not use is a usage error: --kA, --kB and\n"
          "  --hstar with corrected (its fit replaces them), --kA and --kB with\n"
          "  lissaman-brown (its own constants), --hstar and a --half-angle other\n"
          "  than 0 with flat; json lists the canopy's members the model ignores.\n"
          "reference point and density:\n"
          "  --ref X,Y,Z         O relative to the confluence point, body axes\n"
          "                      (x forward, y right, z down) [0,0,0]\n"
          "  --density RHO       air density; sdf needs it given (in kg/m^3;\n"
          "                      sea-level air is 1.225)      [1]\n"
          "output:\n"
          "  --format text|json|csv|sdf                       [text]\n"
          "                      text: a report, and the air the canopy encloses\n"
          "                      (real mass, at --density: its volume, mass,\n"
          "                      centroid, inertia and 6x6 about O; left out,\n"
          "                      with a note on stderr, for an arc too tight for\n"
          "                      the body to have a volume of its own);\n"
          "                      json: one object, every input and result, the\n"
          "                      model as --model names it;\n"
          "                      csv: a header line and one data line, the\n"
          "                      columns model, span, chord, thickness,\n"
          "                      arc_radius, arc_half_angle, k_A, k_B, hstar,\n"
          "                      density, ref_x, ref_y, ref_z, m11, m22, m33,\n"
          "                      I11, I22, I33 (per unit density), a_pc, a_rc,\n"
          "                      A11, A12, ..., A66 (row by row, 1-based), then\n"
          "                      the enclosed air's air_volume, air_mass, air_x,\n"
          "                      air_y, air_z (its centroid) and air_Jxx, air_Jyy,\n"
          "                      air_Jzz, air_Jxy, air_Jxz, air_Jyz (its inertia\n"
          "                      tensor about the centroid);\n"
          "                      sdf: SDFormat's <fluid_added_mass> (1.10 and\n"
          "                      later) for a Gazebo link whose origin is O,\n"
          "                      in the link frame x forward, y left, z up\n"
          "                      (entries with one index among v w q r change\n"
          "                      sign); give --density in kg/m^3, lengths in m;\n"
          "                      a comment before it gives the density, the\n"
          "                      canopy's lengths and its enclosed air\n"
          "  --help              this text\n"
          "\n"
          "Numbers in json, csv and sdf have 17 significant digits: they read back\n"
          "as the same doubles. docs/simulators.md shows how to use them.\n"
          "\n"
          "Values may also be given as --flag=VALUE. Exit status: 0 success,\n"
          "1 a value the library rejects or an output error, 2 a usage error.\n",
          pfamp_cli_canopy_help);
}

static int usage_error(const char *fmt, const char *arg)
{
  return pfamp_cli_usage_line(PROG, fmt, arg);
}

/* the options that take a value */
static int known(const char *name)
{
  static const char names[][20] = {
      "--span", "--chord", "--thickness", "--radius",  "--half-angle", "--half-angle-deg", "--kA",
      "--kB",   "--hstar", "--ref",       "--density", "--format",     "--model"};
  size_t i;
  for (i = 0; i < sizeof names / sizeof names[0]; ++i)
    if (strcmp(name, names[i]) == 0)
      return 1;
  return 0;
}

/* The canopy members the model does not use (terms.h), as json names
 * them: none for Barrows' arched wing. */
static const char *const *unused_members(enum model m)
{
  static const char *const none[] = {NULL}, *const corrected[] = {"k_A", "k_B", "hstar", NULL},
                           *const lb[] = {"k_A", "k_B", NULL},
                           *const flat[] = {"arc_half_angle", "hstar", NULL};
  return m == MODEL_CORRECTED ? corrected : m == MODEL_LB ? lb : m == MODEL_FLAT ? flat : none;
}

/* An option the model would ignore is a usage error: its value would be
 * echoed as if it had counted. Returns 0 or the exit status. */
static int used_by_model(const options *o)
{
  if (o->model == MODEL_CORRECTED && (o->have_kA || o->have_kB || o->have_hstar))
    return usage_error("%s is not used by the corrected model: its fitted factors replace k_A, "
                       "k_B and h* (leave it out, or use --model barrows)",
                       o->have_kA   ? "--kA"
                       : o->have_kB ? "--kB"
                                    : "--hstar");
  if (o->model == MODEL_LB && (o->have_kA || o->have_kB))
    return usage_error("%s is not used by the Lissaman-Brown model: its constants 0.666 and "
                       "0.267 stand for k_A and k_B (leave it out)",
                       o->have_kA ? "--kA" : "--kB");
  if (o->model == MODEL_FLAT && o->have_hstar)
    return usage_error("%s", "--hstar is not used by the flat model: h* (Eq. 43) is the arch's "
                             "(leave it out)");
  if (o->model == MODEL_FLAT && o->cc.angle && o->cc.c.arc_half_angle != 0.0)
    return usage_error("%s", "--half-angle is not used by the flat model, which sets Theta to 0 "
                             "(leave it out, or use --model barrows)");
  if (o->format == PFAMP_FORMAT_SDF && !o->have_density)
    return usage_error("%s", pfamp_report_density_needed);
  return 0;
}

/* Returns 0 to go on, or the exit status. */
static int parse_args(int argc, char **argv, options *o)
{
  pfamp_cli it;
  int r;
  pfamp_cli_init(&it, argc, argv);
  while ((r = pfamp_cli_next(&it)) != 0) {
    const char *val;
    int k;
    if (r < 0)
      return pfamp_cli_bad_argument(PROG, &it);
    if (strcmp(it.name, "--help") == 0) {
      usage(stdout);
      exit(pfamp_output_stdout(PROG));
    }
    if (strcmp(it.name, "--flat") == 0) {
      if (it.eq != NULL)
        return usage_error("option '%s' takes no value", it.name);
      o->model = MODEL_FLAT;
      continue;
    }
    if (!known(it.name))
      return usage_error("unknown option '%s'", argv[it.i]);
    val = pfamp_cli_value(&it);
    if (val == NULL)
      return usage_error("option '%s' needs a value", it.name);

    k = pfamp_cli_canopy_flag(it.name, val, &o->cc);
    if (k < 0)
      return pfamp_cli_bad_value(PROG, it.name, val);
    if (k > 0) {
      o->have_kA |= strcmp(it.name, "--kA") == 0;
      o->have_kB |= strcmp(it.name, "--kB") == 0;
      o->have_hstar |= strcmp(it.name, "--hstar") == 0;
      continue;
    }
    if (strcmp(it.name, "--density") == 0) {
      if (!pfamp_cli_double(val, &o->density))
        return pfamp_cli_bad_value(PROG, it.name, val);
      o->have_density = 1;
    } else if (strcmp(it.name, "--ref") == 0) {
      if (!pfamp_cli_vec3(val, o->ref))
        return usage_error("--ref wants X,Y,Z, got '%s'", val);
    } else if (strcmp(it.name, "--model") == 0) {
      if (strcmp(val, "barrows") == 0 || strcmp(val, "arched") == 0)
        o->model = MODEL_ARCHED;
      else if (strcmp(val, "flat") == 0)
        o->model = MODEL_FLAT;
      else if (strcmp(val, "lissaman-brown") == 0)
        o->model = MODEL_LB;
      else if (strcmp(val, "corrected") == 0)
        o->model = MODEL_CORRECTED;
      else
        return usage_error("--model wants barrows, flat, lissaman-brown or corrected, got '%s'",
                           val);
    } else { /* --format */
      if (!pfamp_cli_format_parse(val, &o->format))
        return usage_error("--format wants text, json, csv or sdf, got '%s'", val);
    }
  }
  return used_by_model(o);
}

/* the name --model takes: what json, csv and text print reads back */
static const char *model_key(enum model m)
{
  return m == MODEL_FLAT        ? "flat"
         : m == MODEL_LB        ? "lissaman-brown"
         : m == MODEL_CORRECTED ? "corrected"
                                : "barrows";
}

static const char *model_title(enum model m)
{
  return m == MODEL_FLAT        ? "Barrows (2002) flat-wing model"
         : m == MODEL_LB        ? "Lissaman and Brown (1993) model"
         : m == MODEL_CORRECTED ? "corrected model (Barrows 2002 with factors fitted to the "
                                  "panel method)"
                                : "Barrows (2002) arched-wing model";
}

static void print_json(const options *o, const pfam_terms *t, const pfam_mat6 *A, const air *e)
{
  int i, j;
  const pfam_canopy *c = &o->canopy;
  const char *const *u = unused_members(o->model);
  printf("{\"model\":\"%s\",", model_key(o->model));
  printf("\"canopy\":");
  pfamp_report_canopy_json(c);
  printf(",\"unused\":[");
  for (i = 0; u[i] != NULL; ++i)
    printf("%s\"%s\"", i ? "," : "", u[i]);
  printf("],");
  printf("\"terms\":{\"m11\":%.17g,\"m22\":%.17g,\"m33\":%.17g,\"I11\":%.17g,\"I22\":%.17g,"
         "\"I33\":%.17g,\"a_pc\":%.17g,\"a_rc\":%.17g},",
         t->m[0], t->m[1], t->m[2], t->I[0], t->I[1], t->I[2], t->a_pc, t->a_rc);
  printf("\"density\":%.17g,\"reference_point\":[%.17g,%.17g,%.17g],\"A\":", o->density, o->ref[0],
         o->ref[1], o->ref[2]);
  pfamp_report_matrix_json(A);
  if (e->status != PFAM_OK) { /* left out; stderr says why */
    printf("}\n");
    return;
  }
  printf(",\"enclosed_air\":{\"volume\":%.17g,\"mass\":%.17g,\"centroid\":[%.17g,%.17g,%.17g],"
         "\"J_centroid\":[",
         e->volume, e->mass, e->G[0], e->G[1], e->G[2]);
  for (i = 0; i < 3; ++i) {
    printf("%s[", i ? "," : "");
    for (j = 0; j < 3; ++j)
      printf("%s%.17g", j ? "," : "", e->J.m[i][j]);
    printf("]");
  }
  printf("],\"A\":");
  pfamp_report_matrix_json(&e->A);
  printf("}}\n");
}

/* One header line and one data line (the columns are listed in --help). */
static void print_csv(const options *o, const pfam_terms *t, const pfam_mat6 *A, const air *e)
{
  const pfam_canopy *c = &o->canopy;
  const double v[] = {c->span,           c->chord, c->thickness, c->arc_radius,
                      c->arc_half_angle, c->k_A,   c->k_B};
  const double w[] = {o->density, o->ref[0], o->ref[1], o->ref[2], t->m[0], t->m[1],
                      t->m[2],    t->I[0],   t->I[1],   t->I[2],   t->a_pc, t->a_rc};
  const double x[] = {e->volume,    e->mass,      e->G[0],      e->G[1],
                      e->G[2],      e->J.m[0][0], e->J.m[1][1], e->J.m[2][2],
                      e->J.m[0][1], e->J.m[0][2], e->J.m[1][2]};
  size_t i;
  printf("model,span,chord,thickness,arc_radius,arc_half_angle,k_A,k_B,hstar,density,ref_x,"
         "ref_y,ref_z,m11,m22,m33,I11,I22,I33,a_pc,a_rc");
  pfamp_report_matrix_csv_header();
  printf(",air_volume,air_mass,air_x,air_y,air_z,air_Jxx,air_Jyy,air_Jzz,air_Jxy,air_Jxz,"
         "air_Jyz");
  printf("\n%s", model_key(o->model));
  for (i = 0; i < sizeof v / sizeof v[0]; ++i) {
    printf(",");
    pfamp_report_number(v[i]);
  }
  printf(",%s", c->hstar == PFAM_HSTAR_ARC ? "arc" : "quarter-theta");
  for (i = 0; i < sizeof w / sizeof w[0]; ++i) {
    printf(",");
    pfamp_report_number(w[i]);
  }
  pfamp_report_matrix_csv(A);
  for (i = 0; i < sizeof x / sizeof x[0]; ++i) {
    printf(",");
    if (e->status == PFAM_OK) /* empty fields when there is none */
      pfamp_report_number(x[i]);
  }
  printf("\n");
}

/* SDFormat's <fluid_added_mass>, after a comment that says what it is (no
 * "--" inside it, which XML forbids in a comment). */
static void print_sdf(const options *o, const pfam_mat6 *A, const air *e)
{
  pfam_mat6 L;
  pfamp_report_link_frame(A, &L);
  printf("<!-- parafoil_am %s, pfam-print: %s, density %.9g kg/m^3.\n", pfam_version(),
         model_title(o->model), o->density);
  printf("     About O = (%.9g, %.9g, %.9g) m from the confluence point in body\n", o->ref[0] + 0.0,
         o->ref[1] + 0.0, o->ref[2] + 0.0);
  printf("     axes (x forward, y right, z down): the link origin must be there.\n");
  printf("     Entries in the link frame: x forward, y left, z up.\n");
  pfamp_report_sdf_canopy(&o->canopy);
  /* the air's centroid from the link origin, turned into the link frame */
  if (e->status != PFAM_OK) {
    if (e->of_canopy)
      printf("     No enclosed air for this canopy: %s. -->\n", pfam_strerror(e->status));
    else
      printf("     No enclosed air: %s. -->\n", e->why);
    pfamp_report_sdf_element(&L);
    return;
  }
  printf("     The enclosed air is real mass, for <mass> and <inertia>, not here:\n");
  printf("     mass %.9g, volume %.9g, centroid (%.9g, %.9g, %.9g)\n", e->mass, e->volume,
         e->G[0] - o->ref[0] + 0.0, -(e->G[1] - o->ref[1]) + 0.0, -(e->G[2] - o->ref[2]) + 0.0);
  printf("     from the link origin in the link frame; inertia about the centroid\n");
  printf("     ixx %.9g, iyy %.9g, izz %.9g,\n", e->J.m[0][0], e->J.m[1][1], e->J.m[2][2]);
  printf("     ixy %.9g, ixz %.9g, iyz %.9g. -->\n", -e->J.m[0][1] + 0.0, -e->J.m[0][2] + 0.0,
         e->J.m[1][2] + 0.0);
  pfamp_report_sdf_element(&L);
}

static void print_text(const options *o, const pfam_terms *t, const pfam_mat6 *A, const air *e)
{
  const pfam_canopy *c = &o->canopy;
  printf("parafoil_am %s: %s (--model %s)\n\n", pfam_version(), model_title(o->model),
         model_key(o->model));
  pfamp_report_canopy_text(c);
  if (o->model == MODEL_CORRECTED)
    printf("  (k_A, k_B and h* are checked but not used: the fit replaces them)\n");
  else if (o->model == MODEL_LB)
    printf("  (k_A and k_B are checked but not used: the model's constants stand for them)\n");
  else if (o->model == MODEL_FLAT)
    printf("  (h* is not used: it is the arch's)\n");
  printf("\n");
  printf("terms, per unit density\n");
  printf("  m11  %-12.6g m22  %-12.6g m33  %.6g\n", t->m[0], t->m[1], t->m[2]);
  printf("  I11  %-12.6g I22  %-12.6g I33  %.6g\n", t->I[0], t->I[1], t->I[2]);
  printf("  a_pc %-12.6g a_rc %-12.6g (heights above the confluence point)\n\n", t->a_pc, t->a_rc);
  printf("A_o about O = (%g, %g, %g) from the confluence point (x fwd, y right, z down),\n",
         o->ref[0], o->ref[1], o->ref[2]);
  printf("density %g; state order [u v w p q r]\n\n", o->density);
  pfamp_report_matrix_text(A);
  if (e->status != PFAM_OK) {
    if (e->of_canopy)
      printf("\nenclosed air: none for this canopy (%s)\n", pfam_strerror(e->status));
    else
      printf("\nenclosed air: none: %s (%s)\n", e->why, pfam_strerror(e->status));
    return;
  }
  printf("\nenclosed air (real mass: add it to the solid mass's matrix, not to A_o)\n");
  printf("  volume %-12.6g mass %-12.6g at density %g\n", e->volume, e->mass, o->density);
  printf("  centroid (%g, %g, %g) from the confluence point\n", e->G[0], e->G[1], e->G[2]);
  printf("  inertia about the centroid: Jxx %-12.6g Jyy %-12.6g Jzz %.6g\n", e->J.m[0][0],
         e->J.m[1][1], e->J.m[2][2]);
  printf("                              Jxy %-12.6g Jxz %-12.6g Jyz %.6g\n", e->J.m[0][1],
         e->J.m[0][2], e->J.m[1][2]);
  printf("\nA_air about O (pfam_enclosed_air_matrix)\n\n");
  pfamp_report_matrix_text(&e->A);
}

/* The enclosed air at the density of the apparent mass. The geometry comes
 * from the air of unit density, so that no density underflows it: the
 * matrix about c gives the volume and the centroid (A_c = [V I, -V G^x;
 * V G^x, J_c], air.h), the one about the centroid the inertia per unit
 * density; the mass and inertia are those times the density, and the 6x6
 * about O is taken at the density itself. Returns the status of the first
 * call that fails. */
static pfam_status enclosed_air(const options *o, air *e, pfam_diag *d)
{
  static const double c[3] = {0.0, 0.0, 0.0};
  pfam_mat6 Ac, AG;
  pfam_status s = pfam_enclosed_air_matrix(&o->canopy, 1.0, c, &Ac, d);
  int i, j;
  if (s != PFAM_OK)
    return s;
  e->volume = Ac.m[0][0];
  e->mass = o->density * e->volume;
  e->G[0] = Ac.m[1][5] / e->volume + 0.0;
  e->G[1] = -Ac.m[0][5] / e->volume + 0.0;
  e->G[2] = Ac.m[0][4] / e->volume + 0.0;
  if (!isfinite(e->mass)) { /* the status itself: the analyzer cannot see through the call */
    (void)pfam_diag_fail(d, PFAM_EDOM, "density",
                         "the enclosed air's mass, density %g x volume %g, overflows", o->density,
                         e->volume);
    return PFAM_EDOM;
  }
  if ((s = pfam_enclosed_air_matrix(&o->canopy, 1.0, e->G, &AG, d)) != PFAM_OK ||
      (s = pfam_enclosed_air_matrix(&o->canopy, o->density, o->ref, &e->A, d)) != PFAM_OK)
    return s;
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j)
      e->J.m[i][j] = o->density * AG.m[3 + i][3 + j] + 0.0;
  return PFAM_OK;
}

int main(int argc, char **argv)
{
  options o;
  pfam_terms t;
  pfam_mat6 A;
  air e;
  pfam_status s;
  pfam_diag d = {0};
  int rc;

  pfamp_output_init();
  memset(&o, 0, sizeof o);
  pfamp_cli_canopy_init(&o.cc);
  o.model = MODEL_ARCHED;
  o.ref[0] = o.ref[1] = o.ref[2] = 0.0;
  o.density = 1.0;
  o.format = PFAMP_FORMAT_TEXT;
  rc = parse_args(argc, argv, &o);
  if (rc != 0)
    return rc;
  if (o.model == MODEL_FLAT) { /* no arc */
    o.cc.c.arc_half_angle = 0.0;
    o.cc.angle = 1;
  }
  if ((rc = pfamp_cli_canopy_finish(PROG, &o.cc)) != 0)
    return rc;
  o.canopy = o.cc.c;

  s = o.model == MODEL_FLAT        ? pfam_flat_terms(&o.canopy, &t, &d)
      : o.model == MODEL_LB        ? pfam_lissaman_brown_terms(&o.canopy, &t, &d)
      : o.model == MODEL_CORRECTED ? pfam_corrected_terms(&o.canopy, &t, &d)
                                   : pfam_arched_terms(&o.canopy, &t, &d);
  if (s != PFAM_OK) /* the corrected model does not extrapolate: say what does */
    return pfamp_fail(PROG, &d,
                      o.model == MODEL_CORRECTED && strstr(d.message, "fitted box") != NULL
                          ? "use --model barrows, or the panel method, pfam-panel"
                          : NULL);
  if (pfam_matrix(&t, o.density, o.ref, &A, &d) != PFAM_OK)
    return pfamp_fail(PROG, &d, NULL);
  /* a canopy the apparent-mass model takes but whose body has no volume of
   * its own: the matrix is printed without the air, and stderr says why */
  e.status = enclosed_air(&o, &e, &d);
  if (e.status != PFAM_OK) {
    static const char *const members[] = {"span",       "chord",  "thickness",
                                          "arc_radius", "canopy", "arc_half_angle",
                                          "k_A",        "k_B",    "hstar"};
    size_t k;
    e.of_canopy = 0; /* else the density or O: the overflow of a mass or an inertia */
    for (k = 0; k < sizeof members / sizeof members[0]; ++k)
      e.of_canopy |= strcmp(d.field, members[k]) == 0;
    snprintf(e.why, sizeof e.why, "%s", d.message);
    pfamp_warn(PROG, "no enclosed air", &d);
  }

  if (o.format == PFAMP_FORMAT_JSON)
    print_json(&o, &t, &A, &e);
  else if (o.format == PFAMP_FORMAT_CSV)
    print_csv(&o, &t, &A, &e);
  else if (o.format == PFAMP_FORMAT_SDF)
    print_sdf(&o, &A, &e);
  else
    print_text(&o, &t, &A, &e);
  return pfamp_output_exit(PROG, 0);
}
