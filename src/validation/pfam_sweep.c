/*
 * pfam-sweep: the panel method over a grid of canopies, for the design-space
 * map of docs/accuracy.md. Each canopy (AR = b/c, t/c, Theta; c = 1) is
 * solved on two meshes with the symmetry plane and extrapolated by
 * Richardson (pfam_panel_richardson, p = 1); the eight terms (Eqs. 28, 29,
 * 56, 57 of Barrows 2002) of the extrapolated matrix about the confluence
 * point are written as CSV beside those of the parametric models for the
 * same canopy.
 *
 * Geometry: b = AR c, t = (t/c) c, R = (b - t) / (2 sin Theta), so that the
 * span is 2 R sin(Theta) + t exactly (pfam_canopy_from_span_angle). A flat
 * wing (Theta = 0) has R = 2.5 c, the paper's; R then only places its
 * centre.
 *
 * usage: pfam-sweep [--ar LIST] [--tc LIST] [--theta LIST] [--random K]
 *                   [--seed S] [--n-around N] [--section S] [--camber F]
 *                   [--out FILE] [--check FILE] [--quiet]
 *   LIST is comma-separated; --theta is in degrees. The default grid is the
 *   map's: AR 2,3,4,5,6; t/c 0.08,0.11,0.15,0.2,0.25; Theta 0,10,...,60.
 *   --random K: K canopies drawn uniformly in the box spanned by the lists'
 *   extremes instead of the grid (deterministic for a seed).
 *   --n-around N: faces around a section on the fine mesh (default 80, the
 *   map's; the coarse mesh has half). Faces along the span: 2 round(N AR / 6), so
 *   panels stay about square at every AR; rings on each cap: N / 10.
 *   --section ellipse|naca4:MPXX|clarky (pfam_section_parse): the sections'
 *   shape; their thickness is the grid's t/c, so the digits XX are not used
 *   and each row's section column names the NACA section it computed
 *   (naca4:2412 at t/c 0.15 is written naca4:2415).
 *   --camber F replaces the section's maximum camber (pfam_section).
 *   --check FILE: compare every row computed with the row of FILE for the
 *   same canopy and section, made with the same meshes (relative 1e-6 on
 *   every term), and exit 1 on a difference or a missing row. The row's
 *   AR, t/c and Theta are written with the digits that read back as the
 *   same doubles (6 at least), so that a run's own output checks.
 *   --out FILE: written when every canopy succeeded, beside FILE and renamed
 *   into place (checked before the runs); without it, the CSV goes to
 *   standard output. An option is given at most once. Exit status 0,
 *   1 (a canopy failed, a check failed, or an output error), 2 (usage).
 */
#define _POSIX_C_SOURCE 200809L /* clock_gettime */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <parafoil_am/panel.h>
#include <parafoil_am/parafoil_am.h>

#include "eight_terms.h"
#include "failure.h"
#include "output.h"

#define PI 3.14159265358979323846
#define MAXLIST 64
#define NCOL 8

static const char *const term_names[NCOL] = {"m11", "m22", "m33",  "I11",
                                             "I22", "I33", "a_pc", "a_rc"};

typedef struct list {
  double v[MAXLIST];
  int n;
} list;

typedef struct options {
  list ar, tc, theta;
  int random, n_around, quiet;
  unsigned long seed;
  const char *out, *check;
  char section_name[64]; /* the spec, and ";camber=F" when --camber is given */
  pfam_section section;
} options;

#define USAGE                                                                                      \
  "usage: pfam-sweep [--ar LIST] [--tc LIST] [--theta LIST (deg)] [--random K]\n"                  \
  "                  [--seed S] [--n-around N] [--section S] [--camber F]\n"                       \
  "                  [--out FILE] [--check FILE] [--quiet]\n"

/* A usage error in one line: "pfam-sweep: --opt wants ...; see --help". */
static int usage(const char *msg, const char *opt)
{
  fprintf(stderr, "pfam-sweep: %s%s%s; see --help\n", opt != NULL ? opt : "",
          opt != NULL ? " " : "", msg);
  return 2;
}

/* The significant digits, 6 at least, with which %.*g prints v so that it
 * reads back as v: the CSV's AR, t/c and Theta, which --check matches. */
static int exact_digits(double v)
{
  char buf[64];
  int p;
  for (p = 6; p < 17; ++p) {
    snprintf(buf, sizeof buf, "%.*g", p, v);
    if (strtod(buf, NULL) == v)
      break;
  }
  return p;
}

static int parse_list(const char *s, list *l)
{
  char *end;
  l->n = 0;
  for (;;) {
    double x;
    errno = 0;
    x = strtod(s, &end);
    if (end == s || errno != 0 || !isfinite(x) || l->n == MAXLIST)
      return -1;
    l->v[l->n++] = x;
    if (*end == '\0')
      return 0;
    if (*end != ',')
      return -1;
    s = end + 1;
  }
}

static void set_list(list *l, const double *v, int n)
{
  int i;
  for (i = 0; i < n; ++i)
    l->v[i] = v[i];
  l->n = n;
}

static void from_terms(const pfam_terms *p, double t[NCOL])
{
  int i;
  for (i = 0; i < 3; ++i) {
    t[i] = p->m[i];
    t[3 + i] = p->I[i];
  }
  t[6] = p->a_pc;
  t[7] = p->a_rc;
}

typedef struct point {
  double ar, tc, theta_deg;
} point;

/* "AR 3.1234567, t/c 0.15, Theta 30", the digits as the CSV has them */
static const char *point_name(const point *p, char *buf, size_t len)
{
  snprintf(buf, len, "AR %.*g, t/c %.*g, Theta %.*g", exact_digits(p->ar), p->ar,
           exact_digits(p->tc), p->tc, exact_digits(p->theta_deg), p->theta_deg);
  return buf;
}

typedef struct row {
  point p;
  pfam_canopy c;
  size_t n_coarse, n_fine;
  double seconds, change[NCOL], panel[NCOL], barrows_q[NCOL], barrows_arc[NCOL], lb[NCOL];
  int iterations;
  char section[80];
} row;

/* A failure of a canopy's row: "pfam-sweep: AR ..., t/c ..., Theta ...: "
 * and the library's line. Returns -1. */
static int refused(const point *p, const pfam_diag *d)
{
  char where[160], name[128];
  snprintf(where, sizeof where, "pfam-sweep: %s", point_name(p, name, sizeof name));
  (void)pfamp_fail(where, d, NULL);
  return -1;
}

static pfam_status make_canopy(const point *p, pfam_canopy *c, pfam_diag *d)
{
  const double th = p->theta_deg * PI / 180.0;
  if (th == 0.0)
    return pfam_canopy_make(p->ar, 1.0, p->tc, 2.5, 0.0, c, d);
  return pfam_canopy_from_span_angle(p->ar, 1.0, p->tc, th, c, d);
}

/* The canopy meshed with na faces around its sections, 2 round(na AR / 6)
 * (at least 2) along the span and na / 10 rings (at least 1) on each cap,
 * and solved with the symmetry plane. */
static pfam_status solve_at(const pfam_canopy *c, const pfam_section *sec, size_t na, double ar,
                            pfam_panel_result *r, pfam_diag *d)
{
  const double zero[3] = {0, 0, 0};
  const long ns = 2 * lround((double)na * ar / 6.0);
  pfam_canopy_mesh_options mo;
  pfam_panel_options o;
  pfam_mesh m;
  pfam_status s;
  if ((s = pfam_canopy_mesh_options_init(&mo, sizeof mo, d)) != PFAM_OK ||
      (s = pfam_panel_options_init(&o, sizeof o, d)) != PFAM_OK ||
      (s = pfam_panel_result_init(r, sizeof *r, d)) != PFAM_OK)
    return s;
  mo.section = *sec;
  mo.panels = 0;
  mo.n_around = na;
  mo.n_span = ns < 2 ? 2 : (size_t)ns;
  mo.n_tip = na / 10 > 0 ? na / 10 : 1;
  if ((s = pfam_mesh_canopy(c, &mo, &m, d)) != PFAM_OK)
    return s;
  o.symmetry = 1;
  s = pfam_panel_solve(&m, zero, 1.0, &o, r, d);
  pfam_mesh_free(&m);
  return s;
}

/* The section as the row's canopy has it: a NACA spec with the thickness
 * digits of the canopy's t/c (the mesh takes the canopy's thickness), the
 * ratio itself when it is no whole percentage. */
static void section_label(const options *o, double tc, char *buf, size_t len)
{
  const char *name = o->section_name;
  if (strncmp(name, "naca4:", 6) == 0) {
    const double pct = 100.0 * tc;
    const char *rest = name + 10; /* ";camber=..." or "" */
    if (fabs(pct - round(pct)) < 1e-9 && pct < 99.5)
      snprintf(buf, len, "naca4:%.2s%02d%s", name + 6, (int)round(pct), rest);
    else
      snprintf(buf, len, "naca4:%.2sxx;t/c=%.*g%s", name + 6, exact_digits(tc), tc, rest);
  } else {
    snprintf(buf, len, "%s", name);
  }
}

static int compute(const point *p, const options *o, row *w)
{
  pfam_panel_result rc, rf;
  pfam_mat6 A;
  pfam_terms t;
  pfam_diag d = {0};
  double fine[NCOL];
  int i;
  memset(w, 0, sizeof *w);
  w->p = *p;
  section_label(o, p->tc, w->section, sizeof w->section);
  d.index_base = 1;
  if (make_canopy(p, &w->c, &d) != PFAM_OK ||
      solve_at(&w->c, &o->section, (size_t)o->n_around / 2, p->ar, &rc, &d) != PFAM_OK ||
      solve_at(&w->c, &o->section, (size_t)o->n_around, p->ar, &rf, &d) != PFAM_OK ||
      pfam_panel_richardson(&rc.A, (double)rc.panels, &rf.A, (double)rf.panels, 1.0, &A, &d) !=
          PFAM_OK ||
      eight_terms(&A, w->panel, &d) != 0 || eight_terms(&rf.A, fine, &d) != 0)
    return refused(p, &d);
  w->n_coarse = rc.panels;
  w->n_fine = rf.panels;
  w->seconds = rc.seconds + rf.seconds;
  w->iterations = rc.iterations + rf.iterations;
  for (i = 0; i < NCOL; ++i) /* the centres' change in units of R */
    w->change[i] =
        i < 6 ? fabs(fine[i] / w->panel[i] - 1.0) : fabs(fine[i] - w->panel[i]) / w->c.arc_radius;
  /* the models, with the paper's constants, on the same canopy */
  if (pfam_arched_terms(&w->c, &t, &d) != PFAM_OK)
    return refused(p, &d);
  from_terms(&t, w->barrows_q);
  w->c.hstar = PFAM_HSTAR_ARC;
  if (pfam_arched_terms(&w->c, &t, &d) != PFAM_OK)
    return refused(p, &d);
  from_terms(&t, w->barrows_arc);
  if (pfam_lissaman_brown_terms(&w->c, &t, &d) != PFAM_OK)
    return refused(p, &d);
  from_terms(&t, w->lb);
  w->c.hstar = PFAM_HSTAR_QUARTER_THETA;
  return 0;
}

static void header(FILE *f)
{
  static const char *const groups[] = {"panel", "change", "barrows_q", "barrows_arc", "lb"};
  size_t g;
  int i;
  fprintf(f, "ar,tc,theta_deg,span,chord,thickness,arc_radius,panels_coarse,panels_fine,"
             "iterations,seconds");
  for (g = 0; g < sizeof groups / sizeof groups[0]; ++g)
    for (i = 0; i < NCOL; ++i)
      fprintf(f, ",%s_%s", groups[g], term_names[i]);
  fprintf(f, ",section\n");
}

/* the panel method's terms to 12 digits (they are good to about 3), the
 * models' to 17, so that a fit from the file sees the bits the library
 * computes */
static void put8(FILE *f, const double *v, int digits)
{
  int i;
  for (i = 0; i < NCOL; ++i)
    fprintf(f, ",%.*g", digits, v[i]);
}

static void write_row(FILE *f, const row *w)
{
  fprintf(f, "%.*g,%.*g,%.*g,%.17g,%.17g,%.17g,%.17g,%zu,%zu,%d,%.3f", exact_digits(w->p.ar),
          w->p.ar, exact_digits(w->p.tc), w->p.tc, exact_digits(w->p.theta_deg), w->p.theta_deg,
          w->c.span, w->c.chord, w->c.thickness, w->c.arc_radius, w->n_coarse, w->n_fine,
          w->iterations, w->seconds);
  put8(f, w->panel, 12);
  fprintf(f, ",%.3g,%.3g,%.3g,%.3g,%.3g,%.3g,%.3g,%.3g", w->change[0], w->change[1], w->change[2],
          w->change[3], w->change[4], w->change[5], w->change[6], w->change[7]);
  put8(f, w->barrows_q, 17);
  put8(f, w->barrows_arc, 17);
  put8(f, w->lb, 17);
  fprintf(f, ",%s\n", w->section);
}

/* --check: the panel terms of the row of FILE for the same (ar, tc, theta)
 * and section, which must have the same meshes */
static int check_row(const char *path, const row *w)
{
  FILE *f = fopen(path, "r");
  char line[8192], name[128];
  int found = 0, bad = 0;
  if (f == NULL) {
    fprintf(stderr, "pfam-sweep: %s: %s\n", path, strerror(errno));
    return -1;
  }
  while (!found && fgets(line, sizeof line, f) != NULL) {
    double v[11 + NCOL];
    char *s = line, *end;
    const char *sec = strrchr(line, ',');
    const size_t ls = strlen(w->section);
    int k;
    for (k = 0; k < 11 + NCOL; ++k) {
      v[k] = strtod(s, &end);
      if (end == s || (*end != ',' && k + 1 < 11 + NCOL))
        break;
      s = end + 1;
    }
    if (k < 11 + NCOL)
      continue; /* the header, or a short line */
    if (v[0] != w->p.ar || v[1] != w->p.tc || v[2] != w->p.theta_deg)
      continue; /* another canopy: the three read back as written (exact_digits) */
    if (sec == NULL || strncmp(sec + 1, w->section, ls) != 0 ||
        strspn(sec + 1 + ls, "\r\n") != strlen(sec + 1 + ls))
      continue; /* another section */
    found = 1;
    if (v[8] != (double)w->n_fine) {
      fprintf(stderr,
              "pfam-sweep: %s: %s's row has %.0f panels on the fine mesh, this run %zu: give "
              "the --n-around it was made with (80 for the map)\n",
              point_name(&w->p, name, sizeof name), path, v[8], w->n_fine);
      bad = 1;
      continue;
    }
    for (k = 0; k < NCOL; ++k) {
      const double want = v[11 + k], scale = k < 6 ? fabs(want) : w->c.arc_radius;
      if (!(fabs(w->panel[k] - want) <= 1e-6 * scale)) {
        fprintf(stderr, "pfam-sweep: %s: %s = %.9g here, %.9g in %s\n",
                point_name(&w->p, name, sizeof name), term_names[k], w->panel[k], want, path);
        bad = 1;
      }
    }
  }
  if (ferror(f)) {
    fprintf(stderr, "pfam-sweep: %s: cannot be read (%s)\n", path, strerror(errno));
    fclose(f);
    return -1;
  }
  fclose(f);
  if (!found)
    fprintf(stderr, "pfam-sweep: %s, section %s: no row in %s\n",
            point_name(&w->p, name, sizeof name), w->section, path);
  return found && !bad ? 0 : -1;
}

/* a deterministic uniform draw in [0, 1) (64-bit LCG, Knuth's MMIX constants) */
static double uniform(unsigned long long *x)
{
  *x = *x * 6364136223846793005ULL + 1442695040888963407ULL;
  return (double)(*x >> 11) / 9007199254740992.0;
}

static double lmin(const list *l)
{
  double m = l->v[0];
  int i;
  for (i = 1; i < l->n; ++i)
    m = fmin(m, l->v[i]);
  return m;
}

static double lmax(const list *l)
{
  double m = l->v[0];
  int i;
  for (i = 1; i < l->n; ++i)
    m = fmax(m, l->v[i]);
  return m;
}

static int parse(int argc, char **argv, options *o)
{
  static const double ar[] = {2, 3, 4, 5, 6}, tc[] = {0.08, 0.11, 0.15, 0.2, 0.25},
                      th[] = {0, 10, 20, 30, 40, 50, 60};
  double camber = -1.0;
  int i, seen[16], nseen = 0; /* the indices of the options given */
  memset(o, 0, sizeof *o);
  set_list(&o->ar, ar, 5);
  set_list(&o->tc, tc, 5);
  set_list(&o->theta, th, 7);
  o->n_around = 80; /* the map's */
  o->seed = 1;
  o->section = pfam_section_ellipse();
  snprintf(o->section_name, sizeof o->section_name, "ellipse");
  for (i = 1; i < argc; ++i) {
    const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
    char *end;
    int k;
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
      fputs(USAGE, stdout);
      return -1;
    }
    if (strncmp(a, "--", 2) != 0)
      return usage("is not an option", a);
    /* a second value would silently replace the first */
    for (k = 0; k < nseen; ++k)
      if (strcmp(argv[seen[k]], a) == 0)
        return usage("given twice", a);
    if (nseen < (int)(sizeof seen / sizeof seen[0]))
      seen[nseen++] = i;
    if (strcmp(a, "--quiet") == 0) {
      o->quiet = 1;
      continue;
    }
    if (strcmp(a, "--ar") && strcmp(a, "--tc") && strcmp(a, "--theta") && strcmp(a, "--random") &&
        strcmp(a, "--n-around") && strcmp(a, "--seed") && strcmp(a, "--out") &&
        strcmp(a, "--check") && strcmp(a, "--section") && strcmp(a, "--camber"))
      return usage("is unknown", a);
    if (v == NULL)
      return usage("wants a value", a);
    ++i;
    if (strcmp(a, "--ar") == 0 || strcmp(a, "--tc") == 0 || strcmp(a, "--theta") == 0) {
      list *l = a[2] == 'a' ? &o->ar : a[3] == 'c' ? &o->tc : &o->theta;
      if (parse_list(v, l) != 0)
        return usage("wants finite numbers separated by commas (at most 64)", a);
    } else if (strcmp(a, "--random") == 0 || strcmp(a, "--n-around") == 0 ||
               strcmp(a, "--seed") == 0) {
      const long n = strtol(v, &end, 10);
      if (*end != '\0' || end == v || n < 0 || n > 100000)
        return usage("wants a whole number in [0, 100000]", a);
      if (a[2] == 'r')
        o->random = (int)n;
      else if (a[2] == 's')
        o->seed = (unsigned long)n;
      else
        o->n_around = (int)n;
    } else if (strcmp(a, "--section") == 0) {
      pfam_diag d = {0};
      if (pfam_section_parse(v, &o->section, NULL, &d) != PFAM_OK) {
        (void)pfamp_fail("pfam-sweep: --section", &d, "see --help");
        return 2; /* a name of no section: a usage error, in the library's words */
      }
      snprintf(o->section_name, sizeof o->section_name, "%.40s", v);
    } else if (strcmp(a, "--camber") == 0) {
      const double f = strtod(v, &end);
      if (*end != '\0' || end == v || !(f >= 0.0 && f <= PFAM_SECTION_MAX_CAMBER))
        return usage("wants a number in [0, 0.2]", a);
      camber = f;
    } else if (strcmp(a, "--out") == 0) {
      o->out = v;
    } else {
      o->check = v;
    }
  }
  if (camber >= 0.0) { /* after --section, whatever the order given */
    const size_t n = strlen(o->section_name);
    o->section.camber = camber;
    snprintf(o->section_name + n, sizeof o->section_name - n, ";camber=%g", camber);
  }
  if (o->n_around < 16 || o->n_around % 4 != 0 || o->n_around > 400)
    return usage("wants a multiple of 4 in [16, 400]", "--n-around");
  for (i = 0; i < o->ar.n; ++i)
    if (!(o->ar.v[i] > 0.0 && o->ar.v[i] <= 100.0))
      return usage("wants aspect ratios in (0, 100]", "--ar");
  for (i = 0; i < o->tc.n; ++i)
    if (!(o->tc.v[i] > 0.0 && o->tc.v[i] <= 1.0))
      return usage("wants thickness ratios in (0, 1]", "--tc");
  for (i = 0; i < o->theta.n; ++i)
    if (!(o->theta.v[i] >= 0.0 && o->theta.v[i] <= 90.0))
      return usage("wants angles in [0, 90] degrees", "--theta");
  return 0;
}

/* the CSV, for pfamp_output_files and standard output */
typedef struct table {
  const row *rows;
  const int *ok;
  int n;
} table;

static void put_csv(FILE *f, const void *ctx)
{
  const table *t = ctx;
  int i;
  header(f);
  for (i = 0; i < t->n; ++i)
    if (t->ok[i])
      write_row(f, &t->rows[i]);
}

int main(int argc, char **argv)
{
  options o;
  point *pts;
  row *rows;
  int *ok;
  int n = 0, i, j, k, rc, failed = 0;
  unsigned long long state;
  struct timespec t0, t1;

  pfamp_output_init();
  if ((rc = parse(argc, argv, &o)) != 0)
    return rc < 0 ? pfamp_output_stdout("pfam-sweep") : rc;
  n = o.random > 0 ? o.random : o.ar.n * o.tc.n * o.theta.n;
  pts = malloc(sizeof *pts * (size_t)n);
  rows = malloc(sizeof *rows * (size_t)n);
  ok = calloc((size_t)n, sizeof *ok);
  if (pts == NULL || rows == NULL || ok == NULL) {
    fprintf(stderr, "pfam-sweep: out of memory\n");
    free(pts);
    free(rows);
    free(ok);
    return 1;
  }
  state = o.seed;
  n = 0;
  if (o.random > 0)
    for (n = 0; n < o.random; ++n) {
      pts[n].ar = lmin(&o.ar) + (lmax(&o.ar) - lmin(&o.ar)) * uniform(&state);
      pts[n].tc = lmin(&o.tc) + (lmax(&o.tc) - lmin(&o.tc)) * uniform(&state);
      pts[n].theta_deg = lmin(&o.theta) + (lmax(&o.theta) - lmin(&o.theta)) * uniform(&state);
      /* rounded so the CSV's figures are the canopy's */
      pts[n].ar = round(pts[n].ar * 1e4) / 1e4;
      pts[n].tc = round(pts[n].tc * 1e5) / 1e5;
      pts[n].theta_deg = round(pts[n].theta_deg * 1e3) / 1e3;
    }
  else
    for (i = 0; i < o.ar.n; ++i)
      for (j = 0; j < o.tc.n; ++j)
        for (k = 0; k < o.theta.n; ++k, ++n) {
          pts[n].ar = o.ar.v[i];
          pts[n].tc = o.tc.v[j];
          pts[n].theta_deg = o.theta.v[k];
        }
  if (o.out != NULL) { /* a file that cannot be written, before the runs */
    const pfamp_output_file file = {o.out, put_csv, NULL};
    if (pfamp_output_check("pfam-sweep", &file, 1) != 0) {
      free(pts);
      free(rows);
      free(ok);
      return 1;
    }
  }
  clock_gettime(CLOCK_MONOTONIC, &t0);
  for (i = 0; i < n; ++i) {
    row *w = &rows[i];
    if (compute(&pts[i], &o, w) != 0) {
      failed = 1;
      continue;
    }
    ok[i] = 1;
    if (!o.quiet) {
      char name[128];
      fprintf(stderr, "pfam-sweep: %d/%d %s: %zu+%zu panels, %.2f s\n", i + 1, n,
              point_name(&w->p, name, sizeof name), w->n_coarse, w->n_fine, w->seconds);
    }
    if (o.check != NULL && check_row(o.check, w) != 0)
      failed = 1;
  }
  clock_gettime(CLOCK_MONOTONIC, &t1);
  if (!o.quiet)
    fprintf(stderr, "pfam-sweep: %d canopies in %.1f s\n", n,
            (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec));
  {
    /* the whole table at the end: a file is replaced only by a complete
     * sweep (written beside it and renamed), and never by a failed one */
    const table t = {rows, ok, n};
    if (o.out != NULL) {
      const pfamp_output_file file = {o.out, put_csv, &t};
      rc = failed ? 0 : pfamp_output_files("pfam-sweep", &file, 1);
      if (failed)
        fprintf(stderr, "pfam-sweep: %s left as it was: a canopy failed\n", o.out);
    } else {
      put_csv(stdout, &t);
      rc = 0;
    }
  }
  free(pts);
  free(rows);
  free(ok);
  return pfamp_output_exit("pfam-sweep", rc != 0 ? rc : failed);
}
