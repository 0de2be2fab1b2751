/*
 * test_sim.c: the simulator examples, pfam-sim and pfam-fig6, run as a user
 * runs them; their CSV output is read back and checked.
 *
 * argv[1]: pfam-sim, argv[2]: pfam-fig6, argv[3]: a scratch directory.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "pfam_test.h"

static const char *sim, *fig6, *dir;
static char out[65536], err[65536];

#define MAXROWS 4000
typedef struct row {
  char model[32];
  double t, phi, p, pdot, turn, V, alpha;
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
  while (n < MAXROWS && fgets(line, sizeof line, f) != NULL) {
    double th, ps, q, r, beta, alt;
    row *w = &rows[n];
    char *c = strchr(line, ',');
    assert_non_null(c);
    *c = '\0';
    snprintf(w->model, sizeof w->model, "%.31s", line);
    assert_int_equal(sscanf(c + 1, "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &w->t,
                            &w->phi, &th, &ps, &w->p, &q, &r, &w->pdot, &w->turn, &w->V,
                            &w->alpha, &beta, &alt),
                     13);
    ++n;
  }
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
  }
}

static void test_sim_errors(void **state)
{
  const char *usage[] = {"--bogus 1", "--duration", "--duration x", "--wind 1,2", "stray"};
  const char *bad[] = {"--span -1", "--thickness nan", "--step 0", "--brake 2",
                       "--payload-mass 0", "--duration 1e9"};
  size_t i;
  (void)state;
  for (i = 0; i < sizeof usage / sizeof usage[0]; ++i)
    assert_int_equal(pfamt_run(sim, usage[i], dir, "e", out, sizeof out, err, sizeof err), 2);
  for (i = 0; i < sizeof bad / sizeof bad[0]; ++i) {
    if (pfamt_run(sim, bad[i], dir, "e", out, sizeof out, err, sizeof err) != 1) {
      print_error("'%s' did not give exit status 1\n", bad[i]);
      fail();
    }
    assert_true(strlen(err) > 0);
  }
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
      pfam_canopy c = pfam_canopy_make(3.0, 1.0, 0.15, 1.5, 1.5707963267948966);
      pfam_terms t;
      assert_status(pfam_arched_terms(&c, &t), PFAM_OK);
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

int main(int argc, char **argv)
{
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_turn),
      cmocka_unit_test(test_wind),
      cmocka_unit_test(test_sim_errors),
      cmocka_unit_test(test_fig6),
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
