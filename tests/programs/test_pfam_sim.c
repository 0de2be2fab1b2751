/*
 * test_pfam_sim.c: the simulator examples, pfam-sim and pfam-fig6, run as a user
 * runs them; their CSV output is read back and checked.
 *
 * argv[1]: pfam-sim, argv[2]: pfam-fig6, argv[3]: a scratch directory.
 * Also: output that cannot be written (stdout, a full disk, a missing
 * folder, a directory) gives exit status 1 and leaves no partial file, and
 * edge values of every numeric flag give a clear status, never a NaN.
 */
#ifndef _POSIX_C_SOURCE
#  define _POSIX_C_SOURCE 200809L /* dirent, mkdir, mkfifo, lstat, symlink */
#endif
#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "pfam_test.h"

static const char *sim, *fig6, *dir;
static char out[65536], err[65536];

/* ---- support for the output tests ------------------------------------ */

static int exists(const char *path)
{
  struct stat sb;
  return lstat(path, &sb) == 0;
}

/* the whole of a small file, NUL terminated */
static const char *slurp(const char *path)
{
  static char buf[1 << 20];
  assert_true(exists(path));
  pfamt_read_file(path, buf, sizeof buf);
  return buf;
}

/* folder/name, in one of two rotating buffers */
static const char *slurp_path(const char *folder, const char *name)
{
  static char buf[2][8192];
  static int k;
  k = !k;
  snprintf(buf[k], sizeof buf[k], "%s/%s", folder, name);
  return buf[k];
}

static void put_file(const char *path, const char *text)
{
  FILE *f = fopen(path, "w");
  assert_non_null(f);
  assert_true(fputs(text, f) >= 0);
  assert_int_equal(fclose(f), 0);
}

/* Runs a shell script (no single quotes in it) with stdout and stderr
 * captured; returns the exit status. */
static int sh(const char *script)
{
  char args[16400]; /* room for any script of the callers' 16384 bytes */
  snprintf(args, sizeof args, "-c '%s'", script);
  return pfamt_run("/bin/sh", args, dir, "sh", out, sizeof out, err, sizeof err);
}

/* 1 if s holds "nan" or "inf", in any case: a non-finite number printed */
static int has_nonfinite(const char *s)
{
  for (; s[0] != '\0' && s[1] != '\0' && s[2] != '\0'; ++s) {
    const int a = tolower((unsigned char)s[0]), b = tolower((unsigned char)s[1]),
              c = tolower((unsigned char)s[2]);
    if ((a == 'n' && b == 'a' && c == 'n') || (a == 'i' && b == 'n' && c == 'f'))
      return 1;
  }
  return 0;
}

/* the message of a clean failure: the program's, not a sanitizer's */
static void assert_clean_message(const char *prog, const char *what)
{
  if (strncmp(err, prog, strlen(prog)) != 0 || strstr(err, "runtime error") != NULL ||
      strstr(err, "Sanitizer") != NULL || (what != NULL && strstr(err, what) == NULL)) {
    print_error("stderr does not carry the message '%s':\n%s\n", what ? what : prog, err);
    fail();
  }
}

#define MAXROWS 40000 /* a run to the ground: 3 x 12000 records */
typedef struct row {
  char model[32];
  double t, phi, p, pdot, turn, V, alpha;
  double dpdot; /* pdot minus the no-apparent-mass run's at the same time */
} row;
static row rows[MAXROWS];

/* Reads pfam-sim's CSV; returns the number of rows. */
static int read_sim_csv(const char *path)
{
  FILE *f = fopen(path, "r");
  char line[1024];
  int n = 0;
  assert_non_null(f);
  assert_non_null(fgets(line, sizeof line, f));
  assert_true(strncmp(line, "model,t_s,phi_deg,", 18) == 0);
  assert_non_null(strstr(line, ",altitude_m,pdot_minus_none_dps2\n"));
  while (n < MAXROWS && fgets(line, sizeof line, f) != NULL) {
    double th, ps, q, r, beta, alt;
    row *w = &rows[n];
    char *c = strchr(line, ',');
    assert_non_null(c);
    *c = '\0';
    snprintf(w->model, sizeof w->model, "%.31s", line);
    assert_int_equal(sscanf(c + 1, "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &w->t,
                            &w->phi, &th, &ps, &w->p, &q, &r, &w->pdot, &w->turn, &w->V, &w->alpha,
                            &beta, &alt, &w->dpdot),
                     14);
    ++n;
  }
  assert_true(n < MAXROWS); /* not cut short */
  fclose(f);
  return n;
}

/* the first row of a model at or after time t */
static const row *at(int n, const char *model, double t)
{
  int i;
  for (i = 0; i < n; ++i)
    if (strcmp(rows[i].model, model) == 0 && rows[i].t >= t - 1e-9)
      return &rows[i];
  fail_msg("no row for %s at t = %g", model, t);
  return NULL;
}

static const row *last(int n, const char *model)
{
  const row *r = NULL;
  int i;
  for (i = 0; i < n; ++i)
    if (strcmp(rows[i].model, model) == 0)
      r = &rows[i];
  assert_non_null(r);
  return r;
}

static void test_turn(void **state)
{
  char args[16384], csv[4096], svg[4096];
  const char *models[3] = {"none", "lissaman-brown", "barrows"};
  const row *b, *l, *z;
  int n, m;
  (void)state;
  snprintf(csv, sizeof csv, "%s/sim.csv", dir);
  snprintf(svg, sizeof svg, "%s/sim.svg", dir);
  snprintf(args, sizeof args, "--duration 25 --brake-time 8 --brake 0.5 --csv \"%s\" --svg \"%s\"",
           csv, svg);
  assert_int_equal(pfamt_run(sim, args, dir, "sim", out, sizeof out, err, sizeof err), 0);
  assert_non_null(strstr(out, "simulated seconds per wall-clock second"));
  n = read_sim_csv(csv);
  assert_true(n > 3 * 1000);

  for (m = 0; m < 3; ++m) {
    /* the glide before the brake is steady and wings-level */
    const row *g = at(n, models[m], 7.9);
    assert_abs(g->phi, 0.0, 0.01);
    assert_abs(g->turn, 0.0, 0.01);
    assert_true(g->V > 5.0 && g->V < 15.0);
    /* the brake turns it, the same way in every model */
    assert_true(last(n, models[m])->turn > 3.0);
  }

  /* The paper's conclusion: the arched model's roll acceleration is much
   * larger than the ellipsoid model's. Right at the step, from trim, the
   * roll acceleration is the control moment over the roll inertia. */
  b = at(n, "barrows", 8.0);
  l = at(n, "lissaman-brown", 8.0);
  z = at(n, "none", 8.0);
  print_message("roll acceleration at the step: none %.4g, Lissaman-Brown %.4g, Barrows %.4g "
                "deg/s^2\n",
                z->pdot, l->pdot, b->pdot);
  assert_true(fabs(b->pdot) > 1.15 * fabs(l->pdot));
  assert_true(fabs(z->pdot) > fabs(l->pdot));
  /* steady turn rates agree within 1% ("not as dramatically") */
  assert_rel(last(n, "barrows")->turn, last(n, "lissaman-brown")->turn, 0.01);

  /* the SVG is one well-formed-looking document with the three legends */
  {
    FILE *f = fopen(svg, "r");
    static char buf[1 << 20];
    size_t k;
    assert_non_null(f);
    k = fread(buf, 1, sizeof buf - 1, f);
    fclose(f);
    buf[k] = '\0';
    assert_true(strncmp(buf, "<svg ", 5) == 0);
    assert_non_null(strstr(buf, "</svg>\n"));
    assert_non_null(strstr(buf, "Barrows (2002) arched"));
    assert_non_null(strstr(buf, "Lissaman-Brown (1993)"));
    assert_non_null(strstr(buf, "no apparent mass"));
  }
}

/* The plot's second panel and its CSV column: each record's roll
 * acceleration minus that of the run without apparent mass at the same
 * time. Checked against the CSV's own pdot column (the difference to the
 * printing's 6 digits), zero before the brake (a symmetric glide has no
 * roll) and for the run without apparent mass, and linear in the brake at
 * the step: from the trimmed, symmetric state the change of the rates is
 * M^-1 times the control moment, which is linear in the brake (Eq. 69 with
 * the loads of the Snowflake set). Then the figures docs/programs.md and
 * docs/dynamics.md quote: an adverse roll in every model, the arched model
 * within 2% of no apparent mass and Lissaman-Brown's 15% or more slower. */
static void test_roll_difference(void **state)
{
  static row half[MAXROWS];
  const char *models[3] = {"none", "lissaman-brown", "barrows"};
  char args[16384], csv[4096], svg[4096];
  const char *text;
  int n, n2, per, m, i;
  (void)state;
  snprintf(csv, sizeof csv, "%s/diff-half.csv", dir);
  snprintf(args, sizeof args, "--duration 10 --brake-time 4 --brake 0.25 --csv \"%s\" --svg ''",
           csv);
  assert_int_equal(pfamt_run(sim, args, dir, "diff", out, sizeof out, err, sizeof err), 0);
  n2 = read_sim_csv(csv);
  memcpy(half, rows, sizeof half);
  snprintf(csv, sizeof csv, "%s/diff.csv", dir);
  snprintf(svg, sizeof svg, "%s/diff.svg", dir);
  snprintf(args, sizeof args, "--duration 10 --brake-time 4 --brake 0.5 --csv \"%s\" --svg \"%s\"",
           csv, svg);
  assert_int_equal(pfamt_run(sim, args, dir, "diff", out, sizeof out, err, sizeof err), 0);
  n = read_sim_csv(csv);
  assert_int_equal(n, n2);
  assert_int_equal(n % 3, 0);
  per = n / 3;
  assert_true(per > 400);
  for (m = 0; m < 3; ++m)
    for (i = 0; i < per; ++i) {
      const row *r = &rows[m * per + i], *z = &rows[i];
      /* each %.6g value is within 5e-6 of itself */
      const double tol = 5e-6 * (fabs(r->pdot) + fabs(z->pdot) + fabs(r->dpdot)) + 1e-300;
      assert_string_equal(r->model, models[m]);
      assert_true(r->t == z->t); /* the runs' records are at the same times */
      assert_abs(r->dpdot, r->pdot - z->pdot, tol);
      if (m == 0)
        assert_true(r->dpdot == 0.0);
      if (r->t < 4.0 - 1e-9) {
        assert_abs(r->pdot, 0.0, 1e-12);
        assert_abs(r->dpdot, 0.0, 1e-12);
      }
    }
  {
    const row *z = at(n, "none", 4.0), *l = at(n, "lissaman-brown", 4.0);
    const row *b = at(n, "barrows", 4.0), *zs[3] = {z, l, b};
    const char *label_of[3] = {"no apparent mass", "Lissaman-Brown (1993)",
                               "Barrows (2002) arched"};
    char label[128];
    print_message("at the step: pdot none %.6g, minus none: Lissaman-Brown %.6g, Barrows %.6g "
                  "deg/s^2\n",
                  z->pdot, l->dpdot, b->dpdot);
    for (m = 0; m < 3; ++m) {
      const row *h = &half[zs[m] - rows]; /* the same record of the run at half the brake */
      assert_true(h->t == zs[m]->t);
      assert_rel(zs[m]->pdot, 2.0 * h->pdot, 2e-5);
      if (m > 0)
        assert_rel(zs[m]->dpdot, 2.0 * h->dpdot, 1e-4); /* a difference: 5e-6 of each term */
      assert_true(zs[m]->pdot < 0.0);                   /* the adverse roll */
      /* the legend of the first panel gives the value at the step */
      snprintf(label, sizeof label, "%s: %.3g</text>", label_of[m], zs[m]->pdot);
      text = slurp(svg);
      if (strstr(text, label) == NULL) {
        print_error("the SVG has no legend '%s'\n", label);
        fail();
      }
    }
    assert_true(fabs(b->dpdot) <= 0.02 * fabs(z->pdot));
    assert_true(l->dpdot >= 0.15 * fabs(z->pdot)); /* a smaller adverse roll */
  }
  /* the five panels' captions */
  text = slurp(svg);
  assert_non_null(strstr(text, ">Roll acceleration minus that of the run without apparent mass<"));
  assert_non_null(strstr(text, ">Roll acceleration dp/dt; "));
  assert_non_null(strstr(text, ">Roll rate p<"));
  assert_non_null(strstr(text, ">Bank angle, the whole run<"));
  assert_non_null(strstr(text, ">Turn rate, the whole run<"));
}

/* The summary's "p' at step" of the model labelled label, from out: 1 and
 * the number, or 0 for "-" (no step within the run). */
static int summary_pdot(const char *label, double *v)
{
  const char *line = strstr(out, label);
  char word[64];
  assert_non_null(line);
  assert_int_equal(sscanf(line + strlen(label), "%63s", word), 1);
  if (strcmp(word, "-") == 0)
    return 0;
  assert_int_equal(sscanf(word, "%lf", v), 1);
  return 1;
}

static const char *const sim_labels[3] = {"no apparent mass", "Lissaman-Brown (1993)",
                                          "Barrows (2002) arched"};

/* The roll acceleration at the brake step is the response to the brake
 * alone: from the state the glide has at the step time, the brake on.
 * - Against examples/octave/pfam_sim_turn.m, which flies the same vehicle
 *   with ode45 (RelTol 1e-9) restarted at the step and prints -5.267,
 *   -4.216 and -5.189 deg/s^2 (docs/octave.md): to half a unit of their 4th
 *   digit, 5e-4, plus 1e-4 for the two integrators.
 * - The step off the grids of the records (20 ms) and of RK4 (5 ms): the
 *   same response, but for the glide's own drift over the shift (the trim
 *   is approximate; 1.3e-5 relative over 2.5 ms at t = 4 s). The first
 *   record after the step, which the summary used to print, is up to 20 ms
 *   into the roll: 4% weaker without apparent mass for a step at 4.001 s.
 * - On the grid, the CSV's record at the step carries the same value, to
 *   its 6 digits: no RK4 stage before the step applies the brake. */
static void test_step_response(void **state)
{
  static const double ode45[3] = {-5.267, -4.216, -5.189};
  static const char *const shifted[] = {"4.001", "4.0025", "3.999", "4.019"};
  const char *models[3] = {"none", "lissaman-brown", "barrows"};
  char args[16384], csv[4096];
  double ref[3], v;
  size_t k;
  int m, n;
  (void)state;
  assert_int_equal(pfamt_run(sim, "--duration 15.5 --csv '' --svg ''", dir, "step", out, sizeof out,
                             err, sizeof err),
                   0);
  for (m = 0; m < 3; ++m) {
    assert_true(summary_pdot(sim_labels[m], &v));
    print_message("%s: p' at the step %.6g deg/s^2, ode45 %.4g\n", sim_labels[m], v, ode45[m]);
    assert_abs(v, ode45[m], 6e-4);
  }

  snprintf(csv, sizeof csv, "%s/step.csv", dir);
  snprintf(args, sizeof args, "--duration 5 --brake-time 4 --csv \"%s\" --svg ''", csv);
  assert_int_equal(pfamt_run(sim, args, dir, "step", out, sizeof out, err, sizeof err), 0);
  n = read_sim_csv(csv);
  for (m = 0; m < 3; ++m) {
    const row *r = at(n, models[m], 4.0);
    char a[32], b[32];
    assert_true(r->t == 4.0);
    assert_true(summary_pdot(sim_labels[m], &ref[m]));
    snprintf(a, sizeof a, "%.6g", r->pdot);
    snprintf(b, sizeof b, "%.6g", ref[m]);
    assert_string_equal(a, b);
  }
  for (k = 0; k < sizeof shifted / sizeof shifted[0]; ++k) {
    snprintf(args, sizeof args, "--duration 5 --brake-time %s --csv '' --svg ''", shifted[k]);
    assert_int_equal(pfamt_run(sim, args, dir, "step", out, sizeof out, err, sizeof err), 0);
    for (m = 0; m < 3; ++m) {
      assert_true(summary_pdot(sim_labels[m], &v));
      if (!(fabs(v / ref[m] - 1.0) <= 1.5e-4)) {
        print_error("brake at %s s: %s %.6g, at 4 s %.6g\n", shifted[k], sim_labels[m], v, ref[m]);
        fail();
      }
    }
  }
  /* no step within the run: no value, and not 0 */
  assert_int_equal(pfamt_run(sim, "--duration 1 --brake-time 2 --csv '' --svg ''", dir, "step", out,
                             sizeof out, err, sizeof err),
                   0);
  for (m = 0; m < 3; ++m)
    assert_false(summary_pdot(sim_labels[m], &v));
  assert_non_null(strstr(out, "(after the end of the run)"));
}

/* A run longer than the descent ends where the first model reaches the
 * ground, 1000 m below the release, and says so: every model's records
 * end there, none below the ground (to the rounding of 1000 m, 1e-9),
 * the first to land at 0. Before, --duration 1000 ended 3183 m below it. */
static void test_ground(void **state)
{
  const char *models[3] = {"none", "lissaman-brown", "barrows"};
  char args[16384], csv[4096];
  const char *say;
  double t_end, lowest = 1e300;
  int n, m;
  (void)state;
  snprintf(csv, sizeof csv, "%s/ground.csv", dir);
  snprintf(args, sizeof args, "--duration 1000 --csv \"%s\" --svg ''", csv);
  assert_int_equal(pfamt_run(sim, args, dir, "ground", out, sizeof out, err, sizeof err), 0);
  say = strstr(out, "  the runs end at t = ");
  assert_non_null(say);
  assert_int_equal(sscanf(say, "  the runs end at t = %lf s, where the ", &t_end), 1);
  assert_non_null(strstr(say, " run reaches the ground, 1000 m below the release (--duration "
                              "1000)\n"));
  assert_true(t_end > 100.0 && t_end < 1000.0);
  n = read_sim_csv(csv);
  for (m = 0; m < 3; ++m) {
    const row *r = last(n, models[m]);
    assert_rel(r->t, t_end, 1e-5); /* the summary's %g: 6 digits */
    assert_true(r->t == last(n, "none")->t);
  }
  {
    FILE *f = fopen(csv, "r");
    char line[1024];
    assert_non_null(f);
    assert_non_null(fgets(line, sizeof line, f));
    while (fgets(line, sizeof line, f) != NULL) {
      const char *c = line;
      double alt;
      int k;
      for (k = 0; k < 13; ++k) /* the 14th column, altitude_m */
        c = strchr(c, ',') + 1;
      assert_int_equal(sscanf(c, "%lf", &alt), 1);
      assert_true(alt >= -1e-9);
      lowest = fmin(lowest, alt);
    }
    fclose(f);
  }
  assert_abs(lowest, 0.0, 1e-9);
}

/* Galilean invariance through the whole program: a steady wind changes the
 * ground track, not the air-relative motion. */
static void test_wind(void **state)
{
  char args[16384], csv[4096];
  static row still[MAXROWS];
  int n1, n2, i;
  (void)state;
  snprintf(csv, sizeof csv, "%s/still.csv", dir);
  snprintf(args, sizeof args, "--duration 12 --brake-time 4 --csv \"%s\" --svg ''", csv);
  assert_int_equal(pfamt_run(sim, args, dir, "still", out, sizeof out, err, sizeof err), 0);
  n1 = read_sim_csv(csv);
  memcpy(still, rows, sizeof still);
  snprintf(csv, sizeof csv, "%s/wind.csv", dir);
  snprintf(args, sizeof args, "--duration 12 --brake-time 4 --wind 3,-4,0.5 --csv \"%s\" --svg ''",
           csv);
  assert_int_equal(pfamt_run(sim, args, dir, "wind", out, sizeof out, err, sizeof err), 0);
  n2 = read_sim_csv(csv);
  assert_int_equal(n1, n2);
  for (i = 0; i < n1; ++i) {
    assert_abs(rows[i].p, still[i].p, 1e-3);
    assert_abs(rows[i].phi, still[i].phi, 1e-3);
    assert_abs(rows[i].V, still[i].V, 1e-4);
    assert_abs(rows[i].dpdot, still[i].dpdot, 1e-3);
  }
}

/* A usage error is one line on stderr, "prog: reason; see --help", the
 * reason given by want; nothing on stdout. */
static void assert_usage_line(const char *prog, const char *args, const char *want)
{
  char line[1024];
  snprintf(line, sizeof line, "%s: %s; see --help\n", prog, want);
  if (strcmp(err, line) != 0) {
    print_error("'%s': stderr is not the line\n%sbut\n%s\n", args, line, err);
    fail();
  }
  assert_string_equal(out, "");
}

static void test_sim_errors(void **state)
{
  static const struct {
    const char *args, *why;
  } usage[] = {
      {"--bogus 1", "unknown option '--bogus'"},
      {"--duration", "--duration needs a value"},
      {"--duration x", "--duration wants a number, got 'x'"},
      {"--span 3x", "--span wants a number, got '3x'"},
      {"--hstar half", "--hstar wants quarter-theta or arc, got 'half'"},
      {"--wind 1,2", "--wind wants N,E,D, got '1,2'"},
      {"stray", "unexpected argument 'stray'"},
      /* a repeated option: the second value would silently replace the first */
      {"--span 3 --span 4", "--span given twice"},
      {"--brake=0.5 --brake 0.2", "--brake given twice"},
      {"--csv a.csv --svg b.svg --csv c.csv", "--csv given twice"},
      {"--half-angle 0.6 --half-angle-deg 35", "--half-angle-deg given twice (as --half-angle "
                                               "before)"},
      {"--half-angle-deg 35 --half-angle=0.6", "--half-angle given twice (as --half-angle-deg "
                                               "before)"},
  };
  const char *bad[] = {"--span -1", "--thickness nan",  "--step 0",
                       "--brake 2", "--payload-mass 0", "--duration 1e9"};
  size_t i;
  (void)state;
  for (i = 0; i < sizeof usage / sizeof usage[0]; ++i) {
    assert_int_equal(pfamt_run(sim, usage[i].args, dir, "e", out, sizeof out, err, sizeof err), 2);
    assert_usage_line("pfam-sim", usage[i].args, usage[i].why);
  }
  for (i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
    if (pfamt_run(sim, bad[i], dir, "e", out, sizeof out, err, sizeof err) != 1) {
      print_error("'%s' did not give exit status 1\n", bad[i]);
      fail();
    }
    assert_true(strlen(err) > 0);
  }
}

/* A brake time before the start puts the brake on from t = 0, where the
 * summary takes p' at step: it says so, rather than "at t = -1 s" alone,
 * and its table is that of --brake-time 0. */
static void test_brake_before_start(void **state)
{
  static char at_zero[65536];
  const char *table;
  (void)state;
  assert_int_equal(pfamt_run(sim, "--duration 1 --brake-time 0 --csv '' --svg ''", dir, "early",
                             out, sizeof out, err, sizeof err),
                   0);
  assert_non_null(strstr(out, "  brake 0.5 at t = 0 s\n"));
  table = strstr(out, "  model ");
  assert_non_null(table);
  snprintf(at_zero, sizeof at_zero, "%s", table);
  *strstr(at_zero, "\n  speed: ") = '\0';
  assert_int_equal(pfamt_run(sim, "--duration 1 --brake-time -1 --csv '' --svg ''", dir, "early",
                             out, sizeof out, err, sizeof err),
                   0);
  assert_string_equal(err, "");
  assert_non_null(strstr(out, "  brake 0.5 at t = -1 s (before the start: on from t = 0, where "
                              "p' at step is taken)\n"));
  table = strstr(out, "  model ");
  assert_non_null(table);
  assert_int_equal(strncmp(table, at_zero, strlen(at_zero)), 0);
}

/* The help says the geometry's unit as the simulation takes it: metres
 * (its aerodynamics and density are SI), not the "any consistent length
 * unit" of pfam-print and pfam-panel, whose flags it shares. */
static void test_sim_help(void **state)
{
  (void)state;
  assert_int_equal(pfamt_run(sim, "--help", dir, "help", out, sizeof out, err, sizeof err), 0);
  assert_string_equal(err, "");
  assert_non_null(strstr(out, "\ngeometry (in metres: the aerodynamics and the density are "
                              "SI):\n  --span B "));
  assert_null(strstr(out, "any consistent length unit"));
  /* a scenario value out of range exits 1 (test_sim_edge_values), as it says */
  assert_non_null(strstr(out, "1 a value refused (by the library, or a scenario\nvalue out of "
                              "its range) or an output error, 2 a usage error.\n"));
}

/* Fig. 6: Eq. 53 from the semicircle upward; rises towards the flat I_f11. */
static void test_fig6(void **state)
{
  char args[16384], csv[4096], line[512];
  double prev = 0.0, ratio = 0.0, I11 = 0.0, If11 = 0.0, Jc = 0.0, th;
  FILE *f;
  int n = 0;
  (void)state;
  snprintf(csv, sizeof csv, "%s/fig6.csv", dir);
  snprintf(args, sizeof args, "--points 50 --max-ratio 20 --csv \"%s\" --svg \"%s/fig6.svg\"", csv,
           dir);
  assert_int_equal(pfamt_run(fig6, args, dir, "fig6", out, sizeof out, err, sizeof err), 0);
  f = fopen(csv, "r");
  assert_non_null(f);
  assert_non_null(fgets(line, sizeof line, f));
  while (fgets(line, sizeof line, f) != NULL) {
    assert_int_equal(sscanf(line, "%lf,%lf,%lf,%lf,%lf", &ratio, &th, &I11, &If11, &Jc), 5);
    if (n == 0) { /* the semicircle: against the library directly */
      pfam_canopy c = pfamt_canopy(3.0, 1.0, 0.15, 1.5, 1.5707963267948966);
      pfam_terms t;
      assert_status(pfam_arched_terms(&c, &t, NULL), PFAM_OK);
      assert_rel(ratio, 0.5, TOL_2EPS);
      assert_rel(I11, t.I[0], 1e-8);
    }
    assert_true(I11 > prev); /* Eq. 53 rises with R/b */
    assert_true(I11 < If11 && I11 <= Jc * (1.0 + 1e-8));
    prev = I11;
    ++n;
  }
  fclose(f);
  assert_int_equal(n, 50);
  assert_rel(I11, If11, 0.05); /* at R/b = 20, within 5% of the flat wing */
}

/* R/b from 0.5 to 0.5000001: the CSV's R/b column and the plot's ticks
 * have the digits that tell them apart (each within a thousandth of their
 * spacing of its value), where %g printed 0.5 for every one; and the
 * default run keeps %g's 6 digits. */
static void test_fig6_close_ratios(void **state)
{
  char args[16384], csv[4096], svg[4096], line[512], prev[64] = "";
  const char *text, *p;
  const double spacing = 1e-7 / 4.0; /* (0.5000001 - 0.5) / 4 */
  double ratio;
  FILE *f;
  int n = 0, ticks = 0;
  (void)state;
  snprintf(csv, sizeof csv, "%s/close.csv", dir);
  snprintf(svg, sizeof svg, "%s/close.svg", dir);
  snprintf(args, sizeof args, "--max-ratio 0.5000001 --points 5 --csv \"%s\" --svg \"%s\"", csv,
           svg);
  assert_int_equal(pfamt_run(fig6, args, dir, "close", out, sizeof out, err, sizeof err), 0);
  assert_non_null(strstr(out, "R/b from 0.5 to 0.5000001;"));
  f = fopen(csv, "r");
  assert_non_null(f);
  assert_non_null(fgets(line, sizeof line, f));
  while (fgets(line, sizeof line, f) != NULL) {
    assert_int_equal(sscanf(line, "%lf,", &ratio), 1);
    assert_abs(ratio, 0.5 + n * spacing, 1e-3 * spacing);
    ++n;
  }
  fclose(f);
  assert_int_equal(n, 5);
  /* the x ticks: 0.5, 0.50000002, ... read apart */
  text = slurp(svg);
  for (p = text; (p = strstr(p, "text-anchor=\"middle\">0.5")) != NULL; ++p) {
    char label[64];
    double v;
    assert_int_equal(sscanf(p + 21, "%63[^<]", label), 1);
    assert_string_not_equal(label, prev);
    v = strtod(label, NULL);
    assert_abs(v, 0.5 + ticks * 2e-8, 2e-11);
    snprintf(prev, sizeof prev, "%s", label);
    ++ticks;
  }
  assert_true(ticks >= 4);
  /* the default: 6 digits, as before */
  snprintf(args, sizeof args, "--csv \"%s\" --svg ''", csv);
  assert_int_equal(pfamt_run(fig6, args, dir, "close", out, sizeof out, err, sizeof err), 0);
  assert_non_null(strstr(slurp(csv), "\n0.511278,"));
}

/* Tiny steps at the edge of what pfam-sim accepts: no int overflow in the
 * recording interval (UBSan), and the records of a correct run, the last
 * on --duration. */
static void test_tiny_steps(void **state)
{
  static const struct {
    const char *step, *duration;
    double t_end;
  } cases[] = {
      {"1e-12", "1e-10", 1e-10},          /* 0.02 / step = 2e10, beyond an int */
      {"4.9e-324", "4.9e-324", 4.9e-324}, /* the smallest step: 0.02 / step = inf */
      {"0.1", "1e-300", 1e-300},          /* less than one step: one short step */
  };
  char d[4096], args[16384], csv[4200];
  size_t k;
  (void)state;
  pfamt_fresh_dir(dir, "tiny", d, sizeof d);
  snprintf(csv, sizeof csv, "%s/t.csv", d);
  for (k = 0; k < sizeof cases / sizeof cases[0]; ++k) {
    int n, m;
    snprintf(args, sizeof args, "--step %s --duration %s --csv \"%s\" --svg \"%s/t.svg\"",
             cases[k].step, cases[k].duration, csv, d);
    assert_int_equal(pfamt_run(sim, args, dir, "tiny", out, sizeof out, err, sizeof err), 0);
    assert_string_equal(err, "");
    assert_false(has_nonfinite(out));
    n = read_sim_csv(csv);
    assert_int_equal(n, 6); /* t = 0 and the end, for each model */
    for (m = 0; m < 3; ++m) {
      assert_true(rows[2 * m].t == 0.0);
      assert_rel(rows[2 * m + 1].t, cases[k].t_end, 1e-11); /* printed to 12 digits */
      assert_abs(rows[2 * m + 1].V, 9.0, 1e-6);             /* still at trim speed */
    }
  }
  /* just beyond the edge: 2e-5 / 1e-12 rounds above 2e7 */
  assert_int_equal(
      pfamt_run(sim, "--step 1e-12 --duration 2e-5", dir, "tiny", out, sizeof out, err, sizeof err),
      1);
  assert_clean_message("pfam-sim: ", "--duration / --step must be at most 2e7");
  assert_string_equal(out, "");
}

/* A step that does not divide the duration: the last step is shortened so
 * that the run ends on --duration, and the end is recorded. */
static void test_last_record(void **state)
{
  char d[4096], args[16384], csv[4200];
  int n, m, per = 0;
  (void)state;
  pfamt_fresh_dir(dir, "last", d, sizeof d);
  snprintf(csv, sizeof csv, "%s/l.csv", d);
  snprintf(args, sizeof args, "--duration 1 --step 0.003 --csv \"%s\" --svg \"\"", csv);
  assert_int_equal(pfamt_run(sim, args, dir, "last", out, sizeof out, err, sizeof err), 0);
  n = read_sim_csv(csv);
  /* 334 steps recorded every 7 (0.021 s): 48 records, then the end */
  for (m = 0; m < n; ++m)
    per += strcmp(rows[m].model, "barrows") == 0;
  assert_int_equal(per, 49);
  assert_int_equal(n, 3 * 49);
  for (m = 0; m < 3; ++m) {
    assert_rel(rows[49 * m + 47].t, 47 * 0.021, 1e-12);
    assert_true(rows[49 * m + 48].t == 1.0);
  }
  assert_non_null(strstr(out, "wrote "));
  assert_null(strstr(out, " and ")); /* one file, named alone */
}

/* Every numeric flag at huge, tiny, negative, NaN and infinite values: exit
 * status 0 with finite output, or 1 with the program's own message (the
 * usage errors, 2, are in test_sim_errors). */
static void test_sim_edge_values(void **state)
{
  static const struct {
    const char *args;
    int status;
  } cases[] = {
      {"--duration 1e300", 1},
      {"--duration 1e-300", 0},
      {"--duration -1", 1},
      {"--duration nan", 1},
      {"--duration inf", 1},
      {"--step 1e300", 1},
      {"--step 4.9e-324", 1},
      {"--step -1", 1},
      {"--step nan", 1},
      {"--step inf", 1},
      {"--brake 1e300", 1},
      {"--brake 1e-300", 0},
      {"--brake -1", 0},
      {"--brake nan", 1},
      {"--brake -inf", 1},
      {"--brake-time 1e300", 0},
      {"--brake-time -1e300", 0},
      {"--brake-time 4.9e-324", 0},
      {"--brake-time nan", 1},
      {"--brake-time inf", 1},
      {"--density 1e300", 0},
      {"--density 4.9e-324", 1},
      {"--density -1", 1},
      {"--density nan", 1},
      {"--density inf", 1},
      {"--canopy-mass 1e300", 0},
      {"--canopy-mass 4.9e-324", 0},
      {"--canopy-mass -1", 1},
      {"--canopy-mass nan", 1},
      {"--canopy-mass inf", 1},
      {"--payload-mass 1e300", 0},
      {"--payload-mass 1e-300", 0},
      {"--payload-mass -1", 1},
      {"--payload-mass nan", 1},
      {"--payload-mass inf", 1},
      {"--wind 1e300,0,0", 1},
      {"--wind 0,0,-1e300", 1},
      {"--wind 4.9e-324,0,0", 0},
      {"--wind nan,0,0", 1},
      {"--wind 0,inf,0", 1},
      {"--span 1e300", 1},
      {"--span 1e-300", 1},
      {"--span -1", 1},
      {"--span nan", 1},
      {"--chord 1e300", 1},
      {"--chord 1e-300", 1},
      {"--chord inf", 1},
      {"--thickness 1e300", 1},
      {"--thickness 1e-300", 1},
      {"--thickness -inf", 1},
      {"--radius 1e300", 1},
      {"--radius 1e-300", 1},
      {"--radius nan", 1},
      {"--half-angle 1e300", 1},
      {"--half-angle 1e-300", 1},
      {"--half-angle -1", 1},
      {"--half-angle-deg 1e300", 1},
      {"--half-angle-deg 4.9e-324", 0},
      {"--half-angle-deg inf", 1},
      {"--kA 1e300", 1},
      {"--kA 1e-300", 0},
      {"--kA -1", 1},
      {"--kB 1e300", 1},
      {"--kB 4.9e-324", 0},
      {"--kB nan", 1},
  };
  char d[4096], args[16384], csv[4200], svg[4200];
  size_t k;
  (void)state;
  pfamt_fresh_dir(dir, "edge", d, sizeof d);
  snprintf(csv, sizeof csv, "%s/e.csv", d);
  snprintf(svg, sizeof svg, "%s/e.svg", d);
  for (k = 0; k < sizeof cases / sizeof cases[0]; ++k) {
    int st;
    remove(csv);
    remove(svg);
    /* a short run, unless the case is the duration (an option is given once) */
    snprintf(args, sizeof args, "%s %s --csv \"%s\" --svg \"%s\"",
             strncmp(cases[k].args, "--duration ", 11) == 0 ? "" : "--duration 0.1", cases[k].args,
             csv, svg);
    st = pfamt_run(sim, args, dir, "edge", out, sizeof out, err, sizeof err);
    if (st != cases[k].status) {
      print_error("'%s': exit status %d, want %d; stderr:\n%s\n", cases[k].args, st,
                  cases[k].status, err);
      fail();
    }
    if (st == 0) {
      const char *text = slurp(csv);
      if (has_nonfinite(out) || has_nonfinite(text)) {
        print_error("'%s': a non-finite number in the output\n", cases[k].args);
        fail();
      }
      assert_true(read_sim_csv(csv) >= 6);
      assert_non_null(strstr(slurp(svg), "</svg>\n"));
    } else {
      assert_clean_message("pfam-sim: ", NULL);
      assert_string_equal(out, "");
      assert_false(exists(csv) || exists(svg));
    }
  }
  /* A density that underflows the apparent mass would fly both models
   * without it, as the run without apparent mass: refused as pfam-panel
   * refuses it (m11 of Lissaman-Brown is 0.0478 rho at the paper's wing). */
  assert_int_equal(pfamt_run(sim, "--duration 0.1 --density 1e-307 --csv '' --svg ''", dir, "edge",
                             out, sizeof out, err, sizeof err),
                   1);
  assert_string_equal(err, "pfam-sim: model lissaman-brown: PFAM_EDOM: rho: the apparent mass "
                           "underflows: rho terms.m[0] = 1e-307 x 0.047752107592499995 is below "
                           "the normal range of double precision (finite input outside the "
                           "model's domain)\n");
  assert_string_equal(out, "");
  assert_int_equal(pfamt_run(sim, "--duration 0.1 --density 1e-300 --csv '' --svg ''", dir, "edge",
                             out, sizeof out, err, sizeof err),
                   0);
}

/* Standard output that cannot be written: exit 1 and the reason, files
 * still whole; a closed stdout is not mistaken for a file's descriptor. */
static void test_sim_stdout(void **state)
{
  char d[4096], script[16384], msg[256];
  (void)state;
  pfamt_fresh_dir(dir, "stdout", d, sizeof d);
  snprintf(script, sizeof script,
           "exec \"%s\" --duration 0.5 --csv \"%s/a.csv\" --svg \"%s/a.svg\" >/dev/full", sim, d,
           d);
  assert_int_equal(sh(script), 1);
  snprintf(msg, sizeof msg, "pfam-sim: error writing standard output: %s\n", strerror(ENOSPC));
  assert_string_equal(err, msg);
  assert_int_equal(read_sim_csv(slurp_path(d, "a.csv")), 3 * 26);
  assert_non_null(strstr(slurp(slurp_path(d, "a.svg")), "</svg>\n"));

  snprintf(script, sizeof script, "exec \"%s\" --duration 0.5 --csv \"%s/b.csv\" --svg \"\" >&-",
           sim, d);
  assert_int_equal(sh(script), 1);
  assert_non_null(strstr(err, "pfam-sim: error writing standard output"));
  /* the summary went nowhere, not into the CSV that took descriptor 1 */
  assert_int_equal(read_sim_csv(slurp_path(d, "b.csv")), 3 * 26);
  assert_null(strstr(slurp(slurp_path(d, "b.csv")), "pfam-sim"));

  /* the help text too */
  snprintf(script, sizeof script, "exec \"%s\" --help >/dev/full", sim);
  assert_int_equal(sh(script), 1);
  assert_string_equal(err, msg);
}

/* Files that cannot be written: exit 1 with a message naming the file;
 * neither file of the pair placed, an older file intact, no temporary. */
static void test_sim_files(void **state)
{
  char d[4096], script[16384], args[16384], msg[16384];
  struct stat sb;
  (void)state;
  pfamt_fresh_dir(dir, "files", d, sizeof d);

  /* a full disk (a file size limit): the CSV fails, the older one stays */
  put_file(slurp_path(d, "keep.csv"), "older\n");
  snprintf(script, sizeof script,
           "trap \"\" XFSZ; ulimit -f 8; exec \"%s\" --duration 2 --csv \"%s/keep.csv\" "
           "--svg \"%s/keep.svg\"",
           sim, d, d);
  assert_int_equal(sh(script), 1);
  snprintf(msg, sizeof msg, "pfam-sim: cannot write %s/keep.csv: %s (no file written)\n", d,
           strerror(EFBIG));
  assert_string_equal(err, msg);
  assert_string_equal(slurp(slurp_path(d, "keep.csv")), "older\n");
  assert_false(exists(slurp_path(d, "keep.svg")));
  assert_int_equal(pfamt_dir_entries(d, ".tmp-"), 0);

  /* the pair: the short CSV fits, the SVG does not; neither is placed */
  snprintf(script, sizeof script,
           "trap \"\" XFSZ; ulimit -f 8; exec \"%s\" --duration 0.1 --csv \"%s/keep.csv\" "
           "--svg \"%s/keep.svg\"",
           sim, d, d);
  assert_int_equal(sh(script), 1);
  snprintf(msg, sizeof msg, "pfam-sim: cannot write %s/keep.svg: %s (no file written)\n", d,
           strerror(EFBIG));
  assert_string_equal(err, msg);
  assert_string_equal(slurp(slurp_path(d, "keep.csv")), "older\n");
  assert_false(exists(slurp_path(d, "keep.svg")));
  assert_int_equal(pfamt_dir_entries(d, ""), 1);

  /* a folder that does not exist, for either file */
  snprintf(args, sizeof args, "--duration 0.1 --csv \"%s/none/a.csv\" --svg \"%s/a.svg\"", d, d);
  assert_int_equal(pfamt_run(sim, args, dir, "files", out, sizeof out, err, sizeof err), 1);
  snprintf(msg, sizeof msg, "pfam-sim: cannot write %s/none/a.csv: %s (no file written)\n", d,
           strerror(ENOENT));
  assert_string_equal(err, msg);
  snprintf(args, sizeof args, "--duration 0.1 --csv \"%s/keep.csv\" --svg \"%s/none/a.svg\"", d, d);
  assert_int_equal(pfamt_run(sim, args, dir, "files", out, sizeof out, err, sizeof err), 1);
  assert_non_null(strstr(err, "/none/a.svg: "));
  assert_string_equal(slurp(slurp_path(d, "keep.csv")), "older\n");
  assert_int_equal(pfamt_dir_entries(d, ""), 1);

  /* a directory as the target */
  assert_int_equal(mkdir(slurp_path(d, "sub"), 0777), 0);
  snprintf(args, sizeof args, "--duration 0.1 --csv \"%s/keep.csv\" --svg \"%s/sub\"", d, d);
  assert_int_equal(pfamt_run(sim, args, dir, "files", out, sizeof out, err, sizeof err), 1);
  snprintf(msg, sizeof msg, "pfam-sim: cannot write %s/sub: %s (no file written)\n", d,
           strerror(EISDIR));
  assert_string_equal(err, msg);
  assert_string_equal(slurp(slurp_path(d, "keep.csv")), "older\n");
  assert_int_equal(pfamt_dir_entries(d, ""), 2);
  assert_int_equal(pfamt_dir_entries(slurp_path(d, "sub"), ""), 0);
  assert_int_equal(remove(slurp_path(d, "sub")), 0);

  /* the same file for both: the SVG would replace the CSV */
  snprintf(args, sizeof args, "--duration 0.1 --csv \"%s/keep.csv\" --svg \"%s/keep.csv\"", d, d);
  assert_int_equal(pfamt_run(sim, args, dir, "files", out, sizeof out, err, sizeof err), 1);
  assert_non_null(strstr(err, "given twice"));
  assert_string_equal(slurp(slurp_path(d, "keep.csv")), "older\n");
  /* two names of a file that is not there yet: the SVG would replace the
   * CSV all the same, and "wrote" would name both */
  snprintf(args, sizeof args, "--duration 0.1 --csv \"%s/new.csv\" --svg \"%s/../files/./new.csv\"",
           d, d);
  assert_int_equal(pfamt_run(sim, args, dir, "files", out, sizeof out, err, sizeof err), 1);
  snprintf(msg, sizeof msg,
           "pfam-sim: cannot write %s/../files/./new.csv: the same file as %s/new.csv (no file "
           "written)\n",
           d, d);
  assert_string_equal(err, msg);
  assert_null(strstr(out, "wrote"));
  assert_false(exists(slurp_path(d, "new.csv")));
  /* a dangling link names the file its target would create */
  assert_int_equal(symlink("new.svg", slurp_path(d, "link.svg")), 0);
  snprintf(args, sizeof args, "--duration 0.1 --csv \"%s/link.svg\" --svg \"%s/new.svg\"", d, d);
  assert_int_equal(pfamt_run(sim, args, dir, "files", out, sizeof out, err, sizeof err), 1);
  snprintf(msg, sizeof msg,
           "pfam-sim: cannot write %s/new.svg: the same file as %s/link.svg (no file written)\n", d,
           d);
  assert_string_equal(err, msg);
  assert_false(exists(slurp_path(d, "new.svg")));
  assert_int_equal(remove(slurp_path(d, "link.svg")), 0);

  /* success replaces the older file, with the mode a new file gets */
  snprintf(args, sizeof args, "--duration 0.1 --csv \"%s/keep.csv\" --svg \"%s/keep.svg\"", d, d);
  assert_int_equal(pfamt_run(sim, args, dir, "files", out, sizeof out, err, sizeof err), 0);
  assert_int_equal(read_sim_csv(slurp_path(d, "keep.csv")), 3 * 6);
  snprintf(msg, sizeof msg, "  wrote %s/keep.csv and %s/keep.svg\n", d, d);
  assert_non_null(strstr(out, msg));
  assert_int_equal(pfamt_dir_entries(d, ""), 2);
  assert_int_equal(stat(slurp_path(d, "keep.svg"), &sb), 0);
  assert_true(S_ISREG(sb.st_mode));
}

/* Targets that are not regular files are written in place: /dev/stdout
 * (still the link afterwards), and a FIFO. */
static void test_sim_special_targets(void **state)
{
  char d[2048], script[16384], args[16384]; /* d: five times in one script */
  struct stat sb;
  (void)state;
  pfamt_fresh_dir(dir, "special", d, sizeof d);
  snprintf(args, sizeof args, "--duration 0.1 --csv /dev/stdout --svg \"\"");
  assert_int_equal(pfamt_run(sim, args, dir, "special", out, sizeof out, err, sizeof err), 0);
  /* the summary, then the CSV and the last line, in order on one stream */
  assert_non_null(strstr(out, "speed: "));
  assert_non_null(strstr(out, "\nmodel,t_s,phi_deg,"));
  assert_non_null(strstr(out, "\nbarrows,0.1,"));
  assert_true(strstr(out, "  wrote /dev/stdout\n") > strstr(out, "\nbarrows,0.1,"));
  assert_int_equal(lstat("/dev/stdout", &sb), 0);
  assert_true(S_ISLNK(sb.st_mode));

  assert_int_equal(mkfifo(slurp_path(d, "fifo"), 0666), 0);
  snprintf(script, sizeof script,
           "cat \"%s/fifo\" >\"%s/got.csv\" & \"%s\" --duration 0.1 --csv \"%s/fifo\" --svg \"\"; "
           "rc=$?; wait; exit $rc",
           d, d, sim, d);
  assert_int_equal(sh(script), 0);
  assert_int_equal(read_sim_csv(slurp_path(d, "got.csv")), 3 * 6);
  assert_int_equal(lstat(slurp_path(d, "fifo"), &sb), 0);
  assert_true(S_ISFIFO(sb.st_mode));
  assert_int_equal(pfamt_dir_entries(d, ".tmp-"), 0);

  /* A rename that fails: the SVG's temporary is written before the FIFO is
   * opened, and the program waits there for a reader; a directory made at
   * the SVG's path meanwhile makes the rename fail. Exit 1, no temporary. */
  snprintf(script, sizeof script,
           "\"%s\" --duration 0.1 --csv \"%s/fifo\" --svg \"%s/late.svg\" & pid=$!; "
           "n=0; until ls \"%s\" | grep -q late.svg.tmp- || [ $n -gt 600 ]; do "
           "sleep 0.05; n=$((n+1)); done; mkdir \"%s/late.svg\"; cat \"%s/fifo\" >/dev/null; "
           "wait $pid",
           sim, d, d, d, d, d);
  assert_int_equal(sh(script), 1);
  snprintf(args, sizeof args,
           "pfam-sim: cannot write %s/late.svg: %s\npfam-sim: %s/fifo was written: the set is "
           "incomplete\n",
           d, strerror(EISDIR), d);
  assert_string_equal(err, args);
  assert_int_equal(pfamt_dir_entries(d, ".tmp-"), 0);
  assert_int_equal(pfamt_dir_entries(slurp_path(d, "late.svg"), ""), 0);
}

/* pfam-fig6: the same guarantees for its pair of files and stdout. */
static void test_fig6_output(void **state)
{
  char d[4096], script[16384], args[16384], msg[16384];
  (void)state;
  pfamt_fresh_dir(dir, "fig6out", d, sizeof d);
  put_file(slurp_path(d, "f.csv"), "older\n");
  /* the CSV of 2 points fits in 1 KiB, the SVG does not */
  snprintf(script, sizeof script,
           "trap \"\" XFSZ; ulimit -f 2; exec \"%s\" --points 2 --csv \"%s/f.csv\" "
           "--svg \"%s/f.svg\"",
           fig6, d, d);
  assert_int_equal(sh(script), 1);
  snprintf(msg, sizeof msg, "pfam-fig6: cannot write %s/f.svg: %s (no file written)\n", d,
           strerror(EFBIG));
  assert_string_equal(err, msg);
  assert_string_equal(out, "");
  assert_string_equal(slurp(slurp_path(d, "f.csv")), "older\n");
  assert_int_equal(pfamt_dir_entries(d, ""), 1);

  snprintf(args, sizeof args, "--points 5 --csv \"%s/no/f.csv\" --svg \"%s/f.svg\"", d, d);
  assert_int_equal(pfamt_run(fig6, args, dir, "fig6out", out, sizeof out, err, sizeof err), 1);
  snprintf(msg, sizeof msg, "pfam-fig6: cannot write %s/no/f.csv: %s (no file written)\n", d,
           strerror(ENOENT));
  assert_string_equal(err, msg);
  snprintf(args, sizeof args, "--points 5 --csv \"%s/f.csv\" --svg \"%s\"", d, d);
  assert_int_equal(pfamt_run(fig6, args, dir, "fig6out", out, sizeof out, err, sizeof err), 1);
  assert_non_null(strstr(err, strerror(EISDIR)));
  assert_string_equal(slurp(slurp_path(d, "f.csv")), "older\n");
  assert_int_equal(pfamt_dir_entries(d, ""), 1);

  snprintf(script, sizeof script,
           "exec \"%s\" --points 5 --csv \"%s/f.csv\" --svg \"%s/f.svg\" >/dev/full", fig6, d, d);
  assert_int_equal(sh(script), 1);
  snprintf(msg, sizeof msg, "pfam-fig6: error writing standard output: %s\n", strerror(ENOSPC));
  assert_string_equal(err, msg);
  assert_non_null(strstr(slurp(slurp_path(d, "f.svg")), "</svg>\n"));
  snprintf(script, sizeof script, "exec \"%s\" --help >/dev/full", fig6);
  assert_int_equal(sh(script), 1);
  assert_string_equal(err, msg);

  /* two names of one new file: refused, naming both, nothing written */
  snprintf(args, sizeof args, "--points 5 --csv \"%s/n.csv\" --svg \"%s/./n.csv\"", d, d);
  assert_int_equal(pfamt_run(fig6, args, dir, "fig6out", out, sizeof out, err, sizeof err), 1);
  snprintf(msg, sizeof msg,
           "pfam-fig6: cannot write %s/./n.csv: the same file as %s/n.csv (no file written)\n", d,
           d);
  assert_string_equal(err, msg);
  assert_string_equal(out, "");
  assert_false(exists(slurp_path(d, "n.csv")));

  /* an empty path skips that file */
  snprintf(args, sizeof args, "--points 5 --csv \"\" --svg \"%s/g.svg\"", d);
  assert_int_equal(pfamt_run(fig6, args, dir, "fig6out", out, sizeof out, err, sizeof err), 0);
  snprintf(msg, sizeof msg, "; wrote %s/g.svg\n", d);
  assert_non_null(strstr(out, msg));
}

/* pfam-fig6's flags at their edges: a usage error with a reason, or a run. */
static void test_fig6_edge_values(void **state)
{
  static const struct {
    const char *args;
    int status;
    const char *why;
  } cases[] = {
      {"--points 2.5", 2, "--points wants a whole number"},
      {"--points 1e300", 2, "--points wants"},
      {"--points -2", 2, "--points wants"},
      {"--points nan", 2, "--points wants"},
      {"--points inf", 2, "--points wants"},
      {"--points 2002", 2, "--points wants"},
      {"--max-ratio 1e300", 2, "--max-ratio wants"},
      {"--max-ratio 0.5", 2, "--max-ratio wants"},
      {"--max-ratio -1", 2, "--max-ratio wants"},
      {"--max-ratio nan", 2, "--max-ratio wants"},
      {"--max-ratio inf", 2, "--max-ratio wants"},
      {"--max-ratio 1000.0000000000002", 2, "--max-ratio wants"},
      {"--bogus 1", 2, "unknown option '--bogus'"},
      {"--points", 2, "--points needs a value"},
      {"--points 5 --points 6", 2, "pfam-fig6: --points given twice; see --help\n"},
      {"--max-ratio 2 --csv x.csv", 2, "pfam-fig6: --csv given twice; see --help\n"},
      {"--points 2", 0, NULL},
      {"--points 2001 --max-ratio 1000", 0, NULL},
      {"--max-ratio 0.5000000000000001", 0, NULL},
  };
  char d[4096], args[16384];
  size_t k;
  (void)state;
  pfamt_fresh_dir(dir, "fig6edge", d, sizeof d);
  for (k = 0; k < sizeof cases / sizeof cases[0]; ++k) {
    int st;
    snprintf(args, sizeof args, "--csv \"%s/e.csv\" --svg \"%s/e.svg\" %s", d, d, cases[k].args);
    st = pfamt_run(fig6, args, dir, "fig6edge", out, sizeof out, err, sizeof err);
    if (st != cases[k].status) {
      print_error("'%s': exit status %d, want %d\n%s\n", cases[k].args, st, cases[k].status, err);
      fail();
    }
    if (st == 0) {
      assert_false(has_nonfinite(slurp(slurp_path(d, "e.csv"))));
      assert_false(has_nonfinite(out));
    } else {
      assert_clean_message("pfam-fig6: ", cases[k].why);
      /* one line, not the help */
      assert_non_null(strstr(err, "; see --help\n"));
      assert_true(strchr(err, '\n') == err + strlen(err) - 1);
      assert_string_equal(out, "");
    }
  }
}

int main(int argc, char **argv)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_turn),
      cmocka_unit_test(test_roll_difference),
      cmocka_unit_test(test_step_response),
      cmocka_unit_test(test_ground),
      cmocka_unit_test(test_wind),
      cmocka_unit_test(test_sim_errors),
      cmocka_unit_test(test_sim_help),
      cmocka_unit_test(test_brake_before_start),
      cmocka_unit_test(test_fig6),
      cmocka_unit_test(test_fig6_close_ratios),
      cmocka_unit_test(test_tiny_steps),
      cmocka_unit_test(test_last_record),
      cmocka_unit_test(test_sim_edge_values),
      cmocka_unit_test(test_sim_stdout),
      cmocka_unit_test(test_sim_files),
      cmocka_unit_test(test_sim_special_targets),
      cmocka_unit_test(test_fig6_output),
      cmocka_unit_test(test_fig6_edge_values),
  };
  if (argc != 4) {
    fprintf(stderr, "usage: test_sim PFAM_SIM PFAM_FIG6 SCRATCH_DIR\n");
    return 2;
  }
  sim = argv[1];
  fig6 = argv[2];
  dir = argv[3];
  return cmocka_run_group_tests_name("sim", tests, NULL, NULL);
}
